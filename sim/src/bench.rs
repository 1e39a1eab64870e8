//! The throughput benchmark: simulated aircraft-ticks per second on one core (one tick = the
//! library's `State::step` plus the aircraft model step, link and noise included).

use std::time::Instant;

use anyhow::Result;

use crate::analysis::summarize;
use crate::graph::Formation;
use crate::scenario::Scenario;
use crate::sim::{Sim, simulate};

/// What the benchmark measured.
#[derive(Clone, Debug)]
pub struct BenchReport {
    /// Aircraft-ticks per second, no recording (best of the repetitions).
    pub ticks_per_s: f64,
    /// Aircraft-ticks per second of the paper scenario with recording.
    pub paper_ticks_per_s: f64,
    /// Wall time of the paper scenario (600 s, 3 aircraft), simulation only `[s]`.
    pub paper_sim_s: f64,
    /// Wall time of the paper scenario with recording and the analysis `[s]`.
    pub paper_total_s: f64,
}

/// Runs the benchmark; `scale` multiplies the simulated time (1.0 for the real figure).
pub fn run(scale: f64) -> Result<BenchReport> {
    let paper = Scenario::paper();
    let mut best_paper = f64::INFINITY;
    let mut best_total = f64::INFINITY;
    let paper_ticks = paper.spec.duration_s * paper.spec.navigation_hz * 3.0;
    for _ in 0..5 {
        let t0 = Instant::now();
        let sim = Sim::new(&paper)?;
        let result = sim.run(false);
        best_paper = best_paper.min(t0.elapsed().as_secs_f64());
        std::hint::black_box(&result);
        let t0 = Instant::now();
        let result = simulate(&paper, true)?;
        let summary = summarize(&paper, &result);
        best_total = best_total.min(t0.elapsed().as_secs_f64());
        std::hint::black_box(&summary);
    }
    // A bigger one: 8 aircraft in a tree, 3000 s at 20 Hz, no recording.
    let mut big = paper.clone();
    let ids: Vec<u8> = (1..=8).collect();
    big.formation = Formation::from_edges(
        &ids,
        &[(0, 1), (0, 2), (1, 3), (1, 4), (2, 5), (2, 6), (6, 7)],
        450,
    )?;
    big.spec.aircraft.ids = Some(ids);
    big.spec.gains.k = 5.0;
    big.spec.duration_s = 3000.0 * scale;
    let ticks = big.spec.duration_s * big.spec.navigation_hz * 8.0;
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let sim = Sim::new(&big)?;
        let t0 = Instant::now();
        let result = sim.run(false);
        best = best.min(t0.elapsed().as_secs_f64());
        std::hint::black_box(&result);
    }
    Ok(BenchReport {
        ticks_per_s: ticks / best,
        paper_ticks_per_s: paper_ticks / best_paper,
        paper_sim_s: best_paper,
        paper_total_s: best_total,
    })
}
