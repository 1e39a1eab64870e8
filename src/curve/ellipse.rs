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
//! The ellipse is symmetric about its `x` axis, so the table covers the half from `+x` to `-x`
//! through `+y`, and the tick restores the other half by the phase's sign. It is keyed not on `E`
//! but on `v = 1 - q x / (|q x| + |y|)`, which runs from 0 on `+x` through 1 on `+y` to 2 on `-x`
//! (`v = tan E / (1 + tan E)` in the first quadrant): the tick finds it with one division, with
//! neither an arctangent nor an octant or a quadrant to choose. The arc length of the unit member
//! (`a = 1`) is integrated once, at construction, at [`ELLIPSE_TABLE_LEN`] equal steps of `v`
//! (`ds/dv` is smooth even for thin ellipses, and a step of `v` is one of `E` or less: `dE/dv` is
//! between 1 and 2), and tabulated already as a phase, `2 pi s / L`: the cubic Hermite
//! interpolation between each two nodes (their phases and slopes) is stored as its four
//! coefficients, so that the tick evaluates it in three multiply-adds (Horner form).

use nalgebra::Vector2;

use super::ClosedCurve;
use crate::gvf::roll_from_turn_rate;
use crate::gvf::{Degenerate, GvfCommand, GvfGains, Kinematics, cross, degenerate_command};
use crate::level_set::{AlignedEllipse, are_flyable_axes, to_ellipse_axes};
use crate::math::{EPSILON, PI, atan2, checked_div, sin_cos, sqrt, wrap_pi};

/// Intervals of the phase table over half the ellipse (its key `v` from 0 to 2).
pub const ELLIPSE_TABLE_LEN: usize = 32;
/// Nodes of the phase table: one more than its intervals (the table stores, per interval, the four
/// coefficients of the cubic between two nodes).
pub const ELLIPSE_TABLE_NODES: usize = 33;
const _: () = assert!(ELLIPSE_TABLE_NODES == ELLIPSE_TABLE_LEN + 1);
/// Floats of the phase table: four per interval.
const TABLE_FLOATS: usize = 4 * ELLIPSE_TABLE_LEN;

/// Smallest aspect `b / a` accepted.
pub const MIN_ASPECT: f32 = 0.05;
/// Largest aspect `b / a` accepted.
pub const MAX_ASPECT: f32 = 20.0;

/// Step of the table in its key `v` (dimensionless).
const STEP_V: f32 = 2.0 / ELLIPSE_TABLE_LEN as f32;
/// The sign bit of an `f32`.
const SIGN_BIT: u32 = 0x8000_0000;
/// Steps of the table per unit of `v`.
const STEPS_PER_V: f32 = ELLIPSE_TABLE_LEN as f32 / 2.0;
/// The largest `f32` below `pi`: the table's last phase, on `-x` (the half's phases are scaled to
/// it from pi, by less than an ulp of pi), so that the phase of the half below the `x` axis, the
/// table's negated, never reaches `-pi`: the range is `(-pi, pi]` with no test for `-pi`.
const PI_BELOW: f32 = 3.141_592_5;
const _: () = assert!(PI_BELOW < PI && PI_BELOW.to_bits() + 1 == PI.to_bits());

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
    /// `min(1, aspect)`: the inner radius of the member of size `a` is `a` times it, by one
    /// multiplication per tick, with the bits of [`EllipseFamily::inner_radius_of`].
    inner_scale: f32,
    /// Perimeter of the unit member (`a = 1`) `[m per m of a]`.
    unit_perimeter: f32,
    /// Interval by interval over the half from `+x` (`v = 0`) to `-x` (`v = 2`), the coefficients
    /// `c0..c3` of the phase `2 pi s / L` (in `[0, PI_BELOW]`) as the cubic `c0 + t (c1 + t (c2 +
    /// t c3))` of the share `t` of the step: the Hermite interpolation of the phases and slopes
    /// per step at both ends `[rad]`.
    table: [f32; TABLE_FLOATS],
}

/// `(cos E, sin E)` of the eccentric angle `E` at the table's key `v` in `[0, 2]`, and `r^2`: the
/// ray's direction `(w, 1 - |w|)` for `w = 1 - v` over its length `r`.
fn direction_at(v: f32) -> (f32, f32, f32) {
    let w = 1.0 - v;
    let (x, y) = (w, 1.0 - w.abs());
    let r_sq = x * x + y * y;
    // r^2 >= 1/2: nothing to guard.
    let inv_r = 1.0 / sqrt(r_sq);
    (x * inv_r, y * inv_r, r_sq)
}

/// `ds / dv` of the unit member with aspect `q` at the table's key `v` in `[0, 2]`:
/// `ds/dE = sqrt(sin^2 E + q^2 cos^2 E)` and `dE/dv = 1 / r^2` ([`direction_at`]).
/// Out of line: the table's construction calls it at two places (no tick does).
#[inline(never)]
fn arc_rate_per_v(q: f32, v: f32) -> f32 {
    let (cos_e, sin_e, r_sq) = direction_at(v);
    // r^2 >= 1/2: nothing to guard.
    sqrt(sin_e * sin_e + q * q * cos_e * cos_e) / r_sq
}

/// The coefficients `[c0, c1, c2, c3]` of the cubic Hermite interpolant `c0 + t (c1 + t (c2 +
/// t c3))`, `t` in `[0, 1]`, between nodes of values `s0`, `s1` and slopes per step `m0`, `m1`.
fn hermite(s0: f32, s1: f32, m0: f32, m1: f32) -> [f32; 4] {
    let d = s1 - s0;
    let c3 = m0 + m1 - 2.0 * d;
    // 3 d - 2 m0 - m1, from c3.
    let c2 = d - m0 - c3;
    [s0, m0, c2, c3]
}

/// The cubic of coefficients `c` at `t`, in Horner form.
#[inline(always)]
fn cubic(c: [f32; 4], t: f32) -> f32 {
    c[0] + t * (c[1] + t * (c[2] + t * c[3]))
}

impl EllipseFamily {
    /// Every field 0: what a state flying circles holds in place of an ellipse (not a family: its
    /// aspect 0 is refused wherever a member is built).
    pub const ZERO: EllipseFamily = EllipseFamily {
        aspect: 0.0,
        sin_alpha: 0.0,
        cos_alpha: 0.0,
        inv_aspect_sq: 0.0,
        inner_scale: 0.0,
        unit_perimeter: 0.0,
        table: [0.0; TABLE_FLOATS],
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
        // Each interval's arc lengths and rates at both ends, then (once the total is known) its
        // cubic.
        let mut total = 0.0f32;
        let mut previous = arc_rate_per_v(aspect, 0.0);
        for (k, interval) in self.table.chunks_exact_mut(4).enumerate() {
            let v = (k + 1) as f32 * STEP_V;
            let middle = arc_rate_per_v(aspect, v - 0.5 * STEP_V);
            let here = arc_rate_per_v(aspect, v);
            let start = total;
            // Simpson's rule on each step: the integrand is smooth.
            total += STEP_V / 6.0 * (previous + 4.0 * middle + here);
            interval.copy_from_slice(&[start, previous, total, here]);
            previous = here;
        }
        // From arc lengths to phases: half the perimeter is at least 2 (the longer semi-axis is at
        // least 1 on the unit member).
        let to_phase = PI_BELOW / total;
        for interval in self.table.as_chunks_mut::<4>().0 {
            // An empty step the compiler cannot see into (it does nothing else): the loop stays
            // one loop, where it would unroll it into several copies of the body (the
            // construction runs once per shape, not per tick).
            core::hint::black_box(());
            let [s0, m0, s1, m1] = *interval;
            let per_step = to_phase * STEP_V;
            *interval = hermite(s0 * to_phase, s1 * to_phase, m0 * per_step, m1 * per_step);
        }
        self.aspect = aspect;
        self.sin_alpha = sin_alpha;
        self.cos_alpha = cos_alpha;
        self.inv_aspect_sq = 1.0 / (aspect * aspect);
        self.inner_scale = Self::inner_radius_of(aspect, 1.0);
        self.unit_perimeter = 2.0 * total;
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

    /// The cubic's coefficients of the table's interval `k` (clamped into the table).
    #[inline(always)]
    fn interval(&self, k: usize) -> Option<[f32; 4]> {
        let first = 4 * k.min(ELLIPSE_TABLE_LEN - 1);
        <[f32; 4]>::try_from(self.table.get(first..first + 4)?).ok()
    }

    /// The phase at `steps` steps of the table from `+x` (its key `v` times [`STEPS_PER_V`]), for
    /// `v` in `[0, 2]`: in `[0, PI_BELOW]` `[rad]`.
    #[inline(always)]
    fn half_phase(&self, steps: f32) -> f32 {
        // Clamped into the table (a NaN key gives interval 0 and stays NaN through `t`): the
        // interval's last value is the table's at most, every `get` succeeds (and the compiler
        // drops the checks). A signed clamp to [0, 2^n - 1]: one saturation instruction on the
        // flight processor.
        let k = (steps as i32).clamp(0, ELLIPSE_TABLE_LEN as i32 - 1) as usize;
        let t = steps - k as f32;
        match self.interval(k) {
            Some(c) => cubic(c, t),
            None => f32::NAN,
        }
    }
}

impl ClosedCurve for EllipseFamily {
    /// The table's phase is NaN for a family overwritten by hand with NaN.
    const PHASE_ALWAYS_FINITE: bool = false;

    fn phase_rad(&self, offset: Vector2<f32>) -> f32 {
        let local = self.local(offset);
        // The direction of the eccentric angle, (q x, y): the table's key v = 1 - q x / (|q x| +
        // |y|), by one division. The denominator holds the epsilon: at the centre (0, 0), where a
        // direction means nothing (the tracker flies its safe command there), the key is 1 and
        // the phase pi/2; elsewhere the key moves by a share of the epsilon per metre of offset,
        // far below the table's error.
        let (x, y) = (self.aspect * local.x, local.y);
        let den = x.abs() + y.abs() + EPSILON;
        let phase = self.half_phase((den - x) * STEPS_PER_V / den);
        // In [0, PI_BELOW] (and -0 never: the interpolation of non-negative values from +0):
        // below pi as an unsigned integer. Only a family overwritten by hand takes it beyond,
        // negative, or to NaN.
        let bits = phase.to_bits();
        if bits < PI.to_bits() {
            // The half below the x axis by the sign of y (the sign bit: phase is positive).
            f32::from_bits(bits | (y.to_bits() & SIGN_BIT))
        } else {
            out_of_range_phase(phase)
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
        // library as the radius command until fuzzing found it). With a >= 1 m too (implied for
        // a family's min(1, aspect), tested for one overwritten by hand), for `scaled`'s division.
        if !are_flyable_axes(size_m, self.inner_radius_m(size_m)) {
            return None;
        }
        let set = AlignedEllipse::scaled(size_m, self.inv_aspect_sq);
        // In the ellipse's axes: no rotation of the gradient and Hessian (the command is the same
        // in any frame turned from ENU). The speed is the caller's (the tick needs it already).
        let position = self.local(offset);
        let velocity = self.local(kinematics.velocity);
        Some(track_aligned(
            &set,
            position,
            velocity,
            gains,
            kinematics.pitch_rad,
            speed_mps,
        ))
    }

    fn outer_radius_m(&self, size_m: f32) -> f32 {
        size_m * self.aspect.max(1.0)
    }

    /// `size_m` times `min(1, aspect)`: [`EllipseFamily::inner_radius_of`] bit for bit (`size`
    /// times 1 is `size`).
    #[inline(always)]
    fn inner_radius_m(&self, size_m: f32) -> f32 {
        size_m * self.inner_scale
    }

    fn point_m(&self, phase_rad: f32, size_m: f32) -> Vector2<f32> {
        // The half's phase wanted, its interval by bisection on the (increasing) table, then the
        // interval's cubic solved by a few Newton steps, so that the phase of the point comes back.
        let phase = wrap_pi(phase_rad);
        let target = phase.abs();
        let (mut low, mut high) = (0usize, ELLIPSE_TABLE_LEN);
        while high - low > 1 {
            let mid = (low + high) / 2;
            if self.table.get(4 * mid).is_some_and(|&s| s <= target) {
                low = mid;
            } else {
                high = mid;
            }
        }
        let mut t = 0.5f32;
        if let Some(c) = self.interval(low) {
            for _ in 0..4 {
                // The cubic's derivative by t.
                let rate = c[1] + t * (2.0 * c[2] + 3.0 * t * c[3]);
                let miss = cubic(c, t) - target;
                if let Some(step) = checked_div(miss, rate) {
                    t = (t - step).clamp(0.0, 1.0);
                }
            }
        }
        let (cos_e, sin_e, _) = direction_at((low as f32 + t) * STEP_V);
        let local = Vector2::new(
            cos_e,
            if phase < 0.0 { -sin_e } else { sin_e } * self.aspect,
        ) * size_m;
        // Back to ENU: the transpose of the rotation.
        let (sa, ca) = (self.sin_alpha, self.cos_alpha);
        Vector2::new(ca * local.x + sa * local.y, -sa * local.x + ca * local.y)
    }
}

/// The phase for a table's value `phase` outside `[+0, pi)` (only a family overwritten by hand
/// gives one): 0 for -0, NaN for a NaN (which the tick refuses), pi for anything else.
#[cold]
#[inline(never)]
fn out_of_range_phase(phase: f32) -> f32 {
    if phase == 0.0 || phase.is_nan() {
        phase.abs()
    } else {
        PI
    }
}

/// The tracking law on an ellipse in its own axes, in closed form: [`crate::gvf::track`] on the
/// [`AlignedEllipse`] with `(1 / a^2, 1 / b^2) = (ka, kb)`, its gradient and Hessian put in by hand.
///
/// With `p` the position and `v` the velocity in the ellipse's axes, `N = (ka x, kb y)` (half the
/// gradient), `e = p . N - 1`, `g = |N|`, `c = ke e` and `h = sqrt(1 + c^2)`: `|n| = 2 g`, `|pd| =
/// |n| h` (`E n` is orthogonal to `n`), `m x md = (c (N x v) - s (N . v)) / (g h |v|)` and
/// `omega_d = ka kb (p x v) / g^2 - 2 s ke (N . v) / h^2` (the field's matrix `s E - c I` is `h`
/// times a rotation, so it scales cross products by `h^2`). One division, by `|pd| |v|` after
/// testing both factors against the epsilon, gives every reciprocal. Below it, `VanishingField` (at
/// the centre) or `NoGroundSpeed`, and the safe command. For `ka = kb` it is the circle's law.
#[inline(always)]
pub(crate) fn track_aligned(
    set: &AlignedEllipse,
    position: Vector2<f32>,
    velocity: Vector2<f32>,
    gains: &GvfGains,
    pitch_rad: f32,
    speed_mps: f32,
) -> Result<GvfCommand, Degenerate> {
    let (ka, kb) = set.inverse_squares();
    let s = gains.direction.sign();
    let half_n = Vector2::new(ka * position.x, kb * position.y);
    let error = position.dot(&half_n) - 1.0;
    let g = sqrt(half_n.norm_squared());
    let t_norm = 2.0 * g;
    let c = gains.ke * error;
    let n_norm = c.abs() * t_norm;
    let h = sqrt(1.0 + c * c);
    let pd_norm = t_norm * h;
    // One test and branch each (a combined test costs flag juggling on the tick's path), to one
    // out-of-line safe command (so that its zeros are not set up on the tick's path).
    if pd_norm < EPSILON || speed_mps < EPSILON {
        return Err(degenerate_command(pd_norm, error, n_norm, t_norm));
    }
    // Both factors are at least EPSILON (checked just above): the one division of the law.
    let inv_pd_speed = 1.0 / (pd_norm * speed_mps);
    let n_cross_v = cross(half_n, velocity);
    let n_dot_v = half_n.dot(&velocity);
    // 1 / (g h |v|), then 1 / (g h), 1 / g and 1 / h from it.
    let scale_per_speed = 2.0 * inv_pd_speed;
    let scale = scale_per_speed * speed_mps;
    let inv_g = scale * h;
    let inv_h = scale * g;
    let heading_error = (c * n_cross_v - s * n_dot_v) * scale_per_speed;
    let omega_d_rad_s = ka * kb * cross(position, velocity) * (inv_g * inv_g)
        - 2.0 * s * gains.ke * n_dot_v * (inv_h * inv_h);
    let omega_rad_s = omega_d_rad_s + gains.kn_per_s * heading_error;
    Ok(GvfCommand {
        error,
        omega_rad_s,
        omega_d_rad_s,
        heading_error,
        n_norm,
        t_norm,
        roll_setpoint_rad: roll_from_turn_rate(
            omega_rad_s,
            speed_mps,
            pitch_rad,
            gains.roll_max_rad,
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gvf::{DegenerateKind, Direction};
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

    /// The closed-form law against the general one on the level set, field by field, for thin and
    /// tall ellipses, both directions and positions all round (inside and outside), and the safe
    /// commands at the centre and without ground speed.
    #[test]
    fn given_ellipses_all_round_when_tracking_then_every_term_is_the_general_laws() {
        let close = |a: f32, b: f32| (a - b).abs() <= 2e-6 + 2e-5 * b.abs();
        for (aspect, alpha) in [(0.5, 0.3), (0.05, -1.2), (20.0, 2.5), (1.0, 0.0)] {
            let family = EllipseFamily::new(aspect, alpha).expect("valid");
            let size = 100.0;
            let set = Ellipse::new(Vector2::zeros(), size, size * aspect, alpha).expect("valid");
            for direction in [Direction::Clockwise, Direction::CounterClockwise] {
                let gains = GvfGains {
                    ke: 0.7,
                    kn_per_s: 1.3,
                    direction,
                    roll_max_rad: 0.7,
                };
                for i in 0..24 {
                    let (s, c) = sin_cos(i as f32 * PI / 12.0 + 0.1);
                    let reach = 0.3 + 0.1 * i as f32;
                    let kinematics = Kinematics {
                        position: Vector2::new(c * size, s * size * aspect) * reach,
                        velocity: Vector2::new(13.0 * s + 2.0, -9.0 * c),
                        pitch_rad: 0.1,
                    };
                    let (got, expected) = (
                        family.track(
                            kinematics.position,
                            size,
                            &gains,
                            &kinematics,
                            kinematics.speed_mps(),
                        ),
                        crate::gvf::track(&set, &gains, &kinematics),
                    );
                    let (got, expected) = (
                        got.expect("flyable").expect("regular"),
                        expected.expect("regular"),
                    );
                    for (g, e) in [
                        (got.error, expected.error),
                        (got.omega_rad_s, expected.omega_rad_s),
                        (got.omega_d_rad_s, expected.omega_d_rad_s),
                        (got.heading_error, expected.heading_error),
                        (got.n_norm, expected.n_norm),
                        (got.t_norm, expected.t_norm),
                        (got.roll_setpoint_rad, expected.roll_setpoint_rad),
                    ] {
                        assert!(close(g, e), "aspect {aspect}, {i}: {got:?} vs {expected:?}");
                    }
                }
            }
            let gains = GvfGains {
                ke: 1.0,
                kn_per_s: 1.0,
                direction: Direction::Clockwise,
                roll_max_rad: 0.7,
            };
            let still = Kinematics {
                position: Vector2::new(30.0, 20.0),
                velocity: Vector2::zeros(),
                pitch_rad: 0.0,
            };
            let centre = Kinematics {
                position: Vector2::zeros(),
                ..still
            };
            for (kinematics, kind) in [
                (still, DegenerateKind::NoGroundSpeed),
                (centre, DegenerateKind::VanishingField),
            ] {
                let got = family
                    .track(kinematics.position, size, &gains, &kinematics, 0.0)
                    .expect("flyable")
                    .expect_err("degenerate");
                let expected =
                    crate::gvf::track(&set, &gains, &kinematics).expect_err("degenerate");
                assert_eq!(got.kind, kind);
                assert_eq!(expected.kind, kind);
                assert!(close(got.safe_command.error, expected.safe_command.error));
                assert!(close(got.safe_command.t_norm, expected.safe_command.t_norm));
                assert_eq!(got.safe_command.roll_setpoint_rad, 0.0);
            }
        }
    }

    /// The phase of thin and tall ellipses against the share of the perimeter integrated in `f64`,
    /// all round (the table's half and its mirror image below the x axis), within 2e-5 rad; on
    /// the axes it is 0, pi/2, pi (never -pi) and -pi/2.
    #[test]
    fn given_thin_ellipses_when_taking_phases_then_they_are_the_perimeter_share() {
        for aspect in [0.05f32, 0.3, 3.0, 20.0] {
            let family = EllipseFamily::new(aspect, 0.0).expect("valid");
            let q = f64::from(aspect);
            let rate = |e: f64| (e.sin().powi(2) + q * q * e.cos().powi(2)).sqrt();
            let steps = 20_000;
            let h = core::f64::consts::PI / f64::from(steps);
            let mut share = vec![0.0f64];
            for k in 0..steps {
                let e = f64::from(k) * h;
                let next =
                    share[k as usize] + h / 6.0 * (rate(e) + 4.0 * rate(e + h / 2.0) + rate(e + h));
                share.push(next);
            }
            let half = share[steps as usize];
            for k in (0..=steps).step_by(97) {
                let e = f64::from(k) * h;
                let expected = share[k as usize] / half * core::f64::consts::PI;
                let point = Vector2::new(e.cos() as f32, (q * e.sin()) as f32) * 150.0;
                let got = f64::from(family.phase_rad(point));
                assert!(
                    (got - expected).abs() < 2e-5,
                    "aspect {aspect}, E {e}: {got} vs {expected}"
                );
                let mirrored = f64::from(family.phase_rad(Vector2::new(point.x, -point.y)));
                // Below the x axis the phase is negated (on -x: just below -pi's angle).
                assert!(
                    wrap_pi((mirrored + expected) as f32).abs() < 2e-5,
                    "aspect {aspect}, E {e} below: {mirrored}"
                );
            }
            let on_axes = [
                (1.0, 0.0),
                (0.0, 1.0),
                (-1.0, 0.0),
                (0.0, -1.0),
                (-1.0, -0.0),
            ];
            // On -x with y = -0 (the sign of zero kept): just below -pi's angle, never -pi.
            let expected = [0.0, PI / 2.0, PI, -PI / 2.0, PI];
            for ((x, y), want) in on_axes.into_iter().zip(expected) {
                let got = family.phase_rad(Vector2::new(x, y) * 40.0);
                assert!(
                    got > -PI && wrap_pi(got - want).abs() < 1e-6,
                    "({x}, {y}): {got}"
                );
            }
            // At the centre, where a direction means nothing, the key's epsilon gives +y.
            assert!((family.phase_rad(Vector2::zeros()) - PI / 2.0).abs() < 1e-6);
        }
    }

    /// A table overwritten by hand: the phase stays in `(-pi, pi]` for finite values, or is NaN
    /// (which the tick refuses) where the interpolation of infinities or NaN gives NaN.
    #[test]
    fn given_a_table_overwritten_by_hand_when_taking_phases_then_they_stay_in_range() {
        for value in [
            1e30f32,
            -1e30,
            -4.0,
            4.0,
            -0.0,
            f32::INFINITY,
            f32::NEG_INFINITY,
        ] {
            let mut family = EllipseFamily::new(0.5, 0.2).expect("valid");
            family.table.fill(value);
            for i in 0..32 {
                let (s, c) = sin_cos(i as f32 * PI / 16.0);
                let phase = family.phase_rad(Vector2::new(c, s) * 90.0);
                let in_range = phase > -PI && phase <= PI;
                assert!(
                    in_range || (phase.is_nan() && value.is_infinite()),
                    "table {value}, {i}: {phase}"
                );
            }
        }
        let mut family = EllipseFamily::new(0.5, 0.2).expect("valid");
        family.table.fill(f32::NAN);
        assert!(family.phase_rad(Vector2::new(30.0, 40.0)).is_nan());
    }
}
