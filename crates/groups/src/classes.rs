//! Conjugacy classes of elements.
//!
//! Order of the classes (matches the GAP reference files): by element order, then class size,
//! then the least element (lexicographic on images). The representative is the least element
//! of the class, so class 0 is the identity.

// Index loops mirror the matrix formulas they implement.
#![allow(clippy::needless_range_loop)]

use super::PermGroup;

/// The conjugacy classes of a group.
#[derive(Clone, Debug)]
pub struct ConjugacyClasses {
    /// `class_of[g]`: the class of element `g`.
    pub class_of: Vec<usize>,
    /// Elements of each class, increasing.
    pub members: Vec<Vec<usize>>,
    /// Representative (least element) of each class.
    pub reps: Vec<usize>,
    /// Element order of each class.
    pub orders: Vec<u64>,
}

impl ConjugacyClasses {
    /// All conjugacy classes of `g` (exact: orbits under conjugation by the generators).
    pub fn new(g: &PermGroup) -> Self {
        let n = g.order();
        let mut cls = vec![usize::MAX; n];
        let mut raw: Vec<Vec<usize>> = Vec::new();
        for x in 0..n {
            if cls[x] != usize::MAX {
                continue;
            }
            let id = raw.len();
            let mut orbit = vec![x];
            cls[x] = id;
            let mut i = 0;
            while i < orbit.len() {
                let y = orbit[i];
                for &s in g.generator_indices() {
                    let z = g.conj(y, s);
                    if cls[z] == usize::MAX {
                        cls[z] = id;
                        orbit.push(z);
                    }
                }
                i += 1;
            }
            orbit.sort_unstable();
            raw.push(orbit);
        }
        // sort: element order, size, least element
        let mut idx: Vec<usize> = (0..raw.len()).collect();
        idx.sort_by_key(|&c| (g.element_order(raw[c][0]), raw[c].len(), raw[c][0]));
        let members: Vec<Vec<usize>> = idx.iter().map(|&c| raw[c].clone()).collect();
        let mut class_of = vec![0; n];
        for (k, m) in members.iter().enumerate() {
            for &x in m {
                class_of[x] = k;
            }
        }
        let reps: Vec<usize> = members.iter().map(|m| m[0]).collect();
        let orders = reps.iter().map(|&r| g.element_order(r)).collect();
        ConjugacyClasses {
            class_of,
            members,
            reps,
            orders,
        }
    }

    /// The number of classes.
    pub fn len(&self) -> usize {
        self.reps.len()
    }
    /// Whether there are no classes (never: the identity is a class).
    pub fn is_empty(&self) -> bool {
        self.reps.is_empty()
    }
    /// The size of class `k`.
    pub fn size(&self, k: usize) -> usize {
        self.members[k].len()
    }
    /// The class of `x^e` for `x` in class `k` (power map).
    pub fn power_map(&self, g: &PermGroup, k: usize, e: u64) -> usize {
        self.class_of[g.pow(self.reps[k], e)]
    }
    /// The class of the inverses of class `k`.
    pub fn inverse_class(&self, g: &PermGroup, k: usize) -> usize {
        self.class_of[g.inv(self.reps[k])]
    }
}
