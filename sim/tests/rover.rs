//! Rovers (`[vehicle] kind = "rover"`): Paparazzi's NPS steering rover under its steering guidance,
//! flying the formation through the same library call as the aircraft. Each test checks what a
//! wrong sign, a missing bound or a broken metric would get wrong.

mod common;

use dcf_sim::analysis::{SettleStatus, summarize};
use dcf_sim::scenario::{Direction, Scenario, StartSpec, VehicleKind};
use dcf_sim::sim::{RunResult, Sim, simulate, wrap_pi};

use common::{assert_refusals, edited, example, path3, refusal};

fn rover3() -> Scenario {
    example("rover3.toml")
}

fn rover3_with(edit: impl FnOnce(&mut Scenario)) -> Scenario {
    edited(rover3(), edit)
}

/// Three rovers on the path 31-32-33, 60 degrees per edge, on a circle of 8 m with k = 0.5.
fn rovers() -> String {
    format!(
        "[vehicle]\nkind = \"rover\"\n{}[circle]\nradius_m = 8.0\n[gains]\nk = 0.5\n",
        path3([31, 32, 33], [600, 600])
    )
}

#[test]
fn given_rovers_on_their_circle_at_their_angles_when_driving_then_they_stay_on_it() {
    for direction in [Direction::Clockwise, Direction::CounterClockwise] {
        // Given: on the 8 m circle, 60 degrees apart in the direction of travel (errors 0), a
        // perfect link, no blackout.
        let s_sign = f64::from(direction.sign());
        let s = rover3_with(|s| {
            s.spec.circle.direction = direction;
            s.spec.start = StartSpec::OnCircle {
                phases_deg: vec![s_sign * 120.0, s_sign * 60.0, 0.0],
            };
            s.spec.link.loss = 0.0;
            s.spec.link.latency_ms = 0.0;
            s.spec.link.jitter_ms = 0.0;
            s.spec.link.blackouts_s.clear();
            s.spec.duration_s = 120.0;
            s.spec.analysis.settle_dwell_s = 60.0;
        });
        // When: two minutes, more than three laps at 1.5 m/s.
        let result = simulate(&s, true).expect("runs");
        // Then: every sample within 2 cm of the circle, the phase running the commanded way, the
        // errors still 0, and the wheels at the circle's steady angle atan(L / r), turning the
        // commanded way (positive clockwise).
        let trace = &result.trace;
        let n = trace.aircraft;
        let c = s.spec.circle.center_m;
        for i in 0..trace.len() {
            for a in 0..n {
                let d = (trace.east[i * n + a] - c[0]).hypot(trace.north[i * n + a] - c[1]);
                assert!(
                    (d - 8.0).abs() < 0.02,
                    "{direction:?}: rover {a} at {d} m at {} s",
                    trace.t[i]
                );
            }
            for e in trace.errors(i) {
                assert!(
                    e.abs() < 0.5,
                    "{direction:?}: error {e} at {} s",
                    trace.t[i]
                );
            }
        }
        let steady = s_sign * (0.25f64 / 8.0).atan();
        let last = trace.len() - 1;
        for a in 0..n {
            let wheels = trace.steering[last * n + a];
            assert!(
                (wheels - steady).abs() < 0.1f64.to_radians(),
                "{direction:?}: wheels {} deg vs {} deg",
                wheels.to_degrees(),
                steady.to_degrees()
            );
        }
        // Clockwise: the phase (counter-clockwise from east) falls.
        let phase = |i: usize| (trace.north[i * n] - c[1]).atan2(trace.east[i * n] - c[0]);
        let advance = wrap_pi(phase(1) - phase(0));
        assert!(
            advance * s_sign < 0.0,
            "{direction:?}: phase advanced {advance} rad"
        );
        let summary = summarize(&s, &result);
        let steering = summary.steering.expect("a rover's steering summary");
        assert_eq!(steering.clamped_share, 0.0);
        assert!(steering.held);
        assert_eq!(summary.settle_status, SettleStatus::InBandFromStart);
    }
}

/// Flies `s` tick by tick; returns the largest heading change in one navigation period over every
/// rover and tick, and the run's counters.
fn largest_turn_per_tick(s: &Scenario) -> (f64, RunResult) {
    let mut sim = Sim::new(s).expect("sets up");
    let dt = 1.0 / s.spec.navigation_hz;
    let steps = (s.spec.duration_s / dt).round() as u64;
    let mut result = sim.new_result();
    let mut largest = 0.0f64;
    for step in 0..steps {
        let before: Vec<f64> = sim.aircraft.iter().map(|a| a.body.heading_rad()).collect();
        sim.tick(step as f64 * dt, &mut result);
        for (a, h) in sim.aircraft.iter().zip(before) {
            largest = largest.max(wrap_pi(a.body.heading_rad() - h).abs());
        }
    }
    (largest, result)
}

#[test]
fn given_a_turn_limit_when_the_field_asks_for_more_then_no_rover_turns_faster_than_v_tan_delta_over_l()
 {
    // Given: rovers steered hard onto the field (kn = 5 /s asks up to atan(5 L / v) = 40 degrees at
    // the start), a 15 degree limit.
    let s = rover3_with(|s| {
        s.spec.gains.kn = 5.0;
        s.spec.gains.ke = 3.0;
        s.spec.duration_s = 120.0;
    });
    let rover = s.rover().expect("rovers");
    let bound = rover.max_turn_rate_rad_s() / s.spec.navigation_hz;
    // When: flown tick by tick.
    let (largest, result) = largest_turn_per_tick(&s);
    // Then: the heading never turns more than v tan(delta_max) / L in a tick, and the limit was
    // reached (the guidance asked for more and was bounded).
    assert!(
        largest <= bound * (1.0 + 1e-9),
        "{largest} rad in a tick, bound {bound}"
    );
    assert!(
        largest > 0.999 * bound,
        "{largest} vs {bound}: never at the limit"
    );
    let stats = result.steering.expect("steering counters");
    assert!(stats.clamped.iter().sum::<u64>() > 0, "{stats:?}");
    assert!(
        stats
            .max_demand_rad
            .iter()
            .any(|d| *d > rover.max_steering_deg.to_radians()),
        "{stats:?}"
    );
    // The summary reports the same: commands beyond the limit, turns at most at the limit.
    let summary = summarize(&s, &simulate(&s, true).expect("runs"));
    let steering = summary.steering.expect("a rover's steering summary");
    assert!(steering.max_command_deg > 15.0, "{steering:?}");
    assert!(steering.clamped_share > 0.0);
    assert!(steering.max_turn_rate_flown_deg_s <= steering.max_turn_rate_deg_s * (1.0 + 1e-9));
}

#[test]
fn given_a_rover_that_cannot_turn_tight_enough_when_flying_then_its_saturation_is_reported() {
    // Given: a 1 degree limit, a tightest turn of 0.25 / tan(1 deg) = 14.3 m: wider than the 8 m
    // circle.
    let s = rover3_with(|s| {
        s.spec.vehicle.max_steering_deg = Some(1.0);
        s.spec.duration_s = 200.0;
        s.spec.analysis.settle_dwell_s = 60.0;
    });
    // When
    let summary = summarize(&s, &simulate(&s, true).expect("runs"));
    // Then: bounded most of the time, every rover named, the verdict says so.
    let steering = summary.steering.expect("a rover's steering summary");
    assert!(steering.clamped_share > 0.5, "{steering:?}");
    assert_eq!(steering.saturated_rovers, vec![41, 42, 43]);
    assert!(!steering.held);
    assert!(
        summary.verdict.contains("steering SATURATED"),
        "{}",
        summary.verdict
    );
}

#[test]
fn given_the_rover3_scenario_when_run_then_it_settles_confined_within_its_steering_limit() {
    // Given: the NPS twin (three rovers, 60 degrees per edge, 20 % loss, a 20 s blackout).
    let s = rover3();
    assert_eq!(s.spec.vehicle.kind, VehicleKind::Rover);
    assert_eq!(s.ids(), &[41, 42, 43]);
    // When
    let result = simulate(&s, true).expect("runs");
    let summary = summarize(&s, &result);
    // Then: settled within +-10 degrees and staying, confined, the steering never bounded after
    // settling and hardly before.
    assert_eq!(
        summary.settle_status,
        SettleStatus::Settled,
        "{}",
        summary.verdict
    );
    assert!(summary.settle_time_s.expect("settled") < 400.0);
    assert!(summary.confinement_held, "{}", summary.verdict);
    assert!(
        summary.max_distance_m < summary.confinement_radius_m,
        "{}",
        summary.verdict
    );
    assert!(summary.final_errors_deg.iter().all(|e| e.abs() < 10.0));
    assert!(result.link.blacked_out > 0 && result.link.lost > 0);
    let steering = summary
        .steering
        .as_ref()
        .expect("a rover's steering summary");
    assert!(steering.held, "{}", summary.verdict);
    assert!(steering.clamped_share < 0.01, "{steering:?}");
    assert!(
        steering.max_command_after_settle_deg.expect("settled") < steering.max_steering_deg,
        "{steering:?}"
    );
    assert!(steering.smallest_commanded_radius_m > 4.0 * steering.min_turn_radius_m);
    assert!(
        summary.verdict.contains("steering held"),
        "{}",
        summary.verdict
    );
    // The rate the paper predicts holds for rovers as well (k v lambda_min / r^2 at v = 1.5 m/s).
    let ratio = summary.judged_rate_ratio.expect("a judged rate");
    assert!((ratio - 1.0).abs() < 0.2, "{}", summary.verdict);
    // Written out: summary.json's `steering`, the CSV's steering columns, the steering plot.
    let dir = std::env::temp_dir().join(format!("dcf-sim-rover-{}", std::process::id()));
    let files = dcf_sim::output::write_all(&dir, &s, &result.trace, &summary).expect("writes");
    assert_eq!(files.len(), 2 + 10);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    for key in [
        "max_command_deg",
        "clamped_share",
        "clamped_share_per_rover",
        "max_command_after_settle_deg",
        "held",
    ] {
        assert!(json["steering"].get(key).is_some(), "steering lacks {key}");
    }
    let csv = std::fs::read_to_string(dir.join("timeseries.csv")).unwrap();
    assert!(
        csv.lines()
            .next()
            .unwrap()
            .contains(",steering_cmd_42_deg,steering_42_deg,")
    );
    let png = std::fs::read(dir.join("steering.png")).expect("steering.png");
    assert!(png.starts_with(b"\x89PNG\r\n\x1a\n") && png.len() > 10_000);
    std::fs::remove_dir_all(&dir).ok();
    // An aircraft's summary has no steering.
    let paper = Scenario::paper();
    let mut short = paper.clone();
    short.spec.duration_s = 60.0;
    short.spec.analysis.settle_dwell_s = 30.0;
    let plain = summarize(&short, &simulate(&short, true).expect("runs"));
    assert!(plain.steering.is_none());
    assert!(
        serde_json::to_value(&plain)
            .unwrap()
            .get("steering")
            .is_none()
    );
}

#[test]
fn given_a_rover_file_when_it_has_wind_or_fixed_wing_keys_then_it_is_refused_clearly() {
    let rovers = rovers();
    assert!(Scenario::from_toml_str(&rovers, "good.toml", None).is_ok());
    let cases: &[(&str, &[&str])] = &[
        (
            &format!("{rovers}[wind]\nspeed_mps = 2.0\nfrom_deg = 180.0\n"),
            &["`wind`", "rover", "ground vehicle", "found 2 m/s"],
        ),
        (
            &format!("{rovers}[wind]\ngust_std_mps = 0.5\n"),
            &["`wind`", "rover", "gusts of 0.5 m/s"],
        ),
        (
            &format!("{rovers}[wind_aware]\nmode = \"true\"\n"),
            &["`wind_aware.mode`", "rover"],
        ),
        (
            &rovers.replace(
                "ids = [31, 32, 33]",
                "ids = [31, 32, 33]\nairspeed_mps = 13.0",
            ),
            &[
                "`aircraft.airspeed_mps`",
                "fixed-wing key",
                "`vehicle.speed_mps`",
            ],
        ),
        (
            &rovers.replace("kind = \"rover\"", "kind = \"rover\"\nwheel_base_m = 0.3"),
            &["unknown field `wheel_base_m`", "wheelbase_m"],
        ),
        (
            &rovers.replace("kind = \"rover\"", "kind = \"boat\""),
            &["unknown variant `boat`", "fixed_wing", "rover"],
        ),
        (
            &rovers.replace(
                "kind = \"rover\"",
                "kind = \"rover\"\nmax_steering_deg = 90.0",
            ),
            &["`vehicle.max_steering_deg`", "from 1 to 60"],
        ),
        (
            &rovers.replace("kind = \"rover\"", "kind = \"rover\"\nspeed_mps = 0.0"),
            &["`vehicle.speed_mps`", "from 0.2 to 30"],
        ),
        (
            &rovers.replace("kind = \"rover\"", "kind = \"fixed_wing\"\nspeed_mps = 1.5"),
            &["`vehicle.speed_mps`", "a rover key", "\"fixed_wing\""],
        ),
    ];
    assert_refusals(cases, refusal);
}
