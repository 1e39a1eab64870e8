//! Property tests: finite in-range inputs give OK and finite outputs, the roll set point within its
//! limit and the radius command inside `[r - pi k N, r + pi k N]`; any NaN or infinite input gives an
//! error status through the C ABI and leaves the outputs untouched.

use std::f32::consts::PI;

use gvf_dcf::ffi::{
    GVF_DCF_STATUS_NOT_FINITE, GVF_DCF_STATUS_OK, gvf_dcf_init, gvf_dcf_receive_phase,
    gvf_dcf_register_neighbor, gvf_dcf_step,
};
use gvf_dcf::{Config, MAX_NEIGHBORS, State, TickInput, TickOutput, Vehicle};
use proptest::prelude::*;

const MAX_POSITION_M: f32 = 100_000.0;
const MAX_SPEED_MPS: f32 = 1_000.0;
/// Largest pitch accepted (the Euler pitch range) [rad].
const MAX_PITCH_RAD: f32 = std::f32::consts::FRAC_PI_2;

/// A valid configuration together with a neighbour count it can hold.
fn config_and_count() -> impl Strategy<Value = (Config, usize)> {
    (1.0f32..10_000.0, 0usize..=MAX_NEIGHBORS, 0.0f32..=1.0).prop_flat_map(
        |(radius, count, k_share)| {
            // Any k that keeps r - pi k N >= 1 m (capped at the documented 1000).
            let k_max = if count == 0 {
                1000.0
            } else {
                ((radius - 1.0) / (PI * count as f32) * 0.999).min(1000.0)
            };
            (
                0.0f32..=100.0,
                0.0f32..=100.0,
                prop::bool::ANY,
                0.01f32..=1.5,
                0u32..=600_000,
                0u32..=1,
            )
                .prop_map(move |(ke, kn, clockwise, roll_max, timeout_ms, predict)| {
                    let config = Config {
                        radius_m: radius,
                        gain_k: k_share * k_max,
                        gain_ke: ke,
                        gain_kn: kn,
                        direction: if clockwise { 1 } else { -1 },
                        roll_max_rad: roll_max,
                        timeout_ms,
                        max_neighbors: MAX_NEIGHBORS as u32,
                        predict_phase: predict,
                        ..Config::default()
                    };
                    (config, count)
                })
        },
    )
}

/// Finite neighbour data: any desired angle and phase, any reception time.
fn neighbors() -> impl Strategy<Value = Vec<(f32, f32, u32)>> {
    prop::collection::vec(
        (-1.0e6f32..1.0e6, -1.0e30f32..1.0e30, any::<u32>()),
        MAX_NEIGHBORS,
    )
}

fn speed_component() -> impl Strategy<Value = f32> {
    prop_oneof![-MAX_SPEED_MPS..=-0.01f32, 0.01f32..=MAX_SPEED_MPS]
}

fn tick_input() -> impl Strategy<Value = TickInput> {
    (
        -MAX_POSITION_M..=MAX_POSITION_M,
        -MAX_POSITION_M..=MAX_POSITION_M,
        speed_component(),
        speed_component(),
        -MAX_PITCH_RAD..=MAX_PITCH_RAD,
        -MAX_POSITION_M..=MAX_POSITION_M,
        -MAX_POSITION_M..=MAX_POSITION_M,
        any::<u32>(),
    )
        .prop_map(|(x, y, vx, vy, pitch, cx, cy, now_ms)| TickInput {
            vehicle: Vehicle {
                position_east_m: x,
                position_north_m: y,
                velocity_east_mps: vx,
                velocity_north_mps: vy,
                pitch_rad: pitch,
            },
            center_east_m: cx,
            center_north_m: cy,
            now_ms,
            ..TickInput::default()
        })
}

fn build_state(config: &Config, count: usize, table: &[(f32, f32, u32)]) -> State {
    let mut state = State::new(1, config).expect("valid config");
    for (slot, &(sigma, theta, received_ms)) in table.iter().take(count).enumerate() {
        let id = 2 + slot as u8;
        state
            .register_neighbor(id, sigma)
            .expect("room and confinement");
        state
            .receive_phase(id, theta, received_ms)
            .expect("known neighbour");
    }
    state
}

fn all_finite(output: &TickOutput) -> bool {
    let g = &output.gvf;
    [
        g.roll_setpoint_rad,
        g.error,
        g.omega_rad_s,
        g.omega_d_rad_s,
        g.heading_error,
        g.n_norm,
        g.t_norm,
        output.radius_command_m,
        output.formation_u_m,
        output.theta_rad,
    ]
    .iter()
    .chain(output.neighbor_error_rad.iter())
    .all(|value| value.is_finite())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn finite_in_range_inputs_give_bounded_finite_commands(
        (config, count) in config_and_count(),
        table in neighbors(),
        input in tick_input(),
    ) {
        let state = build_state(&config, count, &table);
        let offset = (input.vehicle.position_east_m - input.center_east_m)
            .hypot(input.vehicle.position_north_m - input.center_north_m);
        let tick = state.step(&input);
        prop_assert!(tick.is_ok(), "refused: {:?}", tick);
        let tick = tick.unwrap();
        if offset > 0.01 {
            prop_assert!(tick.degenerate.is_none(), "degenerate {:?} at {} m from the centre", tick.degenerate, offset);
        }
        let out = tick.output;
        prop_assert!(all_finite(&out), "non-finite output {:?}", out);
        prop_assert!(out.gvf.roll_setpoint_rad.abs() <= config.roll_max_rad,
            "roll {} beyond the limit {}", out.gvf.roll_setpoint_rad, config.roll_max_rad);
        let margin = PI * config.gain_k * count as f32;
        prop_assert!(out.radius_command_m >= config.radius_m - margin && out.radius_command_m <= config.radius_m + margin,
            "radius command {} outside [{}, {}]", out.radius_command_m, config.radius_m - margin, config.radius_m + margin);
        prop_assert!(out.radius_command_m >= 1.0, "radius command {} below 1 m", out.radius_command_m);
        for error in out.neighbor_error_rad {
            prop_assert!(error > -PI && error <= PI, "error {} outside (-pi, pi]", error);
        }
    }

    #[test]
    fn any_non_finite_input_is_refused_and_writes_nothing(
        (config, count) in config_and_count(),
        table in neighbors(),
        input in tick_input(),
        field in 0usize..7,
        bad in prop_oneof![Just(f32::NAN), Just(f32::INFINITY), Just(f32::NEG_INFINITY)],
    ) {
        let mut state = std::mem::MaybeUninit::<State>::uninit();
        // SAFETY: valid pointers to local values for the duration of each call.
        unsafe {
            prop_assert_eq!(gvf_dcf_init(state.as_mut_ptr(), 1, &config), GVF_DCF_STATUS_OK);
            for (slot, &(sigma, theta, received_ms)) in table.iter().take(count).enumerate() {
                let id = 2 + slot as u8;
                prop_assert_eq!(gvf_dcf_register_neighbor(state.as_mut_ptr(), id, sigma), GVF_DCF_STATUS_OK);
                prop_assert_eq!(gvf_dcf_receive_phase(state.as_mut_ptr(), id, theta, received_ms), GVF_DCF_STATUS_OK);
                prop_assert_eq!(gvf_dcf_receive_phase(state.as_mut_ptr(), id, bad, received_ms), GVF_DCF_STATUS_NOT_FINITE);
                prop_assert_eq!(gvf_dcf_register_neighbor(state.as_mut_ptr(), id, bad), GVF_DCF_STATUS_NOT_FINITE);
            }
        }
        let mut input = input;
        match field {
            0 => input.vehicle.position_east_m = bad,
            1 => input.vehicle.position_north_m = bad,
            2 => input.vehicle.velocity_east_mps = bad,
            3 => input.vehicle.velocity_north_mps = bad,
            4 => input.vehicle.pitch_rad = bad,
            5 => input.center_east_m = bad,
            _ => input.center_north_m = bad,
        }
        let sentinel = TickOutput { radius_command_m: -12345.0, ..TickOutput::default() };
        let mut output = sentinel;
        // SAFETY: valid pointers to local values; the state was initialised above.
        let status = unsafe { gvf_dcf_step(state.as_ptr(), &input, &mut output) };
        prop_assert_eq!(status, GVF_DCF_STATUS_NOT_FINITE);
        prop_assert_eq!(output, sentinel, "outputs changed on a refused call");
    }

    #[test]
    fn non_finite_configs_are_refused(
        (config, _count) in config_and_count(),
        field in 0usize..5,
        bad in prop_oneof![Just(f32::NAN), Just(f32::INFINITY), Just(f32::NEG_INFINITY)],
    ) {
        let mut config = config;
        match field {
            0 => config.radius_m = bad,
            1 => config.gain_k = bad,
            2 => config.gain_ke = bad,
            3 => config.gain_kn = bad,
            _ => config.roll_max_rad = bad,
        }
        prop_assert_eq!(State::new(1, &config), Err(gvf_dcf::Error::NotFinite));
    }
}
