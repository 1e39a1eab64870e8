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

use crate::graph::Analysis;
use crate::scenario::Scenario;
use crate::sim::{LinkStats, RunResult, Trace, WindStats};

mod confinement;
mod decay;
mod report;
mod settle;
mod steering;
use confinement::Paths;
pub use confinement::{
    Excursion, RADIUS_COMMAND_TOLERANCE_M, RadiusCommands, confinement_start, join_index,
};
use decay::measure_modes;
pub use decay::{
    FLOOR_FACTOR, FLOOR_MIN_S, MIN_E_FOLDS, Mode, ModeDecay, RateFit, fit_rate, log_linear_fit,
    measure_mode, mode_amplitudes, on_curve_from,
};
pub use settle::{LATE_WINDOW_S, SettleStatus, Settling, settled_from, settling};
use settle::{late_errors, max_error_since};
pub use steering::{SATURATED_SHARE, SteeringSummary};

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

/// Builds the summary of a recorded run.
pub fn summarize(scenario: &Scenario, result: &RunResult) -> Summary {
    let spec = &scenario.spec;
    let trace = &result.trace;
    let r = spec.circle.radius_m;
    let k = spec.gains.k;
    let track = scenario.track();
    let formation = scenario.analyse_formation();
    let band = spec.analysis.band_deg;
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
    let paths = Paths {
        trace,
        track: &track,
        center_m: spec.circle.center_m,
        ids: &scenario.formation.ids,
        on_curve_tolerance_m: spec.analysis.on_circle_tolerance_m,
    };
    let dwell = spec.analysis.settle_dwell_s;
    let disc = formation.confinement_radius_m;
    let ids = &scenario.formation.ids;
    let entered = paths.all_entered(disc);
    let settle = settling(
        &trace.t,
        |i| trace.errors(i).iter().all(|e| e.abs() <= band),
        dwell,
        entered.unwrap_or(0),
    );
    let entered_disc = paths.entered_per_aircraft(disc);
    let confinement_from = paths.joined_per_aircraft(disc);
    let max_excursion = paths.largest(&confinement_from);
    let started_inside = paths.started_inside(disc);
    let start_excursion = paths.start_excursion(&started_inside, &confinement_from);
    let radius_commands = paths.radius_commands(r, k, &formation.neighbor_counts);
    let radius_commands_held = radius_commands.iter().all(|c| c.held);
    let max_distance_m = max_excursion.map_or(f64::NAN, |e| e.distance_m);
    let after_settle = paths.after_settle(settle.settle_time_s, &confinement_from);
    let confinement_per_aircraft_m: Vec<f64> = formation
        .neighbor_counts
        .iter()
        .map(|&c| track.confinement_radius_m(r, k, c))
        .collect();
    let max_distance_per_aircraft_m = paths.max_distance_per_aircraft(&confinement_per_aircraft_m);
    let neighbor_timeouts_per_aircraft = neighbor_timeouts(trace);
    let fit = fit_rate(
        trace,
        &track,
        spec.analysis.fit_upper_deg,
        spec.analysis.fit_lower_deg,
        spec.analysis.on_circle_tolerance_m,
    );
    let measured = fit.map(|f| f.rate_per_s);
    let predicted = formation.predicted_rate_per_s;
    let (slow_mode, fast_mode) = measure_modes(scenario, trace, &track, &formation);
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

/// How many times each aircraft lost every neighbour (its fresh count fell to 0 after it had heard
/// one).
fn neighbor_timeouts(trace: &Trace) -> Vec<u32> {
    let (n, len) = (trace.aircraft, trace.len());
    (0..n)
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
        .collect()
}

#[cfg(test)]
mod tests;
