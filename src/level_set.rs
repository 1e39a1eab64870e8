//! Closed level sets that the vector field tracks: a circle and a rotated ellipse.
//!
//! Frame: local ENU in metres, `x` east, `y` north, relative to the flight-plan origin (Paparazzi's).
//! Each set is described by a normalised implicit function `phi`, zero on the curve, negative inside,
//! positive outside, and dimensionless so that airframe gains such as `ke = 1` carry over:
//! `phi = (x_e / a)^2 + (y_e / b)^2 - 1`, with `(x_e, y_e)` the offset from the centre rotated by the
//! ellipse's rotation `alpha` (`alpha` turns the ellipse clockwise seen from above). A circle is
//! `a = b = r`.

use nalgebra::{Matrix2, Vector2};

use crate::math::sin_cos;

/// Smallest semi-axis or radius a level set accepts `[m]`.
///
/// Below it the field's gradient is too steep to fly; upstream silently swaps in 60 m, this library
/// refuses the shape instead.
pub const MIN_AXIS_M: f32 = 1.0;

/// `true` for a radius or semi-axis `[m]` that can be flown: from [`MIN_AXIS_M`] up to infinity
/// (excluded); negative values, NaN and infinity fail.
#[inline(always)]
pub fn is_flyable_axis(radius_m: f32) -> bool {
    // The bit patterns of the floats from MIN_AXIS_M up to infinity (excluded) are one contiguous
    // range; negative values and NaN fall outside it: one unsigned comparison.
    let above_one = radius_m.to_bits().wrapping_sub(MIN_AXIS_M.to_bits());
    above_one < f32::INFINITY.to_bits() - MIN_AXIS_M.to_bits()
}

/// `true` when both `a_m` and `b_m` are [`is_flyable_axis`] `[m]`, in one test: each one's offset
/// from [`MIN_AXIS_M`]'s bits is below a power of two, so their bitwise or is.
#[inline(always)]
pub fn are_flyable_axes(a_m: f32, b_m: f32) -> bool {
    const LIMIT: u32 = f32::INFINITY.to_bits() - MIN_AXIS_M.to_bits();
    const { assert!(LIMIT.is_power_of_two()) };
    let above_one = |x: f32| x.to_bits().wrapping_sub(MIN_AXIS_M.to_bits());
    above_one(a_m) | above_one(b_m) < LIMIT
}

/// `1 / r^2` for a radius or semi-axis `r` in `[1, inf)` (at least [`MIN_AXIS_M`]: `r^2 >= 1`,
/// nothing to guard); `None` for anything else, NaN included ([`is_flyable_axis`]).
#[inline(always)]
pub fn inverse_square(radius_m: f32) -> Option<f32> {
    is_flyable_axis(radius_m).then(|| 1.0 / (radius_m * radius_m))
}

/// The implicit function of a level set evaluated at one point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LevelValue {
    /// Normalised level-set value `phi` (dimensionless): the tracking error `e`.
    pub phi: f32,
    /// Gradient of `phi` `[1/m]`: the normal `n`, pointing outwards.
    pub gradient: Vector2<f32>,
    /// Hessian of `phi` `[1/m^2]`.
    pub hessian: Matrix2<f32>,
}

/// A closed curve given by a normalised implicit function.
pub trait LevelSet {
    /// `phi`, its gradient and its Hessian at `position` (ENU) `[m]`.
    fn evaluate(&self, position: Vector2<f32>) -> LevelValue;
}

/// A circle around `center` (ENU) `[m]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    center: Vector2<f32>,
    inv_radius_sq: f32,
}

impl Circle {
    /// The circle of `radius_m` around `center` `[m]`; `None` unless the radius is finite and at least
    /// [`MIN_AXIS_M`], and the centre finite.
    pub fn new(center: Vector2<f32>, radius_m: f32) -> Option<Self> {
        if !(center.x.is_finite() && center.y.is_finite()) {
            return None;
        }
        Some(Circle {
            center,
            inv_radius_sq: inverse_square(radius_m)?,
        })
    }
}

impl LevelSet for Circle {
    #[inline]
    fn evaluate(&self, position: Vector2<f32>) -> LevelValue {
        let offset = position - self.center;
        let k = self.inv_radius_sq;
        LevelValue {
            phi: offset.norm_squared() * k - 1.0,
            gradient: offset * (2.0 * k),
            hessian: Matrix2::from_diagonal_element(2.0 * k),
        }
    }
}

/// An ellipse around `center` (ENU) with semi-axes `a` (along east before rotation) and `b`, rotated
/// clockwise by `alpha` `[m, m, m, rad]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipse {
    center: Vector2<f32>,
    /// Rotation taking an ENU offset into the ellipse's own axes.
    rotation: Matrix2<f32>,
    /// `diag(1/a^2, 1/b^2)`.
    inv_axes_sq: Vector2<f32>,
}

impl Ellipse {
    /// The ellipse; `None` unless every value is finite and both semi-axes are at least [`MIN_AXIS_M`].
    pub fn new(center: Vector2<f32>, a_m: f32, b_m: f32, alpha_rad: f32) -> Option<Self> {
        if !crate::math::all_finite(&[center.x, center.y, a_m, b_m, alpha_rad]) {
            return None;
        }
        let (s, c) = sin_cos(alpha_rad);
        Ellipse::with_rotation(center, a_m, b_m, s, c)
    }

    /// [`Ellipse::new`] with the rotation given as `sin(alpha)` and `cos(alpha)` (computed once by a
    /// caller that flies many ellipses of one orientation); `None` unless the centre is finite and
    /// both semi-axes are at least [`MIN_AXIS_M`].
    pub fn with_rotation(
        center: Vector2<f32>,
        a_m: f32,
        b_m: f32,
        sin_alpha: f32,
        cos_alpha: f32,
    ) -> Option<Self> {
        if !(center.x.is_finite() && center.y.is_finite()) {
            return None;
        }
        let inv_axes_sq = Vector2::new(inverse_square(a_m)?, inverse_square(b_m)?);
        let (s, c) = (sin_alpha, cos_alpha);
        Some(Ellipse {
            center,
            rotation: Matrix2::new(c, -s, s, c),
            inv_axes_sq,
        })
    }
}

impl LevelSet for Ellipse {
    #[inline]
    fn evaluate(&self, position: Vector2<f32>) -> LevelValue {
        let local = self.rotation * (position - self.center);
        let scaled = local.component_mul(&self.inv_axes_sq);
        let curvature = Matrix2::from_diagonal(&(self.inv_axes_sq * 2.0));
        LevelValue {
            phi: local.dot(&scaled) - 1.0,
            gradient: self.rotation.transpose() * (scaled * 2.0),
            hessian: self.rotation.transpose() * curvature * self.rotation,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(actual: f32, expected: f32) -> bool {
        (actual - expected).abs() <= 1e-6 + 1e-5 * expected.abs()
    }

    #[test]
    fn circle_is_zero_on_the_curve_and_signed_off_it() {
        let circle = Circle::new(Vector2::new(10.0, -20.0), 80.0).expect("valid circle");
        let on = circle.evaluate(Vector2::new(90.0, -20.0));
        assert!(close(on.phi, 0.0), "on the circle phi = {}", on.phi);
        assert!(
            circle.evaluate(Vector2::new(10.0, 100.0)).phi > 0.0,
            "outside is positive"
        );
        assert!(
            close(circle.evaluate(Vector2::new(10.0, -20.0)).phi, -1.0),
            "centre is -1"
        );
        assert!(
            close(on.gradient.x, 2.0 / 80.0) && close(on.gradient.y, 0.0),
            "normal {:?}",
            on.gradient
        );
        assert!(close(on.hessian[(0, 0)], 2.0 / 6400.0) && on.hessian[(0, 1)] == 0.0);
    }

    #[test]
    fn circle_refuses_bad_radius() {
        assert!(Circle::new(Vector2::zeros(), 0.5).is_none());
        assert!(Circle::new(Vector2::zeros(), f32::NAN).is_none());
        assert!(Circle::new(Vector2::new(f32::INFINITY, 0.0), 80.0).is_none());
    }

    #[test]
    fn unrotated_ellipse_matches_its_axes() {
        let ellipse = Ellipse::new(Vector2::zeros(), 100.0, 50.0, 0.0).expect("valid ellipse");
        assert!(close(ellipse.evaluate(Vector2::new(100.0, 0.0)).phi, 0.0));
        assert!(close(ellipse.evaluate(Vector2::new(0.0, 50.0)).phi, 0.0));
        assert!(close(ellipse.evaluate(Vector2::new(0.0, 100.0)).phi, 3.0));
    }

    #[test]
    fn ellipse_rotation_turns_clockwise() {
        // Rotated clockwise by 90 degrees, the long axis (a, east) points south.
        let alpha = core::f32::consts::FRAC_PI_2;
        let ellipse = Ellipse::new(Vector2::zeros(), 100.0, 50.0, alpha).expect("valid ellipse");
        assert!(close(ellipse.evaluate(Vector2::new(0.0, -100.0)).phi, 0.0));
        assert!(close(ellipse.evaluate(Vector2::new(50.0, 0.0)).phi, 0.0));
    }

    #[test]
    fn ellipse_hessian_is_symmetric_and_matches_a_circle() {
        let ellipse = Ellipse::new(Vector2::new(3.0, 4.0), 60.0, 60.0, 0.7).expect("valid");
        let circle = Circle::new(Vector2::new(3.0, 4.0), 60.0).expect("valid");
        let p = Vector2::new(40.0, -25.0);
        let (ve, vc) = (ellipse.evaluate(p), circle.evaluate(p));
        assert!(close(ve.phi, vc.phi), "phi {} vs {}", ve.phi, vc.phi);
        assert!(close(ve.gradient.x, vc.gradient.x) && close(ve.gradient.y, vc.gradient.y));
        assert!(close(ve.hessian[(0, 1)], ve.hessian[(1, 0)]));
        assert!(close(ve.hessian[(0, 0)], vc.hessian[(0, 0)]) && close(ve.hessian[(0, 1)], 0.0));
    }

    #[test]
    fn ellipse_refuses_small_axes() {
        assert!(Ellipse::new(Vector2::zeros(), 0.9, 50.0, 0.0).is_none());
        assert!(Ellipse::new(Vector2::zeros(), 50.0, 0.0, 0.0).is_none());
        assert!(Ellipse::new(Vector2::zeros(), 50.0, 50.0, f32::NAN).is_none());
    }

    #[test]
    fn both_axes_are_flyable_exactly_when_each_is() {
        let values = [
            -1.0,
            0.0,
            0.999_999_94,
            1.0,
            1.5,
            1e4,
            f32::MAX,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
        ];
        for a in values {
            for b in values {
                assert_eq!(
                    are_flyable_axes(a, b),
                    is_flyable_axis(a) && is_flyable_axis(b),
                    "{a}, {b}"
                );
            }
        }
        assert!(are_flyable_axes(1.0, f32::MAX) && !are_flyable_axes(2.0, 0.5));
    }
}

/// An ellipse centred at the origin with its semi-axes along the x and y axes: [`Ellipse`] in the
/// ellipse's own frame, where the gradient and Hessian need no rotation. The tracker's command is
/// the same in any frame turned from ENU (turn rates and cross products are invariant under a
/// rotation), so a caller that turns the position and velocity into the ellipse's axes once flies
/// this one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AlignedEllipse {
    /// `(1 / a^2, 1 / b^2)` `[1/m^2]`.
    inv_axes_sq: Vector2<f32>,
}

/// `v` (ENU) in the axes of an ellipse turned clockwise by `alpha`, given `sin(alpha)` and
/// `cos(alpha)`: `(c x - s y, s x + c y)`, the rotation of [`Ellipse`].
#[inline(always)]
pub fn to_ellipse_axes(sin_alpha: f32, cos_alpha: f32, v: Vector2<f32>) -> Vector2<f32> {
    let (s, c) = (sin_alpha, cos_alpha);
    Vector2::new(c * v.x - s * v.y, s * v.x + c * v.y)
}

impl AlignedEllipse {
    /// The ellipse with `(1 / a^2, 1 / b^2) = inv_axes_sq`, each the [`inverse_square`] of a
    /// validated semi-axis (in `(0, 1]`).
    #[inline(always)]
    pub fn from_inverse_squares(inv_axes_sq: Vector2<f32>) -> Self {
        AlignedEllipse { inv_axes_sq }
    }

    /// The member of semi-axis `a_m` of a family of aspect `b / a` given as `inv_aspect_sq =
    /// (a / b)^2` (computed once for the family: one division here instead of two). The caller has
    /// tested that the member is flyable (both semi-axes at least [`MIN_AXIS_M`], so `a^2 >= 1`: the
    /// division needs no guard), as the family's bounds test it: in `f32`, `(1 / a^2)(a / b)^2 <= 1`
    /// can fail by an ulp where `a (b / a) >= 1` holds, so it is not tested again here. Crate-private
    /// for that precondition: `a_m >= 1` is what lets `1 / a^2` go without the epsilon.
    #[inline(always)]
    pub(crate) fn scaled(a_m: f32, inv_aspect_sq: f32) -> Self {
        let inv_a_sq = 1.0 / (a_m * a_m);
        AlignedEllipse {
            inv_axes_sq: Vector2::new(inv_a_sq, inv_a_sq * inv_aspect_sq),
        }
    }
}

impl AlignedEllipse {
    /// `(1 / a^2, 1 / b^2)` `[1/m^2]`.
    #[inline(always)]
    pub fn inverse_squares(&self) -> (f32, f32) {
        (self.inv_axes_sq.x, self.inv_axes_sq.y)
    }
}

impl LevelSet for AlignedEllipse {
    #[inline]
    fn evaluate(&self, position: Vector2<f32>) -> LevelValue {
        let scaled = position.component_mul(&self.inv_axes_sq);
        LevelValue {
            phi: position.dot(&scaled) - 1.0,
            gradient: scaled * 2.0,
            hessian: Matrix2::from_diagonal(&(self.inv_axes_sq * 2.0)),
        }
    }
}
