//! Reading a time series recorded elsewhere (a Paparazzi NPS flight, a real flight) in the
//! simulator's own `timeseries.csv` columns, so that `dcf-sim analyze` judges and plots it exactly as
//! it judges and plots a simulated run.
//!
//! Columns are found by name, in any order; unknown columns are ignored. Per aircraft `id` of the
//! scenario's formation: `east_{id}_m`, `north_{id}_m` (in the scenario's frame, around its
//! `circle.center_m`), `radius_cmd_{id}_m`, `roll_{id}_deg` are required; `fresh_{id}` (neighbours
//! with a phase younger than the timeout) is optional. Per edge `k` (1-based, the formation's
//! order) from `tail` to `head`: `e{k}_{tail}_{head}_deg` is optional (computed from the positions
//! when absent, on the phase the formation flies, as the simulator computes it: an ellipse's share of
//! the perimeter, not the polar angle), `onboard_e{k}_{tail}_{head}_deg` is optional (empty
//! cells are "no fresh phase"). `t_s` must rise strictly.

use anyhow::{Context, Result, bail};

use crate::scenario::Scenario;
use crate::sim::{Trace, wrap_pi};

fn column(head: &[&str], name: &str) -> Option<usize> {
    head.iter().position(|h| h.trim() == name)
}

fn required(head: &[&str], name: &str) -> Result<usize> {
    column(head, name).with_context(|| format!("no column `{name}`"))
}

/// Reads `text` (a CSV with a header line) into a trace of `scenario`'s formation.
pub fn read_trace(scenario: &Scenario, text: &str) -> Result<Trace> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let Some((_, header)) = lines.next() else {
        bail!("empty CSV: expected a header line");
    };
    let head: Vec<&str> = header.split(',').collect();
    let ids = &scenario.formation.ids;
    let edges = scenario.formation.edges();
    let t_col = required(&head, "t_s")?;
    let mut ac_cols = Vec::new();
    for id in ids {
        ac_cols.push([
            required(&head, &format!("east_{id}_m"))?,
            required(&head, &format!("north_{id}_m"))?,
            required(&head, &format!("radius_cmd_{id}_m"))?,
            required(&head, &format!("roll_{id}_deg"))?,
        ]);
    }
    let fresh_cols: Vec<Option<usize>> = ids
        .iter()
        .map(|id| column(&head, &format!("fresh_{id}")))
        .collect();
    let edge_name = |k: usize| {
        format!(
            "e{}_{}_{}_deg",
            k + 1,
            ids[edges[k].tail],
            ids[edges[k].head]
        )
    };
    let error_cols: Vec<Option<usize>> = (0..edges.len())
        .map(|k| column(&head, &edge_name(k)))
        .collect();
    let polar_cols: Vec<Option<usize>> = (0..edges.len())
        .map(|k| column(&head, &format!("polar_{}", edge_name(k))))
        .collect();
    let onboard_cols: Vec<Option<usize>> = (0..edges.len())
        .map(|k| column(&head, &format!("onboard_{}", edge_name(k))))
        .collect();
    let center = scenario.spec.circle.center_m;
    // the phase the formation flies (an ellipse's share of the perimeter, a moved circle's angle)
    let track = scenario.track();
    let s = f64::from(scenario.spec.circle.direction.sign());
    let mut trace = Trace {
        aircraft: ids.len(),
        edges: edges.len(),
        ..Trace::default()
    };
    for (n, line) in lines {
        let line_no = n + 1;
        let cells: Vec<&str> = line.split(',').collect();
        let cell = |c: usize| -> Result<f64> {
            let v = cells
                .get(c)
                .with_context(|| format!("line {line_no}: no value for `{}`", head[c]))?
                .trim();
            v.parse::<f64>()
                .with_context(|| format!("line {line_no}: `{}` = `{v}` is not a number", head[c]))
        };
        let t = cell(t_col)?;
        if !t.is_finite() || trace.t.last().is_some_and(|last| t <= *last) {
            bail!("line {line_no}: t_s = {t} does not rise");
        }
        trace.t.push(t);
        let mut phases = Vec::with_capacity(ids.len());
        let mut polar_phases = Vec::with_capacity(ids.len());
        for (a, cols) in ac_cols.iter().enumerate() {
            let (east, north) = (cell(cols[0])?, cell(cols[1])?);
            if !east.is_finite() || !north.is_finite() {
                bail!("line {line_no}: aircraft {} has no finite position", ids[a]);
            }
            trace.east.push(east);
            trace.north.push(north);
            trace.radius_command.push(cell(cols[2])?);
            trace.roll.push(cell(cols[3])?.to_radians());
            phases.push(track.phase_rad(east, north));
            polar_phases.push((north - center[1]).atan2(east - center[0]));
            let fresh = match fresh_cols[a] {
                Some(c) => cell(c)?.clamp(0.0, 255.0) as u8,
                None => 0,
            };
            trace.fresh_neighbors.push(fresh);
        }
        for (k, e) in edges.iter().enumerate() {
            let err = match error_cols[k] {
                Some(c) => cell(c)?,
                None => wrap_pi(wrap_pi(phases[e.tail] - phases[e.head]) - s * e.angle_rad())
                    .to_degrees(),
            };
            trace.edge_error_deg.push(err);
            let polar = match polar_cols[k] {
                Some(c) => cell(c)?,
                None => wrap_pi(
                    wrap_pi(polar_phases[e.tail] - polar_phases[e.head]) - s * e.angle_rad(),
                )
                .to_degrees(),
            };
            trace.polar_error_deg.push(polar);
        }
        for c in &onboard_cols {
            let v = match c {
                Some(c) => match cells.get(*c).map(|v| v.trim()) {
                    None | Some("") => f64::NAN,
                    Some(_) => cell(*c)?,
                },
                None => f64::NAN,
            };
            trace.onboard_error_deg.push(v);
        }
    }
    if trace.len() < 2 {
        bail!("expected at least two samples, found {}", trace.len());
    }
    Ok(trace)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output;
    use crate::sim;

    fn scenario() -> Scenario {
        let text = "name = \"t\"\nduration_s = 60.0\n[aircraft]\nids = [4, 7]\n\
                    [start]\nmode = \"on_circle\"\nphases_deg = [0.0, 40.0]\n\
                    [formation]\ntopology = [[1], [-1]]\ndesired_angles_ddeg = [-300]\n";
        Scenario::from_toml_str(text, "test", None).expect("scenario")
    }

    #[test]
    fn a_simulated_run_reads_back_as_it_was() {
        let sc = scenario();
        let result = sim::simulate(&sc, true).expect("runs");
        let text = output::csv(&sc, &result.trace);
        let back = read_trace(&sc, &text).expect("reads");
        let tr = &result.trace;
        assert_eq!(back.len(), tr.len());
        for i in 0..tr.len() {
            assert!((back.t[i] - tr.t[i]).abs() < 0.006);
            assert!((back.errors(i)[0] - tr.errors(i)[0]).abs() < 0.001);
        }
        for k in 0..tr.east.len() {
            assert!((back.east[k] - tr.east[k]).abs() < 0.006);
            assert!((back.roll[k] - tr.roll[k]).abs() < 0.001);
        }
        // stale on-board errors are empty cells, read back as NaN
        assert_eq!(
            back.onboard_error_deg.iter().filter(|v| v.is_nan()).count(),
            tr.onboard_error_deg.iter().filter(|v| v.is_nan()).count()
        );
    }

    #[test]
    fn errors_are_computed_from_the_positions_without_their_columns() {
        let sc = scenario();
        // aircraft 4 at phase 0, aircraft 7 at 40 degrees: e = wrap(0 - 40) - s (-30) = -10 degrees
        let (c, s) = (
            40f64.to_radians().cos() * 80.0,
            40f64.to_radians().sin() * 80.0,
        );
        let text = format!(
            "t_s,east_4_m,north_4_m,radius_cmd_4_m,roll_4_deg,east_7_m,north_7_m,radius_cmd_7_m,roll_7_deg\n\
             0,80,0,80,0,{c},{s},80,0\n0.5,80,0,80,0,{c},{s},80,0\n"
        );
        let tr = read_trace(&sc, &text).expect("reads");
        // the phase as the tick computes it, in f32
        assert!((tr.errors(1)[0] + 10.0).abs() < 1e-4, "{}", tr.errors(1)[0]);
        assert!(tr.onboard_errors(0)[0].is_nan());
    }

    #[test]
    fn an_ellipse_flights_errors_are_computed_on_the_ellipse_phase() {
        let text = "name = \"t\"\nduration_s = 60.0\n[aircraft]\nids = [4, 7]\n\
                    [start]\nmode = \"on_circle\"\nphases_deg = [0.0, 40.0]\n\
                    [circle]\nradius_m = 160.0\n[ellipse]\nb_m = 80.0\nalpha_deg = 0.0\n\
                    [formation]\ntopology = [[1], [-1]]\ndesired_angles_ddeg = [0]\n";
        let sc = Scenario::from_toml_str(text, "test", None).expect("scenario");
        // aircraft 4 on the +x axis (phase 0), aircraft 7 at the eccentric angle 45 degrees
        let (x, y) = (160.0 * 0.5f64.sqrt(), 80.0 * 0.5f64.sqrt());
        let csv = format!(
            "t_s,east_4_m,north_4_m,radius_cmd_4_m,roll_4_deg,east_7_m,north_7_m,radius_cmd_7_m,roll_7_deg\n\
             0,160,0,160,0,{x},{y},160,0\n0.5,160,0,160,0,{x},{y},160,0\n"
        );
        let tr = read_trace(&sc, &csv).expect("reads");
        let flown_deg = -sc.track().phase_rad(x, y).to_degrees();
        let polar_deg = -y.atan2(x).to_degrees();
        assert!(
            (tr.errors(0)[0] - flown_deg).abs() < 1e-9,
            "{} vs {flown_deg}",
            tr.errors(0)[0]
        );
        assert!((tr.polar_errors(0)[0] - polar_deg).abs() < 1e-9);
        assert!(
            (flown_deg - polar_deg).abs() > 5.0,
            "{flown_deg} vs {polar_deg}"
        );
    }

    #[test]
    fn bad_files_are_refused_with_the_reason() {
        let sc = scenario();
        let missing = read_trace(&sc, "t_s,east_4_m\n0,1\n").unwrap_err();
        assert!(format!("{missing:#}").contains("north_4_m"), "{missing:#}");
        let head = "t_s,east_4_m,north_4_m,radius_cmd_4_m,roll_4_deg,east_7_m,north_7_m,radius_cmd_7_m,roll_7_deg\n";
        let back = read_trace(
            &sc,
            &format!("{head}1,80,0,80,0,0,80,80,0\n0.5,80,0,80,0,0,80,80,0\n"),
        )
        .unwrap_err();
        assert!(format!("{back:#}").contains("does not rise"), "{back:#}");
        let word = read_trace(
            &sc,
            &format!("{head}0,80,0,80,x,0,80,80,0\n1,80,0,80,0,0,80,80,0\n"),
        )
        .unwrap_err();
        assert!(format!("{word:#}").contains("roll_4_deg"), "{word:#}");
        assert!(read_trace(&sc, "").is_err());
        assert!(read_trace(&sc, &format!("{head}0,80,0,80,0,0,80,80,0\n")).is_err());
    }
}
