//! The metrics a run is judged by (confinement, settling, sweeps), the angle unit shared with the
//! aircraft, and the written outputs: each test checks a figure that a broken metric would get
//! wrong.

mod common;

use std::path::Path;

use dcf_sim::analysis::{SettleStatus, summarize};
use dcf_sim::graph::Formation;
use dcf_sim::scenario::{Scenario, StartSpec};
use dcf_sim::sim::{Sim, simulate};
use dcf_sim::sweep::sweep;

use common::edited;

fn paper_with(edit: impl FnOnce(&mut Scenario)) -> Scenario {
    edited(Scenario::paper(), edit)
}

#[test]
fn a_flight_that_leaves_the_disc_is_reported() {
    // A 0.2 rad roll limit in 4 m/s of wind: the tightest turn at the downwind ground speed is
    // wider than the disc, so the aircraft cannot stay in it.
    let s = paper_with(|s| {
        s.spec.gains.roll_max_rad = 0.2;
        s.spec.wind.speed_mps = 4.0;
        s.spec.duration_s = 300.0;
    });
    let result = simulate(&s, true).expect("runs");
    let summary = summarize(&s, &result);
    assert!(!summary.confinement_held);
    assert!(
        summary.max_distance_m > summary.confinement_radius_m + 20.0,
        "{} vs {}",
        summary.max_distance_m,
        summary.confinement_radius_m
    );
    assert!(summary.confinement_margin_m < -20.0);
    // Where and who: the reported time holds the reported distance for the reported aircraft.
    let (id, t) = (
        summary.max_distance_aircraft.expect("an aircraft"),
        summary.max_distance_time_s.expect("a time"),
    );
    let a = s.formation.index_of(id).expect("known id");
    let trace = &result.trace;
    let i = trace.t.iter().position(|x| *x == t).expect("a sample");
    let n = trace.aircraft;
    let d = trace.east[i * n + a].hypot(trace.north[i * n + a]);
    assert!((d - summary.max_distance_m).abs() < 1e-9);
    assert!(
        summary.verdict.contains("confinement BROKEN"),
        "{}",
        summary.verdict
    );
}

#[test]
fn confinement_is_not_pinned_to_the_disc_radius() {
    // The paper's flight: every aircraft comes in from 150 m to 400 m out; from its entry on, past
    // its inbound leg, none comes anywhere near the disc's edge (the old metric read the disc
    // radius, taken at the moment of entry).
    let s = Scenario::paper();
    let summary = summarize(&s, &simulate(&s, true).expect("runs"));
    let disc = summary.confinement_radius_m;
    assert!(summary.max_distance_m < disc - 20.0, "{summary:#?}");
    for (a, from) in summary.confinement_from_per_aircraft_s.iter().enumerate() {
        let entered = summary.entered_disc_per_aircraft_s[a].expect("entered");
        assert!(from.expect("measured") >= entered);
    }
    // Each aircraft's own disc r + pi k |N_i|: the ends of the path have 111.4 m.
    for (max, own) in summary
        .max_distance_per_aircraft_m
        .iter()
        .zip(&summary.confinement_per_aircraft_m)
    {
        assert!(max < own, "{max} vs own disc {own}");
    }
}

#[test]
fn a_run_that_starts_in_the_band_is_not_counted_as_settling() {
    // On the circle in consensus, no wind, noise or loss: the errors never leave the band.
    let s = paper_with(|s| {
        s.spec.start = StartSpec::OnCircle {
            phases_deg: vec![90.0, 90.0, 90.0],
        };
        s.spec.wind.speed_mps = 0.0;
        s.spec.gps.noise_m = 0.0;
        s.spec.gps.velocity_noise_mps = 0.0;
        s.spec.link.loss = 0.0;
        s.spec.duration_s = 120.0;
    });
    let summary = summarize(&s, &simulate(&s, true).expect("runs"));
    assert_eq!(summary.settle_status, SettleStatus::InBandFromStart);
    assert!(summary.started_in_band);
    assert!(
        summary.verdict.contains("nothing settled"),
        "{}",
        summary.verdict
    );
}

#[test]
fn a_late_entry_into_the_band_is_not_settled() {
    // The paper's flight cut at 150 s: the errors are in the band for less than the
    // 60 s dwell before the end.
    let s = paper_with(|s| s.spec.duration_s = 150.0);
    let summary = summarize(&s, &simulate(&s, true).expect("runs"));
    assert_eq!(summary.settle_status, SettleStatus::NotSettled);
    assert_eq!(summary.settle_time_s, None);
    let entry = summary.band_entry_s.expect("in the band at the end");
    assert!(entry > 90.0 && entry < 150.0 - 60.0 + 30.0, "{entry}");
    assert!(
        summary.verdict.contains("NOT settled"),
        "{}",
        summary.verdict
    );
    // The same flight with a 30 s dwell settles at the same entry.
    let s = paper_with(|s| {
        s.spec.duration_s = 150.0;
        s.spec.analysis.settle_dwell_s = 30.0;
    });
    let summary = summarize(&s, &simulate(&s, true).expect("runs"));
    assert_eq!(summary.settle_status, SettleStatus::Settled);
    assert_eq!(summary.settle_time_s, Some(entry));
}

#[test]
fn a_sweep_counts_the_runs_that_do_not_settle() {
    // 200 s flights: most settle and hold 60 s, some do not.
    let s = paper_with(|s| s.spec.duration_s = 200.0);
    let summary = sweep(&s, 8, 2017, false).expect("sweeps");
    assert_eq!(
        summary.settled_runs + summary.not_settled_runs + summary.in_band_from_start_runs,
        8
    );
    assert!(
        summary.settled_runs > 0 && summary.not_settled_runs > 0,
        "{summary:#?}"
    );
    assert_eq!(summary.not_settled_seeds.len(), summary.not_settled_runs);
    for seed in &summary.not_settled_seeds {
        let run = summary.per_run.iter().find(|r| r.seed == *seed).unwrap();
        assert_eq!(run.settle_status, SettleStatus::NotSettled);
        assert_eq!(run.settle_time_s, None);
    }
    let d = summary.settle_time_s.as_ref().expect("some settled");
    assert!(d.min <= d.p50 && d.p50 <= d.p90 && d.p90 <= d.p99 && d.p99 <= d.max);
    assert_eq!(d.p50, d.median);
    assert!((summary.settled_share - summary.settled_runs as f64 / 8.0).abs() < 1e-12);
    assert!(
        sweep(&s, 0, 1, false).is_err(),
        "a sweep of no run is refused"
    );
}

/// The desired angle (radians) that aircraft `id` holds for neighbour `nei` after the ground
/// script's registrations, read back from the library's table.
fn held_sigma(sim: &Sim, id: u8, nei: u8) -> f64 {
    let ac = sim
        .aircraft
        .iter()
        .find(|a| a.id == id)
        .expect("the aircraft");
    let info = (0..gvf_dcf::MAX_NEIGHBORS)
        .filter_map(|slot| ac.state.neighbor_info(slot, 0).ok())
        .find(|info| info.id == nei)
        .unwrap_or_else(|| panic!("aircraft {id} has no neighbour {nei}"));
    f64::from(info.sigma_rad)
}

#[test]
fn the_module_formation_file_flies_the_same_in_the_simulator() {
    // The Paparazzi module's example formation: the path of its example aircraft (their AC_IDs) in
    // consensus.
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../paparazzi_module/conf/formations/dcf_paper_3ac.json"
    );
    let file =
        Formation::from_upstream_json(&std::fs::read_to_string(path).expect("reads")).unwrap();
    let ids = file.formation.ids.clone();
    assert_eq!(ids.len(), 3, "{ids:?}");
    let mut s = Scenario::paper();
    s.spec.aircraft.ids = Some(ids.clone());
    s.formation = file.formation;
    s.validate().expect("valid");
    let sim = Sim::new(&s).expect("registers");
    let (a, b, c) = (ids[0], ids[1], ids[2]);
    for (id, nei) in [(a, b), (b, a), (b, c), (c, b)] {
        assert_eq!(
            held_sigma(&sim, id, nei),
            0.0,
            "aircraft {id}, neighbour {nei}"
        );
    }
    // And the paper's scenario is that formation: the same graph and angles, its aircraft renamed.
    let paper = Scenario::paper().formation;
    assert_eq!(s.formation.b, paper.b);
    assert_eq!(s.formation.angles_ddeg, paper.angles_ddeg);
}

#[test]
fn json_angles_reach_the_aircraft_in_tenths_of_a_degree_signed_by_b() {
    // star5: centre 10, edges 10-11 .. 10-14 with 720, 1440, -1440, -720 tenths of a degree. The
    // tail (+1) of each edge holds +angle, the head (-1) -angle, as dcfInitTables.py sends them.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/star5.toml");
    let s = Scenario::load(Path::new(path)).expect("loads");
    assert_eq!(s.formation.angles_ddeg, vec![720, 1440, -1440, -720]);
    let sim = Sim::new(&s).expect("registers");
    for (leaf, deg) in [(11u8, 72.0f64), (12, 144.0), (13, -144.0), (14, -72.0)] {
        let rad = deg.to_radians();
        assert!(
            (held_sigma(&sim, 10, leaf) - rad).abs() < 1e-6,
            "10 -> {leaf}"
        );
        assert!(
            (held_sigma(&sim, leaf, 10) + rad).abs() < 1e-6,
            "{leaf} -> 10"
        );
    }
    // 900 in a JSON is a quarter turn, not 900 degrees (2.5 turns, which would wrap to 180).
    let quarter = Formation::from_upstream_json(
        r#"{"ids": [1, 2], "topology": [[1], [-1]], "desired_intervehicle_angles": [900]}"#,
    )
    .unwrap()
    .formation;
    let mut s = Scenario::paper();
    s.spec.aircraft.ids = Some(vec![1, 2]);
    s.formation = quarter;
    s.validate().expect("valid");
    let sim = Sim::new(&s).expect("registers");
    assert!((held_sigma(&sim, 1, 2) - core::f64::consts::FRAC_PI_2).abs() < 1e-6);
    assert!((held_sigma(&sim, 2, 1) + core::f64::consts::FRAC_PI_2).abs() < 1e-6);
}

#[test]
fn every_example_scenario_settles_or_says_why_not() {
    // The files listed in sim/scenarios/README.md: each either settles or its header says why not.
    let dir = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios"));
    let mut seen = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        seen += 1;
        let text = std::fs::read_to_string(&path).unwrap();
        let s = Scenario::load(&path).expect("loads");
        let summary = summarize(&s, &simulate(&s, true).expect("runs"));
        let says_why = text.contains("never settles");
        assert!(
            summary.confinement_held,
            "{}: {}",
            path.display(),
            summary.verdict
        );
        assert_eq!(
            summary.settle_status == SettleStatus::Settled,
            !says_why,
            "{}: {} (a scenario that does not settle must say `never settles` and why in its header; one that does must not)",
            path.display(),
            summary.verdict
        );
    }
    assert!(seen >= 5, "{seen} scenario files");
}

#[test]
fn every_plot_is_written_as_svg_and_png() {
    let s = paper_with(|s| s.spec.duration_s = 200.0);
    let result = simulate(&s, true).expect("runs");
    let summary = summarize(&s, &result);
    let dir = std::env::temp_dir().join(format!("dcf-sim-plots-{}", std::process::id()));
    let files = dcf_sim::output::write_all(&dir, &s, &result.trace, &summary).expect("writes");
    for name in ["trajectories", "errors", "decay", "radius"] {
        let svg = std::fs::read_to_string(dir.join(format!("{name}.svg"))).expect("svg");
        assert!(
            svg.starts_with("<svg") && svg.contains("legend"),
            "{name}.svg"
        );
        let png = std::fs::read(dir.join(format!("{name}.png"))).expect("png");
        assert!(
            png.starts_with(b"\x89PNG\r\n\x1a\n") && png.len() > 10_000,
            "{name}.png"
        );
    }
    assert_eq!(files.len(), 2 + 8);
    // summary.json keeps its keys and has the new ones.
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    for key in [
        "settle_time_s",
        "final_errors_deg",
        "max_distance_m",
        "confinement_radius_m",
        "predicted_rate_per_s",
        "measured_rate_per_s",
        "max_distance_per_aircraft_m",
        "entered_disc_s",
        "settle_status",
        "settle_dwell_s",
        "band_entry_s",
        "started_in_band",
        "max_distance_time_s",
        "max_distance_aircraft",
        "confinement_margin_m",
        "confinement_held",
        "max_distance_after_settle",
        "max_distance_after_settle_m",
        "neighbor_timeouts_per_aircraft",
        "slow_mode",
        "fast_mode",
        "judged_mode",
        "judged_rate_ratio",
        "verdict",
    ] {
        assert!(json.get(key).is_some(), "summary.json lacks {key}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_start_inside_the_disc_heading_out_is_an_excursion_not_a_broken_confinement() {
    // star5 with seed 7: an aircraft starts inside the disc heading out and flies well beyond it
    // before it turns back and joins. The old metric, which measured it from its first sample
    // inside the disc, called the confinement broken.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/star5.toml");
    let mut s = Scenario::load(Path::new(path)).expect("loads");
    s.spec.seed = 7;
    s.spec.duration_s = 300.0;
    let result = simulate(&s, true).expect("runs");
    let summary = summarize(&s, &result);
    let disc = summary.confinement_radius_m;
    let e = summary.start_excursion.expect("an aircraft starts inside");
    assert!(e.distance_m > disc + 50.0, "{e:?} vs disc {disc}");
    assert_eq!(summary.start_excursion_m, Some(e.distance_m));
    let a = s.formation.index_of(e.aircraft).expect("known id");
    assert!(summary.started_inside_disc_per_aircraft[a]);
    let joined = summary.confinement_from_per_aircraft_s[a].expect("joins");
    assert!(e.time_s < joined, "{e:?}, joined at {joined}");
    // After joining, every aircraft stays well inside: held, with the excursion reported apart.
    assert!(summary.max_distance_m < disc, "{}", summary.verdict);
    assert!(summary.radius_commands_held && summary.confinement_held);
    assert!(
        summary.verdict.contains("confinement held") && summary.verdict.contains("start excursion"),
        "{}",
        summary.verdict
    );
    // The old measurement (from the first sample inside, past an inbound leg) does break the disc
    // for that aircraft: the new one is not blind, it starts later.
    let trace = &result.trace;
    let n = trace.aircraft;
    let dist = |i: usize| trace.east[i * n + a].hypot(trace.north[i * n + a]);
    let old = dcf_sim::analysis::confinement_start(trace.len(), disc, dist).expect("inside");
    let old_max = (old..trace.len()).map(dist).fold(0.0, f64::max);
    assert!(old_max > disc, "{old_max}");
}

#[test]
fn a_radius_command_beyond_r_plus_pi_k_n_breaks_the_confinement() {
    let s = paper_with(|s| s.spec.duration_s = 200.0);
    let mut result = simulate(&s, true).expect("runs");
    let held = summarize(&s, &result);
    assert!(held.radius_commands_held && held.confinement_held);
    for c in &held.radius_commands {
        let [lo, hi] = c.bounds_m;
        let [min, max] = c.range_m.expect("commands");
        assert!(lo <= min && max <= hi, "{c:?}");
    }
    // Aircraft 1 (one neighbour: r + pi k = 111.4 m) commanded 0.5 m more, once, while the aircraft
    // itself stays where it was: the distance alone would not see it.
    let n = result.trace.aircraft;
    let hi = held.radius_commands[0].bounds_m[1];
    result.trace.radius_command[100 * n] = hi + 0.5;
    let broken = summarize(&s, &result);
    assert!(!broken.radius_commands_held && !broken.confinement_held);
    assert!(broken.max_distance_m < broken.confinement_radius_m);
    assert!((broken.radius_commands[0].excess_m - 0.5).abs() < 1e-3);
    assert!(
        broken
            .verdict
            .contains("confinement BROKEN: aircraft 1 commanded radii"),
        "{}",
        broken.verdict
    );
}
