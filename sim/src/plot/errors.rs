//! The edge errors with the +-band, full range and zoomed.

use anyhow::Result;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::draw::{
    BAND, Chart, Entry, Figure, Mark, blackout_entry, dashed, draw_clipped, entry, err, fill_band,
    mesh_style, shade_blackouts, solid,
};
use super::{Run, colour};

/// Inter-vehicle errors over time with the +-band: the full +-180 degree range above, +-20 degrees
/// below.
pub(super) struct Errors<'a>(pub(super) &'a Run<'a>);

const ZOOM_DEG: f64 = 20.0;

impl Errors<'_> {
    /// One panel's series, within `-lim..lim`.
    fn panel<DB: DrawingBackend>(&self, chart: &mut Chart<'_, DB>, lim: f64) -> Result<()> {
        let (scenario, trace, summary) = self.0.parts();
        let t_end = self.0.t_end();
        let band = summary.band_deg;
        mesh_style(chart, "time [s]", "error [deg]")
            .y_labels(if lim > 100.0 { 13 } else { 9 })
            .draw()
            .map_err(err)?;
        fill_band(chart, t_end, band, 0.15)?;
        for y in [-band, band] {
            chart
                .draw_series(LineSeries::new(
                    [(0.0, y), (t_end, y)],
                    BAND.stroke_width(1),
                ))
                .map_err(err)?;
        }
        shade_blackouts(chart, scenario, -lim, lim)?;
        for k in 0..trace.edges {
            let truth: Vec<(f64, f64)> = (0..trace.len())
                .map(|i| (trace.t[i], trace.errors(i)[k]))
                .collect();
            draw_clipped(
                chart,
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
            draw_clipped(chart, &onboard, lim, 180.0, colour(k).stroke_width(1))?;
        }
        Ok(())
    }
}

impl Figure for Errors<'_> {
    const DATA_SIZE: (u32, u32) = (1150, 900);

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<Vec<Entry>> {
        let (scenario, trace, summary) = self.0.parts();
        let (top, bottom) = area.split_vertically(380);
        let caption = format!(
            "{}: inter-vehicle errors e = z - z*, true and as computed on board",
            scenario.name
        );
        self.0
            .time_panel(&top, &caption, 180.0, |chart| self.panel(chart, 180.0))?;
        let caption = format!("zoomed to +-{ZOOM_DEG} deg");
        self.0.time_panel(&bottom, &caption, ZOOM_DEG, |chart| {
            self.panel(chart, ZOOM_DEG)
        })?;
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
        Ok(entries)
    }
}
