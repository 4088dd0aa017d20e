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
//!    past errors instead of wrapping them). Every stored form is then normalised as in
//!    Lohner's method: its symbols' coefficients become points (their radii join the private
//!    error) and, with a large enough pool, a private part above 1e-3 of the form's radius gets
//!    a new shared symbol. Interval coefficients and private errors are propagated by the
//!    absolute values of the linearised map, which can grow where the map contracts (on the
//!    UAV model at α = 5: ×30 per time unit, the enclosure lost from t ≈ 10, whatever the
//!    pool); point coefficients on shared symbols follow the map itself. Memory integrals are exact segment integrals of the
//!    stored enclosures, summed afresh over each window every step (a running sum would keep
//!    the private errors of steps that left the window). The pool of live symbols is bounded: the least significant are folded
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
//!
//! The integrator is a stepper object (as CAPD's solvers): the state between steps (ring of
//! stored steps, memory integrals, x(t_k) as affine forms, the symbol pool, the degree control)
//! and one method per stage above (`point_coefficients`, `picard_enclosure`, `remainder`,
//! `affine_update`, then `commit` and `fold_symbols`); [`enclose`] drives it and samples.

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
    /// Largest number of live noise symbols (0: 4 per agent and stored step).
    pub pool: usize,
    /// Lohner's normalisation of every stored form (point coefficients; a new shared symbol
    /// for a private part above 1e-3 of the radius), on by default. `false` is the scheme
    /// before it (interval coefficients and private errors carried along), kept only as the
    /// anchor of `benches/verified_wrapping.rs`: on the UAV model at α = 5 its width grows
    /// ×30 per time unit from t ≈ 10 whatever the pool, while the normalised one stays at the
    /// truncation error.
    pub normalize: bool,
}

impl Default for VerifiedOptions {
    fn default() -> Self {
        VerifiedOptions {
            order: 8,
            max_order: 16,
            step: 1.0 / 64.0,
            pool: 0,
            normalize: true,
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
    /// Why the enclosure could not be continued and which options help, when it was lost
    /// (the run then ends at the last enclosed step; see [`enclose_partial`]).
    pub lost: Option<String>,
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
    inari::const_interval!(0.0, 1.0)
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

/// A stored form's private part (private error and centre width) gets its own shared symbol
/// once it exceeds this fraction of the form's radius (see `Stepper::normalize`); below it, it
/// stays private, so steps do not create symbols for rounding noise.
const PRIVATE_FRACTION: f64 = 1e-3;

/// The largest Taylor degree of a verified step (history order and `max_order`).
pub const MAX_ORDER: usize = 40;

/// Checks the options against the system and returns each delay's length in steps (`lags`).
fn check_options(dde: &Dde, opts: &VerifiedOptions, dt: f64) -> Result<Vec<usize>, SimError> {
    let order = opts.order;
    if order == 0 || order > MAX_ORDER {
        return Err(SimError::BadOption(format!(
            "verified Taylor order {order} must be in 1..=40"
        )));
    }
    let top = opts.max_order.max(order);
    if top > MAX_ORDER {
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
        lags.push(super::taylor::step_count("the delay's length in steps", p)?);
    }
    if dt.is_nan() || dt <= 0.0 {
        return Err(SimError::BadOption(format!(
            "output spacing dt = {dt} must be positive"
        )));
    }
    Ok(lags)
}

/// The enclosure of x(0) from the history: the constant exactly, plus the function part's
/// interval value at t = 0.
fn initial_value(hist: &History, funcs: &[Option<(String, Expr)>]) -> Result<Vec<Aff>, SimError> {
    let n = hist.len();
    (0..n)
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
        .collect()
}

/// Range over each delayed step of every stored Taylor coefficient: `e[d][i][j]` encloses
/// coefficient j of x_i at any point of the step that delay d reads (`ring[slots[d]]`), the
/// last entry being the stored remainder.
fn delayed_ranges(ring: &[Slot], slots: &[usize], n: usize) -> Vec<Vec<Vec<Aff>>> {
    slots
        .iter()
        .map(|&sd| {
            let s = &ring[sd];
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
        .collect()
}

/// Range inputs over one step, shared by the Picard test and the remainder: the delayed jets'
/// enclosures `e`, the memory integrals at the step's start and h·[0, 1].
struct RangeInputs<'a> {
    dde: &'a Dde,
    mem: &'a [Vec<Aff>],
    e: &'a [Vec<Vec<Aff>>],
    hu: Interval,
    h: f64,
    /// Degree of the step's point coefficients.
    deg: usize,
}

impl<'a> RangeInputs<'a> {
    fn new(dde: &'a Dde, mem: &'a [Vec<Aff>], e: &'a [Vec<Vec<Aff>>], h: f64, deg: usize) -> Self {
        RangeInputs {
            dde,
            mem,
            e,
            hu: pt(h) * unit(),
            h,
            deg,
        }
    }

    /// Runs `tape` on a rough enclosure `y` of x over the step: the memory integrals grown by
    /// h·(y − x(t − τ)), the state jets started at `y`; returns the computed jets.
    fn run(&self, y: &[Interval], tape: &mut Tape<Aff>) -> Vec<Vec<Aff>> {
        let n = y.len();
        let memr: Vec<Vec<Aff>> = (0..self.mem.len())
            .map(|w| {
                let d = self.dde.window_delay[w];
                (0..n)
                    .map(|i| {
                        Aff::from_interval(
                            self.mem[w][i].range() + self.hu * (y[i] - self.e[d][i][0].range()),
                        )
                    })
                    .collect()
            })
            .collect();
        let mut xs: Vec<Vec<Aff>> = (0..n)
            .map(|i| {
                let mut v = vec![Aff::zero(); self.deg + 3];
                v[0] = Aff::from_interval(y[i]);
                v
            })
            .collect();
        let inp = Inputs {
            delayed: Delayed::Range(self.e),
            mem: &memr,
            window_delay: &self.dde.window_delay,
            h: self.h,
        };
        tape.step(&self.dde.expr, &self.dde.rhs, &mut xs, &inp);
        xs
    }

    /// h·F(y) over the step (F's range is x_1/h; x_1 is returned, scaled).
    fn picard_image(&self, y: &[Interval], tape: &mut Tape<Aff>) -> Vec<Interval> {
        // value of F: evaluate one order of the tape (delayed-only nodes one ahead)
        self.run(y, tape).iter().map(|v| v[1].range()).collect()
    }
}

/// `z` widened on each side by `frac` of its width plus a relative 1e−15 (at least `floor`):
/// an inflation for the Picard test.
fn inflate(z: Interval, frac: f64, floor: Option<f64>) -> Interval {
    let w = z.wid() * frac + 1e-15 * (1.0 + z.mag());
    let w = floor.map_or(w, |f| w.max(f));
    z + Interval::try_from((-w, w)).unwrap_or(Interval::ENTIRE)
}

/// One step's enclosure, before it is stored: point coefficients `xc` (degree `deg`), the
/// remainder `rem` (coefficient deg + 1 over the step), x at the step's end and its integral.
struct StepEnclosure {
    deg: usize,
    xc: Vec<Vec<Aff>>,
    rem: Vec<Interval>,
    x1: Vec<Aff>,
    integ: Vec<Aff>,
}

/// Degree control of the steps (see the module documentation).
struct DegreeControl {
    /// Least degree (the history's).
    order: usize,
    /// Largest degree.
    top: usize,
    /// True while the system smooths (no coefficient needed a delayed one above its degree).
    grow: bool,
    /// The degree the truncation error asks for.
    want: usize,
    /// The highest degree reached.
    max_degree: usize,
}

impl DegreeControl {
    /// The degree of the next step when its delayed steps carry least degree `nmin`.
    fn propose(&self, nmin: usize) -> usize {
        if self.grow {
            self.want.min(nmin + 1)
        } else {
            self.want.min(nmin)
        }
    }

    /// Raises the wanted degree while the remainder's width `rmax` is a visible part of the
    /// enclosure's width `wmax`, lowers it (never below `order`) while it is negligible (then
    /// the wrapping of older errors dominates and a higher degree only costs time).
    fn update(&mut self, deg: usize, rmax: f64, wmax: f64) {
        // thresholds measured on CAPD's Mackey–Glass setting and the UAV system: the truncation
        // error stays below 1e-9 of the width over a few thousand steps
        if rmax > 1e-6 * wmax {
            self.want = self.want.max(deg + 1).min(self.top);
        } else if rmax < 1e-9 * wmax {
            self.want = deg.saturating_sub(1).max(self.order);
        } else {
            self.want = deg;
        }
    }
}

/// The verified integrator's state at a grid point t_k (as a CAPD solver object): the ring of
/// stored steps (slot of step k: `slot(k)`), the memory integrals, the affine enclosure of
/// x(t_k), the noise-symbol pool and the tapes of the three stages.
struct Stepper<'a> {
    dde: &'a Dde,
    h: f64,
    /// Each delay's length in steps, and each memory window's.
    lags: Vec<usize>,
    wlags: Vec<usize>,
    pmax: usize,
    ring: Vec<Slot>,
    mem: Vec<Vec<Aff>>,
    x0: Vec<Aff>,
    pool: usize,
    normalize: bool,
    /// Whether normalisation gives large private parts their own symbols: only while the
    /// pool holds at least 2 symbols per agent and stored step, so that a small pool is not
    /// flooded (measured: CAPD's Mackey–Glass setting with 64 symbols for 129 stored steps
    /// is better without, the UAV model with the default pool much better with).
    symbolize_private: bool,
    next_sym: u32,
    live: usize,
    degree: DegreeControl,
    point_tape: Tape<Aff>,
    range_tape: Tape<Aff>,
    picard_tape: Tape<Aff>,
}

impl<'a> Stepper<'a> {
    /// The state at t = 0: the history's steps in the ring, the memory integrals over them and
    /// x(0).
    fn new(
        dde: &'a Dde,
        hist: &History,
        funcs: &[Option<(String, Expr)>],
        opts: &VerifiedOptions,
        lags: Vec<usize>,
    ) -> Result<Stepper<'a>, SimError> {
        let n = dde.n;
        let (order, top, h) = (opts.order, opts.max_order.max(opts.order), opts.step);
        let pool = if opts.pool == 0 {
            4 * n * (lags.iter().cloned().max().unwrap_or(1) + 1)
        } else {
            opts.pool
        };
        let pmax = lags.iter().cloned().max().unwrap_or(0);
        let wlags: Vec<usize> = dde.window_delay.iter().map(|&d| lags[d]).collect();
        let mut st = Stepper {
            dde,
            h,
            lags,
            wlags,
            pmax,
            ring: Vec::with_capacity(pmax + 1),
            mem: vec![],
            x0: vec![],
            pool,
            normalize: opts.normalize,
            symbolize_private: opts.normalize && pool >= 2 * n * (pmax + 1),
            next_sym: 0,
            live: 0,
            degree: DegreeControl {
                order,
                top,
                grow: top > order,
                want: top,
                max_degree: order,
            },
            point_tape: Tape::<Aff>::new(&dde.expr, top),
            range_tape: Tape::<Aff>::new(&dde.expr, top + 1),
            picard_tape: Tape::<Aff>::new(&dde.expr, 1),
        };
        for j in 0..=pmax {
            // slot j holds the history step k = j − pmax (slot pmax is overwritten by step 0)
            let k = j as i64 - pmax as i64;
            st.ring
                .push(history_slot(hist, funcs, (k.min(-1)) as f64 * h, h, order)?);
        }
        st.mem = st.window_memory(0);
        st.x0 = initial_value(hist, funcs)?;
        Ok(st)
    }

    /// The ring slot of step k (k ≥ −pmax).
    fn slot(&self, k: i64) -> usize {
        let len = self.pmax as i64 + 1;
        ((k + self.pmax as i64).rem_euclid(len)) as usize
    }

    /// The memory integrals at t_k: each window's sum of its stored steps' integrals (steps
    /// k − p..k − 1), recomputed rather than carried as a running sum, so that the private
    /// errors of steps that left the window leave the sum too.
    fn window_memory(&self, k: i64) -> Vec<Vec<Aff>> {
        self.wlags
            .iter()
            .map(|&p| {
                (0..self.dde.n)
                    .map(|i| {
                        let mut s = Aff::zero();
                        for m in 1..=p as i64 {
                            s = s + self.ring[self.slot(k - m)].integ[i].clone();
                        }
                        s
                    })
                    .collect()
            })
            .collect()
    }

    /// One step from t_k: point coefficients → Picard enclosure → remainder → affine update of
    /// x and the memory integrals. Fails when the Picard test finds no rough enclosure.
    fn step(&mut self, k: usize) -> Result<StepEnclosure, SimError> {
        let ki = k as i64;
        let slots: Vec<usize> = self
            .lags
            .iter()
            .map(|&p| self.slot(ki - p as i64))
            .collect();
        let (deg, xc) = self.point_coefficients(&slots);
        self.degree.max_degree = self.degree.max_degree.max(deg);
        let e = delayed_ranges(&self.ring, &slots, self.dde.n);
        let y = self.picard_enclosure(k, &e, deg)?;
        let rem = self.remainder(&e, &y, deg);
        let (x1, integ) = self.affine_update(deg, &xc, &rem);
        Ok(StepEnclosure {
            deg,
            xc,
            rem,
            x1,
            integ,
        })
    }

    /// Stage 1: the point coefficients at t_k on affine forms, of degree one above the delayed
    /// steps' least degree when the system smooths (retarded terms only), else of that degree.
    fn point_coefficients(&mut self, slots: &[usize]) -> (usize, Vec<Vec<Aff>>) {
        let order = self.degree.order;
        let nmin = slots
            .iter()
            .map(|&s| self.ring[s].coef.first().map_or(order, |c| c.len() - 1))
            .min()
            .unwrap_or(order);
        let mut deg = self.degree.propose(nmin);
        loop {
            let mut xc: Vec<Vec<Aff>> = (0..self.dde.n)
                .map(|i| {
                    let mut v = vec![Aff::zero(); deg + 2];
                    v[0] = self.x0[i].clone();
                    v
                })
                .collect();
            let inp = Inputs {
                delayed: Delayed::Point {
                    ring: &self.ring,
                    slots,
                },
                mem: &self.mem,
                window_delay: &self.dde.window_delay,
                h: self.h,
            };
            let set = self.point_tape.set_order(deg);
            debug_assert!(set);
            self.point_tape
                .step(&self.dde.expr, &self.dde.rhs, &mut xc, &inp);
            let bounded = xc.iter().all(|v| {
                v[..=deg].iter().all(|a| {
                    let r = a.range();
                    r.inf().is_finite() && r.sup().is_finite()
                })
            });
            if bounded || !self.degree.grow || deg <= nmin {
                return (deg, xc);
            }
            // a coefficient needs a delayed one above the stored degree (a neutral term):
            // the system does not smooth, keep the degree from now on
            self.degree.grow = false;
            deg = nmin;
        }
    }

    /// Stage 2: a rough enclosure Y of x over the step by the Picard test
    /// Y ⊇ x(t_k) + [0, h] F(Y, …), with at most 40 inflations.
    fn picard_enclosure(
        &mut self,
        k: usize,
        e: &[Vec<Vec<Aff>>],
        deg: usize,
    ) -> Result<Vec<Interval>, SimError> {
        let ri = RangeInputs::new(self.dde, &self.mem, e, self.h, deg);
        let x0r: Vec<Interval> = self.x0.iter().map(|a| a.range()).collect();
        picard_search(&ri, &x0r, &mut self.picard_tape).ok_or_else(|| {
            SimError::EnclosureLost(format!(
                "verified step {k} (t = {}): the Picard test failed (no rough enclosure); try a smaller step",
                k as f64 * self.h
            ))
        })
    }

    /// Stage 3: the remainder, coefficient deg + 1 of the recurrences run on Y over the step
    /// with the delayed jets' enclosures (Taylor's theorem for each derivative).
    fn remainder(&mut self, e: &[Vec<Vec<Aff>>], y: &[Interval], deg: usize) -> Vec<Interval> {
        let set = self.range_tape.set_order(deg + 1);
        debug_assert!(set);
        let xr = RangeInputs::new(self.dde, &self.mem, e, self.h, deg).run(y, &mut self.range_tape);
        (0..self.dde.n).map(|i| xr[i][deg + 1].range()).collect()
    }

    /// Stage 4: x(t_{k+1}) ∈ Σ c_j + R with R and the private error moved into one new noise
    /// symbol per agent, and the step integral h·(Σ c_j/(j+1) + R/(deg+2)).
    fn affine_update(
        &mut self,
        deg: usize,
        xc: &[Vec<Aff>],
        rem: &[Interval],
    ) -> (Vec<Aff>, Vec<Aff>) {
        let n = self.dde.n;
        let mut new_integ = Vec::with_capacity(n);
        let mut new_x0 = Vec::with_capacity(n);
        for i in 0..n {
            let mut v = Aff::from_interval(rem[i]);
            let mut integ = Aff::from_interval(rem[i] / pt((deg + 2) as f64));
            for j in (0..=deg).rev() {
                v = v + xc[i][j].clone();
                integ = integ + xc[i][j].div_int(j as i64 + 1);
            }
            if self.normalize {
                v.midpoint_terms();
            }
            v.symbolize(self.next_sym);
            self.next_sym += 1;
            self.live += 1;
            new_x0.push(v);
            new_integ.push(integ * Aff::point(self.h));
        }
        (new_x0, new_integ)
    }

    /// Lohner's normalisation of a form about to be stored: point coefficients (their radii
    /// join the private error) and, when the pool is large enough (`symbolize_private`) and
    /// the private part is more than [`PRIVATE_FRACTION`] of the form's radius, a new shared
    /// symbol for it. Without it the coefficients' widths and the private errors are carried
    /// from step to step by the absolute values of the linearised map, which grow (×30 per
    /// time unit on the UAV model at α = 5) although the map itself contracts; shared symbols
    /// with point coefficients follow the map itself. Sound: (m + δ)·e with |δ| ≤ r, |e| ≤ 1
    /// lies within r of m·e, and a new symbol may stand for any value of the private part.
    fn normalize(&mut self, a: &mut Aff) {
        if !self.normalize {
            return;
        }
        a.midpoint_terms();
        if self.symbolize_private && a.private_radius() > PRIVATE_FRACTION * a.radius() {
            a.symbolize(self.next_sym);
            self.next_sym += 1;
            self.live += 1;
        }
    }

    /// Stores step k's enclosure in its slot and moves to t_{k+1}; returns the largest width of
    /// x(t_{k+1}), failing when it is not finite.
    fn commit(&mut self, k: usize, mut enc: StepEnclosure) -> Result<f64, SimError> {
        let s_new = self.slot(k as i64);
        let deg = enc.deg;
        let rmax = enc.rem.iter().map(|r| r.wid()).fold(0.0, f64::max);
        for a in enc
            .xc
            .iter_mut()
            .flat_map(|c| c[1..=deg].iter_mut())
            .chain(enc.integ.iter_mut())
        {
            self.normalize(a);
        }
        self.ring[s_new] = Slot {
            coef: enc.xc.into_iter().map(|c| c[..=deg].to_vec()).collect(),
            rem: enc.rem,
            integ: enc.integ,
        };
        self.x0 = enc.x1;
        self.mem = self.window_memory(k as i64 + 1);
        let wmax = self.x0.iter().map(|a| a.range().wid()).fold(0.0, f64::max);
        if !wmax.is_finite() {
            return Err(SimError::EnclosureLost(format!(
                "verified enclosure lost at t = {}",
                k as f64 * self.h + self.h
            )));
        }
        self.degree.update(deg, rmax, wmax);
        Ok(wmax)
    }

    /// Keeps the pool of live noise symbols bounded: when it overflows, the least significant
    /// (by total magnitude in x and the stored values) are folded into private errors until
    /// 3/4 of the pool is left.
    fn fold_symbols(&mut self) {
        if self.live <= self.pool {
            return;
        }
        let mut mag: HashMap<u32, f64> = HashMap::new();
        let mut note = |a: &Aff| {
            for (s, c) in &a.terms {
                *mag.entry(*s).or_insert(0.0) += c.mag();
            }
        };
        for a in &self.x0 {
            note(a);
        }
        for s in &self.ring {
            s.coef.iter().flatten().chain(&s.integ).for_each(&mut note);
        }
        let mut v: Vec<(u32, f64)> = mag.into_iter().collect();
        // ties broken by the symbol, so that the run does not depend on the map's order
        v.sort_by(|a, b| {
            a.1.partial_cmp(&b.1)
                .unwrap_or(std::cmp::Ordering::Equal)
                .then(a.0.cmp(&b.0))
        });
        let keep = self.pool * 3 / 4;
        let ndrop = v.len().saturating_sub(keep);
        let mut dropped: Vec<u32> = v[..ndrop].iter().map(|x| x.0).collect();
        dropped.sort_unstable();
        let drop = |s: u32| dropped.binary_search(&s).is_ok();
        let all = self.x0.iter_mut().chain(self.mem.iter_mut().flatten());
        let stored = self.ring.iter_mut().flat_map(|s| {
            s.coef
                .iter_mut()
                .flat_map(|ci| ci.iter_mut())
                .chain(s.integ.iter_mut())
        });
        for a in all.chain(stored) {
            a.condense(&drop);
        }
        self.live = v.len() - ndrop;
    }
}

/// The Picard iteration from x(t_k)'s range `x0r`: Y₀ = x0r + [0, 1]·hF(x0r) inflated, then
/// Z = x0r + [0, 1]·hF(Y); Some(Z) once Z ⊆ Y (Z then encloses x over the step), None when Z is
/// unbounded or 40 inflations of the hull Z ∪ Y do not succeed.
fn picard_search(
    ri: &RangeInputs,
    x0r: &[Interval],
    tape: &mut Tape<Aff>,
) -> Option<Vec<Interval>> {
    let f = ri.picard_image(x0r, tape);
    let mut y: Vec<Interval> = (0..x0r.len())
        .map(|i| inflate(x0r[i] + unit() * f[i], 0.5, Some(1e-300)))
        .collect();
    for _ in 0..40 {
        let f = ri.picard_image(&y, tape);
        let z: Vec<Interval> = (0..x0r.len()).map(|i| x0r[i] + unit() * f[i]).collect();
        if z.iter()
            .any(|zi| !(zi.inf().is_finite() && zi.sup().is_finite()))
        {
            return None;
        }
        if z.iter().zip(&y).all(|(zi, yi)| zi.subset(*yi)) {
            return Some(z);
        }
        y = z
            .iter()
            .zip(&y)
            .map(|(zi, yi)| inflate(zi.convex_hull(*yi), 0.25, None))
            .collect();
    }
    None
}

/// Appends the outputs inside step k (on [t_k, t_k + h]; the last output once the last step is
/// done) to `run`, from the step's polynomial and remainder.
fn write_outputs(
    run: &mut VerifiedRun,
    times: &[f64],
    next_out: &mut usize,
    (k, nsteps): (usize, usize),
    enc: &StepEnclosure,
) {
    let h = run.h;
    let t0 = pt(k as f64) * pt(h);
    let t1 = k as f64 * h + h;
    while *next_out < times.len()
        && (times[*next_out] <= t1 || (*next_out + 1 == times.len() && k + 1 == nsteps))
    {
        let s = ((pt(times[*next_out]) - t0) / pt(h)).intersection(unit());
        let s = if s.is_empty() { unit() } else { s };
        run.t.push(times[*next_out]);
        run.bounds.push(
            (0..enc.xc.len())
                .map(|i| {
                    let r = horner_aff(&enc.xc[i][..=enc.deg], enc.rem[i], s);
                    (r.inf(), r.sup())
                })
                .collect(),
        );
        *next_out += 1;
    }
}

/// Integrates `dde` from a constant, function or wave/pattern history with rigorous
/// enclosures. Every returned bound contains the exact solution's value at that time (given
/// the enclosed parameters); returns an error when an enclosure cannot be continued (the
/// Picard test fails or blows up).
pub fn enclose(
    dde: &Dde,
    hist: &History,
    t_end: f64,
    dt: f64,
    opts: &VerifiedOptions,
) -> Result<VerifiedRun, SimError> {
    let run = enclose_partial(dde, hist, t_end, dt, opts, &mut |_| {})?;
    match run.lost {
        Some(msg) => Err(SimError::EnclosureLost(msg)),
        None => Ok(run),
    }
}

/// As [`enclose`], calling `progress(t)` after each step, and returning the run up to the
/// last enclosed output (every bound still contains the exact solution) with `lost` set to
/// the reason and the options that help when the enclosure cannot be continued. Fails only
/// on bad input.
pub fn enclose_partial(
    dde: &Dde,
    hist: &History,
    t_end: f64,
    dt: f64,
    opts: &VerifiedOptions,
    progress: &mut dyn FnMut(f64),
) -> Result<VerifiedRun, SimError> {
    hist.check_agents(dde.n)?;
    // wave/pattern modes become part of the function history (rigorous literals)
    let funcs = agent_functions(hist)?;
    let lags = check_options(dde, opts, dt)?;
    let mut st = Stepper::new(dde, hist, &funcs, opts, lags)?;
    let times = output_times(t_end, dt);
    let mut run = VerifiedRun {
        t: vec![],
        bounds: vec![],
        steps: 0,
        h: opts.step,
        order: opts.order,
        max_degree: opts.order,
        max_width: 0.0,
        step_widths: vec![],
        lost: None,
    };
    let mut next_out = 0;
    while next_out < times.len() && times[next_out] <= 0.0 {
        run.t.push(times[next_out]);
        run.bounds.push(
            st.x0
                .iter()
                .map(|a| (a.range().inf(), a.range().sup()))
                .collect(),
        );
        next_out += 1;
    }
    let nsteps = if t_end == 0.0 {
        0
    } else {
        super::taylor::step_count(
            "the number of steps",
            (t_end / opts.step * (1.0 - 1e-13)).ceil(),
        )?
    };
    for k in 0..nsteps {
        if let Err(e) = advance(&mut st, &mut run, (k, nsteps), &times, &mut next_out) {
            lose(&mut run, e, st.pool);
            break;
        }
        progress(run.steps as f64 * opts.step);
    }
    Ok(run)
}

/// One step of [`enclose_partial`]: the step, its outputs, the commit and the symbol pool.
fn advance(
    st: &mut Stepper,
    run: &mut VerifiedRun,
    (k, nsteps): (usize, usize),
    times: &[f64],
    next_out: &mut usize,
) -> Result<(), SimError> {
    let enc = st.step(k)?;
    run.max_degree = st.degree.max_degree;
    // outputs inside this step (before the slot is overwritten)
    write_outputs(run, times, next_out, (k, nsteps), &enc);
    let wmax = st.commit(k, enc)?;
    run.max_width = run.max_width.max(wmax);
    run.step_widths.push((k as f64 * run.h + run.h, wmax));
    run.steps = k + 1;
    st.fold_symbols();
    Ok(())
}

/// Ends a run whose enclosure was lost: drops the outputs that are not finite (they still
/// enclose, but say nothing) and records why, the last width and the options that help.
fn lose(run: &mut VerifiedRun, e: SimError, pool: usize) {
    while run
        .bounds
        .last()
        .is_some_and(|row| row.iter().any(|&(l, h)| !(l.is_finite() && h.is_finite())))
    {
        run.bounds.pop();
        run.t.pop();
    }
    let cause = match e {
        SimError::EnclosureLost(m) => m,
        other => other.to_string(),
    };
    let (t_last, w_last) = run.step_widths.last().cloned().unwrap_or((0.0, 0.0));
    let t_out = run.t.last().cloned().unwrap_or(0.0);
    run.lost = Some(format!(
        "{cause}; the width was {w_last:.3e} at t = {t_last} (growing widths are wrapping: more noise symbols with --symbols, now {pool}, keep more correlations; a smaller --step or a higher --order lowers the truncation error); the output holds the enclosure up to t = {t_out}"
    ));
}
