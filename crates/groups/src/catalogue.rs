//! The catalogue of the contract's `--group SPEC`: `Z<n>`, `D<n>` (dihedral of order 2n), `S<n>`,
//! `A<n>`, `Q8`, products `AxB`, and `gens:(1,2,3,4);(1,2)`.

use super::perm::{parse_cycle_lists, Perm};
use super::{GroupError, PermGroup};

/// Largest `n` accepted in a catalogue name (the order limit decides the rest).
const MAX_N: usize = 5040;

/// Generators of one catalogue factor: (degree, generators).
fn factor(name: &str) -> Result<(usize, Vec<Perm>), GroupError> {
    let bad = |why: &str| {
        GroupError::Spec(format!(
            "unknown group `{name}`: {why} (expected Z<n>, D<n>, S<n>, A<n>, Q8, a product joined by `x`, or gens:...)"
        ))
    };
    if name == "Q8" {
        let g = [
            "(1,3,2,4)(5,7,6,8)", // left multiplication by i on 1,-1,i,-i,j,-j,k,-k
            "(1,5,2,6)(3,8,4,7)", // by j
        ];
        let gens = g
            .iter()
            .map(|s| Perm::parse_cycles(s, 8))
            .collect::<Result<_, _>>()?;
        return Ok((8, gens));
    }
    let mut chars = name.chars();
    let letter = chars.next().ok_or_else(|| bad("empty factor"))?;
    let num: String = chars.collect();
    if num.is_empty() || !num.chars().all(|c| c.is_ascii_digit()) {
        return Err(bad("a catalogue name is a letter followed by a number"));
    }
    let n: usize = num.parse().map_err(|_| bad("number too large"))?;
    if n == 0 {
        return Err(bad("n must be at least 1"));
    }
    if n > MAX_N {
        return Err(bad("n is too large"));
    }
    let cyc = |pts: Vec<usize>, deg: usize| -> Result<Perm, GroupError> {
        Perm::from_cycles(&[pts], deg, name)
    };
    match letter {
        'Z' | 'C' => {
            if n == 1 {
                return Ok((1, vec![]));
            }
            Ok((n, vec![cyc((1..=n).collect(), n)?]))
        }
        'D' => match n {
            1 => Ok((2, vec![cyc(vec![1, 2], 2)?])),
            2 => Ok((4, vec![cyc(vec![1, 2], 4)?, cyc(vec![3, 4], 4)?])),
            _ => {
                // rotation (1,...,n); reflection i -> n+2-i fixing 1
                let r = cyc((1..=n).collect(), n)?;
                let cycles: Vec<Vec<usize>> = (2..)
                    .take_while(|&i| i < n + 2 - i)
                    .map(|i| vec![i, n + 2 - i])
                    .collect();
                let s = Perm::from_cycles(&cycles, n, name)?;
                Ok((n, vec![r, s]))
            }
        },
        'S' => match n {
            1 => Ok((1, vec![])),
            2 => Ok((2, vec![cyc(vec![1, 2], 2)?])),
            _ => Ok((n, vec![cyc((1..=n).collect(), n)?, cyc(vec![1, 2], n)?])),
        },
        'A' => {
            if n <= 2 {
                return Ok((n, vec![]));
            }
            Ok((
                n,
                (3..=n)
                    .map(|k| cyc(vec![1, 2, k], n))
                    .collect::<Result<_, _>>()?,
            ))
        }
        _ => Err(bad("unknown letter")),
    }
}

/// Parses the contract's `--group SPEC` into a permutation group. `Err` says what is wrong and
/// where (unknown name, malformed or non-permutation generator, order too large).
pub fn parse_group_spec(spec: &str) -> Result<PermGroup, GroupError> {
    let spec = spec.trim();
    if let Some(rest) = spec.strip_prefix("gens:") {
        return parse_gens(rest);
    }
    if spec.is_empty() {
        return Err(GroupError::Spec("empty group spec".into()));
    }
    let mut degree = 0;
    let mut parts: Vec<(usize, Vec<Perm>)> = Vec::new();
    for f in spec.split(['x', '×']) {
        let f = f.trim();
        if f.is_empty() {
            return Err(GroupError::Spec(format!(
                "empty factor in product `{spec}`"
            )));
        }
        let (d, g) = factor(f)?;
        degree += d;
        parts.push((d, g));
    }
    let mut gens = Vec::new();
    let mut shift = 0;
    for (d, g) in parts {
        gens.extend(g.iter().map(|p| p.embed(shift, degree)));
        shift += d;
    }
    PermGroup::new(degree, gens)
}

/// `gens:` generators separated by `;`, each in cycle notation on points 1..n (n = the largest
/// point that occurs).
fn parse_gens(rest: &str) -> Result<PermGroup, GroupError> {
    let mut lists = Vec::new();
    for (k, s) in rest.split(';').enumerate() {
        let s = s.trim();
        let cycles = parse_cycle_lists(s)
            .map_err(|e| GroupError::Spec(format!("generator {} of gens:{rest}: {e}", k + 1)))?;
        lists.push((s.to_string(), cycles));
    }
    let degree = lists
        .iter()
        .flat_map(|(_, c)| c.iter().flatten())
        .copied()
        .max()
        .unwrap_or(1)
        .max(1);
    if degree > MAX_N {
        return Err(GroupError::Spec(format!(
            "gens:{rest}: point {degree} is out of range (at most {MAX_N} points)"
        )));
    }
    if lists
        .iter()
        .flat_map(|(_, c)| c.iter().flatten())
        .any(|&p| p == 0)
    {
        return Err(GroupError::Spec(format!(
            "gens:{rest}: point 0 is out of range (points are 1..n)"
        )));
    }
    let mut gens = Vec::new();
    for (k, (s, c)) in lists.iter().enumerate() {
        let p = Perm::from_cycles(c, degree, s)
            .map_err(|e| GroupError::Spec(format!("generator {} of gens:{rest}: {e}", k + 1)))?;
        gens.push(p);
    }
    PermGroup::new(degree, gens)
}
