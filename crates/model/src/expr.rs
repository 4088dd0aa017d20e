//! History functions: a small, safe expression language in the time `t` and the agent index
//! `i` (0-based), e.g. `0.1*sin(2*t) + 0.01*i`.
//!
//! Grammar (whitespace is ignored):
//! ```text
//! expr  := term (('+' | '-') term)*
//! term  := unary (('*' | '/') unary)*
//! unary := '-' unary | power
//! power := atom ('^' INTEGER)?          exponent: an integer literal in −16..=16 (may be signed)
//! atom  := NUMBER | 't' | 'i' | 'n' | 'pi' | FUNC '(' expr ')' | '(' expr ')'
//! FUNC  := sin | cos | exp | tanh
//! ```
//! `n` is the number of agents. The text is parsed once into an [`Expr`] tree; the integrators
//! evaluate Taylor jets of it (`hopfcert_simulate::histfn::ExprJet`). Parsing never panics: the input length and the
//! nesting depth are bounded.

use std::fmt;

/// Longest accepted expression (bytes) and deepest nesting.
const MAX_LEN: usize = 4096;
const MAX_DEPTH: usize = 64;
const MAX_POW: i32 = 16;

/// A parse error: the 1-based column (in characters) and what is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExprError {
    pub column: usize,
    pub message: String,
}

impl fmt::Display for ExprError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "at column {}: {}", self.column, self.message)
    }
}

impl std::error::Error for ExprError {}

/// The elementary functions of the language.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func {
    Sin,
    Cos,
    Exp,
    Tanh,
}

/// An expression tree. Number literals keep their text, so interval evaluation encloses the
/// decimal as written.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    Num(f64, String),
    T,
    I,
    N,
    Pi,
    Neg(Box<Expr>),
    Add(Box<Expr>, Box<Expr>),
    Sub(Box<Expr>, Box<Expr>),
    Mul(Box<Expr>, Box<Expr>),
    Div(Box<Expr>, Box<Expr>),
    Pow(Box<Expr>, i32),
    Call(Func, Box<Expr>),
}

struct Parser<'a> {
    chars: Vec<(usize, char)>,
    pos: usize,
    depth: usize,
    _src: &'a str,
}

impl Parser<'_> {
    fn col(&self) -> usize {
        self.pos + 1
    }
    fn err<T>(&self, m: impl Into<String>) -> Result<T, ExprError> {
        Err(ExprError {
            column: self.col(),
            message: m.into(),
        })
    }
    fn skip_ws(&mut self) {
        while self.pos < self.chars.len() && self.chars[self.pos].1.is_whitespace() {
            self.pos += 1;
        }
    }
    fn peek(&mut self) -> Option<char> {
        self.skip_ws();
        self.chars.get(self.pos).map(|c| c.1)
    }
    fn enter(&mut self) -> Result<(), ExprError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return self.err(format!("expression nested deeper than {MAX_DEPTH} levels"));
        }
        Ok(())
    }
    fn expr(&mut self) -> Result<Expr, ExprError> {
        self.enter()?;
        let mut a = self.term()?;
        while let Some(c @ ('+' | '-')) = self.peek() {
            self.pos += 1;
            let b = self.term()?;
            a = if c == '+' {
                Expr::Add(Box::new(a), Box::new(b))
            } else {
                Expr::Sub(Box::new(a), Box::new(b))
            };
        }
        self.depth -= 1;
        Ok(a)
    }
    fn term(&mut self) -> Result<Expr, ExprError> {
        let mut a = self.unary()?;
        while let Some(c @ ('*' | '/')) = self.peek() {
            self.pos += 1;
            let b = self.unary()?;
            a = if c == '*' {
                Expr::Mul(Box::new(a), Box::new(b))
            } else {
                Expr::Div(Box::new(a), Box::new(b))
            };
        }
        Ok(a)
    }
    fn unary(&mut self) -> Result<Expr, ExprError> {
        if self.peek() == Some('-') {
            self.pos += 1;
            self.enter()?;
            let a = self.unary()?;
            self.depth -= 1;
            return Ok(Expr::Neg(Box::new(a)));
        }
        if self.peek() == Some('+') {
            self.pos += 1;
        }
        let a = self.atom()?;
        if self.peek() == Some('^') {
            self.pos += 1;
            let start = self.col();
            let neg = match self.peek() {
                Some('-') => {
                    self.pos += 1;
                    true
                }
                Some('+') => {
                    self.pos += 1;
                    false
                }
                _ => false,
            };
            self.skip_ws();
            let mut digits = String::new();
            while let Some(&(_, c)) = self.chars.get(self.pos) {
                if !c.is_ascii_digit() {
                    break;
                }
                digits.push(c);
                self.pos += 1;
            }
            let fractional = matches!(self.chars.get(self.pos).map(|c| c.1), Some('.' | 'e' | 'E'));
            let k: Option<i32> = digits
                .parse()
                .ok()
                .filter(|k: &i32| *k <= MAX_POW && !fractional);
            let Some(k) = k else {
                return Err(ExprError {
                    column: start,
                    message: format!(
                        "the exponent after '^' must be an integer literal in -{MAX_POW}..={MAX_POW}"
                    ),
                });
            };
            return Ok(Expr::Pow(Box::new(a), if neg { -k } else { k }));
        }
        Ok(a)
    }
    fn atom(&mut self) -> Result<Expr, ExprError> {
        let Some(c) = self.peek() else {
            return self.err("unexpected end of the expression: expected a number, t, i, n, pi, a function or '('");
        };
        if c == '(' {
            self.pos += 1;
            let e = self.expr()?;
            if self.peek() != Some(')') {
                return self.err("expected ')'");
            }
            self.pos += 1;
            return Ok(e);
        }
        if c.is_ascii_digit() || c == '.' {
            return self.number();
        }
        if c.is_ascii_alphabetic() {
            let start = self.pos;
            let mut name = String::new();
            while let Some(&(_, c)) = self.chars.get(self.pos) {
                if !(c.is_ascii_alphanumeric() || c == '_') {
                    break;
                }
                name.push(c);
                self.pos += 1;
            }
            let f = match name.as_str() {
                "t" => return Ok(Expr::T),
                "i" => return Ok(Expr::I),
                "n" => return Ok(Expr::N),
                "pi" => return Ok(Expr::Pi),
                "sin" => Func::Sin,
                "cos" => Func::Cos,
                "exp" => Func::Exp,
                "tanh" => Func::Tanh,
                _ => {
                    return Err(ExprError {
                        column: start + 1,
                        message: format!(
                            "unknown name '{name}': expected t, i (agent index, from 0), n (agents), pi, or one of sin, cos, exp, tanh"
                        ),
                    })
                }
            };
            if self.peek() != Some('(') {
                return self.err(format!("expected '(' after '{name}'"));
            }
            self.pos += 1;
            let e = self.expr()?;
            if self.peek() != Some(')') {
                return self.err(format!("expected ')' closing '{name}('"));
            }
            self.pos += 1;
            return Ok(Expr::Call(f, Box::new(e)));
        }
        self.err(format!("unexpected character '{c}'"))
    }
    fn number(&mut self) -> Result<Expr, ExprError> {
        let start = self.pos;
        let mut s = String::new();
        let take_digits = |p: &mut Self, s: &mut String| {
            let mut any = false;
            while let Some(&(_, c)) = p.chars.get(p.pos) {
                if !c.is_ascii_digit() {
                    break;
                }
                s.push(c);
                p.pos += 1;
                any = true;
            }
            any
        };
        let mut any = take_digits(self, &mut s);
        if self.chars.get(self.pos).map(|c| c.1) == Some('.') {
            s.push('.');
            self.pos += 1;
            any |= take_digits(self, &mut s);
        }
        if !any {
            return self.err("a number needs digits");
        }
        if let Some('e' | 'E') = self.chars.get(self.pos).map(|c| c.1) {
            s.push('e');
            self.pos += 1;
            if let Some(c @ ('+' | '-')) = self.chars.get(self.pos).map(|c| c.1) {
                s.push(c);
                self.pos += 1;
            }
            if !take_digits(self, &mut s) {
                return self.err("the exponent of a number needs digits");
            }
        }
        match s.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(Expr::Num(v, s)),
            _ => Err(ExprError {
                column: start + 1,
                message: format!("the number '{s}' is not finite"),
            }),
        }
    }
}

impl Expr {
    /// Parses `text`; the error gives the column and what was expected.
    pub fn parse(text: &str) -> Result<Expr, ExprError> {
        if text.len() > MAX_LEN {
            return Err(ExprError {
                column: 1,
                message: format!("the expression is longer than {MAX_LEN} bytes"),
            });
        }
        let mut p = Parser {
            chars: text.char_indices().collect(),
            pos: 0,
            depth: 0,
            _src: text,
        };
        if p.peek().is_none() {
            return p.err("empty expression");
        }
        let e = p.expr()?;
        if let Some(c) = p.peek() {
            return p.err(format!("unexpected '{c}' after a complete expression"));
        }
        Ok(e)
    }
}
