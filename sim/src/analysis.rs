//! Judging a run: settle time, final errors, confinement, and the measured decay rate of the edge
//! errors beside the paper's prediction.
//!
//! Settling: the run is settled at the start of its final stretch with every edge error within
//! `+-band_deg` that reaches the end of the run and lasts at least `settle_dwell_s`; a run in the band
//! from its first sample to its end is reported as such, not as settled at 0 s.
//!
//! Confinement: for each aircraft, from its own first entry into the disc, once the inbound leg
//! that brought it in has ended (its first local minimum of distance after the entry: on that leg the
//! distance only falls from the disc's edge, so it cannot break the bound, and including it would
//! pin the maximum to the disc radius). An aircraft that leaves the disc later must move outward and
//! is counted. Separately, the same maximum after the settle time.

use serde::Serialize;

use crate::graph::Analysis;
use crate::scenario::Scenario;
use crate::shape::Track;
use crate::sim::{LinkStats, RunResult, Trace};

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
    /// Largest distance from the centre of any aircraft, each measured from its own first entry into
    /// the confinement disc once its inbound leg ended; NaN (`null`) if an aircraft never entered `[m]`.
    pub max_distance_m: f64,
    /// When that largest distance was reached; `null` if not measured `[s]`.
    pub max_distance_time_s: Option<f64>,
    /// Which aircraft (id) reached it; `null` if not measured.
    pub max_distance_aircraft: Option<u8>,
    /// `confinement_radius_m - max_distance_m`: negative when the disc was left `[m]`.
    pub confinement_margin_m: f64,
    /// Every aircraft entered the disc and none went beyond it afterwards.
    pub confinement_held: bool,
    /// Each aircraft's first entry into the confinement disc; `null` if never `[s]`.
    pub entered_disc_per_aircraft_s: Vec<Option<f64>>,
    /// When each aircraft's confinement measurement starts: the end of its inbound leg after
    /// entering the disc; `null` if never `[s]`.
    pub confinement_from_per_aircraft_s: Vec<Option<f64>>,
    /// The largest distance from the centre from the settle time on (for each aircraft not before
    /// its confinement measurement starts); `null` when not settled.
    pub max_distance_after_settle: Option<Excursion>,
    /// Its distance alone, `null` when not settled `[m]`.
    pub max_distance_after_settle_m: Option<f64>,
    /// For each aircraft, the largest distance after its own first entry into its own disc
    /// `r + pi k |N_i|`, once its inbound leg ended; NaN (`null`) if it never entered `[m]`.
    pub max_distance_per_aircraft_m: Vec<f64>,
    /// Each aircraft's own disc `r + pi k |N_i|` `[m]`.
    pub confinement_per_aircraft_m: Vec<f64>,
    /// The formation's disc `r + pi k max|N_i|` `[m]`.
    pub confinement_radius_m: f64,
    /// First time all aircraft were inside the disc; `null` if never `[s]`.
    pub entered_disc_s: Option<f64>,
    /// `k v lambda_min(B^T B) / r^2` `[1/s]`.
    pub predicted_rate_per_s: f64,
    /// Fitted decay rate of the error norm; `null` when no window fits `[1/s]`.
    pub measured_rate_per_s: Option<f64>,
    /// The fit behind it.
    pub rate_fit: Option<RateFit>,
    /// The formation analysis.
    pub formation: Analysis,
    /// Link counters.
    pub link: LinkStats,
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
    /// `measured_rate_per_s / predicted_rate_per_s`; `null` without a fit.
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

/// Fits the decay of the error norm over the window where it goes from `upper` down to `lower`
/// degrees, starting once every aircraft is within `tolerance_m` of its commanded circle.
pub fn fit_rate(
    trace: &Trace,
    track: &Track,
    upper: f64,
    lower: f64,
    tolerance_m: f64,
) -> Option<RateFit> {
    let n = trace.aircraft;
    let on_circle = |i: usize| {
        (0..n).all(|a| {
            let k = i * n + a;
            let d =
                track.distance_to_member_m(trace.east[k], trace.north[k], trace.radius_command[k]);
            d.abs() <= tolerance_m
        })
    };
    let on = (0..trace.len()).find(|&i| on_circle(i))?;
    let start = (on..trace.len()).find(|&i| trace.error_norm(i) <= upper)?;
    let end = (start..trace.len())
        .find(|&i| trace.error_norm(i) < lower)
        .unwrap_or(trace.len());
    if end <= start + 5 {
        return None;
    }
    let t = &trace.t[start..end];
    let y: Vec<f64> = (start..end).map(|i| trace.error_norm(i)).collect();
    let (slope, r_squared) = log_linear_fit(t, &y)?;
    Some(RateFit {
        rate_per_s: -slope,
        start_s: t[0],
        end_s: t[t.len() - 1],
        samples: t.len(),
        r_squared,
    })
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
        .analyse(&track, r, k, spec.aircraft.airspeed_mps);
    let band = spec.analysis.band_deg;
    let center = spec.circle.center_m;
    let n = trace.aircraft;
    let final_errors_deg = if trace.is_empty() {
        Vec::new()
    } else {
        trace.errors(trace.len() - 1).to_vec()
    };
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
    let confinement_from: Vec<Option<usize>> = (0..n)
        .map(|a| confinement_start(len, disc, |i| dist(i, a)))
        .collect();
    let max_excursion = largest(&confinement_from);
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
            match confinement_start(len, own, |i| dist(i, a)) {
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
    let mut summary = Summary {
        scenario: scenario.name.clone(),
        seed: spec.seed,
        ids: ids.clone(),
        duration_s: spec.duration_s,
        band_deg: band,
        settle_time_s: settle.settle_time_s,
        settle_status: settle.status,
        settle_dwell_s: dwell,
        band_entry_s: settle.band_entry_s,
        started_in_band: settle.started_in_band,
        final_errors_deg,
        max_distance_m,
        max_distance_time_s: max_excursion.map(|e| e.time_s),
        max_distance_aircraft: max_excursion.map(|e| e.aircraft),
        confinement_margin_m: disc - max_distance_m,
        confinement_held: max_excursion.is_some() && max_distance_m <= disc,
        entered_disc_per_aircraft_s: entered_disc.iter().map(|e| e.map(|i| trace.t[i])).collect(),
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
        formation,
        link: result.link,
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

fn opt(v: Option<f64>, digits: usize, unit: &str) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x:.digits$}{unit}"),
        _ => "never / n.a.".to_string(),
    }
}

impl Summary {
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
        let confinement = match (self.max_distance_aircraft, self.max_distance_time_s) {
            (Some(id), Some(t)) if self.confinement_held => format!(
                "confinement held: max {:.1} m (aircraft {id}, t = {t:.1} s), {:.1} m inside the {disc:.1} m disc{}",
                self.max_distance_m,
                self.confinement_margin_m,
                self.max_distance_after_settle_m
                    .map(|d| format!(", {d:.1} m after settling"))
                    .unwrap_or_default()
            ),
            (Some(id), Some(t)) => format!(
                "confinement BROKEN: aircraft {id} at {:.1} m (t = {t:.1} s), {:.1} m beyond the {disc:.1} m disc",
                self.max_distance_m, -self.confinement_margin_m
            ),
            _ => {
                let never: Vec<String> = self
                    .ids
                    .iter()
                    .zip(&self.entered_disc_per_aircraft_s)
                    .filter(|(_, e)| e.is_none())
                    .map(|(id, _)| id.to_string())
                    .collect();
                format!(
                    "confinement NOT MEASURED: aircraft {} never entered the {disc:.1} m disc",
                    never.join(", ")
                )
            }
        };
        let rate = match (self.measured_rate_per_s, self.rate_ratio) {
            (Some(m), Some(q)) => format!(
                "rate {m:.4} 1/s measured vs {:.4} 1/s predicted ({:+.0} %)",
                self.predicted_rate_per_s,
                100.0 * (q - 1.0)
            ),
            _ => format!(
                "rate not measured (no fit window) vs {:.4} 1/s predicted",
                self.predicted_rate_per_s
            ),
        };
        format!("verdict: {settle}; {confinement}; {rate}")
    }

    /// The short terminal table.
    pub fn table(&self) -> String {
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
        let rows = [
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
                "max distance from centre",
                match (self.max_distance_aircraft, self.max_distance_time_s) {
                    (Some(id), Some(t)) => format!(
                        "{:.1} m (aircraft {id} at {t:.1} s; from each aircraft's entry into the disc, inbound leg left out)",
                        self.max_distance_m
                    ),
                    _ => "not measured (an aircraft never entered the disc)".to_string(),
                },
            ),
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
                "confinement disc",
                format!(
                    "{:.1} m (r - pi k N = {:.1} m {})",
                    self.confinement_radius_m,
                    self.formation.inner_radius_m,
                    if self.formation.confinement_ok {
                        "> 0"
                    } else {
                        "<= 0 !"
                    }
                ),
            ),
            ("cycles", format!("{}", self.formation.cycles)),
            (
                "predicted rate",
                format!(
                    "{:.5} 1/s (k v lambda_min / r^2, lambda_min {:.4})",
                    self.predicted_rate_per_s, self.formation.lambda_min
                ),
            ),
            (
                "measured rate",
                format!("{}{ratio}", opt(self.measured_rate_per_s, 5, " 1/s")),
            ),
            ("fit window", window),
            (
                "link",
                format!(
                    "{} sent, {} lost, {} blacked out, {} delivered",
                    self.link.sent, self.link.lost, self.link.blacked_out, self.link.delivered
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
