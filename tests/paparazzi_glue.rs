//! The Paparazzi glue (the C files of `paparazzi_module/modules/gvf_dcf/`) without a
//! Paparazzi checkout: compiled with the host C compiler (C99, `-Wall -Wextra -Wpedantic -Werror`)
//! against the stubs in `tests/paparazzi/include` (Paparazzi's API with its real signatures) and the
//! real header, linked with the release staticlib and run. The C programs check the handlers, the
//! settings and the flown formation themselves; this file also decodes, independently, every
//! pprzlink v2 frame the glue sent. The programs are built in variants: against the GVF message of
//! pprzlink 2025 (10 fields) and of older pprzlink (5 fields), and with or without Paparazzi's GVF
//! module loaded (its `gvf_control` and `gvf_ellipse_par`, which the glue then follows).

mod support;

use std::collections::BTreeMap;

/// The glue's files, as the module XML's `<makefile>` lists them (checked below).
const GLUE: [&str; 7] = [
    "paparazzi_module/modules/gvf_dcf/gvf_dcf_pprz.c",
    "paparazzi_module/modules/gvf_dcf/gvf_dcf_nav.c",
    "paparazzi_module/modules/gvf_dcf/gvf_dcf_control.c",
    "paparazzi_module/modules/gvf_dcf/gvf_dcf_datalink.c",
    "paparazzi_module/modules/gvf_dcf/gvf_dcf_settings.c",
    "paparazzi_module/modules/gvf_dcf/gvf_dcf_wind.c",
    "paparazzi_module/modules/gvf_dcf/gvf_dcf_telemetry.c",
];
const STUBS: &str = "tests/paparazzi/pprz_stub.c";
/// Strong definitions of the GVF module's globals: linked only into the "GVF module loaded" variant.
const GVF_MODULE: &str = "tests/paparazzi/gvf_module_stub.c";
/// Paparazzi's gvf_common module, in whichever layout the include path gives its header.
const GVF_COMMON: &str = "tests/paparazzi/gvf_common_stub.c";
/// The headers of Paparazzi's GVF layout since 2025 (gvf_common's low-level control, gvf_classic's
/// `nav/nav_ellipse.h`), put ahead of the older layout's on the include path.
const GVF2025_INCLUDES: &str = "tests/paparazzi/include-gvf2025";
/// What Paparazzi's fixed-wing firmware makefile defines.
const FIXED_WING: &str = "-DFIXEDWING_FIRMWARE=1";
const STX: u8 = 0x99;
const CLASS_TELEMETRY: u8 = 1;
const MSG_DCF_THETA: u8 = 254;
const MSG_GVF: u8 = 71;

/// A pprzlink v2 frame: STX, LEN (whole frame), SENDER, RECEIVER, CLASS | COMPONENT << 4, MSG_ID,
/// payload, CK_A, CK_B (sums over LEN .. last payload byte).
fn encode(
    sender: u8,
    receiver: u8,
    class: u8,
    component: u8,
    msg_id: u8,
    payload: &[u8],
) -> Vec<u8> {
    let len = u8::try_from(payload.len() + 8).expect("payload fits a frame");
    let mut frame = vec![
        STX,
        len,
        sender,
        receiver,
        (class & 0x0f) | (component << 4),
        msg_id,
    ];
    frame.extend_from_slice(payload);
    let (a, b) = checksum(&frame[1..]);
    frame.extend_from_slice(&[a, b]);
    frame
}

fn checksum(bytes: &[u8]) -> (u8, u8) {
    bytes.iter().fold((0u8, 0u8), |(a, b), &x| {
        let a = a.wrapping_add(x);
        (a, b.wrapping_add(a))
    })
}

#[derive(Debug, PartialEq)]
struct Frame {
    sender: u8,
    receiver: u8,
    class: u8,
    component: u8,
    msg_id: u8,
    payload: Vec<u8>,
}

fn decode(frame: &[u8]) -> Result<Frame, String> {
    if frame.len() < 8 || frame[0] != STX {
        return Err(format!("not a v2 frame: {frame:02x?}"));
    }
    if usize::from(frame[1]) != frame.len() {
        return Err(format!("LEN {} but {} bytes", frame[1], frame.len()));
    }
    let n = frame.len();
    let (a, b) = checksum(&frame[1..n - 2]);
    if (a, b) != (frame[n - 2], frame[n - 1]) {
        return Err(format!(
            "checksum {a:02x} {b:02x}, frame says {:02x} {:02x}",
            frame[n - 2],
            frame[n - 1]
        ));
    }
    Ok(Frame {
        sender: frame[2],
        receiver: frame[3],
        class: frame[4] & 0x0f,
        component: frame[4] >> 4,
        msg_id: frame[5],
        payload: frame[6..n - 2].to_vec(),
    })
}

fn hex(text: &str) -> Vec<u8> {
    (0..text.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&text[i..i + 2], 16).expect("hex byte"))
        .collect()
}

fn include_flags() -> Vec<String> {
    [
        "tests/paparazzi/include",
        "tests/paparazzi",
        "paparazzi_module/modules/gvf_dcf",
        "sim/model",
    ]
    .iter()
    .map(|dir| format!("-I{}", support::repo_path(dir).display()))
    .collect()
}

/// Builds `sources` with the stubs and the glue, runs the program and returns what it printed.
fn build_and_run(name: &str, sources: &[&str], defines: &[&str]) -> String {
    build_and_run_in(name, sources, defines, &[])
}

/// As `build_and_run`, with `first_includes` ahead of the stubs on the include path (the headers of
/// another Paparazzi layout).
fn build_and_run_in(
    name: &str,
    sources: &[&str],
    defines: &[&str],
    first_includes: &[&str],
) -> String {
    let mut flags: Vec<String> = first_includes
        .iter()
        .map(|dir| format!("-I{}", support::repo_path(dir).display()))
        .collect();
    flags.extend(include_flags());
    flags.push(FIXED_WING.to_string());
    flags.extend(defines.iter().map(|d| d.to_string()));
    let flags: Vec<&str> = flags.iter().map(String::as_str).collect();
    let mut all = sources.to_vec();
    all.push(STUBS);
    all.extend(GLUE);
    let exe = support::build_c_program_linked(name, &all, &flags, &["-lm", "-lc"]);
    let output = support::run_program(&exe, &[]);
    String::from_utf8(output.stdout).expect("UTF-8 output")
}

fn f32_at(payload: &[u8], at: usize) -> f32 {
    f32::from_le_bytes(payload[at..at + 4].try_into().expect("4 bytes"))
}

fn info_msgs(stdout: &str) -> Vec<&str> {
    stdout
        .lines()
        .filter(|l| l.starts_with("INFO_MSG "))
        .collect()
}

#[test]
fn pprzlink_v2_encoder_matches_the_notes_test_vector() {
    // A known frame: DCF_THETA from aircraft 5 to aircraft 7 with theta = 1.0.
    let frame = encode(
        5,
        7,
        CLASS_TELEMETRY,
        0,
        MSG_DCF_THETA,
        &1.0f32.to_le_bytes(),
    );
    assert_eq!(
        frame,
        [
            0x99, 0x0c, 0x05, 0x07, 0x01, 0xfe, 0x00, 0x00, 0x80, 0x3f, 0xd6, 0x00
        ]
    );
    let decoded = decode(&frame).expect("the vector decodes");
    assert_eq!((decoded.sender, decoded.receiver), (5, 7));
    assert_eq!(
        (decoded.class, decoded.component, decoded.msg_id),
        (1, 0, 254)
    );
    assert_eq!(decoded.payload, 1.0f32.to_le_bytes());

    let mut corrupt = frame.clone();
    corrupt[7] ^= 1;
    assert!(
        decode(&corrupt).is_err(),
        "a flipped payload bit fails the checksum"
    );
    assert!(decode(&frame[..11]).is_err(), "a short frame fails LEN");
}

#[test]
fn datalink_handlers_telemetry_and_settings_with_real_frames() {
    // Own id 2, k = 1 so that four neighbours fit the confinement bound and the fifth hits the table.
    let stdout = build_and_run(
        "pprz_glue_datalink",
        &["tests/paparazzi/test_datalink.c"],
        &["-DAC_ID=2", "-DDCF_GAIN_K=1.f", "-DPERIODIC_TELEMETRY=1"],
    );
    assert!(
        stdout.contains("test_datalink: all checks passed"),
        "{stdout}"
    );
    // Every refusal reached the ground: 2 registrations and 7 settings.
    let infos = info_msgs(&stdout);
    assert_eq!(infos.len(), 9, "INFO_MSG lines: {infos:#?}");
    assert!(infos[0].contains("DCF_REG_TABLE refused: GVF_DCF_STATUS_TABLE_FULL"));
    assert!(infos[1].contains("GVF_DCF_STATUS_INVALID_ID"));
    assert!(infos[3].contains("setting k refused: GVF_DCF_STATUS_CONFINEMENT"));
    assert!(infos[8].contains("setting broadtime refused: GVF_DCF_STATUS_INVALID_CONFIG"));
    // The module never flew: no GVF message (the program checks the count, this the frames).
    assert!(!stdout.lines().any(|l| l.starts_with("GVF ")), "{stdout}");
}

/// Runs tests/paparazzi/test_flight.c built against the GVF message of `gvf_fields` fields and checks
/// the DCF_THETA and GVF frames it printed.
fn flight_with_gvf_message(gvf_fields: usize) {
    let fields_define = format!("-DSTUB_PPRZLINK_GVF_FIELDS={gvf_fields}");
    let stdout = build_and_run(
        &format!("pprz_glue_flight_gvf{gvf_fields}"),
        &["tests/paparazzi/test_flight.c"],
        &["-DAC_ID=2", "-DPERIODIC_TELEMETRY=1", &fields_define],
    );
    assert!(
        stdout.contains("test_flight: all checks passed"),
        "{stdout}"
    );
    assert!(
        stdout.contains(&format!("gvf telemetry: {gvf_fields} fields")),
        "{stdout}"
    );

    let window = stdout
        .lines()
        .find_map(|l| l.strip_prefix("WINDOW "))
        .expect("the program prints its AUTO2 window");
    let bounds: Vec<u32> = window
        .split_whitespace()
        .map(|v| v.parse().expect("window bound"))
        .collect();
    let (start, end) = (bounds[0], bounds[1]);

    let mut by_receiver: BTreeMap<u8, Vec<(u32, f32)>> = BTreeMap::new();
    for line in stdout.lines().filter_map(|l| l.strip_prefix("TX ")) {
        let (time, frame) = line.split_once(' ').expect("TX <ms> <hex>");
        let time: u32 = time.parse().expect("time");
        let frame = decode(&hex(frame)).unwrap_or_else(|e| panic!("frame at {time} ms: {e}"));
        assert_eq!(frame.sender, 2, "sender is this aircraft");
        assert_eq!(
            (frame.class, frame.msg_id),
            (CLASS_TELEMETRY, MSG_DCF_THETA)
        );
        assert_eq!(frame.component, 0);
        let theta = f32::from_le_bytes(frame.payload[..4].try_into().expect("4 bytes"));
        assert_eq!(frame.payload.len(), 4);
        assert!(
            theta > -std::f32::consts::PI && theta <= std::f32::consts::PI,
            "theta {theta} wrapped"
        );
        assert!(
            (start..end).contains(&time),
            "DCF_THETA at {time} ms, outside AUTO2"
        );
        by_receiver
            .entry(frame.receiver)
            .or_default()
            .push((time, theta));
    }
    assert_eq!(
        by_receiver.keys().copied().collect::<Vec<_>>(),
        [1, 3],
        "sent to both neighbours, to no one else"
    );
    let expected: Vec<u32> = (start..end).step_by(200).collect();
    for (receiver, sent) in &by_receiver {
        let times: Vec<u32> = sent.iter().map(|&(t, _)| t).collect();
        assert_eq!(times, expected, "DCF_THETA times to {receiver}");
    }
    // Both neighbours get the same phase at the same tick.
    assert_eq!(by_receiver[&1], by_receiver[&3]);
    // The phase moves clockwise (s = +1): at 15 m/s on 80 m, -0.0375 rad per 200 ms.
    let sent = &by_receiver[&1];
    let last = &sent[sent.len() - 20..];
    for pair in last.windows(2) {
        let step = (pair[1].1 - pair[0].1 + std::f32::consts::PI)
            .rem_euclid(2.0 * std::f32::consts::PI)
            - std::f32::consts::PI;
        assert!(
            (step + 0.0375).abs() < 0.005,
            "phase step {step} rad in 200 ms at {} ms",
            pair[1].0
        );
    }

    check_gvf_frames(&stdout, gvf_fields);
}

/// The GVF frames test_flight.c prints: the standby ellipse (a 100 m, b 60 m, alpha 30 degrees around
/// (-150, 120)), sent at the tick it was flown and 100 and 200 ms later, with s = DCF_S = 1 and
/// ke = DCF_KE = 1; the 5-field message (error, traj, s, ke, p) or the 10-field one (error_n, n_norm,
/// t_norm, omega_d, omega after p).
fn check_gvf_frames(stdout: &str, gvf_fields: usize) {
    let mut times = Vec::new();
    let mut payloads = Vec::new();
    for line in stdout.lines().filter_map(|l| l.strip_prefix("GVF ")) {
        let (time, frame) = line.split_once(' ').expect("GVF <ms> <hex>");
        let time: u32 = time.parse().expect("time");
        let frame = decode(&hex(frame)).unwrap_or_else(|e| panic!("GVF frame at {time} ms: {e}"));
        assert_eq!(frame.sender, 2, "sender is this aircraft");
        assert_eq!((frame.class, frame.msg_id), (CLASS_TELEMETRY, MSG_GVF));
        times.push(time);
        payloads.push(frame.payload);
    }
    assert_eq!(times.len(), 3, "GVF frames: {times:?}");
    assert_eq!(
        times.windows(2).map(|w| w[1] - w[0]).collect::<Vec<_>>(),
        [100, 100],
        "sent at the tick and 100, 200 ms later"
    );
    // error (4), traj (1), s (1), ke (4), p (1 + 5 x 4), then 5 floats in the newer message
    let expected_len = if gvf_fields == 10 { 51 } else { 31 };
    let payload = &payloads[0];
    assert_eq!(
        payload.len(),
        expected_len,
        "{gvf_fields}-field GVF payload"
    );
    assert!(
        payloads.iter().all(|p| p == payload),
        "the same orbit in all three"
    );
    let error = f32_at(payload, 0);
    assert!(error.is_finite() && error.abs() < 0.1, "GVF error {error}");
    assert_eq!(payload[4], 1, "traj: ellipse");
    assert_eq!(payload[5] as i8, 1, "s");
    assert_eq!(f32_at(payload, 6), 1.0, "ke");
    assert_eq!(payload[10], 5, "p length");
    let p: Vec<f32> = (0..5).map(|i| f32_at(payload, 11 + 4 * i)).collect();
    assert_eq!(
        p,
        [-150.0, 120.0, 100.0, 60.0, 30f32.to_radians()],
        "p: xc, yc, a, b, alpha [rad] (the GVF module's unit: its GCS viewer turns by -alpha rad)"
    );
    if gvf_fields == 10 {
        let extra: Vec<f32> = (0..5).map(|i| f32_at(payload, 31 + 4 * i)).collect();
        assert!(extra.iter().all(|v| v.is_finite()), "{extra:?}");
        // t_norm = |n| of the ellipse's level set, never 0 off the centre
        assert!(extra[2] > 0.0, "t_norm {}", extra[2]);
    }
}

#[test]
fn flight_plan_function_flies_the_formation_and_broadcasts_every_broadtime() {
    flight_with_gvf_message(10);
}

#[test]
fn flight_and_gvf_telemetry_with_the_5_field_gvf_message_of_older_pprzlink() {
    flight_with_gvf_message(5);
}

/// tests/paparazzi/test_gvf_module.c with the airframe's DCF_KE = 2, DCF_KN = 3, DCF_S = -1.
fn gvf_module_program(linked: bool) -> String {
    let mut sources = vec!["tests/paparazzi/test_gvf_module.c"];
    if linked {
        sources.push(GVF_MODULE);
    }
    let variant = if linked {
        "-DSTUB_GVF_MODULE=1"
    } else {
        "-DSTUB_GVF_MODULE=0"
    };
    let stdout = build_and_run(
        if linked {
            "pprz_glue_gvf_module"
        } else {
            "pprz_glue_no_gvf_module"
        },
        &sources,
        &[
            "-DAC_ID=2",
            "-DDCF_KE=2.f",
            "-DDCF_KN=3.f",
            "-DDCF_S=-1",
            "-DPERIODIC_TELEMETRY=1",
            variant,
        ],
    );
    assert!(
        stdout.contains("test_gvf_module: all checks passed"),
        "{stdout}"
    );
    stdout
}

#[test]
fn with_the_gvf_module_its_gains_and_direction_fly_and_a_refusal_is_reported_once() {
    let stdout = gvf_module_program(true);
    assert!(stdout.contains("GVF module: linked"), "{stdout}");
    // Six refused sets (s = 0 twice, ke -1, ke 101 twice, kn NaN) over hundreds of calls: six
    // reports, the last one for the NaN.
    let infos = info_msgs(&stdout);
    assert_eq!(infos.len(), 6, "INFO_MSG lines: {infos:#?}");
    assert!(
        infos[..5].iter().all(
            |l| l.ends_with("gvf_dcf: GVF module gains refused: GVF_DCF_STATUS_INVALID_CONFIG")
        ),
        "{infos:#?}"
    );
    assert!(
        infos[5].ends_with("gvf_dcf: GVF module gains refused: GVF_DCF_STATUS_NOT_FINITE"),
        "{infos:#?}"
    );
}

#[test]
fn without_the_gvf_module_the_airframe_gains_and_the_settings_fly() {
    let stdout = gvf_module_program(false);
    assert!(stdout.contains("GVF module: not linked"), "{stdout}");
    assert!(info_msgs(&stdout).is_empty(), "{stdout}");
}

#[test]
fn glue_compiles_without_periodic_telemetry_and_with_upstream_broad_time() {
    let configurations: [(&str, &[&str]); 3] = [
        (
            "notelemetry",
            &["-DPERIODIC_TELEMETRY=0", "-DDCF_BROAD_TIME=300"],
        ),
        (
            "nogvf_telemetry",
            &["-DPERIODIC_TELEMETRY=1", "-DDCF_SEND_GVF_TELEMETRY=FALSE"],
        ),
        (
            "gvf5_nogvf_telemetry",
            &[
                "-DPERIODIC_TELEMETRY=1",
                "-DDCF_SEND_GVF_TELEMETRY=FALSE",
                "-DSTUB_PPRZLINK_GVF_FIELDS=5",
            ],
        ),
    ];
    for (name, defines) in configurations {
        let mut flags = vec![FIXED_WING];
        flags.extend_from_slice(defines);
        let (ok, messages) = compile_glue(name, &[], &flags);
        assert!(ok, "{name}: {messages}");
    }
}

/// tests/paparazzi/test_gvf_common.c in one GVF layout: `layout_2025` puts the 2025 headers first;
/// `gvf_module` links the GVF module too. Checks that the program passed and saw that layout.
fn gvf_common_program(layout_2025: bool, gvf_module: bool) {
    let mut sources = vec!["tests/paparazzi/test_gvf_common.c", GVF_COMMON];
    if gvf_module {
        sources.push(GVF_MODULE);
    }
    let mut defines = vec![
        "-DAC_ID=2",
        "-DPERIODIC_TELEMETRY=1",
        "-DSTUB_GVF_COMMON=1",
        if gvf_module {
            "-DSTUB_GVF_MODULE=1"
        } else {
            "-DSTUB_GVF_MODULE=0"
        },
    ];
    let mut first = vec![];
    if layout_2025 {
        defines.push("-DSTUB_GVF_LAYOUT_2025");
        first.push(GVF2025_INCLUDES);
    }
    let name = format!(
        "pprz_glue_gvf_common_{}{}",
        if layout_2025 { "2025" } else { "older" },
        if gvf_module { "_gvf_module" } else { "" }
    );
    let stdout = build_and_run_in(&name, &sources, &defines, &first);
    let layout = if layout_2025 {
        "layout: gvf_common with the low-level control"
    } else {
        "layout: gvf_common without the low-level control"
    };
    assert!(stdout.contains(layout), "{stdout}");
    assert!(
        stdout.contains("test_gvf_common: all checks passed"),
        "{stdout}"
    );
}

#[test]
fn older_gvf_layout_the_glue_flies_the_roll_and_keeps_gvf_common_current() {
    gvf_common_program(false, false);
}

#[test]
fn gvf_layout_since_2025_the_roll_flies_through_gvf_common_with_its_roll_gain() {
    gvf_common_program(true, false);
}

#[test]
fn gvf_layout_since_2025_with_gvf_classic_its_gains_are_followed() {
    gvf_common_program(true, true);
}

/// Compiles the glue's files alone (`-c`, each to its object) with `first_includes` ahead of the
/// stubs and `flags`; returns whether every file compiled, and the compiler's messages.
fn compile_glue(name: &str, first_includes: &[&str], flags: &[&str]) -> (bool, String) {
    let dir = support::scratch_dir("c-programs");
    let mut ok = true;
    let mut messages = String::new();
    for source in GLUE {
        let stem = std::path::Path::new(source)
            .file_stem()
            .and_then(|s| s.to_str())
            .expect("a file name");
        let out = dir.join(format!("{stem}_{name}.o"));
        let mut command = support::c_compiler().to_command();
        command.args(support::C_FLAGS);
        for dir in first_includes {
            command.arg(format!("-I{}", support::repo_path(dir).display()));
        }
        command
            .args(include_flags())
            .arg(format!("-I{}", support::repo_path("include").display()))
            .args(flags)
            .arg("-c")
            .arg(support::repo_path(source))
            .arg("-o")
            .arg(&out);
        let output = command.output().expect("run the C compiler");
        ok &= output.status.success();
        messages.push_str(&String::from_utf8_lossy(&output.stderr));
    }
    (ok, messages)
}

#[test]
fn the_module_xml_builds_exactly_the_glue_files() {
    let xml = std::fs::read_to_string(support::repo_path(
        "paparazzi_module/modules/gvf_dcf/gvf_dcf.xml",
    ))
    .expect("the module XML");
    let (_, makefile) = xml
        .split_once(r#"<makefile target="ap|nps">"#)
        .expect("the module's common makefile section");
    let (makefile, _) = makefile.split_once("</makefile>").expect("its end");
    let listed: Vec<String> = makefile
        .split(r#"<file name=""#)
        .skip(1)
        .map(|rest| rest.split_once('"').expect("a closing quote").0.to_string())
        .collect();
    let glue: Vec<String> = GLUE
        .iter()
        .map(|path| path.rsplit_once('/').expect("a folder").1.to_string())
        .collect();
    assert_eq!(listed, glue, "the XML's sources and the tests' differ");
    let mut on_disk: Vec<String> =
        std::fs::read_dir(support::repo_path("paparazzi_module/modules/gvf_dcf"))
            .expect("the module folder")
            .map(|entry| {
                entry
                    .expect("an entry")
                    .file_name()
                    .to_string_lossy()
                    .into_owned()
            })
            .filter(|name| name.ends_with(".c"))
            .collect();
    on_disk.sort();
    let mut sorted = glue.clone();
    sorted.sort();
    assert_eq!(
        on_disk, sorted,
        "a C file of the module folder is not built"
    );
}

/// Compiles the glue as Paparazzi's rover firmware would (`include-rover` after `first_includes`,
/// `ROVER_FIRMWARE`).
fn compile_for_rover(name: &str, first_includes: &[&str], defines: &[&str]) -> (bool, String) {
    let mut includes = first_includes.to_vec();
    includes.push("tests/paparazzi/include-rover");
    let mut flags = vec!["-DROVER_FIRMWARE=1", "-DAC_ID=41", "-DPERIODIC_TELEMETRY=1"];
    flags.extend_from_slice(defines);
    compile_glue(&format!("rover_{name}"), &includes, &flags)
}

#[test]
fn rover_glue_compiles_on_both_gvf_layouts_and_refuses_a_rover_without_gvf_common() {
    let (ok, messages) = compile_for_rover("older", &[], &["-DSTUB_GVF_COMMON=1"]);
    assert!(ok, "older layout: {messages}");
    let (ok, messages) = compile_for_rover(
        "2025",
        &[GVF2025_INCLUDES],
        &["-DSTUB_GVF_COMMON=1", "-DSTUB_GVF_LAYOUT_2025"],
    );
    assert!(ok, "2025 layout: {messages}");
    let (ok, messages) = compile_for_rover("no_gvf_common", &[], &["-DSTUB_GVF_COMMON=0"]);
    assert!(!ok, "a rover without gvf_common compiled");
    assert!(
        messages.contains("add the module gvf_common to the airframe"),
        "{messages}"
    );
}
