//! `hopfcert certify tail [MODEL] --component NAME`: parse, call `spectrum::tail`, print.

use super::certify::{certain_digits, emit};
use super::*;
use hopfcert::certificate::Certificate;
use hopfcert::spectrum::tail::{certify_tail, TailError, TailRun};

/// Runs `certify tail`; returns the exit code.
pub fn run(a: TailArgs) -> i32 {
    let m = match hopfcert::model::load_or_default(a.model.as_deref()) {
        Ok(m) => m,
        Err(e) => return model_error(e),
    };
    let comp = match m.component(&a.component) {
        Ok(c) => c.clone(),
        Err(e) => return bad_input(e),
    };
    let mut cert = Certificate::new(&m);
    match certify_tail(&m, &comp) {
        Ok(run) => {
            run.add_to(&mut cert);
            if let Err(code) = emit(&cert, a.output.as_deref(), a.json) {
                return code;
            }
            if !a.json {
                println!("model {}", m.name);
                print!("{}", tail_text(&run));
            }
            if run.head.problems.is_empty() {
                EXIT_OK
            } else {
                EXIT_NOT_CERTIFIED
            }
        }
        Err(e @ TailError::BadRequest(_)) => bad_input(e),
        Err(e) => {
            let reason = match &e {
                TailError::NotCertified(s) | TailError::BadRequest(s) => s.clone(),
            };
            if let Some(s) = cert.summary.spectrum_mut() {
                s.tail = Some(hopfcert::certificate::tail::TailEntry::not_certified(
                    &comp.name, reason,
                ));
            }
            if let Err(code) = emit(&cert, a.output.as_deref(), a.json) {
                return code;
            }
            eprintln!("hopfcert: tail of {}: {e}", comp.name);
            EXIT_NOT_CERTIFIED
        }
    }
}

/// The readable report of a proven tail.
pub fn tail_text(run: &TailRun) -> String {
    let c = &run.claim;
    let mut out = format!(
        "component {}: tail proven\n  period T = 2π/{} ∈ [{}, {}]; {} critical point(s) per period for β > B = {}\n",
        c.component, c.delay_unit, c.period[0], c.period[1], c.points_per_period, c.from_beta
    );
    out.push_str(&format!(
        "  head 0 < β ≤ B: {} certified critical point(s); tail boxes uniform in ε = 1/β ∈ [0, {}] \
         ({} exclude, {} α < 0, {} zero of R, {} root)\n",
        c.head_count,
        c.eps_max,
        run.box_counts[0],
        run.box_counts[1],
        run.box_counts[2],
        run.box_counts[3]
    ));
    out.push_str(&format!(
        "  {:>4}  {:<28} {:<24} {:>4} {:>4}\n",
        "l", "limit root θ̃_l (mod T)", "Υ_l = D̂(θ̃_l, 0)", "sign", "t"
    ));
    for l in 0..c.points_per_period {
        out.push_str(&format!(
            "  {:>4}  {:<28} {:<24} {:>+4} {:>+4}\n",
            l + 1,
            certain_digits(&c.limit_roots[l]),
            certain_digits(&c.upsilon[l]),
            c.signs[l],
            c.crossing_numbers[l]
        ));
    }
    out.push_str(&format!(
        "  sum of crossing numbers per period: {}\n",
        c.sum_per_period
    ));
    let signs: Vec<i8> = run
        .head
        .points
        .iter()
        .map(|p| p.crossing.as_ref().map(|x| x.sign).unwrap_or(0))
        .collect();
    let plus = signs.iter().filter(|s| **s == 1).count();
    let minus = signs.iter().filter(|s| **s == -1).count();
    out.push_str(&format!(
        "  head signs: {plus} × (+1), {minus} × (−1){}\n",
        if plus + minus < signs.len() {
            format!(", {} not certified", signs.len() - plus - minus)
        } else {
            String::new()
        }
    ));
    if signs.len() <= 40 {
        let s: Vec<String> = signs.iter().map(|x| format!("{x:+}")).collect();
        out.push_str(&format!("    [{}]\n", s.join(", ")));
    }
    out
}
