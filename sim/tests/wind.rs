//! Formations that hold in wind and over a late radio: the figures `dcf-sim wind`
//! prints, each asserted against its target (the spread in 5 m/s of wind settles wind-aware with
//! its largest error over the last 300 s at most 10 degrees, at most 15 on the on-board estimate; the
//! consensus no worse wind-aware; a 200 ms link with reordering, compensated and gated, within 2
//! degrees of no delay on board), the checks shown able to fail (the wind-ignored spread misses the
//! spread's target), and the `[wind]`, `[wind_aware]`, `[link] compensate_ms` and
//! `[gains] phase_gate_deg` keys.

mod common;

use std::sync::OnceLock;

use dcf_sim::analysis::SettleStatus;
use dcf_sim::figures::{self, Figure, Flight, Target};
use dcf_sim::scenario::{LateSpec, Scenario, StartSpec, WindAwareMode};
use dcf_sim::sim::simulate;

use common::{assert_refusals, path3, refusal};

fn flights() -> &'static [Flight] {
    static FLIGHTS: OnceLock<Vec<Flight>> = OnceLock::new();
    FLIGHTS.get_or_init(|| {
        let scenarios = figures::scenarios().expect("the built-in scenarios load");
        let flights = figures::fly(&scenarios, figures::DEFAULT_SEEDS).expect("they fly");
        println!(
            "{}\n{}",
            figures::table(&figures::figures(&flights)),
            figures::notes(&flights)
        );
        flights
    })
}

/// The file seed's flight of `name`.
fn flight(name: &str) -> &'static Flight {
    flights()
        .iter()
        .find(|f| f.scenario.name == name)
        .unwrap_or_else(|| panic!("no flight {name}"))
}

/// The figure whose label starts with `what` (after any indent).
fn figure(what: &str) -> Figure {
    let rows = figures::figures(flights());
    rows.iter()
        .find(|r| r.what.trim_start().starts_with(what))
        .cloned()
        .unwrap_or_else(|| panic!("no figure {what:?} in\n{}", figures::table(&rows)))
}

fn assert_met(what: &str) {
    let f = figure(what);
    assert!(f.target != Target::None, "{what}: no target");
    assert!(
        f.pass,
        "{what}: {} against {}\n{}",
        f.shown,
        f.target_text,
        figures::table(&figures::figures(flights()))
    );
}

#[test]
fn the_table_has_every_wind_and_latency_figure() {
    let rows = figures::figures(flights());
    // Settles, its error, with GPS error; the swing; on board; consensus; latency (3 rows).
    assert_eq!(rows.len(), 9, "{}", figures::table(&rows));
    for r in &rows {
        if r.target != Target::None && r.target != Target::Settles {
            assert!(r.value.is_some(), "{} not measured", r.what);
        }
    }
}

#[test]
fn the_spread_settles_in_wind_within_ten_degrees() {
    assert_met("spread 120/120 in 5 m/s wind");
    assert_met("largest error over the last 300 s");
}

#[test]
fn the_consensus_is_no_worse_wind_aware() {
    assert_met("consensus in 5 m/s wind");
}

#[test]
fn a_late_radio_costs_at_most_two_degrees_on_board() {
    assert_met("200 ms + reordering");
}

#[test]
fn the_onboard_estimate_holds_the_spread_within_fifteen_degrees() {
    assert_met("spread, on-board wind estimate");
}

#[test]
fn the_spread_target_fails_with_the_wind_ignored() {
    // The same flight on today's step swings far past the 10 degrees of the target, and does not
    // settle: the figure's check can fail.
    let off = &flight("wind_spread_off").summary;
    let swing = off.max_error_late_deg.expect("900 s flight");
    assert!(swing > 2.0 * figures::SPREAD_TARGET_DEG, "{swing}");
    assert_eq!(off.settle_status, SettleStatus::NotSettled);
    assert_eq!(off.wind_aware, "off");
    assert_eq!(flight("wind_spread_off").result.wind.wind_ticks, 0);
    // The wind-aware flight is flown on the wind-aware tick throughout, inside the disc grown by
    // 1 + bound: its circles move across the wind, and the aircraft go out to about r (1 + |w| / v).
    let aware = flight("wind_spread");
    assert_eq!(aware.result.wind.plain_ticks, 0);
    let grown = off.confinement_radius_m * (1.0 + aware.summary.wind_ratio_max);
    assert!((aware.summary.confinement_radius_m - grown).abs() < 1e-3);
    assert!(aware.summary.confinement_held, "{}", aware.summary.verdict);
    let offset = 80.0 * (1.0 + 5.0 / 13.0);
    assert!(
        aware.summary.max_distance_m > 0.95 * offset,
        "the moved circles reach {} m",
        aware.summary.max_distance_m
    );
}

#[test]
fn the_onboard_estimate_gets_ready_and_is_close() {
    let f = flight("wind_spread_onboard");
    let w = &f.result.wind;
    for (i, ready) in w.estimate_ready_s.iter().enumerate() {
        let ready = ready.unwrap_or_else(|| panic!("aircraft {i}: never ready"));
        assert!(ready < 300.0, "aircraft {i} ready at {ready} s");
    }
    assert!(w.plain_ticks > 0 && w.wind_ticks > w.plain_ticks, "{w:?}");
    let rms = w.estimate_error_rms_mps.expect("flown on the estimate");
    assert!(rms < 1.5, "wind error RMS {rms} m/s in 5 m/s");
}

#[test]
fn the_gate_keeps_late_phases_out_and_counts_them() {
    // The paper's flight with 10 % of the phases 2.5 s late (about 23 degrees behind), 200 s.
    let late = |gate_deg: f64| {
        let mut s = Scenario::paper();
        s.spec.duration_s = 200.0;
        s.spec.start = StartSpec::OnCircle {
            phases_deg: vec![110.0, 90.0, 70.0],
        };
        s.spec.faults.late = Some(LateSpec {
            probability: 0.1,
            delay_ms: 2500.0,
        });
        s.spec.gains.phase_gate_deg = gate_deg;
        s.validate().expect("valid");
        simulate(&s, false).expect("flies")
    };
    let (open, gated) = (late(0.0), late(10.0));
    assert_eq!(open.link.gated, 0);
    assert!(
        gated.link.gated > gated.faults.late / 2,
        "{} gated of {} late",
        gated.link.gated,
        gated.faults.late
    );
    assert_eq!(
        gated.link.delivered + gated.link.gated,
        open.link.delivered,
        "every message either delivered or gated"
    );
}

#[test]
fn in_calm_air_the_wind_aware_tick_flies_todays_step() {
    // Zero wind: `step_wind` is `step` exactly, so the flights are the same sample for sample.
    let calm = |mode: WindAwareMode| {
        let mut s = Scenario::paper();
        s.spec.duration_s = 120.0;
        s.spec.wind.speed_mps = 0.0;
        s.spec.wind_aware.mode = mode;
        s.validate().expect("valid");
        simulate(&s, true).expect("flies").trace
    };
    let (off, aware) = (calm(WindAwareMode::Off), calm(WindAwareMode::True));
    assert!(off.len() > 1000);
    assert_eq!(off.east, aware.east);
    assert_eq!(off.north, aware.north);
    assert_eq!(off.radius_command, aware.radius_command);
}

#[test]
fn gusts_and_turning_repeat_per_seed_and_change_the_flight() {
    let fly = |seed: u64, gust: f64, turn: f64| {
        let mut s = Scenario::paper();
        s.spec.duration_s = 60.0;
        s.spec.seed = seed;
        s.spec.wind.gust_std_mps = gust;
        s.spec.wind.turn_deg_per_min = turn;
        s.validate().expect("valid");
        simulate(&s, true).expect("flies").trace.east
    };
    let steady = fly(1, 0.0, 0.0);
    assert_eq!(fly(1, 1.0, 0.0), fly(1, 1.0, 0.0));
    assert_ne!(fly(1, 1.0, 0.0), steady);
    assert_ne!(fly(1, 1.0, 0.0), fly(2, 1.0, 0.0));
    assert_ne!(fly(1, 0.0, 30.0), steady);
}

fn error_of(extra: &str) -> String {
    refusal(&format!("{}{extra}\n", path3([1, 2, 3], [0, 0])))
}

#[test]
fn the_wind_and_latency_keys_parse_and_explain_their_errors() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/latency.toml");
    let s = Scenario::load(std::path::Path::new(path)).expect("loads");
    assert_eq!(s.spec.link.compensate_ms, 225);
    assert_eq!(s.spec.gains.phase_gate_deg, 5.0);
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/wind_spread_onboard.toml"
    );
    let s = Scenario::load(std::path::Path::new(path)).expect("loads");
    assert_eq!(s.spec.wind_aware.mode, WindAwareMode::Onboard);
    assert!((s.wind_ratio() - 0.4).abs() < 1e-12);
    // Defaults: nothing changes for a file without the new keys.
    let paper = Scenario::paper();
    assert_eq!(paper.spec.wind_aware.mode, WindAwareMode::Off);
    assert_eq!(paper.wind_ratio(), 0.0);
    assert_eq!(paper.spec.link.compensate_ms, 0);
    assert_eq!(paper.spec.gains.phase_gate_deg, 0.0);
    let cases: &[(&str, &[&str])] = &[
        (
            "[wind_aware]\nmode = \"maybe\"",
            &["unknown variant `maybe`", "off", "onboard"],
        ),
        (
            "[wind_aware]\nmode = \"true\"\nratio_max = 0.9",
            &["`wind_aware.ratio_max`", "from 0 to 0.8"],
        ),
        (
            "[ellipse]\nb_m = 40.0\n[wind_aware]\nmode = \"onboard\"",
            &["`wind_aware.mode`", "circles only"],
        ),
        (
            "[wind_aware]\nestimator_tau_s = 0",
            &["`wind_aware.estimator_tau_s`"],
        ),
        (
            "[wind]\ngust_std_mps = -1",
            &["`wind.gust_std_mps`", "at most 30%"],
        ),
        (
            "[wind]\ngust_time_constant_s = 0",
            &["`wind.gust_time_constant_s`"],
        ),
        (
            "[wind]\nturn_deg_per_min = 1000",
            &["`wind.turn_deg_per_min`"],
        ),
        ("[wind]\ngusts = 1", &["unknown field `gusts`"]),
        ("[link]\ncompensate_ms = -5", &["compensate_ms"]),
        (
            "[link]\ncompensate_ms = 1600",
            &["`link.compensate_ms`", "at most 1500 ms"],
        ),
        (
            "[gains]\nphase_gate_deg = 200",
            &["`gains.phase_gate_deg`", "0 = off"],
        ),
    ];
    assert_refusals(cases, error_of);
}

#[test]
fn the_summary_reports_the_late_and_on_board_errors_and_the_wind() {
    let f = flight("latency");
    let json: serde_json::Value = serde_json::to_value(&f.summary).expect("serialises");
    for key in [
        "max_error_late_deg",
        "rms_error_late_deg",
        "max_onboard_error_late_deg",
        "rms_onboard_error_late_deg",
        "wind_aware",
        "wind_ratio_max",
        "wind",
    ] {
        assert!(json.get(key).is_some(), "summary.json lacks {key}");
    }
    assert!(json["link"].get("gated").is_some());
    // The on-board RMS is a mean of squares: never above the largest.
    let s = &f.summary;
    assert!(s.rms_onboard_error_late_deg <= s.max_onboard_error_late_deg);
}
