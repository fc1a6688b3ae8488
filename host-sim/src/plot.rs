//! Plotting helpers shared by the commands: the bundled font and a simple line chart written
//! to PNG.
//!
//! Text is drawn with DejaVu Sans, compiled into the binary (`assets/DejaVuSans.ttf`, free
//! licence in `assets/DejaVuSans.LICENSE`), so plots render on machines without fonts.

use std::path::Path;
use std::sync::Once;

use plotters::prelude::*;

use crate::SimError;

/// Font family name under which the bundled font is registered.
pub const FONT_FAMILY: &str = "sans-serif";

static FONT_BYTES: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// Registers the bundled DejaVu Sans as [`FONT_FAMILY`] (idempotent; called by
/// [`write_png`]).
pub fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The bytes are a valid TrueType font checked in with the sources.
        let _ = plotters::style::register_font(FONT_FAMILY, FontStyle::Normal, FONT_BYTES);
    });
}

/// 24-bit colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rgb(pub u8, pub u8, pub u8);

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SeriesStyle {
    /// Solid polyline.
    Line,
    /// Dashed polyline.
    Dashed,
    /// Filled circles at the points, no line.
    Markers,
}

/// One data series of a [`LineChart`].
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Legend entry; `None` draws the series without a legend entry.
    pub label: Option<String>,
    /// `(x, y)` points in drawing order.
    pub points: Vec<(f64, f64)>,
    /// Colour.
    pub color: Rgb,
    /// Drawing style.
    pub style: SeriesStyle,
}

/// A 2D chart of line or marker series with linear axes.
#[derive(Clone, Debug, PartialEq)]
pub struct LineChart {
    /// Title above the plot.
    pub title: String,
    /// x-axis label (with unit).
    pub x_label: String,
    /// y-axis label (with unit).
    pub y_label: String,
    /// Data series.
    pub series: Vec<Series>,
    /// x range; `None`: the data range.
    pub x_range: Option<(f64, f64)>,
    /// y range; `None`: the data range.
    pub y_range: Option<(f64, f64)>,
}

fn data_range(chart: &LineChart, pick: impl Fn(&(f64, f64)) -> f64) -> (f64, f64) {
    let (lo, hi) = chart
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .map(pick)
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        (0.0, 1.0)
    } else if hi - lo <= 0.0 {
        (lo - 0.5, hi + 0.5)
    } else {
        (lo, hi)
    }
}

/// Axis tick text: plain decimals without trailing zeros, exponent form outside 1e-3..1e6.
pub fn tick_label(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    if !(1e-3..1e6).contains(&v.abs()) {
        return format!("{v:.2e}");
    }
    let s = format!("{v:.3}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// Draws `chart` into a PNG of `size` pixels (width, height) at `path`.
pub fn write_png(chart: &LineChart, path: &Path, size: (u32, u32)) -> Result<(), SimError> {
    register_font();
    let err = |e: &dyn std::fmt::Display| SimError::output(path.display(), e);
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (x0, x1) = chart.x_range.unwrap_or_else(|| data_range(chart, |p| p.0));
    let (y0, y1) = chart.y_range.unwrap_or_else(|| data_range(chart, |p| p.1));
    let mut ctx = ChartBuilder::on(&root)
        .caption(&chart.title, (FONT_FAMILY, 26))
        .margin(16)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| err(&e))?;
    ctx.configure_mesh()
        .x_desc(chart.x_label.as_str())
        .y_desc(chart.y_label.as_str())
        .label_style((FONT_FAMILY, 16))
        .axis_desc_style((FONT_FAMILY, 18))
        .light_line_style(RGBColor(235, 235, 235))
        .x_label_formatter(&|v| tick_label(*v))
        .y_label_formatter(&|v| tick_label(*v))
        .draw()
        .map_err(|e| err(&e))?;
    let mut any_label = false;
    for s in &chart.series {
        let color = RGBColor(s.color.0, s.color.1, s.color.2);
        let pts = s.points.iter().copied();
        let anno = match s.style {
            SeriesStyle::Line => ctx.draw_series(LineSeries::new(pts, color.stroke_width(2))),
            SeriesStyle::Dashed => {
                ctx.draw_series(DashedLineSeries::new(pts, 8, 5, color.stroke_width(2)))
            }
            SeriesStyle::Markers => ctx.draw_series(pts.map(|p| Circle::new(p, 5, color.filled()))),
        }
        .map_err(|e| err(&e))?;
        if let Some(label) = &s.label {
            any_label = true;
            let style = s.style;
            anno.label(label.as_str())
                .legend(move |(x, y)| match style {
                    SeriesStyle::Markers => Circle::new((x + 10, y), 5, color.filled()).into_dyn(),
                    _ => PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                        .into_dyn(),
                });
        }
    }
    if any_label {
        ctx.configure_series_labels()
            .label_font((FONT_FAMILY, 16))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperLeft)
            .draw()
            .map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_labels() {
        assert_eq!(tick_label(2000.0), "2000");
        assert_eq!(tick_label(0.25), "0.25");
        assert_eq!(tick_label(0.0), "0");
        assert_eq!(tick_label(2.5e7), "2.50e7");
    }
}
