//! Seeded variations of a scenario, run in parallel on all cores.

use std::path::Path;

use anyhow::{Context, Result, bail};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde::Serialize;

use crate::analysis::{Mode, SettleStatus, summarize};
pub use crate::distribution::Distribution;
use crate::distribution::quantile;
use crate::plot;
use crate::scenario::Scenario;
use crate::sim::simulate;

/// One run of a sweep.
#[derive(Clone, Debug, Serialize)]
pub struct SweepRun {
    /// Seed.
    pub seed: u64,
    /// Settle time, `null` if never `[s]`.
    pub settle_time_s: Option<f64>,
    /// `settled`, `in_band_from_start` or `not_settled`.
    pub settle_status: SettleStatus,
    /// Start of the final stretch within the band, however short; `null` if out at the end `[s]`.
    pub band_entry_s: Option<f64>,
    /// Largest distance from the centre, from each aircraft's joining (its entry into the disc,
    /// inbound leg left out, or its curve reached from inside); NaN (`null`) if an aircraft never
    /// joined `[m]`.
    pub max_distance_m: f64,
    /// Aircraft (id) that reached it.
    pub max_distance_aircraft: Option<u8>,
    /// When `[s]`.
    pub max_distance_time_s: Option<f64>,
    /// The largest distance from the settle time on; `null` when not settled `[m]`.
    pub max_distance_after_settle_m: Option<f64>,
    /// Every radius command within `r +- pi k N_i`, every aircraft joined and none left the disc
    /// afterwards.
    pub confinement_held: bool,
    /// Every radius command within `r +- pi k N_i`.
    pub radius_commands_held: bool,
    /// The farthest distance before joining of the aircraft that started inside the disc; `null`
    /// when none did (reported, not judged) `[m]`.
    pub start_excursion_m: Option<f64>,
    /// Fitted rate of the error norm `[1/s]`.
    pub measured_rate_per_s: Option<f64>,
    /// The slowest mode's measured / predicted rate; `null` when it is not excited enough.
    pub slow_rate_ratio: Option<f64>,
    /// The fastest mode's measured / predicted rate; `null` when not excited enough (or none).
    pub fast_rate_ratio: Option<f64>,
    /// The mode the run's rate is judged on (`slow`, `fast`; `null`: none measured).
    pub judged_mode: Option<Mode>,
    /// That mode's measured / predicted rate.
    pub judged_rate_ratio: Option<f64>,
    /// Largest final edge error `[deg]`.
    pub final_max_error_deg: f64,
    /// Accepted ticks whose output held a NaN or infinity (must be 0).
    pub nonfinite_outputs: u64,
}

/// `sweep_summary.json`.
#[derive(Clone, Debug, Serialize)]
pub struct SweepSummary {
    /// Scenario name.
    pub scenario: String,
    /// Number of runs.
    pub runs: usize,
    /// First seed (run `i` uses `first_seed + i`).
    pub first_seed: u64,
    /// Share of runs that settled within the band (`settled_runs / runs`).
    pub settled_share: f64,
    /// Runs that settled (in the band for good, for at least the dwell).
    pub settled_runs: usize,
    /// Runs in the band from their first sample to their end (not counted as settled).
    pub in_band_from_start_runs: usize,
    /// Runs that did not settle.
    pub not_settled_runs: usize,
    /// Their seeds.
    pub not_settled_seeds: Vec<u64>,
    /// The dwell the final stretch within the band must last `[s]`.
    pub settle_dwell_s: f64,
    /// Settle times of the runs that settled `[s]`.
    pub settle_time_s: Option<Distribution>,
    /// Worst distance from the centre over all runs (each from its aircraft's joining); NaN
    /// (`null`) if an aircraft of some run never joined `[m]`.
    pub worst_distance_m: f64,
    /// The seed of that run.
    pub worst_distance_seed: Option<u64>,
    /// Worst distance after settling over the settled runs `[m]`.
    pub worst_distance_after_settle_m: Option<f64>,
    /// Runs whose confinement broke: a radius command out of `r +- pi k N_i`, an aircraft that left
    /// the disc after joining or never joined.
    pub confinement_broken_runs: usize,
    /// Their seeds.
    pub confinement_broken_seeds: Vec<u64>,
    /// Runs with an aircraft that started inside the disc and flew beyond it before joining
    /// (reported, not judged).
    pub start_excursion_beyond_disc_runs: usize,
    /// The farthest start excursion over the runs (see `SweepRun::start_excursion_m`); `null` when no
    /// aircraft of any run started inside the disc `[m]`.
    pub worst_start_excursion_m: Option<f64>,
    /// The seed of that run.
    pub worst_start_excursion_seed: Option<u64>,
    /// The confinement disc `[m]`.
    pub confinement_radius_m: f64,
    /// Runs in which the library output a NaN or infinity (must be 0).
    pub nonfinite_runs: usize,
    /// Predicted rate `[1/s]`.
    pub predicted_rate_per_s: f64,
    /// Median measured rate of the error norm `[1/s]`.
    pub median_measured_rate_per_s: Option<f64>,
    /// Runs whose slowest mode was excited enough to measure.
    pub slow_mode_measured_runs: usize,
    /// Median of their slowest mode's measured / predicted rate.
    pub median_slow_rate_ratio: Option<f64>,
    /// Median of the judged measured / predicted rate over the runs with one.
    pub median_judged_rate_ratio: Option<f64>,
    /// Every run.
    pub per_run: Vec<SweepRun>,
}

/// Runs `runs` variations (seeds `first_seed..first_seed + runs`), with a progress bar.
pub fn sweep(
    scenario: &Scenario,
    runs: usize,
    first_seed: u64,
    progress: bool,
) -> Result<SweepSummary> {
    if runs == 0 {
        bail!("a sweep needs at least one run");
    }
    let bar = if progress {
        ProgressBar::new(runs as u64)
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {elapsed} elapsed, eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let results: Vec<Result<SweepRun>> = (0..runs)
        .into_par_iter()
        .map(|i| {
            let mut s = scenario.clone();
            s.spec.seed = first_seed + i as u64;
            let result = simulate(&s, true).with_context(|| format!("seed {}", s.spec.seed))?;
            let summary = summarize(&s, &result);
            bar.inc(1);
            Ok(SweepRun {
                seed: s.spec.seed,
                settle_time_s: summary.settle_time_s,
                settle_status: summary.settle_status,
                band_entry_s: summary.band_entry_s,
                max_distance_m: summary.max_distance_m,
                max_distance_aircraft: summary.max_distance_aircraft,
                max_distance_time_s: summary.max_distance_time_s,
                max_distance_after_settle_m: summary.max_distance_after_settle_m,
                confinement_held: summary.confinement_held,
                radius_commands_held: summary.radius_commands_held,
                start_excursion_m: summary.start_excursion_m,
                measured_rate_per_s: summary.measured_rate_per_s,
                slow_rate_ratio: summary.slow_mode.rate_ratio,
                fast_rate_ratio: summary.fast_mode.as_ref().and_then(|m| m.rate_ratio),
                judged_mode: summary.judged_mode,
                judged_rate_ratio: summary.judged_rate_ratio,
                final_max_error_deg: summary
                    .final_errors_deg
                    .iter()
                    .fold(0.0, |m, e| m.max(e.abs())),
                nonfinite_outputs: summary.nonfinite_outputs,
            })
        })
        .collect();
    bar.finish_and_clear();
    let per_run = results.into_iter().collect::<Result<Vec<_>>>()?;
    let settled: Vec<f64> = per_run
        .iter()
        .filter(|r| r.settle_status == SettleStatus::Settled)
        .filter_map(|r| r.settle_time_s)
        .collect();
    let count = |status: SettleStatus| per_run.iter().filter(|r| r.settle_status == status).count();
    let not_settled_seeds: Vec<u64> = per_run
        .iter()
        .filter(|r| r.settle_status == SettleStatus::NotSettled)
        .map(|r| r.seed)
        .collect();
    // NaN (an aircraft never entered) is the worst.
    let worst = per_run.iter().max_by(|a, b| {
        match (a.max_distance_m.is_nan(), b.max_distance_m.is_nan()) {
            (true, false) => std::cmp::Ordering::Greater,
            (false, true) => std::cmp::Ordering::Less,
            _ => a.max_distance_m.total_cmp(&b.max_distance_m),
        }
    });
    let worst_start = per_run
        .iter()
        .filter_map(|r| r.start_excursion_m.map(|d| (d, r.seed)))
        .max_by(|a, b| a.0.total_cmp(&b.0));
    let mut rates: Vec<f64> = per_run
        .iter()
        .filter_map(|r| r.measured_rate_per_s)
        .collect();
    rates.sort_by(f64::total_cmp);
    let median = |values: &mut Vec<f64>| {
        values.sort_by(f64::total_cmp);
        (!values.is_empty()).then(|| quantile(values, 0.5))
    };
    let mut slow_ratios: Vec<f64> = per_run.iter().filter_map(|r| r.slow_rate_ratio).collect();
    let mut judged_ratios: Vec<f64> = per_run.iter().filter_map(|r| r.judged_rate_ratio).collect();
    let spec = &scenario.spec;
    let analysis = scenario.analyse_formation();
    Ok(SweepSummary {
        scenario: scenario.name.clone(),
        runs,
        first_seed,
        settled_share: if runs > 0 {
            settled.len() as f64 / runs as f64
        } else {
            0.0
        },
        settled_runs: settled.len(),
        in_band_from_start_runs: count(SettleStatus::InBandFromStart),
        not_settled_runs: not_settled_seeds.len(),
        not_settled_seeds,
        settle_dwell_s: spec.analysis.settle_dwell_s,
        settle_time_s: Distribution::of(&settled),
        worst_distance_m: worst.map_or(f64::NAN, |r| r.max_distance_m),
        worst_distance_seed: worst.map(|r| r.seed),
        worst_distance_after_settle_m: per_run
            .iter()
            .filter_map(|r| r.max_distance_after_settle_m)
            .reduce(f64::max),
        confinement_broken_runs: per_run.iter().filter(|r| !r.confinement_held).count(),
        confinement_broken_seeds: per_run
            .iter()
            .filter(|r| !r.confinement_held)
            .map(|r| r.seed)
            .collect(),
        start_excursion_beyond_disc_runs: per_run
            .iter()
            .filter(|r| {
                r.start_excursion_m
                    .is_some_and(|d| d > analysis.confinement_radius_m)
            })
            .count(),
        worst_start_excursion_m: worst_start.map(|w| w.0),
        worst_start_excursion_seed: worst_start.map(|w| w.1),
        confinement_radius_m: analysis.confinement_radius_m,
        nonfinite_runs: per_run.iter().filter(|r| r.nonfinite_outputs > 0).count(),
        predicted_rate_per_s: analysis.predicted_rate_per_s,
        median_measured_rate_per_s: (!rates.is_empty()).then(|| quantile(&rates, 0.5)),
        slow_mode_measured_runs: slow_ratios.len(),
        median_slow_rate_ratio: median(&mut slow_ratios),
        median_judged_rate_ratio: median(&mut judged_ratios),
        per_run,
    })
}

/// The first ten of `seeds`, comma-separated, with `, ...` when there are more.
fn seed_list(seeds: &[u64]) -> String {
    let shown: Vec<String> = seeds.iter().take(10).map(u64::to_string).collect();
    format!(
        "{}{}",
        shown.join(", "),
        if seeds.len() > 10 { ", ..." } else { "" }
    )
}

impl SweepSummary {
    /// The terminal report.
    pub fn table(&self) -> String {
        let dist = match &self.settle_time_s {
            Some(d) => format!(
                "p50 {:.1}, p90 {:.1}, p99 {:.1}, max {:.1} s (min {:.1}, mean {:.1})",
                d.p50, d.p90, d.p99, d.max, d.min, d.mean
            ),
            None => "no run settled".to_string(),
        };
        let seeds = if self.not_settled_seeds.is_empty() {
            String::new()
        } else {
            format!(" (seeds {})", seed_list(&self.not_settled_seeds))
        };
        let worst = match self.worst_distance_seed {
            Some(seed) if self.worst_distance_m.is_finite() => format!(
                "{:.1} m after joining (seed {seed}; confinement disc {:.1} m, {} run(s) broke it){}",
                self.worst_distance_m,
                self.confinement_radius_m,
                self.confinement_broken_runs,
                self.worst_distance_after_settle_m
                    .map(|d| format!("; after settling {d:.1} m"))
                    .unwrap_or_default()
            ),
            Some(seed) => {
                format!("not measured: an aircraft of seed {seed} never joined")
            }
            None => "n.a.".to_string(),
        };
        let broken = if self.confinement_broken_seeds.is_empty() {
            String::new()
        } else {
            format!(
                "\n  broken in seeds  {}",
                seed_list(&self.confinement_broken_seeds)
            )
        };
        let start = match (
            self.worst_start_excursion_m,
            self.worst_start_excursion_seed,
        ) {
            (Some(d), Some(seed)) => format!(
                "{d:.1} m at most (seed {seed}), beyond the disc in {} run(s): aircraft that started inside the disc, before joining (not judged)",
                self.start_excursion_beyond_disc_runs
            ),
            _ => "none (no aircraft started inside the disc)".to_string(),
        };
        format!(
            "  runs             {} (seeds {}..={})\n  settled          {} ({:.1} %; within +-band for at least {} s to the end)\n  not settled      {}{seeds}\n  in band at start {}\n  settle times     {dist}\n  worst distance   {worst}{broken}\n  start excursion  {start}\n  rate             predicted {:.5} 1/s, median measured {} (error norm)\n  modes            slowest measured in {} run(s), median measured / predicted {}; judged (slowest, else fastest) median {}\n",
            self.runs,
            self.first_seed,
            self.first_seed + self.runs.saturating_sub(1) as u64,
            self.settled_runs,
            100.0 * self.settled_share,
            self.settle_dwell_s,
            self.not_settled_runs,
            self.in_band_from_start_runs,
            self.predicted_rate_per_s,
            self.median_measured_rate_per_s
                .map(|r| format!("{r:.5} 1/s"))
                .unwrap_or_else(|| "n.a.".to_string()),
            self.slow_mode_measured_runs,
            self.median_slow_rate_ratio
                .map_or_else(|| "n.a.".to_string(), |q| format!("{q:.2}")),
            self.median_judged_rate_ratio
                .map_or_else(|| "n.a.".to_string(), |q| format!("{q:.2}")),
        )
    }

    /// Writes `sweep_summary.json` and `settle_histogram.svg` (and `.png`) into `dir`.
    pub fn write(&self, dir: &Path) -> Result<()> {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        let json = serde_json::to_string_pretty(self).context("sweep summary to JSON")?;
        std::fs::write(dir.join("sweep_summary.json"), json + "\n")
            .context("cannot write sweep_summary.json")?;
        let times: Vec<f64> = self
            .per_run
            .iter()
            .filter(|r| r.settle_status == SettleStatus::Settled)
            .filter_map(|r| r.settle_time_s)
            .collect();
        plot::settle_histogram(
            &dir.join("settle_histogram.svg"),
            &self.scenario,
            &times,
            self.not_settled_runs,
            self.in_band_from_start_runs,
        )
        .map(|_| ())
    }
}
