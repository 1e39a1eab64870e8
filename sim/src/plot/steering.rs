//! A rover's steering commands against their bound, full range and zoomed.

use anyhow::Result;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::draw::{
    BAND, Chart, DISC, Entry, Figure, Mark, blackout_entry, clip, dashed, draw_clipped, entry, err,
    fill_band, level_line, mesh, shade_blackouts, solid,
};
use super::{Run, colour};
use crate::analysis::SteeringSummary;

/// A rover's steering over time: the command the guidance computed from the turn rate before
/// `BoundDelta` (thin), the wheels' angle (thick, within the bound), the bound `+-MAX_DELTA` and the
/// steady angle on the nominal circle; the full range above, zoomed to the bound below.
pub(super) struct Steering<'a>(pub(super) &'a Run<'a>, pub(super) &'a SteeringSummary);

impl Steering<'_> {
    /// One panel's series, within `-lim..lim`.
    fn panel<DB: DrawingBackend>(&self, chart: &mut Chart<'_, DB>, lim: f64) -> Result<()> {
        let (scenario, trace, _) = self.0.parts();
        let st = self.1;
        let t_end = self.0.t_end();
        let limit = st.max_steering_deg;
        let steady = (st.wheelbase_m / scenario.spec.circle.radius_m)
            .atan()
            .to_degrees()
            * f64::from(scenario.spec.circle.direction.sign());
        mesh(chart, "time [s]", "steering angle [deg]")?;
        shade_blackouts(chart, scenario, -lim, lim)?;
        fill_band(chart, t_end, limit.min(lim), 0.10)?;
        for y in [-limit, limit] {
            if y.abs() > lim {
                continue;
            }
            level_line(chart, t_end, y, 10, 6, DISC.stroke_width(2))?;
        }
        level_line(chart, t_end, steady, 4, 4, BLACK.stroke_width(1))?;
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
                chart,
                &demand,
                lim,
                f64::INFINITY,
                colour(a).stroke_width(1),
            )?;
        }
        Ok(())
    }
}

impl Figure for Steering<'_> {
    const DATA_SIZE: (u32, u32) = (1150, 800);

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<Vec<Entry>> {
        let (scenario, trace, summary) = self.0.parts();
        let st = self.1;
        let (top, bottom) = area.split_vertically(400);
        let full = trace
            .steering_demand
            .iter()
            .fold(1.1 * st.max_steering_deg, |m, d| {
                m.max(1.08 * d.to_degrees().abs())
            });
        let caption = format!(
            "{}: steering commands (before the bound) and wheel angles",
            scenario.name
        );
        let full = full.min(90.0);
        self.0
            .time_panel(&top, &caption, full, |chart| self.panel(chart, full))?;
        // Down to the angles that fly the commanded circles, r +- pi k N.
        let zoom = (2.0 * st.smallest_circle_steering_deg).ceil().max(2.0);
        let caption = format!(
            "zoomed to +-{zoom} deg (the circle r - pi k N = {:.2} m is flown at {:.1} deg)",
            st.smallest_commanded_radius_m, st.smallest_circle_steering_deg
        );
        self.0
            .time_panel(&bottom, &caption, zoom, |chart| self.panel(chart, zoom))?;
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
        Ok(entries)
    }
}
