//! `dcf-sim wind`: the figures of issue 13 ("formations that hold in wind and over a late radio"),
//! each against its target, from the scenario files built into the binary
//! (`sim/scenarios/wind_*.toml`, `latency*.toml`).
//!
//! - the spread (120 / 120 degrees) in 5 m/s of wind, flown wind-aware with the true wind, settles,
//!   and its largest edge error over the last [`LATE_WINDOW_S`] (`max_error_late_deg`) is at most
//!   10 degrees (goal 5);
//! - the same on the on-board wind estimate: at most 15 degrees;
//! - the consensus in the same wind is no worse wind-aware than not (largest error over the last
//!   300 s);
//! - a 200 ms link with reordering, compensated and gated: the on-board error, the largest
//!   `|edge error|` as the edges' tails compute it on board (their GPS phase against the received,
//!   aged phase, where fresh) over the last 300 s, is at most 2 degrees above the same flight's on a
//!   link without delay.
//!
//! The spread with the wind ignored is shown beside them (no target: the swing of the issue).

use anyhow::Result;
use rayon::prelude::*;

use crate::analysis::{LATE_WINDOW_S, SettleStatus, Summary, summarize};
use crate::scenario::Scenario;
use crate::sim::{RunResult, simulate};

/// The scenario files the figures come from, by name, as built into the binary.
pub const SCENARIOS: [(&str, &str); 7] = [
    ("wind_spread", include_str!("../scenarios/wind_spread.toml")),
    (
        "wind_spread_off",
        include_str!("../scenarios/wind_spread_off.toml"),
    ),
    (
        "wind_spread_onboard",
        include_str!("../scenarios/wind_spread_onboard.toml"),
    ),
    (
        "wind_consensus",
        include_str!("../scenarios/wind_consensus.toml"),
    ),
    (
        "wind_consensus_off",
        include_str!("../scenarios/wind_consensus_off.toml"),
    ),
    ("latency", include_str!("../scenarios/latency.toml")),
    (
        "latency_none",
        include_str!("../scenarios/latency_none.toml"),
    ),
];

/// The spread's largest error over the last 300 s, wind-aware with the true wind `[deg]`.
pub const SPREAD_TARGET_DEG: f64 = 10.0;
/// Its goal `[deg]`.
pub const SPREAD_GOAL_DEG: f64 = 5.0;
/// The same on the on-board estimate `[deg]`.
pub const ONBOARD_TARGET_DEG: f64 = 15.0;
/// How much larger the on-board error over a 200 ms link with reordering may be than without delay
/// `[deg]`.
pub const LATENCY_EXCESS_DEG: f64 = 2.0;

/// The built-in scenarios, parsed and checked.
pub fn scenarios() -> Result<Vec<Scenario>> {
    SCENARIOS
        .iter()
        .map(|(name, text)| Scenario::from_toml_str(text, &format!("{name}.toml"), None))
        .collect()
}

/// One flight of the figures.
#[derive(Clone, Debug)]
pub struct Flight {
    /// The scenario.
    pub scenario: Scenario,
    /// The run.
    pub result: RunResult,
    /// Its summary.
    pub summary: Summary,
}

/// What a figure is held to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Target {
    /// Shown only.
    None,
    /// The run settles (`settle_status` is `settled`).
    Settles,
    /// The value is at most this.
    AtMost(f64),
}

/// One row of the table.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// What is measured.
    pub what: String,
    /// The scenario(s) it comes from.
    pub scenarios: String,
    /// The value (`None`: not measured, e.g. never settled) `[deg]` or `[s]`.
    pub value: Option<f64>,
    /// How it is shown.
    pub shown: String,
    /// The target.
    pub target: Target,
    /// The target as text, with the goal if any.
    pub target_text: String,
    /// Met (always `true` without a target).
    pub pass: bool,
}

/// Flies every scenario of [`SCENARIOS`] (in parallel).
pub fn fly(scenarios: &[Scenario]) -> Result<Vec<Flight>> {
    scenarios
        .par_iter()
        .map(|s| {
            let result = simulate(s, true)?;
            let summary = summarize(s, &result);
            Ok(Flight {
                scenario: s.clone(),
                result,
                summary,
            })
        })
        .collect()
}

fn deg(v: Option<f64>) -> String {
    v.map_or_else(|| "n.a.".to_string(), |v| format!("{v:.2} deg"))
}

fn at_most(value: Option<f64>, limit: f64) -> bool {
    value.is_some_and(|v| v <= limit)
}

/// The figures from the flights of [`fly`].
pub fn figures(flights: &[Flight]) -> Vec<Figure> {
    let get = |name: &str| flights.iter().find(|f| f.scenario.name == name);
    let late = |name: &str| get(name).and_then(|f| f.summary.max_error_late_deg);
    let onboard = |name: &str| get(name).and_then(|f| f.summary.max_onboard_error_late_deg);
    let window = LATE_WINDOW_S;
    let mut out = Vec::new();
    if let Some(f) = get("wind_spread") {
        let s = &f.summary;
        out.push(Figure {
            what: "spread 120/120 in 5 m/s wind, wind-aware (true wind): settles within +-10 deg"
                .into(),
            scenarios: "wind_spread".into(),
            value: s.settle_time_s,
            shown: match s.settle_time_s {
                Some(t) => format!("at {t:.1} s"),
                None => s.settle_status.as_str().to_string(),
            },
            target: Target::Settles,
            target_text: "settled".into(),
            pass: s.settle_status == SettleStatus::Settled,
        });
        let v = s.max_error_late_deg;
        out.push(Figure {
            what: format!("  largest error over the last {window:.0} s"),
            scenarios: "wind_spread".into(),
            value: v,
            shown: format!(
                "{}{}",
                deg(v),
                if at_most(v, SPREAD_GOAL_DEG) {
                    " (goal met)"
                } else {
                    ""
                }
            ),
            target: Target::AtMost(SPREAD_TARGET_DEG),
            target_text: format!("<= {SPREAD_TARGET_DEG} deg (goal {SPREAD_GOAL_DEG})"),
            pass: at_most(v, SPREAD_TARGET_DEG),
        });
    }
    if get("wind_spread_off").is_some() {
        let v = late("wind_spread_off");
        out.push(Figure {
            what: format!("spread, wind ignored (today's step): largest error, last {window:.0} s"),
            scenarios: "wind_spread_off".into(),
            value: v,
            shown: deg(v),
            target: Target::None,
            target_text: "(shown: the issue's swing)".into(),
            pass: true,
        });
    }
    if get("wind_spread_onboard").is_some() {
        let v = late("wind_spread_onboard");
        out.push(Figure {
            what: format!("spread, on-board wind estimate: largest error, last {window:.0} s"),
            scenarios: "wind_spread_onboard".into(),
            value: v,
            shown: deg(v),
            target: Target::AtMost(ONBOARD_TARGET_DEG),
            target_text: format!("<= {ONBOARD_TARGET_DEG} deg"),
            pass: at_most(v, ONBOARD_TARGET_DEG),
        });
    }
    if get("wind_consensus").is_some() && get("wind_consensus_off").is_some() {
        let (aware, off) = (late("wind_consensus"), late("wind_consensus_off"));
        out.push(Figure {
            what: format!(
                "consensus in 5 m/s wind: largest error, last {window:.0} s, wind-aware vs ignored"
            ),
            scenarios: "wind_consensus, wind_consensus_off".into(),
            value: aware,
            shown: format!("{} vs {}", deg(aware), deg(off)),
            target: off.map_or(Target::None, Target::AtMost),
            target_text: format!("<= the ignored run's ({})", deg(off)),
            pass: matches!((aware, off), (Some(a), Some(o)) if a <= o),
        });
    }
    if get("latency").is_some() && get("latency_none").is_some() {
        let (late_radio, none) = (onboard("latency"), onboard("latency_none"));
        let limit = none.map(|n| n + LATENCY_EXCESS_DEG);
        out.push(Figure {
            what: format!(
                "200 ms + reordering, compensated and gated: on-board error (largest, last {window:.0} s) vs no delay"
            ),
            scenarios: "latency, latency_none".into(),
            value: late_radio,
            shown: format!("{} vs {}", deg(late_radio), deg(none)),
            target: limit.map_or(Target::None, Target::AtMost),
            target_text: format!(
                "<= the no-delay run's + {LATENCY_EXCESS_DEG} deg ({})",
                deg(limit)
            ),
            pass: matches!((late_radio, limit), (Some(a), Some(l)) if a <= l),
        });
        let (a, b) = (late("latency"), late("latency_none"));
        out.push(Figure {
            what: format!("  true error (largest, last {window:.0} s), with vs without delay"),
            scenarios: "latency, latency_none".into(),
            value: a,
            shown: format!("{} vs {}", deg(a), deg(b)),
            target: Target::None,
            target_text: "(shown)".into(),
            pass: true,
        });
    }
    out
}

/// The table (Markdown) of the figures with their targets and PASS / FAIL.
pub fn table(figures: &[Figure]) -> String {
    let mut out = String::new();
    out.push_str("| figure | scenario | measured | target | result |\n");
    out.push_str("|---|---|---|---|---|\n");
    for f in figures {
        out.push_str(&format!(
            "| {} | {} | {} | {} | {} |\n",
            f.what,
            f.scenarios,
            f.shown,
            f.target_text,
            match (f.target, f.pass) {
                (Target::None, _) => "-",
                (_, true) => "PASS",
                (_, false) => "FAIL",
            }
        ));
    }
    out
}

/// Notes under the table: the flights' conditions and what the wind-aware runs did.
pub fn notes(flights: &[Flight]) -> String {
    let mut out = String::new();
    for f in flights {
        let s = &f.summary;
        let spec = &f.scenario.spec;
        let w = &s.wind;
        let estimate = match (w.estimate_error_rms_mps, w.airspeed_error_rms_mps) {
            (Some(e), Some(a)) => format!(
                ", estimate ready at {} s, wind error RMS {e:.2} m/s, airspeed error RMS {a:.2} m/s",
                w.estimate_ready_s
                    .iter()
                    .map(|r| r.map_or_else(|| "never".to_string(), |r| format!("{r:.0}")))
                    .collect::<Vec<_>>()
                    .join("/")
            ),
            _ => String::new(),
        };
        out.push_str(&format!(
            "- {}: wind {} m/s, wind-aware {}{}, link {:.0}+{:.0} ms (compensated {} ms, gate {} deg), {} delivered, {} gated; {} / {} RMS (true, on board) over the last 300 s; max {:.1} m in the {:.1} m disc{}\n",
            s.scenario,
            spec.wind.speed_mps,
            s.wind_aware,
            if s.wind_ratio_max > 0.0 {
                format!(" (ratio {})", s.wind_ratio_max)
            } else {
                String::new()
            },
            spec.link.latency_ms,
            spec.link.jitter_ms,
            spec.link.compensate_ms,
            spec.gains.phase_gate_deg,
            s.link.delivered,
            s.link.gated,
            deg(s.rms_error_late_deg),
            deg(s.rms_onboard_error_late_deg),
            s.max_distance_m,
            s.confinement_radius_m,
            estimate,
        ));
    }
    out
}
