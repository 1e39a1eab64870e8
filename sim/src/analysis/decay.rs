//! The decay of the edge errors: the log-linear fit of the error norm, and each eigenspace's
//! mode fitted against its own prediction.

use serde::Serialize;

use crate::graph::{Analysis, Eigenspace};
use crate::scenario::Scenario;
use crate::shape::Track;
use crate::sim::Trace;

/// A log-linear fit of the error norm.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RateFit {
    /// Measured rate, minus the slope of `ln |e|` `[1/s]`.
    pub rate_per_s: f64,
    /// Window start `[s]`.
    pub start_s: f64,
    /// Window end `[s]`.
    pub end_s: f64,
    /// Samples in the window.
    pub samples: usize,
    /// Coefficient of determination of the fit.
    pub r_squared: f64,
}

/// A mode is measured only when its amplitude can fall at least this many e-folds (`ln` of the ratio
/// of the amplitude at the window's start to the window's lower end) before the noise floor.
pub const MIN_E_FOLDS: f64 = 1.0;

/// A mode's fit window ends where its amplitude falls below this multiple of its noise floor (or
/// `fit_lower_deg`, whichever is higher): below it the amplitude is mostly GPS noise and lost
/// messages, not decay.
pub const FLOOR_FACTOR: f64 = 2.0;

/// A mode's noise floor is measured only over at least this long a stretch after it first fell
/// below `fit_lower_deg` (a few GPS correlation times would be better; the runs are 10 to 15
/// minutes) `[s]`.
pub const FLOOR_MIN_S: f64 = 30.0;

/// Which eigenspace of `B^T B`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// The smallest eigenvalue: the slowest mode, the paper's predicted rate.
    Slow,
    /// The largest eigenvalue: the fastest mode.
    Fast,
}

impl Mode {
    /// `slow`, `fast` (as in `summary.json`).
    pub fn as_str(self) -> &'static str {
        match self {
            Mode::Slow => "slow",
            Mode::Fast => "fast",
        }
    }
}

/// The measured decay of one error mode: the norm of the projection of the edge errors onto an
/// eigenspace of `B^T B`, fitted like the error norm, beside its own prediction.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModeDecay {
    /// Which mode.
    pub mode: Mode,
    /// Its eigenvalue of `B^T B`.
    pub lambda: f64,
    /// Dimension of its eigenspace.
    pub multiplicity: usize,
    /// `k v lambda / (r L)` `[1/s]`.
    pub predicted_rate_per_s: f64,
    /// RMS of the mode's amplitude from its first sample below `fit_lower_deg` (of the scenario)
    /// after its peak to the end of the run; `null` when that is shorter than `FLOOR_MIN_S` or never
    /// happens `[deg]`.
    pub noise_floor_deg: Option<f64>,
    /// Lower end of the fit window: `fit_lower_deg` or `FLOOR_FACTOR` times the noise floor,
    /// whichever is higher `[deg]`.
    pub fit_lower_deg: f64,
    /// The amplitude when the fit window opens: its largest value at most `fit_upper_deg` from the
    /// first sample with every aircraft on its curve on; `null` if never `[deg]`.
    pub start_amplitude_deg: Option<f64>,
    /// `ln(start_amplitude_deg / fit_lower_deg)`: how far the mode can decay above the floor;
    /// `null` if the window never opens.
    pub e_folds: Option<f64>,
    /// `e_folds >= MIN_E_FOLDS` and a window of more than 5 samples: the mode is measured.
    pub excited: bool,
    /// The fit; `null` when the mode is not excited.
    pub rate_fit: Option<RateFit>,
    /// Its rate; `null` when the mode is not excited (no number is given for a mode lost in the
    /// noise) `[1/s]`.
    pub measured_rate_per_s: Option<f64>,
    /// `measured_rate_per_s / predicted_rate_per_s`; `null` when not measured or nothing is
    /// predicted.
    pub rate_ratio: Option<f64>,
}

impl ModeDecay {
    /// One phrase: measured against predicted, or why not measured.
    pub fn describe(&self) -> String {
        let name = format!("{} mode (lambda {:.4})", self.mode.as_str(), self.lambda);
        match (self.measured_rate_per_s, self.rate_ratio) {
            (Some(m), Some(q)) => format!(
                "{name} {m:.4} 1/s measured vs {:.4} 1/s predicted ({:+.0} %)",
                self.predicted_rate_per_s,
                100.0 * (q - 1.0)
            ),
            (Some(m), None) => format!(
                "{name} {m:.4} 1/s measured, {:.4} 1/s predicted (no ratio)",
                self.predicted_rate_per_s
            ),
            _ => match (self.start_amplitude_deg, self.e_folds) {
                (Some(a), Some(f)) => format!(
                    "{name} not excited enough to measure ({a:.1} deg when its window opens, {f:.1} e-folds above its {:.1} deg floor bound, {MIN_E_FOLDS} needed)",
                    self.fit_lower_deg
                ),
                _ => format!("{name} not measured (no fit window)"),
            },
        }
    }
}

/// Least-squares fit of `ln y = a + b t`; returns `(b, r^2)`.
pub fn log_linear_fit(t: &[f64], y: &[f64]) -> Option<(f64, f64)> {
    let n = t.len();
    if n < 3 || y.iter().any(|v| *v <= 0.0) {
        return None;
    }
    let ly: Vec<f64> = y.iter().map(|v| v.ln()).collect();
    let mt = t.iter().sum::<f64>() / n as f64;
    let my = ly.iter().sum::<f64>() / n as f64;
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for (ti, yi) in t.iter().zip(&ly) {
        sxx += (ti - mt) * (ti - mt);
        sxy += (ti - mt) * (yi - my);
        syy += (yi - my) * (yi - my);
    }
    if sxx <= 0.0 {
        return None;
    }
    let b = sxy / sxx;
    let r2 = if syy > 0.0 {
        sxy * sxy / (sxx * syy)
    } else {
        1.0
    };
    Some((b, r2))
}

/// The first sample with every aircraft within `tolerance_m` of its commanded curve; `None` if never.
pub fn on_curve_from(trace: &Trace, track: &Track, tolerance_m: f64) -> Option<usize> {
    let n = trace.aircraft;
    (0..trace.len()).find(|&i| {
        (0..n).all(|a| {
            let k = i * n + a;
            let d =
                track.distance_to_member_m(trace.east[k], trace.north[k], trace.radius_command[k]);
            d.abs() <= tolerance_m
        })
    })
}

/// The fit window of the amplitude `y` (one value per sample): from the first sample at or after
/// `from` with `y <= upper` to the first after it with `y < lower` (exclusive; the end of the run if
/// none); `None` if it never opens.
fn window(y: &[f64], from: usize, upper: f64, lower: f64) -> Option<(usize, usize)> {
    let start = (from..y.len()).find(|&i| y[i] <= upper)?;
    let end = (start..y.len()).find(|&i| y[i] < lower).unwrap_or(y.len());
    Some((start, end))
}

/// Log-linear fit of `y` at times `t` over `start..end`; `None` for 5 samples or fewer.
fn fit_window(t: &[f64], y: &[f64], (start, end): (usize, usize)) -> Option<RateFit> {
    if end <= start + 5 {
        return None;
    }
    let (slope, r_squared) = log_linear_fit(&t[start..end], &y[start..end])?;
    Some(RateFit {
        rate_per_s: -slope,
        start_s: t[start],
        end_s: t[end - 1],
        samples: end - start,
        r_squared,
    })
}

/// Fits the decay of the error norm over the window where it goes from `upper` down to `lower`
/// degrees, starting once every aircraft is within `tolerance_m` of its commanded circle.
pub fn fit_rate(
    trace: &Trace,
    track: &Track,
    upper: f64,
    lower: f64,
    tolerance_m: f64,
) -> Option<RateFit> {
    let on = on_curve_from(trace, track, tolerance_m)?;
    let y: Vec<f64> = (0..trace.len()).map(|i| trace.error_norm(i)).collect();
    fit_window(&trace.t, &y, window(&y, on, upper, lower)?)
}

/// The amplitude of `space` at every sample: the norm of the projection of the edge errors `[deg]`.
pub fn mode_amplitudes(trace: &Trace, space: &Eigenspace) -> Vec<f64> {
    (0..trace.len())
        .map(|i| space.amplitude(trace.errors(i)))
        .collect()
}

/// Measures one mode from its amplitudes `y` at times `t` (ascending).
///
/// The fit window opens at the largest `y` at most `upper` from sample `on` on (every aircraft on
/// its curve; `None`: never): a mode that grows after that (fed by the others through the
/// nonlinearity) is fitted from its peak, not through its rise. The noise floor is the RMS of `y`
/// from its first sample below `lower` after the peak to the end, when that lasts at least
/// [`FLOOR_MIN_S`]. The window ends at the first sample below `max(lower, FLOOR_FACTOR floor)`, and
/// the rate is given only when the mode is excited: its peak at least [`MIN_E_FOLDS`] e-folds above
/// that end (a peak in the settled noise is a few floors high at most, so it is not measured).
pub fn measure_mode(
    mode: Mode,
    space: &Eigenspace,
    predicted_rate_per_s: f64,
    t: &[f64],
    y: &[f64],
    on: Option<usize>,
    (upper, lower): (f64, f64),
) -> ModeDecay {
    let peak = on.and_then(|on| {
        (on..y.len())
            .filter(|&i| y[i] <= upper)
            .max_by(|&i, &j| y[i].total_cmp(&y[j]))
    });
    let noise_floor_deg = peak.and_then(|peak| {
        let below = (peak..y.len()).find(|&i| y[i] < lower)?;
        let tail = &y[below..];
        (t[t.len() - 1] - t[below] >= FLOOR_MIN_S)
            .then(|| (tail.iter().map(|v| v * v).sum::<f64>() / tail.len() as f64).sqrt())
    });
    let fit_lower_deg = noise_floor_deg.map_or(lower, |f| lower.max(FLOOR_FACTOR * f));
    let span = peak.and_then(|peak| window(y, peak, upper, fit_lower_deg));
    let start_amplitude_deg = span.map(|(start, _)| y[start]);
    let e_folds = start_amplitude_deg.map(|a| (a / fit_lower_deg).ln());
    let fit = span
        .filter(|_| e_folds.is_some_and(|f| f >= MIN_E_FOLDS))
        .and_then(|span| fit_window(t, y, span));
    let measured = fit.map(|f| f.rate_per_s);
    ModeDecay {
        mode,
        lambda: space.lambda,
        multiplicity: space.basis.len(),
        predicted_rate_per_s,
        noise_floor_deg,
        fit_lower_deg,
        start_amplitude_deg,
        e_folds,
        excited: fit.is_some(),
        rate_fit: fit,
        measured_rate_per_s: measured,
        rate_ratio: measured
            .filter(|_| predicted_rate_per_s > 0.0)
            .map(|m| m / predicted_rate_per_s),
    }
}

/// The slowest mode and, when `B^T B` has more than one eigenvalue, the fastest, each fitted from
/// the first sample with every aircraft on its curve against its own prediction.
pub(super) fn measure_modes(
    scenario: &Scenario,
    trace: &Trace,
    track: &Track,
    formation: &Analysis,
) -> (ModeDecay, Option<ModeDecay>) {
    let spec = &scenario.spec;
    let on = on_curve_from(trace, track, spec.analysis.on_circle_tolerance_m);
    let spaces = scenario.formation.eigenspaces();
    let fit_bounds = (spec.analysis.fit_upper_deg, spec.analysis.fit_lower_deg);
    let measure = |mode: Mode, space: &Eigenspace, predicted: f64| {
        let y = mode_amplitudes(trace, space);
        measure_mode(mode, space, predicted, &trace.t, &y, on, fit_bounds)
    };
    let slow_mode = measure(Mode::Slow, &spaces[0], formation.predicted_rate_per_s);
    let fast_mode = (spaces.len() > 1).then(|| {
        measure(
            Mode::Fast,
            &spaces[spaces.len() - 1],
            formation.predicted_fast_rate_per_s,
        )
    });
    (slow_mode, fast_mode)
}
