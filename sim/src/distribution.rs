//! Distributions of a figure over many runs (a sweep's settle times): extremes, mean and
//! percentiles, for the sweep's summary and its histogram.

use serde::Serialize;

/// Distribution of a figure over runs (a sweep: the settle times of the runs that settled `[s]`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Distribution {
    /// Smallest.
    pub min: f64,
    /// 10th percentile.
    pub p10: f64,
    /// Median.
    pub median: f64,
    /// Median again, under the name of the percentiles beside it.
    pub p50: f64,
    /// Mean.
    pub mean: f64,
    /// 90th percentile.
    pub p90: f64,
    /// 99th percentile.
    pub p99: f64,
    /// Largest.
    pub max: f64,
}

impl Distribution {
    /// The distribution of `values` (any order); `None` when empty. Percentiles interpolate
    /// linearly between the sorted values.
    pub fn of(values: &[f64]) -> Option<Distribution> {
        let mut v = values.to_vec();
        v.sort_by(f64::total_cmp);
        let (first, last) = (*v.first()?, *v.last()?);
        let median = quantile(&v, 0.5);
        Some(Distribution {
            min: first,
            p10: quantile(&v, 0.1),
            median,
            p50: median,
            mean: v.iter().sum::<f64>() / v.len() as f64,
            p90: quantile(&v, 0.9),
            p99: quantile(&v, 0.99),
            max: last,
        })
    }
}

/// The quantile `q` (0 to 1) of `sorted` (ascending, not empty), interpolated linearly between
/// neighbouring values.
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    let pos = q * (sorted.len() - 1) as f64;
    let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
    sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo as f64)
}
