//! Scenario files (TOML): vehicles (fixed-wing aircraft or rovers), aircraft ids, starts, circle,
//! gains, formation, link, wind, GPS, analysis, faults.
//!
//! Every key is documented in `sim/scenarios/README.md`; unknown keys are refused so that a typo is
//! an error, not a silently ignored setting. The formation is either inline (`topology`,
//! `desired_angles_ddeg`) or the upstream ground-script JSON (`formation.file`, relative to the
//! scenario file). Desired angles are in tenths of a degree everywhere (900 = 90 degrees), as the
//! ground script sends them to the aircraft.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use serde::Deserialize;
use serde::de::IgnoredAny;

use crate::graph::{Formation, MAX_ANGLE_DDEG};
use crate::shape::Track;
use crate::windfield::WindField;
pub use crate::windfield::WindSpec;

/// The built-in scenario of the paper's flight.
pub const PAPER_TOML: &str = include_str!("../scenarios/paper.toml");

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

/// The ranges every value is checked against, shared by scenario files and the command line.
pub mod limits {
    /// `circle.radius_m`, `check --radius` `[m]`.
    pub const RADIUS_M: (f64, f64) = (1.0, 10_000.0);
    /// `gains.k`, `check --gain` `[m/rad]`.
    pub const GAIN_K: (f64, f64) = (0.0, 1000.0);
    /// `aircraft.airspeed_mps`, `check --airspeed` `[m/s]`.
    pub const AIRSPEED_MPS: (f64, f64) = (1.0, 100.0);
    /// `vehicle.speed_mps` of a rover: from the steering guidance's `MIN_SPEED` `[m/s]`.
    pub const ROVER_SPEED_MPS: (f64, f64) = (crate::rover::MIN_SPEED_MPS, 30.0);
}

/// Checks that `value` is finite and within `low..=high`; `key` names it and `unit` follows the
/// bounds in the error.
pub fn within(key: &str, value: f64, low: f64, high: f64, unit: &str) -> Result<()> {
    if !(value.is_finite() && value >= low && value <= high) {
        bail!("`{key}`: expected a value from {low} to {high} {unit}, found {value}");
    }
    Ok(())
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

/// A checked scenario, ready to simulate.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// Name (for the output folder).
    pub name: String,
    /// The file as written (with everything checked).
    pub spec: ScenarioFile,
    /// The formation, with rows in `ids` order.
    pub formation: Formation,
}

impl Scenario {
    /// The curves the formation flies, about the circle's centre: circles, or the ellipses of
    /// `[ellipse]` (whose values [`Scenario::validate`] has checked with the same constructor).
    pub fn track(&self) -> Track {
        let center_m = self.spec.circle.center_m;
        match &self.spec.ellipse {
            None => {
                let wind = WindField::new(&self.spec.wind, self.spec.seed, 1.0).steady_mps(0.0);
                Track::circles(center_m)
                    .with_wind_ratio(self.wind_ratio())
                    .with_wind_shift(
                        wind,
                        self.speed_mps(),
                        f64::from(self.spec.circle.direction.sign()),
                    )
            }
            Some(e) => Track::ellipses(
                center_m,
                e.b_m / self.spec.circle.radius_m,
                e.alpha_deg.to_radians(),
            )
            .unwrap_or_else(|| Track::circles(center_m)),
        }
    }

    /// The wind bound the aircraft are configured with (`State::set_wind_bound`): `ratio_max` when
    /// they fly the wind-aware tick, 0 otherwise.
    pub fn wind_ratio(&self) -> f64 {
        if self.spec.wind_aware.mode == WindAwareMode::Off {
            0.0
        } else {
            self.spec.wind_aware.ratio_max
        }
    }

    /// The vehicles' speed `v`: the fixed-wing's airspeed (`aircraft.airspeed_mps`) or the rover's
    /// ground speed (`vehicle.speed_mps`) `[m/s]`.
    pub fn speed_mps(&self) -> f64 {
        match self.spec.vehicle.rover() {
            Some(rover) => rover.speed_mps,
            None => self.spec.aircraft.airspeed_mps,
        }
    }

    /// The rover's parameters; `None` for fixed-wing aircraft.
    pub fn rover(&self) -> Option<RoverSpec> {
        self.spec.vehicle.rover()
    }

    /// Aircraft ids, in formation row order.
    pub fn ids(&self) -> &[u8] {
        &self.formation.ids
    }

    /// The built-in scenario of the paper's flight.
    pub fn paper() -> Scenario {
        Scenario::from_toml_str(PAPER_TOML, "paper.toml", None)
            .unwrap_or_else(|e| panic!("the built-in paper scenario is broken: {e:#}"))
    }

    /// Reads a scenario file.
    pub fn load(path: &Path) -> Result<Scenario> {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read scenario file {}", path.display()))?;
        let is_json = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("json"))
            || text.trim_start().starts_with('{');
        if is_json {
            bail!(
                "{}: expected a scenario file (TOML, see sim/scenarios/README.md), found a formation JSON (the ground script's file); name it in a scenario with `[formation] file = \"{}\"`, or analyse it with `dcf-sim check {}`",
                path.display(),
                path.file_name()
                    .map_or_else(String::new, |f| f.to_string_lossy().into_owned()),
                path.display()
            );
        }
        let origin = path.display().to_string();
        let base = path.parent().map(Path::to_path_buf);
        let mut scenario = Scenario::from_toml_str(&text, &origin, base.as_deref())?;
        if let (None, Some(stem)) = (&scenario.spec.name, path.file_stem()) {
            scenario.name = stem.to_string_lossy().into_owned();
        }
        Ok(scenario)
    }

    /// Parses and checks scenario text; `origin` names it in errors, `base` is where a formation
    /// file is looked for.
    pub fn from_toml_str(text: &str, origin: &str, base: Option<&Path>) -> Result<Scenario> {
        let spec: ScenarioFile = toml::from_str(text)
            .map_err(|e| anyhow::anyhow!("{origin}: {}", e.to_string().trim_end()))?;
        if spec.vehicle.kind == VehicleKind::Rover {
            refuse_fixed_wing_keys(text).with_context(|| origin.to_string())?;
        }
        let formation = resolve_formation(&spec, base).with_context(|| origin.to_string())?;
        let name = spec.name.clone().unwrap_or_else(|| "scenario".to_string());
        let scenario = Scenario {
            name,
            spec,
            formation,
        };
        scenario.validate().with_context(|| origin.to_string())?;
        Ok(scenario)
    }

    /// Checks every value against what the simulator and the library accept.
    pub fn validate(&self) -> Result<()> {
        let s = &self.spec;
        let n = self.formation.ids.len();
        if let Some(e) = &s.ellipse {
            let aspect = e.b_m / s.circle.radius_m;
            let (lo, hi) = (gvf_dcf::curve::MIN_ASPECT, gvf_dcf::curve::MAX_ASPECT);
            // The library's own check (EllipseFamily::new), so the file means what the aircraft flies.
            if Track::ellipses(s.circle.center_m, aspect, e.alpha_deg.to_radians()).is_none() {
                bail!(
                    "`ellipse`: b_m / circle.radius_m = {aspect} and alpha_deg = {}: expected an aspect from {lo} to {hi} and a finite angle",
                    e.alpha_deg
                );
            }
        }
        positive("duration_s", s.duration_s, "a positive number of seconds")?;
        if s.duration_s > 100_000.0 {
            bail!(
                "`duration_s`: expected at most 100000 s, found {}",
                s.duration_s
            );
        }
        within("navigation_hz", s.navigation_hz, 1.0, 1000.0, "Hz")?;
        within(
            "record_hz",
            s.record_hz,
            0.1,
            s.navigation_hz,
            "Hz (at most navigation_hz)",
        )?;
        within(
            "aircraft.airspeed_mps",
            s.aircraft.airspeed_mps,
            limits::AIRSPEED_MPS.0,
            limits::AIRSPEED_MPS.1,
            "m/s",
        )?;
        within(
            "aircraft.roll_time_constant_s",
            s.aircraft.roll_time_constant_s,
            0.0,
            10.0,
            "s",
        )?;
        match &s.start {
            StartSpec::Random {
                min_distance_m,
                max_distance_m,
            } => {
                within("start.min_distance_m", *min_distance_m, 0.0, 50_000.0, "m")?;
                within(
                    "start.max_distance_m",
                    *max_distance_m,
                    *min_distance_m,
                    50_000.0,
                    "m (at least start.min_distance_m)",
                )?;
            }
            StartSpec::Positions {
                positions_m,
                headings_deg,
            } => {
                count("start.positions_m", positions_m.len(), n)?;
                count("start.headings_deg", headings_deg.len(), n)?;
                if positions_m
                    .iter()
                    .flatten()
                    .chain(headings_deg)
                    .any(|v| !v.is_finite())
                {
                    bail!("`start`: expected finite positions and headings");
                }
            }
            StartSpec::OnCircle { phases_deg } => {
                count("start.phases_deg", phases_deg.len(), n)?;
                if phases_deg.iter().any(|v| !v.is_finite()) {
                    bail!("`start.phases_deg`: expected finite angles");
                }
            }
        }
        within(
            "circle.radius_m",
            s.circle.radius_m,
            limits::RADIUS_M.0,
            limits::RADIUS_M.1,
            "m",
        )?;
        for (i, c) in s.circle.center_m.iter().enumerate() {
            within(
                &format!("circle.center_m[{i}]"),
                *c,
                -50_000.0,
                50_000.0,
                "m",
            )?;
        }
        within(
            "gains.k",
            s.gains.k,
            limits::GAIN_K.0,
            limits::GAIN_K.1,
            "m/rad",
        )?;
        within("gains.ke", s.gains.ke, 0.0, 100.0, "")?;
        within("gains.kn", s.gains.kn, 0.0, 100.0, "1/s")?;
        within("gains.roll_max_rad", s.gains.roll_max_rad, 0.01, 1.5, "rad")?;
        if s.gains.timeout_ms > 600_000 {
            bail!(
                "`gains.timeout_ms`: expected at most 600000 ms, found {}",
                s.gains.timeout_ms
            );
        }
        if s.gains.max_neighbors as usize > gvf_dcf::MAX_NEIGHBORS {
            bail!(
                "`gains.max_neighbors`: expected at most {}, found {}",
                gvf_dcf::MAX_NEIGHBORS,
                s.gains.max_neighbors
            );
        }
        let counts = self.formation.neighbor_counts();
        for (i, c) in counts.iter().enumerate() {
            if *c > s.gains.max_neighbors as usize {
                bail!(
                    "`formation`: aircraft {} has {c} neighbours but `gains.max_neighbors` is {} (the table would refuse them)",
                    self.formation.ids[i],
                    s.gains.max_neighbors
                );
            }
        }
        let n_max = counts.iter().copied().max().unwrap_or(0);
        let track = self.track();
        let inner = track.confinement_inner_m(s.circle.radius_m, s.gains.k, n_max);
        if !track.confinement_holds(s.circle.radius_m, s.gains.k, n_max) {
            bail!(
                "`gains.k`: r - pi k max|N_i| = {} - pi * {} * {n_max} = {inner:.1} m; the paper needs it positive and the library at least 1 m: expected k below {:.3}",
                s.circle.radius_m,
                s.gains.k,
                (s.circle.radius_m - 1.0) / (core::f64::consts::PI * n_max as f64)
            );
        }
        within(
            "link.rate_hz",
            s.link.rate_hz,
            0.0,
            s.navigation_hz,
            "Hz (0 = radio off, at most navigation_hz)",
        )?;
        within("link.loss", s.link.loss, 0.0, 1.0, "(a probability)")?;
        within("link.latency_ms", s.link.latency_ms, 0.0, 60_000.0, "ms")?;
        within("link.jitter_ms", s.link.jitter_ms, 0.0, 60_000.0, "ms")?;
        for (i, [t1, t2]) in s.link.blackouts_s.iter().enumerate() {
            if !(t1.is_finite() && t2.is_finite() && t1 < t2) {
                bail!(
                    "`link.blackouts_s[{i}]`: expected [start, end] with start < end in seconds, found [{t1}, {t2}]"
                );
            }
        }
        self.validate_vehicle()?;
        within(
            "wind.speed_mps",
            s.wind.speed_mps,
            0.0,
            0.9 * s.aircraft.airspeed_mps,
            "m/s (below 90% of the airspeed)",
        )?;
        within("wind.from_deg", s.wind.from_deg, -360.0, 360.0, "deg")?;
        within(
            "wind.turn_deg_per_min",
            s.wind.turn_deg_per_min,
            -360.0,
            360.0,
            "deg/min",
        )?;
        within(
            "wind.gust_std_mps",
            s.wind.gust_std_mps,
            0.0,
            0.3 * s.aircraft.airspeed_mps,
            "m/s (at most 30% of the airspeed)",
        )?;
        within(
            "wind.gust_time_constant_s",
            s.wind.gust_time_constant_s,
            0.1,
            10_000.0,
            "s",
        )?;
        self.validate_wind_aware()?;
        within("gps.noise_m", s.gps.noise_m, 0.0, 1000.0, "m")?;
        within("gps.correlation_s", s.gps.correlation_s, 0.0, 10_000.0, "s")?;
        within(
            "gps.velocity_noise_mps",
            s.gps.velocity_noise_mps,
            0.0,
            100.0,
            "m/s",
        )?;
        within("analysis.band_deg", s.analysis.band_deg, 0.0, 180.0, "deg")?;
        within(
            "analysis.fit_upper_deg",
            s.analysis.fit_upper_deg,
            0.0,
            1000.0,
            "deg",
        )?;
        within(
            "analysis.fit_lower_deg",
            s.analysis.fit_lower_deg,
            0.0,
            s.analysis.fit_upper_deg,
            "deg (below analysis.fit_upper_deg)",
        )?;
        positive(
            "analysis.on_circle_tolerance_m",
            s.analysis.on_circle_tolerance_m,
            "a positive distance in m",
        )?;
        within(
            "analysis.settle_dwell_s",
            s.analysis.settle_dwell_s,
            0.0,
            s.duration_s,
            "s (at most duration_s)",
        )?;
        self.validate_faults()
    }

    /// `[vehicle]`: the rover's keys in their ranges, none of them with a fixed-wing, and no wind
    /// with a rover.
    fn validate_vehicle(&self) -> Result<()> {
        let s = &self.spec;
        let v = &s.vehicle;
        let Some(rover) = v.rover() else {
            for (key, given) in [
                ("speed_mps", v.speed_mps.is_some()),
                ("max_steering_deg", v.max_steering_deg.is_some()),
                ("wheelbase_m", v.wheelbase_m.is_some()),
                (
                    "steering_time_constant_s",
                    v.steering_time_constant_s.is_some(),
                ),
            ] {
                if given {
                    bail!(
                        "`vehicle.{key}`: a rover key; expected `vehicle.kind = \"rover\"` with it, found \"{}\" (a fixed-wing flies `aircraft.airspeed_mps`)",
                        v.kind.as_str()
                    );
                }
            }
            return Ok(());
        };
        within(
            "vehicle.speed_mps",
            rover.speed_mps,
            limits::ROVER_SPEED_MPS.0,
            limits::ROVER_SPEED_MPS.1,
            "m/s",
        )?;
        within(
            "vehicle.max_steering_deg",
            rover.max_steering_deg,
            1.0,
            60.0,
            "deg",
        )?;
        within("vehicle.wheelbase_m", rover.wheelbase_m, 0.01, 10.0, "m")?;
        within(
            "vehicle.steering_time_constant_s",
            rover.steering_time_constant_s,
            0.0,
            10.0,
            "s",
        )?;
        let w = &s.wind;
        if w.speed_mps != 0.0 || w.gust_std_mps != 0.0 {
            bail!(
                "`wind`: a rover (`vehicle.kind = \"rover\"`) is a ground vehicle: the wind does not carry it, and the simulator does not model its drag; expected no wind (`wind.speed_mps` and `wind.gust_std_mps` 0), found {} m/s with gusts of {} m/s",
                w.speed_mps,
                w.gust_std_mps
            );
        }
        if s.wind_aware.mode != WindAwareMode::Off {
            bail!(
                "`wind_aware.mode`: the wind-aware tick is for aircraft in wind; expected \"off\" with a rover, found \"{}\"",
                s.wind_aware.mode.as_str()
            );
        }
        Ok(())
    }

    fn validate_wind_aware(&self) -> Result<()> {
        let s = &self.spec;
        let w = &s.wind_aware;
        within(
            "gains.phase_gate_deg",
            s.gains.phase_gate_deg,
            0.0,
            180.0,
            "deg (0 = off)",
        )?;
        let latency_max = crate::wind::MAX_LATENCY_MS.min(s.gains.timeout_ms);
        if s.link.compensate_ms > latency_max {
            bail!(
                "`link.compensate_ms`: expected at most {latency_max} ms (the library's {} ms and `gains.timeout_ms`), found {}",
                crate::wind::MAX_LATENCY_MS,
                s.link.compensate_ms
            );
        }
        within(
            "wind_aware.ratio_max",
            w.ratio_max,
            0.0,
            f64::from(crate::wind::MAX_WIND_RATIO),
            "(|w| / v)",
        )?;
        within(
            "wind_aware.airspeed_noise_mps",
            w.airspeed_noise_mps,
            0.0,
            0.3 * s.aircraft.airspeed_mps,
            "m/s (at most 30% of the airspeed)",
        )?;
        within(
            "wind_aware.wind_noise_mps",
            w.wind_noise_mps,
            0.0,
            0.3 * s.aircraft.airspeed_mps,
            "m/s (at most 30% of the airspeed)",
        )?;
        within(
            "wind_aware.estimator_tau_s",
            w.estimator_tau_s,
            f64::from(crate::wind::ESTIMATOR_TAU_S.0),
            f64::from(crate::wind::ESTIMATOR_TAU_S.1),
            "s",
        )?;
        if w.mode != WindAwareMode::Off && s.ellipse.is_some() {
            bail!(
                "`wind_aware.mode`: the wind-aware tick flies circles only; expected \"off\" with `[ellipse]`, found \"{}\"",
                w.mode.as_str()
            );
        }
        Ok(())
    }

    fn validate_faults(&self) -> Result<()> {
        let f = &self.spec.faults;
        let ids = &self.formation.ids;
        let duration = self.spec.duration_s;
        let known = |key: &str, id: u8| -> Result<()> {
            if !ids.contains(&id) {
                bail!("`{key}`: expected one of the aircraft ids {ids:?}, found {id}");
            }
            Ok(())
        };
        for (i, id) in f.silent_ids.iter().enumerate() {
            known(&format!("faults.silent_ids[{i}]"), *id)?;
        }
        within("faults.duplicate", f.duplicate, 0.0, 1.0, "(a probability)")?;
        within(
            "faults.duplicate_delay_ms",
            f.duplicate_delay_ms,
            0.0,
            60_000.0,
            "ms",
        )?;
        if let Some(late) = &f.late {
            within(
                "faults.late.probability",
                late.probability,
                0.0,
                1.0,
                "(a probability)",
            )?;
            within("faults.late.delay_ms", late.delay_ms, 0.0, 600_000.0, "ms")?;
        }
        let edges = self.formation.b.ncols();
        let mut previous_end = f64::NEG_INFINITY;
        for (i, r) in f.reconfigure.iter().enumerate() {
            let key = format!("faults.reconfigure[{i}]");
            within(
                &format!("{key}.t_s"),
                r.t_s,
                0.0,
                duration,
                "s (within duration_s)",
            )?;
            within(&format!("{key}.gap_s"), r.gap_s, 0.0, duration, "s")?;
            if r.t_s < previous_end {
                bail!(
                    "`{key}.t_s`: expected the reconfigurations in time order, each after the previous one's re-registration at {previous_end} s, found {}",
                    r.t_s
                );
            }
            previous_end = r.t_s + r.gap_s;
            if r.desired_angles_deg.is_some() {
                bail!("{}", renamed_angles(&format!("{key}.desired_angles_deg")));
            }
            if let Some(angles) = &r.desired_angles_ddeg {
                if angles.len() != edges {
                    bail!(
                        "`{key}.desired_angles_ddeg`: expected one angle per edge ({edges}), found {}",
                        angles.len()
                    );
                }
                for (k, a) in angles.iter().enumerate() {
                    within(
                        &format!("{key}.desired_angles_ddeg[{k}]"),
                        f64::from(*a),
                        -f64::from(MAX_ANGLE_DDEG),
                        f64::from(MAX_ANGLE_DDEG),
                        "tenths of a degree",
                    )?;
                }
            }
        }
        // A fault on one aircraft for a number of ticks from a time: the checks both kinds share.
        let timed = |key: &str, id: u8, t_s: f64, ticks: u32| -> Result<()> {
            known(&format!("{key}.id"), id)?;
            within(
                &format!("{key}.t_s"),
                t_s,
                0.0,
                duration,
                "s (within duration_s)",
            )?;
            if ticks == 0 {
                bail!("`{key}.ticks`: expected at least 1 navigation tick, found 0");
            }
            Ok(())
        };
        for (i, g) in f.gps_glitches.iter().enumerate() {
            let key = format!("faults.gps_glitches[{i}]");
            timed(&key, g.id, g.t_s, g.ticks)?;
            for (k, o) in g.offset_m.iter().enumerate() {
                within(
                    &format!("{key}.offset_m[{k}]"),
                    *o,
                    -100_000.0,
                    100_000.0,
                    "m",
                )?;
            }
        }
        for (i, g) in f.nan_positions.iter().enumerate() {
            timed(&format!("faults.nan_positions[{i}]"), g.id, g.t_s, g.ticks)?;
        }
        Ok(())
    }
}

/// The `[aircraft]` keys of the fixed-wing model, which a rover would silently ignore: refused in
/// a rover's file (`text` parsed already, so it is valid TOML).
fn refuse_fixed_wing_keys(text: &str) -> Result<()> {
    let table: toml::Table = text.parse()?;
    let aircraft = table.get("aircraft").and_then(toml::Value::as_table);
    for (key, rover_key) in [
        ("airspeed_mps", "`vehicle.speed_mps`"),
        ("roll_time_constant_s", "`vehicle.steering_time_constant_s`"),
    ] {
        if aircraft.is_some_and(|a| a.contains_key(key)) {
            bail!(
                "`aircraft.{key}`: a fixed-wing key; a rover (`vehicle.kind = \"rover\"`) does not fly it: use {rover_key}"
            );
        }
    }
    Ok(())
}

fn positive(key: &str, value: f64, expected: &str) -> Result<()> {
    if !(value.is_finite() && value > 0.0) {
        bail!("`{key}`: expected {expected}, found {value}");
    }
    Ok(())
}

/// The error for the old degree keys of desired angles.
fn renamed_angles(key: &str) -> String {
    format!(
        "`{key}`: desired angles are given in tenths of a degree (900 = 90 degrees), as the ground script sends them to the aircraft: write `{}` with every angle times 10",
        key.replace("desired_angles_deg", "desired_angles_ddeg")
    )
}

fn count(key: &str, found: usize, expected: usize) -> Result<()> {
    if found != expected {
        bail!("`{key}`: expected one entry per aircraft ({expected}), found {found}");
    }
    Ok(())
}

fn resolve_formation(spec: &ScenarioFile, base: Option<&Path>) -> Result<Formation> {
    let f = &spec.formation;
    if f.desired_angles_deg.is_some() {
        bail!("{}", renamed_angles("formation.desired_angles_deg"));
    }
    let formation = match (&f.file, &f.topology) {
        (Some(_), Some(_)) => {
            bail!("`formation`: expected either `file` or `topology`, found both")
        }
        (None, None) => bail!(
            "`formation`: expected `file = \"formation.json\"` (the ground script's JSON) or an inline `topology` with `desired_angles_ddeg`"
        ),
        (Some(file), None) => {
            if f.desired_angles_ddeg.is_some() {
                bail!(
                    "`formation.desired_angles_ddeg`: not allowed with `formation.file` (the file holds the angles)"
                );
            }
            let path = match base {
                Some(dir) if file.is_relative() => dir.join(file),
                _ => file.clone(),
            };
            let text = std::fs::read_to_string(&path)
                .with_context(|| format!("`formation.file`: cannot read {}", path.display()))?;
            let from_file = Formation::from_upstream_json(&text)
                .with_context(|| format!("`formation.file` {}", path.display()))?;
            let mut formation = from_file.formation;
            if let Some(ids) = &spec.aircraft.ids {
                let mut a = ids.clone();
                let mut b = formation.ids.clone();
                a.sort_unstable();
                b.sort_unstable();
                if a != b {
                    bail!(
                        "`aircraft.ids` {ids:?} and the formation file's ids {:?}: expected the same aircraft",
                        formation.ids
                    );
                }
                // Put the rows in the scenario's order.
                let order: Vec<usize> = ids
                    .iter()
                    .filter_map(|id| formation.index_of(*id))
                    .collect();
                let b = nalgebra::DMatrix::from_fn(ids.len(), formation.b.ncols(), |i, k| {
                    formation.b[(order[i], k)]
                });
                formation = Formation {
                    ids: ids.clone(),
                    b,
                    angles_ddeg: formation.angles_ddeg,
                };
            }
            formation
        }
        (None, Some(topology)) => {
            let Some(ids) = &spec.aircraft.ids else {
                bail!(
                    "`aircraft.ids`: expected the aircraft ids (needed with an inline `formation.topology`)"
                );
            };
            let Some(angles) = &f.desired_angles_ddeg else {
                bail!(
                    "`formation.desired_angles_ddeg`: expected one desired angle per edge (column of `topology`), in tenths of a degree (900 = 90 degrees)"
                );
            };
            Formation::new(ids.clone(), topology, angles.clone()).map_err(|e| {
                anyhow::anyhow!(
                    "{}",
                    e.to_string()
                        .replace("`topology`", "`formation.topology`")
                        .replace("`ids`", "`aircraft.ids`")
                        .replace("desired angles", "`formation.desired_angles_ddeg`")
                )
            })?
        }
    };
    Ok(formation)
}
