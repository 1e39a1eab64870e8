//! The ellipse phase of the library against the table the ground tools are tested with
//! (`paparazzi_module/tools/testdata/ellipse_phase.txt`, also read by `test_dcf_flight.py`): the NPS
//! flight's errors (`dcf_flight.py export`) are judged on the phase the aircraft fly by.

use gvf_dcf::ClosedCurve;
use gvf_dcf::curve::EllipseFamily;
use nalgebra::Vector2;

const TABLE: &str = include_str!("../paparazzi_module/tools/testdata/ellipse_phase.txt");

/// Given the table's points, when the library computes each phase, then it is the table's to
/// 0.01 deg (the Python tool integrates the arc length finely, the library tabulates it at 64 nodes).
#[test]
fn the_library_phase_is_the_ground_tools_phase() {
    let mut worst_deg = 0.0f64;
    let mut rows = 0;
    for line in TABLE
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
    {
        let v: Vec<f64> = line
            .split_whitespace()
            .map(|x| x.parse().expect("a number"))
            .collect();
        assert_eq!(v.len(), 5, "row {line:?}");
        let family = EllipseFamily::new(v[0] as f32, (v[1] as f32).to_radians())
            .unwrap_or_else(|| panic!("family of row {line:?} refused"));
        let phase_deg =
            f64::from(family.phase_rad(Vector2::new(v[2] as f32, v[3] as f32))).to_degrees();
        let diff_deg = (phase_deg - v[4] + 540.0).rem_euclid(360.0) - 180.0;
        assert!(
            diff_deg.abs() < 0.01,
            "aspect {} alpha {} deg at ({}, {}): library {phase_deg:.4} deg, table {:.4} deg",
            v[0],
            v[1],
            v[2],
            v[3],
            v[4]
        );
        worst_deg = worst_deg.max(diff_deg.abs());
        rows += 1;
    }
    assert!(rows >= 100, "only {rows} rows read");
    println!("{rows} points, worst difference {worst_deg:.5} deg");
}
