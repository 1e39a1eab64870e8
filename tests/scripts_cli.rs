//! The command-line contract of every script in `scripts/`: `--help` prints its usage and exits 0
//! before doing anything, and an option it does not know is refused with exit status 2 and a
//! message naming the option, before it does anything either.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// How long a script may take to print its help or to refuse an option: both happen before any
/// work, so a script that is still running after this has started working.
const ANSWER_LIMIT: Duration = Duration::from_secs(30);

fn scripts() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts");
    let mut found: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("scripts/ is readable")
        .map(|entry| entry.expect("a directory entry").path())
        .filter(|path| is_executable_file(path))
        .collect();
    found.sort();
    assert!(
        found.len() >= 10,
        "expected the repository's scripts in {}, found {found:?}",
        dir.display()
    );
    found
}

fn is_executable_file(path: &Path) -> bool {
    use std::os::unix::fs::PermissionsExt;
    path.metadata()
        .map(|m| m.is_file() && m.permissions().mode() & 0o111 != 0)
        .unwrap_or(false)
}

/// Runs `script arg` with no input, killed (and reported) if it outlives [`ANSWER_LIMIT`].
fn run(script: &Path, arg: &str) -> Output {
    let mut child = Command::new(script)
        .arg(arg)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot start {}: {e}", script.display()));
    let started = Instant::now();
    while child.try_wait().expect("waiting for a script").is_none() {
        if started.elapsed() > ANSWER_LIMIT {
            let _ = child.kill();
            panic!(
                "{} {arg} was still running after {ANSWER_LIMIT:?}: it started working",
                script.display()
            );
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().expect("a script's output")
}

#[test]
fn every_script_prints_its_usage_on_help_and_exits_0() {
    for script in scripts() {
        let out = run(&script, "--help");
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success() && stdout.contains("Usage:"),
            "{} --help: status {:?}, stdout:\n{stdout}\nstderr:\n{}",
            script.display(),
            out.status.code(),
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn every_script_refuses_an_unknown_option_with_status_2() {
    let option = "--no-such-option";
    for script in scripts() {
        let out = run(&script, option);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            out.status.code() == Some(2) && stderr.contains(option),
            "{} {option}: status {:?}, stderr:\n{stderr}",
            script.display(),
            out.status.code()
        );
    }
}
