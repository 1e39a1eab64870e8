//! The calls: [`Op`] (one variant per C-ABI call the harness makes, its tag the variant's
//! discriminant) and [`Call`], what each call brings (its decoder, encoder and harness step); the
//! table of every call by tag is [`crate::ops::CALLS`], each entry beside its functions in
//! `src/ops/`.

use crate::args::{
    Axis, Buf, ConfigIn, Dt, EllipseIn, F, Gate, GvfParamsIn, Id, Kind, LapIn, Latency, Ptr, Ratio,
    TickArgs, Time, U, VehicleIn, WindIn,
};
use crate::encode::Encoder;
use crate::harness::Harness;
use crate::ops::CALLS;
use arbitrary::{Arbitrary, Result, Unstructured};
use gvf_dcf::State;

/// One C-ABI call and its arguments.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(u8)]
pub enum Op {
    /// `gvf_dcf_init`.
    Init {
        /// `state`.
        state: Ptr,
        /// `own_id`.
        own: Id,
        /// `*config`.
        config: ConfigIn,
        /// `config` (and its `struct_size`).
        config_ptr: Buf,
    } = 0,
    /// `gvf_dcf_set_config`.
    SetConfig {
        /// `state`.
        state: Ptr,
        /// `*config`.
        config: ConfigIn,
        /// `config` (and its `struct_size`).
        config_ptr: Buf,
    } = 1,
    /// `gvf_dcf_get_config`.
    GetConfig {
        /// `state`.
        state: Ptr,
        /// `config_out` (and its `struct_size`).
        out: Buf,
    } = 2,
    /// `gvf_dcf_register_neighbor`.
    Register {
        /// `state`.
        state: Ptr,
        /// `neighbor_id`.
        id: Id,
        /// `sigma_rad`.
        sigma: F,
    } = 3,
    /// `gvf_dcf_clear_neighbors`.
    Clear {
        /// `state`.
        state: Ptr,
    } = 4,
    /// `gvf_dcf_handle_reg_table`.
    RegTable {
        /// `state`.
        state: Ptr,
        /// `ac_id`.
        ac: Id,
        /// `nei_id`.
        nei: Id,
        /// `desired_sigma_decideg`.
        sigma: i16,
    } = 5,
    /// `gvf_dcf_receive_phase`.
    Receive {
        /// `state`.
        state: Ptr,
        /// `sender_id`.
        id: Id,
        /// `theta_rad`.
        theta: F,
        /// `now_ms`.
        time: Time,
    } = 6,
    /// `gvf_dcf_step`.
    Step(TickArgs) = 7,
    /// `gvf_dcf_neighbor_count`.
    Count {
        /// `state`.
        state: Ptr,
        /// `count_out`.
        out: Ptr,
    } = 8,
    /// `gvf_dcf_get_neighbor`.
    GetNeighbor {
        /// `state`.
        state: Ptr,
        /// `index`.
        index: U,
        /// `now_ms`.
        time: Time,
        /// `info_out` (and its `struct_size`).
        out: Buf,
    } = 9,
    /// `gvf_dcf_gvf_circle`.
    Circle {
        /// `*params`.
        params: GvfParamsIn,
        /// `params` (and its `struct_size`).
        params_ptr: Buf,
        /// `center_east_m`.
        cx: F,
        /// `center_north_m`.
        cy: F,
        /// `radius_m`.
        radius: F,
        /// `*vehicle`.
        vehicle: VehicleIn,
        /// `vehicle`.
        vehicle_ptr: Ptr,
        /// `output_out` (and its `struct_size`).
        out: Buf,
    } = 10,
    /// `gvf_dcf_gvf_ellipse`.
    Ellipse {
        /// `*params`.
        params: GvfParamsIn,
        /// `params` (and its `struct_size`).
        params_ptr: Buf,
        /// `*ellipse`.
        ellipse: EllipseIn,
        /// `ellipse` (and its `struct_size`).
        ellipse_ptr: Buf,
        /// `*vehicle`.
        vehicle: VehicleIn,
        /// `vehicle`.
        vehicle_ptr: Ptr,
        /// `output_out` (and its `struct_size`).
        out: Buf,
    } = 11,
    /// `gvf_dcf_confinement_radius`.
    Confinement {
        /// `*config`.
        config: ConfigIn,
        /// `config` (and its `struct_size`).
        config_ptr: Buf,
        /// `neighbors`.
        neighbors: U,
        /// `radius_out`.
        out: Ptr,
    } = 12,
    /// `gvf_dcf_velocity_from_course`.
    Velocity {
        /// `speed_mps`.
        speed: F,
        /// `course_rad`.
        course: F,
        /// `east_out`.
        east_out: Ptr,
        /// `north_out`.
        north_out: Ptr,
    } = 13,
    /// `gvf_dcf_status_name`.
    StatusName {
        /// `status` (as `i32`).
        status: U,
    } = 14,
    /// One of the `gvf_dcf_*_init` / `_default` functions.
    InitStruct {
        /// Which struct.
        kind: Kind,
        /// Its output pointer (the struct starts as sentinel bytes, `struct_size` too).
        out: Ptr,
    } = 15,
    /// `gvf_dcf_set_ellipse`.
    SetEllipse {
        /// `state`.
        state: Ptr,
        /// `a_m`.
        a: F,
        /// `b_m`.
        b: Axis,
        /// `alpha_rad`.
        alpha: F,
    } = 16,
    /// `gvf_dcf_set_circle`.
    SetCircle {
        /// `state`.
        state: Ptr,
        /// `radius_m`.
        radius: F,
    } = 17,
    /// `gvf_dcf_get_shape`.
    GetShape {
        /// `state`.
        state: Ptr,
        /// `shape_out`.
        out: Ptr,
    } = 18,
    /// `gvf_dcf_step_ellipse` (the arguments of `gvf_dcf_step`).
    StepEllipse(TickArgs) = 19,
    /// `gvf_dcf_get_confinement_radius`.
    StateConfinement {
        /// `state`.
        state: Ptr,
        /// `neighbors`.
        neighbors: U,
        /// `radius_out`.
        out: Ptr,
    } = 20,
    /// `gvf_dcf_set_wind`.
    SetWind {
        /// `state`.
        state: Ptr,
        /// `*wind`.
        wind: WindIn,
        /// `wind` (and its `struct_size`).
        wind_ptr: Buf,
    } = 21,
    /// `gvf_dcf_get_wind`.
    GetWind {
        /// `state`.
        state: Ptr,
        /// `wind_out` (and its `struct_size`).
        out: Buf,
        /// `active_out`.
        active_out: Ptr,
    } = 22,
    /// `gvf_dcf_set_wind_bound`.
    SetWindBound {
        /// `state`.
        state: Ptr,
        /// `ratio_max`.
        ratio: Ratio,
    } = 23,
    /// `gvf_dcf_get_wind_bound`.
    GetWindBound {
        /// `state`.
        state: Ptr,
        /// `ratio_out`.
        out: Ptr,
    } = 24,
    /// `gvf_dcf_step_wind` (the arguments of `gvf_dcf_step`).
    StepWind(TickArgs) = 25,
    /// `gvf_dcf_set_link`.
    SetLink {
        /// `state`.
        state: Ptr,
        /// `latency_ms`.
        latency: Latency,
        /// `phase_gate_rad`.
        gate: Gate,
    } = 26,
    /// `gvf_dcf_get_link`.
    GetLink {
        /// `state`.
        state: Ptr,
        /// `latency_ms_out`.
        latency_out: Ptr,
        /// `phase_gate_rad_out`.
        gate_out: Ptr,
    } = 27,
    /// `gvf_dcf_receive_phase_gated`.
    ReceiveGated {
        /// `state`.
        state: Ptr,
        /// `sender_id`.
        id: Id,
        /// `theta_rad`.
        theta: F,
        /// `now_ms`.
        time: Time,
        /// `speed_mps`.
        speed: F,
    } = 28,
    /// `gvf_dcf_wind_estimator_init` (on the harness's one estimator).
    EstimatorInit {
        /// `estimator_out`.
        out: Ptr,
        /// `tau_s`.
        tau: F,
    } = 29,
    /// `gvf_dcf_wind_estimator_update`.
    EstimatorUpdate {
        /// `estimator`.
        estimator: Ptr,
        /// `velocity_east_mps`.
        east: F,
        /// `velocity_north_mps`.
        north: F,
        /// `dt_s`.
        dt: Dt,
    } = 30,
    /// `gvf_dcf_wind_estimator_get`.
    EstimatorGet {
        /// `estimator`.
        estimator: Ptr,
        /// `wind_out` (and its `struct_size`).
        out: Buf,
    } = 31,
    /// `gvf_dcf_wind_estimator_update` `count` times on the samples of a lap (see [`LapIn`]).
    EstimatorLap(LapIn) = 32,
    /// `gvf_dcf_get_wind_center`.
    GetWindCenter {
        /// `state`.
        state: Ptr,
        /// `radius_m`.
        radius: F,
        /// `east_m_out`.
        east_out: Ptr,
        /// `north_m_out`.
        north_out: Ptr,
    } = 33,
}

/// Number of [`Op`] kinds (the tag byte is taken modulo this). Tags 0..=15 are the calls of the
/// first corpus, 16..=20 the ellipse calls, 21..=33 the wind and link calls; each keeps its
/// meaning, and new calls take the next tags (the seeds encode tags below `OP_KINDS`, so they
/// decode the same whatever it grows to). The length of the call table: a call added there is
/// decoded.
pub const OP_KINDS: u8 = CALLS.len() as u8;
const _: () = assert!(CALLS.len() <= u8::MAX as usize, "a tag is one byte");

impl Op {
    /// The call's tag (its byte in the encoding, its index in the call table).
    pub fn tag(&self) -> u8 {
        // SAFETY: `Op` is `#[repr(u8)]`: its first byte is the discriminant (the primitive
        // representation of an enum with fields).
        unsafe { *(self as *const Op).cast::<u8>() }
    }

    /// The table entry of this call.
    fn call(&self) -> &'static Call {
        &CALLS[usize::from(self.tag())]
    }
}

/// What one call brings: its decoder (the bytes after its tag), its encoder (the inverse) and the
/// harness step that makes it and checks its contract.
pub(crate) struct Call {
    /// The arguments from the bytes after the tag.
    pub(crate) decode: fn(&mut Unstructured<'_>) -> Result<Op>,
    /// Writes the arguments (not the tag) as `decode` reads them.
    pub(crate) encode: fn(&mut Encoder, &Op),
    /// Makes the call on the harness (`before`: the state before it) and checks its contract.
    pub(crate) run: fn(&mut Harness, &Op, &State),
}

/// The table entry of the call `Op::$variant`: its decoder reads the fields listed with their
/// `Arbitrary`, in that order (the order of the variant's fields); its encoder writes them with
/// their [`crate::encode::Encode`], in the same order; `$run` is its harness step. A tuple variant
/// (`Step(..)`) has one field.
macro_rules! call {
    ($variant:ident { $($field:ident),* $(,)? }, $run:expr) => {
        $crate::op::Call {
            decode: |u| Ok($crate::op::Op::$variant { $($field: u.arbitrary()?),* }),
            encode: |e, op| {
                let $crate::op::Op::$variant { $($field),* } = *op else {
                    $crate::op::not_this(op);
                };
                $(e.put(&$field);)*
            },
            run: $run,
        }
    };
    ($variant:ident(..), $run:expr) => {
        $crate::op::Call {
            decode: |u| Ok($crate::op::Op::$variant(u.arbitrary()?)),
            encode: |e, op| {
                let $crate::op::Op::$variant(args) = *op else {
                    $crate::op::not_this(op);
                };
                e.put(&args);
            },
            run: $run,
        }
    };
}
pub(crate) use call;

/// A table entry given another call (the table is in tag order: a test checks it).
pub(crate) fn not_this(op: &Op) -> ! {
    panic!("the call table is out of tag order at {op:?}")
}

impl<'a> Arbitrary<'a> for Op {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let tag: u8 = u.arbitrary()?;
        (CALLS[usize::from(tag % OP_KINDS)].decode)(u)
    }
}

impl Encoder {
    /// Appends one call.
    pub fn op(&mut self, op: &Op) {
        self.u8(op.tag());
        (op.call().encode)(self, op);
    }
}

impl Harness {
    /// Makes one call and checks its own contract (not yet the model's, see [`Harness::run`]).
    pub(crate) fn run_unverified(&mut self, op: &Op) {
        let before = self.state;
        (op.call().run)(self, op, &before);
    }
}

/// Decodes a whole input into calls (at most `limit`; the rest of the input is ignored).
pub fn decode_ops(data: &[u8], limit: usize) -> Vec<Op> {
    let mut u = Unstructured::new(data);
    let mut ops = Vec::new();
    while !u.is_empty() && ops.len() < limit {
        match Op::arbitrary(&mut u) {
            Ok(op) => ops.push(op),
            Err(_) => break,
        }
    }
    ops
}

/// The bytes that decode to `ops`.
pub fn encode_ops(ops: &[Op]) -> Vec<u8> {
    let mut e = Encoder::default();
    for op in ops {
        e.op(op);
    }
    e.bytes
}
