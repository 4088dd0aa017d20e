//! Branch-stability experiments: start near the consensus along each oscillation pattern of a
//! component plus symmetry-breaking noise, integrate long, and measure which pattern the
//! solution settles on (its phase relations between agents), its period and its amplitude.
//!
//! A pattern is a complex vector z ∈ Cⁿ: the history is x(t) = ε Re(z e^{iβ₀t}) (+ noise). The
//! measured pattern of a solution is the Fourier coefficient of each agent at the measured
//! frequency over the last window; it is compared with every pattern's orbit under the network's
//! symmetry group (and complex conjugation, i.e. time reversal; the overall phase and sign are
//! free) by the cosine similarity |⟨z, g·p⟩| / (|z| |p|), 1 for a perfect match.

use crate::simulate::history::History;
use crate::simulate::system::{Dde, System};
use crate::simulate::taylor::{sample, FastOptions};
use crate::simulate::{Konst, SimError};
use num_complex::Complex64;
use serde::Serialize;

/// An oscillation pattern: agent i moves as Re(z_i e^{iβt}).
#[derive(Clone, Debug, Serialize)]
pub struct Pattern {
    pub name: String,
    /// (re, im) per agent.
    pub z: Vec<(f64, f64)>,
    /// The maximal orbit type it comes from, as `degree classify` names it (empty if unknown).
    pub orbit_type: String,
}

impl Pattern {
    fn zc(&self) -> Vec<Complex64> {
        self.z.iter().map(|&(a, b)| Complex64::new(a, b)).collect()
    }
    /// Parses `NAME=A1@P1,…,An@Pn` (amplitude @ phase in degrees; `@P` may be left out).
    pub fn parse(s: &str, n: usize) -> Result<Pattern, SimError> {
        let bad = |m: String| SimError::BadOption(format!("pattern '{s}': {m}"));
        let (name, list) = s
            .split_once('=')
            .ok_or_else(|| bad("expected NAME=A1@P1,...".into()))?;
        let mut z = vec![];
        for item in list.split(',') {
            let (a, p) = match item.split_once('@') {
                Some((a, p)) => (a, p),
                None => (item, "0"),
            };
            let a: f64 = a
                .trim()
                .parse()
                .map_err(|_| bad(format!("amplitude '{a}' is not a number")))?;
            let p: f64 = p
                .trim()
                .parse()
                .map_err(|_| bad(format!("phase '{p}' is not a number")))?;
            let c = Complex64::from_polar(a, p.to_radians());
            z.push((c.re, c.im));
        }
        if z.len() != n {
            return Err(bad(format!(
                "{} entries but the system has {n} agents",
                z.len()
            )));
        }
        Ok(Pattern {
            name: name.trim().to_string(),
            z,
            orbit_type: String::new(),
        })
    }
}

/// The three maximal orbit types of the UAV octahedron's V2 (μ = −1/2; the eigenspace is
/// {(u, v, u, v, w, w) : u + v + w = 0}, antipodal agents 1–3, 2–4, 5–6 move together):
/// - `standing` (Z2 ×^{D4} D4^p): z = (−1, −1, −1, −1, 2, 2) — {1,2,3,4} against {5,6}, double
///   amplitude on {5,6};
/// - `twisted` (Z2 ×^{D4^d̂} D4^p): z = (−1, 1, −1, 1, 0, 0) — {1,3} against {2,4}, {5,6} at rest;
/// - `travelling` (Z6 ×^{V4} A4^p): z = (1, ω, 1, ω, ω², ω²), ω = e^{2πi/3} — three clusters
///   a third of a period apart.
pub fn uav_v2_patterns() -> Vec<Pattern> {
    let w = Complex64::from_polar(1.0, 2.0 * std::f64::consts::PI / 3.0);
    let w2 = w * w;
    let pr = |v: &[f64]| v.iter().map(|&a| (a, 0.0)).collect();
    vec![
        Pattern {
            name: "standing".into(),
            z: pr(&[-1.0, -1.0, -1.0, -1.0, 2.0, 2.0]),
            orbit_type: "Z2^{Z1} ×^{D4} D4^p".into(),
        },
        Pattern {
            name: "twisted".into(),
            z: pr(&[-1.0, 1.0, -1.0, 1.0, 0.0, 0.0]),
            orbit_type: "Z2^{Z1} ×^{D4^d̂} D4^p".into(),
        },
        Pattern {
            name: "travelling".into(),
            z: [1.0.into(), w, 1.0.into(), w, w2, w2]
                .iter()
                .map(|c: &Complex64| (c.re, c.im))
                .collect(),
            orbit_type: "Z6^{Z1} ×^{V4} A4^p".into(),
        },
    ]
}

/// The oscillation patterns of `component` from the degree stage: the classification at a
/// critical point of that component alone with crossing number −m_j at fold 1 (zero-mode signs
/// at `alpha`), one pattern per maximal orbit type with a non-zero fixed space there; agent a
/// moves as Re(z_a e^{iβt}) with z_a = (|w_a|/|w_ref|)·e^{2πi·phase_a}. Floating point (the
/// phases are exact fractions in the classification, rounded here). Names are `P1`, `P2`, …
/// in the classification's order; [`Pattern::orbit_type`] holds the orbit type's name.
pub fn degree_patterns(
    model: &crate::model::Model,
    component: &str,
    alpha: &rug::Rational,
) -> Result<Vec<Pattern>, SimError> {
    use crate::degree::classify::SymmetricSystem;
    use crate::degree::invariant::{zero_mode_sign, ComponentCrossings, CriticalPointCrossings};
    let bad = |m: String| SimError::BadOption(m);
    let target = model.component(component).map_err(|e| bad(e.to_string()))?;
    let net = model.network.as_ref().ok_or_else(|| {
        bad(format!(
            "model {}: patterns from the degree stage need a [network] (the symmetry of the agents)",
            model.name
        ))
    })?;
    let sys = SymmetricSystem::new(net.agents, &net.generators)
        .map_err(|e| SimError::Failed(format!("degree stage: {e}")))?;
    let mut comps = vec![];
    for c in &model.components {
        let k: Option<usize> = c.name.strip_prefix('V').and_then(|s| s.parse().ok());
        let Some(irrep) = k.and_then(|k| sys.antipodal_irrep.get(k).copied()) else {
            return Err(bad(format!(
                "component {} is not named V<k> after an irreducible of the network's group",
                c.name
            )));
        };
        comps.push(ComponentCrossings {
            component: c.name.clone(),
            irrep,
            multiplicity: c.multiplicity as u32,
            zero_mode: zero_mode_sign(&model.charfn(c), alpha, alpha),
            crossings: if c.name == target.name {
                vec![(1, -(c.multiplicity as i64))]
            } else {
                vec![]
            },
        });
    }
    let cl = sys
        .classify(&CriticalPointCrossings { components: comps }, 1)
        .map_err(|e| SimError::Failed(format!("degree stage: {e}")))?;
    let mut out = vec![];
    for ot in cl.orbit_types.iter().filter(|o| o.maximal && o.fold == 1) {
        let Some(p) = &ot.pattern else { continue };
        if p.component != target.name {
            continue;
        }
        let mut z = vec![(0.0, 0.0); net.agents];
        for a in &p.agents {
            if a.at_rest || a.agent == 0 || a.agent > net.agents {
                continue;
            }
            let c = Complex64::from_polar(
                a.relative_amplitude,
                2.0 * std::f64::consts::PI * a.phase_float,
            );
            z[a.agent - 1] = (c.re, c.im);
        }
        out.push(Pattern {
            name: format!("P{}", out.len() + 1),
            z,
            orbit_type: ot.name.clone(),
        });
    }
    if out.is_empty() {
        return Err(bad(format!(
            "the degree stage gives no maximal orbit type with a pattern on component {component}"
        )));
    }
    Ok(out)
}

/// The best cosine similarity of `a` with the orbit of `b` under `group` and complex
/// conjugation (1: the same pattern up to symmetry, overall phase and time reversal).
pub fn orbit_similarity(a: &Pattern, b: &Pattern, group: &[Vec<usize>]) -> f64 {
    let (za, zb) = (a.zc(), b.zc());
    let n = za.len();
    let norm = |v: &[Complex64]| v.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt();
    let (na, nb) = (norm(&za), norm(&zb));
    if na == 0.0 || nb == 0.0 || zb.len() != n {
        return 0.0;
    }
    let mut best: f64 = 0.0;
    for g in group {
        let mut gp = vec![Complex64::new(0.0, 0.0); n];
        for i in 0..n {
            gp[g[i]] = zb[i];
        }
        for conj in [false, true] {
            let ip: Complex64 = (0..n)
                .map(|i| za[i] * if conj { gp[i] } else { gp[i].conj() })
                .sum();
            best = best.max(ip.norm() / (na * nb));
        }
    }
    best
}

/// The spatial relations x_{g(a)} ≡ s·x_a (s = ±1; g in `group`) that fix the pattern
/// (z_{g(a)} = s·z_a for every agent, to 1e−9 relative), as triples (a, g(a), s) without
/// repetition: an exactly symmetric start keeps them for all time, the system being
/// equivariant and odd. Spatio-temporal symmetries (a permutation with a phase shift) are not
/// listed: the initial-value problem does not keep them exactly.
pub fn pattern_relations(p: &Pattern, group: &[Vec<usize>]) -> Vec<(usize, usize, f64)> {
    let z = p.zc();
    let n = z.len();
    let big = z.iter().map(|c| c.norm()).fold(0.0, f64::max);
    let mut out: Vec<(usize, usize, f64)> = vec![];
    for g in group.iter().filter(|g| g.len() == n) {
        for s in [1.0, -1.0] {
            if (0..n).all(|a| (z[g[a]] - z[a] * s).norm() <= 1e-9 * big) {
                for (a, &ga) in g.iter().enumerate() {
                    let r = (a.min(ga), a.max(ga), s);
                    if (ga != a || s < 0.0) && !out.contains(&r) {
                        out.push(r);
                    }
                }
            }
        }
    }
    out
}

/// All elements of the permutation group generated by `gens` (0-based images), by closure.
pub fn group_closure(gens: &[Vec<usize>], n: usize) -> Vec<Vec<usize>> {
    let id: Vec<usize> = (0..n).collect();
    let mut all = vec![id.clone()];
    let mut frontier = vec![id];
    while let Some(g) = frontier.pop() {
        for s in gens {
            let h: Vec<usize> = (0..n).map(|i| s[g[i]]).collect();
            if !all.contains(&h) {
                all.push(h.clone());
                frontier.push(h);
            }
            if all.len() > 100_000 {
                return all;
            }
        }
    }
    all
}

/// What a window of a solution looks like.
#[derive(Clone, Debug, Serialize)]
pub struct Measurement {
    /// The best-matching pattern and its similarity.
    pub pattern: String,
    pub similarity: f64,
    /// Similarity with each pattern (best over its orbit), in the patterns' order.
    pub similarities: Vec<f64>,
    /// Mean period of upward zero crossings of the largest agent (NaN if not oscillating).
    pub period: f64,
    /// Largest |x_i| over the window.
    pub amplitude: f64,
    /// Per agent: amplitude of the first harmonic and phase (degrees) relative to agent 1's
    /// (or to the largest agent's when agent 1 is at rest).
    pub harmonic_amplitude: Vec<f64>,
    pub phase_deg: Vec<f64>,
}

/// Measures the rows of `(t, x)` with `t ≥ from` against the patterns.
pub fn measure(
    t: &[f64],
    x: &[Vec<f64>],
    from: f64,
    patterns: &[Pattern],
    group: &[Vec<usize>],
    beta_hint: f64,
) -> Measurement {
    let rows: Vec<usize> = (0..t.len()).filter(|&r| t[r] >= from).collect();
    let n = x[0].len();
    let amplitude = rows
        .iter()
        .flat_map(|&r| x[r].iter())
        .fold(0.0f64, |m, v| m.max(v.abs()));
    let big = (0..n)
        .max_by(|&a, &b| {
            let ma = rows.iter().map(|&r| x[r][a].abs()).fold(0.0, f64::max);
            let mb = rows.iter().map(|&r| x[r][b].abs()).fold(0.0, f64::max);
            ma.partial_cmp(&mb).unwrap_or(std::cmp::Ordering::Equal)
        })
        .unwrap_or(0);
    let mut ups = vec![];
    for w in rows.windows(2) {
        let (a, b) = (x[w[0]][big], x[w[1]][big]);
        if a < 0.0 && b >= 0.0 {
            ups.push(t[w[0]] + (t[w[1]] - t[w[0]]) * a / (a - b));
        }
    }
    let period = if ups.len() >= 3 {
        (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64
    } else {
        f64::NAN
    };
    // first harmonic over whole periods between the first and last upward crossing
    let (omega, t0, t1) = if period.is_finite() {
        (
            2.0 * std::f64::consts::PI / period,
            ups[0],
            ups[ups.len() - 1],
        )
    } else {
        (beta_hint, from, *t.last().unwrap())
    };
    let mut z = vec![Complex64::new(0.0, 0.0); n];
    let mut tw = 0.0;
    for w in rows.windows(2) {
        let (ta, tb) = (t[w[0]], t[w[1]]);
        if ta < t0 || tb > t1 {
            continue;
        }
        let dt = tb - ta;
        tw += dt;
        let tm = 0.5 * (ta + tb);
        let e = Complex64::from_polar(1.0, -omega * tm);
        for i in 0..n {
            z[i] += e * (0.5 * (x[w[0]][i] + x[w[1]][i]) * dt);
        }
    }
    if tw > 0.0 {
        for zi in z.iter_mut() {
            *zi *= 2.0 / tw;
        }
    }
    let norm = |v: &[Complex64]| v.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt();
    let nz = norm(&z);
    let mut sims = vec![];
    for p in patterns {
        let pc = p.zc();
        let np = norm(&pc);
        let mut best: f64 = 0.0;
        for g in group {
            // (g·p)_{g(i)} = p_i
            let mut gp = vec![Complex64::new(0.0, 0.0); n];
            for i in 0..n {
                gp[g[i]] = pc[i];
            }
            for conj in [false, true] {
                let ip: Complex64 = (0..n)
                    .map(|i| z[i] * if conj { gp[i] } else { gp[i].conj() })
                    .sum();
                if nz > 0.0 && np > 0.0 {
                    best = best.max(ip.norm() / (nz * np));
                }
            }
        }
        sims.push(best);
    }
    let (bi, bs) =
        sims.iter().cloned().enumerate().fold(
            (0, -1.0),
            |acc, (i, s)| if s > acc.1 { (i, s) } else { acc },
        );
    let refi = if z[0].norm() > 1e-3 * nz { 0 } else { big };
    let phase_deg = z
        .iter()
        .map(|c| {
            let d = (c.arg() - z[refi].arg()).to_degrees();
            let d = (d + 540.0).rem_euclid(360.0) - 180.0;
            if c.norm() < 1e-3 * nz {
                f64::NAN
            } else {
                d
            }
        })
        .collect();
    Measurement {
        pattern: patterns.get(bi).map_or(String::new(), |p| p.name.clone()),
        similarity: bs,
        similarities: sims,
        period,
        amplitude,
        harmonic_amplitude: z.iter().map(|c| c.norm()).collect(),
        phase_deg,
    }
}

/// Settings of a branch experiment.
#[derive(Clone, Debug)]
pub struct BranchSettings {
    pub alpha: Konst,
    /// β₀: the history's frequency and the period reference 2π/β₀.
    pub beta0: f64,
    /// Size of the initial kick along the pattern.
    pub kick: f64,
    /// Uniform symmetry-breaking noise per agent.
    pub noise: f64,
    pub seeds: Vec<u64>,
    pub t_end: f64,
    /// Length of each measurement window.
    pub window: f64,
    pub step: f64,
    pub order: usize,
}

/// One run: a start pattern and seed, the measured pattern over successive windows, the end.
#[derive(Clone, Debug, Serialize)]
pub struct BranchRun {
    pub start: String,
    pub seed: u64,
    pub noise: f64,
    /// (window end, best pattern, similarity, amplitude)
    pub windows: Vec<(f64, String, f64, f64)>,
    pub last: Measurement,
    pub period_ratio: f64,
}

/// Runs every (pattern, seed) start; non-rigorous floating-point simulations.
pub fn run_branches(
    sys: &System,
    patterns: &[Pattern],
    group: &[Vec<usize>],
    s: &BranchSettings,
) -> Result<Vec<BranchRun>, SimError> {
    let dde: Dde = sys.dde(s.alpha)?;
    let n = sys.n;
    let opts = FastOptions {
        order: s.order,
        step: Some(s.step),
        tol: Some(1e-12),
    };
    let dt = (2.0 * std::f64::consts::PI / s.beta0) / 40.0;
    let mut out = vec![];
    for p in patterns {
        let amp: Vec<f64> = p.z.iter().map(|&(a, b)| (a * a + b * b).sqrt()).collect();
        let ph: Vec<f64> = p.z.iter().map(|&(a, b)| b.atan2(a)).collect();
        let scale = amp.iter().cloned().fold(0.0, f64::max).max(1e-300);
        for &seed in &s.seeds {
            let mut h = History::constant(vec![0.0; n]);
            h.add_pattern(s.beta0, &amp, &ph, s.kick / scale);
            if s.noise > 0.0 {
                h.add_noise(s.noise, seed);
            }
            let tr = sample(&dde, &h, s.t_end, dt, &opts)?;
            let mut windows = vec![];
            let mut w0 = 0.0;
            while w0 + s.window <= s.t_end + 1e-9 {
                let rows: Vec<usize> = (0..tr.t.len())
                    .filter(|&r| tr.t[r] >= w0 && tr.t[r] <= w0 + s.window)
                    .collect();
                let (tt, xx): (Vec<f64>, Vec<Vec<f64>>) =
                    rows.iter().map(|&r| (tr.t[r], tr.x[r].clone())).unzip();
                let m = measure(&tt, &xx, w0, patterns, group, s.beta0);
                windows.push((w0 + s.window, m.pattern.clone(), m.similarity, m.amplitude));
                w0 += s.window;
            }
            let last = measure(&tr.t, &tr.x, s.t_end - s.window, patterns, group, s.beta0);
            let period_ratio = last.period / (2.0 * std::f64::consts::PI / s.beta0);
            out.push(BranchRun {
                start: p.name.clone(),
                seed,
                noise: s.noise,
                windows,
                last,
                period_ratio,
            });
            if s.noise == 0.0 {
                break;
            }
        }
    }
    Ok(out)
}
