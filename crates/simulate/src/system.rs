//! The delay systems: the three memory kinds of the contract (§2.1) and a few classical test
//! equations, all compiled to a right-hand-side expression ([`Dde`]) that both integrators run.

use super::series::{Expr, Konst, NodeId, Shape};
use super::SimError;

/// The memory kind of a model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// x' = −a x − α f(M) − h(x), M = ∫_0^τ x(t−s) ds.
    Distributed,
    /// d/dt[x − ∫_0^{τ1} g(x(t−s)) ds] = −a x − α f(M) − h(x), M over τ2.
    Pseudoneutral,
    /// d/dt[x − g(x(t−τ1))] = −a x − α f(M) − h(x), M over τ2; needs |γ| < 1.
    Neutral,
}

/// A multi-agent system of one of the three kinds, with floating parameters (each a [`Konst`]
/// that encloses the model's exact value).
#[derive(Clone, Debug)]
pub struct System {
    pub kind: Kind,
    /// Number of agents.
    pub n: usize,
    pub a: Konst,
    /// f'(0).
    pub b: Konst,
    /// Memory window: `tau` (distributed) or `tau2` (pseudoneutral, neutral).
    pub tau: Konst,
    /// g'(0) (unused by the distributed kind).
    pub gamma: Konst,
    /// Trend / momentum delay τ1 (unused by the distributed kind).
    pub tau1: Konst,
    /// C = Dh(0), row-major n × n.
    pub coupling: Vec<Vec<Konst>>,
    /// f(M) = φ_f(b M), h(x) = φ_h(C x), g(x) = φ_g(γ x).
    pub f: Shape,
    pub h: Shape,
    pub g: Shape,
}

impl System {
    /// The distributed kind with tanh nonlinearities.
    pub fn distributed(a: f64, b: f64, tau: f64, coupling: Vec<Vec<f64>>) -> System {
        let n = coupling.len();
        System {
            kind: Kind::Distributed,
            n,
            a: Konst::exact(a),
            b: Konst::exact(b),
            tau: Konst::exact(tau),
            gamma: Konst::exact(0.0),
            tau1: Konst::exact(0.0),
            coupling: coupling
                .into_iter()
                .map(|r| r.into_iter().map(Konst::exact).collect())
                .collect(),
            f: Shape::Tanh,
            h: Shape::Tanh,
            g: Shape::Tanh,
        }
    }

    /// The embedded UAV octahedron (a = b = τ = 1, C = adjacency/4, antipodes 1–3, 2–4, 5–6
    /// uncoupled), as the contract's default model writes it.
    pub fn uav_octahedron() -> System {
        let q = 0.25;
        let antipode = [2usize, 3, 0, 1, 5, 4];
        let c: Vec<Vec<f64>> = (0..6)
            .map(|i| {
                (0..6)
                    .map(|j| if i == j || antipode[i] == j { 0.0 } else { q })
                    .collect()
            })
            .collect();
        System::distributed(1.0, 1.0, 1.0, c)
    }

    /// Checks what the integrators need: positive delays, a square coupling of the right size,
    /// finite parameters, |γ| < 1 for the neutral kind.
    pub fn validate(&self) -> Result<(), SimError> {
        let bad = |m: String| Err(SimError::BadSystem(m));
        if self.n == 0 {
            return bad("the system has no agents".into());
        }
        if self.coupling.len() != self.n || self.coupling.iter().any(|r| r.len() != self.n) {
            return bad(format!("the coupling matrix must be {0} x {0}", self.n));
        }
        let all = [
            ("a", self.a),
            ("b", self.b),
            ("tau", self.tau),
            ("gamma", self.gamma),
            ("tau1", self.tau1),
        ];
        for (name, k) in all {
            if !(k.mid.is_finite() && k.lo.is_finite() && k.hi.is_finite()) {
                return bad(format!("parameter {name} is not finite"));
            }
        }
        let win = if self.kind == Kind::Distributed {
            "tau"
        } else {
            "tau2"
        };
        if self.tau.mid <= 0.0 {
            return bad(format!(
                "the memory window {win} = {} must be positive",
                self.tau.mid
            ));
        }
        if self.kind != Kind::Distributed && self.tau1.mid <= 0.0 {
            return bad(format!(
                "the delay tau1 = {} must be positive",
                self.tau1.mid
            ));
        }
        if self.kind == Kind::Neutral && self.gamma.lo.abs().max(self.gamma.hi.abs()) >= 1.0 {
            return bad(format!(
                "the neutral kind needs |gamma| < 1 (the difference operator x - g(x(t - tau1)) must be stable); gamma = {}",
                self.gamma.mid
            ));
        }
        Ok(())
    }

    /// The largest delay (the history must be given on [−τmax, 0]).
    pub fn tau_max(&self) -> f64 {
        match self.kind {
            Kind::Distributed => self.tau.mid,
            _ => self.tau.mid.max(self.tau1.mid),
        }
    }

    /// The right-hand side at coupling strength α, as an expression.
    pub fn dde(&self, alpha: Konst) -> Result<Dde, SimError> {
        self.validate()?;
        let n = self.n;
        let mut e = Expr::default();
        let mut delays = vec![self.tau];
        let windows = vec![self.tau];
        let window_delay = vec![0usize];
        if self.kind != Kind::Distributed {
            delays.push(self.tau1);
        }
        let xs: Vec<NodeId> = (0..n).map(|i| e.var(i)).collect();
        let neg_alpha = Konst {
            mid: -alpha.mid,
            lo: -alpha.hi,
            hi: -alpha.lo,
        };
        let neg_a = Konst {
            mid: -self.a.mid,
            lo: -self.a.hi,
            hi: -self.a.lo,
        };
        let mut rhs = Vec::with_capacity(n);
        for i in 0..n {
            let m = e.memory(i, 0);
            let bm = e.scale(self.b, m);
            let fm = e.apply(self.f, bm);
            let cx_terms: Vec<(Konst, NodeId)> = (0..n)
                .filter(|&j| self.coupling[i][j] != Konst::exact(0.0))
                .map(|j| (self.coupling[i][j], xs[j]))
                .collect();
            let mut r = e.lin(vec![(neg_a, xs[i]), (neg_alpha, fm)]);
            if !cx_terms.is_empty() {
                let cx = e.lin(cx_terms);
                let hx = e.apply(self.h, cx);
                r = e.sub(r, hx);
            }
            match self.kind {
                Kind::Distributed => {}
                Kind::Pseudoneutral => {
                    let gx_arg = e.scale(self.gamma, xs[i]);
                    let gx = e.apply(self.g, gx_arg);
                    let xd = e.delayed(i, 1);
                    let gd_arg = e.scale(self.gamma, xd);
                    let gd = e.apply(self.g, gd_arg);
                    let trend = e.sub(gx, gd);
                    r = e.add(r, trend);
                }
                Kind::Neutral => {
                    let xd = e.delayed(i, 1);
                    let gd_arg = e.scale(self.gamma, xd);
                    let gd = e.apply(self.g, gd_arg);
                    let dg = e.deriv(gd);
                    r = e.add(r, dg);
                }
            }
            rhs.push(r);
        }
        Dde::new(n, e, rhs, delays, windows, window_delay)
    }
}

/// A delay differential system x' = F(x(t), x(t − τ_d), ∫_0^{w} x(t − s) ds, d/dt g(x(t − τ_d)))
/// as an expression DAG, with its delays and memory windows.
#[derive(Clone, Debug)]
pub struct Dde {
    pub n: usize,
    pub expr: Expr,
    /// `rhs[i]` is the node of x_i'.
    pub rhs: Vec<NodeId>,
    pub delays: Vec<Konst>,
    pub windows: Vec<Konst>,
    /// For each window, the index of the delay equal to it.
    pub window_delay: Vec<usize>,
}

impl Dde {
    /// Checks the expression and the delays (positive, finite, each window also a delay).
    pub fn new(
        n: usize,
        expr: Expr,
        rhs: Vec<NodeId>,
        delays: Vec<Konst>,
        windows: Vec<Konst>,
        window_delay: Vec<usize>,
    ) -> Result<Dde, SimError> {
        for (k, d) in delays.iter().enumerate() {
            if !(d.mid > 0.0 && d.mid.is_finite()) {
                return Err(SimError::BadSystem(format!(
                    "delay {k} = {} must be positive and finite",
                    d.mid
                )));
            }
        }
        if window_delay.len() != windows.len()
            || window_delay
                .iter()
                .zip(&windows)
                .any(|(&d, w)| d >= delays.len() || delays[d] != *w)
        {
            return Err(SimError::BadSystem(
                "every memory window must be listed among the delays".into(),
            ));
        }
        if rhs.len() != n || rhs.iter().any(|&r| r >= expr.nodes.len()) {
            return Err(SimError::BadSystem(
                "one right-hand side per state is needed".into(),
            ));
        }
        expr.check(n, delays.len(), windows.len())
            .map_err(|e| SimError::BadSystem(e.to_string()))?;
        Ok(Dde {
            n,
            expr,
            rhs,
            delays,
            windows,
            window_delay,
        })
    }

    /// The largest delay.
    pub fn tau_max(&self) -> f64 {
        self.delays.iter().map(|d| d.mid).fold(0.0, f64::max)
    }

    /// Mackey–Glass x' = β x(t−τ)/(1 + x(t−τ)^m) − γ x.
    pub fn mackey_glass(beta: Konst, gamma: Konst, m: u32, tau: f64) -> Result<Dde, SimError> {
        let mut e = Expr::default();
        let x = e.var(0);
        let xd = e.delayed(0, 0);
        let p = e.powi(xd, m);
        let one = e.konst(Konst::exact(1.0));
        let den = e.add(one, p);
        let q = e.div(xd, den);
        let neg_g = Konst {
            mid: -gamma.mid,
            lo: -gamma.hi,
            hi: -gamma.lo,
        };
        let r = e.lin(vec![(beta, q), (neg_g, x)]);
        Dde::new(1, e, vec![r], vec![Konst::exact(tau)], vec![], vec![])
    }

    /// Wright's equation x' = −α x(t−1)(1 + x).
    pub fn wright(alpha: Konst) -> Result<Dde, SimError> {
        let mut e = Expr::default();
        let x = e.var(0);
        let xd = e.delayed(0, 0);
        let one = e.konst(Konst::exact(1.0));
        let s = e.add(one, x);
        let p = e.mul(xd, s);
        let neg = Konst {
            mid: -alpha.mid,
            lo: -alpha.hi,
            hi: -alpha.lo,
        };
        let r = e.scale(neg, p);
        Dde::new(1, e, vec![r], vec![Konst::exact(1.0)], vec![], vec![])
    }

    /// The scalar linear distributed-delay equation x' = −a x − α ∫_0^τ x(t−s) ds.
    pub fn linear_distributed(a: Konst, alpha: Konst, tau: f64) -> Result<Dde, SimError> {
        let mut e = Expr::default();
        let x = e.var(0);
        let m = e.memory(0, 0);
        let na = Konst {
            mid: -a.mid,
            lo: -a.hi,
            hi: -a.lo,
        };
        let nal = Konst {
            mid: -alpha.mid,
            lo: -alpha.hi,
            hi: -alpha.lo,
        };
        let r = e.lin(vec![(na, x), (nal, m)]);
        let t = Konst::exact(tau);
        Dde::new(1, e, vec![r], vec![t], vec![t], vec![0])
    }
}

/// Encloses an exact rational by doubles: `mid` is the nearest double, `[lo, hi]` the
/// rounded-down and rounded-up doubles (equal to `mid` when `q` is a double).
pub fn konst_of(q: &rug::Rational) -> Konst {
    use rug::float::Round;
    use rug::Float;
    let mid = Float::with_val(53, q).to_f64();
    let lo = Float::with_val_round(53, q, Round::Down).0.to_f64();
    let hi = Float::with_val_round(53, q, Round::Up).0.to_f64();
    Konst { mid, lo, hi }
}

fn shape_of(f: hopfcert_model::OddFn) -> Shape {
    match f {
        hopfcert_model::OddFn::Tanh => Shape::Tanh,
        hopfcert_model::OddFn::Linear => Shape::Linear,
        hopfcert_model::OddFn::Sin => Shape::Sin,
        hopfcert_model::OddFn::Atan => Shape::Atan,
    }
}

impl System {
    /// The system of a model file: its kind, parameters (enclosed by doubles), network and
    /// nonlinearities. Fails for the quasipolynomial kind and for models without `[network]`.
    pub fn from_model(m: &hopfcert_model::Model) -> Result<System, SimError> {
        use hopfcert_model::Kind as MK;
        let kind = match m.kind {
            MK::Distributed => Kind::Distributed,
            MK::Pseudoneutral => Kind::Pseudoneutral,
            MK::Neutral => Kind::Neutral,
            MK::Quasipolynomial => {
                return Err(SimError::BadSystem(format!(
                    "model '{}' is of the quasipolynomial kind: it has a characteristic function but no delay equation to simulate",
                    m.name
                )))
            }
        };
        let net = m.network.as_ref().ok_or_else(|| {
            SimError::BadSystem(format!(
                "model '{}' has no [network]: simulate needs the agents and the coupling matrix",
                m.name
            ))
        })?;
        let get = |name: &str| -> Result<Konst, SimError> {
            m.params.get(name).map(konst_of).ok_or_else(|| {
                SimError::BadSystem(format!("model '{}' lacks parameter {name}", m.name))
            })
        };
        let (tau, gamma, tau1) = match kind {
            Kind::Distributed => (get("tau")?, Konst::exact(0.0), Konst::exact(0.0)),
            _ => (get("tau2")?, get("gamma")?, get("tau1")?),
        };
        let sys = System {
            kind,
            n: net.agents,
            a: get("a")?,
            b: get("b")?,
            tau,
            gamma,
            tau1,
            coupling: net
                .coupling
                .iter()
                .map(|r| r.iter().map(konst_of).collect())
                .collect(),
            f: shape_of(m.nonlinearity.f),
            h: shape_of(m.nonlinearity.h),
            g: shape_of(m.nonlinearity.g),
        };
        sys.validate()?;
        Ok(sys)
    }
}
