//! The seed inputs of `fuzz/corpus/` as call sequences (written by `examples/seeds.rs`, checked by the
//! unit tests: they decode back to themselves and pass the harness), by family in the submodules;
//! the helpers that make one well-formed call are here.

use crate::args::{
    Axis, Buf, ConfigIn, EllipseIn, F, GvfParamsIn, Id, Ptr, TickArgs, Time, U, VehicleIn,
};
use crate::op::Op;

mod circle;
mod ellipse;
mod wind;

pub use circle::{clock_wrap, non_finite, paper_flight, refusals, struct_sizes};
pub use ellipse::{ellipse_flight, ellipse_refusals};
pub use wind::{link_gate, wind_estimator, wind_flight, wind_refusals};

const V: Ptr = Ptr::Valid;
const B: Buf = Buf::OK;
const TAU: f32 = std::f32::consts::TAU;

/// `gvf_dcf_init` of aircraft `own` with `config` (valid pointers and sizes).
pub(crate) fn init(own: u8, config: ConfigIn) -> Op {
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
