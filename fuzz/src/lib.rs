//! Shared code of the fuzz targets: a decoder from arbitrary bytes to sequences of C-ABI calls (with
//! the `arbitrary` crate), an encoder that mirrors it (for the seed corpus), and a harness that makes
//! each call through `gvf_dcf::ffi` exactly as C would and checks the documented contract after it:
//!
//! - every status is one of the documented `GVF_DCF_STATUS_*` values 0..=12;
//! - outputs are written only on OK (and DEGENERATE, with the safe command): on any other status every
//!   output buffer still holds its sentinel bytes, and the state is byte for byte unchanged;
//! - no output is NaN or infinite; the roll set point is within the roll limit; the radius command is
//!   inside `[r - pi k N, r + pi k N]` for the `N` registered neighbours;
//! - a refused `set_config` (or `init`) leaves the configuration unchanged;
//! - NULL and misaligned pointers give `GVF_DCF_STATUS_NULL_POINTER` and change nothing;
//! - valid, in-range inputs are accepted; invalid ones are refused (a shadow model of the neighbour
//!   table, the configuration and the clock says which).
//!
//! A violated check panics, which libFuzzer reports as a crash with the input that caused it.
#![allow(unsafe_code)]
// Checks are written `!(x <= limit)` on purpose: a NaN must fail them.
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::excessive_precision)]

use std::ffi::CStr;
use std::mem::{MaybeUninit, size_of};

use arbitrary::{Arbitrary, Result, Unstructured};
use gvf_dcf::ffi::*;
use gvf_dcf::{
    Config, EllipseParams, GvfOutput, GvfParams, MAX_NEIGHBORS, NeighborInfo, State, TickInput,
    TickOutput, Vehicle,
};

/// pi as the library uses it (`f32`).
const PI: f32 = std::f32::consts::PI;
/// The sentinel byte written over every output before a call.
const SENTINEL: u8 = 0xA5;
/// Smallest circle the library flies `[m]` (the confinement condition is `r - pi k N >= 1 m`).
const MIN_AXIS_M: f32 = 1.0;

// ------------------------------------------------------------------------------------------------
// Inputs and their decoding
// ------------------------------------------------------------------------------------------------

/// Interesting floats: non-finite, signed zeros, subnormals, extremes and the documented limits.
pub const SPECIAL_FLOATS: [f32; 34] = [
    f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    0.0,
    -0.0,
    1.0e-45, // smallest subnormal
    -1.0e-45,
    1.1754942e-38, // largest subnormal
    f32::MIN_POSITIVE,
    f32::MAX,
    f32::MIN,
    1.0e30,
    1.0,
    -1.0,
    0.99999994,
    1.0e-6,
    9.9999994e-7,
    PI,
    std::f32::consts::FRAC_PI_2,
    1.570_796_5,
    -PI,
    std::f32::consts::TAU,
    1.5,
    1.5000001,
    0.7,
    80.0,
    10.0,
    100.0,
    100.00001,
    1000.0,
    1000.0001,
    10000.0,
    100000.0,
    100000.01,
];

/// A float argument: any bit pattern, a special value, or a value of a flyable magnitude.
#[derive(Clone, Copy, Debug)]
pub struct F(pub f32);

impl PartialEq for F {
    fn eq(&self, other: &Self) -> bool {
        self.0.to_bits() == other.0.to_bits()
    }
}

impl<'a> Arbitrary<'a> for F {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let tag: u8 = u.arbitrary()?;
        Ok(F(match tag {
            0..=31 => f32::from_bits(u.arbitrary()?),
            32..=63 => SPECIAL_FLOATS[usize::from(u.arbitrary::<u8>()?) % SPECIAL_FLOATS.len()],
            64..=159 => f32::from(u.arbitrary::<i16>()?) * 0.01,
            160..=223 => f32::from(u.arbitrary::<i16>()?),
            224..=255 => u.arbitrary::<i32>()? as f32,
        }))
    }
}

/// An aircraft id: a small one (0..=9, so that registrations and phases meet), this aircraft's own
/// id, or any byte.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Id {
    /// `n % 10`.
    Small(u8),
    /// The id the state was initialised with (1 before any `init`).
    Own,
    /// Any byte.
    Raw(u8),
}

impl<'a> Arbitrary<'a> for Id {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let tag: u8 = u.arbitrary()?;
        Ok(match tag {
            0..=0x7F => Id::Small(tag % 10),
            0x80..=0xBF => Id::Own,
            _ => Id::Raw(u.arbitrary()?),
        })
    }
}

/// A time argument, relative to the harness's clock (which starts at 0 and may wrap).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Time {
    /// The clock as it is.
    Same,
    /// Advance the clock, then use it.
    Advance(u16),
    /// The clock minus this, without moving it (a delayed or reordered message).
    Back(u16),
    /// Set the clock.
    Set(u32),
    /// Set the clock this far before the wrap (`u32::MAX - n`).
    NearWrap(u16),
}

impl<'a> Arbitrary<'a> for Time {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let tag: u8 = u.arbitrary()?;
        Ok(match tag % 5 {
            0 => Time::Same,
            1 => Time::Advance(u.arbitrary()?),
            2 => Time::Back(u.arbitrary()?),
            3 => Time::Set(u.arbitrary()?),
            _ => Time::NearWrap(u.arbitrary()?),
        })
    }
}

/// How a pointer argument is passed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Ptr {
    /// A valid, aligned pointer.
    Valid,
    /// NULL.
    Null,
    /// One byte past an aligned buffer.
    Misaligned,
}

impl<'a> Arbitrary<'a> for Ptr {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let tag: u8 = u.arbitrary()?;
        Ok(match tag {
            0..=0xEF => Ptr::Valid,
            0xF0..=0xF7 => Ptr::Null,
            _ => Ptr::Misaligned,
        })
    }
}

/// A direction `s`: mostly `+1` or `-1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dir(pub i32);

impl<'a> Arbitrary<'a> for Dir {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let tag: u8 = u.arbitrary()?;
        Ok(Dir(match tag % 4 {
            0 => 1,
            1 => -1,
            2 => 0,
            _ => u.arbitrary()?,
        }))
    }
}

/// Interesting `u32` values (timeouts, neighbour counts, flags, statuses).
pub const SPECIAL_U32: [u32; 12] = [
    0,
    1,
    2,
    8,
    9,
    12,
    13,
    1500,
    600_000,
    600_001,
    u32::MAX,
    0x8000_0000,
];

/// A `u32` argument: a byte, a `u16`, any value or a special one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct U(pub u32);

impl<'a> Arbitrary<'a> for U {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let tag: u8 = u.arbitrary()?;
        Ok(U(match tag % 4 {
            0 => u32::from(u.arbitrary::<u8>()?),
            1 => u32::from(u.arbitrary::<u16>()?),
            2 => u.arbitrary()?,
            _ => SPECIAL_U32[usize::from(u.arbitrary::<u8>()?) % SPECIAL_U32.len()],
        }))
    }
}

/// A configuration: the default with some fields replaced (decoded from a `u16` mask whose bit `i`
/// says that field `i` follows).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConfigIn {
    /// `radius_m`.
    pub radius: F,
    /// `gain_k`.
    pub k: F,
    /// `gain_ke`.
    pub ke: F,
    /// `gain_kn`.
    pub kn: F,
    /// `direction`.
    pub direction: Dir,
    /// `roll_max_rad`.
    pub roll: F,
    /// `timeout_ms`.
    pub timeout: U,
    /// `max_neighbors`.
    pub max_neighbors: U,
    /// `predict_phase`.
    pub predict: U,
}

fn field<'a, T: Arbitrary<'a>>(
    u: &mut Unstructured<'a>,
    mask: u16,
    bit: u32,
    default: T,
) -> Result<T> {
    if mask & (1 << bit) != 0 {
        u.arbitrary()
    } else {
        Ok(default)
    }
}

impl ConfigIn {
    /// The default configuration (the paper's flight).
    pub fn default_config() -> Self {
        let d = Config::default();
        ConfigIn {
            radius: F(d.radius_m),
            k: F(d.gain_k),
            ke: F(d.gain_ke),
            kn: F(d.gain_kn),
            direction: Dir(d.direction),
            roll: F(d.roll_max_rad),
            timeout: U(d.timeout_ms),
            max_neighbors: U(d.max_neighbors),
            predict: U(d.predict_phase),
        }
    }

    /// The C struct.
    pub fn to_config(&self) -> Config {
        Config {
            radius_m: self.radius.0,
            gain_k: self.k.0,
            gain_ke: self.ke.0,
            gain_kn: self.kn.0,
            direction: self.direction.0,
            roll_max_rad: self.roll.0,
            timeout_ms: self.timeout.0,
            max_neighbors: self.max_neighbors.0,
            predict_phase: self.predict.0,
        }
    }

    /// The mask that says which fields differ from the default (what [`encode`] writes).
    fn canonical_mask(&self) -> u16 {
        let d = Self::default_config();
        let differs = [
            self.radius != d.radius,
            self.k != d.k,
            self.ke != d.ke,
            self.kn != d.kn,
            self.direction != d.direction,
            self.roll != d.roll,
            self.timeout != d.timeout,
            self.max_neighbors != d.max_neighbors,
            self.predict != d.predict,
        ];
        differs
            .iter()
            .enumerate()
            .fold(0, |m, (i, &x)| if x { m | (1 << i) } else { m })
    }
}

impl<'a> Arbitrary<'a> for ConfigIn {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let d = Self::default_config();
        let mask: u16 = u.arbitrary()?;
        Ok(ConfigIn {
            radius: field(u, mask, 0, d.radius)?,
            k: field(u, mask, 1, d.k)?,
            ke: field(u, mask, 2, d.ke)?,
            kn: field(u, mask, 3, d.kn)?,
            direction: field(u, mask, 4, d.direction)?,
            roll: field(u, mask, 5, d.roll)?,
            timeout: field(u, mask, 6, d.timeout)?,
            max_neighbors: field(u, mask, 7, d.max_neighbors)?,
            predict: field(u, mask, 8, d.predict)?,
        })
    }
}

/// Plain GVF gains: the default (ke = kn = 1, s = +1, 0.7 rad) with fields replaced per `mask`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfParamsIn {
    /// `gain_ke`.
    pub ke: F,
    /// `gain_kn`.
    pub kn: F,
    /// `direction`.
    pub direction: Dir,
    /// `roll_max_rad`.
    pub roll: F,
}

impl GvfParamsIn {
    /// ke = kn = 1, clockwise, 0.7 rad.
    pub const DEFAULT: GvfParamsIn = GvfParamsIn {
        ke: F(1.0),
        kn: F(1.0),
        direction: Dir(1),
        roll: F(0.7),
    };

    fn to_params(self) -> GvfParams {
        GvfParams {
            gain_ke: self.ke.0,
            gain_kn: self.kn.0,
            direction: self.direction.0,
            roll_max_rad: self.roll.0,
        }
    }
}

impl<'a> Arbitrary<'a> for GvfParamsIn {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let d = Self::DEFAULT;
        let mask = u16::from(u.arbitrary::<u8>()?);
        Ok(GvfParamsIn {
            ke: field(u, mask, 0, d.ke)?,
            kn: field(u, mask, 1, d.kn)?,
            direction: field(u, mask, 2, d.direction)?,
            roll: field(u, mask, 3, d.roll)?,
        })
    }
}

/// An aircraft state estimate.
#[derive(Clone, Copy, Debug, PartialEq, Arbitrary)]
pub struct VehicleIn {
    /// East `[m]`.
    pub east: F,
    /// North `[m]`.
    pub north: F,
    /// Velocity east `[m/s]`.
    pub v_east: F,
    /// Velocity north `[m/s]`.
    pub v_north: F,
    /// Pitch `[rad]`.
    pub pitch: F,
}

impl VehicleIn {
    fn to_vehicle(self) -> Vehicle {
        Vehicle {
            position_east_m: self.east.0,
            position_north_m: self.north.0,
            velocity_east_mps: self.v_east.0,
            velocity_north_mps: self.v_north.0,
            pitch_rad: self.pitch.0,
        }
    }

    fn floats(&self) -> [f32; 5] {
        [
            self.east.0,
            self.north.0,
            self.v_east.0,
            self.v_north.0,
            self.pitch.0,
        ]
    }

    /// Finite, positions within 100 km, velocities within 1000 m/s and the pitch within a
    /// quarter-turn.
    fn in_range(&self) -> bool {
        self.floats().iter().all(|x| x.is_finite())
            && self.east.0.abs() <= 100_000.0
            && self.north.0.abs() <= 100_000.0
            && self.v_east.0.abs() <= 1000.0
            && self.v_north.0.abs() <= 1000.0
            && self.pitch.0.abs() <= std::f32::consts::FRAC_PI_2
    }
}

/// An ellipse.
#[derive(Clone, Copy, Debug, PartialEq, Arbitrary)]
pub struct EllipseIn {
    /// Centre east `[m]`.
    pub cx: F,
    /// Centre north `[m]`.
    pub cy: F,
    /// Semi-axis a `[m]`.
    pub a: F,
    /// Semi-axis b `[m]`.
    pub b: F,
    /// Rotation `[rad]`.
    pub alpha: F,
}

/// One C-ABI call and its arguments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Op {
    /// `gvf_dcf_init`.
    Init {
        /// `state`.
        state: Ptr,
        /// `own_id`.
        own: Id,
        /// `*config`.
        config: ConfigIn,
        /// `config`.
        config_ptr: Ptr,
    },
    /// `gvf_dcf_set_config`.
    SetConfig {
        /// `state`.
        state: Ptr,
        /// `*config`.
        config: ConfigIn,
        /// `config`.
        config_ptr: Ptr,
    },
    /// `gvf_dcf_get_config`.
    GetConfig {
        /// `state`.
        state: Ptr,
        /// `config_out`.
        out: Ptr,
    },
    /// `gvf_dcf_register_neighbor`.
    Register {
        /// `state`.
        state: Ptr,
        /// `neighbor_id`.
        id: Id,
        /// `sigma_rad`.
        sigma: F,
    },
    /// `gvf_dcf_clear_neighbors`.
    Clear {
        /// `state`.
        state: Ptr,
    },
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
    },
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
    },
    /// `gvf_dcf_step`.
    Step {
        /// `state`.
        state: Ptr,
        /// `input->vehicle`.
        vehicle: VehicleIn,
        /// `input->center_east_m`.
        cx: F,
        /// `input->center_north_m`.
        cy: F,
        /// `input->now_ms`.
        time: Time,
        /// `input`.
        input_ptr: Ptr,
        /// `output_out`.
        out: Ptr,
    },
    /// `gvf_dcf_neighbor_count`.
    Count {
        /// `state`.
        state: Ptr,
        /// `count_out`.
        out: Ptr,
    },
    /// `gvf_dcf_get_neighbor`.
    GetNeighbor {
        /// `state`.
        state: Ptr,
        /// `index`.
        index: U,
        /// `now_ms`.
        time: Time,
        /// `info_out`.
        out: Ptr,
    },
    /// `gvf_dcf_gvf_circle`.
    Circle {
        /// `*params`.
        params: GvfParamsIn,
        /// `params`.
        params_ptr: Ptr,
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
        /// `output_out`.
        out: Ptr,
    },
    /// `gvf_dcf_gvf_ellipse`.
    Ellipse {
        /// `*params`.
        params: GvfParamsIn,
        /// `params`.
        params_ptr: Ptr,
        /// `*ellipse`.
        ellipse: EllipseIn,
        /// `ellipse`.
        ellipse_ptr: Ptr,
        /// `*vehicle`.
        vehicle: VehicleIn,
        /// `vehicle`.
        vehicle_ptr: Ptr,
        /// `output_out`.
        out: Ptr,
    },
    /// `gvf_dcf_confinement_radius`.
    Confinement {
        /// `*config`.
        config: ConfigIn,
        /// `config`.
        config_ptr: Ptr,
        /// `neighbors`.
        neighbors: U,
        /// `radius_out`.
        out: Ptr,
    },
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
    },
    /// `gvf_dcf_status_name`.
    StatusName {
        /// `status` (as `i32`).
        status: U,
    },
    /// `gvf_dcf_config_default`.
    ConfigDefault {
        /// `config_out`.
        out: Ptr,
    },
}

/// Number of [`Op`] kinds (the tag byte is taken modulo this).
pub const OP_KINDS: u8 = 16;

impl<'a> Arbitrary<'a> for Op {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let tag: u8 = u.arbitrary()?;
        Ok(match tag % OP_KINDS {
            0 => Op::Init {
                state: u.arbitrary()?,
                own: u.arbitrary()?,
                config: u.arbitrary()?,
                config_ptr: u.arbitrary()?,
            },
            1 => Op::SetConfig {
                state: u.arbitrary()?,
                config: u.arbitrary()?,
                config_ptr: u.arbitrary()?,
            },
            2 => Op::GetConfig {
                state: u.arbitrary()?,
                out: u.arbitrary()?,
            },
            3 => Op::Register {
                state: u.arbitrary()?,
                id: u.arbitrary()?,
                sigma: u.arbitrary()?,
            },
            4 => Op::Clear {
                state: u.arbitrary()?,
            },
            5 => Op::RegTable {
                state: u.arbitrary()?,
                ac: u.arbitrary()?,
                nei: u.arbitrary()?,
                sigma: u.arbitrary()?,
            },
            6 => Op::Receive {
                state: u.arbitrary()?,
                id: u.arbitrary()?,
                theta: u.arbitrary()?,
                time: u.arbitrary()?,
            },
            7 => Op::Step {
                state: u.arbitrary()?,
                vehicle: u.arbitrary()?,
                cx: u.arbitrary()?,
                cy: u.arbitrary()?,
                time: u.arbitrary()?,
                input_ptr: u.arbitrary()?,
                out: u.arbitrary()?,
            },
            8 => Op::Count {
                state: u.arbitrary()?,
                out: u.arbitrary()?,
            },
            9 => Op::GetNeighbor {
                state: u.arbitrary()?,
                index: u.arbitrary()?,
                time: u.arbitrary()?,
                out: u.arbitrary()?,
            },
            10 => Op::Circle {
                params: u.arbitrary()?,
                params_ptr: u.arbitrary()?,
                cx: u.arbitrary()?,
                cy: u.arbitrary()?,
                radius: u.arbitrary()?,
                vehicle: u.arbitrary()?,
                vehicle_ptr: u.arbitrary()?,
                out: u.arbitrary()?,
            },
            11 => Op::Ellipse {
                params: u.arbitrary()?,
                params_ptr: u.arbitrary()?,
                ellipse: u.arbitrary()?,
                ellipse_ptr: u.arbitrary()?,
                vehicle: u.arbitrary()?,
                vehicle_ptr: u.arbitrary()?,
                out: u.arbitrary()?,
            },
            12 => Op::Confinement {
                config: u.arbitrary()?,
                config_ptr: u.arbitrary()?,
                neighbors: u.arbitrary()?,
                out: u.arbitrary()?,
            },
            13 => Op::Velocity {
                speed: u.arbitrary()?,
                course: u.arbitrary()?,
                east_out: u.arbitrary()?,
                north_out: u.arbitrary()?,
            },
            14 => Op::StatusName {
                status: u.arbitrary()?,
            },
            _ => Op::ConfigDefault {
                out: u.arbitrary()?,
            },
        })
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

// ------------------------------------------------------------------------------------------------
// Encoding (the inverse of the decoding, for seeds)
// ------------------------------------------------------------------------------------------------

/// Writes calls in the byte format [`decode_ops`] reads (floats as raw bits, `u32`s as raw values).
#[derive(Default)]
pub struct Encoder {
    /// The bytes so far.
    pub bytes: Vec<u8>,
}

impl Encoder {
    fn u8(&mut self, v: u8) {
        self.bytes.push(v);
    }
    fn u16(&mut self, v: u16) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    fn u32(&mut self, v: u32) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    fn f(&mut self, v: F) {
        self.u8(0);
        self.u32(v.0.to_bits());
    }
    fn id(&mut self, v: Id) {
        match v {
            Id::Small(n) => self.u8(n % 10),
            Id::Own => self.u8(0x80),
            Id::Raw(n) => {
                self.u8(0xC0);
                self.u8(n);
            }
        }
    }
    fn time(&mut self, v: Time) {
        match v {
            Time::Same => self.u8(0),
            Time::Advance(d) => {
                self.u8(1);
                self.u16(d);
            }
            Time::Back(d) => {
                self.u8(2);
                self.u16(d);
            }
            Time::Set(t) => {
                self.u8(3);
                self.u32(t);
            }
            Time::NearWrap(d) => {
                self.u8(4);
                self.u16(d);
            }
        }
    }
    fn ptr(&mut self, v: Ptr) {
        self.u8(match v {
            Ptr::Valid => 0,
            Ptr::Null => 0xF0,
            Ptr::Misaligned => 0xF8,
        });
    }
    fn dir(&mut self, v: Dir) {
        match v.0 {
            1 => self.u8(0),
            -1 => self.u8(1),
            0 => self.u8(2),
            s => {
                self.u8(3);
                self.u32(s as u32);
            }
        }
    }
    fn uval(&mut self, v: U) {
        self.u8(2);
        self.u32(v.0);
    }
    fn config(&mut self, c: &ConfigIn) {
        let mask = c.canonical_mask();
        self.u16(mask);
        let bit = |i: u32| mask & (1 << i) != 0;
        if bit(0) {
            self.f(c.radius);
        }
        if bit(1) {
            self.f(c.k);
        }
        if bit(2) {
            self.f(c.ke);
        }
        if bit(3) {
            self.f(c.kn);
        }
        if bit(4) {
            self.dir(c.direction);
        }
        if bit(5) {
            self.f(c.roll);
        }
        if bit(6) {
            self.uval(c.timeout);
        }
        if bit(7) {
            self.uval(c.max_neighbors);
        }
        if bit(8) {
            self.uval(c.predict);
        }
    }
    fn params(&mut self, p: &GvfParamsIn) {
        self.u8(0x0F);
        self.f(p.ke);
        self.f(p.kn);
        self.dir(p.direction);
        self.f(p.roll);
    }
    fn vehicle(&mut self, v: &VehicleIn) {
        for x in [v.east, v.north, v.v_east, v.v_north, v.pitch] {
            self.f(x);
        }
    }

    /// Appends one call.
    pub fn op(&mut self, op: &Op) {
        match *op {
            Op::Init {
                state,
                own,
                config,
                config_ptr,
            } => {
                self.u8(0);
                self.ptr(state);
                self.id(own);
                self.config(&config);
                self.ptr(config_ptr);
            }
            Op::SetConfig {
                state,
                config,
                config_ptr,
            } => {
                self.u8(1);
                self.ptr(state);
                self.config(&config);
                self.ptr(config_ptr);
            }
            Op::GetConfig { state, out } => {
                self.u8(2);
                self.ptr(state);
                self.ptr(out);
            }
            Op::Register { state, id, sigma } => {
                self.u8(3);
                self.ptr(state);
                self.id(id);
                self.f(sigma);
            }
            Op::Clear { state } => {
                self.u8(4);
                self.ptr(state);
            }
            Op::RegTable {
                state,
                ac,
                nei,
                sigma,
            } => {
                self.u8(5);
                self.ptr(state);
                self.id(ac);
                self.id(nei);
                self.u16(sigma as u16);
            }
            Op::Receive {
                state,
                id,
                theta,
                time,
            } => {
                self.u8(6);
                self.ptr(state);
                self.id(id);
                self.f(theta);
                self.time(time);
            }
            Op::Step {
                state,
                vehicle,
                cx,
                cy,
                time,
                input_ptr,
                out,
            } => {
                self.u8(7);
                self.ptr(state);
                self.vehicle(&vehicle);
                self.f(cx);
                self.f(cy);
                self.time(time);
                self.ptr(input_ptr);
                self.ptr(out);
            }
            Op::Count { state, out } => {
                self.u8(8);
                self.ptr(state);
                self.ptr(out);
            }
            Op::GetNeighbor {
                state,
                index,
                time,
                out,
            } => {
                self.u8(9);
                self.ptr(state);
                self.uval(index);
                self.time(time);
                self.ptr(out);
            }
            Op::Circle {
                params,
                params_ptr,
                cx,
                cy,
                radius,
                vehicle,
                vehicle_ptr,
                out,
            } => {
                self.u8(10);
                self.params(&params);
                self.ptr(params_ptr);
                self.f(cx);
                self.f(cy);
                self.f(radius);
                self.vehicle(&vehicle);
                self.ptr(vehicle_ptr);
                self.ptr(out);
            }
            Op::Ellipse {
                params,
                params_ptr,
                ellipse,
                ellipse_ptr,
                vehicle,
                vehicle_ptr,
                out,
            } => {
                self.u8(11);
                self.params(&params);
                self.ptr(params_ptr);
                for x in [ellipse.cx, ellipse.cy, ellipse.a, ellipse.b, ellipse.alpha] {
                    self.f(x);
                }
                self.ptr(ellipse_ptr);
                self.vehicle(&vehicle);
                self.ptr(vehicle_ptr);
                self.ptr(out);
            }
            Op::Confinement {
                config,
                config_ptr,
                neighbors,
                out,
            } => {
                self.u8(12);
                self.config(&config);
                self.ptr(config_ptr);
                self.uval(neighbors);
                self.ptr(out);
            }
            Op::Velocity {
                speed,
                course,
                east_out,
                north_out,
            } => {
                self.u8(13);
                self.f(speed);
                self.f(course);
                self.ptr(east_out);
                self.ptr(north_out);
            }
            Op::StatusName { status } => {
                self.u8(14);
                self.uval(status);
            }
            Op::ConfigDefault { out } => {
                self.u8(15);
                self.ptr(out);
            }
        }
    }
}

/// The bytes that decode to `ops`.
pub fn encode_ops(ops: &[Op]) -> Vec<u8> {
    let mut e = Encoder::default();
    for op in ops {
        e.op(op);
    }
    e.bytes
}

// ------------------------------------------------------------------------------------------------
// The harness
// ------------------------------------------------------------------------------------------------

/// What the harness knows the state must hold (after a successful `init`).
#[derive(Clone, Debug)]
struct Model {
    own_id: u8,
    config: Config,
    /// Registered neighbours in slot order, with the time of their last phase.
    neighbors: Vec<(u8, Option<u32>)>,
}

/// An aligned scratch buffer for misaligned pointers (one byte in).
#[repr(C, align(16))]
struct Scratch([u8; 512]);

/// The calls' common state: the caller-owned `gvf_dcf_state`, the clock, and the model.
pub struct Harness {
    state: State,
    /// `None` while the state holds bytes the harness did not make through `init` (an uninitialised
    /// or corrupted state): then only the contract's model-free checks apply.
    model: Option<Model>,
    /// `true` when the state is known to be uninitialised (all zero, never passed through `init`).
    known_uninit: bool,
    clock: u32,
    scratch: Box<Scratch>,
}

fn fail(op: &Op, what: std::fmt::Arguments) -> ! {
    panic!("contract violated by {op:?}: {what}");
}

macro_rules! ensure {
    ($op:expr, $cond:expr, $($fmt:tt)+) => {
        if !$cond {
            fail($op, format_args!($($fmt)+));
        }
    };
}

/// The bytes of a plain-data value (every type of the C ABI is `#[repr(C)]` without implicit padding:
/// the header's `_Static_assert`s on the sizes and tests/c/api_test.c say so).
fn bytes_of<T>(value: &T) -> &[u8] {
    // SAFETY: T is one of the ABI's plain-data types, all of whose bytes are initialised.
    unsafe { std::slice::from_raw_parts((value as *const T).cast::<u8>(), size_of::<T>()) }
}

/// A value of a plain-data type with every byte set to the sentinel.
fn sentinel<T>() -> T {
    let mut v = MaybeUninit::<T>::uninit();
    // SAFETY: every bit pattern is a valid value of the ABI's plain-data types (u8/u32/i32/f32 fields).
    unsafe {
        v.as_mut_ptr().write_bytes(SENTINEL, 1);
        v.assume_init()
    }
}

fn is_sentinel<T>(value: &T) -> bool {
    bytes_of(value).iter().all(|&b| b == SENTINEL)
}

const DOCUMENTED: std::ops::RangeInclusive<i32> = GVF_DCF_STATUS_OK..=GVF_DCF_STATUS_EMPTY_SLOT;

fn written(status: i32) -> bool {
    status == GVF_DCF_STATUS_OK || status == GVF_DCF_STATUS_DEGENERATE
}

fn in_range(x: f32, lo: f32, hi: f32) -> bool {
    x >= lo && x <= hi
}

/// The configuration's fields are finite and inside the ranges the header documents.
fn config_valid(c: &Config) -> bool {
    in_range(c.radius_m, 1.0, 10_000.0)
        && in_range(c.gain_k, 0.0, 1000.0)
        && in_range(c.gain_ke, 0.0, 100.0)
        && in_range(c.gain_kn, 0.0, 100.0)
        && (c.direction == 1 || c.direction == -1)
        && c.roll_max_rad > 0.0
        && c.roll_max_rad <= 1.5
        && c.timeout_ms <= 600_000
        && c.max_neighbors <= MAX_NEIGHBORS as u32
        && c.predict_phase <= 1
}

fn config_finite(c: &Config) -> bool {
    [c.radius_m, c.gain_k, c.gain_ke, c.gain_kn, c.roll_max_rad]
        .iter()
        .all(|x| x.is_finite())
}

fn config_bits(c: &Config) -> [u32; 9] {
    [
        c.radius_m.to_bits(),
        c.gain_k.to_bits(),
        c.gain_ke.to_bits(),
        c.gain_kn.to_bits(),
        c.direction as u32,
        c.roll_max_rad.to_bits(),
        c.timeout_ms,
        c.max_neighbors,
        c.predict_phase,
    ]
}

/// `r - pi k n` computed in `f64` (the library computes it in `f32`; the checks allow for that).
fn inner_radius(c: &Config, n: usize) -> f64 {
    f64::from(c.radius_m) - std::f64::consts::PI * f64::from(c.gain_k) * n as f64
}

/// Margin for comparisons with the library's `f32` arithmetic on values of magnitude `scale`.
fn tol(scale: f64) -> f64 {
    1e-5 * scale.abs().max(1.0)
}

/// The confinement condition holds for `n` neighbours, clearly (`Some(true)`), clearly not
/// (`Some(false)`), or too close to call against `f32` rounding (`None`).
fn confinement(c: &Config, n: usize) -> Option<bool> {
    let inner = inner_radius(c, n);
    let t = tol(f64::from(c.radius_m));
    if inner >= f64::from(MIN_AXIS_M) + t {
        Some(true)
    } else if inner < f64::from(MIN_AXIS_M) - t {
        Some(false)
    } else {
        None
    }
}

fn gvf_params_valid(p: &GvfParams) -> bool {
    in_range(p.gain_ke, 0.0, 100.0)
        && in_range(p.gain_kn, 0.0, 100.0)
        && (p.direction == 1 || p.direction == -1)
        && p.roll_max_rad > 0.0
        && p.roll_max_rad <= 1.5
}

fn center_valid(x: f32, y: f32) -> bool {
    x.is_finite() && y.is_finite() && x.abs() <= 100_000.0 && y.abs() <= 100_000.0
}

fn angle_ok(x: f32) -> bool {
    // The documented range is (-pi, pi]; -pi itself is the same angle and is accepted here.
    x.is_finite() && (-PI..=PI).contains(&x)
}

/// Checks a tracker output: finite, the roll within its limit, the safe command when degenerate.
fn check_gvf_output(op: &Op, status: i32, out: &GvfOutput, roll_max: f32) {
    let fields = [
        out.roll_setpoint_rad,
        out.error,
        out.omega_rad_s,
        out.omega_d_rad_s,
        out.heading_error,
        out.n_norm,
        out.t_norm,
    ];
    ensure!(
        op,
        fields.iter().all(|x| x.is_finite()),
        "non-finite output {out:?}"
    );
    ensure!(
        op,
        out.roll_setpoint_rad.abs() <= roll_max,
        "roll {} beyond its limit {roll_max}",
        out.roll_setpoint_rad
    );
    ensure!(
        op,
        out.n_norm >= 0.0 && out.t_norm >= 0.0,
        "negative norms {out:?}"
    );
    if status == GVF_DCF_STATUS_DEGENERATE {
        ensure!(
            op,
            out.roll_setpoint_rad == 0.0 && out.omega_rad_s == 0.0,
            "the safe command is wings level: {out:?}"
        );
    }
}

impl Default for Harness {
    fn default() -> Self {
        Self::new()
    }
}

impl Harness {
    /// A harness whose state is all zero, as a C `static gvf_dcf_state` before `gvf_dcf_init`.
    pub fn new() -> Self {
        Harness {
            // SAFETY: all-zero bytes are a valid (uninitialised) gvf_dcf_state.
            state: unsafe { std::mem::zeroed() },
            model: None,
            known_uninit: true,
            clock: 0,
            scratch: Box::new(Scratch([SENTINEL; 512])),
        }
    }

    /// A harness whose state holds `bytes` (a corrupted or foreign state); with `magic` its first
    /// four bytes say "initialised", so that the calls get past that check.
    pub fn with_raw_state(bytes: &[u8], magic: bool) -> Self {
        let mut h = Self::new();
        let n = bytes.len().min(size_of::<State>());
        // SAFETY: any byte pattern is a valid gvf_dcf_state (plain data); n is within it.
        unsafe {
            std::ptr::copy_nonoverlapping(
                bytes.as_ptr(),
                (&mut h.state as *mut State).cast::<u8>(),
                n,
            );
        }
        if magic {
            let tag = 0x4756_4644u32.to_ne_bytes();
            // SAFETY: the first four bytes of the state are its u32 magic.
            unsafe {
                std::ptr::copy_nonoverlapping(
                    tag.as_ptr(),
                    (&mut h.state as *mut State).cast::<u8>(),
                    4,
                );
            }
        }
        h.known_uninit = false;
        h
    }

    /// Runs every call of `data` (at most `limit`).
    pub fn run_bytes(&mut self, data: &[u8], limit: usize) {
        for op in decode_ops(data, limit) {
            self.run(&op);
        }
    }

    fn own_id(&self) -> u8 {
        self.model.as_ref().map_or(1, |m| m.own_id)
    }

    fn resolve(&self, id: Id) -> u8 {
        match id {
            Id::Small(n) => n,
            Id::Own => self.own_id(),
            Id::Raw(n) => n,
        }
    }

    fn time(&mut self, t: Time) -> u32 {
        match t {
            Time::Same => self.clock,
            Time::Advance(d) => {
                self.clock = self.clock.wrapping_add(u32::from(d));
                self.clock
            }
            Time::Back(d) => self.clock.wrapping_sub(u32::from(d)),
            Time::Set(v) => {
                self.clock = v;
                v
            }
            Time::NearWrap(d) => {
                self.clock = u32::MAX - u32::from(d);
                self.clock
            }
        }
    }

    fn state_ptr(&mut self, p: Ptr) -> *mut State {
        match p {
            Ptr::Valid => &mut self.state,
            Ptr::Null => std::ptr::null_mut(),
            Ptr::Misaligned => self.misaligned(),
        }
    }

    fn misaligned<T>(&mut self) -> *mut T {
        // SAFETY: one byte into a 512-byte buffer; never dereferenced by a correct library.
        unsafe { self.scratch.0.as_mut_ptr().add(1).cast::<T>() }
    }

    /// A pointer to `value` (or NULL, or misaligned) as the call takes it.
    fn arg<T>(&mut self, p: Ptr, value: &mut T) -> *mut T {
        match p {
            Ptr::Valid => value,
            Ptr::Null => std::ptr::null_mut(),
            Ptr::Misaligned => self.misaligned(),
        }
    }

    /// Checks made after every call: the status, the untouched scratch buffer, the NULL rule, and
    /// the state left unchanged by a refusal.
    fn common(&self, op: &Op, status: i32, ptrs: &[Ptr], before: &State, mutating: bool) {
        ensure!(
            op,
            DOCUMENTED.contains(&status),
            "undocumented status {status}"
        );
        ensure!(
            op,
            self.scratch.0.iter().all(|&b| b == SENTINEL),
            "wrote through a misaligned pointer"
        );
        if ptrs.iter().any(|&p| p != Ptr::Valid) {
            ensure!(
                op,
                status == GVF_DCF_STATUS_NULL_POINTER,
                "NULL/misaligned pointer gave {status}"
            );
        } else {
            ensure!(
                op,
                status != GVF_DCF_STATUS_NULL_POINTER,
                "NULL_POINTER for valid pointers"
            );
        }
        if !mutating || status != GVF_DCF_STATUS_OK {
            ensure!(
                op,
                bytes_of(before) == bytes_of(&self.state),
                "state changed although the call {} (status {status})",
                if mutating {
                    "was refused"
                } else {
                    "only reads it"
                }
            );
        }
    }

    /// For calls on the state with valid pointers: NOT_INITIALIZED exactly when it is known to be.
    fn check_init_status(&self, op: &Op, status: i32, ptrs_valid: bool) -> bool {
        if !ptrs_valid {
            return false;
        }
        if self.known_uninit {
            ensure!(
                op,
                status == GVF_DCF_STATUS_NOT_INITIALIZED,
                "uninitialised state gave {status}"
            );
            return false;
        }
        if self.model.is_some() {
            ensure!(
                op,
                status != GVF_DCF_STATUS_NOT_INITIALIZED,
                "initialised state reported NOT_INITIALIZED"
            );
        }
        self.model.is_some()
    }

    /// Checks the whole model against what the library reports (after every call, in model mode).
    fn verify_model(&mut self, op: &Op) {
        let Some(model) = self.model.clone() else {
            return;
        };
        let before = self.state;
        let mut config: Config = sentinel();
        // SAFETY: valid pointers to live values.
        let st = unsafe { gvf_dcf_get_config(&self.state, &mut config) };
        ensure!(op, st == GVF_DCF_STATUS_OK, "get_config gave {st}");
        ensure!(
            op,
            config_bits(&config) == config_bits(&model.config),
            "config {config:?}, expected {:?}",
            model.config
        );
        ensure!(
            op,
            config_valid(&config),
            "stored config invalid {config:?}"
        );
        let mut count: u8 = SENTINEL;
        // SAFETY: valid pointers to live values.
        let st = unsafe { gvf_dcf_neighbor_count(&self.state, &mut count) };
        ensure!(op, st == GVF_DCF_STATUS_OK, "neighbor_count gave {st}");
        let n = model.neighbors.len();
        ensure!(
            op,
            usize::from(count) == n,
            "{count} neighbours, expected {n}"
        );
        ensure!(
            op,
            count as u32 <= config.max_neighbors,
            "{count} neighbours over max_neighbors {}",
            config.max_neighbors
        );
        if n > 0 {
            ensure!(
                op,
                confinement(&config, n) != Some(false),
                "r - pi k N = {} < 1 m with {n} neighbours",
                inner_radius(&config, n)
            );
        }
        ensure!(
            op,
            bytes_of(&before) == bytes_of(&self.state),
            "a read changed the state"
        );
    }

    /// Makes one call and checks its contract.
    pub fn run(&mut self, op: &Op) {
        self.run_unverified(op);
        self.verify_model(op);
    }

    #[allow(clippy::too_many_lines)]
    fn run_unverified(&mut self, op: &Op) {
        let before = self.state;
        match *op {
            Op::Init {
                state,
                own,
                config,
                config_ptr,
            } => {
                let own = self.resolve(own);
                let mut c = config.to_config();
                let sp = self.state_ptr(state);
                let cp = self.arg(config_ptr, &mut c);
                // SAFETY: valid, NULL or misaligned pointers: the library checks them.
                let st = unsafe { gvf_dcf_init(sp, own, cp) };
                self.common(op, st, &[state, config_ptr], &before, true);
                if state != Ptr::Valid || config_ptr != Ptr::Valid {
                    return;
                }
                let valid = config_valid(&c);
                if own != 0 && valid {
                    ensure!(op, st == GVF_DCF_STATUS_OK, "valid init refused: {st}");
                } else {
                    ensure!(op, st != GVF_DCF_STATUS_OK, "invalid init accepted");
                    if own != 0 {
                        let expected = if config_finite(&c) {
                            GVF_DCF_STATUS_INVALID_CONFIG
                        } else {
                            GVF_DCF_STATUS_NOT_FINITE
                        };
                        ensure!(op, st == expected, "init gave {st}, expected {expected}");
                    } else if valid {
                        ensure!(op, st == GVF_DCF_STATUS_INVALID_ID, "own id 0 gave {st}");
                    }
                }
                if st == GVF_DCF_STATUS_OK {
                    self.model = Some(Model {
                        own_id: own,
                        config: c,
                        neighbors: Vec::new(),
                    });
                    self.known_uninit = false;
                }
            }
            Op::SetConfig {
                state,
                config,
                config_ptr,
            } => {
                let mut c = config.to_config();
                let sp = self.state_ptr(state);
                let cp = self.arg(config_ptr, &mut c);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_set_config(sp, cp) };
                self.common(op, st, &[state, config_ptr], &before, true);
                let valid_ptrs = state == Ptr::Valid && config_ptr == Ptr::Valid;
                if !self.check_init_status(op, st, valid_ptrs) {
                    return;
                }
                let Some(model) = self.model.as_mut() else {
                    return;
                };
                let n = model.neighbors.len();
                if !config_valid(&c) {
                    let expected = if config_finite(&c) {
                        GVF_DCF_STATUS_INVALID_CONFIG
                    } else {
                        GVF_DCF_STATUS_NOT_FINITE
                    };
                    ensure!(
                        op,
                        st == expected,
                        "set_config gave {st}, expected {expected}"
                    );
                } else {
                    let full = n > c.max_neighbors as usize;
                    let conf = if n == 0 {
                        Some(true)
                    } else {
                        confinement(&c, n)
                    };
                    match (full, conf) {
                        (false, Some(true)) => {
                            ensure!(
                                op,
                                st == GVF_DCF_STATUS_OK,
                                "valid set_config refused: {st}"
                            )
                        }
                        (true, Some(true)) => {
                            ensure!(
                                op,
                                st == GVF_DCF_STATUS_TABLE_FULL,
                                "gave {st}, not TABLE_FULL"
                            )
                        }
                        (false, Some(false)) => ensure!(
                            op,
                            st == GVF_DCF_STATUS_CONFINEMENT,
                            "gave {st}, not CONFINEMENT"
                        ),
                        (true, Some(false)) => ensure!(
                            op,
                            st == GVF_DCF_STATUS_TABLE_FULL || st == GVF_DCF_STATUS_CONFINEMENT,
                            "gave {st}"
                        ),
                        (false, None) => ensure!(
                            op,
                            st == GVF_DCF_STATUS_OK || st == GVF_DCF_STATUS_CONFINEMENT,
                            "gave {st}"
                        ),
                        (true, None) => ensure!(
                            op,
                            st == GVF_DCF_STATUS_TABLE_FULL || st == GVF_DCF_STATUS_CONFINEMENT,
                            "gave {st}"
                        ),
                    }
                }
                if st == GVF_DCF_STATUS_OK {
                    model.config = c;
                }
            }
            Op::GetConfig { state, out } => {
                let mut o: Config = sentinel();
                let sp = self.state_ptr(state);
                let op_ = self.arg(out, &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_get_config(sp, op_) };
                self.common(op, st, &[state, out], &before, false);
                if !written(st) {
                    ensure!(op, is_sentinel(&o), "output written on {st}");
                }
                if self.check_init_status(op, st, state == Ptr::Valid && out == Ptr::Valid) {
                    ensure!(op, st == GVF_DCF_STATUS_OK, "get_config gave {st}");
                }
            }
            Op::Register { state, id, sigma } => {
                let id = self.resolve(id);
                let sp = self.state_ptr(state);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_register_neighbor(sp, id, sigma.0) };
                self.common(op, st, &[state], &before, true);
                if self.check_init_status(op, st, state == Ptr::Valid) {
                    self.check_register(op, st, id, sigma.0);
                }
            }
            Op::Clear { state } => {
                let sp = self.state_ptr(state);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_clear_neighbors(sp) };
                self.common(op, st, &[state], &before, true);
                if self.check_init_status(op, st, state == Ptr::Valid) {
                    ensure!(op, st == GVF_DCF_STATUS_OK, "clear gave {st}");
                    if let Some(m) = self.model.as_mut() {
                        m.neighbors.clear();
                    }
                }
            }
            Op::RegTable {
                state,
                ac,
                nei,
                sigma,
            } => {
                let (ac, nei) = (self.resolve(ac), self.resolve(nei));
                let sp = self.state_ptr(state);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_handle_reg_table(sp, ac, nei, sigma) };
                self.common(op, st, &[state], &before, true);
                if self.check_init_status(op, st, state == Ptr::Valid) {
                    if ac != self.own_id() {
                        ensure!(op, st == GVF_DCF_STATUS_NOT_ADDRESSED, "gave {st}");
                    } else if nei == 0 {
                        ensure!(op, st == GVF_DCF_STATUS_OK, "clearing gave {st}");
                        if let Some(m) = self.model.as_mut() {
                            m.neighbors.clear();
                        }
                    } else {
                        let sigma_rad = f32::from(sigma) * (PI / 1800.0);
                        self.check_register(op, st, nei, sigma_rad);
                    }
                }
            }
            Op::Receive {
                state,
                id,
                theta,
                time,
            } => {
                let id = self.resolve(id);
                let now = self.time(time);
                let sp = self.state_ptr(state);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_receive_phase(sp, id, theta.0, now) };
                self.common(op, st, &[state], &before, true);
                if self.check_init_status(op, st, state == Ptr::Valid) {
                    let m = self.model.as_mut().expect("model mode");
                    let slot = m.neighbors.iter_mut().find(|(n, _)| id != 0 && *n == id);
                    match (theta.0.is_finite(), slot) {
                        (true, Some(slot)) => {
                            ensure!(op, st == GVF_DCF_STATUS_OK, "phase refused: {st}");
                            slot.1 = Some(now);
                        }
                        (true, None) => {
                            ensure!(op, st == GVF_DCF_STATUS_UNKNOWN_NEIGHBOR, "gave {st}")
                        }
                        (false, Some(_)) => {
                            ensure!(op, st == GVF_DCF_STATUS_NOT_FINITE, "gave {st}")
                        }
                        (false, None) => ensure!(
                            op,
                            st == GVF_DCF_STATUS_NOT_FINITE
                                || st == GVF_DCF_STATUS_UNKNOWN_NEIGHBOR,
                            "gave {st}"
                        ),
                    }
                }
            }
            Op::Step {
                state,
                vehicle,
                cx,
                cy,
                time,
                input_ptr,
                out,
            } => {
                let now = self.time(time);
                let mut input = TickInput {
                    vehicle: vehicle.to_vehicle(),
                    center_east_m: cx.0,
                    center_north_m: cy.0,
                    now_ms: now,
                };
                let mut o: TickOutput = sentinel();
                let sp = self.state_ptr(state);
                let ip = self.arg(input_ptr, &mut input);
                let op_ = self.arg(out, &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_step(sp, ip, op_) };
                self.common(op, st, &[state, input_ptr, out], &before, false);
                if !written(st) {
                    ensure!(op, is_sentinel(&o), "output written on {st}");
                }
                let valid_ptrs =
                    state == Ptr::Valid && input_ptr == Ptr::Valid && out == Ptr::Valid;
                let in_range = vehicle.in_range() && center_valid(cx.0, cy.0);
                if valid_ptrs && !self.known_uninit {
                    if !in_range {
                        ensure!(op, !written(st), "out-of-range tick accepted");
                    } else if self.model.is_some() {
                        ensure!(op, written(st), "in-range tick refused: {st}");
                    }
                } else {
                    self.check_init_status(op, st, valid_ptrs);
                }
                if written(st) {
                    self.check_step_output(op, st, &input, &o);
                }
            }
            Op::Count { state, out } => {
                // A `uint8_t *` cannot be misaligned: one byte into the scratch buffer is valid.
                let out = if out == Ptr::Misaligned {
                    Ptr::Valid
                } else {
                    out
                };
                let mut o: u8 = SENTINEL;
                let sp = self.state_ptr(state);
                let op_ = self.arg(out, &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_neighbor_count(sp, op_) };
                self.common(op, st, &[state, out], &before, false);
                if !written(st) {
                    ensure!(op, o == SENTINEL, "output written on {st}");
                }
                if self.check_init_status(op, st, state == Ptr::Valid && out == Ptr::Valid) {
                    ensure!(op, st == GVF_DCF_STATUS_OK, "count gave {st}");
                }
                if st == GVF_DCF_STATUS_OK {
                    ensure!(op, usize::from(o) <= MAX_NEIGHBORS, "count {o}");
                }
            }
            Op::GetNeighbor {
                state,
                index,
                time,
                out,
            } => {
                let now = self.time(time);
                let mut o: NeighborInfo = sentinel();
                let sp = self.state_ptr(state);
                let op_ = self.arg(out, &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_get_neighbor(sp, index.0, now, op_) };
                self.common(op, st, &[state, out], &before, false);
                if !written(st) {
                    ensure!(op, is_sentinel(&o), "output written on {st}");
                }
                if self.check_init_status(op, st, state == Ptr::Valid && out == Ptr::Valid) {
                    let m = self.model.as_ref().expect("model mode");
                    let i = index.0 as usize;
                    if i >= MAX_NEIGHBORS {
                        ensure!(op, st == GVF_DCF_STATUS_OUT_OF_RANGE, "gave {st}");
                    } else if let Some(&(id, received)) = m.neighbors.get(i) {
                        ensure!(op, st == GVF_DCF_STATUS_OK, "gave {st}");
                        ensure!(op, o.id == id, "slot {i} holds {}, expected {id}", o.id);
                        let age = received.map_or(u32::MAX, |r| now.wrapping_sub(r));
                        ensure!(
                            op,
                            o.has_phase == u8::from(received.is_some()) && o.age_ms == age,
                            "info {o:?}, expected age {age}"
                        );
                        if received.is_none() {
                            ensure!(op, o.theta_rad == 0.0, "theta before any phase {o:?}");
                        }
                    } else {
                        ensure!(op, st == GVF_DCF_STATUS_EMPTY_SLOT, "gave {st}");
                    }
                }
                if st == GVF_DCF_STATUS_OK {
                    ensure!(
                        op,
                        o.id != 0 && o.has_phase <= 1 && o.reserved == [0; 2],
                        "bad info {o:?}"
                    );
                    // A slot with non-finite angles (a corrupted table) is refused.
                    ensure!(
                        op,
                        o.sigma_rad.is_finite() && o.theta_rad.is_finite(),
                        "bad info {o:?}"
                    );
                    if self.model.is_some() {
                        ensure!(
                            op,
                            angle_ok(o.sigma_rad) && angle_ok(o.theta_rad),
                            "bad info {o:?}"
                        );
                    }
                }
            }
            Op::Circle {
                params,
                params_ptr,
                cx,
                cy,
                radius,
                vehicle,
                vehicle_ptr,
                out,
            } => {
                let mut p = params.to_params();
                let mut v = vehicle.to_vehicle();
                let mut o: GvfOutput = sentinel();
                let pp = self.arg(params_ptr, &mut p);
                let vp = self.arg(vehicle_ptr, &mut v);
                let op_ = self.arg(out, &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_gvf_circle(pp, cx.0, cy.0, radius.0, vp, op_) };
                self.common(op, st, &[params_ptr, vehicle_ptr, out], &before, false);
                if !written(st) {
                    ensure!(op, is_sentinel(&o), "output written on {st}");
                }
                let valid_ptrs = [params_ptr, vehicle_ptr, out]
                    .iter()
                    .all(|&x| x == Ptr::Valid);
                let valid = gvf_params_valid(&p)
                    && center_valid(cx.0, cy.0)
                    && in_range(radius.0, 1.0, 10_000.0)
                    && vehicle.in_range();
                if valid_ptrs {
                    ensure!(op, valid == written(st), "valid {valid} but status {st}");
                }
                if written(st) {
                    check_gvf_output(op, st, &o, p.roll_max_rad);
                }
            }
            Op::Ellipse {
                params,
                params_ptr,
                ellipse,
                ellipse_ptr,
                vehicle,
                vehicle_ptr,
                out,
            } => {
                let mut p = params.to_params();
                let mut e = EllipseParams {
                    center_east_m: ellipse.cx.0,
                    center_north_m: ellipse.cy.0,
                    a_m: ellipse.a.0,
                    b_m: ellipse.b.0,
                    alpha_rad: ellipse.alpha.0,
                };
                let mut v = vehicle.to_vehicle();
                let mut o: GvfOutput = sentinel();
                let pp = self.arg(params_ptr, &mut p);
                let ep = self.arg(ellipse_ptr, &mut e);
                let vp = self.arg(vehicle_ptr, &mut v);
                let op_ = self.arg(out, &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_gvf_ellipse(pp, ep, vp, op_) };
                let ptrs = [params_ptr, ellipse_ptr, vehicle_ptr, out];
                self.common(op, st, &ptrs, &before, false);
                if !written(st) {
                    ensure!(op, is_sentinel(&o), "output written on {st}");
                }
                let valid = gvf_params_valid(&p)
                    && center_valid(e.center_east_m, e.center_north_m)
                    && in_range(e.a_m, 1.0, 10_000.0)
                    && in_range(e.b_m, 1.0, 10_000.0)
                    && e.alpha_rad.is_finite()
                    && vehicle.in_range();
                if ptrs.iter().all(|&x| x == Ptr::Valid) {
                    ensure!(op, valid == written(st), "valid {valid} but status {st}");
                }
                if written(st) {
                    check_gvf_output(op, st, &o, p.roll_max_rad);
                }
            }
            Op::Confinement {
                config,
                config_ptr,
                neighbors,
                out,
            } => {
                let mut c = config.to_config();
                let mut o: f32 = sentinel();
                let cp = self.arg(config_ptr, &mut c);
                let op_ = self.arg(out, &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_confinement_radius(cp, neighbors.0, op_) };
                self.common(op, st, &[config_ptr, out], &before, false);
                if !written(st) {
                    ensure!(op, is_sentinel(&o), "output written on {st}");
                }
                if config_ptr == Ptr::Valid && out == Ptr::Valid {
                    let valid = config_valid(&c) && neighbors.0 as usize <= MAX_NEIGHBORS;
                    ensure!(
                        op,
                        valid == (st == GVF_DCF_STATUS_OK),
                        "valid {valid}, status {st}"
                    );
                }
                if st == GVF_DCF_STATUS_OK {
                    let expected = f64::from(c.radius_m)
                        + std::f64::consts::PI * f64::from(c.gain_k) * f64::from(neighbors.0);
                    ensure!(
                        op,
                        o.is_finite() && (f64::from(o) - expected).abs() <= tol(expected),
                        "confinement radius {o}, expected {expected}"
                    );
                }
                ensure!(
                    op,
                    st != GVF_DCF_STATUS_DEGENERATE,
                    "DEGENERATE from confinement_radius"
                );
            }
            Op::Velocity {
                speed,
                course,
                east_out,
                north_out,
            } => {
                let (mut e, mut n): (f32, f32) = (sentinel(), sentinel());
                let ep = self.arg(east_out, &mut e);
                let np = self.arg(north_out, &mut n);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_velocity_from_course(speed.0, course.0, ep, np) };
                self.common(op, st, &[east_out, north_out], &before, false);
                if st != GVF_DCF_STATUS_OK {
                    ensure!(
                        op,
                        is_sentinel(&e) && is_sentinel(&n),
                        "output written on {st}"
                    );
                }
                if east_out == Ptr::Valid && north_out == Ptr::Valid {
                    let finite = speed.0.is_finite() && course.0.is_finite();
                    let expected = if finite {
                        GVF_DCF_STATUS_OK
                    } else {
                        GVF_DCF_STATUS_NOT_FINITE
                    };
                    ensure!(op, st == expected, "gave {st}, expected {expected}");
                }
                if st == GVF_DCF_STATUS_OK {
                    let (ef, nf, sf) = (f64::from(e), f64::from(n), f64::from(speed.0));
                    ensure!(op, e.is_finite() && n.is_finite(), "non-finite velocity");
                    ensure!(
                        op,
                        ((ef * ef + nf * nf).sqrt() - sf.abs()).abs() <= 1e-5 * sf.abs() + 1e-30,
                        "|({e}, {n})| is not the speed {}",
                        speed.0
                    );
                }
            }
            Op::StatusName { status } => {
                let s = status.0 as i32;
                let name = gvf_dcf_status_name(s);
                ensure!(op, !name.is_null(), "NULL name");
                // SAFETY: documented as a static NUL-terminated string.
                let name = unsafe { CStr::from_ptr(name) }
                    .to_str()
                    .expect("ASCII name");
                ensure!(op, name.starts_with("GVF_DCF_STATUS_"), "name {name}");
                ensure!(
                    op,
                    DOCUMENTED.contains(&s) == (name != "GVF_DCF_STATUS_UNKNOWN"),
                    "status {s} named {name}"
                );
            }
            Op::ConfigDefault { out } => {
                let mut o: Config = sentinel();
                let op_ = self.arg(out, &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_config_default(op_) };
                self.common(op, st, &[out], &before, false);
                if out == Ptr::Valid {
                    ensure!(op, st == GVF_DCF_STATUS_OK, "gave {st}");
                    ensure!(
                        op,
                        o == Config::default() && config_valid(&o),
                        "default {o:?}"
                    );
                } else {
                    ensure!(op, is_sentinel(&o), "output written on {st}");
                }
            }
        }
    }

    /// The expected outcome of registering `id` with `sigma_rad` (a register call or a
    /// `DCF_REG_TABLE`), and the model's update.
    fn check_register(&mut self, op: &Op, st: i32, id: u8, sigma_rad: f32) {
        let Some(m) = self.model.as_mut() else {
            return;
        };
        let bad_id = id == 0 || id == m.own_id;
        let finite = sigma_rad.is_finite();
        let known = m.neighbors.iter().any(|&(n, _)| n == id);
        let n = m.neighbors.len();
        let room = n < (m.config.max_neighbors as usize).min(MAX_NEIGHBORS);
        let expected: &[i32] = match (bad_id, finite) {
            (true, true) => &[GVF_DCF_STATUS_INVALID_ID],
            (true, false) => &[GVF_DCF_STATUS_INVALID_ID, GVF_DCF_STATUS_NOT_FINITE],
            (false, false) => &[GVF_DCF_STATUS_NOT_FINITE],
            (false, true) if known => &[GVF_DCF_STATUS_OK],
            (false, true) => match (room, confinement(&m.config, n + 1)) {
                (true, Some(true)) => &[GVF_DCF_STATUS_OK],
                (true, Some(false)) => &[GVF_DCF_STATUS_CONFINEMENT],
                (true, None) => &[GVF_DCF_STATUS_OK, GVF_DCF_STATUS_CONFINEMENT],
                (false, Some(false) | None) => {
                    &[GVF_DCF_STATUS_TABLE_FULL, GVF_DCF_STATUS_CONFINEMENT]
                }
                (false, Some(true)) => &[GVF_DCF_STATUS_TABLE_FULL],
            },
        };
        ensure!(
            op,
            expected.contains(&st),
            "registering {id} (sigma {sigma_rad}) with {n} neighbours gave {st}, expected {expected:?}"
        );
        if st == GVF_DCF_STATUS_OK && !known {
            m.neighbors.push((id, None));
        }
    }

    /// The documented properties of a tick's output.
    fn check_step_output(&self, op: &Op, st: i32, input: &TickInput, o: &TickOutput) {
        // The configuration and the neighbour count, from the library itself (the model, where
        // there is one, has already been checked against them).
        let mut config: Config = sentinel();
        let mut count: u8 = 0;
        // SAFETY: valid pointers to live values.
        let ok = unsafe {
            gvf_dcf_get_config(&self.state, &mut config) == GVF_DCF_STATUS_OK
                && gvf_dcf_neighbor_count(&self.state, &mut count) == GVF_DCF_STATUS_OK
        };
        ensure!(
            op,
            ok,
            "a tick succeeded on a state whose config cannot be read"
        );
        ensure!(
            op,
            [o.radius_command_m, o.formation_u_m, o.theta_rad]
                .iter()
                .chain(o.neighbor_error_rad.iter())
                .all(|x| x.is_finite()),
            "non-finite output {o:?}"
        );
        if !config_valid(&config) {
            // Only a corrupted state holds an invalid configuration. The tick checks the fields
            // that bound the command (direction, roll limit) and refuses non-finite results; the
            // rest is not validated per tick, so finiteness and the roll limit are what is promised.
            ensure!(
                op,
                self.model.is_none(),
                "invalid config {config:?} in a model state"
            );
            ensure!(
                op,
                (config.direction == 1 || config.direction == -1)
                    && config.roll_max_rad > 0.0
                    && config.roll_max_rad <= 1.5,
                "a tick succeeded with direction {} and roll limit {}",
                config.direction,
                config.roll_max_rad
            );
            check_gvf_output(op, st, &o.gvf, config.roll_max_rad);
            return;
        }
        check_gvf_output(op, st, &o.gvf, config.roll_max_rad);
        let n = usize::from(count);
        let r = f64::from(config.radius_m);
        let margin = std::f64::consts::PI * f64::from(config.gain_k) * n as f64;
        let rc = f64::from(o.radius_command_m);
        let t = tol(r + margin);
        ensure!(
            op,
            rc >= r - margin - t && rc <= r + margin + t,
            "radius command {rc} outside [{}, {}] (N = {n})",
            r - margin,
            r + margin
        );
        ensure!(op, angle_ok(o.theta_rad), "theta {}", o.theta_rad);
        // A corrupted table with a free slot between neighbours: the tick may stop at the free slot
        // (finding 2 of the fuzz report), so only `<=` holds without the model.
        let count_ok = if self.model.is_some() {
            usize::from(o.neighbor_count) == n
        } else {
            usize::from(o.neighbor_count) <= n
        };
        ensure!(
            op,
            count_ok && o.fresh_count <= o.neighbor_count,
            "counts {} fresh of {} (N = {n})",
            o.fresh_count,
            o.neighbor_count
        );
        ensure!(op, o.reserved == 0, "reserved {:?}", o.reserved);
        ensure!(
            op,
            usize::from(o.neighbor_fresh_mask) < 1 << usize::from(o.neighbor_count),
            "fresh mask {:#x} beyond {} neighbours",
            o.neighbor_fresh_mask,
            o.neighbor_count
        );
        let mut fresh = 0;
        let mut sum = 0.0f64;
        for i in 0..MAX_NEIGHBORS {
            let (e, f) = (
                o.neighbor_error_rad[i],
                o.neighbor_fresh_mask & (1 << i) != 0,
            );
            ensure!(op, angle_ok(e), "error {e} outside (-pi, pi]");
            if f {
                fresh += 1;
                sum += f64::from(e);
                let mut info: NeighborInfo = sentinel();
                // SAFETY: valid pointers to live values.
                let st =
                    unsafe { gvf_dcf_get_neighbor(&self.state, i as u32, input.now_ms, &mut info) };
                ensure!(
                    op,
                    st == GVF_DCF_STATUS_OK && info.age_ms <= config.timeout_ms,
                    "fresh neighbour {i}: status {st}, aged {} ms",
                    info.age_ms
                );
            } else {
                ensure!(op, e == 0.0, "error {e} for a neighbour not used");
            }
        }
        ensure!(op, fresh == o.fresh_count, "fresh flags vs count");
        let s = f64::from(config.direction);
        let u = -s * f64::from(config.gain_k) * sum;
        ensure!(
            op,
            (f64::from(o.formation_u_m) - u).abs() <= tol(margin),
            "u = {}, expected -s k sum(e) = {u}",
            o.formation_u_m
        );
        if let Some(m) = &self.model {
            // Freshness slot by slot; the commanded radius r + u, clamped.
            for i in 0..MAX_NEIGHBORS {
                let received = m.neighbors.get(i).and_then(|&(_, r)| r);
                let age = received.map_or(u32::MAX, |r| input.now_ms.wrapping_sub(r));
                let expect_fresh = received.is_some() && age <= config.timeout_ms;
                let fresh = o.neighbor_fresh_mask & (1 << i) != 0;
                ensure!(
                    op,
                    fresh == expect_fresh,
                    "slot {i} fresh {fresh} expected {expect_fresh}"
                );
            }
            let fresh_margin =
                std::f64::consts::PI * f64::from(config.gain_k) * f64::from(o.fresh_count);
            let clamped =
                (r + f64::from(o.formation_u_m)).clamp(r - fresh_margin, r + fresh_margin);
            ensure!(
                op,
                (rc - clamped).abs() <= t,
                "radius command {rc}, expected clamp(r + u) = {clamped}"
            );
            ensure!(op, rc >= 1.0 - t, "radius command {rc} below 1 m");
        }
        let v = &input.vehicle;
        let theta = (f64::from(v.position_north_m) - f64::from(input.center_north_m))
            .atan2(f64::from(v.position_east_m) - f64::from(input.center_east_m));
        let d = (theta - f64::from(o.theta_rad)).rem_euclid(std::f64::consts::TAU);
        let d = d.min(std::f64::consts::TAU - d);
        // f32 subtraction of the centre loses up to half an ulp of 100 km: allow for it at the
        // distance the aircraft is from the centre.
        let dist = (f64::from(v.position_north_m) - f64::from(input.center_north_m))
            .hypot(f64::from(v.position_east_m) - f64::from(input.center_east_m));
        ensure!(
            op,
            d <= 1e-5 + 0.02 / dist.max(1e-30),
            "theta {} vs atan2 {theta}",
            o.theta_rad
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn encoding_round_trips() {
        for (name, ops) in crate::seeds::all() {
            let bytes = encode_ops(&ops);
            assert_eq!(decode_ops(&bytes, usize::MAX), ops, "seed {name}");
        }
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
}

pub mod seeds;

/// The bytes of the state after running `ops` on a fresh harness (for the raw-state seeds).
pub fn state_after(ops: &[Op]) -> Vec<u8> {
    let mut h = Harness::new();
    for op in ops {
        h.run(op);
    }
    bytes_of(&h.state).to_vec()
}
