//! Right-half-plane root counts of the dissertation's three applications, against the reference
//! data (tests/data/roots/rhp_counts.json, copied from /work/shared/reference/constants/*.json:
//! per component, the number of roots of P_j(α, ·) with Re λ > 0 at α = 0 and at the midpoints
//! between consecutive critical values, computed independently with Arb winding numbers).
//!
//! The models are written here from the reference files' own parameters and a_j (explicit
//! components), so the test does not depend on the shipped example files.

use hopfcert::charfn::RatInterval;
use hopfcert::model::{exact_string, number::parse_exact};
use hopfcert::spectrum::bounds::count_right_half_plane;
use hopfcert::spectrum::roots::CountOptions;
use hopfcert::verify::roots::check_root_count;
use rug::Rational;
use serde_json::Value;

fn data() -> Value {
    let text = include_str!("data/roots/rhp_counts.json");
    serde_json::from_str(text).unwrap()
}

fn model_text(app: &Value) -> String {
    let kind = app["kind"].as_str().unwrap();
    let p = &app["parameters"];
    let names: &[&str] = match kind {
        "distributed" => &["a", "b", "tau"],
        _ => &["a", "b", "gamma", "tau1", "tau2"],
    };
    let mut s = format!("name = \"reference {kind}\"\nkind = \"{kind}\"\n\n[parameters]\n");
    for n in names {
        s += &format!("{n} = \"{}\"\n", p[*n].as_str().unwrap());
    }
    let a = parse_exact(p["a"].as_str().unwrap()).unwrap();
    for c in app["components"].as_array().unwrap() {
        let aj = parse_exact(c["a_j"].as_str().unwrap()).unwrap();
        let mu = Rational::from(&aj - &a);
        s += &format!(
            "\n[[component]]\nname = \"{}\"\nmu = \"{}\"\n",
            c["label"].as_str().unwrap(),
            exact_string(&mu)
        );
    }
    s
}

#[test]
fn right_half_plane_counts_match_reference() {
    let d = data();
    let mut n_checked = 0;
    for app in d["applications"].as_array().unwrap() {
        let text = model_text(app);
        let model = hopfcert::model::parse_str(&text, "reference").unwrap();
        for c in app["components"].as_array().unwrap() {
            let label = c["label"].as_str().unwrap();
            let comp = model.component(label).unwrap();
            let f = model.charfn(comp);
            for r in c["rhp_counts"].as_array().unwrap() {
                let alpha = parse_exact(r["alpha"].as_str().unwrap()).unwrap();
                let want = r["count"].as_u64().unwrap();
                let got = count_right_half_plane(
                    &f,
                    &RatInterval::point(alpha.clone()),
                    &CountOptions::default(),
                )
                .unwrap_or_else(|e| panic!("{} {label} alpha {alpha}: {e}", app["kind"]));
                assert_eq!(got.count, want, "{} {label} alpha {alpha}", app["kind"]);
                // every second one: the certificate claim re-verifies
                if n_checked % 2 == 0 {
                    check_root_count(&got.to_claim(label), &model).unwrap();
                }
                n_checked += 1;
            }
        }
    }
    assert_eq!(n_checked, 55);
}
