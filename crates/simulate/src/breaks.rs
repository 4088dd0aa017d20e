//! Breaking points of a delay system that still matter at a tolerance.
//!
//! A derivative jump of order m at t₀ (the history's mismatch at t = 0) reappears at
//! t₀ + τ_d. Through a delay that enters the right-hand side directly, or through a memory
//! window, it comes back one order smoother (m + 1): after `order + 2` such shifts the jump is
//! beyond the Taylor polynomial's reach. Through the neutral term d/dt g(x(t − τ_d)) it keeps
//! its order but is multiplied by the derivative of g: its size shrinks at least by the
//! neutral gain ρ (a Lipschitz bound of the neutral term in the delayed state, max norm) per
//! shift, so after K shifts with ρ^K ≤ tol·10⁻³ it lies below the tolerance. The breaking
//! points kept are the sums Σ k_d τ_d with at most `order + 2` smoothing shifts and at most K
//! neutral ones — a finite set, so the step count grows linearly in t past its last point,
//! where the full lattice of sums grows like t² (and more with more delays).

use super::series::{Expr, Node, NodeId};
use super::system::Dde;

/// At most this many breaking points (past it the list is cut at the largest time kept).
pub const MAX_BREAKPOINTS: usize = 2_000_000;

/// Which delays act through the neutral term only, and a bound of the neutral gain.
#[derive(Clone, Debug, PartialEq)]
pub struct DelayRoles {
    /// `neutral[d]`: delay d occurs only inside `Deriv` nodes (a jump keeps its order).
    pub neutral: Vec<bool>,
    /// A Lipschitz bound (max norm) of the neutral terms in the delayed state: a neutral jump
    /// shrinks at least by this factor per shift. `None` when the terms hold a node without
    /// a global Lipschitz bound (products, quotients, memory) or there is no neutral term.
    pub gain: Option<f64>,
}

/// The Lipschitz bound of node `k` of `e` in the delayed values (max norm), `None` when the
/// node's kind has no global bound; `delays` collects the delays it reads.
fn lipschitz(e: &Expr, k: NodeId, delays: &mut Vec<usize>) -> Option<f64> {
    Some(match &e.nodes[k] {
        Node::Const(_) => 0.0,
        Node::Delayed(_, d) => {
            delays.push(*d);
            1.0
        }
        Node::Add(a, b) | Node::Sub(a, b) => lipschitz(e, *a, delays)? + lipschitz(e, *b, delays)?,
        Node::Neg(a) => lipschitz(e, *a, delays)?,
        Node::Scale(c, a) => c.lo.abs().max(c.hi.abs()) * lipschitz(e, *a, delays)?,
        Node::Lin(terms) => {
            let mut s = 0.0;
            for (c, a) in terms {
                s += c.lo.abs().max(c.hi.abs()) * lipschitz(e, *a, delays)?;
            }
            s
        }
        Node::Apply(shape, a) => shape.lipschitz() * lipschitz(e, *a, delays)?,
        Node::Var(_) | Node::Memory(..) | Node::Mul(..) | Node::Div(..) | Node::Deriv(_) => {
            return None
        }
    })
}

/// The delays' roles in `dde` ([`DelayRoles`]): delays read inside a `Deriv` node and nowhere
/// else are neutral; the gain is the largest Lipschitz bound over the `Deriv` nodes (rounded
/// up by a relative 1e−12 for the floating-point sums).
pub fn delay_roles(dde: &Dde) -> DelayRoles {
    let nd = dde.delays.len();
    let mut inside = vec![false; nd];
    let mut outside = vec![false; nd];
    for w in &dde.window_delay {
        outside[*w] = true;
    }
    let mut gain: Option<f64> = None;
    let mut any_deriv = false;
    let mut unbounded = false;
    for (k, node) in dde.expr.nodes.iter().enumerate() {
        match node {
            Node::Deriv(a) => {
                any_deriv = true;
                let mut ds = vec![];
                match lipschitz(&dde.expr, *a, &mut ds) {
                    Some(l) => gain = Some(gain.unwrap_or(0.0).max(l)),
                    None => unbounded = true,
                }
                ds.into_iter().for_each(|d| inside[d] = true);
            }
            Node::Delayed(_, d) if !under_deriv(&dde.expr, k) => outside[*d] = true,
            _ => {}
        }
    }
    DelayRoles {
        neutral: (0..nd).map(|d| inside[d] && !outside[d]).collect(),
        gain: (any_deriv && !unbounded).then(|| gain.unwrap_or(0.0) * (1.0 + 1e-12)),
    }
}

/// True when node `k` is read only by `Deriv` nodes or nodes under them (children precede
/// parents, so every reader comes later in the list).
fn under_deriv(e: &Expr, k: NodeId) -> bool {
    let mut readers = 0;
    for (p, node) in e.nodes.iter().enumerate().skip(k + 1) {
        if children(node).contains(&k) {
            readers += 1;
            if !matches!(node, Node::Deriv(_)) && !under_deriv(e, p) {
                return false;
            }
        }
    }
    readers > 0
}

fn children(n: &Node) -> Vec<NodeId> {
    match n {
        Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) => vec![*a, *b],
        Node::Neg(a) | Node::Scale(_, a) | Node::Apply(_, a) | Node::Deriv(a) => vec![*a],
        Node::Lin(t) => t.iter().map(|(_, a)| *a).collect(),
        Node::Const(_) | Node::Var(_) | Node::Delayed(..) | Node::Memory(..) => vec![],
    }
}

/// Neutral shifts after which a jump is below `tol`·10⁻³ of its first size (ρ^K ≤ tol·10⁻³);
/// `None` (no bound) when the gain is unknown or ≥ 1.
pub fn neutral_levels(gain: Option<f64>, tol: f64) -> Option<usize> {
    let g = gain?;
    if g >= 1.0 || tol.is_nan() || tol <= 0.0 {
        return None;
    }
    if g == 0.0 {
        return Some(0);
    }
    Some(((tol * 1e-3).ln() / g.ln()).ceil().max(0.0) as usize)
}

/// The breaking points in (0, t_end], sorted and deduplicated (to 1e−12 relative): sums
/// Σ k_d τ_d with Σ over the non-neutral delays ≤ `smooth_levels` and Σ over the neutral ones
/// ≤ `neutral_levels` (`None`: unbounded). At most [`MAX_BREAKPOINTS`].
pub fn breakpoints(
    delays: &[f64],
    neutral: &[bool],
    t_end: f64,
    smooth_levels: usize,
    neutral_levels: Option<usize>,
) -> Vec<f64> {
    let mut pts = vec![];
    let budget = (smooth_levels, neutral_levels.unwrap_or(usize::MAX));
    // each combination once: the delays of a sum in non-decreasing index order
    let mut frontier = vec![(0.0f64, 0usize, 0usize, 0usize)];
    while let Some((t, s, k, first)) = frontier.pop() {
        for (d, &tau) in delays.iter().enumerate().skip(first) {
            let (s1, k1) = if neutral[d] { (s, k + 1) } else { (s + 1, k) };
            let v = t + tau;
            if s1 > budget.0 || k1 > budget.1 || v > t_end * (1.0 + 1e-12) {
                continue;
            }
            pts.push(v);
            if pts.len() >= MAX_BREAKPOINTS {
                return finish(pts);
            }
            frontier.push((v, s1, k1, d));
        }
    }
    finish(pts)
}

fn finish(mut pts: Vec<f64>) -> Vec<f64> {
    pts.sort_by(f64::total_cmp);
    pts.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * (1.0 + b.abs()));
    pts.retain(|&p| p > 0.0);
    pts
}

/// The breaking points of `dde` in (0, t_end] that matter at `tol` ([`breakpoints`] with the
/// roles of [`delay_roles`]): at most `smooth_levels` smoothing shifts and the neutral shifts
/// of [`neutral_levels`] (unbounded when the gain is unknown or ≥ 1).
pub fn kept_breakpoints(dde: &Dde, t_end: f64, smooth_levels: usize, tol: f64) -> Vec<f64> {
    let delays: Vec<f64> = dde.delays.iter().map(|d| d.mid).collect();
    if delays.is_empty() {
        return vec![];
    }
    let roles = delay_roles(dde);
    breakpoints(
        &delays,
        &roles.neutral,
        t_end,
        smooth_levels,
        neutral_levels(roles.gain, tol),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lattice_counts_each_sum_once() {
        // τ = 1, 3 (smoothing), 2 levels: 1, 2, 3, 4, 6
        let b = breakpoints(&[1.0, 3.0], &[false, false], 100.0, 2, None);
        assert_eq!(b, vec![1.0, 2.0, 3.0, 4.0, 6.0]);
        // a neutral delay 0.5 with 3 levels and a smoothing delay 10 with 1 level
        let b = breakpoints(&[10.0, 0.5], &[false, true], 100.0, 1, Some(3));
        assert_eq!(b, vec![0.5, 1.0, 1.5, 10.0, 10.5, 11.0, 11.5]);
    }

    #[test]
    fn neutral_levels_from_the_gain() {
        // 0.5^K ≤ 1e−13·1e−3: K = ceil(16 ln 10 / ln 2) = 54
        assert_eq!(neutral_levels(Some(0.5), 1e-13), Some(54));
        assert_eq!(neutral_levels(Some(0.0), 1e-13), Some(0));
        assert_eq!(neutral_levels(Some(1.0), 1e-13), None);
        assert_eq!(neutral_levels(None, 1e-13), None);
    }
}
