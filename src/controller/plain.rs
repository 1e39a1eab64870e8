//! The plain GVF orbits (no formation): standby circles and ellipses.

use nalgebra::Vector2;

use super::*;
use crate::error::Error;
use crate::gvf::{DegenerateKind, GvfGains, Kinematics, normalize_bounded, track_with_velocity};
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
/// where its gradient and Hessian need no rotation and the command is the one in ENU.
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
    let local = Kinematics {
        position: to_ellipse_axes(sin_alpha, cos_alpha, kinematics.position - center),
        velocity: to_ellipse_axes(sin_alpha, cos_alpha, kinematics.velocity),
        pitch_rad: kinematics.pitch_rad,
    };
    let set = AlignedEllipse::from_inverse_squares(inv_axes_sq);
    let velocity = normalize_bounded(local.velocity);
    // Written in place (a returned result would be moved through a `memcpy` call).
    let tracked = tracked_output(track_with_velocity(&set, gains, &local, velocity))?;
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
