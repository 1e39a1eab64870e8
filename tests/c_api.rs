//! The C tests: C99 programs compiled with the `cc` crate's compiler against the checked-in header
//! (`-Wall -Wextra -Wpedantic -Werror`), linked with the real release staticlib, and run.

mod support;

#[test]
fn every_status_path_from_c() {
    let exe = support::build_c_program("api_test", &["tests/c/api_test.c"], &[]);
    let output = support::run_program(&exe, &[]);
    assert!(String::from_utf8_lossy(&output.stdout).contains("api_test: 0 failed checks"));
}

#[test]
fn paper_experiment_closed_loop_through_the_c_abi() {
    let exe = support::build_c_program("closed_loop", &["tests/c/closed_loop.c"], &["-O2"]);
    let output = support::run_program(&exe, &[]);
    assert!(String::from_utf8_lossy(&output.stdout).contains("closed_loop: 0 failed checks"));
}

#[test]
fn a_caller_built_against_an_older_header_is_served() {
    let exe = support::build_c_program("old_caller", &["tests/c/old_caller.c"], &[]);
    let output = support::run_program(&exe, &[]);
    assert!(String::from_utf8_lossy(&output.stdout).contains("old_caller: 0 failed checks"));
}
