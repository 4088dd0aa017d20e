//! One builder per section of a report; each returns `None` (or nothing) when the certificate
//! holds nothing for it.

use super::build::{strong, Verification};
use super::enclosure::{of_pair, Notation};
use super::{math, num, text, Block, Inline, Line, Section};
use crate::certificate::critical::DecInterval;
use crate::certificate::summary::{CriticalPointEntry, DegreeEntry, StabilitySummary};
use crate::certificate::{Certificate, Claim, Summary};
use crate::model::{exact_string, Model};

type Patterns = Vec<(String, String)>;

fn section(title: &str, blocks: Vec<Block>) -> Section {
    Section {
        title: title.into(),
        blocks,
    }
}

/// An enclosure's notation, or the raw pair when it does not parse.
fn enc(iv: &DecInterval) -> Notation {
    of_pair(iv).unwrap_or_else(|e| Notation {
        text: format!("[{}, {}] ({e})", iv[0], iv[1]),
        digits: super::enclosure::Digits::Certified(0),
    })
}

fn enc_cell(iv: &DecInterval) -> Line {
    vec![num(enc(iv).text)]
}

fn digits_cell(iv: &DecInterval) -> Line {
    vec![num(enc(iv).digits.to_string())]
}

fn cell(s: impl Into<String>) -> Line {
    vec![text(s)]
}

fn num_cell(s: impl Into<String>) -> Line {
    vec![num(s)]
}

fn head(cols: &[Line]) -> Vec<Line> {
    cols.to_vec()
}

/// The first `max` rows (all when `max` is 0) and a line saying how many were left out.
fn capped(rows: Vec<Vec<Line>>, max: usize) -> (Vec<Vec<Line>>, Option<Block>) {
    if max == 0 || rows.len() <= max {
        return (rows, None);
    }
    let left = rows.len() - max;
    let note = Block::Paragraph(vec![
        text(format!("… and {left} more row(s) (")),
        Inline::Code("--max-rows 0".into()),
        text(" lists all)."),
    ]);
    (rows.into_iter().take(max).collect(), Some(note))
}

fn table(head: Vec<Line>, rows: Vec<Vec<Line>>, max: usize) -> Vec<Block> {
    let (rows, note) = capped(rows, max);
    let mut out = vec![Block::Table { head, rows }];
    out.extend(note);
    out
}

/// The header: verification verdict, model, provenance.
pub fn header(cert: &Certificate, v: &Verification) -> Section {
    let mut blocks = Vec::new();
    if !v.verified {
        blocks.push(Block::Alert(vec![strong(format!(
            "NOT VERIFIED: hopfcert verify rejects this certificate ({}/{} claims verified); \
             nothing below is established.",
            v.claims_verified, v.claims
        ))]));
    }
    let p = &cert.provenance;
    let rows = vec![
        vec![cell("model"), cell(cert.model.name.clone())],
        vec![cell("kind"), cell(cert.model.kind.clone())],
        vec![
            cell("model SHA-256"),
            vec![Inline::Code(p.model_sha256.clone())],
        ],
        vec![
            cell("written by"),
            cell(format!("{} {}", p.tool, p.tool_version)),
        ],
        vec![
            cell("git revision"),
            vec![Inline::Code(
                p.git_revision.clone().unwrap_or_else(|| "unknown".into()),
            )],
        ],
        vec![
            cell("command"),
            vec![Inline::Code(format!("hopfcert {}", p.command.join(" ")))],
        ],
        vec![
            cell("format"),
            cell(format!("{} version {}", cert.format, cert.version)),
        ],
        vec![cell("verification"), verdict_line(v)],
        vec![
            cell("report by"),
            cell(format!("hopfcert {}", env!("CARGO_PKG_VERSION"))),
        ],
    ];
    blocks.push(Block::Table {
        head: head(&[cell("field"), cell("value")]),
        rows,
    });
    section("Certificate", blocks)
}

fn verdict_line(v: &Verification) -> Line {
    if v.verified {
        vec![strong(format!(
            "VERIFIED ({}/{} claims re-checked by hopfcert verify)",
            v.claims_verified, v.claims
        ))]
    } else {
        vec![strong(format!(
            "NOT VERIFIED ({}/{} claims verified)",
            v.claims_verified, v.claims
        ))]
    }
}

/// The exact value of a rational interval: the number when it is a point, else its enclosure.
fn rat_cell(x: &crate::interval::RatInterval) -> Line {
    if x.lo == x.hi {
        return num_cell(exact_string(&x.lo));
    }
    let iv = crate::model::number::interval_decimal(x, 17);
    enc_cell(&iv)
}

/// Γ0's irreducible of a component named `V<k>`.
fn irrep_of(name: &str) -> Line {
    match name.strip_prefix('V').and_then(|k| k.parse::<usize>().ok()) {
        Some(k) => vec![math(&format!("χ_{k}"), &format!("\\chi_{{{k}}}"))],
        None => cell("—"),
    }
}

/// The model: parameters, network and the isotypic components (re-derived from the recorded
/// model text).
pub fn model(m: &Model) -> Section {
    let params: Vec<String> = m
        .params
        .iter()
        .map(|(k, v)| format!("{k} = {}", exact_string(v)))
        .collect();
    let mut blocks = vec![Block::Paragraph(vec![
        text(format!(
            "{} ({} kind); parameters (exact): ",
            m.name, m.kind
        )),
        num(params.join(", ")),
        text("."),
    ])];
    if let Some(net) = &m.network {
        let gens: Vec<String> = net
            .generators
            .iter()
            .map(|g| crate::model::perm::format_cycles(g))
            .collect();
        blocks.push(Block::Paragraph(vec![
            text(format!("{} agents; Γ0 generated by ", net.agents)),
            Inline::Code(gens.join(", ")),
            text("; Γ = Γ0 × Z2 (the antipodal −Id)."),
        ]));
    }
    let rows = m
        .components
        .iter()
        .map(|c| {
            vec![
                cell(c.name.clone()),
                irrep_of(&c.name),
                num_cell(c.dim.to_string()),
                num_cell(c.multiplicity.to_string()),
                rat_cell(&c.mu),
                rat_cell(&m.a_j(c)),
            ]
        })
        .collect();
    let h = head(&[
        cell("component"),
        cell("irrep of Γ0"),
        cell("dim"),
        cell("multiplicity"),
        vec![math("μ_j", "\\mu_j")],
        vec![math("a_j", "a_j")],
    ]);
    blocks.push(Block::Table { head: h, rows });
    section("Model and isotypic components", blocks)
}

/// A summary whose main claim is not certified: its reason, prominently.
pub fn result(cert: &Certificate) -> Option<Section> {
    let Summary::NotCertified(s) = &cert.summary else {
        return None;
    };
    Some(section(
        "Result",
        vec![Block::Alert(vec![
            strong("NOT CERTIFIED:"),
            text(format!(
                " {}",
                s.reason
                    .strip_prefix("not certified: ")
                    .unwrap_or(&s.reason)
            )),
        ])],
    ))
}

fn stability_summary(cert: &Certificate) -> Option<&StabilitySummary> {
    cert.summary.spectrum()?.stability.as_ref()
}

/// α̂ and how stability is lost.
pub fn stability(cert: &Certificate) -> Option<Section> {
    let s = stability_summary(cert)?;
    let a = enc(&s.stable_for_alpha_below);
    let from = if s.alpha_zero_included {
        "0 ≤"
    } else {
        "0 <"
    };
    let mut blocks = vec![Block::Paragraph(vec![
        text(format!(
            "The consensus equilibrium is asymptotically stable for {from} α < α̂, α̂ = "
        )),
        num(a.text),
        text(format!(" ({} certified digits).", a.digits)),
    ])];
    blocks.push(Block::Paragraph(loss_line(cert, s)));
    Some(section("Stability", blocks))
}

fn loss_line(cert: &Certificate, s: &StabilitySummary) -> Line {
    let Some(n) = s.first_n else {
        return vec![text(format!(
            "Stability is lost in a steady-state bifurcation (a real root through λ = 0) on {}.",
            s.first_component
        ))];
    };
    let point = cert.summary.critical_points().and_then(|ps| {
        ps.iter()
            .find(|p| p.component == s.first_component && p.n == n)
    });
    let mut line = vec![text(format!(
        "Stability is lost in a Hopf bifurcation on {} (critical point n = {n})",
        s.first_component
    ))];
    if let Some(p) = point {
        line.extend([text(", frequency β = "), num(enc(&p.beta).text)]);
        if let Some(t) = period(&p.beta) {
            line.extend([text(", period T = 2π/β = "), num(t.text)]);
            line.push(text(" time units of the model"));
        }
    }
    line.push(text("."));
    line
}

/// An enclosure of 2π/β (inari, double precision) for β > 0.
fn period(beta: &DecInterval) -> Option<Notation> {
    use crate::interval::Interval;
    let b: Interval = crate::certificate::parse_dec(beta, 53).ok()?;
    if b.inf() <= 0.0 {
        return None;
    }
    let t = (Interval::PI + Interval::PI) / b;
    of_pair(&crate::certificate::dec_pair(&t, Some(15))).ok()
}

fn crossing_cells(p: &CriticalPointEntry) -> Vec<Line> {
    match &p.crossing {
        Some(x) => vec![
            enc_cell(&x.re_dlambda_dalpha),
            num_cell(format!("{:+}", x.sign)),
            num_cell(format!("{:+}", x.crossing_number)),
        ],
        None => vec![cell("—"), cell("—"), cell("—")],
    }
}

fn point_row(p: &CriticalPointEntry, crossing: bool) -> Vec<Line> {
    let mut row = vec![
        num_cell(p.n.to_string()),
        enc_cell(&p.alpha),
        digits_cell(&p.alpha),
        enc_cell(&p.beta),
        digits_cell(&p.beta),
        period(&p.beta)
            .map(|t| num_cell(t.text))
            .unwrap_or_else(|| cell("—")),
    ];
    if crossing {
        row.extend(crossing_cells(p));
    }
    row
}

fn point_head(crossing: bool) -> Vec<Line> {
    let mut h = head(&[
        cell("n"),
        vec![math("α", "\\alpha")],
        cell("digits"),
        vec![math("β", "\\beta")],
        cell("digits"),
        vec![math("T = 2π/β", "T = 2\\pi/\\beta")],
    ]);
    if crossing {
        h.extend([
            vec![math("Re dλ/dα", "\\operatorname{Re} d\\lambda/d\\alpha")],
            cell("sign"),
            vec![math("t", "t")],
        ]);
    }
    h
}

/// The critical points of every component, with crossing numbers and completeness.
pub fn critical_points(cert: &Certificate, opts: &super::ReportOptions) -> Option<Section> {
    let points = cert.summary.critical_points()?;
    let (all, by_comp) = cert.summary.completeness();
    let crossing = points.iter().any(|p| p.crossing.is_some());
    let mut comps: Vec<&str> = Vec::new();
    for p in points {
        if !comps.contains(&p.component.as_str()) {
            comps.push(&p.component);
        }
    }
    let mut blocks = vec![Block::Paragraph(vec![text(
        "Each critical point (α, β) solves P_j(α, iβ) = 0 in a Krawczyk box (existence and \
         uniqueness); the sign is that of Re dλ/dα, t = −sign·m_j the crossing number. \
         Enclosures are written as shared digits followed by the low and high tails; digits \
         counts the certified significant digits.",
    )])];
    for c in comps {
        let rows: Vec<Vec<Line>> = points
            .iter()
            .filter(|p| p.component == c)
            .map(|p| point_row(p, crossing))
            .collect();
        let complete = by_comp
            .and_then(|m| m.get(c))
            .or(all.filter(|_| by_comp.is_none()))
            .map(|b| format!(", complete for 0 < β ≤ {b}"))
            .unwrap_or_default();
        blocks.push(Block::Paragraph(vec![strong(format!(
            "Component {c}: {} critical point(s){complete}.",
            rows.len()
        ))]));
        blocks.extend(table(point_head(crossing), rows, opts.max_rows));
    }
    Some(section("Critical points and crossing numbers", blocks))
}

fn rect_text(r: &crate::certificate::roots::RectRecord) -> String {
    format!(
        "[{}, {}] × [{}, {}]",
        r.re_min, r.re_max, r.im_min, r.im_max
    )
}

/// Root counts: the summary's count (`certify roots`) and every root-count claim.
pub fn root_counts(cert: &Certificate, opts: &super::ReportOptions) -> Option<Section> {
    let mut blocks = Vec::new();
    if let Summary::RootCount(r) = &cert.summary {
        blocks.push(Block::Paragraph(vec![
            strong(format!("{} root(s)", r.count)),
            text(format!(
                " of P_{}(α, λ) at α = {} (with multiplicity) in Re λ ∈ [{}, {}], Im λ ∈ [{}, {}] \
                 (argument principle over {} contour pieces).",
                r.component, r.alpha, r.rect[0], r.rect[1], r.rect[2], r.rect[3], r.pieces
            )),
        ]));
    }
    let rows: Vec<Vec<Line>> = cert
        .claims
        .iter()
        .filter_map(|c| match c {
            Claim::RootCount(r) => Some(vec![
                cell(r.component.clone()),
                enc_cell(&r.alpha),
                num_cell(rect_text(&r.rect)),
                num_cell(r.count.to_string()),
            ]),
            _ => None,
        })
        .collect();
    if rows.is_empty() && blocks.is_empty() {
        return None;
    }
    if !rows.is_empty() {
        blocks.push(Block::Paragraph(vec![text(format!(
            "{} root-count claim(s): the number of roots (with multiplicity) in the rectangle \
             Re λ × Im λ, exact by the argument principle.",
            rows.len()
        ))]));
        let h = head(&[
            cell("component"),
            vec![math("α", "\\alpha")],
            cell("rectangle Re × Im"),
            cell("roots"),
        ]);
        blocks.extend(table(h, rows, opts.max_rows));
    }
    Some(section("Root counts", blocks))
}

fn tail_row(t: &crate::certificate::tail::TailEntry, l: usize) -> Vec<Line> {
    let get = |v: &Option<Vec<DecInterval>>| {
        v.as_ref()
            .and_then(|x| x.get(l))
            .map(enc_cell)
            .unwrap_or_else(|| cell("—"))
    };
    let int = |v: &Option<Vec<i64>>| {
        v.as_ref()
            .and_then(|x| x.get(l))
            .map(|s| num_cell(format!("{s:+}")))
            .unwrap_or_else(|| cell("—"))
    };
    let sign = t
        .signs
        .as_ref()
        .and_then(|x| x.get(l))
        .map(|s| i64::from(*s));
    vec![
        num_cell((l + 1).to_string()),
        get(&t.limit_roots),
        get(&t.upsilon),
        sign.map(|s| num_cell(format!("{s:+}")))
            .unwrap_or_else(|| cell("—")),
        int(&t.crossing_numbers),
    ]
}

/// The crossing tail of `certify tail`, or every component's tail (`certify global`): the
/// periodic critical points beyond the frequency bound.
pub fn tail(cert: &Certificate, opts: &super::ReportOptions) -> Option<Section> {
    let s = cert.summary.spectrum()?;
    let entries: Vec<&crate::certificate::tail::TailEntry> =
        s.tail.iter().chain(s.tails.iter().flatten()).collect();
    if entries.is_empty() {
        return None;
    }
    let title = if entries.len() == 1 {
        "Crossing tail"
    } else {
        "Crossing tails"
    };
    let blocks = entries.iter().flat_map(|t| tail_blocks(t, opts)).collect();
    Some(section(title, blocks))
}

/// One proven tail (or why not) as a paragraph and a table of its limit roots.
fn tail_blocks(t: &crate::certificate::tail::TailEntry, opts: &super::ReportOptions) -> Vec<Block> {
    if !t.certified {
        let why = t.reason.clone().unwrap_or_default();
        return vec![Block::Alert(vec![
            strong(format!("Tail of {} not certified:", t.component)),
            text(format!(" {why}")),
        ])];
    }
    let opt = |s: &Option<String>| s.clone().unwrap_or_default();
    let mut line = vec![text(format!(
        "Component {}: for β > B = {} the critical points repeat with period ",
        t.component,
        opt(&t.from_beta)
    ))];
    if let Some(p) = &t.period {
        line.push(num(enc(p).text));
    }
    line.push(text(format!(
        " in β: exactly {} simple critical point(s) per period, each with α > 0; the head \
         0 < β ≤ B holds {} certified critical point(s); the crossing numbers sum to {} per \
         period. Proven uniformly for ε = 1/β ∈ [0, {}].",
        t.points_per_period.unwrap_or(0),
        t.head_count.unwrap_or(0),
        t.sum_per_period
            .map(|s| format!("{s:+}"))
            .unwrap_or_default(),
        opt(&t.eps_max)
    )));
    let n = t.limit_roots.as_ref().map(Vec::len).unwrap_or(0);
    let rows = (0..n).map(|l| tail_row(t, l)).collect();
    let h = head(&[
        cell("l"),
        vec![math("limit root θ̃_l (mod T)", "\\tilde\\theta_l \\pmod T")],
        vec![math("Υ_l", "\\Upsilon_l")],
        cell("sign"),
        vec![math("t", "t")],
    ]);
    let mut blocks = vec![Block::Paragraph(line)];
    blocks.extend(table(h, rows, opts.max_rows));
    blocks
}

fn point_label(c: &crate::certificate::global::CriticalAlpha) -> String {
    match c.n {
        Some(n) => format!("{} n={n}", c.component),
        None => format!("{} steady state", c.component),
    }
}

/// The critical α ordered by α and the unstable root count on every window between them.
pub fn windows(cert: &Certificate, opts: &super::ReportOptions) -> Option<Section> {
    let s = cert.summary.spectrum()?;
    let (crit, wins) = (s.critical_alphas.as_ref()?, s.windows.as_ref()?);
    let alpha_max = cert.claims.iter().find_map(|c| match c {
        Claim::Windows(w) => Some(w.alpha_max.clone()),
        _ => None,
    });
    let rows = crit
        .iter()
        .map(|c| {
            vec![
                cell(point_label(c)),
                enc_cell(&c.alpha),
                c.beta
                    .as_ref()
                    .map(enc_cell)
                    .unwrap_or_else(|| cell("0 (steady state)")),
                num_cell(format!("{:+}", c.sign)),
                num_cell(format!("{:+}", c.change)),
            ]
        })
        .collect();
    let h = head(&[
        cell("point"),
        vec![math("α", "\\alpha")],
        vec![math("β", "\\beta")],
        cell("sign"),
        cell("change"),
    ]);
    let intro = format!(
        "Every critical α of every component up to α = {}, ordered by α; change is the change \
         of the number of roots with Re λ > 0 (with multiplicity) across it.",
        alpha_max.unwrap_or_else(|| "α_max".into())
    );
    let mut blocks = vec![Block::Paragraph(vec![text(intro)])];
    blocks.extend(table(h, rows, opts.max_rows));
    blocks.push(Block::Paragraph(vec![text(
        "Stability windows: the certified number of roots with Re λ > 0 on each open α-interval.",
    )]));
    blocks.extend(windows_table(wins, opts.max_rows));
    Some(section("Stability windows", blocks))
}

fn windows_table(wins: &[crate::certificate::global::Window], max: usize) -> Vec<Block> {
    let rows = wins
        .iter()
        .enumerate()
        .map(|(k, w)| {
            vec![
                num_cell((k + 1).to_string()),
                num_cell(format!("({}, {})", w.alpha[0], w.alpha[1])),
                num_cell(w.unstable_roots.to_string()),
                if w.unstable_roots == 0 {
                    vec![strong("stable")]
                } else {
                    cell("unstable")
                },
            ]
        })
        .collect();
    let h = head(&[
        cell("window"),
        vec![math("α-interval", "\\alpha\\text{-interval}")],
        cell("unstable roots"),
        cell("verdict"),
    ]);
    table(h, rows, max)
}

fn pattern_of(patterns: &Patterns, name: &str) -> Line {
    match patterns.iter().find(|(k, _)| k == name) {
        Some((_, p)) => cell(p.clone()),
        None => cell("—"),
    }
}

/// The tail coefficients of a global verdict per component with a non-zero one, in words:
/// `V1 [−1, +1, −1]` (one entry per limit root of the period).
fn tail_pattern(g: &crate::certificate::global::GlobalVerdict) -> String {
    let mut by: Vec<(&str, Vec<String>)> = Vec::new();
    for t in &g.tail {
        let c = if t.coeff == 0 {
            "0".to_string()
        } else {
            format!("{:+}", t.coeff)
        };
        match by.iter_mut().find(|(k, _)| *k == t.component) {
            Some((_, v)) => v.push(c),
            None => by.push((t.component.as_str(), vec![c])),
        }
    }
    let shown: Vec<String> = by
        .iter()
        .filter(|(_, v)| v.iter().any(|c| c != "0"))
        .map(|(k, v)| format!("{k} [{}]", v.join(", ")))
        .collect();
    if shown.is_empty() {
        "0 on every tail".into()
    } else {
        shown.join(", ")
    }
}

/// The global verdicts per orbit type (`certify global` on a network model).
pub fn verdicts(cert: &Certificate, patterns: &Patterns) -> Option<Section> {
    let list = cert.summary.spectrum()?.orbit_types.as_ref()?;
    let any_global = list.iter().any(|o| o.global.is_some());
    let rows = list
        .iter()
        .map(|o| {
            let from = o
                .windows
                .first()
                .map(|w| format!("window {} (Σ = {:+})", w.window, w.sum))
                .unwrap_or_else(|| "—".into());
            let mut row = vec![
                vec![Inline::Orbit(o.name.clone())],
                cell(if o.reduced { "reduced" } else { "ω_G" }),
                pattern_of(patterns, &o.name),
                cell(if o.components.is_empty() {
                    "—".to_string()
                } else {
                    o.components.join(", ")
                }),
            ];
            if any_global {
                let (h, t) = match &o.global {
                    Some(g) => (
                        format!("{}/{}", g.head_positive, g.head_negative),
                        tail_pattern(g),
                    ),
                    None => ("—".into(), "—".into()),
                };
                row.extend([num_cell(h), cell(t)]);
            }
            row.extend([vec![strong(o.verdict.clone())], cell(from)]);
            row
        })
        .collect();
    let mut names = vec![
        cell("orbit type"),
        cell("invariant"),
        cell("pattern"),
        cell("occurs on"),
    ];
    if any_global {
        names.extend([cell("head +/−"), cell("tail per period")]);
    }
    names.extend([cell("verdict"), cell("windows from")]);
    let h = head(&names);
    let windows = "Window statements (Rabinowitz alternative over the certified windows): from \
                   the window named on, the degree coefficients c_n of the orbit type summed \
                   over the points below sum to Σ ≠ 0, so some branch of that type (or larger) \
                   from a point below leaves the α-range or is unbounded (windows-only); none: \
                   every sum vanishes.";
    let global = "Over all critical points (heads and proven tails of every component): \
                  every-branch-unbounded — every non-zero c_n has one sign, so every branch of \
                  type ≥ (H) from a point with c_n ≠ 0 is unbounded; \
                  all-but-finitely-many-unbounded — the tail has one sign and the head carries \
                  opposite-sign weight W, so at most W same-sign points lie on bounded branches; \
                  otherwise (both signs along the tail) nothing over all α follows from the \
                  degree alone (erratum 13) and only the window statements hold. head +/− is \
                  Σ c_n over the head's points with c_n > 0 / Σ |c_n| with c_n < 0; the tail \
                  column lists c at each limit root of the period.";
    let mut blocks = vec![Block::Paragraph(vec![text(windows)])];
    if any_global {
        blocks.push(Block::Paragraph(vec![text(global)]));
    }
    blocks.push(Block::Table { head: h, rows });
    Some(section("Global verdicts per orbit type", blocks))
}

fn degree_block(d: &DegreeEntry, patterns: &Patterns) -> Vec<Block> {
    let crossings: Vec<String> = d
        .crossings
        .iter()
        .map(|c| format!("{} k = {}: t = {:+}", c.component, c.k, c.t))
        .collect();
    let mut line = vec![strong(format!(
        "{} n = {}{}",
        d.component,
        d.n,
        if d.first_hopf {
            " (first Hopf point)"
        } else {
            ""
        }
    ))];
    line.extend([text(", α = "), num(enc(&d.alpha).text)]);
    line.push(text(format!("; crossing numbers {}", crossings.join(", "))));
    if !d.invariant_known {
        line.push(text(
            "; ω_G not determined (a zero-mode sign is unknown): reduced invariant",
        ));
    }
    line.push(text("."));
    let rows = d
        .orbit_types
        .iter()
        .map(|o| {
            vec![
                vec![Inline::Orbit(o.name.clone())],
                num_cell(o.fold.to_string()),
                num_cell(format!("{:+}", o.coeff)),
                cell(if o.maximal { "maximal" } else { "" }),
                if o.maximal {
                    pattern_of(patterns, &o.name)
                } else {
                    cell("")
                },
            ]
        })
        .collect();
    let h = head(&[
        cell("orbit type"),
        cell("fold"),
        cell("coefficient"),
        cell(""),
        cell("pattern (in words)"),
    ]);
    vec![Block::Paragraph(line), Block::Table { head: h, rows }]
}

/// ω_G at each point with a degree claim: orbit types, coefficients, patterns.
pub fn degrees(cert: &Certificate, patterns: &Patterns) -> Option<Section> {
    let list = cert.summary.degree()?;
    let mut blocks = vec![Block::Paragraph(vec![text(
        "The twisted equivariant degree ω_G at each point: every orbit type with a non-zero \
         coefficient is the symmetry of a branch of periodic solutions born there (at least \
         that symmetry); for maximal ones, the oscillation pattern they force.",
    )])];
    for d in list {
        blocks.extend(degree_block(d, patterns));
    }
    Some(section(
        "Symmetric Hopf branches (equivariant degree)",
        blocks,
    ))
}

/// Every orbit-type name in the certificate's summary, in order of appearance.
fn orbit_names(cert: &Certificate) -> Vec<String> {
    let mut names: Vec<String> = Vec::new();
    let mut add = |n: &str| {
        if !names.iter().any(|x| x == n) {
            names.push(n.to_string());
        }
    };
    for d in cert.summary.degree().into_iter().flatten() {
        d.orbit_types.iter().for_each(|o| add(&o.name));
    }
    if let Some(s) = cert.summary.spectrum() {
        for o in s.orbit_types.iter().flatten() {
            add(&o.name);
        }
    }
    names
}

/// The legend of the orbit-type notation for the names the report uses.
pub fn legend(cert: &Certificate) -> Option<Section> {
    let names = orbit_names(cert);
    if names.is_empty() {
        return None;
    }
    let mut items: Vec<Line> = names
        .iter()
        .map(|n| {
            let mut l = vec![Inline::Orbit(n.clone())];
            l.extend(super::orbit::explain(n));
            l
        })
        .collect();
    items.extend(
        super::orbit::NOTATION
            .iter()
            .map(|(sym, s)| vec![Inline::Orbit(sym.to_string()), text(format!(": {s}"))]),
    );
    Some(section(
        "Orbit-type notation",
        vec![Block::Paragraph(super::orbit::intro()), Block::List(items)],
    ))
}

/// The verification account: claims re-checked by type, and any failure.
pub fn verification(v: &Verification) -> Section {
    let mut blocks = vec![Block::Paragraph(verdict_line(v))];
    let rows = v
        .by_type
        .iter()
        .map(|(k, n)| vec![vec![Inline::Code(k.clone())], num_cell(n.to_string())])
        .collect();
    if !v.by_type.is_empty() {
        blocks.push(Block::Table {
            head: head(&[cell("claim type"), cell("claims")]),
            rows,
        });
    }
    if !v.failures.is_empty() {
        blocks.push(Block::Alert(vec![strong("Failures:")]));
        blocks.push(Block::List(
            v.failures.iter().map(|f| vec![text(f.clone())]).collect(),
        ));
    }
    section("Verification", blocks)
}

/// The oscillation pattern in words of each maximal orbit type, re-derived exactly from the
/// degree claims' crossing data (the degree stage's classification; not a claim of its own).
pub fn patterns(m: &Model, cert: &Certificate) -> Patterns {
    use crate::degree::invariant::{ComponentCrossings, CriticalPointCrossings};
    let Some(net) = &m.network else {
        return Vec::new();
    };
    let Ok(sys) = crate::degree::classify::SymmetricSystem::new(net.agents, &net.generators) else {
        return Vec::new();
    };
    let mut out: Patterns = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for c in &cert.claims {
        let Claim::Degree(d) = c else { continue };
        // the patterns depend on the orbit types only: classify a claim only when one of its
        // terms names an orbit type not seen yet
        let mut new = false;
        for t in d.invariant.iter().chain(&d.reduced) {
            new |= seen.insert(t.name.as_str());
        }
        if !new {
            continue;
        }
        let cp = CriticalPointCrossings {
            components: d
                .components
                .iter()
                .map(|r| ComponentCrossings {
                    component: r.component.clone(),
                    irrep: r.irrep,
                    multiplicity: r.multiplicity,
                    zero_mode: r.zero_mode,
                    crossings: r.crossings.clone(),
                })
                .collect(),
        };
        let Ok(cl) = sys.classify(&cp, d.kappa) else {
            continue;
        };
        for o in cl.orbit_types {
            if let Some(p) = o.pattern {
                if !out.iter().any(|(k, _)| *k == o.name) {
                    out.push((o.name, p.text));
                }
            }
        }
    }
    out
}
