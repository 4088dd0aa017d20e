//! The plain-text renderer for terminals (the `certify` summaries): underlined section titles,
//! tables with aligned columns, alerts marked `!!`.

use super::{Block, Document, Inline, Line, Renderer};

/// Writes a report as plain text.
pub struct Text;

fn inline(i: &Inline) -> String {
    match i {
        Inline::Text(s) | Inline::Strong(s) | Inline::Num(s) | Inline::Code(s) => s.clone(),
        Inline::Orbit(s) => format!("({s})"),
        Inline::Math { plain, .. } => plain.clone(),
    }
}

fn line(l: &Line) -> String {
    l.iter().map(inline).collect::<String>().replace('\n', " ")
}

/// Display width: characters, not counting combining marks.
fn width(s: &str) -> usize {
    s.chars()
        .filter(|c| !('\u{300}'..='\u{36f}').contains(c))
        .count()
}

fn table(head: &[Line], rows: &[Vec<Line>]) -> String {
    let mut cells: Vec<Vec<String>> = vec![head.iter().map(line).collect()];
    cells.extend(rows.iter().map(|r| r.iter().map(line).collect()));
    let cols = head.len();
    let widths: Vec<usize> = (0..cols)
        .map(|k| {
            cells
                .iter()
                .map(|r| r.get(k).map_or(0, |c| width(c)))
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = String::new();
    for r in &cells {
        let padded: Vec<String> = r
            .iter()
            .zip(&widths)
            .map(|(c, w)| format!("{c}{}", " ".repeat(w - width(c))))
            .collect();
        out.push_str(&format!("  {}\n", padded.join("  ").trim_end()));
    }
    out
}

fn block(b: &Block) -> String {
    match b {
        Block::Paragraph(l) => format!("{}\n", line(l)),
        Block::Alert(l) => format!("!! {}\n", line(l)),
        Block::List(items) => items.iter().map(|l| format!("  - {}\n", line(l))).collect(),
        Block::Table { head, rows } => table(head, rows),
    }
}

impl Renderer for Text {
    fn render(&self, doc: &Document) -> String {
        let mut out = format!("{}\n", doc.title);
        for s in &doc.sections {
            out.push_str(&format!("\n{}\n{}\n", s.title, "-".repeat(width(&s.title))));
            for b in &s.blocks {
                out.push_str(&block(b));
            }
        }
        out
    }
}
