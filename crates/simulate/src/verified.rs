//! Verified mode: interval Taylor steps on the delay-aligned grid with a rigorous remainder.
//!
//! Each step k stores x(t_k + σh) ∈ Σ_{j≤N} c_j σ^j + R σ^{N+1} (σ ∈ [0, 1]) with the c_j affine
//! forms ([`Aff`]) and R an interval enclosing the scaled coefficient x^{(N+1)}(ξ)h^{N+1}/(N+1)!
//! over the step. A step:
//! 1. point coefficients c_j at t_k from the same recurrences as fast mode ([`Tape`]) on affine
//!    forms, the delayed inputs being the stored coefficients of step k − p_d (exact alignment);
//! 2. a rough enclosure Y of x on the step by the Picard test Y ⊇ x(t_k) + [0, h] F(Y, …), where
//!    F reads the delayed solution's range and the memory's range over the step;
//! 3. R = coefficient N + 1 of the recurrences run on Y with the delayed jets' enclosures at any
//!    point of the delayed step (Taylor's theorem for each derivative, remainders included);
//! 4. x(t_{k+1}) ∈ Σ c_j + R, with its private error and R moved into one new shared noise symbol
//!    per agent (first-order Taylor models: the linearised negative feedback then contracts the
//!    past errors instead of wrapping them). Memory integrals are exact segment integrals of the
//!    stored enclosures. The pool of live symbols is bounded: the least significant are folded
//!    into private errors.
//!
//! The degree N varies by step (CAPD 2023's use of smoothing): a retarded DDE's solution gains
//! one derivative per delay, so when the delayed steps carry degree N_d (coefficients as affine
//! forms, remainder enclosed) the step's exact coefficients are known up to N_d + 1 and its
//! remainder of order N_d + 2 reads the delayed remainders. Coefficients above a stored degree
//! are never guessed: they are the whole line ([`Aff::unknown`]), so a system that needs them
//! (a neutral term) produces an unbounded coefficient and the degree stops rising. Within that
//! bound the degree follows the truncation error: raised while the remainder's width exceeds
//! 1e-6 of the enclosure's width, lowered (never below the history's) while it is under 1e-9.

use super::affine::Aff;
use super::histfn::{Expr, ExprJet};
use super::history::History;
use super::series::{Coeff, StepInputs, Tape};
use super::system::Dde;
use super::taylor::output_times;
use super::SimError;
use inari::Interval;
use std::collections::HashMap;

/// Options of the verified integrator.
#[derive(Clone, Debug)]
pub struct VerifiedOptions {
    /// Degree N of the history's polynomials (the remainder is of order N + 1) and the least
    /// degree of every step.
    pub order: usize,
    /// Largest degree a step may grow to. A retarded system smooths its solution: a step whose
    /// delayed steps carry degree N_d (and their remainders) has its exact Taylor coefficients
    /// up to N_d + 1, so the degree may rise by one per delay up to `max_order` (as in CAPD's
    /// 2023 DDE algorithm), while the truncation error is a visible part of the width.
    /// `max_order <= order` keeps the degree fixed; neutral terms (x′ of a delayed state) stop
    /// the growth by themselves.
    pub max_order: usize,
    /// The step h; it must divide every delay exactly in double precision.
    pub step: f64,
    /// Largest number of live noise symbols.
    pub pool: usize,
}

impl Default for VerifiedOptions {
    fn default() -> Self {
        VerifiedOptions {
            order: 8,
            max_order: 16,
            step: 1.0 / 64.0,
            pool: 0,
        }
    }
}

/// The result of a verified run: `bounds[row][i]` contains `x_i(t[row])`.
#[derive(Clone, Debug)]
pub struct VerifiedRun {
    pub t: Vec<f64>,
    pub bounds: Vec<Vec<(f64, f64)>>,
    pub steps: usize,
    pub h: f64,
    pub order: usize,
    /// The highest degree a step reached (see [`VerifiedOptions::max_order`]).
    pub max_degree: usize,
    /// The largest width of the enclosure of x(t_k) over all grid points.
    pub max_width: f64,
    /// (t_k, max_i width of x_i(t_k)) for every step end.
    pub step_widths: Vec<(f64, f64)>,
}

/// The largest power of two h ≤ min(shortest delay/32, time scale/4) that divides every delay
/// exactly in double precision, if any.
pub fn default_step(dde: &Dde) -> Option<f64> {
    let dmin = dde
        .delays
        .iter()
        .map(|d| d.mid)
        .fold(f64::INFINITY, f64::min);
    if !dmin.is_finite() {
        return Some(1.0 / 64.0);
    }
    let target = (dmin / 32.0).min(super::taylor::default_step(dde) / 4.0);
    let mut e = target.log2().floor() as i32;
    for _ in 0..20 {
        let h = 2f64.powi(e);
        let ok = dde.delays.iter().all(|d| {
            let p = (d.mid / h).round();
            d.lo == d.hi && p >= 1.0 && pt(p) * pt(h) == pt(d.mid)
        });
        if ok {
            return Some(h);
        }
        e -= 1;
    }
    None
}

fn pt(x: f64) -> Interval {
    Interval::try_from((x, x)).unwrap_or(Interval::ENTIRE)
}

fn unit() -> Interval {
    Interval::try_from((0.0, 1.0)).unwrap()
}

#[derive(Clone)]
struct Slot {
    coef: Vec<Vec<Aff>>,
    rem: Vec<Interval>,
    integ: Vec<Aff>,
}

/// Where a step reads the delayed solution's Taylor coefficients.
enum Delayed<'a> {
    /// At the start of the delayed step: its stored coefficients (step k − p_d is
    /// `ring[slots[d]]`).
    Point {
        ring: &'a [Slot],
        slots: &'a [usize],
    },
    /// At an arbitrary point of the delayed step: `e[d][i][j]` encloses coefficient j there.
    Range(&'a [Vec<Vec<Aff>>]),
}

struct Inputs<'a> {
    delayed: Delayed<'a>,
    mem: &'a [Vec<Aff>],
    window_delay: &'a [usize],
    h: f64,
}

impl StepInputs<Aff> for Inputs<'_> {
    fn delayed(&self, i: usize, d: usize, k: usize) -> Aff {
        let c = match &self.delayed {
            Delayed::Point { ring, slots } => &ring[slots[d]].coef[i],
            Delayed::Range(e) => &e[d][i],
        };
        // a coefficient above the stored degree is not known
        c.get(k).cloned().unwrap_or_else(Aff::unknown)
    }
    fn memory0(&self, i: usize, w: usize) -> Aff {
        self.mem[w][i].clone()
    }
    fn window_delay(&self, w: usize) -> usize {
        self.window_delay[w]
    }
    fn h(&self) -> Aff {
        Aff::point(self.h)
    }
}

fn binom(n: usize, k: usize) -> f64 {
    let mut b = 1.0;
    for i in 0..k {
        b = b * (n - i) as f64 / (i + 1) as f64;
    }
    b.round()
}

/// Range over θ ∈ [0, 1] of the scaled j-th Taylor coefficient of a stored step:
/// Σ_{i=j}^{N} C(i, j) c_i θ^{i−j} + C(N+1, j) R θ^{N+1−j}.
fn coef_range(coef: &[Interval], rem: Interval, j: usize) -> Aff {
    let n = coef.len() - 1;
    let th = unit();
    let mut acc = rem * pt(binom(n + 1, j));
    // Horner in θ (interval), from the top; plain intervals: these ranges only feed the
    // rough enclosure and the remainder, whose widths are O(h^{N+1}) anyway
    for i in (j..=n).rev() {
        acc = acc * th + coef[i] * pt(binom(i, j));
    }
    Aff::from_interval(acc)
}

fn horner_aff(coef: &[Aff], rem: Interval, s: Interval) -> Interval {
    let n = coef.len() - 1;
    let sv = Aff::from_interval(s);
    let mut acc = Aff::from_interval(rem);
    acc = acc * sv.clone() + coef[n].clone();
    for i in (0..n).rev() {
        acc = acc * sv.clone() + coef[i].clone();
    }
    acc.range()
}

/// The function part of agent i's history as one expression of the language of
/// [`super::histfn`]: the history's `fn:` part plus its harmonic modes, each mode
/// amp cos(ωt + φ) rewritten as c cos(ω t) + d sin(ω t) with the doubles c = amp·cos φ,
/// d = −amp·sin φ and ω written as exact round-trip decimals (so the interval literals contain
/// them). The verified history is exactly this function (the fast path's cos(ωt + φ) differs
/// from it by rounding errors only). None when the history is a constant.
pub fn agent_functions(hist: &History) -> Result<Vec<Option<(String, Expr)>>, SimError> {
    (0..hist.len())
        .map(|i| {
            let mut text: Vec<String> = vec![];
            if let Some((t, _)) = &hist.func {
                text.push(format!("({t})"));
            }
            for m in &hist.modes {
                let (c, d) = (m.amp[i] * m.phase[i].cos(), -(m.amp[i] * m.phase[i].sin()));
                let w = m.omega;
                text.push(format!("({c:e})*cos(({w:e})*t)+({d:e})*sin(({w:e})*t)"));
            }
            if text.is_empty() {
                return Ok(None);
            }
            let text = text.join("+");
            let e = Expr::parse(&text).map_err(|e| {
                SimError::BadHistory(format!(
                    "agent {i}'s history as a function '{text}' does not parse: {e}"
                ))
            })?;
            Ok(Some((text, e)))
        })
        .collect()
}

/// The stored enclosure of the history on the step [t0, t0 + h]: the constant exactly, plus a
/// function part (`funcs`, from [`agent_functions`]) by [`super::histfn::Expr::enclose_step`]
/// (Lagrange remainder in `rem`), and the step integral h·(Σ c_j/(j+1) + rem/(N+2)), which
/// contains ∫ x over the step.
fn history_slot(
    hist: &History,
    funcs: &[Option<(String, Expr)>],
    t0: f64,
    h: f64,
    order: usize,
) -> Result<Slot, SimError> {
    let n = hist.len();
    let mut coef = vec![];
    let mut rem = vec![];
    let mut integ = vec![];
    for (i, fi) in funcs.iter().enumerate().take(n) {
        let mut c = vec![Aff::zero(); order + 1];
        c[0] = Aff::point(hist.constant[i]);
        let mut r = pt(0.0);
        if let Some((text, f)) = fi {
            let (fc, fr) = f.enclose_step(t0, h, i, n, order).ok_or_else(|| {
                SimError::BadHistory(format!(
                    "the history '{text}' has no finite Taylor enclosure on [{t0}, {}] for agent {i} (a pole or overflow?)",
                    t0 + h
                ))
            })?;
            for (cj, fj) in c.iter_mut().zip(fc) {
                *cj = cj.clone() + Aff::from_interval(fj);
            }
            r = fr;
        }
        let mut s = Aff::from_interval(r / pt((order + 2) as f64));
        for (j, cj) in c.iter().enumerate() {
            s = s + cj.div_int(j as i64 + 1);
        }
        integ.push(s * Aff::point(h));
        coef.push(c);
        rem.push(r);
    }
    Ok(Slot { coef, rem, integ })
}

/// Integrates `dde` from a constant, function or wave/pattern history with rigorous enclosures. Every returned bound
/// contains the exact solution's value at that time (given the enclosed parameters); returns
/// an error when an enclosure cannot be continued (the Picard test fails or blows up).
pub fn enclose(
    dde: &Dde,
    hist: &History,
    t_end: f64,
    dt: f64,
    opts: &VerifiedOptions,
) -> Result<VerifiedRun, SimError> {
    let n = dde.n;
    hist.check_agents(n)?;
    // wave/pattern modes become part of the function history (rigorous literals)
    let funcs = agent_functions(hist)?;
    let order = opts.order;
    if order == 0 || order > 40 {
        return Err(SimError::BadOption(format!(
            "verified Taylor order {order} must be in 1..=40"
        )));
    }
    let top = opts.max_order.max(order);
    if top > 40 {
        return Err(SimError::BadOption(format!(
            "verified maximal Taylor order {top} must be at most 40"
        )));
    }
    let h = opts.step;
    if !(h > 0.0 && h.is_finite()) {
        return Err(SimError::BadOption(format!("step {h} must be positive")));
    }
    let mut lags = vec![];
    for d in &dde.delays {
        if d.lo != d.hi {
            return Err(SimError::BadOption(format!(
                "verified mode needs delays that are exact doubles; {} is not (use a delay such as 1, 0.5, 60)",
                d.mid
            )));
        }
        let p = (d.mid / h).round();
        if p < 1.0 || pt(p) * pt(h) != pt(d.mid) {
            return Err(SimError::BadOption(format!(
                "the step {h} does not divide the delay {} exactly in double precision (choose h = delay/2^k)",
                d.mid
            )));
        }
        lags.push(p as usize);
    }
    if dt.is_nan() || dt <= 0.0 {
        return Err(SimError::BadOption(format!(
            "output spacing dt = {dt} must be positive"
        )));
    }
    let pool = if opts.pool == 0 {
        4 * n * (lags.iter().cloned().max().unwrap_or(1) + 1)
    } else {
        opts.pool
    };
    let pmax = lags.iter().cloned().max().unwrap_or(0);
    let len = pmax + 1;
    let slot = |k: i64| ((k + pmax as i64).rem_euclid(len as i64)) as usize;
    let mut ring = Vec::with_capacity(len);
    for j in 0..len {
        // slot j holds the history step k = j − pmax (slot pmax is overwritten by step 0)
        let k = j as i64 - pmax as i64;
        ring.push(history_slot(
            hist,
            &funcs,
            (k.min(-1)) as f64 * h,
            h,
            order,
        )?);
    }
    let wlags: Vec<usize> = dde.window_delay.iter().map(|&d| lags[d]).collect();
    let mut mem: Vec<Vec<Aff>> = wlags
        .iter()
        .map(|&p| {
            (0..n)
                .map(|i| {
                    let mut s = Aff::zero();
                    for m in 1..=p as i64 {
                        s = s + ring[slot(-m)].integ[i].clone();
                    }
                    s
                })
                .collect()
        })
        .collect();
    let mut x0: Vec<Aff> = (0..n)
        .map(|i| match &funcs[i] {
            None => Ok(Aff::point(hist.constant[i])),
            Some((text, f)) => {
                let z = pt(0.0);
                let v = f.jet(z, pt(1.0), i, n, 0)[0] + pt(hist.constant[i]);
                if v.is_empty() || !v.inf().is_finite() || !v.sup().is_finite() {
                    return Err(SimError::BadHistory(format!(
                        "the history '{text}' has no finite enclosure at t = 0 for agent {i}"
                    )));
                }
                Ok(Aff::from_interval(v))
            }
        })
        .collect::<Result<_, _>>()?;
    let mut next_sym: u32 = 0;
    let mut live: usize = 0;
    let mut point_tape = Tape::<Aff>::new(&dde.expr, top);
    let mut range_tape = Tape::<Aff>::new(&dde.expr, top + 1);
    let mut grow = top > order;
    // the degree the truncation error asks for: raised while the remainder's width is a visible
    // part of the enclosure's width, lowered while it is negligible (then the wrapping of older
    // errors dominates and a higher degree only costs time)
    let mut want = top;
    let mut picard_tape = Tape::<Aff>::new(&dde.expr, 1);
    let times = output_times(t_end, dt);
    let mut run = VerifiedRun {
        t: vec![],
        bounds: vec![],
        steps: 0,
        h,
        order,
        max_degree: order,
        max_width: 0.0,
        step_widths: vec![],
    };
    let mut next_out = 0;
    while next_out < times.len() && times[next_out] <= 0.0 {
        run.t.push(times[next_out]);
        run.bounds.push(
            x0.iter()
                .map(|a| (a.range().inf(), a.range().sup()))
                .collect(),
        );
        next_out += 1;
    }
    let nsteps = if t_end == 0.0 {
        0
    } else {
        (t_end / h * (1.0 - 1e-13)).ceil() as usize
    };
    let nd = lags.len();
    let mut slots = vec![0usize; nd];
    for k in 0..nsteps {
        let ki = k as i64;
        for (d, &p) in lags.iter().enumerate() {
            slots[d] = slot(ki - p as i64);
        }
        // 1. point coefficients, of degree one above the delayed steps' least degree when the
        // system smooths (retarded terms only), else of that degree
        let nmin = slots
            .iter()
            .map(|&s| ring[s].coef.first().map_or(order, |c| c.len() - 1))
            .min()
            .unwrap_or(order);
        let mut deg = if grow {
            want.min(nmin + 1)
        } else {
            want.min(nmin)
        };
        let xc: Vec<Vec<Aff>> = loop {
            let mut xc: Vec<Vec<Aff>> = (0..n)
                .map(|i| {
                    let mut v = vec![Aff::zero(); deg + 2];
                    v[0] = x0[i].clone();
                    v
                })
                .collect();
            let inp = Inputs {
                delayed: Delayed::Point {
                    ring: &ring,
                    slots: &slots,
                },
                mem: &mem,
                window_delay: &dde.window_delay,
                h,
            };
            let set = point_tape.set_order(deg);
            debug_assert!(set);
            point_tape.step(&dde.expr, &dde.rhs, &mut xc, &inp);
            let bounded = xc.iter().all(|v| {
                v[..=deg].iter().all(|a| {
                    let r = a.range();
                    r.inf().is_finite() && r.sup().is_finite()
                })
            });
            if bounded || !grow || deg <= nmin {
                break xc;
            }
            // a coefficient needs a delayed one above the stored degree (a neutral term):
            // the system does not smooth, keep the degree from now on
            grow = false;
            deg = nmin;
        };
        run.max_degree = run.max_degree.max(deg);
        // delayed jets' enclosures over their steps
        let e: Vec<Vec<Vec<Aff>>> = (0..nd)
            .map(|d| {
                let s = &ring[slots[d]];
                (0..n)
                    .map(|i| {
                        let cr: Vec<Interval> = s.coef[i].iter().map(|a| a.range()).collect();
                        let nd = cr.len() - 1;
                        (0..=nd + 1)
                            .map(|j| {
                                if j <= nd {
                                    coef_range(&cr, s.rem[i], j)
                                } else {
                                    Aff::from_interval(s.rem[i])
                                }
                            })
                            .collect()
                    })
                    .collect()
            })
            .collect();
        // 2. Picard enclosure of x over the step
        let x0r: Vec<Interval> = x0.iter().map(|a| a.range()).collect();
        let hu = pt(h) * unit();
        // Range inputs over the step for a rough enclosure `y` of x: the memory integrals grown by
        // h·(y − x(t − τ)) and the state jets started at `y` (shared by the Picard test and the
        // remainder).
        let range_start = |y: &[Interval]| -> (Vec<Vec<Aff>>, Vec<Vec<Aff>>) {
            let memr: Vec<Vec<Aff>> = (0..wlags.len())
                .map(|w| {
                    let d = dde.window_delay[w];
                    (0..n)
                        .map(|i| {
                            Aff::from_interval(mem[w][i].range() + hu * (y[i] - e[d][i][0].range()))
                        })
                        .collect()
                })
                .collect();
            let xs: Vec<Vec<Aff>> = (0..n)
                .map(|i| {
                    let mut v = vec![Aff::zero(); deg + 3];
                    v[0] = Aff::from_interval(y[i]);
                    v
                })
                .collect();
            (memr, xs)
        };
        let f0 = |y: &[Interval], tape: &mut Tape<Aff>| -> Vec<Interval> {
            let (memr, mut xs) = range_start(y);
            let inp = Inputs {
                delayed: Delayed::Range(&e),
                mem: &memr,
                window_delay: &dde.window_delay,
                h,
            };
            // value of F: evaluate one order of the tape (delayed-only nodes one ahead)
            tape.step(&dde.expr, &dde.rhs, &mut xs, &inp);
            // x_1 = h F / 1, so F's range is x_1 / h; return x_1 (scaled) directly
            xs.iter().map(|v| v[1].range()).collect()
        };
        let mut y: Vec<Interval> = {
            let f = f0(&x0r, &mut picard_tape);
            (0..n)
                .map(|i| {
                    let z = x0r[i] + unit() * f[i];
                    let w = (z.wid() * 0.5 + 1e-15 * (1.0 + z.mag())).max(1e-300);
                    z + Interval::try_from((-w, w)).unwrap_or(Interval::ENTIRE)
                })
                .collect()
        };
        let mut ok = false;
        for _ in 0..40 {
            let f = f0(&y, &mut picard_tape);
            let z: Vec<Interval> = (0..n).map(|i| x0r[i] + unit() * f[i]).collect();
            if z.iter()
                .any(|zi| !(zi.inf().is_finite() && zi.sup().is_finite()))
            {
                break;
            }
            if z.iter().zip(&y).all(|(zi, yi)| zi.subset(*yi)) {
                y = z;
                ok = true;
                break;
            }
            y = z
                .iter()
                .zip(&y)
                .map(|(zi, yi)| {
                    let hl = zi.convex_hull(*yi);
                    let w = hl.wid() * 0.25 + 1e-15 * (1.0 + hl.mag());
                    hl + Interval::try_from((-w, w)).unwrap_or(Interval::ENTIRE)
                })
                .collect();
        }
        if !ok {
            return Err(SimError::Failed(format!(
                "verified step {k} (t = {}): the Picard test failed (no rough enclosure); try a smaller step",
                k as f64 * h
            )));
        }
        // 3. remainder: coefficient N + 1 over the step
        let (memr, mut xr) = range_start(&y);
        let set = range_tape.set_order(deg + 1);
        debug_assert!(set);
        {
            let inp = Inputs {
                delayed: Delayed::Range(&e),
                mem: &memr,
                window_delay: &dde.window_delay,
                h,
            };
            range_tape.step(&dde.expr, &dde.rhs, &mut xr, &inp);
        }
        let rem: Vec<Interval> = (0..n).map(|i| xr[i][deg + 1].range()).collect();
        // 4. new value, integrals, memory
        let s_new = slot(ki);
        let p_old: Vec<usize> = wlags.clone();
        let mut new_integ = Vec::with_capacity(n);
        let mut new_x0 = Vec::with_capacity(n);
        for i in 0..n {
            let mut v = Aff::from_interval(rem[i]);
            let mut integ = Aff::from_interval(rem[i] / pt((deg + 2) as f64));
            for j in (0..=deg).rev() {
                v = v + xc[i][j].clone();
                integ = integ + xc[i][j].div_int(j as i64 + 1);
            }
            v.symbolize(next_sym);
            next_sym += 1;
            live += 1;
            new_x0.push(v);
            new_integ.push(integ * Aff::point(h));
        }
        for (w, &p) in p_old.iter().enumerate() {
            for i in 0..n {
                let old = ring[slot(ki - p as i64)].integ[i].clone();
                mem[w][i] = mem[w][i].clone() + new_integ[i].clone() - old;
            }
        }
        // outputs inside this step (before the slot is overwritten)
        let t0 = pt(k as f64) * pt(h);
        let t1 = k as f64 * h + h;
        while next_out < times.len()
            && (times[next_out] <= t1 || (next_out + 1 == times.len() && k + 1 == nsteps))
        {
            let s = ((pt(times[next_out]) - t0) / pt(h)).intersection(unit());
            let s = if s.is_empty() { unit() } else { s };
            run.t.push(times[next_out]);
            run.bounds.push(
                (0..n)
                    .map(|i| {
                        let r = horner_aff(&xc[i][..=deg], rem[i], s);
                        (r.inf(), r.sup())
                    })
                    .collect(),
            );
            next_out += 1;
        }
        let slot_data = Slot {
            coef: (0..n).map(|i| xc[i][..=deg].to_vec()).collect(),
            rem: rem.clone(),
            integ: new_integ,
        };
        ring[s_new] = slot_data;
        x0 = new_x0;
        let wmax = x0.iter().map(|a| a.range().wid()).fold(0.0, f64::max);
        if !wmax.is_finite() {
            return Err(SimError::Failed(format!(
                "verified enclosure lost at t = {t1}"
            )));
        }
        run.max_width = run.max_width.max(wmax);
        let rmax = rem.iter().map(|r| r.wid()).fold(0.0, f64::max);
        // thresholds measured on CAPD's Mackey–Glass setting and the UAV system: the truncation
        // error stays below 1e-9 of the width over a few thousand steps
        if rmax > 1e-6 * wmax {
            want = want.max(deg + 1).min(top);
        } else if rmax < 1e-9 * wmax {
            want = deg.saturating_sub(1).max(order);
        } else {
            want = deg;
        }
        run.step_widths.push((t1, wmax));
        run.steps = k + 1;
        // bounded pool of noise symbols
        if live > pool {
            let mut mag: HashMap<u32, f64> = HashMap::new();
            let mut note = |a: &Aff| {
                for (s, c) in &a.terms {
                    *mag.entry(*s).or_insert(0.0) += c.mag();
                }
            };
            for a in &x0 {
                note(a);
            }
            for s in &ring {
                for ci in &s.coef {
                    note(&ci[0]);
                }
            }
            let mut v: Vec<(u32, f64)> = mag.into_iter().collect();
            v.sort_by(|a, b| a.1.partial_cmp(&b.1).unwrap_or(std::cmp::Ordering::Equal));
            let keep = pool * 3 / 4;
            let ndrop = v.len().saturating_sub(keep);
            let mut dropped: Vec<u32> = v[..ndrop].iter().map(|x| x.0).collect();
            dropped.sort_unstable();
            let drop = |s: u32| dropped.binary_search(&s).is_ok();
            for a in x0.iter_mut() {
                a.condense(&drop);
            }
            for w in mem.iter_mut() {
                for a in w.iter_mut() {
                    a.condense(&drop);
                }
            }
            for s in ring.iter_mut() {
                for ci in s.coef.iter_mut() {
                    for a in ci.iter_mut() {
                        a.condense(&drop);
                    }
                }
                for a in s.integ.iter_mut() {
                    a.condense(&drop);
                }
            }
            live = v.len() - ndrop;
        }
    }
    Ok(run)
}
