//! From a model component to certificate claims: critical set, optional `--digits` polish and
//! crossings, written as the records of `certificate::critical`.

use inari::Interval;
use rayon::prelude::*;

use super::critical::{critical_set, CriticalError, CriticalSet, Proof, Range};
use super::crossing::{crossing, CrossingError};
use super::krawczyk::Box2;
use super::refine::{polish, precision_for_digits};
use hopfcert_certificate::critical::{
    CompletenessClaim, CriticalPointClaim, CrossingRecord, Piece, PieceProof,
};
use hopfcert_certificate::{dec_pair, dec_pair_f64};
use hopfcert_charfn::CharFn;
use hopfcert_interval::real::f64_decimal_directed;
use hopfcert_interval::{f64_decimal, MpCInterval, RealScalar};
use hopfcert_model::{Component, Model};

/// What to certify besides the critical set.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Options {
    /// Certify every interval to this many significant digits (MPFR).
    pub digits: Option<u32>,
    /// Certify the crossing direction at each point.
    pub crossing: bool,
}

/// The certified result for one component.
#[derive(Clone, Debug)]
pub struct ComponentRun {
    pub component: String,
    pub multiplicity: usize,
    pub set: CriticalSet,
    /// One claim per critical point, in order of β.
    pub points: Vec<CriticalPointClaim>,
    pub completeness: CompletenessClaim,
    /// Points whose crossing (or digits) could not be certified, with the reason.
    pub problems: Vec<(usize, String)>,
    /// The root counts behind the crossing cross-checks.
    pub root_claims: Vec<hopfcert_certificate::roots::RootCountClaim>,
}

/// How many of the first critical points get the root-count cross-check of their crossing.
pub const CROSSCHECK_POINTS: usize = 3;

/// The critical points' decimal boxes as doubles (for numbering, α̂, summaries).
pub fn box_f64(c: &CriticalPointClaim) -> Option<Box2<Interval>> {
    let a = hopfcert_certificate::parse_dec::<Interval>(&c.alpha, 53).ok()?;
    let b = hopfcert_certificate::parse_dec::<Interval>(&c.beta, 53).ok()?;
    Some(Box2 { alpha: a, beta: b })
}

fn crossing_record<R: hopfcert_interval::RigorousReal>(
    p: &CharFn,
    bx: &Box2<R>,
    m: usize,
    sig: Option<u32>,
) -> Result<CrossingRecord, CrossingError> {
    // dispatch on the real type through its complex rectangle
    let c = crossing_generic(p, bx, m)?;
    Ok(CrossingRecord {
        re_dlambda_dalpha: dec_pair(&c.0, sig),
        sign: c.1,
        crossing_number: c.2,
        multiplicity: m,
        root_count_check: None,
    })
}

/// Why the crossing record of a double-precision claim was not written.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RecordError {
    #[error("unreadable box")]
    UnreadableBox,
    #[error(transparent)]
    Crossing(#[from] CrossingError),
}

/// The crossing record of a double-precision claim, evaluated on the box exactly as `verify`
/// reads it: with the fast axis evaluation, widened by 10⁻⁹ |dλ/dα| (so the generic
/// evaluation of `verify` fits inside), else with the generic evaluation.
fn crossing_record_f64(
    p: &CharFn,
    fast: Option<&super::axis::FastAxis>,
    claim: &CriticalPointClaim,
    m: usize,
) -> Result<CrossingRecord, RecordError> {
    let bx = box_f64(claim).ok_or(RecordError::UnreadableBox)?;
    if let Some((re, im)) = fast.and_then(|f| super::crossing::dlambda_dalpha_fast(f, &bx)) {
        // widen by 10⁻⁹ |dλ/dα| so the generic evaluation of `verify` fits inside
        let w = 1e-9 * (re.mag() + im.mag()) + 1e-300;
        let wide = Interval::from_f64_bounds(re.inf() - w, re.sup() + w, 53);
        if let Some(sign) = RealScalar::sign(&wide) {
            return Ok(CrossingRecord {
                re_dlambda_dalpha: dec_pair_f64(wide),
                sign,
                crossing_number: -(sign as i64) * m as i64,
                multiplicity: m,
                root_count_check: None,
            });
        }
    }
    let c = crossing_generic(p, &bx, m)?;
    Ok(CrossingRecord {
        re_dlambda_dalpha: dec_pair_f64(c.0),
        sign: c.1,
        crossing_number: c.2,
        multiplicity: m,
        root_count_check: None,
    })
}

fn crossing_generic<R: hopfcert_interval::RigorousReal>(
    p: &CharFn,
    bx: &Box2<R>,
    m: usize,
) -> Result<(R, i8, i64), super::crossing::CrossingError> {
    let c = crossing::<hopfcert_interval::CRect<R>>(p, bx, m)?;
    Ok((c.re_dlambda_dalpha, c.sign, c.crossing_number))
}

/// Certifies the critical set of `comp` in `range` and writes the claims. Fails only if the
/// critical set itself cannot be certified; crossing or digits failures go to `problems`.
pub fn certify_component(
    model: &Model,
    comp: &Component,
    range: Range,
    opts: &Options,
) -> Result<ComponentRun, CriticalError> {
    let p = model.charfn(comp);
    super::budget::set_stage(format!("critical set of {}", comp.name));
    let set = critical_set(&p, range)?;
    super::budget::set_stage(format!(
        "crossings at the {} critical points of {}",
        set.points.len(),
        comp.name
    ));
    let fast = super::axis::split_affine(&p).map(|s| super::axis::FastAxis::new(&s));
    let m = comp.multiplicity;
    let name = comp.name.clone();
    let results: Vec<(CriticalPointClaim, Option<String>)> = set
        .points
        .par_iter()
        .map(|pt| point_claim(&p, fast.as_ref(), pt, &name, m, opts))
        .collect();
    let mut points = Vec::with_capacity(results.len());
    let mut problems = Vec::new();
    for (c, pr) in results {
        if let Some(pr) = pr {
            problems.push((c.n, pr));
        }
        points.push(c);
    }
    let root_claims = if opts.crossing {
        crosscheck(&p, &set, &name, m, &mut points, &mut problems)
    } else {
        Vec::new()
    };
    let completeness = completeness_claim(&set, &name);
    Ok(ComponentRun {
        component: name,
        multiplicity: m,
        set,
        points,
        completeness,
        problems,
        root_claims,
    })
}

/// The claim of one critical point: its double box, or with `--digits D` the polished MPFR box
/// (the double box when it already certifies D digits); its crossing record when asked. The reason when digits or crossing are not certified.
fn point_claim(
    p: &CharFn,
    fast: Option<&super::axis::FastAxis>,
    pt: &super::critical::CriticalPoint,
    name: &str,
    m: usize,
    opts: &Options,
) -> (CriticalPointClaim, Option<String>) {
    let mut problem = None;
    let mut claim = CriticalPointClaim {
        component: name.to_owned(),
        n: pt.n,
        alpha: dec_pair_f64(pt.bx.alpha),
        beta: dec_pair_f64(pt.bx.beta),
        precision_bits: 53,
        digits: None,
        crossing: None,
    };
    let mut done = false;
    // the double box may already carry the digits asked for (small D): keep it
    let in_double =
        |d: u32| pt.bx.alpha.certified_to_digits(d) && pt.bx.beta.certified_to_digits(d);
    if let Some(d) = opts.digits.filter(|d| in_double(*d)) {
        claim.digits = Some(d);
    } else if let Some(d) = opts.digits {
        match polish::<MpCInterval>(p, &pt.bx, d) {
            Ok(rec) => {
                let sig = Some(super::refine::written_digits(d));
                let bx = rec.bx;
                claim.alpha = rec.alpha;
                claim.beta = rec.beta;
                claim.precision_bits = precision_for_digits(d);
                claim.digits = Some(d);
                if opts.crossing {
                    match crossing_record(p, &bx, m, sig) {
                        Ok(c) => claim.crossing = Some(c),
                        Err(e) => problem = Some(e.to_string()),
                    }
                }
                done = true;
            }
            Err(e) => problem = Some(digits_problem(p, d, &e.to_string())),
        }
    }
    if !done && opts.crossing {
        match crossing_record_f64(p, fast, &claim, m) {
            Ok(c) => claim.crossing = Some(c),
            Err(e) => problem = problem.or(Some(e.to_string())),
        }
    }
    (claim, problem)
}

/// The root-count cross-check of the first [`CROSSCHECK_POINTS`] crossings: recorded in each
/// point's crossing when the counts agree with it (their claims returned), else a problem.
fn crosscheck(
    p: &CharFn,
    set: &CriticalSet,
    name: &str,
    m: usize,
    points: &mut [CriticalPointClaim],
    problems: &mut Vec<(usize, String)>,
) -> Vec<hopfcert_certificate::roots::RootCountClaim> {
    let checks: Vec<_> = set
        .points
        .par_iter()
        .take(CROSSCHECK_POINTS)
        .map(|pt| {
            let dl = super::crossing::dlambda_dalpha::<hopfcert_interval::CInterval>(p, &pt.bx)?;
            super::crossing::root_count_crosscheck(p, &pt.bx, (dl.0.mid(), dl.1.mid()), name)
        })
        .collect();
    let mut root_claims = Vec::new();
    for (i, r) in checks.into_iter().enumerate() {
        let c = &mut points[i];
        match (r, c.crossing.as_mut()) {
            (Ok((check, claims)), Some(x)) => {
                let t = (check.t_minus as i64 - check.t_plus as i64) * m as i64;
                if t != x.crossing_number {
                    problems.push((
                        c.n,
                        format!(
                            "root counts give t₋ − t₊ = {t}, the crossing sign gives {}",
                            x.crossing_number
                        ),
                    ));
                } else {
                    x.root_count_check = Some(check);
                    root_claims.extend(claims);
                }
            }
            (Err(e), _) => problems.push((c.n, format!("root-count cross-check: {e}"))),
            (Ok(_), None) => {}
        }
    }
    root_claims
}

/// The certificate's record of one cover piece and its proof (a critical point by its 1-based
/// index in the list the cover was made for).
pub fn piece_record(pc: &super::critical::CoverPiece) -> Piece {
    Piece {
        lo: f64_decimal(pc.lo),
        hi: f64_decimal(pc.hi),
        proof: match &pc.proof {
            Proof::GNonzero => PieceProof::GNonzero,
            Proof::AlphaNegative => PieceProof::AlphaNegative,
            Proof::MonotoneFromZero => PieceProof::MonotoneFromZero,
            Proof::MonotoneNoSignChange => PieceProof::MonotoneNoSignChange,
            Proof::RZero(k) => PieceProof::RZero { k: *k },
            Proof::Critical(i) => PieceProof::CriticalPoint { n: i + 1 },
            Proof::NegativeAlphaZero(bx) => PieceProof::NegativeAlphaZero {
                alpha: dec_pair_f64(bx.alpha),
                beta: dec_pair_f64(bx.beta),
            },
        },
    }
}

/// The completeness claim of the set: every piece of its cover with the proof's record.
fn completeness_claim(set: &CriticalSet, name: &str) -> CompletenessClaim {
    let pieces = set.pieces.iter().map(piece_record).collect();
    CompletenessClaim {
        component: name.to_owned(),
        beta_max: f64_decimal_directed(set.complete_up_to, rug::float::Round::Down),
        count: set.points.len(),
        pieces,
    }
}

/// The `--digits d` failure message, naming the coefficients' own width when it is the limit
/// (an irrational μ_j is an enclosure, see `hopfcert_groups::decompose::MU_BITS`).
fn digits_problem(p: &CharFn, d: u32, e: &str) -> String {
    let widest = p
        .terms
        .iter()
        .flat_map(|t| t.coeff.iter())
        .filter(|c| c.lo != c.hi)
        .map(|c| {
            let w = rug::Float::with_val(64, rug::Rational::from(&c.hi - &c.lo));
            let m = rug::Float::with_val(64, c.lo.clone().abs().max(c.hi.clone().abs()));
            (w / m).to_f64()
        })
        .fold(0f64, f64::max);
    if widest > 0.0 {
        let reach = (-widest.log10()).floor() as i64 - 2;
        if i64::from(d) > reach {
            return format!(
                "--digits {d}: precision is the limit: a coefficient of P is itself an enclosure \
                 of relative width {widest:.1e} (an irrational coupling eigenvalue μ_j), so about \
                 {reach} digits are reachable ({e})"
            );
        }
    }
    format!("--digits {d}: {e}")
}
