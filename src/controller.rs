//! The per-tick controller that the autopilot calls, and the plain-data types it shares with C.
//!
//! Every type here is `#[repr(C)]` plain data (the C header names them `gvf_dcf_*`). The state is owned
//! by the caller; nothing is global. Frames and signs are those of [`crate::gvf`] and
//! [`crate::formation`].

use nalgebra::Vector2;

use crate::curve::{
    CircleFamily, ClosedCurve, EllipseFamily, MAX_WIND_RATIO, SHAPE_CIRCLE, SHAPE_ELLIPSE, Shape,
    WindBound, WindCircleFamily, confinement_holds_with, confinement_margin_m,
    confinement_radius_m,
};
use crate::error::Error;
use crate::formation::{
    FormationParams, MAX_NEIGHBORS, NeighborInfo, NeighborTable, ReceiveParams, formation_step_into,
};
use crate::gvf::{
    Degenerate, DegenerateKind, Direction, GvfCommand, GvfGains, Kinematics, normalize_bounded,
    track_with_velocity,
};
use crate::level_set::{AlignedEllipse, MIN_AXIS_M, inverse_square, to_ellipse_axes};
use crate::math::{all_finite, checked_div, sin_cos};
use crate::versioned::versioned;
pub use crate::versioned::{Versioned, check_size};

/// Largest nominal radius accepted `[m]`.
pub const MAX_RADIUS_M: f32 = 10_000.0;
/// Largest formation gain `k` accepted `[m/rad]`.
pub const MAX_GAIN_K: f32 = 1_000.0;
/// Largest `ke` and `kn` accepted.
pub const MAX_GVF_GAIN: f32 = 100.0;
/// Largest roll limit accepted `[rad]` (about 86 degrees).
pub const MAX_ROLL_RAD: f32 = 1.5;
/// Largest phase timeout accepted `[ms]` (ten minutes: far below the `u32` clock's half range).
pub const MAX_TIMEOUT_MS: u32 = 600_000;
/// Largest magnitude of a position coordinate (aircraft or centre) accepted `[m]`.
pub const MAX_POSITION_M: f32 = 100_000.0;
/// Largest magnitude of a ground-velocity component accepted `[m/s]`.
pub const MAX_SPEED_MPS: f32 = 1_000.0;
/// Largest magnitude of the pitch accepted: a quarter-turn, the range of the Euler pitch angle that
/// Paparazzi's state interface gives (`stateGetNedToBodyEulers_f()->theta`) `[rad]`.
pub const MAX_PITCH_RAD: f32 = core::f32::consts::FRAC_PI_2;

/// Largest configured link latency accepted `[ms]`.
pub const MAX_LATENCY_MS: u32 = 10_000;

/// Marks an initialised [`State`] (`"GVFD"`).
const STATE_MAGIC: u32 = 0x4756_4644;

versioned!(
    Config,
    GvfParams,
    EllipseParams,
    GvfOutput,
    TickInput,
    TickOutput,
    Wind,
);

/// Formation and tracker configuration (the airframe's `DCF_*` defines and the GCS settings).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Config {
    /// `sizeof(struct gvf_dcf_config)`, as `gvf_dcf_config_default` sets it; any other value is refused with
    /// `GVF_DCF_STATUS_STRUCT_SIZE` `[bytes]`.
    pub struct_size: u32,
    /// Nominal circle radius `r`, in `[1, 10000]` `[m]`.
    pub radius_m: f32,
    /// Formation gain `k`, in `[0, 1000]`; 0 turns the formation off `[m/rad]`.
    pub gain_k: f32,
    /// Vector-field gain `ke`, in `[0, 100]` (dimensionless).
    pub gain_ke: f32,
    /// Alignment gain `kn`, in `[0, 100]` `[1/s]`.
    pub gain_kn: f32,
    /// Direction `s`: `+1` clockwise, `-1` counter-clockwise (seen from above).
    pub direction: i32,
    /// Roll set point limit, in `(0, 1.5]` `[rad]`.
    pub roll_max_rad: f32,
    /// A neighbour's phase older than this is left out, at most 600000 `[ms]`.
    pub timeout_ms: u32,
    /// Largest number of neighbours the table takes, in `[0, GVF_DCF_MAX_NEIGHBORS]`.
    pub max_neighbors: u32,
    /// 1: predict each neighbour's phase forward by its age at the nominal rate `-s v / r`;
    /// 0: use phases as received (upstream's behaviour).
    pub predict_phase: u32,
}

impl Default for Config {
    /// The paper's flight: r = 80 m, k = 10, ke = kn = 1, clockwise, 0.7 rad of roll, upstream's
    /// 1500 ms timeout and 4 neighbours, phase prediction on.
    fn default() -> Self {
        Config {
            struct_size: Self::STRUCT_SIZE,
            radius_m: 80.0,
            gain_k: 10.0,
            gain_ke: 1.0,
            gain_kn: 1.0,
            direction: 1,
            roll_max_rad: 0.7,
            timeout_ms: 1500,
            max_neighbors: 4,
            predict_phase: 1,
        }
    }
}

fn in_range(value: f32, low: f32, high: f32) -> bool {
    value >= low && value <= high
}

impl Config {
    /// Checks the struct size and every field against its documented range.
    pub fn validate(&self) -> Result<(), Error> {
        self.check_struct_size()?;
        if !all_finite(&[
            self.radius_m,
            self.gain_k,
            self.gain_ke,
            self.gain_kn,
            self.roll_max_rad,
        ]) {
            return Err(Error::NotFinite);
        }
        let valid = in_range(self.radius_m, MIN_AXIS_M, MAX_RADIUS_M)
            && in_range(self.gain_k, 0.0, MAX_GAIN_K)
            && in_range(self.gain_ke, 0.0, MAX_GVF_GAIN)
            && in_range(self.gain_kn, 0.0, MAX_GVF_GAIN)
            && self.timeout_ms <= MAX_TIMEOUT_MS
            && self.max_neighbors as usize <= MAX_NEIGHBORS
            && self.predict_phase <= 1;
        if !valid {
            return Err(Error::InvalidConfig);
        }
        self.command_gains().map(|_| ())
    }

    /// The phase rate per unit ground speed on the nominal member of `curve`,
    /// `-s / (1000 L(r))` with `L` the curve's length per radian of phase `[rad/ms / (m/s)]` (a
    /// neighbour on a circle of radius `r` at speed `v` moves by `-s v / r` rad/s), or 0 with
    /// prediction off.
    fn phase_rate_per_mps<C: ClosedCurve>(&self, curve: &C) -> f32 {
        let s = Direction::from_sign(self.direction).map_or(0.0, Direction::sign);
        if self.predict_phase == 0 {
            0.0
        } else {
            checked_div(-s, curve.metres_per_rad(self.radius_m) * 1000.0).unwrap_or(0.0)
        }
    }

    /// The tracker's gains, after checking the part of [`Config::validate`] that bounds the command
    /// itself: the direction is `+-1` and the roll limit in `(0, 1.5]` (NaN fails both). The tick
    /// checks these again (a state overwritten by hand must not shape the command).
    #[inline]
    fn command_gains(&self) -> Result<GvfGains, Error> {
        let direction = Direction::from_sign(self.direction).ok_or(Error::InvalidConfig)?;
        // (0, 1.5] as bit patterns: from the smallest positive float up to 1.5's; zero, negative
        // values and NaN fall outside.
        let roll_bits = self.roll_max_rad.to_bits().wrapping_sub(1);
        if roll_bits >= MAX_ROLL_RAD.to_bits() {
            return Err(Error::InvalidConfig);
        }
        Ok(GvfGains {
            ke: self.gain_ke,
            kn_per_s: self.gain_kn,
            direction,
            roll_max_rad: self.roll_max_rad,
        })
    }
}

/// What the aircraft's state estimate gives the tracker.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vehicle {
    /// Position east of the flight-plan origin `[m]`.
    pub position_east_m: f32,
    /// Position north of the flight-plan origin `[m]`.
    pub position_north_m: f32,
    /// Ground velocity east `[m/s]` (`stateGetSpeedEnu_f()->x`, or `v sin(course)`).
    pub velocity_east_mps: f32,
    /// Ground velocity north `[m/s]` (`stateGetSpeedEnu_f()->y`, or `v cos(course)`).
    pub velocity_north_mps: f32,
    /// Pitch, in `[-pi/2, pi/2]` (Paparazzi's Euler pitch) `[rad]`.
    pub pitch_rad: f32,
}

/// `true` when `value` is finite and `|value| <= limit` (`limit` finite and non-negative).
///
/// For non-negative floats the bit patterns are ordered like the values, and NaN and the
/// infinities lie above every finite value; shifting the sign bit out compares magnitudes, so one
/// integer comparison checks "finite and within the limit".
#[inline]
fn finite_within(value: f32, limit: f32) -> bool {
    value.to_bits() << 1 <= limit.to_bits() << 1
}

impl Vehicle {
    fn validate(&self) -> Result<Kinematics, Error> {
        let in_limits = finite_within(self.position_east_m, MAX_POSITION_M)
            & finite_within(self.position_north_m, MAX_POSITION_M)
            & finite_within(self.velocity_east_mps, MAX_SPEED_MPS)
            & finite_within(self.velocity_north_mps, MAX_SPEED_MPS)
            // A float comparison (NaN fails it), the one the roll's cosine makes again: the
            // compiler merges the two.
            & (self.pitch_rad.abs() <= MAX_PITCH_RAD);
        if !in_limits {
            return Err(self.refusal());
        }
        Ok(Kinematics {
            position: Vector2::new(self.position_east_m, self.position_north_m),
            velocity: Vector2::new(self.velocity_east_mps, self.velocity_north_mps),
            pitch_rad: self.pitch_rad,
        })
    }

    /// Why [`Vehicle::validate`] refused: a NaN or infinite value first, else a value out of range.
    #[cold]
    fn refusal(&self) -> Error {
        let values = [
            self.position_east_m,
            self.position_north_m,
            self.velocity_east_mps,
            self.velocity_north_mps,
            self.pitch_rad,
        ];
        if all_finite(&values) {
            Error::OutOfRange
        } else {
            Error::NotFinite
        }
    }
}

/// Gains of a plain GVF orbit (no formation).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfParams {
    /// `sizeof(struct gvf_dcf_gvf_params)`, as `gvf_dcf_gvf_params_default` sets it; any other value is refused with
    /// `GVF_DCF_STATUS_STRUCT_SIZE` `[bytes]`.
    pub struct_size: u32,
    /// Vector-field gain `ke`, in `[0, 100]`.
    pub gain_ke: f32,
    /// Alignment gain `kn`, in `[0, 100]` `[1/s]`.
    pub gain_kn: f32,
    /// Direction `s`: `+1` clockwise, `-1` counter-clockwise.
    pub direction: i32,
    /// Roll set point limit, in `(0, 1.5]` `[rad]`.
    pub roll_max_rad: f32,
}

impl Default for GvfParams {
    /// The gains of [`Config::default`]: ke = kn = 1, clockwise, 0.7 rad of roll.
    fn default() -> Self {
        let config = Config::default();
        GvfParams {
            struct_size: Self::STRUCT_SIZE,
            gain_ke: config.gain_ke,
            gain_kn: config.gain_kn,
            direction: config.direction,
            roll_max_rad: config.roll_max_rad,
        }
    }
}

impl GvfParams {
    fn gains(&self) -> Result<GvfGains, Error> {
        if !all_finite(&[self.gain_ke, self.gain_kn, self.roll_max_rad]) {
            return Err(Error::NotFinite);
        }
        let direction = Direction::from_sign(self.direction).ok_or(Error::InvalidConfig)?;
        let valid = in_range(self.gain_ke, 0.0, MAX_GVF_GAIN)
            && in_range(self.gain_kn, 0.0, MAX_GVF_GAIN)
            && self.roll_max_rad > 0.0
            && self.roll_max_rad <= MAX_ROLL_RAD;
        if !valid {
            return Err(Error::InvalidConfig);
        }
        Ok(GvfGains {
            ke: self.gain_ke,
            kn_per_s: self.gain_kn,
            direction,
            roll_max_rad: self.roll_max_rad,
        })
    }
}

/// An ellipse to orbit: centre (ENU), semi-axes, clockwise rotation.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EllipseParams {
    /// `sizeof(struct gvf_dcf_ellipse)`, as `gvf_dcf_ellipse_init` sets it; any other value is refused with
    /// `GVF_DCF_STATUS_STRUCT_SIZE` `[bytes]`.
    pub struct_size: u32,
    /// Centre east `[m]`.
    pub center_east_m: f32,
    /// Centre north `[m]`.
    pub center_north_m: f32,
    /// Semi-axis along east before rotation, in `[1, 10000]` `[m]`.
    pub a_m: f32,
    /// Semi-axis along north before rotation, in `[1, 10000]` `[m]`.
    pub b_m: f32,
    /// Clockwise rotation `[rad]`.
    pub alpha_rad: f32,
}

impl Default for EllipseParams {
    /// Zero centre, axes and rotation (the axes must be set: 0 m is refused).
    fn default() -> Self {
        EllipseParams {
            struct_size: Self::STRUCT_SIZE,
            center_east_m: 0.0,
            center_north_m: 0.0,
            a_m: 0.0,
            b_m: 0.0,
            alpha_rad: 0.0,
        }
    }
}

/// The tracker's output (what Paparazzi's `GVF` telemetry shows, and the roll set point).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfOutput {
    /// `sizeof(struct gvf_dcf_gvf_output)`, as `gvf_dcf_gvf_output_init` sets it (the library writes it in a tick output); any other value is refused with
    /// `GVF_DCF_STATUS_STRUCT_SIZE` `[bytes]`.
    pub struct_size: u32,
    /// Roll set point, positive right wing down, within the roll limit `[rad]`.
    pub roll_setpoint_rad: f32,
    /// Level-set error `e` (normalised, dimensionless).
    pub error: f32,
    /// Turn-rate command, counter-clockwise positive `[rad/s]`.
    pub omega_rad_s: f32,
    /// Feed-forward turn rate `omega_d` `[rad/s]`.
    pub omega_d_rad_s: f32,
    /// Heading alignment term `m x md` (dimensionless).
    pub heading_error: f32,
    /// `|ke e n|` `[1/m]`.
    pub n_norm: f32,
    /// `|n|` `[1/m]`.
    pub t_norm: f32,
}

impl Default for GvfOutput {
    /// All terms 0.
    fn default() -> Self {
        GvfOutput::from(GvfCommand::default())
    }
}

impl From<GvfCommand> for GvfOutput {
    fn from(command: GvfCommand) -> Self {
        GvfOutput {
            struct_size: Self::STRUCT_SIZE,
            roll_setpoint_rad: command.roll_setpoint_rad,
            error: command.error,
            omega_rad_s: command.omega_rad_s,
            omega_d_rad_s: command.omega_d_rad_s,
            heading_error: command.heading_error,
            n_norm: command.n_norm,
            t_norm: command.t_norm,
        }
    }
}

impl GvfOutput {
    fn is_finite(&self) -> bool {
        all_finite(&[
            self.roll_setpoint_rad,
            self.error,
            self.omega_rad_s,
            self.omega_d_rad_s,
            self.heading_error,
            self.n_norm,
            self.t_norm,
        ])
    }
}

/// A tracker result: the output, and whether it is the degenerate case's safe command.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tracked<T> {
    /// What to fly (the safe command when `degenerate` is set).
    pub output: T,
    /// Set when the field could not be followed and `output` holds the safe command (wings level).
    pub degenerate: Option<DegenerateKind>,
}

/// The tracker's result as a [`Tracked`] output: the command, or the degenerate case's safe command.
/// A non-finite output (only a state overwritten by hand can give one) is refused.
#[inline(always)]
fn tracked_output(command: Result<GvfCommand, Degenerate>) -> Result<Tracked<GvfOutput>, Error> {
    let tracked = match command {
        Ok(command) => Tracked {
            output: GvfOutput::from(command),
            degenerate: None,
        },
        Err(degenerate) => Tracked {
            output: GvfOutput::from(degenerate.safe_command),
            degenerate: Some(degenerate.kind),
        },
    };
    if tracked.output.is_finite() {
        Ok(tracked)
    } else {
        Err(Error::OutOfRange)
    }
}

/// `u` brought back to `+-margin_m` (only f32 rounding can take it beyond) `[m]`.
#[cold]
#[inline(never)]
fn to_margin(u_m: f32, margin_m: f32) -> f32 {
    margin_m.copysign(u_m)
}

fn center_of(east_m: f32, north_m: f32) -> Result<Vector2<f32>, Error> {
    if finite_within(east_m, MAX_POSITION_M) & finite_within(north_m, MAX_POSITION_M) {
        Ok(Vector2::new(east_m, north_m))
    } else if east_m.is_finite() && north_m.is_finite() {
        Err(Error::OutOfRange)
    } else {
        Err(Error::NotFinite)
    }
}

/// A plain GVF circle of `radius_m` around `(center_east_m, center_north_m)`.
pub fn gvf_circle(
    params: &GvfParams,
    center_east_m: f32,
    center_north_m: f32,
    radius_m: f32,
    vehicle: &Vehicle,
) -> Result<Tracked<GvfOutput>, Error> {
    let mut output = GvfOutput::default();
    let degenerate = gvf_circle_into(
        params,
        center_east_m,
        center_north_m,
        radius_m,
        vehicle,
        &mut output,
    )?;
    Ok(Tracked { output, degenerate })
}

/// [`gvf_circle`] writing its output into `output` (only on success), and returning whether it is
/// the degenerate case's safe command.
pub fn gvf_circle_into(
    params: &GvfParams,
    center_east_m: f32,
    center_north_m: f32,
    radius_m: f32,
    vehicle: &Vehicle,
    output: &mut GvfOutput,
) -> Result<Option<DegenerateKind>, Error> {
    let gains = params.gains()?;
    let center = center_of(center_east_m, center_north_m)?;
    if !radius_m.is_finite() {
        return Err(Error::NotFinite);
    }
    if !in_range(radius_m, MIN_AXIS_M, MAX_RADIUS_M) {
        return Err(Error::InvalidConfig);
    }
    let kinematics = vehicle.validate()?;
    let inv_radius_sq = inverse_square(radius_m).ok_or(Error::InvalidConfig)?;
    // The circle is the ellipse with a = b, not turned: one tracker for both plain orbits.
    track_plain(
        &gains,
        center,
        Vector2::new(inv_radius_sq, inv_radius_sq),
        (0.0, 1.0),
        &kinematics,
        output,
    )
}

/// The plain orbits' tracker: the ellipse law in the ellipse's own axes (centred at `center`,
/// `(1 / a^2, 1 / b^2) = inv_axes_sq`, turned clockwise by the angle of `(sin, cos) = rotation`),
/// where its gradient and Hessian need no rotation and the command is the one in ENU. Out of line:
/// `gvf_dcf_gvf_circle` and `gvf_dcf_gvf_ellipse` share it (neither is a formation tick, whose
/// laws are inlined for speed).
#[inline(never)]
fn track_plain(
    gains: &GvfGains,
    center: Vector2<f32>,
    inv_axes_sq: Vector2<f32>,
    rotation: (f32, f32),
    kinematics: &Kinematics,
    output: &mut GvfOutput,
) -> Result<Option<DegenerateKind>, Error> {
    let (sin_alpha, cos_alpha) = rotation;
    let local = Kinematics {
        position: to_ellipse_axes(sin_alpha, cos_alpha, kinematics.position - center),
        velocity: to_ellipse_axes(sin_alpha, cos_alpha, kinematics.velocity),
        pitch_rad: kinematics.pitch_rad,
    };
    let set = AlignedEllipse::from_inverse_squares(inv_axes_sq);
    let velocity = normalize_bounded(local.velocity);
    // Written in place (a returned result would be moved through a `memcpy` call).
    let tracked = tracked_output(track_with_velocity(&set, gains, &local, velocity))?;
    *output = tracked.output;
    Ok(tracked.degenerate)
}

/// A plain GVF ellipse.
pub fn gvf_ellipse(
    params: &GvfParams,
    ellipse: &EllipseParams,
    vehicle: &Vehicle,
) -> Result<Tracked<GvfOutput>, Error> {
    let mut output = GvfOutput::default();
    let degenerate = gvf_ellipse_into(params, ellipse, vehicle, &mut output)?;
    Ok(Tracked { output, degenerate })
}

/// [`gvf_ellipse`] writing its output into `output` (only on success), and returning whether it
/// is the degenerate case's safe command.
pub fn gvf_ellipse_into(
    params: &GvfParams,
    ellipse: &EllipseParams,
    vehicle: &Vehicle,
    output: &mut GvfOutput,
) -> Result<Option<DegenerateKind>, Error> {
    let gains = params.gains()?;
    let center = center_of(ellipse.center_east_m, ellipse.center_north_m)?;
    check_ellipse_args(ellipse.a_m, ellipse.b_m, ellipse.alpha_rad)?;
    let kinematics = vehicle.validate()?;
    let inv_axes_sq = Vector2::new(
        inverse_square(ellipse.a_m).ok_or(Error::InvalidConfig)?,
        inverse_square(ellipse.b_m).ok_or(Error::InvalidConfig)?,
    );
    track_plain(
        &gains,
        center,
        inv_axes_sq,
        sin_cos(ellipse.alpha_rad),
        &kinematics,
        output,
    )
}

/// Input of one navigation tick.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TickInput {
    /// `sizeof(struct gvf_dcf_tick_input)`, as `gvf_dcf_tick_input_init` sets it; any other value is refused with
    /// `GVF_DCF_STATUS_STRUCT_SIZE` `[bytes]`.
    pub struct_size: u32,
    /// The aircraft.
    pub vehicle: Vehicle,
    /// Centre of the formation circle (the flight plan's waypoint) east `[m]`.
    pub center_east_m: f32,
    /// Centre north `[m]`.
    pub center_north_m: f32,
    /// Current time (`get_sys_time_msec()`, wrapping) `[ms]`.
    pub now_ms: u32,
}

impl Default for TickInput {
    /// Every value 0: an aircraft at rest at the origin, centre at the origin, time 0.
    fn default() -> Self {
        TickInput {
            struct_size: Self::STRUCT_SIZE,
            vehicle: Vehicle::default(),
            center_east_m: 0.0,
            center_north_m: 0.0,
            now_ms: 0,
        }
    }
}

/// What the aircraft knows of the wind, for the wind-aware tick (`gvf_dcf_set_wind`, then
/// `gvf_dcf_step_wind`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wind {
    /// `sizeof(struct gvf_dcf_wind)`, as `gvf_dcf_wind_init` sets it; any other value is refused with
    /// `GVF_DCF_STATUS_STRUCT_SIZE` `[bytes]`.
    pub struct_size: u32,
    /// Wind towards the east (where the air goes), at most 1000 in magnitude: Paparazzi's
    /// `stateGetHorizontalWindspeed_f()->y` (that vector is north, east) `[m/s]`.
    pub east_mps: f32,
    /// Wind towards the north: `stateGetHorizontalWindspeed_f()->x` `[m/s]`.
    pub north_mps: f32,
    /// True airspeed (`stateGetAirspeed_f()`, or `|ground velocity - wind|` without an airspeed
    /// sensor), in `[0, 1000]`; below 1 m/s the wind is not used `[m/s]`.
    pub airspeed_mps: f32,
}

impl Default for Wind {
    /// No wind, airspeed 0: the wind-aware tick is then the plain one exactly.
    fn default() -> Self {
        Wind {
            struct_size: Self::STRUCT_SIZE,
            east_mps: 0.0,
            north_mps: 0.0,
            airspeed_mps: 0.0,
        }
    }
}

impl Wind {
    /// `Ok` when the size is this version's, every value finite ([`Error::NotFinite`]), the
    /// components at most 1000 m/s in magnitude and the airspeed in `[0, 1000]`
    /// ([`Error::OutOfRange`]).
    fn validate(&self) -> Result<(), Error> {
        self.check_struct_size()?;
        if !all_finite(&[self.east_mps, self.north_mps, self.airspeed_mps]) {
            return Err(Error::NotFinite);
        }
        if !(finite_within(self.east_mps, MAX_SPEED_MPS)
            && finite_within(self.north_mps, MAX_SPEED_MPS)
            && in_range(self.airspeed_mps, 0.0, MAX_SPEED_MPS))
        {
            return Err(Error::OutOfRange);
        }
        Ok(())
    }

    /// The circles in this (validated) wind ([`WindCircleFamily`]) for travel in the direction
    /// `s`, with the wind taken as at most `ratio_max` times the airspeed (a stronger one is scaled
    /// down to it): `None` when there is no wind to account for (no wind, `ratio_max` 0, or an
    /// airspeed below 1 m/s), the plain circles' phase then applying exactly.
    fn family(&self, ratio_max: f32, s: f32) -> Option<WindCircleFamily> {
        let wind = Vector2::new(self.east_mps, self.north_mps);
        WindCircleFamily::bounded(wind, self.airspeed_mps, s, ratio_max)
    }
}

/// Output of one navigation tick: everything the glue flies and reports.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TickOutput {
    /// `sizeof(struct gvf_dcf_tick_output)`, as `gvf_dcf_tick_output_init` sets it; any other value is refused with
    /// `GVF_DCF_STATUS_STRUCT_SIZE` `[bytes]`.
    pub struct_size: u32,
    /// The tracker on the commanded circle (roll set point and GVF telemetry).
    pub gvf: GvfOutput,
    /// Radius of the circle tracked this tick, `r + u`, in `[r - pi k N, r + pi k N]` `[m]`.
    pub radius_command_m: f32,
    /// Formation correction `u = -s k sum(e_ij)` `[m]`.
    pub formation_u_m: f32,
    /// This aircraft's phase about the centre (to send as `DCF_THETA`) `[rad]`.
    pub theta_rad: f32,
    /// Error to each neighbour, slot by slot; 0 where the neighbour is not fresh `[rad]`.
    pub neighbor_error_rad: [f32; MAX_NEIGHBORS],
    /// Bit `i` (`1 << i`) set where the neighbour in table slot `i` was fresh and used. Ages and
    /// phases are in `gvf_dcf_get_neighbor`.
    pub neighbor_fresh_mask: u8,
    /// Number of fresh neighbours used this tick.
    pub fresh_count: u8,
    /// Number of registered neighbours.
    pub neighbor_count: u8,
    /// Padding, always zero.
    pub reserved: u8,
}

impl Default for TickOutput {
    /// Every value 0.
    fn default() -> Self {
        TickOutput {
            struct_size: Self::STRUCT_SIZE,
            gvf: GvfOutput::default(),
            radius_command_m: 0.0,
            formation_u_m: 0.0,
            theta_rad: 0.0,
            neighbor_error_rad: [0.0; MAX_NEIGHBORS],
            neighbor_fresh_mask: 0,
            fresh_count: 0,
            neighbor_count: 0,
            reserved: 0,
        }
    }
}

impl TickOutput {
    /// `true` when every float of the output is finite, as every accepted tick writes it.
    pub fn is_finite(&self) -> bool {
        self.gvf.is_finite()
            && all_finite(&[self.radius_command_m, self.formation_u_m, self.theta_rad])
            && all_finite(&self.neighbor_error_rad)
    }
}

/// The formation controller's state, owned by the caller (one per aircraft).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// Set by `gvf_dcf_init`; anything else means uninitialised.
    magic: u32,
    /// This aircraft's id.
    own_id: u8,
    /// Padding, always zero.
    reserved: [u8; 3],
    /// Current configuration (always valid).
    config: Config,
    /// Derived from `config`: the rate at which neighbours' phases are predicted per metre per
    /// second of ground speed, `-s / (1000 r)` with prediction on, 0 with it off `[rad/ms / (m/s)]`.
    phase_rate_per_mps: f32,
    /// The neighbour table.
    table: NeighborTable,
    /// The family of curves flown: `GVF_DCF_SHAPE_CIRCLE` or `GVF_DCF_SHAPE_ELLIPSE` (set by
    /// `gvf_dcf_set_circle` and `gvf_dcf_set_ellipse`; `config.radius_m` is the nominal member's
    /// size: the radius, or the ellipse's semi-axis `a`).
    shape: u32,
    /// The ellipses' aspect, rotation and arc-length table when `shape` is
    /// `GVF_DCF_SHAPE_ELLIPSE`, every field 0 otherwise.
    ellipse: EllipseFamily,
    /// The strongest wind the wind tick accounts for, `|w| / v`, in `[0, GVF_DCF_MAX_WIND_RATIO]`
    /// (0: off; `gvf_dcf_set_wind_bound`).
    wind_ratio_max: f32,
    /// The wind last set (`gvf_dcf_set_wind`), as given.
    wind: Wind,
    /// Non-zero when `wind_phase` holds the phase of that wind (bounded, for the configured
    /// direction); 0: the wind tick is the plain one.
    wind_on: u32,
    /// The wind tick's circles, from `wind`, the bound and the direction (every field 0 when off).
    wind_phase: WindCircleFamily,
    /// The configured link latency: a received phase was measured this long before it arrived
    /// (`gvf_dcf_set_link`) `[ms]`.
    link_latency_ms: u32,
    /// The phase gate (0: off; `gvf_dcf_set_link`) `[rad]`.
    phase_gate_rad: f32,
}

/// The arguments of an ellipse: semi-axes `a_m`, `b_m` and rotation `alpha_rad` finite
/// ([`Error::NotFinite`]), the semi-axes in `[1, 10000]` m ([`Error::InvalidConfig`]).
fn check_ellipse_args(a_m: f32, b_m: f32, alpha_rad: f32) -> Result<(), Error> {
    if !all_finite(&[a_m, b_m, alpha_rad]) {
        return Err(Error::NotFinite);
    }
    if !(in_range(a_m, MIN_AXIS_M, MAX_RADIUS_M) && in_range(b_m, MIN_AXIS_M, MAX_RADIUS_M)) {
        return Err(Error::InvalidConfig);
    }
    Ok(())
}

/// `Ok` when `shape`'s member of `size_m` can be flown with `neighbors` neighbours at gain
/// `gain_k`: it is flyable ([`Error::InvalidConfig`] otherwise) and so is the smallest one the
/// formation can command ([`Error::Confinement`]).
fn check_shape<C: ClosedCurve>(
    shape: &C,
    size_m: f32,
    gain_k: f32,
    neighbors: usize,
) -> Result<(), Error> {
    check_inner(|size| shape.inner_radius_m(size), size_m, gain_k, neighbors)
}

/// [`check_shape`] for a family given by its inner radius alone (checked before it is built).
fn check_inner(
    inner_radius_m: impl Fn(f32) -> f32,
    size_m: f32,
    gain_k: f32,
    neighbors: usize,
) -> Result<(), Error> {
    if !confinement_holds_with(&inner_radius_m, size_m, 0.0, 0) {
        return Err(Error::InvalidConfig);
    }
    if neighbors > 0 && !confinement_holds_with(&inner_radius_m, size_m, gain_k, neighbors) {
        return Err(Error::Confinement);
    }
    Ok(())
}

/// The [`Shape`] a state's `shape` and `ellipse` fields hold (free, so that it borrows those two
/// fields only, beside a mutable borrow of the table).
#[inline(always)]
fn shape_of(shape: u32, ellipse: &EllipseFamily) -> Shape<'_> {
    if shape == SHAPE_ELLIPSE {
        Shape::Ellipse(ellipse)
    } else {
        Shape::Circle
    }
}

impl State {
    /// A state for aircraft `own_id` (not 0) with a validated `config` and an empty table, flying
    /// circles.
    pub fn new(own_id: u8, config: &Config) -> Result<Self, Error> {
        State::new_on(Shape::Circle, own_id, config)
    }

    /// [`State::new`] flying the members of `shape` (of nominal size `config.radius_m`), which the
    /// state keeps: the confinement bound, the phase prediction and the tick follow it.
    pub fn new_on(shape: Shape<'_>, own_id: u8, config: &Config) -> Result<Self, Error> {
        let mut state = State {
            magic: 0,
            own_id: 0,
            reserved: [0; 3],
            config: Config::default(),
            phase_rate_per_mps: 0.0,
            table: NeighborTable::default(),
            shape: SHAPE_CIRCLE,
            ellipse: EllipseFamily::ZERO,
            wind_ratio_max: 0.0,
            wind: Wind::default(),
            wind_on: 0,
            wind_phase: WindCircleFamily::default(),
            link_latency_ms: 0,
            phase_gate_rad: 0.0,
        };
        state.reset_on(shape, own_id, config)?;
        Ok(state)
    }

    /// Makes `self` (whatever it held: C memory starts as anything) the state of [`State::new`], in
    /// place: no state-sized copy (on the flight processor that copy is a `memcpy` call the library
    /// would otherwise link for this alone). On an error `self` is left as it was.
    pub fn reset(&mut self, own_id: u8, config: &Config) -> Result<(), Error> {
        if own_id == 0 {
            return Err(Error::InvalidId);
        }
        config.validate()?;
        self.magic = STATE_MAGIC;
        self.own_id = own_id;
        self.reserved = [0; 3];
        self.config = *config;
        self.phase_rate_per_mps = config.phase_rate_per_mps(&CircleFamily);
        self.table.clear();
        self.shape = SHAPE_CIRCLE;
        self.ellipse.clear();
        self.wind_ratio_max = 0.0;
        self.wind = Wind::default();
        self.wind_on = 0;
        self.wind_phase = WindCircleFamily::default();
        self.link_latency_ms = 0;
        self.phase_gate_rad = 0.0;
        Ok(())
    }

    /// [`State::reset`] flying the members of `shape`, as [`State::new_on`].
    pub fn reset_on(&mut self, shape: Shape<'_>, own_id: u8, config: &Config) -> Result<(), Error> {
        // Both checked before anything changes: a refused shape leaves `self` as it was.
        if own_id == 0 {
            return Err(Error::InvalidId);
        }
        config.validate()?;
        check_shape(&shape, config.radius_m, config.gain_k, 0)?;
        self.reset(own_id, config)?;
        self.store_shape(shape);
        Ok(())
    }

    /// The family of curves this state flies.
    pub fn shape(&self) -> Shape<'_> {
        shape_of(self.shape, &self.ellipse)
    }

    /// Stores `shape` (checked) and the phase prediction for it.
    fn store_shape(&mut self, shape: Shape<'_>) {
        match shape {
            Shape::Circle => {
                self.shape = SHAPE_CIRCLE;
                self.ellipse.clear();
            }
            Shape::Ellipse(family) => {
                self.shape = SHAPE_ELLIPSE;
                self.ellipse = *family;
            }
        }
        self.phase_rate_per_mps = self.config.phase_rate_per_mps(&self.shape());
    }

    /// The current configuration with nominal size `size_m`, validated. It carries this version's
    /// size, whatever a state overwritten by hand holds (the shape setters are passed no config).
    fn resized_config(&self, size_m: f32) -> Result<Config, Error> {
        let config = Config {
            struct_size: Config::STRUCT_SIZE,
            radius_m: size_m,
            ..self.config
        };
        config.validate()?;
        Ok(config)
    }

    /// Makes the state fly the members of `shape` with nominal size `size_m` (the radius, or the
    /// ellipse's semi-axis `a`), keeping the neighbours and every other setting. Refused, and
    /// nothing changed, if `size_m` is out of the configuration's range or the nominal member not
    /// flyable ([`Error::InvalidConfig`], [`Error::NotFinite`]), or if the registered neighbours
    /// would break the confinement bound on it ([`Error::Confinement`]).
    ///
    /// Inlined, so that a caller with a constant shape (`gvf_dcf_set_circle`) links that shape's
    /// branch only.
    #[inline]
    pub fn set_shape(&mut self, shape: Shape<'_>, size_m: f32) -> Result<(), Error> {
        self.check_initialized()?;
        let config = self.resized_config(size_m)?;
        check_shape(&shape, size_m, config.gain_k, self.table.len())?;
        self.config = config;
        self.store_shape(shape);
        Ok(())
    }

    /// Makes the state fly the ellipses of semi-axes `a_m` (the nominal size) and `b_m` turned
    /// clockwise by `alpha_rad`, tabulated in place in the state (`gvf_dcf_set_ellipse`: no
    /// family-sized temporary on the flight processor's stack); the neighbours and every other
    /// setting stay. Refused, and nothing changed: [`Error::NotFinite`], [`Error::InvalidConfig`]
    /// (a semi-axis outside `[1, 10000]` m, `b / a` outside [`crate::curve::MIN_ASPECT`],
    /// [`crate::curve::MAX_ASPECT`]), [`Error::Confinement`] (the registered neighbours on it).
    pub fn set_ellipse(&mut self, a_m: f32, b_m: f32, alpha_rad: f32) -> Result<(), Error> {
        self.check_initialized()?;
        check_ellipse_args(a_m, b_m, alpha_rad)?;
        let aspect = b_m / a_m; // a_m >= 1 m: nothing to guard
        if !EllipseFamily::accepts(aspect, alpha_rad) {
            return Err(Error::InvalidConfig);
        }
        let config = self.resized_config(a_m)?;
        check_inner(
            |size| EllipseFamily::inner_radius_of(aspect, size),
            a_m,
            config.gain_k,
            self.table.len(),
        )?;
        // Every check passed: the table is written in place (`fill` refuses, writing nothing,
        // only what `accepts` refused above).
        if !self.ellipse.fill(aspect, alpha_rad) {
            return Err(Error::InvalidConfig);
        }
        self.config = config;
        self.shape = SHAPE_ELLIPSE;
        self.phase_rate_per_mps = self.config.phase_rate_per_mps(&self.shape());
        Ok(())
    }

    /// The radius of the confinement disc about the centre for `neighbors` neighbours on this
    /// state's shape and configuration: the largest distance from the centre of the largest member
    /// the formation can command, `outer(r + pi k N)`, times `1 + ratio_max` on circles with a wind
    /// bound ([`State::set_wind_bound`]: the wind tick offsets them across the wind) `[m]`.
    pub fn confinement_radius_m(&self, neighbors: usize) -> Result<f32, Error> {
        self.check_initialized()?;
        if neighbors > MAX_NEIGHBORS {
            return Err(Error::OutOfRange);
        }
        let c = &self.config;
        // Circles are flown offset across the wind (up to the bound): the disc grows by 1 + bound.
        let shape = self.shape();
        let ratio = if shape.kind() == SHAPE_CIRCLE {
            self.checked_wind_ratio_max()?
        } else {
            0.0
        };
        let bounded = WindBound {
            curve: shape,
            ratio,
        };
        Ok(confinement_radius_m(
            &bounded, c.radius_m, c.gain_k, neighbors,
        ))
    }

    /// `Ok` when the state was made by [`State::new`] or [`State::reset`].
    pub fn check_initialized(&self) -> Result<(), Error> {
        if self.magic == STATE_MAGIC {
            Ok(())
        } else {
            Err(Error::NotInitialized)
        }
    }

    /// This aircraft's id.
    pub fn own_id(&self) -> u8 {
        self.own_id
    }

    /// The current configuration.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The neighbour table.
    pub fn table(&self) -> &NeighborTable {
        &self.table
    }

    /// Replaces the configuration; refused if invalid, if it would break `r - pi k N > 0` for the
    /// registered neighbours, or if it allows fewer neighbours than are registered.
    ///
    /// The bounds are those of the state's shape ([`State::shape`]; `config.radius_m` is the size
    /// of its nominal member).
    pub fn set_config(&mut self, config: &Config) -> Result<(), Error> {
        self.check_initialized()?;
        config.validate()?;
        let count = self.table.len();
        if count > config.max_neighbors as usize {
            return Err(Error::TableFull);
        }
        if config.timeout_ms < self.link_latency_ms {
            return Err(Error::InvalidConfig);
        }
        let shape = self.shape();
        check_shape(&shape, config.radius_m, config.gain_k, count)?;
        self.phase_rate_per_mps = config.phase_rate_per_mps(&shape);
        if config.direction != self.config.direction {
            // The wind's phase depends on the direction through its sign alone: no recomputation
            // (which would link the wind's coefficients into every firmware that sets a config).
            self.wind_phase.reverse();
        }
        self.config = *config;
        Ok(())
    }

    /// Registers (or updates) neighbour `id` with desired angle `sigma_rad`.
    /// Refused ([`Error::Confinement`]) if one more neighbour would break the confinement bound on
    /// the state's shape.
    pub fn register_neighbor(&mut self, id: u8, sigma_rad: f32) -> Result<(), Error> {
        self.check_initialized()?;
        let c = &self.config;
        self.table.register(
            self.own_id,
            id,
            sigma_rad,
            c.max_neighbors as usize,
            &shape_of(self.shape, &self.ellipse),
            c.radius_m,
            c.gain_k,
        )
    }

    /// The strongest wind the wind tick accounts for, as a share of the airspeed (`|w| / v`, in
    /// `[0, MAX_WIND_RATIO]`; 0, the default, turns it off): a stronger wind (a wind estimate gone
    /// wrong, or a gale) is scaled down to it. The wind tick flies each circle of radius `S`
    /// offset by up to `ratio_max S` across the wind ([`WindCircleFamily`]), so the confinement
    /// disc is `(r + pi k N)(1 + ratio_max)` ([`State::confinement_radius_m`]); the circles
    /// themselves, and so the bound `r - pi k N >= 1 m`, do not change. Refused, and nothing
    /// changed: [`Error::NotFinite`], [`Error::InvalidConfig`] (outside the range).
    pub fn set_wind_bound(&mut self, ratio_max: f32) -> Result<(), Error> {
        self.check_initialized()?;
        if !ratio_max.is_finite() {
            return Err(Error::NotFinite);
        }
        if !in_range(ratio_max, 0.0, MAX_WIND_RATIO) {
            return Err(Error::InvalidConfig);
        }
        self.wind_ratio_max = ratio_max;
        self.refresh_wind();
        Ok(())
    }

    /// Sets the wind the wind tick ([`State::step_wind`]) accounts for, until the next call: its
    /// phase is computed here, once (about 150 instructions on the Cortex-M4F), so that the tick
    /// only evaluates it. Call it when the wind estimate changes (the glue: once a second). A wind
    /// above the bound of [`State::set_wind_bound`] times the airspeed is scaled down to it; no
    /// wind, a bound of 0 or an airspeed below 1 m/s turn the wind off (the tick is then the
    /// plain one). Refused, and nothing changed: [`Error::StructSize`], [`Error::NotFinite`],
    /// [`Error::OutOfRange`] (a component above 1000 m/s in magnitude, an airspeed outside `[0,
    /// 1000]`).
    pub fn set_wind(&mut self, wind: &Wind) -> Result<(), Error> {
        self.check_initialized()?;
        wind.validate()?;
        self.wind = Wind {
            struct_size: Wind::STRUCT_SIZE,
            ..*wind
        };
        self.refresh_wind();
        Ok(())
    }

    /// The wind last set ([`State::set_wind`]), as given.
    pub fn wind(&self) -> Wind {
        self.wind
    }

    /// `true` when the wind tick accounts for a wind (one is set, with a bound above 0 and an
    /// airspeed of at least 1 m/s).
    pub fn wind_active(&self) -> bool {
        self.wind_on != 0
    }

    /// The centre of the circle of radius `radius_m` that the wind tick flies, as an offset from
    /// the formation's centre (`(0, 0)` without a wind) `[m]`: where the GCS should draw it.
    pub fn wind_center_offset_m(&self, radius_m: f32) -> Result<Vector2<f32>, Error> {
        self.check_initialized()?;
        if !radius_m.is_finite() {
            return Err(Error::NotFinite);
        }
        if self.wind_on == 0 {
            return Ok(Vector2::new(0.0, 0.0));
        }
        let offset = self.wind_phase.center_offset_m(radius_m);
        if all_finite(&[offset.x, offset.y]) {
            Ok(offset)
        } else {
            Err(Error::OutOfRange)
        }
    }

    /// The wind tick's phase from the stored wind, the bound and the direction.
    fn refresh_wind(&mut self) {
        let s = self.config.direction as f32;
        match self.wind.family(self.wind_ratio_max, s) {
            Some(family) => {
                self.wind_phase = family;
                self.wind_on = 1;
            }
            None => {
                self.wind_phase = WindCircleFamily::default();
                self.wind_on = 0;
            }
        }
    }

    /// The wind bound `|w| / v` the formation is designed for ([`State::set_wind_bound`]).
    pub fn wind_ratio_max(&self) -> f32 {
        self.wind_ratio_max
    }

    /// [`State::wind_ratio_max`], refused ([`Error::OutOfRange`]) outside the range of
    /// [`State::set_wind_bound`] (only a state overwritten by hand holds one): the C getters and
    /// the confinement disc pass on no such value.
    pub(crate) fn checked_wind_ratio_max(&self) -> Result<f32, Error> {
        let ratio = self.wind_ratio_max;
        if in_range(ratio, 0.0, MAX_WIND_RATIO) {
            Ok(ratio)
        } else {
            Err(Error::OutOfRange)
        }
    }

    /// [`State::wind`] with this version's `struct_size`, refused ([`Error::OutOfRange`]) when it
    /// is a wind [`State::set_wind`] would refuse (a state overwritten by hand).
    pub(crate) fn checked_wind(&self) -> Result<Wind, Error> {
        let wind = Wind {
            struct_size: Wind::STRUCT_SIZE,
            ..self.wind
        };
        wind.validate().map_err(|_| Error::OutOfRange)?;
        Ok(wind)
    }

    /// [`State::link_latency_ms`] and [`State::phase_gate_rad`], refused ([`Error::OutOfRange`])
    /// outside the ranges of [`State::set_link`] (a state overwritten by hand).
    pub(crate) fn checked_link(&self) -> Result<(u32, f32), Error> {
        let (latency_ms, gate_rad) = (self.link_latency_ms, self.phase_gate_rad);
        if latency_ms <= MAX_LATENCY_MS && in_range(gate_rad, 0.0, crate::math::PI) {
            Ok((latency_ms, gate_rad))
        } else {
            Err(Error::OutOfRange)
        }
    }

    /// Sets the link's handling: `latency_ms`, how long before its arrival a received phase was
    /// measured (at most [`MAX_LATENCY_MS`] and the configuration's timeout), and `phase_gate_rad`,
    /// in `[0, pi]` (0: off), how far a received phase may be from the prediction of the
    /// neighbour's fresh record ([`State::receive_phase_gated`]). Refused, and nothing changed:
    /// [`Error::NotFinite`], [`Error::InvalidConfig`].
    pub fn set_link(&mut self, latency_ms: u32, phase_gate_rad: f32) -> Result<(), Error> {
        self.check_initialized()?;
        if !phase_gate_rad.is_finite() {
            return Err(Error::NotFinite);
        }
        if latency_ms > MAX_LATENCY_MS.min(self.config.timeout_ms)
            || !in_range(phase_gate_rad, 0.0, crate::math::PI)
        {
            return Err(Error::InvalidConfig);
        }
        self.link_latency_ms = latency_ms;
        self.phase_gate_rad = phase_gate_rad;
        Ok(())
    }

    /// The configured link latency `[ms]` ([`State::set_link`]).
    pub fn link_latency_ms(&self) -> u32 {
        self.link_latency_ms
    }

    /// The phase gate `[rad]` (0: off; [`State::set_link`]).
    pub fn phase_gate_rad(&self) -> f32 {
        self.phase_gate_rad
    }

    /// Forgets every neighbour.
    pub fn clear_neighbors(&mut self) -> Result<(), Error> {
        self.check_initialized()?;
        self.table.clear();
        Ok(())
    }

    /// Handles a `DCF_REG_TABLE` message: ignored ([`Error::NotAddressed`]) unless `ac_id` is this
    /// aircraft; `nei_id = 0` clears the table; otherwise registers `nei_id` with the desired angle
    /// `desired_sigma_decideg` in tenths of a degree (900 = 90 degrees), as the ground script sends it.
    pub fn handle_reg_table(
        &mut self,
        ac_id: u8,
        nei_id: u8,
        desired_sigma_decideg: i16,
    ) -> Result<(), Error> {
        self.check_initialized()?;
        if ac_id != self.own_id {
            return Err(Error::NotAddressed);
        }
        if nei_id == 0 {
            return self.clear_neighbors();
        }
        let sigma_rad = f32::from(desired_sigma_decideg) * (crate::math::PI / 1800.0);
        self.register_neighbor(nei_id, sigma_rad)
    }

    /// Stores a neighbour's phase (a `DCF_THETA` message from `sender_id`) received at `now_ms`.
    /// The phase is aged by the configured link latency ([`State::set_link`]); no gate (the gate
    /// needs the speed: [`State::receive_phase_gated`]).
    pub fn receive_phase(
        &mut self,
        sender_id: u8,
        theta_rad: f32,
        now_ms: u32,
    ) -> Result<(), Error> {
        self.check_initialized()?;
        let measured_ms = now_ms.wrapping_sub(self.link_latency_ms);
        self.table.receive_phase(sender_id, theta_rad, measured_ms)
    }

    /// [`State::receive_phase`] through the phase gate: the neighbour's fresh record is predicted
    /// forward at the rate of an aircraft at `speed_mps` (the ground speed) on the nominal member,
    /// or, while a wind is set ([`State::wind_active`]), at the wind phase's rate as the wind tick
    /// predicts; a phase further from that than the gate is kept out ([`Error::PhaseGated`], the
    /// record stays; after [`crate::formation::GATE_MAX_REJECTS`] in a row the next is taken). With
    /// the gate off, or `speed_mps` 0 or not finite, no phase is gated.
    pub fn receive_phase_gated(
        &mut self,
        sender_id: u8,
        theta_rad: f32,
        now_ms: u32,
        speed_mps: f32,
    ) -> Result<(), Error> {
        self.check_initialized()?;
        // While a wind is set, phases advance at the wind phase's speed (the wind tick's prediction).
        let speed_mps = if self.wind_on != 0 && speed_mps != 0.0 && speed_mps.is_finite() {
            self.wind_phase.phase_speed_mps
        } else {
            speed_mps
        };
        let rate = speed_mps * self.phase_rate_per_mps;
        let gate_rad = if rate.is_finite() && rate != 0.0 {
            self.phase_gate_rad
        } else {
            0.0
        };
        let params = ReceiveParams {
            latency_ms: self.link_latency_ms,
            gate_rad,
            phase_rate_rad_per_ms: rate,
            timeout_ms: self.config.timeout_ms,
        };
        self.table
            .receive_phase_with(sender_id, theta_rad, now_ms, &params)
    }

    /// The neighbour in table slot `index` (0-based), with its age at `now_ms`.
    pub fn neighbor_info(&self, index: usize, now_ms: u32) -> Result<NeighborInfo, Error> {
        self.check_initialized()?;
        self.table.info(index, now_ms)
    }

    /// One navigation tick on the state's shape: the formation step on the aircraft's phase, then
    /// the tracker on the commanded member. At the centre or without ground speed the output holds
    /// the safe command (wings level) and `degenerate` says why.
    pub fn step(&self, input: &TickInput) -> Result<Tracked<TickOutput>, Error> {
        let mut output = TickOutput::default();
        let degenerate = self.step_into(input, &mut output)?;
        Ok(Tracked { output, degenerate })
    }

    /// [`State::step`] writing its output into `output` (only on success; on an error `output` is
    /// left as it was), and returning whether it is the degenerate case's safe command.
    pub fn step_into(
        &self,
        input: &TickInput,
        output: &mut TickOutput,
    ) -> Result<Option<DegenerateKind>, Error> {
        self.check_initialized()?;
        self.step_on(&self.shape(), input, output)
    }

    /// The wind-aware tick on circles: the circle of radius `S = r + u` is flown with its centre
    /// offset by `(|w| / v) S` across the wind of [`State::set_wind`] ([`WindCircleFamily`]), on
    /// which the phase (the polar angle about the input's centre, as in calm air) advances at
    /// nearly one rate all the way round, and neighbours are predicted at that rate's mean. Without
    /// a wind (none set, a bound of 0, an airspeed below 1 m/s) it is [`State::step`] exactly.
    /// Every aircraft of the formation must fly it, with (nearly) the same wind. Refused as
    /// [`State::step`], and [`Error::ShapeMismatch`] on a state flying ellipses.
    pub fn step_wind(&self, input: &TickInput) -> Result<Tracked<TickOutput>, Error> {
        let mut output = TickOutput::default();
        let degenerate = self.step_wind_into(input, &mut output)?;
        Ok(Tracked { output, degenerate })
    }

    /// [`State::step_wind`] writing its output into `output` (only on success).
    pub fn step_wind_into(
        &self,
        input: &TickInput,
        output: &mut TickOutput,
    ) -> Result<Option<DegenerateKind>, Error> {
        if self.flying_bits(SHAPE_CIRCLE) != 0 {
            return Err(self.not_flying());
        }
        self.step_wind_checked(input, output)
    }

    /// The wind tick once [`State::flying_bits`] has said 0 for circles.
    #[inline(always)]
    pub(crate) fn step_wind_checked(
        &self,
        input: &TickInput,
        output: &mut TickOutput,
    ) -> Result<Option<DegenerateKind>, Error> {
        if self.wind_on != 0 {
            self.step_wind_phase_checked(input, output)
        } else {
            self.step_on(&CircleFamily, input, output)
        }
    }

    /// The wind tick with a wind set ([`State::wind_active`]), once [`State::flying_bits`] has
    /// said 0 for circles (`gvf_dcf_step_wind`, which flies `gvf_dcf_step` itself without a wind).
    #[inline(always)]
    pub(crate) fn step_wind_phase_checked(
        &self,
        input: &TickInput,
        output: &mut TickOutput,
    ) -> Result<Option<DegenerateKind>, Error> {
        self.step_on(&self.wind_phase, input, output)
    }

    /// 0 when the state is initialised and flies `shape`, anything else otherwise: one value to
    /// test on the tick's path ([`State::not_flying`] says why it is not 0).
    #[inline(always)]
    pub(crate) fn flying_bits(&self, shape: u32) -> u32 {
        (self.magic ^ STATE_MAGIC) | (self.shape ^ shape)
    }

    /// Why [`State::flying_bits`] is not 0 (asked only when it is not): uninitialised, else flying
    /// the other shape.
    #[cold]
    #[inline(never)]
    pub(crate) fn not_flying(&self) -> Error {
        match self.check_initialized() {
            Err(error) => error,
            Ok(()) => Error::ShapeMismatch,
        }
    }

    /// The ellipse tick (`gvf_dcf_step_ellipse`), once [`State::flying_bits`] has said 0 for
    /// ellipses: only the ellipse's code is linked.
    #[inline(always)]
    pub(crate) fn step_ellipse_checked(
        &self,
        input: &TickInput,
        output: &mut TickOutput,
    ) -> Result<Option<DegenerateKind>, Error> {
        self.step_on(&self.ellipse, input, output)
    }

    /// The circle tick (`gvf_dcf_step`), once [`State::flying_bits`] has said 0 for circles: only
    /// the circle's code is linked.
    #[inline(always)]
    pub(crate) fn step_circle_checked(
        &self,
        input: &TickInput,
        output: &mut TickOutput,
    ) -> Result<Option<DegenerateKind>, Error> {
        self.step_on(&CircleFamily, input, output)
    }

    /// The tick on the members of `curve` about the input's centre: the phase, the tracker and the
    /// confinement of the size command come from `curve`, which is the state's shape (the
    /// prediction rate was set for it). The caller has checked that the state is initialised.
    ///
    /// The configuration is not validated in full again here: [`State::new`] and
    /// [`State::set_config`] accept only valid ones. Should a caller overwrite the plain-data state
    /// anyway, the two fields that shape the command without passing a finiteness check (the roll
    /// limit and the direction) are checked ([`Error::InvalidConfig`]), every division stays guarded
    /// and non-finite results are refused ([`Error::OutOfRange`]).
    #[inline(always)]
    fn step_on<C: ClosedCurve>(
        &self,
        curve: &C,
        input: &TickInput,
        output: &mut TickOutput,
    ) -> Result<Option<DegenerateKind>, Error> {
        let config = &self.config;
        let gains = config.command_gains()?;
        let kinematics = input.vehicle.validate()?;
        let center = center_of(input.center_east_m, input.center_north_m)?;
        let s = gains.direction.sign();

        let offset = kinematics.position - center;
        let theta_rad = curve.phase_rad(offset);
        // A NaN phase (only a state overwritten by hand gives one) must not leave the library, even
        // where no neighbour carries it into the size command; the circle's cannot be NaN.
        // (A table's infinities come back as pi: NaN is the one to test.)
        if !C::PHASE_ALWAYS_FINITE && theta_rad.is_nan() {
            return Err(Error::OutOfRange);
        }
        let speed_mps = kinematics.speed_mps();
        let phase_rate_rad_per_ms = curve.prediction_speed_mps(speed_mps) * self.phase_rate_per_mps;
        let params = FormationParams {
            s,
            gain_k: config.gain_k,
            timeout_ms: config.timeout_ms,
            phase_rate_rad_per_ms,
        };
        let mut errors_rad = [0.0; MAX_NEIGHBORS];
        let formation = formation_step_into(
            &self.table,
            theta_rad,
            &params,
            input.now_ms,
            &mut errors_rad,
        );

        // |e_ij| <= pi keeps |u| <= pi k N, so the size r + u stays in [r - pi k N, r + pi k N]; the
        // clamp only absorbs f32 rounding (a NaN u passes and is refused below).
        let mut u_m = formation.u_m;
        let margin_m = confinement_margin_m(config.gain_k, usize::from(formation.fresh_count));
        if u_m.abs() > margin_m {
            u_m = to_margin(u_m, margin_m);
        }
        let radius_command_m = config.radius_m + u_m;
        // A member too small to fly or not finite (only a state overwritten by hand can give one)
        // is refused here.
        let command = curve
            .track(offset, radius_command_m, &gains, &kinematics, speed_mps)
            .ok_or(Error::OutOfRange)?;
        let tracked = tracked_output(command)?;
        // Field by field: each piece is small enough to be copied inline (no memcpy call), and the
        // caller's `struct_size` is left as it was checked.
        output.gvf = tracked.output;
        output.radius_command_m = radius_command_m;
        output.formation_u_m = u_m;
        output.theta_rad = theta_rad;
        output.neighbor_error_rad = errors_rad;
        output.neighbor_fresh_mask = formation.fresh_mask;
        output.fresh_count = formation.fresh_count;
        output.neighbor_count = formation.neighbor_count;
        output.reserved = 0;
        Ok(tracked.degenerate)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tick_output_is_finite_only_when_every_float_is() {
        let finite = TickOutput::default();
        assert!(finite.is_finite());
        let poisoned: [fn(&mut TickOutput); 4] = [
            |o| o.gvf.t_norm = f32::NAN,
            |o| o.radius_command_m = f32::INFINITY,
            |o| o.theta_rad = f32::NEG_INFINITY,
            |o| o.neighbor_error_rad[7] = f32::NAN,
        ];
        for (i, poison) in poisoned.iter().enumerate() {
            let mut output = finite;
            poison(&mut output);
            assert!(!output.is_finite(), "case {i}: {output:?}");
        }
    }

    fn flying_state() -> State {
        let mut state = State::new(1, &Config::default()).expect("valid");
        state.register_neighbor(2, 2.0).expect("room");
        state.receive_phase(2, 0.3, 1000).expect("known");
        state
    }

    fn tick_input() -> TickInput {
        TickInput {
            vehicle: Vehicle {
                position_east_m: 70.0,
                position_north_m: 30.0,
                velocity_east_mps: -4.0,
                velocity_north_mps: 12.0,
                pitch_rad: 0.02,
            },
            now_ms: 1200,
            ..TickInput::default()
        }
    }

    fn wind(east_mps: f32, north_mps: f32, airspeed_mps: f32) -> Wind {
        Wind {
            east_mps,
            north_mps,
            airspeed_mps,
            ..Wind::default()
        }
    }

    #[test]
    fn given_no_wind_when_ticking_with_wind_then_the_plain_tick_comes_out_bit_for_bit() {
        let mut state = flying_state();
        let plain = state.step(&tick_input()).expect("flies");
        assert_eq!(state.step_wind(&tick_input()), Ok(plain), "no wind set");
        // The bound defaults to 0: a wind is then no wind.
        state.set_wind(&wind(5.0, 0.0, 13.0)).expect("valid");
        assert!(!state.wind_active());
        assert_eq!(state.step_wind(&tick_input()), Ok(plain), "bound 0");
        state.set_wind_bound(0.5).expect("in range");
        assert!(state.wind_active());
        for (calm, what) in [
            (wind(0.0, 0.0, 13.0), "no wind"),
            (wind(5.0, 0.0, 0.5), "no airspeed"),
        ] {
            state.set_wind(&calm).expect("valid");
            assert!(!state.wind_active(), "{what}");
            assert_eq!(state.step_wind(&tick_input()), Ok(plain), "{what}");
        }
    }

    #[test]
    fn given_wind_when_ticking_then_the_circle_moves_across_the_wind_and_the_phase_is_polar() {
        let mut state = flying_state();
        state.set_wind_bound(0.5).expect("in range");
        state.set_wind(&wind(5.0, -1.0, 13.0)).expect("valid");
        assert_eq!(state.wind(), wind(5.0, -1.0, 13.0));
        let plain = state.step(&tick_input()).expect("flies").output;
        let windy = state.step_wind(&tick_input()).expect("flies").output;
        assert_eq!(
            windy.theta_rad, plain.theta_rad,
            "the polar angle, as in calm air"
        );
        // Clockwise (sigma = -1): the centre moves by (S / v)(-w_n, w_e) = (S / 13)(1, 5).
        let r = windy.radius_command_m;
        let c = Vector2::new(1.0f32, 5.0) * (r / 13.0);
        let o = Vector2::new(70.0f32, 30.0) - c;
        let circle_error = o.norm_squared() / (r * r) - 1.0;
        assert!((windy.gvf.error - circle_error).abs() < 1e-5, "{windy:?}");
        // A gale is scaled down to the bound: 0.5 x 13 m/s from the same direction.
        state.set_wind(&wind(50.0, -10.0, 13.0)).expect("valid");
        let family = state.wind_phase;
        let expected = Vector2::new(1.0f32, 5.0) * (0.5 / 26.0f32.sqrt());
        let shift = family.center_offset_m(1.0);
        assert!(
            (shift - expected).norm() < 1e-6,
            "{shift:?} vs {expected:?}"
        );
        // The direction comes from the configuration, and follows it: the other side.
        state.set_wind(&wind(5.0, -1.0, 13.0)).expect("valid");
        let ccw = Config {
            direction: -1,
            ..Config::default()
        };
        state.set_config(&ccw).expect("valid");
        let family = WindCircleFamily::new(Vector2::new(5.0, -1.0), 13.0, -1.0).expect("valid");
        assert_eq!(state.wind_phase, family);
        // The disc grows with the bound: (80 + pi 10 1)(1 + 0.5).
        let disc = state.confinement_radius_m(1).expect("valid");
        assert!(
            (disc - (80.0 + crate::math::PI * 10.0) * 1.5).abs() < 1e-3,
            "{disc}"
        );
    }

    #[test]
    fn wind_refusals_change_nothing() {
        let mut state = flying_state();
        state.set_wind_bound(0.5).expect("in range");
        let good = wind(5.0, 0.0, 13.0);
        state.set_wind(&good).expect("valid");
        let before = state;
        for (bad, expected) in [
            (
                Wind {
                    struct_size: 3,
                    ..good
                },
                Error::StructSize,
            ),
            (
                Wind {
                    east_mps: f32::NAN,
                    ..good
                },
                Error::NotFinite,
            ),
            (
                Wind {
                    airspeed_mps: f32::INFINITY,
                    ..good
                },
                Error::NotFinite,
            ),
            (
                Wind {
                    north_mps: 1001.0,
                    ..good
                },
                Error::OutOfRange,
            ),
            (
                Wind {
                    airspeed_mps: -1.0,
                    ..good
                },
                Error::OutOfRange,
            ),
        ] {
            assert_eq!(state.set_wind(&bad), Err(expected), "{bad:?}");
            assert_eq!(state, before, "{bad:?} changed the state");
        }
        let mut input = tick_input();
        input.vehicle.velocity_east_mps = f32::NAN;
        assert_eq!(state.step_wind(&input), Err(Error::NotFinite));
        // A phase table overwritten with NaN: refused, not a NaN phase.
        let mut poisoned = state;
        poisoned.wind_phase.shift_per_m[0] = f32::NAN;
        assert_eq!(poisoned.step_wind(&tick_input()), Err(Error::OutOfRange));
        state.set_ellipse(160.0, 80.0, 0.5).expect("fits");
        assert_eq!(state.step_wind(&tick_input()), Err(Error::ShapeMismatch));
        let mut blank = state;
        blank.magic = 0;
        assert_eq!(blank.step_wind(&tick_input()), Err(Error::NotInitialized));
        assert_eq!(blank.set_wind(&good), Err(Error::NotInitialized));
        assert_eq!(state.set_wind_bound(0.81), Err(Error::InvalidConfig));
        assert_eq!(state.set_wind_bound(-0.1), Err(Error::InvalidConfig));
        assert_eq!(state.set_wind_bound(f32::NAN), Err(Error::NotFinite));
        assert_eq!(state.wind_ratio_max(), 0.5);
    }

    #[test]
    fn given_a_gale_at_the_largest_bound_when_setting_it_then_the_wind_is_accounted_for() {
        // Scaling the wind vector down to the bound gave a ratio an ulp above it about one time
        // in two, which at MAX_WIND_RATIO refused the wind (the fuzzer's finding).
        let mut state = flying_state();
        state.set_wind_bound(MAX_WIND_RATIO).expect("in range");
        for i in 0..200 {
            let angle = i as f32 * 0.0314;
            let gale = wind(
                40.0 * angle.cos(),
                40.0 * angle.sin(),
                13.0 + i as f32 * 0.01,
            );
            state.set_wind(&gale).expect("valid");
            assert!(state.wind_active(), "{gale:?}");
            assert_eq!(state.wind_phase.ratio(), MAX_WIND_RATIO);
        }
    }

    #[test]
    fn a_state_overwritten_with_values_out_of_range_gives_them_to_no_one() {
        let mut state = flying_state();
        state.wind_ratio_max = 1.0e30;
        assert_eq!(state.confinement_radius_m(1), Err(Error::OutOfRange));
        assert_eq!(state.checked_wind_ratio_max(), Err(Error::OutOfRange));
        state.wind.east_mps = f32::NAN;
        assert_eq!(state.checked_wind(), Err(Error::OutOfRange));
        state.phase_gate_rad = -1.0;
        assert_eq!(state.checked_link(), Err(Error::OutOfRange));
    }

    #[test]
    fn given_a_latency_when_receiving_then_the_phase_is_aged_by_it() {
        let mut state = State::new(1, &Config::default()).expect("valid");
        state.register_neighbor(2, 0.0).expect("room");
        state.set_link(200, 0.0).expect("valid");
        state.receive_phase(2, 0.3, 1000).expect("known");
        assert_eq!(state.neighbor_info(0, 1000).expect("slot").age_ms, 200);
        // The prediction moves it forward by its true age (clockwise: -v / r per second).
        let input = tick_input();
        let out = state.step(&input).expect("flies").output;
        let speed = (4.0f32 * 4.0 + 12.0 * 12.0).sqrt();
        let predicted = 0.3 - speed / 80.0 * 0.4;
        let expected = crate::math::wrap_pi(out.theta_rad - predicted);
        assert!(
            (out.neighbor_error_rad[0] - expected).abs() < 1e-5,
            "{out:?}"
        );
        assert_eq!(
            state.set_link(1501, 0.0),
            Err(Error::InvalidConfig),
            "above the timeout"
        );
        assert_eq!(state.set_link(100, 3.2), Err(Error::InvalidConfig));
        assert_eq!(state.set_link(100, f32::NAN), Err(Error::NotFinite));
        let short = Config {
            timeout_ms: 150,
            ..Config::default()
        };
        assert_eq!(
            state.set_config(&short),
            Err(Error::InvalidConfig),
            "timeout below the latency"
        );
    }

    #[test]
    fn given_a_gate_when_a_late_phase_arrives_then_it_is_kept_out_until_it_persists() {
        let mut state = State::new(1, &Config::default()).expect("valid");
        state.register_neighbor(2, 0.0).expect("room");
        state.set_link(0, 0.1).expect("valid");
        // 13 m/s on 80 m, clockwise: -0.1625 rad/s.
        state.receive_phase_gated(2, 1.0, 0, 13.0).expect("first");
        state
            .receive_phase_gated(2, 1.0 - 0.1625 * 0.5, 500, 13.0)
            .expect("on time");
        // A message measured 2 s earlier: 0.325 rad behind its prediction.
        let late = 1.0 + 0.1625 * 1.5;
        assert_eq!(
            state.receive_phase_gated(2, late, 1000, 13.0),
            Err(Error::PhaseGated)
        );
        let kept = state.neighbor_info(0, 1000).expect("slot");
        assert_eq!((kept.theta_rad, kept.age_ms), (1.0 - 0.1625 * 0.5, 500));
        assert_eq!(
            state.receive_phase_gated(2, late, 1000, 13.0),
            Err(Error::PhaseGated)
        );
        // The third in a row is taken: the prediction is what is wrong.
        state
            .receive_phase_gated(2, late, 1000, 13.0)
            .expect("persists");
        assert_eq!(state.neighbor_info(0, 1000).expect("slot").theta_rad, late);
        // No speed, or no gate: nothing is gated.
        state
            .receive_phase_gated(2, -2.0, 1100, 0.0)
            .expect("no speed");
        state.set_link(0, 0.0).expect("valid");
        state
            .receive_phase_gated(2, 2.0, 1200, 13.0)
            .expect("no gate");
        // A stale record is no prediction.
        state.set_link(0, 0.1).expect("valid");
        state
            .receive_phase_gated(2, -1.0, 5000, 13.0)
            .expect("stale record");
    }
}
