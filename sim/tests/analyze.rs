//! `dcf-sim analyze`: a run's own timeseries.csv, read back, is judged as the run was judged, and a
//! bad CSV is refused with the reason.

mod common;

use std::path::PathBuf;
use std::process::Output;

use common::text;

/// `dcf-sim ARGS` from the package folder (the tests' working directory).
fn dcf_sim(args: &[&str]) -> Output {
    common::dcf_sim_in(&PathBuf::from(env!("CARGO_MANIFEST_DIR")), args)
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("dcf-sim-analyze-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch folder");
    dir
}

fn json(path: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).expect("summary")).expect("JSON")
}

#[test]
fn a_run_read_back_is_judged_as_the_run() {
    let dir = scratch("roundtrip");
    let scenario = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/paper_blackout.toml");
    let run = dir.join("run");
    let out = dcf_sim(&["run", scenario, "--out", run.to_str().unwrap()]);
    assert!(out.status.success(), "{}", text(&out));
    let again = dir.join("analyzed");
    let csv = run.join("timeseries.csv");
    let out = dcf_sim(&[
        "analyze",
        scenario,
        "--csv",
        csv.to_str().unwrap(),
        "--out",
        again.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out));
    let (a, b) = (
        json(&run.join("summary.json")),
        json(&again.join("summary.json")),
    );
    for key in [
        "settle_status",
        "confinement_held",
        "confinement_radius_m",
        "predicted_rate_per_s",
        "judged_mode",
    ] {
        assert_eq!(a[key], b[key], "{key}");
    }
    // the CSV keeps 2 decimals of the time and positions: the same up to rounding
    for key in [
        "settle_time_s",
        "max_distance_m",
        "measured_rate_per_s",
        "judged_rate_ratio",
    ] {
        let (x, y) = (a[key].as_f64().unwrap(), b[key].as_f64().unwrap());
        assert!(
            (x - y).abs() <= 0.02 * x.abs() + 0.02,
            "{key}: {x} against {y}"
        );
    }
    for plot in ["trajectories", "errors", "decay", "radius"] {
        for ext in ["svg", "png"] {
            let f = again.join(format!("{plot}.{ext}"));
            assert!(
                f.metadata().is_ok_and(|m| m.len() > 1000),
                "{}",
                f.display()
            );
        }
    }
    // the input is left as it was
    assert!(!again.join("timeseries.csv").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_csv_without_an_aircraft_is_refused() {
    let dir = scratch("refused");
    let csv = dir.join("bad.csv");
    std::fs::write(&csv, "t_s,east_1_m,north_1_m\n0,1,2\n").unwrap();
    let scenario = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/paper.toml");
    let out = dcf_sim(&[
        "analyze",
        scenario,
        "--csv",
        csv.to_str().unwrap(),
        "--out",
        dir.join("o").to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    assert!(text(&out).contains("radius_cmd_1_m"), "{}", text(&out));
    let _ = std::fs::remove_dir_all(&dir);
}
