//! The one place the simulator meets the library's wind and latency API: the wind-aware
//! formation tick `State::step_wind_into` on the wind of `State::set_wind`, the state's wind bound
//! and link settings (`State::set_wind_bound`, `State::set_link`), the gated phase reception
//! `State::receive_phase_gated`, the on-board `WindEstimator`, and the moved circles
//! `curve::WindCircleFamily` the true errors of a wind-aware run are measured on. Everything else in
//! the simulator calls these functions, so a change of the library's names is a change here only.

use gvf_dcf::controller::Wind;
use gvf_dcf::curve::{ClosedCurve, WindCircleFamily};
use gvf_dcf::{Error, State, TickInput, TickOutput};
use nalgebra::Vector2;

pub use gvf_dcf::controller::MAX_LATENCY_MS;
pub use gvf_dcf::curve::MAX_WIND_RATIO;

/// What the aircraft believes of the wind and its airspeed, for [`set_wind`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WindInput {
    /// Wind towards the east `[m/s]`.
    pub east_mps: f32,
    /// Wind towards the north `[m/s]`.
    pub north_mps: f32,
    /// Airspeed; 0 lets the library derive it as `|ground velocity - wind|` `[m/s]`.
    pub airspeed_mps: f32,
}

/// Sets the state's wind bound (`|w| / v`, 0 = off) and link handling (the configured latency, the
/// phase gate; 0 = off).
pub fn configure(
    state: &mut State,
    wind_ratio_max: f32,
    link_latency_ms: u32,
    phase_gate_rad: f32,
) -> Result<(), Error> {
    state.set_wind_bound(wind_ratio_max)?;
    state.set_link(link_latency_ms, phase_gate_rad)
}

/// Gives the state the wind its wind-aware tick accounts for, until the next call (the glue: once a
/// second).
pub fn set_wind(state: &mut State, wind: &WindInput) -> Result<(), Error> {
    state.set_wind(&Wind {
        east_mps: wind.east_mps,
        north_mps: wind.north_mps,
        airspeed_mps: wind.airspeed_mps,
        ..Wind::default()
    })
}

/// The wind-aware formation tick (circles only) on the wind last given by [`set_wind`], writing
/// `output` on success; returns whether the output is the degenerate case's safe command.
pub fn step_wind_into(
    state: &State,
    input: &TickInput,
    output: &mut TickOutput,
) -> Result<bool, Error> {
    state
        .step_wind_into(input, output)
        .map(|degenerate| degenerate.is_some())
}

/// Stores a neighbour's phase through the gate; `speed_mps` is the speed the gate predicts with.
pub fn receive_phase_gated(
    state: &mut State,
    sender_id: u8,
    theta_rad: f32,
    now_ms: u32,
    speed_mps: f32,
) -> Result<(), Error> {
    state.receive_phase_gated(sender_id, theta_rad, now_ms, speed_mps)
}

/// The phase the wind-aware tick gives the point at `offset_m` (east, north) from the centre in the
/// wind `wind_mps` (towards east, north) at `airspeed_mps`, travelling in the direction `s` (`+1`
/// clockwise): `WindCircleFamily`'s phase, the polar angle (its circles move across the wind, its
/// phase does not) `[rad]`.
pub fn moved_circle_phase_rad(
    offset_m: [f64; 2],
    wind_mps: [f64; 2],
    airspeed_mps: f64,
    s: f64,
) -> f64 {
    let offset = Vector2::new(offset_m[0] as f32, offset_m[1] as f32);
    let wind = Vector2::new(wind_mps[0] as f32, wind_mps[1] as f32);
    match WindCircleFamily::new(wind, airspeed_mps as f32, s as f32) {
        Some(family) => f64::from(family.phase_rad(offset)),
        None => offset_m[1].atan2(offset_m[0]),
    }
}

/// An on-board wind estimate.
pub type Estimate = gvf_dcf::wind_estimate::WindEstimate;

/// The library's on-board wind estimator, fed the ground velocity only: `new(tau_s)`,
/// `update(vel_east, vel_north, dt_s)`, `estimate()` (`Err(Error::NotReady)` until enough headings
/// were seen).
pub type Estimator = gvf_dcf::WindEstimator;

/// The estimator's time constants the library accepts `[s]`.
pub const ESTIMATOR_TAU_S: (f32, f32) = (
    gvf_dcf::wind_estimate::WIND_MIN_TAU_S,
    gvf_dcf::wind_estimate::WIND_MAX_TAU_S,
);
