use super::draw::{clip, wrap};

#[test]
fn clipping_keeps_series_inside_and_breaks_wraps() {
    let pts = [
        (0.0, 0.0),
        (1.0, 30.0),
        (2.0, 10.0),
        (3.0, 179.0),
        (4.0, -179.0),
    ];
    let segs = clip(&pts, -20.0, 20.0, 180.0);
    assert!(
        segs.iter()
            .flatten()
            .all(|(_, y)| (-20.0..=20.0).contains(y)),
        "{segs:?}"
    );
    // Out at 20 between samples 0 and 1, back in between 1 and 2, out again towards 179.
    assert_eq!(segs.len(), 2, "{segs:?}");
    assert_eq!(segs[1][0], (1.5, 20.0));
    assert!((segs[0][1].0 - 2.0 / 3.0).abs() < 1e-12);
    // The +-180 wrap between samples 3 and 4 draws nothing across the full panel.
    let full = clip(&pts, -180.0, 180.0, 180.0);
    assert!(
        full.iter().all(|s| s.iter().all(|p| p.0 <= 3.0)),
        "{full:?}"
    );
}

#[test]
fn labels_wrap_at_spaces() {
    assert_eq!(wrap("a bb ccc", 4), vec!["a bb", "ccc"]);
    assert_eq!(wrap("", 4), vec![""]);
}
