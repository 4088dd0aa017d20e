//! The quasipolynomial kind: references, per-component terms, principal parts, and equivalence with
//! the memory kinds written out as terms (README, "The quasipolynomial kind").

use hopfcert::charfn::{Kernel, RatInterval, Term};
use hopfcert::model::{self, Kind};
use rug::Rational;

fn q(s: &str) -> Rational {
    model::number::parse_exact(s).unwrap()
}

fn pt(s: &str) -> RatInterval {
    RatInterval::point(q(s))
}

#[test]
fn memory_kind_written_as_terms_is_the_same_function() {
    // The README's example: the pseudoneutral markets' V1 component as a quasipolynomial.
    let quasi = r#"
name = "markets V1 by hand"
kind = "quasipolynomial"
[[term]]
coeff = "1"
power = 1
[[term]]
coeff = "0.04"
tau = "20"
[[term]]
coeff = "0.15"
[[term]]
coeff = ["0", "0.2"]
kernel = "phi"
tau = "60"
"#;
    let mq = model::parse_str(quasi, "quasi.toml").unwrap();
    let mp = model::load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/markets_chartists.toml"
    )))
    .unwrap();
    let v1 = mp.component("V1").unwrap();
    assert_eq!(mq.charfn(&mq.components[0]), mp.charfn(v1));
}

#[test]
fn memory_kinds_exact_terms() {
    let m = model::load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/markets_momentum.toml"
    )))
    .unwrap();
    // λ − 0.2 λ e^{−0.5λ} + a_j + 0.2 α (1 − e^{−60λ})/λ, a_j = 0.5 + 0.09 for V3.
    let f = m.charfn(m.component("V3").unwrap());
    assert_eq!(
        f.terms,
        vec![
            Term {
                coeff: vec![pt("1")],
                power: 1,
                kernel: Kernel::One
            },
            Term {
                coeff: vec![pt("-0.2")],
                power: 1,
                kernel: Kernel::Exp { tau: q("0.5") }
            },
            Term {
                coeff: vec![pt("0.59")],
                power: 0,
                kernel: Kernel::One
            },
            Term {
                coeff: vec![pt("0"), pt("0.2")],
                power: 0,
                kernel: Kernel::Phi { tau: q("60") }
            },
        ]
    );
    let p = m.principal_part(m.component("V3").unwrap()).unwrap();
    assert!(p.is_neutral());
    assert_eq!((p.degree, p.c0.clone()), (1, pt("1")));
    assert_eq!(p.delayed, vec![(q("0.5"), pt("-0.2"))]);
    assert!(m.is_neutral());
    assert!(!model::default_model().is_neutral());
}

#[test]
fn references_and_per_component_terms() {
    let text = r#"
name = "two components"
kind = "quasipolynomial"
[parameters]
a = "1/2"
b = "3"
[[term]]                # λ + a_j − b α e^{−2λ}
coeff = "1"
power = 1
[[term]]
coeff = "a_j"
[[term]]
coeff = ["0", "-b"]
tau = "2"

[[component]]
name = "U"
mu = "1/4"

[[component]]
name = "W"
mu = ["-1", "-0.5"]
dim = 2
[[component.term]]      # W has its own: λ² − mu
coeff = "1"
power = 2
[[component.term]]
coeff = "-mu"
"#;
    let m = model::parse_str(text, "two.toml").unwrap();
    assert_eq!(m.kind, Kind::Quasipolynomial);
    let u = m.component("U").unwrap();
    assert_eq!(m.a_j(u), pt("3/4"));
    assert_eq!(
        m.charfn(u).terms,
        vec![
            Term {
                coeff: vec![pt("1")],
                power: 1,
                kernel: Kernel::One
            },
            Term {
                coeff: vec![pt("3/4")],
                power: 0,
                kernel: Kernel::One
            },
            Term {
                coeff: vec![pt("0"), pt("-3")],
                power: 0,
                kernel: Kernel::Exp { tau: q("2") }
            },
        ]
    );
    let w = m.component("W").unwrap();
    assert_eq!(w.dim, 2);
    assert_eq!(
        m.charfn(w).terms,
        vec![
            Term {
                coeff: vec![pt("1")],
                power: 2,
                kernel: Kernel::One
            },
            Term {
                coeff: vec![RatInterval::new(q("0.5"), q("1"))],
                power: 0,
                kernel: Kernel::One
            },
        ]
    );
    // The JSON enclosure of W's a_j = 1/2 + [−1, −1/2] = [−1/2, 0].
    let j = m.show_json();
    assert_eq!(j["components"][1]["a_j"], serde_json::json!(["-0.5", "0"]));
}

#[test]
fn qpmr_is_neutral_wright_and_hayes_retarded() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/");
    let load = |f: &str| model::load(std::path::Path::new(&format!("{dir}{f}"))).unwrap();
    let qp = load("qpmr_benchmark.toml");
    let p = qp.principal_part(&qp.components[0]).unwrap();
    assert_eq!(p.degree, 3);
    assert_eq!(p.c0, pt("1.5"));
    assert_eq!(p.delayed, vec![(q("1.3"), pt("1"))]);
    assert!(p.is_neutral() && p.check_stable().is_ok());
    assert!(!load("wright.toml").is_neutral());
    assert!(!load("hayes.toml").is_neutral());
    assert_eq!(load("qpmr_benchmark.toml").tau_max(), q("4.3"));
}

#[test]
fn phi_kernel_at_top_degree_counts_in_the_principal_part() {
    // λ·(1 − e^{−λ})/λ = 1 − e^{−λ} at degree 0 together with 2: principal part 3 − e^{−λ}.
    let text = "name = \"p\"\nkind = \"quasipolynomial\"\n[[term]]\ncoeff = \"1\"\npower = 1\nkernel = \"phi\"\ntau = \"1\"\n[[term]]\ncoeff = \"2\"\n";
    let m = model::parse_str(text, "p.toml").unwrap();
    let p = m.principal_part(&m.components[0]).unwrap();
    assert_eq!((p.degree, p.c0.clone()), (0, pt("3")));
    assert_eq!(p.delayed, vec![(q("1"), pt("-1"))]);
    // 1·(1 − e^{−λ}) alone: c0 = 1, delayed −1: not strongly stable.
    let bad = "name = \"p\"\nkind = \"quasipolynomial\"\n[[term]]\ncoeff = \"1\"\npower = 1\nkernel = \"phi\"\ntau = \"1\"\n";
    let e = model::parse_str(bad, "bad.toml").unwrap_err().to_string();
    assert!(e.contains("not strongly stable"), "{e}");
}

#[test]
fn scalar_network_is_one_component() {
    let text = "name = \"scalar\"\nkind = \"distributed\"\n[parameters]\na = \"1\"\nb = \"1\"\ntau = \"1\"\n[network]\nagents = 1\nsymmetry = []\ncoupling = [[\"0.3\"]]\n";
    let m = model::parse_str(text, "s.toml").unwrap();
    assert_eq!(m.components.len(), 1);
    assert_eq!(m.components[0].name, "V0");
    assert_eq!(m.a_j(&m.components[0]), pt("1.3"));
}

#[test]
fn listed_components_must_agree_with_the_derived_ones() {
    // A one-agent network is decomposed without the group stage (V0, mu = C[1][1]), so the
    // agreement check between listed and derived components is exercised here.
    let base = "name = \"scalar\"\nkind = \"distributed\"\n[parameters]\na = \"1\"\nb = \"1\"\ntau = \"1\"\n[network]\nagents = 1\nsymmetry = [\"()\"]\ncoupling = [[\"0.3\"]]\n[[component]]\n";
    model::parse_str(&format!("{base}name = \"V0\"\nmu = \"0.3\"\n"), "ok.toml").unwrap();
    let e = model::parse_str(&format!("{base}name = \"W\"\nmu = \"0.3\"\n"), "bad.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("do not agree") && e.contains("derived V0 (dim 1, multiplicity 1, mu 0.3)"),
        "{e}"
    );
    let e = model::parse_str(&format!("{base}name = \"V0\"\nmu = \"0.2\"\n"), "bad.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("dim ker"), "{e}");
}

#[test]
fn nonlinearities() {
    use hopfcert::model::OddFn;
    let base = "name = \"s\"\nkind = \"neutral\"\n[parameters]\na = \"1\"\nb = \"1\"\ngamma = \"0.5\"\ntau1 = \"1\"\ntau2 = \"1\"\n[[component]]\nname = \"V0\"\nmu = \"0\"\n";
    let m = model::parse_str(base, "s.toml").unwrap();
    assert_eq!(
        (m.nonlinearity.f, m.nonlinearity.h, m.nonlinearity.g),
        (OddFn::Tanh, OddFn::Tanh, OddFn::Tanh)
    );
    let m = model::parse_str(
        &format!("{base}[nonlinearity]\nf = \"linear\"\nh = \"sin\"\ng = \"arctan\"\n"),
        "s.toml",
    )
    .unwrap();
    assert_eq!(
        (m.nonlinearity.f, m.nonlinearity.h, m.nonlinearity.g),
        (OddFn::Linear, OddFn::Sin, OddFn::Atan)
    );
    // Each is odd with slope 1 at 0.
    for f in OddFn::ALL {
        assert_eq!(f.eval_f64(0.0), 0.0);
        assert_eq!(f.deriv_f64(0.0), 1.0);
        for x in [0.3, 1.7, -2.5] {
            assert!((f.eval_f64(-x) + f.eval_f64(x)).abs() < 1e-15);
            let h = 1e-6;
            let num = (f.eval_f64(x + h) - f.eval_f64(x - h)) / (2.0 * h);
            assert!((num - f.deriv_f64(x)).abs() < 1e-8, "{f:?} at {x}");
        }
        assert_eq!(OddFn::from_name(f.as_str()), Some(f));
    }
}
