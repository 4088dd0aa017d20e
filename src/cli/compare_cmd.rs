//! `hopfcert compare CERT --constants FILE [--digits D]`: exit 0 when the certificate verifies
//! and every constant matches its enclosure, 1 with a table of mismatches, 2 on bad input.

use super::*;
use hopfcert::workflow::compare::{compare, parse_constants, Comparison};

fn read(path: &std::path::Path) -> Result<String, i32> {
    let r = if super::certify::is_stdout(path) {
        std::io::read_to_string(std::io::stdin())
    } else {
        std::fs::read_to_string(path)
    };
    r.map_err(|e| bad_input(format!("cannot read {}: {e}", path.display())))
}

/// Runs the command; returns the exit code.
pub fn run(a: CompareArgs) -> i32 {
    let cert_text = match read(&a.certificate) {
        Ok(t) => t,
        Err(c) => return c,
    };
    let cert = match hopfcert::verify::parse_certificate(&cert_text) {
        Ok(c) => c,
        Err(e) => return bad_input(format!("{}: {e}", a.certificate.display())),
    };
    let consts_text = match read(&a.constants) {
        Ok(t) => t,
        Err(c) => return c,
    };
    let name = a.constants.display().to_string();
    let constants = match parse_constants(&consts_text, &name) {
        Ok(c) => c,
        Err(e) => return workflow_error(e),
    };
    let verified = hopfcert::verify::verify_certificate(&cert).ok();
    let rows = compare(&cert, &constants, a.digits);
    let bad = rows.iter().filter(|r| r.mismatch.is_some()).count();
    if a.json {
        println!("{}", json(verified, &rows));
    } else {
        print!("{}", text(&a, verified, &rows, bad));
    }
    exit_code(verified && bad == 0)
}

fn json(verified: bool, rows: &[Comparison]) -> String {
    let v = serde_json::json!({
        "certificate_verified": verified,
        "constants": rows.len(),
        "mismatches": rows.iter().filter(|r| r.mismatch.is_some()).count(),
        "rows": rows.iter().map(|r| serde_json::json!({
            "component": r.constant.component,
            "n": r.constant.n,
            "quantity": r.constant.quantity.as_str(),
            "value": r.constant.value,
            "enclosure": r.enclosure,
            "digits": r.digits,
            "agreeing_digits": r.agreeing_digits,
            "match": r.mismatch.is_none(),
            "reason": r.mismatch,
        })).collect::<Vec<_>>(),
    });
    serde_json::to_string_pretty(&v).unwrap_or_default()
}

fn text(a: &CompareArgs, verified: bool, rows: &[Comparison], bad: usize) -> String {
    let mut out = format!(
        "{}: {}\n",
        a.certificate.display(),
        if verified {
            "VERIFIED"
        } else {
            "FAILED verification (run `hopfcert verify` for the reasons)"
        }
    );
    out.push_str(&format!(
        "{} constants from {}: {} match, {bad} mismatch\n",
        rows.len(),
        a.constants.display(),
        rows.len() - bad
    ));
    if bad > 0 {
        out.push_str(&format!(
            "  {:<10} {:>4} {:<18} {:<44} reason\n",
            "component", "n", "quantity", "constant"
        ));
        for r in rows.iter().filter(|r| r.mismatch.is_some()) {
            out.push_str(&format!(
                "  {:<10} {:>4} {:<18} {:<44} {}\n",
                r.constant.component,
                r.constant.n,
                r.constant.quantity.as_str(),
                r.constant.value,
                r.mismatch.as_deref().unwrap_or("")
            ));
        }
    }
    out
}
