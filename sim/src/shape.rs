//! The curve the formation flies, as the simulator sees it: the library's own
//! [`gvf_dcf::ClosedCurve`] (the one the tick flies) about the scenario's centre, with `f64` helpers
//! for the analysis, the starts and the plots. Nothing here restates a shape's geometry: phases,
//! sizes, the confinement disc and the points drawn all come from the library.
//!
//! Frames and signs are the library's: ENU `[m]` about the centre, phases counter-clockwise from east
//! `[rad]`, a member of the family picked by its size (a circle's size is its radius) `[m]`.

use gvf_dcf::curve::{self, CircleFamily, ClosedCurve, EllipseFamily, Shape, WindCircleFamily};
use nalgebra::Vector2;

/// The shapes a scenario can fly (the scenario format's registry of [`ClosedCurve`]s).
// The ellipse carries its arc-length table; a track is built once per run.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Curve {
    /// Circles: the paper's formation.
    Circle(CircleFamily),
    /// Ellipses of one aspect and orientation.
    Ellipse(EllipseFamily),
}

impl Curve {
    /// The library's view of the shape: what a [`gvf_dcf::State`] flying it holds, and the
    /// [`ClosedCurve`] every figure here is computed on.
    pub fn shape(&self) -> Shape<'_> {
        match self {
            Curve::Circle(_) => Shape::Circle,
            Curve::Ellipse(family) => Shape::Ellipse(family),
        }
    }
}

/// A family of curves about a centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Track {
    /// Centre east, north `[m]`.
    pub center_m: [f64; 2],
    /// The shape.
    pub curve: Curve,
    /// The wind bound the circles are flown with (`State::set_wind_bound`; 0 without the wind
    /// tick): the wind tick moves each circle of radius `S` by up to `ratio S` across the wind, so
    /// the confinement disc grows by `1 + ratio`.
    pub wind_ratio: f64,
    /// Where the wind tick moves the circle of radius 1 m in the steady wind at `t = 0` (east,
    /// north; 0 without it): what the plots draw as the target circle `[m/m]`.
    pub wind_shift_per_m: [f64; 2],
}

impl Track {
    /// Circles about `center_m`.
    pub fn circles(center_m: [f64; 2]) -> Self {
        Track {
            center_m,
            curve: Curve::Circle(CircleFamily),
            wind_ratio: 0.0,
            wind_shift_per_m: [0.0; 2],
        }
    }

    /// Ellipses about `center_m` of aspect `b / a` turned clockwise by `alpha_rad`; `None` for an
    /// aspect or angle the library refuses.
    pub fn ellipses(center_m: [f64; 2], aspect: f64, alpha_rad: f64) -> Option<Self> {
        Some(Track {
            center_m,
            curve: Curve::Ellipse(EllipseFamily::new(aspect as f32, alpha_rad as f32)?),
            wind_ratio: 0.0,
            wind_shift_per_m: [0.0; 2],
        })
    }

    /// These circles flown by the wind tick with the wind bound `ratio` (ellipses are flown
    /// without the wind: unchanged).
    pub fn with_wind_ratio(mut self, ratio: f64) -> Self {
        if self.is_circle() {
            self.wind_ratio = ratio;
        }
        self
    }

    /// These circles as the wind tick flies them in the steady wind `wind_mps` (towards east,
    /// north) at `airspeed_mps` in the direction `s` (`+1` clockwise), the wind bounded by the
    /// track's ratio as the library bounds it (`WindCircleFamily::bounded`, the family the state's
    /// wind tick holds): moved across the wind (the plots' target circle).
    pub fn with_wind_shift(mut self, wind_mps: [f64; 2], airspeed_mps: f64, s: f64) -> Self {
        let wind = Vector2::new(wind_mps[0] as f32, wind_mps[1] as f32);
        if let (true, Some(family)) = (
            self.is_circle(),
            WindCircleFamily::bounded(wind, airspeed_mps as f32, s as f32, self.wind_ratio as f32),
        ) {
            let c = family.center_offset_m(1.0);
            self.wind_shift_per_m = [f64::from(c.x), f64::from(c.y)];
        }
        self
    }

    /// `true` for circles (the size is the radius `r`), `false` for ellipses (the size is the
    /// semi-axis `a` along east before the rotation).
    pub fn is_circle(&self) -> bool {
        matches!(self.curve, Curve::Circle(_))
    }

    /// The name of the size in labels: `r` for circles, `a` (the semi-axis) for ellipses.
    pub fn size_symbol(&self) -> &'static str {
        if self.is_circle() { "r" } else { "a" }
    }

    /// The interval of size commands with `neighbors` neighbours, `size -+ pi k N`, in the library's
    /// `f32` (for circles the same numbers as the inner radius and the confinement disc) `[m]`.
    pub fn size_command_bounds_m(&self, size_m: f64, gain_k: f64, neighbors: usize) -> (f64, f64) {
        let margin = curve::confinement_margin_m(gain_k as f32, neighbors);
        let size = size_m as f32;
        (f64::from(size - margin), f64::from(size + margin))
    }

    fn offset(&self, east_m: f64, north_m: f64) -> Vector2<f32> {
        Vector2::new(
            (east_m - self.center_m[0]) as f32,
            (north_m - self.center_m[1]) as f32,
        )
    }

    /// The formation's phase of the point `(east_m, north_m)` `[rad]`, as the tick computes it.
    pub fn phase_rad(&self, east_m: f64, north_m: f64) -> f64 {
        f64::from(self.curve.shape().phase_rad(self.offset(east_m, north_m)))
    }

    /// A legend line for the member of size `size_m`: "target circle r = 80 m" or "target ellipse
    /// 160 m x 80 m, turned 30 deg clockwise".
    pub fn describe_m(&self, size_m: f64) -> String {
        match &self.curve {
            Curve::Circle(_) if self.wind_shift_per_m != [0.0; 2] => format!(
                "target circle r = {size_m} m, moved {:.1} m across the wind",
                self.wind_shift_per_m[0].hypot(self.wind_shift_per_m[1]) * size_m
            ),
            Curve::Circle(_) => format!("target circle r = {size_m} m"),
            Curve::Ellipse(e) => format!(
                "target ellipse {size_m} m x {} m, turned {:.0} deg clockwise",
                f64::from(e.aspect()) * size_m,
                f64::from(e.alpha_rad()).to_degrees()
            ),
        }
    }

    /// The point of the member of size `size_m` at phase `phase_rad`, east and north `[m]`.
    pub fn point_m(&self, phase_rad: f64, size_m: f64) -> [f64; 2] {
        let p = self.curve.shape().point_m(phase_rad as f32, size_m as f32);
        [
            self.center_m[0] + f64::from(p.x),
            self.center_m[1] + f64::from(p.y),
        ]
    }

    /// The closed polyline of the member of size `size_m` (361 points) `[m]`.
    pub fn outline_m(&self, size_m: f64) -> Vec<(f64, f64)> {
        let [se, sn] = self.wind_shift_per_m;
        (0..=360)
            .map(|d| {
                let p = self.point_m(f64::from(d).to_radians(), size_m);
                (p[0] + se * size_m, p[1] + sn * size_m)
            })
            .collect()
    }

    /// Position and heading (clockwise from north) of an aircraft on the member of size `size_m` at
    /// phase `phase_rad`, flying it in direction `s` (`+1` clockwise) `[m, m, rad]`.
    pub fn start_on(&self, phase_rad: f64, size_m: f64, s: f64) -> (f64, f64, f64) {
        let p = self.point_m(phase_rad, size_m);
        // Clockwise (s = +1) flies towards decreasing phase: the tangent from a step back in phase.
        let step = 1e-3;
        let ahead = self.point_m(phase_rad - s * step, size_m);
        let (ve, vn) = (ahead[0] - p[0], ahead[1] - p[1]);
        (p[0], p[1], ve.atan2(vn))
    }

    /// Signed distance from the point to the member of size `size_m`, along the ray from the centre
    /// (positive outside) `[m]`: the phase depends only on the direction of the offset, so the
    /// member's point at the same phase lies on that ray.
    pub fn distance_to_member_m(&self, east_m: f64, north_m: f64, size_m: f64) -> f64 {
        let offset = self.offset(east_m, north_m);
        let on = self
            .curve
            .shape()
            .point_m(self.curve.shape().phase_rad(offset), size_m as f32);
        f64::from(offset.norm() - on.norm())
    }

    /// Length of the member of size `size_m` per radian of phase `[m/rad]`.
    pub fn metres_per_rad(&self, size_m: f64) -> f64 {
        f64::from(self.curve.shape().metres_per_rad(size_m as f32))
    }

    /// The library's confinement disc for `neighbors` neighbours: the outer radius of the largest
    /// member the formation can command `[m]`.
    pub fn confinement_radius_m(&self, size_m: f64, gain_k: f64, neighbors: usize) -> f64 {
        let bounded = curve::WindBound {
            curve: self.curve.shape(),
            ratio: self.wind_ratio as f32,
        };
        f64::from(curve::confinement_radius_m(
            &bounded,
            size_m as f32,
            gain_k as f32,
            neighbors,
        ))
    }

    /// The smallest distance from the centre of the smallest member the formation can command for
    /// `neighbors` neighbours `[m]`.
    pub fn confinement_inner_m(&self, size_m: f64, gain_k: f64, neighbors: usize) -> f64 {
        f64::from(curve::confinement_inner_m(
            &self.curve.shape(),
            size_m as f32,
            gain_k as f32,
            neighbors,
        ))
    }

    /// The library's confinement condition for `neighbors` neighbours.
    pub fn confinement_holds(&self, size_m: f64, gain_k: f64, neighbors: usize) -> bool {
        curve::confinement_holds(&self.curve.shape(), size_m as f32, gain_k as f32, neighbors)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn given_circles_when_starting_on_one_then_the_aircraft_is_on_it_flying_along_it() {
        let track = Track::circles([10.0, -20.0]);
        // Clockwise at phase 0 (east of the centre): heading south, 180 degrees.
        let (e, n, heading) = track.start_on(0.0, 80.0, 1.0);
        assert!(
            (e - 90.0).abs() < 1e-3 && (n + 20.0).abs() < 1e-3,
            "({e}, {n})"
        );
        assert!(
            (heading.abs() - core::f64::consts::PI).abs() < 1e-3,
            "heading {heading}"
        );
        // Counter-clockwise at phase 90 degrees (north of the centre): heading west, -90 degrees.
        let (_, _, heading) = track.start_on(core::f64::consts::FRAC_PI_2, 80.0, -1.0);
        assert!(
            (heading + core::f64::consts::FRAC_PI_2).abs() < 1e-3,
            "heading {heading}"
        );
        assert!(track.distance_to_member_m(e, n, 80.0).abs() < 1e-3);
        assert!((track.distance_to_member_m(10.0, 80.0, 80.0) - 20.0).abs() < 1e-3);
        assert!((track.phase_rad(10.0, 80.0) - core::f64::consts::FRAC_PI_2).abs() < 1e-6);
    }

    /// At the largest bound, a wind above it moves every circle by the bound itself, across the
    /// wind: the wind vector scaled down to the bound in `f64` rounds its ratio above the bound in
    /// `f32` for some directions, and the family built from it was refused (no moved circle).
    #[test]
    fn given_the_largest_bound_when_the_wind_is_above_it_then_every_circle_is_moved_by_the_bound() {
        let ratio = f64::from(curve::MAX_WIND_RATIO);
        let track = Track::circles([0.0, 0.0]).with_wind_ratio(ratio);
        let mut cases = 0;
        for airspeed_mps in [9.0, 12.0, 13.0, 17.5, 22.0] {
            for step in 0..90 {
                let towards_rad = f64::from(step) * 4.0_f64.to_radians();
                let speed_mps = 1.25 * ratio * airspeed_mps;
                let wind = [speed_mps * towards_rad.cos(), speed_mps * towards_rad.sin()];
                for s in [1.0, -1.0] {
                    let [x, y] = track
                        .with_wind_shift(wind, airspeed_mps, s)
                        .wind_shift_per_m;
                    let moved = x.hypot(y);
                    assert!(
                        (moved - ratio).abs() < 1e-5,
                        "wind {wind:?} at {airspeed_mps} m/s, s = {s}: moved by {moved} m/m, expected {ratio}"
                    );
                    // Across the wind: to the right of it for counter-clockwise travel.
                    let across = (wind[0] * y - wind[1] * x) / speed_mps;
                    assert!(
                        (across - s * moved).abs() < 1e-5,
                        "{wind:?} s = {s}: {x}, {y}"
                    );
                    cases += 1;
                }
            }
        }
        assert_eq!(cases, 900);
    }
}
