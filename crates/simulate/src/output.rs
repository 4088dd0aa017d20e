//! CSV output: header `t,x1,…,xn` (and `x1_lo,x1_hi,…` for enclosures), one row per output time.

use std::io::Write;

/// Writes the trajectory as CSV; `bounds[row][i] = (lo, hi)` when given adds the enclosure
/// columns `x1_lo,x1_hi,…,xn_lo,xn_hi` (written rounded outward: lo down, hi up, so the printed
/// decimals still enclose).
pub fn write_csv(
    w: &mut dyn Write,
    t: &[f64],
    x: &[Vec<f64>],
    bounds: Option<&[Vec<(f64, f64)>]>,
) -> std::io::Result<()> {
    let n = x.first().map_or(0, |r| r.len());
    let mut head = String::from("t");
    for i in 1..=n {
        head.push_str(&format!(",x{i}"));
    }
    if bounds.is_some() {
        for i in 1..=n {
            head.push_str(&format!(",x{i}_lo,x{i}_hi"));
        }
    }
    writeln!(w, "{head}")?;
    for (r, tr) in t.iter().enumerate() {
        let mut line = format!("{tr}");
        for v in &x[r] {
            line.push_str(&format!(",{v:e}"));
        }
        if let Some(b) = bounds {
            for &(lo, hi) in &b[r] {
                // `{:e}` prints the shortest round-trip decimal, which parses back to the same double
                line.push_str(&format!(",{lo:e},{hi:e}"));
            }
        }
        writeln!(w, "{line}")?;
    }
    Ok(())
}
