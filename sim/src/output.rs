//! The output folder: `timeseries.csv`, `summary.json` and the plots (SVG, and PNG beside each).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

use crate::analysis::Summary;
use crate::plot;
use crate::scenario::Scenario;
use crate::sim::Trace;

/// The CSV of the time series: time, then per aircraft position, distance, radius command and roll
/// (for a rover, then its steering command before the bound and its steering angle), then per edge
/// the error, then the error norm.
pub fn csv(scenario: &Scenario, trace: &Trace) -> String {
    let c = scenario.spec.circle.center_m;
    let ids = &scenario.formation.ids;
    let n = trace.aircraft;
    let steering = !trace.steering.is_empty();
    let mut out = String::with_capacity(trace.len() * (n * 60 + trace.edges * 10 + 20));
    out.push_str("t_s");
    for id in ids {
        let _ = write!(
            out,
            ",east_{id}_m,north_{id}_m,distance_{id}_m,radius_cmd_{id}_m,roll_{id}_deg"
        );
        if steering {
            let _ = write!(out, ",steering_cmd_{id}_deg,steering_{id}_deg");
        }
    }
    for (k, e) in scenario.formation.edges().iter().enumerate() {
        let _ = write!(out, ",e{}_{}_{}_deg", k + 1, ids[e.tail], ids[e.head]);
    }
    for (k, e) in scenario.formation.edges().iter().enumerate() {
        let _ = write!(
            out,
            ",onboard_e{}_{}_{}_deg",
            k + 1,
            ids[e.tail],
            ids[e.head]
        );
    }
    for (k, e) in scenario.formation.edges().iter().enumerate() {
        let _ = write!(out, ",polar_e{}_{}_{}_deg", k + 1, ids[e.tail], ids[e.head]);
    }
    out.push_str(",error_norm_deg\n");
    for i in 0..trace.len() {
        let _ = write!(out, "{:.2}", trace.t[i]);
        for a in 0..n {
            let k = i * n + a;
            let d = (trace.east[k] - c[0]).hypot(trace.north[k] - c[1]);
            let _ = write!(
                out,
                ",{:.2},{:.2},{:.2},{:.2},{:.2}",
                trace.east[k],
                trace.north[k],
                d,
                trace.radius_command[k],
                trace.roll[k].to_degrees()
            );
            if steering {
                let _ = write!(
                    out,
                    ",{:.3},{:.3}",
                    trace.steering_demand[k].to_degrees(),
                    trace.steering[k].to_degrees()
                );
            }
        }
        for e in trace.errors(i) {
            let _ = write!(out, ",{e:.3}");
        }
        for e in trace.onboard_errors(i) {
            if e.is_finite() {
                let _ = write!(out, ",{e:.3}");
            } else {
                out.push(',');
            }
        }
        for e in trace.polar_errors(i) {
            let _ = write!(out, ",{e:.3}");
        }
        let _ = writeln!(out, ",{:.3}", trace.error_norm(i));
    }
    out
}

/// Writes everything into `dir`; returns the files written.
pub fn write_all(
    dir: &Path,
    scenario: &Scenario,
    trace: &Trace,
    summary: &Summary,
) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let mut files = Vec::new();
    let csv_path = dir.join("timeseries.csv");
    std::fs::write(&csv_path, csv(scenario, trace))
        .with_context(|| format!("cannot write {}", csv_path.display()))?;
    files.push(csv_path);
    let json_path = dir.join("summary.json");
    let json = serde_json::to_string_pretty(summary).context("summary to JSON")?;
    std::fs::write(&json_path, json + "\n")
        .with_context(|| format!("cannot write {}", json_path.display()))?;
    files.push(json_path);
    files.extend(
        plot::write_run_plots(dir, scenario, trace, summary)
            .with_context(|| format!("cannot draw the plots in {}", dir.display()))?,
    );
    Ok(files)
}
