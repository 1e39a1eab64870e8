//! The circles in wind: the paper's circles, with the phase measured in time instead of angle.
//!
//! At constant airspeed `v` in a wind `w`, an aircraft flying a circle of radius `S` has the ground
//! speed `v_t(theta) = w . t(theta) + sqrt(v^2 - (w . n(theta))^2)` along it (`t` the direction of
//! travel, `n` the outward normal at polar angle `theta`). Aircraft at different polar angles
//! therefore turn about the centre at different rates `v_t / S`, and a formation spread around the
//! circle swings once a lap (48 degrees at 5 m/s in 13 m/s: the consensus on polar angles sees the
//! wind as a disturbance it cannot reject).
//!
//! This family keeps the circles and changes the phase: the phase of a point is the share of the
//! lap's *time* spent reaching it, `tau(theta) = 2 pi t(theta) / T`. Every aircraft on a circle then
//! advances its phase at the same rate `2 pi / T(S)` whatever its polar angle, exactly (the tangent
//! of a circle is `t`), and `T(S)` is proportional to `S`: the formation law on these phases is the
//! paper's with the speed `v_e = 2 pi S / T(S)`, so its convergence and its confinement bound
//! (`r + pi k N`, circles flown as in calm air) hold unchanged in wind.
//!
//! With `k = |w| / v` and `phi = theta - theta_w` the polar angle from the wind's direction,
//! `1 / v_t = (sqrt(v^2 - |w|^2 cos^2 phi) + sigma |w| sin phi) / (v^2 - |w|^2)` (`sigma = +1`
//! counter-clockwise, `-1` clockwise), so `d tau / d theta = (sqrt(1 - k^2 cos^2 phi) + sigma k
//! sin phi) / c0` and `tau = theta + (A2 sin 2phi / 2 + A4 sin 4phi / 4 + A6 sin 6phi / 6 - sigma k
//! cos phi) / c0`, where `sqrt(1 - k^2 cos^2 phi) = c0 + A2 cos 2phi + A4 cos 4phi + A6 cos 6phi +
//! ...` is expanded to `k^8` (at the largest ratio accepted, 0.8, the phase is within 0.2 degree of
//! the exact time share, 0.18 at worst; 0.1 degree up to `k = 0.76`; at 0.38 within 3e-5 degree).
//! `v_e = v (1 - k^2) / c0`.
//!
//! Frames and signs are the library's ([`crate::gvf`]): ENU offsets from the centre `[m]`, the wind
//! ENU (where the air goes) `[m/s]`, `s = +1` clockwise.

use nalgebra::Vector2;

use super::{CircleFamily, ClosedCurve};
use crate::gvf::{Degenerate, GvfCommand, GvfGains, Kinematics};
use crate::math::{atan2, checked_div, sin_cos, sqrt, wrap_pi};

/// Largest wind-to-airspeed ratio `|w| / v` the phase is shaped for (`gvf_dcf_set_wind_bound`):
/// below 1 for a circle to be flyable at all, and where the phase's expansion is within 0.2 degree.
pub const MAX_WIND_RATIO: f32 = 0.8;

/// The circles about a centre in the wind `w` at airspeed `v`, with the time-share phase: its
/// coefficients, computed once when the wind is set (`gvf_dcf_set_wind`) and kept in the state, so
/// that the tick pays for the phase only. Plain data; every field 0 when no wind is set.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WindCircleFamily {
    /// The wind's direction, a unit vector (ENU: east, north).
    wind_unit: [f32; 2],
    /// `k = |w| / v`, in `(0, MAX_WIND_RATIO]`.
    ratio: f32,
    /// The sense of travel `sigma`: `+1` counter-clockwise, `-1` clockwise (`-s`).
    sigma: f32,
    /// `1 / c0`.
    inv_c0: f32,
    /// `A2 / (2 c0)`, `A4 / (4 c0)`, `A6 / (6 c0)`: the lead's sine terms.
    harmonics: [f32; 3],
    /// `-sigma k / c0`: the lead's cosine term.
    pub(crate) cos_coefficient: f32,
    /// The speed at which the phase advances, `v_e = v (1 - k^2) / c0` `[m/s]`.
    phase_speed_mps: f32,
}

impl WindCircleFamily {
    /// The family for the wind `wind_mps` (ENU, where the air goes) at airspeed `airspeed_mps`, for
    /// travel in the direction `s` (`+1` clockwise, `-1` counter-clockwise). `None` unless the
    /// airspeed is at least 1 m/s (below it the ratio means nothing), the wind is at least the
    /// epsilon and at most `MAX_WIND_RATIO v`, and every value finite.
    pub fn new(wind_mps: Vector2<f32>, airspeed_mps: f32, s: f32) -> Option<Self> {
        Self::bounded(wind_mps, airspeed_mps, s, f32::INFINITY)
    }

    /// [`WindCircleFamily::new`] for the wind taken as at most `ratio_max` times the airspeed
    /// (`gvf_dcf_set_wind_bound`): a stronger wind keeps its direction and has the ratio
    /// `ratio_max` exactly, and is no wind when `ratio_max` times the airspeed is below the
    /// epsilon (a bound of 0). The ratio is bounded, not the wind vector scaled down to the bound:
    /// the ratio of the scaled vector rounds above the bound about one time in two, which at the
    /// largest bound, `MAX_WIND_RATIO`, refused the wind and turned the wind tick into the plain one.
    pub fn bounded(
        wind_mps: Vector2<f32>,
        airspeed_mps: f32,
        s: f32,
        ratio_max: f32,
    ) -> Option<Self> {
        if !(airspeed_mps >= 1.0 && airspeed_mps.is_finite()) {
            return None;
        }
        let speed = sqrt(wind_mps.norm_squared());
        let inv_speed = checked_div(1.0, speed)?;
        let mut k = speed * (1.0 / airspeed_mps);
        if k > ratio_max {
            // The bounded wind, ratio_max v, below the epsilon is no wind.
            checked_div(1.0, ratio_max * airspeed_mps)?;
            k = ratio_max;
        }
        (k <= MAX_WIND_RATIO).then_some(())?;
        let k2 = k * k;
        let k4 = k2 * k2;
        // The cosine series of sqrt(1 - k^2 cos^2 phi) to k^8 (module doc), in Horner form in k^2,
        // already divided by 2, 4 and 6 for the sine terms of the lead.
        let c0 = 1.0
            + k2 * (-1.0 / 4.0
                + k2 * (-3.0 / 64.0 + k2 * (-10.0 / 512.0 + k2 * (-175.0 / 16384.0))));
        let h2 = k2
            * (-1.0 / 8.0 + k2 * (-1.0 / 32.0 + k2 * (-15.0 / 1024.0 + k2 * (-140.0 / 16384.0))));
        let h4 = k4 * (-1.0 / 256.0 + k2 * (-6.0 / 2048.0 + k2 * (-35.0 / 16384.0)));
        let h6 = k4 * k2 * (-1.0 / 3072.0 + k2 * (-40.0 / 98304.0));
        // c0 >= 0.81 for k <= 0.8: nothing to guard.
        let inv_c0 = 1.0 / c0;
        let sigma = if s > 0.0 { -1.0 } else { 1.0 };
        let unit = wind_mps * inv_speed;
        Some(WindCircleFamily {
            wind_unit: [unit.x, unit.y],
            ratio: k,
            sigma,
            inv_c0,
            harmonics: [h2 * inv_c0, h4 * inv_c0, h6 * inv_c0],
            cos_coefficient: -sigma * k * inv_c0,
            phase_speed_mps: airspeed_mps * (1.0 - k2) * inv_c0,
        })
    }

    /// `|w| / v`.
    pub fn ratio(&self) -> f32 {
        self.ratio
    }

    /// The speed at which the phase advances along a member, `v_e = 2 pi S / T(S)` `[m/s]`.
    pub fn phase_speed_mps(&self) -> f32 {
        self.phase_speed_mps
    }

    /// `tau - theta` at the unit offset `n` (the time share's lead over the polar angle) `[rad]`.
    #[inline(always)]
    fn phase_lead_rad(&self, n: Vector2<f32>) -> f32 {
        let [wx, wy] = self.wind_unit;
        let cos = n.x * wx + n.y * wy;
        let sin = wx * n.y - wy * n.x;
        let cos2 = cos * cos - sin * sin;
        let sin2 = 2.0 * sin * cos;
        let cos4 = cos2 * cos2 - sin2 * sin2;
        let sin4 = 2.0 * sin2 * cos2;
        let sin6 = sin4 * cos2 + cos4 * sin2;
        let [h2, h4, h6] = self.harmonics;
        h2 * sin2 + h4 * sin4 + h6 * sin6 + self.cos_coefficient * cos
    }
}

impl ClosedCurve for WindCircleFamily {
    /// Kept in the state: a state overwritten by hand can hold NaN coefficients.
    const PHASE_ALWAYS_FINITE: bool = false;

    /// The time share `tau(theta)`, in `(-pi, pi]`; at the centre (no direction) the polar angle.
    #[inline(always)]
    fn phase_rad(&self, offset: Vector2<f32>) -> f32 {
        let theta = atan2(offset.y, offset.x);
        match checked_div(1.0, sqrt(offset.norm_squared())) {
            Some(inv_rho) => wrap_pi(theta + self.phase_lead_rad(offset * inv_rho)),
            None => theta,
        }
    }

    /// `S`: the phase advances at `v_e / S` ([`ClosedCurve::prediction_speed_mps`]).
    #[inline(always)]
    fn metres_per_rad(&self, size_m: f32) -> f32 {
        size_m
    }

    /// `v_e`: whatever the ground speed, the phase advances at `v_e / S`.
    #[inline(always)]
    fn prediction_speed_mps(&self, _ground_speed_mps: f32) -> f32 {
        self.phase_speed_mps
    }

    /// The circle's law: the members are circles.
    #[inline(always)]
    fn track(
        &self,
        offset: Vector2<f32>,
        size_m: f32,
        gains: &GvfGains,
        kinematics: &Kinematics,
        speed_mps: f32,
    ) -> Option<Result<GvfCommand, Degenerate>> {
        CircleFamily.track(offset, size_m, gains, kinematics, speed_mps)
    }

    #[inline(always)]
    fn outer_radius_m(&self, size_m: f32) -> f32 {
        size_m
    }

    #[inline(always)]
    fn inner_radius_m(&self, size_m: f32) -> f32 {
        size_m
    }

    /// The point of the circle at phase `phase_rad`: the polar angle solved from the time share by
    /// Newton steps (plots and simulator starts, not the flight path).
    fn point_m(&self, phase_rad: f32, size_m: f32) -> Vector2<f32> {
        let target = wrap_pi(phase_rad);
        let mut theta = target;
        for _ in 0..8 {
            let (sin, cos) = sin_cos(theta);
            let n = Vector2::new(cos, sin);
            let residual = wrap_pi(theta + self.phase_lead_rad(n) - target);
            // d tau / d theta = (sqrt(1 - k^2 cos^2 phi) + sigma k sin phi) / c0 >= (1 - k) / c0 > 0.
            let [wx, wy] = self.wind_unit;
            let cos_phi = n.x * wx + n.y * wy;
            let sin_phi = wx * n.y - wy * n.x;
            let slope = (sqrt(1.0 - self.ratio * self.ratio * cos_phi * cos_phi)
                + self.sigma * self.ratio * sin_phi)
                * self.inv_c0;
            theta -= checked_div(residual, slope).unwrap_or(0.0);
        }
        let (sin, cos) = sin_cos(wrap_pi(theta));
        Vector2::new(cos, sin) * size_m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gvf::{Direction, normalize};
    use crate::math::{GRAVITY_MPS2, PI};

    const AIRSPEED: f32 = 13.0;
    const RADIUS: f32 = 80.0;

    fn gains(direction: Direction) -> GvfGains {
        GvfGains {
            ke: 1.0,
            kn_per_s: 1.0,
            direction,
            roll_max_rad: 0.7,
        }
    }

    /// The rates of a phase over the last lap and a half of a flight.
    struct Rates {
        min: f32,
        max: f32,
    }

    impl Rates {
        fn new() -> Self {
            Rates {
                min: f32::INFINITY,
                max: 0.0,
            }
        }
        fn add(&mut self, rate: f32) {
            self.min = self.min.min(rate);
            self.max = self.max.max(rate);
        }
    }

    /// A point-mass aircraft at constant airspeed in a constant wind, turning as the circle law's
    /// roll set point commands (coordinated turn, no roll lag), for `seconds` at 20 Hz. Returns the
    /// rates of the polar angle and of the family's phase over the last lap and a half, with the
    /// largest `|phi|` there `[rad/s, rad/s, -]`.
    fn fly(
        family: &WindCircleFamily,
        wind: Vector2<f32>,
        direction: Direction,
    ) -> (Rates, Rates, f32) {
        let dt = 0.05;
        let steps = (400.0 / dt) as usize;
        let judged_from = steps - (1.5 * 2.0 * PI * RADIUS / AIRSPEED / dt) as usize;
        let mut position = Vector2::new(150.0f32, -40.0);
        let mut heading = 1.0f32; // counter-clockwise from east
        let (mut polar, mut phase, mut worst_phi) = (Rates::new(), Rates::new(), 0.0f32);
        let mut last = (atan2(position.y, position.x), family.phase_rad(position));
        for step in 0..steps {
            let (sin, cos) = sin_cos(heading);
            let velocity = Vector2::new(cos, sin) * AIRSPEED + wind;
            let kinematics = Kinematics {
                position,
                velocity,
                pitch_rad: 0.0,
            };
            let speed = normalize(velocity).expect("moving").norm;
            let command = family
                .track(position, RADIUS, &gains(direction), &kinematics, speed)
                .expect("flyable")
                .expect("not degenerate");
            // Coordinated turn: the heading turns at g tan(roll) / v, clockwise for a positive roll.
            let (sin_roll, cos_roll) = sin_cos(command.roll_setpoint_rad);
            heading -= GRAVITY_MPS2 * sin_roll / cos_roll / AIRSPEED * dt;
            position += velocity * dt;
            let now = (atan2(position.y, position.x), family.phase_rad(position));
            if step >= judged_from {
                worst_phi = worst_phi.max(command.error.abs());
                polar.add(wrap_pi(now.0 - last.0).abs() / dt);
                phase.add(wrap_pi(now.1 - last.1).abs() / dt);
            }
            last = now;
        }
        (polar, phase, worst_phi)
    }

    #[test]
    fn given_wind_when_flying_the_circle_then_its_phase_advances_at_one_rate() {
        // 5 m/s at 13 m/s: the polar angle's rate swings by about +-38 %, the phase's must not.
        // With 8.5 m/s (ratio 0.65) the ground speed reaches 21.5 m/s and the tracker lags the
        // circle more (|phi| 0.04, so the rate moves by 2.6 %); the phase stays far more uniform
        // than the polar angle (0.056 to 0.265 rad/s).
        for (wind, direction, phi_max, spread) in [
            (Vector2::new(5.0, 0.0), Direction::Clockwise, 0.02, 1.01),
            (
                Vector2::new(-3.0, 4.0),
                Direction::CounterClockwise,
                0.02,
                1.01,
            ),
            (Vector2::new(0.0, -5.0), Direction::Clockwise, 0.02, 1.01),
            (
                Vector2::new(6.0, 6.0),
                Direction::CounterClockwise,
                0.05,
                1.03,
            ),
        ] {
            let s = direction.sign();
            let family = WindCircleFamily::new(wind, AIRSPEED, s).expect("valid");
            let (polar, phase, worst_phi) = fly(&family, wind, direction);
            let expected = family.phase_speed_mps() / RADIUS;
            assert!(
                worst_phi < phi_max,
                "{wind:?} {direction:?}: |phi| up to {worst_phi}"
            );
            assert!(
                polar.max > 1.3 * polar.min,
                "{wind:?}: the polar angle's rate in [{}, {}] should swing",
                polar.min,
                polar.max
            );
            assert!(
                phase.max < spread * phase.min
                    && phase.min > 0.97 * expected
                    && phase.max < 1.01 * expected,
                "{wind:?} {direction:?}: the phase's rate in [{}, {}] rad/s, v_e / r = {expected}",
                phase.min,
                phase.max
            );
        }
    }

    #[test]
    fn given_the_phase_when_asking_its_point_then_the_phase_comes_back() {
        for s in [1.0, -1.0] {
            let family = WindCircleFamily::new(Vector2::new(3.0, -4.0), 12.5, s).expect("valid");
            for i in 0..72 {
                let phase = (i as f32 * 5.0).to_radians() - PI + 0.01;
                let back = family.phase_rad(family.point_m(phase, RADIUS));
                assert!(
                    wrap_pi(back - phase).abs() < 1e-4,
                    "s {s}: phase {phase} came back as {back}"
                );
            }
        }
    }

    #[test]
    fn given_a_small_wind_when_taking_the_phase_then_it_is_near_the_polar_angle() {
        let family = WindCircleFamily::new(Vector2::new(0.01, 0.0), 13.0, 1.0).expect("valid");
        for i in 0..36 {
            let theta = (i as f32 * 10.0).to_radians() - PI + 0.05;
            let (sin, cos) = sin_cos(theta);
            let phase = family.phase_rad(Vector2::new(cos, sin) * RADIUS);
            assert!(wrap_pi(phase - theta).abs() < 1e-3, "{theta} -> {phase}");
        }
        assert!((family.phase_speed_mps() - 13.0).abs() < 1e-3);
    }

    #[test]
    fn refused_winds_give_no_family() {
        assert!(
            WindCircleFamily::new(Vector2::new(9.0, 0.0), 10.0, 1.0).is_none(),
            "ratio 0.9"
        );
        assert!(
            WindCircleFamily::new(Vector2::new(0.1, 0.0), 0.5, 1.0).is_none(),
            "airspeed 0.5"
        );
        assert!(
            WindCircleFamily::new(Vector2::new(0.0, 0.0), 13.0, 1.0).is_none(),
            "no wind"
        );
        assert!(WindCircleFamily::new(Vector2::new(f32::NAN, 0.0), 13.0, 1.0).is_none());
        assert!(WindCircleFamily::new(Vector2::new(1.0, 0.0), f32::INFINITY, 1.0).is_none());
    }
}
