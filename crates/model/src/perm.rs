//! Permutations of agents in cycle notation, as model files write them: `"(1,5,3,6)(2,4)"`,
//! points 1..n, disjoint cycles, `"()"` the identity.

/// Why a permutation in cycle notation was refused (`text` as written, `n` the number of points).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CycleError {
    #[error("empty permutation (write \"()\" for the identity)")]
    Empty,
    #[error("`{text}`: expected `(` at `{rest}` (cycle notation like \"(1,5,3,6)(2,4)\")")]
    ExpectedOpen { text: String, rest: String },
    #[error("`{text}`: unclosed `(`")]
    Unclosed { text: String },
    #[error("`{text}`: `{token}` is not a point (points are 1..{n})")]
    NotAPoint {
        text: String,
        token: String,
        n: usize,
    },
    #[error("`{text}`: point `{token}` is out of range 1..{n}")]
    TooLarge {
        text: String,
        token: String,
        n: usize,
    },
    #[error("`{text}`: point {point} is out of range 1..{n}")]
    OutOfRange {
        text: String,
        point: usize,
        n: usize,
    },
    #[error("`{text}`: point {point} appears twice, so this is not a permutation in disjoint-cycle notation")]
    Repeated { text: String, point: usize },
}

/// Parses `text` as a permutation of `1..=n` in disjoint-cycle notation and returns its 0-based
/// image vector (`images[i]` is where point `i + 1` goes, minus one). Errors say what is wrong.
pub fn parse_cycles(text: &str, n: usize) -> Result<Vec<usize>, CycleError> {
    let mut images: Vec<usize> = (0..n).collect();
    let mut seen = vec![false; n];
    let s: String = text.chars().filter(|c| !c.is_whitespace()).collect();
    if s.is_empty() {
        return Err(CycleError::Empty);
    }
    let text = || text.to_owned();
    let mut rest = s.as_str();
    while !rest.is_empty() {
        let Some(body) = rest.strip_prefix('(') else {
            return Err(CycleError::ExpectedOpen {
                text: text(),
                rest: rest.to_owned(),
            });
        };
        let Some(close) = body.find(')') else {
            return Err(CycleError::Unclosed { text: text() });
        };
        let inner = &body[..close];
        rest = &body[close + 1..];
        if inner.is_empty() {
            continue; // "()" — the identity cycle
        }
        let mut cycle = Vec::new();
        for tok in inner.split(',') {
            if tok.is_empty() || !tok.bytes().all(|b| b.is_ascii_digit()) {
                let token = tok.to_owned();
                return Err(CycleError::NotAPoint {
                    text: text(),
                    token,
                    n,
                });
            }
            let p: usize = tok.parse().map_err(|_| CycleError::TooLarge {
                text: text(),
                token: tok.to_owned(),
                n,
            })?;
            if p == 0 || p > n {
                return Err(CycleError::OutOfRange {
                    text: text(),
                    point: p,
                    n,
                });
            }
            if seen[p - 1] {
                return Err(CycleError::Repeated {
                    text: text(),
                    point: p,
                });
            }
            seen[p - 1] = true;
            cycle.push(p - 1);
        }
        for (i, &p) in cycle.iter().enumerate() {
            images[p] = cycle[(i + 1) % cycle.len()];
        }
    }
    Ok(images)
}

/// Writes a 0-based image vector in cycle notation on points 1..n (`"()"` for the identity).
pub fn format_cycles(images: &[usize]) -> String {
    let mut done = vec![false; images.len()];
    let mut out = String::new();
    for start in 0..images.len() {
        if done[start] || images[start] == start {
            continue;
        }
        let mut cyc = vec![start + 1];
        done[start] = true;
        let mut p = images[start];
        while p != start && p < images.len() && !done[p] {
            done[p] = true;
            cyc.push(p + 1);
            p = images[p];
        }
        let parts: Vec<String> = cyc.iter().map(|x| x.to_string()).collect();
        out.push_str(&format!("({})", parts.join(",")));
    }
    if out.is_empty() {
        "()".into()
    } else {
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cycles() {
        assert_eq!(
            parse_cycles("(1,5,3,6)", 6).unwrap(),
            vec![4, 1, 5, 3, 2, 0]
        );
        assert_eq!(parse_cycles("()", 3).unwrap(), vec![0, 1, 2]);
        assert_eq!(parse_cycles("(1, 2)(3)", 3).unwrap(), vec![1, 0, 2]);
        assert_eq!(format_cycles(&[4, 1, 5, 3, 2, 0]), "(1,5,3,6)");
        assert_eq!(format_cycles(&[0, 1]), "()");
        for bad in [
            "",
            "(1,2",
            "1,2",
            "(1,1)",
            "(1,2)(2,3)",
            "(0,1)",
            "(1,7)",
            "(a,b)",
            "(1,,2)",
            "(1,2)x",
        ] {
            assert!(parse_cycles(bad, 6).is_err(), "{bad}");
        }
    }
}
