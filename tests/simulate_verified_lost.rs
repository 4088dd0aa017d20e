//! A verified run that cannot be continued keeps what it enclosed: `enclose_partial` returns the
//! outputs up to the last enclosed step (each still containing the exact solution) and a message
//! naming the options that help; `enclose` turns the same run into an error.

use hopfcert::simulate::verified::{enclose, enclose_partial, VerifiedOptions};
use hopfcert::simulate::{Dde, History, Konst, SimError};

/// x' = x (a = −1, α = 0 in x' = −a x − α ∫_0^1 x(t − s) ds), x ≡ 1 on [−1, 0]: x(t) = e^t
/// exactly, which overflows the doubles near t = 709.8, so the enclosure is lost there.
fn growth() -> Dde {
    Dde::linear_distributed(Konst::exact(-1.0), Konst::exact(0.0), 1.0).unwrap()
}

fn opts() -> VerifiedOptions {
    VerifiedOptions {
        order: 8,
        max_order: 8,
        step: 0.5,
        pool: 8,
        normalize: true,
    }
}

#[test]
fn lost_enclosure_keeps_the_enclosed_part_and_names_the_knobs() {
    let hist = History::constant(vec![1.0]);
    let mut calls = 0usize;
    let mut last = 0.0;
    let run = enclose_partial(&growth(), &hist, 800.0, 10.0, &opts(), &mut |t| {
        assert!(t > last, "progress must advance");
        last = t;
        calls += 1;
    })
    .unwrap();
    let why = run.lost.as_deref().expect("e^t overflows before t = 800");
    assert!(why.contains("--symbols") && why.contains("--step"), "{why}");
    assert!(why.contains("up to t ="), "{why}");
    assert_eq!(calls, run.steps, "one progress call per enclosed step");
    // the run reached far (the overflow is near t = 709.8) and stopped before t_end
    let t_last = *run.t.last().unwrap();
    assert!(
        (600.0..=710.0).contains(&t_last),
        "last output at t = {t_last}"
    );
    assert!(run.t.len() >= 61);
    for (t, row) in run.t.iter().zip(&run.bounds) {
        let (lo, hi) = row[0];
        assert!(lo.is_finite() && hi.is_finite());
        let x = t.exp();
        // e^t in doubles is within a few ulps of the exact value
        assert!(
            lo <= x * (1.0 + 1e-15) && x * (1.0 - 1e-15) <= hi,
            "t = {t}: e^t = {x} not in [{lo}, {hi}]"
        );
    }
}

#[test]
fn enclose_reports_the_same_loss_as_an_error() {
    let hist = History::constant(vec![1.0]);
    match enclose(&growth(), &hist, 800.0, 10.0, &opts()) {
        Err(SimError::EnclosureLost(m)) => assert!(m.contains("--symbols"), "{m}"),
        other => panic!("expected a lost enclosure, got {other:?}"),
    }
    // a horizon before the overflow is enclosed to the end
    let run = enclose(&growth(), &hist, 50.0, 10.0, &opts()).unwrap();
    assert!(run.lost.is_none());
    assert_eq!(run.t.last(), Some(&50.0));
}
