//! The HTML renderer: one standalone page (XHTML-compatible markup, a small embedded style).

use super::{Block, Document, Inline, Line, Renderer};

/// Writes a report as a standalone HTML page.
pub struct Html;

const STYLE: &str = "body { font-family: sans-serif; max-width: 70em; margin: 2em auto; \
padding: 0 1em; color: #222; }
table { border-collapse: collapse; margin: 0.8em 0; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.6em; text-align: left; vertical-align: top; }
th { background: #eee; }
code, .num, .orbit { font-family: monospace; }
.alert { border: 2px solid #b00; background: #fee; padding: 0.5em 1em; }
h2 { border-bottom: 1px solid #ccc; }";

/// Escapes `&`, `<`, `>`, `"` and `'`.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

fn inline(i: &Inline) -> String {
    match i {
        Inline::Text(s) => escape(s),
        Inline::Strong(s) => format!("<strong>{}</strong>", escape(s)),
        Inline::Num(s) => format!("<span class=\"num\">{}</span>", escape(s)),
        Inline::Code(s) => format!("<code>{}</code>", escape(s)),
        Inline::Orbit(s) => format!("<span class=\"orbit\">{}</span>", escape(s)),
        Inline::Math { plain, .. } => format!("<i>{}</i>", escape(plain)),
    }
}

fn line(l: &Line) -> String {
    l.iter().map(inline).collect()
}

fn table(head: &[Line], rows: &[Vec<Line>]) -> String {
    let cells = |tag: &str, r: &[Line]| -> String {
        r.iter()
            .map(|c| format!("<{tag}>{}</{tag}>", line(c)))
            .collect()
    };
    let mut out = format!(
        "<table>\n<thead><tr>{}</tr></thead>\n<tbody>\n",
        cells("th", head)
    );
    for r in rows {
        out.push_str(&format!("<tr>{}</tr>\n", cells("td", r)));
    }
    out.push_str("</tbody>\n</table>\n");
    out
}

fn block(b: &Block) -> String {
    match b {
        Block::Paragraph(l) => format!("<p>{}</p>\n", line(l)),
        Block::Alert(l) => format!("<p class=\"alert\">{}</p>\n", line(l)),
        Block::List(items) => {
            let li: String = items
                .iter()
                .map(|l| format!("<li>{}</li>\n", line(l)))
                .collect();
            format!("<ul>\n{li}</ul>\n")
        }
        Block::Table { head, rows } => table(head, rows),
    }
}

impl Renderer for Html {
    fn render(&self, doc: &Document) -> String {
        let title = escape(&doc.title);
        let mut out = format!(
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n\
             <title>{title}</title>\n<style>\n{STYLE}\n</style>\n</head>\n<body>\n<h1>{title}</h1>\n"
        );
        for s in &doc.sections {
            out.push_str(&format!("<h2>{}</h2>\n", escape(&s.title)));
            for b in &s.blocks {
                out.push_str(&block(b));
            }
        }
        out.push_str("</body>\n</html>\n");
        out
    }
}
