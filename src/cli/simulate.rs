//! `hopfcert simulate`: integrate a model's delay system, write CSV and plots.

use super::*;
use hopfcert::model;
use hopfcert::simulate::system::konst_of;
use hopfcert::simulate::taylor::{default_step, sample_with, FastOptions, Grid};
use hopfcert::simulate::{History, Konst, System};
use std::io::{IsTerminal, Write};

/// Parses a number given on the command line into an enclosing [`Konst`].
pub fn parse_konst(what: &str, s: &str) -> Result<Konst, String> {
    let q = model::number::parse_exact(s).map_err(|e| format!("--{what} '{s}': {e}"))?;
    Ok(konst_of(&q))
}

fn positive(x: f64) -> bool {
    x > 0.0 && x.is_finite()
}

fn parse_f64(what: &str, s: &str) -> Result<f64, String> {
    Ok(parse_konst(what, s)?.mid)
}

/// Runs the command; returns the exit code.
pub fn run(args: SimulateArgs) -> i32 {
    match run_inner(args) {
        Ok(code) => code,
        Err(msg) => bad_input(msg),
    }
}

/// The history from `--history` (default `const:0`) and `--perturb`; `alpha` (the run's α)
/// decides the zero-mode signs when `pattern:` perturbations ask the degree stage.
pub fn build_history(
    m: &model::Model,
    sys: &System,
    alpha: &str,
    history: Option<&str>,
    perturb: Option<&str>,
) -> Result<History, String> {
    let mut h = match history {
        Some(s) => History::parse(s, sys.n).map_err(|e| e.to_string())?,
        None => History::constant(vec![0.0; sys.n]),
    };
    if let Some(p) = perturb {
        for part in p.split('+') {
            let part = part.trim();
            if let Some(rest) = part.strip_prefix("pattern:") {
                h.perturb(&pattern_wave(m, sys, alpha, rest)?)
                    .map_err(|e| e.to_string())?;
            } else {
                h.perturb(part).map_err(|e| e.to_string())?;
            }
        }
    }
    Ok(h)
}

/// True for the embedded UAV model's system (its V2 has the built-in patterns and β₀).
fn is_uav(sys: &System) -> bool {
    let uav = System::uav_octahedron();
    sys.n == 6
        && sys.kind == uav.kind
        && sys.coupling == uav.coupling
        && (sys.a, sys.b, sys.tau) == (uav.a, uav.b, uav.tau)
}

/// β₀ of the embedded UAV model's V2 (first critical point; seed-errata "Holds" digits).
const UAV_V2_BETA: f64 = 3.4310143;

/// Relative distance above the critical α of the default α in `experiment branches`.
pub const ALPHA_ABOVE: f64 = 0.03;

/// The first critical point (smallest β) of `component`, certified by the spectral core
/// ([`hopfcert::spectrum::critical::critical_set`]): the midpoints (α₀, β₀) of its Krawczyk box.
/// Fails with a message naming the component if the critical set cannot be certified or is empty.
pub fn first_critical(m: &model::Model, component: &str) -> Result<(f64, f64), String> {
    use hopfcert::spectrum::critical::{critical_set, Range};
    let comp = m.component(component).map_err(|e| e.to_string())?;
    let set = critical_set(&m.charfn(comp), Range::Count(1)).map_err(|e| {
        format!(
            "cannot certify the first critical point of {component} (give --alpha and --beta): {e}"
        )
    })?;
    let pt = set.points.first().ok_or_else(|| {
        format!(
            "{component} has no critical point with beta <= {} (give --alpha and --beta)",
            set.complete_up_to
        )
    })?;
    Ok((pt.bx.alpha.mid(), pt.bx.beta.mid()))
}

/// The oscillation patterns of `component` from the degree stage
/// ([`hopfcert::workflow::experiment::degree_patterns`]) at α = `alpha`; on the embedded UAV
/// model's V2 each is named after the built-in pattern in its group orbit (standing, twisted,
/// travelling).
pub fn component_patterns(
    m: &model::Model,
    sys: &System,
    component: &str,
    alpha: &str,
) -> Result<Vec<hopfcert::workflow::experiment::Pattern>, String> {
    use hopfcert::workflow::experiment::{degree_patterns, group_closure, orbit_similarity};
    let q = model::number::parse_exact(alpha).map_err(|e| format!("--alpha '{alpha}': {e}"))?;
    let mut pats = degree_patterns(m, component, &q).map_err(|e| e.to_string())?;
    if component == "V2" && is_uav(sys) {
        if let Some(net) = &m.network {
            let group = group_closure(&net.generators, net.agents);
            for p in pats.iter_mut() {
                for b in hopfcert::workflow::experiment::uav_v2_patterns() {
                    if orbit_similarity(p, &b, &group) > 1.0 - 1e-9 {
                        p.name = b.name.clone();
                    }
                }
            }
        }
    }
    Ok(pats)
}

/// `pattern:[COMP/]SEL[:EPS[:BETA]]` as a `wave:` perturbation: the degree stage's pattern SEL
/// (1-based index, `P<k>`, the orbit type's name as `degree classify` prints it, or on the UAV's
/// V2 standing/twisted/travelling) of component COMP (default V2 on the embedded UAV model) at
/// frequency BETA (default: β₀ of COMP's first critical point, certified by the spectral core),
/// size EPS (default 0.01).
fn pattern_wave(m: &model::Model, sys: &System, alpha: &str, rest: &str) -> Result<String, String> {
    let fields: Vec<&str> = rest.split(':').collect();
    if fields.len() > 3 {
        return Err(format!(
            "--perturb pattern:{rest}: expected pattern:[COMP/]SEL[:EPS[:BETA]]"
        ));
    }
    let eps = match fields.get(1) {
        Some(e) => parse_f64("perturb", e)?,
        None => 0.01,
    };
    let (comp, sel) = match fields[0].split_once('/') {
        Some((c, s)) => (c.trim(), s.trim()),
        None if is_uav(sys) => ("V2", fields[0].trim()),
        None => {
            return Err(format!(
                "--perturb pattern:{rest}: name the component, pattern:COMP/SEL[:EPS:BETA] (e.g. pattern:V1/1:0.01:0.5); the components are {}",
                m.components.iter().map(|c| c.name.as_str()).collect::<Vec<_>>().join(", ")
            ))
        }
    };
    let beta = match fields.get(2) {
        Some(b) => parse_f64("perturb", b)?,
        None if comp == "V2" && is_uav(sys) => UAV_V2_BETA,
        None => {
            first_critical(m, comp)
                .map_err(|e| format!("--perturb pattern:{rest}: {e}"))?
                .1
        }
    };
    let pats = component_patterns(m, sys, comp, alpha)?;
    let strip = |s: &str| {
        s.trim()
            .trim_start_matches('(')
            .trim_end_matches(')')
            .to_string()
    };
    let idx: Option<usize> = sel
        .strip_prefix('P')
        .unwrap_or(sel)
        .parse::<usize>()
        .ok()
        .filter(|&k| k >= 1 && k <= pats.len())
        .map(|k| k - 1);
    let p = match idx {
        Some(k) => &pats[k],
        None => pats
            .iter()
            .find(|p| p.name == sel || strip(&p.orbit_type) == strip(sel))
            .ok_or_else(|| {
                let list: Vec<String> = pats
                    .iter()
                    .enumerate()
                    .map(|(k, p)| format!("{} = {} {}", k + 1, p.name, p.orbit_type))
                    .collect();
                let names: Vec<&str> = pats.iter().map(|p| p.name.as_str()).collect();
                format!(
                    "unknown pattern '{sel}' of {comp}: the degree stage gives {} (by index or orbit type: {})",
                    names.join(", "),
                    list.join("; ")
                )
            })?,
    };
    let amax = p.z.iter().map(|&(a, b)| a.hypot(b)).fold(0.0, f64::max);
    let items: Vec<String> =
        p.z.iter()
            .map(|&(a, b)| format!("{}@{}", a.hypot(b) / amax, b.atan2(a).to_degrees()))
            .collect();
    Ok(format!("wave:{beta}:{}:{eps}", items.join(",")))
}

fn progress_bar(total: f64) -> Option<indicatif::ProgressBar> {
    if !std::io::stderr().is_terminal() {
        return None;
    }
    let pb = indicatif::ProgressBar::new(1000);
    pb.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {percent}% t = {msg} ({eta})")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let _ = total;
    Some(pb)
}

fn run_inner(a: SimulateArgs) -> Result<i32, String> {
    let m = model::load_or_default(a.model.as_deref()).map_err(|e| e.to_string())?;
    let sys = System::from_model(&m).map_err(|e| e.to_string())?;
    let model_history = m.history.as_ref().map(|x| format!("fn:{x}"));
    let alpha = parse_konst("alpha", &a.alpha)?;
    let t_end = parse_f64("t-end", &a.t_end)?;
    if !positive(t_end) {
        return Err(format!("--t-end {t_end} must be positive"));
    }
    // --history overrides the model file's [history] table
    let spec = a.history.clone().or(model_history);
    let hist = build_history(&m, &sys, &a.alpha, spec.as_deref(), a.perturb.as_deref())?;
    let dde = sys.dde(alpha).map_err(|e| e.to_string())?;
    let step = a
        .step
        .as_deref()
        .map(|s| parse_f64("step", s))
        .transpose()?;
    let tol = a.tol.as_deref().map(|s| parse_f64("tol", s)).transpose()?;
    if let Some(t) = tol {
        if !positive(t) {
            return Err(format!("--tol {t} must be positive"));
        }
    }
    let dt = match a.dt.as_deref() {
        Some(s) => parse_f64("dt", s)?,
        None => (t_end / 1000.0).max(1e-3),
    };
    if !positive(dt) {
        return Err(format!("--dt {dt} must be positive"));
    }
    if hist.constant.iter().all(|&c| c == 0.0) && hist.is_constant() {
        eprintln!("hopfcert: note: the history is the consensus x = 0, an equilibrium; use --history or --perturb to leave it");
    }
    let (t, x) = if a.verified {
        let step = match step {
            Some(h) => h,
            None => hopfcert::simulate::verified::default_step(&dde).ok_or(
                "no power-of-two step divides every delay exactly: give --step H with H dividing each delay in double precision",
            )?,
        };
        // a Taylor order option: an integer in 1..=40
        let taylor_order = |flag: &str, v: Option<&str>, default: usize| match v {
            None => Ok(default),
            Some(s) => match s.trim().parse::<usize>() {
                Ok(k) if (1..=40).contains(&k) => Ok(k),
                _ => Err(format!(
                    "{flag} '{s}': expected an integer Taylor order in 1..=40"
                )),
            },
        };
        let order = taylor_order("--order", a.order.as_deref(), 8)?;
        let max_order = taylor_order("--max-order", a.max_order.as_deref(), order.max(16))?;
        let pool = match a.symbols.as_deref() {
            None => 24 * sys.n,
            Some(s) => match s.trim().parse::<usize>() {
                Ok(p) if p >= sys.n => p,
                _ => {
                    return Err(format!(
                        "--symbols '{s}': expected an integer number of noise symbols >= {} (the number of agents)",
                        sys.n
                    ))
                }
            },
        };
        let opts = hopfcert::simulate::verified::VerifiedOptions {
            order,
            max_order,
            step,
            pool,
        };
        let run = match hopfcert::simulate::verified::enclose(&dde, &hist, t_end, dt, &opts) {
            Ok(r) => r,
            // the enclosure could not be continued: not certified (exit 1), not bad input
            Err(e @ hopfcert::simulate::SimError::Failed(_)) => {
                eprintln!("hopfcert: not certified: {e}");
                return Ok(EXIT_NOT_CERTIFIED);
            }
            Err(e) => return Err(e.to_string()),
        };
        eprintln!(
            "verified: {} steps, h = {}, order {} (rising to {}), {} noise symbols",
            run.steps, run.h, run.order, run.max_degree, pool
        );
        let max_width = run.max_width;
        let mid: Vec<Vec<f64>> = run
            .bounds
            .iter()
            .map(|r| r.iter().map(|&(l, h)| 0.5 * (l + h)).collect())
            .collect();
        let code = finish(&a, &run.t, &mid, Some(&run.bounds))?;
        eprintln!("verified: max enclosure width {max_width:e}");
        return Ok(code);
    } else {
        let opts = FastOptions {
            order: 16,
            step,
            tol: tol.or(Some(1e-13)),
        };
        let grid = Grid::new(&dde.delays, step.unwrap_or_else(|| default_step(&dde)));
        let method = a.method.as_deref().unwrap_or("auto");
        if !matches!(method, "auto" | "grid" | "adaptive" | "rk") {
            return Err(format!(
                "--method '{method}': expected grid, adaptive or rk"
            ));
        }
        if method == "grid" {
            if let Err(e) = &grid {
                return Err(e.to_string());
            }
        }
        if method == "rk" {
            let tol = tol.unwrap_or(1e-10);
            let ro = hopfcert::simulate::rk::RkOptions {
                rtol: tol,
                atol: tol * 1e-2,
                h_max: step,
            };
            let tr = hopfcert::simulate::taylor::sample_steps(
                sys.n,
                &hist,
                t_end,
                dt,
                &mut |_| {},
                &mut |obs| hopfcert::simulate::rk::integrate_rk(&dde, &hist, t_end, &ro, obs),
            )
            .map_err(|e| e.to_string())?;
            if let Some(s) = &tr.stats {
                eprintln!("Dormand-Prince 5(4): {} steps", s.steps);
            }
            return finish(&a, &tr.t, &tr.x, None);
        }
        let grid = if method == "adaptive" {
            Err(hopfcert::simulate::SimError::BadOption(String::new()))
        } else {
            grid
        };
        let Ok(grid) = grid else {
            // incommensurate delays (or asked for): the adaptive path
            if method == "auto" {
                eprintln!(
                    "hopfcert: note: delays are not commensurate; using the adaptive Taylor path"
                );
            }
            let ao = hopfcert::simulate::adaptive::AdaptiveOptions {
                order: 20,
                tol: tol.unwrap_or(1e-13),
                h_max: step,
            };
            let tr = hopfcert::simulate::taylor::sample_steps(
                sys.n,
                &hist,
                t_end,
                dt,
                &mut |_| {},
                &mut |obs| {
                    hopfcert::simulate::adaptive::integrate_adaptive(&dde, &hist, t_end, &ao, obs)
                },
            )
            .map_err(|e| e.to_string())?;
            if let Some(s) = &tr.stats {
                eprintln!("adaptive Taylor: {} steps, order {}", s.steps, s.order);
            }
            return finish(&a, &tr.t, &tr.x, None);
        };
        let h = grid.h;
        let pb = if t_end / h > 20_000.0 {
            progress_bar(t_end)
        } else {
            None
        };
        let mut last = 0u64;
        let tr = sample_with(&dde, &hist, t_end, dt, &opts, &mut |tt| {
            if let Some(pb) = &pb {
                let p = ((tt / t_end) * 1000.0) as u64;
                if p > last {
                    last = p;
                    pb.set_position(p);
                    pb.set_message(format!("{tt:.1}"));
                }
            }
        })
        .map_err(|e| e.to_string())?;
        if let Some(pb) = pb {
            pb.finish_and_clear();
        }
        if let Some(s) = &tr.stats {
            eprintln!(
                "fast Taylor: {} steps, h = {}, mean degree {:.1}",
                s.steps, s.h, s.mean_degree
            );
        }
        (tr.t, tr.x)
    };
    finish(&a, &t, &x, None)
}

/// `I,J` (1-based agents) as 0-based indices.
fn parse_pair(spec: &str, n: usize) -> Result<(usize, usize), String> {
    let bad = || format!("--phase '{spec}': expected I,J with agents 1..={n}");
    let (a, b) = spec.split_once(',').ok_or_else(bad)?;
    let i: usize = a.trim().parse().map_err(|_| bad())?;
    let j: usize = b.trim().parse().map_err(|_| bad())?;
    if i == 0 || j == 0 || i > n || j > n {
        return Err(bad());
    }
    Ok((i - 1, j - 1))
}

fn finish(
    a: &SimulateArgs,
    t: &[f64],
    x: &[Vec<f64>],
    bounds: Option<&[Vec<(f64, f64)>]>,
) -> Result<i32, String> {
    let write = |w: &mut dyn Write| hopfcert::simulate::output::write_csv(w, t, x, bounds);
    match &a.output {
        Some(p) => {
            let mut f = std::io::BufWriter::new(
                std::fs::File::create(p)
                    .map_err(|e| format!("cannot write {}: {e}", p.display()))?,
            );
            write(&mut f)
                .and_then(|_| f.flush())
                .map_err(|e| format!("cannot write {}: {e}", p.display()))?;
        }
        None => {
            let out = std::io::stdout();
            let mut lock = std::io::BufWriter::new(out.lock());
            if let Err(e) = write(&mut lock).and_then(|_| lock.flush()) {
                if e.kind() != std::io::ErrorKind::BrokenPipe {
                    return Err(format!("cannot write to standard output: {e}"));
                }
            }
        }
    }
    if let Some(p) = &a.plot {
        let widths: Option<Vec<f64>> = bounds.map(|b| {
            b.iter()
                .map(|r| r.iter().map(|&(l, h)| h - l).fold(0.0, f64::max))
                .collect()
        });
        let title = format!("alpha = {}", a.alpha);
        match &a.phase {
            Some(spec) => {
                let n = x.first().map_or(0, |r| r.len());
                let (i, j) = parse_pair(spec, n)?;
                hopfcert::simulate::plot::plot_phase(p, &title, x, i, j)?;
            }
            None => {
                hopfcert::simulate::plot::plot_trajectories(p, &title, t, x, widths.as_deref())?
            }
        }
    }
    Ok(EXIT_OK)
}

/// `hopfcert experiment branches`: returns the exit code.
pub fn branches(args: BranchesArgs) -> i32 {
    match branches_inner(args) {
        Ok(code) => code,
        Err(msg) => bad_input(msg),
    }
}

fn branches_inner(a: BranchesArgs) -> Result<i32, String> {
    use hopfcert::workflow::experiment::{group_closure, run_branches, BranchSettings, Pattern};
    let m = model::load_or_default(a.model.as_deref()).map_err(|e| e.to_string())?;
    m.component(&a.component).map_err(|e| e.to_string())?;
    let sys = System::from_model(&m).map_err(|e| e.to_string())?;
    let is_uav_v2 = a.component == "V2" && is_uav(&sys);
    // first critical point of the embedded model's V2 (seed-errata "Holds", reproduced digits)
    // first critical point: the embedded model's V2 from the seed-errata "Holds" digits, any
    // other component certified here (only when --alpha or --beta is left out)
    let (alpha_c, beta_c) = if is_uav_v2 {
        (Some(6.0109295), Some(UAV_V2_BETA))
    } else if a.alpha.is_none() || a.beta.is_none() {
        let (a0, b0) = first_critical(&m, &a.component)?;
        (Some(a0), Some(b0))
    } else {
        (None, None)
    };
    let alpha_text = match (&a.alpha, alpha_c) {
        (Some(s), _) => s.clone(),
        (None, _) if is_uav_v2 => "6.2".to_string(),
        (None, Some(a0)) => format!("{}", a0 * (1.0 + ALPHA_ABOVE)),
        (None, None) => return Err("--alpha is required".into()),
    };
    let alpha = parse_konst("alpha", &alpha_text)?;
    let beta0 = match (&a.beta, beta_c) {
        (Some(s), _) => parse_f64("beta", s)?,
        (None, Some(b)) => b,
        (None, None) => return Err("--beta is required".into()),
    };
    let patterns: Vec<Pattern> = if !a.patterns.is_empty() {
        a.patterns
            .iter()
            .map(|p| Pattern::parse(p, sys.n))
            .collect::<Result<_, _>>()
            .map_err(|e| e.to_string())?
    } else {
        // the degree stage's patterns at the first critical point (fold 1, t = −m_j)
        component_patterns(&m, &sys, &a.component, &alpha_text)?
    };
    let group = match &m.network {
        Some(net) => group_closure(&net.generators, net.agents),
        None => vec![(0..sys.n).collect()],
    };
    let noise = parse_f64("noise", &a.noise)?;
    let kick = parse_f64("kick", &a.kick)?;
    let t_end = parse_f64("t-end", &a.t_end)?;
    let window = parse_f64("window", &a.window)?;
    if !(noise >= 0.0 && kick > 0.0 && t_end > 0.0 && window > 0.0 && window <= t_end) {
        return Err(
            "need --noise >= 0, --kick > 0, --t-end > 0 and 0 < --window <= --t-end".into(),
        );
    }
    let settings = BranchSettings {
        alpha,
        beta0,
        kick,
        noise,
        seeds: (1..=a.seeds.max(1)).collect(),
        t_end,
        window,
        step: (sys.tau_max() / 8.0).min(0.125),
        order: 12,
    };
    let runs = run_branches(&sys, &patterns, &group, &settings).map_err(|e| e.to_string())?;
    let period0 = 2.0 * std::f64::consts::PI / beta0;
    if a.json {
        let doc = serde_json::json!({
            "model": m.name, "component": a.component, "alpha": alpha.mid, "beta0": beta0,
            "period_reference": period0, "noise": noise, "kick": kick, "t_end": t_end,
            "patterns": patterns, "group_order": group.len(), "runs": runs,
            "certified": false,
        });
        println!(
            "{}",
            serde_json::to_string_pretty(&doc).map_err(|e| e.to_string())?
        );
        return Ok(EXIT_OK);
    }
    println!(
        "model: {}; component {}; alpha = {}; beta0 = {beta0} (2pi/beta0 = {period0:.6})",
        m.name, a.component, alpha.mid
    );
    if let Some(c) = alpha_c {
        println!(
            "critical alpha ≈ {c} (alpha/critical = {:.4})",
            alpha.mid / c
        );
    }
    for p in &patterns {
        if !p.orbit_type.is_empty() {
            println!("pattern {}: orbit type {}", p.name, p.orbit_type);
        }
    }
    println!("starts: kick {kick} along each pattern, uniform noise {noise} per agent; t in [0, {t_end}], windows of {window}; floating point, not certified");
    println!(
        "{:<12} {:>4}  {:<12} {:>10} {:>9} {:>8} {:>9}  {:<14} phases (deg, agents 1..n)",
        "start",
        "seed",
        "settles on",
        "similarity",
        "period",
        "ratio",
        "amplitude",
        "start left at"
    );
    let mut tally: std::collections::BTreeMap<String, usize> = Default::default();
    for r in &runs {
        let left = r
            .windows
            .iter()
            .find(|w| w.1 != r.start)
            .map_or("never".to_string(), |w| format!("t ≈ {}", w.0));
        let ph: Vec<String> = r
            .last
            .phase_deg
            .iter()
            .map(|p| {
                if p.is_nan() {
                    "-".into()
                } else {
                    format!("{p:.0}")
                }
            })
            .collect();
        println!(
            "{:<12} {:>4}  {:<12} {:>10.4} {:>9.5} {:>8.4} {:>9.4}  {:<14} {}",
            r.start,
            r.seed,
            r.last.pattern,
            r.last.similarity,
            r.last.period,
            r.period_ratio,
            r.last.amplitude,
            left,
            ph.join(" ")
        );
        *tally.entry(r.last.pattern.clone()).or_default() += 1;
    }
    let t: Vec<String> = tally
        .iter()
        .map(|(k, v)| format!("{k} {v}/{}", runs.len()))
        .collect();
    println!("settled: {}", t.join(", "));
    Ok(EXIT_OK)
}
