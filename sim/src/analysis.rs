//! Judging a run: settle time, final errors, confinement, and the measured decay rate of the edge
//! errors beside the paper's prediction.
//!
//! Settling: the run is settled at the start of its final stretch with every edge error within
//! `+-band_deg` that reaches the end of the run and lasts at least `settle_dwell_s`; a run in the band
//! from its first sample to its end is reported as such, not as settled at 0 s.
//!
//! Confinement, as the paper promises it: (a) every radius command of aircraft `i` within
//! `[r - pi k N_i, r + pi k N_i]`, always; (b) the farthest distance from the centre of each aircraft
//! once it has joined ([`join_index`]): an aircraft that comes from outside the disc joins at its
//! first entry, once the inbound leg that brought it in has ended (its first local minimum of
//! distance after the entry: on that leg the distance only falls from the disc's edge, so it cannot
//! break the bound, and including it would pin the maximum to the disc radius); one that starts
//! inside joins when it reaches its commanded curve. An aircraft that leaves the disc after joining
//! must move outward and is counted. `confinement_held` is (a) and (b). (c) Separately, the start
//! excursion: how far an aircraft that starts inside the disc flies before joining (one heading out
//! turns back beyond the disc's edge), reported, not judged. And the maximum after the settle time.
//!
//! Steering (rovers only): the largest steering angle the guidance commanded before bounding it to
//! `+-MAX_DELTA`, and the share of ticks on which it was bounded ([`SteeringSummary`]).
//!
//! Decay: the linearised law is `de/dt = -(k v / (r L)) B^T B e`, so each eigenspace of `B^T B`
//! decays at its own rate `k v lambda / (r L)`, and the norm `|e|` of an error that starts mostly in
//! a fast mode decays at that mode's rate, not at the slowest one the paper predicts. The norm's fit
//! is kept (`measured_rate_per_s`); beside it the amplitudes of the projections of `e` onto the
//! slowest and the fastest eigenspace are fitted, each against its own prediction ([`ModeDecay`]).
//! A mode is measured only when it is excited: its amplitude when its fit window opens must lie at
//! least [`MIN_E_FOLDS`] e-fold above the window's lower end, which is `fit_lower_deg` or
//! [`FLOOR_FACTOR`] times the mode's own noise floor (its RMS once it has first fallen below
//! `fit_lower_deg`), whichever is higher. The run is judged on the slowest mode when it is
//! measured, else on the fastest (`judged_mode`, `judged_rate_ratio`).

use serde::Serialize;

use crate::graph::{Analysis, Eigenspace};
use crate::scenario::Scenario;
use crate::shape::Track;
use crate::sim::{LinkStats, RunResult, SteeringStats, Trace, WindStats};

/// A log-linear fit of the error norm.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RateFit {
    /// Measured rate, minus the slope of `ln |e|` `[1/s]`.
    pub rate_per_s: f64,
    /// Window start `[s]`.
    pub start_s: f64,
    /// Window end `[s]`.
    pub end_s: f64,
    /// Samples in the window.
    pub samples: usize,
    /// Coefficient of determination of the fit.
    pub r_squared: f64,
}

/// A mode is measured only when its amplitude can fall at least this many e-folds (`ln` of the ratio
/// of the amplitude at the window's start to the window's lower end) before the noise floor.
pub const MIN_E_FOLDS: f64 = 1.0;

/// A mode's fit window ends where its amplitude falls below this multiple of its noise floor (or
/// `fit_lower_deg`, whichever is higher): below it the amplitude is mostly GPS noise and lost
/// messages, not decay.
pub const FLOOR_FACTOR: f64 = 2.0;

/// A mode's noise floor is measured only over at least this long a stretch after it first fell
/// below `fit_lower_deg` (a few GPS correlation times would be better; the runs are 10 to 15
/// minutes) `[s]`.
pub const FLOOR_MIN_S: f64 = 30.0;

/// Which eigenspace of `B^T B`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// The smallest eigenvalue: the slowest mode, the paper's predicted rate.
    Slow,
    /// The largest eigenvalue: the fastest mode.
    Fast,
}

impl Mode {
    /// `slow`, `fast` (as in `summary.json`).
    pub fn as_str(self) -> &'static str {
        match self {
            Mode::Slow => "slow",
            Mode::Fast => "fast",
        }
    }
}

/// The measured decay of one error mode: the norm of the projection of the edge errors onto an
/// eigenspace of `B^T B`, fitted like the error norm, beside its own prediction.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModeDecay {
    /// Which mode.
    pub mode: Mode,
    /// Its eigenvalue of `B^T B`.
    pub lambda: f64,
    /// Dimension of its eigenspace.
    pub multiplicity: usize,
    /// `k v lambda / (r L)` `[1/s]`.
    pub predicted_rate_per_s: f64,
    /// RMS of the mode's amplitude from its first sample below `fit_lower_deg` (of the scenario)
    /// after its peak to the end of the run; `null` when that is shorter than `FLOOR_MIN_S` or never
    /// happens `[deg]`.
    pub noise_floor_deg: Option<f64>,
    /// Lower end of the fit window: `fit_lower_deg` or `FLOOR_FACTOR` times the noise floor,
    /// whichever is higher `[deg]`.
    pub fit_lower_deg: f64,
    /// The amplitude when the fit window opens: its largest value at most `fit_upper_deg` from the
    /// first sample with every aircraft on its curve on; `null` if never `[deg]`.
    pub start_amplitude_deg: Option<f64>,
    /// `ln(start_amplitude_deg / fit_lower_deg)`: how far the mode can decay above the floor;
    /// `null` if the window never opens.
    pub e_folds: Option<f64>,
    /// `e_folds >= MIN_E_FOLDS` and a window of more than 5 samples: the mode is measured.
    pub excited: bool,
    /// The fit; `null` when the mode is not excited.
    pub rate_fit: Option<RateFit>,
    /// Its rate; `null` when the mode is not excited (no number is given for a mode lost in the
    /// noise) `[1/s]`.
    pub measured_rate_per_s: Option<f64>,
    /// `measured_rate_per_s / predicted_rate_per_s`; `null` when not measured or nothing is
    /// predicted.
    pub rate_ratio: Option<f64>,
}

impl ModeDecay {
    /// One phrase: measured against predicted, or why not measured.
    pub fn describe(&self) -> String {
        let name = format!("{} mode (lambda {:.4})", self.mode.as_str(), self.lambda);
        match (self.measured_rate_per_s, self.rate_ratio) {
            (Some(m), Some(q)) => format!(
                "{name} {m:.4} 1/s measured vs {:.4} 1/s predicted ({:+.0} %)",
                self.predicted_rate_per_s,
                100.0 * (q - 1.0)
            ),
            (Some(m), None) => format!(
                "{name} {m:.4} 1/s measured, {:.4} 1/s predicted (no ratio)",
                self.predicted_rate_per_s
            ),
            _ => match (self.start_amplitude_deg, self.e_folds) {
                (Some(a), Some(f)) => format!(
                    "{name} not excited enough to measure ({a:.1} deg when its window opens, {f:.1} e-folds above its {:.1} deg floor bound, {MIN_E_FOLDS} needed)",
                    self.fit_lower_deg
                ),
                _ => format!("{name} not measured (no fit window)"),
            },
        }
    }
}

/// How a run ended against the settling band.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SettleStatus {
    /// Entered the band for good, and stayed in it for at least the dwell to the end.
    Settled,
    /// In the band from the start (or from before the last aircraft reached the disc) to the end:
    /// nothing settled.
    InBandFromStart,
    /// Out of the band at the end, or back in it for less than the dwell.
    NotSettled,
}

impl SettleStatus {
    /// `settled`, `in_band_from_start`, `not_settled` (as in `summary.json`).
    pub fn as_str(self) -> &'static str {
        match self {
            SettleStatus::Settled => "settled",
            SettleStatus::InBandFromStart => "in_band_from_start",
            SettleStatus::NotSettled => "not_settled",
        }
    }
}

/// The settling of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settling {
    /// What happened.
    pub status: SettleStatus,
    /// Start of the final stretch within the band, when it lasts the dwell (`Settled`) or covers
    /// the whole run (`InBandFromStart`, then the first sample's time) `[s]`.
    pub settle_time_s: Option<f64>,
    /// Start of the final stretch within the band that reaches the end, however short; `None` when
    /// the last sample is out of the band `[s]`.
    pub band_entry_s: Option<f64>,
    /// The first sample is within the band.
    pub started_in_band: bool,
}

/// Judges samples at times `t` (ascending) of which `ok(i)` tells whether sample `i` is within the
/// band, with the dwell `dwell_s` the final stretch must last. A final stretch that begins at or
/// before sample `arrived` (when the last aircraft reached the disc; 0 for none) was there before
/// the formation law had anything to do: `InBandFromStart`.
pub fn settling(t: &[f64], ok: impl Fn(usize) -> bool, dwell_s: f64, arrived: usize) -> Settling {
    let started_in_band = !t.is_empty() && ok(0);
    let Some(first) = settled_from(t.len(), ok) else {
        return Settling {
            status: SettleStatus::NotSettled,
            settle_time_s: None,
            band_entry_s: None,
            started_in_band,
        };
    };
    let stretch_s = t[t.len() - 1] - t[first];
    let status = if first <= arrived {
        SettleStatus::InBandFromStart
    } else if stretch_s + 1e-9 >= dwell_s {
        SettleStatus::Settled
    } else {
        SettleStatus::NotSettled
    };
    Settling {
        status,
        settle_time_s: (status != SettleStatus::NotSettled).then_some(t[first]),
        band_entry_s: Some(t[first]),
        started_in_band,
    }
}

/// The largest distance from the centre over a stretch, and where it was.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Excursion {
    /// Distance from the centre `[m]`.
    pub distance_m: f64,
    /// When `[s]`.
    pub time_s: f64,
    /// Which aircraft (id).
    pub aircraft: u8,
}

/// Index from which aircraft `a`'s confinement is measured against `disc_m`: its first sample
/// inside the disc, moved on past the inbound leg (while the distance keeps falling); `None` if it
/// never enters. `dist(i)` is its distance at sample `i`.
pub fn confinement_start(len: usize, disc_m: f64, dist: impl Fn(usize) -> f64) -> Option<usize> {
    let mut i = (0..len).find(|&i| dist(i) <= disc_m)?;
    while i + 1 < len && dist(i + 1) < dist(i) {
        i += 1;
    }
    Some(i)
}

/// Index at which an aircraft joins the formation against `disc_m` (its confinement is measured
/// from there on); `None` if it never does. One that starts outside the disc joins where
/// [`confinement_start`] says (its entry, past the inbound leg). One that starts inside it was put
/// there, it did not enter: it joins at its first sample within the tolerance of its commanded
/// curve (`on_curve(i)`) that does not move away from the centre (the next sample no farther out),
/// so that a start near the circle heading out does not count as joined. `dist(i)` is its distance
/// at sample `i`.
pub fn join_index(
    len: usize,
    disc_m: f64,
    dist: impl Fn(usize) -> f64,
    on_curve: impl Fn(usize) -> bool,
) -> Option<usize> {
    if len == 0 {
        return None;
    }
    if dist(0) > disc_m {
        return confinement_start(len, disc_m, dist);
    }
    (0..len).find(|&i| on_curve(i) && (i + 1 == len || dist(i + 1) <= dist(i)))
}

/// Slack on the bound of the radius commands, `r +- pi k N_i`: the library computes them in `f32`
/// and an imported CSV holds them to the centimetre `[m]`.
pub const RADIUS_COMMAND_TOLERANCE_M: f64 = 0.01;

/// The radius (size) commands of one aircraft against the bound `r +- pi k N_i` (`summary.json`'s
/// `radius_commands`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RadiusCommands {
    /// Aircraft id.
    pub aircraft: u8,
    /// `r - pi k N_i`, `r + pi k N_i` `[m]`.
    pub bounds_m: [f64; 2],
    /// The smallest and largest finite command over the whole run; `null` if none `[m]`.
    pub range_m: Option<[f64; 2]>,
    /// How far the farthest command lies beyond the bound (negative: inside, by that much) `[m]`.
    pub excess_m: f64,
    /// Every finite command within the bound, give or take [`RADIUS_COMMAND_TOLERANCE_M`].
    pub held: bool,
}

/// The last stretch of a run whose largest edge error the summary reports `[s]`.
pub const LATE_WINDOW_S: f64 = 300.0;

/// The largest `|edge error|` over the samples from `t0_s` on, `None` when the run starts after
/// `t0_s` (too short) or has no sample there `[deg]`.
fn max_error_since(trace: &Trace, t0_s: f64) -> Option<f64> {
    if trace.is_empty() || t0_s < trace.t[0] {
        return None;
    }
    let first = trace.t.iter().position(|&t| t >= t0_s)?;
    Some(
        (first..trace.len())
            .flat_map(|i| trace.errors(i).iter())
            .fold(0.0f64, |m, e| m.max(e.abs())),
    )
}

/// Edge errors over the samples from `t0_s` on: the largest `|e|` and the RMS of `series(i)` where
/// finite (the on-board ones are NaN where stale); `None` when the run starts after `t0_s` or has
/// no finite sample there `[deg]`.
fn late_errors<'a>(
    trace: &'a Trace,
    t0_s: f64,
    series: impl Fn(usize) -> &'a [f64],
) -> Option<(f64, f64)> {
    if trace.is_empty() || t0_s < trace.t[0] {
        return None;
    }
    let first = trace.t.iter().position(|&t| t >= t0_s)?;
    let (mut max, mut sum2, mut count) = (0.0f64, 0.0, 0usize);
    for i in first..trace.len() {
        let errors = series(i);
        for e in errors.iter().filter(|e| e.is_finite()) {
            max = max.max(e.abs());
            sum2 += e * e;
            count += 1;
        }
    }
    (count > 0).then(|| (max, (sum2 / count as f64).sqrt()))
}

/// A rover whose steering command is bounded on more than this share of its ticks saturates: it
/// cannot fly what the vector field asks.
pub const SATURATED_SHARE: f64 = 0.5;

/// The rovers' steering over a run (`summary.json`'s `steering`; rovers only).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SteeringSummary {
    /// The steering limit `MAX_DELTA` `[deg]`.
    pub max_steering_deg: f64,
    /// Drive-shaft distance `L` `[m]`.
    pub wheelbase_m: f64,
    /// Ground speed `v` `[m/s]`.
    pub speed_mps: f64,
    /// The tightest turn, `L / tan(MAX_DELTA)` `[m]`.
    pub min_turn_radius_m: f64,
    /// The fastest turn, `v tan(MAX_DELTA) / L` `[deg/s]`.
    pub max_turn_rate_deg_s: f64,
    /// The smallest circle the formation law commands, `r - pi k max|N_i|` `[m]`.
    pub smallest_commanded_radius_m: f64,
    /// The steering angle that flies it steadily, `atan(L / (r - pi k max|N_i|))` `[deg]`.
    pub smallest_circle_steering_deg: f64,
    /// The largest `|delta|` the guidance commanded, before `BoundDelta`, on any tick of any rover
    /// `[deg]`.
    pub max_command_deg: f64,
    /// Which rover (id) commanded it.
    pub max_command_rover: u8,
    /// When `[s]`.
    pub max_command_time_s: f64,
    /// Each rover's largest `|delta|` commanded `[deg]`.
    pub max_command_per_rover_deg: Vec<f64>,
    /// The share of the rovers' commanded ticks whose command exceeded the limit and was bounded.
    pub clamped_share: f64,
    /// The same share, rover by rover.
    pub clamped_share_per_rover: Vec<f64>,
    /// Bounded ticks, rover by rover.
    pub clamped_ticks_per_rover: Vec<u64>,
    /// The largest turn rate any rover drove, `|v tan(delta) / L|` (at most
    /// `max_turn_rate_deg_s`) `[deg/s]`.
    pub max_turn_rate_flown_deg_s: f64,
    /// The largest `|delta|` commanded from the settle time on, over the recorded samples; `null`
    /// when not settled `[deg]`.
    pub max_command_after_settle_deg: Option<f64>,
    /// The share of the recorded samples from the settle time on whose command exceeded the limit;
    /// `null` when not settled.
    pub clamped_share_after_settle: Option<f64>,
    /// Rovers (ids) bounded on more than [`SATURATED_SHARE`] of their ticks.
    pub saturated_rovers: Vec<u8>,
    /// No rover saturated, and from the settle time on (if settled) no command exceeded the limit.
    pub held: bool,
}

impl SteeringSummary {
    fn new(
        scenario: &Scenario,
        stats: &SteeringStats,
        trace: &Trace,
        settle_s: Option<f64>,
    ) -> Option<Self> {
        let rover = scenario.rover()?;
        let limit = rover.max_steering_deg.to_radians();
        let ids = &scenario.formation.ids;
        let n = ids.len();
        let spec = &scenario.spec;
        let n_max = scenario
            .formation
            .neighbor_counts()
            .into_iter()
            .max()
            .unwrap_or(0);
        let smallest = spec.circle.radius_m - core::f64::consts::PI * spec.gains.k * n_max as f64;
        let (mut worst, mut worst_a) = (0.0f64, 0usize);
        for (a, m) in stats.max_demand_rad.iter().enumerate() {
            if *m > worst {
                (worst, worst_a) = (*m, a);
            }
        }
        let share = |clamped: u64, of: u64| {
            if of > 0 {
                clamped as f64 / of as f64
            } else {
                0.0
            }
        };
        let clamped_share_per_rover: Vec<f64> = (0..n)
            .map(|a| share(stats.clamped[a], stats.commands[a]))
            .collect();
        let saturated_rovers: Vec<u8> = (0..n)
            .filter(|&a| clamped_share_per_rover[a] > SATURATED_SHARE)
            .map(|a| ids[a])
            .collect();
        let after = settle_s.and_then(|ts| {
            let first = trace.t.iter().position(|t| *t >= ts)?;
            let demands = &trace.steering_demand[(first * n).min(trace.steering_demand.len())..];
            (!demands.is_empty()).then(|| {
                let max = demands.iter().fold(0.0f64, |m, d| m.max(d.abs()));
                let over = demands.iter().filter(|d| d.abs() > limit).count();
                (max, over as f64 / demands.len() as f64)
            })
        });
        let held = saturated_rovers.is_empty() && after.is_none_or(|(max, _)| max <= limit);
        Some(SteeringSummary {
            max_steering_deg: rover.max_steering_deg,
            wheelbase_m: rover.wheelbase_m,
            speed_mps: rover.speed_mps,
            min_turn_radius_m: rover.min_turn_radius_m(),
            max_turn_rate_deg_s: rover.max_turn_rate_rad_s().to_degrees(),
            smallest_commanded_radius_m: smallest,
            smallest_circle_steering_deg: (rover.wheelbase_m / smallest).atan().to_degrees(),
            max_command_deg: worst.to_degrees(),
            max_command_rover: ids[worst_a],
            max_command_time_s: stats.max_demand_time_s[worst_a],
            max_command_per_rover_deg: stats
                .max_demand_rad
                .iter()
                .map(|m| m.to_degrees())
                .collect(),
            clamped_share: share(stats.clamped.iter().sum(), stats.commands.iter().sum()),
            clamped_share_per_rover,
            clamped_ticks_per_rover: stats.clamped.clone(),
            max_turn_rate_flown_deg_s: stats
                .max_turn_rate_rad_s
                .iter()
                .fold(0.0f64, |m, r| m.max(*r))
                .to_degrees(),
            max_command_after_settle_deg: after.map(|(max, _)| max.to_degrees()),
            clamped_share_after_settle: after.map(|(_, share)| share),
            saturated_rovers,
            held,
        })
    }

    /// One phrase for the verdict.
    pub fn phrase(&self) -> String {
        let after = self
            .max_command_after_settle_deg
            .map(|m| format!(", {m:.1} deg at most after settling"))
            .unwrap_or_default();
        let figures = format!(
            "max {:.1} deg commanded (rover {}, t = {:.1} s; limit {} deg), {:.1} % of ticks bounded{after}",
            self.max_command_deg,
            self.max_command_rover,
            self.max_command_time_s,
            self.max_steering_deg,
            100.0 * self.clamped_share
        );
        if self.held {
            format!("steering held: {figures}")
        } else if !self.saturated_rovers.is_empty() {
            let which: Vec<String> = self
                .saturated_rovers
                .iter()
                .map(|id| id.to_string())
                .collect();
            format!(
                "steering SATURATED: rover(s) {} bounded on more than {:.0} % of their ticks; {figures}",
                which.join(", "),
                100.0 * SATURATED_SHARE
            )
        } else {
            format!("steering BOUNDED after settling: {figures}")
        }
    }
}

/// `summary.json`.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    /// Scenario name.
    pub scenario: String,
    /// Seed of the run.
    pub seed: u64,
    /// Aircraft ids.
    pub ids: Vec<u8>,
    /// Simulated time `[s]`.
    pub duration_s: f64,
    /// The curves are circles, sized by their radius `r`; otherwise ellipses, sized by their
    /// semi-axis `a` (`circle.radius_m`).
    pub circle: bool,
    /// Settling band `[deg]`.
    pub band_deg: f64,
    /// Start of the final stretch with every edge error within the band that reaches the end of the
    /// run and lasts at least `settle_dwell_s` (0 for `in_band_from_start`); `null` when not settled
    /// `[s]`.
    pub settle_time_s: Option<f64>,
    /// `settled`, `in_band_from_start` or `not_settled`.
    pub settle_status: SettleStatus,
    /// How long the final stretch within the band must last to count as settled `[s]`.
    pub settle_dwell_s: f64,
    /// Start of the final stretch within the band, even one shorter than the dwell; `null` when the
    /// errors are out of the band at the end `[s]`.
    pub band_entry_s: Option<f64>,
    /// Every edge error was within the band at the first sample.
    pub started_in_band: bool,
    /// Edge errors at the end `[deg]`.
    pub final_errors_deg: Vec<f64>,
    /// The largest edge error over the last [`LATE_WINDOW_S`] of the run (the steady state the
    /// spread formations are judged on); `null` for a shorter run `[deg]`.
    pub max_error_late_deg: Option<f64>,
    /// The RMS of the edge errors over the same window; `null` for a shorter run `[deg]`.
    pub rms_error_late_deg: Option<f64>,
    /// The largest edge error over the same window in polar angles, whatever the law (the same as
    /// `max_error_late_deg`: the wind-aware law's phase is the polar angle too); `null` for a
    /// shorter run `[deg]`.
    pub max_polar_error_late_deg: Option<f64>,
    /// Its RMS `[deg]`.
    pub rms_polar_error_late_deg: Option<f64>,
    /// The largest on-board edge error (as each edge's tail computes it, from its GPS position and
    /// the phase it received, where fresh) over the same window: what the formation law acts on;
    /// `null` for a shorter run `[deg]`.
    pub max_onboard_error_late_deg: Option<f64>,
    /// The RMS of the on-board edge errors over the same window `[deg]`.
    pub rms_onboard_error_late_deg: Option<f64>,
    /// Largest distance from the centre of any aircraft, each measured from when it joined
    /// (`confinement_from_per_aircraft_s`: its entry into the confinement disc once its inbound leg
    /// ended, or for one that starts inside, its arrival on its commanded curve); NaN (`null`) if an
    /// aircraft never joined `[m]`.
    pub max_distance_m: f64,
    /// When that largest distance was reached; `null` if not measured `[s]`.
    pub max_distance_time_s: Option<f64>,
    /// Which aircraft (id) reached it; `null` if not measured.
    pub max_distance_aircraft: Option<u8>,
    /// `confinement_radius_m - max_distance_m`: negative when the disc was left `[m]`.
    pub confinement_margin_m: f64,
    /// `radius_commands_held`, and every aircraft joined and none went beyond the disc afterwards.
    pub confinement_held: bool,
    /// Every aircraft's radius commands stayed within its own `r +- pi k N_i`, the whole run.
    pub radius_commands_held: bool,
    /// Each aircraft's radius commands against its bound.
    pub radius_commands: Vec<RadiusCommands>,
    /// Each aircraft's first entry into the confinement disc (the first sample for one that starts
    /// inside); `null` if never `[s]`.
    pub entered_disc_per_aircraft_s: Vec<Option<f64>>,
    /// Each aircraft started inside the confinement disc.
    pub started_inside_disc_per_aircraft: Vec<bool>,
    /// When each aircraft joined, and its confinement measurement starts: the end of its inbound leg
    /// after entering the disc, or for one that starts inside, its arrival on its commanded curve;
    /// `null` if never `[s]`.
    pub confinement_from_per_aircraft_s: Vec<Option<f64>>,
    /// The farthest distance from the centre, before joining, of the aircraft that started inside
    /// the disc (one heading out flies beyond it before it turns back): reported, not judged; `null`
    /// when none started inside.
    pub start_excursion: Option<Excursion>,
    /// Its distance alone; `null` when no aircraft started inside the disc `[m]`.
    pub start_excursion_m: Option<f64>,
    /// The largest distance from the centre from the settle time on (for each aircraft not before
    /// its confinement measurement starts); `null` when not settled.
    pub max_distance_after_settle: Option<Excursion>,
    /// Its distance alone, `null` when not settled `[m]`.
    pub max_distance_after_settle_m: Option<f64>,
    /// For each aircraft, the largest distance after it joined against its own disc
    /// `r + pi k |N_i|` (its entry once its inbound leg ended, or its arrival on its curve for a start
    /// inside); NaN (`null`) if it never joined `[m]`.
    pub max_distance_per_aircraft_m: Vec<f64>,
    /// Each aircraft's own disc `r + pi k |N_i|` `[m]`.
    pub confinement_per_aircraft_m: Vec<f64>,
    /// The formation's disc `r + pi k max|N_i|` `[m]`.
    pub confinement_radius_m: f64,
    /// First time all aircraft were inside the disc; `null` if never `[s]`.
    pub entered_disc_s: Option<f64>,
    /// `k v lambda_min(B^T B) / (r L)` (a circle: `/ r^2`), the slowest mode's rate `[1/s]`.
    pub predicted_rate_per_s: f64,
    /// Fitted decay rate of the error norm, which mixes the modes (see `judged_rate_ratio`);
    /// `null` when no window fits `[1/s]`.
    pub measured_rate_per_s: Option<f64>,
    /// The fit behind it.
    pub rate_fit: Option<RateFit>,
    /// The decay of the slowest mode (smallest eigenvalue of `B^T B`).
    pub slow_mode: ModeDecay,
    /// The decay of the fastest mode; `null` when `B^T B` has a single eigenvalue.
    pub fast_mode: Option<ModeDecay>,
    /// The mode the run's rate is judged on: the slowest when it is measured, else the fastest;
    /// `null` when neither is.
    pub judged_mode: Option<Mode>,
    /// That mode's `measured / predicted` rate; `null` when no mode is measured.
    pub judged_rate_ratio: Option<f64>,
    /// The formation analysis.
    pub formation: Analysis,
    /// Link counters.
    pub link: LinkStats,
    /// The rovers' steering (`[vehicle] kind = "rover"` only; absent for aircraft).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub steering: Option<SteeringSummary>,
    /// `[wind_aware] mode`: `off`, `true` or `onboard`.
    pub wind_aware: &'static str,
    /// The wind bound `|w| / v` the aircraft flew with (`State::set_wind_bound`; 0 with `off`). The
    /// discs above are the calm ones: the wind-aware tick flies the same circles.
    pub wind_ratio_max: f64,
    /// Wind-aware counters (ticks on each law, the on-board estimate's readiness and errors).
    pub wind: WindStats,
    /// Ticks the library refused.
    pub step_errors: u64,
    /// Ticks flown on the tracker's degenerate safe command.
    pub degenerate_ticks: u64,
    /// Accepted ticks whose output held a NaN or infinity (must be 0).
    pub nonfinite_outputs: u64,
    /// For each aircraft, how many times every neighbour's phase went stale (older than
    /// `gains.timeout_ms`, after the first one arrived): it then flies `r` (u = 0) until the next
    /// phase arrives, the short steps to `r` in the radius plot.
    pub neighbor_timeouts_per_aircraft: Vec<u32>,
    /// `measured_rate_per_s / predicted_rate_per_s` (the error norm against the slowest mode's
    /// prediction); `null` without a fit.
    pub rate_ratio: Option<f64>,
    /// The one-line verdict printed at the end of a run.
    pub verdict: String,
}

/// Index of the first sample after which `ok` holds to the end; `None` if the last sample fails.
pub fn settled_from(len: usize, ok: impl Fn(usize) -> bool) -> Option<usize> {
    let mut first = None;
    for i in (0..len).rev() {
        if ok(i) {
            first = Some(i);
        } else {
            break;
        }
    }
    first
}

/// Least-squares fit of `ln y = a + b t`; returns `(b, r^2)`.
pub fn log_linear_fit(t: &[f64], y: &[f64]) -> Option<(f64, f64)> {
    let n = t.len();
    if n < 3 || y.iter().any(|v| *v <= 0.0) {
        return None;
    }
    let ly: Vec<f64> = y.iter().map(|v| v.ln()).collect();
    let mt = t.iter().sum::<f64>() / n as f64;
    let my = ly.iter().sum::<f64>() / n as f64;
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for (ti, yi) in t.iter().zip(&ly) {
        sxx += (ti - mt) * (ti - mt);
        sxy += (ti - mt) * (yi - my);
        syy += (yi - my) * (yi - my);
    }
    if sxx <= 0.0 {
        return None;
    }
    let b = sxy / sxx;
    let r2 = if syy > 0.0 {
        sxy * sxy / (sxx * syy)
    } else {
        1.0
    };
    Some((b, r2))
}

/// The first sample with every aircraft within `tolerance_m` of its commanded curve; `None` if never.
pub fn on_curve_from(trace: &Trace, track: &Track, tolerance_m: f64) -> Option<usize> {
    let n = trace.aircraft;
    (0..trace.len()).find(|&i| {
        (0..n).all(|a| {
            let k = i * n + a;
            let d =
                track.distance_to_member_m(trace.east[k], trace.north[k], trace.radius_command[k]);
            d.abs() <= tolerance_m
        })
    })
}

/// The fit window of the amplitude `y` (one value per sample): from the first sample at or after
/// `from` with `y <= upper` to the first after it with `y < lower` (exclusive; the end of the run if
/// none); `None` if it never opens.
fn window(y: &[f64], from: usize, upper: f64, lower: f64) -> Option<(usize, usize)> {
    let start = (from..y.len()).find(|&i| y[i] <= upper)?;
    let end = (start..y.len()).find(|&i| y[i] < lower).unwrap_or(y.len());
    Some((start, end))
}

/// Log-linear fit of `y` at times `t` over `start..end`; `None` for 5 samples or fewer.
fn fit_window(t: &[f64], y: &[f64], (start, end): (usize, usize)) -> Option<RateFit> {
    if end <= start + 5 {
        return None;
    }
    let (slope, r_squared) = log_linear_fit(&t[start..end], &y[start..end])?;
    Some(RateFit {
        rate_per_s: -slope,
        start_s: t[start],
        end_s: t[end - 1],
        samples: end - start,
        r_squared,
    })
}

/// Fits the decay of the error norm over the window where it goes from `upper` down to `lower`
/// degrees, starting once every aircraft is within `tolerance_m` of its commanded circle.
pub fn fit_rate(
    trace: &Trace,
    track: &Track,
    upper: f64,
    lower: f64,
    tolerance_m: f64,
) -> Option<RateFit> {
    let on = on_curve_from(trace, track, tolerance_m)?;
    let y: Vec<f64> = (0..trace.len()).map(|i| trace.error_norm(i)).collect();
    fit_window(&trace.t, &y, window(&y, on, upper, lower)?)
}

/// The amplitude of `space` at every sample: the norm of the projection of the edge errors `[deg]`.
pub fn mode_amplitudes(trace: &Trace, space: &Eigenspace) -> Vec<f64> {
    (0..trace.len())
        .map(|i| space.amplitude(trace.errors(i)))
        .collect()
}

/// Measures one mode from its amplitudes `y` at times `t` (ascending).
///
/// The fit window opens at the largest `y` at most `upper` from sample `on` on (every aircraft on
/// its curve; `None`: never): a mode that grows after that (fed by the others through the
/// nonlinearity) is fitted from its peak, not through its rise. The noise floor is the RMS of `y`
/// from its first sample below `lower` after the peak to the end, when that lasts at least
/// [`FLOOR_MIN_S`]. The window ends at the first sample below `max(lower, FLOOR_FACTOR floor)`, and
/// the rate is given only when the mode is excited: its peak at least [`MIN_E_FOLDS`] e-folds above
/// that end (a peak in the settled noise is a few floors high at most, so it is not measured).
pub fn measure_mode(
    mode: Mode,
    space: &Eigenspace,
    predicted_rate_per_s: f64,
    t: &[f64],
    y: &[f64],
    on: Option<usize>,
    (upper, lower): (f64, f64),
) -> ModeDecay {
    let peak = on.and_then(|on| {
        (on..y.len())
            .filter(|&i| y[i] <= upper)
            .max_by(|&i, &j| y[i].total_cmp(&y[j]))
    });
    let noise_floor_deg = peak.and_then(|peak| {
        let below = (peak..y.len()).find(|&i| y[i] < lower)?;
        let tail = &y[below..];
        (t[t.len() - 1] - t[below] >= FLOOR_MIN_S)
            .then(|| (tail.iter().map(|v| v * v).sum::<f64>() / tail.len() as f64).sqrt())
    });
    let fit_lower_deg = noise_floor_deg.map_or(lower, |f| lower.max(FLOOR_FACTOR * f));
    let span = peak.and_then(|peak| window(y, peak, upper, fit_lower_deg));
    let start_amplitude_deg = span.map(|(start, _)| y[start]);
    let e_folds = start_amplitude_deg.map(|a| (a / fit_lower_deg).ln());
    let fit = span
        .filter(|_| e_folds.is_some_and(|f| f >= MIN_E_FOLDS))
        .and_then(|span| fit_window(t, y, span));
    let measured = fit.map(|f| f.rate_per_s);
    ModeDecay {
        mode,
        lambda: space.lambda,
        multiplicity: space.basis.len(),
        predicted_rate_per_s,
        noise_floor_deg,
        fit_lower_deg,
        start_amplitude_deg,
        e_folds,
        excited: fit.is_some(),
        rate_fit: fit,
        measured_rate_per_s: measured,
        rate_ratio: measured
            .filter(|_| predicted_rate_per_s > 0.0)
            .map(|m| m / predicted_rate_per_s),
    }
}

/// Builds the summary of a recorded run.
pub fn summarize(scenario: &Scenario, result: &RunResult) -> Summary {
    let spec = &scenario.spec;
    let trace = &result.trace;
    let r = spec.circle.radius_m;
    let k = spec.gains.k;
    let track = scenario.track();
    let formation = scenario
        .formation
        .analyse(&track, r, k, scenario.speed_mps());
    let band = spec.analysis.band_deg;
    let center = spec.circle.center_m;
    let n = trace.aircraft;
    let final_errors_deg = if trace.is_empty() {
        Vec::new()
    } else {
        trace.errors(trace.len() - 1).to_vec()
    };
    let max_error_late_deg = max_error_since(trace, spec.duration_s - LATE_WINDOW_S);
    let t_late = spec.duration_s - LATE_WINDOW_S;
    let late = late_errors(trace, t_late, |i| trace.errors(i));
    let late_polar = late_errors(trace, t_late, |i| trace.polar_errors(i));
    let late_onboard = late_errors(trace, t_late, |i| trace.onboard_errors(i));
    let dist = |i: usize, a: usize| {
        let idx = i * n + a;
        (trace.east[idx] - center[0]).hypot(trace.north[idx] - center[1])
    };
    let dwell = spec.analysis.settle_dwell_s;
    let disc = formation.confinement_radius_m;
    let len = trace.len();
    let ids = &scenario.formation.ids;
    let entered = (0..len).find(|&i| (0..n).all(|a| dist(i, a) <= disc));
    let settle = settling(
        &trace.t,
        |i| trace.errors(i).iter().all(|e| e.abs() <= band),
        dwell,
        entered.unwrap_or(0),
    );
    // The largest distance over samples `from[a]..` of each aircraft.
    let largest = |from: &[Option<usize>]| -> Option<Excursion> {
        let mut best: Option<Excursion> = None;
        for (a, start) in from.iter().enumerate() {
            let start = (*start)?;
            for i in start..len {
                let d = dist(i, a);
                if best.is_none_or(|b| d > b.distance_m) {
                    best = Some(Excursion {
                        distance_m: d,
                        time_s: trace.t[i],
                        aircraft: ids[a],
                    });
                }
            }
        }
        best
    };
    let entered_disc: Vec<Option<usize>> = (0..n)
        .map(|a| (0..len).find(|&i| dist(i, a) <= disc))
        .collect();
    let tolerance = spec.analysis.on_circle_tolerance_m;
    let on_curve = |i: usize, a: usize| {
        let idx = i * n + a;
        track
            .distance_to_member_m(trace.east[idx], trace.north[idx], trace.radius_command[idx])
            .abs()
            <= tolerance
    };
    let joined =
        |a: usize, disc_m: f64| join_index(len, disc_m, |i| dist(i, a), |i| on_curve(i, a));
    let confinement_from: Vec<Option<usize>> = (0..n).map(|a| joined(a, disc)).collect();
    let max_excursion = largest(&confinement_from);
    let started_inside: Vec<bool> = (0..n).map(|a| len > 0 && dist(0, a) <= disc).collect();
    // Before joining, for the aircraft that started inside (never joined: the whole run).
    let mut start_excursion: Option<Excursion> = None;
    for a in (0..n).filter(|&a| started_inside[a]) {
        for i in 0..confinement_from[a].unwrap_or(len) {
            let d = dist(i, a);
            if start_excursion.is_none_or(|b| d > b.distance_m) {
                start_excursion = Some(Excursion {
                    distance_m: d,
                    time_s: trace.t[i],
                    aircraft: ids[a],
                });
            }
        }
    }
    let radius_commands: Vec<RadiusCommands> = (0..n)
        .map(|a| {
            let (lo, hi) = track.size_command_bounds_m(r, k, formation.neighbor_counts[a]);
            let range = (0..len)
                .map(|i| trace.radius_command[i * n + a])
                .filter(|c| c.is_finite())
                .fold(None, |acc: Option<[f64; 2]>, c| {
                    Some(acc.map_or([c, c], |[l, h]| [l.min(c), h.max(c)]))
                });
            let excess_m = range.map_or(f64::NEG_INFINITY, |[l, h]| (lo - l).max(h - hi));
            RadiusCommands {
                aircraft: ids[a],
                bounds_m: [lo, hi],
                range_m: range,
                excess_m,
                held: excess_m <= RADIUS_COMMAND_TOLERANCE_M,
            }
        })
        .collect();
    let radius_commands_held = radius_commands.iter().all(|c| c.held);
    let max_distance_m = max_excursion.map_or(f64::NAN, |e| e.distance_m);
    // From the settle time, and not before every aircraft's confinement measurement started.
    let after_settle = settle.settle_time_s.and_then(|ts| {
        let i0 = trace.t.iter().position(|t| *t >= ts)?;
        let from = confinement_from
            .iter()
            .map(|c| c.map(|c| c.max(i0)))
            .collect::<Vec<_>>();
        largest(&from)
    });
    let confinement_per_aircraft_m: Vec<f64> = formation
        .neighbor_counts
        .iter()
        .map(|&c| track.confinement_radius_m(r, k, c))
        .collect();
    let max_distance_per_aircraft_m = (0..n)
        .map(|a| {
            let own = confinement_per_aircraft_m[a];
            match joined(a, own) {
                Some(e) => (e..len).map(|i| dist(i, a)).fold(0.0, f64::max),
                None => f64::NAN,
            }
        })
        .collect();
    let neighbor_timeouts_per_aircraft = (0..n)
        .map(|a| {
            let mut heard = false;
            let mut count = 0;
            let mut previous = 0;
            for i in 0..len {
                let fresh = trace.fresh_neighbors.get(i * n + a).copied().unwrap_or(0);
                if fresh == 0 && previous > 0 && heard {
                    count += 1;
                }
                heard |= fresh > 0;
                previous = fresh;
            }
            count
        })
        .collect();
    let fit = fit_rate(
        trace,
        &track,
        spec.analysis.fit_upper_deg,
        spec.analysis.fit_lower_deg,
        spec.analysis.on_circle_tolerance_m,
    );
    let measured = fit.map(|f| f.rate_per_s);
    let predicted = formation.predicted_rate_per_s;
    // The modes, each from the first sample with every aircraft on its curve.
    let on = on_curve_from(trace, &track, spec.analysis.on_circle_tolerance_m);
    let spaces = scenario.formation.eigenspaces();
    let fit_bounds = (spec.analysis.fit_upper_deg, spec.analysis.fit_lower_deg);
    let measure = |mode: Mode, space: &Eigenspace, predicted: f64| {
        let y = mode_amplitudes(trace, space);
        measure_mode(mode, space, predicted, &trace.t, &y, on, fit_bounds)
    };
    let slow_mode = measure(Mode::Slow, &spaces[0], formation.predicted_rate_per_s);
    let fast_mode = (spaces.len() > 1).then(|| {
        measure(
            Mode::Fast,
            &spaces[spaces.len() - 1],
            formation.predicted_fast_rate_per_s,
        )
    });
    let judged = [Some(&slow_mode), fast_mode.as_ref()]
        .into_iter()
        .flatten()
        .find(|m| m.rate_ratio.is_some())
        .map(|m| (m.mode, m.rate_ratio));
    let mut summary = Summary {
        scenario: scenario.name.clone(),
        seed: spec.seed,
        ids: ids.clone(),
        duration_s: spec.duration_s,
        circle: track.is_circle(),
        band_deg: band,
        settle_time_s: settle.settle_time_s,
        settle_status: settle.status,
        settle_dwell_s: dwell,
        band_entry_s: settle.band_entry_s,
        started_in_band: settle.started_in_band,
        final_errors_deg,
        max_error_late_deg,
        rms_error_late_deg: late.map(|l| l.1),
        max_polar_error_late_deg: late_polar.map(|l| l.0),
        rms_polar_error_late_deg: late_polar.map(|l| l.1),
        max_onboard_error_late_deg: late_onboard.map(|l| l.0),
        rms_onboard_error_late_deg: late_onboard.map(|l| l.1),
        max_distance_m,
        max_distance_time_s: max_excursion.map(|e| e.time_s),
        max_distance_aircraft: max_excursion.map(|e| e.aircraft),
        confinement_margin_m: disc - max_distance_m,
        confinement_held: radius_commands_held
            && max_excursion.is_some()
            && confinement_from.iter().all(Option::is_some)
            && max_distance_m <= disc,
        radius_commands_held,
        radius_commands,
        entered_disc_per_aircraft_s: entered_disc.iter().map(|e| e.map(|i| trace.t[i])).collect(),
        started_inside_disc_per_aircraft: started_inside,
        start_excursion,
        start_excursion_m: start_excursion.map(|e| e.distance_m),
        confinement_from_per_aircraft_s: confinement_from
            .iter()
            .map(|e| e.map(|i| trace.t[i]))
            .collect(),
        max_distance_after_settle: after_settle,
        max_distance_after_settle_m: after_settle.map(|e| e.distance_m),
        max_distance_per_aircraft_m,
        confinement_per_aircraft_m,
        confinement_radius_m: disc,
        entered_disc_s: entered.map(|i| trace.t[i]),
        predicted_rate_per_s: predicted,
        measured_rate_per_s: measured,
        rate_fit: fit,
        judged_mode: judged.map(|(mode, _)| mode),
        judged_rate_ratio: judged.and_then(|(_, ratio)| ratio),
        slow_mode,
        fast_mode,
        formation,
        link: result.link,
        steering: result
            .steering
            .as_ref()
            .and_then(|stats| SteeringSummary::new(scenario, stats, trace, settle.settle_time_s)),
        wind_aware: spec.wind_aware.mode.as_str(),
        wind_ratio_max: scenario.wind_ratio(),
        wind: result.wind.clone(),
        step_errors: result.step_errors,
        degenerate_ticks: result.degenerate_ticks,
        nonfinite_outputs: result.nonfinite_outputs,
        neighbor_timeouts_per_aircraft,
        rate_ratio: measured.filter(|_| predicted > 0.0).map(|m| m / predicted),
        verdict: String::new(),
    };
    summary.verdict = summary.make_verdict();
    summary
}

/// A table row for one mode.
fn mode_row(m: &ModeDecay) -> String {
    let floor = m
        .noise_floor_deg
        .map_or_else(|| "not measured".to_string(), |f| format!("{f:.2} deg"));
    let fit = m
        .rate_fit
        .map(|f| {
            format!(
                ", {:.1} s .. {:.1} s, R^2 {:.3}",
                f.start_s, f.end_s, f.r_squared
            )
        })
        .unwrap_or_default();
    format!(
        "{} (x{}; noise floor {floor}, window down to {:.2} deg{fit})",
        m.describe(),
        m.multiplicity,
        m.fit_lower_deg
    )
}

fn opt(v: Option<f64>, digits: usize, unit: &str) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x:.digits$}{unit}"),
        _ => "never / n.a.".to_string(),
    }
}

impl Summary {
    /// The modes measured, the slowest first, and what the run's rate is judged on.
    pub fn rate_phrase(&self) -> String {
        let fast = self
            .fast_mode
            .as_ref()
            .map(|m| format!(", {}", m.describe()))
            .unwrap_or_default();
        let judged = match (self.judged_mode, self.judged_rate_ratio) {
            (Some(mode), Some(q)) => {
                format!("judged on the {} mode: x{q:.2}", mode.as_str())
            }
            _ => "rate NOT JUDGED: no mode measured".to_string(),
        };
        format!("rate: {}{fast}; {judged}", self.slow_mode.describe())
    }

    /// The one-line verdict: settled or not and when, confinement held or not with its margin, the
    /// measured against the predicted rate.
    pub fn make_verdict(&self) -> String {
        let band = self.band_deg;
        let settle = match (self.settle_status, self.settle_time_s, self.band_entry_s) {
            (SettleStatus::Settled, Some(ts), _) => format!(
                "settled within +-{band} deg at {ts:.1} s (held {:.0} s to the end, dwell {:.0} s)",
                self.duration_s - ts,
                self.settle_dwell_s
            ),
            (SettleStatus::InBandFromStart, _, _) => format!(
                "within +-{band} deg from {} to the end, before every aircraft reached the disc (nothing settled)",
                self.band_entry_s
                    .map_or_else(|| "the start".to_string(), |t| format!("{t:.1} s"))
            ),
            (_, _, Some(entry)) => format!(
                "NOT settled (within +-{band} deg only from {entry:.1} s: {:.1} s, less than the {:.0} s dwell)",
                self.duration_s - entry,
                self.settle_dwell_s
            ),
            _ => {
                let worst = self
                    .final_errors_deg
                    .iter()
                    .fold(0.0f64, |m, e| m.max(e.abs()));
                format!(
                    "NOT settled (out of +-{band} deg at the end: worst final error {worst:.1} deg)"
                )
            }
        };
        let disc = self.confinement_radius_m;
        let bad_command = self.radius_commands.iter().find(|c| !c.held);
        let confinement = match (self.max_distance_aircraft, self.max_distance_time_s) {
            _ if bad_command.is_some() => {
                let c = bad_command.expect("a command out of its bound");
                let [lo, hi] = c.bounds_m;
                let [min, max] = c.range_m.unwrap_or([f64::NAN; 2]);
                format!(
                    "confinement BROKEN: aircraft {} commanded radii from {min:.2} m to {max:.2} m, {:.2} m beyond its [{lo:.2}, {hi:.2}] m (r +- pi k N_i)",
                    c.aircraft, c.excess_m
                )
            }
            (Some(id), Some(t)) if self.confinement_held => format!(
                "confinement held: max {:.1} m after joining (aircraft {id}, t = {t:.1} s), {:.1} m inside the {disc:.1} m disc, radius commands within r +- pi k N_i{}",
                self.max_distance_m,
                self.confinement_margin_m,
                self.max_distance_after_settle_m
                    .map(|d| format!(", {d:.1} m after settling"))
                    .unwrap_or_default()
            ),
            (Some(id), Some(t)) => format!(
                "confinement BROKEN: aircraft {id} at {:.1} m after joining (t = {t:.1} s), {:.1} m beyond the {disc:.1} m disc",
                self.max_distance_m, -self.confinement_margin_m
            ),
            _ => {
                let never: Vec<String> = self
                    .ids
                    .iter()
                    .zip(&self.confinement_from_per_aircraft_s)
                    .filter(|(_, e)| e.is_none())
                    .map(|(id, _)| id.to_string())
                    .collect();
                format!(
                    "confinement NOT MEASURED: aircraft {} never joined (entered the {disc:.1} m disc, or reached its curve from inside it)",
                    never.join(", ")
                )
            }
        };
        let confinement = match self.start_excursion {
            Some(e) => format!(
                "{confinement}; start excursion (inside the disc at the start, before joining; not judged): {:.1} m (aircraft {}, t = {:.1} s){}",
                e.distance_m,
                e.aircraft,
                e.time_s,
                if e.distance_m > disc {
                    ", beyond the disc"
                } else {
                    ""
                }
            ),
            None => confinement,
        };
        let rate = self.rate_phrase();
        let late = self
            .max_error_late_deg
            .map(|e| format!("; largest error over the last {LATE_WINDOW_S:.0} s {e:.2} deg"))
            .unwrap_or_default();
        let steering = self
            .steering
            .as_ref()
            .map(|s| format!("; {}", s.phrase()))
            .unwrap_or_default();
        format!("verdict: {settle}{late}; {confinement}{steering}; {rate}")
    }

    /// The short terminal table.
    pub fn table(&self) -> String {
        let circle = self.circle;
        let rate_formula = if circle {
            "k v lambda_min / r^2"
        } else {
            "k v lambda_min / (a L), L the perimeter per radian of phase"
        };
        let errors: Vec<String> = self
            .final_errors_deg
            .iter()
            .map(|e| format!("{e:+.2}"))
            .collect();
        let ratio = match self.measured_rate_per_s {
            Some(m) if self.predicted_rate_per_s > 0.0 => {
                format!(
                    " ({:+.0} % vs predicted)",
                    100.0 * (m / self.predicted_rate_per_s - 1.0)
                )
            }
            _ => String::new(),
        };
        let window = self
            .rate_fit
            .map(|f| {
                format!(
                    "{:.1} s .. {:.1} s, R^2 {:.3}",
                    f.start_s, f.end_s, f.r_squared
                )
            })
            .unwrap_or_else(|| "no window".to_string());
        let mut rows = vec![
            (
                "scenario",
                format!(
                    "{} (seed {}, {} aircraft, {:.0} s)",
                    self.scenario,
                    self.seed,
                    self.ids.len(),
                    self.duration_s
                ),
            ),
            (
                "settle time (+-band)",
                format!(
                    "{} ({}; band +-{} deg, dwell {} s{})",
                    opt(self.settle_time_s, 1, " s"),
                    self.settle_status.as_str(),
                    self.band_deg,
                    self.settle_dwell_s,
                    match (self.settle_status, self.band_entry_s) {
                        (SettleStatus::NotSettled, Some(e)) =>
                            format!(", in the band only from {e:.1} s"),
                        _ => String::new(),
                    }
                ),
            ),
            ("final errors", format!("[{}] deg", errors.join(", "))),
            (
                "last 300 s: max / RMS",
                format!(
                    "{} / {} (true errors{}); on board {} / {}",
                    opt(self.max_error_late_deg, 2, " deg"),
                    opt(self.rms_error_late_deg, 2, " deg"),
                    String::new(),
                    opt(self.max_onboard_error_late_deg, 2, " deg"),
                    opt(self.rms_onboard_error_late_deg, 2, " deg"),
                ),
            ),
            (
                "max distance from centre",
                match (self.max_distance_aircraft, self.max_distance_time_s) {
                    (Some(id), Some(t)) => format!(
                        "{:.1} m (aircraft {id} at {t:.1} s; from each aircraft's joining: its entry into the disc, inbound leg left out, or its curve reached from inside)",
                        self.max_distance_m
                    ),
                    _ => "not measured (an aircraft never joined)".to_string(),
                },
            ),
            (
                "  start excursion",
                match self.start_excursion {
                    Some(e) => format!(
                        "{:.1} m (aircraft {} at {:.1} s, started inside the disc, before joining; not judged)",
                        e.distance_m, e.aircraft, e.time_s
                    ),
                    None => "none (no aircraft started inside the disc)".to_string(),
                },
            ),
            ("radius commands", {
                let worst = self
                    .radius_commands
                    .iter()
                    .max_by(|a, b| a.excess_m.total_cmp(&b.excess_m));
                match worst {
                    Some(c) => format!(
                        "{} (r +- pi k N_i, the whole run; worst aircraft {}: {} in [{:.2}, {:.2}] m)",
                        if self.radius_commands_held {
                            "within their bounds"
                        } else {
                            "OUT OF their bounds"
                        },
                        c.aircraft,
                        c.range_m.map_or_else(
                            || "none".to_string(),
                            |[l, h]| format!("{l:.2} .. {h:.2} m")
                        ),
                        c.bounds_m[0],
                        c.bounds_m[1]
                    ),
                    None => "none".to_string(),
                }
            }),
            (
                "  after settling",
                match self.max_distance_after_settle {
                    Some(e) => format!(
                        "{:.1} m (aircraft {} at {:.1} s)",
                        e.distance_m, e.aircraft, e.time_s
                    ),
                    None => "n.a. (not settled)".to_string(),
                },
            ),
            (
                "wind-aware",
                format!(
                    "{} (ratio {}; {} wind-aware and {} plain ticks{})",
                    self.wind_aware,
                    self.wind_ratio_max,
                    self.wind.wind_ticks,
                    self.wind.plain_ticks,
                    match (
                        self.wind.estimate_error_rms_mps,
                        self.wind
                            .estimate_ready_s
                            .iter()
                            .flatten()
                            .copied()
                            .reduce(f64::max)
                    ) {
                        (Some(e), Some(ready)) =>
                            format!("; estimate ready by {ready:.1} s, wind error RMS {e:.2} m/s"),
                        _ => String::new(),
                    }
                ),
            ),
            (
                "confinement disc",
                format!(
                    "{:.1} m ({} = {:.1} m {})",
                    self.confinement_radius_m,
                    if circle {
                        "r - pi k N"
                    } else {
                        "smallest distance of the ellipse a - pi k N"
                    },
                    self.formation.inner_radius_m,
                    if self.formation.confinement_ok {
                        format!(">= {} m", crate::graph::MIN_FLYABLE_M)
                    } else {
                        format!("< {} m !", crate::graph::MIN_FLYABLE_M)
                    }
                ),
            ),
            ("cycles", format!("{}", self.formation.cycles)),
            (
                "predicted rate",
                format!(
                    "{:.5} 1/s ({}, lambda_min {:.4})",
                    self.predicted_rate_per_s, rate_formula, self.formation.lambda_min
                ),
            ),
            (
                "measured rate",
                format!(
                    "{}{ratio} (error norm: mixes the modes)",
                    opt(self.measured_rate_per_s, 5, " 1/s")
                ),
            ),
            ("fit window", window),
            ("slow mode", mode_row(&self.slow_mode)),
            (
                "fast mode",
                self.fast_mode
                    .as_ref()
                    .map_or_else(|| "none (B^T B has one eigenvalue)".to_string(), mode_row),
            ),
            (
                "rate judged on",
                match (self.judged_mode, self.judged_rate_ratio) {
                    (Some(mode), Some(q)) => {
                        format!("the {} mode: measured / predicted = {q:.2}", mode.as_str())
                    }
                    _ => "nothing: no mode excited enough to measure".to_string(),
                },
            ),
            (
                "link",
                format!(
                    "{} sent, {} lost, {} blacked out, {} delivered, {} gated",
                    self.link.sent,
                    self.link.lost,
                    self.link.blacked_out,
                    self.link.delivered,
                    self.link.gated
                ),
            ),
            (
                "neighbour timeouts",
                format!(
                    "{:?} per aircraft (every neighbour's phase stale: flies r until the next one)",
                    self.neighbor_timeouts_per_aircraft
                ),
            ),
        ];
        if let Some(st) = &self.steering {
            rows.push((
                "steering (rovers)",
                format!(
                    "max {:.2} deg commanded (rover {} at {:.1} s; per rover {:?} deg), limit {} deg; bounded on {:.2} % of ticks ({:?} per rover); after settling max {} ({} of samples bounded); fastest turn {:.1} deg/s of {:.1}",
                    st.max_command_deg,
                    st.max_command_rover,
                    st.max_command_time_s,
                    st.max_command_per_rover_deg
                        .iter()
                        .map(|d| (d * 100.0).round() / 100.0)
                        .collect::<Vec<_>>(),
                    st.max_steering_deg,
                    100.0 * st.clamped_share,
                    st.clamped_ticks_per_rover,
                    opt(st.max_command_after_settle_deg, 2, " deg"),
                    st.clamped_share_after_settle
                        .map_or_else(|| "n.a.".to_string(), |s| format!("{:.2} %", 100.0 * s)),
                    st.max_turn_rate_flown_deg_s,
                    st.max_turn_rate_deg_s
                ),
            ));
            rows.push((
                "  turn radius",
                format!(
                    "tightest L / tan(MAX_DELTA) = {:.2} m; smallest commanded circle r - pi k N = {:.2} m (steady steering {:.1} deg)",
                    st.min_turn_radius_m,
                    st.smallest_commanded_radius_m,
                    st.smallest_circle_steering_deg
                ),
            ));
        }
        let width = rows.iter().map(|(k, _)| k.len()).max().unwrap_or(0);
        let mut out = String::new();
        for (key, value) in rows {
            out.push_str(&format!("  {key:<width$}  {value}\n"));
        }
        if self.step_errors > 0 || self.degenerate_ticks > 0 || self.nonfinite_outputs > 0 {
            out.push_str(&format!(
                "  note: {} refused ticks (previous command kept), {} degenerate ticks, {} non-finite outputs\n",
                self.step_errors, self.degenerate_ticks, self.nonfinite_outputs
            ));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_recovers_an_exponential() {
        let t: Vec<f64> = (0..100).map(|i| i as f64 * 0.5).collect();
        let y: Vec<f64> = t.iter().map(|t| 30.0 * (-0.05 * t).exp()).collect();
        let (b, r2) = log_linear_fit(&t, &y).unwrap();
        assert!((b + 0.05).abs() < 1e-9 && r2 > 0.999);
    }

    /// One mode measured from amplitudes `y` sampled at 10 Hz, every aircraft on its curve from
    /// the first sample, the window from 60 down to 2 degrees.
    fn mode_of(y: impl Fn(f64) -> f64, duration_s: f64) -> ModeDecay {
        let t: Vec<f64> = (0..(duration_s * 10.0) as usize)
            .map(|i| i as f64 * 0.1)
            .collect();
        let y: Vec<f64> = t.iter().map(|&t| y(t)).collect();
        let space = Eigenspace {
            lambda: 1.0,
            basis: vec![vec![1.0]],
        };
        measure_mode(Mode::Slow, &space, 0.01, &t, &y, Some(0), (60.0, 2.0))
    }

    /// A positive wiggle between `a / 2` and `3 a / 2`, standing in for the settled noise `[deg]`.
    fn wiggle(a: f64, t: f64) -> f64 {
        a * (1.0 + 0.5 * (0.21 * t).sin())
    }

    #[test]
    fn an_excited_mode_is_measured_against_its_prediction() {
        let m = mode_of(|t| 40.0 * (-0.01 * t).exp() + wiggle(0.5, t), 900.0);
        assert!(m.excited, "{m:?}");
        let floor = m.noise_floor_deg.unwrap();
        assert!((0.4..1.0).contains(&floor), "floor {floor}");
        assert_eq!(
            m.fit_lower_deg, 2.0,
            "fit_lower_deg is above twice the floor"
        );
        assert!(m.e_folds.unwrap() > 2.5);
        let ratio = m.rate_ratio.unwrap();
        assert!((ratio - 1.0).abs() < 0.1, "ratio {ratio}");
    }

    #[test]
    fn a_mode_that_rises_first_is_fitted_from_its_peak() {
        // Up to 30 degrees in 50 s (fed by another mode), then down at 0.02 1/s.
        let m = mode_of(
            |t| {
                if t < 50.0 {
                    3.0 + 27.0 * t / 50.0
                } else {
                    30.0 * (-0.02 * (t - 50.0)).exp()
                }
            },
            400.0,
        );
        let fit = m.rate_fit.unwrap();
        assert!((fit.start_s - 50.0).abs() < 0.2, "{fit:?}");
        assert!((fit.rate_per_s - 0.02).abs() < 1e-6, "{fit:?}");
        assert!((m.rate_ratio.unwrap() - 2.0).abs() < 1e-3);
    }

    #[test]
    fn a_mode_lost_in_the_noise_is_not_measured() {
        // 6 degrees decaying on a floor of about 2: less than one e-fold above twice the floor.
        let m = mode_of(|t| 6.0 * (-0.01 * t).exp() + wiggle(2.0, t), 900.0);
        assert!(!m.excited, "{m:?}");
        assert!(m.fit_lower_deg > 3.5, "{m:?}");
        assert!(m.e_folds.unwrap() < MIN_E_FOLDS);
        assert_eq!(
            (m.measured_rate_per_s, m.rate_ratio, m.rate_fit),
            (None, None, None)
        );
        assert!(
            m.describe().contains("not excited enough"),
            "{}",
            m.describe()
        );
        // The same start with a quiet floor is measured.
        let quiet = mode_of(|t| 6.0 * (-0.01 * t).exp() + wiggle(0.05, t), 900.0);
        assert!(quiet.excited, "{quiet:?}");
    }

    #[test]
    fn settling_needs_the_dwell_and_the_end() {
        let t: Vec<f64> = (0..=6000).map(|i| i as f64 * 0.1).collect();
        // Into the band at 595 s of 600: not settled with a 60 s dwell, though the last stretch
        // reaches the end.
        let late = settling(&t, |i| t[i] >= 595.0, 60.0, 0);
        assert_eq!(late.status, SettleStatus::NotSettled);
        assert_eq!(late.settle_time_s, None);
        assert_eq!(late.band_entry_s, Some(595.0));
        // With a 5 s dwell the same run settles at 595 s.
        let short = settling(&t, |i| t[i] >= 595.0, 5.0, 0);
        assert_eq!(short.status, SettleStatus::Settled);
        assert_eq!(short.settle_time_s, Some(595.0));
        // In the band from the first sample: reported as such.
        let always = settling(&t, |_| true, 60.0, 0);
        assert_eq!(always.status, SettleStatus::InBandFromStart);
        assert!(always.started_in_band);
        // Into the band at 0.1 s, before the last aircraft reached the disc at 20 s: nothing
        // settled either.
        let early = settling(&t, |i| t[i] >= 0.1, 60.0, 200);
        assert_eq!(early.status, SettleStatus::InBandFromStart);
        assert!(!early.started_in_band);
        assert_eq!(
            settling(&t, |i| t[i] >= 30.0, 60.0, 200).status,
            SettleStatus::Settled
        );
        // Out at the end: not settled, no entry.
        let out = settling(&t, |i| t[i] < 300.0, 60.0, 0);
        assert_eq!(
            (out.status, out.band_entry_s, out.started_in_band),
            (SettleStatus::NotSettled, None, true)
        );
        // In at the start, out, back in at 100 s: settled at 100 s, started in the band.
        let back = settling(&t, |i| !(10.0..100.0).contains(&t[i]), 60.0, 0);
        assert_eq!(back.status, SettleStatus::Settled);
        assert_eq!(back.settle_time_s, Some(100.0));
    }

    #[test]
    fn confinement_starts_after_the_inbound_leg() {
        // In from 200 m, crossing a 150 m disc at sample 5, down to 80 m, out to 90 m, back.
        let d = [
            200.0, 190.0, 180.0, 170.0, 160.0, 150.0, 120.0, 90.0, 80.0, 85.0, 90.0, 85.0,
        ];
        assert_eq!(confinement_start(d.len(), 150.0, |i| d[i]), Some(8));
        assert_eq!(confinement_start(d.len(), 100.0, |i| d[i]), Some(8));
        assert_eq!(confinement_start(d.len(), 50.0, |i| d[i]), None);
    }

    #[test]
    fn settled_from_finds_the_last_entry() {
        let v = [20.0, 5.0, 12.0, 4.0, 3.0];
        assert_eq!(settled_from(v.len(), |i| v[i] <= 10.0), Some(3));
        let w = [5.0, 20.0];
        assert_eq!(settled_from(w.len(), |i| w[i] <= 10.0), None);
    }
}
