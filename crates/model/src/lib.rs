//! Model files: parsing, kinds, exact parameters, components, the embedded default model.
//!
//! A model file (TOML, contract §2) names a kind, exact parameters, optionally a symmetric network
//! and/or explicit isotypic components. [`Model::charfn`] turns a component into its characteristic
//! function in the term language of [`hopfcert_charfn`], built from the exact parameters — the three
//! memory kinds are written as data (a list of terms), and the fourth kind, `quasipolynomial`, lets a
//! file give any such list itself. Nothing here evaluates anything: every number stays an exact
//! rational (or a rational interval) until the arithmetic stage encloses it.
//!
//! Every failure on user input is a [`ModelError`] naming the file, the TOML key path and, when
//! known, the line and column; parsing never panics.

use hopfcert_charfn::{CharFn, Kernel, RatInterval, Term};
use rug::Rational;
use std::collections::BTreeMap;
use std::fmt;
use std::path::Path;

mod components;
pub mod expr;
pub mod number;
mod parse;
pub mod perm;
pub mod principal;
mod tree;

pub use components::{derive_components, nullity};
pub use principal::{principal_part, PrincipalPart};

/// The embedded default model (the dissertation's UAV octahedron, one axis), verbatim.
pub const DEFAULT_MODEL_TOML: &str = include_str!("../../../examples/uav_octahedron.toml");
/// The origin string used in errors and records for the embedded default model.
pub const DEFAULT_MODEL_ORIGIN: &str = "<embedded default model: examples/uav_octahedron.toml>";

/// The memory kind of a model: which characteristic function each component has (contract §2.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// `λ + a_j + α b (1 − e^{−λτ})/λ`.
    Distributed,
    /// `λ + γ(e^{−λτ1} − 1) + a_j + α b (1 − e^{−λτ2})/λ`.
    Pseudoneutral,
    /// `λ(1 − γ e^{−λτ1}) + a_j + α b (1 − e^{−λτ2})/λ`.
    Neutral,
    /// Any list of terms `c(α) λ^k K(λ)` given in the file (see README, "Model files").
    Quasipolynomial,
}

impl Kind {
    /// All kinds, in the order the contract lists them.
    pub const ALL: [Kind; 4] = [
        Kind::Distributed,
        Kind::Pseudoneutral,
        Kind::Neutral,
        Kind::Quasipolynomial,
    ];

    /// The spelling in model files (`kind = "..."`).
    pub fn as_str(self) -> &'static str {
        match self {
            Kind::Distributed => "distributed",
            Kind::Pseudoneutral => "pseudoneutral",
            Kind::Neutral => "neutral",
            Kind::Quasipolynomial => "quasipolynomial",
        }
    }

    /// The kind spelled `s`, if any.
    pub fn from_name(s: &str) -> Option<Kind> {
        Kind::ALL.into_iter().find(|k| k.as_str() == s)
    }

    /// The parameters the kind requires (exactly these; the quasipolynomial kind takes any names).
    pub fn parameter_names(self) -> &'static [&'static str] {
        match self {
            Kind::Distributed => &["a", "b", "tau"],
            Kind::Pseudoneutral | Kind::Neutral => &["a", "b", "gamma", "tau1", "tau2"],
            Kind::Quasipolynomial => &[],
        }
    }
}

impl fmt::Display for Kind {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The exact parameters of a model, by name.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Params {
    values: BTreeMap<String, Rational>,
}

impl Params {
    /// The parameter `name`, exactly as written in the file.
    pub fn get(&self, name: &str) -> Option<&Rational> {
        self.values.get(name)
    }
    /// The parameter `name`, or an error naming it (for callers that need it).
    pub fn require(&self, name: &str) -> Result<&Rational, ModelError> {
        self.values.get(name).ok_or_else(|| ModelError::Invalid {
            at: Location::key("<model>", format!("parameters.{name}")),
            message: format!("the model has no parameter `{name}`"),
        })
    }
    /// All parameters, sorted by name.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &Rational)> {
        self.values.iter().map(|(k, v)| (k.as_str(), v))
    }
    pub fn len(&self) -> usize {
        self.values.len()
    }
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }
    pub(crate) fn insert(&mut self, name: String, value: Rational) {
        self.values.insert(name, value);
    }
    /// Self-regulation `a` (all three memory kinds).
    pub fn a(&self) -> Option<&Rational> {
        self.get("a")
    }
    /// `b = f'(0)` (all three memory kinds).
    pub fn b(&self) -> Option<&Rational> {
        self.get("b")
    }
    /// Memory window `tau` (distributed kind).
    pub fn tau(&self) -> Option<&Rational> {
        self.get("tau")
    }
    /// `gamma = g'(0)` (pseudoneutral, neutral).
    pub fn gamma(&self) -> Option<&Rational> {
        self.get("gamma")
    }
    /// Trend / momentum delay `tau1` (pseudoneutral, neutral).
    pub fn tau1(&self) -> Option<&Rational> {
        self.get("tau1")
    }
    /// Memory window `tau2` (pseudoneutral, neutral).
    pub fn tau2(&self) -> Option<&Rational> {
        self.get("tau2")
    }
}

/// A symmetric network of agents: `Gamma_0` generators and the linear coupling `C = Dh(0)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Network {
    pub agents: usize,
    /// Generators of `Gamma_0` as 0-based image vectors (`g[i]` is the image of agent `i`).
    pub generators: Vec<Vec<usize>>,
    /// `C`, `agents × agents`, row-major, exact; invariant under every generator.
    pub coupling: Vec<Vec<Rational>>,
}

/// An isotypic component: `P_j` uses `a_j = a + mu`; `dim` is the dimension of the irreducible
/// representation, `multiplicity` the isotypic multiplicity `m_j`.
#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    pub name: String,
    /// The coupling eigenvalue on this component: exact (a point) or an enclosure.
    pub mu: RatInterval,
    pub dim: usize,
    pub multiplicity: usize,
}

/// An odd nonlinearity with slope 1 at 0; the model multiplies the argument by its slope
/// (`f(x) = F(b x)`, `h(x) = F(C x)`, `g(x) = F(γ x)`). Used by `simulate` only.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum OddFn {
    /// `tanh u` (the default).
    Tanh,
    /// `u`.
    Linear,
    /// `sin u`.
    Sin,
    /// `atan u` (also spelled `"arctan"` in files).
    Atan,
}

impl OddFn {
    /// All odd functions a model file may name.
    pub const ALL: [OddFn; 4] = [OddFn::Tanh, OddFn::Linear, OddFn::Sin, OddFn::Atan];
    /// The spelling in model files.
    pub fn as_str(self) -> &'static str {
        match self {
            OddFn::Tanh => "tanh",
            OddFn::Linear => "linear",
            OddFn::Sin => "sin",
            OddFn::Atan => "atan",
        }
    }
    pub fn from_name(s: &str) -> Option<OddFn> {
        if s == "arctan" {
            return Some(OddFn::Atan);
        }
        OddFn::ALL.into_iter().find(|k| k.as_str() == s)
    }
    /// `F(x)` in double precision (non-rigorous; for simulation).
    pub fn eval_f64(self, x: f64) -> f64 {
        match self {
            OddFn::Tanh => x.tanh(),
            OddFn::Linear => x,
            OddFn::Sin => x.sin(),
            OddFn::Atan => x.atan(),
        }
    }
    /// `F'(x)` in double precision (non-rigorous; for simulation).
    pub fn deriv_f64(self, x: f64) -> f64 {
        match self {
            OddFn::Tanh => {
                let t = x.tanh();
                1.0 - t * t
            }
            OddFn::Linear => 1.0,
            OddFn::Sin => x.cos(),
            OddFn::Atan => 1.0 / (1.0 + x * x),
        }
    }
}

/// The three nonlinearities of the memory kinds (contract §2, `[nonlinearity]`); default tanh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Nonlinearity {
    /// The memory nonlinearity, `f(x) = F(b x)`.
    pub f: OddFn,
    /// The coupling nonlinearity, `h(x) = F(C x)`.
    pub h: OddFn,
    /// The trend / momentum nonlinearity, `g(x) = F(γ x)` (pseudoneutral, neutral).
    pub g: OddFn,
}

impl Default for Nonlinearity {
    fn default() -> Self {
        Nonlinearity {
            f: OddFn::Tanh,
            h: OddFn::Tanh,
            g: OddFn::Tanh,
        }
    }
}

/// One coefficient of `c(α) = Σ_m c_m α^m` as a quasipolynomial file writes it: an exact number
/// (parameters already substituted) or the component's `mu` / `a_j`, possibly negated.
#[derive(Clone, Debug, PartialEq)]
pub enum CoeffSpec {
    Value(RatInterval),
    /// `±name` of a parameter (resolved when the characteristic function is built, so a chart
    /// can give the parameter an interval, see [`Model::charfn_over`]).
    Param {
        name: String,
        negate: bool,
    },
    /// `±mu` of the component.
    Mu {
        negate: bool,
    },
    /// `±a_j = ±(a + mu)` of the component.
    AJ {
        negate: bool,
    },
}

/// A term of a quasipolynomial file before the component is known.
#[derive(Clone, Debug, PartialEq)]
pub struct TermSpec {
    pub coeff: Vec<CoeffSpec>,
    pub power: u32,
    pub kernel: Kernel,
    /// The parameter the delay was given by (`tau = "tau1"`, or `"-tau1"` with `true`), if any.
    pub tau_param: Option<(bool, String)>,
}

/// A parsed model. Every number is exact, as written in [`Model::source_toml`].
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    pub name: String,
    pub kind: Kind,
    pub params: Params,
    pub network: Option<Network>,
    pub components: Vec<Component>,
    pub nonlinearity: Nonlinearity,
    /// The `[history] x = "EXPR"` function (checked syntax; used by `simulate` only).
    pub history: Option<String>,
    /// The exact text of the model file (certificates embed it; `verify` re-parses it).
    pub source_toml: String,
    /// Where the text came from (a path, or [`DEFAULT_MODEL_ORIGIN`]); used in messages.
    pub origin: String,
    /// Quasipolynomial kind: the file's top-level `[[term]]` list (empty for the other kinds).
    pub terms: Vec<TermSpec>,
    /// Quasipolynomial kind: components that give their own `[[component.term]]` list.
    pub component_terms: BTreeMap<String, Vec<TermSpec>>,
}

/// Where in a model file something is: the origin (path), the TOML key path, line and column.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    pub origin: String,
    /// Dotted TOML key path, e.g. `network.coupling[2][3]`; `None` for the whole document.
    pub key: Option<String>,
    /// 1-based line and column when known.
    pub line_col: Option<(usize, usize)>,
}

impl Location {
    pub(crate) fn key(origin: &str, key: impl Into<String>) -> Location {
        Location {
            origin: origin.to_owned(),
            key: Some(key.into()),
            line_col: None,
        }
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "{}", self.origin)?;
        if let Some((l, c)) = self.line_col {
            write!(f, ":{l}:{c}")?;
        }
        if let Some(k) = &self.key {
            write!(f, ": `{k}`")?;
        }
        Ok(())
    }
}

/// Everything that can be wrong with a model file, saying what and where.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// The file could not be read.
    #[error("{origin}: cannot read the model file: {message}")]
    Io { origin: String, message: String },
    /// The text is not valid TOML.
    #[error("{at}: malformed TOML: {message}")]
    Syntax { at: Location, message: String },
    /// Valid TOML that is not a valid model (missing or unknown key, wrong type, bad number, …).
    #[error("{at}: {message}")]
    Invalid { at: Location, message: String },
    /// The model needs a stage that is not available yet (e.g. deriving components from a network).
    #[error("{at}: {message}")]
    Unsupported { at: Location, message: String },
    /// Reading stopped before it finished: the watch of the group stage
    /// (`hopfcert_groups::watch`, a time budget) stopped the derivation of a network's
    /// components; the message names the step.
    #[error("{origin}: reading the model stopped: {message}")]
    Stopped { origin: String, message: String },
    /// `--component NAME` names no component of the model.
    #[error("{origin}: no component named `{name}`; the model's components are: {}", valid.join(", "))]
    UnknownComponent {
        origin: String,
        name: String,
        valid: Vec<String>,
    },
}

impl ModelError {
    /// The location of the error, when it has one.
    pub fn location(&self) -> Option<&Location> {
        match self {
            ModelError::Syntax { at, .. }
            | ModelError::Invalid { at, .. }
            | ModelError::Unsupported { at, .. } => Some(at),
            _ => None,
        }
    }
    /// The 1-based line of the error, when known.
    pub fn line(&self) -> Option<usize> {
        self.location().and_then(|l| l.line_col).map(|(l, _)| l)
    }
    /// The TOML key path of the error, when known.
    pub fn key(&self) -> Option<&str> {
        self.location().and_then(|l| l.key.as_deref())
    }
}

/// Reads and parses the model file at `path` (errors name the path).
pub fn load(path: &Path) -> Result<Model, ModelError> {
    let origin = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| ModelError::Io {
        origin: origin.clone(),
        message: e.to_string(),
    })?;
    parse_str(&text, &origin)
}

/// Parses model-file text; `origin` (a path or a description) is used in error messages.
pub fn parse_str(text: &str, origin: &str) -> Result<Model, ModelError> {
    parse::parse_model(text, origin)
}

/// The embedded default model (the UAV octahedron of `examples/uav_octahedron.toml`).
pub fn default_model() -> Model {
    // The embedded text is part of the program and covered by tests; failing here is a build defect.
    parse_str(DEFAULT_MODEL_TOML, DEFAULT_MODEL_ORIGIN).expect("the embedded default model parses")
}

/// `load(path)` or, for `None`, the embedded default model.
pub fn load_or_default(path: Option<&Path>) -> Result<Model, ModelError> {
    match path {
        Some(p) => load(p),
        None => Ok(default_model()),
    }
}

/// Parameters given as exact intervals (a chart cell), by name; the others keep the file's values.
pub type ParamBox = BTreeMap<String, RatInterval>;

/// The parameter `name` as an interval: from `pbox` if it names it, else the file's value.
fn param_over(params: &Params, pbox: &ParamBox, name: &str) -> Option<RatInterval> {
    pbox.get(name)
        .cloned()
        .or_else(|| params.get(name).map(point))
}

fn add(x: &RatInterval, y: &RatInterval) -> RatInterval {
    RatInterval::new(Rational::from(&x.lo + &y.lo), Rational::from(&x.hi + &y.hi))
}

fn neg(x: &RatInterval) -> RatInterval {
    RatInterval::new(Rational::from(-&x.hi), Rational::from(-&x.lo))
}

fn point(q: &Rational) -> RatInterval {
    RatInterval::point(q.clone())
}

fn zero() -> Rational {
    Rational::new()
}

fn one() -> RatInterval {
    RatInterval::point(Rational::from(1))
}

/// Drops trailing exactly-zero α-coefficients; `None` when the whole coefficient is exactly zero.
fn normalise(mut coeff: Vec<RatInterval>) -> Option<Vec<RatInterval>> {
    let is_zero = |c: &RatInterval| c.lo == 0 && c.hi == 0;
    while coeff.last().is_some_and(is_zero) {
        coeff.pop();
    }
    if coeff.is_empty() {
        None
    } else {
        Some(coeff)
    }
}

/// A term as built, before exactly-zero coefficients are dropped, with the parameter its
/// kernel's delay is (`(negated, name)`), if any: the form [`Model::charfn_slope`] differentiates.
#[derive(Clone, Debug)]
struct RawTerm {
    term: Term,
    delay: Option<(bool, String)>,
}

fn push_term(out: &mut Vec<RawTerm>, coeff: Vec<RatInterval>, power: u32, kernel: Kernel) {
    push_delay_term(out, coeff, power, kernel, None);
}

fn push_delay_term(
    out: &mut Vec<RawTerm>,
    coeff: Vec<RatInterval>,
    power: u32,
    kernel: Kernel,
    delay: Option<(bool, String)>,
) {
    out.push(RawTerm {
        term: Term {
            coeff,
            power,
            kernel,
        },
        delay,
    });
}

/// `∂/∂τ` of `c λ^k K(λ; τ)` for the kernel's own delay τ (same interval when it ranges):
/// `−c λ^{k+1} e^{−λτ}` for `e^{−λτ}`, `c λ^k e^{−λτ}` for `(1 − e^{−λτ})/λ`, 0 for `1`.
fn kernel_slope(t: Term) -> Term {
    let negated = || t.coeff.iter().map(neg).collect();
    match t.kernel {
        Kernel::One => Term {
            coeff: Vec::new(),
            ..t
        },
        Kernel::Exp { .. } | Kernel::ExpOver { .. } => Term {
            coeff: negated(),
            power: t.power + 1,
            kernel: t.kernel.clone(),
        },
        Kernel::Phi { tau } => Term {
            kernel: Kernel::Exp { tau },
            ..t
        },
        Kernel::PhiOver { tau } => Term {
            kernel: Kernel::ExpOver { tau },
            ..t
        },
    }
}

/// The terms with a non-zero coefficient (trailing exactly-zero α-coefficients dropped).
fn normalised(raw: Vec<Term>) -> CharFn {
    let terms = raw
        .into_iter()
        .filter_map(|t| {
            normalise(t.coeff).map(|coeff| Term {
                coeff,
                power: t.power,
                kernel: t.kernel,
            })
        })
        .collect();
    CharFn { terms }
}

impl Model {
    /// The component called `name`, or an error listing the valid names.
    pub fn component(&self, name: &str) -> Result<&Component, ModelError> {
        self.components
            .iter()
            .find(|c| c.name == name)
            .ok_or_else(|| ModelError::UnknownComponent {
                origin: self.origin.clone(),
                name: name.to_owned(),
                valid: self.components.iter().map(|c| c.name.clone()).collect(),
            })
    }

    /// `a_j = a + mu_j`, exactly (an enclosure when `mu_j` is one). For the quasipolynomial kind
    /// without a parameter `a`, `a` is taken as 0.
    pub fn a_j(&self, c: &Component) -> RatInterval {
        self.a_j_over(c, &ParamBox::new())
    }

    /// `a_j = a + mu_j` with `a` from `pbox` when it names `a`: an enclosure over the box.
    fn a_j_over(&self, c: &Component, pbox: &ParamBox) -> RatInterval {
        match param_over(&self.params, pbox, "a") {
            Some(a) => add(&a, &c.mu),
            None => c.mu.clone(),
        }
    }

    /// The characteristic function of component `c`, as terms (contract §2.1): entire in λ, with
    /// exact coefficients from the file's parameters and `a_j` = [`Model::a_j`]. Exactly-zero terms
    /// are left out.
    pub fn charfn(&self, c: &Component) -> CharFn {
        self.charfn_in(c, &ParamBox::new())
    }

    /// The characteristic function of component `c` with the parameters named in `pbox` ranging
    /// over their intervals: every coefficient encloses its value for every point of the box
    /// (each is affine in the parameters, so its exact range), and a delay or window named in
    /// `pbox` becomes a kernel over its interval ([`Kernel::ExpOver`], [`Kernel::PhiOver`]), whose
    /// evaluations enclose the kernel for every delay of the interval. So every evaluation of
    /// the result encloses P for every parameter point of the box. An error names a parameter
    /// the model lacks, an empty interval, or a delay interval reaching below 0 (a window: not
    /// above 0).
    pub fn charfn_over(&self, c: &Component, pbox: &ParamBox) -> Result<CharFn, ModelError> {
        self.check_box(pbox)?;
        Ok(self.charfn_in(c, pbox))
    }

    /// `∂P_j/∂name` with the parameters of `pbox` over their intervals (`name` in `pbox` or at
    /// the file's value): every evaluation of the result encloses the derivative of P_j with
    /// respect to the parameter `name` at every parameter point of the box. Each coefficient is
    /// a sum of ± parameters and constants, so its slope is exactly `c(name = 1) − c(name = 0)`
    /// at any one point of the others; a kernel whose delay is `name` adds `∂/∂τ e^{−λτ} =
    /// −λ e^{−λτ}` or `∂/∂τ (1 − e^{−λτ})/λ = e^{−λτ}`, again terms of the language. An error
    /// as for [`Model::charfn_over`], or when `name` is no parameter or enters a delay negated.
    pub fn charfn_slope(
        &self,
        c: &Component,
        pbox: &ParamBox,
        name: &str,
    ) -> Result<CharFn, ModelError> {
        self.check_box(pbox)?;
        let mut probe = ParamBox::new();
        probe.insert(name.to_owned(), one());
        self.check_box(&probe)?;
        // every coefficient is a sum of ± parameters and constants: its slope in `name` is
        // the same at every point, so take it exactly with the others at their lower ends
        let at = |v: i32| {
            let mut b: ParamBox = pbox
                .iter()
                .map(|(k, iv)| (k.clone(), RatInterval::point(iv.lo.clone())))
                .collect();
            b.insert(name.to_owned(), RatInterval::point(Rational::from(v)));
            self.raw_terms(c, &b)
        };
        let (base, t0, t1) = (self.raw_terms(c, pbox), at(0), at(1));
        let mut out = Vec::new();
        for ((r, r0), r1) in base.into_iter().zip(&t0).zip(&t1) {
            let slope = r1.term.coeff.iter().zip(&r0.term.coeff);
            let slope = slope.map(|(h, l)| add(h, &neg(l))).collect();
            out.push(Term {
                coeff: slope,
                ..r.term.clone()
            });
            match &r.delay {
                Some((true, d)) if d == name => {
                    return Err(ModelError::Unsupported {
                        at: Location::key(&self.origin, format!("parameters.{name}")),
                        message: format!("`{name}` enters a delay negated; no derivative in it"),
                    })
                }
                Some((false, d)) if d == name => out.push(kernel_slope(r.term)),
                _ => {}
            }
        }
        Ok(normalised(out))
    }

    /// Every name of `pbox` is a parameter of the model with `lo ≤ hi`; a delay with `lo ≥ 0`, a
    /// window (of a `(1 − e^{−λτ})/λ` kernel) with `lo > 0`.
    pub fn check_box(&self, pbox: &ParamBox) -> Result<(), ModelError> {
        let delays = self.delay_parameters();
        for (name, iv) in pbox {
            let at = Location::key(&self.origin, format!("parameters.{name}"));
            if self.params.get(name).is_none() {
                let known: Vec<&str> = self.params.iter().map(|(k, _)| k).collect();
                return Err(ModelError::Invalid {
                    at,
                    message: format!(
                        "`{name}` is not a parameter of this model (its parameters: {})",
                        known.join(", ")
                    ),
                });
            }
            if iv.lo > iv.hi {
                return Err(ModelError::Invalid {
                    at,
                    message: format!("`{name}`: the interval is empty (LO > HI)"),
                });
            }
            if delays.iter().any(|(d, _, negated)| d == name && *negated) {
                return Err(ModelError::Unsupported {
                    at,
                    message: format!("`{name}` enters a delay negated (`-{name}`); such a delay cannot be an interval"),
                });
            }
            let window = delays.iter().any(|(d, w, _)| d == name && *w);
            let delay = delays.iter().any(|(d, _, _)| d == name);
            if (window && iv.lo <= 0) || (delay && iv.lo < 0) {
                let what = if window {
                    "a window, must be > 0"
                } else {
                    "a delay, must be ≥ 0"
                };
                return Err(ModelError::Invalid {
                    at,
                    message: format!("`{name}` is {what} over the whole interval"),
                });
            }
        }
        Ok(())
    }

    /// The parameters that enter as delays or windows of a kernel: (name, a window?, negated?).
    fn delay_parameters(&self) -> Vec<(String, bool, bool)> {
        match self.kind {
            Kind::Quasipolynomial => self
                .terms
                .iter()
                .chain(self.component_terms.values().flatten())
                .filter_map(|t| {
                    let window = matches!(t.kernel, Kernel::Phi { .. });
                    t.tau_param.as_ref().map(|(ng, n)| (n.clone(), window, *ng))
                })
                .collect(),
            Kind::Distributed => vec![("tau".into(), true, false)],
            _ => vec![("tau1".into(), false, false), ("tau2".into(), true, false)],
        }
    }

    fn charfn_in(&self, c: &Component, pbox: &ParamBox) -> CharFn {
        normalised(
            self.raw_terms(c, pbox)
                .into_iter()
                .map(|r| r.term)
                .collect(),
        )
    }

    /// The terms of P_j over `pbox`, every one kept (also with a zero coefficient), in an order
    /// that does not depend on the box: so the builds at two boxes match term by term. Every
    /// coefficient is a sum of ± parameters and constants (`mu`, `a_j = a + mu`): jointly affine,
    /// no products of parameters ([`Model::charfn_slope`] relies on it).
    fn raw_terms(&self, c: &Component, pbox: &ParamBox) -> Vec<RawTerm> {
        let aj = self.a_j_over(c, pbox);
        let mut terms = Vec::new();
        let p = &self.params;
        let b = param_over(p, pbox, "b").unwrap_or_else(|| point(&zero()));
        let delay = |out: &mut Vec<RawTerm>, coeff, power, name: &str, window| {
            let kernel = Self::delay_kernel(p, pbox, name, window);
            push_delay_term(out, coeff, power, kernel, Some((false, name.to_owned())));
        };
        // α b (1 − e^{−λ window})/λ
        let memory = |out: &mut Vec<RawTerm>, window: &str| {
            delay(out, vec![point(&zero()), b.clone()], 0, window, true);
        };
        match self.kind {
            Kind::Distributed => {
                push_term(&mut terms, vec![one()], 1, Kernel::One);
                push_term(&mut terms, vec![aj], 0, Kernel::One);
                memory(&mut terms, "tau");
            }
            Kind::Pseudoneutral => {
                // λ + γ e^{−λτ1} + (a_j − γ) + α b φ(τ2)
                let gamma = param_over(p, pbox, "gamma").unwrap_or_else(|| point(&zero()));
                push_term(&mut terms, vec![one()], 1, Kernel::One);
                delay(&mut terms, vec![gamma.clone()], 0, "tau1", false);
                push_term(&mut terms, vec![add(&aj, &neg(&gamma))], 0, Kernel::One);
                memory(&mut terms, "tau2");
            }
            Kind::Neutral => {
                // λ − γ λ e^{−λτ1} + a_j + α b φ(τ2)
                let gamma = param_over(p, pbox, "gamma").unwrap_or_else(|| point(&zero()));
                push_term(&mut terms, vec![one()], 1, Kernel::One);
                delay(&mut terms, vec![neg(&gamma)], 1, "tau1", false);
                push_term(&mut terms, vec![aj], 0, Kernel::One);
                memory(&mut terms, "tau2");
            }
            Kind::Quasipolynomial => self.quasipolynomial_terms(c, &aj, pbox, &mut terms),
        }
        terms
    }

    /// `e^{−λτ}` (`window`: `(1 − e^{−λτ})/λ`) with τ the parameter `name`: over its interval
    /// when `pbox` gives it a proper one, else exact (0 when the model lacks it).
    fn delay_kernel(params: &Params, pbox: &ParamBox, name: &str, window: bool) -> Kernel {
        let tau = param_over(params, pbox, name).unwrap_or_else(|| point(&zero()));
        Self::kernel_over(tau, window)
    }

    /// The kernel for a delay enclosed by `tau`: exact when `tau` is a point.
    fn kernel_over(tau: RatInterval, window: bool) -> Kernel {
        match (tau.lo == tau.hi, window) {
            (true, false) => Kernel::Exp { tau: tau.lo },
            (true, true) => Kernel::Phi { tau: tau.lo },
            (false, false) => Kernel::ExpOver { tau },
            (false, true) => Kernel::PhiOver { tau },
        }
    }

    /// The listed terms of a quasipolynomial component (its own, else the file's), with `mu`
    /// and `a_j` placeholders replaced by the component's values.
    fn quasipolynomial_terms(
        &self,
        c: &Component,
        aj: &RatInterval,
        pbox: &ParamBox,
        terms: &mut Vec<RawTerm>,
    ) {
        let specs = self.component_terms.get(&c.name).unwrap_or(&self.terms);
        for t in specs {
            let coeff = t
                .coeff
                .iter()
                .map(|s| match s {
                    CoeffSpec::Value(v) => v.clone(),
                    CoeffSpec::Param { name, negate } => {
                        let v =
                            param_over(&self.params, pbox, name).unwrap_or_else(|| point(&zero()));
                        if *negate {
                            neg(&v)
                        } else {
                            v
                        }
                    }
                    CoeffSpec::Mu { negate: true } => neg(&c.mu),
                    CoeffSpec::Mu { negate: false } => c.mu.clone(),
                    CoeffSpec::AJ { negate: true } => neg(aj),
                    CoeffSpec::AJ { negate: false } => aj.clone(),
                })
                .collect();
            let kernel = match &t.tau_param {
                Some((negate, name)) if pbox.contains_key(name) => {
                    let tau =
                        param_over(&self.params, pbox, name).unwrap_or_else(|| point(&zero()));
                    let tau = if *negate { neg(&tau) } else { tau };
                    Self::kernel_over(tau, matches!(t.kernel, Kernel::Phi { .. }))
                }
                _ => t.kernel.clone(),
            };
            push_delay_term(terms, coeff, t.power, kernel, t.tau_param.clone());
        }
    }

    /// The principal part of component `c`'s characteristic function (see [`principal_part`]);
    /// for every parsed model it exists and is strongly stable (checked at parse time).
    pub fn principal_part(
        &self,
        c: &Component,
    ) -> Result<PrincipalPart, principal::PrincipalError> {
        principal_part(&self.charfn(c))
    }

    /// True if some component's characteristic function is of neutral type.
    pub fn is_neutral(&self) -> bool {
        self.components
            .iter()
            .any(|c| self.principal_part(c).is_ok_and(|p| p.is_neutral()))
    }

    /// The largest delay or window over all components' characteristic functions (0 if none).
    pub fn tau_max(&self) -> Rational {
        let mut m = zero();
        for c in &self.components {
            for t in &self.charfn(c).terms {
                let tau = t.kernel.tau_sup();
                if tau > m {
                    m = tau;
                }
            }
        }
        m
    }

    /// The contract §3 component list: `[{"name","dim","multiplicity","mu":[LO,HI],"a_j":[LO,HI]}]`,
    /// intervals as decimal strings that contain the exact values (exact when finite decimals).
    pub fn components_json(&self) -> serde_json::Value {
        let list: Vec<serde_json::Value> = self
            .components
            .iter()
            .map(|c| {
                serde_json::json!({
                    "name": c.name,
                    "dim": c.dim,
                    "multiplicity": c.multiplicity,
                    "mu": number::interval_decimal(&c.mu, JSON_DIGITS),
                    "a_j": number::interval_decimal(&self.a_j(c), JSON_DIGITS),
                    "type": match self.principal_part(c) {
                        Ok(p) if p.is_neutral() => "neutral",
                        Ok(_) => "retarded",
                        Err(_) => "unknown",
                    },
                })
            })
            .collect();
        serde_json::Value::Array(list)
    }

    /// The `model show --json` document (contract §3), with the parameters added as exact strings
    /// (`"p/q"` or a finite decimal).
    pub fn show_json(&self) -> serde_json::Value {
        let mut params = serde_json::Map::new();
        for (k, v) in self.params.iter() {
            params.insert(k.to_owned(), serde_json::Value::String(exact_string(v)));
        }
        let mut doc = serde_json::json!({
            "name": self.name,
            "kind": self.kind.as_str(),
            "parameters": params,
            "components": self.components_json(),
        });
        if let Some(net) = &self.network {
            doc["network"] = serde_json::json!({
                "agents": net.agents,
                "symmetry": net.generators.iter().map(|g| perm::format_cycles(g)).collect::<Vec<_>>(),
            });
        }
        doc
    }
}

/// Significant digits of non-terminating decimals in JSON intervals.
pub const JSON_DIGITS: u32 = 20;

/// `q` as an exact string: its finite decimal, else `"p/q"`.
pub fn exact_string(q: &Rational) -> String {
    number::exact_decimal(q).unwrap_or_else(|| q.to_string())
}

fn range_text(tau: &RatInterval) -> String {
    format!("[{}, {}]", exact_string(&tau.lo), exact_string(&tau.hi))
}

fn tau_text(tau: &Rational) -> String {
    if *tau == 1 {
        String::new()
    } else {
        exact_string(tau)
    }
}

/// A readable rendering of a characteristic function, e.g. `λ + 2 + α·1·(1 − e^(−1λ))/λ`
/// (exact coefficients; for display only).
pub fn format_charfn(f: &CharFn) -> String {
    let iv = |x: &RatInterval| -> String {
        if x.is_point() {
            exact_string(&x.lo)
        } else {
            format!("[{}, {}]", exact_string(&x.lo), exact_string(&x.hi))
        }
    };
    let mut parts: Vec<String> = Vec::new();
    for t in &f.terms {
        let mut c: Vec<String> = Vec::new();
        for (m, a) in t.coeff.iter().enumerate() {
            if a.lo == 0 && a.hi == 0 {
                continue;
            }
            let alpha = match m {
                0 => String::new(),
                1 => "α".to_owned(),
                _ => format!("α^{m}"),
            };
            let s = iv(a);
            c.push(match (s.as_str(), alpha.is_empty()) {
                (_, true) => s,
                ("1", false) => alpha,
                ("-1", false) => format!("-{alpha}"),
                _ => format!("{s}·{alpha}"),
            });
        }
        let coeff = if c.len() == 1 {
            c.remove(0)
        } else {
            format!("({})", c.join(" + "))
        };
        let lam = match t.power {
            0 => String::new(),
            1 => "λ".to_owned(),
            k => format!("λ^{k}"),
        };
        let ker = match &t.kernel {
            Kernel::One => String::new(),
            Kernel::Exp { tau } => format!("e^(−{}λ)", tau_text(tau)),
            Kernel::Phi { tau } => format!("(1 − e^(−{}λ))/λ", tau_text(tau)),
            Kernel::ExpOver { tau } => format!("e^(−τλ), τ ∈ {}", range_text(tau)),
            Kernel::PhiOver { tau } => format!("(1 − e^(−τλ))/λ, τ ∈ {}", range_text(tau)),
        };
        let factors: Vec<&str> = [lam.as_str(), ker.as_str()]
            .into_iter()
            .filter(|s| !s.is_empty())
            .collect();
        let body = factors.join("·");
        parts.push(match (coeff.as_str(), body.is_empty()) {
            (_, true) => coeff,
            ("1", false) => body,
            ("-1", false) => format!("-{body}"),
            _ => format!("{coeff}·{body}"),
        });
    }
    if parts.is_empty() {
        return "0".into();
    }
    let mut s = parts[0].clone();
    for p in &parts[1..] {
        match p.strip_prefix('-') {
            Some(rest) => {
                s.push_str(" − ");
                s.push_str(rest);
            }
            None => {
                s.push_str(" + ");
                s.push_str(p);
            }
        }
    }
    s
}
