//! The command line: help for the tool and every subcommand, values checked as scenario files
//! check them, unknown options and extra arguments refused, clear errors and non-zero exits.

mod common;

use std::process::Output;

use common::text;

/// `dcf-sim ARGS` from a folder with no scenario files in it.
fn dcf_sim(args: &[&str]) -> Output {
    common::dcf_sim_in(&std::env::temp_dir(), args)
}

const SCENARIOS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/");

#[test]
fn help_for_the_tool_and_every_subcommand() {
    let out = dcf_sim(&["--help"]);
    assert!(out.status.success(), "{}", text(&out));
    let help = text(&out);
    for command in ["paper", "run", "check", "sweep", "faults", "wind", "bench"] {
        assert!(help.contains(command), "{help}");
        let out = dcf_sim(&[command, "--help"]);
        assert!(out.status.success(), "{command} --help: {}", text(&out));
        assert!(text(&out).contains("Usage: dcf-sim"), "{}", text(&out));
    }
    assert!(text(&dcf_sim(&["check", "--help"])).contains("--airspeed"));
    assert!(text(&dcf_sim(&["sweep", "--help"])).contains("--runs"));
    assert!(text(&dcf_sim(&["help", "sweep"])).contains("--runs"));
    assert!(text(&dcf_sim(&["wind", "--help"])).contains("--out"));
    // No command: the usage, and a failure status.
    let out = dcf_sim(&[]);
    assert!(!out.status.success());
    assert!(text(&out).contains("Usage"), "{}", text(&out));
}

/// Runs `args`, expects a failure whose output holds every one of `wanted`.
fn refused(args: &[&str], wanted: &[&str]) {
    let out = dcf_sim(args);
    let t = text(&out);
    assert!(!out.status.success(), "{args:?} succeeded:\n{t}");
    for w in wanted {
        assert!(t.contains(w), "{args:?}: output lacks {w:?}:\n{t}");
    }
    assert!(!t.contains("panicked"), "{args:?} panicked:\n{t}");
}

#[test]
fn bad_values_are_refused_as_scenario_files_refuse_them() {
    let json = format!("{SCENARIOS}paper_formation.json");
    refused(
        &["check", &json, "--gain", "-3"],
        &["--gain", "from 0 to 1000", "-3"],
    );
    refused(
        &["check", &json, "--airspeed", "0"],
        &["--airspeed", "from 1 to 100"],
    );
    refused(&["check", &json, "--airspeed", "-13"], &["--airspeed"]);
    refused(&["check", &json, "--radius", "nan"], &["--radius", "NaN"]);
    refused(&["check", &json, "--radius", "inf"], &["--radius"]);
    refused(
        &["check", &json, "--radius", "eighty"],
        &["--radius", "expected a number"],
    );
    refused(&["sweep", "paper", "--runs", "0"], &["--runs", "from 1"]);
    refused(&["sweep", "paper", "--runs", "-5"], &["--runs"]);
    refused(&["paper", "--seed", "x"], &["--seed"]);
}

#[test]
fn options_of_another_subcommand_and_extra_arguments_are_refused() {
    let json = format!("{SCENARIOS}paper_formation.json");
    refused(&["paper", "--runs", "5"], &["unexpected argument '--runs'"]);
    refused(
        &["check", &json, "--seed", "3"],
        &["unexpected argument '--seed'"],
    );
    refused(&["bench", "--out", "x"], &["unexpected argument '--out'"]);
    refused(&["paper", "extra"], &["unexpected argument 'extra'"]);
    refused(&["check", &json, &json], &["unexpected argument"]);
    refused(
        &["paper", "--frobnicate"],
        &["unexpected argument '--frobnicate'"],
    );
    refused(&["fly"], &["unrecognized subcommand 'fly'"]);
}

#[test]
fn files_of_the_wrong_kind_or_with_unknown_keys_are_explained() {
    // A formation JSON given to `run`: what was expected, and what to do instead.
    refused(
        &["run", &format!("{SCENARIOS}paper_formation.json")],
        &[
            "expected a scenario file (TOML",
            "formation JSON",
            "dcf-sim check",
        ],
    );
    let dir = std::env::temp_dir().join(format!("dcf-sim-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.json");
    std::fs::write(
        &bad,
        r#"{"ids": [1, 2, 3], "topology": [[1, 0], [-1, 1], [0, -1]],
            "desired_intervehicle_angles": [0, 0], "radius": -80}"#,
    )
    .unwrap();
    refused(
        &["check", bad.to_str().unwrap()],
        &["unknown field `radius`"],
    );
    let toml = dir.join("bad.toml");
    std::fs::write(
        &toml,
        "[aircraft]\nids = [1, 2]\n[formation]\ntopology = [[1], [-1]]\ndesired_angles_ddeg = [0]\n[wind]\nspeed = 3\n",
    )
    .unwrap();
    refused(
        &["run", toml.to_str().unwrap()],
        &["unknown field `speed`", "speed_mps"],
    );
    refused(
        &["run", "/nonexistent/x.toml"],
        &["cannot read scenario file"],
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn check_reports_the_angles_as_sent_and_the_verdict() {
    let json = format!("{SCENARIOS}star5_formation.json");
    let out = dcf_sim(&["check", &json, "--radius", "100", "--gain", "5"]);
    let t = text(&out);
    assert!(out.status.success(), "{t}");
    assert!(t.contains("10-11: 720 ddeg = 72 deg"), "{t}");
    assert!(t.contains("10-13: -1440 ddeg = -144 deg"), "{t}");
    // k = 10 breaks the star's confinement: r - pi k 4 < 0.
    let out = dcf_sim(&["check", &json, "--radius", "100", "--gain", "10"]);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out));
    assert!(text(&out).contains("FAIL"));
}

#[test]
fn a_run_ends_with_a_one_line_verdict() {
    let dir = std::env::temp_dir().join(format!("dcf-sim-verdict-{}", std::process::id()));
    let out = dcf_sim(&["paper", "--out", dir.to_str().unwrap()]);
    let t = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(out.status.success(), "{}", text(&out));
    let last = t.lines().last().unwrap_or_default();
    assert!(
        last.starts_with("verdict: settled within +-10 deg at "),
        "{last}"
    );
    assert!(last.contains("confinement held: max "), "{last}");
    assert!(last.contains("measured vs "), "{last}");
    assert!(dir.join("trajectories.png").exists());
    std::fs::remove_dir_all(&dir).ok();
}

/// A scenario file in a fresh folder: the paper's flight with `extra` TOML keys.
fn scenario_file(name: &str, toml: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("dcf-sim-cli-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(
        &path,
        format!(
            "name = \"{name}\"\n{toml}\n[formation]\nfile = \"{SCENARIOS}paper_formation.json\"\n"
        ),
    )
    .unwrap();
    path
}

/// `dcf-sim run FILE --out DIR/out ARGS`: the exit code and the output.
fn run_file(path: &std::path::Path, args: &[&str]) -> (Option<i32>, String) {
    let out_dir = path.with_extension("out");
    let mut all = vec![
        "run",
        path.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
    ];
    all.extend_from_slice(args);
    let out = dcf_sim(&all);
    (out.status.code(), text(&out))
}

#[test]
fn the_exit_status_says_not_settled_and_confinement_broken() {
    // The paper's flight cut at 150 s: in the band from about 105 s, less than the 60 s dwell.
    let short = scenario_file("short", "duration_s = 150.0");
    let (code, t) = run_file(&short, &[]);
    assert_eq!(code, Some(3), "{t}");
    assert!(
        t.contains("NOT settled") && t.contains("exit status 3: not settled"),
        "{t}"
    );
    let (code, t) = run_file(&short, &["--report-only"]);
    assert_eq!(code, Some(0), "{t}");
    assert!(t.contains("NOT settled"), "{t}");
    // A 0.2 rad roll limit in 4 m/s of wind leaves the disc: 4, whether settled or not.
    let wide = scenario_file(
        "wide",
        "duration_s = 300.0\n[gains]\nroll_max_rad = 0.2\n[wind]\nspeed_mps = 4.0",
    );
    let (code, t) = run_file(&wide, &[]);
    assert_eq!(code, Some(4), "{t}");
    assert!(t.contains("confinement BROKEN"), "{t}");
    assert_eq!(run_file(&wide, &["--report-only"]).0, Some(0));
    // A sweep with runs that do not settle: 3 (--report-only: 0).
    let out_dir = short.with_extension("sweep");
    let sweep = |extra: &[&str]| {
        let mut args = vec![
            "sweep",
            short.to_str().unwrap(),
            "--runs",
            "2",
            "--out",
            out_dir.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        dcf_sim(&args)
    };
    let out = sweep(&[]);
    assert_eq!(out.status.code(), Some(3), "{}", text(&out));
    assert_eq!(sweep(&["--report-only"]).status.code(), Some(0));
    // Bad input stays 1.
    assert_eq!(
        run_file(&short.with_extension("missing.toml"), &[]).0,
        Some(1)
    );
    for p in [short, wide] {
        std::fs::remove_dir_all(p.parent().unwrap()).ok();
    }
    // Every code is in the help.
    let help = text(&dcf_sim(&["--help"]));
    for w in ["3 not settled", "4 confinement broken", "--report-only"] {
        assert!(help.contains(w), "{help}");
    }
}

#[test]
fn run_prints_the_desired_angles_in_degrees() {
    // 120 written where tenths are expected: 12 degrees, and the run says so.
    let path = scenario_file("tenths", "duration_s = 60.0\n[aircraft]\nids = [1, 2, 3]");
    let text_of = std::fs::read_to_string(&path).unwrap();
    let inline = text_of.replace(
        &format!("file = \"{SCENARIOS}paper_formation.json\""),
        "topology = [[1, 0], [-1, 1], [0, -1]]\ndesired_angles_ddeg = [120, -120]",
    );
    std::fs::write(&path, inline).unwrap();
    let (code, t) = run_file(&path, &["--report-only"]);
    assert_eq!(code, Some(0), "{t}");
    assert!(
        t.contains("1-2: 120 ddeg = 12 deg, 2-3: -120 ddeg = -12 deg"),
        "{t}"
    );
    std::fs::remove_dir_all(path.parent().unwrap()).ok();
}

#[test]
fn a_closed_standard_output_ends_the_run_quietly() {
    use std::io::{BufRead, BufReader};
    use std::process::{Command, Stdio};
    let dir = std::env::temp_dir().join(format!("dcf-sim-pipe-{}", std::process::id()));
    let mut child = Command::new(env!("CARGO_BIN_EXE_dcf-sim"))
        .args(["paper", "--out", dir.to_str().unwrap()])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starts");
    // `| head -1`: read one line, then close the pipe.
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert!(first.starts_with("formation of paper"), "{first}");
    let out = child.wait_with_output().expect("ends");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(
        matches!(out.status.code(), Some(0 | 141)),
        "{:?}: {stderr}",
        out.status
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn check_prints_the_threshold_it_uses() {
    // k = 7.92 on the star (4 neighbours at the centre): r - pi k 4 = 0.47 m, positive but below
    // the 1 m the tracker flies, which is the threshold.
    let json = format!("{SCENARIOS}star5_formation.json");
    let out = dcf_sim(&["check", &json, "--radius", "100", "--gain", "7.92"]);
    let t = text(&out);
    assert_eq!(out.status.code(), Some(1), "{t}");
    assert!(t.contains("r - pi k N = 0.5 m < 1 m"), "{t}");
    assert!(!t.contains("<= 0"), "{t}");
    let out = dcf_sim(&["check", &json, "--radius", "100", "--gain", "5"]);
    assert!(text(&out).contains(">= 1 m"), "{}", text(&out));
}
