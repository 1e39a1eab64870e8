//! The seed inputs of `fuzz/corpus/` as call sequences (written by `examples/seeds.rs`, checked by the
//! unit tests: they decode back to themselves and pass the harness).

use crate::abi::Wind;
use crate::args::{
    Axis, Buf, ConfigIn, Dir, Dt, EllipseIn, F, Gate, GvfParamsIn, Id, Kind, LapIn, Latency, Ptr,
    Ratio, Size, TickArgs, Time, U, VehicleIn, WindIn,
};
use crate::op::Op;

const V: Ptr = Ptr::Valid;
const B: Buf = Buf::OK;
const TAU: f32 = std::f32::consts::TAU;

fn init(own: u8, config: ConfigIn) -> Op {
    Op::Init {
        state: V,
        own: Id::Small(own),
        config,
        config_ptr: B,
    }
}

fn register(id: u8, sigma: f32) -> Op {
    Op::Register {
        state: V,
        id: Id::Small(id),
        sigma: F(sigma),
    }
}

fn receive(id: u8, theta: f32, time: Time) -> Op {
    Op::Receive {
        state: V,
        id: Id::Small(id),
        theta: F(theta),
        time,
    }
}

fn vehicle(east: f32, north: f32, v_east: f32, v_north: f32) -> VehicleIn {
    VehicleIn {
        east: F(east),
        north: F(north),
        v_east: F(v_east),
        v_north: F(v_north),
        pitch: F(0.05),
    }
}

/// A well-formed tick of `v` at `time` about the origin (for `Op::Step` or `Op::StepEllipse`).
fn tick(v: VehicleIn, time: Time) -> TickArgs {
    TickArgs {
        state: V,
        vehicle: v,
        cx: F(0.0),
        cy: F(0.0),
        time,
        input_ptr: B,
        out: B,
    }
}

fn step(v: VehicleIn, time: Time) -> Op {
    Op::Step(tick(v, time))
}

fn get_neighbor(index: u32, time: Time) -> Op {
    Op::GetNeighbor {
        state: V,
        index: U(index),
        time,
        out: B,
    }
}

/// An aircraft on the 80 m circle at phase `theta`, flying clockwise at 13 m/s.
fn on_circle(theta: f32, radius: f32) -> VehicleIn {
    let (s, c) = theta.sin_cos();
    vehicle(radius * c, radius * s, 13.0 * s, -13.0 * c)
}

fn circle(params: GvfParamsIn, cx: f32, cy: f32, radius: f32, v: VehicleIn) -> Op {
    Op::Circle {
        params,
        params_ptr: B,
        cx: F(cx),
        cy: F(cy),
        radius: F(radius),
        vehicle: v,
        vehicle_ptr: V,
        out: B,
    }
}

fn ellipse(e: EllipseIn, v: VehicleIn) -> Op {
    Op::Ellipse {
        params: GvfParamsIn::DEFAULT,
        params_ptr: B,
        ellipse: e,
        ellipse_ptr: B,
        vehicle: v,
        vehicle_ptr: V,
        out: B,
    }
}

fn with(f: impl FnOnce(&mut ConfigIn)) -> ConfigIn {
    let mut c = ConfigIn::default_config();
    f(&mut c);
    c
}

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
    ];
    for status in [0, 7, 12, 13, u32::MAX] {
        ops.push(Op::StatusName { status: U(status) });
    }
    ops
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

fn set_ellipse(a: f32, b: Axis, alpha: f32) -> Op {
    Op::SetEllipse {
        state: V,
        a: F(a),
        b,
        alpha: F(alpha),
    }
}

fn set_circle(radius: f32) -> Op {
    Op::SetCircle {
        state: V,
        radius: F(radius),
    }
}

const GET_SHAPE: Op = Op::GetShape { state: V, out: V };

fn state_confinement(neighbors: u32) -> Op {
    Op::StateConfinement {
        state: V,
        neighbors: U(neighbors),
        out: V,
    }
}

fn step_ellipse(v: VehicleIn, time: Time) -> Op {
    Op::StepEllipse(tick(v, time))
}

fn step_ellipse_with(state: Ptr, input_ptr: Buf, out: Buf) -> Op {
    Op::StepEllipse(TickArgs {
        state,
        input_ptr,
        out,
        ..tick(on_ellipse(0.5, 160.0, 80.0, 0.3), Time::Advance(50))
    })
}

fn set_config(config: ConfigIn) -> Op {
    Op::SetConfig {
        state: V,
        config,
        config_ptr: B,
    }
}

/// An aircraft on the ellipse of semi-axes `a` (along east before the rotation) and `b`, turned
/// clockwise by `alpha`, at eccentric angle `e`, flying clockwise along it at 13 m/s.
fn on_ellipse(e: f32, a: f32, b: f32, alpha: f32) -> VehicleIn {
    let (s, c) = e.sin_cos();
    let (local_x, local_y) = (a * c, b * s);
    let (tx, ty) = (a * s, -b * c);
    let norm = tx.hypot(ty);
    let (tx, ty) = (13.0 * tx / norm, 13.0 * ty / norm);
    // Back to ENU: the transpose of the rotation by alpha (the ellipse's axes are the ENU axes
    // turned clockwise by alpha).
    let (sa, ca) = alpha.sin_cos();
    vehicle(
        ca * local_x + sa * local_y,
        -sa * local_x + ca * local_y,
        ca * tx + sa * ty,
        -sa * tx + ca * ty,
    )
}

/// The formation on an ellipse, as aircraft 1: two neighbours at +-120 degrees, then
/// `set_ellipse` (160 m by 80 m, turned 0.3 rad) keeping them, neighbours registered up to the
/// confinement bound `min(1, b/a)(a - pi k N) >= 1 m` (five with k = 10) and the sixth refused,
/// configurations refused on the ellipse (the bound, a nominal ellipse too thin to fly, the table),
/// ticks on the ellipse with phases lost and `gvf_dcf_step` refused on it, `set_circle` refused and
/// accepted, the ellipse's tick refused on the circle, an ellipse wider than long, and `init`
/// back to circles.
pub fn ellipse_flight() -> Vec<Op> {
    let mut ops = vec![
        init(1, ConfigIn::default_config()),
        register(2, TAU / 3.0),
        register(3, -TAU / 3.0),
        GET_SHAPE,
        set_ellipse(160.0, Axis::Abs(F(80.0)), 0.3),
        GET_SHAPE,
        Op::GetConfig { state: V, out: B },
        state_confinement(2),
        state_confinement(9),
        step(on_ellipse(0.2, 160.0, 80.0, 0.3), Time::Advance(50)),
        set_config(with(|c| {
            c.radius = F(160.0);
            c.max_neighbors = U(8);
        })),
        register(4, 1.0),
        register(5, -1.0),
        register(6, 3.0),
        register(7, 2.0),
        Op::RegTable {
            state: V,
            ac: Id::Own,
            nei: Id::Small(7),
            sigma: 900,
        },
        Op::Count { state: V, out: V },
        // 0.5 (150 - 50 pi) < 1 m; a nominal ellipse 1.5 m by 0.75 m; five neighbours over four.
        set_config(with(|c| {
            c.radius = F(150.0);
            c.max_neighbors = U(8);
        })),
        set_config(with(|c| {
            c.radius = F(1.5);
            c.max_neighbors = U(8);
        })),
        set_config(with(|c| c.radius = F(160.0))),
        state_confinement(5),
    ];
    let mut e: f32 = 0.2;
    for tick in 0..20u32 {
        for (id, offset) in [(2u8, 2.1f32), (3, -2.0), (4, 1.0), (5, -1.1), (6, 3.0)] {
            if (tick + u32::from(id)) % 7 != 0 {
                ops.push(receive(id, e + offset, Time::Same));
            }
        }
        ops.push(step_ellipse(
            on_ellipse(e, 160.0 + tick as f32, 80.0 + 0.5 * tick as f32, 0.3),
            Time::Advance(50),
        ));
        e -= 0.01;
        if tick % 8 == 0 {
            ops.push(get_neighbor(tick % 5, Time::Same));
        }
    }
    ops.extend([
        step(on_ellipse(e, 160.0, 80.0, 0.3), Time::Same),
        set_circle(80.0),
        set_circle(200.0),
        GET_SHAPE,
        Op::GetConfig { state: V, out: B },
        step_ellipse(on_circle(1.0, 200.0), Time::Advance(50)),
        state_confinement(5),
    ]);
    let mut theta: f32 = 1.0;
    for _ in 0..5 {
        for id in 2..=6u8 {
            ops.push(receive(id, theta + f32::from(id), Time::Same));
        }
        ops.push(step(on_circle(theta, 200.0), Time::Advance(50)));
        theta -= 13.0 / 200.0 * 0.05;
    }
    ops.extend([
        // b = 3 a: the bound is a - pi k N (100 - 50 pi < 1 m), then fine without neighbours.
        set_ellipse(100.0, Axis::Times(F(3.0)), -1.0),
        Op::Clear { state: V },
        set_ellipse(100.0, Axis::Times(F(3.0)), -1.0),
        register(2, 2.0),
        receive(2, 0.0, Time::Same),
        state_confinement(1),
        step_ellipse(on_ellipse(2.0, 100.0, 300.0, -1.0), Time::Advance(50)),
        step_ellipse(on_ellipse(1.9, 100.0, 300.0, -1.0), Time::Advance(50)),
        init(1, ConfigIn::default_config()),
        GET_SHAPE,
        step_ellipse(on_circle(0.5, 80.0), Time::Advance(50)),
        step(on_circle(0.5, 80.0), Time::Same),
    ]);
    ops
}

/// The ellipse calls refused: on an uninitialised state, with bad pointers and sizes, non-finite
/// and out-of-range semi-axes and aspects (the limits and one ulp either side), a nominal ellipse
/// too thin, the confinement bound on a thin ellipse (b/a = 0.05, k = 1), the degenerate and
/// out-of-range ticks, and `set_circle`'s refusals.
pub fn ellipse_refusals() -> Vec<Op> {
    let mut ops = vec![
        set_ellipse(160.0, Axis::Abs(F(80.0)), 0.0),
        set_circle(80.0),
        GET_SHAPE,
        step_ellipse(on_ellipse(0.5, 160.0, 80.0, 0.0), Time::Same),
        state_confinement(1),
        Op::GetShape {
            state: V,
            out: Ptr::Null,
        },
        init(1, with(|c| c.k = F(1.0))),
        Op::SetEllipse {
            state: Ptr::Null,
            a: F(160.0),
            b: Axis::Abs(F(80.0)),
            alpha: F(0.0),
        },
        Op::SetCircle {
            state: Ptr::Misaligned,
            radius: F(80.0),
        },
        set_ellipse(f32::NAN, Axis::Abs(F(80.0)), 0.0),
        set_ellipse(160.0, Axis::Abs(F(80.0)), f32::INFINITY),
        // NaN before the range: a semi-axis of 0.5 m and a NaN one.
        set_ellipse(0.5, Axis::Abs(F(f32::NAN)), 0.0),
        set_ellipse(0.5, Axis::Abs(F(50.0)), 0.0),
        set_ellipse(100.0, Axis::Abs(F(10_000.001)), 0.0),
        set_ellipse(10_000.0, Axis::Abs(F(1.0)), 0.0),
        set_ellipse(100.0, Axis::Times(F(0.04)), 0.0),
        set_ellipse(100.0, Axis::Times(F(25.0)), 0.0),
        set_ellipse(100.0, Axis::Times(F(0.049999997)), 0.0),
        set_ellipse(100.0, Axis::Times(F(0.050000004)), 0.0),
        set_ellipse(100.0, Axis::Times(F(20.000002)), 0.0),
        set_ellipse(100.0, Axis::Times(F(19.999998)), 0.0),
        set_ellipse(100.0, Axis::Times(F(0.05)), 1.0e30),
        GET_SHAPE,
        set_ellipse(1.0, Axis::Abs(F(1.0)), 0.0),
        set_ellipse(40.0, Axis::Abs(F(2.0)), 2.5),
        GET_SHAPE,
        register(2, 0.5),
        register(3, 1.0),
        register(4, 1.5),
        register(5, 2.0),
        register(6, 2.5),
        set_config(with(|c| {
            c.radius = F(40.0);
            c.k = F(1.0);
            c.max_neighbors = U(8);
        })),
        register(6, 2.5),
        register(7, 3.0),
        // 0.05 (40 - 7 pi) < 1 m.
        register(8, -3.0),
        // 0.05 (19 m) < 1 m: the nominal ellipse is too thin, before the confinement.
        set_config(with(|c| {
            c.radius = F(19.0);
            c.k = F(1.0);
            c.max_neighbors = U(8);
        })),
        set_config(with(|c| {
            c.radius = F(40.0);
            c.k = F(2.0);
            c.max_neighbors = U(8);
        })),
        // A thinner ellipse with six neighbours breaks the bound; a rounder one keeps it.
        set_ellipse(40.0, Axis::Abs(F(1.5)), 0.0),
        set_ellipse(40.0, Axis::Abs(F(30.0)), 0.0),
        set_circle(f32::NAN),
        set_circle(0.5),
        set_circle(10_000.001),
        set_circle(10.0),
        set_circle(40.0),
        set_ellipse(40.0, Axis::Abs(F(2.0)), 2.5),
        // The ticks: at the centre, without ground speed, out of range, non-finite.
        step_ellipse(vehicle(0.0, 0.0, 10.0, 0.0), Time::Same),
        step_ellipse(vehicle(30.0, 1.0, 0.0, 0.0), Time::Same),
        step_ellipse(vehicle(100_000.01, 0.0, 10.0, 0.0), Time::Same),
        step_ellipse(vehicle(10.0, f32::NAN, 10.0, 0.0), Time::Same),
        step_ellipse(vehicle(-100_000.0, 100_000.0, -1000.0, 1000.0), Time::Same),
        Op::StepEllipse(TickArgs {
            state: V,
            vehicle: on_ellipse(1.0, 40.0, 2.0, 2.5),
            cx: F(f32::INFINITY),
            cy: F(0.0),
            time: Time::Same,
            input_ptr: B,
            out: B,
        }),
        // Pointers first (all three), then both sizes, then the state's shape.
        step_ellipse_with(V, Buf::Null, B),
        step_ellipse_with(V, B, Buf::Misaligned),
        step_ellipse_with(Ptr::Null, Buf::Valid(Size::Zero), B),
        step_ellipse_with(V, Buf::Valid(Size::Minus4), B),
        step_ellipse_with(V, B, Buf::Valid(Size::Plus4)),
        step_ellipse_with(V, B, B),
        step(on_ellipse(1.0, 40.0, 2.0, 2.5), Time::Same),
        Op::Step(TickArgs {
            state: V,
            vehicle: on_ellipse(1.0, 40.0, 2.0, 2.5),
            cx: F(0.0),
            cy: F(0.0),
            time: Time::Same,
            input_ptr: Buf::Valid(Size::Zero),
            out: B,
        }),
        // get_shape and get_confinement_radius: the output pointer, then the state.
        Op::GetShape {
            state: Ptr::Null,
            out: Ptr::Misaligned,
        },
        Op::GetShape {
            state: Ptr::Misaligned,
            out: V,
        },
        Op::StateConfinement {
            state: V,
            neighbors: U(2),
            out: Ptr::Null,
        },
        Op::StateConfinement {
            state: Ptr::Null,
            neighbors: U(2),
            out: V,
        },
        Op::StateConfinement {
            state: V,
            neighbors: U(2),
            out: Ptr::Misaligned,
        },
        state_confinement(u32::MAX),
        state_confinement(8),
        state_confinement(0),
        Op::StatusName { status: U(14) },
        Op::StatusName { status: U(15) },
    ];
    ops.push(Op::Clear { state: V });
    ops.push(set_circle(1.0));
    ops.push(GET_SHAPE);
    ops
}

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

/// The seeds of the `api_sequence` target, by file name.
pub fn all() -> Vec<(&'static str, Vec<Op>)> {
    vec![
        ("paper_flight", paper_flight()),
        ("non_finite", non_finite()),
        ("clock_wrap", clock_wrap()),
        ("refusals", refusals()),
        ("struct_sizes", struct_sizes()),
        ("ellipse_flight", ellipse_flight()),
        ("ellipse_refusals", ellipse_refusals()),
        ("wind_flight", wind_flight()),
        ("wind_refusals", wind_refusals()),
        ("link_gate", link_gate()),
        ("wind_estimator", wind_estimator()),
    ]
}

/// A seed of the `raw_state` target ([`crate::run_raw_state`]).
pub struct RawSeed {
    /// The file name (after `seed_`).
    pub name: &'static str,
    /// The flags byte (bit 0: force the magic; bit 1: an estimator follows the state).
    pub flags: u8,
    /// The state's bytes (all of a `gvf_dcf_state`).
    pub state: Vec<u8>,
    /// The estimator's bytes (all of a `gvf_dcf_wind_estimator`, with bit 1; else none).
    pub estimator: Vec<u8>,
    /// The calls.
    pub ops: Vec<Op>,
}

impl RawSeed {
    /// The input: `[flags][state][estimator][calls]`.
    pub fn bytes(&self) -> Vec<u8> {
        let mut bytes = vec![self.flags];
        bytes.extend_from_slice(&self.state);
        bytes.extend_from_slice(&self.estimator);
        bytes.extend_from_slice(&crate::encode_ops(&self.ops));
        bytes
    }
}

/// The seeds of the `raw_state` target. A real state (two neighbours with phases, made through
/// the API) then the paper's ticks; a state of 0xFF bytes (NaN floats, ids 255, a shape value that
/// is neither) with the magic; a real state flying the 160 m by 80 m ellipse with five
/// neighbours, then the ellipse's ticks with phases; a real state flying in wind with a latency
/// and a gate, beside an estimator of 0xFF bytes (NaN), then the wind flight's ticks and the
/// estimator's calls; and a state and an estimator of 0xFF bytes with the magic, then the wind,
/// link and estimator calls.
pub fn raw_states() -> Vec<RawSeed> {
    let ellipse = ellipse_flight();
    // The state as the ticks find it: the ellipse set, the neighbours registered, no phase yet.
    let ticks = ellipse
        .iter()
        .position(|op| matches!(op, Op::Receive { .. }))
        .expect("the ellipse flight receives phases");
    let wind = wind_flight();
    // The wind flight up to its ticks (the wind, its bound and the gate set).
    let wind_ticks = wind
        .iter()
        .position(|op| matches!(op, Op::ReceiveGated { .. }))
        .expect("the wind flight receives phases");
    let estimator_size = std::mem::size_of::<gvf_dcf::WindEstimator>();
    let state_size = std::mem::size_of::<gvf_dcf::State>();
    let mut wind_calls = wind[wind_ticks..wind_ticks + 40].to_vec();
    wind_calls.extend(wind_estimator()[..8].iter().copied());
    let mut ones_calls = wind_refusals()[10..].to_vec();
    ones_calls.extend(link_gate()[3..20].iter().copied());
    ones_calls.extend(wind_estimator()[..8].iter().copied());
    vec![
        RawSeed {
            name: "real_state",
            flags: 0,
            state: crate::state_after(&paper_flight()),
            estimator: Vec::new(),
            ops: paper_flight()[6..40].to_vec(),
        },
        RawSeed {
            name: "all_ones_state",
            flags: 1,
            state: vec![0xFF; state_size],
            estimator: Vec::new(),
            ops: refusals()[30..45].to_vec(),
        },
        RawSeed {
            name: "ellipse_state",
            flags: 0,
            state: crate::state_after(&ellipse[..ticks]),
            estimator: Vec::new(),
            ops: ellipse[ticks..ticks + 60].to_vec(),
        },
        RawSeed {
            name: "wind_state",
            flags: 2,
            state: crate::state_after(&wind[..wind_ticks]),
            estimator: vec![0xFF; estimator_size],
            ops: wind_calls,
        },
        RawSeed {
            name: "wind_all_ones_state",
            flags: 3,
            state: vec![0xFF; state_size],
            estimator: vec![0xFF; estimator_size],
            ops: ones_calls,
        },
    ]
}
