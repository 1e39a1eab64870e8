//! Shared code of the fuzz targets: a decoder from arbitrary bytes to sequences of C-ABI calls (with
//! the `arbitrary` crate), an encoder that mirrors it (for the seed corpus), and a harness that makes
//! each call through `gvf_dcf::ffi` exactly as C would and checks the documented contract after it:
//!
//! - every status is one of the documented `GVF_DCF_STATUS_*` values 0..=16;
//! - outputs are written only on OK (and DEGENERATE, with the safe command): on any other status every
//!   output buffer still holds what the caller left in it (sentinel bytes and the `struct_size` the
//!   input chose), and the state is byte for byte unchanged; a written output carries this version's
//!   `struct_size`;
//! - no output is NaN or infinite; the roll set point is within the roll limit; the radius command is
//!   inside `[r - pi k N, r + pi k N]` for the `N` registered neighbours;
//! - a refused `set_config` (or `init`) leaves the configuration unchanged;
//! - NULL and misaligned pointers give `GVF_DCF_STATUS_NULL_POINTER`, a wrong `struct_size` in a
//!   versioned input or output gives `GVF_DCF_STATUS_STRUCT_SIZE`, whichever `src/ffi.rs` checks
//!   first, and they change nothing;
//! - the `gvf_dcf_*_init` / `_default` functions write exactly `T::default()` (NULL_POINTER for NULL);
//! - valid, in-range inputs are accepted; invalid ones are refused (a shadow model of the neighbour
//!   table, the configuration, the shape flown and the clock says which): the confinement bound,
//!   the tick that may be called (`gvf_dcf_step` or `gvf_dcf_step_ellipse`, else
//!   `GVF_DCF_STATUS_SHAPE_MISMATCH`) and the phase follow the shape `gvf_dcf_set_ellipse` or
//!   `gvf_dcf_set_circle` set;
//! - the wind and the link (`src/ops/wind.rs`, `src/ops/link.rs`, `src/ops/estimator.rs`): the getters give what the setters set;
//!   `gvf_dcf_step_wind` without a wind is `gvf_dcf_step` bit for bit, and with one its phase is
//!   the polar angle bit for bit and its level-set error the circle's moved across the wind by
//!   `(|w| / v) S` (within the `f32` rounding); received phases are aged
//!   by the latency; the phase gate keeps out exactly the phases the model says (two in a row at
//!   most) and a phase kept out changes nothing but the gate's count; the wind estimator refuses
//!   exactly the invalid samples, is ready only after 20, and gives a finite wind slower than
//!   the airspeed, the true one on noise-free laps, that `gvf_dcf_set_wind` accepts.
//!
//! A violated check panics, which libFuzzer reports as a crash with the input that caused it.
#![allow(unsafe_code)]
// Checks are written `!(x <= limit)` on purpose: a NaN must fail them.
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::excessive_precision)]

/// Fails the contract check of `op` unless `cond` holds (a panic, which libFuzzer reports as a
/// crash with the input that caused it).
macro_rules! ensure {
    ($op:expr, $cond:expr, $($fmt:tt)+) => {
        if !$cond {
            $crate::harness::fail($op, format_args!($($fmt)+));
        }
    };
}

mod abi;
mod args;
mod encode;
mod harness;
mod op;
mod ops;
pub mod seeds;
#[cfg(test)]
mod tests;

use std::mem::size_of;

use gvf_dcf::{State, WindEstimator};

pub use args::{
    Axis, Buf, ConfigIn, Dir, Dt, EllipseIn, F, Gate, GvfParamsIn, Id, Kind, LapIn, Latency, Ptr,
    Ratio, SPECIAL_ASPECTS, SPECIAL_FLOATS, SPECIAL_U32, Size, TickArgs, Time, U, VehicleIn,
    WindIn,
};
pub use encode::Encoder;
pub use harness::{Harness, state_after};
pub use op::{OP_KINDS, Op, decode_ops, encode_ops};

/// pi as the library uses it (`f32`).
const PI: f32 = std::f32::consts::PI;
/// The sentinel byte written over every output before a call.
const SENTINEL: u8 = 0xA5;
/// Smallest circle the library flies `[m]` (the confinement condition is `r - pi k N >= 1 m`).
const MIN_AXIS_M: f32 = 1.0;

/// The `raw_state` target's input: byte 0 holds flags (bit 0: force the "initialised" magic; bit
/// 1: a wind estimator overwritten by hand follows the state), then the bytes of a
/// `gvf_dcf_state` (a corrupted or foreign state), then (with bit 1) those of a
/// `gvf_dcf_wind_estimator`, then the calls (at most `limit`).
pub fn run_raw_state(data: &[u8], limit: usize) {
    let Some((&flags, rest)) = data.split_first() else {
        return;
    };
    let (state, rest) = rest.split_at(rest.len().min(size_of::<State>()));
    let mut harness = Harness::with_raw_state(state, flags & 1 != 0);
    let ops = if flags & 2 != 0 {
        let (estimator, ops) = rest.split_at(rest.len().min(size_of::<WindEstimator>()));
        harness = harness.with_raw_estimator(estimator);
        ops
    } else {
        rest
    };
    harness.run_bytes(ops, limit);
}
