//! The plain-data types the controller shares with C, and their validation.

use nalgebra::Vector2;

use super::*;
use crate::curve::{ClosedCurve, Shape, WindCircleFamily};
use crate::error::Error;
use crate::formation::MAX_NEIGHBORS;
use crate::gvf::{Degenerate, DegenerateKind, Direction, GvfCommand, GvfGains, Kinematics};
use crate::level_set::MIN_AXIS_M;
use crate::math::{all_finite, checked_div};
use crate::versioned::versioned;

// The first published size of each struct (the header's first versioned release); a caller built
// against any header from it on is served (tests/c/old_header holds that header).
versioned!(
    Config => 40,
    GvfParams => 20,
    EllipseParams => 24; zeroed,
    GvfOutput => 32; zeroed,
    TickInput => 36; zeroed,
    TickOutput => 84,
    Wind => 16; zeroed,
);

/// Formation and tracker configuration (the airframe's `DCF_*` defines and the GCS settings).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Config {
    /// `sizeof(struct gvf_dcf_config)`, as `gvf_dcf_config_default` sets it; the size of an earlier version of the
    /// struct is served too (the fields it lacks take their defaults), any other value is refused
    /// with `GVF_DCF_STATUS_STRUCT_SIZE` `[bytes]`.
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

pub(crate) fn in_range(value: f32, low: f32, high: f32) -> bool {
    value >= low && value <= high
}

/// [`in_range`] for `0 < low <= high`, finite: for positive floats the bit patterns are ordered
/// like the values, and every other value (negative, NaN, an infinity) lies outside, so the
/// patterns from `low`'s to `high`'s are one interval and one unsigned comparison tests it.
#[inline(always)]
fn bits_within(value: f32, low: f32, high: f32) -> bool {
    value.to_bits().wrapping_sub(low.to_bits()) <= high.to_bits() - low.to_bits()
}

/// [`in_range`] from 0 to `high` (finite, non-negative) as one unsigned comparison of the bit
/// patterns: adding `+0.0` turns `-0.0`, the one negative float in the range, into `+0.0` and
/// leaves every other value as it is; NaN and the infinities lie above `high`'s pattern.
#[inline(always)]
fn bits_at_most(value: f32, high: f32) -> bool {
    (value + 0.0).to_bits() <= high.to_bits()
}

impl Config {
    /// Checks the struct size and every field against its documented range.
    ///
    /// Out of line: `gvf_dcf_init`, `gvf_dcf_set_config` and the shape setters share it (none is
    /// per tick). The ranges are tested on the floats' bit patterns, one integer comparison each
    /// (a NaN or an infinity falls outside every range); which error a refusal gives is sorted
    /// out off that path, in a cold function.
    #[inline(never)]
    pub fn validate(&self) -> Result<(), Error> {
        self.check_struct_size()?;
        let valid = bits_within(self.radius_m, MIN_AXIS_M, MAX_RADIUS_M)
            & bits_at_most(self.gain_k, MAX_GAIN_K)
            & bits_at_most(self.gain_ke, MAX_GVF_GAIN)
            & bits_at_most(self.gain_kn, MAX_GVF_GAIN)
            & (self.timeout_ms <= MAX_TIMEOUT_MS)
            & (self.max_neighbors as usize <= MAX_NEIGHBORS)
            & (self.predict_phase <= 1);
        // The direction and the roll limit (NaN fails both).
        if valid && self.command_gains().is_ok() {
            Ok(())
        } else {
            Err(self.refusal())
        }
    }

    /// Why [`Config::validate`] refused a configuration of this version's size:
    /// [`Error::NotFinite`] when a float is NaN or infinite, else [`Error::InvalidConfig`].
    #[cold]
    #[inline(never)]
    fn refusal(&self) -> Error {
        if all_finite(&[
            self.radius_m,
            self.gain_k,
            self.gain_ke,
            self.gain_kn,
            self.roll_max_rad,
        ]) {
            Error::InvalidConfig
        } else {
            Error::NotFinite
        }
    }

    /// The phase rate per unit ground speed on the nominal member of `curve`,
    /// `-s / (1000 L(r))` with `L` the curve's length per radian of phase `[rad/ms / (m/s)]` (a
    /// neighbour on a circle of radius `r` at speed `v` moves by `-s v / r` rad/s), or 0 with
    /// prediction off, of a validated configuration. Out of line, for the state's shape:
    /// `gvf_dcf_init`, `gvf_dcf_set_config` and the shape setters share it, each on the
    /// configuration it has just validated.
    #[inline(never)]
    pub(crate) fn phase_rate_per_mps(&self, curve: &Shape<'_>) -> f32 {
        // `-s` as a float: the validated direction is +-1, converted exactly (no decode of it).
        let minus_s = self.direction.wrapping_neg() as f32;
        if self.predict_phase == 0 {
            0.0
        } else {
            checked_div(minus_s, curve.metres_per_rad(self.radius_m) * 1000.0).unwrap_or(0.0)
        }
    }

    /// The tracker's gains, after checking the part of [`Config::validate`] that bounds the command
    /// itself: the direction is `+-1` and the roll limit in `(0, 1.5]` (NaN fails both). The tick
    /// checks these again (a state overwritten by hand must not shape the command).
    #[inline]
    pub(crate) fn command_gains(&self) -> Result<GvfGains, Error> {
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
pub(crate) fn finite_within(value: f32, limit: f32) -> bool {
    value.to_bits() << 1 <= limit.to_bits() << 1
}

impl Vehicle {
    pub(crate) fn validate(&self) -> Result<Kinematics, Error> {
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
    pub(crate) fn refusal(&self) -> Error {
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
    /// `sizeof(struct gvf_dcf_gvf_params)`, as `gvf_dcf_gvf_params_default` sets it; the size of an earlier version of the
    /// struct is served too (the fields it lacks take their defaults), any other value is refused
    /// with `GVF_DCF_STATUS_STRUCT_SIZE` `[bytes]`.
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
    pub(crate) fn gains(&self) -> Result<GvfGains, Error> {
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
    /// `sizeof(struct gvf_dcf_ellipse)`, as `gvf_dcf_ellipse_init` sets it; the size of an earlier version of the
    /// struct is served too (the fields it lacks take their defaults), any other value is refused
    /// with `GVF_DCF_STATUS_STRUCT_SIZE` `[bytes]`.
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
    /// `sizeof(struct gvf_dcf_gvf_output)`, as `gvf_dcf_gvf_output_init` sets it (the library writes it in a tick output); the size of an earlier version of the
    /// struct is served too (the fields it lacks take their defaults), any other value is refused
    /// with `GVF_DCF_STATUS_STRUCT_SIZE` `[bytes]`.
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
    pub(crate) fn is_finite(&self) -> bool {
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
pub(crate) fn tracked_output(
    command: Result<GvfCommand, Degenerate>,
) -> Result<Tracked<GvfOutput>, Error> {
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
    if law_output_is_finite(&tracked.output) {
        Ok(tracked)
    } else {
        Err(Error::OutOfRange)
    }
}

/// `true` when every value of `output` is finite, for an output of the tracking law
/// ([`crate::gvf::track_circle`], [`crate::gvf::track_with_velocity`]) on validated kinematics, or of
/// its safe command: four of its seven values are tested.
///
/// The law makes `omega = omega_d + kn (m x md)`, and a sum is finite only when both terms are (an
/// infinite or NaN term makes it infinite or NaN; `kn h` is finite only for a finite `h`), so a
/// finite `omega` has a finite `omega_d` and heading error. The roll is
/// `roll_from_turn_rate(omega, v, pitch)`, finite for a finite `omega` at a finite speed and pitch
/// (an `omega v` that overflows gives a quarter-turn, clamped). The safe command's other values
/// are zeros.
#[inline(always)]
fn law_output_is_finite(output: &GvfOutput) -> bool {
    all_finite(&[
        output.error,
        output.omega_rad_s,
        output.n_norm,
        output.t_norm,
    ])
}

/// `u` brought back to `+-margin_m` (only f32 rounding can take it beyond) `[m]`.
#[cold]
#[inline(never)]
pub(crate) fn to_margin(u_m: f32, margin_m: f32) -> f32 {
    margin_m.copysign(u_m)
}

pub(crate) fn center_of(east_m: f32, north_m: f32) -> Result<Vector2<f32>, Error> {
    if finite_within(east_m, MAX_POSITION_M) & finite_within(north_m, MAX_POSITION_M) {
        Ok(Vector2::new(east_m, north_m))
    } else if east_m.is_finite() && north_m.is_finite() {
        Err(Error::OutOfRange)
    } else {
        Err(Error::NotFinite)
    }
}

/// Input of one navigation tick.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TickInput {
    /// `sizeof(struct gvf_dcf_tick_input)`, as `gvf_dcf_tick_input_init` sets it; the size of an earlier version of the
    /// struct is served too (the fields it lacks take their defaults), any other value is refused
    /// with `GVF_DCF_STATUS_STRUCT_SIZE` `[bytes]`.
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
    /// `sizeof(struct gvf_dcf_wind)`, as `gvf_dcf_wind_init` sets it; the size of an earlier version of the
    /// struct is served too (the fields it lacks take their defaults), any other value is refused
    /// with `GVF_DCF_STATUS_STRUCT_SIZE` `[bytes]`.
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
    /// ([`Error::OutOfRange`]). Out of line: `gvf_dcf_set_wind` and `gvf_dcf_get_wind` share it.
    /// The ranges are tested on the floats' bit patterns (a NaN or an infinity falls outside
    /// every range); which error a refusal gives is sorted out off that path
    /// ([`refusal_of_three`]).
    #[inline(never)]
    pub(crate) fn validate(&self) -> Result<(), Error> {
        self.check_struct_size()?;
        if finite_within(self.east_mps, MAX_SPEED_MPS)
            & finite_within(self.north_mps, MAX_SPEED_MPS)
            & bits_at_most(self.airspeed_mps, MAX_SPEED_MPS)
        {
            Ok(())
        } else {
            Err(refusal_of_three(
                self.east_mps,
                self.north_mps,
                self.airspeed_mps,
            ))
        }
    }

    /// The circles in this (validated) wind ([`crate::curve::WindCircleFamily`]) for travel in the direction
    /// `s`, with the wind taken as at most `ratio_max` times the airspeed (a stronger one is scaled
    /// down to it): `None` when there is no wind to account for (no wind, `ratio_max` 0, or an
    /// airspeed below 1 m/s), the plain circles' phase then applying exactly.
    pub(crate) fn family(&self, ratio_max: f32, s: f32) -> Option<WindCircleFamily> {
        let wind = Vector2::new(self.east_mps, self.north_mps);
        WindCircleFamily::bounded(wind, self.airspeed_mps, s, ratio_max)
    }
}

/// Why three values failed a range test that every NaN and infinity fails too:
/// [`Error::NotFinite`] when one is NaN or infinite, else [`Error::OutOfRange`]. The cold path
/// of [`Wind::validate`] and of [`crate::wind_estimate::WindEstimator::update`]: one body for
/// both.
#[cold]
#[inline(never)]
pub(crate) fn refusal_of_three(a: f32, b: f32, c: f32) -> Error {
    if all_finite(&[a, b, c]) {
        Error::OutOfRange
    } else {
        Error::NotFinite
    }
}

/// Output of one navigation tick: everything the glue flies and reports.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TickOutput {
    /// `sizeof(struct gvf_dcf_tick_output)`, as `gvf_dcf_tick_output_init` sets it; the size of an earlier version of the
    /// struct is served too (the fields it lacks take their defaults), any other value is refused
    /// with `GVF_DCF_STATUS_STRUCT_SIZE` `[bytes]`.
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

/// The arguments of an ellipse: semi-axes `a_m`, `b_m` and rotation `alpha_rad` finite
/// ([`Error::NotFinite`]), the semi-axes in `[1, 10000]` m ([`Error::InvalidConfig`]). Out of
/// line: `gvf_dcf_set_ellipse` and the plain orbits share it.
#[inline(never)]
pub(crate) fn check_ellipse_args(a_m: f32, b_m: f32, alpha_rad: f32) -> Result<(), Error> {
    if !all_finite(&[a_m, b_m, alpha_rad]) {
        return Err(Error::NotFinite);
    }
    if !(in_range(a_m, MIN_AXIS_M, MAX_RADIUS_M) && in_range(b_m, MIN_AXIS_M, MAX_RADIUS_M)) {
        return Err(Error::InvalidConfig);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bit_pattern_range_tests_agree_with_the_float_comparisons() {
        let values = [
            0.0,
            -0.0,
            f32::from_bits(1),
            -f32::from_bits(1),
            f32::MIN_POSITIVE,
            0.5,
            1.0,
            1.0 - f32::EPSILON / 2.0,
            1.0 + f32::EPSILON,
            -1.0,
            99.99999,
            100.0,
            100.00001,
            1000.0,
            1000.0001,
            10_000.0,
            10_000.001,
            -10_000.0,
            f32::MAX,
            f32::MIN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            -f32::NAN,
        ];
        for value in values {
            assert_eq!(
                bits_within(value, MIN_AXIS_M, MAX_RADIUS_M),
                in_range(value, MIN_AXIS_M, MAX_RADIUS_M),
                "{value:e}"
            );
            for high in [MAX_GAIN_K, MAX_GVF_GAIN, MAX_SPEED_MPS] {
                assert_eq!(
                    bits_at_most(value, high),
                    in_range(value, 0.0, high),
                    "{value:e} <= {high}"
                );
            }
        }
    }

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
}
