//! Bad model files: each gives a `ModelError` that says what (message) and where (origin, TOML key,
//! line), and nothing panics — not even on random garbage or mutated valid files (proptest).

use hopfcert::model::{self, ModelError};
use proptest::prelude::*;

const UAV: &str = include_str!("../examples/uav_octahedron.toml");
const MOMENTUM: &str = include_str!("../examples/markets_momentum.toml");
const QPMR: &str = include_str!("../examples/qpmr_benchmark.toml");

fn err(text: &str) -> ModelError {
    match model::parse_str(text, "bad.toml") {
        Ok(m) => panic!("accepted a bad model: {m:?}"),
        Err(e) => e,
    }
}

/// Asserts the error mentions every `needle`, names `key` (if given) and `line` (if given).
fn expect(text: &str, needles: &[&str], key: Option<&str>, line: Option<usize>) -> ModelError {
    let e = err(text);
    let msg = e.to_string();
    assert!(msg.starts_with("bad.toml"), "no origin in: {msg}");
    for n in needles {
        assert!(msg.contains(n), "`{n}` not in: {msg}");
    }
    if let Some(k) = key {
        assert_eq!(e.key(), Some(k), "{msg}");
    }
    if let Some(l) = line {
        assert_eq!(e.line(), Some(l), "{msg}");
        assert!(msg.contains(&format!("bad.toml:{l}:")), "{msg}");
    }
    e
}

const SCALAR: &str = r#"name = "scalar"
kind = "distributed"
[parameters]
a = "1"
b = "1"
tau = "1"
[[component]]
name = "V0"
mu = "0"
"#;

const NEUTRAL: &str = r#"name = "neutral scalar"
kind = "neutral"
[parameters]
a = "0.5"
b = "0.2"
gamma = "0.2"
tau1 = "0.5"
tau2 = "60"
[[component]]
name = "V0"
mu = "0"
"#;

const NET: &str = r#"name = "triangle"
kind = "distributed"
[parameters]
a = "1"
b = "1"
tau = "1"
[network]
agents = 3
symmetry = ["(1,2,3)"]
coupling = [
  ["0", "1/2", "1/2"],
  ["1/2", "0", "1/2"],
  ["1/2", "1/2", "0"],
]
[[component]]
name = "V0"
mu = "1"
[[component]]
name = "V1"
mu = "-1/2"
dim = 2
"#;

#[test]
fn the_fixtures_themselves_are_valid() {
    for t in [SCALAR, NEUTRAL, NET] {
        model::parse_str(t, "ok.toml").unwrap();
    }
}

#[test]
fn malformed_toml_reports_the_line() {
    let e = expect(
        "name = \"x\"\nkind = \"distributed\"\n[parameters\na = 1\n",
        &["malformed TOML"],
        None,
        Some(3),
    );
    assert!(matches!(e, ModelError::Syntax { .. }));
    expect(
        "name = \"x\"\nkind = \"distributed\"\nname = \"y\"\n",
        &["malformed TOML"],
        None,
        Some(3),
    );
    expect("name = \"x\nkind = 1\n", &["malformed TOML"], None, Some(1));
}

#[test]
fn missing_and_unknown_keys() {
    expect(
        &SCALAR.replace("tau = \"1\"\n", ""),
        &["missing parameter `tau`", "a, b, tau"],
        Some("parameters.tau"),
        None,
    );
    expect(
        &SCALAR.replace("name = \"scalar\"\n", ""),
        &["missing key `name`"],
        Some("name"),
        None,
    );
    expect(
        &SCALAR.replace("kind = \"distributed\"\n", ""),
        &["missing key `kind`"],
        Some("kind"),
        None,
    );
    expect(
        &SCALAR.replace("tau = \"1\"", "tau = \"1\"\ngamma = \"0.1\""),
        &["unknown parameter `gamma`", "distributed"],
        Some("parameters.gamma"),
        Some(7),
    );
    expect(
        &format!("{SCALAR}colour = \"red\"\n"),
        &["unknown key `colour`"],
        None,
        None,
    );
    expect(
        &SCALAR.replace("kind = \"distributed\"", "kind = \"retarded\""),
        &["unknown kind `retarded`", "quasipolynomial"],
        Some("kind"),
        Some(2),
    );
    expect(
        &SCALAR.replace("[[component]]\nname = \"V0\"\nmu = \"0\"\n", ""),
        &["neither a [network] nor [[component]]s"],
        None,
        None,
    );
    expect(
        &SCALAR.replace("mu = \"0\"", ""),
        &["missing key `mu`"],
        Some("component[1].mu"),
        None,
    );
}

#[test]
fn bad_numbers_and_types() {
    expect(
        &SCALAR.replace("a = \"1\"", "a = \"0.1.5\""),
        &["`0.1.5` is not a number"],
        Some("parameters.a"),
        Some(4),
    );
    expect(
        &SCALAR.replace("a = \"1\"", "a = \"1/0\""),
        &["zero denominator"],
        Some("parameters.a"),
        Some(4),
    );
    expect(
        &SCALAR.replace("a = \"1\"", "a = true"),
        &["expected a number", "a boolean"],
        Some("parameters.a"),
        Some(4),
    );
    expect(
        &SCALAR.replace("a = \"1\"", "a = 1979-05-27"),
        &["expected a number", "a datetime"],
        Some("parameters.a"),
        None,
    );
    expect(
        &SCALAR.replace("a = \"1\"", "a = nan"),
        &["not a finite number"],
        Some("parameters.a"),
        Some(4),
    );
    expect(
        &SCALAR.replace("a = \"1\"", "a = \"1e999999\""),
        &["not a number"],
        Some("parameters.a"),
        None,
    );
    expect(
        &SCALAR.replace("mu = \"0\"", "mu = [\"1\", \"0\"]"),
        &["lo = 1 > hi = 0"],
        Some("component[1].mu"),
        None,
    );
    expect(
        &format!("{SCALAR}dim = 0\n"),
        &["out of range"],
        Some("component[1].dim"),
        Some(10),
    );
    expect(
        &format!("{SCALAR}dim = \"2\"\n"),
        &["expected an integer"],
        Some("component[1].dim"),
        Some(10),
    );
    expect(
        &SCALAR.replace("name = \"scalar\"", "name = 3"),
        &["expected a string"],
        Some("name"),
        Some(1),
    );
    expect(
        &format!("{SCALAR}[[component]]\nname = \"V0\"\nmu = \"1\"\n"),
        &["duplicate component name `V0`"],
        None,
        None,
    );
}

#[test]
fn toml_floats_and_integers_are_exact() {
    let m = model::parse_str(
        &SCALAR
            .replace("a = \"1\"", "a = 0.15")
            .replace("b = \"1\"", "b = 2"),
        "f.toml",
    )
    .unwrap();
    assert_eq!(m.params.a().unwrap(), &rug::Rational::from((3, 20)));
    assert_eq!(m.params.b().unwrap(), &rug::Rational::from(2));
}

#[test]
fn delays() {
    expect(
        &SCALAR.replace("tau = \"1\"", "tau = \"-1\""),
        &["must be > 0"],
        Some("parameters.tau"),
        Some(6),
    );
    expect(
        &SCALAR.replace("tau = \"1\"", "tau = \"0\""),
        &["must be > 0"],
        Some("parameters.tau"),
        Some(6),
    );
    expect(
        &NEUTRAL.replace("tau1 = \"0.5\"", "tau1 = \"-0.5\""),
        &["negative"],
        Some("parameters.tau1"),
        Some(7),
    );
    expect(
        &NEUTRAL.replace("tau2 = \"60\"", "tau2 = \"-60\""),
        &["must be > 0"],
        Some("parameters.tau2"),
        Some(8),
    );
}

#[test]
fn neutral_needs_a_stable_difference_operator() {
    for g in ["1", "-1", "1.5", "-7/3"] {
        expect(
            &NEUTRAL.replace("gamma = \"0.2\"", &format!("gamma = \"{g}\"")),
            &["|gamma|", "≥ 1", "stable"],
            Some("parameters.gamma"),
            Some(6),
        );
    }
    model::parse_str(
        &NEUTRAL.replace("gamma = \"0.2\"", "gamma = \"-0.999\""),
        "ok",
    )
    .unwrap();
    // The same rule for neutral quasipolynomials: 1.5 s^3 + s^3 e^{-1.3 s} is fine, 1.5 + 1.5 is not.
    let bad = QPMR.replacen("coeff = \"1\"\npower = 3", "coeff = \"1.5\"\npower = 3", 1);
    expect(&bad, &["not strongly stable", "= 1.5"], Some("term"), None);
    let advanced = "name = \"adv\"\nkind = \"quasipolynomial\"\n[[term]]\ncoeff = \"1\"\npower = 1\ntau = \"1\"\n[[term]]\ncoeff = \"1\"\n";
    expect(advanced, &["no non-delayed part"], Some("term"), None);
    let alpha_lead =
        "name = \"x\"\nkind = \"quasipolynomial\"\n[[term]]\ncoeff = [\"1\", \"1\"]\npower = 1\n";
    expect(alpha_lead, &["depends on α"], Some("term"), None);
}

#[test]
fn symmetry_generators() {
    expect(
        &NET.replace("(1,2,3)", "(1,2)(2,3)"),
        &["point 2 appears twice", "not a permutation"],
        Some("network.symmetry[1]"),
        Some(9),
    );
    expect(
        &NET.replace("(1,2,3)", "(1,4)"),
        &["point 4 is out of range 1..3"],
        Some("network.symmetry[1]"),
        Some(9),
    );
    expect(
        &NET.replace("(1,2,3)", "(0,1)"),
        &["out of range"],
        Some("network.symmetry[1]"),
        None,
    );
    expect(
        &NET.replace("(1,2,3)", "1,2,3"),
        &["expected `(`"],
        Some("network.symmetry[1]"),
        None,
    );
    expect(
        &NET.replace("(1,2,3)", "(1,2"),
        &["unclosed"],
        Some("network.symmetry[1]"),
        None,
    );
    model::parse_str(&NET.replace("(1,2,3)", "()"), "ok").unwrap();
    // A generator that does not preserve C.
    let skew = NET.replace("[\"0\", \"1/2\", \"1/2\"]", "[\"0\", \"1/3\", \"1/2\"]");
    expect(
        &skew,
        &["not invariant under (1,2,3)"],
        Some("network.symmetry[1]"),
        Some(9),
    );
}

#[test]
fn coupling_shape() {
    expect(
        &NET.replace("  [\"1/2\", \"1/2\", \"0\"],\n", ""),
        &["3 x 3", "2 rows"],
        Some("network.coupling"),
        Some(10),
    );
    expect(
        &NET.replace("[\"1/2\", \"0\", \"1/2\"]", "[\"1/2\", \"0\"]"),
        &["row 2", "2 entries", "must have 3"],
        Some("network.coupling[2]"),
        Some(12),
    );
    expect(
        &NET.replace("\"1/2\", \"0\", \"1/2\"", "\"1/2\", \"x\", \"1/2\""),
        &["`x` is not a number"],
        Some("network.coupling[2][2]"),
        Some(12),
    );
    expect(
        &NET.replace("agents = 3", "agents = 0"),
        &["out of range"],
        Some("network.agents"),
        Some(8),
    );
}

#[test]
fn components_must_fit_the_network() {
    expect(
        &NET.replace("dim = 2", "dim = 1"),
        &["add up to 2", "n = 3"],
        None,
        None,
    );
    expect(
        &NET.replace("mu = \"-1/2\"", "mu = \"-1/3\""),
        &["dim ker(C − mu·I) = 0"],
        Some("component[2].mu"),
        Some(20),
    );
    // No components: derivation needs the group stage (for now).
    let e = expect(
        NET.split("[[component]]").next().unwrap(),
        &["needs the group stage", "list [[component]]s explicitly"],
        Some("network"),
        Some(7),
    );
    assert!(matches!(e, ModelError::Unsupported { .. }));
}

#[test]
fn quasipolynomial_terms() {
    let base = "name = \"q\"\nkind = \"quasipolynomial\"\n[parameters]\nb = \"2\"\n[[term]]\ncoeff = \"1\"\npower = 1\n[[term]]\n";
    model::parse_str(&format!("{base}coeff = \"b\"\ntau = \"1\"\n"), "ok").unwrap();
    expect(
        &format!("{base}coeff = \"c\"\ntau = \"1\"\n"),
        &["`c` is not a parameter"],
        Some("term[2].coeff"),
        Some(9),
    );
    expect(
        &format!("{base}coeff = \"1\"\nkernel = \"sin\"\ntau = \"1\"\n"),
        &["unknown kernel `sin`"],
        Some("term[2].kernel"),
        Some(10),
    );
    expect(
        &format!("{base}coeff = \"1\"\nkernel = \"phi\"\ntau = \"0\"\n"),
        &["must be > 0"],
        Some("term[2].tau"),
        Some(11),
    );
    expect(
        &format!("{base}coeff = \"1\"\ntau = \"-1\"\n"),
        &["negative"],
        Some("term[2].tau"),
        Some(10),
    );
    expect(
        &format!("{base}coeff = \"1\"\nkernel = \"exp\"\n"),
        &["needs a delay `tau`"],
        Some("term[2].tau"),
        None,
    );
    expect(
        &format!("{base}coeff = \"1\"\nkernel = \"one\"\ntau = \"2\"\n"),
        &["takes no `tau`"],
        Some("term[2].tau"),
        None,
    );
    expect(
        &format!("{base}coeff = []\n"),
        &["1 to 64 entries"],
        Some("term[2].coeff"),
        None,
    );
    expect(
        &format!("{base}power = 1\n"),
        &["missing key `coeff`"],
        Some("term[2].coeff"),
        None,
    );
    expect(
        &format!("{base}coeff = \"1\"\npower = -1\n"),
        &["out of range"],
        Some("term[2].power"),
        None,
    );
    expect(
        &format!("{base}coeff = \"1\"\nfoo = 1\n"),
        &["unknown key `foo`", "coeff, power, kernel, tau"],
        Some("term[2].foo"),
        Some(10),
    );
    expect(
        "name = \"q\"\nkind = \"quasipolynomial\"\n",
        &["needs [[term]]s"],
        None,
        None,
    );
    // A component's own term list is checked too, and the error points at it.
    let own = "name = \"q\"\nkind = \"quasipolynomial\"\n[[component]]\nname = \"A\"\n[[component.term]]\ncoeff = \"1\"\npower = 1\n[[component.term]]\ncoeff = \"-mu\"\npower = 1\ntau = \"1\"\n";
    model::parse_str(
        &own.replace("name = \"A\"", "name = \"A\"\nmu = \"0.5\""),
        "ok",
    )
    .unwrap();
    expect(
        &own.replace("name = \"A\"", "name = \"A\"\nmu = \"-1\""),
        &["component `A`", "not strongly stable"],
        Some("component[1].term"),
        Some(6),
    );
    expect(
        &SCALAR.replace("[[component]]", "[[term]]\ncoeff = \"1\"\n[[component]]"),
        &["belong to kind = \"quasipolynomial\""],
        Some("term"),
        None,
    );
}

#[test]
fn unknown_nonlinearity() {
    expect(
        &format!("{SCALAR}[nonlinearity]\nf = \"sigmoid\"\n"),
        &["unknown function `sigmoid`", "tanh, linear, sin, atan"],
        Some("nonlinearity.f"),
        Some(11),
    );
    expect(
        &format!("{SCALAR}[nonlinearity]\nk = \"tanh\"\n"),
        &["unknown key `k`"],
        Some("nonlinearity.k"),
        Some(11),
    );
}

#[test]
fn io_errors_name_the_path() {
    let e = model::load(std::path::Path::new("/nonexistent/model.toml")).unwrap_err();
    assert!(matches!(e, ModelError::Io { .. }));
    assert!(e.to_string().contains("/nonexistent/model.toml"), "{e}");
}

fn mutate(text: &str, edits: &[(usize, u8, u8)]) -> String {
    let mut bytes = text.as_bytes().to_vec();
    let alphabet = b"[]{}=\"',.-+/0123456789e\n #()abcxyz_";
    for &(pos, op, ch) in edits {
        if bytes.is_empty() {
            break;
        }
        let p = pos % bytes.len();
        let c = alphabet[ch as usize % alphabet.len()];
        match op % 3 {
            0 => bytes[p] = c,
            1 => bytes.insert(p, c),
            _ => {
                bytes.remove(p);
            }
        }
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, .. ProptestConfig::default() })]

    /// Random text never panics the parser.
    #[test]
    fn garbage_never_panics(s in "\\PC{0,200}") {
        let _ = model::parse_str(&s, "garbage.toml");
    }

    /// Valid files with a few random byte edits parse or fail cleanly, never panic; when they parse,
    /// every component's characteristic function can be built and shown.
    #[test]
    fn mutated_models_never_panic(which in 0usize..4, edits in proptest::collection::vec((any::<usize>(), any::<u8>(), any::<u8>()), 1..6)) {
        let base = [UAV, MOMENTUM, QPMR, NET][which];
        let text = mutate(base, &edits);
        if let Ok(m) = model::parse_str(&text, "mutated.toml") {
            for c in &m.components {
                let _ = m.charfn(c);
            }
            let _ = m.show_json();
        }
    }

    /// Any decimal written as a TOML float is read as exactly that decimal.
    #[test]
    fn floats_read_as_written(mant in -99999i64..99999, exp in -12i32..12) {
        let x: f64 = format!("{mant}e{exp}").parse().unwrap();
        let text = SCALAR.replace("a = \"1\"", &format!("a = {x:?}"));
        let m = model::parse_str(&text, "f.toml").unwrap();
        let want = model::number::parse_exact(&format!("{x}")).unwrap();
        prop_assert_eq!(m.params.a().unwrap(), &want);
    }
}
