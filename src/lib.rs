//! # gvf_dcf
//!
//! The guidance-vector-field (GVF) circle and ellipse tracker and the distributed circular formation
//! (DCF) law of Garcia de Marina, Sun, Bronz and Hattenberger, "Circular formation control of fixed-wing
//! UAVs with constant speeds", for the Paparazzi autopilot.
//!
//! `no_std`, no heap, no globals, `f32` throughout, no panicking path. The safe Rust core is
//! [`level_set`] (the curves as implicit functions), [`gvf`] (the tracking law; it states the frames
//! and signs), [`curve`] (the families of closed curves a formation flies, and the confinement bound
//! on them), [`formation`] (the neighbour table and the formation law) and [`controller`] (the
//! per-tick entry point and the plain-data types it shares with C); [`wind_estimate`] fits the wind
//! and the airspeed to the ground velocity. [`ffi`] is the C ABI (`include/gvf_dcf.h`).
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod controller;
pub mod curve;
pub mod error;
pub mod ffi;
pub mod formation;
pub mod gvf;
pub mod level_set;
pub mod math;
pub mod track;
pub mod versioned;
pub mod wind_estimate;

pub use controller::{
    Config, EllipseParams, GvfOutput, GvfParams, State, TickInput, TickOutput, Tracked, Vehicle,
    Versioned, gvf_circle, gvf_ellipse,
};
pub use curve::{CircleFamily, ClosedCurve};
pub use error::Error;
pub use formation::{MAX_NEIGHBORS, NeighborInfo};
pub use wind_estimate::WindEstimator;

/// The flight build has no unwinding and no panic path; should one ever be reached, stop here.
#[cfg(not(feature = "std"))]
#[panic_handler]
fn panic(_info: &core::panic::PanicInfo) -> ! {
    loop {}
}
