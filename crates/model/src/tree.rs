//! A TOML document as a tree whose every value remembers where it was written.
//!
//! Parsing reports spans for syntax errors; semantic errors ("`tau` must not be negative") need
//! the position of a value too. The document is parsed by `toml_edit` (the parser behind the
//! `toml` crate) into an [`ImDocument`], whose items keep their byte spans (`Item::span`, a
//! supported API); each [`Node`] copies its item's span, `None` where the parser has none (e.g.
//! implicit tables) — never an error.

use std::collections::BTreeMap;
use std::ops::Range;

use toml_edit::{ImDocument, Item, Table};

/// One TOML value and (when known) the byte range of its text in the document.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    pub span: Option<Range<usize>>,
    pub value: Value,
}

/// A TOML value; tables keep their keys sorted.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Str(String),
    Int(i64),
    Float(f64),
    Bool(bool),
    Datetime(String),
    Array(Vec<Node>),
    Table(BTreeMap<String, Node>),
}

impl Value {
    /// The TOML type name, for error messages.
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Str(_) => "a string",
            Value::Int(_) => "an integer",
            Value::Float(_) => "a float",
            Value::Bool(_) => "a boolean",
            Value::Datetime(_) => "a datetime",
            Value::Array(_) => "an array",
            Value::Table(_) => "a table",
        }
    }
}

/// Parses a whole document; the root is a table without a span. The error is the parser's,
/// with its own message and span.
pub fn parse_document(text: &str) -> Result<Node, toml_edit::TomlError> {
    let doc = ImDocument::parse(text)?;
    Ok(Node {
        span: None,
        value: table_value(doc.as_table()),
    })
}

fn table_value(t: &Table) -> Value {
    Value::Table(
        t.iter()
            .filter_map(|(k, item)| Some((k.to_owned(), item_node(item)?)))
            .collect(),
    )
}

/// The node of one item with the item's span; `None` for an empty item (which the parser does
/// not produce and `Table::iter` skips).
fn item_node(item: &Item) -> Option<Node> {
    let value = match item {
        Item::None => return None,
        Item::Value(v) => return Some(value_node(v)),
        Item::Table(t) => table_value(t),
        Item::ArrayOfTables(a) => Value::Array(
            a.iter()
                .map(|t| Node {
                    span: t.span(),
                    value: table_value(t),
                })
                .collect(),
        ),
    };
    Some(Node {
        span: item.span(),
        value,
    })
}

fn value_node(v: &toml_edit::Value) -> Node {
    use toml_edit::Value as V;
    let value = match v {
        V::String(s) => Value::Str(s.value().clone()),
        V::Integer(i) => Value::Int(*i.value()),
        V::Float(f) => Value::Float(*f.value()),
        V::Boolean(b) => Value::Bool(*b.value()),
        V::Datetime(d) => Value::Datetime(d.value().to_string()),
        V::Array(a) => Value::Array(a.iter().map(value_node).collect()),
        V::InlineTable(t) => Value::Table(
            t.iter()
                .map(|(k, v)| (k.to_owned(), value_node(v)))
                .collect(),
        ),
    };
    Node {
        span: v.span(),
        value,
    }
}

/// 1-based (line, column) of byte offset `pos` in `text` (column counts characters).
pub fn line_col(text: &str, pos: usize) -> (usize, usize) {
    let pos = pos.min(text.len());
    let mut line = 1;
    let mut line_start = 0;
    for (i, b) in text.bytes().enumerate() {
        if i >= pos {
            break;
        }
        if b == b'\n' {
            line += 1;
            line_start = i + 1;
        }
    }
    let col = text
        .get(line_start..pos)
        .map(|s| s.chars().count())
        .unwrap_or(pos - line_start)
        + 1;
    (line, col)
}
