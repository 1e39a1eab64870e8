//! Settling: when every edge error enters the band for good, and the errors over the run's
//! last stretch.

use serde::Serialize;

use crate::sim::Trace;

/// How a run ended against the settling band.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SettleStatus {
    /// Entered the band for good, and stayed in it for at least the dwell to the end.
    Settled,
    /// In the band from the start (or from before the last aircraft reached the disc) to the end:
    /// nothing settled.
    InBandFromStart,
    /// Out of the band at the end, or back in it for less than the dwell.
    NotSettled,
}

impl SettleStatus {
    /// `settled`, `in_band_from_start`, `not_settled` (as in `summary.json`).
    pub fn as_str(self) -> &'static str {
        match self {
            SettleStatus::Settled => "settled",
            SettleStatus::InBandFromStart => "in_band_from_start",
            SettleStatus::NotSettled => "not_settled",
        }
    }
}

/// The settling of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settling {
    /// What happened.
    pub status: SettleStatus,
    /// Start of the final stretch within the band, when it lasts the dwell (`Settled`) or covers
    /// the whole run (`InBandFromStart`, then the first sample's time) `[s]`.
    pub settle_time_s: Option<f64>,
    /// Start of the final stretch within the band that reaches the end, however short; `None` when
    /// the last sample is out of the band `[s]`.
    pub band_entry_s: Option<f64>,
    /// The first sample is within the band.
    pub started_in_band: bool,
}

/// Judges samples at times `t` (ascending) of which `ok(i)` tells whether sample `i` is within the
/// band, with the dwell `dwell_s` the final stretch must last. A final stretch that begins at or
/// before sample `arrived` (when the last aircraft reached the disc; 0 for none) was there before
/// the formation law had anything to do: `InBandFromStart`.
pub fn settling(t: &[f64], ok: impl Fn(usize) -> bool, dwell_s: f64, arrived: usize) -> Settling {
    let started_in_band = !t.is_empty() && ok(0);
    let Some(first) = settled_from(t.len(), ok) else {
        return Settling {
            status: SettleStatus::NotSettled,
            settle_time_s: None,
            band_entry_s: None,
            started_in_band,
        };
    };
    let stretch_s = t[t.len() - 1] - t[first];
    let status = if first <= arrived {
        SettleStatus::InBandFromStart
    } else if stretch_s + 1e-9 >= dwell_s {
        SettleStatus::Settled
    } else {
        SettleStatus::NotSettled
    };
    Settling {
        status,
        settle_time_s: (status != SettleStatus::NotSettled).then_some(t[first]),
        band_entry_s: Some(t[first]),
        started_in_band,
    }
}

/// The last stretch of a run whose largest edge error the summary reports `[s]`.
pub const LATE_WINDOW_S: f64 = 300.0;

/// The largest `|edge error|` over the samples from `t0_s` on, `None` when the run starts after
/// `t0_s` (too short) or has no sample there `[deg]`.
pub(super) fn max_error_since(trace: &Trace, t0_s: f64) -> Option<f64> {
    if trace.is_empty() || t0_s < trace.t[0] {
        return None;
    }
    let first = trace.t.iter().position(|&t| t >= t0_s)?;
    Some(
        (first..trace.len())
            .flat_map(|i| trace.errors(i).iter())
            .fold(0.0f64, |m, e| m.max(e.abs())),
    )
}

/// Edge errors over the samples from `t0_s` on: the largest `|e|` and the RMS of `series(i)` where
/// finite (the on-board ones are NaN where stale); `None` when the run starts after `t0_s` or has
/// no finite sample there `[deg]`.
pub(super) fn late_errors<'a>(
    trace: &'a Trace,
    t0_s: f64,
    series: impl Fn(usize) -> &'a [f64],
) -> Option<(f64, f64)> {
    if trace.is_empty() || t0_s < trace.t[0] {
        return None;
    }
    let first = trace.t.iter().position(|&t| t >= t0_s)?;
    let (mut max, mut sum2, mut count) = (0.0f64, 0.0, 0usize);
    for i in first..trace.len() {
        let errors = series(i);
        for e in errors.iter().filter(|e| e.is_finite()) {
            max = max.max(e.abs());
            sum2 += e * e;
            count += 1;
        }
    }
    (count > 0).then(|| (max, (sum2 / count as f64).sqrt()))
}

/// Index of the first sample after which `ok` holds to the end; `None` if the last sample fails.
pub fn settled_from(len: usize, ok: impl Fn(usize) -> bool) -> Option<usize> {
    let mut first = None;
    for i in (0..len).rev() {
        if ok(i) {
            first = Some(i);
        } else {
            break;
        }
    }
    first
}
