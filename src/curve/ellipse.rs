//! The ellipses of one shape and orientation: a member's size is its semi-axis `a` (along east before
//! the rotation), its other semi-axis `b = q a` for the family's aspect `q`, the whole turned clockwise
//! by `alpha` (Paparazzi's GVF ellipse convention).
//!
//! The phase is the share of the perimeter from the member's point on the `-x` axis of the ellipse's
//! own frame, as an angle: `theta = 2 pi s(E) / L - pi`, with `s` the arc length and `E` the eccentric
//! angle of the ray through the offset (`(x, y) = (a cos E, b sin E)` on the member; `E = atan2(y, q x)`
//! in the ellipse's axes, the same for every member). At constant speed the phase advances uniformly,
//! and scaled members share it (their lengths are proportional), so the paper's analysis carries over
//! from circles. On the ellipse's axes it equals the polar angle there (0 on `+x`, `pi/2` on `+y`); the
//! axes are the ENU axes turned clockwise by `alpha`, so for `alpha = 0` and `q = 1` it is the circle's
//! phase.
//!
//! The arc length of the unit member (`a = 1`) is integrated once, at construction, at
//! [`ELLIPSE_TABLE_LEN`] equal steps of `E` (where `ds/dE = sqrt(sin^2 E + q^2 cos^2 E)` is smooth even
//! for thin ellipses), and tabulated already as a phase, `2 pi s / L`, with its slope per step: a
//! cubic Hermite interpolation between nodes (in Horner form) gives the phase in a few
//! multiplications per tick.

use nalgebra::Vector2;

use super::ClosedCurve;
use crate::gvf::{Degenerate, GvfCommand, GvfGains, Kinematics, Normalized, track_with_velocity};
use crate::level_set::{AlignedEllipse, is_flyable_axis, to_ellipse_axes};
use crate::math::{PI, atan2, checked_div, sin_cos, sqrt, wrap_pi};

/// Intervals of the arc-length table over a full turn of the eccentric angle.
pub const ELLIPSE_TABLE_LEN: usize = 64;
/// Nodes of the arc-length table: one more than its intervals.
pub const ELLIPSE_TABLE_NODES: usize = 65;
const _: () = assert!(ELLIPSE_TABLE_NODES == ELLIPSE_TABLE_LEN + 1);

/// Smallest aspect `b / a` accepted.
pub const MIN_ASPECT: f32 = 0.05;
/// Largest aspect `b / a` accepted.
pub const MAX_ASPECT: f32 = 20.0;

/// Step of the table in eccentric angle `[rad]`.
const STEP_RAD: f32 = 2.0 * PI / ELLIPSE_TABLE_LEN as f32;

/// The family of ellipses. Plain data so that C can hold it inside a `gvf_dcf_state` (set by
/// `gvf_dcf_set_ellipse`); use the functions, not the fields.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EllipseFamily {
    /// `b / a`.
    aspect: f32,
    /// `sin(alpha)` of the clockwise rotation.
    sin_alpha: f32,
    /// `cos(alpha)` of the clockwise rotation.
    cos_alpha: f32,
    /// `1 / aspect^2`: the tracker's `1 / b^2` is `inv_aspect_sq / a^2` (one division per tick).
    inv_aspect_sq: f32,
    /// Perimeter of the unit member (`a = 1`) `[m per m of a]`.
    unit_perimeter: f32,
    /// The phase plus `pi`, `2 pi s / L`, at each node (the share of the perimeter from the
    /// eccentric angle `-pi`, as an angle in `[0, 2 pi]`) `[rad]`.
    phase: [f32; ELLIPSE_TABLE_NODES],
    /// The phase's derivative by `E` at each node, times the step: the Hermite slope `[rad]`.
    slope: [f32; ELLIPSE_TABLE_NODES],
}

/// `ds / dE` of the unit member with aspect `q` at eccentric angle `e`: `sqrt(sin^2 + q^2 cos^2)`.
/// Out of line: the table's construction calls it at three places (no tick does).
#[inline(never)]
fn arc_rate(q: f32, e: f32) -> f32 {
    let (s, c) = sin_cos(e);
    sqrt(s * s + q * q * c * c)
}

impl EllipseFamily {
    /// Every field 0: what a state flying circles holds in place of an ellipse (not a family: its
    /// aspect 0 is refused wherever a member is built).
    pub const ZERO: EllipseFamily = EllipseFamily {
        aspect: 0.0,
        sin_alpha: 0.0,
        cos_alpha: 0.0,
        inv_aspect_sq: 0.0,
        unit_perimeter: 0.0,
        phase: [0.0; ELLIPSE_TABLE_NODES],
        slope: [0.0; ELLIPSE_TABLE_NODES],
    };

    /// The ellipses of aspect `b / a = aspect` turned clockwise by `alpha_rad`; `None` unless both are
    /// finite and the aspect within [`MIN_ASPECT`], [`MAX_ASPECT`].
    pub fn new(aspect: f32, alpha_rad: f32) -> Option<Self> {
        let mut family = EllipseFamily::ZERO;
        family.fill(aspect, alpha_rad).then_some(family)
    }

    /// `true` when [`EllipseFamily::new`] accepts the aspect and the rotation.
    pub fn accepts(aspect: f32, alpha_rad: f32) -> bool {
        alpha_rad.is_finite() && (MIN_ASPECT..=MAX_ASPECT).contains(&aspect)
    }

    /// Makes `self` the family of [`EllipseFamily::new`], in place (no family-sized temporary: on the
    /// flight processor that is a family's size of stack and a `memcpy` call fewer); `false`, and `self`
    /// unchanged, when [`EllipseFamily::accepts`] refuses the arguments.
    pub fn fill(&mut self, aspect: f32, alpha_rad: f32) -> bool {
        if !Self::accepts(aspect, alpha_rad) {
            return false;
        }
        let (sin_alpha, cos_alpha) = sin_cos(alpha_rad);
        let mut total = 0.0f32;
        let mut previous = arc_rate(aspect, -PI);
        self.phase[0] = 0.0;
        self.slope[0] = previous;
        for k in 1..=ELLIPSE_TABLE_LEN {
            let phi = -PI + k as f32 * STEP_RAD;
            let middle = arc_rate(aspect, phi - 0.5 * STEP_RAD);
            let here = arc_rate(aspect, phi);
            // Simpson's rule on each step: the integrand is smooth and periodic.
            total += STEP_RAD / 6.0 * (previous + 4.0 * middle + here);
            if let (Some(p), Some(m)) = (self.phase.get_mut(k), self.slope.get_mut(k)) {
                *p = total;
                *m = here;
            }
            previous = here;
        }
        // From arc lengths to phases: the perimeter is at least 4 (the aspect is at least 0.05).
        let to_phase = 2.0 * PI / total;
        // The node count hidden from the optimiser (`black_box`): a loop over arrays of a known
        // length is unrolled, set-up code many times the loop's size for no gain.
        let nodes = core::hint::black_box(ELLIPSE_TABLE_NODES);
        for (p, m) in self.phase.iter_mut().zip(self.slope.iter_mut()).take(nodes) {
            *p *= to_phase;
            *m *= to_phase * STEP_RAD;
        }
        self.aspect = aspect;
        self.sin_alpha = sin_alpha;
        self.cos_alpha = cos_alpha;
        self.inv_aspect_sq = 1.0 / (aspect * aspect);
        self.unit_perimeter = total;
        true
    }

    /// The smallest distance from the centre of the member of size `size_m` of the ellipses of
    /// aspect `aspect`, `size min(1, aspect)` `[m]` (the family's `inner_radius_m`, for a caller
    /// that has the aspect before the family).
    #[inline]
    pub fn inner_radius_of(aspect: f32, size_m: f32) -> f32 {
        // A compare and a select (`f32::min`'s NaN rule costs more on the tick); a NaN aspect,
        // which no accepted family holds, gives the size itself.
        if aspect < 1.0 {
            size_m * aspect
        } else {
            size_m
        }
    }

    /// Sets every field to 0 ([`EllipseFamily::ZERO`]), in place.
    pub fn clear(&mut self) {
        *self = Self::ZERO;
    }

    /// The aspect `b / a`.
    pub fn aspect(&self) -> f32 {
        self.aspect
    }

    /// The clockwise rotation, in `(-pi, pi]` `[rad]`.
    pub fn alpha_rad(&self) -> f32 {
        atan2(self.sin_alpha, self.cos_alpha)
    }

    /// The perimeter of the unit member (`a = 1`) `[m per m of a]`.
    pub fn unit_perimeter(&self) -> f32 {
        self.unit_perimeter
    }

    /// The offset in the ellipse's own axes.
    #[inline(always)]
    fn local(&self, offset: Vector2<f32>) -> Vector2<f32> {
        to_ellipse_axes(self.sin_alpha, self.cos_alpha, offset)
    }

    /// The phase plus `pi` at eccentric angle `e` in `[-pi, pi]` (cubic Hermite between nodes, in
    /// Horner form: `s0 + t (m0 + t (c2 + t c3))`) `[rad]`.
    #[inline(always)]
    fn phase_at(&self, e: f32) -> f32 {
        let u = (e + PI) * (1.0 / STEP_RAD);
        // Clamped into the table (a NaN angle gives slot 0 and stays NaN through `t`): `k + 1` is at
        // most ELLIPSE_TABLE_LEN, every `get` succeeds (and the compiler drops the checks).
        let k = (u as usize).min(ELLIPSE_TABLE_LEN - 1);
        let t = u - k as f32;
        let (Some(&s0), Some(&s1), Some(&m0), Some(&m1)) = (
            self.phase.get(k),
            self.phase.get(k + 1),
            self.slope.get(k),
            self.slope.get(k + 1),
        ) else {
            return f32::NAN;
        };
        let d = s1 - s0;
        let c2 = 3.0 * d - 2.0 * m0 - m1;
        let c3 = m0 + m1 - 2.0 * d;
        s0 + t * (m0 + t * (c2 + t * c3))
    }
}

impl ClosedCurve for EllipseFamily {
    /// The table's phase is NaN for a family overwritten by hand with NaN.
    const PHASE_ALWAYS_FINITE: bool = false;

    fn phase_rad(&self, offset: Vector2<f32>) -> f32 {
        let local = self.local(offset);
        let e = atan2(local.y, self.aspect * local.x);
        let theta = self.phase_at(e) - PI;
        // The table grows from 0 to 2 pi: theta lies in [-pi, pi] up to rounding. -pi is the angle
        // of pi, the documented range (-pi, pi]; a NaN passes (and the tick refuses it).
        if theta <= -PI || theta > PI {
            PI
        } else {
            theta
        }
    }

    fn metres_per_rad(&self, size_m: f32) -> f32 {
        size_m * self.unit_perimeter() * (1.0 / (2.0 * PI))
    }

    /// The ground speed: the phase, the share of the perimeter, advances at `v / metres_per_rad`.
    #[inline(always)]
    fn prediction_speed_mps(&self, ground_speed_mps: f32) -> f32 {
        ground_speed_mps
    }

    fn track(
        &self,
        offset: Vector2<f32>,
        size_m: f32,
        gains: &GvfGains,
        kinematics: &Kinematics,
        speed_mps: f32,
    ) -> Option<Result<GvfCommand, Degenerate>> {
        // Flyable by the same f32 expression the configuration was accepted with (min(a, b) >= 1 m:
        // a command clamped to its bound equals the accepted one exactly); NaN fails, and so does
        // an infinite size (a state overwritten by hand with a huge gain commands one; it left the
        // library as the radius command until fuzzing found it). It implies a >= 1 m and a finite
        // a: the inner radius is a times min(1, aspect), with the aspect in (0, inf).
        let flyable = is_flyable_axis(self.inner_radius_m(size_m));
        if !flyable {
            return None;
        }
        let set = AlignedEllipse::scaled(size_m, self.inv_aspect_sq);
        // In the ellipse's axes: no rotation of the gradient and Hessian (the command is the same
        // in any frame turned from ENU). The speed is the caller's (the tick needs it already).
        let relative = Kinematics {
            position: self.local(offset),
            velocity: self.local(kinematics.velocity),
            pitch_rad: kinematics.pitch_rad,
        };
        let velocity = checked_div(1.0, speed_mps).map(|inverse_norm| Normalized {
            unit: relative.velocity * inverse_norm,
            norm: speed_mps,
            inverse_norm,
        });
        Some(track_with_velocity(&set, gains, &relative, velocity))
    }

    fn outer_radius_m(&self, size_m: f32) -> f32 {
        size_m * self.aspect.max(1.0)
    }

    fn inner_radius_m(&self, size_m: f32) -> f32 {
        Self::inner_radius_of(self.aspect, size_m)
    }

    fn point_m(&self, phase_rad: f32, size_m: f32) -> Vector2<f32> {
        // The arc length wanted, then the eccentric angle by bisection on the (increasing) table and
        // a few Newton steps on the interpolation itself, so that the phase of the point comes back.
        let target = wrap_pi(phase_rad) + PI;
        let to_phase = 2.0 * PI / self.unit_perimeter;
        let (mut low, mut high) = (0usize, ELLIPSE_TABLE_LEN);
        while high - low > 1 {
            let mid = (low + high) / 2;
            if self.phase.get(mid).is_some_and(|&s| s <= target) {
                low = mid;
            } else {
                high = mid;
            }
        }
        let mut phi = -PI + (low as f32 + 0.5) * STEP_RAD;
        for _ in 0..4 {
            let rate = arc_rate(self.aspect, phi) * to_phase;
            if rate > 0.0 {
                phi = (phi - (self.phase_at(phi) - target) / rate).clamp(-PI, PI);
            }
        }
        let (s, c) = sin_cos(phi);
        let local = Vector2::new(c, self.aspect * s) * size_m;
        // Back to ENU: the transpose of the rotation.
        let (sa, ca) = (self.sin_alpha, self.cos_alpha);
        Vector2::new(ca * local.x + sa * local.y, -sa * local.x + ca * local.y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gvf::Direction;
    use crate::level_set::Ellipse;

    /// The perimeter of the ellipse with semi-axes 1 and `q`, by the midpoint rule in `f64` on 20,000
    /// steps (exact to about 1e-12 for these aspects).
    fn perimeter(q: f64) -> f64 {
        let n = 20_000;
        let h = core::f64::consts::TAU / f64::from(n);
        (0..n)
            .map(|i| {
                let e = (f64::from(i) + 0.5) * h;
                (e.sin().powi(2) + q * q * e.cos().powi(2)).sqrt()
            })
            .sum::<f64>()
            * h
    }

    #[test]
    fn given_an_ellipse_when_tabulating_then_the_perimeter_is_right() {
        for q in [0.05f32, 0.25, 0.5, 1.0, 2.0, 7.0] {
            let family = EllipseFamily::new(q, 0.3).expect("valid");
            let expected = perimeter(f64::from(q));
            let rel = (f64::from(family.unit_perimeter()) - expected).abs() / expected;
            assert!(
                rel < 3e-5,
                "q {q}: perimeter {} vs {expected}",
                family.unit_perimeter()
            );
        }
        assert!(EllipseFamily::new(1.0, 0.0).is_some());
        assert!(EllipseFamily::new(0.01, 0.0).is_none());
        assert!(EllipseFamily::new(0.5, f32::NAN).is_none());
        assert!(EllipseFamily::new(f32::NAN, 0.0).is_none());
    }

    #[test]
    fn given_a_circle_as_an_ellipse_when_taking_phases_then_they_are_polar_angles() {
        let family = EllipseFamily::new(1.0, 0.7).expect("valid");
        for i in -15..=16 {
            let angle = i as f32 * PI / 16.0;
            let (s, c) = sin_cos(angle);
            let phase = family.phase_rad(Vector2::new(c, s) * 50.0);
            // The ellipse's axes are the ENU axes turned clockwise by alpha: angles grow by alpha.
            assert!(
                wrap_pi(phase - angle - 0.7).abs() < 2e-5,
                "angle {angle}: phase {phase}"
            );
        }
    }

    #[test]
    fn given_an_ellipse_when_walking_its_perimeter_then_the_phase_advances_uniformly() {
        // Walk the member of size 160 (b = 80) in tiny straight steps; the phase must follow the
        // distance travelled at 2 pi / perimeter per metre.
        let family = EllipseFamily::new(0.5, -0.4).expect("valid");
        let size = 160.0f32;
        let perimeter = f64::from(family.unit_perimeter() * size);
        let steps = 20_000;
        let mut travelled = 0.0f64;
        let start = family.point_m(-3.0, size);
        let mut previous = start;
        let mut worst = 0.0f64;
        for i in 1..=steps {
            let phase = -3.0 + 6.0 * i as f32 / steps as f32;
            let point = family.point_m(phase, size);
            travelled += f64::from((point - previous).norm());
            previous = point;
            let expected = travelled / perimeter * 2.0 * core::f64::consts::PI;
            let got = f64::from(family.phase_rad(point) - family.phase_rad(start));
            worst = worst.max((got - expected).abs());
        }
        assert!(worst < 2e-4, "phase against distance off by {worst} rad");
    }

    #[test]
    fn given_a_point_of_a_member_when_taking_its_phase_then_the_point_comes_back() {
        let family = EllipseFamily::new(0.5, 1.1).expect("valid");
        for i in -31..=32 {
            let phase = i as f32 * PI / 32.0;
            let point = family.point_m(phase, 160.0);
            let back = family.phase_rad(point);
            assert!(
                wrap_pi(back - phase).abs() < 1e-4,
                "phase {phase}: back {back}"
            );
            // On the member: the level set of the member of size 160 is zero there.
            let set = Ellipse::new(Vector2::zeros(), 160.0, 80.0, 1.1).expect("valid");
            let phi = crate::level_set::LevelSet::evaluate(&set, point).phi;
            assert!(phi.abs() < 1e-4, "phase {phase}: phi {phi}");
        }
        assert!((family.outer_radius_m(160.0) - 160.0).abs() < 1e-4);
        assert!((family.inner_radius_m(160.0) - 80.0).abs() < 1e-4);
    }

    #[test]
    fn given_an_ellipse_when_tracking_then_it_is_the_level_set_law() {
        let family = EllipseFamily::new(0.5, 0.3).expect("valid");
        let gains = GvfGains {
            ke: 1.0,
            kn_per_s: 1.0,
            direction: Direction::Clockwise,
            roll_max_rad: 0.7,
        };
        let centre = Vector2::new(30.0, -40.0);
        let kinematics = Kinematics {
            position: centre + Vector2::new(120.0, 60.0),
            velocity: Vector2::new(3.0, -12.0),
            pitch_rad: 0.0,
        };
        let set = Ellipse::new(centre, 160.0, 80.0, 0.3).expect("valid");
        let expected = crate::gvf::track(&set, &gains, &kinematics).expect("regular");
        let got = family
            .track(
                kinematics.position - centre,
                160.0,
                &gains,
                &kinematics,
                kinematics.speed_mps(),
            )
            .expect("flyable")
            .expect("regular");
        assert!(
            (got.roll_setpoint_rad - expected.roll_setpoint_rad).abs() < 1e-5
                && (got.error - expected.error).abs() < 1e-5,
            "{got:?} vs {expected:?}"
        );
        // Too small, not a number, or infinite (a state overwritten by hand with a huge gain
        // commands an infinite size: found by fuzzing raw states): no member to fly.
        for size_m in [0.5, 1.9, f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            assert!(
                family
                    .track(Vector2::zeros(), size_m, &gains, &kinematics, 0.0)
                    .is_none(),
                "size {size_m} was flown"
            );
        }
        assert!(
            family
                .track(Vector2::zeros(), f32::MAX, &gains, &kinematics, 0.0)
                .is_some(),
            "the largest finite size is a member"
        );
    }
}
