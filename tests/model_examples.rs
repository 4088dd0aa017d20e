//! The shipped model files: each parses, has the components the reference data says, and its
//! characteristic functions are the contract's formulas (contract §2.1), checked by evaluating the
//! term lists with an evaluator written here (double precision, complex) against the formulas.

use hopfcert::charfn::{CharFn, Kernel, RatInterval, Term};
use hopfcert::model::{self, Component, Kind, Model};
use num_complex::Complex64;
use rug::Rational;
use std::path::PathBuf;

fn example(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("examples")
        .join(name)
}

fn load(name: &str) -> Model {
    model::load(&example(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn q(s: &str) -> Rational {
    model::number::parse_exact(s).unwrap()
}

fn pt(s: &str) -> RatInterval {
    RatInterval::point(q(s))
}

/// Σ_i c_i(α) λ^{k_i} K_i(λ) in double precision (non-rigorous; a test oracle only).
fn eval(f: &CharFn, alpha: f64, lambda: Complex64) -> Complex64 {
    let mut s = Complex64::new(0.0, 0.0);
    for t in &f.terms {
        let mid = |x: &RatInterval| (x.lo.to_f64() + x.hi.to_f64()) / 2.0;
        let c: f64 = t
            .coeff
            .iter()
            .enumerate()
            .map(|(m, x)| mid(x) * alpha.powi(m as i32))
            .sum();
        let k = match &t.kernel {
            Kernel::One => Complex64::new(1.0, 0.0),
            Kernel::Exp { tau } => (-lambda * tau.to_f64()).exp(),
            Kernel::Phi { tau } => {
                let tau = tau.to_f64();
                if lambda.norm() * tau < 1e-6 {
                    tau - lambda * tau * tau / 2.0
                } else {
                    (1.0 - (-lambda * tau).exp()) / lambda
                }
            }
            Kernel::ExpOver { .. } | Kernel::PhiOver { .. } => panic!("exact delays only"),
        };
        s += c * lambda.powu(t.power) * k;
    }
    s
}

fn phi(lambda: Complex64, tau: f64) -> Complex64 {
    (1.0 - (-lambda * tau).exp()) / lambda
}

const LAMBDAS: [(f64, f64); 5] = [
    (0.3, 1.7),
    (-0.8, 0.25),
    (1.1, -3.0),
    (0.01, 12.0),
    (-2.0, 0.0),
];
const ALPHAS: [f64; 3] = [0.0, 0.37, 6.01];

fn close(a: Complex64, b: Complex64) -> bool {
    (a - b).norm() <= 1e-12 * (1.0 + a.norm().max(b.norm()))
}

/// Checks P_j against `formula(a_j, α, λ)` for every component at the sample points.
fn check_formula(m: &Model, formula: impl Fn(f64, f64, Complex64) -> Complex64) {
    for c in &m.components {
        let f = m.charfn(c);
        let aj = m.a_j(c).lo.to_f64();
        for &(re, im) in &LAMBDAS {
            for &alpha in &ALPHAS {
                let l = Complex64::new(re, im);
                let (got, want) = (eval(&f, alpha, l), formula(aj, alpha, l));
                assert!(
                    close(got, want),
                    "{} {}: P({alpha}, {l}) = {got}, formula {want}",
                    m.name,
                    c.name
                );
            }
        }
    }
}

#[test]
fn every_example_parses() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut n = 0;
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "toml") {
            let m = model::load(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            assert!(!m.components.is_empty());
            assert_eq!(m.source_toml, std::fs::read_to_string(&p).unwrap());
            n += 1;
        }
    }
    assert!(n >= 6, "expected at least six example files, found {n}");
}

#[test]
fn default_model_is_the_uav_octahedron() {
    let m = model::default_model();
    assert_eq!(m.kind, Kind::Distributed);
    assert_eq!(m.source_toml, model::DEFAULT_MODEL_TOML);
    assert_eq!(
        model::DEFAULT_MODEL_TOML,
        std::fs::read_to_string(example("uav_octahedron.toml")).unwrap()
    );
    assert_eq!(m.params.a(), Some(&q("1")));
    assert_eq!(m.params.b(), Some(&q("1")));
    assert_eq!(m.params.tau(), Some(&q("1")));
    let net = m.network.as_ref().unwrap();
    assert_eq!(net.agents, 6);
    // (1,5,3,6) and (2,6,4,5), 0-based images.
    assert_eq!(
        net.generators,
        vec![vec![4, 1, 5, 3, 2, 0], vec![0, 5, 2, 4, 1, 3]]
    );
    // C = (1/4)·adjacency of the octahedron: p_i, p_k adjacent iff not antipodal (1-3, 2-4, 5-6).
    let antipode = [2, 3, 0, 1, 5, 4];
    for (i, &anti) in antipode.iter().enumerate() {
        for k in 0..6 {
            let want = if i == k || anti == k {
                q("0")
            } else {
                q("1/4")
            };
            assert_eq!(net.coupling[i][k], want, "C[{i}][{k}]");
        }
    }
    let want = [
        ("V0", "1", "2", 1),
        ("V2", "-1/2", "1/2", 2),
        ("V3", "0", "1", 3),
    ];
    assert_eq!(m.components.len(), 3);
    for ((name, mu, aj, dim), c) in want.iter().zip(&m.components) {
        assert_eq!(c.name, *name);
        assert_eq!(c.mu, pt(mu));
        assert_eq!(m.a_j(c), pt(aj));
        assert_eq!((c.dim, c.multiplicity), (*dim, 1));
    }
    // Exactly the contract's terms: λ + a_j + α b (1 − e^{−λτ})/λ.
    let v2 = m.component("V2").unwrap();
    let f = m.charfn(v2);
    assert_eq!(
        f.terms,
        vec![
            Term {
                coeff: vec![pt("1")],
                power: 1,
                kernel: Kernel::One
            },
            Term {
                coeff: vec![pt("1/2")],
                power: 0,
                kernel: Kernel::One
            },
            Term {
                coeff: vec![pt("0"), pt("1")],
                power: 0,
                kernel: Kernel::Phi { tau: q("1") }
            },
        ]
    );
    check_formula(&m, |aj, alpha, l| l + aj + alpha * 1.0 * phi(l, 1.0));
}

#[test]
fn unknown_component_lists_the_valid_names() {
    let m = model::default_model();
    let e = m.component("V1").unwrap_err().to_string();
    assert!(e.contains("V1") && e.contains("V0, V2, V3"), "{e}");
}

/// Components of the market examples against the reference data (copied from
/// ../shared/reference/constants/markets_*.json into tests/data): our `V<k>` is the χ_k component
/// (the dissertation's V3/V4 labels are swapped, seed errata 6).
fn check_against_reference(m: &Model, key: &str) {
    let data: serde_json::Value =
        serde_json::from_str(include_str!("data/model_reference_components.json")).unwrap();
    let r = &data["models"][key];
    for (k, v) in r["parameters"].as_object().unwrap() {
        if let Some(p) = m.params.get(k) {
            assert_eq!(p, &q(v.as_str().unwrap()), "parameter {k}");
        }
    }
    let refs = r["components"].as_array().unwrap();
    assert_eq!(refs.len(), m.components.len());
    let net = m.network.as_ref().unwrap();
    for rc in refs {
        let chi = rc["s4_character"].as_str().unwrap();
        let name = format!("V{}", chi.trim_start_matches("chi_"));
        let c = m.component(&name).unwrap();
        let mu = q(rc["mu_j"].as_str().unwrap());
        assert_eq!(c.mu, RatInterval::point(mu.clone()), "{key} {name}");
        assert_eq!(m.a_j(c), pt(rc["a_j"].as_str().unwrap()), "{key} {name}");
        assert_eq!(c.dim as u64, rc["dim_V_j"].as_u64().unwrap());
        assert_eq!(c.multiplicity as u64, rc["m_j"].as_u64().unwrap());
        // C v = mu v, exactly, for the reference eigenbasis of the component.
        for v in rc["eigenspace_basis"].as_array().unwrap() {
            let v: Vec<Rational> = v
                .as_array()
                .unwrap()
                .iter()
                .map(|x| Rational::from(x.as_i64().unwrap()))
                .collect();
            for i in 0..net.agents {
                let cv: Rational = (0..net.agents)
                    .map(|k| Rational::from(&net.coupling[i][k] * &v[k]))
                    .sum();
                assert_eq!(cv, Rational::from(&mu * &v[i]), "{key} {name} row {i}");
            }
        }
    }
}

fn hamming_coupling_ok(m: &Model) {
    let net = m.network.as_ref().unwrap();
    let c = [q("0"), q("0.15"), q("0.05"), q("0.01")];
    for i in 0..8usize {
        for k in 0..8usize {
            assert_eq!(net.coupling[i][k], c[(i ^ k).count_ones() as usize]);
        }
    }
    // Each generator preserves C exactly (also enforced by the parser).
    for g in &net.generators {
        for i in 0..8 {
            for k in 0..8 {
                assert_eq!(net.coupling[g[i]][g[k]], net.coupling[i][k]);
            }
        }
    }
    assert_eq!(net.generators.len(), 2);
}

#[test]
fn markets_chartists() {
    let m = load("markets_chartists.toml");
    assert_eq!(m.kind, Kind::Pseudoneutral);
    assert_eq!(m.params.gamma(), Some(&q("0.04")));
    assert_eq!(m.params.tau1(), Some(&q("20")));
    assert_eq!(m.params.tau2(), Some(&q("60")));
    hamming_coupling_ok(&m);
    check_against_reference(&m, "markets_chartists");
    let (g, b, t1, t2) = (0.04, 0.2, 20.0, 60.0);
    check_formula(&m, |aj, alpha, l| {
        l + g * ((-l * t1).exp() - 1.0) + aj + alpha * b * phi(l, t2)
    });
}

#[test]
fn markets_momentum() {
    let m = load("markets_momentum.toml");
    assert_eq!(m.kind, Kind::Neutral);
    assert_eq!(m.params.gamma(), Some(&q("0.2")));
    assert_eq!(m.params.tau1(), Some(&q("0.5")));
    hamming_coupling_ok(&m);
    check_against_reference(&m, "markets_momentum");
    let (g, b, t1, t2) = (0.2, 0.2, 0.5, 60.0);
    check_formula(&m, |aj, alpha, l| {
        l * (1.0 - g * (-l * t1).exp()) + aj + alpha * b * phi(l, t2)
    });
    assert_eq!(m.tau_max(), q("60"));
}

#[test]
fn uav_against_reference() {
    check_against_reference(&model::default_model(), "uav_octahedron");
}

#[test]
fn wright() {
    let m = load("wright.toml");
    assert_eq!(m.kind, Kind::Quasipolynomial);
    assert_eq!(m.components.len(), 1);
    assert_eq!(m.components[0].name, "P");
    check_formula(&m, |_, alpha, l| l + alpha * (-l).exp());
    // The published Hopf points: P(π/2 + 2kπ, i(π/2 + 2kπ)) = 0.
    let f = m.charfn(&m.components[0]);
    for k in 0..4 {
        let w = std::f64::consts::FRAC_PI_2 + 2.0 * std::f64::consts::PI * k as f64;
        assert!(eval(&f, w, Complex64::new(0.0, w)).norm() < 1e-12);
    }
}

#[test]
fn hayes() {
    let m = load("hayes.toml");
    assert_eq!(m.params.get("a"), Some(&q("-1")));
    let (a, b, tau) = (-1.0, -2.0, 1.0);
    check_formula(&m, |_, _, l| l - a - b * (-l * tau).exp());
    // Its Lambert-W roots λ = a + W_k(bτ e^{−aτ})/τ = −1 + W_k(−2e), k = 0 and 1 (and their
    // conjugates, k = −1, −2); 30 digits from mpmath.lambertw, checked at 200 bits.
    let f = m.charfn(&m.components[0]);
    for (re, im) in [
        (
            "-0.0924843222914664099315978493292",
            "1.99728269103946399490539807919",
        ),
        (
            "-1.36301983288197709010923872863",
            "7.8075189136005864481275331286",
        ),
    ] {
        for sign in ["", "-"] {
            let v = eval_mp(&f, "0", re, &format!("{sign}{im}"));
            assert!(v < 1e-28, "|P({re} ± {im}i)| = {v}");
        }
    }
    // A point that is not a root.
    assert!(eval_mp(&f, "0", "-0.09", "2") > 1e-3);
}

/// |P(α, λ)| evaluated at 200 bits with MPFR (rug), a second oracle independent of `eval`.
fn eval_mp(f: &CharFn, alpha: &str, re: &str, im: &str) -> f64 {
    use rug::{Complex, Float};
    const PREC: u32 = 200;
    let fl = |s: &str| Float::with_val(PREC, Float::parse(s).unwrap());
    let alpha = fl(alpha);
    let l = Complex::with_val(PREC, (fl(re), fl(im)));
    let mut sum = Complex::with_val(PREC, 0);
    for t in &f.terms {
        let mut c = Float::with_val(PREC, 0);
        let mut pow = Float::with_val(PREC, 1);
        for x in &t.coeff {
            assert!(x.is_point());
            c += Float::with_val(PREC, &x.lo) * &pow;
            pow *= &alpha;
        }
        let kernel = match &t.kernel {
            Kernel::One => Complex::with_val(PREC, 1),
            Kernel::Exp { tau } => {
                (Complex::with_val(PREC, -&l) * Float::with_val(PREC, tau)).exp()
            }
            Kernel::Phi { tau } => {
                let e = (Complex::with_val(PREC, -&l) * Float::with_val(PREC, tau)).exp();
                Complex::with_val(PREC, 1 - e) / &l
            }
            Kernel::ExpOver { .. } | Kernel::PhiOver { .. } => panic!("exact delays only"),
        };
        let mut lp = Complex::with_val(PREC, 1);
        for _ in 0..t.power {
            lp *= &l;
        }
        sum += lp * kernel * c;
    }
    sum.abs().real().to_f64()
}

#[test]
fn wright_hopf_points_high_precision() {
    // α = β = π/2 + 2kπ is an exact zero of λ + α e^{−λ} at λ = iβ (Wright).
    use rug::float::Constant;
    use rug::Float;
    let m = load("wright.toml");
    let f = m.charfn(&m.components[0]);
    let pi = Float::with_val(200, Constant::Pi);
    for k in 0..3 {
        let w = Float::with_val(200, &pi / 2u32) + Float::with_val(200, &pi * (2 * k) as u32);
        let s = w.to_string_radix(10, Some(60));
        assert!(eval_mp(&f, &s, "0", &s) < 1e-40, "k = {k}");
        assert!(eval_mp(&f, &s, "0.001", &s) > 1e-4);
    }
}

#[test]
fn qpmr_benchmark() {
    let m = load("qpmr_benchmark.toml");
    check_formula(&m, |_, _, s| {
        1.5 * s.powu(3)
            + 0.2 * s * s
            + 20.1
            + (s.powu(3) - 2.1 * s) * (-1.3 * s).exp()
            + 3.2 * s * (-3.5 * s).exp()
            + 1.4 * (-4.3 * s).exp()
    });
}

#[test]
fn json_intervals_enclose_exact_values() {
    // A component with an irrational-looking (non-terminating) eigenvalue: 1/3, and an enclosure.
    let text = r#"
name = "thirds"
kind = "distributed"
[parameters]
a = "1/7"
b = "1"
tau = "2"
[[component]]
name = "V0"
mu = "1/3"
[[component]]
name = "V1"
mu = ["-0.25", "1/6"]
dim = 2
multiplicity = 3
"#;
    let m = model::parse_str(text, "thirds.toml").unwrap();
    let j = m.show_json();
    let comps = j["components"].as_array().unwrap();
    for (c, jc) in m.components.iter().zip(comps) {
        for (field, exact) in [("mu", c.mu.clone()), ("a_j", m.a_j(c))] {
            let lo = q(jc[field][0].as_str().unwrap());
            let hi = q(jc[field][1].as_str().unwrap());
            assert!(lo <= exact.lo && exact.hi <= hi, "{field}: [{lo}, {hi}]");
            // ~20 significant digits: width below 1e-19 relative.
            let slack = Rational::from(&hi - &lo) - Rational::from(&exact.hi - &exact.lo);
            assert!(
                slack.to_f64() <= 1e-18 * (1.0 + hi.to_f64().abs()),
                "{field}: too wide"
            );
        }
    }
    assert_eq!(comps[1]["mu"][0], "-0.25");
    assert_eq!(comps[1]["dim"], 2);
    assert_eq!(comps[1]["multiplicity"], 3);
    let c0: &Component = &m.components[0];
    assert_eq!(m.a_j(c0), RatInterval::point(Rational::from((10, 21))));
}
