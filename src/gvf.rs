//! The guidance vector field (GVF) tracking law of the paper's trajectory-tracking theorem, in
//! Paparazzi's conventions.
//!
//! Frames and signs, stated once for the whole library:
//! - Positions and velocities are local ENU: `x` east, `y` north `[m]`, `[m/s]`.
//! - `E = [[0, 1], [-1, 0]]` turns a vector a quarter-turn clockwise. The tangent is `t = s E n`, so the
//!   direction `s = +1` flies the level set clockwise seen from above (north up), `s = -1`
//!   counter-clockwise.
//! - The 2-D cross product `a x b = a.x b.y - a.y b.x` and every turn rate are counter-clockwise positive.
//! - The roll set point is positive right wing down: `roll = -atan(omega v / (g cos(pitch)))`, clamped to
//!   the roll limit.
//!
//! The law: `e = phi`, `n = grad phi`, desired velocity `pd = t - ke e n`, unit direction
//! `md = pd / |pd|`, and turn rate `omega = omega_d + kn (m x md)`, where `m` is the unit ground-velocity
//! direction and `omega_d` the rate at which `md` turns as the aircraft moves with velocity `v`:
//! `d(pd)/dt = -ke (n . v) n + (s E - ke e I) H v`, `omega_d = (md x d(pd)/dt) / |pd|`.

use nalgebra::{Matrix2, Vector2};

use crate::level_set::{LevelSet, LevelValue};
use crate::math::{EPSILON, GRAVITY_MPS2, abs_cos, atan2_right, checked_div, clamp, sqrt};

/// Which way the level set is flown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// `s = +1`: clockwise seen from above.
    Clockwise,
    /// `s = -1`: counter-clockwise seen from above.
    CounterClockwise,
}

impl Direction {
    /// The direction for `s = +1` or `s = -1`; `None` for anything else.
    pub fn from_sign(s: i32) -> Option<Self> {
        match s {
            1 => Some(Direction::Clockwise),
            -1 => Some(Direction::CounterClockwise),
            _ => None,
        }
    }

    /// `s` as a float: `+1` clockwise, `-1` counter-clockwise.
    #[inline]
    pub fn sign(self) -> f32 {
        match self {
            Direction::Clockwise => 1.0,
            Direction::CounterClockwise => -1.0,
        }
    }
}

/// Gains and limits of the tracking law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfGains {
    /// `ke`: how hard the field pulls towards the level set (dimensionless, the error is normalised).
    pub ke: f32,
    /// `kn` (the paper's `k_d`): how hard the aircraft turns onto the field `[1/s]`.
    pub kn_per_s: f32,
    /// Direction of travel `s`.
    pub direction: Direction,
    /// Largest roll set point, either way `[rad]`.
    pub roll_max_rad: f32,
}

/// What the tracker knows of the aircraft.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kinematics {
    /// Position (ENU) `[m]`.
    pub position: Vector2<f32>,
    /// Ground velocity (ENU) `[m/s]`.
    pub velocity: Vector2<f32>,
    /// Pitch angle `[rad]`.
    pub pitch_rad: f32,
}

impl Kinematics {
    /// The ground speed `|v|` `[m/s]`.
    #[inline]
    pub fn speed_mps(&self) -> f32 {
        sqrt(self.velocity.norm_squared())
    }
}

/// The tracker's command and the terms it is made of (what Paparazzi's GVF telemetry shows).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GvfCommand {
    /// Level-set error `e = phi` (dimensionless).
    pub error: f32,
    /// Commanded turn rate `omega`, counter-clockwise positive `[rad/s]`.
    pub omega_rad_s: f32,
    /// Feed-forward part `omega_d`: the turn rate that keeps an aligned aircraft on the field `[rad/s]`.
    pub omega_d_rad_s: f32,
    /// Heading alignment term `m x md`: the sine of the angle from the velocity to the field's direction.
    pub heading_error: f32,
    /// `|ke e n|`, the normal part of the field `[1/m]`.
    pub n_norm: f32,
    /// `|t| = |n|`, the tangential part of the field `[1/m]`.
    pub t_norm: f32,
    /// Coordinated-turn roll set point, clamped to the roll limit `[rad]`.
    pub roll_setpoint_rad: f32,
}

/// Why the field cannot be followed at this instant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DegenerateKind {
    /// The gradient (and so the field) vanishes: the aircraft is at the centre of the level set.
    VanishingField,
    /// The ground speed vanishes, so the aircraft has no direction of travel.
    NoGroundSpeed,
}

/// The field could not be followed; `safe_command` is what to fly instead: wings level (zero roll, zero
/// turn rate), which carries a fixed-wing away from the centre, where the field is well defined again.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Degenerate {
    /// What went wrong.
    pub kind: DegenerateKind,
    /// The documented safe command, with the telemetry terms that could still be computed.
    pub safe_command: GvfCommand,
}

/// `E v`: `v` turned a quarter-turn clockwise.
#[inline]
pub fn rotate_clockwise(v: Vector2<f32>) -> Vector2<f32> {
    Vector2::new(v.y, -v.x)
}

/// The 2-D cross product `a x b`, counter-clockwise positive.
#[inline]
pub fn cross(a: Vector2<f32>, b: Vector2<f32>) -> f32 {
    a.x * b.y - a.y * b.x
}

/// A vector split into its direction, its length and the reciprocal of its length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Normalized {
    /// `v / |v|`.
    pub unit: Vector2<f32>,
    /// `|v|`.
    pub norm: f32,
    /// `1 / |v|`.
    pub inverse_norm: f32,
}

/// `v` normalised, or `None` when `|v|` is below the library's epsilon.
///
/// The squared length is used directly when it is a normal float (the documented input ranges keep
/// it there); otherwise `v` is first scaled by its largest component, so that nothing overflows or
/// underflows.
#[inline]
pub fn normalize(v: Vector2<f32>) -> Option<Normalized> {
    if is_positive_normal(v.norm_squared()) {
        normalize_bounded(v)
    } else {
        normalize_scaled(v)
    }
}

/// [`normalize`] for a vector short enough that its squared length cannot overflow (components
/// below 1e18 in magnitude, as every validated input is): no rescaling. A vector whose squared
/// length underflows is far below the epsilon either way, so the result is the same.
#[inline]
pub fn normalize_bounded(v: Vector2<f32>) -> Option<Normalized> {
    let norm = sqrt(v.norm_squared());
    let inverse_norm = checked_div(1.0, norm)?;
    Some(Normalized {
        unit: v * inverse_norm,
        norm,
        inverse_norm,
    })
}

/// `true` for a positive normal float (not zero, subnormal, infinite, NaN or negative): its bit
/// pattern lies between the smallest positive normal's and the largest finite's, one unsigned
/// comparison.
#[inline]
fn is_positive_normal(value: f32) -> bool {
    let above_smallest = value.to_bits().wrapping_sub(f32::MIN_POSITIVE.to_bits());
    above_smallest <= f32::MAX.to_bits() - f32::MIN_POSITIVE.to_bits()
}

/// [`normalize`] for vectors whose squared length is not a normal float.
#[cold]
#[inline(never)]
fn normalize_scaled(v: Vector2<f32>) -> Option<Normalized> {
    // A compare and a select (`f32::max`'s NaN rule costs more code): a NaN component makes every
    // field of the result NaN either way.
    let (x, y) = (v.x.abs(), v.y.abs());
    let scale = if x > y { x } else { y };
    let scaled = v * checked_div(1.0, scale)?;
    let scaled_norm = sqrt(scaled.norm_squared());
    let norm = scaled_norm * scale;
    let inverse_norm = checked_div(1.0, norm)?;
    Some(Normalized {
        unit: scaled * checked_div(1.0, scaled_norm)?,
        norm,
        inverse_norm,
    })
}

/// `v / |v|` and `|v|`, or `None` when `|v|` is below the library's epsilon.
#[inline]
pub fn unit_and_norm(v: Vector2<f32>) -> Option<(Vector2<f32>, f32)> {
    normalize(v).map(|n| (n.unit, n.norm))
}

/// The desired velocity `pd = s E n - ke e n` of the field.
#[inline]
pub fn field_direction(level: &LevelValue, s: f32, ke: f32) -> Vector2<f32> {
    rotate_clockwise(level.gradient) * s - level.gradient * (ke * level.phi)
}

/// The rate of change of `pd` along the velocity `v`:
/// `-ke (n . v) n + (s E - ke e I) H v`.
#[inline(always)]
pub fn field_rate(level: &LevelValue, s: f32, ke: f32, velocity: Vector2<f32>) -> Vector2<f32> {
    let n = level.gradient;
    let hv = level.hessian * velocity;
    let se_minus_ke_e = Matrix2::new(-ke * level.phi, s, -s, -ke * level.phi);
    se_minus_ke_e * hv - n * (ke * n.dot(&velocity))
}

/// The coordinated-turn roll set point for turn rate `omega_rad_s` at ground speed `speed_mps` and
/// pitch `pitch_rad`: `-atan(omega v / (g cos(pitch)))`, clamped to `+-roll_max_rad` `[rad]`.
///
/// Computed as `-atan2(omega v, g |cos(pitch)|)`, which is the same where the lift term is positive
/// and never divides by a vanishing `cos(pitch)`: at a vertical pitch the result is a quarter-turn
/// towards the turn (so the roll limit), and 0 without a turn. The lift term is never negative: the
/// right half-plane's arctangent, by the half angle `2 atan(y / (|(x, y)| + x))`.
#[inline(always)]
pub fn roll_from_turn_rate(
    omega_rad_s: f32,
    speed_mps: f32,
    pitch_rad: f32,
    roll_max_rad: f32,
) -> f32 {
    let lift = GRAVITY_MPS2 * abs_cos(pitch_rad);
    let roll = -atan2_right(omega_rad_s * speed_mps, lift);
    clamp(roll, -roll_max_rad, roll_max_rad)
}

/// The tracking law on any level set: the command that makes the aircraft converge to `phi = 0`.
#[inline(always)]
pub fn track<L: LevelSet>(
    set: &L,
    gains: &GvfGains,
    kinematics: &Kinematics,
) -> Result<GvfCommand, Degenerate> {
    track_with_velocity(set, gains, kinematics, normalize(kinematics.velocity))
}

/// [`track`] with the ground velocity already normalised (`None`: no ground speed), for callers
/// that need the speed themselves.
#[inline(always)]
pub fn track_with_velocity<L: LevelSet>(
    set: &L,
    gains: &GvfGains,
    kinematics: &Kinematics,
    velocity: Option<Normalized>,
) -> Result<GvfCommand, Degenerate> {
    let level = set.evaluate(kinematics.position);
    let s = gains.direction.sign();
    let pd = field_direction(&level, s, gains.ke);
    let t_norm = sqrt(level.gradient.norm_squared());
    let n_norm = (gains.ke * level.phi).abs() * t_norm;
    let safe = |kind| Degenerate {
        kind,
        safe_command: GvfCommand {
            error: level.phi,
            n_norm,
            t_norm,
            ..GvfCommand::default()
        },
    };
    let field = normalize(pd).ok_or_else(|| safe(DegenerateKind::VanishingField))?;
    let velocity = velocity.ok_or_else(|| safe(DegenerateKind::NoGroundSpeed))?;
    let pd_rate = field_rate(&level, s, gains.ke, kinematics.velocity);
    let omega_d_rad_s = cross(field.unit, pd_rate) * field.inverse_norm;
    let heading_error = cross(velocity.unit, field.unit);
    let omega_rad_s = omega_d_rad_s + gains.kn_per_s * heading_error;
    Ok(GvfCommand {
        error: level.phi,
        omega_rad_s,
        omega_d_rad_s,
        heading_error,
        n_norm,
        t_norm,
        roll_setpoint_rad: roll_from_turn_rate(
            omega_rad_s,
            velocity.norm,
            kinematics.pitch_rad,
            gains.roll_max_rad,
        ),
    })
}

/// The tracking law on a circle of radius `R` in closed form: [`track`] on a [`Circle`], with the
/// circle's gradient `n = 2 o / R^2` and Hessian `2 I / R^2` put in by hand.
///
/// With `o` the offset from the centre, `d = |o|^2`, `e = d / R^2 - 1`, `a = ke e` and
/// `h = sqrt(1 + a^2)`: `|n| = 2 sqrt(d) / R^2`, `|pd| = |n| h` (`E o` is orthogonal to `o`),
/// `m x md = (a (o x v) - s (o . v)) / (sqrt(d) h |v|)` and
/// `omega_d = (o x v) / d - 2 s ke (o . v) / (R^2 h^2)`: the rate at which the offset turns plus the
/// rate at which the field's angle to the offset changes with `e`. One division, by `|pd| |v|` after
/// testing both factors against the epsilon, gives every reciprocal. Below it, `VanishingField` (at
/// the centre) or `NoGroundSpeed`, and the safe command.
///
/// [`Circle`]: crate::level_set::Circle
#[inline(always)]
pub fn track_circle(
    offset: Vector2<f32>,
    inv_radius_sq: f32,
    gains: &GvfGains,
    kinematics: &Kinematics,
    speed_mps: f32,
) -> Result<GvfCommand, Degenerate> {
    let s = gains.direction.sign();
    let d = offset.norm_squared();
    let error = d * inv_radius_sq - 1.0;
    let rho = sqrt(d);
    let two_q = 2.0 * inv_radius_sq;
    let t_norm = two_q * rho;
    let a = gains.ke * error;
    let n_norm = a.abs() * t_norm;
    let h = sqrt(1.0 + a * a);
    let pd_norm = t_norm * h;
    if pd_norm < EPSILON || speed_mps < EPSILON {
        return Err(degenerate_command(pd_norm, error, n_norm, t_norm));
    }
    // Both factors are at least EPSILON (checked just above): the one division of the law.
    let inv_pd_speed = 1.0 / (pd_norm * speed_mps);
    let v = kinematics.velocity;
    let o_cross_v = cross(offset, v);
    let o_dot_v = offset.dot(&v);
    // 1 / (sqrt(d) h |v|), then 1 / (sqrt(d) h), 1 / sqrt(d) and 1 / h from it.
    let scale_per_speed = two_q * inv_pd_speed;
    let scale = scale_per_speed * speed_mps;
    let inv_rho = scale * h;
    let inv_h = scale * rho;
    let heading_error = (a * o_cross_v - s * o_dot_v) * scale_per_speed;
    let omega_d_rad_s =
        o_cross_v * (inv_rho * inv_rho) - s * gains.ke * two_q * o_dot_v * (inv_h * inv_h);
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
            kinematics.pitch_rad,
            gains.roll_max_rad,
        ),
    })
}

/// The degenerate case of the tracking law in closed form ([`track_circle`], and the ellipse's in its
/// own axes): `VanishingField` where the field's norm `pd_norm` is below the epsilon (whatever the
/// speed), else `NoGroundSpeed`, with the safe command. Out of line, so that the safe command's
/// zeros are set on its own path.
#[cold]
#[inline(never)]
pub(crate) fn degenerate_command(pd_norm: f32, error: f32, n_norm: f32, t_norm: f32) -> Degenerate {
    let kind = if pd_norm < EPSILON {
        DegenerateKind::VanishingField
    } else {
        DegenerateKind::NoGroundSpeed
    };
    Degenerate {
        kind,
        safe_command: GvfCommand {
            error,
            n_norm,
            t_norm,
            ..GvfCommand::default()
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::level_set::{Circle, Ellipse};

    const V: f32 = 13.0;

    fn gains(direction: Direction) -> GvfGains {
        GvfGains {
            ke: 1.0,
            kn_per_s: 1.0,
            direction,
            roll_max_rad: 0.7,
        }
    }

    fn circle() -> Circle {
        Circle::new(Vector2::zeros(), 80.0).expect("valid circle")
    }

    fn at(x: f32, y: f32, vx: f32, vy: f32) -> Kinematics {
        Kinematics {
            position: Vector2::new(x, y),
            velocity: Vector2::new(vx, vy),
            pitch_rad: 0.0,
        }
    }

    fn assert_close(actual: f32, expected: f32, what: &str) {
        let tolerance = 1e-6 + 1e-5 * expected.abs();
        assert!(
            (actual - expected).abs() <= tolerance,
            "{what}: actual {actual} vs expected {expected}"
        );
    }

    #[test]
    fn vectors_beyond_the_squared_range_normalise_by_their_larger_component() {
        for (v, unit) in [
            (Vector2::new(-4.0e20, 3.0e20), Vector2::new(-0.8, 0.6)),
            (Vector2::new(3.0e25, -4.0e25), Vector2::new(0.6, -0.8)),
        ] {
            let n = normalize(v).expect("normalises");
            assert_close(n.unit.x, unit.x, "unit x");
            assert_close(n.unit.y, unit.y, "unit y");
            assert_close(n.norm * n.inverse_norm, 1.0, "norm and its inverse");
        }
        // A NaN component, on either side, leaves nothing finite.
        for v in [Vector2::new(f32::NAN, 1.0), Vector2::new(1.0, f32::NAN)] {
            let n = normalize(v).expect("NaN is not below the epsilon");
            assert!(
                n.unit.x.is_nan() && n.unit.y.is_nan() && n.norm.is_nan(),
                "{n:?}"
            );
        }
    }

    #[test]
    fn small_pieces() {
        assert_eq!(
            rotate_clockwise(Vector2::new(0.0, 1.0)),
            Vector2::new(1.0, 0.0),
            "north turns to east"
        );
        assert_eq!(
            cross(Vector2::new(1.0, 0.0), Vector2::new(0.0, 1.0)),
            1.0,
            "east x north is ccw"
        );
        let (u, n) = unit_and_norm(Vector2::new(3.0e20, 4.0e20)).expect("large vectors normalise");
        assert_close(n, 5.0e20, "norm");
        assert_close(u.x, 0.6, "unit x");
        assert!(
            unit_and_norm(Vector2::new(0.0, 1.0e-7)).is_none(),
            "tiny vectors are refused"
        );
        assert_close(
            roll_from_turn_rate(-V / 80.0, V, 0.0, 1.5),
            (V * V / (80.0 * GRAVITY_MPS2)).atan(),
            "roll",
        );
        assert_eq!(
            roll_from_turn_rate(10.0, V, 0.0, 0.5),
            -0.5,
            "roll is clamped"
        );
        assert_eq!(
            roll_from_turn_rate(1.0, V, core::f32::consts::FRAC_PI_2, 0.5),
            -0.5,
            "vertical pitch"
        );
    }

    #[test]
    fn given_on_the_circle_and_aligned_clockwise_when_tracking_then_it_turns_right_at_v_over_r() {
        // East point of the circle, flying south: clockwise.
        let command = track(
            &circle(),
            &gains(Direction::Clockwise),
            &at(80.0, 0.0, 0.0, -V),
        )
        .expect("regular");
        assert_close(command.error, 0.0, "error");
        assert_close(command.heading_error, 0.0, "aligned");
        assert_close(command.omega_rad_s, -V / 80.0, "omega");
        assert!(
            command.roll_setpoint_rad > 0.0,
            "right wing down, got {}",
            command.roll_setpoint_rad
        );
        assert_close(
            command.roll_setpoint_rad,
            (V * V / (80.0 * GRAVITY_MPS2)).atan(),
            "roll",
        );
    }

    #[test]
    fn given_on_the_circle_counter_clockwise_when_tracking_then_it_turns_left() {
        let command = track(
            &circle(),
            &gains(Direction::CounterClockwise),
            &at(80.0, 0.0, 0.0, V),
        )
        .expect("regular");
        assert_close(command.omega_rad_s, V / 80.0, "omega");
        assert!(command.roll_setpoint_rad < 0.0, "left wing down");
    }

    #[test]
    fn given_outside_flying_tangentially_when_tracking_then_it_turns_inwards() {
        // Twice the radius out, flying south (clockwise tangent): the field points inwards (west), so the
        // aircraft must turn right (clockwise), harder than the circle's own rate.
        let command = track(
            &circle(),
            &gains(Direction::Clockwise),
            &at(160.0, 0.0, 0.0, -V),
        )
        .expect("regular");
        assert!(command.error > 0.0, "outside is positive");
        assert!(
            command.heading_error < 0.0,
            "field is clockwise of the velocity"
        );
        assert!(command.omega_rad_s < 0.0, "turn right");
        assert!(
            command.n_norm > command.t_norm,
            "the normal term dominates far out"
        );
    }

    #[test]
    fn given_inside_flying_tangentially_when_tracking_then_it_turns_outwards() {
        let command = track(
            &circle(),
            &gains(Direction::Clockwise),
            &at(40.0, 0.0, 0.0, -V),
        )
        .expect("regular");
        assert!(command.error < 0.0, "inside is negative");
        assert!(
            command.heading_error > 0.0,
            "the field points outwards: counter-clockwise of the velocity"
        );
    }

    #[test]
    fn given_the_centre_when_tracking_then_it_is_degenerate_with_wings_level() {
        let result = track(
            &circle(),
            &gains(Direction::Clockwise),
            &at(0.0, 0.0, V, 0.0),
        );
        let degenerate = result.expect_err("the centre is degenerate");
        assert_eq!(degenerate.kind, DegenerateKind::VanishingField);
        assert_eq!(degenerate.safe_command.roll_setpoint_rad, 0.0);
        assert_eq!(degenerate.safe_command.omega_rad_s, 0.0);
        assert_close(degenerate.safe_command.error, -1.0, "error at the centre");
    }

    #[test]
    fn given_no_ground_speed_when_tracking_then_it_is_degenerate() {
        let result = track(
            &circle(),
            &gains(Direction::Clockwise),
            &at(80.0, 0.0, 0.0, 0.0),
        );
        assert_eq!(
            result.expect_err("no speed").kind,
            DegenerateKind::NoGroundSpeed
        );
    }

    #[test]
    fn given_a_rotated_ellipse_when_on_its_long_axis_then_the_error_is_zero_and_the_field_tangent()
    {
        // a = 120 east, rotated clockwise by 90 degrees: the point 120 m south is on the ellipse.
        let ellipse = Ellipse::new(Vector2::zeros(), 120.0, 60.0, core::f32::consts::FRAC_PI_2)
            .expect("valid");
        // Clockwise at the south point means flying west.
        let command = track(
            &ellipse,
            &gains(Direction::Clockwise),
            &at(0.0, -120.0, -V, 0.0),
        )
        .expect("regular");
        assert_close(command.error, 0.0, "error");
        assert_close(command.heading_error, 0.0, "aligned with the tangent");
        // The curvature radius at the end of the long axis is b^2/a = 30 m.
        assert_close(command.omega_rad_s, -V / 30.0, "omega at the long axis tip");
    }

    #[test]
    fn the_closed_form_on_a_circle_is_the_general_law() {
        // Given circles, positions (inside, on, outside, near the centre), velocities and gains,
        // when tracking with the closed form and with the general law on the level set,
        // then every term agrees (and so do the degenerate cases).
        let center = Vector2::new(12.0, -7.0);
        let mut compared = 0;
        for &radius in &[1.0f32, 35.0, 80.0, 2_000.0] {
            let circle = Circle::new(center, radius).expect("valid circle");
            let inv_radius_sq = 1.0 / (radius * radius);
            for i in 0..48 {
                let angle = i as f32 * 0.37;
                let distance = radius * [0.0, 1.0e-9, 0.01, 0.5, 1.0, 1.3, 4.0][i % 7];
                let position = center + Vector2::new(angle.cos(), angle.sin()) * distance;
                let heading = angle * 2.3 + 0.1;
                let speed = [0.0f32, 13.0, 25.0][i % 3];
                let kinematics = Kinematics {
                    position,
                    velocity: Vector2::new(heading.sin(), heading.cos()) * speed,
                    pitch_rad: 0.05 * (i % 5) as f32,
                };
                for direction in [Direction::Clockwise, Direction::CounterClockwise] {
                    let gains = GvfGains {
                        ke: [0.0, 1.0, 3.5][i % 3],
                        kn_per_s: [1.0, 0.2][i % 2],
                        direction,
                        roll_max_rad: 0.7,
                    };
                    let speed = kinematics.speed_mps();
                    let general = track(&circle, &gains, &kinematics);
                    let closed =
                        track_circle(position - center, inv_radius_sq, &gains, &kinematics, speed);
                    match (general, closed) {
                        (Ok(g), Ok(c)) => {
                            let what = |term: &str| format!("{term} at case {i}, r = {radius}");
                            assert_close(c.error, g.error, &what("error"));
                            assert_close(c.t_norm, g.t_norm, &what("t_norm"));
                            assert_close(c.n_norm, g.n_norm, &what("n_norm"));
                            assert_close(c.heading_error, g.heading_error, &what("heading"));
                            assert_close(c.omega_d_rad_s, g.omega_d_rad_s, &what("omega_d"));
                            assert_close(c.omega_rad_s, g.omega_rad_s, &what("omega"));
                            assert_close(c.roll_setpoint_rad, g.roll_setpoint_rad, &what("roll"));
                            compared += 1;
                        }
                        (Err(g), Err(c)) => assert_eq!(c.kind, g.kind, "case {i}, r = {radius}"),
                        (g, c) => panic!("case {i}, r = {radius}: general {g:?}, closed {c:?}"),
                    }
                }
            }
        }
        assert!(compared > 150, "only {compared} regular cases compared");
    }
}
