//! Each aircraft's size command (radius, or semi-axis on ellipses) against its bounds.

use anyhow::Result;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::draw::{
    CHART, DISC, Entry, Figure, Mark, blackout_entry, chart, dashed, entry, err, level_line, mesh,
    shade_blackouts, solid,
};
use super::{Run, colour};

/// Size commands over time: radius commands `r + u` on circles, semi-axis commands `a + u` on
/// ellipses, with the nominal size, the bounds `size +- pi k N`, and the moments an aircraft had no
/// fresh neighbour (it then flies the nominal size).
pub(super) struct Radius<'a>(pub(super) &'a Run<'a>);

impl Figure for Radius<'_> {
    const DATA_SIZE: (u32, u32) = (1150, 520);

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<Vec<Entry>> {
        let (scenario, trace, summary) = self.0.parts();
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
        let mut chart = chart(area, &caption, CHART, 0.0..t_end, y0..y1)?;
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
        Ok(entries)
    }
}
