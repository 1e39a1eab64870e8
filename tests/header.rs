//! The checked-in C header is exactly what cbindgen generates from the sources, and it compiles on its
//! own as C99 and as C++ with every warning an error.
//!
//! Regenerate it with `scripts/regenerate-header` (which runs this test with
//! `GVF_DCF_REGENERATE_HEADER=1`).

mod support;

use std::path::Path;

fn generated_header() -> String {
    let crate_dir = env!("CARGO_MANIFEST_DIR");
    let config = cbindgen::Config::from_file(Path::new(crate_dir).join("cbindgen.toml"))
        .expect("cbindgen.toml parses");
    let bindings = cbindgen::Builder::new()
        .with_crate(crate_dir)
        .with_config(config)
        .generate()
        .expect("cbindgen generates the header");
    let mut bytes = Vec::new();
    bindings.write(&mut bytes);
    String::from_utf8(bytes).expect("the header is UTF-8")
}

#[test]
fn checked_in_header_matches_the_sources() {
    let path = support::repo_path("include/gvf_dcf.h");
    let generated = generated_header();
    if std::env::var_os("GVF_DCF_REGENERATE_HEADER").is_some() {
        std::fs::write(&path, &generated).expect("write include/gvf_dcf.h");
        return;
    }
    let checked_in = std::fs::read_to_string(&path).unwrap_or_default();
    if checked_in != generated {
        let first_difference = checked_in
            .lines()
            .zip(generated.lines())
            .position(|(a, b)| a != b)
            .map_or_else(
                || "in length".to_string(),
                |line| format!("at line {}", line + 1),
            );
        panic!(
            "include/gvf_dcf.h is out of date with the Rust sources (first difference {first_difference}).\n\
             Regenerate it with `scripts/regenerate-header` and commit the result."
        );
    }
}

#[test]
fn header_compiles_alone_as_c99_and_cpp() {
    let include = support::repo_path("include");
    for (language, standard, compiler) in [
        ("c", "-std=c99", support::c_compiler()),
        ("c++", "-std=c++11", support::cxx_compiler()),
    ] {
        let output = compiler
            .to_command()
            .args([
                "-x",
                language,
                standard,
                "-Wall",
                "-Wextra",
                "-Wpedantic",
                "-Werror",
                "-fsyntax-only",
            ])
            .arg("-I")
            .arg(&include)
            .arg(support::repo_path("tests/c/header_alone.c"))
            .output()
            .expect("run the C compiler");
        assert!(
            output.status.success(),
            "the header does not compile alone as {language}:\n{}",
            String::from_utf8_lossy(&output.stderr)
        );
    }
}

/// The names a C translation unit sees from the header: every macro, type and function it defines,
/// taken from the lines outside comments (cbindgen's layout: `#define NAME`, `typedef ... NAME;`,
/// `typedef struct NAME {`, and declarations `type NAME(...` at the start of a line).
fn defined_names(header: &str) -> Vec<String> {
    fn ident_before(s: &str, end: usize) -> String {
        s[..end]
            .trim_end()
            .rsplit(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .next()
            .unwrap_or_default()
            .to_string()
    }
    let mut names = Vec::new();
    let mut in_block_comment = false;
    for line in header.lines() {
        let trimmed = line.trim_start();
        if in_block_comment {
            in_block_comment = !trimmed.contains("*/");
            continue;
        }
        if trimmed.starts_with("/*") {
            in_block_comment = !trimmed.contains("*/");
            continue;
        }
        if trimmed.starts_with("//") || trimmed.is_empty() {
            continue;
        }
        if let Some(rest) = trimmed.strip_prefix("#define ") {
            names.push(
                rest.split_whitespace()
                    .next()
                    .unwrap_or_default()
                    .to_string(),
            );
        } else if trimmed.starts_with("typedef ") {
            if let Some(brace) = trimmed.find('{') {
                names.push(ident_before(trimmed, brace));
            } else if let Some(semi) = trimmed.find(';') {
                names.push(ident_before(trimmed, semi));
            }
        } else if trimmed.starts_with("} ") && trimmed.ends_with(';') {
            names.push(ident_before(trimmed, trimmed.len() - 1));
        } else if !line.starts_with(' ')
            && !trimmed.starts_with('#')
            && !trimmed.starts_with("extern")
            && let Some(paren) = trimmed.find('(')
        {
            names.push(ident_before(trimmed, paren));
        }
    }
    names
}

#[test]
fn every_name_the_header_defines_carries_the_prefix() {
    let header = std::fs::read_to_string(support::repo_path("include/gvf_dcf.h")).expect("header");
    let names = defined_names(&header);
    // The header has about 30 macros, a dozen types and as many functions: a parser that found
    // (nearly) nothing would make this test pass vacuously.
    assert!(
        names.len() > 50,
        "found only {} names: {names:?}",
        names.len()
    );
    for required in [
        "GVF_DCF_H",
        "GVF_DCF_STATUS_OK",
        "gvf_dcf_state",
        "gvf_dcf_step",
        "gvf_dcf_status",
    ] {
        assert!(
            names.iter().any(|n| n == required),
            "{required} not found among {names:?}"
        );
    }
    let bad: Vec<&String> = names
        .iter()
        .filter(|n| !(n.starts_with("gvf_dcf_") || n.starts_with("GVF_DCF_")))
        .collect();
    assert!(
        bad.is_empty(),
        "names without the gvf_dcf_ / GVF_DCF_ prefix in include/gvf_dcf.h: {bad:?}"
    );
}

#[test]
fn the_prefix_check_catches_an_unprefixed_name() {
    let names = defined_names(
        "#define MAX_WIND_MPS 50.0\ntypedef struct wind {\n  float x;\n} wind;\nvoid step(void);\n",
    );
    assert_eq!(names, ["MAX_WIND_MPS", "wind", "wind", "step"]);
}

#[test]
fn the_header_speaks_c_not_rust() {
    // Doc comments come from the Rust sources; a C reader cannot resolve Rust paths or constants.
    let header = std::fs::read_to_string(support::repo_path("include/gvf_dcf.h")).expect("header");
    for (number, line) in header.lines().enumerate() {
        for rust in [
            "::", "Self", "Option<", "Result<", "&mut ", "u32::", "f32::",
        ] {
            assert!(
                !line.contains(rust),
                "include/gvf_dcf.h:{}: Rust syntax `{rust}` in `{}`",
                number + 1,
                line.trim()
            );
        }
    }
}
