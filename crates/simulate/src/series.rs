//! Taylor-coefficient arithmetic shared by the fast and the verified integrators.
//!
//! A right-hand side is a small expression DAG ([`Expr`]); its Taylor coefficients on a step are
//! produced one order at a time by the automatic-differentiation recurrences below (products,
//! quotients, tanh via y' = (1 − y²)u', sin/cos pairs, atan via (1 + u²) y' = u'). The recurrences
//! are generic over [`Coeff`], so the same code runs on `f64` (fast mode) and on affine forms
//! (verified mode).

use hopfcert_interval::{next_down, next_up};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A constant of the equation: a float for fast mode and an enclosing interval `[lo, hi]` for
/// verified mode (`lo <= value <= hi`, with `lo == hi` when the value is a double).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Konst {
    pub mid: f64,
    pub lo: f64,
    pub hi: f64,
}

impl Konst {
    /// The double `x`, exactly.
    pub fn exact(x: f64) -> Konst {
        Konst {
            mid: x,
            lo: x,
            hi: x,
        }
    }
    /// A constant known to lie in `[lo, hi]`, used as `mid` in fast mode.
    pub fn enclosed(mid: f64, lo: f64, hi: f64) -> Konst {
        Konst { mid, lo, hi }
    }
    /// The decimal (or any real) `x` whose double is `mid`: encloses it by one ulp either side
    /// (the double nearest to a real is within half an ulp of it).
    pub fn near(x: f64) -> Konst {
        Konst {
            mid: x,
            lo: next_down(x),
            hi: next_up(x),
        }
    }
}

/// A scalar ring in which Taylor coefficients are computed.
pub trait Coeff:
    Clone
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    fn zero() -> Self;
    fn konst(k: &Konst) -> Self;
    /// `self * m` for an integer m.
    fn mul_int(&self, m: i64) -> Self;
    /// `self / m` for an integer m ≠ 0.
    fn div_int(&self, m: i64) -> Self;
    fn tanh(&self) -> Self;
    fn sin(&self) -> Self;
    fn cos(&self) -> Self;
    fn atan(&self) -> Self;
}

impl Coeff for f64 {
    fn zero() -> f64 {
        0.0
    }
    fn konst(k: &Konst) -> f64 {
        k.mid
    }
    fn mul_int(&self, m: i64) -> f64 {
        self * m as f64
    }
    fn div_int(&self, m: i64) -> f64 {
        self / m as f64
    }
    fn tanh(&self) -> f64 {
        f64::tanh(*self)
    }
    fn sin(&self) -> f64 {
        f64::sin(*self)
    }
    fn cos(&self) -> f64 {
        f64::cos(*self)
    }
    fn atan(&self) -> f64 {
        f64::atan(*self)
    }
}

/// An odd nonlinearity φ applied elementwise to an argument that the caller has already scaled
/// (f(M) = φ(b M), h(x) = φ(C x), g(x) = φ(γ x)); each has φ(0) = 0, φ'(0) = 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// φ(u) = u.
    Linear,
    /// φ(u) = tanh u.
    Tanh,
    /// φ(u) = sin u.
    Sin,
    /// φ(u) = atan u.
    Atan,
}

impl Shape {
    /// Parses a model's nonlinearity name.
    pub fn parse(s: &str) -> Option<Shape> {
        match s.trim() {
            "linear" => Some(Shape::Linear),
            "tanh" => Some(Shape::Tanh),
            "sin" => Some(Shape::Sin),
            "atan" | "arctan" => Some(Shape::Atan),
            _ => None,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Shape::Linear => "linear",
            Shape::Tanh => "tanh",
            Shape::Sin => "sin",
            Shape::Atan => "atan",
        }
    }
    /// φ(u) in floating point.
    pub fn eval(self, u: f64) -> f64 {
        match self {
            Shape::Linear => u,
            Shape::Tanh => u.tanh(),
            Shape::Sin => u.sin(),
            Shape::Atan => u.atan(),
        }
    }
    /// A bound L with |φ'(u)| ≤ L for all real u.
    pub fn lipschitz(self) -> f64 {
        1.0
    }
}

/// Index of a node in an [`Expr`].
pub type NodeId = usize;

/// One node of a right-hand-side expression.
#[derive(Clone, Debug, PartialEq)]
pub enum Node {
    Const(Konst),
    /// x_i(t).
    Var(usize),
    /// `x_i(t − delays[d])`.
    Delayed(usize, usize),
    /// `∫_0^{windows[w]} x_i(t − s) ds`.
    Memory(usize, usize),
    Add(NodeId, NodeId),
    Sub(NodeId, NodeId),
    Mul(NodeId, NodeId),
    Div(NodeId, NodeId),
    Neg(NodeId),
    /// c · u.
    Scale(Konst, NodeId),
    /// Σ c_j u_j.
    Lin(Vec<(Konst, NodeId)>),
    Apply(Shape, NodeId),
    /// d/dt of a node that depends on delayed values only (the neutral term).
    Deriv(NodeId),
}

/// A DAG of [`Node`]s in topological order (children before parents).
#[derive(Clone, Debug, Default)]
pub struct Expr {
    pub nodes: Vec<Node>,
}

impl Expr {
    pub fn push(&mut self, n: Node) -> NodeId {
        self.nodes.push(n);
        self.nodes.len() - 1
    }
    pub fn konst(&mut self, k: Konst) -> NodeId {
        self.push(Node::Const(k))
    }
    pub fn var(&mut self, i: usize) -> NodeId {
        self.push(Node::Var(i))
    }
    pub fn delayed(&mut self, i: usize, d: usize) -> NodeId {
        self.push(Node::Delayed(i, d))
    }
    pub fn memory(&mut self, i: usize, w: usize) -> NodeId {
        self.push(Node::Memory(i, w))
    }
    pub fn add(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.push(Node::Add(a, b))
    }
    pub fn sub(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.push(Node::Sub(a, b))
    }
    pub fn mul(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.push(Node::Mul(a, b))
    }
    pub fn div(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.push(Node::Div(a, b))
    }
    pub fn neg(&mut self, a: NodeId) -> NodeId {
        self.push(Node::Neg(a))
    }
    pub fn scale(&mut self, c: Konst, a: NodeId) -> NodeId {
        self.push(Node::Scale(c, a))
    }
    pub fn lin(&mut self, terms: Vec<(Konst, NodeId)>) -> NodeId {
        self.push(Node::Lin(terms))
    }
    pub fn apply(&mut self, s: Shape, a: NodeId) -> NodeId {
        self.push(Node::Apply(s, a))
    }
    pub fn deriv(&mut self, a: NodeId) -> NodeId {
        self.push(Node::Deriv(a))
    }
    /// u^m for m ≥ 1 by repeated squaring (products only, so no division by u(t)).
    pub fn powi(&mut self, u: NodeId, m: u32) -> NodeId {
        assert!(m >= 1);
        let mut result: Option<NodeId> = None;
        let mut base = u;
        let mut e = m;
        loop {
            if e & 1 == 1 {
                result = Some(match result {
                    None => base,
                    Some(r) => self.mul(r, base),
                });
            }
            e >>= 1;
            if e == 0 {
                break;
            }
            base = self.mul(base, base);
        }
        // m ≥ 1 (asserted above): its highest set bit assigns `result`
        result.unwrap_or(u)
    }

    /// For each node, whether it depends on delayed values and constants only (then all its
    /// Taylor coefficients on a step are known before the step is computed).
    pub fn delayed_only(&self) -> Vec<bool> {
        let mut d = vec![false; self.nodes.len()];
        for (k, node) in self.nodes.iter().enumerate() {
            d[k] = match node {
                Node::Const(_) | Node::Delayed(..) => true,
                Node::Var(_) | Node::Memory(..) => false,
                Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) => {
                    d[*a] && d[*b]
                }
                Node::Neg(a) | Node::Scale(_, a) | Node::Apply(_, a) => d[*a],
                Node::Lin(t) => t.iter().all(|(_, a)| d[*a]),
                // evaluated in step with the state: its order k needs its child's order k + 1
                Node::Deriv(_) => false,
            };
        }
        d
    }

    /// Checks the structural rules: children precede parents, `Deriv` only of delayed-only nodes,
    /// indices in range. Returns the first violation.
    pub fn check(&self, n: usize, ndelays: usize, nwindows: usize) -> Result<(), GraphError> {
        let d = self.delayed_only();
        for (k, node) in self.nodes.iter().enumerate() {
            let kids: Vec<NodeId> = match node {
                Node::Const(_) => vec![],
                Node::Var(i) => {
                    if *i >= n {
                        return Err(GraphError::StateIndex { node: k, index: *i });
                    }
                    vec![]
                }
                Node::Delayed(i, j) => {
                    if *i >= n || *j >= ndelays {
                        return Err(GraphError::DelayedIndex { node: k });
                    }
                    vec![]
                }
                Node::Memory(i, j) => {
                    if *i >= n || *j >= nwindows {
                        return Err(GraphError::MemoryIndex { node: k });
                    }
                    vec![]
                }
                Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) => {
                    vec![*a, *b]
                }
                Node::Neg(a) | Node::Scale(_, a) | Node::Apply(_, a) => vec![*a],
                Node::Lin(t) => t.iter().map(|(_, a)| *a).collect(),
                Node::Deriv(a) => {
                    if !d[*a] {
                        return Err(GraphError::DerivOfState { node: k });
                    }
                    vec![*a]
                }
            };
            if kids.iter().any(|&c| c >= k) {
                return Err(GraphError::ChildAfterParent { node: k });
            }
        }
        Ok(())
    }
}

/// A violation of the expression graph's structural rules ([`Expr::check`]).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum GraphError {
    #[error("node {node}: state index {index} out of range")]
    StateIndex { node: usize, index: usize },
    #[error("node {node}: delayed index out of range")]
    DelayedIndex { node: usize },
    #[error("node {node}: memory index out of range")]
    MemoryIndex { node: usize },
    #[error("node {node}: d/dt of a term that is not delayed-only")]
    DerivOfState { node: usize },
    #[error("node {node}: child after parent")]
    ChildAfterParent { node: usize },
}

/// Σ_{i=0}^{k} a_i b_{k−i}.
pub fn conv<T: Coeff>(a: &[T], b: &[T], k: usize) -> T {
    let mut s = a[0].clone() * b[k].clone();
    for i in 1..=k {
        s = s + a[i].clone() * b[k - i].clone();
    }
    s
}

/// Coefficient k of y = φ(u), given u_0..u_k, y_0..y_{k−1} and the auxiliary series
/// (w = 1 − y² for tanh, cos u for sin, 1 + u² for atan; unused for linear) up to k − 1;
/// writes y_k and aux_k.
pub fn shape_coef<T: Coeff>(s: Shape, u: &[T], y: &mut [T], aux: &mut [T], k: usize) {
    match s {
        Shape::Linear => {
            y[k] = u[k].clone();
        }
        Shape::Tanh => {
            if k == 0 {
                y[0] = u[0].tanh();
            } else {
                // k y_k = Σ_{j=1}^{k} j u_j w_{k−j}
                let mut acc = u[1].clone() * aux[k - 1].clone();
                for j in 2..=k {
                    acc = acc + u[j].mul_int(j as i64) * aux[k - j].clone();
                }
                y[k] = acc.div_int(k as i64);
            }
            // w = 1 − y²; w_0 = 1 − y_0², w_k = −Σ y_i y_{k−i}
            let sq = conv(y, y, k);
            aux[k] = if k == 0 {
                T::konst(&Konst::exact(1.0)) - sq
            } else {
                -sq
            };
        }
        Shape::Sin => {
            // y = sin u, c = cos u: k y_k = Σ j u_j c_{k−j}; k c_k = −Σ j u_j y_{k−j}
            if k == 0 {
                y[0] = u[0].sin();
                aux[0] = u[0].cos();
            } else {
                let mut ys = u[1].clone() * aux[k - 1].clone();
                let mut cs = u[1].clone() * y[k - 1].clone();
                for j in 2..=k {
                    let uj = u[j].mul_int(j as i64);
                    ys = ys + uj.clone() * aux[k - j].clone();
                    cs = cs + uj * y[k - j].clone();
                }
                y[k] = ys.div_int(k as i64);
                aux[k] = -cs.div_int(k as i64);
            }
        }
        Shape::Atan => {
            // q = 1 + u², q y' = u': k q_0 y_k = k u_k − Σ_{j=1}^{k−1} j y_j q_{k−j}
            let sq = conv(u, u, k);
            aux[k] = if k == 0 {
                T::konst(&Konst::exact(1.0)) + sq
            } else {
                sq
            };
            if k == 0 {
                y[0] = u[0].atan();
            } else {
                let mut acc = u[k].mul_int(k as i64);
                for j in 1..k {
                    acc = acc - y[j].mul_int(j as i64) * aux[k - j].clone();
                }
                y[k] = acc / aux[0].mul_int(k as i64);
            }
        }
    }
}

/// Workspace holding the Taylor coefficients of every node of an expression on one step.
#[derive(Clone, Debug)]
pub struct Tape<T> {
    pub order: usize,
    /// `vals[node][k]`
    pub vals: Vec<Vec<T>>,
    pub aux: Vec<Vec<T>>,
    pub delayed_only: Vec<bool>,
}

/// What a step knows before it starts: the step length (in the scaled variable σ = s/h the
/// coefficients are those of σ^k), the delayed jets and the memory values at the step's start.
pub trait StepInputs<T> {
    /// Coefficient k of `x_i(t − delays[d])` on this step (known for every k ≤ order).
    fn delayed(&self, i: usize, d: usize, k: usize) -> T;
    /// Value at the step's start of `∫_0^{windows[w]} x_i(t − s) ds`.
    fn memory0(&self, i: usize, w: usize) -> T;
    /// The delay index whose lag equals `windows[w]` (the memory's derivative is x − x(t − w)).
    fn window_delay(&self, w: usize) -> usize;
    /// The step length h as a coefficient (exact double for verified mode).
    fn h(&self) -> T;
}

impl<T: Coeff> Tape<T> {
    pub fn new(expr: &Expr, order: usize) -> Tape<T> {
        let m = expr.nodes.len();
        Tape {
            order,
            vals: vec![vec![T::zero(); order + 2]; m],
            aux: vec![vec![T::zero(); order + 2]; m],
            delayed_only: expr.delayed_only(),
        }
    }

    /// Sets the degree computed by the next [`Tape::step`]; returns false (and changes nothing)
    /// when the workspace was allocated for a smaller degree.
    pub fn set_order(&mut self, order: usize) -> bool {
        if self.vals.iter().any(|v| v.len() < order + 2) {
            return false;
        }
        self.order = order;
        true
    }

    fn eval_node(
        &mut self,
        expr: &Expr,
        id: NodeId,
        k: usize,
        x: &[Vec<T>],
        inp: &dyn StepInputs<T>,
    ) {
        let v = match &expr.nodes[id] {
            Node::Const(c) => {
                if k == 0 {
                    T::konst(c)
                } else {
                    T::zero()
                }
            }
            Node::Var(i) => x[*i][k].clone(),
            Node::Delayed(i, d) => inp.delayed(*i, *d, k),
            Node::Memory(i, w) => {
                if k == 0 {
                    inp.memory0(*i, *w)
                } else {
                    let d = inp.window_delay(*w);
                    (inp.h() * (x[*i][k - 1].clone() - inp.delayed(*i, d, k - 1))).div_int(k as i64)
                }
            }
            Node::Add(a, b) => self.vals[*a][k].clone() + self.vals[*b][k].clone(),
            Node::Sub(a, b) => self.vals[*a][k].clone() - self.vals[*b][k].clone(),
            Node::Mul(a, b) => conv(&self.vals[*a], &self.vals[*b], k),
            Node::Div(a, b) => {
                // y = a / b: y_k = (a_k − Σ_{j=1}^{k} b_j y_{k−j}) / b_0
                let mut acc = self.vals[*a][k].clone();
                for j in 1..=k {
                    acc = acc - self.vals[*b][j].clone() * self.vals[id][k - j].clone();
                }
                acc / self.vals[*b][0].clone()
            }
            Node::Neg(a) => -self.vals[*a][k].clone(),
            Node::Scale(c, a) => T::konst(c) * self.vals[*a][k].clone(),
            Node::Lin(t) => {
                let mut acc = T::zero();
                for (c, a) in t {
                    acc = acc + T::konst(c) * self.vals[*a][k].clone();
                }
                acc
            }
            Node::Apply(s, a) => {
                let s = *s;
                let (lo, hi) = self.vals.split_at_mut(id);
                let u = &lo[*a];
                shape_coef(s, u, &mut hi[0], &mut self.aux[id], k);
                return;
            }
            Node::Deriv(a) => {
                // d/dt in the scaled variable: coefficient k is (k+1) a_{k+1} / h
                self.vals[*a][k + 1].mul_int(k as i64 + 1) / inp.h()
            }
        };
        self.vals[id][k] = v;
    }

    /// Computes the Taylor coefficients x_i[0..=order] (in σ) of the solution on one step:
    /// `x[i][0]` must hold the initial values; on return `x[i][k]` holds coefficient k, the exact
    /// Taylor coefficients of the solution of the step's ODE given the delayed jets (up to the
    /// rounding of `T`). `rhs[i]` is the node of x_i'.
    pub fn step(&mut self, expr: &Expr, rhs: &[NodeId], x: &mut [Vec<T>], inp: &dyn StepInputs<T>) {
        self.step_until(expr, rhs, x, inp, &|_, _| false);
    }

    /// As [`Tape::step`], but stops after coefficient k + 1 when `stop(x, k + 1)` is true,
    /// zeroing the coefficients above it; returns the degree used.
    pub fn step_until(
        &mut self,
        expr: &Expr,
        rhs: &[NodeId],
        x: &mut [Vec<T>],
        inp: &dyn StepInputs<T>,
        stop: &dyn Fn(&[Vec<T>], usize) -> bool,
    ) -> usize {
        let nn = expr.nodes.len();
        let order = self.order;
        // delayed-only nodes run one order ahead (for Deriv)
        for id in 0..nn {
            if self.delayed_only[id] {
                self.eval_node(expr, id, 0, x, inp);
            }
        }
        let h = inp.h();
        for k in 0..order {
            for id in 0..nn {
                if self.delayed_only[id] {
                    self.eval_node(expr, id, k + 1, x, inp);
                } else {
                    self.eval_node(expr, id, k, x, inp);
                }
            }
            for (i, &r) in rhs.iter().enumerate() {
                x[i][k + 1] = (h.clone() * self.vals[r][k].clone()).div_int(k as i64 + 1);
            }
            if k + 1 < order && stop(x, k + 1) {
                for xi in x.iter_mut() {
                    for c in xi[k + 2..].iter_mut() {
                        *c = T::zero();
                    }
                }
                return k + 1;
            }
        }
        order
    }

    /// Evaluates every node at order k only (coefficients below k must be present): used by the
    /// verified mode to evaluate the right-hand side's k-th coefficient over a whole step.
    pub fn eval_order(&mut self, expr: &Expr, k: usize, x: &[Vec<T>], inp: &dyn StepInputs<T>) {
        for id in 0..expr.nodes.len() {
            self.eval_node(expr, id, k, x, inp);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct NoInputs;
    impl StepInputs<f64> for NoInputs {
        fn delayed(&self, _: usize, _: usize, _: usize) -> f64 {
            0.0
        }
        fn memory0(&self, _: usize, _: usize) -> f64 {
            0.0
        }
        fn window_delay(&self, _: usize) -> usize {
            0
        }
        fn h(&self) -> f64 {
            1.0
        }
    }

    fn series_of(shape: Shape, u: &[f64]) -> Vec<f64> {
        let n = u.len();
        let mut y = vec![0.0; n];
        let mut aux = vec![0.0; n];
        for k in 0..n {
            shape_coef(shape, u, &mut y, &mut aux, k);
        }
        y
    }

    #[test]
    fn tanh_sin_atan_of_linear_argument_match_known_expansions() {
        // u = t: tanh t = t − t³/3 + 2t⁵/15 − 17t⁷/315; sin t = t − t³/6 + t⁵/120; atan t = t − t³/3 + t⁵/5
        let u = [0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let t = series_of(Shape::Tanh, &u);
        let want = [
            0.0,
            1.0,
            0.0,
            -1.0 / 3.0,
            0.0,
            2.0 / 15.0,
            0.0,
            -17.0 / 315.0,
        ];
        for k in 0..8 {
            assert!((t[k] - want[k]).abs() < 1e-15, "tanh {k}");
        }
        let s = series_of(Shape::Sin, &u);
        let want = [
            0.0,
            1.0,
            0.0,
            -1.0 / 6.0,
            0.0,
            1.0 / 120.0,
            0.0,
            -1.0 / 5040.0,
        ];
        for k in 0..8 {
            assert!((s[k] - want[k]).abs() < 1e-15, "sin {k}");
        }
        let a = series_of(Shape::Atan, &u);
        let want = [0.0, 1.0, 0.0, -1.0 / 3.0, 0.0, 0.2, 0.0, -1.0 / 7.0];
        for k in 0..8 {
            assert!((a[k] - want[k]).abs() < 1e-15, "atan {k}");
        }
    }

    #[test]
    fn tanh_series_at_nonzero_point_matches_finite_sum() {
        // u = 0.3 + 0.7 t − 0.2 t²; compare the series of tanh(u(t)) with values at small t
        let mut u = vec![0.0; 14];
        u[0] = 0.3;
        u[1] = 0.7;
        u[2] = -0.2;
        let y = series_of(Shape::Tanh, &u);
        for &t in &[0.05f64, 0.1, -0.08] {
            let direct = (0.3 + 0.7 * t - 0.2 * t * t).tanh();
            let sum: f64 = y
                .iter()
                .enumerate()
                .map(|(k, c)| c * t.powi(k as i32))
                .sum();
            assert!((direct - sum).abs() < 1e-14, "t = {t}: {direct} vs {sum}");
        }
    }

    #[test]
    fn ode_step_reproduces_exponential() {
        // x' = −2x, x(0) = 1 on a unit step: coefficients (−2)^k / k!
        let mut e = Expr::default();
        let x = e.var(0);
        let r = e.scale(Konst::exact(-2.0), x);
        let mut tape = Tape::<f64>::new(&e, 20);
        let mut xs = vec![vec![0.0; 21]];
        xs[0][0] = 1.0;
        tape.step(&e, &[r], &mut xs, &NoInputs);
        let sum: f64 = xs[0].iter().sum();
        assert!((sum - (-2.0f64).exp()).abs() < 1e-12);
    }

    #[test]
    fn powi_and_division_recurrences() {
        // x' = 1/(1 + x^3) style check: y = u^5 / (1 + u^2) with u = 1 + t, compare at t = 0.1
        let mut e = Expr::default();
        let x = e.var(0);
        let p = e.powi(x, 5);
        let one = e.konst(Konst::exact(1.0));
        let x2 = e.mul(x, x);
        let den = e.add(one, x2);
        let q = e.div(p, den);
        let mut tape = Tape::<f64>::new(&e, 12);
        let xs = vec![{
            let mut v = vec![0.0; 13];
            v[0] = 1.0;
            v[1] = 1.0;
            v
        }];
        for k in 0..=12 {
            tape.eval_order(&e, k, &xs, &NoInputs);
        }
        let t: f64 = 0.1;
        let sum: f64 = tape.vals[q]
            .iter()
            .take(13)
            .enumerate()
            .map(|(k, c)| c * t.powi(k as i32))
            .sum();
        let direct = 1.1f64.powi(5) / (1.0 + 1.21);
        assert!((sum - direct).abs() < 1e-12, "{sum} vs {direct}");
        assert!(e.check(1, 0, 0).is_ok());
    }
}
