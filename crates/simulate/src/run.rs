//! The typed facade of the simulate stage: a system's [`Dde`], a [`History`] and
//! [`SimulateOptions`] in, a [`SimulationRun`] (a sampled trajectory, or verified enclosures)
//! out. [`plan`] resolves the options (the method dispatch between the fixed-grid Taylor,
//! adaptive Taylor, Runge–Kutta and verified integrators, with their defaults); [`Plan::run`]
//! integrates; [`run`] does both.

use super::adaptive::{integrate_adaptive, AdaptiveOptions};
use super::history::History;
use super::rk::{integrate_rk, RkOptions};
use super::system::Dde;
use super::taylor::{self, sample_steps, sample_with, FastOptions, Grid, RunStats};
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
}

/// A resolved run: the integrator with all its options, the end time and output spacing.
#[derive(Clone, Debug)]
pub struct Plan {
    pub integrator: Integrator,
    pub t_end: f64,
    pub dt: f64,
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
    let step = opts.step;
    let integrator = match opts.method {
        Method::Verified => Integrator::Verified(verified_options(dde, opts)?),
        Method::Rk => {
            let tol = tol.unwrap_or(1e-10);
            Integrator::Rk(RkOptions {
                rtol: tol,
                atol: tol * 1e-2,
                h_max: step,
            })
        }
        method => {
            let grid = Grid::new(
                &dde.delays,
                step.unwrap_or_else(|| taylor::default_step(dde)),
            );
            match (method, grid) {
                (Method::Grid, Err(e)) => return Err(e),
                (Method::Grid | Method::Auto, Ok(grid)) => Integrator::Grid {
                    opts: FastOptions {
                        order: 16,
                        step,
                        tol: tol.or(Some(1e-13)),
                    },
                    grid,
                },
                // incommensurate delays (or asked for): the adaptive path
                _ => Integrator::Adaptive {
                    opts: AdaptiveOptions {
                        order: 20,
                        tol: tol.unwrap_or(1e-13),
                        h_max: step,
                    },
                    fallback: method == Method::Auto,
                },
            }
        }
    };
    Ok(Plan {
        integrator,
        t_end,
        dt,
    })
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
    })
}

impl Plan {
    /// The number of grid steps of a fixed-grid run (None for the other integrators).
    pub fn grid_steps(&self) -> Option<f64> {
        match &self.integrator {
            Integrator::Grid { grid, .. } => Some(self.t_end / grid.h),
            _ => None,
        }
    }

    /// Integrates `dde` from `hist` as planned, calling `progress(t)` after each step of the
    /// fixed-grid path. A verified run's bounds contain the exact solution; a run that loses
    /// its enclosure fails with [`SimError::EnclosureLost`].
    pub fn run(
        &self,
        dde: &Dde,
        hist: &History,
        progress: &mut dyn FnMut(f64),
    ) -> Result<SimulationRun, SimError> {
        let (t_end, dt) = (self.t_end, self.dt);
        let floating = |tr: taylor::Trajectory, diag: fn(RunStats) -> Diagnostics| {
            // sample_steps always records the run's statistics; the zero record is never used
            let stats = tr.stats.unwrap_or(RunStats {
                steps: 0,
                h: 0.0,
                order: 0,
                mean_degree: 0.0,
            });
            SimulationRun {
                t: tr.t,
                x: tr.x,
                bounds: None,
                diagnostics: diag(stats),
            }
        };
        match &self.integrator {
            Integrator::Grid { opts, .. } => {
                let tr = sample_with(dde, hist, t_end, dt, opts, progress)?;
                Ok(floating(tr, Diagnostics::Grid))
            }
            Integrator::Adaptive { opts, .. } => {
                let tr = sample_steps(dde.n, hist, t_end, dt, &mut |_| {}, &mut |obs| {
                    integrate_adaptive(dde, hist, t_end, opts, obs)
                })?;
                Ok(floating(tr, Diagnostics::Adaptive))
            }
            Integrator::Rk(opts) => {
                let tr = sample_steps(dde.n, hist, t_end, dt, &mut |_| {}, &mut |obs| {
                    integrate_rk(dde, hist, t_end, opts, obs)
                })?;
                Ok(floating(tr, Diagnostics::Rk))
            }
            Integrator::Verified(opts) => {
                let r = verified::enclose(dde, hist, t_end, dt, opts)?;
                let x = r
                    .bounds
                    .iter()
                    .map(|row| row.iter().map(|&(l, h)| 0.5 * (l + h)).collect())
                    .collect();
                Ok(SimulationRun {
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
                    },
                })
            }
        }
    }
}

/// [`plan`] then [`Plan::run`] without progress reports.
pub fn run(dde: &Dde, hist: &History, opts: &SimulateOptions) -> Result<SimulationRun, SimError> {
    plan(dde, opts)?.run(dde, hist, &mut |_| {})
}
