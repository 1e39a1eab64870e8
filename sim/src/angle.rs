//! Angles: wrapping into one turn.

/// Wraps an angle into `(-pi, pi]`.
#[inline]
pub fn wrap_pi(a: f64) -> f64 {
    use core::f64::consts::{PI, TAU};
    let mut a = a % TAU;
    if a > PI {
        a -= TAU;
    } else if a <= -PI {
        a += TAU;
    }
    a
}
