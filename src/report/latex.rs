//! The LaTeX renderer: a standalone `article` that `pdflatex` compiles with the packages of
//! Debian's `texlive-latex-base` (amsmath, amssymb, longtable, geometry).

use super::{orbit, Block, Document, Inline, Line, Renderer};

/// Writes a report as a LaTeX document.
pub struct Latex;

/// The math-mode form of a Unicode symbol the reports use.
fn math_symbol(c: char) -> Option<&'static str> {
    Some(match c {
        'α' => "\\alpha",
        'β' => "\\beta",
        'γ' => "\\gamma",
        'δ' => "\\delta",
        'ε' => "\\varepsilon",
        'θ' => "\\theta",
        'λ' => "\\lambda",
        'μ' => "\\mu",
        'π' => "\\pi",
        'τ' => "\\tau",
        'χ' => "\\chi",
        'ω' => "\\omega",
        'Γ' => "\\Gamma",
        'Σ' => "\\Sigma",
        'Υ' => "\\Upsilon",
        '≤' => "\\le",
        '≥' => "\\ge",
        '≠' => "\\neq",
        '≈' => "\\approx",
        '∈' => "\\in",
        '×' => "\\times",
        '±' => "\\pm",
        '∓' => "\\mp",
        '→' => "\\to",
        '∞' => "\\infty",
        '⊗' => "\\otimes",
        '·' => "\\cdot",
        '−' => "-",
        '¹' => "^{1}",
        '⁰' => "^{0}",
        _ => return None,
    })
}

/// The text-mode form of other non-ASCII characters the reports use.
fn text_symbol(c: char) -> Option<&'static str> {
    Some(match c {
        '…' => "\\ldots{}",
        '—' => "---",
        '–' => "--",
        '⚠' => "\\textbf{!}",
        '‖' => "$\\|$",
        _ => return None,
    })
}

/// An ASCII character escaped for text mode.
fn ascii(c: char) -> String {
    match c {
        '\\' => "\\textbackslash{}".into(),
        '&' | '%' | '$' | '#' | '_' | '{' | '}' => format!("\\{c}"),
        '~' => "\\textasciitilde{}".into(),
        '^' => "\\textasciicircum{}".into(),
        '<' => "\\textless{}".into(),
        '>' => "\\textgreater{}".into(),
        c => c.to_string(),
    }
}

/// One character (with an optional combining accent after it) in text mode.
fn char_tex(c: char, accent: Option<char>) -> String {
    let base = match math_symbol(c) {
        Some(m) => m.to_string(),
        None if c.is_ascii_alphanumeric() => c.to_string(),
        None => match text_symbol(c) {
            Some(t) => return t.to_string(),
            None if c.is_ascii() => return ascii(c),
            None => return "?".into(),
        },
    };
    match accent {
        Some('\u{302}') => format!("$\\hat{{{base}}}$"),
        Some('\u{303}') => format!("$\\tilde{{{base}}}$"),
        _ if math_symbol(c).is_some() => format!("${base}$"),
        _ => base,
    }
}

/// A `_x` or `^x` (one alphanumeric character) in text: set as a real sub- or superscript.
fn script(chars: &[char], i: usize) -> Option<String> {
    let (mark, next) = (chars[i], *chars.get(i + 1)?);
    let after = chars.get(i + 2).copied().unwrap_or(' ');
    let combining = ('\u{300}'..='\u{36f}').contains(&after);
    if !(mark == '_' || mark == '^')
        || !next.is_ascii_alphanumeric()
        || after.is_alphanumeric()
        || combining
    {
        return None;
    }
    Some(format!("${mark}{{{next}}}$"))
}

/// Escapes prose for text mode: LaTeX specials, Greek letters and relations in math mode,
/// `X_j` as a subscript; characters with no form become `?` (so the output always compiles).
pub fn escape(s: &str) -> String {
    let chars: Vec<char> = s.chars().collect();
    let mut out = String::new();
    let mut i = 0;
    while i < chars.len() {
        let digit_after = chars.get(i + 1).filter(|d| d.is_ascii_digit());
        let greek = math_symbol(chars[i]).filter(|m| m.len() > 2 && chars[i].is_alphabetic());
        if let (Some(g), Some(d)) = (greek, digit_after) {
            out.push_str(&format!("${g}_{d}$"));
            i += 2;
            continue;
        }
        if let Some(sc) = script(&chars, i) {
            out.push_str(&sc);
            i += 2;
            continue;
        }
        let accent = chars
            .get(i + 1)
            .copied()
            .filter(|a| ('\u{300}'..='\u{36f}').contains(a));
        out.push_str(&char_tex(chars[i], accent));
        i += 1 + usize::from(accent.is_some());
    }
    out
}

fn inline(i: &Inline) -> String {
    match i {
        Inline::Text(s) => escape(s),
        Inline::Strong(s) => format!("\\textbf{{{}}}", escape(s)),
        Inline::Num(s) | Inline::Code(s) => format!("\\texttt{{{}}}", escape(s)),
        Inline::Orbit(s) => format!("${}$", orbit::to_latex(s)),
        Inline::Math { tex, .. } => format!("${tex}$"),
    }
}

fn line(l: &Line) -> String {
    l.iter().map(inline).collect()
}

fn table(head: &[Line], rows: &[Vec<Line>]) -> String {
    let cols = "l".repeat(head.len().max(1));
    let row = |r: &[Line]| {
        let cells: Vec<String> = r.iter().map(line).collect();
        format!("{} \\\\\n", cells.join(" & "))
    };
    let mut out = format!("\\begin{{longtable}}{{{cols}}}\n\\hline\n");
    out.push_str(&row(head));
    out.push_str("\\hline\\endhead\n");
    for r in rows {
        out.push_str(&row(r));
    }
    out.push_str("\\hline\n\\end{longtable}\n");
    out
}

fn block(b: &Block) -> String {
    match b {
        Block::Paragraph(l) => format!("{}\n\n", line(l)),
        Block::Alert(l) => format!(
            "\\noindent\\fbox{{\\parbox{{0.97\\linewidth}}{{\\textbf{{!}} {}}}}}\n\n",
            line(l)
        ),
        Block::List(items) => {
            let it: String = items
                .iter()
                .map(|l| format!("\\item {}\n", line(l)))
                .collect();
            format!("\\begin{{itemize}}\n{it}\\end{{itemize}}\n")
        }
        Block::Table { head, rows } => table(head, rows),
    }
}

const PREAMBLE: &str = "\\documentclass[10pt]{article}
\\usepackage[utf8]{inputenc}
\\usepackage[T1]{fontenc}
\\usepackage{amsmath,amssymb}
\\usepackage{longtable}
\\usepackage[margin=2cm]{geometry}
\\setlength{\\tabcolsep}{3pt}
\\setlength{\\parindent}{0pt}
";

impl Renderer for Latex {
    fn render(&self, doc: &Document) -> String {
        let mut out = format!(
            "{PREAMBLE}\\title{{{}}}\n\\date{{}}\n\\begin{{document}}\n\\maketitle\n\\small\n",
            escape(&doc.title)
        );
        for s in &doc.sections {
            out.push_str(&format!("\\section*{{{}}}\n", escape(&s.title)));
            for b in &s.blocks {
                out.push_str(&block(b));
            }
        }
        out.push_str("\\end{document}\n");
        out
    }
}

#[cfg(test)]
mod tests {
    use super::escape;

    #[test]
    fn specials_and_symbols() {
        assert_eq!(escape("50% & $x_1"), "50\\% \\& \\$x$_{1}$");
        assert_eq!(escape("α ≤ β"), "$\\alpha$ $\\le$ $\\beta$");
        assert_eq!(escape("H0^d̂"), "H0\\textasciicircum{}$\\hat{d}$");
        assert_eq!(escape("a\\b{c}"), "a\\textbackslash{}b\\{c\\}");
    }
}
