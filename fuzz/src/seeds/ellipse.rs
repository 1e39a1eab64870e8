//! The seeds on ellipses: the formation on an ellipse and the ellipse calls' refusals.

use super::{
    B, GET_SHAPE, TAU, V, get_neighbor, init, on_circle, on_ellipse, receive, register, set_circle,
    set_config, set_ellipse, state_confinement, step, step_ellipse, step_ellipse_with, vehicle,
    with,
};
use crate::args::{Axis, Buf, ConfigIn, F, Id, Ptr, Size, TickArgs, Time, U};
use crate::op::Op;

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
