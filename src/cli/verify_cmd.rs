//! `hopfcert verify FILE...`: re-checks every claim of each certificate.
//! Exit 0: every claim of every file verified; 1: some claim failed; 2: a file is unreadable.

use super::*;
use hopfcert::verify::{parse_certificate, read_certificate_text, verify_certificate, Report};

fn report_json(file: &str, r: &Report) -> serde_json::Value {
    serde_json::json!({
        "file": file,
        "verified": r.ok(),
        "claims": r.outcomes.iter().map(|o| serde_json::json!({
            "index": o.index,
            "claim": o.what,
            "verified": o.result.is_ok(),
            "reason": o.result.as_ref().err(),
        })).collect::<Vec<_>>(),
        "errors": r.errors,
    })
}

/// The human verdict: claims verified, and separately whether the summary and the document as
/// a whole were accepted.
fn report_text(name: &str, r: &Report) -> String {
    let nok = r.outcomes.iter().filter(|o| o.result.is_ok()).count();
    let n = r.outcomes.len();
    let mut out = if r.ok() {
        format!("{name}: VERIFIED ({nok}/{n} claims verified)\n")
    } else if r.errors.is_empty() {
        format!("{name}: FAILED ({nok}/{n} claims verified)\n")
    } else {
        format!("{name}: FAILED ({nok}/{n} claims verified; summary or document rejected)\n")
    };
    for o in &r.outcomes {
        if let Err(why) = &o.result {
            out.push_str(&format!(
                "  claim {} ({}): FAILED: {why}\n",
                o.index, o.what
            ));
        }
    }
    for e in &r.errors {
        out.push_str(&format!("  REJECTED: {e}\n"));
    }
    out
}

/// Runs the command; returns the exit code.
pub fn run(args: VerifyArgs) -> i32 {
    let mut unreadable = false;
    let mut failed = false;
    let mut docs = Vec::new();
    for path in &args.files {
        let name = path.display().to_string();
        // at most MAX_CERTIFICATE_BYTES are read (a longer input is refused with the limit)
        let read = if super::certify::is_stdout(path) {
            read_certificate_text(std::io::stdin())
        } else {
            std::fs::File::open(path)
                .map_err(|e| hopfcert::verify::ReadError::Io(e.to_string()))
                .and_then(read_certificate_text)
        };
        let text = match read {
            Ok(t) => t,
            Err(e) => {
                eprintln!("hopfcert: error: cannot read {name}: {e}");
                unreadable = true;
                continue;
            }
        };
        let cert = match parse_certificate(&text) {
            Ok(c) => c,
            Err(e) => {
                eprintln!("hopfcert: error: {name}: {e}");
                unreadable = true;
                continue;
            }
        };
        let r = verify_certificate(&cert);
        if args.json {
            docs.push(report_json(&name, &r));
        } else {
            print!("{}", report_text(&name, &r));
        }
        if !r.ok() {
            failed = true;
        }
    }
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&serde_json::Value::Array(docs)).unwrap_or_default()
        );
    }
    if unreadable {
        EXIT_BAD_INPUT
    } else if failed {
        EXIT_NOT_CERTIFIED
    } else {
        EXIT_OK
    }
}
