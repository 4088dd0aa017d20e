//! The committed certificates are what `certify all` writes today: everything but the provenance
//! block (git revision, command line) is reproduced exactly, so no change in the pipeline alters
//! a committed claim unnoticed.

mod common;

use common::{example_model, root};
use hopfcert::workflow::certify::{certify_all, AllOptions};

#[test]
fn committed_certificates_are_reproduced() {
    for m in ["uav_octahedron", "markets_chartists", "markets_momentum"] {
        let text = std::fs::read_to_string(root(&format!("certificates/{m}.json"))).unwrap();
        let mut committed: serde_json::Value = serde_json::from_str(&text).unwrap();
        let model = example_model(&format!("{m}.toml"));
        let out = certify_all(&model, &AllOptions::default());
        let mut fresh = serde_json::to_value(&out.certificate).unwrap();
        for v in [&mut committed, &mut fresh] {
            v.as_object_mut().unwrap().remove("provenance");
        }
        assert!(
            committed == fresh,
            "{m}: certify all no longer writes the committed certificate (regenerate it deliberately \
             with `hopfcert certify all examples/{m}.toml -o certificates/{m}.json` if the change is intended)"
        );
    }
}
