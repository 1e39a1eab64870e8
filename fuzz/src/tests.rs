//! The seeds, the committed corpus and the regressions against the harness, and the library
//! findings of the harness kept as tests.

use crate::abi::{ELLIPSE_TABLE_LEN, Wind, WindCircleFamily};
use crate::args::{
    Axis, Buf, ConfigIn, Dt, F, LapIn, Ptr, Ratio, TickArgs, Time, VehicleIn, WindIn,
};
use crate::harness::check::{bytes_of, zeroed_state};
use crate::harness::{Harness, state_after};
use crate::op::{OP_KINDS, Op, decode_ops, encode_ops};
use crate::ops::link::{GATED_FIELD, SLOT_SIZE, TABLE_OFFSET};
use crate::seeds::init;
use gvf_dcf::ffi::{
    GVF_DCF_STATUS_OK, GVF_DCF_STATUS_PHASE_GATED, gvf_dcf_init, gvf_dcf_receive_phase,
    gvf_dcf_receive_phase_gated, gvf_dcf_register_neighbor, gvf_dcf_set_link, gvf_dcf_set_wind,
    gvf_dcf_set_wind_bound, gvf_dcf_step, gvf_dcf_step_wind,
};
use gvf_dcf::{Config, State, TickInput, TickOutput, Vehicle, WindEstimator};
use std::mem::size_of;

#[test]
fn encoding_round_trips() {
    for (name, ops) in crate::seeds::all() {
        let bytes = encode_ops(&ops);
        assert_eq!(decode_ops(&bytes, usize::MAX), ops, "seed {name}");
    }
}

/// The call table is in tag order: every tag byte decodes (whatever bytes follow it) to the call
/// of that tag modulo `OP_KINDS`, whose encoding decodes back to the same call.
#[test]
fn every_tag_decodes_to_its_own_call() {
    for fill in [0x00, 0x5A, 0xFF] {
        for tag in 0..=u8::MAX {
            let mut bytes = vec![fill; 256];
            bytes[0] = tag;
            let ops = decode_ops(&bytes, 1);
            assert_eq!(ops.len(), 1, "tag {tag}");
            assert_eq!(ops[0].tag(), tag % OP_KINDS, "tag {tag}: {:?}", ops[0]);
            assert_eq!(decode_ops(&encode_ops(&ops), 1), ops, "tag {tag}");
        }
    }
}

/// The `raw_state` seeds as `examples/seeds.rs` writes them, through the target's own entry.
#[test]
fn raw_states_pass_the_harness() {
    for seed in crate::seeds::raw_states() {
        assert_eq!(seed.state.len(), size_of::<State>(), "seed {}", seed.name);
        let estimator = if seed.flags & 2 != 0 {
            size_of::<WindEstimator>()
        } else {
            0
        };
        assert_eq!(seed.estimator.len(), estimator, "seed {}", seed.name);
        crate::run_raw_state(&seed.bytes(), usize::MAX);
    }
}

/// The committed corpus is what `examples/seeds.rs` writes from `src/seeds.rs`, byte for byte
/// (so the seeds the tests check are the ones the fuzzers start from).
#[test]
fn committed_corpus_is_the_seeds() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus");
    for (name, ops) in crate::seeds::all() {
        let path = dir.join("api_sequence").join(format!("seed_{name}"));
        let file = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            file == encode_ops(&ops),
            "{} is not the seed",
            path.display()
        );
    }
    for seed in crate::seeds::raw_states() {
        let path = dir.join("raw_state").join(format!("seed_{}", seed.name));
        let file = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(file == seed.bytes(), "{} is not the seed", path.display());
    }
}

/// A corrupted state (with the magic) whose configuration's `struct_size` is wrong:
/// `get_config` must still write this version's size into `config_out`.
#[test]
fn get_config_on_a_corrupted_state_writes_the_right_size() {
    let mut h = Harness::with_raw_state(&[0xFF; size_of::<State>()], true);
    h.run(&Op::GetConfig {
        state: Ptr::Valid,
        out: Buf::OK,
    });
}

/// Every call of the decoder is made by some seed (the first byte of a call's encoding is its
/// tag).
#[test]
fn seeds_reach_every_call() {
    let mut seen = [false; OP_KINDS as usize];
    for (_, ops) in crate::seeds::all() {
        for op in &ops {
            seen[usize::from(encode_ops(std::slice::from_ref(op))[0])] = true;
        }
    }
    let missing: Vec<usize> = (0..seen.len()).filter(|&t| !seen[t]).collect();
    assert!(
        missing.is_empty(),
        "no seed makes the calls of tags {missing:?}"
    );
}

#[test]
fn seeds_pass_the_harness() {
    for (name, ops) in crate::seeds::all() {
        let mut h = Harness::new();
        for op in &ops {
            h.run(op);
        }
        eprintln!("seed {name}: {} calls", ops.len());
    }
}

/// The wind, link and estimator seeds reach the outcomes their checks are about: the gate
/// keeping a phase out, the estimate not ready and ready, the wind tick flying (with the wind
/// on and off) and refused, every refusal of the new calls.
#[test]
fn wind_seeds_reach_their_outcomes() {
    let mut seen = std::collections::BTreeSet::new();
    for (name, ops) in crate::seeds::all() {
        if ![
            "wind_flight",
            "wind_refusals",
            "link_gate",
            "wind_estimator",
        ]
        .contains(&name)
        {
            continue;
        }
        let mut h = Harness::new();
        for op in &ops {
            h.run(op);
        }
        seen.extend(h.seen.take());
    }
    eprintln!("{seen:?}");
    let expected: &[(&str, &[i32])] = &[
        ("SetWind", &[0, 1, 2, 3, 5, 13]),
        ("GetWind", &[0, 1, 5, 13]),
        ("SetWindBound", &[0, 1, 2, 4, 5]),
        ("GetWindBound", &[0, 1, 5]),
        ("GetWindCenter", &[0, 1, 2, 5]),
        ("StepWind", &[0, 1, 2, 3, 5, 11, 13, 14]),
        ("SetLink", &[0, 1, 2, 4, 5]),
        ("GetLink", &[0, 1, 5]),
        ("ReceiveGated", &[0, 1, 2, 5, 9, 16]),
        ("EstimatorInit", &[0, 1, 2, 4]),
        ("EstimatorUpdate", &[0, 1, 2, 3]),
        ("EstimatorGet", &[0, 1, 13, 15]),
        ("SetConfig", &[0, 4]),
    ];
    for &(call, statuses) in expected {
        for &status in statuses {
            assert!(
                seen.contains(&(call.to_string(), status)),
                "no seed makes {call} return {status}"
            );
        }
    }
}

// Library findings of the ellipse calls (fixed: the tracker tests flyability as the bounds do,
// the ellipse tick refuses a NaN phase, the shape setters check this version's config size),
// kept as regression tests: each failed on the check it violated.

fn tick_at(east: f32, north: f32) -> Op {
    Op::StepEllipse(TickArgs {
        state: Ptr::Valid,
        vehicle: VehicleIn {
            east: F(east),
            north: F(north),
            v_east: F(0.0),
            v_north: F(-13.0),
            pitch: F(0.0),
        },
        cx: F(0.0),
        cy: F(0.0),
        time: Time::Same,
        input_ptr: Buf::OK,
        out: Buf::OK,
    })
}

/// `set_ellipse(1.5000038, 1, 0)` is accepted (`a * fl(b/a) >= 1` in `f32`), but every tick on
/// it is refused with OUT_OF_RANGE: the tracker's `1/b^2 = (1/a^2)(a/b)^2` rounds above 1.
/// The same mismatch sits at the confinement bound (a = 12.232502, b = 0.11 a, k = 1, N = 1:
/// the bound holds, the member `a - pi k` is refused), reached by a command clamped to it.
#[test]
fn finding_accepted_ellipse_tick_refused() {
    let mut h = Harness::new();
    for op in [
        init(1, ConfigIn::default_config()),
        Op::SetEllipse {
            state: Ptr::Valid,
            a: F(f32::from_bits(0x3FC0_0020)),
            b: Axis::Abs(F(1.0)),
            alpha: F(0.0),
        },
        tick_at(50.0, 0.0),
    ] {
        h.run(&op);
    }
}

/// A state flying an ellipse whose arc-length table is overwritten with NaN: without fresh
/// neighbours `step_ellipse` returns OK with `theta_rad` NaN (the phase's NaN is refused only
/// when it reaches the radius command).
#[test]
fn finding_corrupted_ellipse_table_nan_phase() {
    let made = [
        init(1, ConfigIn::default_config()),
        Op::SetEllipse {
            state: Ptr::Valid,
            a: F(160.0),
            b: Axis::Abs(F(80.0)),
            alpha: F(0.3),
        },
    ];
    let mut bytes = state_after(&made);
    // The ellipse's phase table: the 4 x 32 floats before the wind's and the
    // link's fields (the bound, the wind, its flag and phase, the latency and the gate: all
    // zero here, as init left them).
    let tail = 4 + size_of::<Wind>() + 4 + size_of::<WindCircleFamily>() + 8;
    let n = bytes.len();
    let table = n - tail - 4 * ELLIPSE_TABLE_LEN * 4..n - tail;
    let circle = state_after(&made[..1]);
    assert_eq!(
        bytes[n - tail..],
        circle[n - tail..],
        "the tail is not init's"
    );
    assert!(
        bytes[table.clone()]
            .chunks(4)
            .zip(circle[table.clone()].chunks(4))
            .skip(1)
            .all(|(e, c)| e != c),
        "not the tables"
    );
    bytes[table].fill(0xFF);
    Harness::with_raw_state(&bytes, false).run(&tick_at(150.0, 10.0));
}

/// A state with the magic whose stored configuration's `struct_size` is not this version's
/// (every byte 0xFF): `set_circle` and `set_ellipse` return STRUCT_SIZE, which no argument of
/// theirs can carry (`State::set_shape` validates the stored configuration, `struct_size`
/// included; `get_config` was mended for the same case).
#[test]
fn finding_set_shape_struct_size_from_the_state() {
    Harness::with_raw_state(&[0xFF; size_of::<State>()], true).run(&Op::SetCircle {
        state: Ptr::Valid,
        radius: F(80.0),
    });
}

// Library findings of the wind calls (fixed), kept as regression tests: each failed on the
// check it violated.

/// A gale at the largest bound (`set_wind_bound(0.8)`, 20 m/s at 13 m/s) was scaled down to
/// the bound as a vector, whose ratio rounded to 0.80000001 > `GVF_DCF_MAX_WIND_RATIO`: the
/// wind was refused and turned off (`get_wind` said inactive, `gvf_dcf_step_wind` flew the
/// plain tick) instead of being accounted for at the bound. About one wind in two above the
/// bound did so at 0.8.
#[test]
fn finding_wind_at_the_largest_bound_turned_off() {
    let mut h = Harness::new();
    for op in [
        init(1, ConfigIn::default_config()),
        Op::SetWindBound {
            state: Ptr::Valid,
            ratio: Ratio(F(0.8)),
        },
        Op::SetWind {
            state: Ptr::Valid,
            wind: WindIn {
                east: F(20.0),
                north: F(-3.0),
                airspeed: F(13.0),
            },
            wind_ptr: Buf::OK,
        },
    ] {
        h.run(&op);
    }
}

/// Samples on the circle of a wind as fast as the airspeed (8 m/s at 8 m/s: the circle
/// through the origin; 192 samples, 19 laps of 10, with the shortest time constant):
/// `gvf_dcf_wind_estimator_get` returned OK with (7.9999995, 6.05e-8)
/// m/s of wind at 7.9999995 m/s of airspeed, `|w| >= v` (the test `|w|^2 < v^2` was made in
/// `f32` on the squares, before the square root that gives `v`).
#[test]
fn finding_estimate_wind_as_fast_as_the_airspeed() {
    let mut h = Harness::new();
    for op in [
        Op::EstimatorInit {
            out: Ptr::Valid,
            tau: F(1.0),
        },
        Op::EstimatorLap(LapIn {
            wind: WindIn {
                east: F(8.0),
                north: F(0.0),
                airspeed: F(8.0),
            },
            dt: Dt(F(0.05)),
            heading: F(0.3),
            turn: F(std::f32::consts::TAU / 10.0),
            count: 192,
        }),
        Op::EstimatorGet {
            estimator: Ptr::Valid,
            out: Buf::OK,
        },
    ] {
        h.run(&op);
    }
}

/// A corrupted state (every byte 0xFF, with the magic): `gvf_dcf_get_wind`,
/// `gvf_dcf_get_wind_bound` and `gvf_dcf_get_link` returned OK with NaN (and a latency of
/// 4294967295 ms) copied from the state; they now refuse a stored value their setter refuses
/// (OUT_OF_RANGE, as `gvf_dcf_get_neighbor` refuses a slot with non-finite angles).
#[test]
fn harness_finding_gate_with_a_wind_at_the_epsilon() {
    // The long api_sequence run (2.39 million executions) stopped on the harness itself: with
    // a wind at the epsilon the model could not say which rate the gate predicts at, and
    // expected a status anyway. The library was right; the model now accepts both outcomes.
    let data = include_bytes!("../regressions/api_sequence_gate_at_epsilon_wind");
    Harness::new().run_bytes(data, 512);
}

#[test]
fn finding_ellipse_tick_gave_an_infinite_radius_command() {
    // The raw_state run on fd8f489 (5.29 million executions): a state overwritten by hand
    // with a huge gain flying an ellipse made `gvf_dcf_step_ellipse` return OK with an
    // infinite radius command and formation term (the circle's tracker refused the infinite
    // member, the ellipse's did not). The ellipse's tracker now refuses it: OUT_OF_RANGE.
    crate::run_raw_state(
        include_bytes!("../regressions/raw_state_ellipse_infinite_radius"),
        512,
    );
}

#[test]
fn harness_findings_wind_center_with_a_subnormal_ratio() {
    // The runs on the new call stopped three times on the harness itself: with a bound of a
    // few 1e-45 the centre's move per metre, `w (k / |w|)`, is subnormal and rounds to a
    // few bits in f32 (to 0 in the first), and the model's tolerance had no room for that
    // rounding times `|w|` and the radius. The library was right (the centre moves by less
    // than 1e-30 m); the tolerance now has that room.
    crate::run_raw_state(
        include_bytes!("../regressions/raw_state_wind_center_subnormal_ratio"),
        512,
    );
    crate::run_raw_state(
        include_bytes!("../regressions/raw_state_wind_center_subnormal_ratio_2"),
        512,
    );
    Harness::new().run_bytes(
        include_bytes!("../regressions/api_sequence_wind_center_subnormal_ratio"),
        512,
    );
}

#[test]
fn harness_finding_confinement_of_a_shape_no_setter_writes() {
    // A raw state whose shape tag no setter writes: the confinement disc is refused with
    // SHAPE_MISMATCH (no call flies that shape), which the harness did not yet allow.
    crate::run_raw_state(
        include_bytes!("../regressions/raw_state_confinement_of_an_unknown_shape"),
        512,
    );
}

#[test]
fn harness_finding_gated_phase_on_a_wind_no_setter_writes() {
    // A raw state whose wind tag no setter writes: the gated phase's prediction reads the wind
    // and refuses it with OUT_OF_RANGE, as gvf_dcf_get_wind does; the harness did not allow it.
    crate::run_raw_state(
        include_bytes!("../regressions/raw_state_gated_phase_of_an_unknown_wind"),
        512,
    );
}

#[test]
fn harness_finding_get_shape_reports_a_shape_no_setter_writes() {
    // gvf_dcf_get_shape gives a stored shape back as it is, and no call flies one no setter
    // writes (its confinement disc is refused); the harness took it for an undocumented value.
    crate::run_raw_state(
        include_bytes!("../regressions/raw_state_get_shape_of_an_unknown_shape"),
        512,
    );
}

#[test]
fn finding_getters_pass_on_nan_from_a_corrupted_state() {
    let mut h = Harness::with_raw_state(&[0xFF; size_of::<State>()], true);
    for op in [
        Op::GetWind {
            state: Ptr::Valid,
            out: Buf::OK,
            active_out: Ptr::Valid,
        },
        Op::GetWindBound {
            state: Ptr::Valid,
            out: Ptr::Valid,
        },
        Op::GetLink {
            state: Ptr::Valid,
            latency_out: Ptr::Valid,
            gate_out: Ptr::Valid,
        },
    ] {
        h.run(&op);
    }
}

/// The layout constants of the gate's byte check: a neighbour registered in a fresh state
/// shows its id at the first slot's offset; a phase gated twice counts 2 at its gate field.
#[test]
fn table_layout_constants() {
    let mut state: State = zeroed_state();
    let config = Config::default();
    // SAFETY: valid pointers to live values.
    unsafe {
        assert_eq!(gvf_dcf_init(&mut state, 1, &config), GVF_DCF_STATUS_OK);
        assert_eq!(gvf_dcf_register_neighbor(&mut state, 0x37, 1.0), 0);
        assert_eq!(gvf_dcf_register_neighbor(&mut state, 0x38, 1.0), 0);
        assert_eq!(gvf_dcf_set_link(&mut state, 0, 0.1), 0);
        assert_eq!(gvf_dcf_receive_phase(&mut state, 0x38, 0.0, 1000), 0);
        for _ in 0..2 {
            assert_eq!(
                gvf_dcf_receive_phase_gated(&mut state, 0x38, 2.0, 1000, 13.0),
                GVF_DCF_STATUS_PHASE_GATED
            );
        }
    }
    let b = bytes_of(&state);
    assert_eq!(b[TABLE_OFFSET], 0x37);
    assert_eq!(b[TABLE_OFFSET + SLOT_SIZE], 0x38);
    assert_eq!(b[TABLE_OFFSET + SLOT_SIZE + 1], 1, "has_phase");
    assert_eq!(b[TABLE_OFFSET + SLOT_SIZE + GATED_FIELD], 2, "gated_in_row");
    assert_eq!(size_of::<WindEstimator>(), 40);
}

/// The wind tick around the 80 m circle at 13 m/s in 4.94 m/s of wind (k = 0.38): the phase
/// is the plain tick's polar angle, and the aircraft on the circle moved k r across the wind,
/// towards its fast side, has no level-set error (the check the fuzz model makes).
#[test]
fn wind_tick_is_polar_on_the_moved_circle() {
    let mut state = zeroed_state();
    let config = Config::default();
    let w = Wind {
        east_mps: 13.0 * 0.38,
        north_mps: 0.0,
        airspeed_mps: 13.0,
        ..Wind::default()
    };
    // SAFETY: valid pointers to live values.
    unsafe {
        assert_eq!(gvf_dcf_init(&mut state, 1, &config), GVF_DCF_STATUS_OK);
        assert_eq!(gvf_dcf_set_wind_bound(&mut state, 0.5), GVF_DCF_STATUS_OK);
        assert_eq!(gvf_dcf_set_wind(&mut state, &w), GVF_DCF_STATUS_OK);
    }
    // Clockwise (sigma = -1), wind east: the centre moves north by 0.38 x 80 m.
    let (ce, cn) = (0.0, 0.38 * 80.0);
    for i in 0..360 {
        let theta = f64::from(i).to_radians();
        let (sin, cos) = theta.sin_cos();
        let input = TickInput {
            vehicle: Vehicle {
                position_east_m: (ce + 80.0 * cos) as f32,
                position_north_m: (cn + 80.0 * sin) as f32,
                velocity_east_mps: (13.0 * sin) as f32,
                velocity_north_mps: (-13.0 * cos) as f32,
                pitch_rad: 0.0,
            },
            ..TickInput::default()
        };
        let (mut plain, mut windy) = (TickOutput::default(), TickOutput::default());
        // SAFETY: valid pointers to live values.
        unsafe {
            assert_eq!(gvf_dcf_step(&state, &input, &mut plain), GVF_DCF_STATUS_OK);
            assert_eq!(
                gvf_dcf_step_wind(&state, &input, &mut windy),
                GVF_DCF_STATUS_OK
            );
        }
        assert_eq!(windy.theta_rad.to_bits(), plain.theta_rad.to_bits());
        assert!(
            windy.gvf.error.abs() < 1e-5,
            "{i} deg: error {}",
            windy.gvf.error
        );
    }
}
