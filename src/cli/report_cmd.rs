//! `hopfcert report CERT --format md|latex|html`: verifies the certificate, then prints (or
//! writes with `-o`) its report. Exit 0: verified and written; 1: the certificate fails
//! verification (refused, or written marked NOT VERIFIED with `--unverified`); 2: bad input.

use super::*;
use hopfcert::report::build::report;
use hopfcert::report::{Format, ReportOptions};

/// Runs the command; returns the exit code.
pub fn run(a: ReportArgs) -> i32 {
    let Some(format) = Format::from_name(&a.format) else {
        return bad_input(format!(
            "--format {:?}: expected md, latex or html",
            a.format
        ));
    };
    let name = a.certificate.display().to_string();
    let read = if super::certify::is_stdout(&a.certificate) {
        std::io::read_to_string(std::io::stdin())
    } else {
        std::fs::read_to_string(&a.certificate)
    };
    let text = match read {
        Ok(t) => t,
        Err(e) => return bad_input(format!("cannot read {name}: {e}")),
    };
    let cert = match hopfcert::verify::parse_certificate(&text) {
        Ok(c) => c,
        Err(e) => return bad_input(format!("{name}: {e}")),
    };
    let opts = ReportOptions {
        max_rows: a.max_rows,
    };
    let (v, doc) = report(&cert, &opts);
    if !v.verified {
        eprintln!(
            "hopfcert: {name}: NOT VERIFIED ({}/{} claims verified)",
            v.claims_verified, v.claims
        );
        for f in &v.failures {
            eprintln!("  {f}");
        }
        if !a.unverified {
            eprintln!("hopfcert: no report of an unverified certificate (--unverified writes one, marked so)");
            return EXIT_NOT_CERTIFIED;
        }
    }
    let out = format.render(&doc);
    match a
        .output
        .as_deref()
        .filter(|p| !super::certify::is_stdout(p))
    {
        Some(path) => {
            if let Err(e) = std::fs::write(path, out) {
                return bad_input(format!("cannot write {}: {e}", path.display()));
            }
        }
        None => print!("{out}"),
    }
    exit_code(v.verified)
}
