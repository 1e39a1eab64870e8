//! The checks and helpers the calls share: the sentinel outputs, the pointer and `struct_size`
//! refusals, the documented ranges, and the tolerances against the library's `f32` arithmetic.

use crate::abi::{MAX_ASPECT, MIN_ASPECT};
use crate::args::{Buf, Ptr};
use crate::op::Op;
use crate::{MIN_AXIS_M, PI, SENTINEL};
use gvf_dcf::ffi::{
    GVF_DCF_STATUS_DEGENERATE, GVF_DCF_STATUS_INVALID_CONFIG, GVF_DCF_STATUS_NOT_FINITE,
    GVF_DCF_STATUS_NULL_POINTER, GVF_DCF_STATUS_OK, GVF_DCF_STATUS_PHASE_GATED,
    GVF_DCF_STATUS_STRUCT_SIZE,
};
use gvf_dcf::{Config, GvfOutput, GvfParams, MAX_NEIGHBORS, State, Versioned};
use std::mem::{MaybeUninit, size_of};

/// The bytes of a plain-data value (every type of the C ABI is `#[repr(C)]` without implicit padding:
/// the header's `_Static_assert`s on the sizes and tests/c/api_test.c say so).
pub(crate) fn bytes_of<T>(value: &T) -> &[u8] {
    // SAFETY: T is one of the ABI's plain-data types, all of whose bytes are initialised.
    unsafe { std::slice::from_raw_parts((value as *const T).cast::<u8>(), size_of::<T>()) }
}

/// A value of a plain-data type with every byte set to the sentinel.
pub(crate) fn sentinel<T>() -> T {
    let mut v = MaybeUninit::<T>::uninit();
    // SAFETY: every bit pattern is a valid value of the ABI's plain-data types (u8/u32/i32/f32 fields).
    unsafe {
        v.as_mut_ptr().write_bytes(SENTINEL, 1);
        v.assume_init()
    }
}

pub(crate) fn is_sentinel<T>(value: &T) -> bool {
    bytes_of(value).iter().all(|&b| b == SENTINEL)
}

/// Stores `size` in the `struct_size` of a versioned struct.
pub(crate) fn set_struct_size<T: Versioned>(value: &mut T, size: u32) {
    // SAFETY: every `Versioned` struct is `#[repr(C)]` with `struct_size: u32` as its first field.
    unsafe { (value as *mut T).cast::<u32>().write(size) }
}

/// The `struct_size` a caller stores for `buf` (this version's size when it is not a valid pointer:
/// then the library cannot read it).
pub(crate) fn stored_size<T: Versioned>(buf: Buf) -> u32 {
    match buf {
        Buf::Valid(size) => size.value(T::STRUCT_SIZE),
        Buf::Null | Buf::Misaligned => T::STRUCT_SIZE,
    }
}

/// `false` when `buf` points to a struct whose `struct_size` the library must refuse.
pub(crate) fn size_ok<T: Versioned>(buf: Buf) -> bool {
    stored_size::<T>(buf) == T::STRUCT_SIZE
}

/// An output struct as the caller passes it: sentinel bytes, but the `struct_size` `buf` says (the
/// right one unless the input chose otherwise). A refusal must leave it exactly so.
pub(crate) fn out_value<T: Versioned>(buf: Buf) -> T {
    let mut value: T = sentinel();
    set_struct_size(&mut value, stored_size::<T>(buf));
    value
}

/// One of the checks a call makes before any work, in the order `src/ffi.rs` makes them.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Check {
    /// A pointer: NULL or misaligned gives `GVF_DCF_STATUS_NULL_POINTER`.
    Ptr(Ptr),
    /// A `struct_size` (read only once its pointer passed): wrong gives
    /// `GVF_DCF_STATUS_STRUCT_SIZE`.
    Size(bool),
    /// A versioned struct's pointer, then at once its `struct_size` (`Ptr`, then `Size`).
    Versioned(Ptr, bool),
}

impl Check {
    /// The pointer of `buf`, then the `struct_size` it stores for a `T`.
    pub(crate) fn versioned<T: Versioned>(buf: Buf) -> Check {
        Check::Versioned(buf.ptr(), size_ok::<T>(buf))
    }
}

/// The status of the first of `checks` that fails, if one does.
pub(crate) fn refusal(checks: &[Check]) -> Option<i32> {
    checks.iter().find_map(|&check| match check {
        Check::Ptr(Ptr::Valid) | Check::Size(true) | Check::Versioned(Ptr::Valid, true) => None,
        Check::Ptr(_) | Check::Versioned(Ptr::Null | Ptr::Misaligned, _) => {
            Some(GVF_DCF_STATUS_NULL_POINTER)
        }
        Check::Size(false) | Check::Versioned(Ptr::Valid, false) => {
            Some(GVF_DCF_STATUS_STRUCT_SIZE)
        }
    })
}

pub(crate) const DOCUMENTED: std::ops::RangeInclusive<i32> =
    GVF_DCF_STATUS_OK..=GVF_DCF_STATUS_PHASE_GATED;

/// The statuses one call may return, and its name (for the message).
#[derive(Clone, Copy)]
pub(crate) struct Statuses(pub(crate) &'static str, pub(crate) &'static [i32]);

impl Statuses {
    /// The call gave one of them.
    pub(crate) fn check(self, op: &Op, st: i32) {
        let Statuses(name, statuses) = self;
        ensure!(op, statuses.contains(&st), "{name} gave {st}");
    }
}

/// On any status but OK the outputs are as the caller left them (`untouched`: each still holds
/// its sentinel bytes).
pub(crate) fn check_unwritten(op: &Op, st: i32, untouched: bool) {
    if st != GVF_DCF_STATUS_OK {
        ensure!(op, untouched, "output written on {st}");
    }
}

pub(crate) fn written(status: i32) -> bool {
    status == GVF_DCF_STATUS_OK || status == GVF_DCF_STATUS_DEGENERATE
}

pub(crate) fn in_range(x: f32, lo: f32, hi: f32) -> bool {
    x >= lo && x <= hi
}

/// The configuration's fields are finite and inside the ranges the header documents.
pub(crate) fn config_valid(c: &Config) -> bool {
    in_range(c.radius_m, 1.0, 10_000.0)
        && in_range(c.gain_k, 0.0, 1000.0)
        && in_range(c.gain_ke, 0.0, 100.0)
        && in_range(c.gain_kn, 0.0, 100.0)
        && (c.direction == 1 || c.direction == -1)
        && c.roll_max_rad > 0.0
        && c.roll_max_rad <= 1.5
        && c.timeout_ms <= 600_000
        && c.max_neighbors <= MAX_NEIGHBORS as u32
        && c.predict_phase <= 1
}

/// The status that refuses an invalid configuration (`init`, `set_config`): NOT_FINITE for a
/// non-finite field, else INVALID_CONFIG.
pub(crate) fn config_refusal(c: &Config) -> i32 {
    let finite = [c.radius_m, c.gain_k, c.gain_ke, c.gain_kn, c.roll_max_rad]
        .iter()
        .all(|x| x.is_finite());
    if finite {
        GVF_DCF_STATUS_INVALID_CONFIG
    } else {
        GVF_DCF_STATUS_NOT_FINITE
    }
}

pub(crate) fn config_bits(c: &Config) -> [u32; 9] {
    [
        c.radius_m.to_bits(),
        c.gain_k.to_bits(),
        c.gain_ke.to_bits(),
        c.gain_kn.to_bits(),
        c.direction as u32,
        c.roll_max_rad.to_bits(),
        c.timeout_ms,
        c.max_neighbors,
        c.predict_phase,
    ]
}

/// `r - pi k n` computed in `f64` (the library computes it in `f32`; the checks allow for that).
pub(crate) fn inner_radius(c: &Config, n: usize) -> f64 {
    f64::from(c.radius_m) - std::f64::consts::PI * f64::from(c.gain_k) * n as f64
}

/// Margin for comparisons with the library's `f32` arithmetic on values of magnitude `scale`.
pub(crate) fn tol(scale: f64) -> f64 {
    1e-5 * scale.abs().max(1.0)
}

/// `value >= 1 m` clearly (`Some(true)`), clearly not (`Some(false)`), or too close to call
/// against `f32` rounding at the magnitude `scale` (`None`).
pub(crate) fn at_least_min_axis(value: f64, scale: f64) -> Option<bool> {
    let t = tol(scale);
    if value >= f64::from(MIN_AXIS_M) + t {
        Some(true)
    } else if value < f64::from(MIN_AXIS_M) - t {
        Some(false)
    } else {
        None
    }
}

/// The confinement condition `inner(r - pi k n) >= 1 m` for `n` neighbours on a shape whose
/// inner radius is `inner_factor` times the size (a circle: 1; an ellipse: `min(1, b/a)`):
/// clearly holds, clearly not, or too close to call (`None`).
pub(crate) fn confinement(inner_factor: f64, c: &Config, n: usize) -> Option<bool> {
    if n == 0 {
        // Not checked without neighbours (the nominal member's own test is `nominal_flyable`).
        return Some(true);
    }
    at_least_min_axis(inner_factor * inner_radius(c, n), f64::from(c.radius_m))
}

/// The nominal member of size `size_m` is flyable, `inner(size) >= 1 m` (the check of
/// `set_config`, `set_circle` and `set_ellipse` before the confinement). Exact when the inner radius
/// is the size itself (a circle, or an ellipse with `b >= a`: the library multiplies by 1).
pub(crate) fn nominal_flyable(inner_factor: f64, size_m: f32) -> Option<bool> {
    if inner_factor >= 1.0 {
        Some(size_m >= MIN_AXIS_M)
    } else {
        at_least_min_axis(inner_factor * f64::from(size_m), f64::from(size_m))
    }
}

/// `b / a` within `[GVF_DCF_MIN_ASPECT, GVF_DCF_MAX_ASPECT]` clearly, clearly not, or too close to
/// call (the library divides in `f32`).
pub(crate) fn aspect_ok(aspect: f64) -> Option<bool> {
    let (lo, hi, t) = (f64::from(MIN_ASPECT), f64::from(MAX_ASPECT), 1e-6);
    if aspect >= lo * (1.0 + t) && aspect <= hi * (1.0 - t) {
        Some(true)
    } else if aspect < lo * (1.0 - t) || aspect > hi * (1.0 + t) {
        Some(false)
    } else {
        None
    }
}

/// The statuses a call may return whose checks, in the order the library makes them, each pass
/// (`Some(true)`), fail (`Some(false)`: its status, and nothing after it) or are too close to call
/// (`None`: its status, or whatever comes after it); OK when every one passes.
pub(crate) fn outcomes(checks: &[(Option<bool>, i32)]) -> Vec<i32> {
    let mut statuses = Vec::new();
    for &(holds, status) in checks {
        match holds {
            Some(true) => {}
            Some(false) => {
                statuses.push(status);
                return statuses;
            }
            None => statuses.push(status),
        }
    }
    statuses.push(GVF_DCF_STATUS_OK);
    statuses
}

pub(crate) fn gvf_params_valid(p: &GvfParams) -> bool {
    in_range(p.gain_ke, 0.0, 100.0)
        && in_range(p.gain_kn, 0.0, 100.0)
        && (p.direction == 1 || p.direction == -1)
        && p.roll_max_rad > 0.0
        && p.roll_max_rad <= 1.5
}

pub(crate) fn center_valid(x: f32, y: f32) -> bool {
    x.is_finite() && y.is_finite() && x.abs() <= 100_000.0 && y.abs() <= 100_000.0
}

pub(crate) fn angle_ok(x: f32) -> bool {
    // The documented range is (-pi, pi]; -pi itself is the same angle and is accepted here.
    x.is_finite() && (-PI..=PI).contains(&x)
}

/// Checks a tracker output: finite, the roll within its limit, the safe command when degenerate.
pub(crate) fn check_gvf_output(op: &Op, status: i32, out: &GvfOutput, roll_max: f32) {
    let fields = [
        out.roll_setpoint_rad,
        out.error,
        out.omega_rad_s,
        out.omega_d_rad_s,
        out.heading_error,
        out.n_norm,
        out.t_norm,
    ];
    ensure!(
        op,
        fields.iter().all(|x| x.is_finite()),
        "non-finite output {out:?}"
    );
    ensure!(
        op,
        out.roll_setpoint_rad.abs() <= roll_max,
        "roll {} beyond its limit {roll_max}",
        out.roll_setpoint_rad
    );
    ensure!(
        op,
        out.n_norm >= 0.0 && out.t_norm >= 0.0,
        "negative norms {out:?}"
    );
    if status == GVF_DCF_STATUS_DEGENERATE {
        ensure!(
            op,
            out.roll_setpoint_rad == 0.0 && out.omega_rad_s == 0.0,
            "the safe command is wings level: {out:?}"
        );
    }
}

/// A versioned output after a call: on a refusal exactly as the caller left it (`start`); when
/// written, its `struct_size` is this version's (the library writes no other).
pub(crate) fn check_out<T: Versioned>(op: &Op, status: i32, out: &T, start: &T) {
    if written(status) {
        ensure!(
            op,
            out.struct_size() == T::STRUCT_SIZE,
            "output written with struct_size {}, not {}",
            out.struct_size(),
            T::STRUCT_SIZE
        );
    } else {
        ensure!(
            op,
            bytes_of(out) == bytes_of(start),
            "output written on {status}"
        );
    }
}

/// The smallest angle between two angles `[rad]`.
pub(crate) fn angle_between(a: f64, b: f64) -> f64 {
    use std::f64::consts::TAU;
    let d = (a - b).rem_euclid(TAU);
    d.min(TAU - d)
}

/// `true` when the library accepts `x` for a quantity limited to `limit` in magnitude.
pub(crate) fn within(x: f32, limit: f32) -> bool {
    x.is_finite() && x.abs() <= limit
}

/// An all-zero `gvf_dcf_state` (a C static before `gvf_dcf_init`).
pub(crate) fn zeroed_state() -> State {
    // SAFETY: all-zero bytes are a valid (uninitialised) gvf_dcf_state.
    unsafe { std::mem::zeroed() }
}
