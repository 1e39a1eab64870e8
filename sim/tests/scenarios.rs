//! End-to-end checks of the simulator against the paper: settling, convergence rate, confinement,
//! cycles and the error messages of bad scenario files.

mod common;

use dcf_sim::analysis::{Mode, SettleStatus, summarize};
use dcf_sim::graph::Formation;
use dcf_sim::scenario::{Scenario, StartSpec};
use dcf_sim::shape::Track;
use dcf_sim::sim::simulate;

use common::{assert_refusals, path3, refusal};

/// Extra distance allowed beyond an aircraft's confinement disc: the tracker converges to its
/// commanded circle asymptotically (overshoot on a step of the radius command) and the GPS error
/// (3 m RMS) moves the circle it flies.
const TRACKING_MARGIN_M: f64 = 10.0;

#[test]
fn the_paper_scenario_settles_within_ten_degrees() {
    let scenario = Scenario::paper();
    let result = simulate(&scenario, true).expect("runs");
    let summary = summarize(&scenario, &result);
    let settle = summary.settle_time_s.expect("settles");
    assert_eq!(summary.settle_status, SettleStatus::Settled);
    assert!(settle < 300.0, "settle time {settle}");
    assert!(
        summary.final_errors_deg.iter().all(|e| e.abs() <= 10.0),
        "{:?}",
        summary.final_errors_deg
    );
    // Confinement, measured from each aircraft's entry into the disc past its inbound leg: well
    // inside the disc (not pinned to its radius), and reached after the aircraft came in.
    assert!(summary.confinement_held);
    assert!(
        summary.max_distance_m < summary.confinement_radius_m - 20.0,
        "max {} vs disc {}",
        summary.max_distance_m,
        summary.confinement_radius_m
    );
    let t_max = summary.max_distance_time_s.expect("measured");
    assert!(summary.max_distance_aircraft.is_some());
    assert!(t_max > summary.entered_disc_s.expect("entered"));
    let after = summary.max_distance_after_settle.expect("settled");
    assert!(after.time_s >= settle && after.distance_m <= summary.max_distance_m);
    assert!(
        summary
            .verdict
            .starts_with("verdict: settled within +-10 deg at")
    );
    assert!(
        summary.verdict.contains("confinement held"),
        "{}",
        summary.verdict
    );
    assert_eq!(result.step_errors, 0);
    assert!(result.link.lost > 0 && result.link.delivered > 0);
    let measured = summary.measured_rate_per_s.expect("a rate fit");
    let predicted = summary.predicted_rate_per_s;
    assert!(
        (measured / predicted - 1.0).abs() < 0.5,
        "{measured} vs {predicted}"
    );
    // The random start excites the slowest mode enough to measure it: the run is judged on it.
    assert_eq!(summary.judged_mode, Some(Mode::Slow), "{}", summary.verdict);
    let ratio = summary.judged_rate_ratio.expect("a judged ratio");
    assert!((ratio - 1.0).abs() < 0.5, "{}", summary.verdict);
}

/// A clean scenario (no wind, noise, loss or latency) for `formation` on a circle of 60 m, with `k` at 80 % of
/// the confinement limit and a pure slowest-mode initial error of at most 6 degrees: the error norm's
/// measured and predicted rate, a label, and the run's judged mode and ratio.
fn rate_case(formation: Formation) -> (f64, f64, String, Option<Mode>, Option<f64>) {
    let mut s = Scenario::paper();
    let r = 60.0;
    let analysis = formation.analyse(&Track::circles([0.0, 0.0]), r, 1.0, 13.0);
    let n_max = analysis.max_neighbors as f64;
    let k = 0.8 * (r - 1.0) / (core::f64::consts::PI * n_max);
    let mode = formation.slowest_mode();
    let lambda = formation
        .analyse(&Track::circles([0.0, 0.0]), r, k, 13.0)
        .lambda_min;
    let peak = mode.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let amplitude_deg = 6.0;
    // theta = c B v gives edge errors B^T theta = c lambda v (desired angles 0).
    let c = amplitude_deg / (lambda * peak);
    let phases: Vec<f64> = (0..formation.ids.len())
        .map(|i| {
            90.0 + c
                * (0..mode.len())
                    .map(|e| formation.b[(i, e)] * mode[e])
                    .sum::<f64>()
        })
        .collect();
    let norm0 = amplitude_deg / peak;
    let spec = &mut s.spec;
    spec.name = Some(format!("rate-{}", formation.ids.len()));
    spec.aircraft.ids = Some(formation.ids.clone());
    spec.circle.radius_m = r;
    spec.gains.k = k;
    spec.gains.max_neighbors = 8;
    spec.start = StartSpec::OnCircle { phases_deg: phases };
    spec.wind.speed_mps = 0.0;
    spec.gps.noise_m = 0.0;
    spec.gps.velocity_noise_mps = 0.0;
    spec.link.loss = 0.0;
    spec.link.jitter_ms = 0.0;
    // An ideal link: the library ages a phase from its reception, so a latency L biases every
    // error by L v / r (see sim/scenarios/README.md); that bias would floor the decay.
    spec.link.latency_ms = 0.0;
    spec.analysis.fit_upper_deg = 0.8 * norm0;
    spec.analysis.fit_lower_deg = 0.15 * norm0;
    let predicted = formation
        .analyse(&Track::circles([0.0, 0.0]), r, k, 13.0)
        .predicted_rate_per_s;
    spec.duration_s = (1.3 * (0.8f64 / 0.15).ln() / predicted + 20.0).min(2000.0);
    let label = format!(
        "{} aircraft, edges {:?}",
        formation.ids.len(),
        formation
            .edges()
            .iter()
            .map(|e| (e.tail, e.head))
            .collect::<Vec<_>>()
    );
    s.formation = formation;
    s.validate().expect("valid scenario");
    let result = simulate(&s, true).expect("runs");
    let summary = summarize(&s, &result);
    let measured = summary
        .measured_rate_per_s
        .unwrap_or_else(|| panic!("{label}: no rate fit"));
    (
        measured,
        predicted,
        label,
        summary.judged_mode,
        summary.judged_rate_ratio,
    )
}

fn assert_rate_within_20_percent(formation: Formation) {
    let (measured, predicted, label, judged, judged_ratio) = rate_case(formation);
    let ratio = measured / predicted;
    eprintln!(
        "{label}: measured {measured:.5} predicted {predicted:.5} ratio {ratio:.3}, judged {judged:?} {judged_ratio:?}"
    );
    assert!(
        (ratio - 1.0).abs() < 0.2,
        "{label}: measured {measured:.5} vs predicted {predicted:.5} 1/s (ratio {ratio:.3})"
    );
    // A pure slowest-mode start: its projection is the whole error, judged on the slowest mode.
    assert_eq!(judged, Some(Mode::Slow), "{label}");
    let q = judged_ratio.expect("a judged ratio");
    assert!((q - 1.0).abs() < 0.2, "{label}: slowest mode ratio {q:.3}");
}

fn ids(n: u8) -> Vec<u8> {
    (1..=n).collect()
}

#[test]
fn path_rates_match_the_prediction() {
    for n in [3, 5, 8] {
        assert_rate_within_20_percent(Formation::path(&ids(n), 0).unwrap());
    }
}

#[test]
fn star_rates_match_the_prediction() {
    for n in [8, 6, 4] {
        assert_rate_within_20_percent(Formation::star(&ids(n), 0).unwrap());
    }
}

#[test]
fn tree_rates_match_the_prediction() {
    let tree6 =
        Formation::from_edges(&ids(6), &[(0, 1), (0, 2), (1, 3), (1, 4), (2, 5)], 0).unwrap();
    assert_rate_within_20_percent(tree6);
    let tree8 = Formation::from_edges(
        &ids(8),
        &[(0, 1), (1, 2), (1, 3), (3, 4), (0, 5), (5, 6), (5, 7)],
        0,
    )
    .unwrap();
    assert_rate_within_20_percent(tree8);
}

#[test]
fn the_rate_check_can_fail() {
    // The same clean run judged against a prediction for twice the gain must miss by far.
    let (measured, predicted, ..) = rate_case(Formation::path(&ids(3), 0).unwrap());
    assert!((measured / (2.0 * predicted) - 1.0).abs() > 0.2);
}

fn blackout_case(timeout_ms: u32) {
    let mut s = Scenario::paper();
    s.spec.link.blackouts_s = vec![[30.0, 130.0]];
    s.spec.gains.timeout_ms = timeout_ms;
    s.spec.duration_s = 200.0;
    let result = simulate(&s, true).expect("runs");
    let summary = summarize(&s, &result);
    assert!(result.link.blacked_out > 0);
    let trace = &result.trace;
    let n = trace.aircraft;
    let c = s.spec.circle.center_m;
    let r = s.spec.circle.radius_m;
    let mut checked = 0;
    for a in 0..n {
        let disc = summary.confinement_per_aircraft_m[a];
        let margin =
            core::f64::consts::PI * s.spec.gains.k * summary.formation.neighbor_counts[a] as f64;
        let dist = |i: usize| (trace.east[i * n + a] - c[0]).hypot(trace.north[i * n + a] - c[1]);
        let entry = (0..trace.len())
            .find(|&i| dist(i) <= disc)
            .expect("enters its disc");
        for i in entry..trace.len() {
            let cmd = trace.radius_command[i * n + a];
            assert!(
                cmd >= r - margin - 1e-3 && cmd <= r + margin + 1e-3,
                "command {cmd}"
            );
            if (30.0..130.0).contains(&trace.t[i]) {
                let d = dist(i);
                assert!(
                    d <= disc + TRACKING_MARGIN_M,
                    "aircraft {} at {:.1} m > {disc:.1} + {TRACKING_MARGIN_M} m at t = {}",
                    s.formation.ids[a],
                    d,
                    trace.t[i]
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 1000, "checked {checked} samples in the blackout");
}

#[test]
fn during_a_blackout_every_aircraft_stays_in_its_disc() {
    blackout_case(1500);
}

#[test]
fn during_a_blackout_stale_phases_keep_everyone_in_the_disc_too() {
    // With a timeout longer than the blackout the aircraft keep flying on their last (predicted)
    // phases: the radius commands stay bounded by r +- pi k N all the same.
    blackout_case(600_000);
}

#[test]
fn a_formation_with_a_cycle_is_reported() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/triangle_cycle.json"
    ))
    .unwrap();
    let file = Formation::from_upstream_json(&text).unwrap();
    let analysis = file
        .formation
        .analyse(&Track::circles([0.0, 0.0]), 80.0, 5.0, 13.0);
    assert_eq!(analysis.cycles, 1);
    assert_eq!(analysis.lambda_min, 0.0);
    assert!(!analysis.passes());
    assert!(
        analysis
            .report(80.0, 5.0, 13.0)
            .contains("1 independent cycle")
    );
    let tree =
        Formation::path(&ids(4), 0)
            .unwrap()
            .analyse(&Track::circles([0.0, 0.0]), 80.0, 5.0, 13.0);
    assert_eq!(tree.cycles, 0);
    assert!(tree.passes());
}

#[test]
fn the_check_command_fails_on_a_cycle_and_passes_the_paper() {
    let exe = env!("CARGO_BIN_EXE_dcf-sim");
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/");
    let out = std::process::Command::new(exe)
        .args(["check", &format!("{dir}triangle_cycle.json")])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{text}");
    assert!(text.contains("cycle") && text.contains("FAIL"), "{text}");
    let out = std::process::Command::new(exe)
        .args([
            "check",
            &format!("{dir}paper_formation.json"),
            "--altitude-separation-m",
            "0,2,5",
        ])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{text}");
    assert!(text.contains("0.02031"), "{text}");
    // On ellipses the prediction uses the perimeter per radian of phase (160 m x 80 m: 123.36 m).
    let out = std::process::Command::new(exe)
        .args(["check", &format!("{dir}ellipse_spread.toml")])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{text}");
    assert!(
        text.contains("L = 123.36 m") && text.contains("0.00659 1/s") && text.contains("= 48.6 m"),
        "{text}"
    );
}

#[test]
fn scenarios_can_use_the_ground_script_json() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/star5.toml");
    let s = Scenario::load(std::path::Path::new(path)).expect("loads");
    assert_eq!(s.ids(), &[10, 11, 12, 13, 14]);
    assert_eq!(s.formation.neighbor_counts(), vec![4, 1, 1, 1, 1]);
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/paper.toml"))
            .unwrap();
    let json = Formation::from_upstream_json(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/scenarios/paper_formation.json"
        ))
        .unwrap(),
    )
    .unwrap();
    assert_eq!(
        Scenario::from_toml_str(&text, "paper.toml", None)
            .unwrap()
            .formation,
        json.formation
    );
}

#[test]
fn a_minimal_file_is_accepted() {
    let s = Scenario::from_toml_str(&path3([1, 2, 3], [0, 0]), "good.toml", None).expect("valid");
    assert_eq!(s.spec.circle.radius_m, 80.0);
}

#[test]
fn bad_scenario_files_give_clear_errors() {
    let good = path3([1, 2, 3], [0, 0]);
    let cases: &[(&str, &[&str])] = &[
        (
            "[aircraft]\nids = [1, 2]\n",
            &["bad.toml", "missing field `formation`"],
        ),
        (
            &format!("{good}[circle]\nradius_m = \"eighty\"\n"),
            &[
                "radius_m",
                "invalid type: string \"eighty\"",
                "expected f64",
                // The seventh line of the file: `radius_m = "eighty"`.
                "line 7",
            ],
        ),
        (
            &format!("{good}[circle]\nradus_m = 80\n"),
            &["unknown field `radus_m`", "radius_m"],
        ),
        (
            &format!("{good}[start]\nmode = \"teleport\"\n"),
            &["unknown variant `teleport`", "random", "on_circle"],
        ),
        (
            &format!("{good}[gains]\nk = 20.0\n"),
            &["`gains.k`", "expected k below"],
        ),
        (
            &format!("{good}[link]\nloss = 1.5\n"),
            &["`link.loss`", "from 0 to 1", "1.5"],
        ),
        (
            &format!("{good}[link]\nblackouts_s = [[50.0, 10.0]]\n"),
            &["`link.blackouts_s[0]`", "start < end"],
        ),
        (
            &format!("{good}[start]\nmode = \"on_circle\"\nphases_deg = [0, 1]\n"),
            &["`start.phases_deg`", "one entry per aircraft (3), found 2"],
        ),
        (
            "[aircraft]\nids = [1, 2, 3]\n[formation]\ntopology = [[1, 0], [1, 1], [0, -1]]\ndesired_angles_ddeg = [0, 0]\n",
            &["`formation.topology`", "edge (column) 1", "exactly one +1"],
        ),
        (
            "[aircraft]\nids = [1, 2, 3]\n[formation]\ntopology = [[1, 0], [-1, 1], [0, -1]]\n",
            &[
                "`formation.desired_angles_ddeg`",
                "one desired angle per edge",
                "tenths of a degree",
            ],
        ),
        (
            "[aircraft]\nids = [1, 2, 3]\n[formation]\ntopology = [[1, 0], [-1, 1], [0, -1]]\ndesired_angles_deg = [0, 0]\n",
            &[
                "`formation.desired_angles_deg`",
                "tenths of a degree",
                "`formation.desired_angles_ddeg`",
            ],
        ),
        (
            "[aircraft]\nids = [1, 2, 3]\n[formation]\ntopology = [[1, 0], [-1, 1], [0, -1]]\ndesired_angles_ddeg = [0, 2000]\n",
            &["`formation.desired_angles_ddeg`", "-1800 to 1800"],
        ),
        (
            &format!("{good}[analysis]\nsettle_dwell_s = 700\n"),
            &["`analysis.settle_dwell_s`", "at most duration_s"],
        ),
        (
            "[formation]\nfile = \"nope.json\"\n",
            &["`formation.file`", "cannot read", "nope.json"],
        ),
        (
            "[aircraft]\nids = [1, 2, 4]\n[formation]\nfile = \"paper_formation.json\"\n",
            &["`aircraft.ids`", "same aircraft"],
        ),
        (
            "[formation]\nfile = \"star5_formation.json\"\n[gains]\nmax_neighbors = 2\n",
            &["aircraft 10 has 4 neighbours", "`gains.max_neighbors`"],
        ),
    ];
    assert_refusals(cases, refusal);
}

/// The ellipse scenarios fly through the same curve abstraction as the circle: the phase is the
/// share of the perimeter, so 120-degree desired angles spread three aircraft evenly along it.
#[test]
fn the_ellipse_formations_settle_and_stay_confined() {
    for (file, desired_deg) in [
        ("ellipse_consensus.toml", 0.0),
        ("ellipse_spread.toml", 120.0),
    ] {
        let path = format!("{}/scenarios/{file}", env!("CARGO_MANIFEST_DIR"));
        let scenario = Scenario::load(std::path::Path::new(&path)).expect("loads");
        let track = scenario.track();
        assert!(
            track
                .describe_m(160.0)
                .starts_with("target ellipse 160 m x 80 m"),
            "{file}: {}",
            track.describe_m(160.0)
        );
        // The disc is the largest member's semi-axis: a + pi k N.
        let disc = summarize(&scenario, &simulate(&scenario, false).expect("runs"));
        assert!(
            (disc.confinement_radius_m - (160.0 + 20.0 * core::f64::consts::PI)).abs() < 1e-3,
            "{file}: disc {}",
            disc.confinement_radius_m
        );
        let result = simulate(&scenario, true).expect("runs");
        let summary = summarize(&scenario, &result);
        assert_eq!(summary.settle_status, SettleStatus::Settled, "{file}");
        assert!(summary.confinement_held, "{file}: left the disc");
        assert!(
            summary.final_errors_deg.iter().all(|e| e.abs() <= 10.0),
            "{file}: {:?}",
            summary.final_errors_deg
        );
        // The decay, judged mode by mode: on the slowest mode when it is excited enough to
        // measure, else on the fastest; each against its own k v lambda / (a L).
        let slow = &summary.slow_mode;
        let fast = summary.fast_mode.as_ref().expect("two eigenvalues");
        assert!(
            (fast.lambda / slow.lambda - 3.0).abs() < 1e-9,
            "{file}: path of 3"
        );
        let judged = summary.judged_mode.expect("a mode measured");
        let ratio = summary.judged_rate_ratio.expect("a judged ratio");
        eprintln!("{file}: {}", summary.verdict);
        assert!(
            (0.7..=1.3).contains(&ratio),
            "{file}: judged on the {} mode, ratio {ratio:.3}: {}",
            judged.as_str(),
            summary.verdict
        );
        if slow.excited {
            assert_eq!(judged, Mode::Slow, "{file}");
        } else {
            // Not excited: reported as such, with no number.
            assert_eq!(judged, Mode::Fast, "{file}");
            assert!(slow.measured_rate_per_s.is_none() && slow.rate_ratio.is_none());
            assert!(summary.verdict.contains("not excited enough"), "{file}");
        }
        // The same flight judged against a law of half the gain misses by far: the ratio can fail.
        let mut half_gain = scenario.clone();
        half_gain.spec.gains.k *= 0.5;
        let wrong = summarize(&half_gain, &result);
        let wrong_ratio = wrong.judged_rate_ratio.expect("a judged ratio");
        assert!(
            !(0.7..=1.3).contains(&wrong_ratio),
            "{file}: ratio {wrong_ratio:.3} against half the gain"
        );
        // The spread formation's steady state with exact positions: the largest error over the
        // last 300 s within 3 degrees.
        if desired_deg != 0.0 {
            let late = summary.max_error_late_deg.expect("a 900 s run");
            assert!(late <= 3.0, "{file}: largest late error {late:.2} deg");
        }
        // The true phases (the library's, of the true positions) end desired_deg apart.
        let n = result.trace.aircraft;
        let last = result.trace.len() - 1;
        let phase = |a: usize| {
            track.phase_rad(
                result.trace.east[last * n + a],
                result.trace.north[last * n + a],
            )
        };
        let gap = dcf_sim::sim::wrap_pi(phase(0) - phase(1))
            .to_degrees()
            .abs();
        assert!(
            (gap - desired_deg).abs() <= 10.0,
            "{file}: aircraft 1 and 2 are {gap:.1} deg of perimeter apart"
        );
    }
}
