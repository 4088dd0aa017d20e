//! `hopfcert certify roots` (rigorous root counts).

use std::time::Instant;

use serde_json::{json, Map, Value};

use super::*;
use hopfcert::certificate::{Certificate, Claim, ModelRecord, FORMAT, VERSION};
use hopfcert::charfn::RatInterval;
use hopfcert::model::{exact_string, number::parse_exact, Model};
use hopfcert::spectrum::roots::{count_in_rect, CountError, CountOptions, Rect};

/// The model as a certificate records it.
fn model_record(model: &Model) -> ModelRecord {
    ModelRecord {
        name: model.name.clone(),
        kind: model.kind.as_str().to_owned(),
        source_toml: model.source_toml.clone(),
        components: model.components_json(),
    }
}

/// Runs `certify roots`; returns the exit code: 0 certified, 1 not certified (a root may lie on
/// the contour), 2 bad input.
pub fn run(args: RootsArgs) -> i32 {
    let model = match hopfcert::model::load_or_default(args.model.as_deref()) {
        Ok(m) => m,
        Err(e) => return bad_input(e),
    };
    let comp = match model.component(&args.component) {
        Ok(c) => c,
        Err(e) => return bad_input(e),
    };
    let alpha = match parse_exact(&args.alpha) {
        Ok(a) => a,
        Err(e) => return bad_input(format!("--alpha: {e}")),
    };
    let rect = match Rect::parse(&args.rect) {
        Ok(r) => r,
        Err(e) => return bad_input(e),
    };
    let f = model.charfn(comp);
    let alpha_i = RatInterval::point(alpha.clone());
    let t0 = Instant::now();
    let result = count_in_rect(&f, &alpha_i, &rect, &CountOptions::default());
    let seconds = t0.elapsed().as_secs_f64();
    let rect_json = json!([
        exact_string(&rect.re_min),
        exact_string(&rect.re_max),
        exact_string(&rect.im_min),
        exact_string(&rect.im_max)
    ]);
    match result {
        Ok(c) => {
            let mut summary = Map::new();
            summary.insert("count".into(), json!(c.count));
            summary.insert("certified".into(), json!(true));
            summary.insert("component".into(), json!(comp.name));
            summary.insert("alpha".into(), json!(exact_string(&alpha)));
            summary.insert("rect".into(), rect_json);
            summary.insert("pieces".into(), json!(c.pieces()));
            summary.insert("seconds".into(), json!(seconds));
            let cert = Certificate {
                format: FORMAT.to_owned(),
                version: VERSION,
                model: model_record(&model),
                claims: vec![Claim::RootCount(c.to_claim(&comp.name))],
                summary,
            };
            if args.json {
                match serde_json::to_string_pretty(&cert) {
                    Ok(s) => println!("{s}"),
                    Err(e) => {
                        eprintln!("hopfcert: error: cannot write JSON: {e}");
                        return EXIT_NOT_CERTIFIED;
                    }
                }
            } else {
                println!(
                    "{}: P(α = {}, ·) has {} root{} (with multiplicity) in [{}, {}] × [{}, {}] — \
                     certified by the argument principle ({} pieces, {:.1} ms)",
                    comp.name,
                    exact_string(&alpha),
                    c.count,
                    if c.count == 1 { "" } else { "s" },
                    exact_string(&rect.re_min),
                    exact_string(&rect.re_max),
                    exact_string(&rect.im_min),
                    exact_string(&rect.im_max),
                    c.pieces(),
                    seconds * 1e3
                );
            }
            EXIT_OK
        }
        Err(CountError::Invalid(e)) => bad_input(e),
        Err(CountError::OnContour(u)) => {
            let reason = CountError::OnContour(u.clone()).to_string();
            if args.json {
                let v: Value = json!({
                    "certified": false,
                    "component": comp.name,
                    "alpha": exact_string(&alpha),
                    "rect": rect_json,
                    "reason": reason,
                    "location": {
                        "side": u.side.as_str(),
                        "re": [u.re[0].to_string(), u.re[1].to_string()],
                        "im": [u.im[0].to_string(), u.im[1].to_string()],
                    },
                });
                println!("{}", serde_json::to_string_pretty(&v).unwrap_or_default());
            } else {
                println!("{}: not certified: {reason}", comp.name);
            }
            eprintln!("hopfcert: not certified: {reason}");
            EXIT_NOT_CERTIFIED
        }
    }
}
