//! Benchmark: a certified 50 × 50 stability chart of the UAV model (embedded default) in the
//! (a, α) plane, a ∈ [0, 2], α ∈ [0, 12], quadtree depth 2 (issue 11).
//!
//! Anchor (issue 11): a non-rigorous pointwise chart with numpy takes 0.25–0.5 ms per grid point
//! on this machine. Prints the wall time, grid cells per second, the time per grid cell and its
//! ratio to both ends of the anchor (below 1: proofs over whole cells are faster than sampling
//! their centres), the leaves counted and left as boundary, and the time `verify` takes to
//! re-check the certificate. Run with `cargo bench --bench chart`.

use std::time::Instant;

use hopfcert::spectrum::chart::{ChartOptions, ChartSpec};
use hopfcert::workflow::chart::{chart_stability, parse_axis};

const NUMPY_MS_PER_POINT: [f64; 2] = [0.25, 0.5];

fn main() {
    let model = hopfcert::model::default_model();
    let spec = ChartSpec {
        x: parse_axis("a=0:2:50", "--x").expect("axis"),
        y: parse_axis("alpha=0:12:50", "--y").expect("axis"),
        alpha: None,
        components: Vec::new(),
    };
    let opts = ChartOptions {
        max_depth: 2,
        ..ChartOptions::default()
    };
    let grid = 50.0 * 50.0;
    let mut times = Vec::new();
    let mut last = None;
    for _ in 0..3 {
        let t = Instant::now();
        let out = chart_stability(&model, &spec, &opts).expect("chart");
        times.push(t.elapsed().as_secs_f64());
        last = Some(out);
    }
    times.sort_by(|a, b| a.total_cmp(b));
    let wall = times[times.len() / 2];
    let out = last.expect("one run");
    let t = Instant::now();
    let report = hopfcert::verify::verify_certificate(&out.certificate);
    let verify_s = t.elapsed().as_secs_f64();
    assert!(report.ok(), "the chart certificate does not verify");
    let per_cell_ms = wall * 1e3 / grid;
    println!(
        "chart UAV (a, alpha) 50x50 depth 2: median {wall:.3} s over {} runs, {:.0} grid cells/s, \
         {per_cell_ms:.4} ms per grid cell; {} leaves counted, {} boundary",
        times.len(),
        grid / wall,
        out.counted,
        out.boundary
    );
    println!(
        "ratio to numpy pointwise sampling (0.25–0.5 ms per point, issue 11): {:.3}–{:.3}",
        per_cell_ms / NUMPY_MS_PER_POINT[1],
        per_cell_ms / NUMPY_MS_PER_POINT[0]
    );
    println!(
        "verify re-checks the chart in {verify_s:.3} s ({:.2}× the search)",
        verify_s / wall
    );
}
