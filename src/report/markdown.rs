//! The Markdown renderer (GitHub-flavoured tables).

use super::{Block, Document, Inline, Line, Renderer};

/// Writes a report as Markdown.
pub struct Markdown;

/// Escapes the characters Markdown would read as markup (and `|`, which ends a table cell).
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if "\\`*_[]<>|#".contains(c) {
            out.push('\\');
        }
        out.push(c);
    }
    out
}

/// A code span holding `s` (backticks inside are fenced by longer runs; `|` escaped for tables).
fn code(s: &str) -> String {
    let ticks = if s.contains('`') { "``" } else { "`" };
    let pad = if s.starts_with('`') || s.ends_with('`') {
        " "
    } else {
        ""
    };
    format!("{ticks}{pad}{}{pad}{ticks}", s.replace('|', "\\|"))
}

fn inline(i: &Inline) -> String {
    match i {
        Inline::Text(s) => escape(s),
        Inline::Strong(s) => format!("**{}**", escape(s)),
        Inline::Num(s) | Inline::Code(s) | Inline::Orbit(s) => code(s),
        Inline::Math { plain, .. } => escape(plain),
    }
}

fn line(l: &Line) -> String {
    l.iter().map(inline).collect::<String>().replace('\n', " ")
}

fn table(head: &[Line], rows: &[Vec<Line>]) -> String {
    let row = |cells: &[Line]| {
        let parts: Vec<String> = cells.iter().map(line).collect();
        format!("| {} |\n", parts.join(" | "))
    };
    let mut out = row(head);
    out.push_str(&format!("|{}\n", "---|".repeat(head.len())));
    for r in rows {
        out.push_str(&row(r));
    }
    out
}

fn block(b: &Block) -> String {
    match b {
        Block::Paragraph(l) => format!("{}\n", line(l)),
        Block::Alert(l) => format!("> **⚠** {}\n", line(l)),
        Block::List(items) => items.iter().map(|l| format!("- {}\n", line(l))).collect(),
        Block::Table { head, rows } => table(head, rows),
    }
}

impl Renderer for Markdown {
    fn render(&self, doc: &Document) -> String {
        let mut out = format!("# {}\n", escape(&doc.title));
        for s in &doc.sections {
            out.push_str(&format!("\n## {}\n", escape(&s.title)));
            for b in &s.blocks {
                out.push('\n');
                out.push_str(&block(b));
            }
        }
        out
    }
}
