//! Criterion benchmark of the per-tick call `gvf_dcf_step` through the C ABI, with 0, 1, 2, 4 and 8
//! fresh neighbours (r = 80 m, k = 2, as the firmware benchmark).
use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use gvf_dcf::ffi::{
    GVF_DCF_STATUS_OK, gvf_dcf_config_default, gvf_dcf_init, gvf_dcf_receive_phase,
    gvf_dcf_register_neighbor, gvf_dcf_step,
};
use gvf_dcf::{Config, State, TickInput, TickOutput, Vehicle};

const NOW_MS: u32 = 123_456;

fn state_with(neighbors: u8) -> State {
    let mut config = std::mem::MaybeUninit::<Config>::uninit();
    let mut state = std::mem::MaybeUninit::<State>::uninit();
    // SAFETY: valid pointers to local values.
    unsafe {
        assert_eq!(
            gvf_dcf_config_default(config.as_mut_ptr()),
            GVF_DCF_STATUS_OK
        );
        let mut config = config.assume_init();
        config.gain_k = 2.0;
        config.max_neighbors = 8;
        assert_eq!(
            gvf_dcf_init(state.as_mut_ptr(), 1, &config),
            GVF_DCF_STATUS_OK
        );
        for j in 0..neighbors {
            let id = 2 + j;
            let sigma = 0.3 * (f32::from(j) - 3.0);
            assert_eq!(
                gvf_dcf_register_neighbor(state.as_mut_ptr(), id, sigma),
                GVF_DCF_STATUS_OK
            );
            let theta = -2.9 + 0.7 * f32::from(j);
            let sent = NOW_MS - 100 - 37 * u32::from(j);
            assert_eq!(
                gvf_dcf_receive_phase(state.as_mut_ptr(), id, theta, sent),
                GVF_DCF_STATUS_OK
            );
        }
        state.assume_init()
    }
}

fn input() -> TickInput {
    TickInput {
        vehicle: Vehicle {
            position_east_m: 97.0,
            position_north_m: -7.0,
            velocity_east_mps: 0.5,
            velocity_north_mps: -13.0,
            pitch_rad: 0.05,
        },
        center_east_m: 12.0,
        center_north_m: -7.0,
        now_ms: NOW_MS,
        ..TickInput::default()
    }
}

fn bench_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("gvf_dcf_step");
    for neighbors in [0u8, 1, 2, 4, 8] {
        let state = state_with(neighbors);
        let input = input();
        let mut output = TickOutput::default();
        group.bench_with_input(
            BenchmarkId::from_parameter(neighbors),
            &neighbors,
            |b, _| {
                b.iter(|| {
                    // SAFETY: valid pointers to live local values.
                    let status = unsafe {
                        gvf_dcf_step(black_box(&state), black_box(&input), black_box(&mut output))
                    };
                    black_box(status)
                })
            },
        );
    }
    group.finish();
}

criterion_group!(benches, bench_step);
criterion_main!(benches);
