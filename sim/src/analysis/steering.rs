//! Steering of the rovers: the largest commanded angle and how often it was bounded.

use serde::Serialize;

use crate::scenario::Scenario;
use crate::sim::{SteeringStats, Trace};

/// A rover whose steering command is bounded on more than this share of its ticks saturates: it
/// cannot fly what the vector field asks.
pub const SATURATED_SHARE: f64 = 0.5;

/// The rovers' steering over a run (`summary.json`'s `steering`; rovers only).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SteeringSummary {
    /// The steering limit `MAX_DELTA` `[deg]`.
    pub max_steering_deg: f64,
    /// Drive-shaft distance `L` `[m]`.
    pub wheelbase_m: f64,
    /// Ground speed `v` `[m/s]`.
    pub speed_mps: f64,
    /// The tightest turn, `L / tan(MAX_DELTA)` `[m]`.
    pub min_turn_radius_m: f64,
    /// The fastest turn, `v tan(MAX_DELTA) / L` `[deg/s]`.
    pub max_turn_rate_deg_s: f64,
    /// The smallest circle the formation law commands, `r - pi k max|N_i|` `[m]`.
    pub smallest_commanded_radius_m: f64,
    /// The steering angle that flies it steadily, `atan(L / (r - pi k max|N_i|))` `[deg]`.
    pub smallest_circle_steering_deg: f64,
    /// The largest `|delta|` the guidance commanded, before `BoundDelta`, on any tick of any rover
    /// `[deg]`.
    pub max_command_deg: f64,
    /// Which rover (id) commanded it.
    pub max_command_rover: u8,
    /// When `[s]`.
    pub max_command_time_s: f64,
    /// Each rover's largest `|delta|` commanded `[deg]`.
    pub max_command_per_rover_deg: Vec<f64>,
    /// The share of the rovers' commanded ticks whose command exceeded the limit and was bounded.
    pub clamped_share: f64,
    /// The same share, rover by rover.
    pub clamped_share_per_rover: Vec<f64>,
    /// Bounded ticks, rover by rover.
    pub clamped_ticks_per_rover: Vec<u64>,
    /// The largest turn rate any rover drove, `|v tan(delta) / L|` (at most
    /// `max_turn_rate_deg_s`) `[deg/s]`.
    pub max_turn_rate_flown_deg_s: f64,
    /// The largest `|delta|` commanded from the settle time on, over the recorded samples; `null`
    /// when not settled `[deg]`.
    pub max_command_after_settle_deg: Option<f64>,
    /// The share of the recorded samples from the settle time on whose command exceeded the limit;
    /// `null` when not settled.
    pub clamped_share_after_settle: Option<f64>,
    /// Rovers (ids) bounded on more than [`SATURATED_SHARE`] of their ticks.
    pub saturated_rovers: Vec<u8>,
    /// No rover saturated, and from the settle time on (if settled) no command exceeded the limit.
    pub held: bool,
}

impl SteeringSummary {
    pub(super) fn new(
        scenario: &Scenario,
        stats: &SteeringStats,
        trace: &Trace,
        settle_s: Option<f64>,
    ) -> Option<Self> {
        let rover = scenario.rover()?;
        let limit = rover.max_steering_deg.to_radians();
        let ids = &scenario.formation.ids;
        let n = ids.len();
        let spec = &scenario.spec;
        let n_max = scenario
            .formation
            .neighbor_counts()
            .into_iter()
            .max()
            .unwrap_or(0);
        let smallest = spec.circle.radius_m - core::f64::consts::PI * spec.gains.k * n_max as f64;
        let (mut worst, mut worst_a) = (0.0f64, 0usize);
        for (a, m) in stats.max_demand_rad.iter().enumerate() {
            if *m > worst {
                (worst, worst_a) = (*m, a);
            }
        }
        let share = |clamped: u64, of: u64| {
            if of > 0 {
                clamped as f64 / of as f64
            } else {
                0.0
            }
        };
        let clamped_share_per_rover: Vec<f64> = (0..n)
            .map(|a| share(stats.clamped[a], stats.commands[a]))
            .collect();
        let saturated_rovers: Vec<u8> = (0..n)
            .filter(|&a| clamped_share_per_rover[a] > SATURATED_SHARE)
            .map(|a| ids[a])
            .collect();
        let after = settle_s.and_then(|ts| {
            let first = trace.t.iter().position(|t| *t >= ts)?;
            let demands = &trace.steering_demand[(first * n).min(trace.steering_demand.len())..];
            (!demands.is_empty()).then(|| {
                let max = demands.iter().fold(0.0f64, |m, d| m.max(d.abs()));
                let over = demands.iter().filter(|d| d.abs() > limit).count();
                (max, over as f64 / demands.len() as f64)
            })
        });
        let held = saturated_rovers.is_empty() && after.is_none_or(|(max, _)| max <= limit);
        Some(SteeringSummary {
            max_steering_deg: rover.max_steering_deg,
            wheelbase_m: rover.wheelbase_m,
            speed_mps: rover.speed_mps,
            min_turn_radius_m: rover.min_turn_radius_m(),
            max_turn_rate_deg_s: rover.max_turn_rate_rad_s().to_degrees(),
            smallest_commanded_radius_m: smallest,
            smallest_circle_steering_deg: (rover.wheelbase_m / smallest).atan().to_degrees(),
            max_command_deg: worst.to_degrees(),
            max_command_rover: ids[worst_a],
            max_command_time_s: stats.max_demand_time_s[worst_a],
            max_command_per_rover_deg: stats
                .max_demand_rad
                .iter()
                .map(|m| m.to_degrees())
                .collect(),
            clamped_share: share(stats.clamped.iter().sum(), stats.commands.iter().sum()),
            clamped_share_per_rover,
            clamped_ticks_per_rover: stats.clamped.clone(),
            max_turn_rate_flown_deg_s: stats
                .max_turn_rate_rad_s
                .iter()
                .fold(0.0f64, |m, r| m.max(*r))
                .to_degrees(),
            max_command_after_settle_deg: after.map(|(max, _)| max.to_degrees()),
            clamped_share_after_settle: after.map(|(_, share)| share),
            saturated_rovers,
            held,
        })
    }

    /// One phrase for the verdict.
    pub fn phrase(&self) -> String {
        let after = self
            .max_command_after_settle_deg
            .map(|m| format!(", {m:.1} deg at most after settling"))
            .unwrap_or_default();
        let figures = format!(
            "max {:.1} deg commanded (rover {}, t = {:.1} s; limit {} deg), {:.1} % of ticks bounded{after}",
            self.max_command_deg,
            self.max_command_rover,
            self.max_command_time_s,
            self.max_steering_deg,
            100.0 * self.clamped_share
        );
        if self.held {
            format!("steering held: {figures}")
        } else if !self.saturated_rovers.is_empty() {
            let which: Vec<String> = self
                .saturated_rovers
                .iter()
                .map(|id| id.to_string())
                .collect();
            format!(
                "steering SATURATED: rover(s) {} bounded on more than {:.0} % of their ticks; {figures}",
                which.join(", "),
                100.0 * SATURATED_SHARE
            )
        } else {
            format!("steering BOUNDED after settling: {figures}")
        }
    }
}
