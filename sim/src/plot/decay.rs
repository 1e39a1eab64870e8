//! The error norm on a log scale with the predicted and fitted decay, and each mode's amplitude.

use anyhow::Result;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::draw::{CHART, DISC, Entry, Figure, chart, dashed, entry, err, mesh_style, solid};
use super::{Run, colour};

/// The error norm on a log scale, with the fitted decay and the predicted slope (above), and the
/// amplitudes of the slowest and fastest error modes with theirs (below).
pub(super) struct Decay<'a>(pub(super) &'a Run<'a>);

/// The height of each of the decay figure's panels `[px]`.
const DECAY_PANEL_H: u32 = 500;

/// One series of a decay panel: its amplitude per sample, its colour, and the fit and prediction
/// drawn over it.
pub(super) struct DecaySeries {
    values: Vec<f64>,
    colour: RGBColor,
    width: u32,
    fit: Option<crate::analysis::RateFit>,
    predicted_per_s: f64,
    /// A level drawn dotted across the panel (a mode's fit window's lower end) `[deg]`.
    level: Option<f64>,
}

/// The mode amplitudes are drawn down to this; a one-dimensional projection crosses zero, and its
/// dips below the noise say nothing `[deg]`.
const MODE_PLOT_FLOOR_DEG: f64 = 0.1;

impl Decay<'_> {
    /// A log-scale panel of `series` with each fitted line (solid, thick) and predicted line
    /// (dashed) from its window's start.
    pub(super) fn panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        caption: &str,
        y_desc: &str,
        series: &[DecaySeries],
    ) -> Result<()> {
        let trace = self.0.trace;
        let t_end = self.0.t_end();
        let all = || series.iter().flat_map(|s| s.values.iter().copied());
        let top = all().fold(1.0, f64::max) * 1.5;
        let bottom = all().fold(top, f64::min).max(1e-3) * 0.7;
        let mut chart = chart(area, caption, CHART, 0.0..t_end, (bottom..top).log_scale())?;
        mesh_style(&mut chart, "time [s]", y_desc)
            .draw()
            .map_err(err)?;
        for s in series {
            chart
                .draw_series(LineSeries::new(
                    trace.t.iter().copied().zip(s.values.iter().copied()),
                    s.colour.stroke_width(s.width),
                ))
                .map_err(err)?;
            if let Some(level) = s.level {
                chart
                    .draw_series(DashedLineSeries::new(
                        [(0.0, level), (t_end, level)],
                        2,
                        4,
                        s.colour.stroke_width(2),
                    ))
                    .map_err(err)?;
            }
        }
        for (k, s) in series.iter().enumerate() {
            let Some(fit) = s.fit else { continue };
            let i0 = trace.t.iter().position(|t| *t >= fit.start_s).unwrap_or(0);
            let y0 = s.values[i0];
            // The norm's fit keeps the colour it always had; a mode's fit is drawn in its own.
            let fitted = if series.len() == 1 {
                colour(1)
            } else {
                s.colour
            };
            let predicted = if k == 0 { BLACK } else { DISC };
            chart
                .draw_series(LineSeries::new(
                    [fit.start_s, fit.end_s]
                        .map(|t| (t, y0 * (-fit.rate_per_s * (t - fit.start_s)).exp())),
                    fitted.stroke_width(3),
                ))
                .map_err(err)?;
            chart
                .draw_series(DashedLineSeries::new(
                    [fit.start_s, fit.end_s]
                        .map(|t| (t, y0 * (-s.predicted_per_s * (t - fit.start_s)).exp())),
                    10,
                    6,
                    predicted.stroke_width(2),
                ))
                .map_err(err)?;
        }
        Ok(())
    }
}

impl Figure for Decay<'_> {
    const DATA_SIZE: (u32, u32) = (1150, 2 * DECAY_PANEL_H);

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<Vec<Entry>> {
        let (scenario, trace, summary) = self.0.parts();
        let (upper, lower) = area.split_vertically(DECAY_PANEL_H);
        let track = scenario.track();
        let (formula, mode_formula) = if track.is_circle() {
            ("k v lambda_min / r^2", "k v lambda / r^2")
        } else {
            ("k v lambda_min / (a L)", "k v lambda / (a L)")
        };
        let norms: Vec<f64> = (0..trace.len())
            .map(|i| trace.error_norm(i).max(1e-3))
            .collect();
        let line = colour(0);
        self.panel(
            &upper,
            &format!(
                "{}: error norm |e| (log scale), fitted vs predicted decay",
                scenario.name
            ),
            "|e| [deg]",
            &[DecaySeries {
                values: norms,
                colour: line,
                width: 2,
                fit: summary.rate_fit,
                predicted_per_s: summary.predicted_rate_per_s,
                level: None,
            }],
        )?;
        let mut entries = vec![entry("|e|, norm of the edge errors", &[solid(line, 2)])];
        if let Some(fit) = summary.rate_fit {
            let pred = summary.predicted_rate_per_s;
            entries.push(entry(
                format!(
                    "fitted rate {:.5} 1/s ({:.1} s to {:.1} s, R^2 {:.3})",
                    fit.rate_per_s, fit.start_s, fit.end_s, fit.r_squared
                ),
                &[solid(colour(1), 3)],
            ));
            entries.push(entry(
                format!("predicted {formula} = {pred:.5} 1/s (the slowest mode's)"),
                &[dashed(BLACK, 2, 10, 6)],
            ));
        } else {
            entries.push(entry("no fit window (see the summary)", &[]));
        }
        // The modes: the projections of e onto the slowest and fastest eigenspaces of B^T B.
        let spaces = scenario.formation.eigenspaces();
        let modes: Vec<(
            &crate::analysis::ModeDecay,
            &crate::graph::Eigenspace,
            RGBColor,
        )> = std::iter::once((&summary.slow_mode, &spaces[0], colour(2)))
            .chain(
                summary
                    .fast_mode
                    .as_ref()
                    .map(|m| (m, &spaces[spaces.len() - 1], colour(3))),
            )
            .collect();
        let series: Vec<DecaySeries> = modes
            .iter()
            .map(|(m, space, c)| DecaySeries {
                values: crate::analysis::mode_amplitudes(trace, space)
                    .into_iter()
                    .map(|v| v.max(MODE_PLOT_FLOOR_DEG))
                    .collect(),
                colour: *c,
                width: 1,
                fit: m.rate_fit,
                predicted_per_s: m.predicted_rate_per_s,
                level: Some(m.fit_lower_deg),
            })
            .collect();
        self.panel(
            &lower,
            "error modes: |projection of e onto each eigenspace of B^T B| (log scale)",
            "mode amplitude [deg]",
            &series,
        )?;
        for (k, (m, _, c)) in modes.iter().enumerate() {
            let name = format!("{} mode, lambda = {:.3}", m.mode.as_str(), m.lambda);
            entries.push(entry(name, &[solid(*c, 2)]));
            entries.push(entry(
                format!(
                    "  its window's lower end {:.1} deg ({} x its noise floor or fit_lower_deg)",
                    m.fit_lower_deg,
                    crate::analysis::FLOOR_FACTOR
                ),
                &[dashed(*c, 2, 2, 4)],
            ));
            match (m.rate_fit, m.rate_ratio) {
                (Some(fit), ratio) => {
                    entries.push(entry(
                        format!(
                            "  fitted {:.5} 1/s ({:.1} s to {:.1} s, R^2 {:.3}){}",
                            fit.rate_per_s,
                            fit.start_s,
                            fit.end_s,
                            fit.r_squared,
                            ratio
                                .map(|q| format!(", x{q:.2} of predicted"))
                                .unwrap_or_default()
                        ),
                        &[solid(*c, 3)],
                    ));
                    entries.push(entry(
                        format!(
                            "  predicted {mode_formula} = {:.5} 1/s",
                            m.predicted_rate_per_s
                        ),
                        &[dashed(if k == 0 { BLACK } else { DISC }, 2, 10, 6)],
                    ));
                }
                (None, _) => entries.push(entry(
                    match (m.start_amplitude_deg, m.e_folds) {
                        (Some(a), Some(f)) => format!(
                            "  not excited enough to measure: {a:.1} deg at most, {f:.1} e-folds above its window's lower end, {} needed",
                            crate::analysis::MIN_E_FOLDS
                        ),
                        _ => "  not measured (no fit window)".to_string(),
                    },
                    &[],
                )),
            }
        }
        entries.push(entry(
            match (summary.judged_mode, summary.judged_rate_ratio) {
                (Some(mode), Some(q)) => {
                    format!("rate judged on the {} mode: x{q:.2}", mode.as_str())
                }
                _ => "rate not judged: no mode measured".to_string(),
            },
            &[],
        ));
        Ok(entries)
    }
}
