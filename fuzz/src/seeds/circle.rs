//! The seeds on circles: the paper's flight, non-finite arguments, the clock's wrap, the refusals
//! and the struct sizes.

use super::{
    B, TAU, V, circle, ellipse, get_neighbor, init, on_circle, receive, register, step, tick,
    vehicle, with,
};
use crate::args::{
    Buf, ConfigIn, Dir, EllipseIn, F, GvfParamsIn, Id, Kind, Ptr, Size, TickArgs, Time, U,
    VehicleIn,
};
use crate::op::Op;

/// The paper's flight, as aircraft 1 of three: r = 80 m, k = 10, neighbours 2 and 3 at +-120
/// degrees, 30 % of phases lost, ticks at 20 Hz, telemetry, standby orbits.
pub fn paper_flight() -> Vec<Op> {
    let mut ops = vec![
        Op::InitStruct {
            kind: Kind::Config,
            out: V,
        },
        init(1, ConfigIn::default_config()),
        register(2, TAU / 3.0),
        Op::RegTable {
            state: V,
            ac: Id::Own,
            nei: Id::Small(3),
            sigma: -1200,
        },
        Op::Count { state: V, out: V },
        Op::Confinement {
            config: ConfigIn::default_config(),
            config_ptr: B,
            neighbors: U(2),
            out: V,
        },
    ];
    let mut theta: f32 = 0.3;
    for tick in 0..24u32 {
        if tick % 10 != 3 {
            ops.push(receive(2, theta + 2.2, Time::Same));
        }
        if tick % 10 != 7 {
            ops.push(receive(3, theta - 2.0, Time::Same));
        }
        ops.push(step(
            on_circle(theta, 80.0 + tick as f32),
            Time::Advance(50),
        ));
        theta -= 13.0 / 80.0 * 0.05;
        if tick % 8 == 0 {
            ops.push(get_neighbor(tick % 3, Time::Same));
        }
    }
    ops.push(Op::GetConfig { state: V, out: B });
    ops.push(circle(
        GvfParamsIn::DEFAULT,
        10.0,
        -20.0,
        60.0,
        on_circle(1.0, 70.0),
    ));
    ops.push(ellipse(
        EllipseIn {
            cx: F(0.0),
            cy: F(0.0),
            a: F(120.0),
            b: F(60.0),
            alpha: F(0.5),
        },
        on_circle(2.0, 90.0),
    ));
    ops.push(Op::Velocity {
        speed: F(13.0),
        course: F(1.2),
        east_out: V,
        north_out: V,
    });
    ops
}

/// NaN, infinities and subnormals in every float argument.
pub fn non_finite() -> Vec<Op> {
    let nan = f32::NAN;
    vec![
        init(1, with(|c| c.radius = F(nan))),
        init(1, with(|c| c.roll = F(f32::INFINITY))),
        init(1, ConfigIn::default_config()),
        register(2, nan),
        register(2, 1.0e-45),
        receive(2, nan, Time::Advance(10)),
        receive(2, f32::NEG_INFINITY, Time::Same),
        receive(2, 1.0e30, Time::Same),
        step(vehicle(nan, 0.0, 10.0, 0.0), Time::Advance(10)),
        step(vehicle(50.0, 0.0, f32::INFINITY, 0.0), Time::Same),
        step(
            VehicleIn {
                pitch: F(nan),
                ..vehicle(50.0, 0.0, 0.0, 10.0)
            },
            Time::Same,
        ),
        step(
            VehicleIn {
                pitch: F(1.0e30),
                ..vehicle(50.0, 0.0, 0.0, 1.0e-45)
            },
            Time::Same,
        ),
        Op::Step(TickArgs {
            state: V,
            vehicle: vehicle(50.0, 0.0, 0.0, 10.0),
            cx: F(nan),
            cy: F(0.0),
            time: Time::Same,
            input_ptr: B,
            out: B,
        }),
        Op::SetConfig {
            state: V,
            config: with(|c| c.k = F(nan)),
            config_ptr: B,
        },
        Op::SetConfig {
            state: V,
            config: with(|c| c.ke = F(f32::INFINITY)),
            config_ptr: B,
        },
        circle(GvfParamsIn::DEFAULT, 0.0, 0.0, nan, on_circle(0.0, 50.0)),
        circle(
            GvfParamsIn {
                kn: F(nan),
                ..GvfParamsIn::DEFAULT
            },
            0.0,
            0.0,
            80.0,
            on_circle(0.0, 50.0),
        ),
        ellipse(
            EllipseIn {
                cx: F(0.0),
                cy: F(0.0),
                a: F(100.0),
                b: F(50.0),
                alpha: F(f32::INFINITY),
            },
            on_circle(0.0, 50.0),
        ),
        Op::Confinement {
            config: with(|c| c.k = F(nan)),
            config_ptr: B,
            neighbors: U(1),
            out: V,
        },
        Op::Velocity {
            speed: F(nan),
            course: F(0.0),
            east_out: V,
            north_out: V,
        },
        Op::Velocity {
            speed: F(f32::MAX),
            course: F(f32::MAX),
            east_out: V,
            north_out: V,
        },
        step(on_circle(0.5, 80.0), Time::Same),
    ]
}

/// The u32 millisecond clock wrapping mid-flight: phases received before the wrap and read after
/// it, a delayed (older) phase, and a timeout across the wrap.
pub fn clock_wrap() -> Vec<Op> {
    let mut ops = vec![
        init(1, with(|c| c.timeout = U(1500))),
        register(2, 2.0),
        register(3, -2.0),
        receive(2, 0.1, Time::NearWrap(400)),
        receive(3, -0.4, Time::Same),
    ];
    let mut theta: f32 = 2.0;
    for tick in 0..12 {
        ops.push(step(on_circle(theta, 80.0), Time::Advance(100)));
        if tick == 5 {
            ops.push(receive(2, 0.0, Time::Same));
            ops.push(receive(3, 0.2, Time::Back(3000)));
            ops.push(get_neighbor(0, Time::Same));
            ops.push(get_neighbor(1, Time::Same));
        }
        theta -= 0.03;
    }
    ops.push(step(on_circle(theta, 80.0), Time::Advance(2000)));
    ops.push(get_neighbor(1, Time::Advance(60_000)));
    ops.push(receive(2, 0.0, Time::Set(u32::MAX)));
    ops.push(step(on_circle(theta, 80.0), Time::Set(0)));
    ops
}

/// Every refusal: uninitialised state, bad pointers, ids, a full table, confinement, a refused
/// configuration change, another aircraft's DCF_REG_TABLE, the degenerate tick, status names.
pub fn refusals() -> Vec<Op> {
    let mut ops = vec![
        step(on_circle(0.0, 80.0), Time::Same),
        register(2, 0.0),
        Op::GetConfig { state: V, out: B },
        Op::Count { state: V, out: V },
        init(0, ConfigIn::default_config()),
        init(1, with(|c| c.direction = Dir(0))),
        init(1, with(|c| c.max_neighbors = U(9))),
        Op::Init {
            state: Ptr::Null,
            own: Id::Small(1),
            config: ConfigIn::default_config(),
            config_ptr: B,
        },
        Op::Init {
            state: V,
            own: Id::Small(1),
            config: ConfigIn::default_config(),
            config_ptr: Buf::Misaligned,
        },
        init(5, with(|c| c.k = F(1.0))),
        register(5, 0.0),
        register(0, 0.0),
        register(1, 0.5),
        register(2, 0.5),
        register(3, 0.5),
        register(4, 0.5),
        register(6, 0.5),
        register(7, 0.5),
        register(2, 1.0),
        Op::SetConfig {
            state: V,
            config: with(|c| {
                c.k = F(1.0);
                c.max_neighbors = U(2);
            }),
            config_ptr: B,
        },
        Op::SetConfig {
            state: V,
            config: ConfigIn::default_config(),
            config_ptr: B,
        },
        Op::SetConfig {
            state: V,
            config: with(|c| c.k = F(1.0)),
            config_ptr: B,
        },
        Op::SetConfig {
            state: Ptr::Misaligned,
            config: ConfigIn::default_config(),
            config_ptr: B,
        },
        Op::RegTable {
            state: V,
            ac: Id::Small(9),
            nei: Id::Small(2),
            sigma: 900,
        },
        Op::RegTable {
            state: V,
            ac: Id::Own,
            nei: Id::Small(0),
            sigma: 0,
        },
        Op::SetConfig {
            state: V,
            config: ConfigIn::default_config(),
            config_ptr: B,
        },
        register(2, 0.5),
        register(3, 0.5),
        register(4, 0.5),
        receive(9, 0.0, Time::Same),
        receive(0, 0.0, Time::Same),
        receive(3, 0.5, Time::Advance(5)),
        get_neighbor(8, Time::Same),
        get_neighbor(2, Time::Same),
        get_neighbor(u32::MAX, Time::Same),
        Op::GetNeighbor {
            state: V,
            index: U(0),
            time: Time::Same,
            out: Buf::Null,
        },
    ];
    ops.extend(tick_and_tracker_refusals());
    for status in [0, 7, 12, 13, u32::MAX] {
        ops.push(Op::StatusName { status: U(status) });
    }
    ops
}

/// The refusals of the tick and the plain trackers: the degenerate tick (at the centre, without
/// ground speed), out-of-range and NULL inputs, and the calls on a NULL state.
fn tick_and_tracker_refusals() -> Vec<Op> {
    vec![
        // At the centre, and without ground speed: the safe command.
        step(vehicle(0.0, 0.0, 10.0, 0.0), Time::Same),
        step(vehicle(40.0, 0.0, 0.0, 0.0), Time::Same),
        step(vehicle(100_000.01, 0.0, 10.0, 0.0), Time::Same),
        step(vehicle(10.0, 0.0, 1000.0001, 0.0), Time::Same),
        Op::Step(TickArgs {
            state: V,
            vehicle: vehicle(40.0, 0.0, 0.0, 10.0),
            cx: F(0.0),
            cy: F(0.0),
            time: Time::Same,
            input_ptr: Buf::Null,
            out: B,
        }),
        Op::Step(TickArgs {
            state: V,
            vehicle: vehicle(40.0, 0.0, 0.0, 10.0),
            cx: F(0.0),
            cy: F(0.0),
            time: Time::Same,
            input_ptr: B,
            out: Buf::Misaligned,
        }),
        circle(GvfParamsIn::DEFAULT, 0.0, 0.0, 0.5, on_circle(0.0, 1.0)),
        circle(
            GvfParamsIn::DEFAULT,
            5.0,
            5.0,
            50.0,
            vehicle(5.0, 5.0, 1.0, 0.0),
        ),
        circle(
            GvfParamsIn {
                direction: Dir(2),
                ..GvfParamsIn::DEFAULT
            },
            0.0,
            0.0,
            50.0,
            on_circle(0.0, 40.0),
        ),
        ellipse(
            EllipseIn {
                cx: F(0.0),
                cy: F(0.0),
                a: F(0.5),
                b: F(50.0),
                alpha: F(0.0),
            },
            on_circle(0.0, 40.0),
        ),
        Op::Confinement {
            config: ConfigIn::default_config(),
            config_ptr: B,
            neighbors: U(9),
            out: V,
        },
        Op::Velocity {
            speed: F(1.0),
            course: F(1.0),
            east_out: Ptr::Null,
            north_out: V,
        },
        Op::InitStruct {
            kind: Kind::Config,
            out: Ptr::Null,
        },
        Op::Clear { state: Ptr::Null },
    ]
}

/// A step with the given input and output buffers.
fn step_with(state: Ptr, input_ptr: Buf, out: Buf) -> Op {
    Op::Step(TickArgs {
        state,
        input_ptr,
        out,
        ..tick(on_circle(0.5, 80.0), Time::Advance(50))
    })
}

fn circle_with(params_ptr: Buf, vehicle_ptr: Ptr, out: Buf) -> Op {
    Op::Circle {
        params: GvfParamsIn::DEFAULT,
        params_ptr,
        cx: F(0.0),
        cy: F(0.0),
        radius: F(60.0),
        vehicle: on_circle(1.0, 70.0),
        vehicle_ptr,
        out,
    }
}

fn ellipse_with(params_ptr: Buf, ellipse_ptr: Buf, vehicle_ptr: Ptr, out: Buf) -> Op {
    let e = EllipseIn {
        cx: F(0.0),
        cy: F(0.0),
        a: F(120.0),
        b: F(60.0),
        alpha: F(0.5),
    };
    Op::Ellipse {
        params: GvfParamsIn::DEFAULT,
        params_ptr,
        ellipse: e,
        ellipse_ptr,
        vehicle: on_circle(2.0, 90.0),
        vehicle_ptr,
        out,
    }
}

/// The versioned ABI: every `gvf_dcf_*_init` / `_default` function (valid, NULL, misaligned), and a
/// wrong `struct_size` (0, one version shorter or longer, arbitrary) in every versioned input and
/// output, alone and together with other refusals, to pin the order of the checks: a bad pointer
/// before a bad size of the same struct, the output's size before the state's pointer.
pub fn struct_sizes() -> Vec<Op> {
    // The seven kinds this seed's file was written with (gvf_dcf_wind_init came later: the wind
    // seeds make it), so that the file stays byte for byte.
    let mut ops: Vec<Op> = Kind::ALL[..7]
        .iter()
        .map(|&kind| Op::InitStruct { kind, out: V })
        .collect();
    ops.push(Op::InitStruct {
        kind: Kind::TickOutput,
        out: Ptr::Null,
    });
    ops.push(Op::InitStruct {
        kind: Kind::NeighborInfo,
        out: Ptr::Misaligned,
    });
    let zero = Buf::Valid(Size::Zero);
    let shorter = Buf::Valid(Size::Minus4);
    let longer = Buf::Valid(Size::Plus4);
    // The right size of a gvf_dcf_tick_input, spelt as a raw value.
    let tick_input_size = std::mem::size_of::<gvf_dcf::TickInput>() as u32;
    ops.extend([
        // A zeroed config on an uninitialised state, an own id 0 too, a NULL state too.
        Op::Init {
            state: V,
            own: Id::Small(1),
            config: ConfigIn::default_config(),
            config_ptr: zero,
        },
        Op::Init {
            state: V,
            own: Id::Small(0),
            config: ConfigIn::default_config(),
            config_ptr: shorter,
        },
        Op::Init {
            state: Ptr::Null,
            own: Id::Small(1),
            config: ConfigIn::default_config(),
            config_ptr: longer,
        },
        Op::SetConfig {
            state: V,
            config: ConfigIn::default_config(),
            config_ptr: longer,
        },
        Op::GetConfig {
            state: V,
            out: zero,
        },
        step_with(V, zero, B),
        init(1, ConfigIn::default_config()),
        register(2, 2.0),
        register(3, -2.0),
        receive(2, 1.0, Time::Same),
        receive(3, -1.0, Time::Same),
        // Set_config: the size before the configuration's values and the confinement.
        Op::SetConfig {
            state: V,
            config: with(|c| c.radius = F(0.5)),
            config_ptr: longer,
        },
        Op::SetConfig {
            state: Ptr::Misaligned,
            config: ConfigIn::default_config(),
            config_ptr: zero,
        },
        Op::SetConfig {
            state: V,
            config: with(|c| c.k = F(100.0)),
            config_ptr: Buf::Valid(Size::Raw(u32::MAX)),
        },
        // get_config: config_out's size is checked before the state pointer.
        Op::GetConfig {
            state: Ptr::Null,
            out: Buf::Valid(Size::Raw(7)),
        },
        Op::GetConfig {
            state: V,
            out: Buf::Null,
        },
        Op::GetConfig {
            state: V,
            out: shorter,
        },
        // step: all three pointers first, then both sizes.
        step_with(V, B, zero),
        step_with(V, longer, B),
        step_with(V, shorter, longer),
        step_with(Ptr::Null, zero, B),
        step_with(V, zero, Buf::Misaligned),
        step_with(V, Buf::Valid(Size::Raw(tick_input_size)), B),
        // get_neighbor: info_out's size before the state pointer and the index.
        Op::GetNeighbor {
            state: V,
            index: U(0),
            time: Time::Same,
            out: shorter,
        },
        Op::GetNeighbor {
            state: Ptr::Null,
            index: U(0),
            time: Time::Same,
            out: zero,
        },
        Op::GetNeighbor {
            state: V,
            index: U(9),
            time: Time::Same,
            out: longer,
        },
        // gvf_circle: output, then params, then the vehicle.
        circle_with(B, V, zero),
        circle_with(longer, V, B),
        circle_with(zero, Ptr::Null, B),
        circle_with(Buf::Null, V, shorter),
        // gvf_ellipse: output, params, ellipse, vehicle.
        ellipse_with(B, zero, V, B),
        ellipse_with(B, Buf::Valid(Size::Raw(u32::MAX)), V, B),
        ellipse_with(B, shorter, Ptr::Misaligned, B),
        ellipse_with(longer, Buf::Null, V, B),
        ellipse_with(B, B, V, Buf::Valid(Size::Raw(0x8000_0000))),
        // confinement_radius: radius_out, then the config and its size.
        Op::Confinement {
            config: ConfigIn::default_config(),
            config_ptr: zero,
            neighbors: U(2),
            out: V,
        },
        Op::Confinement {
            config: with(|c| c.k = F(f32::NAN)),
            config_ptr: longer,
            neighbors: U(2),
            out: Ptr::Null,
        },
        Op::StatusName { status: U(13) },
        Op::StatusName { status: U(14) },
        // Nothing above changed the state: the formation flies on.
        step(on_circle(0.4, 80.0), Time::Advance(50)),
        get_neighbor(1, Time::Same),
        Op::GetConfig { state: V, out: B },
    ]);
    ops
}
