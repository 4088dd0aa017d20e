//! From TOML text to a validated [`Model`]: every check on user input lives here.

use super::components::{derive_components, nullity};
use super::number::{from_f64_decimal, parse_exact};
use super::perm::{format_cycles, parse_cycles};
use super::tree::{self, line_col, Node, Value};
use super::*;
use std::collections::BTreeSet;
use std::ops::Range;

/// Upper limits that keep hostile input from exhausting memory or time.
const MAX_AGENTS: usize = 4096;
const MAX_POWER: i64 = 64;
const MAX_DEGREE_IN_ALPHA: usize = 64;

const TOP_KEYS: &[&str] = &[
    "name",
    "kind",
    "description",
    "parameters",
    "network",
    "nonlinearity",
    "history",
    "component",
    "term",
];
const NETWORK_KEYS: &[&str] = &["agents", "symmetry", "coupling", "description"];
const COMPONENT_KEYS: &[&str] = &["name", "mu", "dim", "multiplicity", "term", "note"];
const TERM_KEYS: &[&str] = &["coeff", "power", "kernel", "tau", "note"];
const NONLINEARITY_KEYS: &[&str] = &["f", "h", "g"];
const HISTORY_KEYS: &[&str] = &["x", "description"];

struct Ctx<'a> {
    text: &'a str,
    origin: &'a str,
}

type R<T> = Result<T, ModelError>;

impl Ctx<'_> {
    fn at(&self, key: &str, span: Option<&Range<usize>>) -> Location {
        Location {
            origin: self.origin.to_owned(),
            key: if key.is_empty() {
                None
            } else {
                Some(key.to_owned())
            },
            line_col: span.map(|s| line_col(self.text, s.start)),
        }
    }
    fn err(&self, key: &str, node: Option<&Node>, message: impl fmt::Display) -> ModelError {
        ModelError::Invalid {
            at: self.at(key, node.and_then(|n| n.span.as_ref())),
            message: message.to_string(),
        }
    }

    fn table<'n>(&self, key: &str, node: &'n Node) -> R<&'n BTreeMap<String, Node>> {
        match &node.value {
            Value::Table(t) => Ok(t),
            v => Err(self.err(
                key,
                Some(node),
                format!("expected a table, found {}", v.type_name()),
            )),
        }
    }

    fn check_keys(&self, key: &str, t: &BTreeMap<String, Node>, allowed: &[&str]) -> R<()> {
        for (k, v) in t {
            if !allowed.contains(&k.as_str()) {
                return Err(self.err(
                    &join(key, k),
                    Some(v),
                    format!("unknown key `{k}`; allowed here: {}", allowed.join(", ")),
                ));
            }
        }
        Ok(())
    }

    fn string<'n>(&self, key: &str, node: &'n Node) -> R<&'n str> {
        match &node.value {
            Value::Str(s) => Ok(s),
            v => Err(self.err(
                key,
                Some(node),
                format!("expected a string, found {}", v.type_name()),
            )),
        }
    }

    fn array<'n>(&self, key: &str, node: &'n Node) -> R<&'n [Node]> {
        match &node.value {
            Value::Array(a) => Ok(a),
            v => Err(self.err(
                key,
                Some(node),
                format!("expected an array, found {}", v.type_name()),
            )),
        }
    }

    fn integer(&self, key: &str, node: &Node, min: i64, max: i64) -> R<i64> {
        match &node.value {
            Value::Int(i) if (min..=max).contains(i) => Ok(*i),
            Value::Int(i) => Err(self.err(
                key,
                Some(node),
                format!("{i} is out of range: expected an integer in {min}..={max}"),
            )),
            v => Err(self.err(
                key,
                Some(node),
                format!("expected an integer, found {}", v.type_name()),
            )),
        }
    }

    /// An exact number: a decimal/rational string, a TOML integer, or a TOML float read as the
    /// decimal it is written as.
    fn exact(&self, key: &str, node: &Node) -> R<Rational> {
        match &node.value {
            Value::Str(s) => parse_exact(s).map_err(|m| self.err(key, Some(node), m)),
            Value::Int(i) => Ok(Rational::from(*i)),
            Value::Float(x) => from_f64_decimal(*x).map_err(|m| self.err(key, Some(node), m)),
            v => Err(self.err(
                key,
                Some(node),
                format!(
                    "expected a number (a string like \"0.15\" or \"1/4\", or a TOML number), found {}",
                    v.type_name()
                ),
            )),
        }
    }

    /// A number or an enclosure `[lo, hi]` with `lo ≤ hi`.
    fn interval(&self, key: &str, node: &Node) -> R<RatInterval> {
        if let Value::Array(a) = &node.value {
            if a.len() != 2 {
                return Err(self.err(
                    key,
                    Some(node),
                    format!(
                        "an interval is [lo, hi], two numbers; found {} entries",
                        a.len()
                    ),
                ));
            }
            let lo = self.exact(&format!("{key}[1]"), &a[0])?;
            let hi = self.exact(&format!("{key}[2]"), &a[1])?;
            if lo > hi {
                return Err(self.err(
                    key,
                    Some(node),
                    format!(
                        "interval with lo = {} > hi = {}",
                        exact_string(&lo),
                        exact_string(&hi)
                    ),
                ));
            }
            return Ok(RatInterval::new(lo, hi));
        }
        self.exact(key, node).map(RatInterval::point)
    }
}

fn join(prefix: &str, k: &str) -> String {
    if prefix.is_empty() {
        k.to_owned()
    } else {
        format!("{prefix}.{k}")
    }
}

/// Parses and validates a model file: the document, its header (name, kind), each section,
/// the components, and the checks that join them.
pub(super) fn parse_model(text: &str, origin: &str) -> R<Model> {
    let cx = Ctx { text, origin };
    let root = tree::parse_document(text).map_err(|e| ModelError::Syntax {
        at: cx.at("", e.span().as_ref()),
        message: e
            .message()
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty())
            .collect::<Vec<_>>()
            .join("; "),
    })?;
    let top = cx.table("", &root)?;
    cx.check_keys("", top, TOP_KEYS)?;
    let (name, kind) = parse_header(&cx, top)?;
    let params = parse_params(&cx, kind, top.get("parameters"))?;
    let network = match top.get("network") {
        Some(n) => Some(parse_network(&cx, n)?),
        None => None,
    };
    let nonlinearity = parse_nonlinearity(&cx, top.get("nonlinearity"))?;
    let history = parse_history(&cx, top.get("history"))?;

    // Quasipolynomial terms, at the top level and per component.
    let terms = match top.get("term") {
        Some(t) if kind != Kind::Quasipolynomial => {
            return Err(cx.err(
                "term",
                Some(t),
                format!("[[term]] lists belong to kind = \"quasipolynomial\"; kind `{kind}` builds its terms from [parameters]"),
            ))
        }
        Some(t) => parse_terms(&cx, "term", t, &params)?,
        None => Vec::new(),
    };
    let (components, component_terms) =
        parse_components(&cx, top, kind, &params, network.as_ref(), &terms)?;
    let model = Model {
        name,
        kind,
        params,
        network,
        components,
        nonlinearity,
        history,
        source_toml: text.to_owned(),
        origin: origin.to_owned(),
        terms,
        component_terms,
    };
    check_difference_operator(&cx, &model, top)?;
    Ok(model)
}

/// The model's `name` and `kind` (both required).
fn parse_header(cx: &Ctx, top: &BTreeMap<String, Node>) -> R<(String, Kind)> {
    let name = match top.get("name") {
        Some(n) => cx.string("name", n)?.to_owned(),
        None => {
            return Err(cx.err(
                "name",
                None,
                "missing key `name` (the model's name, a string)",
            ))
        }
    };
    let kind_node = top.get("kind").ok_or_else(|| {
        cx.err(
            "kind",
            None,
            "missing key `kind` (one of \"distributed\", \"pseudoneutral\", \"neutral\", \"quasipolynomial\")",
        )
    })?;
    let kind_name = cx.string("kind", kind_node)?;
    let kind = Kind::from_name(kind_name).ok_or_else(|| {
        cx.err(
            "kind",
            Some(kind_node),
            format!(
                "unknown kind `{kind_name}`; expected one of: {}",
                Kind::ALL.map(|k| k.as_str()).join(", ")
            ),
        )
    })?;
    if let Some(d) = top.get("description") {
        cx.string("description", d)?;
    }
    Ok((name, kind))
}

/// The `[[component.term]]` lists by component name.
type ComponentTerms = BTreeMap<String, Vec<TermSpec>>;

/// The components: the listed `[[component]]`s (unique names, their own terms), else those
/// derived from `[network]` (or the single `P` of a quasipolynomial); then every check that
/// ties them to the terms and the network.
fn parse_components(
    cx: &Ctx,
    top: &BTreeMap<String, Node>,
    kind: Kind,
    params: &Params,
    network: Option<&Network>,
    terms: &[TermSpec],
) -> R<(Vec<Component>, ComponentTerms)> {
    let mut components = Vec::new();
    let mut component_terms = BTreeMap::new();
    let explicit = top.contains_key("component");
    if let Some(list) = top.get("component") {
        let arr = cx.array("component", list)?;
        let mut names = BTreeSet::new();
        for (i, node) in arr.iter().enumerate() {
            let key = format!("component[{}]", i + 1);
            let (c, own_terms) = parse_component(cx, &key, node, kind, params)?;
            if !names.insert(c.name.clone()) {
                return Err(cx.err(
                    &format!("{key}.name"),
                    cx.table(&key, node)?.get("name"),
                    format!("duplicate component name `{}`", c.name),
                ));
            }
            if let Some(t) = own_terms {
                component_terms.insert(c.name.clone(), t);
            }
            components.push(c);
        }
    }
    if components.is_empty() {
        components = implicit_components(cx, top, kind, network)?;
    }
    if kind == Kind::Quasipolynomial {
        for c in &components {
            if !component_terms.contains_key(&c.name) && terms.is_empty() {
                return Err(cx.err(
                    "term",
                    None,
                    format!(
                        "kind \"quasipolynomial\" needs [[term]]s (or [[component.term]]s for component `{}`)",
                        c.name
                    ),
                ));
            }
        }
    }
    if let (Some(net), true) = (network, explicit) {
        check_components_against_network(cx, net, &components, top)?;
        // Listed and derived components must agree (once the group stage derives them).
        match derive_components(net) {
            Ok(derived) => check_agreement(cx, &components, &derived, top)?,
            Err(ModelError::Unsupported { .. }) => {}
            Err(e) => return Err(with_origin(e, cx, top.get("network"))),
        }
    }
    Ok((components, component_terms))
}

/// The components when none is listed: derived from `[network]`, or the single component `P`
/// of a quasipolynomial.
fn implicit_components(
    cx: &Ctx,
    top: &BTreeMap<String, Node>,
    kind: Kind,
    network: Option<&Network>,
) -> R<Vec<Component>> {
    if let Some(net) = network {
        derive_components(net).map_err(|e| with_origin(e, cx, top.get("network")))
    } else if kind == Kind::Quasipolynomial {
        Ok(vec![Component {
            name: "P".into(),
            mu: RatInterval::point(Rational::new()),
            dim: 1,
            multiplicity: 1,
        }])
    } else {
        Err(cx.err(
            "component",
            None,
            "the model has neither a [network] nor [[component]]s: list its components \
             (name, mu, dim, multiplicity) as [[component]] tables",
        ))
    }
}

fn with_origin(e: ModelError, cx: &Ctx, node: Option<&Node>) -> ModelError {
    match e {
        ModelError::Unsupported { mut at, message } => {
            at.origin = cx.origin.to_owned();
            if at.line_col.is_none() {
                at.line_col = node
                    .and_then(|n| n.span.as_ref())
                    .map(|s| line_col(cx.text, s.start));
            }
            ModelError::Unsupported { at, message }
        }
        ModelError::Invalid { mut at, message } => {
            at.origin = cx.origin.to_owned();
            ModelError::Invalid { at, message }
        }
        ModelError::Stopped { message, .. } => ModelError::Stopped {
            origin: cx.origin.to_owned(),
            message,
        },
        other => other,
    }
}

fn parse_params(cx: &Ctx, kind: Kind, node: Option<&Node>) -> R<Params> {
    let mut params = Params::default();
    let required = kind.parameter_names();
    let Some(node) = node else {
        if required.is_empty() {
            return Ok(params);
        }
        return Err(cx.err(
            "parameters",
            None,
            format!(
                "missing table [parameters]; kind `{kind}` needs {}",
                required.join(", ")
            ),
        ));
    };
    let t = cx.table("parameters", node)?;
    for (k, v) in t {
        let key = join("parameters", k);
        if !required.is_empty() && !required.contains(&k.as_str()) {
            return Err(cx.err(
                &key,
                Some(v),
                format!(
                    "unknown parameter `{k}` for kind `{kind}`; its parameters are {}",
                    required.join(", ")
                ),
            ));
        }
        if kind == Kind::Quasipolynomial && !is_identifier(k) || matches!(k.as_str(), "mu" | "a_j")
        {
            return Err(cx.err(
                &key,
                Some(v),
                format!("`{k}` cannot be a parameter name (names are letters, digits and _, starting with a letter; `mu` and `a_j` are reserved)"),
            ));
        }
        params.insert(k.clone(), cx.exact(&key, v)?);
    }
    for r in required {
        if params.get(r).is_none() {
            return Err(cx.err(
                &join("parameters", r),
                Some(node),
                format!(
                    "missing parameter `{r}`; kind `{kind}` needs {}",
                    required.join(", ")
                ),
            ));
        }
    }
    check_param_ranges(cx, kind, &params, t)?;
    Ok(params)
}

/// The kind's range conditions on its parameters: delays ≥ 0, memory windows > 0, and for the
/// neutral kind a stable difference operator (|gamma| < 1).
fn check_param_ranges(cx: &Ctx, kind: Kind, params: &Params, t: &BTreeMap<String, Node>) -> R<()> {
    let at = |k: &str| t.get(k);
    let nonneg = |k: &str, what: &str| -> R<()> {
        if let Some(v) = params.get(k) {
            if *v < 0 {
                return Err(cx.err(
                    &join("parameters", k),
                    at(k),
                    format!(
                        "{what} `{k}` = {} is negative; delays must be ≥ 0",
                        exact_string(v)
                    ),
                ));
            }
        }
        Ok(())
    };
    let positive = |k: &str, what: &str| -> R<()> {
        if let Some(v) = params.get(k) {
            if *v <= 0 {
                return Err(cx.err(
                    &join("parameters", k),
                    at(k),
                    format!("{what} `{k}` = {} must be > 0", exact_string(v)),
                ));
            }
        }
        Ok(())
    };
    match kind {
        Kind::Distributed => positive("tau", "the memory window")?,
        Kind::Pseudoneutral => {
            nonneg("tau1", "the trend window")?;
            positive("tau2", "the memory window")?;
        }
        Kind::Neutral => {
            nonneg("tau1", "the neutral delay")?;
            positive("tau2", "the memory window")?;
            if let Some(g) = params.gamma() {
                if Rational::from(g.abs_ref()) >= 1 {
                    return Err(cx.err(
                        "parameters.gamma",
                        at("gamma"),
                        format!(
                            "|gamma| = |{}| ≥ 1: the difference operator x(t) − gamma·x(t − tau1) of the neutral kind \
                             must be stable (|gamma| < 1, essential spectrum at Re λ = ln|gamma|/tau1 < 0)",
                            exact_string(g)
                        ),
                    ));
                }
            }
        }
        Kind::Quasipolynomial => {}
    }
    Ok(())
}

fn is_identifier(s: &str) -> bool {
    let mut ch = s.chars();
    matches!(ch.next(), Some(c) if c.is_ascii_alphabetic())
        && ch.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn parse_network(cx: &Ctx, node: &Node) -> R<Network> {
    let t = cx.table("network", node)?;
    cx.check_keys("network", t, NETWORK_KEYS)?;
    let agents_node = t.get("agents").ok_or_else(|| {
        cx.err(
            "network.agents",
            Some(node),
            "missing key `agents` (the number of agents)",
        )
    })?;
    let n = cx.integer("network.agents", agents_node, 1, MAX_AGENTS as i64)? as usize;

    let mut generators = Vec::new();
    if let Some(s) = t.get("symmetry") {
        for (j, g) in cx.array("network.symmetry", s)?.iter().enumerate() {
            let key = format!("network.symmetry[{}]", j + 1);
            let text = cx.string(&key, g)?;
            let images = parse_cycles(text, n).map_err(|m| cx.err(&key, Some(g), m))?;
            generators.push(images);
        }
    }

    let coupling = parse_coupling(cx, node, t, n)?;
    // Gamma_0-equivariance: C[g(i)][g(k)] = C[i][k].
    if let Some(sym) = t.get("symmetry") {
        let gen_nodes = cx.array("network.symmetry", sym)?;
        for (j, g) in generators.iter().enumerate() {
            for i in 0..n {
                for k in 0..n {
                    if coupling[g[i]][g[k]] != coupling[i][k] {
                        return Err(cx.err(
                            &format!("network.symmetry[{}]", j + 1),
                            gen_nodes.get(j),
                            format!(
                                "the coupling is not invariant under {}: C[{}][{}] = {} but C[{}][{}] = {} \
                                 (a symmetry must satisfy C[g(i)][g(k)] = C[i][k]; indices from 1)",
                                format_cycles(g),
                                i + 1,
                                k + 1,
                                exact_string(&coupling[i][k]),
                                g[i] + 1,
                                g[k] + 1,
                                exact_string(&coupling[g[i]][g[k]])
                            ),
                        ));
                    }
                }
            }
        }
    }
    Ok(Network {
        agents: n,
        generators,
        coupling,
    })
}

/// `network.coupling`: an n × n matrix of exact numbers.
fn parse_coupling(
    cx: &Ctx,
    node: &Node,
    t: &BTreeMap<String, Node>,
    n: usize,
) -> R<Vec<Vec<Rational>>> {
    let c_node = t.get("coupling").ok_or_else(|| {
        cx.err(
            "network.coupling",
            Some(node),
            format!("missing key `coupling` (the {n} x {n} matrix C = Dh(0))"),
        )
    })?;
    let rows = cx.array("network.coupling", c_node)?;
    if rows.len() != n {
        return Err(cx.err(
            "network.coupling",
            Some(c_node),
            format!(
                "the coupling must be {n} x {n} (agents = {n}); it has {} rows",
                rows.len()
            ),
        ));
    }
    let mut coupling = Vec::with_capacity(n);
    for (i, row) in rows.iter().enumerate() {
        let key = format!("network.coupling[{}]", i + 1);
        let entries = cx.array(&key, row)?;
        if entries.len() != n {
            return Err(cx.err(
                &key,
                Some(row),
                format!(
                    "row {} of the coupling has {} entries; it must have {n} (agents = {n})",
                    i + 1,
                    entries.len()
                ),
            ));
        }
        let mut r = Vec::with_capacity(n);
        for (k, e) in entries.iter().enumerate() {
            r.push(cx.exact(&format!("{key}[{}]", k + 1), e)?);
        }
        coupling.push(r);
    }
    Ok(coupling)
}

fn parse_nonlinearity(cx: &Ctx, node: Option<&Node>) -> R<Nonlinearity> {
    let mut nl = Nonlinearity::default();
    let Some(node) = node else {
        return Ok(nl);
    };
    let t = cx.table("nonlinearity", node)?;
    cx.check_keys("nonlinearity", t, NONLINEARITY_KEYS)?;
    for (k, v) in t {
        let key = join("nonlinearity", k);
        let s = cx.string(&key, v)?;
        let f = OddFn::from_name(s).ok_or_else(|| {
            cx.err(
                &key,
                Some(v),
                format!(
                    "unknown function `{s}`; expected one of: {}",
                    OddFn::ALL.map(|f| f.as_str()).join(", ")
                ),
            )
        })?;
        match k.as_str() {
            "f" => nl.f = f,
            "h" => nl.h = f,
            _ => nl.g = f,
        }
    }
    Ok(nl)
}

/// `[history] x = "EXPR"`: the initial function x_i(t) on [−τmax, 0] in the language of
/// [`crate::expr`], checked here (the error gives the key, line and column).
fn parse_history(cx: &Ctx, node: Option<&Node>) -> R<Option<String>> {
    let Some(node) = node else {
        return Ok(None);
    };
    let t = cx.table("history", node)?;
    cx.check_keys("history", t, HISTORY_KEYS)?;
    let Some(v) = t.get("x") else {
        return Err(cx.err(
            "history",
            Some(node),
            "missing key `x`: the history function, e.g. x = \"0.1*sin(2*t) + 0.01*i\" (t ≤ 0 the time, i the agent from 0)",
        ));
    };
    let s = cx.string("history.x", v)?;
    crate::expr::Expr::parse(s).map_err(|e| {
        cx.err(
            "history.x",
            Some(v),
            format!("invalid history expression `{s}` {e}"),
        )
    })?;
    Ok(Some(s.to_owned()))
}

fn parse_component(
    cx: &Ctx,
    key: &str,
    node: &Node,
    kind: Kind,
    params: &Params,
) -> R<(Component, Option<Vec<TermSpec>>)> {
    let t = cx.table(key, node)?;
    cx.check_keys(key, t, COMPONENT_KEYS)?;
    let name_node = t.get("name").ok_or_else(|| {
        cx.err(
            &join(key, "name"),
            Some(node),
            "missing key `name` (e.g. \"V1\")",
        )
    })?;
    let name = cx.string(&join(key, "name"), name_node)?.trim().to_owned();
    if name.is_empty() || name.contains(char::is_whitespace) || name.contains(',') {
        return Err(cx.err(
            &join(key, "name"),
            Some(name_node),
            "a component name must be non-empty, without blanks or commas",
        ));
    }
    let mu = match t.get("mu") {
        Some(m) => cx.interval(&join(key, "mu"), m)?,
        None if kind == Kind::Quasipolynomial => RatInterval::point(Rational::new()),
        None => {
            return Err(cx.err(
                &join(key, "mu"),
                Some(node),
                "missing key `mu` (the coupling eigenvalue on this component; a_j = a + mu)",
            ))
        }
    };
    let dim = match t.get("dim") {
        Some(d) => cx.integer(&join(key, "dim"), d, 1, MAX_AGENTS as i64)? as usize,
        None => 1,
    };
    let multiplicity = match t.get("multiplicity") {
        Some(d) => cx.integer(&join(key, "multiplicity"), d, 1, MAX_AGENTS as i64)? as usize,
        None => 1,
    };
    if let Some(n) = t.get("note") {
        cx.string(&join(key, "note"), n)?;
    }
    let own_terms = match t.get("term") {
        Some(tn) if kind != Kind::Quasipolynomial => {
            return Err(cx.err(
                &join(key, "term"),
                Some(tn),
                "[[component.term]] lists belong to kind = \"quasipolynomial\"",
            ))
        }
        Some(tn) => Some(parse_terms(cx, &join(key, "term"), tn, params)?),
        None => None,
    };
    Ok((
        Component {
            name,
            mu,
            dim,
            multiplicity,
        },
        own_terms,
    ))
}

fn parse_terms(cx: &Ctx, key: &str, node: &Node, params: &Params) -> R<Vec<TermSpec>> {
    let arr = cx.array(key, node)?;
    if arr.is_empty() {
        return Err(cx.err(key, Some(node), "an empty term list"));
    }
    arr.iter()
        .enumerate()
        .map(|(i, t)| parse_term(cx, &format!("{key}[{}]", i + 1), t, params))
        .collect()
}

/// A reference to a parameter (or `mu`, `a_j`) with an optional sign: `"b"`, `"-a"`, `"-a_j"`.
fn reference(s: &str) -> Option<(bool, &str)> {
    let s = s.trim();
    let (neg, name) = match s.as_bytes().first()? {
        b'-' => (true, s[1..].trim_start()),
        b'+' => (false, s[1..].trim_start()),
        _ => (false, s),
    };
    is_identifier(name).then_some((neg, name))
}

fn param_ref(
    cx: &Ctx,
    key: &str,
    node: &Node,
    params: &Params,
    neg: bool,
    name: &str,
) -> R<Rational> {
    match params.get(name) {
        Some(v) => Ok(if neg { Rational::from(-v) } else { v.clone() }),
        None => Err(cx.err(
            key,
            Some(node),
            format!(
                "`{name}` is not a parameter of this model (its [parameters]: {}{})",
                params.iter().map(|(k, _)| k).collect::<Vec<_>>().join(", "),
                if params.is_empty() { "none" } else { "" }
            ),
        )),
    }
}

fn coeff_entry(cx: &Ctx, key: &str, node: &Node, params: &Params) -> R<CoeffSpec> {
    if let Value::Str(s) = &node.value {
        if let Some((neg, name)) = reference(s) {
            return Ok(match name {
                "mu" => CoeffSpec::Mu { negate: neg },
                "a_j" => CoeffSpec::AJ { negate: neg },
                _ => {
                    param_ref(cx, key, node, params, neg, name)?;
                    CoeffSpec::Param {
                        name: name.to_owned(),
                        negate: neg,
                    }
                }
            });
        }
    }
    cx.interval(key, node).map(CoeffSpec::Value)
}

fn parse_term(cx: &Ctx, key: &str, node: &Node, params: &Params) -> R<TermSpec> {
    let t = cx.table(key, node)?;
    cx.check_keys(key, t, TERM_KEYS)?;
    let coeff = term_coeff(cx, key, node, t, params)?;
    let power = match t.get("power") {
        Some(p) => cx.integer(&join(key, "power"), p, 0, MAX_POWER)? as u32,
        None => 0,
    };
    let tkey = join(key, "tau");
    let tau_param = t.get("tau").and_then(|tn| match &tn.value {
        Value::Str(s) => reference(s).map(|(neg, name)| (neg, name.to_owned())),
        _ => None,
    });
    let tau = match t.get("tau") {
        Some(tn) => Some(match &tn.value {
            Value::Str(s) if reference(s).is_some() => {
                let (neg, name) = reference(s).unwrap_or((false, ""));
                if matches!(name, "mu" | "a_j") {
                    return Err(cx.err(
                        &tkey,
                        Some(tn),
                        "a delay must be a number or a parameter, not `mu`/`a_j`",
                    ));
                }
                param_ref(cx, &tkey, tn, params, neg, name)?
            }
            _ => cx.exact(&tkey, tn)?,
        }),
        None => None,
    };
    let kernel = term_kernel(cx, key, node, t, tau)?;
    Ok(TermSpec {
        coeff,
        power,
        kernel,
        tau_param,
    })
}

/// A term's `coeff`: one number (or parameter reference), or the list `[c0, c1, ...]` of
/// c0 + c1·α + ….
fn term_coeff(
    cx: &Ctx,
    key: &str,
    node: &Node,
    t: &BTreeMap<String, Node>,
    params: &Params,
) -> R<Vec<CoeffSpec>> {
    let ckey = join(key, "coeff");
    let cnode = t.get("coeff").ok_or_else(|| {
        cx.err(
            &ckey,
            Some(node),
            "missing key `coeff`: c(α) as a number, or [c0, c1, ...] for c0 + c1·α + ...",
        )
    })?;
    let coeff = match &cnode.value {
        Value::Array(entries) => {
            if entries.is_empty() || entries.len() > MAX_DEGREE_IN_ALPHA {
                return Err(cx.err(
                    &ckey,
                    Some(cnode),
                    format!("a coefficient list needs 1 to {MAX_DEGREE_IN_ALPHA} entries"),
                ));
            }
            entries
                .iter()
                .enumerate()
                .map(|(m, e)| coeff_entry(cx, &format!("{ckey}[{}]", m + 1), e, params))
                .collect::<R<Vec<_>>>()?
        }
        _ => vec![coeff_entry(cx, &ckey, cnode, params)?],
    };
    Ok(coeff)
}

/// A term's kernel from `kernel` and the (already read) delay `tau`: "one" without a delay,
/// "exp" with a delay ≥ 0, "phi" with a window > 0 ("exp" when only `tau` is given).
fn term_kernel(
    cx: &Ctx,
    key: &str,
    node: &Node,
    t: &BTreeMap<String, Node>,
    tau: Option<Rational>,
) -> R<Kernel> {
    let tkey = join(key, "tau");
    let kernel_name = match t.get("kernel") {
        Some(k) => cx.string(&join(key, "kernel"), k)?.to_owned(),
        None if tau.is_some() => "exp".into(),
        None => "one".into(),
    };
    let tau_node = t.get("tau");
    let kernel = match (kernel_name.as_str(), tau) {
        ("one", None) => Kernel::One,
        ("one", Some(_)) => {
            return Err(cx.err(&tkey, tau_node, "kernel \"one\" takes no `tau` (use kernel = \"exp\" or \"phi\")"))
        }
        ("exp" | "phi", None) => {
            return Err(cx.err(
                &tkey,
                Some(node),
                format!("kernel \"{kernel_name}\" needs a delay `tau`"),
            ))
        }
        ("exp", Some(tau)) => {
            if tau < 0 {
                return Err(cx.err(&tkey, tau_node, format!("the delay tau = {} is negative; delays must be ≥ 0", exact_string(&tau))));
            }
            Kernel::Exp { tau }
        }
        ("phi", Some(tau)) => {
            if tau <= 0 {
                return Err(cx.err(
                    &tkey,
                    tau_node,
                    format!("the window tau = {} of a \"phi\" kernel (1 − e^(−λτ))/λ must be > 0", exact_string(&tau)),
                ));
            }
            Kernel::Phi { tau }
        }
        (other, _) => {
            return Err(cx.err(
                &join(key, "kernel"),
                t.get("kernel"),
                format!("unknown kernel `{other}`; expected \"one\" (1), \"exp\" (e^(−λτ)) or \"phi\" ((1 − e^(−λτ))/λ)"),
            ))
        }
    };
    Ok(kernel)
}

fn check_components_against_network(
    cx: &Ctx,
    net: &Network,
    components: &[Component],
    top: &BTreeMap<String, Node>,
) -> R<()> {
    let total: usize = components.iter().map(|c| c.dim * c.multiplicity).sum();
    if total != net.agents {
        return Err(cx.err(
            "component",
            top.get("component"),
            format!(
                "the components' dim × multiplicity add up to {total}, but R^n has n = {} agents",
                net.agents
            ),
        ));
    }
    // For exact eigenvalues: dim ker(C − mu I) must hold the components with that mu.
    let mut by_mu: Vec<(Rational, usize, Vec<&str>)> = Vec::new();
    for c in components.iter().filter(|c| c.mu.is_point()) {
        match by_mu.iter_mut().find(|(m, _, _)| *m == c.mu.lo) {
            Some(e) => {
                e.1 += c.dim * c.multiplicity;
                e.2.push(&c.name);
            }
            None => by_mu.push((c.mu.lo.clone(), c.dim * c.multiplicity, vec![&c.name])),
        }
    }
    for (mu, need, names) in by_mu {
        let have = nullity(&net.coupling, &mu);
        if have < need {
            // Point at the `mu` of the first component that claims this eigenvalue.
            let first = names.first().copied().unwrap_or("");
            let idx = components.iter().position(|c| c.name == first).unwrap_or(0);
            let mu_node = top
                .get("component")
                .and_then(|n| match &n.value {
                    Value::Array(a) => a.get(idx),
                    _ => None,
                })
                .and_then(|n| match &n.value {
                    Value::Table(t) => t.get("mu"),
                    _ => None,
                });
            return Err(cx.err(
                &format!("component[{}].mu", idx + 1),
                mu_node.or(top.get("component")),
                format!(
                    "component(s) {} claim mu = {} on a space of dimension {need}, but dim ker(C − mu·I) = {have}",
                    names.join(", "),
                    exact_string(&mu)
                ),
            ));
        }
    }
    Ok(())
}

/// The `[[component]]`s listed next to a `[network]` must be the ones derived from it: the same
/// names, and for each the same dim and multiplicity and a `mu` that meets the derived enclosure.
fn check_agreement(
    cx: &Ctx,
    listed: &[Component],
    derived: &[Component],
    top: &BTreeMap<String, Node>,
) -> R<()> {
    let show = |cs: &[Component]| -> String {
        cs.iter()
            .map(|c| {
                format!(
                    "{} (dim {}, multiplicity {}, mu {})",
                    c.name,
                    c.dim,
                    c.multiplicity,
                    if c.mu.is_point() {
                        exact_string(&c.mu.lo)
                    } else {
                        format!("[{}, {}]", exact_string(&c.mu.lo), exact_string(&c.mu.hi))
                    }
                )
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    let agree = listed.len() == derived.len()
        && derived.iter().all(|d| {
            listed.iter().any(|c| {
                c.name == d.name
                    && c.dim == d.dim
                    && c.multiplicity == d.multiplicity
                    && c.mu.lo <= d.mu.hi
                    && d.mu.lo <= c.mu.hi
            })
        });
    if agree {
        return Ok(());
    }
    Err(cx.err(
        "component",
        top.get("component"),
        format!(
            "the listed components do not agree with the isotypic decomposition of [network]: listed {}; derived {}",
            show(listed),
            show(derived)
        ),
    ))
}

/// Every component's difference operator must be strongly stable (for the memory kinds this
/// repeats the |gamma| < 1 check of `parse_params`, which gives the clearer message).
fn check_difference_operator(cx: &Ctx, model: &Model, top: &BTreeMap<String, Node>) -> R<()> {
    for (i, c) in model.components.iter().enumerate() {
        let f = model.charfn(c);
        let (key, node) = if model.component_terms.contains_key(&c.name) {
            let node = top
                .get("component")
                .and_then(|n| match &n.value {
                    Value::Array(a) => a.get(i),
                    _ => None,
                })
                .and_then(|n| match &n.value {
                    Value::Table(t) => t.get("term"),
                    _ => None,
                });
            (format!("component[{}].term", i + 1), node)
        } else if top.contains_key("term") {
            ("term".to_owned(), top.get("term"))
        } else {
            ("parameters".to_owned(), top.get("parameters"))
        };
        if let Err(m) = super::principal::principal_part(&f).and_then(|p| p.check_stable()) {
            return Err(cx.err(&key, node, format!("component `{}`: {m}", c.name)));
        }
    }
    Ok(())
}
