//! `libgvf_dcf.a`: the C ABI of [`gvf_dcf`] (its `ffi` module, declared in `include/gvf_dcf.h`) as a
//! static library for C programs such as the Paparazzi autopilot.
//!
//! This crate holds no code of its own. Every `gvf_dcf_*` function is a `#[unsafe(no_mangle)]
//! extern "C"` item of the core crate, which a staticlib exports whatever crate defines it; the `use`
//! below only makes the dependency explicit. `cargo build --release [--target T] [--features
//! use_std|not_std]` in this folder leaves the archive at `../target/[T/]release/libgvf_dcf.a`.
#![no_std]

pub use gvf_dcf::ffi;
