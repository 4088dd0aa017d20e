//! `compare CERT --constants FILE`: named constants (a paper's table, Mathematica-grade values)
//! against a certificate's enclosures, for regression CI.
//!
//! A constant is `component, n, quantity, value` with `quantity` one of `alpha`, `beta`,
//! `re_dlambda_dalpha`, and `value` a decimal read as correctly rounded to the significant
//! digits it carries: it stands for the true value in `[value − u/2, value + u/2]`, u one unit
//! of its last digit (`--digits D` rounds it to D digits first). It *matches* when that interval
//! meets the certificate's enclosure of the same quantity (so a correct constant can never
//! mismatch, whatever the two precisions), and the digits on which the two agree are reported.

use rug::{Integer, Rational};

use crate::certificate::critical::CriticalPointClaim;
use crate::certificate::{Certificate, Claim};
use crate::workflow::WorkflowError;

/// The quantity a constant names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    Alpha,
    Beta,
    ReDlambdaDalpha,
}

impl Quantity {
    fn parse(s: &str) -> Option<Self> {
        match s.trim() {
            "alpha" => Some(Quantity::Alpha),
            "beta" => Some(Quantity::Beta),
            "re_dlambda_dalpha" => Some(Quantity::ReDlambdaDalpha),
            _ => None,
        }
    }

    /// The name used in files and tables.
    pub fn as_str(self) -> &'static str {
        match self {
            Quantity::Alpha => "alpha",
            Quantity::Beta => "beta",
            Quantity::ReDlambdaDalpha => "re_dlambda_dalpha",
        }
    }
}

/// One named constant.
#[derive(Clone, Debug, PartialEq)]
pub struct Constant {
    pub component: String,
    pub n: usize,
    pub quantity: Quantity,
    /// The decimal as written.
    pub value: String,
}

/// Reads constants from JSON (`{"constants": [{"component", "n", "quantity", "value"}, …]}` or
/// the bare list) or CSV (header `component,n,quantity,value`); `path` is only for messages.
pub fn parse_constants(text: &str, path: &str) -> Result<Vec<Constant>, WorkflowError> {
    let bad = |m: String| WorkflowError::BadInput(format!("{path}: {m}"));
    if text.trim_start().starts_with(['{', '[']) {
        let v: serde_json::Value =
            serde_json::from_str(text).map_err(|e| bad(format!("not JSON: {e}")))?;
        let list = v.get("constants").unwrap_or(&v);
        let list = list
            .as_array()
            .ok_or_else(|| bad("expected a list of constants".into()))?;
        list.iter()
            .enumerate()
            .map(|(i, c)| constant_of_json(c).map_err(|m| bad(format!("constants[{i}]: {m}"))))
            .collect()
    } else {
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let header: Vec<String> = match lines.next() {
            Some((_, h)) => h.split(',').map(|s| s.trim().to_string()).collect(),
            None => return Err(bad("empty file".into())),
        };
        if header != ["component", "n", "quantity", "value"] {
            return Err(bad(format!(
                "line 1: the CSV header must be component,n,quantity,value, got {}",
                header.join(",")
            )));
        }
        lines
            .map(|(i, l)| constant_of_csv(l).map_err(|m| bad(format!("line {}: {m}", i + 1))))
            .collect()
    }
}

fn constant(
    component: &str,
    n: Option<u64>,
    quantity: &str,
    value: &str,
) -> Result<Constant, String> {
    let n = n.filter(|&n| n >= 1).ok_or("n must be an integer ≥ 1")? as usize;
    let quantity = Quantity::parse(quantity).ok_or(format!(
        "quantity {quantity:?} is not alpha, beta or re_dlambda_dalpha"
    ))?;
    let value = value.trim().to_string();
    hopfcert_decimal(&value)?;
    Ok(Constant {
        component: component.trim().to_string(),
        n,
        quantity,
        value,
    })
}

fn constant_of_json(c: &serde_json::Value) -> Result<Constant, String> {
    let s = |k: &str| {
        c.get(k)
            .and_then(|v| v.as_str())
            .ok_or(format!("missing string field {k:?}"))
    };
    constant(
        s("component")?,
        c.get("n").and_then(|v| v.as_u64()),
        s("quantity")?,
        s("value")?,
    )
}

fn constant_of_csv(line: &str) -> Result<Constant, String> {
    let f: Vec<&str> = line.split(',').collect();
    if f.len() != 4 {
        return Err(format!("expected 4 fields, got {}", f.len()));
    }
    constant(f[0], f[1].trim().parse().ok(), f[2], f[3])
}

/// The exact rational of a decimal and its number of significant digits.
fn hopfcert_decimal(s: &str) -> Result<(Rational, u32), String> {
    let q = crate::certificate::parse_dec_point(s)?;
    let mantissa: String = s
        .split(['e', 'E'])
        .next()
        .unwrap_or("")
        .chars()
        .filter(char::is_ascii_digit)
        .collect();
    let digits = mantissa.trim_start_matches('0').len().max(1) as u32;
    Ok((q, digits))
}

/// The outcome for one constant.
#[derive(Clone, Debug)]
pub struct Comparison {
    pub constant: Constant,
    /// The certificate's enclosure, if it has the quantity.
    pub enclosure: Option<[String; 2]>,
    /// The significant digits the comparison used (the constant's, or `--digits`).
    pub digits: u32,
    /// The leading significant digits on which the constant and every point of the enclosure
    /// agree.
    pub agreeing_digits: u32,
    /// `None` when it matches; otherwise why not.
    pub mismatch: Option<String>,
}

/// Compares each constant with the certificate (see the module doc for what a match means).
pub fn compare(cert: &Certificate, constants: &[Constant], digits: Option<u32>) -> Vec<Comparison> {
    constants
        .iter()
        .map(|c| compare_one(cert, c, digits))
        .collect()
}

fn point<'a>(cert: &'a Certificate, c: &Constant) -> Option<&'a CriticalPointClaim> {
    cert.claims.iter().find_map(|x| match x {
        Claim::CriticalPoint(p) if p.component == c.component && p.n == c.n => Some(p),
        _ => None,
    })
}

fn compare_one(cert: &Certificate, c: &Constant, digits: Option<u32>) -> Comparison {
    let enclosure = point(cert, c).and_then(|p| match c.quantity {
        Quantity::Alpha => Some(p.alpha.clone()),
        Quantity::Beta => Some(p.beta.clone()),
        Quantity::ReDlambdaDalpha => p.crossing.as_ref().map(|x| x.re_dlambda_dalpha.clone()),
    });
    let mut out = Comparison {
        constant: c.clone(),
        enclosure: enclosure.clone(),
        digits: 0,
        agreeing_digits: 0,
        mismatch: None,
    };
    let Some(enc) = enclosure else {
        out.mismatch = Some("the certificate has no enclosure of this quantity".into());
        return out;
    };
    match check(&c.value, &enc, digits) {
        Ok((d, agree, ok)) => {
            out.digits = d;
            out.agreeing_digits = agree;
            if !ok {
                out.mismatch = Some(format!(
                    "{} (to {d} digits) lies outside [{}, {}]",
                    c.value, enc[0], enc[1]
                ));
            }
        }
        Err(e) => out.mismatch = Some(e),
    }
    out
}

/// (digits used, digits agreeing, matches).
fn check(value: &str, enc: &[String; 2], digits: Option<u32>) -> Result<(u32, u32, bool), String> {
    let (v, carried) = hopfcert_decimal(value)?;
    let lo = crate::certificate::parse_dec_point(&enc[0])?;
    let hi = crate::certificate::parse_dec_point(&enc[1])?;
    let d = digits.unwrap_or(carried).max(1);
    // the constant ± half a unit of its D-th digit (not the constant rounded to D digits: a
    // constant on a rounding boundary would then exclude the value it was rounded from)
    let (_, u) = round_sig(&v, d);
    let vr = v.clone();
    let half = Rational::from(&u / 2u32);
    let (a, b) = (Rational::from(&vr - &half), Rational::from(&vr + &half));
    let ok = a <= hi && lo <= b;
    let agree = (1..=d)
        .take_while(|&k| {
            let (r, _) = round_sig(&v, k);
            round_sig(&lo, k).0 == r && round_sig(&hi, k).0 == r
        })
        .last()
        .unwrap_or(0);
    Ok((d, agree, ok))
}

/// `x` rounded to `d` significant decimal digits (half away from zero) and the unit of its
/// last digit.
fn round_sig(x: &Rational, d: u32) -> (Rational, Rational) {
    if *x == 0 {
        return (Rational::new(), Rational::from(1));
    }
    let ax = Rational::from(x.abs_ref());
    // e = floor(log10 |x|)
    let mut e: i64 = 0;
    let ten = Rational::from(10);
    let mut p = Rational::from(1);
    while p <= ax {
        p *= &ten;
        e += 1;
    }
    while p > ax {
        p /= &ten;
        e -= 1;
    }
    let k = e - i64::from(d) + 1;
    let unit = pow10(k);
    let scaled = Rational::from(&ax / &unit);
    let fl = scaled.clone().floor();
    let rem = Rational::from(&scaled - &fl);
    let n = if rem >= Rational::from((1, 2)) {
        fl + 1u32
    } else {
        fl
    };
    let mut r = n * &unit;
    if *x < 0 {
        r = -r;
    }
    (r, unit)
}

fn pow10(k: i64) -> Rational {
    let t = Integer::from(Integer::u_pow_u(10, k.unsigned_abs() as u32));
    if k >= 0 {
        Rational::from(t)
    } else {
        Rational::from((Integer::from(1), t))
    }
}
