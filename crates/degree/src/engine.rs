//! All degree data of one group in one place: table, subgroup classes, A(Γ), A₁ᵗ(Γ × S¹).

use super::basic::basic_degree_of_character;
use super::burnside::{BurnsideElement, BurnsideRing};
use super::cyclo::Cyclo;
use super::lattice::SubgroupClasses;
use super::table::{GroupTable, Subgroup};
use super::twisted::{fixed_dim, twisted_fixed_dim, TwistedElement, TwistedLattice, TwistedModule};
use super::DegreeError;
use hopfcert_groups::{CharacterTable, Lattice, PermGroup};

/// The degree engine of one finite group Γ.
#[derive(Clone, Debug)]
pub struct DegreeEngine {
    pub table: GroupTable,
    pub classes: SubgroupClasses,
    pub ring: BurnsideRing,
    pub module: TwistedModule,
    /// Conjugacy class (numbered by first occurrence) of every element.
    pub element_class: Vec<u32>,
}

impl DegreeEngine {
    /// Builds everything from the group and one representative per conjugacy class of subgroups
    /// (any order; they are sorted by order, ties kept in the given order). The second value maps
    /// the engine's class index to the caller's index.
    pub fn new(table: GroupTable, reps: Vec<Subgroup>) -> Result<(Self, Vec<usize>), DegreeError> {
        let mut perm: Vec<usize> = (0..reps.len()).collect();
        perm.sort_by_key(|&i| reps[i].order());
        let mut slots: Vec<Option<Subgroup>> = reps.into_iter().map(Some).collect();
        let sorted: Vec<Subgroup> = perm
            .iter()
            .map(|&i| slots[i].take().unwrap_or_else(|| unreachable!()))
            .collect();
        let classes = SubgroupClasses::new(&table, sorted)?;
        let ring = BurnsideRing::new(classes.lattice_data())?;
        let tl = TwistedLattice::new(&table, &classes)?;
        let module = TwistedModule::new(tl)?;
        let element_class = table.element_classes();
        Ok((
            DegreeEngine {
                table,
                classes,
                ring,
                module,
                element_class,
            },
            perm,
        ))
    }

    /// The exponent E of Γ; character values are taken in `Z[ζ_E]`.
    pub fn exponent(&self) -> u32 {
        self.table.exponent()
    }

    /// A class function on elements from its values on conjugacy classes given by representatives
    /// (element indices); errors if some element's class has no listed representative.
    pub fn class_function(
        &self,
        reps: &[u32],
        values: &[Cyclo],
    ) -> Result<Vec<Cyclo>, DegreeError> {
        if reps.len() != values.len() {
            return Err(DegreeError::Shape(
                "class representatives and values differ in length".into(),
            ));
        }
        let e = self.exponent();
        let mut by_class: Vec<Option<Cyclo>> = vec![None; self.table.order()];
        for (&r, v) in reps.iter().zip(values) {
            let v = if v.modulus() == e {
                v.clone()
            } else {
                v.lift(e)?
            };
            by_class[self.element_class[r as usize] as usize] = Some(v);
        }
        self.element_class
            .iter()
            .map(|&c| {
                by_class[c as usize].clone().ok_or_else(|| {
                    DegreeError::Input("a conjugacy class has no character value".into())
                })
            })
            .collect()
    }

    /// dim_C V_χ^H for every subgroup class.
    pub fn fixed_dims(&self, chi: &[Cyclo]) -> Result<Vec<u64>, DegreeError> {
        (0..self.classes.len())
            .map(|h| fixed_dim(&self.classes, h, chi))
            .collect()
    }

    /// The basic degree of the irreducible character χ (values on elements) with the given
    /// Frobenius–Schur indicator: exact, the unit for indicator 0 or −1.
    pub fn basic_degree(
        &self,
        chi: &[Cyclo],
        indicator: i32,
    ) -> Result<BurnsideElement, DegreeError> {
        let dims = self.fixed_dims(chi)?;
        basic_degree_of_character(&self.ring, indicator, &dims)
    }

    /// dim_C of the fixed space of every twisted class at fold l in V_{l,χ} = U_l ⊗ V_χ.
    pub fn twisted_fixed_dims(&self, chi: &[Cyclo], fold: u32) -> Result<Vec<u64>, DegreeError> {
        let tl = self.module.lattice();
        (0..tl.len())
            .map(|t| twisted_fixed_dim(tl, &self.classes, t, fold, chi, fold))
            .collect()
    }

    /// The twisted basic degree deg_{V_{l,χ}} ∈ A₁ᵗ(Γ × S¹) at fold l (exact; error if not integral).
    pub fn twisted_degree(&self, chi: &[Cyclo], fold: u32) -> Result<TwistedElement, DegreeError> {
        let dims = self.twisted_fixed_dims(chi, fold)?;
        self.module.twisted_degree(fold, &dims)
    }
}

impl DegreeEngine {
    /// The engine of a group of the groups stage with its subgroup lattice (classes in the
    /// lattice's order, which is by order; engine class i = lattice class i).
    pub fn from_lattice(g: &PermGroup, lattice: &Lattice) -> Result<Self, DegreeError> {
        let table = GroupTable::from_perm_group(g)?;
        let reps: Vec<Subgroup> = lattice
            .classes
            .iter()
            .map(|c| {
                table.subgroup_from(
                    c.elements.iter(),
                    c.generators.iter().map(|&x| x as u32).collect(),
                )
            })
            .collect();
        let (engine, perm) = DegreeEngine::new(table, reps)?;
        if perm.iter().enumerate().any(|(i, &p)| i != p) {
            return Err(DegreeError::Lattice(
                "lattice classes are not sorted by order".into(),
            ));
        }
        Ok(engine)
    }
}

impl DegreeEngine {
    /// χ on every element (in `Z[ζ_E]`) for the irreducible `irrep` of the groups stage's character
    /// table of the same group (same element numbering).
    pub fn character(&self, ct: &CharacterTable, irrep: usize) -> Result<Vec<Cyclo>, DegreeError> {
        let c = ct.characters.get(irrep).ok_or_else(|| {
            DegreeError::Input(format!(
                "irreducible {irrep} does not exist: the group has {} irreducible characters (0..{})",
                ct.characters.len(),
                ct.characters.len().saturating_sub(1)
            ))
        })?;
        let e = self.exponent();
        if ct.field.n != e as u64 || ct.classes.class_of.len() != self.table.order() {
            return Err(DegreeError::Shape(
                "character table of another group".into(),
            ));
        }
        let vals: Vec<Cyclo> = c
            .values
            .iter()
            .map(|v| {
                let mut coeffs = v.coefficients();
                coeffs.resize(e as usize, 0);
                Cyclo { coeffs }
            })
            .collect();
        Ok(ct
            .classes
            .class_of
            .iter()
            .map(|&k| vals[k].clone())
            .collect())
    }
}
