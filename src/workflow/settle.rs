//! When has a run of `experiment branches` settled? A verdict from the measurements of its
//! last windows: settled on a pattern, settled on an oscillation that is none of the patterns,
//! decaying back to the consensus, or not settled — with the reason and, when the trend allows
//! an estimate, the run length that would settle it. Heuristic, floating point: a verdict
//! describes the windows measured, it is not a proof about the attractor.

use serde::Serialize;

/// The measurements of one window of a run.
#[derive(Clone, Debug, Serialize)]
pub struct WindowMeasure {
    /// The window's end time.
    pub end: f64,
    /// The best-matching pattern and its similarity (best over the pattern's orbit).
    pub pattern: String,
    pub similarity: f64,
    /// Largest |x_i| over the window.
    pub amplitude: f64,
    /// Mean period of upward zero crossings of the largest agent; `None` when the window holds
    /// fewer than three crossings (the period cannot be measured there).
    pub period: Option<f64>,
}

/// What a run's last windows show.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "verdict", rename_all = "snake_case")]
pub enum Verdict {
    /// The last [`WINDOWS`] windows show the same pattern (similarity ≥ [`MATCH`]), a steady
    /// amplitude and period, and no growing departure from the pattern.
    Settled { pattern: String },
    /// A steady oscillation that matches none of the patterns (best similarity below
    /// [`MISMATCH`]): the solution has left the component's patterns.
    OtherOscillation { best: String, similarity: f64 },
    /// The amplitude falls geometrically towards 0: amplitude ∝ e^{−rate·t}.
    DecaysToConsensus { rate: f64 },
    /// None of the above; `t_end_needed` estimates the run length that would settle it, from
    /// the trend of the last windows, when the trend allows an estimate.
    NotSettled {
        reason: String,
        t_end_needed: Option<f64>,
    },
}

impl Verdict {
    /// A short label for tables and tallies.
    pub fn label(&self) -> String {
        match self {
            Verdict::Settled { pattern } => pattern.clone(),
            Verdict::OtherOscillation { .. } => "no pattern".into(),
            Verdict::DecaysToConsensus { .. } => "decays to consensus".into(),
            Verdict::NotSettled { .. } => "not settled".into(),
        }
    }
}

/// How many trailing windows the verdict reads.
pub const WINDOWS: usize = 3;
/// Largest relative change of the amplitude (and of the period) per window of a steady state.
pub const STEADY: f64 = 1e-3;
/// Similarity from which a window matches a pattern.
pub const MATCH: f64 = 0.99;
/// Similarity below which a window matches no pattern.
pub const MISMATCH: f64 = 0.9;

fn not_settled(reason: String, t_end_needed: Option<f64>) -> Verdict {
    Verdict::NotSettled {
        reason,
        t_end_needed,
    }
}

/// The verdict on a run whose windows of length `window` are `w` (in time order, the last
/// ending at the run's end). Reads the last [`WINDOWS`] windows: the amplitude trend first
/// (decay to 0, growth, convergence to a new level), then the period, then the pattern.
pub fn verdict(w: &[WindowMeasure], window: f64) -> Verdict {
    if w.len() < WINDOWS {
        return not_settled(
            format!(
                "only {} window(s) of {window:.3}; the verdict needs {WINDOWS}",
                w.len()
            ),
            Some(WINDOWS as f64 * window),
        );
    }
    let last = &w[w.len() - WINDOWS..];
    let t_end = last[WINDOWS - 1].end;
    if let Some(v) = amplitude_verdict(w, last, window, t_end) {
        return v;
    }
    if let Some(v) = period_verdict(last, window, t_end) {
        return v;
    }
    pattern_verdict(last, window, t_end)
}

/// Decay, growth or a still-moving amplitude; `None` when the amplitude is steady (changes
/// by at most [`STEADY`] per window and does not fall geometrically towards 0).
fn amplitude_verdict(
    all: &[WindowMeasure],
    last: &[WindowMeasure],
    window: f64,
    t_end: f64,
) -> Option<Verdict> {
    let peak = all.iter().map(|m| m.amplitude).fold(0.0, f64::max);
    let (a1, a2, a3) = (last[0].amplitude, last[1].amplitude, last[2].amplitude);
    let rate = |x: f64, y: f64| (x / y).ln() / window;
    if a3 <= 1e-6 * peak || a3 < f64::MIN_POSITIVE {
        return Some(Verdict::DecaysToConsensus {
            rate: if a3 > 0.0 && a2 > 0.0 {
                rate(a2, a3)
            } else {
                f64::INFINITY
            },
        });
    }
    let (d1, d2) = (a2 - a1, a3 - a2);
    let steady = d1.abs().max(d2.abs()) <= STEADY * a3;
    // Aitken's extrapolation of the amplitude's limit from increments shrinking by q
    let q = d2 / d1;
    let limit = (q < 1.0).then(|| a3 + d2 * q / (1.0 - q));
    if d1 < 0.0 && d2 < 0.0 {
        match limit {
            // geometric: the increments shrink like the amplitude itself, towards 0
            Some(l) if l <= 0.1 * a3 => {
                return Some(Verdict::DecaysToConsensus { rate: rate(a2, a3) })
            }
            _ if steady => return None,
            Some(l) => {
                return Some(not_settled(
                    format!("amplitude still falling ({a3:.4e}, towards ≈ {l:.4e})"),
                    windows_to_steady(-d2, l, q).map(|k| t_end + k * window),
                ))
            }
            None => {
                return Some(not_settled(
                    format!(
                        "amplitude still falling (×{:.4} per window of {window:.3})",
                        a3 / a2
                    ),
                    None,
                ))
            }
        }
    }
    if steady {
        return None;
    }
    if d1 > 0.0 && d2 > 0.0 {
        let needed = limit.and_then(|l| windows_to_steady(d2, l, q).map(|k| t_end + k * window));
        let towards = limit.map_or(String::new(), |l| format!(", towards ≈ {l:.4e}"));
        return Some(not_settled(
            format!(
                "amplitude still growing (×{:.4} per window of {window:.3}{towards})",
                a3 / a2
            ),
            needed,
        ));
    }
    Some(not_settled(
        format!(
            "amplitude still changing (×{:.4}, ×{:.4} over the last windows)",
            a2 / a1,
            a3 / a2
        ),
        None,
    ))
}

/// Windows until the per-window change `d` (shrinking by `q` < 1 per window) falls below
/// [`STEADY`]·`level`, plus the [`WINDOWS`] the verdict reads.
fn windows_to_steady(d: f64, level: f64, q: f64) -> Option<f64> {
    if !(q > 0.0 && q < 1.0 && d > 0.0 && level > 0.0) {
        return None;
    }
    let k = ((STEADY * level / d).ln() / q.ln()).max(0.0).ceil();
    Some(k + WINDOWS as f64)
}

/// An unmeasurable or drifting period; `None` when the period is steady.
fn period_verdict(last: &[WindowMeasure], window: f64, t_end: f64) -> Option<Verdict> {
    let p: Option<Vec<f64>> = last.iter().map(|m| m.period).collect();
    let Some(p) = p else {
        return Some(not_settled(
            format!("period not measurable: fewer than 3 upward zero crossings in a window of {window:.3} (give a longer --window)"),
            None,
        ));
    };
    let spread = p.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
        - p.iter().cloned().fold(f64::INFINITY, f64::min);
    if spread > STEADY * p[WINDOWS - 1] {
        return Some(not_settled(
            format!(
                "period still changing ({:.5} .. {:.5} over the last windows)",
                p[0],
                p[WINDOWS - 1]
            ),
            Some(2.0 * t_end),
        ));
    }
    None
}

/// Steady amplitude and period: which pattern, and is the solution leaving it?
fn pattern_verdict(last: &[WindowMeasure], window: f64, t_end: f64) -> Verdict {
    let end = &last[WINDOWS - 1];
    if last.iter().all(|m| m.similarity < MISMATCH) {
        return Verdict::OtherOscillation {
            best: end.pattern.clone(),
            similarity: end.similarity,
        };
    }
    let same = last.iter().all(|m| m.pattern == end.pattern);
    if !same || last.iter().any(|m| m.similarity < MATCH) {
        let seq: Vec<String> = last
            .iter()
            .map(|m| format!("{} {:.3}", m.pattern, m.similarity))
            .collect();
        return not_settled(
            format!("pattern still changing ({})", seq.join(" → ")),
            Some(2.0 * t_end),
        );
    }
    // 1 − similarity growing geometrically: the solution is leaving an unstable pattern
    let d: Vec<f64> = last.iter().map(|m| 1.0 - m.similarity).collect();
    let g = d[2] / d[1];
    if d[2] > 1e-6 && d[1] > d[0] && g > 1.5 {
        let k = ((1.0 - MATCH) / d[2]).ln() / g.ln();
        return not_settled(
            format!(
                "leaving {} (1 − similarity {:.1e}, ×{g:.2} per window)",
                end.pattern, d[2]
            ),
            Some(t_end + (k.ceil() + 2.0 * WINDOWS as f64) * window),
        );
    }
    Verdict::Settled {
        pattern: end.pattern.clone(),
    }
}
