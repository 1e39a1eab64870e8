//! The summary as text: the table `run` prints and the one-line verdict.

use super::{LATE_WINDOW_S, ModeDecay, SettleStatus, Summary};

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

/// A row of the table: its key and its value.
type Row = (&'static str, String);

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

    /// The rows of the settling: the run, its settle time and its errors.
    fn settle_rows(&self) -> Vec<Row> {
        let errors: Vec<String> = self
            .final_errors_deg
            .iter()
            .map(|e| format!("{e:+.2}"))
            .collect();
        vec![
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
        ]
    }

    /// The rows of the confinement: the distances, the radius commands, the wind and the disc.
    fn confinement_rows(&self) -> Vec<Row> {
        let circle = self.circle;
        vec![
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
        ]
    }

    /// The rows of the decay: the graph's cycles, the predicted and measured rates, the modes.
    fn decay_rows(&self) -> Vec<Row> {
        let rate_formula = if self.circle {
            "k v lambda_min / r^2"
        } else {
            "k v lambda_min / (a L), L the perimeter per radian of phase"
        };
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
        vec![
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
        ]
    }

    /// The rows of the link.
    fn link_rows(&self) -> Vec<Row> {
        vec![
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
        ]
    }

    /// The rows of the rovers' steering (none for fixed-wing aircraft).
    fn steering_rows(&self) -> Vec<Row> {
        let mut rows = Vec::new();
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
        rows
    }

    /// The short terminal table.
    pub fn table(&self) -> String {
        let mut rows = self.settle_rows();
        rows.extend(self.confinement_rows());
        rows.extend(self.decay_rows());
        rows.extend(self.link_rows());
        rows.extend(self.steering_rows());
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
