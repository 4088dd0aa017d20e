//! Second-order jets of `P(α, λ)` (λ complex, α real).

use super::scalar::ComplexScalar;

/// Value and partial derivatives of `P(α, λ)` up to total order 2, each an enclosure (for
/// rigorous `C`) of the exact derivative over the evaluation box.
#[derive(Clone, Debug, PartialEq)]
pub struct Jet<C> {
    /// `P`
    pub v: C,
    /// `∂P/∂λ`
    pub d_l: C,
    /// `∂P/∂α`
    pub d_a: C,
    /// `∂²P/∂λ²`
    pub d_ll: C,
    /// `∂²P/∂λ∂α`
    pub d_la: C,
    /// `∂²P/∂α²`
    pub d_aa: C,
}

impl<C: ComplexScalar> Jet<C> {
    /// The zero jet (all parts exactly 0).
    pub fn zero(prec: u32) -> Self {
        let z = C::zero(prec);
        Jet {
            v: z.clone(),
            d_l: z.clone(),
            d_a: z.clone(),
            d_ll: z.clone(),
            d_la: z.clone(),
            d_aa: z,
        }
    }

    /// Contains the jet of `P·Q` (Leibniz rule) when `self`, `o` contain those of P, Q.
    pub fn product(&self, o: &Self) -> Self {
        self.mul_impl(o)
    }
}

impl<C: ComplexScalar> Jet<C> {
    /// For the real system `F(α, β) = (Re P, Im P)(α, iβ)` (jet taken at λ = iβ): contains the
    /// Jacobian `[[∂Re P/∂α, ∂Re P/∂β], [∂Im P/∂α, ∂Im P/∂β]] = [[Re P_α, −Im P_λ], [Im P_α, Re P_λ]]`
    /// (since ∂/∂β = i·∂/∂λ).
    pub fn jacobian_alpha_beta(&self) -> [[C::Real; 2]; 2] {
        [
            [self.d_a.re(), -self.d_l.im()],
            [self.d_a.im(), self.d_l.re()],
        ]
    }

    /// For `F(α, β) = P(α, iβ)`: contains `(F_αα, F_αβ, F_ββ) = (P_αα, i·P_λα, −P_λλ)`; the
    /// real and imaginary parts are the Hessian entries of Re F and Im F.
    pub fn second_alpha_beta(&self) -> (C, C, C) {
        (self.d_aa.clone(), self.d_la.mul_i(), -self.d_ll.clone())
    }
}

impl<C: ComplexScalar> std::ops::Add for Jet<C> {
    type Output = Self;
    /// Contains the jet of `P + Q` when `self`, `other` contain those of P, Q.
    fn add(self, other: Self) -> Self {
        Jet {
            v: self.v + other.v,
            d_l: self.d_l + other.d_l,
            d_a: self.d_a + other.d_a,
            d_ll: self.d_ll + other.d_ll,
            d_la: self.d_la + other.d_la,
            d_aa: self.d_aa + other.d_aa,
        }
    }
}

impl<C: ComplexScalar> Jet<C> {
    fn mul_impl(&self, o: &Self) -> Self {
        let (a, b) = (self, o);
        Jet {
            v: a.v.clone() * b.v.clone(),
            d_l: a.d_l.clone() * b.v.clone() + a.v.clone() * b.d_l.clone(),
            d_a: a.d_a.clone() * b.v.clone() + a.v.clone() * b.d_a.clone(),
            d_ll: a.d_ll.clone() * b.v.clone()
                + (a.d_l.clone() * b.d_l.clone()).scale(&two::<C>(a.v.prec()))
                + a.v.clone() * b.d_ll.clone(),
            d_la: a.d_la.clone() * b.v.clone()
                + a.d_l.clone() * b.d_a.clone()
                + a.d_a.clone() * b.d_l.clone()
                + a.v.clone() * b.d_la.clone(),
            d_aa: a.d_aa.clone() * b.v.clone()
                + (a.d_a.clone() * b.d_a.clone()).scale(&two::<C>(a.v.prec()))
                + a.v.clone() * b.d_aa.clone(),
        }
    }
}

fn two<C: ComplexScalar>(p: u32) -> C::Real {
    <C::Real as super::real::RealScalar>::from_i64(2, p)
}
