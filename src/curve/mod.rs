//! The closed curves a formation flies: one family of curves per shape, scaled by a size.
//!
//! The formation law does not need to know the shape. It needs, for the family of curves about a
//! centre that its radius command `r + u` picks a member of:
//! - a phase for every point, advancing at a constant rate when the aircraft flies a member at
//!   constant ground speed (the consensus runs on phases);
//! - the length of a member per radian of phase (the phase rate is `v / length`: phase prediction,
//!   and the decay rate the analysis predicts);
//! - the tracker for the member of a given size (the roll set point);
//! - the largest and smallest distance from the centre of a member (the confinement disc, and the
//!   condition that the smallest commanded member is still flyable);
//! - a point of a member at a phase (plots, and starts on the curve in the simulator).
//!
//! [`ClosedCurve`] is that contract; [`CircleFamily`] the circle, with the closed-form law and the
//! phase `atan2` of the offset; [`EllipseFamily`] the ellipses of one shape, with the phase as the
//! share of the perimeter; [`Shape`] the one a formation state holds (the C ABI's
//! `GVF_DCF_SHAPE_*`). Frames and signs are the library's (see [`crate::gvf`]): offsets are
//! ENU from the centre `[m]`, phases counter-clockwise from east `[rad]`, sizes in metres (the
//! circle's size is its radius).
//!
//! A new shape is one file here with one type implementing [`ClosedCurve`] (its `mod` line below);
//! for the state to hold it, a [`Shape`] variant and what `crate::track` lists. The formation tick
//! ([`crate::State::step_into`]), the confinement bound ([`confinement_holds`],
//! [`confinement_radius_m`]) and the simulator's analysis and plots are written against the trait.

use nalgebra::Vector2;

use crate::gvf::{Degenerate, GvfCommand, GvfGains, Kinematics};
use crate::level_set::MIN_AXIS_M;
use crate::math::PI;

mod circle;
mod ellipse;
mod wind;

pub use circle::CircleFamily;
pub(crate) use ellipse::track_aligned;
pub use ellipse::{ELLIPSE_TABLE_LEN, ELLIPSE_TABLE_NODES, EllipseFamily, MAX_ASPECT, MIN_ASPECT};
pub use wind::{MAX_WIND_RATIO, WindBound, WindCircleFamily};

/// The shape value of a state flying circles (`gvf_dcf_init`, `gvf_dcf_set_circle`).
pub const SHAPE_CIRCLE: u32 = 0;
/// The shape value of a state flying ellipses (`gvf_dcf_set_ellipse`).
pub const SHAPE_ELLIPSE: u32 = 1;

/// The family a formation state flies: circles, or the ellipses of one aspect and rotation (held by
/// the state, tabulated once when it is set). Its [`ClosedCurve`] forwards every item to the
/// family (`crate::track`, which also stores and decodes it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape<'a> {
    /// [`CircleFamily`].
    Circle,
    /// An [`EllipseFamily`].
    Ellipse(&'a EllipseFamily),
}

impl Shape<'_> {
    /// The state's shape value ([`SHAPE_CIRCLE`] or [`SHAPE_ELLIPSE`]).
    pub fn kind(&self) -> u32 {
        match self {
            Shape::Circle => SHAPE_CIRCLE,
            Shape::Ellipse(_) => SHAPE_ELLIPSE,
        }
    }
}

/// A family of closed curves about a centre, each member picked by its size `[m]`, every member
/// star-shaped about the centre (each ray from the centre crosses it once).
///
/// The trait has no default items: every implementation names every item, so that a wrapper or
/// an enum forwarding to its families (`crate::track`) cannot leave one at a default that is
/// wrong for the family it forwards to.
pub trait ClosedCurve {
    /// The phase of the point at `offset` from the centre `[rad]`, in `(-pi, pi]`, counter-clockwise
    /// positive; it advances at the rate `v / metres_per_rad(size)` along a member flown at speed `v`,
    /// and depends only on the direction of `offset` (every member crosses a ray at the same phase).
    fn phase_rad(&self, offset: Vector2<f32>) -> f32;

    /// `true` when [`ClosedCurve::phase_rad`] is finite for every finite offset whatever the
    /// family's stored values hold (the circle's `atan2`); `false` when a family overwritten by hand
    /// can make it NaN (a table), so that the tick tests the phase before it leaves the library.
    const PHASE_ALWAYS_FINITE: bool;

    /// The length of the member of size `size_m` per radian of phase `[m/rad]` (a circle: its radius).
    fn metres_per_rad(&self, size_m: f32) -> f32;

    /// The speed at which an aircraft advances along a member, for the phase rate
    /// `speed / metres_per_rad` that predicts neighbours' phases, given the ground speed: the ground
    /// speed itself, except for a family shaped so that the phase advances at the airspeed's rate
    /// ([`WindCircleFamily`]) `[m/s]`.
    fn prediction_speed_mps(&self, ground_speed_mps: f32) -> f32;

    /// The tracker's command for the member of size `size_m`, with the aircraft at `offset` from the
    /// centre moving at `speed_mps`: `None` when that member cannot be flown (too small, or not
    /// finite; only a state overwritten by hand gives one).
    fn track(
        &self,
        offset: Vector2<f32>,
        size_m: f32,
        gains: &GvfGains,
        kinematics: &Kinematics,
        speed_mps: f32,
    ) -> Option<Result<GvfCommand, Degenerate>>;

    /// The largest distance from the centre of the member of size `size_m` `[m]`.
    fn outer_radius_m(&self, size_m: f32) -> f32;

    /// The smallest distance from the centre of the member of size `size_m` `[m]`: the member is
    /// flyable when this is at least [`MIN_AXIS_M`].
    fn inner_radius_m(&self, size_m: f32) -> f32;

    /// The point of the member of size `size_m` at phase `phase_rad`, as an offset from the centre
    /// `[m]` (not on the flight path: plots and simulator starts).
    fn point_m(&self, phase_rad: f32, size_m: f32) -> Vector2<f32>;
}

/// Half-width of the interval of size commands with `N` neighbours, `pi k N` `[m]`: every
/// `|e_ij| <= pi`, so `|u| = |s k sum(e_ij)| <= pi k N`.
#[inline]
pub fn confinement_margin_m(gain_k: f32, neighbors: usize) -> f32 {
    PI * gain_k * neighbors as f32
}

/// The smallest distance from the centre of the smallest member the formation can command for `N`
/// neighbours, `inner(r - pi k N)` `[m]` (a circle: `r - pi k N`).
#[inline]
pub fn confinement_inner_m<C: ClosedCurve>(
    curve: &C,
    size_m: f32,
    gain_k: f32,
    neighbors: usize,
) -> f32 {
    confinement_inner_with(|size| curve.inner_radius_m(size), size_m, gain_k, neighbors)
}

/// [`confinement_inner_m`] for a family given by its inner radius `inner_radius_m(size)` alone.
#[inline]
fn confinement_inner_with(
    inner_radius_m: impl Fn(f32) -> f32,
    size_m: f32,
    gain_k: f32,
    neighbors: usize,
) -> f32 {
    inner_radius_m(size_m - confinement_margin_m(gain_k, neighbors))
}

/// `true` when `N` neighbours keep the smallest member the formation can command flyable:
/// `inner(r - pi k N) >= 1 m` (a circle: the paper's `r - pi k N > 0`, tightened to the smallest circle
/// the tracker accepts, [`MIN_AXIS_M`]).
#[inline]
pub fn confinement_holds<C: ClosedCurve>(
    curve: &C,
    size_m: f32,
    gain_k: f32,
    neighbors: usize,
) -> bool {
    confinement_holds_with(|size| curve.inner_radius_m(size), size_m, gain_k, neighbors)
}

/// [`confinement_holds`] for a family given by its inner radius `inner_radius_m(size)` alone (a
/// caller that checks a shape before building it).
#[inline]
pub fn confinement_holds_with(
    inner_radius_m: impl Fn(f32) -> f32,
    size_m: f32,
    gain_k: f32,
    neighbors: usize,
) -> bool {
    confinement_inner_with(inner_radius_m, size_m, gain_k, neighbors) >= MIN_AXIS_M
}

/// The radius of the confinement disc about the centre for `N` neighbours: the outer radius of the
/// largest member the formation can command, `outer(r + pi k N)` `[m]`.
#[inline]
pub fn confinement_radius_m<C: ClosedCurve>(
    curve: &C,
    size_m: f32,
    gain_k: f32,
    neighbors: usize,
) -> f32 {
    curve.outer_radius_m(size_m + confinement_margin_m(gain_k, neighbors))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gvf::Direction;

    fn gains() -> GvfGains {
        GvfGains {
            ke: 1.0,
            kn_per_s: 1.0,
            direction: Direction::Clockwise,
            roll_max_rad: 0.7,
        }
    }

    #[test]
    fn given_a_point_of_a_circle_when_taking_its_phase_then_the_point_comes_back() {
        for i in -7..=8 {
            let phase = i as f32 * PI / 8.0;
            let point = CircleFamily.point_m(phase, 80.0);
            assert!(
                (point.norm() - 80.0).abs() < 1e-4,
                "radius {}",
                point.norm()
            );
            let back = CircleFamily.phase_rad(point);
            let wrapped = crate::math::wrap_pi(back - phase);
            assert!(wrapped.abs() < 1e-5, "phase {phase}: got {back}");
        }
    }

    #[test]
    fn given_the_circle_when_bounding_the_formation_then_the_disc_is_r_plus_pi_k_n() {
        let disc = confinement_radius_m(&CircleFamily, 80.0, 10.0, 2);
        assert!(
            (disc - (80.0 + 20.0 * PI)).abs() < 1e-4,
            "disc {disc} vs {}",
            80.0 + 20.0 * PI
        );
        assert!(confinement_holds(&CircleFamily, 80.0, 10.0, 2));
        assert!(!confinement_holds(&CircleFamily, 80.0, 10.0, 3));
        // r - pi k N = 1 m exactly is still flyable; a hair less is not.
        assert!(confinement_holds(&CircleFamily, 1.0 + PI, 1.0, 1));
        assert!(!confinement_holds(&CircleFamily, 0.99 + PI, 1.0, 1));
    }

    #[test]
    fn given_a_member_too_small_when_tracking_then_it_is_refused() {
        let kinematics = Kinematics {
            position: Vector2::new(50.0, 0.0),
            velocity: Vector2::new(0.0, -13.0),
            pitch_rad: 0.0,
        };
        let offset = kinematics.position;
        for size in [0.5, f32::NAN, f32::INFINITY, -80.0] {
            assert!(
                CircleFamily
                    .track(offset, size, &gains(), &kinematics, 13.0)
                    .is_none(),
                "size {size} accepted"
            );
        }
        let command = CircleFamily
            .track(offset, 80.0, &gains(), &kinematics, 13.0)
            .expect("flyable")
            .expect("not degenerate");
        assert!(
            command.error < 0.0,
            "inside the circle: error {}",
            command.error
        );
    }
}
