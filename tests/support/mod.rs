//! Shared helpers of the integration tests: paths, the C compilers (through the `cc` crate), the real
//! release staticlib, and building and running C programs against it.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

/// Warnings every C test is built with.
pub const C_FLAGS: &[&str] = &["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror"];

/// `path` inside the repository.
pub fn repo_path(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn build(cpp: bool) -> cc::Build {
    let mut build = cc::Build::new();
    build
        .cpp(cpp)
        .target(env!("GVF_DCF_TARGET"))
        .host(env!("GVF_DCF_TARGET"))
        .opt_level(1)
        .cargo_metadata(false)
        .cargo_warnings(false)
        .warnings(false);
    build
}

/// The host C compiler, as the `cc` crate finds it (it honours `CC` and `CFLAGS`).
pub fn c_compiler() -> cc::Tool {
    build(false).get_compiler()
}

/// The host C++ compiler (`CXX`).
pub fn cxx_compiler() -> cc::Tool {
    build(true).get_compiler()
}

/// Scratch folder for the integration tests' build products.
pub fn scratch_dir(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::create_dir_all(&dir).expect("create a scratch folder");
    dir
}

/// The real release staticlib, `libgvf_dcf.a`, exactly as it ships (no `std` feature, release
/// profile, fat LTO), built once per test process into its own target folder from the staticlib
/// crate (`staticlib/`), as Paparazzi's cargo step builds it.
pub fn staticlib() -> &'static Path {
    static LIB: OnceLock<PathBuf> = OnceLock::new();
    LIB.get_or_init(|| {
        let target_dir = repo_path("target/c-abi");
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let status = Command::new(cargo)
            .current_dir(repo_path(""))
            .args([
                "build",
                "--release",
                "-p",
                "gvf_dcf_staticlib",
                "--quiet",
                "--target-dir",
            ])
            .arg(&target_dir)
            .status()
            .expect("run cargo build for the staticlib");
        assert!(status.success(), "building the release staticlib failed");
        target_dir.join("release/libgvf_dcf.a")
    })
}

/// Compiles the C `sources` (paths inside the repository) with [`C_FLAGS`] plus `extra_flags`, with
/// `include/` on the include path, links them with the release staticlib (the C library first, see
/// [`build_c_program_linked`]), and returns the executable's path.
pub fn build_c_program(name: &str, sources: &[&str], extra_flags: &[&str]) -> PathBuf {
    build_c_program_linked(name, sources, extra_flags, &["-lm", "-lc"])
}

/// Runs a built program with `args` and returns its output, failing with everything it printed if it
/// exits non-zero.
pub fn run_program(exe: &Path, args: &[&str]) -> Output {
    let output = Command::new(exe)
        .args(args)
        .output()
        .expect("run the C program");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    print!("{text}");
    assert!(
        output.status.success(),
        "{} failed ({}):\n{text}",
        exe.display(),
        output.status
    );
    output
}

/// Like [`build_c_program`], with `pre_lib_flags` on the link line before the staticlib. Programs
/// that call the C library's `memset`/`memcpy`/`strlen` pass `["-lm", "-lc"]`: the host staticlib
/// carries its own weak copies of those, and the first archive on the line wins (the same rule the
/// ARM link follows, see docs/flight-processor.md).
pub fn build_c_program_linked(
    name: &str,
    sources: &[&str],
    extra_flags: &[&str],
    pre_lib_flags: &[&str],
) -> PathBuf {
    let exe = scratch_dir("c-programs").join(name);
    let mut command = c_compiler().to_command();
    command
        .args(C_FLAGS)
        .args(extra_flags)
        .arg("-I")
        .arg(repo_path("include"))
        // The aircraft model the simulator flies too.
        .arg("-I")
        .arg(repo_path("sim/model"));
    for source in sources {
        command.arg(repo_path(source));
    }
    command
        .args(pre_lib_flags)
        .arg(staticlib())
        .args(["-lm", "-o"])
        .arg(&exe);
    let output = command.output().expect("run the C compiler");
    assert!(
        output.status.success(),
        "compiling {sources:?} failed:\n{}{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    exe
}
