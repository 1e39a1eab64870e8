//! The plots, each written twice: SVG and, beside it, PNG (plotters' SVG and bitmap backends; the
//! PNG's text is drawn with the DejaVu Sans subset in `sim/assets/`). Trajectories from above, edge
//! errors with the +-band (full range and zoomed), error norm on a log scale with the predicted and
//! fitted decay, radius commands, a rover's steering commands against their bound, and the sweep's
//! histogram of settle times.
//!
//! Every figure keeps its legend in a panel of its own beside the data, draws legend samples in the
//! style of their series (dashed where the series is dashed), and uses the Okabe-Ito palette, which
//! stays distinct for colour-blind readers.

use std::path::{Path, PathBuf};
use std::sync::Once;

use anyhow::{Result, anyhow};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use crate::analysis::Summary;
use crate::scenario::Scenario;
use crate::shape::Track;
use crate::sim::Trace;

/// The Okabe-Ito colours, in the order the aircraft (and edges) take them: blue, vermillion, bluish
/// green, reddish purple, orange, sky blue, black, yellow (last: it is faint on white).
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
    RGBColor(240, 228, 66),
];

/// The colour of aircraft (or edge) `i`.
pub fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// The font the PNGs' text is drawn with (DejaVu Sans, cut down to Latin-1, Greek and a few
/// symbols; licence in `sim/assets/LICENSE-DejaVu.txt`).
const FONT: &[u8] = include_bytes!("../assets/DejaVuSans-subset.ttf");
const FAMILY: &str = "sans-serif";
/// Grey of the confinement disc.
const DISC: RGBColor = RGBColor(90, 90, 90);
/// Green of the settling band.
const BAND: RGBColor = RGBColor(0, 158, 115);
/// Legend panel width `[px]`.
const LEGEND_W: u32 = 330;

fn err<E: std::fmt::Display>(e: E) -> anyhow::Error {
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

/// A figure that can be drawn on any backend.
trait Figure {
    /// Size `[px]`.
    fn size(&self) -> (u32, u32);
    /// Draws everything on `root`.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>;
}

/// Writes `fig` to `svg` and to the same path with `.png`; returns both paths.
fn save(fig: &impl Figure, svg: &Path) -> Result<Vec<PathBuf>> {
    register_font()?;
    {
        let root = SVGBackend::new(svg, fig.size()).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        fig.draw(&root)?;
        root.present().map_err(err)?;
    }
    let png = svg.with_extension("png");
    {
        let root = BitMapBackend::new(&png, fig.size()).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        fig.draw(&root)?;
        root.present().map_err(err)?;
    }
    Ok(vec![svg.to_path_buf(), png])
}

/// How a legend entry shows its series.
#[derive(Clone, Copy, Debug)]
enum Mark {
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

struct Entry {
    label: String,
    marks: Vec<Mark>,
}

fn entry(label: impl Into<String>, marks: &[Mark]) -> Entry {
    Entry {
        label: label.into(),
        marks: marks.to_vec(),
    }
}

fn solid(c: RGBColor, width: u32) -> Mark {
    Mark::Line(c.to_rgba(), width, None)
}

fn dashed(c: RGBColor, width: u32, dash: i32, gap: i32) -> Mark {
    Mark::Line(c.to_rgba(), width, Some((dash, gap)))
}

/// Draws the legend into its own panel, one entry a line (long labels wrap), after `heading`.
fn legend<DB: DrawingBackend>(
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
fn wrap(text: &str, width: usize) -> Vec<String> {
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
fn clip(points: &[(f64, f64)], lo: f64, hi: f64, jump: f64) -> Vec<Vec<(f64, f64)>> {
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

type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The mesh every chart draws (axis titles, fonts, light grid), left open for a chart's own
/// additions (label counts) before `draw`.
fn mesh_style<'a, 'b, DB, X, Y>(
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

fn mesh<DB: DrawingBackend>(chart: &mut Chart<'_, DB>, x: &str, y: &str) -> Result<()> {
    mesh_style(chart, x, y).draw().map_err(err)
}

fn shade_blackouts<DB: DrawingBackend>(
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
fn fill_band<DB: DrawingBackend>(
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

/// A figure's data area (`1150` px wide) split at `top_h` into a panel above and one below, and
/// the legend's panel beside them.
fn two_panels<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    top_h: u32,
) -> (
    DrawingArea<DB, Shift>,
    DrawingArea<DB, Shift>,
    DrawingArea<DB, Shift>,
) {
    let (area, side) = root.split_horizontally(1150);
    let (top, bottom) = area.split_vertically(top_h);
    (top, bottom, side)
}

/// A dashed level at `y` across `0..t_end` (`dash` on, `gap` off `[px]`).
fn level_line<DB: DrawingBackend>(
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
fn draw_clipped<DB: DrawingBackend>(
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

fn blackout_entry(scenario: &Scenario) -> Option<Entry> {
    (!scenario.spec.link.blackouts_s.is_empty()).then(|| {
        entry(
            "radio blackout",
            &[Mark::Fill(RGBColor(120, 120, 120).mix(0.3))],
        )
    })
}

/// Writes the four plots of a run into `dir` (five for rovers: their steering too); returns the
/// files written (SVG and PNG each).
pub fn write_run_plots(
    dir: &Path,
    scenario: &Scenario,
    trace: &Trace,
    summary: &Summary,
) -> Result<Vec<PathBuf>> {
    let run = Run {
        scenario,
        trace,
        summary,
    };
    let mut files = Vec::new();
    files.extend(save(&Trajectories(&run), &dir.join("trajectories.svg"))?);
    files.extend(save(&Errors(&run), &dir.join("errors.svg"))?);
    files.extend(save(&Decay(&run), &dir.join("decay.svg"))?);
    files.extend(save(&Radius(&run), &dir.join("radius.svg"))?);
    if !trace.steering.is_empty() && summary.steering.is_some() {
        files.extend(save(&Steering(&run), &dir.join("steering.svg"))?);
    }
    Ok(files)
}

struct Run<'a> {
    scenario: &'a Scenario,
    trace: &'a Trace,
    summary: &'a Summary,
}

impl Run<'_> {
    fn t_end(&self) -> f64 {
        self.trace.t.last().copied().unwrap_or(1.0).max(1.0)
    }

    fn id(&self, a: usize) -> u8 {
        self.scenario.formation.ids[a]
    }

    /// What the vehicles are called in legends.
    fn noun(&self) -> &'static str {
        if self.scenario.rover().is_some() {
            "rover"
        } else {
            "aircraft"
        }
    }

    fn edge_label(&self, k: usize) -> String {
        let e = self.scenario.formation.edges()[k];
        format!(
            "e{} = z - z* ({}-{}, z* = {} deg)",
            k + 1,
            self.id(e.tail),
            self.id(e.head),
            e.angle_deg()
        )
    }

    /// A panel over the run's time by `-lim..lim` (the errors' and the steering's).
    fn time_chart<'b, DB: DrawingBackend>(
        &self,
        area: &'b DrawingArea<DB, Shift>,
        caption: &str,
        lim: f64,
    ) -> Result<Chart<'b, DB>> {
        ChartBuilder::on(area)
            .caption(caption, (FAMILY, 20))
            .margin(12)
            .x_label_area_size(42)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..self.t_end(), -lim..lim)
            .map_err(err)
    }

    /// The settle time, dashed across a `-lim..lim` panel, when the run settled.
    fn settle_line<DB: DrawingBackend>(&self, chart: &mut Chart<'_, DB>, lim: f64) -> Result<()> {
        if let Some(ts) = self.summary.settle_time_s {
            chart
                .draw_series(DashedLineSeries::new(
                    [(ts, -lim), (ts, lim)],
                    8,
                    5,
                    BLACK.stroke_width(2),
                ))
                .map_err(err)?;
        }
        Ok(())
    }
}

/// Trajectories seen from above, with the target circle and the confinement disc.
struct Trajectories<'a>(&'a Run<'a>);

impl Figure for Trajectories<'_> {
    fn size(&self) -> (u32, u32) {
        (900 + LEGEND_W, 900)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let Run {
            scenario,
            trace,
            summary,
        } = self.0;
        let (area, side) = root.split_horizontally(900);
        let track = scenario.track();
        let c = track.center_m;
        let n = trace.aircraft;
        let disc = summary.confinement_radius_m;
        // The confinement disc is a disc whatever the shape: the outline of the circle of its radius.
        let disc_outline = Track::circles(c).outline_m(disc);
        let r = scenario.spec.circle.radius_m;
        let mut half = disc * 1.08;
        for i in 0..trace.len() * n {
            half = half
                .max((trace.east[i] - c[0]).abs() * 1.04)
                .max((trace.north[i] - c[1]).abs() * 1.04);
        }
        let mut chart = ChartBuilder::on(&area)
            .caption(
                format!("{}: trajectories seen from above (north up)", scenario.name),
                (FAMILY, 22),
            )
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(c[0] - half..c[0] + half, c[1] - half..c[1] + half)
            .map_err(err)?;
        mesh(&mut chart, "east [m]", "north [m]")?;
        // Below the tracks: the disc, filled, with its edge.
        chart
            .draw_series(std::iter::once(Polygon::new(
                disc_outline.clone(),
                DISC.mix(0.08),
            )))
            .map_err(err)?;
        chart
            .draw_series(LineSeries::new(disc_outline, DISC.stroke_width(2)))
            .map_err(err)?;
        for a in 0..n {
            let pts: Vec<(f64, f64)> = (0..trace.len())
                .map(|i| (trace.east[i * n + a], trace.north[i * n + a]))
                .collect();
            chart
                .draw_series(LineSeries::new(pts, colour(a).mix(0.75).stroke_width(1)))
                .map_err(err)?;
        }
        // Above the tracks: the target circle, dashed, so the tracks show through its gaps.
        chart
            .draw_series(DashedLineSeries::new(
                track.outline_m(r),
                10,
                6,
                BLACK.stroke_width(3),
            ))
            .map_err(err)?;
        chart
            .draw_series(std::iter::once(Cross::new(
                (c[0], c[1]),
                7,
                BLACK.stroke_width(2),
            )))
            .map_err(err)?;
        // Starts: rings with the id beside; ends: filled dots with a black rim, each smaller than
        // the one before, so aircraft that end together show as concentric dots.
        for a in 0..n {
            if trace.is_empty() {
                break;
            }
            let start = (trace.east[a], trace.north[a]);
            let col = colour(a);
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at(start)
                        + Circle::new((0, 0), 7, col.stroke_width(3))
                        + Text::new(format!("{}", self.0.id(a)), (10, -22), (FAMILY, 17)),
                ))
                .map_err(err)?;
        }
        let last = trace.len().saturating_sub(1);
        for a in 0..n {
            if trace.is_empty() {
                break;
            }
            let end = (trace.east[last * n + a], trace.north[last * n + a]);
            let size = 12u32.saturating_sub(2 * a as u32).max(5);
            chart
                .draw_series([
                    Circle::new(end, size, colour(a).filled()),
                    Circle::new(end, size, BLACK.stroke_width(1)),
                ])
                .map_err(err)?;
        }
        let mut entries = vec![
            entry(track.describe_m(r), &[dashed(BLACK, 3, 10, 6)]),
            entry(
                if track.is_circle() && track.wind_ratio > 0.0 {
                    format!(
                        "confinement disc (r + pi k N)(1 + {}) = {disc:.1} m",
                        track.wind_ratio
                    )
                } else if track.is_circle() {
                    format!("confinement disc r + pi k N = {disc:.1} m")
                } else {
                    format!(
                        "confinement disc {disc:.1} m (the farthest point of the ellipse a + pi k N)"
                    )
                },
                &[Mark::Fill(DISC.mix(0.15)), solid(DISC, 2)],
            ),
        ];
        let wind = &scenario.spec.wind;
        if wind.speed_mps > 0.0 || wind.gust_std_mps > 0.0 {
            let mut text = format!("wind {} m/s from {} deg", wind.speed_mps, wind.from_deg);
            if wind.turn_deg_per_min != 0.0 {
                text.push_str(&format!(", turning {} deg/min", wind.turn_deg_per_min));
            }
            if wind.gust_std_mps > 0.0 {
                text.push_str(&format!(
                    ", gusts {} m/s ({} s)",
                    wind.gust_std_mps, wind.gust_time_constant_s
                ));
            }
            text.push_str(&format!("; wind-aware: {}", summary.wind_aware));
            entries.push(entry(text, &[]));
        }
        for a in 0..n {
            let own = summary.confinement_per_aircraft_m[a];
            let max = summary.max_distance_per_aircraft_m[a];
            entries.push(entry(
                format!(
                    "{} {}: max {} m after entering, own disc {own:.1} m",
                    self.0.noun(),
                    self.0.id(a),
                    if max.is_finite() {
                        format!("{max:.1}")
                    } else {
                        "n.a.".into()
                    }
                ),
                &[solid(colour(a), 3)],
            ));
        }
        entries.push(entry("start (id beside)", &[Mark::Ring(BLACK)]));
        entries.push(entry(
            format!(
                "end (smaller dot for each later {}: concentric when together)",
                self.0.noun()
            ),
            &[Mark::Dot(RGBColor(160, 160, 160))],
        ));
        entries.push(entry("centre", &[Mark::Cross(BLACK)]));
        entries.push(entry(
            match (summary.max_distance_aircraft, summary.max_distance_time_s) {
                (Some(id), Some(t)) => format!(
                    "farthest after entering the disc: {:.1} m ({} {id}, t = {t:.1} s)",
                    summary.max_distance_m,
                    self.0.noun()
                ),
                _ => match self.0.noun() {
                    "rover" => "a rover never entered the disc".to_string(),
                    _ => "an aircraft never entered the disc".to_string(),
                },
            },
            &[],
        ));
        legend(&side, "legend", &entries)
    }
}

/// Inter-vehicle errors over time with the +-band: the full +-180 degree range above, +-20 degrees
/// below.
struct Errors<'a>(&'a Run<'a>);

const ZOOM_DEG: f64 = 20.0;

impl Errors<'_> {
    fn panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        caption: &str,
        lim: f64,
    ) -> Result<()> {
        let Run {
            scenario,
            trace,
            summary,
        } = self.0;
        let t_end = self.0.t_end();
        let band = summary.band_deg;
        let mut chart = self.0.time_chart(area, caption, lim)?;
        mesh_style(&mut chart, "time [s]", "error [deg]")
            .y_labels(if lim > 100.0 { 13 } else { 9 })
            .draw()
            .map_err(err)?;
        fill_band(&mut chart, t_end, band, 0.15)?;
        for y in [-band, band] {
            chart
                .draw_series(LineSeries::new(
                    [(0.0, y), (t_end, y)],
                    BAND.stroke_width(1),
                ))
                .map_err(err)?;
        }
        shade_blackouts(&mut chart, scenario, -lim, lim)?;
        for k in 0..trace.edges {
            let truth: Vec<(f64, f64)> = (0..trace.len())
                .map(|i| (trace.t[i], trace.errors(i)[k]))
                .collect();
            draw_clipped(
                &mut chart,
                &truth,
                lim,
                180.0,
                colour(k).mix(0.45).stroke_width(5),
            )?;
        }
        // The on-board view on top, thin, so it stays visible over the true error.
        for k in 0..trace.edges {
            let onboard: Vec<(f64, f64)> = (0..trace.len())
                .map(|i| (trace.t[i], trace.onboard_errors(i)[k]))
                .collect();
            draw_clipped(&mut chart, &onboard, lim, 180.0, colour(k).stroke_width(1))?;
        }
        self.0.settle_line(&mut chart, lim)
    }
}

impl Figure for Errors<'_> {
    fn size(&self) -> (u32, u32) {
        (1150 + LEGEND_W, 900)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let Run {
            scenario,
            trace,
            summary,
        } = self.0;
        let (top, bottom, side) = two_panels(root, 380);
        self.panel(
            &top,
            &format!(
                "{}: inter-vehicle errors e = z - z*, true and as computed on board",
                scenario.name
            ),
            180.0,
        )?;
        self.panel(&bottom, &format!("zoomed to +-{ZOOM_DEG} deg"), ZOOM_DEG)?;
        let band = summary.band_deg;
        let mut entries = vec![entry(
            format!("+-{band} deg settling band"),
            &[Mark::Fill(BAND.mix(0.3))],
        )];
        for k in 0..trace.edges {
            let tail = self.0.id(scenario.formation.edges()[k].tail);
            entries.push(entry(
                format!("{} true", self.0.edge_label(k)),
                &[Mark::Line(colour(k).mix(0.45), 5, None)],
            ));
            entries.push(entry(
                format!(
                    "e{} on board ({} {tail}'s view; gaps: phase stale)",
                    k + 1,
                    self.0.noun()
                ),
                &[solid(colour(k), 1)],
            ));
        }
        entries.push(entry(
            match (summary.settle_status, summary.settle_time_s) {
                (crate::analysis::SettleStatus::Settled, Some(ts)) => format!(
                    "settled at {ts:.1} s (in the band to the end, >= {} s)",
                    summary.settle_dwell_s
                ),
                (crate::analysis::SettleStatus::InBandFromStart, _) => {
                    "in the band before every aircraft reached the disc (nothing settled)"
                        .to_string()
                }
                _ => format!(
                    "not settled (needs {} s in the band to the end)",
                    summary.settle_dwell_s
                ),
            },
            &if summary.settle_time_s.is_some() {
                vec![dashed(BLACK, 2, 8, 5)]
            } else {
                vec![]
            },
        ));
        entries.extend(blackout_entry(scenario));
        legend(&side, "legend", &entries)
    }
}

/// The error norm on a log scale, with the fitted decay and the predicted slope (above), and the
/// amplitudes of the slowest and fastest error modes with theirs (below).
struct Decay<'a>(&'a Run<'a>);

/// The height of each of the decay figure's panels `[px]`.
const DECAY_PANEL_H: u32 = 500;

/// One series of a decay panel: its amplitude per sample, its colour, and the fit and prediction
/// drawn over it.
struct DecaySeries {
    values: Vec<f64>,
    colour: RGBColor,
    width: u32,
    fit: Option<crate::analysis::RateFit>,
    predicted_per_s: f64,
    /// A level drawn dotted across the panel (a mode's fit window's lower end) `[deg]`.
    level: Option<f64>,
}

/// The mode amplitudes are drawn down to this; a one-dimensional projection crosses zero, and its
/// dips below the noise say nothing `[deg]`.
const MODE_PLOT_FLOOR_DEG: f64 = 0.1;

impl Decay<'_> {
    /// A log-scale panel of `series` with each fitted line (solid, thick) and predicted line
    /// (dashed) from its window's start.
    fn panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        caption: &str,
        y_desc: &str,
        series: &[DecaySeries],
    ) -> Result<()> {
        let trace = self.0.trace;
        let t_end = self.0.t_end();
        let all = || series.iter().flat_map(|s| s.values.iter().copied());
        let top = all().fold(1.0, f64::max) * 1.5;
        let bottom = all().fold(top, f64::min).max(1e-3) * 0.7;
        let mut chart = ChartBuilder::on(area)
            .caption(caption, (FAMILY, 22))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t_end, (bottom..top).log_scale())
            .map_err(err)?;
        mesh_style(&mut chart, "time [s]", y_desc)
            .draw()
            .map_err(err)?;
        for s in series {
            chart
                .draw_series(LineSeries::new(
                    trace.t.iter().copied().zip(s.values.iter().copied()),
                    s.colour.stroke_width(s.width),
                ))
                .map_err(err)?;
            if let Some(level) = s.level {
                chart
                    .draw_series(DashedLineSeries::new(
                        [(0.0, level), (t_end, level)],
                        2,
                        4,
                        s.colour.stroke_width(2),
                    ))
                    .map_err(err)?;
            }
        }
        for (k, s) in series.iter().enumerate() {
            let Some(fit) = s.fit else { continue };
            let i0 = trace.t.iter().position(|t| *t >= fit.start_s).unwrap_or(0);
            let y0 = s.values[i0];
            // The norm's fit keeps the colour it always had; a mode's fit is drawn in its own.
            let fitted = if series.len() == 1 {
                colour(1)
            } else {
                s.colour
            };
            let predicted = if k == 0 { BLACK } else { DISC };
            chart
                .draw_series(LineSeries::new(
                    [fit.start_s, fit.end_s]
                        .map(|t| (t, y0 * (-fit.rate_per_s * (t - fit.start_s)).exp())),
                    fitted.stroke_width(3),
                ))
                .map_err(err)?;
            chart
                .draw_series(DashedLineSeries::new(
                    [fit.start_s, fit.end_s]
                        .map(|t| (t, y0 * (-s.predicted_per_s * (t - fit.start_s)).exp())),
                    10,
                    6,
                    predicted.stroke_width(2),
                ))
                .map_err(err)?;
        }
        Ok(())
    }
}

impl Figure for Decay<'_> {
    fn size(&self) -> (u32, u32) {
        (1150 + LEGEND_W, 2 * DECAY_PANEL_H)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let Run {
            scenario,
            trace,
            summary,
        } = self.0;
        let (upper, lower, side) = two_panels(root, DECAY_PANEL_H);
        let track = scenario.track();
        let (formula, mode_formula) = if track.is_circle() {
            ("k v lambda_min / r^2", "k v lambda / r^2")
        } else {
            ("k v lambda_min / (a L)", "k v lambda / (a L)")
        };
        let norms: Vec<f64> = (0..trace.len())
            .map(|i| trace.error_norm(i).max(1e-3))
            .collect();
        let line = colour(0);
        self.panel(
            &upper,
            &format!(
                "{}: error norm |e| (log scale), fitted vs predicted decay",
                scenario.name
            ),
            "|e| [deg]",
            &[DecaySeries {
                values: norms,
                colour: line,
                width: 2,
                fit: summary.rate_fit,
                predicted_per_s: summary.predicted_rate_per_s,
                level: None,
            }],
        )?;
        let mut entries = vec![entry("|e|, norm of the edge errors", &[solid(line, 2)])];
        if let Some(fit) = summary.rate_fit {
            let pred = summary.predicted_rate_per_s;
            entries.push(entry(
                format!(
                    "fitted rate {:.5} 1/s ({:.1} s to {:.1} s, R^2 {:.3})",
                    fit.rate_per_s, fit.start_s, fit.end_s, fit.r_squared
                ),
                &[solid(colour(1), 3)],
            ));
            entries.push(entry(
                format!("predicted {formula} = {pred:.5} 1/s (the slowest mode's)"),
                &[dashed(BLACK, 2, 10, 6)],
            ));
        } else {
            entries.push(entry("no fit window (see the summary)", &[]));
        }
        // The modes: the projections of e onto the slowest and fastest eigenspaces of B^T B.
        let spaces = scenario.formation.eigenspaces();
        let modes: Vec<(
            &crate::analysis::ModeDecay,
            &crate::graph::Eigenspace,
            RGBColor,
        )> = std::iter::once((&summary.slow_mode, &spaces[0], colour(2)))
            .chain(
                summary
                    .fast_mode
                    .as_ref()
                    .map(|m| (m, &spaces[spaces.len() - 1], colour(3))),
            )
            .collect();
        let series: Vec<DecaySeries> = modes
            .iter()
            .map(|(m, space, c)| DecaySeries {
                values: crate::analysis::mode_amplitudes(trace, space)
                    .into_iter()
                    .map(|v| v.max(MODE_PLOT_FLOOR_DEG))
                    .collect(),
                colour: *c,
                width: 1,
                fit: m.rate_fit,
                predicted_per_s: m.predicted_rate_per_s,
                level: Some(m.fit_lower_deg),
            })
            .collect();
        self.panel(
            &lower,
            "error modes: |projection of e onto each eigenspace of B^T B| (log scale)",
            "mode amplitude [deg]",
            &series,
        )?;
        for (k, (m, _, c)) in modes.iter().enumerate() {
            let name = format!("{} mode, lambda = {:.3}", m.mode.as_str(), m.lambda);
            entries.push(entry(name, &[solid(*c, 2)]));
            entries.push(entry(
                format!(
                    "  its window's lower end {:.1} deg ({} x its noise floor or fit_lower_deg)",
                    m.fit_lower_deg,
                    crate::analysis::FLOOR_FACTOR
                ),
                &[dashed(*c, 2, 2, 4)],
            ));
            match (m.rate_fit, m.rate_ratio) {
                (Some(fit), ratio) => {
                    entries.push(entry(
                        format!(
                            "  fitted {:.5} 1/s ({:.1} s to {:.1} s, R^2 {:.3}){}",
                            fit.rate_per_s,
                            fit.start_s,
                            fit.end_s,
                            fit.r_squared,
                            ratio
                                .map(|q| format!(", x{q:.2} of predicted"))
                                .unwrap_or_default()
                        ),
                        &[solid(*c, 3)],
                    ));
                    entries.push(entry(
                        format!(
                            "  predicted {mode_formula} = {:.5} 1/s",
                            m.predicted_rate_per_s
                        ),
                        &[dashed(if k == 0 { BLACK } else { DISC }, 2, 10, 6)],
                    ));
                }
                (None, _) => entries.push(entry(
                    match (m.start_amplitude_deg, m.e_folds) {
                        (Some(a), Some(f)) => format!(
                            "  not excited enough to measure: {a:.1} deg at most, {f:.1} e-folds above its window's lower end, {} needed",
                            crate::analysis::MIN_E_FOLDS
                        ),
                        _ => "  not measured (no fit window)".to_string(),
                    },
                    &[],
                )),
            }
        }
        entries.push(entry(
            match (summary.judged_mode, summary.judged_rate_ratio) {
                (Some(mode), Some(q)) => {
                    format!("rate judged on the {} mode: x{q:.2}", mode.as_str())
                }
                _ => "rate not judged: no mode measured".to_string(),
            },
            &[],
        ));
        legend(&side, "legend", &entries)
    }
}

/// Size commands over time: radius commands `r + u` on circles, semi-axis commands `a + u` on
/// ellipses, with the nominal size, the bounds `size +- pi k N`, and the moments an aircraft had no
/// fresh neighbour (it then flies the nominal size).
struct Radius<'a>(&'a Run<'a>);

impl Figure for Radius<'_> {
    fn size(&self) -> (u32, u32) {
        (1150 + LEGEND_W, 520)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let Run {
            scenario,
            trace,
            summary,
        } = self.0;
        let (area, side) = root.split_horizontally(1150);
        let t_end = self.0.t_end();
        let r = scenario.spec.circle.radius_m;
        let track = scenario.track();
        let sym = track.size_symbol();
        // The commands' bounds `size +- pi k max|N_i|` (a circle: the disc and the inner radius).
        let (lo, hi) =
            track.size_command_bounds_m(r, scenario.spec.gains.k, summary.formation.max_neighbors);
        let n = trace.aircraft;
        let (y0, y1) = (lo - 5.0, hi + 5.0);
        let (caption, y_desc, nominal) = match &scenario.spec.ellipse {
            None => (
                format!("{}: radius commands r + u", scenario.name),
                "radius command [m]".to_string(),
                format!("r = {r} m"),
            ),
            Some(e) => (
                format!(
                    "{}: size commands a + u (semi-axis a of the commanded ellipse)",
                    scenario.name
                ),
                "semi-axis command a + u [m]".to_string(),
                format!("a = {r} m (nominal semi-axis; b = {} m)", e.b_m),
            ),
        };
        let mut chart = ChartBuilder::on(&area)
            .caption(caption, (FAMILY, 22))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t_end, y0..y1)
            .map_err(err)?;
        mesh(&mut chart, "time [s]", &y_desc)?;
        shade_blackouts(&mut chart, scenario, y0, y1)?;
        for y in [hi, lo] {
            level_line(&mut chart, t_end, y, 10, 6, DISC.stroke_width(2))?;
        }
        level_line(&mut chart, t_end, r, 4, 4, BLACK.stroke_width(1))?;
        let mut timeouts = 0usize;
        for a in 0..n {
            let col = colour(a);
            chart
                .draw_series(LineSeries::new(
                    (0..trace.len()).map(|i| (trace.t[i], trace.radius_command[i * n + a])),
                    col.stroke_width(1),
                ))
                .map_err(err)?;
            // Where every neighbour's phase was stale (after the first one arrived): u = 0.
            let mut heard = false;
            let mut marks = Vec::new();
            for i in 0..trace.len() {
                let fresh = trace.fresh_neighbors.get(i * n + a).copied().unwrap_or(0);
                if fresh == 0 && heard {
                    marks.push((trace.t[i], trace.radius_command[i * n + a]));
                }
                heard |= fresh > 0;
            }
            timeouts += marks.len();
            chart
                .draw_series(
                    marks
                        .into_iter()
                        .map(|p| Cross::new(p, 5, col.stroke_width(2))),
                )
                .map_err(err)?;
        }
        let mut entries = vec![
            entry(
                format!(
                    "{sym} + pi k N = {hi:.1} m, {sym} - pi k N = {lo:.1} m (bounds of {sym} + u)"
                ),
                &[dashed(DISC, 2, 10, 6)],
            ),
            entry(nominal, &[dashed(BLACK, 1, 4, 4)]),
        ];
        for a in 0..n {
            entries.push(entry(
                format!(
                    "{} {} ({} neighbour(s))",
                    self.0.noun(),
                    self.0.id(a),
                    summary.formation.neighbor_counts[a]
                ),
                &[solid(colour(a), 2)],
            ));
        }
        entries.push(entry(
            format!(
                "every neighbour's phase older than the {} ms timeout (lost messages, a blackout): u = 0, the aircraft flies {sym} until the next phase ({} samples)",
                scenario.spec.gains.timeout_ms, timeouts
            ),
            &[Mark::Cross(BLACK)],
        ));
        entries.extend(blackout_entry(scenario));
        legend(&side, "legend", &entries)
    }
}

/// A rover's steering over time: the command the guidance computed from the turn rate before
/// `BoundDelta` (thin), the wheels' angle (thick, within the bound), the bound `+-MAX_DELTA` and the
/// steady angle on the nominal circle; the full range above, zoomed to the bound below.
struct Steering<'a>(&'a Run<'a>);

impl Steering<'_> {
    fn panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        caption: &str,
        lim: f64,
    ) -> Result<()> {
        let Run {
            scenario,
            trace,
            summary,
        } = self.0;
        let Some(st) = &summary.steering else {
            return Ok(());
        };
        let t_end = self.0.t_end();
        let limit = st.max_steering_deg;
        let steady = (st.wheelbase_m / scenario.spec.circle.radius_m)
            .atan()
            .to_degrees()
            * f64::from(scenario.spec.circle.direction.sign());
        let mut chart = self.0.time_chart(area, caption, lim)?;
        mesh(&mut chart, "time [s]", "steering angle [deg]")?;
        shade_blackouts(&mut chart, scenario, -lim, lim)?;
        fill_band(&mut chart, t_end, limit.min(lim), 0.10)?;
        for y in [-limit, limit] {
            if y.abs() > lim {
                continue;
            }
            level_line(&mut chart, t_end, y, 10, 6, DISC.stroke_width(2))?;
        }
        level_line(&mut chart, t_end, steady, 4, 4, BLACK.stroke_width(1))?;
        let n = trace.aircraft;
        for a in 0..n {
            let col = colour(a);
            // About one sample per pixel, each step a path of its own: the bitmap backend joins a
            // thick polyline's segments with mitres, which spike where the angle steps.
            let every = (trace.len() / 1200).max(1);
            let wheels: Vec<(f64, f64)> = (0..trace.len())
                .step_by(every)
                .map(|i| (trace.t[i], trace.steering[i * n + a].to_degrees()))
                .collect();
            for seg in clip(&wheels, -lim, lim, f64::INFINITY) {
                chart
                    .draw_series(
                        seg.windows(2).map(|w| {
                            PathElement::new(vec![w[0], w[1]], col.mix(0.45).stroke_width(4))
                        }),
                    )
                    .map_err(err)?;
            }
        }
        for a in 0..n {
            let demand: Vec<(f64, f64)> = (0..trace.len())
                .map(|i| (trace.t[i], trace.steering_demand[i * n + a].to_degrees()))
                .collect();
            draw_clipped(
                &mut chart,
                &demand,
                lim,
                f64::INFINITY,
                colour(a).stroke_width(1),
            )?;
        }
        self.0.settle_line(&mut chart, lim)
    }
}

impl Figure for Steering<'_> {
    fn size(&self) -> (u32, u32) {
        (1150 + LEGEND_W, 800)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let Run {
            scenario,
            trace,
            summary,
        } = self.0;
        let Some(st) = &summary.steering else {
            return Ok(());
        };
        let (top, bottom, side) = two_panels(root, 400);
        let full = trace
            .steering_demand
            .iter()
            .fold(1.1 * st.max_steering_deg, |m, d| {
                m.max(1.08 * d.to_degrees().abs())
            });
        self.panel(
            &top,
            &format!(
                "{}: steering commands (before the bound) and wheel angles",
                scenario.name
            ),
            full.min(90.0),
        )?;
        // Down to the angles that fly the commanded circles, r +- pi k N.
        let zoom = (2.0 * st.smallest_circle_steering_deg).ceil().max(2.0);
        self.panel(
            &bottom,
            &format!(
                "zoomed to +-{zoom} deg (the circle r - pi k N = {:.2} m is flown at {:.1} deg)",
                st.smallest_commanded_radius_m, st.smallest_circle_steering_deg
            ),
            zoom,
        )?;
        let mut entries = vec![
            entry(
                format!(
                    "+-MAX_DELTA = {} deg: the steering bound (tightest turn L / tan = {:.2} m)",
                    st.max_steering_deg, st.min_turn_radius_m
                ),
                &[Mark::Fill(BAND.mix(0.2)), dashed(DISC, 2, 10, 6)],
            ),
            entry(
                format!(
                    "steady angle on r = {} m: atan(L / r), L = {} m",
                    scenario.spec.circle.radius_m, st.wheelbase_m
                ),
                &[dashed(BLACK, 1, 4, 4)],
            ),
        ];
        for a in 0..trace.aircraft {
            entries.push(entry(
                format!(
                    "rover {}: command -atan(omega L / v), max {:.1} deg, bounded on {:.1} % of ticks",
                    self.0.id(a),
                    st.max_command_per_rover_deg[a],
                    100.0 * st.clamped_share_per_rover[a]
                ),
                &[solid(colour(a), 1)],
            ));
            entries.push(entry(
                format!("rover {}: wheels (bounded)", self.0.id(a)),
                &[Mark::Line(colour(a).mix(0.45), 4, None)],
            ));
        }
        if let Some(ts) = summary.settle_time_s {
            entries.push(entry(
                format!("settled at {ts:.1} s"),
                &[dashed(BLACK, 2, 8, 5)],
            ));
        }
        entries.push(entry(st.phrase(), &[]));
        entries.extend(blackout_entry(scenario));
        legend(&side, "legend", &entries)
    }
}

/// Histogram of the settle times of the runs that settled, with their percentiles; the runs that
/// did not settle (and those in the band from the start) are counted in the legend.
struct Histogram<'a> {
    title: &'a str,
    settle_times: &'a [f64],
    not_settled: usize,
    in_band_from_start: usize,
}

impl Figure for Histogram<'_> {
    fn size(&self) -> (u32, u32) {
        (900 + LEGEND_W, 500)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let (area, side) = root.split_horizontally(900);
        let times = self.settle_times;
        let max_t = times.iter().copied().fold(1.0, f64::max);
        let bins = 30usize;
        let width = max_t / bins as f64;
        let mut counts = vec![0u32; bins];
        for t in times {
            counts[((t / width) as usize).min(bins - 1)] += 1;
        }
        let top = f64::from(counts.iter().copied().max().unwrap_or(1).max(1));
        let mut chart = ChartBuilder::on(&area)
            .caption(format!("{}: settle times", self.title), (FAMILY, 22))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(55)
            // One empty bin of room at the right: the last bar ends inside the frame.
            .build_cartesian_2d(0.0..width * (bins + 1) as f64, 0.0..top * 1.1)
            .map_err(err)?;
        mesh(&mut chart, "settle time [s]", "runs")?;
        let bar = colour(0);
        chart
            .draw_series(counts.iter().enumerate().map(|(b, c)| {
                let x0 = b as f64 * width;
                Rectangle::new(
                    [(x0, 0.0), (x0 + width, f64::from(*c))],
                    bar.mix(0.75).filled(),
                )
            }))
            .map_err(err)?;
        let mut entries = vec![entry(
            format!("{} runs settled", times.len()),
            &[Mark::Fill(bar.mix(0.75))],
        )];
        if let Some(d) = crate::distribution::Distribution::of(times) {
            for (q, v, mark) in [
                ("p50", d.p50, dashed(BLACK, 2, 8, 5)),
                ("p90", d.p90, dashed(colour(1), 2, 8, 5)),
                ("p99", d.p99, dashed(colour(3), 2, 3, 3)),
            ] {
                let Mark::Line(c, w, Some((dash, gap))) = mark else {
                    continue;
                };
                chart
                    .draw_series(DashedLineSeries::new(
                        [(v, 0.0), (v, top * 1.1)],
                        dash as u32,
                        gap as u32,
                        c.stroke_width(w),
                    ))
                    .map_err(err)?;
                entries.push(entry(format!("{q} = {v:.1} s"), &[mark]));
            }
            entries.push(entry(format!("max = {:.1} s", d.max), &[]));
        }
        entries.push(entry(format!("{} runs not settled", self.not_settled), &[]));
        entries.push(entry(
            format!(
                "{} runs in the band before every aircraft reached the disc",
                self.in_band_from_start
            ),
            &[],
        ));
        legend(&side, "legend", &entries)
    }
}

/// Writes the histogram of settle times to `path` (SVG) and beside it as PNG.
pub fn settle_histogram(
    path: &Path,
    title: &str,
    settle_times: &[f64],
    not_settled: usize,
    in_band_from_start: usize,
) -> Result<Vec<PathBuf>> {
    save(
        &Histogram {
            title,
            settle_times,
            not_settled,
            in_band_from_start,
        },
        path,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_keeps_series_inside_and_breaks_wraps() {
        let pts = [
            (0.0, 0.0),
            (1.0, 30.0),
            (2.0, 10.0),
            (3.0, 179.0),
            (4.0, -179.0),
        ];
        let segs = clip(&pts, -20.0, 20.0, 180.0);
        assert!(
            segs.iter()
                .flatten()
                .all(|(_, y)| (-20.0..=20.0).contains(y)),
            "{segs:?}"
        );
        // Out at 20 between samples 0 and 1, back in between 1 and 2, out again towards 179.
        assert_eq!(segs.len(), 2, "{segs:?}");
        assert_eq!(segs[1][0], (1.5, 20.0));
        assert!((segs[0][1].0 - 2.0 / 3.0).abs() < 1e-12);
        // The +-180 wrap between samples 3 and 4 draws nothing across the full panel.
        let full = clip(&pts, -180.0, 180.0, 180.0);
        assert!(
            full.iter().all(|s| s.iter().all(|p| p.0 <= 3.0)),
            "{full:?}"
        );
    }

    #[test]
    fn labels_wrap_at_spaces() {
        assert_eq!(wrap("a bb ccc", 4), vec!["a bb", "ccc"]);
        assert_eq!(wrap("", 4), vec![""]);
    }
}
