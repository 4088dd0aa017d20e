//! Command-line front end: parses arguments and prints; every capability is a library call.
//!
//! Each command family has its own file; this file only declares the argument grammar of the
//! contract (`../shared/docs/contract.md` §1) and dispatches. Exit codes: 0 success, 1 a claim
//! could not be certified or failed verification, 2 bad input.

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

pub mod certify;
pub mod chart_cmd;
pub mod chart_plot;
pub mod compare_cmd;
pub mod degree;
pub mod group;
pub mod lyapunov_cmd;
pub mod model_cmd;
pub mod progress;
pub mod report_cmd;
pub mod roots_cmd;
pub mod simulate;
pub mod tail_cmd;
pub mod verify_cmd;

/// Exit code: success.
pub const EXIT_OK: i32 = 0;
/// Exit code: a claim could not be certified, or failed verification.
pub const EXIT_NOT_CERTIFIED: i32 = 1;
/// Exit code: bad input.
pub const EXIT_BAD_INPUT: i32 = 2;

#[derive(Parser, Debug)]
#[command(
    name = "hopfcert",
    version,
    about = "Certified symmetric Hopf bifurcation in delay-differential multi-agent systems"
)]
pub struct Cli {
    /// Print nothing on standard output except machine output asked for (`--json`, `-o -`);
    /// errors still go to standard error, the exit code says the result; no progress bars.
    #[arg(short, long, global = true)]
    pub quiet: bool,
    /// Time budget of the searches in seconds (critical-set covers, contour walks): past it a
    /// search stops with "not certified: budget exhausted" and where it stopped; 0 = none.
    #[arg(long, global = true, value_name = "SECONDS", default_value_t = 600.0)]
    pub max_time: f64,
    #[command(subcommand)]
    pub command: Command,
}

/// `true` once `-q/--quiet` was given.
static QUIET: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Whether `-q/--quiet` is in force (progress bars check it).
pub fn quiet() -> bool {
    QUIET.load(std::sync::atomic::Ordering::Relaxed)
}

/// Whether the command line asks for machine output on standard output (`--json`, or an
/// output file `-`).
fn machine_stdout(args: &[String]) -> bool {
    args.iter().enumerate().any(|(i, a)| {
        a == "--json"
            || a == "-o-"
            || a == "--output=-"
            || a == "-o=-"
            || ((a == "-o" || a == "--output") && args.get(i + 1).is_some_and(|x| x == "-"))
    })
}

/// With `-q`, standard output goes to /dev/null unless machine output was asked for there.
fn apply_quiet(quiet: bool) {
    QUIET.store(quiet, std::sync::atomic::Ordering::Relaxed);
    let args: Vec<String> = std::env::args().collect();
    if !quiet || machine_stdout(&args) {
        return;
    }
    #[cfg(unix)]
    if let Ok(null) = std::fs::OpenOptions::new().write(true).open("/dev/null") {
        use std::os::fd::AsRawFd;
        // SAFETY: dup2 onto fd 1 before anything is written; `null` stays open until then
        // and fd 1 keeps its own reference afterwards.
        unsafe {
            libc::dup2(null.as_raw_fd(), 1);
        }
    }
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Inspect a model file (or the embedded default model).
    #[command(subcommand)]
    Model(ModelCommand),
    /// Certify spectral claims about a model.
    #[command(subcommand)]
    Certify(CertifyCommand),
    /// Re-check every claim of one or more certificates from their recorded data.
    Verify(VerifyArgs),
    /// Finite group theory: subgroups, characters.
    #[command(subcommand)]
    Group(GroupCommand),
    /// Basic and twisted equivariant degrees.
    #[command(subcommand)]
    Degree(DegreeCommand),
    /// Compare named constants (JSON or CSV) with a certificate's enclosures (regression CI).
    Compare(CompareArgs),
    /// A certified chart over a parameter plane: every cell's unstable root count, proven on the
    /// whole cell, or "boundary".
    Chart(ChartArgs),
    /// The tables a paper quotes (Markdown, LaTeX or HTML) from a verified certificate.
    Report(ReportArgs),
    /// Integrate the model's delay system.
    Simulate(SimulateArgs),
    /// Numerical experiments built on `simulate` (floating point, not certified).
    #[command(subcommand)]
    Experiment(ExperimentCommand),
}

#[derive(Subcommand, Debug)]
pub enum ExperimentCommand {
    /// Which oscillation pattern of a component a solution settles on under symmetry-breaking noise.
    Branches(BranchesArgs),
    /// The K largest Lyapunov exponents from the variational (tangent) delay equation along
    /// the orbit, with 95 % confidence from block averages.
    Lyapunov(LyapunovArgs),
}

#[derive(Args, Debug)]
pub struct LyapunovArgs {
    /// Model file (TOML); the embedded UAV octahedron when left out.
    pub model: Option<PathBuf>,
    /// Coupling strength α (exact decimal or rational).
    #[arg(long)]
    pub alpha: String,
    /// End of the run [0, T].
    #[arg(long, value_parser = simulate::number_arg)]
    pub t_end: f64,
    /// Number K of exponents (largest first).
    #[arg(long, default_value_t = 1)]
    pub exponents: usize,
    /// Growth before this time is discarded (transient; default t-end/10).
    #[arg(long, value_parser = simulate::number_arg)]
    pub t_from: Option<f64>,
    /// Fixed Taylor step (default min(0.5/L, shortest delay/16)); at most half the shortest delay.
    #[arg(long, value_parser = simulate::number_arg)]
    pub step: Option<f64>,
    /// Degree of the Taylor steps, 1..=40.
    #[arg(long, default_value_t = 12)]
    pub order: usize,
    /// Time between QR re-orthonormalisations of the tangent histories (default min(τmax, 20)).
    #[arg(long, value_parser = simulate::number_arg)]
    pub renorm: Option<f64>,
    /// Number of blocks of the confidence interval (mean ± t·s/√blocks).
    #[arg(long, default_value_t = 10)]
    pub blocks: usize,
    /// Seed of the random initial tangent histories.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// The orbit's history, as for `simulate` (const:…, fn:…; default: the model's [history]
    /// x, else const:0).
    #[arg(long, allow_hyphen_values = true)]
    pub history: Option<String>,
    /// Perturbations of the history, as for `simulate` (noise:, dir:, wave:, pattern:; joined
    /// by `+`).
    #[arg(long)]
    pub perturb: Option<String>,
    /// Cap on the number of steps (default 10^7).
    #[arg(long)]
    pub max_steps: Option<u64>,
    /// Print the exponents and blocks as JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct BranchesArgs {
    /// Model file (TOML); the embedded UAV octahedron when left out.
    pub model: Option<PathBuf>,
    /// The isotypic component whose branch patterns are started (V0, V1, …).
    #[arg(long)]
    pub component: String,
    /// Coupling strength (default α₀·1.03 with α₀ of the component's first critical point by β,
    /// certified by the spectral core; the embedded model's V2: 6.2, about 3% above critical).
    #[arg(long)]
    pub alpha: Option<String>,
    /// β₀ of the component's first critical point (period reference 2π/β₀; default: the
    /// midpoint of its certified β box).
    #[arg(long)]
    pub beta: Option<String>,
    /// Uniform symmetry-breaking noise per agent (0: exactly symmetric starts).
    #[arg(long, default_value = "1e-4")]
    pub noise: String,
    /// Number of noise seeds per start pattern.
    #[arg(long, default_value_t = 3)]
    pub seeds: u64,
    /// Size of the initial kick along each pattern.
    #[arg(long, default_value = "0.01")]
    pub kick: String,
    /// Length of each run (default: max(1000, 30 windows)).
    #[arg(long)]
    pub t_end: Option<String>,
    /// Length of the measurement windows (default: 10 periods 2π/β₀, at most t_end/3). The
    /// verdict reads the last three windows.
    #[arg(long)]
    pub window: Option<String>,
    /// NAME=A1@P1,...,An@Pn (amplitude @ phase in degrees), repeatable; default: the degree
    /// stage's patterns of the component (one per maximal orbit type at fold 1).
    #[arg(long = "pattern")]
    pub patterns: Vec<String>,
    /// Print the runs and verdicts as JSON.
    #[arg(long)]
    pub json: bool,
    /// Draw every run to FILE (.svg or .png): one panel of x_i(t) per run, a row per start
    /// pattern, its verdict above it.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Plot only t ≥ T (default: the last three windows, which the verdict reads).
    #[arg(long, requires = "plot")]
    pub t_from: Option<String>,
}

#[derive(Subcommand, Debug)]
pub enum ModelCommand {
    /// Show the model: kind, parameters and isotypic components.
    Show(ModelShowArgs),
}

#[derive(Args, Debug)]
pub struct ModelShowArgs {
    /// Model file (TOML); the embedded UAV octahedron when left out.
    pub model: Option<PathBuf>,
    /// Print JSON on standard output.
    #[arg(long)]
    pub json: bool,
}

#[derive(Subcommand, Debug)]
pub enum CertifyCommand {
    /// Critical points (α, β) of a component, with completeness of the list.
    Critical(CriticalArgs),
    /// Critical points with crossing directions and crossing numbers.
    Crossing(CriticalArgs),
    /// Stability of the consensus below the first critical α.
    Stability(StabilityArgs),
    /// Rigorous count of characteristic roots in a rectangle.
    Roots(RootsArgs),
    /// Every certification available on the model, in one certificate.
    All(AllArgs),
    /// Every critical α up to --alpha-max ordered by α, and the certified number of unstable
    /// roots on each α-window between them.
    Global(GlobalArgs),
    /// Every critical point beyond a frequency bound (periodic tail), with the head below it.
    Tail(TailArgs),
}

#[derive(Args, Debug)]
pub struct CompareArgs {
    /// The certificate (`-` for standard input).
    pub certificate: PathBuf,
    /// Constants: JSON `{"constants": [{"component", "n", "quantity", "value"}]}` or CSV with the
    /// header `component,n,quantity,value`; quantity is alpha, beta or re_dlambda_dalpha.
    #[arg(long)]
    pub constants: PathBuf,
    /// Compare to D significant digits instead of the digits each constant carries.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=2000))]
    pub digits: Option<u32>,
    /// Print the comparison as JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct ReportArgs {
    /// The certificate (`-` for standard input); it is verified first.
    pub certificate: PathBuf,
    /// Output format: md (Markdown), latex (a standalone LaTeX document), html (a page) or
    /// text (plain, for a terminal).
    #[arg(long, default_value = "md", value_parser = ["md", "latex", "html", "text"])]
    pub format: String,
    /// Write the report to FILE instead of standard output.
    #[arg(short = 'o', long = "output")]
    pub output: Option<PathBuf>,
    /// Report a certificate that fails verification (marked NOT VERIFIED) instead of refusing.
    #[arg(long)]
    pub unverified: bool,
    /// At most N rows per long table (critical points, root counts, tail roots); 0 lists all.
    #[arg(long, default_value_t = 40)]
    pub max_rows: usize,
}

#[derive(Args, Debug)]
pub struct GlobalArgs {
    /// Model file (TOML); the embedded UAV octahedron when left out.
    pub model: Option<PathBuf>,
    /// Upper end of the α range (exact decimal or rational); default: 1.25 × the largest α among
    /// the first 4 critical points of every component.
    #[arg(long)]
    pub alpha_max: Option<String>,
    /// Write the certificate to FILE.
    #[arg(short = 'o', long = "output")]
    pub output: Option<PathBuf>,
    /// Print the certificate JSON on standard output instead of the text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct TailArgs {
    /// Model file (TOML); the embedded UAV octahedron when left out.
    pub model: Option<PathBuf>,
    /// The isotypic component, as `model show` names it (V0, V1, …).
    #[arg(long)]
    pub component: String,
    /// Write the JSON certificate to FILE (`-` for standard output).
    #[arg(short = 'o', long = "output")]
    pub output: Option<PathBuf>,
    /// Print the JSON document on standard output instead of the text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct CriticalArgs {
    /// Model file (TOML); the embedded UAV octahedron when left out.
    pub model: Option<PathBuf>,
    /// The isotypic component, as `model show` names it (V0, V1, …).
    #[arg(long)]
    pub component: String,
    /// The first N critical points by increasing β.
    #[arg(long, conflicts_with = "beta_max")]
    pub count: Option<usize>,
    /// Every critical point with β ≤ B.
    #[arg(long)]
    pub beta_max: Option<String>,
    /// Certify every interval to at least D significant digits.
    #[arg(long)]
    pub digits: Option<u32>,
    /// Write the JSON certificate to FILE (`-` for standard output).
    #[arg(short = 'o', long = "output")]
    pub output: Option<PathBuf>,
    /// Print the JSON document on standard output instead of the text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct StabilityArgs {
    /// Model file (TOML); the embedded UAV octahedron when left out.
    pub model: Option<PathBuf>,
    /// Write the JSON certificate to FILE (`-` for standard output).
    #[arg(short = 'o', long = "output")]
    pub output: Option<PathBuf>,
    /// Print the JSON document on standard output instead of the text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct RootsArgs {
    /// Model file (TOML); the embedded UAV octahedron when left out.
    pub model: Option<PathBuf>,
    /// The isotypic component, as `model show` names it (V0, V1, …).
    #[arg(long)]
    pub component: String,
    /// The parameter α (exact decimal or rational, e.g. 6 or 1/3).
    #[arg(long)]
    pub alpha: String,
    /// RE_MIN,RE_MAX,IM_MIN,IM_MAX
    #[arg(long, allow_hyphen_values = true)]
    pub rect: String,
    /// Print the JSON document on standard output instead of the text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct AllArgs {
    /// Model file (TOML); the embedded UAV octahedron when left out.
    pub model: Option<PathBuf>,
    /// Add the global layer of `certify global`: every component's proven tail, the stability
    /// windows up to --alpha-max and the verdicts per orbit type over all critical points.
    #[arg(long)]
    pub global: bool,
    /// With --global: the windows' upper end α (exact decimal or rational; implies --global);
    /// default as for `certify global`.
    #[arg(long)]
    pub alpha_max: Option<String>,
    /// Certify every critical point to D significant digits (MPFR; not with --global).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=100000))]
    pub digits: Option<u32>,
    /// Write the certificate to FILE (`-` for standard output; default hopfcert-certificate.json unless --json).
    #[arg(short = 'o', long = "output")]
    pub output: Option<PathBuf>,
    /// Print the certificate JSON on standard output instead of the summary.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct ChartArgs {
    /// `chart merge SHARDS… -o FILE` joins the certificates of a sharded run.
    #[command(subcommand)]
    pub sub: Option<ChartSub>,
    /// Model file (TOML); the embedded UAV octahedron when left out.
    pub model: Option<PathBuf>,
    /// The horizontal axis, NAME=LO:HI:N: `alpha` or a model parameter (delays too), N cells.
    #[arg(long, allow_hyphen_values = true, required = true)]
    pub x: Option<String>,
    /// The vertical axis, NAME=LO:HI:N.
    #[arg(long, allow_hyphen_values = true, required = true)]
    pub y: Option<String>,
    /// Compute share I of N (1 ≤ I ≤ N): the grid cells whose row-major number g has
    /// g mod N = I − 1. `chart merge` joins the N shard certificates.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// The component to count (as `model show` names it), or `all` (the default: the unstable
    /// dimension sums every component with dim × multiplicity).
    #[arg(long, default_value = "all")]
    pub component: String,
    /// What to chart: `stability` (the unstable dimension k), `first-hopf` (α̂ with its
    /// component and n), `surfaces` (α_{n,j} for n ≤ --n-max of one --component) or
    /// `double-hopf` (Krawczyk boxes of the curves where two critical points share α, with
    /// the ratio β₂/β₁).
    #[arg(long, default_value = "stability")]
    pub what: String,
    /// Surfaces and double-hopf: follow the critical points n = 1..N of each component.
    #[arg(long, default_value_t = 3)]
    pub n_max: usize,
    /// Quadtree depth of the refinement of a cell that is not certified at once (double-hopf:
    /// halvings of a grid column).
    #[arg(long, default_value_t = 3)]
    pub depth: u32,
    /// α (exact) when no axis is `alpha` (default 0).
    #[arg(long, allow_hyphen_values = true)]
    pub alpha: Option<String>,
    /// Write the chart certificate to FILE (`-` for standard output).
    #[arg(short = 'o', long = "output")]
    pub output: Option<PathBuf>,
    /// Write the cells as CSV to FILE.
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Draw the chart to FILE (.svg or .png): cells coloured by k (or α̂), boundary cells
    /// hatched grey, the axes named by the parameters, a legend beside the cells; repeat
    /// for several files (`--plot c.svg --plot c.png`).
    #[arg(long)]
    pub plot: Vec<PathBuf>,
}

#[derive(Subcommand, Debug)]
pub enum ChartSub {
    /// Verify shard certificates of one `chart --shard I/N` run and join them into the
    /// certificate the unsharded run writes (the same bytes).
    Merge(ChartMergeArgs),
}

#[derive(Args, Debug)]
pub struct ChartMergeArgs {
    /// The shard certificates (every share 1..N exactly once, in any order).
    #[arg(required = true)]
    pub shards: Vec<PathBuf>,
    /// Write the joined chart certificate to FILE (`-` for standard output).
    #[arg(short = 'o', long = "output", required = true)]
    pub output: PathBuf,
}

#[derive(Args, Debug)]
pub struct VerifyArgs {
    /// Certificate files.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Print the verification report as JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Subcommand, Debug)]
pub enum GroupCommand {
    /// Conjugacy classes of subgroups, normalizers, Weyl groups, table of marks.
    Subgroups(GroupArgs),
    /// The character table, with Frobenius–Schur indicators.
    Characters(GroupArgs),
}

#[derive(Args, Debug)]
pub struct GroupArgs {
    /// Z<n>, D<n>, S<n>, A<n>, Q8, products joined by x, or gens:(1,2,3);(1,2)
    #[arg(long)]
    pub group: String,
    /// Print the result as JSON (contract §3).
    #[arg(long)]
    pub json: bool,
}

#[derive(Subcommand, Debug)]
pub enum DegreeCommand {
    /// The basic degree deg_V in the Burnside ring A(Γ).
    Basic(DegreeArgs),
    /// The twisted basic degree deg_{V_{l,j}} in A₁ᵗ(Γ × S¹).
    Twisted(DegreeArgs),
    /// ω_G at a critical point of a network model, its orbit types and oscillation patterns.
    ///
    /// Certified form: `--component NAME --n N` certifies critical point N (by increasing β) of
    /// the component with its crossing, proves for every mode k ≥ 1 and component i below the
    /// a-priori modulus bound that P_i(α₀, i·k·β₀) ≠ 0 (interval evaluation on the box) or finds
    /// the certified critical point of i whose box meets (α₀, k·β₀) (a resonance), and takes the
    /// crossing numbers t = −sign·m_i from the certified crossings. Exit 1 if a point, crossing
    /// or resonance cannot be certified. Hand form: `--alpha A --crossing NAME:K:T …` with the
    /// crossing numbers given as input. Prints ω_G, the fixed-point-reduced invariant, the orbit
    /// types (maximal ones marked, fixed dimensions) and the oscillation patterns of the maximal
    /// ones; `--json` for all of it (with the resonance proof in the certified form).
    Classify(ClassifyArgs),
}

/// Arguments of `degree classify` (two forms, see the command's help).
#[derive(Args, Debug)]
#[command(group(clap::ArgGroup::new("source").required(true).args(["component", "crossings"])))]
pub struct ClassifyArgs {
    /// Model file with a [network] (the embedded UAV octahedron when left out).
    pub model: Option<PathBuf>,
    /// Certified form: the component of the critical point (e.g. V2).
    #[arg(long, requires = "n", conflicts_with_all = ["alpha", "crossings"])]
    pub component: Option<String>,
    /// Certified form: the index N ≥ 1 of the critical point by increasing β.
    #[arg(long, requires = "component")]
    pub n: Option<usize>,
    /// Hand form: the critical α₀ (decimal, rational, or LO,HI): decides the zero-mode signs P_j(α₀, 0).
    #[arg(long, allow_hyphen_values = true, requires = "crossings")]
    pub alpha: Option<String>,
    /// Hand form: NAME:K:T — crossing number T of component NAME at mode K (repeat for resonances).
    #[arg(long = "crossing", allow_hyphen_values = true, requires = "alpha")]
    pub crossings: Vec<String>,
    /// κ of the fixed-point reduction ⟨(e, −1, e^{iπ/κ})⟩.
    #[arg(long, default_value_t = 1)]
    pub kappa: u32,
    /// Print the classification as JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct DegreeArgs {
    /// The group: Z<n>, D<n>, S<n>, A<n>, Q8, products joined by x (S4xZ2), or gens:(1,2,3);(1,2).
    #[arg(long)]
    pub group: String,
    /// Index of the irreducible character, in the order `group characters` prints.
    #[arg(long)]
    pub irrep: usize,
    /// Fold l ≥ 1 (twisted only).
    #[arg(long, default_value_t = 1)]
    pub fold: u32,
    /// Print the result as JSON (contract §3).
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct SimulateArgs {
    /// Model file (TOML); the embedded UAV octahedron when left out.
    pub model: Option<PathBuf>,
    /// Coupling strength α (exact decimal or rational).
    #[arg(long)]
    pub alpha: String,
    /// End of the integration interval [0, T].
    #[arg(long, value_parser = simulate::number_arg)]
    pub t_end: f64,
    /// Rigorous enclosures (interval Taylor steps); adds x_lo,x_hi columns. Works with every
    /// history and perturbation (wave:/pattern: modes enter as c cos(βt) + d sin(βt) functions).
    #[arg(long)]
    pub verified: bool,
    /// Taylor order K of the verified steps, 1..=40 (default 8; remainder of order K+1).
    #[arg(long = "order", requires = "verified", value_parser = simulate::order_arg)]
    pub order: Option<usize>,
    /// Largest Taylor order K_max of the verified steps, up to 40 (default 16, or --order if
    /// larger): a retarded system's solution gains one order of smoothness per delay, and the
    /// steps' order rises with it from --order to K_max (neutral terms keep it at --order).
    #[arg(long = "max-order", requires = "verified", value_parser = simulate::max_order_arg)]
    pub max_order: Option<usize>,
    /// Bound N on the live noise symbols of the verified affine forms, at least the number of
    /// agents (default 24 per agent); more symbols, less wrapping, slower steps.
    #[arg(long = "symbols", requires = "verified", value_parser = simulate::symbols_arg)]
    pub symbols: Option<usize>,
    /// const:X, const:X1,...,Xn or fn:EXPR (of t, agent i from 0, n, pi; + - * / ^k, sin cos
    /// exp tanh), e.g. fn:0.1*sin(2*t)+0.01*i; default: the model's [history] x, else const:0
    #[arg(long, allow_hyphen_values = true)]
    pub history: Option<String>,
    /// `noise:EPS[:SEED]`, `dir:V1,...,Vn[:EPS]`, `wave:OMEGA:A1@P1,...,An@Pn[:EPS]` (phases in
    /// degrees), `pattern:[COMP/]SEL[:EPS[:BETA]]` (the degree stage's pattern SEL = index, P<k>
    /// or orbit type name of component COMP; UAV V2: standing/twisted/travelling; BETA defaults
    /// to β₀ of COMP's certified first critical point); joined by `+`
    #[arg(long)]
    pub perturb: Option<String>,
    /// Step target (fast: largest h <= H dividing every delay; verified: exactly H).
    #[arg(long, value_parser = simulate::number_arg)]
    pub step: Option<f64>,
    /// Truncation tolerance: variable Taylor order on the grid, step control on the adaptive path.
    #[arg(long, value_parser = simulate::number_arg)]
    pub tol: Option<f64>,
    /// Output spacing (default t-end/1000); the row for t-end is always written.
    #[arg(long, value_parser = simulate::number_arg)]
    pub dt: Option<f64>,
    /// CSV file (standard output when left out).
    #[arg(short = 'o', long = "output")]
    pub output: Option<PathBuf>,
    /// Plot file, .svg or .png (both with axes, ticks, labels and a legend beside the data).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// I,J: make the plot a phase portrait of agent J against agent I (1-based), drawn from
    /// the integrator's dense output on a fine grid (a verified run: the output rows).
    #[arg(long)]
    pub phase: Option<String>,
    /// Plot only t ≥ T, dropping the transient (default 0); the CSV keeps every row.
    #[arg(long, requires = "plot", value_parser = simulate::number_arg)]
    pub t_from: Option<f64>,
    /// grid (fixed-grid Taylor), adaptive (variable-step Taylor) or rk (Dormand–Prince 5(4));
    /// default: grid when the delays are commensurate, adaptive otherwise.
    #[arg(long, value_enum)]
    pub method: Option<simulate::MethodArg>,
    /// Cap on the integration steps (default 1e7): a run whose estimate (t-end / step) is
    /// above it fails before starting; adaptive and rk runs stop when they reach it.
    #[arg(long, value_parser = simulate::max_steps_arg)]
    pub max_steps: Option<u64>,
    /// Cap on the estimated memory (default 2GiB; bytes or 512MiB, 2GiB, ...): the stored past
    /// (the longest delay in steps × agents × Taylor coefficients) plus the output rows
    /// (t-end / dt).
    #[arg(long, value_parser = simulate::max_memory_arg)]
    pub max_memory: Option<u64>,
}

/// Runs the command line and returns the process exit code (0 ok, 1 not certified, 2 bad input).
pub fn main() -> i32 {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() {
                EXIT_BAD_INPUT
            } else {
                EXIT_OK
            };
            let _ = e.print();
            return code;
        }
    };
    apply_quiet(cli.quiet);
    if !(cli.max_time >= 0.0 && cli.max_time.is_finite()) {
        return bad_input(format!(
            "--max-time {}: give a number of seconds ≥ 0",
            cli.max_time
        ));
    }
    let budget = (cli.max_time > 0.0).then(|| std::time::Duration::from_secs_f64(cli.max_time));
    hopfcert::spectrum::budget::set_max_time(budget);
    hopfcert::groups::watch::set_hook(Some(watch_reading));
    run(cli.command)
}

/// Dispatches a parsed command.
pub fn run(command: Command) -> i32 {
    let _progress = match &command {
        Command::Simulate(_) | Command::Experiment(_) | Command::Model(_) => None,
        Command::Certify(_) => Some(progress::start("certify")),
        Command::Verify(_) => Some(progress::start("verify")),
        Command::Chart(_) => Some(progress::start("chart")),
        Command::Degree(_) | Command::Group(_) => Some(progress::start("degree")),
        Command::Compare(_) | Command::Report(_) => Some(progress::start("hopfcert")),
    };
    match command {
        Command::Model(ModelCommand::Show(a)) => model_cmd::show(a),
        Command::Certify(c) => certify::run(c),
        Command::Verify(a) => verify_cmd::run(a),
        Command::Group(g) => group::run(g),
        Command::Degree(d) => degree::run(d),
        Command::Compare(a) => compare_cmd::run(a),
        Command::Chart(a) => chart_cmd::run(a),
        Command::Report(a) => report_cmd::run(a),
        Command::Simulate(a) => simulate::run(a),
        Command::Experiment(ExperimentCommand::Branches(a)) => simulate::branches(a),
        Command::Experiment(ExperimentCommand::Lyapunov(a)) => lyapunov_cmd::run(a),
    }
}

/// The one place where an outcome becomes an exit code: certified (or verified) → 0, not → 1.
pub fn exit_code(certified: bool) -> i32 {
    if certified {
        EXIT_OK
    } else {
        EXIT_NOT_CERTIFIED
    }
}

/// Prints a workflow's error on standard error and returns its exit code (2 bad input, 1 not
/// certified).
pub fn workflow_error(e: hopfcert::workflow::WorkflowError) -> i32 {
    use hopfcert::workflow::WorkflowError;
    match e {
        WorkflowError::BadInput(m) => bad_input(m),
        WorkflowError::NotCertified(m) => {
            eprintln!("hopfcert: not certified: {m}");
            EXIT_NOT_CERTIFIED
        }
    }
}

/// Prints `hopfcert: <msg>` on standard error and returns [`EXIT_BAD_INPUT`].
/// A model that could not be read: bad input (exit 2), except when the time budget stopped
/// the reading (a large network's components), which is "not certified" (exit 1) naming the
/// step it stopped before and the budget.
pub fn model_error(e: hopfcert::model::ModelError) -> i32 {
    match e {
        hopfcert::model::ModelError::Stopped { .. } => {
            eprintln!(
                "hopfcert: not certified: budget exhausted ({}) while reading the input: {e}; \
                 nothing was proven",
                hopfcert::spectrum::budget::budget_text()
            );
            EXIT_NOT_CERTIFIED
        }
        other => bad_input(other),
    }
}

/// Stops the group stage's exact computations (reading a large network) once the
/// `--max-time` budget is exhausted, naming each of their steps as the progress stage.
fn watch_reading(stage: &str) -> bool {
    hopfcert::spectrum::budget::set_stage(format!("reading the input: {stage}"));
    hopfcert::spectrum::budget::exhausted()
}

pub fn bad_input(msg: impl std::fmt::Display) -> i32 {
    eprintln!("hopfcert: error: {msg}");
    EXIT_BAD_INPUT
}
