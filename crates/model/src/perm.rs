//! Permutations of agents in cycle notation, as model files write them: `"(1,5,3,6)(2,4)"`,
//! points 1..n, disjoint cycles, `"()"` the identity.

/// Parses `text` as a permutation of `1..=n` in disjoint-cycle notation and returns its 0-based
/// image vector (`images[i]` is where point `i + 1` goes, minus one). Errors say what is wrong.
pub fn parse_cycles(text: &str, n: usize) -> Result<Vec<usize>, String> {
    let mut images: Vec<usize> = (0..n).collect();
    let mut seen = vec![false; n];
    let s: String = text.chars().filter(|c| !c.is_whitespace()).collect();
    if s.is_empty() {
        return Err("empty permutation (write \"()\" for the identity)".into());
    }
    let mut rest = s.as_str();
    while !rest.is_empty() {
        let Some(body) = rest.strip_prefix('(') else {
            return Err(format!(
                "`{text}`: expected `(` at `{rest}` (cycle notation like \"(1,5,3,6)(2,4)\")"
            ));
        };
        let Some(close) = body.find(')') else {
            return Err(format!("`{text}`: unclosed `(`"));
        };
        let inner = &body[..close];
        rest = &body[close + 1..];
        if inner.is_empty() {
            continue; // "()" — the identity cycle
        }
        let mut cycle = Vec::new();
        for tok in inner.split(',') {
            if tok.is_empty() || !tok.bytes().all(|b| b.is_ascii_digit()) {
                return Err(format!(
                    "`{text}`: `{tok}` is not a point (points are 1..{n})"
                ));
            }
            let p: usize = tok
                .parse()
                .map_err(|_| format!("`{text}`: point `{tok}` is out of range 1..{n}"))?;
            if p == 0 || p > n {
                return Err(format!("`{text}`: point {p} is out of range 1..{n}"));
            }
            if seen[p - 1] {
                return Err(format!(
                    "`{text}`: point {p} appears twice, so this is not a permutation in disjoint-cycle notation"
                ));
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
