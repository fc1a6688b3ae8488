//! PNG plots of post-processing that the shared line chart ([`crate::plot`]) does not cover:
//! the spectrogram heat map and orbits with equal axes. Both use the bundled font.

use std::path::Path;

use plotters::prelude::*;

use super::spectrogram::Spectrogram;
use crate::SimError;
use crate::plot::{FONT_FAMILY, register_font, tick_label};

fn output_error(path: &Path) -> impl Fn(&dyn std::fmt::Display) -> SimError + '_ {
    move |e| SimError::output(path.display(), e)
}

/// A labelled vertical marker line on the spectrogram (e.g. the detected resonance).
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    /// Position in `f_Rot`.
    pub f_rot: f64,
    /// Text written next to the line.
    pub label: String,
}

/// Settings of the spectrogram heat map.
#[derive(Clone, Debug, PartialEq)]
pub struct HeatMapStyle {
    /// Title above the plot.
    pub title: String,
    /// Decades of amplitude shown by the colour scale, below the highest amplitude; lower
    /// amplitudes get the lowest colour.
    pub decades: f64,
    /// Image size in pixels (width, height).
    pub size: (u32, u32),
}

impl Default for HeatMapStyle {
    fn default() -> Self {
        Self {
            title: "Spectrogram".into(),
            decades: 3.0,
            size: (1100, 800),
        }
    }
}

/// Cell edges around the centres `c` (midpoints, half a spacing beyond the ends).
fn edges(c: &[f64]) -> Vec<f64> {
    let n = c.len();
    if n == 1 {
        return vec![c[0] - 0.5, c[0] + 0.5];
    }
    let mut e = Vec::with_capacity(n + 1);
    e.push(c[0] - 0.5 * (c[1] - c[0]));
    e.extend(c.windows(2).map(|w| 0.5 * (w[0] + w[1])));
    e.push(c[n - 1] + 0.5 * (c[n - 1] - c[n - 2]));
    e
}

/// Writes the spectrogram as a heat map: `f_Rot` on x, `f` on y, log10 of the amplitude as
/// colour (viridis), with the 1x (`f = f_Rot`) and 0.5x (`f = f_Rot / 2`) lines, vertical
/// `markers`, and a colour bar in log10(amplitude / unit).
pub fn write_spectrogram_png(
    spec: &Spectrogram,
    path: &Path,
    style: &HeatMapStyle,
    markers: &[Marker],
    unit: &str,
) -> Result<(), SimError> {
    register_font();
    let err = output_error(path);
    let root = BitMapBackend::new(path, style.size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (main, bar) = root.split_horizontally(style.size.0.saturating_sub(130));

    let x_edges = edges(&spec.f_rot);
    let y_edges = edges(&spec.f);
    let (x0, x1) = x_edges
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    let (x0, x1) = (x0.clamp(-0.05, 0.0), x1.max(x0 + 1e-9));
    let (y0, y1) = (0.0, *y_edges.last().unwrap_or(&1.0));
    let log_max = spec
        .amplitude()
        .iter()
        .copied()
        .filter(|a| *a > 0.0 && a.is_finite())
        .fold(f64::NEG_INFINITY, f64::max)
        .log10();
    let log_max = if log_max.is_finite() { log_max } else { 0.0 };
    let log_min = log_max - style.decades.max(0.1);
    let color = |a: f64| {
        let v = if a > 0.0 { a.log10() } else { log_min };
        let h = ((v - log_min) / (log_max - log_min)).clamp(0.0, 1.0);
        ViridisRGB.get_color(h as f32)
    };

    let mut ctx = ChartBuilder::on(&main)
        .caption(&style.title, (FONT_FAMILY, 26))
        .margin(16)
        .x_label_area_size(55)
        .y_label_area_size(75)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| err(&e))?;
    ctx.configure_mesh()
        .disable_mesh()
        .x_desc("f_Rot = speed / max speed")
        .y_desc("f = frequency / max speed")
        .label_style((FONT_FAMILY, 16))
        .axis_desc_style((FONT_FAMILY, 18))
        .x_label_formatter(&|v| tick_label(*v))
        .y_label_formatter(&|v| tick_label(*v))
        .draw()
        .map_err(|e| err(&e))?;
    let nb = spec.n_bins();
    ctx.draw_series((0..spec.n_frames()).flat_map(|i| {
        let row = spec.frame(i);
        let (xa, xb) = (x_edges[i], x_edges[i + 1]);
        let y_edges = &y_edges;
        (0..nb).map(move |k| {
            Rectangle::new(
                [(xa, y_edges[k].max(0.0)), (xb, y_edges[k + 1])],
                color(row[k]).filled(),
            )
        })
    }))
    .map_err(|e| err(&e))?;

    let line = WHITE.mix(0.9).stroke_width(2);
    let top = x1.min(y1);
    for (ratio, label) in [(1.0, "1x"), (0.5, "0.5x")] {
        let end = (x1.min(y1 / ratio)).max(x0);
        ctx.draw_series(DashedLineSeries::new(
            [(x0.max(0.0), ratio * x0.max(0.0)), (end, ratio * end)],
            10,
            6,
            line,
        ))
        .map_err(|e| err(&e))?;
        let (lx, ly) = if ratio == 1.0 {
            (top * 0.93, top * 0.93 + 0.03 * y1)
        } else {
            (end * 0.93, ratio * end * 0.93 + 0.03 * y1)
        };
        ctx.draw_series(std::iter::once(Text::new(
            label.to_string(),
            (lx, ly),
            (FONT_FAMILY, 18).into_font().color(&WHITE),
        )))
        .map_err(|e| err(&e))?;
    }
    for (j, m) in markers.iter().enumerate() {
        if !(m.f_rot.is_finite() && (x0..=x1).contains(&m.f_rot)) {
            continue;
        }
        ctx.draw_series(DashedLineSeries::new(
            [(m.f_rot, y0), (m.f_rot, y1)],
            4,
            4,
            RGBColor(255, 120, 80).stroke_width(2),
        ))
        .map_err(|e| err(&e))?;
        ctx.draw_series(std::iter::once(Text::new(
            m.label.clone(),
            (m.f_rot + 0.01 * (x1 - x0), y1 * (0.97 - 0.05 * j as f64)),
            (FONT_FAMILY, 16)
                .into_font()
                .color(&RGBColor(255, 170, 140)),
        )))
        .map_err(|e| err(&e))?;
    }

    // Colour bar, aligned with the plot area (same top margin and caption height).
    let mut cb = ChartBuilder::on(&bar)
        .margin_top(16 + 38)
        .margin_bottom(16 + 55)
        .margin_right(10)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..1.0, log_min..log_max)
        .map_err(|e| err(&e))?;
    cb.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(format!("log10(amplitude / {unit})"))
        .label_style((FONT_FAMILY, 14))
        .axis_desc_style((FONT_FAMILY, 16))
        .y_label_formatter(&|v| format!("{v:.1}"))
        .draw()
        .map_err(|e| err(&e))?;
    let steps = 100;
    cb.draw_series((0..steps).map(|s| {
        let a = log_min + (log_max - log_min) * s as f64 / steps as f64;
        let b = log_min + (log_max - log_min) * (s + 1) as f64 / steps as f64;
        Rectangle::new(
            [(0.0, a), (1.0, b)],
            color(10f64.powf(0.5 * (a + b))).filled(),
        )
    }))
    .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// One orbit panel: a closed or open curve in the plane.
#[derive(Clone, Debug, PartialEq)]
pub struct OrbitPanel {
    /// Panel title (e.g. `f_Rot = 0.48`).
    pub title: String,
    /// `(horizontal, vertical)` points in drawing order.
    pub points: Vec<(f64, f64)>,
    /// Radius of a reference circle about the origin (e.g. the clearance), if any.
    pub circle: Option<f64>,
}

/// Writes orbit panels side by side with equal axis scales in each panel.
pub fn write_orbits_png(
    title: &str,
    x_label: &str,
    y_label: &str,
    panels: &[OrbitPanel],
    path: &Path,
) -> Result<(), SimError> {
    register_font();
    let err = output_error(path);
    let n = panels.len().max(1);
    let panel_size = 420u32;
    let size = (panel_size * n as u32, panel_size + 60);
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let root = root.titled(title, (FONT_FAMILY, 24)).map_err(|e| err(&e))?;
    let areas = root.split_evenly((1, n));
    let (margin, x_area, y_area) = (12u32, 45u32, 70u32);
    for (panel, area) in panels.iter().zip(&areas) {
        let inner = area
            .titled(&panel.title, (FONT_FAMILY, 18))
            .map_err(|e| err(&e))?;
        let (w, h) = inner.dim_in_pixel();
        let plot_w = w.saturating_sub(2 * margin + y_area).max(10) as f64;
        let plot_h = h.saturating_sub(2 * margin + x_area).max(10) as f64;
        let (mut lo_x, mut hi_x, mut lo_y, mut hi_y) = panel.points.iter().fold(
            (
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
            ),
            |(a, b, c, d), &(x, y)| (a.min(x), b.max(x), c.min(y), d.max(y)),
        );
        if let Some(r) = panel.circle {
            lo_x = lo_x.min(-r);
            hi_x = hi_x.max(r);
            lo_y = lo_y.min(-r);
            hi_y = hi_y.max(r);
        }
        if !(lo_x.is_finite() && lo_y.is_finite()) {
            (lo_x, hi_x, lo_y, hi_y) = (-1.0, 1.0, -1.0, 1.0);
        }
        // Same data units per pixel on both axes, 5 % space around the data.
        let per_px = ((hi_x - lo_x) / plot_w)
            .max((hi_y - lo_y) / plot_h)
            .max(f64::MIN_POSITIVE)
            * 1.1;
        let (cx, cy) = (0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y));
        let (hx, hy) = (0.5 * per_px * plot_w, 0.5 * per_px * plot_h);
        let mut ctx = ChartBuilder::on(&inner)
            .margin(margin)
            .x_label_area_size(x_area)
            .y_label_area_size(y_area)
            .build_cartesian_2d(cx - hx..cx + hx, cy - hy..cy + hy)
            .map_err(|e| err(&e))?;
        ctx.configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .x_labels(5)
            .y_labels(5)
            .label_style((FONT_FAMILY, 14))
            .axis_desc_style((FONT_FAMILY, 16))
            .light_line_style(RGBColor(235, 235, 235))
            .x_label_formatter(&|v| tick_label(*v))
            .y_label_formatter(&|v| tick_label(*v))
            .draw()
            .map_err(|e| err(&e))?;
        if let Some(r) = panel.circle {
            let circle = (0..=180).map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 180.0;
                (r * a.cos(), r * a.sin())
            });
            ctx.draw_series(LineSeries::new(
                circle,
                RGBColor(150, 150, 150).stroke_width(1),
            ))
            .map_err(|e| err(&e))?;
        }
        ctx.draw_series(LineSeries::new(
            panel.points.iter().copied(),
            RGBColor(31, 119, 180).stroke_width(1),
        ))
        .map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// Points `(x, y)` of a line in drawing order.
pub type Polyline = Vec<(f64, f64)>;

/// Lower and upper bounds of `(x, y)` points in at most `buckets` runs of consecutive points:
/// for each run, the mean `x` with the lowest and with the highest `y`. A fast oscillation
/// (an orbit seen in its eccentricity) then draws as the outline of its band instead of a
/// dense zig-zag. Fewer points than buckets are returned as they are, twice.
pub fn min_max_bounds(points: &[(f64, f64)], buckets: usize) -> (Polyline, Polyline) {
    let buckets = buckets.max(1);
    if points.len() <= buckets {
        return (points.to_vec(), points.to_vec());
    }
    let size = points.len().div_ceil(buckets);
    points
        .chunks(size)
        .map(|chunk| {
            let x = chunk.iter().map(|p| p.0).sum::<f64>() / chunk.len() as f64;
            let (lo, hi) = chunk
                .iter()
                .map(|p| p.1)
                .filter(|y| y.is_finite())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
                    (lo.min(y), hi.max(y))
                });
            ((x, lo), (x, hi))
        })
        .filter(|(lo, _)| lo.1.is_finite())
        .unzip()
}
