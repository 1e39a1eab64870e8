//! What every figure is drawn with: the font, the SVG and PNG pair, legends in their own panel, the
//! charts' frames, clipping, meshes, the blackout shading and the band.

use std::path::{Path, PathBuf};
use std::sync::Once;

use anyhow::{Result, anyhow};
use plotters::coord::Shift;
use plotters::coord::ranged1d::AsRangedCoord;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use crate::scenario::Scenario;

/// The font the PNGs' text is drawn with (DejaVu Sans, cut down to Latin-1, Greek and a few
/// symbols; licence in `sim/assets/LICENSE-DejaVu.txt`).
const FONT: &[u8] = include_bytes!("../../assets/DejaVuSans-subset.ttf");

pub(super) const FAMILY: &str = "sans-serif";

/// Grey of the confinement disc.
pub(super) const DISC: RGBColor = RGBColor(90, 90, 90);

/// Green of the settling band.
pub(super) const BAND: RGBColor = RGBColor(0, 158, 115);

/// Legend panel width `[px]`.
pub(super) const LEGEND_W: u32 = 330;

pub(super) fn err<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow!("plotting: {e}")
}

fn register_font() -> Result<()> {
    static ONCE: Once = Once::new();
    let mut result = Ok(());
    ONCE.call_once(|| {
        result = plotters::style::register_font(FAMILY, FontStyle::Normal, FONT)
            .map_err(|_| anyhow!("plotting: the bundled font does not load"));
    });
    result
}

/// A figure that can be drawn on any backend: its data, and beside it on the right the legend's
/// panel, `LEGEND_W` wide, headed "legend".
pub(super) trait Figure {
    /// The data's area (the figure is `LEGEND_W` wider) `[px]`.
    const DATA_SIZE: (u32, u32);
    /// Draws the data on `area`; returns the legend's entries.
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<Vec<Entry>>;
}

/// Draws `fig` on a white `root`: its data, then its legend beside it.
fn render<F: Figure, DB: DrawingBackend>(fig: &F, root: DrawingArea<DB, Shift>) -> Result<()> {
    root.fill(&WHITE).map_err(err)?;
    let (area, side) = root.split_horizontally(F::DATA_SIZE.0);
    let entries = fig.draw(&area)?;
    legend(&side, "legend", &entries)?;
    root.present().map_err(err)
}

/// Writes `fig` to `svg` and to the same path with `.png`; returns both paths.
pub(super) fn save<F: Figure>(fig: &F, svg: &Path) -> Result<Vec<PathBuf>> {
    register_font()?;
    let (w, h) = F::DATA_SIZE;
    let size = (w + LEGEND_W, h);
    render(fig, SVGBackend::new(svg, size).into_drawing_area())?;
    let png = svg.with_extension("png");
    render(fig, BitMapBackend::new(&png, size).into_drawing_area())?;
    Ok(vec![svg.to_path_buf(), png])
}

/// How a chart sits in its area: the caption's font size, the margin all round, and the heights of
/// the x axis's and widths of the y axis's label areas `[px]`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Frame {
    pub(super) caption: i32,
    pub(super) margin: i32,
    pub(super) x_labels: i32,
    pub(super) y_labels: i32,
}

/// A figure's one chart, or one of the decay figure's two panels.
pub(super) const CHART: Frame = Frame {
    caption: 22,
    margin: 15,
    x_labels: 45,
    y_labels: 60,
};

/// One of the time panels stacked in the errors' and the steering's figures.
pub(super) const TIME_PANEL: Frame = Frame {
    caption: 20,
    margin: 12,
    x_labels: 42,
    y_labels: 60,
};

/// A chart on `area` over `x` by `y` (ranges, or log-scaled ranges), laid out as `frame` says.
pub(super) fn chart<'a, DB, X, Y>(
    area: &'a DrawingArea<DB, Shift>,
    caption: &str,
    frame: Frame,
    x: X,
    y: Y,
) -> Result<Chart2d<'a, DB, X::CoordDescType, Y::CoordDescType>>
where
    DB: DrawingBackend,
    X: AsRangedCoord,
    Y: AsRangedCoord,
{
    ChartBuilder::on(area)
        .caption(caption, (FAMILY, frame.caption))
        .margin(frame.margin)
        .x_label_area_size(frame.x_labels)
        .y_label_area_size(frame.y_labels)
        .build_cartesian_2d(x, y)
        .map_err(err)
}

/// How a legend entry shows its series.
#[derive(Clone, Copy, Debug)]
pub(super) enum Mark {
    /// A line of this colour and width, dashed `(dash, gap)` `[px]` or solid.
    Line(RGBAColor, u32, Option<(i32, i32)>),
    /// A filled box.
    Fill(RGBAColor),
    /// A hollow circle.
    Ring(RGBColor),
    /// A filled circle with a black rim.
    Dot(RGBColor),
    /// A cross.
    Cross(RGBColor),
}

pub(super) struct Entry {
    label: String,
    marks: Vec<Mark>,
}

pub(super) fn entry(label: impl Into<String>, marks: &[Mark]) -> Entry {
    Entry {
        label: label.into(),
        marks: marks.to_vec(),
    }
}

pub(super) fn solid(c: RGBColor, width: u32) -> Mark {
    Mark::Line(c.to_rgba(), width, None)
}

pub(super) fn dashed(c: RGBColor, width: u32, dash: i32, gap: i32) -> Mark {
    Mark::Line(c.to_rgba(), width, Some((dash, gap)))
}

/// Draws the legend into its own panel, one entry a line (long labels wrap), after `heading`.
pub(super) fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    heading: &str,
    entries: &[Entry],
) -> Result<()> {
    let font = (FAMILY, 15).into_font();
    let mut y = 60;
    area.draw(&Text::new(heading.to_string(), (12, 20), (FAMILY, 16)))
        .map_err(err)?;
    let (x0, x1) = (12, 48);
    for e in entries {
        for m in &e.marks {
            match *m {
                Mark::Line(c, w, None) => area
                    .draw(&PathElement::new(vec![(x0, y), (x1, y)], c.stroke_width(w)))
                    .map_err(err)?,
                Mark::Line(c, w, Some((dash, gap))) => {
                    let mut x = x0;
                    while x < x1 {
                        let end = (x + dash).min(x1);
                        area.draw(&PathElement::new(vec![(x, y), (end, y)], c.stroke_width(w)))
                            .map_err(err)?;
                        x += dash + gap;
                    }
                }
                Mark::Fill(c) => area
                    .draw(&Rectangle::new([(x0, y - 7), (x1, y + 7)], c.filled()))
                    .map_err(err)?,
                Mark::Ring(c) => area
                    .draw(&Circle::new(((x0 + x1) / 2, y), 6, c.stroke_width(2)))
                    .map_err(err)?,
                Mark::Dot(c) => {
                    area.draw(&Circle::new(((x0 + x1) / 2, y), 7, c.filled()))
                        .map_err(err)?;
                    area.draw(&Circle::new(((x0 + x1) / 2, y), 7, BLACK.stroke_width(1)))
                        .map_err(err)?;
                }
                Mark::Cross(c) => area
                    .draw(&Cross::new(((x0 + x1) / 2, y), 5, c.stroke_width(2)))
                    .map_err(err)?,
            }
        }
        let lines = wrap(&e.label, 34);
        for (k, line) in lines.iter().enumerate() {
            area.draw(&Text::new(
                line.clone(),
                (x1 + 10, y - 8 + 18 * k as i32),
                font.clone(),
            ))
            .map_err(err)?;
        }
        y += 18 * lines.len() as i32 + 10;
    }
    Ok(())
}

/// Breaks `text` into lines of at most about `width` characters, at spaces.
pub(super) fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split(' ') {
        if !line.is_empty() && line.len() + 1 + word.len() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() || lines.is_empty() {
        lines.push(line);
    }
    lines
}

/// Splits a series into the pieces within `lo..=hi` (with the crossing points added at the
/// bounds), broken where it jumps by more than `jump` (an angle wrapping at +-180 degrees) or holds
/// a NaN, so that nothing is drawn outside the panel or across it.
pub(super) fn clip(points: &[(f64, f64)], lo: f64, hi: f64, jump: f64) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut seg: Vec<(f64, f64)> = Vec::new();
    let inside = |y: f64| y >= lo && y <= hi;
    let mut flush = |seg: &mut Vec<(f64, f64)>| {
        if seg.len() > 1 {
            out.push(std::mem::take(seg));
        } else {
            seg.clear();
        }
    };
    for w in points.windows(2) {
        let ((t0, y0), (t1, y1)) = (w[0], w[1]);
        if !(y0.is_finite() && y1.is_finite()) || (y1 - y0).abs() > jump {
            flush(&mut seg);
            continue;
        }
        let at = |y: f64| t0 + (t1 - t0) * (y - y0) / (y1 - y0);
        match (inside(y0), inside(y1)) {
            (true, true) => {
                if seg.is_empty() {
                    seg.push((t0, y0));
                }
                seg.push((t1, y1));
            }
            (true, false) => {
                if seg.is_empty() {
                    seg.push((t0, y0));
                }
                let b = if y1 > hi { hi } else { lo };
                seg.push((at(b), b));
                flush(&mut seg);
            }
            (false, true) => {
                let b = if y0 > hi { hi } else { lo };
                seg.push((at(b), b));
                seg.push((t1, y1));
            }
            (false, false) => {
                // Crossing the whole panel between two samples.
                if (y0 > hi && y1 < lo) || (y0 < lo && y1 > hi) {
                    let (a, b) = if y0 > hi { (hi, lo) } else { (lo, hi) };
                    seg.push((at(a), a));
                    seg.push((at(b), b));
                }
                flush(&mut seg);
            }
        }
    }
    flush(&mut seg);
    out
}

/// A chart over `X` by `Y`.
pub(super) type Chart2d<'a, DB, X, Y> = ChartContext<'a, DB, Cartesian2d<X, Y>>;

/// A chart over linear `f64` axes.
pub(super) type Chart<'a, DB> = Chart2d<'a, DB, RangedCoordf64, RangedCoordf64>;

/// The mesh every chart draws (axis titles, fonts, light grid), left open for a chart's own
/// additions (label counts) before `draw`.
pub(super) fn mesh_style<'a, 'b, DB, X, Y>(
    chart: &'b mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    x: &'b str,
    y: &'b str,
) -> plotters::chart::MeshStyle<'a, 'b, X, Y, DB>
where
    DB: DrawingBackend,
    X: Ranged + plotters::coord::ranged1d::ValueFormatter<X::ValueType>,
    Y: Ranged + plotters::coord::ranged1d::ValueFormatter<Y::ValueType>,
{
    let mut style = chart.configure_mesh();
    style
        .x_desc(x)
        .y_desc(y)
        .label_style((FAMILY, 14))
        .axis_desc_style((FAMILY, 15))
        .light_line_style(RGBColor(235, 235, 235));
    style
}

pub(super) fn mesh<DB: DrawingBackend>(chart: &mut Chart<'_, DB>, x: &str, y: &str) -> Result<()> {
    mesh_style(chart, x, y).draw().map_err(err)
}

pub(super) fn shade_blackouts<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    scenario: &Scenario,
    y0: f64,
    y1: f64,
) -> Result<()> {
    chart
        .draw_series(scenario.spec.link.blackouts_s.iter().map(|[t1, t2]| {
            Rectangle::new(
                [(*t1, y0), (*t2, y1)],
                RGBColor(120, 120, 120).mix(0.2).filled(),
            )
        }))
        .map_err(err)?;
    Ok(())
}

/// The band `-half..half` over `0..t_end`, filled in the band's green at `alpha`.
pub(super) fn fill_band<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    t_end: f64,
    half: f64,
    alpha: f64,
) -> Result<()> {
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(0.0, -half), (t_end, half)],
            BAND.mix(alpha).filled(),
        )))
        .map_err(err)?;
    Ok(())
}

/// A dashed level at `y` across `0..t_end` (`dash` on, `gap` off `[px]`).
pub(super) fn level_line<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    t_end: f64,
    y: f64,
    dash: u32,
    gap: u32,
    style: ShapeStyle,
) -> Result<()> {
    chart
        .draw_series(DashedLineSeries::new(
            [(0.0, y), (t_end, y)],
            dash,
            gap,
            style,
        ))
        .map_err(err)?;
    Ok(())
}

/// `points` drawn as lines within `-lim..lim`, broken where they jump by more than `jump` (see
/// [`clip`]).
pub(super) fn draw_clipped<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    points: &[(f64, f64)],
    lim: f64,
    jump: f64,
    style: ShapeStyle,
) -> Result<()> {
    for seg in clip(points, -lim, lim, jump) {
        chart
            .draw_series(LineSeries::new(seg, style))
            .map_err(err)?;
    }
    Ok(())
}

pub(super) fn blackout_entry(scenario: &Scenario) -> Option<Entry> {
    (!scenario.spec.link.blackouts_s.is_empty()).then(|| {
        entry(
            "radio blackout",
            &[Mark::Fill(RGBColor(120, 120, 120).mix(0.3))],
        )
    })
}
