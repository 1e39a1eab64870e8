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

use anyhow::Result;
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::analysis::Summary;
use crate::scenario::Scenario;
use crate::sim::Trace;

mod decay;
mod draw;
mod errors;
mod histogram;
mod radius;
mod steering;
mod trajectories;
use decay::Decay;
use draw::{Chart, TIME_PANEL, chart, err, save};
use errors::Errors;
pub use histogram::settle_histogram;
use radius::Radius;
use steering::Steering;
use trajectories::Trajectories;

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
    if let (false, Some(steering)) = (trace.steering.is_empty(), &summary.steering) {
        files.extend(save(&Steering(&run, steering), &dir.join("steering.svg"))?);
    }
    Ok(files)
}

struct Run<'a> {
    scenario: &'a Scenario,
    trace: &'a Trace,
    summary: &'a Summary,
}

impl Run<'_> {
    /// The scenario, the trace and the summary, for a figure to take apart in one line.
    fn parts(&self) -> (&Scenario, &Trace, &Summary) {
        (self.scenario, self.trace, self.summary)
    }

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

    /// A panel over the run's time by `-lim..lim` (the errors' and the steering's, full range and
    /// zoomed): `series` draws its mesh and data, then the settle time is dashed across it when the
    /// run settled.
    fn time_panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        caption: &str,
        lim: f64,
        series: impl FnOnce(&mut Chart<'_, DB>) -> Result<()>,
    ) -> Result<()> {
        let mut chart = chart(area, caption, TIME_PANEL, 0.0..self.t_end(), -lim..lim)?;
        series(&mut chart)?;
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

#[cfg(test)]
mod tests;
