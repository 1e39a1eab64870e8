//! Running the `dcf-sim` binary from the integration tests.

use std::path::Path;
use std::process::{Command, Output};

/// `dcf-sim ARGS` run in `dir`.
pub fn dcf_sim_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_dcf-sim"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("runs")
}

/// Everything the run printed, standard output then standard error.
pub fn text(out: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    )
}
