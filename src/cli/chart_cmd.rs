//! `hopfcert chart` (certified stability charts): parse, call the workflow, write and print.

use super::*;
use hopfcert::model::number::parse_exact;
use hopfcert::spectrum::chart::{ChartOptions, ChartSpec};
use hopfcert::workflow::chart::{chart_csv, chart_stability, parse_axis};

/// Runs `chart`; exit code 0 when the chart is written (boundary cells claim nothing, so the
/// certificate verifies with them), 2 on bad input.
pub fn run(args: ChartArgs) -> i32 {
    let model = match hopfcert::model::load_or_default(args.model.as_deref()) {
        Ok(m) => m,
        Err(e) => return bad_input(e),
    };
    if args.what != "stability" {
        return bad_input(format!(
            "--what {}: only `stability` is implemented (first-hopf and double-hopf are not yet)",
            args.what
        ));
    }
    let spec = match spec_of(&args) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let opts = ChartOptions {
        max_depth: args.depth,
        ..ChartOptions::default()
    };
    let out = match chart_stability(&model, &spec, &opts) {
        Ok(o) => o,
        Err(e) => return workflow_error(e),
    };
    let Some(claim) = out.claim() else {
        return bad_input("internal: no chart claim");
    };
    if let Some(path) = &args.csv {
        if let Err(e) = std::fs::write(path, chart_csv(claim)) {
            return bad_input(format!("cannot write {}: {e}", path.display()));
        }
    }
    if let Some(path) = &args.plot {
        if let Err(e) = chart_plot::plot_chart(path, &model.name, claim) {
            return bad_input(format!("cannot plot to {}: {e}", path.display()));
        }
    }
    if let Err(code) = super::certify::emit(&out.certificate, args.output.as_deref(), false) {
        return code;
    }
    eprintln!(
        "chart {} × {}: {} cells counted, {} boundary ({:.2} s)",
        claim.x.name, claim.y.name, out.counted, out.boundary, out.seconds
    );
    EXIT_OK
}

fn spec_of(args: &ChartArgs) -> Result<ChartSpec, i32> {
    let x = parse_axis(&args.x, "--x").map_err(workflow_error)?;
    let y = parse_axis(&args.y, "--y").map_err(workflow_error)?;
    let alpha = match &args.alpha {
        Some(a) => Some(parse_exact(a).map_err(|e| bad_input(format!("--alpha: {e}")))?),
        None => None,
    };
    let components = match args.component.as_str() {
        "all" => Vec::new(),
        c => vec![c.to_owned()],
    };
    Ok(ChartSpec {
        x,
        y,
        alpha,
        components,
    })
}
