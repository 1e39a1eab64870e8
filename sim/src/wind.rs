//! The one place the simulator meets the library's wind and latency API (issue 13): the wind-shaped
//! formation tick `State::step_wind`, the gated phase reception `State::receive_phase_gated`, the
//! on-board `WindEstimator` and the new `Config` fields. Everything else in the simulator calls these
//! functions, so a change of the library's names is a change here only.
//!
//! PLACEHOLDER until the API is on main: the wind-shaped tick falls back to `State::step`, the gated
//! reception to `State::receive_phase`, and the estimator is never ready.

use gvf_dcf::{Config, Error, State, TickInput, TickOutput, Tracked};

/// What the aircraft believes of the wind and its airspeed, for [`step_wind`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WindInput {
    /// Wind towards the east `[m/s]`.
    pub east_mps: f32,
    /// Wind towards the north `[m/s]`.
    pub north_mps: f32,
    /// Airspeed; 0 lets the library derive it as `|ground velocity - wind|` `[m/s]`.
    pub airspeed_mps: f32,
}

/// The configuration with the issue-13 fields: the wind ratio bound, the configured link latency and
/// the phase gate.
pub fn configure(
    config: Config,
    _wind_ratio_max: f32,
    _link_latency_ms: u32,
    _phase_gate_rad: f32,
) -> Config {
    config
}

/// The wind-shaped formation tick (circles only).
pub fn step_wind(
    state: &State,
    input: &TickInput,
    _wind: &WindInput,
) -> Result<Tracked<TickOutput>, Error> {
    state.step(input)
}

/// Stores a neighbour's phase through the gate; `speed_mps` is the speed the gate predicts with.
pub fn receive_phase_gated(
    state: &mut State,
    sender_id: u8,
    theta_rad: f32,
    now_ms: u32,
    _speed_mps: f32,
) -> Result<(), Error> {
    state.receive_phase(sender_id, theta_rad, now_ms)
}

/// An on-board wind estimate.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Estimate {
    /// Wind towards the east `[m/s]`.
    pub east_mps: f32,
    /// Wind towards the north `[m/s]`.
    pub north_mps: f32,
    /// Airspeed `[m/s]`.
    pub airspeed_mps: f32,
}

/// The on-board wind estimator, fed the ground velocity only.
#[derive(Clone, Debug)]
pub struct Estimator {
    _tau_s: f32,
}

impl Estimator {
    /// An estimator of time constant `tau_s`.
    pub fn new(tau_s: f32) -> Self {
        Estimator { _tau_s: tau_s }
    }

    /// One ground-velocity sample, `dt_s` after the previous one.
    pub fn update(&mut self, _vel_east_mps: f32, _vel_north_mps: f32, _dt_s: f32) {}

    /// The estimate, or `Err(Error::NotReady)` until enough headings were seen.
    pub fn estimate(&self) -> Result<Estimate, Error> {
        Err(Error::NotReady)
    }
}
