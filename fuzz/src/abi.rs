//! The library's items the harness needs that its root does not re-export (one place to follow a
//! rename of the library's modules); the C ABI itself is `gvf_dcf::ffi`, the types its root
//! re-exports.

pub(crate) use gvf_dcf::controller::{MAX_LATENCY_MS, Wind};
/// The state's layout, for the tests that overwrite parts of it by hand.
#[cfg(test)]
pub(crate) use gvf_dcf::curve::{ELLIPSE_TABLE_LEN, WindCircleFamily};
pub(crate) use gvf_dcf::curve::{
    MAX_ASPECT, MAX_WIND_RATIO, MIN_ASPECT, SHAPE_CIRCLE, SHAPE_ELLIPSE,
};
pub(crate) use gvf_dcf::formation::{GATE_MAX_REJECTS, Neighbor};
pub(crate) use gvf_dcf::math::{EPSILON, atan2};
pub(crate) use gvf_dcf::wind_estimate::{WIND_MAX_DT_S, WIND_MAX_TAU_S, WIND_MIN_TAU_S};
