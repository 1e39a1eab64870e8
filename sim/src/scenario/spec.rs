//! The scenario file as written: one type per table, with the defaults of the keys left out.

use std::path::PathBuf;

use serde::Deserialize;
use serde::de::IgnoredAny;

use crate::windfield::WindSpec;

/// A scenario file as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Name (output folder `out/<name>`); defaults to the file's stem.
    pub name: Option<String>,
    /// Simulated time `[s]`.
    #[serde(default = "defaults::duration_s")]
    pub duration_s: f64,
    /// Seed of every random draw (starts, GPS noise, link losses).
    #[serde(default)]
    pub seed: u64,
    /// The airframe's NAVIGATION_FREQUENCY: how often `State::step` runs `[Hz]`.
    #[serde(default = "defaults::navigation_hz")]
    pub navigation_hz: f64,
    /// How often the time series is recorded `[Hz]`.
    #[serde(default = "defaults::record_hz")]
    pub record_hz: f64,
    /// What flies: fixed-wing aircraft (the default) or rovers.
    #[serde(default)]
    pub vehicle: VehicleSpec,
    /// The aircraft (their ids; the fixed-wing model's airspeed and roll lag).
    #[serde(default)]
    pub aircraft: AircraftSpec,
    /// Where they start.
    #[serde(default)]
    pub start: StartSpec,
    /// The target circle (its radius is the nominal size `r`; with `[ellipse]` the semi-axis `a`).
    #[serde(default)]
    pub circle: CircleSpec,
    /// Fly ellipses instead: semi-axes `circle.radius_m` (along east before the rotation) and
    /// `ellipse.b_m`, turned clockwise by `ellipse.alpha_deg` (none: circles).
    #[serde(default)]
    pub ellipse: Option<EllipseSpec>,
    /// Tracker and formation gains.
    #[serde(default)]
    pub gains: GainsSpec,
    /// The formation graph.
    pub formation: FormationSpec,
    /// The radio link carrying the phases.
    #[serde(default)]
    pub link: LinkSpec,
    /// The wind: steady, slowly turning, gusting.
    #[serde(default)]
    pub wind: WindSpec,
    /// What the aircraft know of the wind, and whether they fly the wind-aware formation tick.
    #[serde(default)]
    pub wind_aware: WindAwareSpec,
    /// GPS errors.
    #[serde(default)]
    pub gps: GpsSpec,
    /// How the run is judged.
    #[serde(default)]
    pub analysis: AnalysisSpec,
    /// Injected faults (none by default).
    #[serde(default)]
    pub faults: FaultsSpec,
}

/// Defaults of the keys whose section has no `Default` (the file itself, the random start, the
/// faults' per-entry counts).
mod defaults {
    pub fn duration_s() -> f64 {
        600.0
    }
    pub fn navigation_hz() -> f64 {
        20.0
    }
    pub fn record_hz() -> f64 {
        10.0
    }
    pub fn min_distance_m() -> f64 {
        150.0
    }
    pub fn max_distance_m() -> f64 {
        400.0
    }
    pub fn one_tick() -> u32 {
        1
    }
}

/// `[aircraft]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AircraftSpec {
    /// Aircraft ids (1 to 255); may be left out when the formation file lists them.
    pub ids: Option<Vec<u8>>,
    /// Constant airspeed `[m/s]`.
    pub airspeed_mps: f64,
    /// Time constant of the roll loop (roll follows its set point with this first-order lag) `[s]`.
    pub roll_time_constant_s: f64,
}

impl Default for AircraftSpec {
    fn default() -> Self {
        AircraftSpec {
            ids: None,
            airspeed_mps: 13.0,
            roll_time_constant_s: 0.5,
        }
    }
}

/// `[vehicle] kind`: which model every vehicle of the formation follows.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum VehicleKind {
    /// A fixed-wing aircraft at constant airspeed in coordinated turns, drifting with the wind
    /// (`model/aircraft_model.h`; `[aircraft] airspeed_mps`, `roll_time_constant_s`).
    #[default]
    FixedWing,
    /// A car-like rover, Paparazzi's NPS rover (`nps_fdm_rover.c`) under its steering guidance
    /// (`rover_guidance_steering.c`): a kinematic bicycle at constant ground speed with bounded
    /// steering ([`crate::rover`]).
    Rover,
}

impl VehicleKind {
    /// `fixed_wing`, `rover` (as in the scenario file).
    pub fn as_str(self) -> &'static str {
        match self {
            VehicleKind::FixedWing => "fixed_wing",
            VehicleKind::Rover => "rover",
        }
    }
}

/// `[vehicle]`: the kind, and the rover's keys (refused with a fixed-wing).
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
#[serde(default, deny_unknown_fields)]
pub struct VehicleSpec {
    /// `"fixed_wing"` (default) or `"rover"`.
    pub kind: VehicleKind,
    /// The rover's constant ground speed (default 1.5) `[m/s]`.
    pub speed_mps: Option<f64>,
    /// The rover's steering limit, the airframe's `MAX_DELTA` (default 15) `[deg]`.
    pub max_steering_deg: Option<f64>,
    /// The rover's distance between its axles, the airframe's `DRIVE_SHAFT_DISTANCE` (default
    /// 0.25) `[m]`.
    pub wheelbase_m: Option<f64>,
    /// Time constant of the first-order lag of the wheels behind the steering command (default 0:
    /// none, as in NPS) `[s]`.
    pub steering_time_constant_s: Option<f64>,
}

/// A rover's model parameters, defaults filled in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoverSpec {
    /// Constant ground speed `[m/s]`.
    pub speed_mps: f64,
    /// Steering limit `MAX_DELTA` `[deg]`.
    pub max_steering_deg: f64,
    /// Drive-shaft distance `L` `[m]`.
    pub wheelbase_m: f64,
    /// Steering lag (0: none) `[s]`.
    pub steering_time_constant_s: f64,
}

impl RoverSpec {
    /// The defaults: the NPS rover example's airframe (`rover_steering.xml`: `MAX_DELTA` 15 deg,
    /// `DRIVE_SHAFT_DISTANCE` 0.25 m) driving at 1.5 m/s, its wheels following the command at once.
    pub const DEFAULT: RoverSpec = RoverSpec {
        speed_mps: 1.5,
        max_steering_deg: 15.0,
        wheelbase_m: 0.25,
        steering_time_constant_s: 0.0,
    };

    /// The tightest turn's radius, `L / tan(MAX_DELTA)` `[m]`.
    pub fn min_turn_radius_m(&self) -> f64 {
        self.wheelbase_m / self.max_steering_deg.to_radians().tan()
    }

    /// The fastest turn, `v tan(MAX_DELTA) / L` `[rad/s]`.
    pub fn max_turn_rate_rad_s(&self) -> f64 {
        self.speed_mps / self.min_turn_radius_m()
    }
}

impl VehicleSpec {
    /// The rover's parameters, defaults filled in; `None` for a fixed-wing.
    pub fn rover(&self) -> Option<RoverSpec> {
        (self.kind == VehicleKind::Rover).then(|| {
            let d = RoverSpec::DEFAULT;
            RoverSpec {
                speed_mps: self.speed_mps.unwrap_or(d.speed_mps),
                max_steering_deg: self.max_steering_deg.unwrap_or(d.max_steering_deg),
                wheelbase_m: self.wheelbase_m.unwrap_or(d.wheelbase_m),
                steering_time_constant_s: self
                    .steering_time_constant_s
                    .unwrap_or(d.steering_time_constant_s),
            }
        })
    }
}

/// `[start]`: `mode = "random" | "positions" | "on_circle"`.
#[derive(Clone, Debug, Deserialize)]
#[serde(tag = "mode", rename_all = "snake_case", deny_unknown_fields)]
pub enum StartSpec {
    /// Each aircraft at a random distance from the centre, random bearing and heading (the seed's).
    Random {
        /// Nearest start to the centre `[m]`.
        #[serde(default = "defaults::min_distance_m")]
        min_distance_m: f64,
        /// Farthest start `[m]`.
        #[serde(default = "defaults::max_distance_m")]
        max_distance_m: f64,
    },
    /// Given positions (east, north) and headings (clockwise from north).
    Positions {
        /// `[[east, north], ..]` relative to the flight-plan origin `[m]`.
        positions_m: Vec<[f64; 2]>,
        /// Heading of each aircraft, clockwise from north `[deg]`.
        headings_deg: Vec<f64>,
    },
    /// On the target circle at the given phases (from east, counter-clockwise), flying along it.
    OnCircle {
        /// Phase of each aircraft `[deg]`.
        phases_deg: Vec<f64>,
    },
}

impl Default for StartSpec {
    fn default() -> Self {
        StartSpec::Random {
            min_distance_m: defaults::min_distance_m(),
            max_distance_m: defaults::max_distance_m(),
        }
    }
}

/// Direction of travel on the circle.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// `s = +1`.
    #[default]
    Clockwise,
    /// `s = -1`.
    CounterClockwise,
}

impl Direction {
    /// `s`.
    pub fn sign(self) -> i32 {
        match self {
            Direction::Clockwise => 1,
            Direction::CounterClockwise => -1,
        }
    }
}

/// `[ellipse]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EllipseSpec {
    /// The other semi-axis `b` of the nominal member `[m]`.
    pub b_m: f64,
    /// Clockwise rotation `[deg]`.
    #[serde(default)]
    pub alpha_deg: f64,
}

/// `[circle]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CircleSpec {
    /// Centre (the CIRCLE waypoint), east and north `[m]`.
    pub center_m: [f64; 2],
    /// Nominal radius `r` `[m]`.
    pub radius_m: f64,
    /// `"clockwise"` or `"counter_clockwise"`.
    pub direction: Direction,
}

impl Default for CircleSpec {
    /// The library's default circle (`Config::default()`), around the origin.
    fn default() -> Self {
        let config = gvf_dcf::Config::default();
        CircleSpec {
            center_m: [0.0, 0.0],
            radius_m: f64::from(config.radius_m),
            direction: if config.direction < 0 {
                Direction::CounterClockwise
            } else {
                Direction::Clockwise
            },
        }
    }
}

/// `[gains]`: the library's `Config`.
#[derive(Clone, Debug, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GainsSpec {
    /// Formation gain `k` `[m/rad]`.
    pub k: f64,
    /// Vector-field gain `ke`.
    pub ke: f64,
    /// Alignment gain `kn` `[1/s]`.
    pub kn: f64,
    /// Roll limit `[rad]`.
    pub roll_max_rad: f64,
    /// Phases older than this are left out `[ms]`.
    pub timeout_ms: u32,
    /// Size of each aircraft's neighbour table.
    pub max_neighbors: u32,
    /// Predict neighbours' phases forward by their age.
    pub predict_phase: bool,
    /// A received phase that contradicts the prediction from the neighbour's previous record by more
    /// than this is kept out (`Error::PhaseGated`, `State::set_link`); 0 turns the gate off `[deg]`.
    pub phase_gate_deg: f64,
}

impl Default for GainsSpec {
    /// The library's own defaults (`Config::default()`: the paper's flight).
    fn default() -> Self {
        let config = gvf_dcf::Config::default();
        GainsSpec {
            k: f64::from(config.gain_k),
            ke: f64::from(config.gain_ke),
            kn: f64::from(config.gain_kn),
            roll_max_rad: f64::from(config.roll_max_rad),
            timeout_ms: config.timeout_ms,
            max_neighbors: config.max_neighbors,
            predict_phase: config.predict_phase != 0,
            // The library's default: off.
            phase_gate_deg: 0.0,
        }
    }
}

/// `[formation]`: `file = "x.json"` (upstream format), or inline `topology` + `desired_angles_ddeg`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FormationSpec {
    /// The ground script's JSON, relative to the scenario file.
    pub file: Option<PathBuf>,
    /// Incidence matrix, one row per aircraft (in `aircraft.ids` order), one column per edge.
    pub topology: Option<Vec<Vec<f64>>>,
    /// Desired angle of each edge, in tenths of a degree as the ground script sends it `[ddeg]`.
    pub desired_angles_ddeg: Option<Vec<i16>>,
    /// The old key (degrees): refused with a pointer to `desired_angles_ddeg`.
    #[serde(default)]
    pub desired_angles_deg: Option<IgnoredAny>,
}

/// `[link]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LinkSpec {
    /// How often each aircraft sends its phase to each neighbour `[Hz]`.
    pub rate_hz: f64,
    /// Probability that a message is lost, in `[0, 1]`.
    pub loss: f64,
    /// Delay from sending to reception `[ms]`.
    pub latency_ms: f64,
    /// Uniform extra delay in `[0, jitter_ms]` `[ms]`.
    pub jitter_ms: f64,
    /// Windows `[[t1, t2], ..]` during which every radio is off `[s]`.
    pub blackouts_s: Vec<[f64; 2]>,
    /// The link latency the aircraft are configured with (`State::set_link`): a received phase is
    /// aged as if measured that long before its arrival; 0 ages it from its arrival `[ms]`.
    pub compensate_ms: u32,
}

impl Default for LinkSpec {
    fn default() -> Self {
        LinkSpec {
            rate_hz: 2.0,
            loss: 0.0,
            latency_ms: 50.0,
            jitter_ms: 0.0,
            blackouts_s: Vec::new(),
            compensate_ms: 0,
        }
    }
}

/// `[wind_aware] mode`: which formation tick the aircraft fly, and with what wind.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum WindAwareMode {
    /// `State::step`: the wind is ignored (the spread formation swings once a lap).
    #[default]
    Off,
    /// `State::step_wind` with the model's true wind and airspeed (plus `wind_noise_mps` and
    /// `airspeed_noise_mps`).
    True,
    /// `State::step_wind` with each aircraft's own `WindEstimator`, fed the GPS ground velocity
    /// (with `gps.velocity_noise_mps`); `State::step` until the estimate is ready.
    Onboard,
}

impl WindAwareMode {
    /// `off`, `true`, `onboard` (as in the scenario file).
    pub fn as_str(self) -> &'static str {
        match self {
            WindAwareMode::Off => "off",
            WindAwareMode::True => "true",
            WindAwareMode::Onboard => "onboard",
        }
    }
}

/// `[wind_aware]`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(default, deny_unknown_fields)]
pub struct WindAwareSpec {
    /// `"off"`, `"true"` or `"onboard"`.
    pub mode: WindAwareMode,
    /// The wind bound `|w| / v` in `[0, 0.8]` (`State::set_wind_bound`): a stronger wind is scaled
    /// down to it. Used when `mode` is not `off`.
    pub ratio_max: f64,
    /// Standard deviation of the white noise on the airspeed given to `step_wind` (`true`) `[m/s]`.
    pub airspeed_noise_mps: f64,
    /// Standard deviation of the white noise on each axis of the wind given to `step_wind`
    /// (`true`) `[m/s]`.
    pub wind_noise_mps: f64,
    /// Time constant of the on-board `WindEstimator` (`onboard`) `[s]`.
    pub estimator_tau_s: f64,
}

impl Default for WindAwareSpec {
    fn default() -> Self {
        WindAwareSpec {
            mode: WindAwareMode::Off,
            ratio_max: 0.4,
            airspeed_noise_mps: 0.0,
            wind_noise_mps: 0.0,
            estimator_tau_s: 60.0,
        }
    }
}

/// `[gps]`: position errors as a first-order Gauss-Markov process, plus white velocity noise.
#[derive(Clone, Debug, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GpsSpec {
    /// Horizontal position accuracy (RMS of the 2-D error; each axis gets `noise_m / sqrt 2`) `[m]`.
    pub noise_m: f64,
    /// Correlation time of the position error; 0 for white noise `[s]`.
    pub correlation_s: f64,
    /// Standard deviation of each velocity component `[m/s]`.
    pub velocity_noise_mps: f64,
}

impl Default for GpsSpec {
    fn default() -> Self {
        GpsSpec {
            noise_m: 0.0,
            correlation_s: 60.0,
            velocity_noise_mps: 0.0,
        }
    }
}

/// `[analysis]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AnalysisSpec {
    /// Settled means every edge error within `+-band_deg` `[deg]`.
    pub band_deg: f64,
    /// The rate fit starts when the error norm is below this `[deg]`.
    pub fit_upper_deg: f64,
    /// and ends when it falls below this `[deg]`.
    pub fit_lower_deg: f64,
    /// The fit starts only after every aircraft is this close to its commanded circle `[m]`.
    pub on_circle_tolerance_m: f64,
    /// Settled means the errors stay within the band from the settle time to the end of the run,
    /// and that this final stretch lasts at least this long `[s]`.
    pub settle_dwell_s: f64,
}

impl Default for AnalysisSpec {
    fn default() -> Self {
        AnalysisSpec {
            band_deg: 10.0,
            fit_upper_deg: 60.0,
            fit_lower_deg: 2.0,
            on_circle_tolerance_m: 10.0,
            settle_dwell_s: 60.0,
        }
    }
}

/// `[faults]`: what goes wrong during the flight. The defaults inject nothing.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(default, deny_unknown_fields)]
pub struct FaultsSpec {
    /// Aircraft that never send their phase (they still receive and fly the formation law).
    pub silent_ids: Vec<u8>,
    /// Probability that a delivered message is delivered a second time, in `[0, 1]`.
    pub duplicate: f64,
    /// The copy arrives uniformly within this long after the original `[ms]`.
    pub duplicate_delay_ms: f64,
    /// Messages that arrive late (after more than the timeout, say).
    pub late: Option<LateSpec>,
    /// The `u32` millisecond clock at `t = 0`; `now_ms = clock_start_ms + t` wrapping `[ms]`.
    pub clock_start_ms: u32,
    /// In-flight reconfigurations (`DCF_REG_TABLE` clear, then the formation registered again).
    pub reconfigure: Vec<ReconfigureSpec>,
    /// GPS glitches: the position the library sees jumps for a few ticks.
    pub gps_glitches: Vec<GlitchSpec>,
    /// The estimator gives a NaN position for a few ticks.
    pub nan_positions: Vec<NanSpec>,
}

impl Default for FaultsSpec {
    fn default() -> Self {
        FaultsSpec {
            silent_ids: Vec::new(),
            duplicate: 0.0,
            duplicate_delay_ms: 200.0,
            late: None,
            clock_start_ms: 0,
            reconfigure: Vec::new(),
            gps_glitches: Vec::new(),
            nan_positions: Vec::new(),
        }
    }
}

/// `[faults] late = { probability = 0.1, delay_ms = 2500 }`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LateSpec {
    /// Probability that a message (not lost) is held back, in `[0, 1]`.
    pub probability: f64,
    /// Extra delay of such a message `[ms]`.
    pub delay_ms: f64,
}

/// `[[faults.reconfigure]]`: at `t_s` every aircraft's table is cleared (`DCF_REG_TABLE` with
/// `nei_id = 0`); `gap_s` later the formation is registered again as `dcfInitTables.py` does, with
/// `desired_angles_ddeg` (one per edge) if given, else the formation's.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ReconfigureSpec {
    /// Time of the clear `[s]`.
    pub t_s: f64,
    /// Time from the clear to the new registrations `[s]`.
    #[serde(default)]
    pub gap_s: f64,
    /// New desired angle of each edge, in tenths of a degree as sent `[ddeg]`.
    pub desired_angles_ddeg: Option<Vec<i16>>,
    /// The old key (degrees): refused with a pointer to `desired_angles_ddeg`.
    #[serde(default)]
    pub desired_angles_deg: Option<IgnoredAny>,
}

/// `[[faults.gps_glitches]]`: aircraft `id`'s position as the library sees it is offset by
/// `offset_m` (east, north) for `ticks` navigation ticks from `t_s`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GlitchSpec {
    /// Aircraft id.
    pub id: u8,
    /// Start `[s]`.
    pub t_s: f64,
    /// Offset east, north `[m]`.
    pub offset_m: [f64; 2],
    /// Number of navigation ticks.
    #[serde(default = "defaults::one_tick")]
    pub ticks: u32,
}

/// `[[faults.nan_positions]]`: aircraft `id`'s estimator gives a NaN position for `ticks`
/// navigation ticks from `t_s`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct NanSpec {
    /// Aircraft id.
    pub id: u8,
    /// Start `[s]`.
    pub t_s: f64,
    /// Number of navigation ticks.
    #[serde(default = "defaults::one_tick")]
    pub ticks: u32,
}
