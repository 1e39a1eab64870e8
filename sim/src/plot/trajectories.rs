//! Trajectories seen from above, with the target circle and the confinement disc.

use anyhow::Result;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::draw::{
    CHART, DISC, Entry, FAMILY, Figure, Mark, chart, dashed, entry, err, mesh, solid,
};
use super::{Run, colour};
use crate::shape::Track;

/// Trajectories seen from above, with the target circle and the confinement disc.
pub(super) struct Trajectories<'a>(pub(super) &'a Run<'a>);

impl Trajectories<'_> {
    /// The legend: the target curve, the disc, the wind, each aircraft's distances, the marks.
    fn entries(&self, track: &Track, r: f64, disc: f64) -> Vec<Entry> {
        let (scenario, trace, summary) = self.0.parts();
        let n = trace.aircraft;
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
        entries
    }
}

impl Figure for Trajectories<'_> {
    const DATA_SIZE: (u32, u32) = (900, 900);

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<Vec<Entry>> {
        let (scenario, trace, summary) = self.0.parts();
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
        let mut chart = chart(
            area,
            &format!("{}: trajectories seen from above (north up)", scenario.name),
            CHART,
            c[0] - half..c[0] + half,
            c[1] - half..c[1] + half,
        )?;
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
        Ok(self.entries(&track, r, disc))
    }
}
