//! The commands against their bounds: each aircraft's radius command, a rover's steering.

use anyhow::Result;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::draw::{
    BAND, DISC, FAMILY, Figure, LEGEND_W, Mark, blackout_entry, clip, dashed, draw_clipped, entry,
    err, fill_band, legend, level_line, mesh, shade_blackouts, solid, two_panels,
};
use super::{Run, colour};

/// Size commands over time: radius commands `r + u` on circles, semi-axis commands `a + u` on
/// ellipses, with the nominal size, the bounds `size +- pi k N`, and the moments an aircraft had no
/// fresh neighbour (it then flies the nominal size).
pub(super) struct Radius<'a>(pub(super) &'a Run<'a>);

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
pub(super) struct Steering<'a>(pub(super) &'a Run<'a>);

impl Steering<'_> {
    pub(super) fn panel<DB: DrawingBackend>(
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
