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
    let (code, t) = check_star5("5");
    assert_eq!(code, Some(0), "{t}");
    assert!(t.contains("10-11: 720 ddeg = 72 deg"), "{t}");
    assert!(t.contains("10-13: -1440 ddeg = -144 deg"), "{t}");
    // k = 10 breaks the star's confinement: r - pi k 4 < 0.
    let (code, t) = check_star5("10");
    assert_eq!(code, Some(1), "{t}");
    assert!(t.contains("FAIL"));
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
    // The paper's flight cut at 150 s: in the band for less than the 60 s dwell before the end.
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
    let (code, t) = check_star5("7.92");
    assert_eq!(code, Some(1), "{t}");
    assert!(t.contains("r - pi k N = 0.5 m < 1 m"), "{t}");
    assert!(!t.contains("<= 0"), "{t}");
    let (_, t) = check_star5("5");
    assert!(t.contains(">= 1 m"), "{t}");
}

/// `dcf-sim check` of the example star of five on a circle of 100 m with the gain `k`.
fn check_star5(k: &str) -> (Option<i32>, String) {
    let json = format!("{SCENARIOS}star5_formation.json");
    check(&[&json, "--radius", "100", "--gain", k])
}

const FORMATIONS: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../paparazzi_module/conf/formations/"
);

/// `dcf-sim check ARGS`: the exit code and everything printed.
fn check(args: &[&str]) -> (Option<i32>, String) {
    let mut all = vec!["check"];
    all.extend_from_slice(args);
    let out = dcf_sim(&all);
    let t = text(&out);
    assert!(!t.contains("panicked"), "{args:?} panicked:\n{t}");
    (out.status.code(), t)
}

/// A formation JSON in a fresh folder.
fn formation_file(name: &str, json: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("dcf-sim-check-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{name}.json"));
    std::fs::write(&path, json).unwrap();
    path
}

/// The lines of a refused check: each `REFUSED (kind)` followed by its `fix:` line.
fn refusal_kinds(t: &str) -> Vec<String> {
    let lines: Vec<&str> = t.lines().collect();
    let mut kinds = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        if let Some(rest) = line.strip_prefix("REFUSED (") {
            assert!(
                lines.get(i + 1).is_some_and(|l| l.starts_with("  fix: ")),
                "a refusal without its fix:\n{t}"
            );
            kinds.push(rest.split(')').next().unwrap_or_default().to_string());
        }
    }
    kinds
}

#[test]
fn check_refuses_a_ring_unless_cycles_are_allowed() {
    let ring = formation_file(
        "ring",
        r#"{"ids": [1, 2, 3, 4], "topology": [[1, 0, 0, -1], [-1, 1, 0, 0], [0, -1, 1, 0], [0, 0, -1, 1]],
            "desired_intervehicle_angles": [900, 900, 900, 900]}"#,
    );
    let path = ring.to_str().unwrap();
    let (code, t) = check(&[path, "--gain", "5"]);
    assert_eq!(code, Some(1), "{t}");
    assert_eq!(refusal_kinds(&t), ["cycle"], "{t}");
    assert!(
        t.contains("closed by edge(s) 4 (4-1)") && t.contains("pass --allow-cycles"),
        "{t}"
    );
    // The report stays.
    assert!(
        t.contains("eigenvalues of B^T B") && t.ends_with("FAIL: 1 refusal(s)\n"),
        "{t}"
    );
    let (code, t) = check(&[path, "--gain", "5", "--allow-cycles"]);
    assert_eq!(code, Some(0), "{t}");
    assert!(
        t.contains("note: --allow-cycles") && t.contains("\"all together\" equilibrium"),
        "{t}"
    );
    assert!(t.ends_with("OK\n"), "{t}");
    std::fs::remove_dir_all(ring.parent().unwrap()).ok();
}

#[test]
fn check_refuses_a_disconnected_graph() {
    let apart = formation_file(
        "apart",
        r#"{"ids": [1, 2, 3, 4], "topology": [[1, 0], [-1, 0], [0, 1], [0, -1]],
            "desired_intervehicle_angles": [900, 900]}"#,
    );
    let (code, t) = check(&[
        apart.to_str().unwrap(),
        "--altitude-separation-m",
        "0,0,5,5",
    ]);
    assert_eq!(code, Some(1), "{t}");
    assert_eq!(refusal_kinds(&t), ["disconnected"], "{t}");
    assert!(
        t.contains("2 components [1, 2] [3, 4]") && t.contains("between aircraft 1 and 3"),
        "{t}"
    );
    std::fs::remove_dir_all(apart.parent().unwrap()).ok();
}

#[test]
fn check_refuses_ids_that_are_not_the_aircraft() {
    let paper = format!("{FORMATIONS}dcf_paper_3ac.json");
    let (code, t) = check(&[
        &paper,
        "--aircraft",
        "21,22,24",
        "--altitude-separation-m",
        "0,2,5",
    ]);
    assert_eq!(code, Some(1), "{t}");
    assert_eq!(refusal_kinds(&t), ["ids"], "{t}");
    assert!(
        t.contains("extra in the formation: 23; aircraft missing from the formation: 24"),
        "{t}"
    );
    // An aircraft beyond the formation is said, not refused.
    let (code, t) = check(&[
        &paper,
        "--aircraft",
        "21,22,23,24",
        "--altitude-separation-m",
        "0,2,5,8",
    ]);
    assert_eq!(code, Some(0), "{t}");
    assert!(
        t.contains("note: aircraft 24 are not in the formation"),
        "{t}"
    );
    // Bad lists are usage errors: status 2.
    let (code, t) = check(&[&paper, "--aircraft", "21,x"]);
    assert_eq!(code, Some(2), "{t}");
    assert!(t.contains("expected AC_IDs from 1 to 255"), "{t}");
    let (code, t) = check(&[&paper, "--aircraft", "21,21,23"]);
    assert_eq!(code, Some(2), "{t}");
    assert!(t.contains("aircraft 21 is given twice"), "{t}");
    let (code, t) = check(&[
        &paper,
        "--aircraft",
        "21,22,23",
        "--altitude-separation-m",
        "0,2",
    ]);
    assert_eq!(code, Some(2), "{t}");
    assert!(
        t.contains("expected one altitude per aircraft of --aircraft (3), found 2"),
        "{t}"
    );
}

#[test]
fn check_refuses_a_confinement_below_one_metre_with_the_gain_and_radius_that_fit() {
    let star = format!("{SCENARIOS}star5_formation.json");
    let (code, t) = check(&[&star, "--radius", "100", "--gain", "10"]);
    assert_eq!(code, Some(1), "{t}");
    assert_eq!(refusal_kinds(&t), ["confinement"], "{t}");
    // N = 4 at the centre: k <= (100 - 1) / (4 pi) = 7.878, r >= 1 + 40 pi = 126.66.
    assert!(t.contains("aircraft 10 (N = 4): -25.7 m"), "{t}");
    assert!(
        t.contains("k <= 7.878") && t.contains("r >= 126.67 m"),
        "{t}"
    );
    // The file's own gain and radius are the defaults, the options win over them.
    let rover = format!("{FORMATIONS}dcf_rover_3.json");
    let (code, t) = check(&[&rover, "--vehicle", "rover", "--gain", "2"]);
    assert_eq!(code, Some(1), "{t}");
    assert!(
        t.contains("r = 8 m, k = 2") && t.contains("aircraft 42 (N = 2)"),
        "{t}"
    );
}

#[test]
fn check_refuses_aircraft_at_one_altitude_on_close_targets() {
    // The paper's formation: a path with 0 / 0 angles, all three on one target point; it flies
    // only because the example flies them at 30 / 32 / 35 m.
    let paper = format!("{FORMATIONS}dcf_paper_3ac.json");
    let ids = ["--aircraft", "21,22,23"];
    let (code, t) = check(&[&paper, ids[0], ids[1], "--altitude-separation-m", "0,2,5"]);
    assert_eq!(code, Some(0), "{t}");
    assert!(t.ends_with("OK\n"), "{t}");
    let (code, t) = check(&[&paper, ids[0], ids[1], "--altitude-separation-m", "0,0,0"]);
    assert_eq!(code, Some(1), "{t}");
    assert_eq!(refusal_kinds(&t), ["separation"; 3], "{t}");
    assert!(
        t.contains("aircraft 21 and 22 fly at the same altitude") && t.contains("come 0.0 m apart"),
        "{t}"
    );
    assert!(
        t.contains("--altitude-separation-m (one altitude per aircraft"),
        "{t}"
    );
    // Without altitudes all fly at one: refused as well; 0.5 m apart is one altitude.
    assert_eq!(check(&[&paper, ids[0], ids[1]]).0, Some(1));
    let (code, t) = check(&[&paper, ids[0], ids[1], "--altitude-separation-m", "0,0.5,5"]);
    assert_eq!((code, refusal_kinds(&t).len()), (Some(1), 1), "{t}");
    // The rovers: 60 degrees on 8 m, 8 m between neighbours: passes the rovers' 3 m, not the
    // fixed-wing 10 m, nor an explicit 9 m.
    let rover = format!("{FORMATIONS}dcf_rover_3.json");
    let rovers = ["--aircraft", "41,42,43"];
    let (code, t) = check(&[&rover, rovers[0], rovers[1], "--vehicle", "rover"]);
    assert_eq!(code, Some(0), "{t}");
    assert!(
        t.contains("r = 8 m, k = 0.5") && t.contains("minimum 3 m"),
        "{t}"
    );
    let (code, t) = check(&[&rover, rovers[0], rovers[1]]);
    assert_eq!(code, Some(1), "{t}");
    assert_eq!(refusal_kinds(&t), ["separation"; 2], "{t}");
    assert!(
        t.contains("come 8.0 m apart, closer than the minimum 10 m"),
        "{t}"
    );
    let (code, t) = check(&[
        &rover,
        rovers[0],
        rovers[1],
        "--vehicle",
        "rover",
        "--min-distance-m",
        "9",
    ]);
    assert_eq!(code, Some(1), "{t}");
    assert!(t.contains("at least 68.5 deg apart"), "{t}");
    // A rover scenario takes its kind from the file.
    let (code, t) = check(&[&format!("{SCENARIOS}rover3.toml")]);
    assert_eq!(code, Some(0), "{t}");
}
