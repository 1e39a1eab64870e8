//! Scalar `f32` helpers shared by the whole library: the one epsilon, angle wrapping, guarded division and
//! the few transcendental functions the tick needs.
//!
//! Every transcendental function goes through this module, so that the host build and the Cortex-M4F
//! build run the same code and compute the same results.

/// The library's one epsilon. Every division is guarded by it: a denominator whose magnitude is below
/// `EPSILON` is treated as zero, and the caller takes its degenerate branch instead of dividing.
pub const EPSILON: f32 = 1.0e-6;

/// pi `[rad]`.
pub const PI: f32 = core::f32::consts::PI;

/// 2 pi `[rad]`.
pub const TAU: f32 = core::f32::consts::TAU;

/// Paparazzi's gravity constant (`GVF_GRAVITY`) `[m/s^2]`.
pub const GRAVITY_MPS2: f32 = 9.806;

/// `numerator / denominator`, or `None` when `|denominator| < EPSILON`.
#[inline]
pub fn checked_div(numerator: f32, denominator: f32) -> Option<f32> {
    if denominator.abs() < EPSILON {
        None
    } else {
        Some(numerator / denominator)
    }
}

/// Wraps an angle into `(-pi, pi]` `[rad]`, without a branch in the usual case.
///
/// Subtracts the nearest whole number of turns: exactly for angles below `3 pi` in magnitude (a
/// wrapped angle minus two others, as in a phase error: one turn at most, and `x - 2 pi` is exact
/// there), within an ulp of the angle itself beyond. Ties at an odd multiple of `pi`, non-finite
/// and huge angles take a cold path (`wrap_pi_far`): a non-finite input comes back NaN.
#[inline]
pub fn wrap_pi(angle_rad: f32) -> f32 {
    let turns = round_small(angle_rad * FRAC_1_TAU);
    let reduced = angle_rad - TAU * turns;
    if reduced.abs() < PI {
        reduced
    } else {
        // Given what the fast path computed, not the angle: the angle need not be kept (in a
        // loop, a register copy less per angle).
        wrap_pi_far(reduced, turns)
    }
}

/// `value` rounded to the nearest integer (ties to even) for `|value| < 2^22`: adding and subtracting
/// 1.5 * 2^23 leaves no fraction bits. NaN stays NaN.
#[inline]
fn round_small(value: f32) -> f32 {
    (value + ROUNDING_SHIFT) - ROUNDING_SHIFT
}

/// The slow path of [`wrap_pi`], from the angle less `turns` whole turns (the nearest number to
/// it, as the fast path rounds), `reduced_rad`: an angle at an odd multiple of `pi`, a non-finite
/// or a huge one.
///
/// The nearest whole number of turns was subtracted exactly below `3 pi` (`x - 2 pi` is exact there
/// by Sterbenz's lemma), within an ulp of the angle beyond; one add or subtract lands a tie in
/// `(-pi, pi]`. A non-finite angle has a non-finite number of turns and comes back NaN. Beyond
/// [`FAR_LIMIT_TURNS`] turns (about 2^24 rad) the spacing of `f32` values exceeds two radians, so such
/// a value carries no phase: it maps to 0.
#[cold]
#[inline(never)]
fn wrap_pi_far(reduced_rad: f32, turns: f32) -> f32 {
    if !turns.is_finite() {
        return f32::NAN;
    }
    if turns.abs() >= FAR_LIMIT_TURNS {
        return 0.0;
    }
    if reduced_rad > PI {
        reduced_rad - TAU
    } else if reduced_rad <= -PI {
        reduced_rad + TAU
    } else {
        reduced_rad
    }
}

/// Largest number of turns [`wrap_pi`] reduces: 2^24 rad, `2^24 / (2 pi)`, rounded up.
const FAR_LIMIT_TURNS: f32 = 2_670_178.0;
/// 1 / (2 pi) `[1/rad]`.
const FRAC_1_TAU: f32 = 0.159_154_94;
/// 1.5 * 2^23: adding it rounds a float below 2^22 in magnitude to an integer.
const ROUNDING_SHIFT: f32 = 12_582_912.0;

/// Four-quadrant arctangent of `y / x` `[rad]`, in `(-pi, pi]`, within 4e-7 rad (about an ulp and a
/// half of pi); `f32` arithmetic only, so it gives the same bits on every IEEE target.
///
/// A vector whose components' magnitudes add up to less than [`EPSILON`] has angle 0 (like
/// `atan2(0, 0) = 0`): its direction is noise. With `x >= 0` this is `atan(y / x)`, and a quarter-turn towards `y` where `x`
/// vanishes. The signed ratio of the smaller to the larger component, in `[-1, 1]`, goes through
/// one odd rational function (`atan_kernel`, which keeps the ratio's sign: no reflection of the
/// sign); the quadrant is restored by one add.
#[inline(always)]
pub fn atan2(y: f32, x: f32) -> f32 {
    let (ax, ay) = (x.abs(), y.abs());
    // The division's guard: the denominator, the larger magnitude, is at least half the sum (a
    // test of the sum needs no choice of the larger one first).
    if ax + ay < EPSILON {
        return 0.0;
    }
    let steep = ay > ax;
    let (numerator, denominator) = if steep { (x, y) } else { (y, x) };
    let angle = atan_kernel(numerator / denominator);
    if steep {
        // atan2(y, x) = +-pi/2 - atan(x / y), the sign of y's.
        FRAC_PI_2.copysign(y) - angle
    } else if x < 0.0 {
        // atan(y / x) + pi on the upper side (y = -0 included: the negative x axis is +pi).
        angle + if y < 0.0 { -PI } else { PI }
    } else {
        angle
    }
}

/// [`atan2`] in the right half-plane, for `0 <= x <= 1e6` (the roll's lift term is at most `g`),
/// within 5e-7 rad: by the half angle, `2 atan(y / (|(x, y)| + x))` (no swap of the components, no
/// quadrant to restore). Off the common path: a vector shorter than [`EPSILON`]
/// (`|(x, y)| + x` below it) has angle 0, one whose length overflows (`|y|` beyond 1e19, so
/// `x / |y|` below 1e-13) a quarter-turn towards `y`, and NaN stays NaN.
#[inline(always)]
pub(crate) fn atan2_right(y: f32, x: f32) -> f32 {
    let denominator = sqrt(x * x + y * y) + x;
    // `(d - d) + d` is `d` when finite and NaN when infinite or NaN: one compare tests both ends
    // of `[EPSILON, inf)`.
    #[expect(
        clippy::eq_op,
        reason = "d - d is 0 only for a finite d: the finiteness test"
    )]
    let finite_or_nan = (denominator - denominator) + denominator;
    if finite_or_nan >= EPSILON {
        let half = atan_kernel(y / denominator);
        half + half
    } else {
        atan2_right_far(y, denominator)
    }
}

/// [`atan2_right`] off its common path, given `|(x, y)| + x`.
#[cold]
#[inline(never)]
fn atan2_right_far(y: f32, denominator: f32) -> f32 {
    if denominator < EPSILON {
        0.0
    } else if denominator.is_nan() {
        denominator
    } else {
        FRAC_PI_2.copysign(y)
    }
}

/// atan(t) for t in `[-1, 1]`, within 1e-7 rad in `f32`: `t + t^3 N(t^2) / D(t^2)`, with `N / D` the
/// rational minimax function of type (2, 2) for the relative error of atan on `[0, 1]` (`D(0) = 1`;
/// fitted by the Remez exchange algorithm for this library; 3.1e-8 relative in exact arithmetic).
/// The one division is one instruction in place of the three further terms (and their constant
/// loads) a polynomial needs for the same accuracy; in time it is no saving on the Cortex-M4, whose
/// FPU takes 14 cycles to divide. The denominator is at least 1 (`z >= 0`, positive
/// coefficients): no guard. The quotient is only the correction to `t` (at most a quarter of it), so
/// its rounding stays small. Odd as evaluated:
/// `atan_kernel(-t) = -atan_kernel(t)` to the bit, and `t` itself for `|t|` below about 1e-4.
#[inline(always)]
fn atan_kernel(t: f32) -> f32 {
    const N: [f32; 3] = [-3.333_314e-1, -1.861_867e-1, -2.920_375_2e-3];
    const D: [f32; 2] = [1.158_446_4, 2.760_079_8e-1];
    let z = t * t;
    let numerator = N[0] + z * (N[1] + z * N[2]);
    let denominator = 1.0 + z * (D[0] + z * D[1]);
    t + (t * z) * (numerator / denominator)
}

/// `|cos(angle)|` `[rad -> 1]`, in `f32` arithmetic only, within 2.5e-7 of the true value for angles in
/// `[-pi, pi]` (the same bits on every IEEE `f32` target).
///
/// The `libm` crate's `cosf` evaluates in `f64`, which the Cortex-M4F emulates in software; this
/// takes a handful of `f32` operations. `|cos|` folds `[pi/2, pi]` onto `[0, pi/2]`
/// (`|cos(x)| = cos(pi - x)`), where one polynomial holds; angles beyond a half-turn are wrapped
/// first.
#[inline(always)]
pub fn abs_cos(angle_rad: f32) -> f32 {
    let x = angle_rad.abs();
    // The usual case (a pitch angle) lies within a quarter-turn: no fold, no wrap.
    if x <= FRAC_PI_2 {
        cos_unit(x).abs()
    } else {
        abs_cos_far(angle_rad)
    }
}

/// [`abs_cos`] beyond a quarter-turn (NaN stays NaN).
#[cold]
#[inline(never)]
fn abs_cos_far(angle_rad: f32) -> f32 {
    let mut x = angle_rad.abs();
    if x > PI || x.is_nan() {
        x = wrap_pi(angle_rad).abs();
    }
    if x > FRAC_PI_2 {
        x = PI - x;
    }
    cos_unit(x).abs()
}

/// pi / 2 `[rad]`.
const FRAC_PI_2: f32 = core::f32::consts::FRAC_PI_2;

/// cos(x) for x in `[0, pi/2]`: `1 + x^2 Q(x^2)`, with `Q` the cubic minimax polynomial of
/// `(cos(x) - 1) / x^2` there (Remez, fitted for this library; 5.3e-8 in exact arithmetic, 1.6e-7
/// in `f32`). `cos(0)` is exactly 1.
#[inline]
fn cos_unit(x: f32) -> f32 {
    const Q: [f32; 4] = [-4.999_993e-1, 4.166_399e-2, -1.385_592_7e-3, 2.319_438_7e-5];
    let z = x * x;
    1.0 + z * (Q[0] + z * (Q[1] + z * (Q[2] + z * Q[3])))
}

/// Sine and cosine of any angle, in `f32` arithmetic only, within 1e-7 of the true values (NaN and
/// the infinities give NaN) `[rad -> 1, 1]`.
///
/// For the rotations set up once per call (an ellipse's axes, a course into a velocity, a point of a
/// circle). The `libm` crate's `sincosf` reduces and evaluates in `f64`, which the Cortex-M4F emulates
/// in software (soft-float helpers the glue would otherwise link for the ellipse alone). The angle is
/// wrapped into `(-pi, pi]` and its magnitude folded onto `[0, pi/4]` from the nearest multiple of
/// pi/4 (`sin(pi/2 - t) = cos(t)`, `sin(pi - t) = sin(t)`, ...), where one polynomial each holds; the
/// folds subtract pi/2 and pi in two parts (the `f32` constant and its remainder), so each adds one
/// rounding and nothing else.
///
/// Out of line: no tick calls it, and each setup path that does (the ellipse's table, the plain
/// ellipse, a course into a velocity) then links one copy.
#[inline(never)]
pub fn sin_cos(angle_rad: f32) -> (f32, f32) {
    let x = wrap_pi(angle_rad);
    let a = x.abs();
    // One octant of [0, pi] each: the subtraction from the octant's edge is exact (the two are
    // within a factor of two), and adding the edge's remainder is the one rounding. The octant
    // picks the argument and how the two polynomials' values are placed; the polynomials are
    // written once (the same operations in every octant, the code of one). The two octants about
    // pi/2 share one argument, `t = (pi/2 - a) + lo`, negative above pi/2: there `sin a = cos t`
    // and `cos a = sin t` on both sides, the polynomials being even and odd to the bit (IEEE
    // rounding is symmetric under negation), so one arm (less code) gives the same bits as two.
    let (t, swapped, cos_negated) = if a <= FRAC_PI_4 {
        (a, false, false)
    } else if a <= 3.0 * FRAC_PI_4 {
        ((FRAC_PI_2 - a) + FRAC_PI_2_LO, true, false)
    } else {
        ((PI - a) + PI_LO, false, true)
    };
    let (sin_t, cos_t) = (sin_octant(t), cos_octant(t));
    let (sin_a, cos_a) = if swapped {
        (cos_t, sin_t)
    } else {
        (sin_t, cos_t)
    };
    let cos_a = if cos_negated { -cos_a } else { cos_a };
    (sin_a.copysign(x), cos_a)
}

/// pi / 4 `[rad]`.
const FRAC_PI_4: f32 = core::f32::consts::FRAC_PI_4;
/// pi minus its `f32` value `[rad]`.
const PI_LO: f32 = -8.742_278e-8;
/// pi / 2 minus its `f32` value `[rad]`.
const FRAC_PI_2_LO: f32 = -4.371_139e-8;

/// cos(x) for x in `[0, pi/4]`: `1 + x^2 Q(x^2)`, with `Q` the cubic minimax polynomial there (Remez,
/// fitted for this library; 5.4e-11 in exact arithmetic: what is left is the `f32` rounding).
#[inline]
fn cos_octant(x: f32) -> f32 {
    const Q: [f32; 4] = [-5.0e-1, 4.166_662_3e-2, -1.388_676_4e-3, 2.439_045e-5];
    let z = x * x;
    1.0 + z * (Q[0] + z * (Q[1] + z * (Q[2] + z * Q[3])))
}

/// sin(x) for x in `[0, pi/4]`: `x + x^3 P(x^2)`, with `P` the quadratic minimax polynomial of the
/// relative error there (Remez, fitted for this library; 3.8e-9 in exact arithmetic).
#[inline]
fn sin_octant(x: f32) -> f32 {
    const P: [f32; 3] = [-1.666_665_5e-1, 8.332_16e-3, -1.951_528_3e-4];
    let z = x * x;
    x + x * z * (P[0] + z * (P[1] + z * P[2]))
}

/// Square root, correctly rounded (IEEE 754 requires it of every implementation, so every target
/// gives the same bits): the platform C library's `sqrtf`.
///
/// LLVM knows `sqrtf` and emits the FPU's instruction inline (`vsqrt.f32` on the Cortex-M4F,
/// `sqrtss` on x86-64), calling the library only for a negative or NaN argument (to set `errno`);
/// the `libm` crate's `sqrtf` would run a software loop on the Cortex-M4F instead. Host builds get
/// `sqrtf` from the C library that `std` links; a flight image links the toolchain's `libm`
/// (Paparazzi's do).
#[inline]
pub fn sqrt(value: f32) -> f32 {
    platform::sqrtf(value)
}

#[allow(unsafe_code)]
mod platform {
    // SAFETY: `sqrtf` is the C standard library's, with this signature on every target; it reads
    // and writes no memory of ours (only `errno`, for a negative or NaN argument).
    unsafe extern "C" {
        pub safe fn sqrtf(value: f32) -> f32;
    }
}

/// `value` limited to `[low, high]`; a NaN `value` stays NaN (for the caller's finiteness check).
#[inline]
pub fn clamp(value: f32, low: f32, high: f32) -> f32 {
    if value < low {
        low
    } else if value > high {
        high
    } else {
        value
    }
}

/// `true` when every value is finite (neither NaN nor infinite).
#[inline]
pub fn all_finite(values: &[f32]) -> bool {
    // x * 0 is 0 for every finite x and NaN for NaN and the infinities: one multiply-add per value
    // and a single comparison, instead of a test and a branch per value.
    // The first product starts the sum (no add of a zero).
    match values.split_first() {
        Some((first, rest)) => {
            rest.iter()
                .fold(first * 0.0, |sum, value| sum + value * 0.0)
                == 0.0
        }
        None => true,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_keeps_the_interval() {
        assert_eq!(wrap_pi(0.0), 0.0);
        assert_eq!(wrap_pi(PI), PI, "pi stays pi");
        assert_eq!(wrap_pi(-PI), PI, "-pi becomes pi");
        assert!((wrap_pi(1.5 * PI) - (-0.5 * PI)).abs() < 1e-6);
        assert!((wrap_pi(-1.5 * PI) - 0.5 * PI).abs() < 1e-6);
    }

    #[test]
    fn wrap_handles_far_angles() {
        for &angle in &[
            7.0 * PI + 0.25,
            -9.0 * PI - 0.25,
            1.0e6,
            -1.0e6,
            3.0e38,
            -3.0e38,
        ] {
            let wrapped = wrap_pi(angle);
            assert!(
                wrapped > -PI && wrapped <= PI,
                "wrap_pi({angle}) = {wrapped}"
            );
        }
        let tau = core::f64::consts::TAU;
        for &(angle, turns) in &[
            (7.0 * PI + 0.25, 4.0),
            (-9.0 * PI - 0.25, -5.0),
            (1000.0f32, 159.0),
            (-123_456.7f32, -19_649.0),
        ] {
            let expected = f64::from(angle) - turns * tau;
            let wrapped = f64::from(wrap_pi(angle));
            // Within an ulp of the angle itself (which is all an f32 angle of 1000 rad holds).
            let error = (wrapped - expected).abs();
            let ulp = f64::from(angle.abs()) * f64::from(f32::EPSILON);
            assert!(
                error <= 1e-6 + ulp,
                "wrap_pi({angle}) = {wrapped}, expected {expected}"
            );
        }
        assert_eq!(wrap_pi(3.0e38), 0.0, "no phase left beyond 2^24 rad");
    }

    #[test]
    fn wrap_passes_non_finite_through() {
        assert!(wrap_pi(f32::NAN).is_nan());
        assert!(!wrap_pi(f32::INFINITY).is_finite());
    }

    #[test]
    fn checked_div_refuses_tiny_denominators() {
        assert_eq!(checked_div(1.0, 2.0), Some(0.5));
        assert_eq!(checked_div(1.0, 0.0), None);
        assert_eq!(checked_div(1.0, EPSILON * 0.5), None);
        assert_eq!(checked_div(1.0, -EPSILON * 0.5), None);
    }

    #[test]
    fn abs_cos_matches_f64_within_a_half_turn() {
        let mut worst = 0.0f64;
        for i in -31_415..=31_415 {
            let x = i as f32 * 1.0e-4;
            worst = worst.max((f64::from(abs_cos(x)) - f64::from(x).cos().abs()).abs());
        }
        assert!(worst < 2.5e-7, "largest error on [-pi, pi]: {worst:e}");
        // Beyond a half-turn the angle is wrapped first, within an ulp of the angle itself.
        for i in -1_000..=1_000 {
            let x = i as f32 * 0.1;
            let error = (f64::from(abs_cos(x)) - f64::from(x).cos().abs()).abs();
            let bound = 2.5e-7 + f64::from(x.abs() * f32::EPSILON);
            assert!(
                error < bound,
                "abs_cos({x}) off by {error:e}, bound {bound:e}"
            );
        }
        assert_eq!(abs_cos(0.0), 1.0, "exactly 1 level");
        assert!(abs_cos(FRAC_PI_2) >= 0.0 && abs_cos(FRAC_PI_2) < 1e-7);
        assert!((abs_cos(PI) - 1.0).abs() < 1e-7 && (abs_cos(-PI) - 1.0).abs() < 1e-7);
        assert!(abs_cos(f32::NAN).is_nan());
        assert!(abs_cos(f32::INFINITY).is_nan());
    }

    #[test]
    fn sin_cos_matches_f64_everywhere() {
        let mut worst = 0.0f64;
        for i in -31_415..=31_415 {
            let x = i as f32 * 1.0e-4;
            let (s, c) = sin_cos(x);
            let x64 = f64::from(x);
            worst = worst
                .max((f64::from(s) - x64.sin()).abs())
                .max((f64::from(c) - x64.cos()).abs());
        }
        assert!(worst < 1.0e-7, "largest error on [-pi, pi]: {worst:e}");
        // Small angles keep their sine's relative accuracy (an ellipse turned by a hair stays turned).
        for x in [1.0e-30f32, 1.0e-8, 3.0e-4, -2.0e-3] {
            let (s, c) = sin_cos(x);
            let rel = (f64::from(s) - f64::from(x).sin()).abs() / f64::from(x).sin().abs();
            let cos_error = (f64::from(c) - f64::from(x).cos()).abs();
            assert!(
                rel < 2.0e-7 && cos_error < 6.0e-8,
                "sin_cos({x}) = ({s}, {c})"
            );
        }
        // Beyond a half-turn the angle is wrapped first, within an ulp of the angle itself.
        for i in -1_000..=1_000 {
            let x = i as f32 * 0.37;
            let (s, c) = sin_cos(x);
            let bound = 2.0e-7 + f64::from(x.abs() * f32::EPSILON);
            let x64 = f64::from(x);
            assert!(
                (f64::from(s) - x64.sin()).abs() < bound
                    && (f64::from(c) - x64.cos()).abs() < bound,
                "sin_cos({x}) = ({s}, {c}), bound {bound:e}"
            );
        }
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        let (s, c) = sin_cos(f32::NAN);
        assert!(s.is_nan() && c.is_nan());
        let (s, c) = sin_cos(f32::INFINITY);
        assert!(s.is_nan() && c.is_nan());
    }

    #[test]
    fn sin_cos_above_a_quarter_turn_is_its_own_octant_to_the_bit() {
        // Between pi/2 and 3 pi/4 the argument is shared with the octant below (negated); the
        // octant's own fold, from pi/2 upwards, must give the same bits.
        let (first, last) = (FRAC_PI_2.to_bits() + 1, (3.0 * FRAC_PI_4).to_bits());
        for bits in (first..=last).step_by(13).chain([last]) {
            let a = f32::from_bits(bits);
            let t = (a - FRAC_PI_2) - FRAC_PI_2_LO;
            let own = (cos_octant(t), -sin_octant(t));
            for x in [a, -a] {
                let (s, c) = sin_cos(x);
                assert_eq!(
                    (s.to_bits(), c.to_bits()),
                    (own.0.copysign(x).to_bits(), own.1.to_bits()),
                    "sin_cos({x})"
                );
            }
        }
    }

    #[test]
    fn sqrt_is_correctly_rounded() {
        for &x in &[0.0f32, 1.0, 2.0, 1.0e-30, 3.0e38, 12_345.678] {
            let expected = (f64::from(x)).sqrt() as f32;
            assert_eq!(sqrt(x), expected, "sqrt({x})");
        }
    }

    #[test]
    fn atan2_matches_f64_all_round() {
        let mut worst = 0.0f64;
        for i in 0..20_000 {
            let a = -PI + TAU * (i as f32 + 0.5) / 20_000.0;
            for &r in &[1.0e-5f32, 0.3, 1.0, 80.0, 1.0e5] {
                let (y, x) = (r * sin_cos(a).0, r * sin_cos(a).1);
                let exact = f64::from(y).atan2(f64::from(x));
                let got = f64::from(atan2(y, x));
                worst = worst.max((got - exact).abs());
            }
        }
        assert!(worst < 4.0e-7, "largest error {worst:e}");
        assert_eq!(atan2(0.0, -1.0), PI, "the negative x axis is +pi");
        assert_eq!(atan2(-0.0, -1.0), PI, "even from below");
        assert_eq!(atan2(-1.0, 0.0), -FRAC_PI_2);
        assert_eq!(atan2(1.0e-7, 1.0e-7), 0.0, "below the epsilon");
        assert!(atan2(f32::NAN, 1.0).is_nan());
    }

    #[test]
    fn atan2_with_positive_x_is_atan_and_turns_a_quarter_at_zero() {
        let mut worst = 0.0f64;
        for i in -40_000..=40_000 {
            let y = i as f32 * 2.5e-3;
            worst = worst.max((f64::from(atan2(y, 1.0)) - f64::from(y).atan()).abs());
        }
        for &y in &[1.0e6f32, -3.0e30, f32::MAX, 1.0e-30] {
            worst = worst.max((f64::from(atan2(y, 1.0)) - f64::from(y).atan()).abs());
        }
        assert!(worst < 4.0e-7, "largest error {worst:e}");
        assert_eq!(atan2(5.0, 0.0), FRAC_PI_2);
        assert_eq!(atan2(-5.0, 0.0), -FRAC_PI_2);
        assert_eq!(
            atan2(1.0e-5, 1.0),
            1.0e-5,
            "small angles are exact to the bit"
        );
    }

    #[test]
    fn atan2_right_matches_f64_on_the_right_half_plane() {
        let mut worst = 0.0f64;
        for i in 0..20_000 {
            let a = FRAC_PI_2 * (2.0 * (i as f32 + 0.5) / 20_000.0 - 1.0);
            for &r in &[1.0e-5f32, 0.3, 1.0, 80.0, 1.0e5, 1.0e6] {
                let (y, x) = (r * sin_cos(a).0, r * sin_cos(a).1.abs());
                let exact = f64::from(y).atan2(f64::from(x));
                worst = worst.max((f64::from(atan2_right(y, x)) - exact).abs());
            }
        }
        assert!(worst < 5.0e-7, "largest error {worst:e}");
        // Off the common path: as atan2.
        for (y, x) in [
            (1.0e30f32, 1.0),
            (-3.0e38, 9.8),
            (1.0e-7, 1.0e-7),
            (0.0, 0.0),
        ] {
            assert_eq!(atan2_right(y, x), atan2(y, x), "({y}, {x})");
        }
        assert_eq!(atan2_right(f32::NEG_INFINITY, 9.8), -FRAC_PI_2);
        assert!(atan2_right(f32::NAN, 1.0).is_nan() && atan2_right(1.0, f32::NAN).is_nan());
        assert_eq!(atan2_right(1.0e-5, 9.806), atan2(1.0e-5, 9.806));
    }

    #[test]
    fn all_finite_tests_every_value() {
        assert!(all_finite(&[]));
        assert!(all_finite(&[-0.0, 1.0, f32::MAX, -f32::MAX]));
        for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            for at in 0..3 {
                let mut values = [1.0f32, -2.0, 0.0];
                values[at] = bad;
                assert!(!all_finite(&values), "{bad} at {at}");
            }
        }
    }

    #[test]
    fn atan2_of_the_origin_is_zero() {
        assert_eq!(atan2(0.0, 0.0), 0.0);
        assert!((atan2(1.0, 0.0) - PI / 2.0).abs() < 1e-6);
    }
}
