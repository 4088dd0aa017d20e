//! Orbit-type names (`Z6^{Z1} ×^{V4} A4^p`, the degree stage's amalgamated notation of
//! `degree::names`): their parts, their LaTeX form and the legend a report prints with them.

use super::{math, text, Inline, Line};

/// The parts of a twisted orbit-type name `Z_{ml}^{Z_l} ×^{ker θ} K` (plus a ` #i` index).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TwistedName {
    /// m·l: the order of the temporal cyclic group in the name.
    pub ml: u32,
    /// The fold l.
    pub fold: u32,
    /// The kernel of θ (a subgroup name of Γ).
    pub kernel: String,
    /// The subgroup K of Γ = Γ0 × Z2.
    pub subgroup: String,
    /// ` #i` when the notation alone does not separate two classes.
    pub index: Option<String>,
}

impl TwistedName {
    /// |θ(K)| = m, the number of time shifts T/m the symmetries realise.
    pub fn image_order(&self) -> u32 {
        self.ml / self.fold.max(1)
    }
}

/// The group inside braces starting at `s` (which begins after `{`): the content up to the
/// matching `}` and the rest after it.
fn braced(s: &str) -> Option<(&str, &str)> {
    let mut depth = 1;
    for (i, c) in s.char_indices() {
        match c {
            '{' => depth += 1,
            '}' => {
                depth -= 1;
                if depth == 0 {
                    return Some((&s[..i], &s[i + 1..]));
                }
            }
            _ => {}
        }
    }
    None
}

/// Splits a twisted name into its parts; `None` if `name` is not in that notation.
pub fn parse_twisted(name: &str) -> Option<TwistedName> {
    let rest = name.strip_prefix('Z')?;
    let (ml, rest) = rest.split_at(rest.find(|c: char| !c.is_ascii_digit())?);
    let (fold, rest) = braced(rest.strip_prefix("^{Z")?)?;
    let (kernel, rest) = braced(rest.strip_prefix(" ×^{")?)?;
    let rest = rest.strip_prefix(' ')?;
    let (subgroup, index) = match rest.split_once(" #") {
        Some((k, i)) => (k, Some(i.to_string())),
        None => (rest, None),
    };
    Some(TwistedName {
        ml: ml.parse().ok()?,
        fold: fold.parse().ok()?,
        kernel: kernel.to_string(),
        subgroup: subgroup.to_string(),
        index,
    })
}

/// A group symbol in LaTeX: `Z` is ℤ (`\mathbb{Z}`), the others upright letters.
fn symbol(letters: &str) -> String {
    match letters {
        "Z" => "\\mathbb{Z}".into(),
        l => format!("\\mathrm{{{l}}}"),
    }
}

/// A superscript mark after `^` (`p`, `z`, `d`, `d̂`, `-`) in LaTeX, and the bytes it used.
fn mark(s: &str) -> (String, usize) {
    let mut it = s.chars();
    match it.next() {
        Some('{') => match braced(&s[1..]) {
            Some((inner, _)) => (format!("^{{{}}}", to_latex(inner)), inner.len() + 2),
            None => ("^{\\{}".into(), 1),
        },
        Some('d') if s[1..].starts_with('\u{302}') => {
            ("^{\\hat{d}}".into(), 1 + '\u{302}'.len_utf8())
        }
        Some('-') => ("^{-}".into(), 1),
        Some(c) if c.is_ascii_alphanumeric() => (format!("^{{{c}}}"), 1),
        _ => ("^{}".into(), 0),
    }
}

/// The LaTeX (math mode, without `$`) of an orbit-type or subgroup name:
/// `Z6^{Z1} ×^{V4} A4^p` → `\mathbb{Z}_{6}^{\mathbb{Z}_{1}} \times^{\mathrm{V}_{4}} \mathrm{A}_{4}^{p}`.
/// Characters outside the notation are escaped, so the result always compiles.
pub fn to_latex(name: &str) -> String {
    let mut out = String::new();
    let mut i = 0;
    while i < name.len() {
        let rest = &name[i..];
        let c = rest.chars().next().unwrap_or(' ');
        if c.is_ascii_uppercase() {
            let letters = rest.len()
                - rest
                    .trim_start_matches(|x: char| x.is_ascii_uppercase())
                    .len();
            let digits = rest[letters..].len()
                - rest[letters..]
                    .trim_start_matches(|x: char| x.is_ascii_digit())
                    .len();
            out.push_str(&symbol(&rest[..letters]));
            if digits > 0 {
                out.push_str(&format!("_{{{}}}", &rest[letters..letters + digits]));
            }
            i += letters + digits;
            continue;
        }
        let used = match c {
            '^' => {
                let (m, n) = mark(&rest[1..]);
                out.push_str(&m);
                1 + n
            }
            '×' => {
                out.push_str("\\times");
                c.len_utf8()
            }
            ' ' => {
                out.push(' ');
                1
            }
            '#' => {
                out.push_str("\\#");
                1
            }
            c if c.is_ascii_alphanumeric() || "[]()-+,'".contains(c) => {
                out.push(c);
                1
            }
            c => {
                out.push('?');
                c.len_utf8()
            }
        };
        i += used;
    }
    out
}

/// The legend of one orbit-type name: what its parts say (without the name itself).
pub fn explain(name: &str) -> Line {
    let Some(t) = parse_twisted(name) else {
        return vec![text(": a subgroup of Γ = Γ0 × Z2 (no temporal part)")];
    };
    let m = t.image_order();
    let shifts = if m == 1 {
        " (no time shift: every element of K fixes the solution at each instant)".to_string()
    } else {
        format!(
            " (each element maps the solution to itself shifted in time by a multiple of T/{m})"
        )
    };
    let fold = if t.fold == 1 {
        "fold l = 1 (T = 2π/β the period)".to_string()
    } else {
        format!(
            "fold l = {} (minimal period T/{}, T = 2π/β)",
            t.fold, t.fold
        )
    };
    let mut out = vec![
        text(": spatial part K = "),
        Inline::Orbit(t.subgroup.clone()),
        text(format!(
            " ≤ Γ = Γ0 × Z2; θ: K → S¹ has image Z{m}{shifts}; ker θ = "
        )),
        Inline::Orbit(t.kernel.clone()),
        text(format!(" (the symmetries with no time shift); {fold}")),
    ];
    if let Some(i) = t.index {
        out.push(text(format!(
            "; #{i} separates classes the notation alone does not"
        )));
    }
    out
}

/// The general legend of the subgroup notation (after `degree::names`): (symbol, meaning),
/// H a subgroup of Γ = Γ0 × Z2, H0 its projection to Γ0, H' = H ∩ Γ0.
pub const NOTATION: [(&str, &str); 8] = [
    (
        "Zn, D1, V4, D2, Dn",
        "cyclic of order n; a reflection (an involution neither central nor a square); the \
         normal Klein four-group; a non-normal one; dihedral of order 2n (also Q8, A4, S4, A5, \
         S5; G<order> otherwise; [k] numbers classes that share a name)",
    ),
    ("H0^p", "H = H0 × Z2 (H contains the antipodal element −Id)"),
    (
        "H0",
        "without a mark: H ≤ Γ0 (no element acts as −Id on the agents' states)",
    ),
    (
        "H0^z",
        "[H0 : H'] = 2 and H' cyclic (the elements of H0 outside H' act composed with −Id)",
    ),
    ("H0^d", "H0 = D2n and H' = Dn"),
    ("H0^d̂", "the other dihedral subgroup of index 2"),
    ("H0^-", "the index-2 subgroup H' is unique up to conjugacy"),
    ("H0^{H'}", "any other index-2 subgroup H', named"),
];

/// The legend's opening: what the parts of Z_{ml}^{Z_l} ×^{ker θ} K mean.
pub fn intro() -> Line {
    vec![
        text("An orbit type "),
        math(
            "Z_{ml}^{Z_l} ×^{ker θ} K",
            "\\mathbb{Z}_{ml}^{\\mathbb{Z}_l} \\times^{\\ker\\theta} K",
        ),
        text(" is the twisted subgroup "),
        math(
            "{(γ, z) ∈ K × S¹ : θ(γ) = z^l}",
            "\\{(\\gamma, z) \\in K \\times S^1 : \\theta(\\gamma) = z^l\\}",
        ),
        text(
            " of Γ × S¹: K ≤ Γ = Γ0 × Z2 the spatial symmetries of the periodic solution, \
             θ: K → S¹ (image Z_m) the time shift, as a fraction of the period T, that each \
             realises, ker θ those with no shift, and l the fold.",
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_of_a_name() {
        let t = parse_twisted("Z6^{Z1} ×^{V4} A4^p").unwrap();
        assert_eq!((t.ml, t.fold, t.image_order()), (6, 1, 6));
        assert_eq!((t.kernel.as_str(), t.subgroup.as_str()), ("V4", "A4^p"));
        let t = parse_twisted("Z4^{Z2} ×^{D4^d̂} D4^p #2").unwrap();
        assert_eq!((t.ml, t.fold, t.image_order()), (4, 2, 2));
        assert_eq!(t.kernel, "D4^d̂");
        assert_eq!(t.index.as_deref(), Some("2"));
        assert!(parse_twisted("A4^p").is_none());
    }

    #[test]
    fn latex_of_a_name() {
        assert_eq!(
            to_latex("Z6^{Z1} ×^{V4} A4^p"),
            "\\mathbb{Z}_{6}^{\\mathbb{Z}_{1}} \\times^{\\mathrm{V}_{4}} \\mathrm{A}_{4}^{p}"
        );
        assert_eq!(
            to_latex("Z2^{Z1} ×^{D4^d̂} D4^p"),
            "\\mathbb{Z}_{2}^{\\mathbb{Z}_{1}} \\times^{\\mathrm{D}_{4}^{\\hat{d}}} \\mathrm{D}_{4}^{p}"
        );
        assert_eq!(to_latex("S4^-"), "\\mathrm{S}_{4}^{-}");
    }
}
