//! The simulation: constant-airspeed unicycles in coordinated turns (or rovers: kinematic bicycles
//! at constant speed with bounded steering, [`crate::rover`]), each running the library's per-tick
//! entry point (`State::step`) at the navigation rate, exchanging phases over a lossy radio link.
//! Frames are the library's: ENU metres, headings clockwise from north, roll positive right wing
//! down (a right turn, clockwise seen from above), a rover's steering angle positive turning
//! clockwise.
//!
//! Faults (`[faults]` of the scenario) are injected here: silent aircraft, duplicated and late
//! messages, a wrapping clock, in-flight reconfiguration through `DCF_REG_TABLE`, GPS glitches and
//! NaN positions. When `State::step` refuses a tick the aircraft keeps flying its previous command,
//! as the Paparazzi glue does.

use anyhow::Result;
use gvf_dcf::{Error, State};

use crate::graph::Formation;
use crate::model::{Body, Params};
use crate::rng::Rng;
use crate::rover::{Rover, RoverParams};
use crate::scenario::{Scenario, WindAwareMode};
use crate::shape::Track;
use crate::wind::{self, Estimator};
use crate::windfield::WindField;

mod build;
mod results;
mod tick;
pub use crate::angle::wrap_pi;
use build::{edge_angles, find_edge_slots};
pub use results::{FaultStats, LinkStats, RunResult, SteeringStats, Trace, WindStats};

/// What moves: a fixed-wing aircraft (the aircraft model, [`crate::model`]) or a rover
/// ([`crate::rover`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Airframe {
    /// Position, heading and roll of a fixed-wing aircraft.
    FixedWing(Body),
    /// Position, heading and steering angle of a rover.
    Rover(Rover),
}

impl Airframe {
    /// Position east `[m]`.
    pub fn east_m(&self) -> f64 {
        match self {
            Airframe::FixedWing(b) => b.east_m,
            Airframe::Rover(r) => r.east_m,
        }
    }

    /// Position north `[m]`.
    pub fn north_m(&self) -> f64 {
        match self {
            Airframe::FixedWing(b) => b.north_m,
            Airframe::Rover(r) => r.north_m,
        }
    }

    /// Heading, clockwise from north `[rad]`.
    pub fn heading_rad(&self) -> f64 {
        match self {
            Airframe::FixedWing(b) => b.heading_rad(),
            Airframe::Rover(r) => r.heading_rad(),
        }
    }

    /// Roll, positive right wing down (0 for a rover) `[rad]`.
    pub fn roll_rad(&self) -> f64 {
        match self {
            Airframe::FixedWing(b) => b.roll_rad,
            Airframe::Rover(_) => 0.0,
        }
    }

    /// The rover, if this is one.
    pub fn rover(&self) -> Option<&Rover> {
        match self {
            Airframe::FixedWing(_) => None,
            Airframe::Rover(r) => Some(r),
        }
    }
}

/// One simulated aircraft (or rover).
#[derive(Clone, Debug)]
pub struct Aircraft {
    /// Id.
    pub id: u8,
    /// The library's controller state (what the autopilot holds).
    pub state: State,
    /// The true position, heading and roll or steering angle.
    pub body: Airframe,
    /// Roll set point of the last tick `[rad]`.
    pub roll_setpoint_rad: f64,
    /// A rover's steering command of the last tick as the guidance computed it from the turn rate,
    /// before `BoundDelta` (0 for an aircraft) `[rad]`.
    pub steering_demand_rad: f64,
    /// The same command bounded to `+-MAX_DELTA`: what the wheels are steered to `[rad]`.
    pub steering_command_rad: f64,
    /// Radius command of the last tick `[m]`.
    pub radius_command_m: f64,
    /// Phase reported by the last tick (from the GPS position) `[rad]`.
    pub theta_rad: f32,
    /// Errors to the neighbours of the last tick, slot by slot (NaN where not fresh) `[rad]`.
    pub onboard_errors_rad: [f32; gvf_dcf::MAX_NEIGHBORS],
    /// Neighbours whose phase was fresh (younger than the timeout) at the last accepted tick.
    pub fresh_neighbors: u8,
    /// GPS position error east, north `[m]`.
    gps_error: [f64; 2],
    /// The last tick was accepted (the glue broadcasts only after an accepted tick).
    last_step_ok: bool,
    /// The last tick was fed a glitched position.
    last_glitched: bool,
    /// Next time this aircraft sends its phase `[s]`.
    next_send_s: f64,
    noise: Rng,
    /// Noise on the wind and airspeed given to the wind-aware tick (`[wind_aware]`, mode `true`).
    aware_noise: Rng,
    /// The on-board wind estimator (`[wind_aware]`, mode `onboard`).
    estimator: Option<Estimator>,
    /// The speed the phase gate predicts neighbours with: the airspeed given to the last
    /// wind-aware tick, else the GPS ground speed of the last tick `[m/s]`.
    gate_speed_mps: f32,
    /// Next time the wind-aware aircraft gives its state the wind (`State::set_wind`), every
    /// [`WIND_UPDATE_S`] as the glue does `[s]`.
    next_wind_s: f64,
}

/// How often a wind-aware aircraft gives the library its wind (`State::set_wind`), as the Paparazzi
/// glue does `[s]`.
pub const WIND_UPDATE_S: f64 = 1.0;

#[derive(Clone, Copy, Debug)]
struct Message {
    arrival_s: f64,
    to: usize,
    from_id: u8,
    theta_rad: f32,
}

/// An in-flight reconfiguration step, at a navigation tick.
#[derive(Clone, Debug)]
enum Event {
    /// `DCF_REG_TABLE` with `nei_id = 0` to every aircraft.
    Clear,
    /// The ground script's registrations of this formation.
    Register(Formation),
}

/// A prepared simulation.
pub struct Sim {
    /// The aircraft.
    pub aircraft: Vec<Aircraft>,
    neighbors: Vec<Vec<usize>>,
    dt_s: f64,
    steps: u64,
    record_every: u64,
    /// The curves flown, about the formation's centre.
    track: Track,
    s: f64,
    /// The aircraft model's parameters (airspeed, wind, roll lag and limit, step); the wind is
    /// the wind field's at each tick. A rover's ground velocity is its speed along its heading.
    model: Params,
    /// The rover model's parameters; `None` for aircraft.
    rover: Option<RoverParams>,
    wind: WindField,
    aware: WindAwareMode,
    airspeed_noise: f64,
    wind_noise: f64,
    /// Sums behind the estimate's RMS errors: squared wind error, squared airspeed error, ticks,
    /// largest wind error.
    estimate_sums: (f64, f64, u64, f64),
    gps_a: f64,
    gps_b: f64,
    gps_noise: f64,
    vel_noise: f64,
    link_period_s: f64,
    loss: f64,
    latency_s: f64,
    jitter_s: f64,
    blackouts: Vec<[f64; 2]>,
    link_rng: Rng,
    pending: Vec<Message>,
    edges: Vec<(usize, usize, f64)>,
    /// For each edge, the slot of the head in the tail's table.
    edge_slots: Vec<usize>,
    /// The `u32` clock at `t = 0` `[ms]`.
    clock_start_ms: u32,
    /// Aircraft that never send.
    silent: Vec<bool>,
    duplicate: f64,
    duplicate_delay_s: f64,
    late_probability: f64,
    late_delay_s: f64,
    fault_rng: Rng,
    /// Reconfiguration events by tick, in order, and the next one.
    events: Vec<(u64, Event)>,
    next_event: usize,
    /// `(aircraft, first tick, end tick, offset)`.
    glitches: Vec<(usize, u64, u64, [f64; 2])>,
    /// `(aircraft, first tick, end tick)`.
    nan_positions: Vec<(usize, u64, u64)>,
}

impl Sim {
    /// The on-board clock at `t` `[ms]`: `clock_start_ms + t`, wrapping.
    fn clock_ms(&self, t_s: f64) -> u32 {
        self.clock_start_ms
            .wrapping_add((t_s * 1000.0).round() as u32)
    }

    /// Sends one `DCF_REG_TABLE` to every aircraft (the ground's uplink is a broadcast: the aircraft
    /// it does not address must ignore it).
    fn send_reg_table(
        &mut self,
        ac_id: u8,
        nei_id: u8,
        sigma_decideg: i16,
        stats: &mut FaultStats,
    ) {
        stats.reg_table_sent += 1;
        for ac in &mut self.aircraft {
            let status = ac.state.handle_reg_table(ac_id, nei_id, sigma_decideg);
            let expected = if ac.id == ac_id {
                status.is_ok()
            } else {
                status == Err(Error::NotAddressed)
            };
            if !expected {
                stats.reg_table_refused += 1;
            }
        }
    }

    /// Runs the reconfiguration events due at tick `step`.
    fn run_events(&mut self, step: u64, stats: &mut FaultStats) {
        while self.next_event < self.events.len() && self.events[self.next_event].0 <= step {
            let event = self.events[self.next_event].1.clone();
            self.next_event += 1;
            match event {
                Event::Clear => {
                    let ids: Vec<u8> = self.aircraft.iter().map(|a| a.id).collect();
                    for id in ids {
                        self.send_reg_table(id, 0, 0, stats);
                    }
                }
                Event::Register(formation) => {
                    // As dcfInitTables.py: per edge, both ends, sigma = B[end][edge] * angle in
                    // tenths of a degree.
                    for reg in formation.registrations() {
                        let ac_id = formation.ids[reg.aircraft];
                        self.send_reg_table(ac_id, reg.neighbor_id, reg.sigma_ddeg, stats);
                    }
                    self.edges = edge_angles(&formation);
                    self.edge_slots = find_edge_slots(&self.aircraft, &formation);
                }
            }
        }
    }

    fn radio_off(&self, t: f64) -> bool {
        self.blackouts.iter().any(|[t1, t2]| t >= *t1 && t < *t2)
    }

    /// True phase of aircraft `i` on the curve `[rad]` (the tick's phase of the true position).
    pub fn true_phase(&self, i: usize) -> f64 {
        let a = &self.aircraft[i];
        self.track.phase_rad(a.body.east_m(), a.body.north_m())
    }

    /// True phase of aircraft `i` at `t_s` in the phase of the tick it flies (for a wind-aware run the
    /// library's `WindCircleFamily` in the true wind, whose phase is the polar angle) `[rad]`.
    pub fn flown_phase(&self, i: usize, t_s: f64) -> f64 {
        if self.aware == WindAwareMode::Off {
            return self.true_phase(i);
        }
        let a = &self.aircraft[i];
        let c = self.track.center_m;
        wind::moved_circle_phase_rad(
            [a.body.east_m() - c[0], a.body.north_m() - c[1]],
            self.wind.at(t_s),
            self.model.airspeed_mps,
            self.s,
        )
    }

    /// The counters [`Sim::tick`] adds to, sized for these aircraft, all zero, and an empty time
    /// series (what [`Sim::run`] starts from; a caller ticking by hand starts from it too).
    pub fn new_result(&self) -> RunResult {
        let n = self.aircraft.len();
        let mut result = RunResult::default();
        result.wind.estimate_ready_s = vec![None; n];
        if self.rover.is_some() {
            result.steering = Some(SteeringStats {
                commands: vec![0; n],
                clamped: vec![0; n],
                max_demand_rad: vec![0.0; n],
                max_demand_time_s: vec![0.0; n],
                max_turn_rate_rad_s: vec![0.0; n],
            });
        }
        result
    }

    /// Runs the whole scenario; `record` keeps the time series.
    pub fn run(mut self, record: bool) -> RunResult {
        let mut result = self.new_result();
        let n = self.aircraft.len();
        if record {
            let samples = (self.steps / self.record_every + 1) as usize;
            let t = &mut result.trace;
            t.aircraft = n;
            t.edges = self.edges.len();
            t.t.reserve(samples);
            t.east.reserve(samples * n);
            t.north.reserve(samples * n);
            t.radius_command.reserve(samples * n);
            t.roll.reserve(samples * n);
            if self.rover.is_some() {
                t.steering_demand.reserve(samples * n);
                t.steering.reserve(samples * n);
            }
            t.fresh_neighbors.reserve(samples * n);
            t.edge_error_deg.reserve(samples * self.edges.len());
            t.polar_error_deg.reserve(samples * self.edges.len());
            t.onboard_error_deg.reserve(samples * self.edges.len());
        }
        for step in 0..=self.steps {
            let t = step as f64 * self.dt_s;
            if record && step % self.record_every == 0 {
                self.record(t, &mut result.trace);
            }
            if step == self.steps {
                break;
            }
            self.tick(t, &mut result);
        }
        result.ticks = self.steps;
        let (wind2, air2, count, max) = self.estimate_sums;
        if count > 0 {
            let c = count as f64;
            result.wind.estimate_error_rms_mps = Some((wind2 / c).sqrt());
            result.wind.estimate_error_max_mps = Some(max);
            result.wind.airspeed_error_rms_mps = Some((air2 / c).sqrt());
        }
        result
    }
}

/// Sets up and runs a scenario.
pub fn simulate(scenario: &Scenario, record: bool) -> Result<RunResult> {
    Ok(Sim::new(scenario)?.run(record))
}
