//! The sweep's histogram of settle times, with their percentiles.

use std::path::{Path, PathBuf};

use anyhow::Result;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::colour;
use super::draw::{CHART, Entry, Figure, Frame, Mark, chart, dashed, entry, err, mesh, save};

/// Histogram of the settle times of the runs that settled, with their percentiles; the runs that
/// did not settle (and those in the band from the start) are counted in the legend.
struct Histogram<'a> {
    title: &'a str,
    settle_times: &'a [f64],
    not_settled: usize,
    in_band_from_start: usize,
}

impl Figure for Histogram<'_> {
    const DATA_SIZE: (u32, u32) = (900, 500);

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<Vec<Entry>> {
        let times = self.settle_times;
        let max_t = times.iter().copied().fold(1.0, f64::max);
        let bins = 30usize;
        let width = max_t / bins as f64;
        let mut counts = vec![0u32; bins];
        for t in times {
            counts[((t / width) as usize).min(bins - 1)] += 1;
        }
        let top = f64::from(counts.iter().copied().max().unwrap_or(1).max(1));
        // One empty bin of room at the right: the last bar ends inside the frame.
        let mut chart = chart(
            area,
            &format!("{}: settle times", self.title),
            Frame {
                y_labels: 55,
                ..CHART
            },
            0.0..width * (bins + 1) as f64,
            0.0..top * 1.1,
        )?;
        mesh(&mut chart, "settle time [s]", "runs")?;
        let bar = colour(0);
        chart
            .draw_series(counts.iter().enumerate().map(|(b, c)| {
                let x0 = b as f64 * width;
                Rectangle::new(
                    [(x0, 0.0), (x0 + width, f64::from(*c))],
                    bar.mix(0.75).filled(),
                )
            }))
            .map_err(err)?;
        let mut entries = vec![entry(
            format!("{} runs settled", times.len()),
            &[Mark::Fill(bar.mix(0.75))],
        )];
        if let Some(d) = crate::distribution::Distribution::of(times) {
            for (q, v, mark) in [
                ("p50", d.p50, dashed(BLACK, 2, 8, 5)),
                ("p90", d.p90, dashed(colour(1), 2, 8, 5)),
                ("p99", d.p99, dashed(colour(3), 2, 3, 3)),
            ] {
                let Mark::Line(c, w, Some((dash, gap))) = mark else {
                    continue;
                };
                chart
                    .draw_series(DashedLineSeries::new(
                        [(v, 0.0), (v, top * 1.1)],
                        dash as u32,
                        gap as u32,
                        c.stroke_width(w),
                    ))
                    .map_err(err)?;
                entries.push(entry(format!("{q} = {v:.1} s"), &[mark]));
            }
            entries.push(entry(format!("max = {:.1} s", d.max), &[]));
        }
        entries.push(entry(format!("{} runs not settled", self.not_settled), &[]));
        entries.push(entry(
            format!(
                "{} runs in the band before every aircraft reached the disc",
                self.in_band_from_start
            ),
            &[],
        ));
        Ok(entries)
    }
}

/// Writes the histogram of settle times to `path` (SVG) and beside it as PNG.
pub fn settle_histogram(
    path: &Path,
    title: &str,
    settle_times: &[f64],
    not_settled: usize,
    in_band_from_start: usize,
) -> Result<Vec<PathBuf>> {
    save(
        &Histogram {
            title,
            settle_times,
            not_settled,
            in_band_from_start,
        },
        path,
    )
}
