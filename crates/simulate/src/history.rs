//! Initial histories on [−τmax, 0]: constants, harmonic patterns (a direction per agent with a
//! phase, as an oscillation pattern of a fixed-point subspace gives), functions of t and the
//! agent index ([`super::histfn`]), and uniform noise.

use super::histfn::{Expr, ExprJet};
use super::SimError;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// x_i(t) += amp_i cos(ω t + phase_i) on the history interval.
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    pub omega: f64,
    pub amp: Vec<f64>,
    pub phase: Vec<f64>,
}

/// A history x_i(t) = c_i + Σ_modes amp_i cos(ω t + phase_i) + f(t, i) for t ≤ 0.
#[derive(Clone, Debug, PartialEq)]
pub struct History {
    pub constant: Vec<f64>,
    pub modes: Vec<Mode>,
    /// An optional function f(t, i) of the time and the (0-based) agent index, with its text.
    pub func: Option<(String, Expr)>,
}

impl History {
    pub fn constant(c: Vec<f64>) -> History {
        History {
            constant: c,
            modes: vec![],
            func: None,
        }
    }

    /// The history x_i(t) = f(t, i) for `n` agents, f in the language of [`super::histfn`].
    pub fn function(text: &str, n: usize) -> Result<History, SimError> {
        let e = Expr::parse(text).map_err(|e| SimError::BadHistory(format!("'fn:{text}' {e}")))?;
        let mut h = History::constant(vec![0.0; n]);
        h.func = Some((text.to_owned(), e));
        Ok(h)
    }

    /// Ok when the history gives a state to each of the system's `n` agents.
    pub fn check_agents(&self, n: usize) -> Result<(), SimError> {
        if self.len() != n {
            return Err(SimError::BadHistory(format!(
                "the history has {} components but the system has {n} agents",
                self.len()
            )));
        }
        Ok(())
    }

    /// True when the history is the consensus x = 0 (an equilibrium of every model kind).
    pub fn is_zero(&self) -> bool {
        self.is_constant() && self.constant.iter().all(|&c| c == 0.0)
    }

    /// True when the history is a constant (no modes, no function).
    pub fn is_constant(&self) -> bool {
        self.modes.is_empty() && self.func.is_none()
    }

    pub fn len(&self) -> usize {
        self.constant.len()
    }

    pub fn is_empty(&self) -> bool {
        self.constant.is_empty()
    }

    /// Parses `const:X` (every agent at X), `const:X1,…,Xn` for a system of n agents, or
    /// `fn:EXPR` (a function of t and the agent index i, see [`super::histfn`]).
    pub fn parse(spec: &str, n: usize) -> Result<History, SimError> {
        let bad = |m: String| Err(SimError::BadHistory(m));
        if let Some(rest) = spec.strip_prefix("fn:") {
            return History::function(rest, n);
        }
        let Some(rest) = spec.strip_prefix("const:") else {
            return bad(format!(
                "unknown history '{spec}': expected const:X, const:X1,...,X{n} or fn:EXPR (e.g. fn:0.1*sin(2*t)+0.01*i)"
            ));
        };
        let vals = parse_list(rest).map_err(|e| SimError::BadHistory(format!("'{spec}': {e}")))?;
        match vals.len() {
            1 => Ok(History::constant(vec![vals[0]; n])),
            m if m == n => Ok(History::constant(vals)),
            m => bad(format!("history 'const:{rest}' has {m} values but the system has {n} agents (give 1 or {n})")),
        }
    }

    /// Applies `noise:EPS[:SEED]` (uniform in [−EPS, EPS] per agent, ChaCha8 seeded, default
    /// seed 0) or `dir:V1,…,Vn[:EPS]` (adds EPS·v, default EPS 1).
    ///
    /// Also `wave:OMEGA:A1@P1,…,An@Pn[:EPS]` (adds EPS·A_i cos(OMEGA t + P_i), phases in degrees:
    /// an oscillation pattern), and several perturbations joined by `+`.
    pub fn perturb(&mut self, spec: &str) -> Result<(), SimError> {
        if spec.contains('+') {
            for part in spec.split('+') {
                self.perturb(part.trim())?;
            }
            return Ok(());
        }
        let p = Perturbation::parse(spec, self.len())?;
        self.apply(&p)
    }

    /// Adds the perturbation `p`; fails when its number of entries is not the history's.
    pub fn apply(&mut self, p: &Perturbation) -> Result<(), SimError> {
        let n = self.len();
        match p {
            Perturbation::Noise { eps, seed } => self.add_noise(*eps, *seed),
            Perturbation::Direction { v, eps } => {
                if v.len() != n {
                    return Err(SimError::BadPerturb(format!(
                        "direction has {} entries but the system has {n} agents",
                        v.len()
                    )));
                }
                for (c, vi) in self.constant.iter_mut().zip(v) {
                    *c += eps * vi;
                }
            }
            Perturbation::Wave {
                omega,
                amp,
                phase_deg,
                eps,
            } => {
                if amp.len() != n || phase_deg.len() != n {
                    return Err(SimError::BadPerturb(format!(
                        "wave: {} entries but the system has {n} agents",
                        amp.len()
                    )));
                }
                let ph: Vec<f64> = phase_deg.iter().map(|p| p.to_radians()).collect();
                self.add_pattern(*omega, amp, &ph, *eps);
            }
        }
        Ok(())
    }

    /// Adds uniform noise in [−eps, eps] to each agent's constant part (seeded, reproducible).
    pub fn add_noise(&mut self, eps: f64, seed: u64) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        for c in &mut self.constant {
            *c += eps * (2.0 * rng.gen::<f64>() - 1.0);
        }
    }

    /// Adds the oscillation pattern eps·amp_i cos(ω t + phase_i).
    pub fn add_pattern(&mut self, omega: f64, amp: &[f64], phase: &[f64], eps: f64) {
        self.modes.push(Mode {
            omega,
            amp: amp.iter().map(|a| a * eps).collect(),
            phase: phase.to_vec(),
        });
    }

    /// x_i(t) for t ≤ 0.
    pub fn value(&self, i: usize, t: f64) -> f64 {
        let mut v = self.constant[i];
        for m in &self.modes {
            v += m.amp[i] * (m.omega * t + m.phase[i]).cos();
        }
        if let Some((_, f)) = &self.func {
            v += f.value(t, i, self.len());
        }
        v
    }

    /// Scaled Taylor coefficients c_k (x_i(t0 + σh) = Σ c_k σ^k) up to `order`; exact for the
    /// constant part, truncated for the modes (error ≤ |amp| (|ω|h)^{order+1}/(order+1)!).
    pub fn jet(&self, i: usize, t0: f64, h: f64, order: usize) -> Vec<f64> {
        let mut c = vec![0.0; order + 1];
        c[0] = self.constant[i];
        for m in &self.modes {
            let wh = m.omega * h;
            let mut fac = m.amp[i];
            for (k, ck) in c.iter_mut().enumerate() {
                // d^k/dt^k cos(ωt + φ) = ω^k cos(ωt + φ + kπ/2)
                let arg = m.omega * t0 + m.phase[i] + k as f64 * std::f64::consts::FRAC_PI_2;
                *ck += fac * arg.cos();
                fac *= wh / (k as f64 + 1.0);
            }
        }
        if let Some((_, f)) = &self.func {
            for (ck, fk) in c.iter_mut().zip(f.jet::<f64>(t0, h, i, self.len(), order)) {
                *ck += fk;
            }
        }
        c
    }

    /// ∫_a^b f(t, i) dt of the function part (0 without one): composite Taylor quadrature,
    /// pieces of length ≤ 1/8 and degree-24 jets at their midpoints (error of the order of the
    /// neglected Taylor terms, ~ f^{(25)}·16^{−25}/25! per unit length; floating point).
    pub fn func_integral(&self, i: usize, a: f64, b: f64) -> f64 {
        let Some((_, f)) = &self.func else {
            return 0.0;
        };
        if b <= a {
            return 0.0;
        }
        let pieces = ((b - a) * 8.0).ceil().max(1.0) as usize;
        let w = (b - a) / pieces as f64;
        let mut acc = 0.0;
        for p in 0..pieces {
            let mid = a + (p as f64 + 0.5) * w;
            let c = f.jet::<f64>(mid, 0.5 * w, i, self.len(), 24);
            // ∫_{-1}^{1} σ^k dσ = 2/(k+1) for even k
            let s: f64 = c
                .iter()
                .step_by(2)
                .enumerate()
                .map(|(j, ck)| ck * 2.0 / (2 * j + 1) as f64)
                .sum();
            acc += 0.5 * w * s;
        }
        acc
    }

    /// A bound on the truncation error of the modes' part of [`History::jet`] on a step of
    /// length h (the function part is not bounded here; the verified mode encloses it).
    pub fn jet_error(&self, i: usize, h: f64, order: usize) -> f64 {
        let mut e = 0.0;
        for m in &self.modes {
            let wh = (m.omega * h).abs();
            let mut fac = m.amp[i].abs();
            for k in 0..=order {
                fac *= wh / (k as f64 + 1.0);
            }
            e += fac;
        }
        e
    }
}

/// A perturbation of a history, as a typed value.
#[derive(Clone, Debug, PartialEq)]
pub enum Perturbation {
    /// `noise:EPS[:SEED]`: uniform noise in [−eps, eps] per agent (ChaCha8, seeded).
    Noise { eps: f64, seed: u64 },
    /// `dir:V1,…,Vn[:EPS]`: adds eps·v to the constant part.
    Direction { v: Vec<f64>, eps: f64 },
    /// `wave:OMEGA:A1@P1,…,An@Pn[:EPS]`: adds eps·amp_i cos(ω t + phase_i), phases in degrees.
    Wave {
        omega: f64,
        amp: Vec<f64>,
        phase_deg: Vec<f64>,
        eps: f64,
    },
}

impl Perturbation {
    /// Parses one perturbation (no `+`) for a system of `n` agents; see [`History::perturb`].
    pub fn parse(spec: &str, n: usize) -> Result<Perturbation, SimError> {
        if let Some(rest) = spec.strip_prefix("wave:") {
            return Perturbation::parse_wave(spec, rest, n);
        }
        let bad = |m: String| Err(SimError::BadPerturb(m));
        if let Some(rest) = spec.strip_prefix("noise:") {
            let parts: Vec<&str> = rest.split(':').collect();
            if parts.is_empty() || parts.len() > 2 {
                return bad(format!("'{spec}': expected noise:EPS or noise:EPS:SEED"));
            }
            let eps = parse_num(parts[0])
                .map_err(|e| SimError::BadPerturb(format!("'{spec}': noise size {e}")))?;
            if eps < 0.0 {
                return bad(format!("'{spec}': the noise size must be >= 0"));
            }
            let seed = match parts.get(1) {
                None => 0,
                Some(s) => s.trim().parse::<u64>().map_err(|_| {
                    SimError::BadPerturb(format!(
                        "'{spec}': seed '{s}' is not a non-negative integer"
                    ))
                })?,
            };
            Ok(Perturbation::Noise { eps, seed })
        } else if let Some(rest) = spec.strip_prefix("dir:") {
            let (list, eps) = match rest.split_once(':') {
                Some((l, e)) => (
                    l,
                    parse_num(e)
                        .map_err(|e| SimError::BadPerturb(format!("'{spec}': size {e}")))?,
                ),
                None => (rest, 1.0),
            };
            let v = parse_list(list).map_err(|e| SimError::BadPerturb(format!("'{spec}': {e}")))?;
            if v.len() != n {
                return bad(format!(
                    "direction has {} entries but the system has {n} agents",
                    v.len()
                ));
            }
            Ok(Perturbation::Direction { v, eps })
        } else {
            bad(format!(
                "unknown perturbation '{spec}': expected noise:EPS[:SEED] or dir:V1,...,V{n}[:EPS]"
            ))
        }
    }

    fn parse_wave(spec: &str, rest: &str, n: usize) -> Result<Perturbation, SimError> {
        let bad = |m: String| SimError::BadPerturb(format!("'{spec}': {m}"));
        let mut parts = rest.split(':');
        let omega =
            parse_num(parts.next().unwrap_or("")).map_err(|e| bad(format!("frequency {e}")))?;
        let list = parts
            .next()
            .ok_or_else(|| bad("expected wave:OMEGA:A1@P1,...,An@Pn[:EPS]".into()))?;
        let eps = match parts.next() {
            Some(e) => parse_num(e).map_err(|e| bad(format!("size {e}")))?,
            None => 1.0,
        };
        if parts.next().is_some() {
            return Err(bad("too many ':' fields".into()));
        }
        let mut amp = vec![];
        let mut phase_deg = vec![];
        for item in list.split(',') {
            let (a, p) = item.split_once('@').unwrap_or((item, "0"));
            amp.push(parse_num(a).map_err(|e| bad(format!("amplitude {e}")))?);
            phase_deg.push(parse_num(p).map_err(|e| bad(format!("phase {e}")))?);
        }
        if amp.len() != n {
            return Err(bad(format!(
                "{} entries but the system has {n} agents",
                amp.len()
            )));
        }
        Ok(Perturbation::Wave {
            omega,
            amp,
            phase_deg,
            eps,
        })
    }
}

/// A number that does not parse (private to the history parsers, whose errors name the field).
#[derive(Debug, thiserror::Error)]
enum NumberError {
    #[error("'{0}' is not a number")]
    NotANumber(String),
    #[error("'{0}' is not finite")]
    NotFinite(String),
    #[error("empty list of values")]
    EmptyList,
}

fn parse_num(s: &str) -> Result<f64, NumberError> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| NumberError::NotANumber(s.to_string()))?;
    if !v.is_finite() {
        return Err(NumberError::NotFinite(s.to_string()));
    }
    Ok(v)
}

fn parse_list(s: &str) -> Result<Vec<f64>, NumberError> {
    if s.trim().is_empty() {
        return Err(NumberError::EmptyList);
    }
    s.split(',').map(parse_num).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_constant_histories() {
        assert_eq!(
            History::parse("const:0.5", 3).unwrap().constant,
            vec![0.5; 3]
        );
        assert_eq!(
            History::parse("const:1,2,-3", 3).unwrap().constant,
            vec![1.0, 2.0, -3.0]
        );
        let e = History::parse("const:1,2", 3).unwrap_err().to_string();
        assert!(e.contains("2 values") && e.contains("3 agents"), "{e}");
        assert!(History::parse("lin:1", 3).is_err());
        assert!(History::parse("const:abc", 3).is_err());
    }

    #[test]
    fn noise_is_seeded_and_bounded() {
        let mut a = History::constant(vec![0.0; 6]);
        a.perturb("noise:1e-4:7").unwrap();
        let mut b = History::constant(vec![0.0; 6]);
        b.perturb("noise:1e-4:7").unwrap();
        assert_eq!(a, b);
        assert!(a.constant.iter().all(|c| c.abs() <= 1e-4) && a.constant.iter().any(|c| *c != 0.0));
        let mut c = History::constant(vec![0.0; 6]);
        c.perturb("noise:1e-4:8").unwrap();
        assert_ne!(a, c);
        assert!(History::constant(vec![0.0; 2]).perturb("noise:x").is_err());
        assert!(History::constant(vec![0.0; 2])
            .perturb("dir:1,2,3")
            .is_err());
    }

    #[test]
    fn wave_and_composite_perturbations() {
        let mut h = History::constant(vec![0.0; 3]);
        h.perturb("wave:2:1@0,1@90,2@180:0.5+noise:1e-3:1").unwrap();
        assert_eq!(h.modes.len(), 1);
        assert!(
            (h.value(1, 0.0) - 0.5 * (std::f64::consts::FRAC_PI_2).cos() - h.constant[1]).abs()
                < 1e-15
        );
        assert!((h.modes[0].amp[2] - 1.0).abs() < 1e-15);
        assert!(h.constant.iter().all(|c| c.abs() <= 1e-3 && *c != 0.0));
        assert!(History::constant(vec![0.0; 3])
            .perturb("wave:2:1,1")
            .is_err());
        assert!(History::constant(vec![0.0; 3])
            .perturb("wave:x:1,1,1")
            .is_err());
    }

    #[test]
    fn mode_jet_matches_values() {
        let mut hst = History::constant(vec![0.1, 0.0]);
        hst.add_pattern(3.0, &[1.0, 2.0], &[0.0, 1.0], 0.5);
        let c = hst.jet(1, -0.7, 0.1, 20);
        for &s in &[0.0, 0.3, 1.0] {
            let v: f64 = c
                .iter()
                .enumerate()
                .map(|(k, ck)| ck * f64::powi(s, k as i32))
                .sum();
            assert!((v - hst.value(1, -0.7 + 0.1 * s)).abs() < 1e-14);
        }
    }
}
