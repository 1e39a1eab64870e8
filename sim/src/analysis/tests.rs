use super::{
    MIN_E_FOLDS, Mode, ModeDecay, SettleStatus, confinement_start, log_linear_fit, measure_mode,
    settled_from, settling,
};
use crate::graph::Eigenspace;

#[test]
fn fit_recovers_an_exponential() {
    let t: Vec<f64> = (0..100).map(|i| i as f64 * 0.5).collect();
    let y: Vec<f64> = t.iter().map(|t| 30.0 * (-0.05 * t).exp()).collect();
    let (b, r2) = log_linear_fit(&t, &y).unwrap();
    assert!((b + 0.05).abs() < 1e-9 && r2 > 0.999);
}

/// One mode measured from amplitudes `y` sampled at 10 Hz, every aircraft on its curve from
/// the first sample, the window from 60 down to 2 degrees.
fn mode_of(y: impl Fn(f64) -> f64, duration_s: f64) -> ModeDecay {
    let t: Vec<f64> = (0..(duration_s * 10.0) as usize)
        .map(|i| i as f64 * 0.1)
        .collect();
    let y: Vec<f64> = t.iter().map(|&t| y(t)).collect();
    let space = Eigenspace {
        lambda: 1.0,
        basis: vec![vec![1.0]],
    };
    measure_mode(Mode::Slow, &space, 0.01, &t, &y, Some(0), (60.0, 2.0))
}

/// A positive wiggle between `a / 2` and `3 a / 2`, standing in for the settled noise `[deg]`.
fn wiggle(a: f64, t: f64) -> f64 {
    a * (1.0 + 0.5 * (0.21 * t).sin())
}

#[test]
fn an_excited_mode_is_measured_against_its_prediction() {
    let m = mode_of(|t| 40.0 * (-0.01 * t).exp() + wiggle(0.5, t), 900.0);
    assert!(m.excited, "{m:?}");
    let floor = m.noise_floor_deg.unwrap();
    assert!((0.4..1.0).contains(&floor), "floor {floor}");
    assert_eq!(
        m.fit_lower_deg, 2.0,
        "fit_lower_deg is above twice the floor"
    );
    assert!(m.e_folds.unwrap() > 2.5);
    let ratio = m.rate_ratio.unwrap();
    assert!((ratio - 1.0).abs() < 0.1, "ratio {ratio}");
}

#[test]
fn a_mode_that_rises_first_is_fitted_from_its_peak() {
    // Up to 30 degrees in 50 s (fed by another mode), then down at 0.02 1/s.
    let m = mode_of(
        |t| {
            if t < 50.0 {
                3.0 + 27.0 * t / 50.0
            } else {
                30.0 * (-0.02 * (t - 50.0)).exp()
            }
        },
        400.0,
    );
    let fit = m.rate_fit.unwrap();
    assert!((fit.start_s - 50.0).abs() < 0.2, "{fit:?}");
    assert!((fit.rate_per_s - 0.02).abs() < 1e-6, "{fit:?}");
    assert!((m.rate_ratio.unwrap() - 2.0).abs() < 1e-3);
}

#[test]
fn a_mode_lost_in_the_noise_is_not_measured() {
    // 6 degrees decaying on a floor of about 2: less than one e-fold above twice the floor.
    let m = mode_of(|t| 6.0 * (-0.01 * t).exp() + wiggle(2.0, t), 900.0);
    assert!(!m.excited, "{m:?}");
    assert!(m.fit_lower_deg > 3.5, "{m:?}");
    assert!(m.e_folds.unwrap() < MIN_E_FOLDS);
    assert_eq!(
        (m.measured_rate_per_s, m.rate_ratio, m.rate_fit),
        (None, None, None)
    );
    assert!(
        m.describe().contains("not excited enough"),
        "{}",
        m.describe()
    );
    // The same start with a quiet floor is measured.
    let quiet = mode_of(|t| 6.0 * (-0.01 * t).exp() + wiggle(0.05, t), 900.0);
    assert!(quiet.excited, "{quiet:?}");
}

#[test]
fn settling_needs_the_dwell_and_the_end() {
    let t: Vec<f64> = (0..=6000).map(|i| i as f64 * 0.1).collect();
    // Into the band at 595 s of 600: not settled with a 60 s dwell, though the last stretch
    // reaches the end.
    let late = settling(&t, |i| t[i] >= 595.0, 60.0, 0);
    assert_eq!(late.status, SettleStatus::NotSettled);
    assert_eq!(late.settle_time_s, None);
    assert_eq!(late.band_entry_s, Some(595.0));
    // With a 5 s dwell the same run settles at 595 s.
    let short = settling(&t, |i| t[i] >= 595.0, 5.0, 0);
    assert_eq!(short.status, SettleStatus::Settled);
    assert_eq!(short.settle_time_s, Some(595.0));
    // In the band from the first sample: reported as such.
    let always = settling(&t, |_| true, 60.0, 0);
    assert_eq!(always.status, SettleStatus::InBandFromStart);
    assert!(always.started_in_band);
    // Into the band at 0.1 s, before the last aircraft reached the disc at 20 s: nothing
    // settled either.
    let early = settling(&t, |i| t[i] >= 0.1, 60.0, 200);
    assert_eq!(early.status, SettleStatus::InBandFromStart);
    assert!(!early.started_in_band);
    assert_eq!(
        settling(&t, |i| t[i] >= 30.0, 60.0, 200).status,
        SettleStatus::Settled
    );
    // Out at the end: not settled, no entry.
    let out = settling(&t, |i| t[i] < 300.0, 60.0, 0);
    assert_eq!(
        (out.status, out.band_entry_s, out.started_in_band),
        (SettleStatus::NotSettled, None, true)
    );
    // In at the start, out, back in at 100 s: settled at 100 s, started in the band.
    let back = settling(&t, |i| !(10.0..100.0).contains(&t[i]), 60.0, 0);
    assert_eq!(back.status, SettleStatus::Settled);
    assert_eq!(back.settle_time_s, Some(100.0));
}

#[test]
fn confinement_starts_after_the_inbound_leg() {
    // In from 200 m, crossing a 150 m disc at sample 5, down to 80 m, out to 90 m, back.
    let d = [
        200.0, 190.0, 180.0, 170.0, 160.0, 150.0, 120.0, 90.0, 80.0, 85.0, 90.0, 85.0,
    ];
    assert_eq!(confinement_start(d.len(), 150.0, |i| d[i]), Some(8));
    assert_eq!(confinement_start(d.len(), 100.0, |i| d[i]), Some(8));
    assert_eq!(confinement_start(d.len(), 50.0, |i| d[i]), None);
}

#[test]
fn settled_from_finds_the_last_entry() {
    let v = [20.0, 5.0, 12.0, 4.0, 3.0];
    assert_eq!(settled_from(v.len(), |i| v[i] <= 10.0), Some(3));
    let w = [5.0, 20.0];
    assert_eq!(settled_from(w.len(), |i| w[i] <= 10.0), None);
}
