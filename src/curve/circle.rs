//! The circles: the paper's formation, with the closed-form tracking law.

use nalgebra::Vector2;

use super::ClosedCurve;
use crate::gvf::{Degenerate, GvfCommand, GvfGains, Kinematics, track_circle};
use crate::level_set::inverse_square;
use crate::math::{atan2, sin_cos};

/// The circles about a centre; a member's size is its radius `[m]`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CircleFamily;

impl ClosedCurve for CircleFamily {
    /// `atan2` of finite values is finite.
    const PHASE_ALWAYS_FINITE: bool = true;

    /// The polar angle `atan2(y, x)`: at constant speed on a circle it advances uniformly.
    #[inline(always)]
    fn phase_rad(&self, offset: Vector2<f32>) -> f32 {
        atan2(offset.y, offset.x)
    }

    /// The ground speed: the phase advances at `v / r`.
    #[inline(always)]
    fn prediction_speed_mps(&self, ground_speed_mps: f32) -> f32 {
        ground_speed_mps
    }

    #[inline(always)]
    fn metres_per_rad(&self, size_m: f32) -> f32 {
        size_m
    }

    /// The closed-form circle law ([`track_circle`]).
    #[inline(always)]
    fn track(
        &self,
        offset: Vector2<f32>,
        size_m: f32,
        gains: &GvfGains,
        kinematics: &Kinematics,
        speed_mps: f32,
    ) -> Option<Result<GvfCommand, Degenerate>> {
        let inv_radius_sq = inverse_square(size_m)?;
        Some(track_circle(
            offset,
            inv_radius_sq,
            gains,
            kinematics,
            speed_mps,
        ))
    }

    #[inline(always)]
    fn outer_radius_m(&self, size_m: f32) -> f32 {
        size_m
    }

    #[inline(always)]
    fn inner_radius_m(&self, size_m: f32) -> f32 {
        size_m
    }

    fn point_m(&self, phase_rad: f32, size_m: f32) -> Vector2<f32> {
        let (sin, cos) = sin_cos(phase_rad);
        Vector2::new(cos, sin) * size_m
    }
}
