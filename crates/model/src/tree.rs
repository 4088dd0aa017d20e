//! A TOML document as a tree whose every value remembers where it was written.
//!
//! The `toml` crate reports spans for syntax errors; semantic errors ("`tau` must not be
//! negative") need the position of a value too. Each [`Node`] records the byte span of its value
//! when the deserializer supplies one (through the same private protocol as `toml::Spanned`), and
//! falls back to no span where it does not (e.g. implicit tables) — never an error.

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use std::collections::BTreeMap;
use std::fmt;
use std::ops::Range;

// The (de facto stable) field names of serde_spanned 0.6, which toml 0.8 answers to.
const SPANNED_NAME: &str = "$__serde_spanned_private_Spanned";
const SPANNED_START: &str = "$__serde_spanned_private_start";
const SPANNED_END: &str = "$__serde_spanned_private_end";
const SPANNED_VALUE: &str = "$__serde_spanned_private_value";
const SPANNED_FIELDS: &[&str] = &[SPANNED_START, SPANNED_END, SPANNED_VALUE];
// How toml 0.8 hands a datetime to `deserialize_any`.
const DATETIME_KEY: &str = "$__toml_private_datetime";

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

/// Parses a whole document; the root is a table without a span.
pub fn parse_document(text: &str) -> Result<Node, toml::de::Error> {
    let root: Plain = toml::from_str(text)?;
    Ok(root.0)
}

impl<'de> Deserialize<'de> for Node {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Node, D::Error> {
        d.deserialize_struct(SPANNED_NAME, SPANNED_FIELDS, NodeVisitor { spanned: true })
    }
}

/// A node deserialized without asking for its span (the inner value of a spanned node, and the
/// root, which has none).
struct Plain(Node);

impl<'de> Deserialize<'de> for Plain {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Plain, D::Error> {
        d.deserialize_any(NodeVisitor { spanned: false }).map(Plain)
    }
}

struct NodeVisitor {
    /// Whether a map may be the spanned-value protocol (first key `SPANNED_START`).
    spanned: bool,
}

fn leaf(value: Value) -> Node {
    Node { span: None, value }
}

impl<'de> Visitor<'de> for NodeVisitor {
    type Value = Node;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a TOML value")
    }
    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Node, E> {
        Ok(leaf(Value::Bool(v)))
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Node, E> {
        Ok(leaf(Value::Int(v)))
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Node, E> {
        match i64::try_from(v) {
            Ok(i) => Ok(leaf(Value::Int(i))),
            Err(_) => Err(E::custom("integer out of range")),
        }
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Node, E> {
        Ok(leaf(Value::Float(v)))
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Node, E> {
        Ok(leaf(Value::Str(v.to_owned())))
    }
    fn visit_string<E: de::Error>(self, v: String) -> Result<Node, E> {
        Ok(leaf(Value::Str(v)))
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Node, A::Error> {
        let mut items = Vec::new();
        while let Some(n) = seq.next_element::<Node>()? {
            items.push(n);
        }
        Ok(leaf(Value::Array(items)))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Node, A::Error> {
        let mut table = BTreeMap::new();
        let Some(first) = map.next_key::<String>()? else {
            return Ok(leaf(Value::Table(table)));
        };
        if self.spanned && first == SPANNED_START {
            let start: usize = map.next_value()?;
            let mut end = start;
            let mut inner = None;
            while let Some(k) = map.next_key::<String>()? {
                if k == SPANNED_END {
                    end = map.next_value()?;
                } else if k == SPANNED_VALUE {
                    inner = Some(map.next_value::<Plain>()?.0);
                } else {
                    return Err(de::Error::custom("unexpected field in a spanned value"));
                }
            }
            let mut node = inner.ok_or_else(|| de::Error::custom("spanned value without value"))?;
            node.span = Some(start..end.max(start));
            return Ok(node);
        }
        if first == DATETIME_KEY {
            let s: String = map.next_value()?;
            return Ok(leaf(Value::Datetime(s)));
        }
        let v: Node = map.next_value()?;
        table.insert(first, v);
        while let Some(k) = map.next_key::<String>()? {
            let v: Node = map.next_value()?;
            table.insert(k, v);
        }
        Ok(leaf(Value::Table(table)))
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
