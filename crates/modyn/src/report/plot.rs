//! Line plots as SVG and PNG, for the time series and trajectories of a simulation.
//!
//! A [`Figure`] is a stack of [`Panel`]s (like MATLAB's `subplot(n,1,k)`), each with a title,
//! axis labels (put the unit in the label, e.g. `"time [s]"`), a grid and, when it holds more
//! than one [`Series`], a legend to the right of the axes, where it never hides data.
//!
//! Only the SVG backend of plotters is used and no font library is needed to draw: text is laid
//! out with a conservative estimate of glyph widths and left to the SVG viewer to render. The PNG
//! of a figure is that SVG rasterised ([`svg_to_png`]), so both show the same drawing.
//!
//! Long series are decimated before drawing: per pixel column the first, lowest, highest and
//! last point of each run are kept, which preserves the drawn shape (including spikes) while
//! keeping the SVG small.

mod png;

use std::path::{Path, PathBuf};

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
pub use png::{png_font_warning, svg_to_png};

/// One line on a panel.
#[derive(Debug, Clone, Copy)]
pub struct Series<'a> {
    /// Name shown in the legend (the legend appears when a panel has more than one series).
    pub label: &'a str,
    /// Abscissae, e.g. time in seconds; same length as `y`, all finite.
    pub x: &'a [f64],
    /// Ordinates; same length as `x`, all finite.
    pub y: &'a [f64],
}

/// One set of axes.
#[derive(Debug, Clone)]
pub struct Panel<'a> {
    /// Title above the axes.
    pub title: &'a str,
    /// Label of the horizontal axis, with its unit, e.g. `"time [s]"`.
    pub x_label: &'a str,
    /// Label of the vertical axis, with its unit, e.g. `"speed [m/s]"`.
    pub y_label: &'a str,
    /// The lines drawn on these axes (at least one).
    pub series: Vec<Series<'a>>,
    /// Draw one data unit with the same length on both axes (for x–y trajectories): the shorter
    /// range is enlarged around its centre.
    pub equal_axes: bool,
}

/// A figure: panels stacked vertically (like MATLAB `subplot(n,1,k)`), one SVG (and PNG) file.
#[derive(Debug, Clone)]
pub struct Figure<'a> {
    /// The panels, top to bottom (at least one).
    pub panels: Vec<Panel<'a>>,
    /// Width of the figure in pixels (200 to 20 000).
    pub width_px: u32,
    /// Height of each panel in pixels (120 to 20 000); the figure is `panels.len()` times this.
    pub panel_height_px: u32,
}

/// A figure could not be drawn or written.
///
/// Panels and series are numbered from 1 in the order they appear in the [`Figure`].
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// The figure has no panels.
    #[error("the figure has no panels")]
    NoPanels,
    /// A panel has no series.
    #[error("panel {panel_number} \"{panel}\" has no series")]
    NoSeries {
        /// Position of the panel, from 1.
        panel_number: usize,
        /// Title of the panel.
        panel: String,
    },
    /// A series has no points.
    #[error("panel {panel_number} \"{panel}\", series {series_number} \"{series}\": no data points")]
    EmptySeries {
        /// Position of the panel, from 1.
        panel_number: usize,
        /// Title of the panel.
        panel: String,
        /// Position of the series in its panel, from 1.
        series_number: usize,
        /// Label of the series.
        series: String,
    },
    /// The x and y slices of a series differ in length.
    #[error(
        "panel {panel_number} \"{panel}\", series {series_number} \"{series}\": \
         x has {x_len} values but y has {y_len}"
    )]
    LengthMismatch {
        /// Position of the panel, from 1.
        panel_number: usize,
        /// Title of the panel.
        panel: String,
        /// Position of the series in its panel, from 1.
        series_number: usize,
        /// Label of the series.
        series: String,
        /// Length of `x`.
        x_len: usize,
        /// Length of `y`.
        y_len: usize,
    },
    /// A value is NaN or infinite.
    #[error(
        "panel {panel_number} \"{panel}\", series {series_number} \"{series}\": \
         {axis}[{index}] is {value}, not a finite number"
    )]
    NonFinite {
        /// Position of the panel, from 1.
        panel_number: usize,
        /// Title of the panel.
        panel: String,
        /// Position of the series in its panel, from 1.
        series_number: usize,
        /// Label of the series.
        series: String,
        /// `"x"` or `"y"`.
        axis: &'static str,
        /// Index of the first offending value (from 0, as in the slice).
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// The data of a panel spans a range too large to be represented (near `f64::MAX`).
    #[error("panel {panel_number} \"{panel}\": the data range is too large to plot")]
    RangeTooLarge {
        /// Position of the panel, from 1.
        panel_number: usize,
        /// Title of the panel.
        panel: String,
    },
    /// The figure size is out of the supported range.
    #[error(
        "figure size {width_px} px wide, {panel_height_px} px per panel, {panels} panel(s) \
         is out of range (width {min_w}..={max} px, panel height {min_h}..={max} px, \
         total height at most {max_total} px)",
        min_w = MIN_WIDTH,
        min_h = MIN_PANEL_HEIGHT,
        max = MAX_SIDE,
        max_total = MAX_TOTAL_HEIGHT
    )]
    InvalidSize {
        /// Requested width.
        width_px: u32,
        /// Requested height of one panel.
        panel_height_px: u32,
        /// Number of panels.
        panels: usize,
    },
    /// After the title, labels and legend there is too little room left for the axes.
    #[error(
        "panel {panel_number} \"{panel}\": only {plot_width_px}x{plot_height_px} px are left \
         for the axes; make the figure larger or the labels shorter"
    )]
    TooSmall {
        /// Position of the panel, from 1.
        panel_number: usize,
        /// Title of the panel.
        panel: String,
        /// Width left for the axes.
        plot_width_px: i64,
        /// Height left for the axes.
        plot_height_px: i64,
    },
    /// plotters reported an error while drawing.
    #[error("drawing the figure failed: {0}")]
    Drawing(String),
    /// The SVG could not be rasterised as PNG.
    #[error("making the PNG of the plot failed: {0}")]
    Rasterize(String),
    /// The SVG or PNG file could not be written.
    #[error("writing the plot: {0}")]
    Output(#[from] crate::io::OutputError),
}

/// Renders `figure` and returns the SVG document as text.
pub fn render_svg(figure: &Figure) -> Result<String, PlotError> {
    render(figure).map(|(svg, _)| svg)
}

/// Renders `figure` and writes the SVG document to `path` atomically (see
/// [`crate::io::write_atomic`]).
pub fn write_svg(path: &Path, figure: &Figure) -> Result<(), PlotError> {
    let svg = render_svg(figure)?;
    crate::io::write_atomic(path, svg.as_bytes())?;
    Ok(())
}

/// Renders `figure` and returns it as PNG file bytes: the SVG of [`render_svg`] rasterised at
/// one pixel per SVG pixel on white (see [`svg_to_png`]).
pub fn render_png(figure: &Figure) -> Result<Vec<u8>, PlotError> {
    svg_to_png(&render_svg(figure)?)
}

/// The PNG that [`write_svg_and_png`] writes beside the SVG `svg_path`: the same path with the
/// extension `png`.
pub fn png_path(svg_path: &Path) -> PathBuf {
    svg_path.with_extension("png")
}

/// Renders `figure` once and writes it as SVG to `svg_path` and as PNG to [`png_path`]`(svg_path)`,
/// each atomically; returns the two paths, SVG first.
pub fn write_svg_and_png(svg_path: &Path, figure: &Figure) -> Result<[PathBuf; 2], PlotError> {
    let svg = render_svg(figure)?;
    let png = svg_to_png(&svg)?;
    let png_path = png_path(svg_path);
    crate::io::write_atomic(svg_path, svg.as_bytes())?;
    crate::io::write_atomic(&png_path, &png)?;
    Ok([svg_path.to_path_buf(), png_path])
}

/// Writes each `(name, figure)` as `{stem}-{name}.svg` and `{stem}-{name}.png` in `dir`; returns
/// the paths written, each SVG followed by its PNG.
pub fn write_figures(dir: &Path, stem: &str, figures: &[(&str, Figure)]) -> Result<Vec<PathBuf>, PlotError> {
    let mut written = Vec::with_capacity(2 * figures.len());
    for (name, figure) in figures {
        written.extend(write_svg_and_png(&dir.join(format!("{stem}-{name}.svg")), figure)?);
    }
    Ok(written)
}

// ---------------------------------------------------------------------------------------------
// Style and layout constants (pixels).

const MIN_WIDTH: u32 = 200;
const MIN_PANEL_HEIGHT: u32 = 120;
const MAX_SIDE: u32 = 20_000;
const MAX_TOTAL_HEIGHT: u64 = 200_000;

const FONT: &str = "sans-serif";
const TITLE_PX: f64 = 18.0;
const DESC_PX: f64 = 16.0;
const TICK_PX: f64 = 14.0;
const LEGEND_PX: f64 = 14.0;
/// Outer padding of a panel.
const PAD: i32 = 8;
/// Length of the (outward) tick marks; plotters puts tick labels twice this far from the axis.
const TICK_LEN: i32 = 5;
const LABEL_DIST: i32 = 2 * TICK_LEN;
const LINE_WIDTH: u32 = 2;
/// Relative margin added on each side of the data range.
const MARGIN: f64 = 0.05;
const MAX_TICKS: usize = 12;
/// Smallest distance between y tick marks.
const MIN_Y_TICK_SPACING: f64 = 36.0;
/// Smallest distance between x tick marks, and the smallest gap between x tick labels.
const MIN_X_TICK_SPACING: f64 = 50.0;
const MIN_X_LABEL_GAP: f64 = 20.0;
/// Legend geometry.
const LEGEND_GAP: i32 = 12;
const LEGEND_INNER: i32 = 8;
const LEGEND_SWATCH: i32 = 28;
const LEGEND_ROW: i32 = 22;
/// Smallest plotting area accepted.
const MIN_PLOT_W: i64 = 40;
const MIN_PLOT_H: i64 = 30;

/// MATLAB's default line colours.
const PALETTE: [RGBColor; 7] = [
    RGBColor(0, 114, 189),
    RGBColor(217, 83, 25),
    RGBColor(237, 177, 32),
    RGBColor(126, 47, 142),
    RGBColor(119, 172, 48),
    RGBColor(77, 190, 238),
    RGBColor(162, 20, 47),
];
const TEXT_COLOR: RGBColor = RGBColor(38, 38, 38);
const GRID_COLOR: RGBColor = RGBColor(222, 222, 222);
const AXIS_COLOR: RGBColor = RGBColor(38, 38, 38);
const LEGEND_BORDER: RGBColor = RGBColor(160, 160, 160);

/// The font size to hand to plotters so that the SVG says `font-size="px"`: the SVG backend
/// divides the size by 1.24.
fn font_size(px: f64) -> f64 {
    let mut s = px * 1.24;
    for _ in 0..4 {
        let got = s / 1.24;
        if got == px {
            break;
        }
        s = if got < px { s.next_up() } else { s.next_down() };
    }
    s
}

/// A conservative estimate of the width of `text` at `px` pixels in a common sans-serif font
/// (DejaVu Sans is among the widest).
fn text_width(text: &str, px: f64) -> f64 {
    let em: f64 = text
        .chars()
        .map(|c| match c {
            '0'..='9' => 0.64,
            '.' | ',' | ':' | ';' | '|' | '\'' | '!' | 'i' | 'j' | 'l' | ' ' => 0.33,
            '-' | '(' | ')' | '[' | ']' | '{' | '}' | 'f' | 't' | 'r' | '/' => 0.42,
            'm' | 'w' | 'M' | 'W' | '%' => 0.98,
            'A'..='Z' => 0.74,
            'a'..='z' | '+' | '=' | '<' | '>' | '_' | '*' | '^' => 0.62,
            _ => 0.8,
        })
        .sum();
    em * px
}

/// Height reserved for one line of text at `px` pixels.
fn text_height(px: f64) -> f64 {
    (px * 1.25).ceil()
}

// ---------------------------------------------------------------------------------------------
// Validation and ranges.

/// Smallest and largest x and y over all series of a panel.
#[derive(Debug, Clone, Copy)]
struct Bounds {
    x: (f64, f64),
    y: (f64, f64),
}

fn validate_panel(panel: &Panel, panel_number: usize) -> Result<Bounds, PlotError> {
    if panel.series.is_empty() {
        return Err(PlotError::NoSeries { panel_number, panel: panel.title.to_owned() });
    }
    let mut b = Bounds { x: (f64::INFINITY, f64::NEG_INFINITY), y: (f64::INFINITY, f64::NEG_INFINITY) };
    for (k, s) in panel.series.iter().enumerate() {
        let series_number = k + 1;
        if s.x.len() != s.y.len() {
            return Err(PlotError::LengthMismatch {
                panel_number,
                panel: panel.title.to_owned(),
                series_number,
                series: s.label.to_owned(),
                x_len: s.x.len(),
                y_len: s.y.len(),
            });
        }
        if s.x.is_empty() {
            return Err(PlotError::EmptySeries {
                panel_number,
                panel: panel.title.to_owned(),
                series_number,
                series: s.label.to_owned(),
            });
        }
        for (axis, values, range) in [("x", s.x, &mut b.x), ("y", s.y, &mut b.y)] {
            for (index, &value) in values.iter().enumerate() {
                if !value.is_finite() {
                    return Err(PlotError::NonFinite {
                        panel_number,
                        panel: panel.title.to_owned(),
                        series_number,
                        series: s.label.to_owned(),
                        axis,
                        index,
                        value,
                    });
                }
                range.0 = range.0.min(value);
                range.1 = range.1.max(value);
            }
        }
    }
    Ok(b)
}

/// The data range `lo..=hi` widened by [`MARGIN`] on each side; a (nearly) flat range becomes
/// ±10 % around its value (±1 around zero). Returns `None` if the result is not finite.
fn padded_range(lo: f64, hi: f64) -> Option<(f64, f64)> {
    let span = hi - lo;
    let mag = lo.abs().max(hi.abs());
    let r = if span <= mag * 1e-12 || mag < 1e-300 {
        let c = 0.5 * lo + 0.5 * hi;
        let half = if mag < 1e-300 { 1.0 } else { 0.1 * mag };
        (c - half, c + half)
    } else {
        (lo - MARGIN * span, hi + MARGIN * span)
    };
    (r.0.is_finite() && r.1.is_finite() && r.1 - r.0 > 0.0 && (r.1 - r.0).is_finite()).then_some(r)
}

/// Enlarges the shorter of the ranges around its centre so that both axes have the same data
/// units per pixel. plotters maps a range onto `n - 1` pixel steps of an `n`-pixel-wide area.
fn equalize_ranges(x: (f64, f64), y: (f64, f64), plot_w: u32, plot_h: u32) -> ((f64, f64), (f64, f64)) {
    let wx = f64::from(plot_w.max(2) - 1);
    let wy = f64::from(plot_h.max(2) - 1);
    let sx = (x.1 - x.0) / wx;
    let sy = (y.1 - y.0) / wy;
    let widen = |r: (f64, f64), steps: f64, s: f64| {
        let c = 0.5 * r.0 + 0.5 * r.1;
        let half = 0.5 * s * steps;
        (c - half, c + half)
    };
    if sx > sy { (x, widen(y, wy, sx)) } else { (widen(x, wx, sy), y) }
}

/// The axis ranges of a panel whose plotting area is `plot_w` × `plot_h` pixels.
fn axis_ranges(bounds: Bounds, equal_axes: bool, plot_w: u32, plot_h: u32) -> Option<((f64, f64), (f64, f64))> {
    let x = padded_range(bounds.x.0, bounds.x.1)?;
    let y = padded_range(bounds.y.0, bounds.y.1)?;
    let (x, y) = if equal_axes { equalize_ranges(x, y, plot_w, plot_h) } else { (x, y) };
    let ok = |r: (f64, f64)| r.0.is_finite() && r.1.is_finite() && (r.1 - r.0).is_finite();
    (ok(x) && ok(y)).then_some((x, y))
}

// ---------------------------------------------------------------------------------------------
// Ticks.

/// How tick values are written.
#[derive(Debug, Clone, Copy, PartialEq)]
enum TickFormat {
    /// Fixed point with this many decimals.
    Fixed(usize),
    /// Scientific (`1.5e-6`) with this many mantissa decimals.
    Sci(usize),
}

/// Formats tick values compactly, all with the same number of digits.
#[derive(Debug, Clone, Copy)]
struct TickFormatter {
    format: TickFormat,
    /// Values closer than this to zero are written as zero (never `-0`).
    zero: f64,
}

impl TickFormatter {
    fn for_ticks(ticks: &[f64]) -> Self {
        let step = ticks.windows(2).map(|w| (w[1] - w[0]).abs()).filter(|d| *d > 0.0).fold(f64::INFINITY, f64::min);
        let max_abs = ticks.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let step = if step.is_finite() {
            step
        } else if max_abs > 0.0 {
            max_abs
        } else {
            1.0
        };
        let tol = step * 1e-3;
        let zero = step * 1e-6;
        let fits = |fmt: TickFormat| {
            ticks.iter().all(|&v| {
                let v = if v.abs() < zero { 0.0 } else { v };
                let text = Self { format: fmt, zero }.format(v);
                text.parse::<f64>().is_ok_and(|p| (p - v).abs() <= tol)
            })
        };
        let fixed = (max_abs < 1e15).then(|| (0..=17).map(TickFormat::Fixed).find(|f| fits(*f))).flatten();
        let sci = (0..=16).map(TickFormat::Sci).find(|f| fits(*f));
        let width = |f: TickFormat| ticks.iter().map(|&v| Self { format: f, zero }.format(v).len()).max().unwrap_or(0);
        // Fixed point unless it gets long and scientific notation is shorter.
        let format = match (fixed, sci) {
            (Some(f), Some(s)) => {
                if width(f) <= width(s).max(7) {
                    f
                } else {
                    s
                }
            }
            (Some(f), None) => f,
            (None, Some(s)) => s,
            (None, None) => TickFormat::Sci(6),
        };
        Self { format, zero }
    }

    fn format(&self, v: f64) -> String {
        let v = if v.abs() < self.zero { 0.0 } else { v };
        match self.format {
            TickFormat::Fixed(d) => format!("{v:.d$}"),
            TickFormat::Sci(_) if v == 0.0 => "0".to_owned(),
            TickFormat::Sci(d) => format!("{v:.d$e}"),
        }
    }
}

/// The ticks of one axis: how many plotters should aim for, and how they are written.
#[derive(Debug, Clone)]
struct Ticks {
    max_points: usize,
    formatter: TickFormatter,
    labels: Vec<String>,
}

impl Ticks {
    fn widest(&self) -> f64 {
        self.labels.iter().map(|l| text_width(l, TICK_PX)).fold(0.0, f64::max)
    }
}

/// Chooses the densest ticks (the same values plotters will draw) whose spacing on an axis
/// of `length_px` pixels is at least `needed(labels)` pixels.
fn choose_ticks(range: (f64, f64), length_px: u32, needed: impl Fn(&[String]) -> f64) -> Ticks {
    let coord = RangedCoordf64::from(range.0..range.1);
    let span = range.1 - range.0;
    let steps = f64::from(length_px.max(2) - 1);
    let make = |n: usize| {
        let values = coord.key_points(n);
        let formatter = TickFormatter::for_ticks(&values);
        let labels: Vec<String> = values.iter().map(|v| formatter.format(*v)).collect();
        (values, Ticks { max_points: n, formatter, labels })
    };
    for n in (2..=MAX_TICKS).rev() {
        let (values, ticks) = make(n);
        if values.len() < 2 {
            continue;
        }
        let spacing = (values[1] - values[0]).abs() / span * steps;
        if spacing >= needed(&ticks.labels) {
            return ticks;
        }
    }
    make(2).1
}

fn choose_x_ticks(range: (f64, f64), plot_w: u32) -> Ticks {
    choose_ticks(range, plot_w, |labels| {
        let widest = labels.iter().map(|l| text_width(l, TICK_PX)).fold(0.0, f64::max);
        (widest + MIN_X_LABEL_GAP).max(MIN_X_TICK_SPACING)
    })
}

fn choose_y_ticks(range: (f64, f64), plot_h: u32) -> Ticks {
    choose_ticks(range, plot_h, |_| MIN_Y_TICK_SPACING.max(2.0 * TICK_PX))
}

// ---------------------------------------------------------------------------------------------
// Layout.

/// Where everything of one panel goes, in pixels relative to the panel.
#[derive(Debug, Clone)]
struct Layout {
    /// Space above the plotting area (title).
    top: i32,
    /// Width of the area left of the plotting area, after [`PAD`]: y label and tick labels.
    left: i32,
    /// Height of the area under the plotting area, before [`PAD`]: tick labels and x label.
    bottom: i32,
    /// Space right of the plotting area: room for the last x tick label, and the legend.
    right: i32,
    /// Width of the legend box (0 if there is no legend).
    legend_w: i32,
    /// Height of one legend row.
    legend_row: i32,
    /// Legend labels, shortened to fit.
    legend_labels: Vec<String>,
    plot_w: u32,
    plot_h: u32,
    x_range: (f64, f64),
    y_range: (f64, f64),
    x_ticks: Ticks,
    y_ticks: Ticks,
}

/// Shortens `text` with an ellipsis so that it is at most `max_w` pixels wide at `px`.
fn fit_text(text: &str, px: f64, max_w: f64) -> String {
    if text_width(text, px) <= max_w {
        return text.to_owned();
    }
    let mut out: String = text.chars().collect();
    while !out.is_empty() && text_width(&out, px) + text_width("…", px) > max_w {
        out.pop();
    }
    out.push('…');
    out
}

/// Lays out one panel of `width` × `height` pixels. The areas left and right of the plotting
/// area are at least `min_left` and `min_right` wide (used to align the panels of a figure).
#[allow(clippy::too_many_arguments)]
fn layout_panel(
    panel: &Panel,
    panel_number: usize,
    bounds: Bounds,
    width: u32,
    height: u32,
    min_left: i32,
    min_right: i32,
) -> Result<Layout, PlotError> {
    let width = i64::from(width);
    let height = i64::from(height);
    let top = if panel.title.is_empty() { 2 * PAD } else { PAD + text_height(TITLE_PX) as i32 + PAD };
    let bottom = LABEL_DIST
        + text_height(TICK_PX) as i32
        + if panel.x_label.is_empty() { 0 } else { 4 + text_height(DESC_PX) as i32 };
    let y_desc_w = if panel.y_label.is_empty() { 0 } else { text_height(DESC_PX) as i32 + 6 };
    let plot_h = height - i64::from(top) - i64::from(bottom) - i64::from(PAD);

    let (legend_labels, legend_w, legend_row) = if panel.series.len() > 1 {
        let max_text = (0.3 * width as f64 - f64::from(LEGEND_SWATCH + 3 * LEGEND_INNER)).max(60.0);
        let labels: Vec<String> = panel.series.iter().map(|s| fit_text(s.label, LEGEND_PX, max_text)).collect();
        let text_w = labels.iter().map(|l| text_width(l, LEGEND_PX)).fold(0.0, f64::max);
        let w = LEGEND_SWATCH + 3 * LEGEND_INNER + text_w.ceil() as i32;
        // Squeeze the rows if the legend would run off the bottom of the panel.
        let room = plot_h + i64::from(bottom) - i64::from(LEGEND_INNER);
        let row = (room / labels.len() as i64).clamp(LEGEND_PX as i64 + 2, LEGEND_ROW.into());
        (labels, w, row as i32)
    } else {
        (Vec::new(), 0, 0)
    };
    let legend_part = if legend_w > 0 { LEGEND_GAP + legend_w + PAD } else { 0 };

    let too_small = |plot_w: i64| PlotError::TooSmall {
        panel_number,
        panel: panel.title.to_owned(),
        plot_width_px: plot_w,
        plot_height_px: plot_h,
    };
    let range_err = || PlotError::RangeTooLarge { panel_number, panel: panel.title.to_owned() };

    // The tick labels decide how much room the labels need, and (with equal axes) the room
    // decides the ranges and so the tick labels: grow the label room until it is enough.
    let mut left = min_left.max(y_desc_w + LABEL_DIST);
    let mut right = min_right.max(16 + legend_part);
    let mut last = None;
    for _ in 0..8 {
        let plot_w = width - i64::from(PAD) - i64::from(left) - i64::from(right);
        if plot_w < MIN_PLOT_W || plot_h < MIN_PLOT_H {
            return Err(too_small(plot_w));
        }
        let (pw, ph) = (plot_w as u32, plot_h as u32);
        let (x_range, y_range) = axis_ranges(bounds, panel.equal_axes, pw, ph).ok_or_else(range_err)?;
        let x_ticks = choose_x_ticks(x_range, pw);
        let y_ticks = choose_y_ticks(y_range, ph);
        let need_left = y_desc_w + y_ticks.widest().ceil() as i32 + LABEL_DIST;
        // The last x tick label is centred on its tick and may stick out on the right.
        let overhang = x_ticks.labels.last().map_or(0.0, |l| text_width(l, TICK_PX) / 2.0);
        let need_right = (overhang + 4.0).max(16.0).ceil() as i32 + legend_part;
        let fits = need_left <= left && need_right <= right;
        last = Some(Layout {
            top,
            left,
            bottom,
            right,
            legend_w,
            legend_row,
            legend_labels: legend_labels.clone(),
            plot_w: pw,
            plot_h: ph,
            x_range,
            y_range,
            x_ticks,
            y_ticks,
        });
        if fits {
            break;
        }
        left = left.max(need_left);
        right = right.max(need_right);
    }
    last.ok_or_else(|| too_small(0))
}

/// Validates and lays out all panels, with the plotting areas of all panels aligned (same left
/// and right edges), like MATLAB subplots.
fn layout_figure(figure: &Figure) -> Result<Vec<Layout>, PlotError> {
    let (w, ph) = (figure.width_px, figure.panel_height_px);
    let mut bounds = Vec::with_capacity(figure.panels.len());
    for (k, panel) in figure.panels.iter().enumerate() {
        bounds.push(validate_panel(panel, k + 1)?);
    }
    let (mut min_left, mut min_right) = (0, 0);
    let mut layouts = Vec::new();
    for _ in 0..4 {
        layouts.clear();
        for (k, (panel, b)) in figure.panels.iter().zip(&bounds).enumerate() {
            layouts.push(layout_panel(panel, k + 1, *b, w, ph, min_left, min_right)?);
        }
        let left = layouts.iter().map(|l| l.left).max().unwrap_or(0);
        let right = layouts.iter().map(|l| l.right).max().unwrap_or(0);
        if layouts.iter().all(|l| l.left == left && l.right == right) {
            break;
        }
        (min_left, min_right) = (left, right);
    }
    Ok(layouts)
}

// ---------------------------------------------------------------------------------------------
// Decimation.

/// The points of a series to draw on a plotting area `columns` pixels wide showing `x_range`:
/// all of them if there are few, otherwise, for every run of consecutive points that fall in
/// the same pixel column, its first, lowest, highest and last point (in their original order).
fn decimate(x: &[f64], y: &[f64], x_range: (f64, f64), columns: u32) -> Vec<(f64, f64)> {
    let n = x.len().min(y.len());
    if n <= 4 * columns as usize {
        return x.iter().copied().zip(y.iter().copied()).collect();
    }
    let scale = f64::from(columns.max(2) - 1) / (x_range.1 - x_range.0);
    let column = |v: f64| ((v - x_range.0) * scale).floor() as i64;
    let mut out = Vec::with_capacity(8 * columns as usize);
    let mut emit = |first: usize, lo: usize, hi: usize, last: usize| {
        let mut idx = [first, lo, hi, last];
        idx.sort_unstable();
        let mut prev = usize::MAX;
        for i in idx {
            if i != prev {
                out.push((x[i], y[i]));
                prev = i;
            }
        }
    };
    let (mut first, mut lo, mut hi) = (0, 0, 0);
    let mut col = column(x[0]);
    for i in 1..n {
        let c = column(x[i]);
        if c != col {
            emit(first, lo, hi, i - 1);
            (first, lo, hi, col) = (i, i, i, c);
        } else {
            if y[i] < y[lo] {
                lo = i;
            }
            if y[i] > y[hi] {
                hi = i;
            }
        }
    }
    emit(first, lo, hi, n - 1);
    out
}

// ---------------------------------------------------------------------------------------------
// Drawing.

/// What was actually drawn for a panel (for tests).
#[derive(Debug, Clone)]
#[cfg_attr(not(test), allow(dead_code))]
struct Drawn {
    /// Size of the plotting area as plotters built it.
    plot_px: (u32, u32),
    x_range: (f64, f64),
    y_range: (f64, f64),
    /// Number of points drawn per series.
    points: Vec<usize>,
}

fn drawing_error(e: impl std::fmt::Display) -> PlotError {
    PlotError::Drawing(e.to_string())
}

fn check_size(figure: &Figure) -> Result<u32, PlotError> {
    let invalid = || PlotError::InvalidSize {
        width_px: figure.width_px,
        panel_height_px: figure.panel_height_px,
        panels: figure.panels.len(),
    };
    let total = u64::from(figure.panel_height_px) * figure.panels.len() as u64;
    if !(MIN_WIDTH..=MAX_SIDE).contains(&figure.width_px)
        || !(MIN_PANEL_HEIGHT..=MAX_SIDE).contains(&figure.panel_height_px)
        || total > MAX_TOTAL_HEIGHT
    {
        return Err(invalid());
    }
    u32::try_from(total).map_err(|_| invalid())
}

fn render(figure: &Figure) -> Result<(String, Vec<Drawn>), PlotError> {
    if figure.panels.is_empty() {
        return Err(PlotError::NoPanels);
    }
    let total_height = check_size(figure)?;
    let (w, ph) = (figure.width_px, figure.panel_height_px);

    // Validate everything and lay everything out before drawing anything.
    let plans = layout_figure(figure)?;

    let mut svg = String::new();
    let mut drawn = Vec::with_capacity(plans.len());
    {
        let root = SVGBackend::with_string(&mut svg, (w, total_height)).into_drawing_area();
        root.fill(&WHITE).map_err(drawing_error)?;
        for (k, (panel, layout)) in figure.panels.iter().zip(&plans).enumerate() {
            let area = root.clone().shrink((0, k as u32 * ph), (w, ph));
            drawn.push(draw_panel(&area, panel, layout)?);
        }
        root.present().map_err(drawing_error)?;
    }
    Ok((svg, drawn))
}

fn text_style(px: f64, pos: Pos) -> TextStyle<'static> {
    TextStyle::from((FONT, font_size(px)).into_font()).color(&TEXT_COLOR).pos(pos)
}

fn draw_panel(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    panel: &Panel,
    layout: &Layout,
) -> Result<Drawn, PlotError> {
    let (xr, yr) = (layout.x_range, layout.y_range);
    let mut chart = ChartBuilder::on(area)
        .margin_top(layout.top)
        .margin_bottom(PAD)
        .margin_left(PAD)
        .margin_right(layout.right)
        .set_label_area_size(LabelAreaPosition::Left, layout.left)
        .set_label_area_size(LabelAreaPosition::Bottom, layout.bottom)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
        .map_err(drawing_error)?;
    // The ranges were computed for this size (equal axes depend on it).
    let plot_px = chart.plotting_area().dim_in_pixel();
    if plot_px != (layout.plot_w, layout.plot_h) {
        return Err(PlotError::Drawing(format!(
            "internal layout error: plotting area is {}x{} px, expected {}x{} px",
            plot_px.0, plot_px.1, layout.plot_w, layout.plot_h
        )));
    }

    let x_fmt = layout.x_ticks.formatter;
    let y_fmt = layout.y_ticks.formatter;
    let x_formatter = move |v: &f64| x_fmt.format(*v);
    let y_formatter = move |v: &f64| y_fmt.format(*v);
    let tick_style = TextStyle::from((FONT, font_size(TICK_PX)).into_font()).color(&TEXT_COLOR);
    let desc_style = TextStyle::from((FONT, font_size(DESC_PX)).into_font()).color(&TEXT_COLOR);
    {
        let mut mesh = chart.configure_mesh();
        mesh.x_labels(layout.x_ticks.max_points)
            .y_labels(layout.y_ticks.max_points)
            .x_label_formatter(&x_formatter)
            .y_label_formatter(&y_formatter)
            .label_style(tick_style)
            .axis_desc_style(desc_style)
            .bold_line_style(GRID_COLOR.stroke_width(1))
            .light_line_style(TRANSPARENT)
            .axis_style(AXIS_COLOR.stroke_width(1))
            .set_all_tick_mark_size(TICK_LEN);
        if !panel.x_label.is_empty() {
            mesh.x_desc(panel.x_label);
        }
        if !panel.y_label.is_empty() {
            mesh.y_desc(panel.y_label);
        }
        mesh.draw().map_err(drawing_error)?;
    }

    let mut points = Vec::with_capacity(panel.series.len());
    for (k, s) in panel.series.iter().enumerate() {
        let color = PALETTE[k % PALETTE.len()];
        let pts = decimate(s.x, s.y, xr, layout.plot_w);
        points.push(pts.len());
        if pts.len() == 1 {
            chart.draw_series(std::iter::once(Circle::new(pts[0], 3, color.filled()))).map_err(drawing_error)?;
        } else if k >= PALETTE.len() {
            // The colours repeat: tell the repeats apart by dashing them.
            chart
                .draw_series(DashedLineSeries::new(pts, 8, 5, color.stroke_width(LINE_WIDTH)))
                .map_err(drawing_error)?;
        } else {
            chart.draw_series(LineSeries::new(pts, color.stroke_width(LINE_WIDTH))).map_err(drawing_error)?;
        }
    }

    // Close the box: top and right edges (plotters draws the left and bottom axes).
    chart
        .plotting_area()
        .draw(&PathElement::new(vec![(xr.0, yr.1), (xr.1, yr.1), (xr.1, yr.0)], AXIS_COLOR.stroke_width(1)))
        .map_err(drawing_error)?;

    let plot_x0 = PAD + layout.left;
    let plot_w = layout.plot_w as i32;

    // Title, centred over the axes (over the panel if it is wider than the axes).
    if !panel.title.is_empty() {
        let panel_w = area.dim_in_pixel().0 as i32;
        let title = fit_text(panel.title, TITLE_PX * 1.1, f64::from(panel_w - 2 * PAD));
        let title_w = text_width(&title, TITLE_PX * 1.1);
        let cx = if title_w <= f64::from(plot_w) { plot_x0 + plot_w / 2 } else { panel_w / 2 };
        let style = TextStyle::from((FONT, font_size(TITLE_PX), FontStyle::Bold).into_font())
            .color(&TEXT_COLOR)
            .pos(Pos::new(HPos::Center, VPos::Top));
        area.draw_text(&title, &style, (cx, PAD)).map_err(drawing_error)?;
    }

    // Legend, outside the axes on the right, top-aligned with them.
    if layout.legend_w > 0 {
        let x0 = plot_x0 + plot_w + layout.right - layout.legend_w - PAD;
        let y0 = layout.top;
        let n = layout.legend_labels.len() as i32;
        let row = layout.legend_row;
        let h = n * row + LEGEND_INNER;
        area.draw(&Rectangle::new([(x0, y0), (x0 + layout.legend_w, y0 + h)], WHITE.filled()))
            .map_err(drawing_error)?;
        area.draw(&Rectangle::new([(x0, y0), (x0 + layout.legend_w, y0 + h)], LEGEND_BORDER.stroke_width(1)))
            .map_err(drawing_error)?;
        let style = text_style(LEGEND_PX, Pos::new(HPos::Left, VPos::Center));
        for (k, label) in layout.legend_labels.iter().enumerate() {
            let color = PALETTE[k % PALETTE.len()];
            let cy = y0 + LEGEND_INNER / 2 + k as i32 * row + row / 2;
            let sx = x0 + LEGEND_INNER;
            let dashes: &[(i32, i32)] =
                if k >= PALETTE.len() { &[(0, 11), (17, LEGEND_SWATCH)] } else { &[(0, LEGEND_SWATCH)] };
            for &(a, b) in dashes {
                area.draw(&PathElement::new(vec![(sx + a, cy), (sx + b, cy)], color.stroke_width(LINE_WIDTH)))
                    .map_err(drawing_error)?;
            }
            area.draw_text(label, &style, (sx + LEGEND_SWATCH + LEGEND_INNER, cy)).map_err(drawing_error)?;
        }
    }

    let x = chart.x_range();
    let y = chart.y_range();
    Ok(Drawn { plot_px, x_range: (x.start, x.end), y_range: (y.start, y.end), points })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
        (0..n).map(|i| a + (b - a) * i as f64 / (n - 1) as f64).collect()
    }

    fn one_panel<'a>(title: &'a str, series: Vec<Series<'a>>, equal_axes: bool) -> Figure<'a> {
        Figure {
            panels: vec![Panel { title, x_label: "x [m]", y_label: "y [m]", series, equal_axes }],
            width_px: 800,
            panel_height_px: 400,
        }
    }

    #[test]
    fn svg_contains_title_labels_and_legend() {
        let t = linspace(0.0, 10.0, 200);
        let s: Vec<f64> = t.iter().map(|t| t.sin()).collect();
        let c: Vec<f64> = t.iter().map(|t| t.cos()).collect();
        let fig = Figure {
            panels: vec![
                Panel {
                    title: "Wheel speed",
                    x_label: "time [s]",
                    y_label: "speed [rad/s]",
                    series: vec![
                        Series { label: "left wheel", x: &t, y: &s },
                        Series { label: "right wheel", x: &t, y: &c },
                    ],
                    equal_axes: false,
                },
                Panel {
                    title: "Motor torque",
                    x_label: "time [s]",
                    y_label: "torque [N m]",
                    series: vec![Series { label: "only", x: &t, y: &c }],
                    equal_axes: false,
                },
            ],
            width_px: 900,
            panel_height_px: 350,
        };
        let svg = render_svg(&fig).unwrap();
        assert!(svg.starts_with("<svg"));
        assert!(svg.contains(r#"width="900" height="700""#));
        for text in
            ["Wheel speed", "Motor torque", "time [s]", "speed [rad/s]", "torque [N m]", "left wheel", "right wheel"]
        {
            assert!(svg.contains(text), "{text} missing from the SVG");
        }
        // A single series gets no legend.
        assert!(!svg.contains(">\nonly") && !svg.contains(">only"));
        // Font sizes as intended.
        assert!(svg.contains(r#"font-size="18""#));
        assert!(svg.contains(r#"font-size="16""#));
        assert!(svg.contains(r#"font-size="14""#));
    }

    #[test]
    fn write_svg_writes_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("plots/fig.svg");
        let x = [0.0, 1.0, 2.0];
        let fig = one_panel("Written", vec![Series { label: "a", x: &x, y: &x }], false);
        write_svg(&path, &fig).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.contains("Written"));
    }

    /// Decodes a PNG into tiny-skia's RGBA pixels (opaque here, so not premultiplied in effect).
    fn decode_png(png: &[u8]) -> resvg::tiny_skia::Pixmap {
        assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"), "not a PNG");
        resvg::tiny_skia::Pixmap::decode_png(png).expect("a valid PNG")
    }

    fn is_dark(p: resvg::tiny_skia::PremultipliedColorU8) -> bool {
        p.red() < 100 && p.green() < 100 && p.blue() < 100
    }

    /// Whether pixel `p` is within 40 of `c` in each channel.
    fn is_near(p: resvg::tiny_skia::PremultipliedColorU8, c: RGBColor) -> bool {
        [(p.red(), c.0), (p.green(), c.1), (p.blue(), c.2)].iter().all(|&(a, b)| a.abs_diff(b) <= 40)
    }

    fn two_waves<'a>(title: &'a str, t: &'a [f64], s: &'a [f64], c: &'a [f64]) -> Figure<'a> {
        one_panel(title, vec![Series { label: "sine", x: t, y: s }, Series { label: "cosine", x: t, y: c }], false)
    }

    #[test]
    fn png_has_the_svg_size_axes_and_series() {
        let t = linspace(0.0, 10.0, 200);
        let s: Vec<f64> = t.iter().map(|t| t.sin()).collect();
        let c: Vec<f64> = t.iter().map(|t| t.cos()).collect();
        let fig = two_waves("Waves", &t, &s, &c);
        let svg = render_svg(&fig).unwrap();
        assert!(svg.contains(r#"width="800" height="400""#));
        let image = decode_png(&render_png(&fig).unwrap());
        assert_eq!((image.width(), image.height()), (800, 400));
        let white = image.pixel(0, 0).unwrap();
        assert_eq!((white.red(), white.green(), white.blue(), white.alpha()), (255, 255, 255, 255), "background");

        // The left axis, a 1 px line on the pixel boundary (so two grey pixel columns) just left
        // of the plotting area, all the way down.
        let layout = &layout_figure(&fig).unwrap()[0];
        let x0 = (PAD + layout.left) as u32;
        let y0 = layout.top as u32;
        let is_axis =
            |p: resvg::tiny_skia::PremultipliedColorU8| p.red() < 170 && p.red() == p.green() && p.green() == p.blue();
        let rows_with_axis =
            (y0..y0 + layout.plot_h).filter(|&y| (x0 - 3..=x0).any(|x| is_axis(image.pixel(x, y).unwrap()))).count();
        assert!(rows_with_axis as u32 >= layout.plot_h - 2, "{rows_with_axis} of {} rows", layout.plot_h);

        // Both series, in their colours.
        for colour in &PALETTE[..2] {
            let n = image.pixels().iter().filter(|p| is_near(**p, *colour)).count();
            assert!(n > 500, "{n} pixels of {colour:?}");
        }
    }

    #[test]
    fn png_draws_text_when_a_font_exists() {
        if let Some(warning) = png_font_warning() {
            println!("note: skipping the PNG text check: {warning}");
            return;
        }
        let t = linspace(0.0, 10.0, 50);
        let s: Vec<f64> = t.iter().map(|t| t.sin()).collect();
        // A blank title keeps the layout, so only the title band may differ.
        let titled = decode_png(&render_png(&two_waves("Title", &t, &s, &s)).unwrap());
        let blank = decode_png(&render_png(&two_waves(" ", &t, &s, &s)).unwrap());
        let top = layout_figure(&two_waves("Title", &t, &s, &s)).unwrap()[0].top as usize;
        let width = titled.width() as usize;
        let (band, below) = (0..titled.pixels().len())
            .filter(|&i| titled.pixels()[i] != blank.pixels()[i])
            .partition::<Vec<usize>, _>(|&i| i / width < top);
        assert!(below.is_empty(), "{} pixels differ below the title band", below.len());
        let dark = band.iter().filter(|&&i| is_dark(titled.pixels()[i])).count();
        assert!(dark > 50, "only {dark} dark title pixels");
    }

    #[test]
    fn write_figures_writes_svg_and_png() {
        let dir = tempfile::tempdir().unwrap();
        let x = [0.0, 1.0, 2.0];
        let figures = [
            ("one", one_panel("One", vec![Series { label: "a", x: &x, y: &x }], false)),
            ("two", one_panel("Two", vec![Series { label: "b", x: &x, y: &x }], false)),
        ];
        let written = write_figures(dir.path(), "fig", &figures).unwrap();
        let names: Vec<_> = written.iter().map(|p| p.file_name().unwrap().to_string_lossy().into_owned()).collect();
        assert_eq!(names, ["fig-one.svg", "fig-one.png", "fig-two.svg", "fig-two.png"]);
        assert!(std::fs::read_to_string(&written[2]).unwrap().contains("Two"));
        let image = decode_png(&std::fs::read(&written[3]).unwrap());
        assert_eq!((image.width(), image.height()), (800, 400));
    }

    #[test]
    fn equal_axes_give_equal_scale() {
        let x = [0.0, 10.0];
        let y = [0.0, 1.0];
        let b = Bounds { x: (0.0, 10.0), y: (0.0, 1.0) };
        for (w, h) in [(600, 300), (300, 600), (517, 517), (41, 1000)] {
            let (xr, yr) = axis_ranges(b, true, w, h).unwrap();
            let sx = (xr.1 - xr.0) / f64::from(w - 1);
            let sy = (yr.1 - yr.0) / f64::from(h - 1);
            assert!((sx - sy).abs() <= 1e-12 * sx, "{w}x{h}: {sx} vs {sy}");
            // The data stays inside, with the margin.
            assert!(xr.0 <= -0.5 && xr.1 >= 10.5 && yr.0 <= -0.05 && yr.1 >= 1.05);
        }

        // And what plotters actually built agrees.
        for (title, xs, ys) in [("wide", &x, &y), ("tall", &y, &x)] {
            let fig = one_panel(title, vec![Series { label: "p", x: xs, y: ys }], true);
            let (_, drawn) = render(&fig).unwrap();
            let d = &drawn[0];
            let sx = (d.x_range.1 - d.x_range.0) / f64::from(d.plot_px.0 - 1);
            let sy = (d.y_range.1 - d.y_range.0) / f64::from(d.plot_px.1 - 1);
            assert!((sx - sy).abs() <= 1e-12 * sx, "{title}: {sx} vs {sy}");
        }
    }

    #[test]
    fn layout_matches_plotters_plotting_area() {
        let t = linspace(-3.0e4, 2.0e5, 50);
        let fig = Figure {
            panels: vec![
                Panel {
                    title: "",
                    x_label: "",
                    y_label: "",
                    series: vec![Series { label: "", x: &t, y: &t }],
                    equal_axes: false,
                },
                Panel {
                    title: "T",
                    x_label: "x",
                    y_label: "y",
                    series: vec![Series { label: "a", x: &t, y: &t }, Series { label: "b", x: &t, y: &t }],
                    equal_axes: true,
                },
            ],
            width_px: 640,
            panel_height_px: 300,
        };
        let (_, drawn) = render(&fig).unwrap();
        let layouts = layout_figure(&fig).unwrap();
        for (d, l) in drawn.iter().zip(&layouts) {
            assert_eq!(d.plot_px, (l.plot_w, l.plot_h));
            // Panels are aligned.
            assert_eq!((l.left, l.right), (layouts[0].left, layouts[0].right));
        }
    }

    #[test]
    fn flat_series_renders() {
        let x = linspace(0.0, 5.0, 20);
        let y = vec![3.0; 20];
        let fig = one_panel("Flat", vec![Series { label: "c", x: &x, y: &y }], false);
        let (svg, drawn) = render(&fig).unwrap();
        assert!(svg.contains("Flat"));
        let (lo, hi) = drawn[0].y_range;
        assert!(lo < 3.0 && hi > 3.0 && hi - lo > 0.1);

        // All zero, a single point, and a constant x also work.
        let z = [0.0; 20];
        let one = [1.0];
        for (xs, ys) in [(&x[..], &z[..]), (&one[..], &one[..]), (&y[..], &x[..])] {
            let fig = one_panel("Degenerate", vec![Series { label: "d", x: xs, y: ys }], true);
            let (_, drawn) = render(&fig).unwrap();
            let d = &drawn[0];
            assert!(d.x_range.1 > d.x_range.0 && d.y_range.1 > d.y_range.0);
        }
    }

    #[test]
    fn odd_magnitudes_render() {
        let cases: [[f64; 3]; 8] = [
            [1e-300, 2e-300, 3e-300],
            [1e-20, 3e-20, 2e-20],
            [1.7e9, 1.7e9 + 5.0, 1.7e9 + 10.0],
            [1.0, 1.0 + 1e-10, 1.0],
            [0.25, 0.25 + 1e-16, 0.25],
            [-1e300, 0.0, 1e300],
            [-5.0, -5.0, -5.0],
            [f64::MIN_POSITIVE, 0.0, -f64::MIN_POSITIVE],
        ];
        for xs in &cases {
            for ys in &cases {
                for equal_axes in [false, true] {
                    let fig = one_panel("Odd", vec![Series { label: "o", x: xs, y: ys }], equal_axes);
                    match render(&fig) {
                        Ok((svg, drawn)) => {
                            assert!(svg.contains("Odd"));
                            let d = &drawn[0];
                            assert!(d.x_range.1 > d.x_range.0 && d.y_range.1 > d.y_range.0);
                        }
                        Err(PlotError::RangeTooLarge { .. }) => {}
                        Err(e) => panic!("{xs:?} {ys:?}: {e}"),
                    }
                }
            }
        }
    }

    #[test]
    fn errors_name_panel_and_series() {
        let x = [0.0, 1.0, 2.0];
        let bad = [0.0, f64::NAN, 2.0];
        let fig = one_panel(
            "Speeds",
            vec![Series { label: "good", x: &x, y: &x }, Series { label: "broken", x: &x, y: &bad }],
            false,
        );
        let e = render_svg(&fig).unwrap_err();
        assert!(matches!(e, PlotError::NonFinite { axis: "y", index: 1, series_number: 2, .. }));
        let msg = e.to_string();
        assert!(msg.contains("Speeds") && msg.contains("broken") && msg.contains("NaN"), "{msg}");

        let inf = [0.0, 1.0, f64::INFINITY];
        let fig = one_panel("Inf", vec![Series { label: "i", x: &inf, y: &x }], false);
        let msg = render_svg(&fig).unwrap_err().to_string();
        assert!(msg.contains("x[2] is inf"), "{msg}");

        let fig = one_panel("Empty", vec![Series { label: "nothing", x: &[], y: &[] }], false);
        let e = render_svg(&fig).unwrap_err();
        assert!(matches!(e, PlotError::EmptySeries { .. }));
        let msg = e.to_string();
        assert!(msg.contains("Empty") && msg.contains("nothing"), "{msg}");

        let fig = one_panel("Mismatch", vec![Series { label: "short", x: &x, y: &x[..2] }], false);
        let e = render_svg(&fig).unwrap_err();
        assert!(matches!(e, PlotError::LengthMismatch { x_len: 3, y_len: 2, .. }));
        let msg = e.to_string();
        assert!(msg.contains("Mismatch") && msg.contains("short"), "{msg}");

        let fig = one_panel("None", vec![], false);
        assert!(matches!(render_svg(&fig), Err(PlotError::NoSeries { .. })));
        let fig = Figure { panels: vec![], width_px: 800, panel_height_px: 300 };
        assert!(matches!(render_svg(&fig), Err(PlotError::NoPanels)));
        let mut fig = one_panel("Tiny", vec![Series { label: "a", x: &x, y: &x }], false);
        fig.width_px = 10;
        assert!(matches!(render_svg(&fig), Err(PlotError::InvalidSize { .. })));
        let huge = [-f64::MAX, f64::MAX];
        let fig = one_panel("Huge", vec![Series { label: "h", x: &huge, y: &x[..2] }], false);
        assert!(matches!(render_svg(&fig), Err(PlotError::RangeTooLarge { .. })));
    }

    #[test]
    fn tick_labels_are_compact() {
        let f = |ticks: &[f64]| {
            let fmt = TickFormatter::for_ticks(ticks);
            ticks.iter().map(|v| fmt.format(*v)).collect::<Vec<_>>()
        };
        assert_eq!(f(&[0.0, 0.5, 1.0]), ["0.0", "0.5", "1.0"]);
        assert_eq!(f(&[0.0, 2.0, 4.0]), ["0", "2", "4"]);
        assert_eq!(f(&[-0.2, -1e-17, 0.2]), ["-0.2", "0.0", "0.2"]);
        assert_eq!(f(&[0.0, 0.25, 0.5]), ["0.00", "0.25", "0.50"]);
        assert_eq!(f(&[0.0, 1e6, 2e6]), ["0", "1000000", "2000000"]);
        assert_eq!(f(&[0.0, 1e7, 2e7]), ["0", "1e7", "2e7"]);
        assert_eq!(f(&[1e-5, 2e-5]), ["0.00001", "0.00002"]);
        assert_eq!(f(&[1e-6, 2e-6]), ["1e-6", "2e-6"]);
        assert_eq!(f(&[100000.0, 100002.0]), ["100000", "100002"]);
    }

    #[test]
    fn ticks_do_not_overlap() {
        for (range, w) in [((0.0, 1.0), 800), ((-12345.0, 98765.0), 300), ((1e-7, 3e-7), 250)] {
            let t = choose_x_ticks(range, w);
            let coord = RangedCoordf64::from(range.0..range.1);
            let values = coord.key_points(t.max_points);
            assert_eq!(values.len(), t.labels.len());
            if values.len() >= 2 {
                let spacing = (values[1] - values[0]) / (range.1 - range.0) * f64::from(w - 1);
                assert!(spacing >= t.widest() + MIN_X_LABEL_GAP - 1e-9, "{range:?} {w}");
            }
        }
    }

    #[test]
    fn long_series_are_decimated_keeping_extremes() {
        let n = 100_000;
        let t = linspace(0.0, 100.0, n);
        let mut y: Vec<f64> = t.iter().map(|t| (t * 3.0).sin()).collect();
        y[54_321] = 7.0; // a one-sample spike must survive
        y[12_345] = -5.0;
        let fig = one_panel("Long", vec![Series { label: "s", x: &t, y: &y }], false);
        let start = std::time::Instant::now();
        let (_, drawn) = render(&fig).unwrap();
        let elapsed = start.elapsed();
        let d = &drawn[0];
        assert!(d.points[0] <= 4 * d.plot_px.0 as usize, "{} points", d.points[0]);
        assert!(d.y_range.1 > 7.0 && d.y_range.0 < -5.0);
        let kept = decimate(&t, &y, d.x_range, d.plot_px.0);
        assert!(kept.iter().any(|p| p.1 == 7.0) && kept.iter().any(|p| p.1 == -5.0));
        assert_eq!(kept.first(), Some(&(t[0], y[0])));
        assert_eq!(kept.last(), Some(&(t[n - 1], y[n - 1])));
        assert!(elapsed.as_secs_f64() < 5.0, "took {elapsed:?}");
    }
}
