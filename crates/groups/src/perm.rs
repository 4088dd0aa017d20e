//! Permutations of `{0, …, n−1}` and their cycle notation on points `1..n` (GAP style).
//!
//! Convention (GAP's): points act on the right, `i^(a·b) = (i^a)^b`, so `a.then(b)` is "first `a`,
//! then `b`". Printed cycle strings use points `1..n`; the identity prints as `()`.

use super::GroupError;
use std::fmt;

/// A permutation of `{0, …, n−1}`, stored by its images: `images[i] = i^p`.
#[derive(Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct Perm {
    images: Vec<usize>,
}

impl Perm {
    /// The identity on `n` points.
    pub fn identity(n: usize) -> Self {
        Perm {
            images: (0..n).collect(),
        }
    }

    /// The permutation with the given 0-based images; `Err` names the first repeated or
    /// out-of-range image.
    pub fn from_images(images: Vec<usize>) -> Result<Self, GroupError> {
        let n = images.len();
        let mut seen = vec![false; n];
        for (i, &x) in images.iter().enumerate() {
            if x >= n {
                return Err(GroupError::PointOutOfRange {
                    text: format!("{images:?}"),
                    point: x + 1,
                    degree: n,
                    context: format!("image of point {}", i + 1),
                });
            }
            if seen[x] {
                return Err(GroupError::NotAPermutation {
                    text: format!("{images:?} (0-based images)"),
                    reason: format!("point {} is the image of two points", x + 1),
                });
            }
            seen[x] = true;
        }
        Ok(Perm { images })
    }

    /// Parses cycle notation on points `1..n` (`"(1,2,3)(4,5)"`, `"()"`), as a permutation of
    /// `degree` points. `Err` says which point or character is wrong.
    pub fn parse_cycles(text: &str, degree: usize) -> Result<Self, GroupError> {
        let cycles = parse_cycle_lists(text)?;
        Self::from_cycles(&cycles, degree, text)
    }

    /// The permutation with the given cycles (points `1..n`) on `degree` points.
    pub fn from_cycles(
        cycles: &[Vec<usize>],
        degree: usize,
        text: &str,
    ) -> Result<Self, GroupError> {
        let mut images: Vec<usize> = (0..degree).collect();
        let mut used = vec![false; degree];
        for cyc in cycles {
            for (k, &p) in cyc.iter().enumerate() {
                if p == 0 || p > degree {
                    return Err(GroupError::PointOutOfRange {
                        text: text.to_string(),
                        point: p,
                        degree,
                        context: "points are 1..n".to_string(),
                    });
                }
                if used[p - 1] {
                    return Err(GroupError::NotAPermutation {
                        text: text.to_string(),
                        reason: format!("point {p} occurs twice"),
                    });
                }
                used[p - 1] = true;
                images[p - 1] = cyc[(k + 1) % cyc.len()] - 1;
            }
        }
        Ok(Perm { images })
    }

    /// The number of points.
    pub fn degree(&self) -> usize {
        self.images.len()
    }

    /// The 0-based images.
    pub fn images(&self) -> &[usize] {
        &self.images
    }

    /// `i^p` (0-based).
    pub fn apply(&self, i: usize) -> usize {
        self.images[i]
    }

    /// `self · other`: first `self`, then `other` (GAP's product). Both on the same points.
    pub fn then(&self, other: &Perm) -> Perm {
        Perm {
            images: self.images.iter().map(|&i| other.images[i]).collect(),
        }
    }

    /// The inverse permutation.
    pub fn inverse(&self) -> Perm {
        let mut inv = vec![0; self.images.len()];
        for (i, &x) in self.images.iter().enumerate() {
            inv[x] = i;
        }
        Perm { images: inv }
    }

    /// Whether this is the identity.
    pub fn is_identity(&self) -> bool {
        self.images.iter().enumerate().all(|(i, &x)| i == x)
    }

    /// The order of the permutation (lcm of its cycle lengths).
    pub fn order(&self) -> u64 {
        self.cycles()
            .iter()
            .fold(1u64, |acc, c| lcm(acc, c.len() as u64))
    }

    /// The non-trivial cycles, each starting at its smallest point, sorted by first point (0-based).
    pub fn cycles(&self) -> Vec<Vec<usize>> {
        let n = self.images.len();
        let mut seen = vec![false; n];
        let mut out = Vec::new();
        for s in 0..n {
            if seen[s] || self.images[s] == s {
                seen[s] = true;
                continue;
            }
            let mut cyc = vec![s];
            seen[s] = true;
            let mut x = self.images[s];
            while x != s {
                seen[x] = true;
                cyc.push(x);
                x = self.images[x];
            }
            out.push(cyc);
        }
        out
    }

    /// The number of fixed points.
    pub fn fixed_points(&self) -> usize {
        self.images
            .iter()
            .enumerate()
            .filter(|(i, &x)| *i == x)
            .count()
    }

    /// The same permutation on `degree ≥ self.degree()` points, fixing the new ones; or the
    /// points shifted by `shift` (for direct products).
    pub fn embed(&self, shift: usize, degree: usize) -> Perm {
        let mut images: Vec<usize> = (0..degree).collect();
        for (i, &x) in self.images.iter().enumerate() {
            images[i + shift] = x + shift;
        }
        Perm { images }
    }
}

/// GAP cycle notation on points 1..n: `(1,2,3)(4,5)`; the identity is `()`.
impl fmt::Display for Perm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let cycles = self.cycles();
        if cycles.is_empty() {
            return write!(f, "()");
        }
        for c in cycles {
            write!(f, "(")?;
            for (k, p) in c.iter().enumerate() {
                if k > 0 {
                    write!(f, ",")?;
                }
                write!(f, "{}", p + 1)?;
            }
            write!(f, ")")?;
        }
        Ok(())
    }
}

/// Parses `"(1,2,3)(4,5)"` or `"()"` into cycles of 1-based points (syntax only).
pub fn parse_cycle_lists(text: &str) -> Result<Vec<Vec<usize>>, GroupError> {
    let bad = |reason: String| GroupError::MalformedPermutation {
        text: text.to_string(),
        reason,
    };
    let s: Vec<char> = text.chars().filter(|c| !c.is_whitespace()).collect();
    if s.is_empty() {
        return Err(bad("empty permutation (write the identity as `()`)".into()));
    }
    let mut cycles = Vec::new();
    let mut i = 0;
    while i < s.len() {
        if s[i] != '(' {
            return Err(bad(format!(
                "expected `(` at character {}, found `{}`",
                i + 1,
                s[i]
            )));
        }
        i += 1;
        let mut cyc = Vec::new();
        let mut num = String::new();
        loop {
            if i >= s.len() {
                return Err(bad("unclosed `(`".into()));
            }
            let c = s[i];
            i += 1;
            if c.is_ascii_digit() {
                num.push(c);
            } else if c == ',' || c == ')' {
                if num.is_empty() {
                    if c == ')' && cyc.is_empty() {
                        break; // "()"
                    }
                    return Err(bad(format!("missing point before `{c}` at character {i}")));
                }
                let p: usize = num
                    .parse()
                    .map_err(|_| bad(format!("point `{num}` is too large")))?;
                cyc.push(p);
                num.clear();
                if c == ')' {
                    break;
                }
            } else {
                return Err(bad(format!("unexpected character `{c}` at character {i}")));
            }
        }
        if !cyc.is_empty() {
            cycles.push(cyc);
        }
    }
    Ok(cycles)
}

pub use super::arith::{gcd, lcm};
