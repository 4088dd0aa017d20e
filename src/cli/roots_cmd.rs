//! `hopfcert certify roots` (rigorous root counts).

use serde_json::{json, Value};

use super::*;
use hopfcert::model::{exact_string, number::parse_exact};
use hopfcert::spectrum::roots::{CertifiedCount, CountError, Rect};
use hopfcert::workflow::certify::{certify_roots, rect_strings, RootsOutcome};

/// Runs `certify roots`; returns the exit code: 0 certified, 1 not certified (a root may lie on
/// the contour), 2 bad input.
pub fn run(args: RootsArgs) -> i32 {
    let model = match hopfcert::model::load_or_default(args.model.as_deref()) {
        Ok(m) => m,
        Err(e) => return model_error(e),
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
    let out = certify_roots(&model, comp, &alpha, &rect);
    match &out.result {
        Ok(c) => {
            if args.json {
                if let Err(code) = super::certify::emit(&c.certificate, None, true) {
                    return code;
                }
            } else {
                println!("{}", certified_text(&out, &c.count));
            }
            EXIT_OK
        }
        Err(CountError::Invalid(e)) => bad_input(e),
        Err(CountError::OnContour(u)) => {
            let reason = CountError::OnContour(u.clone()).to_string();
            if args.json {
                let v: Value = json!({
                    "certified": false,
                    "component": out.component,
                    "alpha": exact_string(&alpha),
                    "rect": rect_strings(&rect),
                    "reason": reason,
                    "location": {
                        "side": u.side.as_str(),
                        "re": [u.re[0].to_string(), u.re[1].to_string()],
                        "im": [u.im[0].to_string(), u.im[1].to_string()],
                    },
                });
                println!("{}", serde_json::to_string_pretty(&v).unwrap_or_default());
            } else {
                println!("{}: not certified: {reason}", out.component);
            }
            eprintln!("hopfcert: not certified: {reason}");
            EXIT_NOT_CERTIFIED
        }
        Err(e @ CountError::Budget(_)) => {
            if args.json {
                let v: Value = json!({
                    "certified": false,
                    "component": out.component,
                    "alpha": exact_string(&alpha),
                    "rect": rect_strings(&rect),
                    "reason": e.to_string(),
                });
                println!("{}", serde_json::to_string_pretty(&v).unwrap_or_default());
            } else {
                println!("{}: {e}", out.component);
            }
            eprintln!("hopfcert: {e}");
            EXIT_NOT_CERTIFIED
        }
    }
}

fn certified_text(out: &RootsOutcome, c: &CertifiedCount) -> String {
    let [re_min, re_max, im_min, im_max] = rect_strings(&out.rect);
    format!(
        "{}: P(α = {}, ·) has {} root{} (with multiplicity) in [{re_min}, {re_max}] × [{im_min}, {im_max}] — \
         certified by the argument principle ({} pieces, {:.1} ms)",
        out.component,
        exact_string(&out.alpha),
        c.count,
        if c.count == 1 { "" } else { "s" },
        c.pieces(),
        out.seconds * 1e3
    )
}
