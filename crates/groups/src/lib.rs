//! Finite permutation groups, conjugacy classes of subgroups, table of marks, characters, and the
//! isotypic decomposition of a model's network. Everything is exact: integers are `u64`/`usize`
//! (overflow checks are on in every profile), character values are cyclotomic integers.
//!
//! # Conventions (fixed; the GAP reference files use the same)
//! - Permutations act on the right (GAP): `a.then(b)` = first a, then b; `conj(x, g)` = g⁻¹xg.
//!   Cycle strings are on points 1..n, the identity is `()`.
//! - Elements of a [`PermGroup`] are indexed `0..order` in lexicographic order of their image
//!   lists (GAP's order of permutations): 0 is the identity, the least element of a set is its
//!   smallest index. Subgroups are [`Bits`] over these indices.
//! - Element classes ([`ConjugacyClasses`]): by element order, then size, then least element;
//!   the representative is the least element (class 0 = identity).
//! - Subgroup classes ([`Lattice`]): by order, then the sorted element list of the
//!   representative, which is the conjugate with the least sorted element list (class 0 = 1,
//!   last = Γ). On every reference group this is exactly the reference files' numbering.
//! - Characters ([`CharacterTable`]): trivial first, then by degree, then by the value lists in
//!   class order under GAP's order of cyclotomics; `--irrep K` is an index into this order.
//!   Values print in GAP notation (`E(5)^2+E(5)^3`, `-E(3)^2`).
//!
//! # API (used by `degree` and `model`; the degree engine computes with these types directly)
//! - [`Perm`]: `parse_cycles(text, n)`, `from_images(vec)` (0-based), `then`, `inverse`,
//!   `order`, `apply`, `cycles`, `fixed_points`; `Display` = GAP cycle notation.
//! - [`PermGroup::new`]`(degree, gens) -> Result<PermGroup, GroupError>` (order ≤ [`MAX_ORDER`]);
//!   `order()`, `degree()`, `generators()`, `generator_indices()`, `element(k)`, `index_of(&p)`,
//!   `mul(a, b)`, `inv(a)`, `conj(x, g)`, `pow(a, k)`, `element_order(a)`, `exponent()`,
//!   `closure(&gens) -> Bits`, `join_element(&h, x)`, `normalizer(&h, &gens)`,
//!   `centralizer(x)`, `conjugate_set(&h, g)`, `is_subgroup(&set)`, `small_generating_set(&h)`,
//!   `greedy_generating_set(&h)`,
//!   `subgroup(&gens) -> PermGroup`, `subgroup_with_map(&h) -> (PermGroup, Vec<usize>)`
//!   (the subgroup as a group of its own; `map[k]` = parent index of its element k).
//! - [`StabChain::new`]`(degree, &gens)`: Schreier–Sims, exact `order()` (rug::Integer) and
//!   `contains(&p)` for groups of any size (used to report the order of groups too large).
//! - [`parse_group_spec`]`(&str) -> Result<PermGroup, GroupError>`: the contract's `--group SPEC`.
//! - [`Bits`]: `insert`, `contains`, `count`, `iter`, `is_subset`, `and`, `cmp_sorted_list`.
//! - [`ConjugacyClasses::new`]`(&g)`: `class_of[g]`, `members[k]`, `reps[k]`, `orders[k]`,
//!   `size(k)`, `power_map(&g, k, e)`, `inverse_class(&g, k)`.
//! - [`Lattice::new`]`(&g)`: `classes: Vec<`[`SubgroupClass`]`>` (`order`, `generators`
//!   (element indices), `elements`, `normalizer`, `normalizer_order`, `weyl_order`,
//!   `class_size`, `conjugates` — every subgroup of the class, representative first —,
//!   `transversal` — `conjugates[i] = H^{transversal[i]}`); `Lattice::from_representatives(&g,
//!   reps)` (the same data over given representatives, e.g. reference files);
//!   `n(l, h)` = n(L,H) = #{H' ∈ (H) : L ≤ H'}; `is_subconjugate(l, h)`; `mark(l, h)` =
//!   |(Γ/H)^L| = n(L,H)|W(H)|; `table_of_marks()`; `class_of(&bits) -> Option<usize>` (the
//!   class of ANY subgroup, by exact lookup); `strictly_above(l)`; `maximal_below(h)`, `hasse()`;
//!   `subgroup_count()`; `orbit_decomposition(&g, h, k)` ((H)·(K) of the Burnside ring from
//!   double cosets).
//! - [`CharacterTable::new`]`(&g) -> Result<CharacterTable, GroupError>`: `classes`,
//!   `characters: Vec<`[`Character`]`>` (`degree`, `values: Vec<`[`Cyclotomic`]`>`,
//!   `indicator`, `conjugate`, `char_type()`), `field` ([`CycField`], Q(ζ_exponent)),
//!   `fixed_dim(&h, irrep)` = dim_C V_χ^H, `fixed_dim_real(&h, irrep)` = dim_R W^H of the real
//!   irreducible built from χ, `fixed_dim_of(&h, &psi)`, `real_irreps()` ([`RealIrrep`]),
//!   `linear_characters()`, `as_root_of_unity(&v) -> Option<(k, m)>`,
//!   `decompose_integer_class_function(&psi)`, `verify()`, `verify_with_group(&g)`,
//!   `verify_exact()`.
//! - [`Cyclotomic`]: `to_gap_string()`, `to_f64()`, `as_integer()`, `is_zero()`, `gap_cmp`,
//!   `terms()` (the non-zero power-basis coefficients `(k, c_k)` of Q(ζ_n), stored sparsely),
//!   `coefficients()` (all φ(n) of them, dense); arithmetic via its [`CycField`] (`add`, `sub`,
//!   `mul`, `scale`, `conj`, `galois`, `root`, `int`, `from_dense`, `from_terms`, `embed` (from a
//!   subfield), `sum_rotated` (Σ c ζ^r a, one reduction), `is_real`, `real_sign` (certified),
//!   `parse_gap`).
//! - [`arith`]: `gcd`, `lcm`, `factor`, `euler_phi`, `is_prime_power` (the one copy of each, also
//!   used by `degree`).
//! - [`decompose_network`]`(agents, generators, coupling) -> Result<Vec<`[`DecomposedComponent`]`>,
//!   GroupError>`: `name` (`V<irrep>`), `irrep`, `dim`, `multiplicity`, `mu` (RatInterval:
//!   a point when rational), `mu_exact`, `kind`.
//!
//! # Algorithms
//! Elements by closure with a multiplication table built from the BFS tree (no hashing per
//! product). Subgroups by cyclic extension: joins of class representatives with cyclic
//! subgroups of prime-power order (one per N(H)-orbit), told apart exactly by element bitsets
//! (`subgroups.rs`). Characters of abelian groups directly as homomorphisms to the roots of
//! unity, proven by exponent arithmetic (`abelian.rs`); with an abelian subgroup of index 2 by
//! Clifford theory (`index2.rs`); of other groups by Dixon's method modulo a prime, split first
//! by the linear characters of the center, then by class matrices (eigenvectors of simple
//! eigenvalues from Krylov vectors), values lifted from the eigenvalues of ρ(g) (Newton's
//! identities on χ(g^t); powers of g inherit them) and verified (`characters.rs`; the stages of
//! Dixon's method in `dixon.rs`).

pub mod abelian;
pub mod arith;
pub mod bits;
pub mod catalogue;
pub mod characters;
pub mod classes;
pub mod cyclotomic;
pub mod decompose;
mod dixon;
pub mod group;
pub mod index2;
pub mod modp;
pub mod perm;
pub mod schreier;
pub mod subgroups;
pub mod watch;

pub use bits::Bits;
pub use catalogue::parse_group_spec;
pub use characters::{CharType, Character, CharacterTable, RealIrrep};
pub use classes::ConjugacyClasses;
pub use cyclotomic::{CycField, Cyclotomic};
pub use decompose::{decompose_network, DecomposedComponent};
pub use group::{PermGroup, MAX_ORDER};
pub use perm::Perm;
pub use schreier::StabChain;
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
    #[error("the group has order {order}, more than {limit} elements (the limit of this implementation)")]
    TooLarge { limit: usize, order: String },
    /// The subgroup lattice is larger than the given limit.
    #[error("the group has more than {limit} subgroups (the limit of this command)")]
    TooManySubgroups { limit: usize },
    /// The character table is larger than this implementation stores.
    #[error("the character table is too large ({classes} classes, values in Q(E({conductor}))): more than {limit} stored values (classes²)")]
    TableTooLarge {
        classes: usize,
        conductor: u64,
        limit: usize,
    },
    /// A network whose coupling matrix breaks the symmetry or assumption (C4).
    #[error("network: {0}")]
    Network(String),
    /// The watch ([`watch::set_hook`]) stopped the computation before this step (a time
    /// budget ran out); nothing was computed wrongly, there is no result.
    #[error("stopped (time budget exhausted) before {0}")]
    Stopped(String),
    /// An internal consistency check failed (a bug; the result is withheld).
    #[error("internal check failed: {0}")]
    Internal(String),
}
