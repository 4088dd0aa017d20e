//! Adaptive Runge–Kutta path: Dormand–Prince 5(4) with its own continuous extension (a quartic
//! dense output of order 4, not a cubic Hermite interpolant) for the delayed values, step-size
//! control on the embedded error, steps ending at every breaking point, and the memory
//! integrals carried as extra states m' = x − x(t − w) initialised with the history's integral.
//! An independent method to cross-check the Taylor paths, and usable for any positive delays.
//! Floating point: no enclosure is claimed.

use super::adaptive::{breakpoints, Past, Stored};
use super::history::History;
use super::series::{Node, StepInputs, Tape};
use super::system::Dde;
use super::taylor::{RunStats, StepJet};
use super::SimError;
use std::collections::VecDeque;

/// Options of the Runge–Kutta path.
#[derive(Clone, Debug)]
pub struct RkOptions {
    pub rtol: f64,
    pub atol: f64,
    /// Largest step (None: the shortest delay).
    pub h_max: Option<f64>,
}

impl Default for RkOptions {
    fn default() -> Self {
        RkOptions {
            rtol: 1e-10,
            atol: 1e-12,
            h_max: None,
        }
    }
}

const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// 5th-order weights minus the embedded 4th-order ones.
const E: [f64; 7] = [
    35.0 / 384.0 - 5179.0 / 57600.0,
    0.0,
    500.0 / 1113.0 - 7571.0 / 16695.0,
    125.0 / 192.0 - 393.0 / 640.0,
    -2187.0 / 6784.0 + 92097.0 / 339200.0,
    11.0 / 84.0 - 187.0 / 2100.0,
    -1.0 / 40.0,
];
/// Dense-output weights of the continuous extension (Hairer–Nørsett–Wanner).
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

struct Inputs<'a> {
    /// (value, derivative) of each delayed state
    delayed: &'a [Vec<[f64; 2]>],
    mem: &'a [Vec<f64>],
    window_delay: &'a [usize],
}

impl StepInputs<f64> for Inputs<'_> {
    fn delayed(&self, i: usize, d: usize, k: usize) -> f64 {
        self.delayed[d][i][k.min(1)]
    }
    fn memory0(&self, i: usize, w: usize) -> f64 {
        self.mem[w][i]
    }
    fn window_delay(&self, w: usize) -> usize {
        self.window_delay[w]
    }
    fn h(&self) -> f64 {
        1.0
    }
}

fn value_deriv(past: &Past, i: usize, s: f64) -> [f64; 2] {
    if s <= 0.0 || past.steps.is_empty() {
        let c = past.hist.jet(i, s.min(0.0), 1.0, 1);
        return [c[0], c[1]];
    }
    let st = &past.steps[past.find(s)];
    let th = ((s - st.t0) / st.h).clamp(0.0, 1.0);
    let c = &st.c[i];
    let (mut v, mut dv) = (0.0, 0.0);
    for k in (0..c.len()).rev() {
        dv = dv * th + v;
        v = v * th + c[k];
    }
    [v, dv / st.h]
}

/// Integrates `dde` (any positive delays) with Dormand–Prince 5(4), reporting each accepted
/// step as its quartic dense-output polynomial.
pub fn integrate_rk(
    dde: &Dde,
    hist: &History,
    t_end: f64,
    opts: &RkOptions,
    observer: &mut dyn FnMut(&StepJet) -> bool,
) -> Result<RunStats, SimError> {
    let n = dde.n;
    hist.check_agents(n)?;
    if !(t_end >= 0.0 && t_end.is_finite())
        || opts.rtol.is_nan()
        || opts.rtol <= 0.0
        || opts.atol.is_nan()
        || opts.atol < 0.0
    {
        return Err(SimError::BadOption(
            "RK path: t-end >= 0, rtol > 0, atol >= 0 needed".into(),
        ));
    }
    let delays: Vec<f64> = dde.delays.iter().map(|d| d.mid).collect();
    let windows: Vec<f64> = dde.windows.iter().map(|w| w.mid).collect();
    let dmin = delays.iter().cloned().fold(f64::INFINITY, f64::min);
    let dmax = delays.iter().cloned().fold(0.0, f64::max);
    let neutral = dde.expr.nodes.iter().any(|nd| matches!(nd, Node::Deriv(_)));
    let bps = if delays.is_empty() {
        vec![]
    } else {
        breakpoints(&delays, t_end, if neutral { usize::MAX } else { 8 })
    };
    let h_cap = opts.h_max.unwrap_or(f64::INFINITY).min(dmin);
    let nw = windows.len();
    let dim = n + nw * n;
    let mut steps: VecDeque<Stored> = VecDeque::new();
    let mut tape = Tape::<f64>::new(&dde.expr, 1);
    let mut xs = vec![vec![0.0; 2]; n];
    let mut dl = vec![vec![[0.0; 2]; n]; delays.len()];
    let mut memv = vec![vec![0.0; n]; nw];
    // state y = (x, m_0, m_1, …)
    let mut y: Vec<f64> = (0..n).map(|i| hist.value(i, 0.0)).collect();
    {
        let past = Past {
            hist,
            steps: &steps,
        };
        for &w in &windows {
            for i in 0..n {
                y.push(past.integral(i, -w, 0.0));
            }
        }
    }
    let mut rhs = |t: f64, y: &[f64], steps: &VecDeque<Stored>, out: &mut [f64]| {
        let past = Past { hist, steps };
        for (dd, &tau) in dl.iter_mut().zip(&delays) {
            for (i, v) in dd.iter_mut().enumerate() {
                *v = value_deriv(&past, i, t - tau);
            }
        }
        for (w, mw) in memv.iter_mut().enumerate() {
            mw.copy_from_slice(&y[n + w * n..n + (w + 1) * n]);
        }
        for (xi, yi) in xs.iter_mut().zip(y) {
            xi[0] = *yi;
        }
        let inp = Inputs {
            delayed: &dl,
            mem: &memv,
            window_delay: &dde.window_delay,
        };
        tape.step(&dde.expr, &dde.rhs, &mut xs, &inp);
        for i in 0..n {
            out[i] = xs[i][1];
        }
        for w in 0..nw {
            let d = dde.window_delay[w];
            for i in 0..n {
                out[n + w * n + i] = y[i] - dl[d][i][0];
            }
        }
    };
    let mut k = vec![vec![0.0; dim]; 7];
    let mut t = 0.0f64;
    rhs(t, &y, &steps, &mut k[0]);
    let mut h = {
        let f = k[0].iter().map(|v| v.abs()).fold(0.0, f64::max);
        (0.01 * (1.0 + y.iter().map(|v| v.abs()).fold(0.0, f64::max)) / f.max(1e-12))
            .min(h_cap)
            .min(0.1)
    };
    let mut bi = 0usize;
    let mut accepted = 0usize;
    let mut ytmp = vec![0.0; dim];
    let mut y5 = vec![0.0; dim];
    let mut guard = 0usize;
    while t < t_end * (1.0 - 1e-14) {
        guard += 1;
        if guard > 50_000_000 {
            return Err(SimError::Failed("RK path: too many steps".into()));
        }
        while bi < bps.len() && bps[bi] <= t * (1.0 + 1e-13) + 1e-300 {
            bi += 1;
        }
        let t_bp = bps.get(bi).cloned().unwrap_or(f64::INFINITY).min(t_end);
        let hh = h.min(h_cap).min(t_bp - t);
        for s in 1..7 {
            for j in 0..dim {
                let mut acc = y[j];
                for (q, aq) in A[s].iter().enumerate().take(s) {
                    acc += hh * aq * k[q][j];
                }
                ytmp[j] = acc;
            }
            let (head, tail) = k.split_at_mut(s);
            let _ = head;
            rhs(t + C[s] * hh, &ytmp, &steps, &mut tail[0]);
            if s == 6 {
                y5.copy_from_slice(&ytmp);
            }
        }
        // error estimate
        let mut err = 0.0;
        for j in 0..dim {
            let mut e = 0.0;
            for (q, eq) in E.iter().enumerate() {
                e += eq * k[q][j];
            }
            let sc = opts.atol + opts.rtol * y[j].abs().max(y5[j].abs());
            err += (hh * e / sc).powi(2);
        }
        let err = (err / dim as f64).sqrt();
        if !err.is_finite() {
            return Err(SimError::Failed(format!("the RK path failed at t = {t}")));
        }
        let fac = (0.9 * err.max(1e-10).powf(-0.2)).clamp(0.2, 5.0);
        if err <= 1.0 {
            // dense output: y(θ) = p0 + p1 θ + p2 θ² + p3 θ³ + p4 θ⁴ for the agents
            let mut c = vec![vec![0.0; 5]; n];
            for i in 0..n {
                let ydiff = y5[i] - y[i];
                let bspl = hh * k[0][i] - ydiff;
                let r4 = ydiff - hh * k[6][i] - bspl;
                let mut r5 = 0.0;
                for (q, dq) in D.iter().enumerate() {
                    r5 += dq * k[q][i];
                }
                let r5 = hh * r5;
                c[i] = vec![y[i], ydiff + bspl, r4 + r5 - bspl, -r4 - 2.0 * r5, r5];
            }
            let t1 = if (t_bp - (t + hh)).abs() <= 1e-12 * (1.0 + t.abs()) {
                t_bp
            } else {
                t + hh
            };
            steps.push_back(Stored {
                t0: t,
                h: t1 - t,
                c,
            });
            {
                let st = steps.back().unwrap();
                if !observer(&StepJet {
                    index: accepted,
                    t0: t,
                    h: st.h,
                    coeffs: &st.c,
                }) {
                    return Ok(RunStats {
                        steps: accepted + 1,
                        h: hh,
                        order: 5,
                        mean_degree: 4.0,
                    });
                }
            }
            y.copy_from_slice(&y5);
            let k6 = k[6].clone();
            k[0].copy_from_slice(&k6);
            t = t1;
            accepted += 1;
            while steps.len() > 2 && steps[1].t0 + steps[1].h < t - dmax - hh {
                steps.pop_front();
            }
            // after a breaking point the derivative may jump: re-evaluate instead of FSAL
            if t == t_bp {
                rhs(t, &y, &steps, &mut k[0]);
            }
            h = hh * fac;
        } else {
            h = hh * fac.min(1.0);
        }
    }
    Ok(RunStats {
        steps: accepted,
        h,
        order: 5,
        mean_degree: 4.0,
    })
}
