//! The plain GVF orbits (no formation): standby circles and ellipses.

use nalgebra::Vector2;

use super::*;
use crate::curve::track_aligned;
use crate::error::Error;
use crate::gvf::{DegenerateKind, GvfGains, Kinematics};
use crate::level_set::{AlignedEllipse, to_ellipse_axes};
use crate::math::sin_cos;

/// A plain GVF circle of `radius_m` around `(center_east_m, center_north_m)`.
pub fn gvf_circle(
    params: &GvfParams,
    center_east_m: f32,
    center_north_m: f32,
    radius_m: f32,
    vehicle: &Vehicle,
) -> Result<Tracked<GvfOutput>, Error> {
    let mut output = GvfOutput::default();
    let degenerate = gvf_circle_into(
        params,
        center_east_m,
        center_north_m,
        radius_m,
        vehicle,
        &mut output,
    )?;
    Ok(Tracked { output, degenerate })
}

/// [`gvf_circle`] writing its output into `output` (only on success), and returning whether it is
/// the degenerate case's safe command.
///
/// The circle is the ellipse with `a = b = radius_m`, not turned (its rotation's sine and cosine
/// are exactly 0 and 1): one path for both plain orbits, with the same checks in the same order
/// (the radius is checked as both semi-axes).
pub fn gvf_circle_into(
    params: &GvfParams,
    center_east_m: f32,
    center_north_m: f32,
    radius_m: f32,
    vehicle: &Vehicle,
    output: &mut GvfOutput,
) -> Result<Option<DegenerateKind>, Error> {
    gvf_ellipse_into(
        params,
        &EllipseParams::circle(center_east_m, center_north_m, radius_m),
        vehicle,
        output,
    )
}

impl EllipseParams {
    /// The circle of `radius_m` about the centre as the plain ellipse that flies it (`a = b`, not
    /// turned).
    pub(crate) fn circle(center_east_m: f32, center_north_m: f32, radius_m: f32) -> EllipseParams {
        EllipseParams {
            struct_size: EllipseParams::STRUCT_SIZE,
            center_east_m,
            center_north_m,
            a_m: radius_m,
            b_m: radius_m,
            alpha_rad: 0.0,
        }
    }
}

/// The plain orbits' tracker: the ellipse law in the ellipse's own axes (centred at `center`,
/// `(1 / a^2, 1 / b^2) = inv_axes_sq`, turned clockwise by the angle of `(sin, cos) = rotation`),
/// where its gradient and Hessian need no rotation and the command is the one in ENU: the closed
/// form the ellipse formation flies, with the ground speed `|v|`.
#[inline(always)]
fn track_plain(
    gains: &GvfGains,
    center: Vector2<f32>,
    inv_axes_sq: Vector2<f32>,
    rotation: (f32, f32),
    kinematics: &Kinematics,
    output: &mut GvfOutput,
) -> Result<Option<DegenerateKind>, Error> {
    let (sin_alpha, cos_alpha) = rotation;
    let position = to_ellipse_axes(sin_alpha, cos_alpha, kinematics.position - center);
    let velocity = to_ellipse_axes(sin_alpha, cos_alpha, kinematics.velocity);
    let set = AlignedEllipse::from_inverse_squares(inv_axes_sq);
    // Written in place (a returned result would be moved through a `memcpy` call).
    let tracked = tracked_output(track_aligned(
        &set,
        position,
        velocity,
        gains,
        kinematics.pitch_rad,
        kinematics.speed_mps(),
    ))?;
    *output = tracked.output;
    Ok(tracked.degenerate)
}

/// A plain GVF ellipse.
pub fn gvf_ellipse(
    params: &GvfParams,
    ellipse: &EllipseParams,
    vehicle: &Vehicle,
) -> Result<Tracked<GvfOutput>, Error> {
    let mut output = GvfOutput::default();
    let degenerate = gvf_ellipse_into(params, ellipse, vehicle, &mut output)?;
    Ok(Tracked { output, degenerate })
}

/// [`gvf_ellipse`] writing its output into `output` (only on success), and returning whether it
/// is the degenerate case's safe command (the one path of both plain orbits).
pub fn gvf_ellipse_into(
    params: &GvfParams,
    ellipse: &EllipseParams,
    vehicle: &Vehicle,
    output: &mut GvfOutput,
) -> Result<Option<DegenerateKind>, Error> {
    let gains = params.gains()?;
    let center = center_of(ellipse.center_east_m, ellipse.center_north_m)?;
    check_ellipse_args(ellipse.a_m, ellipse.b_m, ellipse.alpha_rad)?;
    let kinematics = vehicle.validate()?;
    // Both semi-axes were checked to be at least MIN_AXIS_M = 1 m (`a^2 >= 1`: nothing to guard):
    // `inverse_square`'s own test of it again would be code that never refuses.
    let inv_axes_sq = Vector2::new(
        1.0 / (ellipse.a_m * ellipse.a_m),
        1.0 / (ellipse.b_m * ellipse.b_m),
    );
    track_plain(
        &gains,
        center,
        inv_axes_sq,
        sin_cos(ellipse.alpha_rad),
        &kinematics,
        output,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gvf::track;
    use crate::level_set::{Circle, Ellipse};

    /// The plain orbits' output against the general law on the same level set (the ellipse turned
    /// in ENU, the circle), term by term, and the same degenerate case with its safe command.
    fn assert_general_law(
        tracked: Result<Tracked<GvfOutput>, Error>,
        general: Result<crate::gvf::GvfCommand, crate::gvf::Degenerate>,
        what: &str,
    ) {
        let close = |a: f32, b: f32| (a - b).abs() <= 2e-6 + 2e-5 * b.abs();
        let tracked = tracked.expect("valid input");
        let (expected, kind) = match general {
            Ok(command) => (command, None),
            Err(degenerate) => (degenerate.safe_command, Some(degenerate.kind)),
        };
        assert_eq!(tracked.degenerate, kind, "{what}");
        let o = tracked.output;
        for (got, want) in [
            (o.error, expected.error),
            (o.omega_rad_s, expected.omega_rad_s),
            (o.omega_d_rad_s, expected.omega_d_rad_s),
            (o.heading_error, expected.heading_error),
            (o.n_norm, expected.n_norm),
            (o.t_norm, expected.t_norm),
            (o.roll_setpoint_rad, expected.roll_setpoint_rad),
        ] {
            assert!(close(got, want), "{what}: {o:?} vs {expected:?}");
        }
    }

    #[test]
    fn given_plain_orbits_when_tracking_then_they_fly_the_general_law() {
        let center = Vector2::new(40.0, -25.0);
        for (i, direction) in [(0, 1), (1, -1)] {
            let params = GvfParams {
                gain_ke: [0.7, 2.0][i],
                gain_kn: [1.3, 0.4][i],
                direction,
                ..GvfParams::default()
            };
            let gains = params.gains().expect("valid gains");
            for (a_m, b_m, alpha_rad) in [(100.0, 50.0, 0.3), (60.0, 60.0, 0.0), (5.0, 90.0, -2.5)]
            {
                let ellipse = EllipseParams {
                    center_east_m: center.x,
                    center_north_m: center.y,
                    a_m,
                    b_m,
                    alpha_rad,
                    ..EllipseParams::default()
                };
                let set = Ellipse::new(center, a_m, b_m, alpha_rad).expect("valid ellipse");
                for k in 0..30 {
                    let angle = k as f32 * 0.41;
                    // The centre itself (the field vanishes) and points inside, on and outside.
                    let reach = [0.0, 0.4, 1.0, 1.7, 6.0][k % 5] * a_m.max(b_m);
                    let speed = [13.0, 0.0, 21.0][k % 3];
                    let vehicle = Vehicle {
                        position_east_m: center.x + reach * angle.cos(),
                        position_north_m: center.y + reach * angle.sin(),
                        velocity_east_mps: speed * (2.0 * angle).sin(),
                        velocity_north_mps: speed * (2.0 * angle).cos(),
                        pitch_rad: 0.02 * (k % 4) as f32,
                    };
                    let kinematics = vehicle.validate().expect("valid vehicle");
                    let what = format!("{a_m} x {b_m} turned {alpha_rad}, case {k}");
                    let general = track(&set, &gains, &kinematics);
                    assert_general_law(gvf_ellipse(&params, &ellipse, &vehicle), general, &what);
                    if a_m == b_m {
                        let circle = Circle::new(center, a_m).expect("valid circle");
                        let general = track(&circle, &gains, &kinematics);
                        let tracked = gvf_circle(&params, center.x, center.y, a_m, &vehicle);
                        assert_general_law(tracked, general, &what);
                    }
                }
            }
        }
    }
}
