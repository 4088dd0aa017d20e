//! Finite permutation groups, conjugacy classes of subgroups, table of marks, characters, and the
//! isotypic decomposition of a model's network. Everything is exact: integers are `u64`/`usize`
//! with checked arithmetic where they can grow, character values are cyclotomic integers.
//!
//! # API (used by `degree` and `model`)
//! - [`Perm`]: a permutation by 0-based images; `Display` prints GAP cycle notation on 1..n.
//!   `Perm::parse_cycles("(1,2,3)", n)`, `Perm::from_images(vec)`, `then` (GAP product: first
//!   self, then other), `inverse`, `order`.
//! - [`PermGroup`]: elements enumerated and indexed `0..order` in lexicographic order of images
//!   (0 = identity), with a multiplication table: `order()`, `element(k)`, `index_of(&p)`,
//!   `mul(a, b)`, `inv(a)`, `conj(x, g)` (= g⁻¹xg), `pow(a, k)`, `element_order(a)`,
//!   `closure(&gens) -> Bits`, `join_element(&h, x)`, `normalizer(&h, &gens)`, `centralizer(x)`,
//!   `conjugate_set(&h, g)`, `subgroup(&gens) -> PermGroup` (a subgroup as a group of its own),
//!   `small_generating_set(&h)`. Limit: order ≤ [`MAX_ORDER`].
//! - [`parse_group_spec`]`(&str) -> Result<PermGroup, GroupError>`: the contract's `--group SPEC`.
//! - [`Bits`]: a subgroup (or any set of elements) as a bitset over element indices.
//! - [`ConjugacyClasses::new`]`(&g)`: classes of elements (ordered by element order, size, least
//!   element; representative = least element), `class_of`, `members`, `reps`, power maps.
//! - [`Lattice::new`]`(&g)`: conjugacy classes of subgroups ([`SubgroupClass`]: `order`,
//!   `generators`, `elements`, `normalizer`, `normalizer_order`, `weyl_order`, `class_size`,
//!   `conjugates`), in the reference files' order (by order, then sorted element list of the
//!   representative, which is the conjugate with the least sorted element list; class 0 is the
//!   trivial group, the last class is Γ). `n(l, h)` = n(L,H), `is_subconjugate(l, h)`,
//!   `mark(l, h)` = |(Γ/H)^L|, `table_of_marks()`, `class_of(&bits)` (the class of any subgroup),
//!   `strictly_above(l)`, `maximal_below(h)`.
//! - [`CharacterTable::new`]`(&g)`: exact character table ([`Cyclotomic`] values), class sizes,
//!   Frobenius–Schur indicators, real irreducibles, `fixed_dim(&h_elements, irrep)`.
//! - [`decompose_network`]: the isotypic decomposition of a `[network]` model.

pub mod bits;
pub mod catalogue;
pub mod characters;
pub mod classes;
pub mod cyclotomic;
pub mod decompose;
pub mod group;
pub mod modp;
pub mod perm;
pub mod subgroups;

pub use bits::Bits;
pub use catalogue::parse_group_spec;
pub use characters::{CharType, Character, CharacterTable, RealIrrep};
pub use classes::ConjugacyClasses;
pub use cyclotomic::{CycField, Cyclotomic};
pub use decompose::{decompose_network, DecomposedComponent};
pub use group::{PermGroup, MAX_ORDER};
pub use perm::Perm;
pub use subgroups::{Lattice, SubgroupClass};

/// What went wrong with a group, a permutation or a network. Messages say what and where.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GroupError {
    /// A malformed group spec (unknown name, bad product, ...).
    #[error("bad group spec: {0}")]
    Spec(String),
    /// Cycle notation that does not parse.
    #[error("malformed permutation `{text}`: {reason}")]
    MalformedPermutation { text: String, reason: String },
    /// A cycle list or image list that is not a bijection.
    #[error("`{text}` is not a permutation: {reason}")]
    NotAPermutation { text: String, reason: String },
    /// A point outside 1..degree.
    #[error("permutation `{text}`: point {point} is out of range 1..{degree} ({context})")]
    PointOutOfRange {
        text: String,
        point: usize,
        degree: usize,
        context: String,
    },
    /// The group is larger than this implementation handles.
    #[error("the group has more than {limit} elements (the limit of this implementation)")]
    TooLarge { limit: usize },
    /// A network whose coupling matrix breaks the symmetry or assumption (C4).
    #[error("network: {0}")]
    Network(String),
    /// An internal consistency check failed (a bug; the result is withheld).
    #[error("internal check failed: {0}")]
    Internal(String),
}
