//! Cost of `verify` against the number of claims (issue 13 item 7: it was quadratic, 101,860
//! claims took 150 s): `certify critical` of the UAV model's V2 up to growing β bounds (each
//! ×4 in claims), then `verify_certificate`; the ratio of verify times per ×4 in claims is ≈ 4
//! for linear cost (16 for quadratic). Target: ratio < 6 at every step.
//! Run: `cargo bench --bench verify_scale` (or `--profile dev` for a quick look).

use std::time::Instant;

use hopfcert::spectrum::report::Options;
use hopfcert::spectrum::Range;
use hopfcert::workflow::certify::certify_critical;

fn main() {
    let model = hopfcert::model::default_model();
    let comp = model.component("V2").expect("V2").clone();
    let opts = Options {
        digits: None,
        crossing: false,
    };
    println!("verify_scale: certify critical V2 up to β, then verify (this machine)");
    println!(
        "{:>9} {:>8} {:>12} {:>10} {:>12}",
        "beta_max", "claims", "certify (s)", "verify (s)", "× previous"
    );
    let mut prev: Option<f64> = None;
    for beta_max in [10_000.0, 40_000.0, 160_000.0, 640_000.0] {
        let t0 = Instant::now();
        let out = certify_critical(&model, &comp, Range::BetaMax(beta_max), &opts)
            .expect("certify critical");
        let t1 = t0.elapsed().as_secs_f64();
        let t = Instant::now();
        let report = hopfcert::verify::verify_certificate(&out.certificate);
        let t2 = t.elapsed().as_secs_f64();
        assert!(report.ok(), "β ≤ {beta_max}: not verified");
        let ratio = prev.map_or("-".to_string(), |p| format!("{:.2}", t2 / p));
        println!(
            "{beta_max:>9} {:>8} {t1:>12.3} {t2:>10.3} {ratio:>12}",
            out.certificate.claims.len()
        );
        prev = Some(t2);
    }
}
