//! The per-tick controller that the autopilot calls, and the plain-data types it shares with C.
//!
//! Every type here is `#[repr(C)]` plain data (the C header names them `gvf_dcf_*`). The state is owned
//! by the caller; nothing is global. Frames and signs are those of [`crate::gvf`] and
//! [`crate::formation`].

//! Split by job: `abi` holds the plain-data types and their validation, the plain orbits are
//! in `plain`, the state's storage and shape setters in `state`, the neighbour and link calls in
//! `neighbors`, the wind the wind tick accounts for in `wind`, and the tick entries in `tick`.

mod abi;
mod neighbors;
mod plain;
mod state;
mod tick;
mod wind;

pub use crate::versioned::{Versioned, check_size};
pub use abi::{
    Config, EllipseParams, GvfOutput, GvfParams, TickInput, TickOutput, Tracked, Vehicle, Wind,
};
pub(crate) use abi::{
    center_of, check_ellipse_args, in_range, refusal_of_three, to_margin, tracked_output,
};
pub use plain::{gvf_circle, gvf_circle_into, gvf_ellipse, gvf_ellipse_into};
pub use state::State;

/// Largest nominal radius accepted `[m]`.
pub const MAX_RADIUS_M: f32 = 10_000.0;
/// Largest formation gain `k` accepted `[m/rad]`.
pub const MAX_GAIN_K: f32 = 1_000.0;
/// Largest `ke` and `kn` accepted.
pub const MAX_GVF_GAIN: f32 = 100.0;
/// Largest roll limit accepted `[rad]` (about 86 degrees).
pub const MAX_ROLL_RAD: f32 = 1.5;
/// Largest phase timeout accepted `[ms]` (ten minutes: far below the `u32` clock's half range).
pub const MAX_TIMEOUT_MS: u32 = 600_000;
/// Largest magnitude of a position coordinate (aircraft or centre) accepted `[m]`.
pub const MAX_POSITION_M: f32 = 100_000.0;
/// Largest magnitude of a ground-velocity component accepted `[m/s]`.
pub const MAX_SPEED_MPS: f32 = 1_000.0;
/// Largest magnitude of the pitch accepted: a quarter-turn, the range of the Euler pitch angle that
/// Paparazzi's state interface gives (`stateGetNedToBodyEulers_f()->theta`) `[rad]`.
pub const MAX_PITCH_RAD: f32 = core::f32::consts::FRAC_PI_2;

/// Largest configured link latency accepted `[ms]`.
pub const MAX_LATENCY_MS: u32 = 10_000;

/// Marks an initialised [`State`] (`"GVFD"`).
const STATE_MAGIC: u32 = 0x4756_4644;

#[cfg(test)]
pub(crate) mod test_support {
    use super::*;

    pub(crate) fn flying_state() -> State {
        let mut state = State::new(1, &Config::default()).expect("valid");
        state.register_neighbor(2, 2.0).expect("room");
        state.receive_phase(2, 0.3, 1000).expect("known");
        state
    }

    pub(crate) fn tick_input() -> TickInput {
        TickInput {
            vehicle: Vehicle {
                position_east_m: 70.0,
                position_north_m: 30.0,
                velocity_east_mps: -4.0,
                velocity_north_mps: 12.0,
                pitch_rad: 0.02,
            },
            now_ms: 1200,
            ..TickInput::default()
        }
    }

    pub(crate) fn wind(east_mps: f32, north_mps: f32, airspeed_mps: f32) -> Wind {
        Wind {
            east_mps,
            north_mps,
            airspeed_mps,
            ..Wind::default()
        }
    }
}
