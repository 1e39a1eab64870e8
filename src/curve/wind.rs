//! The circles in wind: each aircraft flies its circle of radius `S` offset across the wind, so that
//! its polar angle about the formation's centre advances at (nearly) one rate all the way round.
//!
//! At constant airspeed `v` in a wind `w`, an aircraft flying a circle of radius `S` about the
//! centre has the ground speed `v_t = w . t + sqrt(v^2 - (w . n)^2)` along it (`t` the direction of
//! travel, `n` the outward normal): slow upwind, fast downwind, so aircraft at different points of
//! the circle turn about the centre at different rates and a formation spread around the circle
//! swings once a lap (the consensus on polar angles cannot reject a once-a-lap disturbance).
//!
//! To first order in `k = |w| / v`, the closed curve on which the polar angle advances uniformly is
//! `rho(theta) = S (1 - sigma k sin(theta - theta_w))` (`sigma = +1` counter-clockwise travel, `-1`
//! clockwise; `theta_w` the wind's direction): the circle of radius `S` whose centre is moved by
//! `k S` across the wind, to the right of it for counter-clockwise travel (the slow, upwind side
//! comes nearer the centre, the fast side goes farther). The member of size `S` of this family is
//! that offset circle, tracked by the circle's closed-form law about its own centre; the phase is
//! the polar angle about the formation's centre, as in calm air. No exact uniform curve exists
//! beyond `k = 1/8` (the uniform-rate equation `sin(delta) (1 - delta') = 2 k cos(phi)` for the air
//! heading `delta` has a focus where `cos(phi) = 0`; its series in `k` diverges), and the offset
//! circle is what remains of it: over a lap the polar angle leads or lags the uniform one far less
//! than on the plain circle (the test below flies both), the offset `k S` being the best of its
//! family.
//!
//! The phase advances at `2 pi / T` with `T = S int dtheta / v_t = 2 pi S v c0 / (v^2 - |w|^2)`,
//! `c0` the mean of `sqrt(1 - k^2 cos^2 phi)` (its series in `k^2` to `k^8`): the speed `v_e = v (1 - k^2) / c0` on `S` (neighbours are predicted with it). The
//! farthest point of the member from the centre is `S (1 + k)`: the confinement disc grows by
//! `1 + k` (`(r + pi k_f N)(1 + ratio_max)` for the wind bound `ratio_max`); the circle flown, and so
//! the flyability bound `r - pi k_f N >= 1 m`, is the calm one's.
//!
//! Frames and signs are the library's ([`crate::gvf`]): ENU offsets from the centre `[m]`, the wind
//! ENU (where the air goes) `[m/s]`, `s = +1` clockwise.

use nalgebra::Vector2;

use super::{CircleFamily, ClosedCurve};
use crate::gvf::{Degenerate, GvfCommand, GvfGains, Kinematics};
use crate::math::{atan2, checked_div, sin_cos, sqrt};

/// Largest wind-to-airspeed ratio `|w| / v` the formation accounts for (`gvf_dcf_set_wind_bound`):
/// below 1 for a circle to be flyable at all, and where the offset circle's centre stays well inside
/// it (at `0.8 S` from the formation's centre).
pub const MAX_WIND_RATIO: f32 = 0.8;

/// The circles about a centre offset across the wind `w` at airspeed `v`: the offset per metre of
/// radius and the phase's speed, computed once when the wind is set (`gvf_dcf_set_wind`) and kept in
/// the state. Plain data; every field 0 when no wind is set.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WindCircleFamily {
    /// The centre's offset from the formation's centre per metre of radius, `sigma (w_n, -w_e) / v`
    /// (ENU: east, north; `|.| = k`).
    pub(crate) shift_per_m: [f32; 2],
    /// `k = |w| / v`, in `(0, MAX_WIND_RATIO]`.
    pub(crate) ratio: f32,
    /// The speed at which the phase advances, `v_e = v (1 - k^2) / c0` `[m/s]`.
    pub(crate) phase_speed_mps: f32,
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
    /// (`gvf_dcf_set_wind_bound`): a stronger wind keeps its direction and gets the ratio
    /// `ratio_max` itself (`None` when that is 0). The ratio is bounded, not the wind vector scaled:
    /// the ratio of a scaled vector rounds above the bound about one time in two, which at the
    /// largest bound refused the wind (found by fuzzing).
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
        let inv_airspeed = 1.0 / airspeed_mps;
        // NaN fails both tests.
        let k = (speed * inv_airspeed).min(ratio_max);
        (k <= MAX_WIND_RATIO && k > 0.0).then_some(())?;
        let k2 = k * k;
        // The mean of sqrt(1 - k^2 cos^2 phi), to k^8, in Horner form in k^2.
        let c0 = 1.0
            + k2 * (-1.0 / 4.0
                + k2 * (-3.0 / 64.0 + k2 * (-10.0 / 512.0 + k2 * (-175.0 / 16384.0))));
        // c0 >= 0.81 for k <= 0.8: nothing to guard.
        let sigma = if s > 0.0 { -1.0 } else { 1.0 };
        let shift = Vector2::new(wind_mps.y, -wind_mps.x) * (sigma * inv_speed * k);
        Some(WindCircleFamily {
            shift_per_m: [shift.x, shift.y],
            ratio: k,
            phase_speed_mps: airspeed_mps * (1.0 - k2) / c0,
        })
    }

    /// The same wind for travel in the other direction: the offset moves to the other side.
    pub fn reverse(&mut self) {
        self.shift_per_m = [-self.shift_per_m[0], -self.shift_per_m[1]];
    }

    /// `|w| / v`.
    pub fn ratio(&self) -> f32 {
        self.ratio
    }

    /// The speed at which the phase advances along a member, `v_e = 2 pi S / T(S)` `[m/s]`.
    pub fn phase_speed_mps(&self) -> f32 {
        self.phase_speed_mps
    }

    /// The centre of the member of size `size_m`, as an offset from the formation's centre `[m]`.
    #[inline(always)]
    pub fn center_offset_m(&self, size_m: f32) -> Vector2<f32> {
        Vector2::new(self.shift_per_m[0], self.shift_per_m[1]) * size_m
    }
}

impl ClosedCurve for WindCircleFamily {
    /// `atan2` of finite values is finite.
    const PHASE_ALWAYS_FINITE: bool = true;

    /// The polar angle about the formation's centre, as in calm air.
    #[inline(always)]
    fn phase_rad(&self, offset: Vector2<f32>) -> f32 {
        atan2(offset.y, offset.x)
    }

    /// `S`: the phase advances at `v_e / S` on average ([`ClosedCurve::prediction_speed_mps`]).
    #[inline(always)]
    fn metres_per_rad(&self, size_m: f32) -> f32 {
        size_m
    }

    /// `v_e`: whatever the ground speed, the phase advances at `v_e / S` on average.
    #[inline(always)]
    fn prediction_speed_mps(&self, _ground_speed_mps: f32) -> f32 {
        self.phase_speed_mps
    }

    /// The circle's law about the member's own centre.
    #[inline(always)]
    fn track(
        &self,
        offset: Vector2<f32>,
        size_m: f32,
        gains: &GvfGains,
        kinematics: &Kinematics,
        speed_mps: f32,
    ) -> Option<Result<GvfCommand, Degenerate>> {
        let own = offset - self.center_offset_m(size_m);
        CircleFamily.track(own, size_m, gains, kinematics, speed_mps)
    }

    /// `S (1 + k)`: the offset circle's farthest point.
    #[inline(always)]
    fn outer_radius_m(&self, size_m: f32) -> f32 {
        size_m * (1.0 + self.ratio)
    }

    /// `S`: the circle flown (its flyability); its nearest point to the centre is `S (1 - k)`.
    #[inline(always)]
    fn inner_radius_m(&self, size_m: f32) -> f32 {
        size_m
    }

    /// The point of the offset circle at polar angle `phase_rad` about the formation's centre: the
    /// ray's crossing with the circle, `t = c . n + sqrt(S^2 - (c x n)^2)` along the unit `n`.
    fn point_m(&self, phase_rad: f32, size_m: f32) -> Vector2<f32> {
        let (sin, cos) = sin_cos(phase_rad);
        let n = Vector2::new(cos, sin);
        let c = self.center_offset_m(size_m);
        let across = c.x * n.y - c.y * n.x;
        let t = c.dot(&n) + sqrt((size_m * size_m - across * across).max(0.0));
        n * t
    }
}

/// A family whose confinement disc is designed for a wind of up to `ratio` times the airspeed: the
/// farthest point of its members is `outer(S) (1 + ratio)` from the centre (the wind's offset
/// circles, [`WindCircleFamily`]); every other method is the family's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindBound<C> {
    /// The family flown.
    pub curve: C,
    /// The design bound `|w| / v`, in `[0, MAX_WIND_RATIO]`.
    pub ratio: f32,
}

impl<C: ClosedCurve> ClosedCurve for WindBound<C> {
    const PHASE_ALWAYS_FINITE: bool = C::PHASE_ALWAYS_FINITE;

    fn phase_rad(&self, offset: Vector2<f32>) -> f32 {
        self.curve.phase_rad(offset)
    }

    fn metres_per_rad(&self, size_m: f32) -> f32 {
        self.curve.metres_per_rad(size_m)
    }

    fn prediction_speed_mps(&self, ground_speed_mps: f32) -> f32 {
        self.curve.prediction_speed_mps(ground_speed_mps)
    }

    fn track(
        &self,
        offset: Vector2<f32>,
        size_m: f32,
        gains: &GvfGains,
        kinematics: &Kinematics,
        speed_mps: f32,
    ) -> Option<Result<GvfCommand, Degenerate>> {
        self.curve
            .track(offset, size_m, gains, kinematics, speed_mps)
    }

    fn outer_radius_m(&self, size_m: f32) -> f32 {
        self.curve.outer_radius_m(size_m) * (1.0 + self.ratio)
    }

    fn inner_radius_m(&self, size_m: f32) -> f32 {
        self.curve.inner_radius_m(size_m)
    }

    fn point_m(&self, phase_rad: f32, size_m: f32) -> Vector2<f32> {
        self.curve.point_m(phase_rad, size_m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gvf::{Direction, normalize};
    use crate::math::{GRAVITY_MPS2, PI, wrap_pi};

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

    /// What a flight of `family` in `wind` shows over its last lap and a half: how far the polar
    /// angle leads or lags its mean rate (half the spread of `theta - Omega t`), the largest
    /// distance from the formation's centre and the largest `|phi|` `[rad, m, -]`.
    struct Lap {
        polar_lead_rad: f32,
        farthest_m: f32,
        worst_phi: f32,
        mean_rate_rad_s: f32,
    }

    /// A point-mass aircraft at constant airspeed in a constant wind, turning as the roll set point
    /// commands (coordinated turn, no roll lag), for 400 s at 20 Hz.
    fn fly(family: &impl ClosedCurve, wind: Vector2<f32>, direction: Direction) -> Lap {
        let dt = 0.05;
        let steps = (400.0 / dt) as usize;
        let judged = (1.5 * 2.0 * PI * RADIUS / AIRSPEED / dt) as usize;
        let mut position = Vector2::new(150.0f32, -40.0);
        let mut heading = 1.0f32; // counter-clockwise from east
        let mut unwrapped = Vec::with_capacity(judged);
        let mut last = atan2(position.y, position.x);
        let (mut total, mut farthest_m, mut worst_phi) = (0.0f32, 0.0f32, 0.0f32);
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
            let now = atan2(position.y, position.x);
            total += wrap_pi(now - last);
            last = now;
            if step >= steps - judged {
                unwrapped.push(total);
                farthest_m = farthest_m.max(position.norm());
                worst_phi = worst_phi.max(command.error.abs());
            }
        }
        // theta(t) against its straight-line fit: the lead over the uniform rate.
        let n = unwrapped.len() as f32;
        let rate = (unwrapped[unwrapped.len() - 1] - unwrapped[0]) / ((n - 1.0) * dt);
        let residuals: Vec<f32> = unwrapped
            .iter()
            .enumerate()
            .map(|(i, theta)| theta - unwrapped[0] - rate * i as f32 * dt)
            .collect();
        let (low, high) = residuals
            .iter()
            .fold((f32::INFINITY, f32::NEG_INFINITY), |(l, h), r| {
                (l.min(*r), h.max(*r))
            });
        Lap {
            polar_lead_rad: (high - low) / 2.0,
            farthest_m,
            worst_phi,
            mean_rate_rad_s: rate.abs(),
        }
    }

    #[test]
    fn given_wind_when_flying_the_offset_circle_then_the_polar_angle_keeps_its_rate() {
        // 5 m/s at 13 m/s: the polar angle's lead and lag over a lap, on the plain circle and on
        // the offset one as flown here (the tracker lags the circle a little).
        for (wind, direction) in [
            (Vector2::new(5.0, 0.0), Direction::Clockwise),
            (Vector2::new(-3.0, 4.0), Direction::CounterClockwise),
            (Vector2::new(0.0, -5.0), Direction::CounterClockwise),
        ] {
            let family = WindCircleFamily::new(wind, AIRSPEED, direction.sign()).expect("valid");
            let plain = fly(&CircleFamily, wind, direction);
            let offset = fly(&family, wind, direction);
            let (plain_deg, offset_deg) = (
                plain.polar_lead_rad.to_degrees(),
                offset.polar_lead_rad.to_degrees(),
            );
            assert!(
                plain_deg > 18.0 && offset_deg < 6.0,
                "{wind:?} {direction:?}: polar lead {plain_deg} deg on the circle, {offset_deg} offset"
            );
            assert!(offset.worst_phi < 0.03, "|phi| {}", offset.worst_phi);
            let outer = family.outer_radius_m(RADIUS);
            assert!(
                offset.farthest_m <= outer * 1.01 && offset.farthest_m > RADIUS * 1.3,
                "farthest {} m, outer {outer} m",
                offset.farthest_m
            );
            // The window is not a whole number of laps, and the aircraft flies a little outside.
            let expected = family.phase_speed_mps() / RADIUS;
            assert!(
                (offset.mean_rate_rad_s - expected).abs() < 0.03 * expected,
                "mean rate {} vs v_e / r {expected}",
                offset.mean_rate_rad_s
            );
        }
    }

    #[test]
    fn given_the_phase_when_asking_its_point_then_the_phase_comes_back_on_the_circle() {
        for s in [1.0, -1.0] {
            let family = WindCircleFamily::new(Vector2::new(3.0, -4.0), 12.5, s).expect("valid");
            let c = family.center_offset_m(RADIUS);
            for i in 0..72 {
                let phase = (i as f32 * 5.0).to_radians() - PI + 0.01;
                let point = family.point_m(phase, RADIUS);
                let back = family.phase_rad(point);
                assert!(
                    wrap_pi(back - phase).abs() < 1e-4,
                    "s {s}: phase {phase} came back as {back}"
                );
                assert!(
                    ((point - c).norm() - RADIUS).abs() < 1e-3,
                    "on the offset circle"
                );
            }
        }
    }

    #[test]
    fn the_offset_is_across_the_wind_towards_the_fast_downwind_side() {
        // Wind east, counter-clockwise: the north side flies upwind (slow), the south side downwind
        // (fast), so the centre moves south, towards the fast side, k S: the slow side comes nearer
        // the formation's centre.
        let family = WindCircleFamily::new(Vector2::new(5.0, 0.0), 13.0, -1.0).expect("valid");
        let c = family.center_offset_m(RADIUS);
        assert!(
            c.x.abs() < 1e-6 && (c.y + RADIUS * 5.0 / 13.0).abs() < 1e-4,
            "{c:?}"
        );
        let mut reversed = family;
        reversed.reverse();
        assert_eq!(
            reversed,
            WindCircleFamily::new(Vector2::new(5.0, 0.0), 13.0, 1.0).expect("valid")
        );
        assert!((family.outer_radius_m(RADIUS) - RADIUS * (1.0 + 5.0 / 13.0)).abs() < 1e-3);
        assert_eq!(family.inner_radius_m(RADIUS), RADIUS);
        let small = WindCircleFamily::new(Vector2::new(0.01, 0.0), 13.0, 1.0).expect("valid");
        assert!((small.phase_speed_mps() - 13.0).abs() < 1e-3);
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
