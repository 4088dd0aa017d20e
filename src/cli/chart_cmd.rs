//! `hopfcert chart` (certified stability charts) and `chart merge` (joining shards): parse,
//! call the workflow, write and print.

use super::*;
use hopfcert::certificate::chart::{ChartShard, ChartWhat};
use hopfcert::model::number::parse_exact;
use hopfcert::spectrum::chart::{ChartOptions, ChartSpec};
use hopfcert::workflow::chart::{chart_csv, chart_stability, merge_shards, parse_axis};

/// Runs `chart`; exit code 0 when the chart is written (boundary cells claim nothing, so the
/// certificate verifies with them), 2 on bad input.
pub fn run(args: ChartArgs) -> i32 {
    if let Some(ChartSub::Merge(m)) = args.sub {
        return merge(m);
    }
    let model = match hopfcert::model::load_or_default(args.model.as_deref()) {
        Ok(m) => m,
        Err(e) => return model_error(e),
    };
    let what = match args.what.as_str() {
        "stability" => ChartWhat::Stability,
        "first-hopf" => ChartWhat::FirstHopf,
        "surfaces" => ChartWhat::Surfaces,
        "double-hopf" => ChartWhat::DoubleHopf,
        other => {
            return bad_input(format!(
                "--what {other}: `stability`, `first-hopf`, `surfaces` or `double-hopf`"
            ))
        }
    };
    let spec = match spec_of(&args) {
        Ok(s) => s,
        Err(code) => return code,
    };
    for p in &args.plot {
        if hopfcert::simulate::plot::Format::of(p).is_none() {
            return bad_input(format!("--plot {}: use a .svg or .png file", p.display()));
        }
    }
    let shard = match args.shard.as_deref().map(parse_shard).transpose() {
        Ok(s) => s,
        Err(e) => return bad_input(e),
    };
    let opts = ChartOptions {
        max_depth: args.depth,
        shard,
        what,
        n_max: args.n_max,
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
    for path in &args.plot {
        if let Err(e) = chart_plot::plot_chart(path, &model.name, claim) {
            return bad_input(format!("cannot plot: {e}"));
        }
    }
    let command = canonical_command(&args);
    if let Err(code) =
        super::certify::emit_as(&out.certificate, args.output.as_deref(), false, command)
    {
        return code;
    }
    if claim.what == ChartWhat::DoubleHopf {
        eprintln!(
            "chart {} × {}: {} double-Hopf boxes ({:.2} s)",
            claim.x.name,
            claim.y.name,
            claim.double_hopf.len(),
            out.seconds
        );
    } else {
        eprintln!(
            "chart {} × {}: {} cells counted, {} boundary ({:.2} s)",
            claim.x.name, claim.y.name, out.counted, out.boundary, out.seconds
        );
    }
    EXIT_OK
}

/// The command recorded in the certificate: what the chart is of, without where its outputs go
/// and without `--shard` (so the shards of a run, and their merge, record the unsharded run's).
fn canonical_command(args: &ChartArgs) -> Vec<String> {
    let mut c = vec!["chart".to_string()];
    c.extend(args.model.iter().map(|m| m.display().to_string()));
    for (flag, v) in [("--x", &args.x), ("--y", &args.y), ("--alpha", &args.alpha)] {
        if let Some(v) = v {
            c.extend([flag.to_string(), v.clone()]);
        }
    }
    c.extend(["--component".into(), args.component.clone()]);
    c.extend(["--what".into(), args.what.clone()]);
    if matches!(args.what.as_str(), "surfaces" | "double-hopf") {
        c.extend(["--n-max".into(), args.n_max.to_string()]);
    }
    c.extend(["--depth".into(), args.depth.to_string()]);
    c
}

/// `I/N` with 1 ≤ I ≤ N.
fn parse_shard(text: &str) -> Result<ChartShard, String> {
    let bad = || format!("--shard {text:?}: expected I/N with 1 ≤ I ≤ N");
    let (i, n) = text.split_once('/').ok_or_else(bad)?;
    let s = ChartShard {
        index: i.trim().parse().map_err(|_| bad())?,
        count: n.trim().parse().map_err(|_| bad())?,
    };
    s.is_valid().then_some(s).ok_or_else(bad)
}

/// `chart merge`: read, verify and join the shards; write the joined certificate as is.
fn merge(m: ChartMergeArgs) -> i32 {
    let mut shards = Vec::new();
    for path in &m.shards {
        let text = match std::fs::read_to_string(path) {
            Ok(t) => t,
            Err(e) => return bad_input(format!("cannot read {}: {e}", path.display())),
        };
        match hopfcert::verify::parse_certificate(&text) {
            Ok(c) => shards.push(c),
            Err(e) => return bad_input(format!("{}: {e}", path.display())),
        }
    }
    let merged = match merge_shards(&shards) {
        Ok(c) => c,
        Err(e) => return workflow_error(e),
    };
    let command = merged.provenance.command.clone();
    if let Err(code) = super::certify::emit_as(&merged, Some(&m.output), false, command) {
        return code;
    }
    eprintln!("chart merge: {} shards joined", shards.len());
    EXIT_OK
}

fn spec_of(args: &ChartArgs) -> Result<ChartSpec, i32> {
    let axis = |a: &Option<String>, flag: &str| {
        let text = a
            .as_deref()
            .ok_or_else(|| bad_input(format!("{flag} is required")))?;
        parse_axis(text, flag).map_err(workflow_error)
    };
    let x = axis(&args.x, "--x")?;
    let y = axis(&args.y, "--y")?;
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
