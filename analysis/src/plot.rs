//! Plots as PNG and SVG with `plotters`.
//!
//! Text goes through plotters' `ab_glyph` renderer with DejaVu Sans compiled
//! into the crate (`fonts/`, its licence beside it): no system font library
//! (fontconfig, FreeType) is needed at build or run time, and the same
//! figure comes out on every machine.

use crate::table::sig;
use crate::AnalysisError;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// Legend corner of a [`LinePlot`].
pub use plotters::chart::SeriesLabelPosition;

const FONT: &[u8] = include_bytes!("../fonts/DejaVuSans.ttf");
const FAMILY: &str = "sans-serif";
const SIZE: (u32, u32) = (1000, 650);

fn ensure_font() -> Result<(), AnalysisError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok =
        *REGISTERED.get_or_init(|| plotters::style::register_font(FAMILY, FontStyle::Normal, FONT).is_ok());
    if ok {
        Ok(())
    } else {
        Err(AnalysisError::Invalid(
            "plot: the built-in DejaVu Sans font could not be loaded".into(),
        ))
    }
}

/// One named line of (x, y) points; non-finite points are left out.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    /// Palette index (series sharing one colour, e.g. true and estimated).
    pub color: usize,
    /// Line width in pixels.
    pub width: u32,
}

impl Series {
    /// A 2-pixel line in palette colour `color`.
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>, color: usize) -> Self {
        Self {
            name: name.into(),
            points,
            color,
            width: 2,
        }
    }
}

/// A line plot.
#[derive(Clone, Debug, PartialEq)]
pub struct LinePlot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Plot x on a log10 axis (ticks labelled with the value).
    pub log10_x: bool,
    /// Mark each point with a dot.
    pub markers: bool,
    /// Fixed y range (values outside are clamped to it); automatic when None.
    pub y_range: Option<(f64, f64)>,
    /// Where the legend goes (away from the data).
    pub legend: SeriesLabelPosition,
}

/// A histogram of several samples over common bins.
#[derive(Clone, Debug, PartialEq)]
pub struct Histogram {
    pub title: String,
    pub x_label: String,
    pub samples: Vec<(String, Vec<f64>)>,
    pub bins: usize,
}

fn range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return None;
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.05 * lo.abs().max(1e-3)
    };
    Some((lo - pad, hi + pad))
}

fn err<E: std::fmt::Display>(path: &Path) -> impl Fn(E) -> AnalysisError + '_ {
    move |e| AnalysisError::io(path, format!("plot: {e}"))
}

fn draw_lines<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    p: &LinePlot,
    path: &Path,
) -> Result<(), AnalysisError>
where
    DB::ErrorType: 'static,
{
    let e = err(path);
    let tx = |x: f64| if p.log10_x { x.log10() } else { x };
    let pts: Vec<Vec<(f64, f64)>> = p
        .series
        .iter()
        .map(|s| {
            s.points
                .iter()
                .map(|&(x, y)| (tx(x), y))
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .collect()
        })
        .collect();
    let all = || pts.iter().flatten();
    let y_auto = p.y_range.or_else(|| range(all().map(|p| p.1)));
    let (Some((x0, x1)), Some((y0, y1))) = (range(all().map(|p| p.0)), y_auto) else {
        return Err(AnalysisError::Invalid(format!(
            "plot {}: no finite point to draw",
            path.display()
        )));
    };
    root.fill(&WHITE).map_err(&e)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(&p.title, (FAMILY, 22))
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(&e)?;
    let log = p.log10_x;
    let (sx, sy) = (x1 - x0, y1 - y0);
    let fmt_x = move |v: &f64| if log { sig(10f64.powf(*v), 2) } else { tick(*v, sx) };
    let fmt_y = move |v: &f64| tick(*v, sy);
    chart
        .configure_mesh()
        .x_desc(&p.x_label)
        .y_desc(&p.y_label)
        .label_style((FAMILY, 15))
        .axis_desc_style((FAMILY, 17))
        .x_label_formatter(&fmt_x)
        .y_label_formatter(&fmt_y)
        .draw()
        .map_err(&e)?;
    for (s, pts) in p.series.iter().zip(&pts) {
        let color = Palette99::pick(s.color).to_rgba();
        let width = s.width.max(1);
        let clamped = pts.iter().map(|&(x, y)| (x, y.clamp(y0, y1)));
        chart
            .draw_series(LineSeries::new(clamped, color.stroke_width(width)))
            .map_err(&e)?
            .label(s.name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 22, y)], color.stroke_width(width)));
        if p.markers {
            chart
                .draw_series(
                    pts.iter()
                        .filter(|q| q.1 >= y0 && q.1 <= y1)
                        .map(|&q| Circle::new(q, 3, color.filled())),
                )
                .map_err(&e)?;
        }
    }
    chart
        .configure_series_labels()
        .label_font((FAMILY, 14))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(p.legend.clone())
        .draw()
        .map_err(&e)?;
    root.present().map_err(&e)?;
    Ok(())
}

fn draw_histogram<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    h: &Histogram,
    path: &Path,
) -> Result<(), AnalysisError>
where
    DB::ErrorType: 'static,
{
    let e = err(path);
    let Some((x0, x1)) = range(h.samples.iter().flat_map(|(_, v)| v.iter().copied())) else {
        return Err(AnalysisError::Invalid(format!(
            "histogram {}: no finite value",
            path.display()
        )));
    };
    let bins = h.bins.max(1);
    let width = (x1 - x0) / bins as f64;
    let counts: Vec<Vec<usize>> = h
        .samples
        .iter()
        .map(|(_, v)| {
            let mut c = vec![0usize; bins];
            for x in v.iter().filter(|x| x.is_finite()) {
                c[(((x - x0) / width) as usize).min(bins - 1)] += 1;
            }
            c
        })
        .collect();
    let top = counts.iter().flatten().copied().max().unwrap_or(1).max(1) as f64 * 1.1;
    root.fill(&WHITE).map_err(&e)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(&h.title, (FAMILY, 22))
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, 0f64..top)
        .map_err(&e)?;
    chart
        .configure_mesh()
        .x_desc(&h.x_label)
        .y_desc("runs")
        .label_style((FAMILY, 15))
        .axis_desc_style((FAMILY, 17))
        .x_label_formatter(&|v: &f64| tick(*v, x1 - x0))
        .y_label_formatter(&|v: &f64| format!("{v:.0}"))
        .draw()
        .map_err(&e)?;
    for (i, ((name, _), c)) in h.samples.iter().zip(&counts).enumerate() {
        let color = Palette99::pick(i).to_rgba();
        // The outline of the bars as one step line, so several samples stay readable.
        let mut outline = vec![(x0, 0.0)];
        for (b, n) in c.iter().enumerate() {
            let xa = x0 + b as f64 * width;
            outline.push((xa, *n as f64));
            outline.push((xa + width, *n as f64));
        }
        outline.push((x1, 0.0));
        chart
            .draw_series(LineSeries::new(outline, color.stroke_width(2)))
            .map_err(&e)?
            .label(name.as_str())
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 16, y + 6)], color.filled()));
    }
    chart
        .configure_series_labels()
        .label_font((FAMILY, 14))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(&e)?;
    root.present().map_err(&e)?;
    Ok(())
}

/// A tick label with as many decimals as an axis spanning `span` needs.
fn tick(v: f64, span: f64) -> String {
    let decimals = (2 - span.abs().max(1e-12).log10().floor() as i64).clamp(0, 8) as usize;
    let s = format!("{v:.decimals$}");
    // "-0.00" is zero.
    if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// Write `DIR/STEM.png` and `DIR/STEM.svg`; returns both paths.
pub fn line_plot(dir: &Path, stem: &str, p: &LinePlot) -> Result<Vec<PathBuf>, AnalysisError> {
    ensure_font()?;
    let png = dir.join(format!("{stem}.png"));
    draw_lines(BitMapBackend::new(&png, SIZE).into_drawing_area(), p, &png)?;
    let svg = dir.join(format!("{stem}.svg"));
    draw_lines(SVGBackend::new(&svg, SIZE).into_drawing_area(), p, &svg)?;
    Ok(vec![png, svg])
}

/// Write `DIR/STEM.png` and `DIR/STEM.svg`; returns both paths.
pub fn histogram(dir: &Path, stem: &str, h: &Histogram) -> Result<Vec<PathBuf>, AnalysisError> {
    ensure_font()?;
    let png = dir.join(format!("{stem}.png"));
    draw_histogram(BitMapBackend::new(&png, SIZE).into_drawing_area(), h, &png)?;
    let svg = dir.join(format!("{stem}.svg"));
    draw_histogram(SVGBackend::new(&svg, SIZE).into_drawing_area(), h, &svg)?;
    Ok(vec![png, svg])
}
