//! Fault scenarios: the paper's flight under each radio and sensor fault (radio blackout, a silent
//! aircraft, duplicated, reordered and late messages, the `u32` clock wrapping, an in-flight
//! reconfiguration, a GPS glitch, a NaN position) and in wind and over a late radio (a strong wind,
//! steady or turning and gusting, flown wind-aware with the true wind or the on-board estimate; a
//! 200 ms link with reordering, compensated), judged on three properties: no aircraft leaves its
//! confinement disc `r + pi k |N_i|` (times `1 + bound` for the wind-aware rows, whose circles move
//! across the wind) plus [`TRACKING_MARGIN_M`], the library never outputs a non-finite value, and
//! the edge errors re-settle within the band after the fault ends.

use anyhow::Result;
use rayon::prelude::*;

use crate::analysis::{SettleStatus, Settling, Summary, settling, summarize};
use crate::scenario::{GlitchSpec, LateSpec, NanSpec, ReconfigureSpec, Scenario, WindAwareMode};
use crate::sim::{RunResult, simulate, wrap_pi};

/// Extra distance allowed beyond an aircraft's own confinement disc `r + pi k |N_i|`: the tracker
/// reaches its commanded circle asymptotically (overshoot on a step of the radius command) and the
/// GPS error (3 m RMS in the paper's flight) moves the circle it flies `[m]`.
pub const TRACKING_MARGIN_M: f64 = 10.0;

/// The phase gate of the rows that use it (late messages, the compensated latency) `[deg]`: a late
/// phase (2.5 s: about 23 degrees behind) is kept out, an honest one (a few degrees off its
/// prediction after a lost message or two) is not.
pub const PHASE_GATE_DEG: f64 = 10.0;

/// The strong wind of the wind rows: 5 m/s at the paper's 13 m/s airspeed (|w| / v = 0.38) `[m/s]`.
pub const STRONG_WIND_MPS: f64 = 5.0;

/// The design bound `|w| / v` the wind rows configure (`wind_aware.ratio_max`).
pub const WIND_RATIO_MAX: f64 = 0.4;

/// The latency of the latency row `[ms]`, and its jitter (beyond the 500 ms broadcast period, so
/// phases arrive out of order) `[ms]`.
pub const LATENCY_MS: f64 = 200.0;
/// See [`LATENCY_MS`].
pub const LATENCY_JITTER_MS: f64 = 600.0;

/// When the faults happen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Timeline {
    /// Length of every flight `[s]`.
    pub duration_s: f64,
    /// The `u32` millisecond clock wraps at this time `[s]`.
    pub wrap_s: f64,
    /// Every radio off over this window `[s]`.
    pub blackout_s: [f64; 2],
    /// Reconfiguration to the new angles, then back to the formation's `[s]`.
    pub reconfigure_s: [f64; 2],
    /// Time from each clear to the new registrations `[s]`.
    pub reconfigure_gap_s: f64,
    /// New desired angle of every edge, in tenths of a degree as the ground script sends it `[ddeg]`.
    pub reconfigure_angle_ddeg: i16,
    /// The GPS glitch and the NaN position start here `[s]`.
    pub glitch_s: f64,
}

impl Timeline {
    /// The `dcf-sim faults` timeline: 500 s of the paper's flight, the faults after it has settled.
    pub fn paper() -> Timeline {
        Timeline {
            duration_s: 500.0,
            wrap_s: 100.0,
            blackout_s: [200.0, 260.0],
            reconfigure_s: [250.0, 400.0],
            reconfigure_gap_s: 5.0,
            reconfigure_angle_ddeg: 300,
            glitch_s: 300.0,
        }
    }
}

/// A window over which the errors must settle: from `from_s` (the fault's end) to `to_s`.
#[derive(Clone, Debug, PartialEq)]
pub struct Judge {
    /// What settles (empty for the only window).
    pub label: String,
    /// Start `[s]`.
    pub from_s: f64,
    /// End `[s]`.
    pub to_s: f64,
}

/// One fault scenario.
#[derive(Clone, Debug)]
pub struct FaultCase {
    /// Short name (also the output folder).
    pub name: String,
    /// What goes wrong, for the table.
    pub fault: String,
    /// The scenario with the fault injected.
    pub scenario: Scenario,
    /// Where the errors must re-settle.
    pub judges: Vec<Judge>,
    /// `true` when the fault lasts the whole flight (settling is then measured from `t = 0`).
    pub whole_flight: bool,
}

/// What every fault case is built from: the base flight cut to the timeline's duration.
struct Builder {
    base: Scenario,
    end_s: f64,
}

impl Builder {
    /// A judge over the whole flight.
    fn whole(&self, name: &str) -> Judge {
        Judge {
            label: name.to_string(),
            from_s: 0.0,
            to_s: self.end_s,
        }
    }

    /// A judge from `t` to the end.
    fn after(&self, t: f64) -> Judge {
        Judge {
            label: String::new(),
            from_s: t,
            to_s: self.end_s,
        }
    }

    /// The base flight as the case `name` (its fault described by `fault`), judged by `judges`.
    fn case(&self, name: &str, fault: String, judges: Vec<Judge>, whole_flight: bool) -> FaultCase {
        let mut scenario = self.base.clone();
        scenario.name = format!("faults-{name}");
        scenario.spec.name = Some(scenario.name.clone());
        FaultCase {
            name: name.to_string(),
            fault,
            scenario,
            judges,
            whole_flight,
        }
    }
}

/// The fault scenarios, built on `base` (the paper's flight) with the times of `timeline`. The
/// first case is the base itself, without a fault.
pub fn cases(base: &Scenario, timeline: &Timeline) -> Vec<FaultCase> {
    let mut base = base.clone();
    base.spec.duration_s = timeline.duration_s;
    let b = Builder {
        base,
        end_s: timeline.duration_s,
    };
    let mut out = vec![b.case(
        "none",
        "none (the paper's flight)".into(),
        vec![b.whole("")],
        true,
    )];
    out.extend(link_cases(&b, timeline));
    out.extend(wind_cases(&b));
    out.extend(timeline_cases(&b, timeline));
    out
}

/// The radio's faults: a blackout, a silent aircraft, duplicates, reordering, late messages, a
/// compensated latency.
fn link_cases(b: &Builder, timeline: &Timeline) -> Vec<FaultCase> {
    let ids = &b.base.formation.ids;
    let mut out = Vec::new();
    let [b1, b2] = timeline.blackout_s;
    let mut c = b.case(
        "blackout",
        format!("all radios off {b1:.0}-{b2:.0} s"),
        vec![b.after(b2)],
        false,
    );
    c.scenario.spec.link.blackouts_s.push([b1, b2]);
    out.push(c);

    let silent = *ids.last().unwrap_or(&1);
    let mut c = b.case(
        "silent",
        format!("aircraft {silent} never sends"),
        vec![b.whole("")],
        true,
    );
    c.scenario.spec.faults.silent_ids = vec![silent];
    out.push(c);

    let mut c = b.case(
        "duplicates",
        "50 % of messages twice (copy <= 200 ms later)".into(),
        vec![b.whole("")],
        true,
    );
    c.scenario.spec.faults.duplicate = 0.5;
    c.scenario.spec.faults.duplicate_delay_ms = 200.0;
    out.push(c);

    let mut c = b.case(
        "reordering",
        "jitter 1500 ms at 2 Hz (reordered)".into(),
        vec![b.whole("")],
        true,
    );
    c.scenario.spec.link.jitter_ms = 1500.0;
    out.push(c);

    let mut c = b.case(
        "late",
        "10 % of messages 2.5 s late".into(),
        vec![b.whole("")],
        true,
    );
    c.scenario.spec.faults.late = Some(LateSpec {
        probability: 0.1,
        delay_ms: 2500.0,
    });
    c.scenario.spec.gains.phase_gate_deg = PHASE_GATE_DEG;
    c.fault = format!("{} (phase gate {PHASE_GATE_DEG:.0} deg)", c.fault);
    out.push(c);

    // The library's configured latency ages each phase by the mean delay, the gate keeps out those
    // overtaken by a newer one.
    let mut c = b.case(
        "latency",
        format!(
            "latency {LATENCY_MS:.0} ms + jitter {LATENCY_JITTER_MS:.0} ms (reordered), compensated {:.0} ms, gate {PHASE_GATE_DEG:.0} deg",
            LATENCY_MS + LATENCY_JITTER_MS / 2.0
        ),
        vec![b.whole("")],
        true,
    );
    c.scenario.spec.link.latency_ms = LATENCY_MS;
    c.scenario.spec.link.jitter_ms = LATENCY_JITTER_MS;
    c.scenario.spec.link.compensate_ms = (LATENCY_MS + LATENCY_JITTER_MS / 2.0) as u32;
    c.scenario.spec.gains.phase_gate_deg = PHASE_GATE_DEG;
    out.push(c);

    out
}

/// A strong wind, steady or turning and gusting, flown wind-aware on the true wind or on the
/// on-board estimate.
fn wind_cases(b: &Builder) -> Vec<FaultCase> {
    let mut out = Vec::new();
    let windy = |c: &mut FaultCase, mode: WindAwareMode| {
        let spec = &mut c.scenario.spec;
        spec.wind.speed_mps = STRONG_WIND_MPS;
        spec.wind_aware.mode = mode;
        spec.wind_aware.ratio_max = WIND_RATIO_MAX;
    };
    let mut c = b.case(
        "wind",
        format!("{STRONG_WIND_MPS:.0} m/s wind, wind-aware (true wind)"),
        vec![b.whole("")],
        true,
    );
    windy(&mut c, WindAwareMode::True);
    out.push(c);

    let mut c = b.case(
        "wind-gusting",
        format!(
            "{STRONG_WIND_MPS:.0} m/s wind turning 6 deg/min, 1 m/s gusts (10 s), wind-aware (true wind)"
        ),
        vec![b.whole("")],
        true,
    );
    windy(&mut c, WindAwareMode::True);
    c.scenario.spec.wind.turn_deg_per_min = 6.0;
    c.scenario.spec.wind.gust_std_mps = 1.0;
    c.scenario.spec.wind.gust_time_constant_s = 10.0;
    out.push(c);

    let mut c = b.case(
        "wind-onboard",
        format!("{STRONG_WIND_MPS:.0} m/s wind, wind-aware (on-board estimate)"),
        vec![b.whole("")],
        true,
    );
    windy(&mut c, WindAwareMode::Onboard);
    out.push(c);

    out
}

/// The faults at given times: the clock's wrap, a reconfiguration and back, GPS glitches, NaN
/// positions.
fn timeline_cases(b: &Builder, timeline: &Timeline) -> Vec<FaultCase> {
    let end = b.end_s;
    let dt = 1.0 / b.base.spec.navigation_hz;
    let ids = &b.base.formation.ids;
    let edges = b.base.formation.b.ncols();
    let mut out = Vec::new();
    let mut c = b.case(
        "clock-wrap",
        format!("u32 ms clock wraps at {:.0} s", timeline.wrap_s),
        vec![b.after(timeline.wrap_s)],
        false,
    );
    c.scenario.spec.faults.clock_start_ms = 0u32.wrapping_sub((timeline.wrap_s * 1000.0) as u32);
    out.push(c);

    let [r1, r2] = timeline.reconfigure_s;
    let gap = timeline.reconfigure_gap_s;
    let angle = crate::graph::ddeg_to_deg(timeline.reconfigure_angle_ddeg);
    let mut c = b.case(
        "reconfigure",
        format!(
            "tables cleared at {r1:.0} s, {angle:.0} deg per edge {gap:.0} s later; back at {r2:.0} s"
        ),
        vec![
            Judge {
                label: format!("to {angle:.0} deg"),
                from_s: r1 + gap,
                to_s: r2,
            },
            Judge {
                label: "back".into(),
                from_s: r2 + gap,
                to_s: end,
            },
        ],
        false,
    );
    c.scenario.spec.faults.reconfigure = vec![
        ReconfigureSpec {
            t_s: r1,
            gap_s: gap,
            desired_angles_ddeg: Some(vec![timeline.reconfigure_angle_ddeg; edges]),
            desired_angles_deg: None,
        },
        ReconfigureSpec {
            t_s: r2,
            gap_s: gap,
            desired_angles_ddeg: None,
            desired_angles_deg: None,
        },
    ];
    out.push(c);

    let glitched = ids.get(1).copied().unwrap_or(ids[0]);
    for ticks in [1u32, 10] {
        let mut c = b.case(
            &format!("gps-glitch-{ticks}"),
            format!(
                "aircraft {glitched}'s GPS 100 m east for {ticks} tick{} at {:.0} s",
                if ticks == 1 { "" } else { "s" },
                timeline.glitch_s
            ),
            vec![b.after(timeline.glitch_s + f64::from(ticks) * dt)],
            false,
        );
        c.scenario.spec.faults.gps_glitches = vec![GlitchSpec {
            id: glitched,
            t_s: timeline.glitch_s,
            offset_m: [100.0, 0.0],
            ticks,
        }];
        out.push(c);
    }

    let mut c = b.case(
        "nan-position",
        format!(
            "aircraft {}'s position NaN for 5 ticks at {:.0} s",
            ids[0], timeline.glitch_s
        ),
        vec![b.after(timeline.glitch_s + 5.0 * dt)],
        false,
    );
    c.scenario.spec.faults.nan_positions = vec![NanSpec {
        id: ids[0],
        t_s: timeline.glitch_s,
        ticks: 5,
    }];
    out.push(c);
    out
}

/// How one fault scenario went.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The case.
    pub case: FaultCase,
    /// The run.
    pub result: RunResult,
    /// Its summary.
    pub summary: Summary,
    /// Index of the aircraft that came closest to (or furthest past) its own disc plus the margin.
    pub worst_aircraft: usize,
    /// Its largest distance from the centre after first entering its own disc, once its inbound leg
    /// ended `[m]`.
    pub worst_distance_m: f64,
    /// Its own disc `r + pi k |N_i|` `[m]`.
    pub worst_disc_m: f64,
    /// For each judge, judged as `dcf-sim run` judges a flight ([`settling`]: the final stretch
    /// within the band reaching the window's end and lasting the scenario's `settle_dwell_s`, or the
    /// whole window when shorter; a fault that lasts the whole flight is the run's own
    /// `settle_status`).
    pub settling: Vec<Settling>,
    /// For each judge: time from its start until the errors stay in the band to its end (0 when
    /// they never left it); `None` when not settled (out of the band at its end, or back in it for
    /// less than the dwell) `[s]`.
    pub settle_after_s: Vec<Option<f64>>,
    /// Largest difference between an edge error as its tail computes it on board and the true one
    /// (GPS, latency, stale or late phases), where the on-board one is fresh, from the first time
    /// every aircraft is on its commanded circle `[deg]`.
    pub max_onboard_deviation_deg: f64,
}

impl Outcome {
    /// Largest distance past the own disc, over the aircraft (negative: inside) `[m]`.
    pub fn excess_m(&self) -> f64 {
        self.worst_distance_m - self.worst_disc_m
    }

    /// Every radius command within `r +- pi k N_i`, and no aircraft beyond its disc plus the margin
    /// after joining.
    pub fn confined(&self) -> bool {
        self.summary.radius_commands_held && self.excess_m() <= TRACKING_MARGIN_M
    }

    /// Every judge settled (or its errors never left the band).
    pub fn settled(&self) -> bool {
        self.settling
            .iter()
            .all(|s| s.status != SettleStatus::NotSettled)
    }
}

/// Runs one case and judges it.
pub fn run_case(case: &FaultCase) -> Result<Outcome> {
    let scenario = &case.scenario;
    let result = simulate(scenario, true)?;
    let summary = summarize(scenario, &result);
    let trace = &result.trace;
    let n = trace.aircraft;
    let mut worst = (0, f64::NAN, f64::NAN);
    for a in 0..n {
        let disc = summary.confinement_per_aircraft_m[a];
        let distance = summary.max_distance_per_aircraft_m[a];
        let excess = distance - disc;
        // A NaN excess (never entered its disc) wins, and fails `confined`.
        if a == 0 || excess.is_nan() || excess > worst.1 - worst.2 {
            worst = (a, distance, disc);
        }
    }
    let band = scenario.spec.analysis.band_deg;
    let dwell = scenario.spec.analysis.settle_dwell_s;
    let judged: Vec<(Settling, Option<f64>)> = case
        .judges
        .iter()
        .map(|j| {
            if case.whole_flight {
                // The run's own verdict, as `dcf-sim run` gives it.
                let s = Settling {
                    status: summary.settle_status,
                    settle_time_s: summary.settle_time_s,
                    band_entry_s: summary.band_entry_s,
                    started_in_band: summary.started_in_band,
                };
                return (s, s.settle_time_s.map(|t| t - j.from_s));
            }
            let window: Vec<usize> = (0..trace.len())
                .filter(|&i| trace.t[i] >= j.from_s - 1e-9 && trace.t[i] < j.to_s - 1e-9)
                .collect();
            let t: Vec<f64> = window.iter().map(|&i| trace.t[i]).collect();
            let inside = |k: usize| trace.errors(window[k]).iter().all(|e| e.abs() <= band);
            // The dwell, or the whole window when it is shorter; a stretch from the window's first
            // sample means the errors never left the band (0).
            let span = t.last().zip(t.first()).map_or(0.0, |(l, f)| l - f);
            let s = settling(&t, inside, dwell.min(span), 0);
            let after = match s.status {
                SettleStatus::InBandFromStart => Some(0.0),
                SettleStatus::Settled => s.settle_time_s.map(|ts| ts - j.from_s),
                SettleStatus::NotSettled => None,
            };
            (s, after)
        })
        .collect();
    let settle_after_s = judged.iter().map(|(_, a)| *a).collect();
    let settling = judged.into_iter().map(|(s, _)| s).collect();
    // From the first time every aircraft is on its commanded circle (before, the phase prediction
    // at the nominal rate -s v / r is off for an aircraft still far out).
    let tolerance = scenario.spec.analysis.on_circle_tolerance_m;
    let track = scenario.track();
    let on_circle = (0..trace.len())
        .find(|&i| {
            (0..n).all(|a| {
                let k = i * n + a;
                track
                    .distance_to_member_m(trace.east[k], trace.north[k], trace.radius_command[k])
                    .abs()
                    <= tolerance
            })
        })
        .unwrap_or(trace.len());
    let mut max_dev: f64 = 0.0;
    for i in on_circle..trace.len() {
        for (on, truth) in trace.onboard_errors(i).iter().zip(trace.errors(i)) {
            if on.is_finite() {
                max_dev = max_dev.max(wrap_pi((on - truth).to_radians()).to_degrees().abs());
            }
        }
    }
    Ok(Outcome {
        case: case.clone(),
        worst_aircraft: worst.0,
        worst_distance_m: worst.1,
        worst_disc_m: worst.2,
        settling,
        settle_after_s,
        max_onboard_deviation_deg: max_dev,
        result,
        summary,
    })
}

/// Runs every case in parallel.
pub fn run_all(cases: &[FaultCase]) -> Result<Vec<Outcome>> {
    cases.par_iter().map(run_case).collect()
}

/// The table of faults against outcomes (Markdown), and the notes under it.
pub fn table(outcomes: &[Outcome]) -> String {
    let mut out = String::new();
    out.push_str(
        "| fault | worst aircraft: max distance after joining its disc (inbound leg left out) / disc + margin | non-finite outputs | refused ticks | re-settled within +-10 deg after the fault ended | final errors (deg) | on-board minus true error, max (deg) |\n",
    );
    out.push_str("|---|---|---|---|---|---|---|\n");
    for o in outcomes {
        let ids = &o.case.scenario.formation.ids;
        let settle: Vec<String> = o
            .case
            .judges
            .iter()
            .zip(o.settle_after_s.iter().zip(&o.settling))
            .map(|(j, (s, judged))| {
                let dwell = o.case.scenario.spec.analysis.settle_dwell_s;
                let when = match (s, judged.band_entry_s) {
                    (Some(s), _) if o.case.whole_flight => format!("at {s:.1} s (fault all flight)"),
                    (Some(s), _) => format!("{s:.1} s after {:.1} s", j.from_s),
                    (None, Some(entry)) => format!(
                        "NOT settled: in the band from {entry:.1} s, {:.1} s before the end ({:.0} s), less than the {dwell:.0} s dwell",
                        j.to_s - entry,
                        j.to_s
                    ),
                    (None, None) => "NOT settled: out of the band at the end".into(),
                };
                if j.label.is_empty() {
                    when
                } else {
                    format!("{}: {when}", j.label)
                }
            })
            .collect();
        let finals: Vec<String> = o
            .summary
            .final_errors_deg
            .iter()
            .map(|e| format!("{e:+.1}"))
            .collect();
        out.push_str(&format!(
            "| {} | ac {}: {:.1} / {:.1} m{} | {} | {} | {} | {} | {:.1} |\n",
            o.case.fault,
            ids[o.worst_aircraft],
            o.worst_distance_m,
            o.worst_disc_m + TRACKING_MARGIN_M,
            if o.confined() { "" } else { " OUT" },
            o.result.nonfinite_outputs,
            o.result.step_errors,
            settle.join("; "),
            finals.join(", "),
            o.max_onboard_deviation_deg,
        ));
    }
    out
}

/// The notes that explain the table, with the figures of `outcomes`; `start` says where the
/// flights start.
pub fn notes(outcomes: &[Outcome], start: &str) -> String {
    let find = |name: &str| outcomes.iter().find(|o| o.case.name == name);
    let mut out = String::new();
    let Some(first) = outcomes.first() else {
        return out;
    };
    let spec = &first.case.scenario.spec;
    out.push_str(&format!(
        "- Tracking margin: {TRACKING_MARGIN_M} m beyond each aircraft's own disc r + pi k |N_i| ({} m + pi {} |N_i|), checked from the aircraft's first entry into it, once the inbound leg that brought it in has ended (on that leg the distance only falls from the disc's edge).\n",
        spec.circle.radius_m, spec.gains.k
    ));
    out.push_str(&format!(
        "- Every flight: {:.0} s of the paper's scenario (seed {}, 3 aircraft {start}, wind 2 m/s, GPS 3 m RMS, 10 % loss, 50 ms latency), one fault each. Settling: every edge error within +-{} deg from then to the window's end.\n",
        spec.duration_s, spec.seed, spec.analysis.band_deg
    ));
    if let Some(o) = find("silent") {
        let silent = o
            .case
            .scenario
            .spec
            .faults
            .silent_ids
            .first()
            .copied()
            .unwrap_or(0);
        out.push_str(&format!(
            "- Silent aircraft {silent}: its neighbour never hears it, so that edge is one-way: aircraft {silent} still receives and follows its neighbour, which ignores it. The rest of the formation is a consensus among the talking aircraft, and aircraft {silent} is a follower (not a leader). The formation still converges, more slowly: only one end corrects the one-way edge ({} messages sent against {} without the fault).\n",
            o.result.link.sent,
            find("none").map_or(0, |n| n.result.link.sent)
        ));
    }
    if let Some(o) = find("late") {
        out.push_str(&format!(
            "- Late messages ({} held back 2.5 s): `DCF_THETA` carries no timestamp, so the library ages a phase from its reception. A late phase looks fresh, overwrites the newer one, and is then predicted forward from its arrival: the on-board error jumps by about 2.5 s x v / r = {:.0} deg until the next message (the on-board minus true column). The consensus averages it out; the radius command stays within r +- pi k N all the same.\n",
            o.result.faults.late,
            (2.5 * spec.aircraft.airspeed_mps / spec.circle.radius_m).to_degrees()
        ));
    }
    if let Some(o) = find("late") {
        out.push_str(&format!(
            "- With the phase gate ({PHASE_GATE_DEG:.0} deg) on that row: {} phases kept out (`PHASE_GATED`), {} delivered.\n",
            o.result.link.gated, o.result.link.delivered
        ));
    }
    if let Some(o) = find("latency") {
        let c = &o.case.scenario.spec.link;
        out.push_str(&format!(
            "- Latency: every phase takes {:.0} ms to {:.0} ms; the aircraft are configured with `link_latency_ms` = {} (the mean), so a phase is aged from {} ms before its arrival, and the gate kept out {} phases (of {} delivered).\n",
            c.latency_ms,
            c.latency_ms + c.jitter_ms,
            c.compensate_ms,
            c.compensate_ms,
            o.result.link.gated,
            o.result.link.delivered
        ));
    }
    for name in ["wind", "wind-gusting", "wind-onboard"] {
        if let Some(o) = find(name) {
            let w = &o.result.wind;
            let estimate = match (w.estimate_error_rms_mps, w.estimate_error_max_mps) {
                (Some(rms), Some(max)) => format!(
                    "; the estimate was ready at {} s, its wind error {rms:.2} m/s RMS, {max:.2} m/s at most",
                    w.estimate_ready_s
                        .iter()
                        .map(|r| r.map_or_else(|| "never".to_string(), |r| format!("{r:.0}")))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
                _ => String::new(),
            };
            out.push_str(&format!(
                "- {}: wind bound {}, the disc (r + pi k |N_i|)(1 + bound) (the wind tick moves each circle across the wind), {} wind-aware and {} plain ticks; largest error over the last 300 s {}{estimate}.\n",
                o.case.fault,
                o.summary.wind_ratio_max,
                w.wind_ticks,
                w.plain_ticks,
                o.summary
                    .max_error_late_deg
                    .map_or_else(|| "n.a. (shorter run)".to_string(), |e| format!("{e:.1} deg")),
            ));
        }
    }
    if let Some(o) = find("reordering") {
        out.push_str(&format!(
            "- Reordering: with up to 1.55 s of delay and one message every 0.5 s, an older phase often arrives after a newer one and replaces it, looking fresh (same mechanism as late messages, up to {:.0} deg on board).\n",
            o.max_onboard_deviation_deg
        ));
    }
    if let Some(o) = find("duplicates") {
        out.push_str(&format!(
            "- Duplicates ({} copies): a copy re-stamps the phase up to 200 ms later, an error of up to 200 ms x v / r = {:.1} deg for one message.\n",
            o.result.faults.duplicated,
            (0.2 * spec.aircraft.airspeed_mps / spec.circle.radius_m).to_degrees()
        ));
    }
    if let (Some(o), Some(none)) = (find("clock-wrap"), find("none")) {
        let same = o.result.trace.east == none.result.trace.east
            && o.result.trace.north == none.result.trace.north;
        out.push_str(&format!(
            "- Clock wrap: ages are wrapping differences; the flight is {} the flight without the fault.\n",
            if same {
                "bit for bit"
            } else {
                "NOT identical to"
            }
        ));
    }
    if let Some(o) = find("reconfigure") {
        out.push_str(&format!(
            "- Reconfiguration: {} `DCF_REG_TABLE` messages, each sent to every aircraft (the others must ignore it: `NOT_ADDRESSED`), {} refused. While the tables are empty every aircraft flies r. Settling is judged against the new angles.\n",
            o.result.faults.reg_table_sent, o.result.faults.reg_table_refused
        ));
    }
    for ticks in [1, 10] {
        if let Some(o) = find(&format!("gps-glitch-{ticks}")) {
            out.push_str(&format!(
                "- GPS glitch for {ticks} tick{}: {} glitched phase{} broadcast; {}\n",
                if ticks == 1 { "" } else { "s" },
                o.result.faults.glitched_broadcasts,
                if o.result.faults.glitched_broadcasts == 1 {
                    ""
                } else {
                    "s"
                },
                if o.result.faults.glitched_broadcasts == 0 {
                    "the roll lag (0.5 s) filters the few bad roll set points.".to_string()
                } else {
                    format!(
                        "its neighbours see a wrong phase (up to {:.0} deg on board) until the next message.",
                        o.max_onboard_deviation_deg
                    )
                }
            ));
        }
    }
    if let Some(o) = find("nan-position") {
        out.push_str(&format!(
            "- NaN position: `State::step` refuses it (`NOT_FINITE`, {} ticks) and the aircraft keeps its previous command, as the glue does; no phase is broadcast on a refused tick.\n",
            o.result.step_errors
        ));
    }
    out
}
