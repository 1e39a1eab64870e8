//! The arguments of the calls and their decoding from arbitrary bytes (the `arbitrary` crate):
//! floats, ids, times, pointers, `struct_size`s and the C structs a call takes.

use crate::PI;
use crate::abi::{MAX_WIND_RATIO, WIND_MAX_DT_S, Wind};
use arbitrary::{Arbitrary, Result, Unstructured};
use gvf_dcf::{Config, GvfParams, Vehicle};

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

/// The `struct_size` a caller stores in a versioned struct (`gvf_dcf::Versioned`): this version's
/// size, or a wrong one (a struct nobody initialised, or one from another version of the header).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Size {
    /// `T::STRUCT_SIZE`.
    Right,
    /// 0 (a zeroed, uninitialised struct).
    Zero,
    /// `T::STRUCT_SIZE - 4` (an older, shorter version).
    Minus4,
    /// `T::STRUCT_SIZE + 4` (a newer, longer version).
    Plus4,
    /// Any value (may happen to be the right one).
    Raw(u32),
}

impl Size {
    /// The value stored for a struct whose size is `right`.
    pub fn value(self, right: u32) -> u32 {
        match self {
            Size::Right => right,
            Size::Zero => 0,
            Size::Minus4 => right.wrapping_sub(4),
            Size::Plus4 => right.wrapping_add(4),
            Size::Raw(v) => v,
        }
    }
}

/// How a pointer to a versioned struct (one with `struct_size` first) is passed: valid, with the
/// `struct_size` the caller stored in it, NULL, or misaligned. One byte, as [`Ptr`]'s, of which
/// 0xE0..=0xEF (1 in 16) choose a wrong size; 0xEC..=0xEF are followed by the raw `u32` size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Buf {
    /// A valid, aligned pointer to a struct holding this size.
    Valid(Size),
    /// NULL.
    Null,
    /// One byte past an aligned buffer.
    Misaligned,
}

impl Buf {
    /// A valid pointer to a correctly initialised struct.
    pub const OK: Buf = Buf::Valid(Size::Right);

    /// The pointer alone.
    pub fn ptr(self) -> Ptr {
        match self {
            Buf::Valid(_) => Ptr::Valid,
            Buf::Null => Ptr::Null,
            Buf::Misaligned => Ptr::Misaligned,
        }
    }
}

impl<'a> Arbitrary<'a> for Buf {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let tag: u8 = u.arbitrary()?;
        Ok(match tag {
            0..=0xDF => Buf::Valid(Size::Right),
            0xE0..=0xE3 => Buf::Valid(Size::Zero),
            0xE4..=0xE7 => Buf::Valid(Size::Minus4),
            0xE8..=0xEB => Buf::Valid(Size::Plus4),
            0xEC..=0xEF => Buf::Valid(Size::Raw(u.arbitrary()?)),
            0xF0..=0xF7 => Buf::Null,
            _ => Buf::Misaligned,
        })
    }
}

/// A versioned struct the `gvf_dcf_*_init` / `_default` functions initialise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// `gvf_dcf_config_default`.
    Config,
    /// `gvf_dcf_gvf_params_default`.
    GvfParams,
    /// `gvf_dcf_ellipse_init`.
    Ellipse,
    /// `gvf_dcf_tick_input_init`.
    TickInput,
    /// `gvf_dcf_tick_output_init`.
    TickOutput,
    /// `gvf_dcf_gvf_output_init`.
    GvfOutput,
    /// `gvf_dcf_neighbor_info_init`.
    NeighborInfo,
    /// `gvf_dcf_wind_init` (index 7: added after the first seven, whose indices stay).
    Wind,
}

impl Kind {
    /// Every kind, in the order of their encoding.
    pub const ALL: [Kind; 8] = [
        Kind::Config,
        Kind::GvfParams,
        Kind::Ellipse,
        Kind::TickInput,
        Kind::TickOutput,
        Kind::GvfOutput,
        Kind::NeighborInfo,
        Kind::Wind,
    ];
}

impl<'a> Arbitrary<'a> for Kind {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let tag: u8 = u.arbitrary()?;
        Ok(Kind::ALL[usize::from(tag) % Kind::ALL.len()])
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
pub const SPECIAL_U32: [u32; 13] = [
    0,
    1,
    2,
    8,
    9,
    12,
    13,
    14,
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
            ..Config::default()
        }
    }

    /// The mask that says which fields differ from the default (what [`crate::encode`] writes).
    pub(crate) fn canonical_mask(&self) -> u16 {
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

    pub(crate) fn to_params(self) -> GvfParams {
        GvfParams {
            gain_ke: self.ke.0,
            gain_kn: self.kn.0,
            direction: self.direction.0,
            roll_max_rad: self.roll.0,
            ..GvfParams::default()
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
    pub(crate) fn to_vehicle(self) -> Vehicle {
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
    pub(crate) fn in_range(&self) -> bool {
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

/// Interesting aspects `b / a` for `gvf_dcf_set_ellipse`: the documented limits
/// (`GVF_DCF_MIN_ASPECT`, `GVF_DCF_MAX_ASPECT`) and one ulp either side, the circle, and ratios that
/// are not exact in `f32`.
pub const SPECIAL_ASPECTS: [f32; 16] = [
    0.05,
    0.049999997,
    0.050000004,
    20.0,
    19.999998,
    20.000002,
    1.0,
    0.99999994,
    1.0000001,
    0.5,
    2.0,
    0.1,
    0.33333334,
    0.6666667,
    3.0,
    10.0,
];

/// The second semi-axis `b_m` of a `gvf_dcf_set_ellipse` call: a value of its own, or the first
/// semi-axis times an aspect (so that the aspect limits are met).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Axis {
    /// `b_m` itself.
    Abs(F),
    /// `b_m = a_m * aspect`, in `f32`.
    Times(F),
}

impl Axis {
    /// `b_m` for the first semi-axis `a_m`.
    pub fn value(self, a_m: f32) -> f32 {
        match self {
            Axis::Abs(b) => b.0,
            Axis::Times(q) => a_m * q.0,
        }
    }
}

impl<'a> Arbitrary<'a> for Axis {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let tag: u8 = u.arbitrary()?;
        Ok(match tag {
            0..=0x9F => Axis::Abs(u.arbitrary()?),
            0xA0..=0xDF => Axis::Times(F(
                SPECIAL_ASPECTS[usize::from(u.arbitrary::<u8>()?) % SPECIAL_ASPECTS.len()]
            )),
            _ => Axis::Times(u.arbitrary()?),
        })
    }
}

/// A float argument with a documented range `[0, limit]` (the wind bound, the phase gate, the
/// estimator's time step), so that the fuzzer meets the range and its ends often: a share of the
/// limit, the limits themselves and one ulp either side, or any [`F`]. One tag byte: 0..=0x7F a
/// share (the next byte over 200: up to 1.275 times the limit), 0x80..=0x9F a special value (the
/// next byte), 0xA0..=0xFF an [`F`] (what [`crate::encode`] writes).
fn bounded(u: &mut Unstructured<'_>, limit: f32) -> Result<f32> {
    let tag: u8 = u.arbitrary()?;
    Ok(match tag {
        0..=0x7F => limit * (f32::from(u.arbitrary::<u8>()?) / 200.0),
        0x80..=0x9F => {
            let specials = [
                0.0,
                -0.0,
                limit,
                limit.next_up(),
                limit.next_down(),
                f32::from_bits(1),
                -f32::from_bits(1),
                0.5 * limit,
            ];
            specials[usize::from(u.arbitrary::<u8>()?) % specials.len()]
        }
        _ => F::arbitrary(u)?.0,
    })
}

/// The bound of `gvf_dcf_set_wind_bound`, `|w| / v` in `[0, GVF_DCF_MAX_WIND_RATIO]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ratio(pub F);

impl<'a> Arbitrary<'a> for Ratio {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        Ok(Ratio(F(bounded(u, MAX_WIND_RATIO)?)))
    }
}

/// The phase gate of `gvf_dcf_set_link`, in `[0, pi]` `[rad]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gate(pub F);

impl<'a> Arbitrary<'a> for Gate {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        Ok(Gate(F(bounded(u, PI)?)))
    }
}

/// The time step of `gvf_dcf_wind_estimator_update`, in `(0, GVF_DCF_WIND_MAX_DT_S]` `[s]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dt(pub F);

impl<'a> Arbitrary<'a> for Dt {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        Ok(Dt(F(bounded(u, WIND_MAX_DT_S)?)))
    }
}

/// The latency of `gvf_dcf_set_link` `[ms]`: a value, or the configuration's timeout (the bound
/// when it is below `GVF_DCF_MAX_LATENCY_MS`) or one more.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Latency {
    /// This value.
    Value(U),
    /// The timeout of the state's configuration (as `gvf_dcf_get_config` reads it; 1500 when it
    /// cannot).
    Timeout,
    /// That timeout plus one.
    TimeoutPlus1,
}

impl<'a> Arbitrary<'a> for Latency {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let tag: u8 = u.arbitrary()?;
        Ok(match tag {
            0..=0xBF => {
                // Often within GVF_DCF_MAX_LATENCY_MS (10 s) and its end.
                match tag % 4 {
                    0 => Latency::Value(U(u32::from(u.arbitrary::<u16>()?) % 10_002)),
                    1 => Latency::Value(U(
                        [0, 1, 9_999, 10_000, 10_001][usize::from(u.arbitrary::<u8>()?) % 5]
                    )),
                    _ => Latency::Value(u.arbitrary()?),
                }
            }
            0xC0..=0xDF => Latency::Timeout,
            _ => Latency::TimeoutPlus1,
        })
    }
}

/// A wind as `gvf_dcf_set_wind` takes it (and as the estimator laps fly it).
#[derive(Clone, Copy, Debug, PartialEq, Arbitrary)]
pub struct WindIn {
    /// `east_mps`.
    pub east: F,
    /// `north_mps`.
    pub north: F,
    /// `airspeed_mps`.
    pub airspeed: F,
}

impl WindIn {
    /// The C struct (its `struct_size` this version's).
    pub fn to_wind(self) -> Wind {
        Wind {
            east_mps: self.east.0,
            north_mps: self.north.0,
            airspeed_mps: self.airspeed.0,
            ..Wind::default()
        }
    }
}

/// One or more laps of ground-velocity samples for the wind estimator (a harness call that makes
/// `count` calls of `gvf_dcf_wind_estimator_update`): an aircraft at `airspeed` in the wind
/// (`east`, `north`), its heading (clockwise from north) starting at `heading` and turning by
/// `turn` per sample, every sample `dt` after the previous one. Noise-free: the samples lie on
/// the circle the estimator fits, so its estimate is known.
#[derive(Clone, Copy, Debug, PartialEq, Arbitrary)]
pub struct LapIn {
    /// The wind and the airspeed.
    pub wind: WindIn,
    /// `dt_s` of every sample.
    pub dt: Dt,
    /// The first heading `[rad]`.
    pub heading: F,
    /// The turn per sample `[rad]`.
    pub turn: F,
    /// The number of samples.
    pub count: u8,
}

/// The arguments of a tick (`gvf_dcf_step`, `gvf_dcf_step_ellipse`, `gvf_dcf_step_wind`).
#[derive(Clone, Copy, Debug, PartialEq, Arbitrary)]
pub struct TickArgs {
    /// `state`.
    pub state: Ptr,
    /// `input->vehicle`.
    pub vehicle: VehicleIn,
    /// `input->center_east_m`.
    pub cx: F,
    /// `input->center_north_m`.
    pub cy: F,
    /// `input->now_ms`.
    pub time: Time,
    /// `input` (and its `struct_size`).
    pub input_ptr: Buf,
    /// `output_out` (and its `struct_size`).
    pub out: Buf,
}
