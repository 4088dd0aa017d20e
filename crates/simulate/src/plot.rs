//! Plots of agent trajectories (SVG or PNG by the file's extension) with plotters.

use super::SimError;
use plotters::prelude::*;
use std::path::Path;

fn plot_error(e: impl std::fmt::Display) -> SimError {
    SimError::Plot(e.to_string())
}

/// Draws every agent's trajectory x_i(t); with `bounds`, also the enclosure width against time
/// in a lower panel. SVG carries axis labels; the PNG backend is built without a font renderer,
/// so PNG plots have no text.
pub fn plot_trajectories(
    path: &Path,
    title: &str,
    t: &[f64],
    x: &[Vec<f64>],
    widths: Option<&[f64]>,
) -> Result<(), SimError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    match ext.as_str() {
        "svg" => {
            let root = SVGBackend::new(path, (1000, 600)).into_drawing_area();
            draw(&root, title, t, x, widths, true).map_err(plot_error)?;
            root.present().map_err(plot_error)
        }
        "png" => {
            let root = BitMapBackend::new(path, (1000, 600)).into_drawing_area();
            draw(&root, title, t, x, widths, false).map_err(plot_error)?;
            root.present().map_err(plot_error)
        }
        _ => Err(SimError::PlotFormat(path.to_path_buf())),
    }
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    t: &[f64],
    x: &[Vec<f64>],
    widths: Option<&[f64]>,
    text: bool,
) -> Result<(), Box<dyn std::error::Error + 'static>>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let (top, bottom) = match widths {
        Some(_) => {
            let (a, b) = root.split_vertically(400);
            (a, Some(b))
        }
        None => (root.clone(), None),
    };
    let t0 = t.first().cloned().unwrap_or(0.0);
    let t1 = t.last().cloned().unwrap_or(1.0).max(t0 + 1e-12);
    let (lo, hi) = value_range(x);
    let n = x.first().map_or(0, |r| r.len());
    let mut b = ChartBuilder::on(&top);
    b.margin(10);
    if text {
        b.caption(title, ("sans-serif", 20))
            .x_label_area_size(30)
            .y_label_area_size(60);
    }
    let mut chart = b.build_cartesian_2d(t0..t1, lo..hi)?;
    if text {
        chart.configure_mesh().x_desc("t").y_desc("x_i(t)").draw()?;
    } else {
        chart
            .configure_mesh()
            .disable_x_mesh()
            .disable_y_mesh()
            .x_labels(0)
            .y_labels(0)
            .draw()?;
    }
    for i in 0..n {
        let color = Palette99::pick(i).to_rgba();
        let s = chart.draw_series(LineSeries::new(
            t.iter().zip(x).map(|(&tt, r)| (tt, r[i])),
            color.stroke_width(1),
        ))?;
        if text {
            s.label(format!("x{}", i + 1))
                .legend(move |(px, py)| PathElement::new(vec![(px, py), (px + 20, py)], color));
        }
    }
    if text && n > 0 {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
    }
    if let (Some(area), Some(w)) = (bottom, widths) {
        draw_widths(&area, (t0, t1), t, w, text)?;
    }
    Ok(())
}

/// The finite range of the values (±1 when there is none, widened to at least 2e−6).
fn value_range(x: &[Vec<f64>]) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for r in x {
        for &v in r {
            if v.is_finite() {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
    }
    if !lo.is_finite() {
        lo = -1.0;
        hi = 1.0;
    }
    if hi - lo < 1e-12 {
        lo -= 1e-6;
        hi += 1e-6;
    }
    (lo, hi)
}

/// The lower panel: log10 of the enclosure widths `w` against `t`.
fn draw_widths<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    (t0, t1): (f64, f64),
    t: &[f64],
    w: &[f64],
    text: bool,
) -> Result<(), Box<dyn std::error::Error + 'static>>
where
    DB::ErrorType: 'static,
{
    let wl: Vec<f64> = w.iter().map(|v| v.max(1e-300).log10()).collect();
    let (mut a, mut z) = (f64::INFINITY, f64::NEG_INFINITY);
    for &v in &wl {
        a = a.min(v);
        z = z.max(v);
    }
    if z.partial_cmp(&a) != Some(std::cmp::Ordering::Greater) {
        z = a + 1.0;
    }
    let mut b = ChartBuilder::on(area);
    b.margin(10);
    if text {
        b.x_label_area_size(30).y_label_area_size(60);
    }
    let mut c2 = b.build_cartesian_2d(t0..t1, a..z)?;
    if text {
        c2.configure_mesh()
            .x_desc("t")
            .y_desc("log10 max enclosure width")
            .draw()?;
    }
    c2.draw_series(LineSeries::new(
        t.iter().zip(&wl).map(|(&tt, &v)| (tt, v)),
        &RED,
    ))?;
    Ok(())
}

/// Draws the phase portrait (x_i(t), x_j(t)) (0-based agents), SVG or PNG by extension.
pub fn plot_phase(
    path: &Path,
    title: &str,
    x: &[Vec<f64>],
    i: usize,
    j: usize,
) -> Result<(), SimError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let pts: Vec<(f64, f64)> = x.iter().map(|r| (r[i], r[j])).collect();
    match ext.as_str() {
        "svg" => {
            let root = SVGBackend::new(path, (700, 700)).into_drawing_area();
            draw_phase(&root, title, &pts, (i, j), true).map_err(plot_error)?;
            root.present().map_err(plot_error)
        }
        "png" => {
            let root = BitMapBackend::new(path, (700, 700)).into_drawing_area();
            draw_phase(&root, title, &pts, (i, j), false).map_err(plot_error)?;
            root.present().map_err(plot_error)
        }
        _ => Err(SimError::PlotFormat(path.to_path_buf())),
    }
}

fn draw_phase<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    pts: &[(f64, f64)],
    ij: (usize, usize),
    text: bool,
) -> Result<(), Box<dyn std::error::Error + 'static>>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &(a, b) in pts {
        for v in [a, b] {
            if v.is_finite() {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
    }
    if !lo.is_finite() || hi - lo < 1e-12 {
        lo = -1.0;
        hi = 1.0;
    }
    let mut b = ChartBuilder::on(root);
    b.margin(10);
    if text {
        b.caption(title, ("sans-serif", 20))
            .x_label_area_size(30)
            .y_label_area_size(60);
    }
    let mut chart = b.build_cartesian_2d(lo..hi, lo..hi)?;
    if text {
        chart
            .configure_mesh()
            .x_desc(format!("x{}", ij.0 + 1))
            .y_desc(format!("x{}", ij.1 + 1))
            .draw()?;
    } else {
        chart.configure_mesh().x_labels(0).y_labels(0).draw()?;
    }
    chart.draw_series(LineSeries::new(pts.iter().cloned(), &BLUE))?;
    Ok(())
}
