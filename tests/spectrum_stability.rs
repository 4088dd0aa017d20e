//! Consensus stability against the reference data, errata 7 (the first loss of stability is not
//! always the first critical point in β), a steady-state bifurcation, and Wright's equation.
//!
//! Reference: `tests/data/constants/*.json`, copied from `/work/shared/reference/constants/`
//! (`global_alpha_order`: the smallest critical α over all components, certified complete).

mod common;
use common::{constants, example_model};

use hopfcert::certificate::{parse_dec_point, Certificate, Claim};
use hopfcert::model::{self, Model};
use hopfcert::spectrum::report::{certify_component, Options};
use hopfcert::spectrum::stability::certify_stability;
use hopfcert::spectrum::Range;
use hopfcert::verify::verify_certificate;
use rug::Rational;

fn q(s: &str) -> Rational {
    parse_dec_point(s).unwrap()
}

fn a_j_of(m: &Model, name: &str) -> Rational {
    let c = m.component(name).unwrap();
    m.a_j(c).lo
}

fn stability_certificate(m: &Model) -> (Certificate, hopfcert::spectrum::stability::Stability) {
    let st = certify_stability(m, 12).unwrap();
    let mut cert = Certificate::new(m);
    for r in &st.root_claims {
        cert.claims.push(Claim::RootCount(r.clone()));
    }
    for run in &st.runs {
        hopfcert::workflow::certify::add_run(&mut cert, run);
    }
    cert.claims.push(Claim::Stability(st.claim.clone()));
    (cert, st)
}

fn check(model_file: &str, ref_file: &str) {
    let m = example_model(model_file);
    let r = constants(ref_file);
    let (cert, st) = stability_certificate(&m);
    let rep = verify_certificate(&cert);
    assert!(
        rep.ok(),
        "{:?} {:?}",
        rep.errors,
        rep.outcomes
            .iter()
            .filter(|o| o.result.is_err())
            .collect::<Vec<_>>()
    );
    let first = &r["global_alpha_order"]["points"][0];
    let alpha = q(first["alpha"].as_str().unwrap());
    let (lo, hi) = (q(&st.claim.alpha_hat[0]), q(&st.claim.alpha_hat[1]));
    assert!(
        lo <= alpha && alpha <= hi,
        "{model_file}: α̂ {:?} vs {alpha}",
        st.claim.alpha_hat
    );
    assert_eq!(st.claim.loss, "hopf");
    // the first component, matched by a_j
    let label = first["component"].as_str().unwrap();
    let rc = r["components"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["label"] == label)
        .unwrap();
    assert_eq!(
        a_j_of(&m, &st.claim.first_component),
        q(rc["a_j"].as_str().unwrap())
    );
    assert_eq!(
        st.claim.first_n,
        Some(first["n"].as_u64().unwrap() as usize)
    );
}

#[test]
fn uav_stability() {
    check("uav_octahedron.toml", "uav_octahedron_distributed.json");
}

#[test]
fn chartists_stability() {
    check(
        "markets_chartists.toml",
        "markets_chartists_pseudoneutral.json",
    );
}

#[test]
fn momentum_stability() {
    check("markets_momentum.toml", "markets_momentum_neutral.json");
}

/// Errata 7: on the chartists' a_j = 0.31 component (the text's V3) the second critical point in β
/// has the smaller α (≈ 0.22102, not 0.27955): the smallest α of the component is at n = 2.
#[test]
fn errata_7_smallest_alpha_is_not_first_in_beta() {
    let m = example_model("markets_chartists.toml");
    let comp = m
        .components
        .iter()
        .find(|c| m.a_j(c).lo == q("0.31"))
        .unwrap();
    let run = certify_component(&m, comp, Range::Count(5), &Options::default()).unwrap();
    let lo = |n: usize| q(&run.points[n - 1].alpha[0]);
    let hi = |n: usize| q(&run.points[n - 1].alpha[1]);
    assert!(hi(2) < lo(1));
    assert!(lo(2) <= q("0.22103") && hi(2) >= q("0.22102"));
}

/// With b < 0 there is no Hopf point with α > 0 (errata 1), but `P(α, 0) = a_j + α b τ`
/// vanishes at α = a_j / |b| τ: a steady-state bifurcation, reported as such.
#[test]
fn steady_state_bifurcation() {
    let text = "name = \"negative memory slope\"\nkind = \"distributed\"\n\n[parameters]\na = \"1\"\nb = \"-1\"\ntau = \"1\"\n\n\
                [[component]]\nname = \"V0\"\nmu = \"0\"\n";
    let m = model::parse_str(text, "test").unwrap();
    let (cert, st) = stability_certificate(&m);
    assert_eq!(st.claim.loss, "steady_state");
    let (lo, hi) = (q(&st.claim.alpha_hat[0]), q(&st.claim.alpha_hat[1]));
    assert!(lo <= 1 && 1 <= hi, "{:?}", st.claim.alpha_hat);
    assert!(verify_certificate(&cert).ok());
    // tampering with α̂ fails
    let mut bad = cert.clone();
    for c in bad.claims.iter_mut() {
        if let Claim::Stability(s) = c {
            s.alpha_hat[0] = "1.5".into();
            s.alpha_hat[1] = "2".into();
        }
    }
    assert!(!verify_certificate(&bad).ok());
}

#[test]
fn tampered_stability_fails() {
    let m = model::default_model();
    let (cert, _) = stability_certificate(&m);
    assert!(verify_certificate(&cert).ok());
    // claim a later loss of stability (α̂ of the second Hopf point)
    let mut bad = cert.clone();
    for c in bad.claims.iter_mut() {
        if let Claim::Stability(s) = c {
            s.alpha_hat = ["7".into(), "7.5".into()];
        }
    }
    assert!(!verify_certificate(&bad).ok());
    // a smaller frequency bound than proven
    let mut bad = cert.clone();
    for c in bad.claims.iter_mut() {
        if let Claim::Stability(s) = c {
            s.components[0].frequency_bound = "0.5".into();
        }
    }
    assert!(!verify_certificate(&bad).ok());
    // drop a component's α = 0 root count
    let mut bad = cert;
    let k = bad
        .claims
        .iter()
        .position(|c| matches!(c, Claim::RootCount(r) if r.half_plane_radius.is_some()))
        .unwrap();
    bad.claims.remove(k);
    assert!(!verify_certificate(&bad).ok());
}

/// Wright's equation λ + α e^{−λ} (published anchor): Hopf points at α = β = π/2 + 2kπ with
/// Re dλ/dα > 0.
#[test]
fn wright_hopf_points() {
    let m = example_model("wright.toml");
    let comp = &m.components[0];
    let run = certify_component(
        &m,
        comp,
        Range::Count(8),
        &Options {
            digits: None,
            crossing: true,
        },
    )
    .unwrap();
    assert!(run.problems.is_empty(), "{:?}", run.problems);
    let prec = 200;
    let pi = rug::Float::with_val(prec, rug::float::Constant::Pi);
    for (k, c) in run.points.iter().enumerate() {
        // π/2 + 2kπ to 200 bits, widened by 2^-150: an enclosure of the exact value
        let v = pi.to_rational().unwrap() * Rational::from((4 * k as i64 + 1, 2));
        let eps = Rational::from((1, rug::Integer::from(1) << 150));
        for iv in [&c.alpha, &c.beta] {
            assert!(q(&iv[0]) < Rational::from(&v - &eps) && Rational::from(&v + &eps) < q(&iv[1]));
        }
        let x = c.crossing.as_ref().unwrap();
        assert_eq!(x.sign, 1);
        assert!(q(&x.re_dlambda_dalpha[0]) > 0);
    }
    // and nothing in between: the cover is complete
    assert_eq!(run.completeness.count, 8);
}

/// Wright's equation: at α = 0 the root λ = 0 sits on the imaginary axis, so stability is certified
/// on (0, α̂) with α̂ = π/2 (published: for 0 < α < π/2 every root has Re λ < 0), the root count
/// taken at a base α in (0, α̂).
#[test]
fn wright_stability_on_open_interval() {
    let m = example_model("wright.toml");
    let (cert, st) = stability_certificate(&m);
    assert!(verify_certificate(&cert).ok());
    assert_eq!(st.claim.loss, "hopf");
    let base = q(st.claim.base_alpha.as_deref().expect("base α"));
    let (lo, hi) = (q(&st.claim.alpha_hat[0]), q(&st.claim.alpha_hat[1]));
    let half_pi = q("1.5707963267948966192313216916397514");
    assert!(lo < half_pi && half_pi < hi);
    assert!(base > 0 && base < lo);
    // claiming α = 0 included (no base) has no root count behind it
    let mut bad = cert.clone();
    for c in bad.claims.iter_mut() {
        if let Claim::Stability(s) = c {
            s.base_alpha = None;
        }
    }
    assert!(!verify_certificate(&bad).ok());
    // a base α beyond α̂
    let mut bad = cert;
    for c in bad.claims.iter_mut() {
        if let Claim::Stability(s) = c {
            s.base_alpha = Some("2".into());
        }
    }
    assert!(!verify_certificate(&bad).ok());
}
