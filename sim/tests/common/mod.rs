//! What the integration tests share: running the `dcf-sim` binary, the example scenarios, small
//! scenario files and the check of their refusals. Each test crate compiles this module and uses
//! part of it.
#![allow(dead_code)]

use std::path::Path;
use std::process::{Command, Output};

use dcf_sim::scenario::Scenario;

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

/// The folder of the example scenarios (`sim/scenarios`).
pub const SCENARIOS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios");

/// The example scenario `file` of `sim/scenarios`.
pub fn example(file: &str) -> Scenario {
    Scenario::load(&Path::new(SCENARIOS).join(file))
        .unwrap_or_else(|e| panic!("{file} loads: {e:#}"))
}

/// `base` after `edit`, checked as a scenario file is.
pub fn edited(mut base: Scenario, edit: impl FnOnce(&mut Scenario)) -> Scenario {
    edit(&mut base);
    base.validate().expect("valid scenario");
    base
}

/// A scenario file of the vehicles `ids` on the path graph (edges first-second and second-third)
/// at the desired angles `angles_ddeg`, every other key left to its default.
pub fn path3(ids: [u8; 3], angles_ddeg: [i16; 2]) -> String {
    format!(
        "[aircraft]\nids = [{}, {}, {}]\n[formation]\ntopology = [[1, 0], [-1, 1], [0, -1]]\ndesired_angles_ddeg = [{}, {}]\n",
        ids[0], ids[1], ids[2], angles_ddeg[0], angles_ddeg[1]
    )
}

/// Why the scenario file `toml` is refused, with every cause (formation files relative to
/// `sim/scenarios`).
pub fn refusal(toml: &str) -> String {
    format!(
        "{:#}",
        Scenario::from_toml_str(toml, "bad.toml", Some(Path::new(SCENARIOS)))
            .expect_err("must be refused")
    )
}

/// Each case (what `refuse` turns into a refusal, and what that refusal must say) says all it must.
pub fn assert_refusals(cases: &[(&str, &[&str])], refuse: impl Fn(&str) -> String) {
    for (case, wanted) in cases {
        let message = refuse(case);
        for w in *wanted {
            assert!(
                message.contains(w),
                "message for\n{case}\nlacks {w:?}:\n{message}"
            );
        }
    }
}
