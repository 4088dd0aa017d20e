//! hopfcert from Rust: certify a model, re-check the certificate with the independent checker,
//! and read the typed results. Run with `cargo run --release --example library [MODEL.toml]`.

use hopfcert::workflow::certify::{certify_all, AllOptions, Degrees};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let model = match std::env::args().nth(1) {
        Some(path) => hopfcert::model::load(std::path::Path::new(&path))?,
        None => hopfcert::model::default_model(),
    };
    let outcome = certify_all(&model, &AllOptions::default());
    match &outcome.stability {
        Ok(st) => println!(
            "{}: consensus stable for α < α̂ ∈ [{}, {}], lost first on {}",
            model.name, st.claim.alpha_hat[0], st.claim.alpha_hat[1], st.claim.first_component
        ),
        Err(why) => println!("{}: stability not certified: {why}", model.name),
    }
    for run in &outcome.runs {
        let first = run.points.first();
        println!(
            "  {}: {} critical points, complete for β ≤ {}; first α ∈ {:?}",
            run.component,
            run.points.len(),
            run.completeness.beta_max,
            first.map(|p| &p.alpha)
        );
    }
    if let Degrees::Points { points, .. } = &outcome.degrees {
        for p in points.iter().filter(|p| p.first_hopf) {
            if let Ok(d) = &p.result {
                for o in d.classification.orbit_types.iter().filter(|o| o.maximal) {
                    println!(
                        "  branch of orbit type ({}) from {} n = {}",
                        o.name, p.component, p.n
                    );
                }
            }
        }
    }
    // the checker re-derives everything from the certificate alone
    let text = outcome.certificate.to_json();
    let report = hopfcert::verify::verify_certificate(&hopfcert::verify::parse_certificate(&text)?);
    println!(
        "verify: {} ({} claims)",
        if report.ok() { "VERIFIED" } else { "FAILED" },
        report.outcomes.len()
    );
    Ok(())
}
