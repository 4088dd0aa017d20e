//! `hopfcert simulate`: integrate a model's delay system, write CSV and plots.

use super::*;
use crate::model;
use crate::simulate::system::konst_of;
use crate::simulate::taylor::{default_step, sample_with, FastOptions, Grid};
use crate::simulate::{History, Konst, System};
use std::io::{IsTerminal, Write};

/// Parses a number given on the command line into an enclosing [`Konst`].
pub fn parse_konst(what: &str, s: &str) -> Result<Konst, String> {
    let q = model::number::parse_exact(s).map_err(|e| format!("--{what} '{s}': {e}"))?;
    Ok(konst_of(&q))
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

/// The system, the history and the options shared by `simulate` and `experiment`.
pub fn load_system(path: Option<&std::path::Path>) -> Result<System, String> {
    let m = model::load_or_default(path).map_err(|e| e.to_string())?;
    System::from_model(&m).map_err(|e| e.to_string())
}

/// The history from `--history` (default `const:0`) and `--perturb`.
pub fn build_history(sys: &System, history: Option<&str>, perturb: Option<&str>) -> Result<History, String> {
    let mut h = match history {
        Some(s) => History::parse(s, sys.n).map_err(|e| e.to_string())?,
        None => History::constant(vec![0.0; sys.n]),
    };
    if let Some(p) = perturb {
        h.perturb(p).map_err(|e| e.to_string())?;
    }
    Ok(h)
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
    let sys = load_system(a.model.as_deref())?;
    let alpha = parse_konst("alpha", &a.alpha)?;
    let t_end = parse_f64("t-end", &a.t_end)?;
    if !(t_end > 0.0) {
        return Err(format!("--t-end {t_end} must be positive"));
    }
    let hist = build_history(&sys, a.history.as_deref(), a.perturb.as_deref())?;
    let dde = sys.dde(alpha).map_err(|e| e.to_string())?;
    let step = a.step.as_deref().map(|s| parse_f64("step", s)).transpose()?;
    let tol = a.tol.as_deref().map(|s| parse_f64("tol", s)).transpose()?;
    if let Some(t) = tol {
        if !(t > 0.0) {
            return Err(format!("--tol {t} must be positive"));
        }
    }
    let dt = match a.dt.as_deref() {
        Some(s) => parse_f64("dt", s)?,
        None => (t_end / 1000.0).max(1e-3),
    };
    if !(dt > 0.0) {
        return Err(format!("--dt {dt} must be positive"));
    }
    if hist.constant.iter().all(|&c| c == 0.0) && hist.modes.is_empty() {
        eprintln!("hopfcert: note: the history is the consensus x = 0, an equilibrium; use --history or --perturb to leave it");
    }
    let (t, x, bounds) = if a.verified {
        let opts = crate::simulate::verified::VerifiedOptions {
            order: 8,
            step: step.unwrap_or(sys.tau_max() / 64.0),
            ..Default::default()
        };
        let run = crate::simulate::verified::enclose(&dde, &hist, t_end, dt, &opts).map_err(|e| e.to_string())?;
        eprintln!(
            "verified: {} steps, h = {}, order {}, max enclosure width {:e}",
            run.steps, run.h, run.order, run.max_width
        );
        let mid: Vec<Vec<f64>> = run.bounds.iter().map(|r| r.iter().map(|&(l, h)| 0.5 * (l + h)).collect()).collect();
        (run.t, mid, Some(run.bounds))
    } else {
        let opts = FastOptions { order: 16, step, tol: tol.or(Some(1e-13)) };
        let h = Grid::new(&dde.delays, step.unwrap_or_else(|| default_step(&dde))).map_err(|e| e.to_string())?.h;
        let pb = if t_end / h > 20_000.0 { progress_bar(t_end) } else { None };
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
            eprintln!("fast Taylor: {} steps, h = {}, mean degree {:.1}", s.steps, s.h, s.mean_degree);
        }
        (tr.t, tr.x, None)
    };
    let write = |w: &mut dyn Write| crate::simulate::output::write_csv(w, &t, &x, bounds.as_deref());
    match &a.output {
        Some(p) => {
            let mut f = std::io::BufWriter::new(
                std::fs::File::create(p).map_err(|e| format!("cannot write {}: {e}", p.display()))?,
            );
            write(&mut f).and_then(|_| f.flush()).map_err(|e| format!("cannot write {}: {e}", p.display()))?;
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
        let widths: Option<Vec<f64>> =
            bounds.as_ref().map(|b| b.iter().map(|r| r.iter().map(|&(l, h)| h - l).fold(0.0, f64::max)).collect());
        let title = format!("alpha = {}", a.alpha);
        crate::simulate::plot::plot_trajectories(p, &title, &t, &x, widths.as_deref())?;
    }
    Ok(EXIT_OK)
}
