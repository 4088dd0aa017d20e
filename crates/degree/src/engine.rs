//! All degree data of one group in one place: the group (the groups stage's `PermGroup`, with its
//! multiplication table), its subgroup lattice (`groups::Lattice`), A(Γ) and A₁ᵗ(Γ × S¹).

use super::basic::basic_degree_of_character;
use super::burnside::{BurnsideElement, BurnsideRing, LatticeData};
use super::twisted::{fixed_dim, twisted_fixed_dim, TwistedElement, TwistedLattice, TwistedModule};
use super::DegreeError;
use hopfcert_groups::PermGroup;
use hopfcert_groups::{Bits, CharacterTable, ConjugacyClasses, CycField, Cyclotomic, Lattice};
use std::sync::Arc;

/// The degree engine of one finite group Γ.
#[derive(Clone, Debug)]
pub struct DegreeEngine {
    /// Γ (shared with the caller: the table is |Γ|² entries and is never copied).
    pub group: Arc<PermGroup>,
    /// The conjugacy classes of subgroups of Γ, by non-decreasing order, Γ last.
    pub lattice: Lattice,
    /// Q(ζ_E), E = exponent of Γ: every character value is taken in this field.
    pub field: CycField,
    pub ring: BurnsideRing,
    pub module: TwistedModule,
}

impl DegreeEngine {
    /// The engine of Γ over its subgroup lattice (the groups stage's `Lattice::new`, or
    /// `Lattice::from_representatives`); errors if the lattice data violate what A(Γ) needs
    /// (classes not by non-decreasing order, Γ not last) or an exact integer overflows.
    pub fn new(group: Arc<PermGroup>, lattice: Lattice) -> Result<Self, DegreeError> {
        let ring = BurnsideRing::new(LatticeData::of(&lattice))?;
        let tl = TwistedLattice::new(&group, &lattice)?;
        let module = TwistedModule::new(tl)?;
        let field = CycField::new(group.exponent());
        Ok(DegreeEngine {
            group,
            lattice,
            field,
            ring,
            module,
        })
    }

    /// The engine over the given class representatives `(elements, generators)` (any order;
    /// sorted stably by order, see `Lattice::from_representatives`). The second value maps the
    /// engine's class index to the caller's index.
    pub fn from_representatives(
        group: Arc<PermGroup>,
        reps: Vec<(Bits, Vec<usize>)>,
    ) -> Result<(Self, Vec<usize>), DegreeError> {
        let (lattice, perm) = Lattice::from_representatives(&group, reps)
            .map_err(|e| DegreeError::Lattice(e.to_string()))?;
        Ok((Self::new(group, lattice)?, perm))
    }

    /// The exponent E of Γ; character values are taken in `Q(ζ_E)`.
    pub fn exponent(&self) -> u32 {
        // E ≤ |Γ| ≤ groups::MAX_ORDER fits in u32
        self.field.n as u32
    }

    /// A class function on elements from its values on conjugacy classes given by representatives
    /// (element indices; values in any `Q(ζ_m)` with m | E); errors if some element's class has no
    /// listed representative or a value lies in no subfield of `Q(ζ_E)`.
    pub fn class_function(
        &self,
        reps: &[usize],
        values: &[Cyclotomic],
    ) -> Result<Vec<Cyclotomic>, DegreeError> {
        if reps.len() != values.len() {
            return Err(DegreeError::Shape(
                "class representatives and values differ in length".into(),
            ));
        }
        let classes = ConjugacyClasses::new(&self.group);
        let mut by_class: Vec<Option<Cyclotomic>> = vec![None; classes.reps.len()];
        for (&r, v) in reps.iter().zip(values) {
            let v = self.field.embed(v).ok_or_else(|| {
                DegreeError::Shape(format!(
                    "a value in Q(ζ_{}) is not in Q(ζ_{})",
                    v.n, self.field.n
                ))
            })?;
            by_class[classes.class_of[r]] = Some(v);
        }
        classes
            .class_of
            .iter()
            .map(|&c| {
                by_class[c].clone().ok_or_else(|| {
                    DegreeError::Input("a conjugacy class has no character value".into())
                })
            })
            .collect()
    }

    /// dim_C V_χ^H for every subgroup class.
    pub fn fixed_dims(&self, chi: &[Cyclotomic]) -> Result<Vec<u64>, DegreeError> {
        (0..self.lattice.len())
            .map(|h| fixed_dim(&self.field, &self.lattice, h, chi))
            .collect()
    }

    /// The basic degree of the irreducible character χ (values on elements) with the given
    /// Frobenius–Schur indicator: exact, the unit for indicator 0 or −1.
    pub fn basic_degree(
        &self,
        chi: &[Cyclotomic],
        indicator: i32,
    ) -> Result<BurnsideElement, DegreeError> {
        let dims = self.fixed_dims(chi)?;
        basic_degree_of_character(&self.ring, indicator, &dims)
    }

    /// dim_C of the fixed space of every twisted class at fold l in V_{l,χ} = U_l ⊗ V_χ.
    pub fn twisted_fixed_dims(
        &self,
        chi: &[Cyclotomic],
        fold: u32,
    ) -> Result<Vec<u64>, DegreeError> {
        let tl = self.module.lattice();
        (0..tl.len())
            .map(|t| twisted_fixed_dim(tl, &self.lattice, t, fold, chi, fold))
            .collect()
    }

    /// The twisted basic degree deg_{V_{l,χ}} ∈ A₁ᵗ(Γ × S¹) at fold l (exact; error if not integral).
    pub fn twisted_degree(
        &self,
        chi: &[Cyclotomic],
        fold: u32,
    ) -> Result<TwistedElement, DegreeError> {
        let dims = self.twisted_fixed_dims(chi, fold)?;
        self.module.twisted_degree(fold, &dims)
    }

    /// χ on every element (in `Q(ζ_E)`) for the irreducible `irrep` of the groups stage's
    /// character table of the same group (same element numbering).
    pub fn character(
        &self,
        ct: &CharacterTable,
        irrep: usize,
    ) -> Result<Vec<Cyclotomic>, DegreeError> {
        let c = ct.characters.get(irrep).ok_or_else(|| {
            DegreeError::Input(format!(
                "irreducible {irrep} does not exist: the group has {} irreducible characters (0..{})",
                ct.characters.len(),
                ct.characters.len().saturating_sub(1)
            ))
        })?;
        if ct.field.n != self.field.n || ct.classes.class_of.len() != self.group.order() {
            return Err(DegreeError::Shape(
                "character table of another group".into(),
            ));
        }
        Ok(ct
            .classes
            .class_of
            .iter()
            .map(|&k| c.values[k].clone())
            .collect())
    }
}
