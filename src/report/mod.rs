//! `hopfcert report`: the tables a paper quotes, from a certificate, in Markdown, LaTeX or HTML.
//!
//! A certificate is first re-checked by `verify`; [`build::document`] then turns it into a
//! small table model ([`Document`]: sections of paragraphs, lists and tables whose cells are
//! runs of [`Inline`]s), and one [`Renderer`] per format writes that model out. The numbers are
//! the certificate's own enclosures in the notation of [`enclosure`]; orbit-type names are
//! explained by the legend of [`orbit`].

pub mod build;
pub mod enclosure;
pub mod html;
pub mod latex;
pub mod markdown;
pub mod orbit;
mod sections;
pub mod text;

pub use build::{document, summary, ReportOptions};

/// A piece of text with its role; each renderer escapes and styles it for its format.
#[derive(Clone, Debug, PartialEq)]
pub enum Inline {
    /// Plain prose (may hold Unicode: α, β, λ, ≤, …).
    Text(String),
    /// Emphasised prose (a verdict, a warning).
    Strong(String),
    /// A number or an enclosure (`6.01092958187[53, 54]`), set in a fixed-width face.
    Num(String),
    /// A literal: a file name, a command, a permutation.
    Code(String),
    /// An orbit-type name such as `Z6^{Z1} ×^{V4} A4^p` (math in LaTeX).
    Orbit(String),
    /// A formula: `plain` for Markdown and HTML, `tex` (math mode, without `$`) for LaTeX.
    Math { plain: String, tex: String },
}

/// A table cell or a line: a run of inlines.
pub type Line = Vec<Inline>;

/// One block of a section.
#[derive(Clone, Debug, PartialEq)]
pub enum Block {
    Paragraph(Line),
    /// A prominent notice (an unverified certificate, a claim not certified).
    Alert(Line),
    List(Vec<Line>),
    Table {
        head: Vec<Line>,
        rows: Vec<Vec<Line>>,
    },
}

/// A titled section.
#[derive(Clone, Debug, PartialEq)]
pub struct Section {
    pub title: String,
    pub blocks: Vec<Block>,
}

/// A whole report: a title and its sections, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Document {
    pub title: String,
    pub sections: Vec<Section>,
}

/// Writes a [`Document`] in one output format.
pub trait Renderer {
    /// The whole document as text in this format (a standalone file: a LaTeX document or an
    /// HTML page with its style; Markdown as is). Every piece of certificate text is escaped.
    fn render(&self, doc: &Document) -> String;
}

/// The output formats of `hopfcert report`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Markdown,
    Latex,
    Html,
    /// Plain text for a terminal (the `certify` summaries).
    Text,
}

impl Format {
    /// The format named `md`, `latex`, `html` or `text` (also `markdown`, `tex`); `None`
    /// otherwise.
    pub fn from_name(s: &str) -> Option<Format> {
        match s {
            "md" | "markdown" => Some(Format::Markdown),
            "latex" | "tex" => Some(Format::Latex),
            "html" => Some(Format::Html),
            "text" => Some(Format::Text),
            _ => None,
        }
    }

    /// Renders `doc` in this format.
    pub fn render(self, doc: &Document) -> String {
        match self {
            Format::Markdown => markdown::Markdown.render(doc),
            Format::Latex => latex::Latex.render(doc),
            Format::Html => html::Html.render(doc),
            Format::Text => text::Text.render(doc),
        }
    }
}

/// Shorthand constructors used by the section builders.
pub(crate) fn text(s: impl Into<String>) -> Inline {
    Inline::Text(s.into())
}

pub(crate) fn num(s: impl Into<String>) -> Inline {
    Inline::Num(s.into())
}

pub(crate) fn math(plain: &str, tex: &str) -> Inline {
    Inline::Math {
        plain: plain.into(),
        tex: tex.into(),
    }
}
