//! The seeds of the wind, the link and the wind estimate.

use super::{
    B, TAU, V, get_neighbor, init, on_circle, on_ellipse, receive, register, set_circle,
    set_config, set_ellipse, step, step_ellipse, tick, vehicle, with,
};
use crate::abi::Wind;
use crate::args::{
    Axis, Buf, ConfigIn, Dir, Dt, F, Gate, Id, Kind, LapIn, Latency, Ptr, Ratio, Size, TickArgs,
    Time, U, VehicleIn, WindIn,
};
use crate::op::Op;

fn wind_in(east: f32, north: f32, airspeed: f32) -> WindIn {
    WindIn {
        east: F(east),
        north: F(north),
        airspeed: F(airspeed),
    }
}

fn set_wind(east: f32, north: f32, airspeed: f32) -> Op {
    Op::SetWind {
        state: V,
        wind: wind_in(east, north, airspeed),
        wind_ptr: B,
    }
}

fn set_wind_with(state: Ptr, wind_ptr: Buf) -> Op {
    Op::SetWind {
        state,
        wind: wind_in(5.0, -1.0, 13.0),
        wind_ptr,
    }
}

const GET_WIND: Op = Op::GetWind {
    state: V,
    out: B,
    active_out: V,
};

const GET_WIND_BOUND: Op = Op::GetWindBound { state: V, out: V };

fn wind_center(radius_m: f32) -> Op {
    wind_center_with(V, radius_m, V, V)
}

fn wind_center_with(state: Ptr, radius_m: f32, east_out: Ptr, north_out: Ptr) -> Op {
    Op::GetWindCenter {
        state,
        radius: F(radius_m),
        east_out,
        north_out,
    }
}

const GET_LINK: Op = Op::GetLink {
    state: V,
    latency_out: V,
    gate_out: V,
};

fn set_wind_bound(ratio: f32) -> Op {
    Op::SetWindBound {
        state: V,
        ratio: Ratio(F(ratio)),
    }
}

fn step_wind(v: VehicleIn, time: Time) -> Op {
    Op::StepWind(tick(v, time))
}

fn step_wind_with(state: Ptr, input_ptr: Buf, out: Buf) -> Op {
    Op::StepWind(TickArgs {
        state,
        input_ptr,
        out,
        ..tick(on_circle(0.5, 80.0), Time::Advance(50))
    })
}

fn set_link(latency: u32, gate: f32) -> Op {
    Op::SetLink {
        state: V,
        latency: Latency::Value(U(latency)),
        gate: Gate(F(gate)),
    }
}

fn receive_gated(id: u8, theta: f32, time: Time, speed: f32) -> Op {
    Op::ReceiveGated {
        state: V,
        id: Id::Small(id),
        theta: F(theta),
        time,
        speed: F(speed),
    }
}

/// The phase an aircraft 13 m/s along the 80 m circle, clockwise, reaches `dt_ms` after `theta`.
fn ahead(theta: f32, dt_ms: u32) -> f32 {
    theta - 13.0 / 80.0 * dt_ms as f32 / 1000.0
}

/// The formation in wind (`gvf_dcf_set_wind`, `gvf_dcf_step_wind`), as aircraft 1 of three: no
/// wind yet and a bound of 0 (the wind tick is then the plain one), 5 m/s at 13 m/s with a bound
/// of 0.5, ticks with phases (one neighbour's through the gate), a gale scaled down to the
/// largest bound (0.8) with ticks all around the circle, calm air and an airspeed below 1 m/s
/// (off), the other direction, the bound back to 0, the ellipse (the wind tick refused) and back,
/// and `init` forgetting the wind.
pub fn wind_flight() -> Vec<Op> {
    let mut ops = vec![
        Op::InitStruct {
            kind: Kind::Wind,
            out: V,
        },
        init(1, ConfigIn::default_config()),
        register(2, TAU / 3.0),
        register(3, -TAU / 3.0),
        GET_WIND,
        GET_WIND_BOUND,
        wind_center(80.0),
        set_wind(5.0, -1.0, 13.0),
        GET_WIND,
        wind_center(80.0),
        step_wind(on_circle(0.3, 80.0), Time::Advance(50)),
        set_wind_bound(0.5),
        GET_WIND,
        GET_WIND_BOUND,
        set_link(0, 0.5),
    ];
    let mut theta: f32 = 0.3;
    for tick in 0..30u32 {
        if tick % 10 != 3 {
            ops.push(receive_gated(2, theta + 2.2, Time::Same, 13.0));
        }
        if tick % 10 != 7 {
            ops.push(receive(3, theta - 2.0, Time::Same));
        }
        ops.push(step_wind(
            on_circle(theta, 80.0 + tick as f32),
            Time::Advance(50),
        ));
        theta = ahead(theta, 50);
    }
    ops.extend([
        step(on_circle(theta, 80.0), Time::Same),
        set_wind_bound(0.8),
        set_wind(20.0, -3.0, 13.0),
        GET_WIND,
        wind_center(80.0),
        wind_center(-1.0e-40),
        wind_center(f32::MAX),
    ]);
    for i in 0..12 {
        let at = i as f32 * TAU / 12.0 - 3.0;
        ops.push(step_wind(on_circle(at, 80.0), Time::Advance(50)));
    }
    ops.extend([
        set_wind(0.0, 0.0, 13.0),
        GET_WIND,
        wind_center(80.0),
        step_wind(on_circle(0.1, 80.0), Time::Advance(50)),
        set_wind(5.0, 0.0, 0.5),
        step_wind(on_circle(0.2, 80.0), Time::Advance(50)),
        set_wind(-4.0, 7.0, 15.0),
        set_config(with(|c| c.direction = Dir(-1))),
        GET_WIND,
        wind_center(85.0),
        step_wind(on_circle(-1.0, 85.0), Time::Advance(50)),
        set_wind_bound(0.0),
        GET_WIND,
        step_wind(on_circle(-1.1, 85.0), Time::Advance(50)),
        set_wind_bound(0.38),
        set_ellipse(160.0, Axis::Abs(F(80.0)), 0.3),
        step_wind(on_ellipse(0.2, 160.0, 80.0, 0.3), Time::Advance(50)),
        GET_WIND,
        set_circle(80.0),
        step_wind(on_circle(1.0, 80.0), Time::Advance(50)),
        init(1, ConfigIn::default_config()),
        GET_WIND,
        GET_WIND_BOUND,
        GET_LINK,
        step_wind(on_circle(1.0, 80.0), Time::Advance(50)),
    ]);
    ops
}

/// The wind calls refused: on an uninitialised state (NOT_INITIALIZED before the wind's size),
/// bad pointers and sizes in the order `src/ffi.rs` checks them, non-finite and out-of-range
/// winds, airspeeds and bounds (the limits and one ulp past them), the wind tick's refusals, and
/// the names of the new statuses.
pub fn wind_refusals() -> Vec<Op> {
    let zero = Buf::Valid(Size::Zero);
    let mut ops = vec![
        set_wind(5.0, 0.0, 13.0),
        set_wind_with(V, zero),
        GET_WIND,
        GET_WIND_BOUND,
        set_wind_bound(0.5),
        GET_LINK,
        set_link(0, 0.1),
        step_wind(on_circle(0.0, 80.0), Time::Same),
        receive_gated(2, 0.0, Time::Same, 13.0),
        wind_center(f32::NAN),
        init(1, ConfigIn::default_config()),
        // Both outputs, then the state, then the radius.
        wind_center_with(V, 80.0, Ptr::Null, V),
        wind_center_with(Ptr::Null, f32::NAN, V, Ptr::Misaligned),
        wind_center_with(Ptr::Misaligned, 80.0, V, V),
        wind_center(f32::NAN),
        wind_center(f32::NEG_INFINITY),
        set_wind_with(Ptr::Null, B),
        set_wind_with(V, Buf::Null),
        set_wind_with(V, Buf::Misaligned),
        set_wind_with(Ptr::Misaligned, zero),
        set_wind_with(V, zero),
        set_wind_with(V, Buf::Valid(Size::Minus4)),
        set_wind_with(V, Buf::Valid(Size::Plus4)),
        set_wind_with(V, Buf::Valid(Size::Raw(std::mem::size_of::<Wind>() as u32))),
        set_wind(f32::NAN, 0.0, 13.0),
        set_wind(0.0, f32::INFINITY, 13.0),
        set_wind(0.0, 0.0, f32::NAN),
        // NaN before the range.
        set_wind(1000.0001, f32::NAN, 13.0),
        set_wind(1000.0001, 0.0, 13.0),
        set_wind(0.0, -1000.0001, 13.0),
        set_wind(0.0, 0.0, -1.0),
        set_wind(0.0, 0.0, 1000.0001),
        set_wind(1000.0, -1000.0, 1000.0),
        set_wind(0.0, 0.0, -0.0),
        set_wind(3.0, 4.0, 0.99999994),
        set_wind(3.0, 4.0, 1.0),
        Op::GetWind {
            state: V,
            out: Buf::Null,
            active_out: V,
        },
        Op::GetWind {
            state: V,
            out: Buf::Misaligned,
            active_out: Ptr::Null,
        },
        Op::GetWind {
            state: Ptr::Null,
            out: zero,
            active_out: V,
        },
        Op::GetWind {
            state: Ptr::Null,
            out: B,
            active_out: Ptr::Misaligned,
        },
        Op::GetWind {
            state: Ptr::Misaligned,
            out: B,
            active_out: V,
        },
        set_wind_bound(f32::NAN),
        set_wind_bound(f32::NEG_INFINITY),
        set_wind_bound(-1.0e-45),
        set_wind_bound(0.8f32.next_up()),
        set_wind_bound(1.0),
        set_wind_bound(0.8),
        GET_WIND,
        set_wind_bound(-0.0),
        GET_WIND,
        set_wind_bound(1.0e-45),
        GET_WIND,
        Op::SetWindBound {
            state: Ptr::Null,
            ratio: Ratio(F(0.5)),
        },
        Op::GetWindBound {
            state: V,
            out: Ptr::Null,
        },
        Op::GetWindBound {
            state: Ptr::Misaligned,
            out: V,
        },
        set_wind_bound(0.5),
        set_wind(5.0, -1.0, 13.0),
        // The wind tick's pointers (all three), then both sizes, then the state.
        step_wind_with(V, Buf::Null, B),
        step_wind_with(Ptr::Null, B, Buf::Misaligned),
        step_wind_with(V, zero, B),
        step_wind_with(V, B, Buf::Valid(Size::Plus4)),
        step_wind(vehicle(0.0, 0.0, 10.0, 0.0), Time::Same),
        step_wind(vehicle(40.0, 0.0, 0.0, 0.0), Time::Same),
        step_wind(vehicle(100_000.01, 0.0, 10.0, 0.0), Time::Same),
        step_wind(vehicle(10.0, f32::NAN, 10.0, 0.0), Time::Same),
        Op::StepWind(TickArgs {
            cx: F(f32::INFINITY),
            ..tick(on_circle(0.5, 80.0), Time::Same)
        }),
        step_wind(on_circle(0.5, 80.0), Time::Advance(50)),
    ];
    for status in [14, 15, 16, 17] {
        ops.push(Op::StatusName { status: U(status) });
    }
    ops
}

/// The late radio (`gvf_dcf_set_link`, `gvf_dcf_receive_phase_gated`): the latency up to the
/// timeout and `GVF_DCF_MAX_LATENCY_MS` and one past, the gate up to pi, `set_config` refusing a
/// timeout below the latency, phases aged by the latency, then the gate: a consistent phase
/// taken, a jump kept out twice and taken the third time, the gate off at speed 0 or NaN, a
/// first phase, a stale record, unknown and non-finite senders, a reordered message, the clock's
/// wrap, the gate on an ellipse and with prediction off.
pub fn link_gate() -> Vec<Op> {
    let mut ops = vec![
        init(1, with(|c| c.timeout = U(1500))),
        register(2, 2.0),
        register(3, -2.0),
        GET_LINK,
        set_link(200, 0.3),
        GET_LINK,
        Op::SetLink {
            state: V,
            latency: Latency::Timeout,
            gate: Gate(F(0.3)),
        },
        Op::SetLink {
            state: V,
            latency: Latency::TimeoutPlus1,
            gate: Gate(F(0.3)),
        },
        set_config(with(|c| c.timeout = U(1000))),
        set_link(200, f32::NAN),
        set_link(200, std::f32::consts::PI.next_up()),
        set_link(200, -1.0e-45),
        set_link(200, std::f32::consts::PI),
        set_config(with(|c| c.timeout = U(1000))),
        set_config(with(|c| c.timeout = U(600_000))),
        set_link(10_001, 0.3),
        set_link(10_000, 0.3),
        Op::SetLink {
            state: Ptr::Null,
            latency: Latency::Value(U(0)),
            gate: Gate(F(0.3)),
        },
        Op::GetLink {
            state: V,
            latency_out: Ptr::Null,
            gate_out: V,
        },
        Op::GetLink {
            state: V,
            latency_out: V,
            gate_out: Ptr::Misaligned,
        },
        Op::GetLink {
            state: Ptr::Misaligned,
            latency_out: V,
            gate_out: V,
        },
        set_config(with(|c| c.timeout = U(1500))),
        set_link(200, 0.3),
        // Aged by the latency: 200 ms old on arrival.
        receive(2, 0.5, Time::Advance(1000)),
        get_neighbor(0, Time::Same),
        step(on_circle(0.5 - 2.2, 80.0), Time::Same),
    ];
    let mut theta = 0.5;
    // 50 ms later, where the prediction puts it: taken.
    theta = ahead(theta, 50);
    ops.push(receive_gated(2, theta, Time::Advance(50), 13.0));
    ops.extend([
        // A jump of 2 rad: kept out twice, taken the third time.
        receive_gated(2, theta + 2.0, Time::Advance(50), 13.0),
        get_neighbor(0, Time::Same),
        receive_gated(2, theta + 2.0, Time::Advance(50), 13.0),
        receive_gated(2, theta + 2.0, Time::Advance(50), 13.0),
        get_neighbor(0, Time::Same),
        // Back on the prediction of the new record; a jump at speed 0 and NaN is not gated.
        receive_gated(2, theta + 2.0, Time::Advance(50), 13.0),
        receive_gated(2, -1.0, Time::Advance(50), 0.0),
        receive_gated(2, 1.0, Time::Advance(50), f32::NAN),
        receive_gated(2, -2.0, Time::Advance(50), f32::INFINITY),
        // A first phase, then a jump on it; then the record stale (older than the timeout).
        receive_gated(3, 0.0, Time::Same, 13.0),
        receive_gated(3, 3.0, Time::Advance(10), 13.0),
        receive_gated(3, 3.0, Time::Advance(2000), 13.0),
        // A late, reordered message (its time before the record's).
        receive_gated(3, -2.5, Time::Back(400), 13.0),
        receive_gated(3, 3.0, Time::Same, -13.0),
        receive_gated(9, 0.0, Time::Same, 13.0),
        receive_gated(0, 0.0, Time::Same, 13.0),
        receive_gated(2, f32::NAN, Time::Same, 13.0),
        receive_gated(2, 1.0e30, Time::Same, 13.0),
        Op::ReceiveGated {
            state: Ptr::Null,
            id: Id::Small(2),
            theta: F(0.0),
            time: Time::Same,
            speed: F(13.0),
        },
        // Across the clock's wrap.
        receive(2, 1.0, Time::NearWrap(100)),
        receive_gated(2, ahead(1.0, 300), Time::Advance(300), 13.0),
        receive_gated(2, -2.0, Time::Advance(100), 13.0),
        get_neighbor(0, Time::Same),
        step(on_circle(0.0, 80.0), Time::Same),
        // The gate off: a jump is taken.
        set_link(200, 0.0),
        receive_gated(2, 2.5, Time::Advance(50), 13.0),
        set_link(200, 0.3),
        receive(2, 0.0, Time::Advance(50)),
        // On the 160 m by 80 m ellipse the phase advances at 13 m/s over its perimeter.
        set_ellipse(160.0, Axis::Abs(F(80.0)), 0.3),
        receive_gated(2, -0.03, Time::Advance(1000), 13.0),
        receive_gated(2, 2.0, Time::Advance(50), 13.0),
        step_ellipse(on_ellipse(0.2, 160.0, 80.0, 0.3), Time::Same),
        set_circle(80.0),
        // Prediction off: no gate.
        set_config(with(|c| {
            c.timeout = U(1500);
            c.predict = U(0);
        })),
        receive_gated(2, 2.0, Time::Advance(50), 13.0),
        GET_LINK,
    ]);
    ops
}

fn lap(east: f32, north: f32, airspeed: f32, turn: f32, count: u8) -> Op {
    Op::EstimatorLap(LapIn {
        wind: wind_in(east, north, airspeed),
        dt: Dt(F(0.05)),
        heading: F(0.3),
        turn: F(turn),
        count,
    })
}

fn estimator_update(east: f32, north: f32, dt: f32) -> Op {
    Op::EstimatorUpdate {
        estimator: V,
        east: F(east),
        north: F(north),
        dt: Dt(F(dt)),
    }
}

const ESTIMATE: Op = Op::EstimatorGet {
    estimator: V,
    out: B,
};

fn estimator_init(tau: f32) -> Op {
    Op::EstimatorInit {
        out: V,
        tau: F(tau),
    }
}

/// The wind estimate (`gvf_dcf_wind_estimator_*`): the zeroed estimator (a C static), its
/// refusals (pointers, the output's size, non-finite and out-of-range samples and time steps),
/// `init`'s time constants (the limits and one ulp past), then laps of 13 m/s in 5 m/s of wind:
/// not ready for part of a lap, then the wind and the airspeed; a lap of another wind, a lap at
/// ground speeds beyond 1000 m/s (refused samples), a wind as fast as the airspeed, and the
/// shortest time constant.
pub fn wind_estimator() -> Vec<Op> {
    let step = TAU / 200.0;
    vec![
        ESTIMATE,
        estimator_update(13.0, 0.0, 0.05),
        ESTIMATE,
        Op::EstimatorGet {
            estimator: Ptr::Null,
            out: B,
        },
        Op::EstimatorGet {
            estimator: V,
            out: Buf::Valid(Size::Zero),
        },
        Op::EstimatorGet {
            estimator: Ptr::Misaligned,
            out: Buf::Misaligned,
        },
        Op::EstimatorUpdate {
            estimator: Ptr::Null,
            east: F(13.0),
            north: F(0.0),
            dt: Dt(F(0.05)),
        },
        estimator_update(f32::NAN, 0.0, 0.05),
        estimator_update(0.0, 1000.0001, 0.05),
        estimator_update(1000.0001, 0.0, f32::INFINITY),
        estimator_update(-1000.0, 1000.0, 10.0),
        estimator_update(0.0, 0.0, 10.000001),
        estimator_update(0.0, 0.0, 0.0),
        estimator_update(0.0, 0.0, -0.05),
        estimator_update(0.0, 0.0, 1.0e-45),
        estimator_init(f32::NAN),
        estimator_init(0.99999994),
        estimator_init(3600.0002),
        estimator_init(-60.0),
        Op::EstimatorInit {
            out: Ptr::Null,
            tau: F(60.0),
        },
        Op::EstimatorInit {
            out: Ptr::Misaligned,
            tau: F(60.0),
        },
        estimator_init(60.0),
        ESTIMATE,
        lap(5.0, -1.0, 13.0, step, 19),
        ESTIMATE,
        lap(5.0, -1.0, 13.0, step, 100),
        ESTIMATE,
        lap(5.0, -1.0, 13.0, step, 255),
        ESTIMATE,
        Op::InitStruct {
            kind: Kind::Wind,
            out: V,
        },
        lap(-3.0, 6.0, 14.0, step, 255),
        ESTIMATE,
        estimator_init(3600.0),
        lap(0.0, 0.0, 999.0, TAU / 50.0, 60),
        ESTIMATE,
        lap(300.0, 400.0, 900.0, TAU / 50.0, 60),
        ESTIMATE,
        estimator_init(1.0),
        lap(8.0, 0.0, 8.0, TAU / 40.0, 80),
        ESTIMATE,
        estimator_init(1.0),
        lap(1.0, 2.0, 13.0, TAU / 40.0, 200),
        ESTIMATE,
    ]
}
