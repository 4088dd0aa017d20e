//! The typed facade of the simulate stage: a system's [`Dde`], a [`History`] and
//! [`SimulateOptions`] in, a [`SimulationRun`] (a sampled trajectory, or verified enclosures)
//! out. [`plan`] resolves the options (the method dispatch between the fixed-grid Taylor,
//! adaptive Taylor, Runge–Kutta and verified integrators, with their defaults); [`Plan::run`]
//! integrates; [`run`] does both.

use super::adaptive::{integrate_adaptive, AdaptiveOptions};
use super::history::History;
use super::rk::{integrate_rk, RkOptions};
use super::system::Dde;
use super::taylor::{self, integrate, sample_steps_at, step_count, FastOptions, Grid, RunStats};
use super::verified::{self, VerifiedOptions};
use super::SimError;

/// Which integrator a run uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Method {
    /// The fixed grid when the delays are commensurate, the adaptive path otherwise.
    #[default]
    Auto,
    /// Fixed-grid Taylor (h dividing every delay); fails on incommensurate delays.
    Grid,
    /// Variable-step Taylor with breaking-point tracking.
    Adaptive,
    /// Dormand–Prince 5(4).
    Rk,
    /// Interval Taylor steps: rigorous enclosures.
    Verified,
}

/// Options of a run; `None` fields take the method's default.
#[derive(Clone, Debug, Default)]
pub struct SimulateOptions {
    pub method: Method,
    /// End time (> 0).
    pub t_end: f64,
    /// Output spacing (default `max(t_end/1000, 1e−3)`); the row for `t_end` is always there.
    pub dt: Option<f64>,
    /// Step target (fast: largest h ≤ step dividing every delay; adaptive and RK: the largest
    /// step; verified: exactly this step, default [`verified::default_step`]).
    pub step: Option<f64>,
    /// Truncation tolerance: variable order on the grid (default 1e−13), step control on the
    /// adaptive (1e−13) and RK (relative 1e−10, absolute 1e−2 of it) paths.
    pub tol: Option<f64>,
    /// Verified: the history's Taylor order and the least degree of every step (default 8).
    pub order: Option<usize>,
    /// Verified: the largest degree (default max(16, order)).
    pub max_order: Option<usize>,
    /// Verified: bound on the live noise symbols, ≥ the number of agents (default 24 per agent).
    pub symbols: Option<usize>,
    /// Cap on the number of integration steps (default [`DEFAULT_MAX_STEPS`]): checked up
    /// front from t_end and the step (grid, verified, and adaptive/RK with a given step), and
    /// while running (adaptive, RK).
    pub max_steps: Option<u64>,
    /// Cap on the estimated memory in bytes (default [`DEFAULT_MAX_MEMORY`]): the stored past
    /// (the longest delay in steps × agents × Taylor coefficients) plus the output rows.
    pub max_memory: Option<u64>,
}

/// Default of [`SimulateOptions::max_steps`]: 10⁷ steps.
pub const DEFAULT_MAX_STEPS: u64 = 10_000_000;
/// Default of [`SimulateOptions::max_memory`]: 2 GiB.
pub const DEFAULT_MAX_MEMORY: u64 = 2 << 30;

/// The up-front cost of a run (floating-point estimates; `steps` is None when the step count
/// is only known while running: adaptive and RK without `--step`).
#[derive(Clone, Debug, PartialEq)]
pub struct Estimate {
    pub steps: Option<f64>,
    /// Bytes: the stored past plus the output.
    pub bytes: f64,
    pub max_steps: u64,
    pub max_memory: u64,
}

/// Where a run's step comes from (for the messages of the limits).
#[derive(Clone, Copy, Debug)]
enum StepSource {
    Given,
    Default,
    VerifiedDefault,
}

fn step_source_text(src: StepSource, dde: &Dde) -> String {
    match src {
        StepSource::Given => "from --step".into(),
        StepSource::VerifiedDefault => {
            "the verified default step (a power of two dividing every delay); give --step to choose it".into()
        }
        StepSource::Default => format!(
            "the default step: 0.5/L with L a bound on the right-hand side's Lipschitz constant (it grows with --alpha), at most the shortest delay tau/8 = {:e}; give --step to choose it",
            dde.delays
                .iter()
                .map(|d| d.mid)
                .fold(f64::INFINITY, f64::min)
                / 8.0
        ),
    }
}

fn gib(bytes: f64) -> String {
    let g = bytes / (1u64 << 30) as f64;
    if g < 1e6 {
        format!("{g:.3} GiB")
    } else {
        format!("{g:.3e} GiB")
    }
}

/// Checks an up-front step count `t_end / h` against the cap.
fn check_steps(
    dde: &Dde,
    t_end: f64,
    h: f64,
    src: StepSource,
    max_steps: u64,
) -> Result<f64, SimError> {
    let steps = (t_end / h).ceil();
    if steps.is_nan() || steps > max_steps as f64 {
        return Err(SimError::Limit(format!(
            "the run needs about {steps:.3e} steps (--t-end {t_end} / step h = {h:e}, {}), above the cap --max-steps {max_steps}: shorten --t-end, use a larger --step, or raise --max-steps",
            step_source_text(src, dde)
        )));
    }
    Ok(steps)
}

/// Checks the memory estimate: `past_slots` stored steps of `per_slot` bytes (the longest
/// delay in steps) plus `rows` output rows of `per_row` bytes.
fn check_memory(
    dde: &Dde,
    (past_slots, per_slot, h): (f64, f64, f64),
    (rows, per_row, dt): (f64, f64, f64),
    max_memory: u64,
) -> Result<f64, SimError> {
    let past = past_slots * per_slot;
    let out = rows * per_row;
    let bytes = past + out;
    if bytes.is_nan() || bytes > max_memory as f64 {
        return Err(SimError::Limit(format!(
            "the run needs about {} of memory (stored past: the longest delay tau = {:e} spans {past_slots:.3e} steps of h = {h:e}, {}; output: {rows:.3e} rows at --dt {dt}, {}), above the cap --max-memory {}: {}",
            gib(bytes),
            dde.tau_max(),
            gib(past),
            gib(out),
            gib(max_memory as f64),
            if out >= past {
                "use a larger --dt or a shorter --t-end, or raise --max-memory"
            } else {
                "use a larger --step (or a smaller --alpha, or a shorter delay tau in the model), or raise --max-memory"
            }
        )));
    }
    Ok(bytes)
}

/// Bytes of one output row of `n` agents (time, the row vector; verified: the bounds too).
fn row_bytes(n: usize, verified: bool) -> f64 {
    let base = 8.0 + 24.0 + 8.0 * n as f64 + 8.0;
    if verified {
        base + 24.0 + 16.0 * n as f64
    } else {
        base
    }
}

/// Rough bytes of one stored affine coefficient of a verified step with `pool` symbols.
fn aff_bytes(pool: usize, n: usize) -> f64 {
    48.0 + 16.0 * (pool as f64 / n.max(1) as f64)
}

/// A resolved run: the integrator with all its options, the end time and output spacing.
#[derive(Clone, Debug)]
pub struct Plan {
    pub integrator: Integrator,
    pub t_end: f64,
    pub dt: f64,
    /// The cost estimated up front, within the caps.
    pub estimate: Estimate,
}

/// An integrator with its options.
#[derive(Clone, Debug)]
pub enum Integrator {
    Grid {
        opts: FastOptions,
        grid: Grid,
    },
    /// `fallback`: chosen by [`Method::Auto`] because the delays are not commensurate.
    Adaptive {
        opts: AdaptiveOptions,
        fallback: bool,
    },
    Rk(RkOptions),
    Verified(VerifiedOptions),
}

/// What a run reports besides its samples.
#[derive(Clone, Debug, PartialEq)]
pub enum Diagnostics {
    Grid(RunStats),
    Adaptive(RunStats),
    Rk(RunStats),
    Verified {
        steps: usize,
        h: f64,
        order: usize,
        /// The highest degree a step reached.
        max_degree: usize,
        /// The bound on live noise symbols.
        pool: usize,
        /// The largest width of the enclosure of x(t_k) over all grid points.
        max_width: f64,
        /// Set when the enclosure was lost: the reason and the options that help (the run's
        /// samples then end at the last enclosed output).
        lost: Option<String>,
    },
}

/// A run's samples: `x[row][i]` ≈ x_i(`t[row]`) (the enclosures' midpoints for a verified run,
/// whose `bounds[row][i]` then contains the exact x_i(`t[row]`)).
#[derive(Clone, Debug)]
pub struct SimulationRun {
    pub t: Vec<f64>,
    pub x: Vec<Vec<f64>>,
    pub bounds: Option<Vec<Vec<(f64, f64)>>>,
    pub diagnostics: Diagnostics,
}

fn positive(what: &'static str, value: f64) -> Result<f64, SimError> {
    if value > 0.0 && value.is_finite() {
        Ok(value)
    } else {
        Err(SimError::NotPositive { what, value })
    }
}

/// Resolves `opts` for `dde` (n agents): checks every option and fills in the method's
/// defaults; fails with the first invalid option.
pub fn plan(dde: &Dde, opts: &SimulateOptions) -> Result<Plan, SimError> {
    let t_end = positive("t-end", opts.t_end)?;
    let tol = opts.tol.map(|t| positive("tol", t)).transpose()?;
    let dt = positive("dt", opts.dt.unwrap_or((t_end / 1000.0).max(1e-3)))?;
    if let Some(h) = opts.step {
        positive("step", h)?;
    }
    let max_steps = opts.max_steps.unwrap_or(DEFAULT_MAX_STEPS);
    let max_memory = opts.max_memory.unwrap_or(DEFAULT_MAX_MEMORY);
    let rows = (t_end / dt).floor() + 2.0;
    let verified = opts.method == Method::Verified;
    let ctx = Budget {
        t_end,
        tol,
        out: (rows, row_bytes(dde.n, verified), dt),
        max_steps,
        max_memory,
    };
    let (integrator, steps, bytes) = match opts.method {
        Method::Verified => plan_verified(dde, opts, &ctx)?,
        Method::Rk => plan_rk(dde, opts, &ctx)?,
        method => plan_taylor(dde, opts, method, &ctx)?,
    };
    Ok(Plan {
        integrator,
        t_end,
        dt,
        estimate: Estimate {
            steps,
            bytes,
            max_steps,
            max_memory,
        },
    })
}

/// What every integrator's plan is checked against: the horizon, the tolerance, the output rows
/// (count, bytes per row, spacing) and the caps.
struct Budget {
    t_end: f64,
    tol: Option<f64>,
    out: (f64, f64, f64),
    max_steps: u64,
    max_memory: u64,
}

/// An integrator with its estimated step count (when known up front) and memory.
type Planned = (Integrator, Option<f64>, f64);

/// Where a fixed step `opts.step` came from (for the messages).
fn step_source(opts: &SimulateOptions) -> StepSource {
    if opts.step.is_some() {
        StepSource::Given
    } else {
        StepSource::Default
    }
}

/// The stored past of a fixed step `h` with `per` bytes per step.
fn past(dde: &Dde, h: f64, per: f64) -> (f64, f64, f64) {
    ((dde.tau_max() / h).ceil() + 1.0, per, h)
}

/// The verified integrator: its options, the step count and the memory of its affine forms.
fn plan_verified(dde: &Dde, opts: &SimulateOptions, b: &Budget) -> Result<Planned, SimError> {
    let v = verified_options(dde, opts)?;
    let src = match step_source(opts) {
        StepSource::Default => StepSource::VerifiedDefault,
        s => s,
    };
    let steps = check_steps(dde, b.t_end, v.step, src, b.max_steps)?;
    let per = dde.n as f64 * (v.max_order.max(v.order) + 1) as f64 * aff_bytes(v.pool, dde.n);
    let bytes = check_memory(dde, past(dde, v.step, per), b.out, b.max_memory)?;
    Ok((Integrator::Verified(v), Some(steps), bytes))
}

/// Dormand–Prince: the step count only when a step is fixed.
fn plan_rk(dde: &Dde, opts: &SimulateOptions, b: &Budget) -> Result<Planned, SimError> {
    let (step, src) = (opts.step, step_source(opts));
    let tol = b.tol.unwrap_or(1e-10);
    let steps = step
        .map(|h| check_steps(dde, b.t_end, h, src, b.max_steps))
        .transpose()?;
    let bytes = check_memory(
        dde,
        (0.0, 0.0, step.unwrap_or(f64::NAN)),
        b.out,
        b.max_memory,
    )?;
    let rk = RkOptions {
        rtol: tol,
        atol: tol * 1e-2,
        h_max: step,
    };
    Ok((Integrator::Rk(rk), steps, bytes))
}

/// The Taylor integrators: the delay-aligned grid when the delays allow it (or it is asked for),
/// the adaptive path otherwise.
fn plan_taylor(
    dde: &Dde,
    opts: &SimulateOptions,
    method: Method,
    b: &Budget,
) -> Result<Planned, SimError> {
    let (step, src) = (opts.step, step_source(opts));
    let target = step.unwrap_or_else(|| taylor::default_step(dde));
    let per = dde.n as f64 * (17.0 * 8.0 + 24.0 + 8.0) + 24.0;
    // before building the grid (whose lags are step counts): the stored past at the
    // target step (the grid step is at most the target)
    if method != Method::Adaptive {
        check_memory(dde, past(dde, target, per), b.out, b.max_memory)?;
    }
    let grid = Grid::new(&dde.delays, target);
    match (method, grid) {
        (Method::Grid, Err(e)) => Err(e),
        (Method::Grid | Method::Auto, Ok(grid)) => {
            let steps = check_steps(dde, b.t_end, grid.h, src, b.max_steps)?;
            let bytes = check_memory(dde, past(dde, grid.h, per), b.out, b.max_memory)?;
            let fast = FastOptions {
                order: 16,
                step,
                tol: b.tol.or(Some(1e-13)),
            };
            Ok((Integrator::Grid { opts: fast, grid }, Some(steps), bytes))
        }
        // incommensurate delays (or asked for): the adaptive path
        _ => {
            let steps = step
                .map(|h| check_steps(dde, b.t_end, h, src, b.max_steps))
                .transpose()?;
            let bytes = check_memory(dde, (0.0, 0.0, target), b.out, b.max_memory)?;
            let adaptive = AdaptiveOptions {
                order: 20,
                tol: b.tol.unwrap_or(1e-13),
                h_max: step,
            };
            let fallback = method == Method::Auto;
            Ok((
                Integrator::Adaptive {
                    opts: adaptive,
                    fallback,
                },
                steps,
                bytes,
            ))
        }
    }
}

fn verified_options(dde: &Dde, opts: &SimulateOptions) -> Result<VerifiedOptions, SimError> {
    let step = match opts.step {
        Some(h) => h,
        None => verified::default_step(dde).ok_or(SimError::NoVerifiedStep)?,
    };
    let order = opts.order.unwrap_or(8);
    let pool = opts.symbols.unwrap_or(24 * dde.n);
    if pool < dde.n {
        return Err(SimError::BadOption(format!(
            "--symbols '{pool}': expected an integer number of noise symbols >= {} (the number of agents)",
            dde.n
        )));
    }
    Ok(VerifiedOptions {
        order,
        max_order: opts.max_order.unwrap_or(order.max(16)),
        step,
        pool,
        normalize: true,
    })
}

impl Plan {
    /// The verified path's number of steps (None for the floating-point paths).
    pub fn verified_steps(&self) -> Option<f64> {
        match &self.integrator {
            Integrator::Verified(v) => Some(self.t_end / v.step),
            _ => None,
        }
    }

    /// The number of grid steps of a fixed-grid run (None for the other integrators).
    pub fn grid_steps(&self) -> Option<f64> {
        match &self.integrator {
            Integrator::Grid { grid, .. } => Some(self.t_end / grid.h),
            _ => None,
        }
    }

    /// Integrates `dde` from `hist` as planned, calling `progress(t)` after each step of the
    /// fixed-grid and verified paths. A verified run's bounds contain the exact solution; a
    /// run that loses its enclosure ends at its last enclosed output, with
    /// `Diagnostics::Verified::lost` saying why.
    pub fn run(
        &self,
        dde: &Dde,
        hist: &History,
        progress: &mut dyn FnMut(f64),
    ) -> Result<SimulationRun, SimError> {
        self.run_dense(dde, hist, None, progress)
            .map(|(run, _)| run)
    }

    /// As [`Plan::run`]; a floating-point run also samples its dense output (the step
    /// polynomials) at the increasing times `dense` in [0, t_end] — e.g. a fine grid for a
    /// phase portrait — in the same pass. A verified run returns no dense samples.
    pub fn run_dense(
        &self,
        dde: &Dde,
        hist: &History,
        dense: Option<&[f64]>,
        progress: &mut dyn FnMut(f64),
    ) -> Result<(SimulationRun, Option<taylor::Trajectory>), SimError> {
        let t_end = self.t_end;
        let floating = |mut trs: Vec<taylor::Trajectory>, diag: fn(RunStats) -> Diagnostics| {
            let extra = (trs.len() > 1).then(|| trs.remove(1));
            let tr = trs.remove(0);
            // sample_steps always records the run's statistics; the zero record is never used
            let stats = tr.stats.unwrap_or(RunStats {
                steps: 0,
                h: 0.0,
                order: 0,
                mean_degree: 0.0,
            });
            let run = SimulationRun {
                t: tr.t,
                x: tr.x,
                bounds: None,
                diagnostics: diag(stats),
            };
            (run, extra)
        };
        let grids = self.grids(dense)?;
        match &self.integrator {
            Integrator::Grid { opts, .. } => {
                let trs = sample_steps_at(dde.n, hist, t_end, grids, progress, &mut |obs| {
                    integrate(dde, hist, t_end, opts, obs)
                })?;
                Ok(floating(trs, Diagnostics::Grid))
            }
            Integrator::Adaptive { opts, .. } => {
                let trs = self.capped(dde.n, hist, grids, &mut |obs| {
                    integrate_adaptive(dde, hist, t_end, opts, obs)
                })?;
                Ok(floating(trs, Diagnostics::Adaptive))
            }
            Integrator::Rk(opts) => {
                let trs = self.capped(dde.n, hist, grids, &mut |obs| {
                    integrate_rk(dde, hist, t_end, opts, obs)
                })?;
                Ok(floating(trs, Diagnostics::Rk))
            }
            Integrator::Verified(opts) => {
                let r = verified::enclose_partial(dde, hist, t_end, self.dt, opts, progress)?;
                let x = r
                    .bounds
                    .iter()
                    .map(|row| row.iter().map(|&(l, h)| 0.5 * (l + h)).collect())
                    .collect();
                let run = SimulationRun {
                    t: r.t,
                    x,
                    bounds: Some(r.bounds),
                    diagnostics: Diagnostics::Verified {
                        steps: r.steps,
                        h: r.h,
                        order: r.order,
                        max_degree: r.max_degree,
                        pool: opts.pool,
                        max_width: r.max_width,
                        lost: r.lost,
                    },
                };
                Ok((run, None))
            }
        }
    }
}

impl Plan {
    /// The output times of the CSV rows ([`taylor::output_times`]) and, when given, the dense
    /// times (checked: increasing, within [0, t_end]).
    fn grids(&self, dense: Option<&[f64]>) -> Result<Vec<Vec<f64>>, SimError> {
        step_count(
            "the number of output rows (t-end/dt)",
            (self.t_end / self.dt).floor(),
        )?;
        let mut grids = vec![taylor::output_times(self.t_end, self.dt)];
        if let Some(d) = dense {
            let inside = d.iter().all(|&t| (0.0..=self.t_end).contains(&t));
            if !inside || d.windows(2).any(|w| w[0] >= w[1]) {
                return Err(SimError::BadOption(
                    "dense output times must increase within [0, t-end]".into(),
                ));
            }
            grids.push(d.to_vec());
        }
        Ok(grids)
    }

    /// Samples a variable-step run, stopping it with [`SimError::Limit`] once it takes more
    /// than `--max-steps` steps (their number is not known up front).
    fn capped(
        &self,
        n: usize,
        hist: &History,
        grids: Vec<Vec<f64>>,
        run: &mut taylor::Runner,
    ) -> Result<Vec<taylor::Trajectory>, SimError> {
        let cap = self.estimate.max_steps;
        let mut over: Option<f64> = None;
        let tr = sample_steps_at(n, hist, self.t_end, grids, &mut |_| {}, &mut |obs| {
            let mut count = 0u64;
            run(&mut |jet| {
                count += 1;
                if count > cap {
                    over = Some(jet.t0);
                    return false;
                }
                obs(jet)
            })
        });
        if let Some(t) = over {
            return Err(SimError::Limit(format!(
                "the run took more than --max-steps {cap} steps and was stopped at t = {t:e} of --t-end {}: shorten --t-end, loosen --tol, or raise --max-steps",
                self.t_end
            )));
        }
        tr
    }
}

/// [`plan`] then [`Plan::run`] without progress reports.
pub fn run(dde: &Dde, hist: &History, opts: &SimulateOptions) -> Result<SimulationRun, SimError> {
    plan(dde, opts)?.run(dde, hist, &mut |_| {})
}
