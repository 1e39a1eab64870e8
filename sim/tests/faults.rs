//! Fault scenarios: the paper's flight under a radio blackout, a silent aircraft,
//! duplicated, reordered and late messages (gated), a 200 ms link with reordering (compensated), the
//! `u32` clock wrapping, an in-flight reconfiguration through `DCF_REG_TABLE`, a GPS glitch, a NaN
//! position, and a 5 m/s wind (steady, turning and gusting, on the on-board estimate) flown
//! wind-aware. For each: no aircraft leaves its disc
//! plus the tracking margin, no non-finite output, and the errors re-settle within +-10 degrees
//! within a stated time after the fault ends.
//!
//! The flights are the paper's scenario (wind, GPS noise, losses, latency, gains: the same physics)
//! shortened for debug builds: the aircraft start on the circle with 20 degrees of error on each
//! edge instead of 150 m to 400 m out, and the faults come sooner. `cargo test -p dcf-sim --test
//! faults -- --nocapture` prints the table; `dcf-sim faults` prints the full-length one.

mod common;

use std::sync::OnceLock;

use dcf_sim::analysis::SettleStatus;
use dcf_sim::faults::{
    Outcome, TRACKING_MARGIN_M, Timeline, cases, notes, run_all, run_case, table,
};
use dcf_sim::scenario::{Scenario, StartSpec};

use common::{assert_refusals, path3, refusal};

/// Settling allowed after a fault ends (or, for a fault that lasts the whole flight, from the
/// start) `[s]`.
const SETTLE_AFTER_FAULT_S: f64 = 60.0;
/// After a reconfiguration to new angles (20 degrees per edge) or back `[s]`.
const SETTLE_AFTER_RECONFIGURATION_S: f64 = 80.0;
/// A silent aircraft makes its edge one-way (only the silent end corrects it): slower `[s]`.
const SETTLE_WITH_A_SILENT_AIRCRAFT_S: f64 = 100.0;
/// Reordering (1.5 s of jitter) biases the errors by the mean delay and adds noise: they wander
/// close to the band edge (in the 500 s `dcf-sim faults` flight they touch it) `[s]`.
const SETTLE_WITH_REORDERING_S: f64 = 120.0;
/// The on-board wind estimate is ready only after most of a lap; until then the
/// aircraft fly the plain tick in 5 m/s of wind `[s]`.
const SETTLE_ON_AN_ONBOARD_ESTIMATE_S: f64 = 120.0;

/// Each reconfiguration window lasts long enough to settle (up to
/// [`SETTLE_AFTER_RECONFIGURATION_S`]) and then hold the settling dwell (60 s), as `dcf-sim run`
/// judges a flight.
fn timeline() -> Timeline {
    Timeline {
        duration_s: 300.0,
        wrap_s: 60.0,
        blackout_s: [60.0, 90.0],
        reconfigure_s: [40.0, 170.0],
        reconfigure_gap_s: 5.0,
        reconfigure_angle_ddeg: 200,
        glitch_s: 100.0,
    }
}

fn outcomes() -> &'static [Outcome] {
    static OUTCOMES: OnceLock<Vec<Outcome>> = OnceLock::new();
    OUTCOMES.get_or_init(|| {
        let mut base = Scenario::paper();
        base.spec.start = StartSpec::OnCircle {
            phases_deg: vec![110.0, 90.0, 70.0],
        };
        let outcomes = run_all(&cases(&base, &timeline())).expect("the fault scenarios run");
        println!(
            "{}\n{}",
            table(&outcomes),
            notes(&outcomes, "starting on the circle, 20 deg per edge")
        );
        outcomes
    })
}

fn outcome(name: &str) -> &'static Outcome {
    outcomes()
        .iter()
        .find(|o| o.case.name == name)
        .unwrap_or_else(|| panic!("no fault case {name}"))
}

#[test]
fn every_fault_keeps_confinement_finite_outputs_and_re_settles() {
    let outcomes = outcomes();
    assert_eq!(outcomes.len(), 15);
    for o in outcomes {
        let name = &o.case.name;
        assert!(
            o.confined(),
            "{name}: aircraft {} at {:.1} m, beyond its disc {:.1} m + {TRACKING_MARGIN_M} m",
            o.case.scenario.formation.ids[o.worst_aircraft],
            o.worst_distance_m,
            o.worst_disc_m
        );
        assert_eq!(o.result.nonfinite_outputs, 0, "{name}: non-finite outputs");
        let limit = match name.as_str() {
            "reconfigure" => SETTLE_AFTER_RECONFIGURATION_S,
            "reordering" => SETTLE_WITH_REORDERING_S,
            "silent" => SETTLE_WITH_A_SILENT_AIRCRAFT_S,
            "wind-onboard" => SETTLE_ON_AN_ONBOARD_ESTIMATE_S,
            _ => SETTLE_AFTER_FAULT_S,
        };
        assert!(o.settled(), "{name}: {:?}", o.settling);
        for (judge, settle) in o.case.judges.iter().zip(&o.settle_after_s) {
            let settle = settle.unwrap_or_else(|| {
                panic!(
                    "{name} {}: not settled by {:.0} s (out of the band, or in it for less than the dwell)",
                    judge.label, judge.to_s
                )
            });
            assert!(
                settle <= limit,
                "{name} {}: settled {settle:.1} s after {:.1} s, limit {limit} s",
                judge.label,
                judge.from_s
            );
        }
        assert!(
            o.summary.final_errors_deg.iter().all(|e| e.abs() <= 10.0),
            "{name}: final errors {:?}",
            o.summary.final_errors_deg
        );
    }
}

#[test]
fn each_fault_really_happened() {
    let none = outcome("none");
    assert_eq!(none.result.step_errors, 0);
    assert_eq!(none.result.faults, Default::default());

    let blackout = outcome("blackout");
    assert!(blackout.result.link.blacked_out > 0);

    let silent = outcome("silent");
    // Aircraft 3 has one neighbour: a third of the path's four message streams is gone.
    assert_eq!(4 * silent.result.link.sent, 3 * none.result.link.sent);

    // Half of the delivered messages, less those whose copy falls in no blackout (none here).
    let duplicated = outcome("duplicates").result.faults.duplicated;
    assert!(3 * duplicated > none.result.link.delivered, "{duplicated}");
    assert!(outcome("late").result.faults.late > 100);
    // A late phase looks fresh: the on-board error jumps by about 2.5 s x v / r = 23 degrees.
    assert!(outcome("late").max_onboard_deviation_deg > 15.0);

    // The gate keeps most late phases out (a 2.5 s old phase is about 23 degrees behind).
    let late = outcome("late");
    assert!(
        late.result.link.gated > late.result.faults.late / 2,
        "{} gated of {} late",
        late.result.link.gated,
        late.result.faults.late
    );
    // The wind rows fly the wind-aware tick and are judged in the discs grown by 1 + bound (the
    // wind tick moves each circle across the wind by up to bound x its radius).
    let onboard = &outcome("wind-onboard").result.wind;
    assert!(
        onboard.estimate_ready_s.iter().all(Option::is_some),
        "{onboard:?}"
    );
    for name in ["wind", "wind-gusting", "wind-onboard"] {
        let o = outcome(name);
        if name != "wind-onboard" {
            assert_eq!(o.result.wind.plain_ticks, 0, "{name}");
        }
        assert!(o.result.wind.wind_ticks > 0, "{name}");
        let grown: Vec<f64> = none
            .summary
            .confinement_per_aircraft_m
            .iter()
            .map(|d| d * (1.0 + o.summary.wind_ratio_max))
            .collect();
        for (a, b) in o.summary.confinement_per_aircraft_m.iter().zip(&grown) {
            assert!((a - b).abs() < 1e-3, "{name}: {a} vs {b}");
        }
    }

    let reconfigure = outcome("reconfigure");
    // Twice: three clears and the four registrations of the path's two edges.
    assert_eq!(reconfigure.result.faults.reg_table_sent, 14);
    assert_eq!(reconfigure.result.faults.reg_table_refused, 0);

    assert_eq!(outcome("gps-glitch-1").result.faults.glitch_ticks, 1);
    let glitch10 = outcome("gps-glitch-10");
    assert_eq!(glitch10.result.faults.glitch_ticks, 10);
    assert!(glitch10.result.faults.glitched_broadcasts >= 1);

    let nan = outcome("nan-position");
    assert_eq!(nan.result.faults.nan_ticks, 5);
    assert_eq!(
        nan.result.step_errors, 5,
        "the library refuses every NaN tick"
    );
}

#[test]
fn the_clock_wrapping_changes_nothing() {
    let none = &outcome("none").result.trace;
    let wrapped = &outcome("clock-wrap").result.trace;
    assert!(none.len() > 1000);
    assert_eq!(none.east, wrapped.east);
    assert_eq!(none.north, wrapped.north);
    assert_eq!(none.radius_command, wrapped.radius_command);
    assert_eq!(
        format!("{:?}", none.onboard_error_deg),
        format!("{:?}", wrapped.onboard_error_deg)
    );
}

#[test]
fn a_refused_tick_keeps_the_previous_command() {
    // Aircraft 1's NaN ticks: the same flight as without the fault up to them, and the roll
    // carries on (no snap to wings level) through them.
    let none = &outcome("none").result.trace;
    let nan = &outcome("nan-position").result.trace;
    let t = timeline().glitch_s;
    let n = none.aircraft;
    let before = nan.t.iter().position(|s| *s >= t).expect("samples");
    assert_eq!(none.east[..before * n], nan.east[..before * n]);
    // Wings level for those 5 ticks would lose a third of the 0.2 rad bank by 0.2 s (0.5 s lag).
    for i in before + 1..=before + 3 {
        let (a, b) = (none.roll[i * n], nan.roll[i * n]);
        assert!((a - b).abs() < 0.02, "roll {b} vs {a} at {}", nan.t[i]);
    }
}

fn error_of(faults: &str) -> String {
    refusal(&format!("{}[faults]\n{faults}\n", path3([1, 2, 3], [0, 0])))
}

#[test]
fn the_faults_section_parses_and_explains_its_errors() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/paper_faults.toml");
    let s = Scenario::load(std::path::Path::new(path)).expect("the example loads");
    let f = &s.spec.faults;
    assert_eq!(f.silent_ids, vec![3]);
    assert_eq!(f.clock_start_ms, 4_294_867_296);
    assert_eq!(f.reconfigure.len(), 2);
    // 30 degrees per edge, written in tenths of a degree as the ground script sends it.
    assert_eq!(f.reconfigure[0].desired_angles_ddeg, Some(vec![300, 300]));
    assert_eq!(f.reconfigure[1].desired_angles_ddeg, None);
    assert_eq!(Scenario::paper().spec.faults, Default::default());
    let cases: &[(&str, &[&str])] = &[
        ("silent = [3]", &["unknown field `silent`", "silent_ids"]),
        (
            "silent_ids = [7]",
            &["`faults.silent_ids[0]`", "[1, 2, 3]", "7"],
        ),
        ("duplicate = 2", &["`faults.duplicate`", "from 0 to 1"]),
        (
            "late = { probability = 0.1 }",
            &["missing field `delay_ms`"],
        ),
        (
            "late = { probability = 0.1, delay_ms = 2500, when = 3 }",
            &["unknown field `when`"],
        ),
        ("clock_start_ms = -1", &["clock_start_ms", "u32"]),
        (
            "reconfigure = [{ t_s = 50, desired_angles_ddeg = [300] }]",
            &[
                "`faults.reconfigure[0].desired_angles_ddeg`",
                "one angle per edge (2), found 1",
            ],
        ),
        (
            "reconfigure = [{ t_s = 50, desired_angles_deg = [30, 30] }]",
            &[
                "`faults.reconfigure[0].desired_angles_deg`",
                "tenths of a degree",
                "desired_angles_ddeg",
            ],
        ),
        (
            "reconfigure = [{ t_s = 50, gap_s = 20 }, { t_s = 60 }]",
            &["`faults.reconfigure[1].t_s`", "time order", "70"],
        ),
        (
            "reconfigure = [{ t_s = 50, desired_angles_ddeg = [300, 2000] }]",
            &[
                "`faults.reconfigure[0].desired_angles_ddeg[1]`",
                "-1800 to 1800",
            ],
        ),
        (
            "gps_glitches = [{ id = 2, t_s = 900, offset_m = [100, 0] }]",
            &["`faults.gps_glitches[0].t_s`", "within duration_s"],
        ),
        (
            "gps_glitches = [{ id = 2, t_s = 9, offset_m = [100, 0], ticks = 0 }]",
            &["`faults.gps_glitches[0].ticks`", "at least 1"],
        ),
        (
            "nan_positions = [{ id = 9, t_s = 9 }]",
            &["`faults.nan_positions[0].id`", "found 9"],
        ),
    ];
    assert_refusals(cases, error_of);
}

#[test]
fn a_fault_is_judged_as_a_run_is_judged() {
    // A fault that lasts the whole flight carries the run's own verdict.
    for o in outcomes().iter().filter(|o| o.case.whole_flight) {
        assert_eq!(
            o.settling[0].status, o.summary.settle_status,
            "{}",
            o.case.name
        );
        assert_eq!(o.settling[0].settle_time_s, o.summary.settle_time_s);
    }
    // A window too short for the dwell after the errors come back is not settled: the
    // reconfiguration of a 240 s flight, back in the band less than 60 s before each window ends.
    let short = Timeline {
        duration_s: 240.0,
        reconfigure_s: [70.0, 160.0],
        ..timeline()
    };
    let mut base = Scenario::paper();
    base.spec.start = StartSpec::OnCircle {
        phases_deg: vec![110.0, 90.0, 70.0],
    };
    let case = cases(&base, &short)
        .into_iter()
        .find(|c| c.name == "reconfigure")
        .expect("the reconfiguration");
    let o = run_case(&case).expect("runs");
    assert!(!o.settled(), "{:?}", o.settling);
    for (s, after) in o.settling.iter().zip(&o.settle_after_s) {
        assert_eq!(s.status, SettleStatus::NotSettled);
        assert!(s.band_entry_s.is_some() && after.is_none(), "{s:?}");
    }
    assert!(table(std::slice::from_ref(&o)).contains("NOT settled: in the band from"));
}
