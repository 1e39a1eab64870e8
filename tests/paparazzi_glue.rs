//! The Paparazzi glue (`paparazzi_module/modules/gvf_dcf/gvf_dcf_pprz.c`) without a
//! Paparazzi checkout: compiled with the host C compiler (C99, `-Wall -Wextra -Wpedantic -Werror`)
//! against the stubs in `tests/paparazzi/include` (Paparazzi's API with its real signatures) and the
//! real header, linked with the release staticlib and run. The C programs check the handlers, the
//! settings and the flown formation themselves; this file also decodes, independently, every
//! pprzlink v2 frame the glue sent.

mod support;

use std::collections::BTreeMap;

const GLUE: &str = "paparazzi_module/modules/gvf_dcf/gvf_dcf_pprz.c";
const STUBS: &str = "tests/paparazzi/pprz_stub.c";
const STX: u8 = 0x99;
const CLASS_TELEMETRY: u8 = 1;
const MSG_DCF_THETA: u8 = 254;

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
    ]
    .iter()
    .map(|dir| format!("-I{}", support::repo_path(dir).display()))
    .collect()
}

fn build_and_run(name: &str, test_source: &str, defines: &[&str]) -> String {
    let mut flags = include_flags();
    flags.extend(defines.iter().map(|d| d.to_string()));
    let flags: Vec<&str> = flags.iter().map(String::as_str).collect();
    let exe =
        support::build_c_program_linked(name, &[test_source, STUBS, GLUE], &flags, &["-lm", "-lc"]);
    let output = support::run_program(&exe, &[]);
    String::from_utf8(output.stdout).expect("UTF-8 output")
}

#[test]
fn pprzlink_v2_encoder_matches_the_notes_test_vector() {
    // NOTES.md: DCF_THETA from aircraft 5 to aircraft 7 with theta = 1.0.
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
        "tests/paparazzi/test_datalink.c",
        &["-DAC_ID=2", "-DDCF_GAIN_K=1.f", "-DPERIODIC_TELEMETRY=1"],
    );
    assert!(
        stdout.contains("test_datalink: all checks passed"),
        "{stdout}"
    );
    // Every refusal reached the ground: 2 registrations and 6 settings.
    let infos: Vec<&str> = stdout
        .lines()
        .filter(|l| l.starts_with("INFO_MSG "))
        .collect();
    assert_eq!(infos.len(), 8, "INFO_MSG lines: {infos:#?}");
    assert!(infos[0].contains("DCF_REG_TABLE refused: GVF_DCF_STATUS_TABLE_FULL"));
    assert!(infos[1].contains("GVF_DCF_STATUS_INVALID_ID"));
    assert!(infos[3].contains("setting k refused: GVF_DCF_STATUS_CONFINEMENT"));
}

#[test]
fn flight_plan_function_flies_the_formation_and_broadcasts_every_broadtime() {
    let stdout = build_and_run(
        "pprz_glue_flight",
        "tests/paparazzi/test_flight.c",
        &["-DAC_ID=2", "-DPERIODIC_TELEMETRY=1"],
    );
    assert!(
        stdout.contains("test_flight: all checks passed"),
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
}

#[test]
fn glue_compiles_without_periodic_telemetry_and_with_upstream_broad_time() {
    let out = support::scratch_dir("c-programs").join("gvf_dcf_pprz_notelemetry.o");
    let mut command = support::c_compiler().to_command();
    command
        .args(support::C_FLAGS)
        .args(include_flags())
        .arg(format!("-I{}", support::repo_path("include").display()))
        .args(["-DPERIODIC_TELEMETRY=0", "-DDCF_BROAD_TIME=300", "-c"])
        .arg(support::repo_path(GLUE))
        .arg("-o")
        .arg(&out);
    let output = command.output().expect("run the C compiler");
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}
