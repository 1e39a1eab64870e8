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

use anyhow::{Context, Result, anyhow};
use gvf_dcf::{Config, Error, State, TickInput, TickOutput, Vehicle};

pub use crate::angle::wrap_pi;
use crate::graph::Formation;
use crate::model::{Body, Params, roll_alpha};
use crate::rng::Rng;
use crate::rover::{Rover, RoverParams, bound_steering, steering_demand_rad};
use crate::scenario::{Scenario, StartSpec, WindAwareMode};
use crate::shape::Track;
use crate::wind::{self, Estimator, WindInput};
use crate::windfield::WindField;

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

/// What the link did over a run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct LinkStats {
    /// Messages sent (one per neighbour per broadcast).
    pub sent: u64,
    /// Lost at random.
    pub lost: u64,
    /// Dropped because a radio was off (blackout).
    pub blacked_out: u64,
    /// Delivered to the library (`receive_phase_gated` accepted).
    pub delivered: u64,
    /// Kept out by the library's phase gate (`Error::PhaseGated`: the phase contradicted the
    /// prediction from the neighbour's previous record by more than `gains.phase_gate_deg`).
    pub gated: u64,
}

/// What the wind-aware ticks did over a run (`[wind_aware]`).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct WindStats {
    /// Aircraft-ticks flown on the wind-aware tick (`State::step_wind`).
    pub wind_ticks: u64,
    /// Winds the library refused (`State::set_wind`; the previous one stays).
    pub refused_winds: u64,
    /// Aircraft-ticks flown on the plain tick (`State::step`): all of them with `mode = "off"`,
    /// those before the estimate is ready with `onboard`.
    pub plain_ticks: u64,
    /// For each aircraft, when its on-board estimate first was ready; `null` if never (or not
    /// `onboard`) `[s]`.
    pub estimate_ready_s: Vec<Option<f64>>,
    /// RMS of `|estimated - true wind|` over the ticks flown on the estimate `[m/s]`; `null`
    /// without them.
    pub estimate_error_rms_mps: Option<f64>,
    /// Largest `|estimated - true wind|` over those ticks `[m/s]`.
    pub estimate_error_max_mps: Option<f64>,
    /// RMS of the estimated minus the true airspeed over those ticks `[m/s]`.
    pub airspeed_error_rms_mps: Option<f64>,
}

/// What the rovers' steering did over a run, tick by tick (`[vehicle] kind = "rover"`).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct SteeringStats {
    /// For each rover, the accepted ticks that computed a new steering command.
    pub commands: Vec<u64>,
    /// For each rover, those whose command exceeded `+-MAX_DELTA` and was bounded.
    pub clamped: Vec<u64>,
    /// For each rover, the largest `|delta|` commanded, before the bound `[rad]`.
    pub max_demand_rad: Vec<f64>,
    /// For each rover, when it was commanded `[s]`.
    pub max_demand_time_s: Vec<f64>,
    /// For each rover, its largest turn rate `|v tan(delta) / L|` over the run `[rad/s]`.
    pub max_turn_rate_rad_s: Vec<f64>,
}

/// What the injected faults did over a run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct FaultStats {
    /// Messages queued a second time (`faults.duplicate`).
    pub duplicated: u64,
    /// Messages held back (`faults.late`).
    pub late: u64,
    /// `DCF_REG_TABLE` messages sent (each to every aircraft, as a broadcast uplink).
    pub reg_table_sent: u64,
    /// `DCF_REG_TABLE` messages refused by the aircraft they address, or not ignored by the others.
    pub reg_table_refused: u64,
    /// Ticks fed a glitched GPS position.
    pub glitch_ticks: u64,
    /// Phases broadcast from a glitched tick.
    pub glitched_broadcasts: u64,
    /// Ticks fed a NaN position.
    pub nan_ticks: u64,
}

/// The recorded time series, sample-major.
#[derive(Clone, Debug, Default)]
pub struct Trace {
    /// Number of aircraft.
    pub aircraft: usize,
    /// Number of edges.
    pub edges: usize,
    /// Sample times `[s]`.
    pub t: Vec<f64>,
    /// True east position, `aircraft` per sample `[m]`.
    pub east: Vec<f64>,
    /// True north position `[m]`.
    pub north: Vec<f64>,
    /// Radius command `[m]`.
    pub radius_command: Vec<f64>,
    /// Roll `[rad]`.
    pub roll: Vec<f64>,
    /// A rover's steering command before `BoundDelta`, `aircraft` per sample; empty for aircraft
    /// `[rad]`.
    pub steering_demand: Vec<f64>,
    /// A rover's steering angle (the wheels), `aircraft` per sample; empty for aircraft `[rad]`.
    pub steering: Vec<f64>,
    /// True edge errors `e_k = wrap(wrap(theta_tail - theta_head) - s angle_k)`, `edges` per sample,
    /// in the phase the aircraft's law holds (the polar angle, the wind-aware law's too: the
    /// library's `WindCircleFamily`), from the true positions `[deg]`.
    pub edge_error_deg: Vec<f64>,
    /// The same errors in polar angles, whatever the law (equal to `edge_error_deg` unless
    /// wind-aware) `[deg]`.
    pub polar_error_deg: Vec<f64>,
    /// The same error as the edge's tail computes it on board (GPS positions, received phases); NaN
    /// while the head's phase is stale `[deg]`.
    pub onboard_error_deg: Vec<f64>,
    /// Neighbours with a fresh phase at the last accepted tick, `aircraft` per sample: 0 means
    /// every neighbour's phase is older than `gains.timeout_ms`, and the aircraft flies `r` (u = 0).
    pub fresh_neighbors: Vec<u8>,
}

impl Trace {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// `true` without samples.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Edge errors of sample `i`.
    pub fn errors(&self, i: usize) -> &[f64] {
        &self.edge_error_deg[i * self.edges..(i + 1) * self.edges]
    }

    /// Polar-angle edge errors of sample `i`.
    pub fn polar_errors(&self, i: usize) -> &[f64] {
        &self.polar_error_deg[i * self.edges..(i + 1) * self.edges]
    }

    /// On-board edge errors of sample `i` (NaN where stale).
    pub fn onboard_errors(&self, i: usize) -> &[f64] {
        &self.onboard_error_deg[i * self.edges..(i + 1) * self.edges]
    }

    /// Euclidean norm of the edge errors of sample `i` `[deg]`.
    pub fn error_norm(&self, i: usize) -> f64 {
        self.errors(i).iter().map(|e| e * e).sum::<f64>().sqrt()
    }
}

/// The result of a run.
#[derive(Clone, Debug, Default)]
pub struct RunResult {
    /// The time series (empty when recording was off).
    pub trace: Trace,
    /// Navigation ticks simulated (per aircraft).
    pub ticks: u64,
    /// Link counters.
    pub link: LinkStats,
    /// Ticks where `State::step` refused (the aircraft kept its previous command).
    pub step_errors: u64,
    /// Ticks where the tracker returned its degenerate safe command.
    pub degenerate_ticks: u64,
    /// Accepted ticks (OK or degenerate) whose output held a NaN or infinity anywhere (roll set
    /// point, GVF telemetry, radius command, `u`, phase, neighbour errors); must stay 0. Such an
    /// output is not flown (the previous command is kept).
    pub nonfinite_outputs: u64,
    /// Fault counters.
    pub faults: FaultStats,
    /// Wind-aware counters.
    pub wind: WindStats,
    /// The rovers' steering; `None` for aircraft.
    pub steering: Option<SteeringStats>,
}

/// An in-flight reconfiguration step, at a navigation tick.
#[derive(Clone, Debug)]
enum Event {
    /// `DCF_REG_TABLE` with `nei_id = 0` to every aircraft.
    Clear,
    /// The ground script's registrations of this formation.
    Register(Formation),
}

/// For each edge of `formation`, the slot of the head in the tail's table (0 if absent).
fn find_edge_slots(aircraft: &[Aircraft], formation: &Formation) -> Vec<usize> {
    formation
        .edges()
        .iter()
        .map(|e| {
            let head_id = formation.ids[e.head];
            (0..gvf_dcf::MAX_NEIGHBORS)
                .find(|&slot| {
                    aircraft[e.tail]
                        .state
                        .neighbor_info(slot, 0)
                        .is_ok_and(|info| info.id == head_id)
                })
                .unwrap_or(0)
        })
        .collect()
}

fn edge_angles(formation: &Formation) -> Vec<(usize, usize, f64)> {
    formation
        .edges()
        .iter()
        .map(|e| (e.tail, e.head, e.angle_rad()))
        .collect()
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
    /// Sets up the aircraft and registers the formation the way the ground script does.
    pub fn new(scenario: &Scenario) -> Result<Sim> {
        let spec = &scenario.spec;
        let formation = &scenario.formation;
        let n = formation.ids.len();
        let config = Config {
            radius_m: spec.circle.radius_m as f32,
            gain_k: spec.gains.k as f32,
            gain_ke: spec.gains.ke as f32,
            gain_kn: spec.gains.kn as f32,
            direction: spec.circle.direction.sign(),
            roll_max_rad: spec.gains.roll_max_rad as f32,
            timeout_ms: spec.gains.timeout_ms,
            max_neighbors: spec.gains.max_neighbors,
            predict_phase: u32::from(spec.gains.predict_phase),
            ..Config::default()
        };
        let s = f64::from(spec.circle.direction.sign());
        let track = scenario.track();
        let center = track.center_m;
        let r = spec.circle.radius_m;
        let mut start_rng = Rng::new(spec.seed, 0);
        let starts: Vec<(f64, f64, f64)> = (0..n)
            .map(|i| match &spec.start {
                StartSpec::Random {
                    min_distance_m,
                    max_distance_m,
                } => {
                    let d = start_rng.range(*min_distance_m, *max_distance_m);
                    let bearing = start_rng.range(-core::f64::consts::PI, core::f64::consts::PI);
                    let heading = start_rng.range(0.0, core::f64::consts::TAU);
                    (
                        center[0] + d * bearing.cos(),
                        center[1] + d * bearing.sin(),
                        heading,
                    )
                }
                StartSpec::Positions {
                    positions_m,
                    headings_deg,
                } => (
                    positions_m[i][0],
                    positions_m[i][1],
                    headings_deg[i].to_radians(),
                ),
                StartSpec::OnCircle { phases_deg } => {
                    track.start_on(phases_deg[i].to_radians(), r, s)
                }
            })
            .collect();
        let dt_s = 1.0 / spec.navigation_hz;
        let gps_a = if spec.gps.correlation_s > 0.0 {
            (-dt_s / spec.gps.correlation_s).exp()
        } else {
            0.0
        };
        let link_period_s = if spec.link.rate_hz > 0.0 {
            1.0 / spec.link.rate_hz
        } else {
            f64::INFINITY
        };
        let mut phase_rng = Rng::new(spec.seed, 1);
        let mut aircraft = Vec::with_capacity(n);
        for (i, &(east_m, north_m, heading_rad)) in starts.iter().enumerate() {
            let id = formation.ids[i];
            let mut state = State::new_on(track.curve.shape(), id, &config).map_err(|e| {
                anyhow!("aircraft {id}: the library refused the configuration: {e:?}")
            })?;
            wind::configure(
                &mut state,
                scenario.wind_ratio() as f32,
                spec.link.compensate_ms,
                spec.gains.phase_gate_deg.to_radians() as f32,
            )
            .map_err(|e| {
                anyhow!(
                    "aircraft {id}: the library refused the wind bound {} or the link settings ({} ms, gate {} deg): {e:?}",
                    scenario.wind_ratio(),
                    spec.link.compensate_ms,
                    spec.gains.phase_gate_deg
                )
            })?;
            let estimator = if spec.wind_aware.mode == WindAwareMode::Onboard {
                Some(
                    Estimator::new(spec.wind_aware.estimator_tau_s as f32).map_err(|e| {
                        anyhow!(
                            "aircraft {id}: the library refused the estimator's time constant {} s: {e:?}",
                            spec.wind_aware.estimator_tau_s
                        )
                    })?,
                )
            } else {
                None
            };
            let mut noise = Rng::new(spec.seed, 100 + i as u64);
            let sigma = spec.gps.noise_m * core::f64::consts::FRAC_1_SQRT_2;
            let gps_error = [sigma * noise.normal(), sigma * noise.normal()];
            let body = if scenario.rover().is_some() {
                Airframe::Rover(Rover::new(east_m, north_m, heading_rad))
            } else {
                Airframe::FixedWing(Body::new(east_m, north_m, heading_rad))
            };
            aircraft.push(Aircraft {
                id,
                state,
                body,
                roll_setpoint_rad: 0.0,
                steering_demand_rad: 0.0,
                steering_command_rad: 0.0,
                radius_command_m: r,
                theta_rad: 0.0,
                onboard_errors_rad: [f32::NAN; gvf_dcf::MAX_NEIGHBORS],
                fresh_neighbors: 0,
                gps_error,
                last_step_ok: true,
                last_glitched: false,
                next_send_s: if link_period_s.is_finite() {
                    phase_rng.range(0.0, link_period_s)
                } else {
                    f64::INFINITY
                },
                noise,
                aware_noise: Rng::new(spec.seed, 200 + i as u64),
                estimator,
                gate_speed_mps: scenario.speed_mps() as f32,
                next_wind_s: 0.0,
            });
        }
        let mut neighbors = vec![Vec::new(); n];
        for reg in formation.registrations() {
            let other = formation
                .index_of(reg.neighbor_id)
                .context("registration names an unknown aircraft")?;
            let ac = &mut aircraft[reg.aircraft];
            // As the ground script does: a DCF_REG_TABLE with desired_sigma in tenths of a degree.
            ac.state
                .handle_reg_table(ac.id, reg.neighbor_id, reg.sigma_ddeg)
                .map_err(|e| {
                    anyhow!(
                        "aircraft {}: the library refused neighbour {} (desired_sigma {} tenths of a degree): {e:?}",
                        ac.id,
                        reg.neighbor_id,
                        reg.sigma_ddeg
                    )
                })?;
            neighbors[reg.aircraft].push(other);
        }
        let wind = WindField::new(&spec.wind, spec.seed, dt_s);
        let [wind_east_mps, wind_north_mps] = wind.at(0.0);
        let edges = edge_angles(formation);
        let tau = spec.aircraft.roll_time_constant_s;
        let edge_slots = find_edge_slots(&aircraft, formation);
        let faults = &spec.faults;
        let tick_of = |t_s: f64| (t_s / dt_s).round() as u64;
        let index = |id: u8| {
            formation
                .index_of(id)
                .context("fault names an unknown aircraft")
        };
        let mut events = Vec::new();
        for r in &faults.reconfigure {
            let mut next = formation.clone();
            if let Some(angles) = &r.desired_angles_ddeg {
                next.angles_ddeg = angles.clone();
            }
            events.push((tick_of(r.t_s), Event::Clear));
            events.push((tick_of(r.t_s + r.gap_s), Event::Register(next)));
        }
        let mut glitches = Vec::new();
        for g in &faults.gps_glitches {
            let start = tick_of(g.t_s);
            glitches.push((index(g.id)?, start, start + u64::from(g.ticks), g.offset_m));
        }
        let mut nan_positions = Vec::new();
        for g in &faults.nan_positions {
            let start = tick_of(g.t_s);
            nan_positions.push((index(g.id)?, start, start + u64::from(g.ticks)));
        }
        let silent = formation
            .ids
            .iter()
            .map(|id| faults.silent_ids.contains(id))
            .collect();
        let (late_probability, late_delay_s) = faults
            .late
            .as_ref()
            .map_or((0.0, 0.0), |l| (l.probability, l.delay_ms / 1000.0));
        Ok(Sim {
            aircraft,
            neighbors,
            dt_s,
            steps: (spec.duration_s / dt_s).round() as u64,
            record_every: (spec.navigation_hz / spec.record_hz).round().max(1.0) as u64,
            track,
            s,
            rover: scenario.rover().map(|r| {
                RoverParams::new(
                    r.speed_mps,
                    r.max_steering_deg,
                    r.wheelbase_m,
                    r.steering_time_constant_s,
                    dt_s,
                )
            }),
            model: Params {
                airspeed_mps: scenario.speed_mps(),
                wind_east_mps,
                wind_north_mps,
                roll_alpha: roll_alpha(tau, dt_s),
                roll_max_rad: spec.gains.roll_max_rad,
                dt_s,
            },
            wind,
            aware: spec.wind_aware.mode,
            airspeed_noise: spec.wind_aware.airspeed_noise_mps,
            wind_noise: spec.wind_aware.wind_noise_mps,
            estimate_sums: (0.0, 0.0, 0, 0.0),
            gps_a,
            gps_b: (1.0 - gps_a * gps_a).sqrt(),
            gps_noise: spec.gps.noise_m * core::f64::consts::FRAC_1_SQRT_2,
            vel_noise: spec.gps.velocity_noise_mps,
            link_period_s,
            loss: spec.link.loss,
            latency_s: spec.link.latency_ms / 1000.0,
            jitter_s: spec.link.jitter_ms / 1000.0,
            blackouts: spec.link.blackouts_s.clone(),
            link_rng: Rng::new(spec.seed, 2),
            pending: Vec::new(),
            edges,
            edge_slots,
            clock_start_ms: faults.clock_start_ms,
            silent,
            duplicate: faults.duplicate,
            duplicate_delay_s: faults.duplicate_delay_ms / 1000.0,
            late_probability,
            late_delay_s,
            fault_rng: Rng::new(spec.seed, 3),
            events,
            next_event: 0,
            glitches,
            nan_positions,
        })
    }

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

    /// One navigation tick at time `t` for every aircraft, then the model over one period.
    pub fn tick(&mut self, t: f64, result: &mut RunResult) {
        let now_ms = self.clock_ms(t);
        let step = (t / self.dt_s).round() as u64;
        if self.next_event < self.events.len() {
            self.run_events(step, &mut result.faults);
        }
        // Deliver what has arrived.
        if !self.pending.is_empty() {
            let mut k = 0;
            while k < self.pending.len() {
                let msg = self.pending[k];
                if msg.arrival_s <= t {
                    self.pending.swap_remove(k);
                    let arrival_ms = self.clock_ms(msg.arrival_s);
                    let to = &mut self.aircraft[msg.to];
                    match wind::receive_phase_gated(
                        &mut to.state,
                        msg.from_id,
                        msg.theta_rad,
                        arrival_ms,
                        to.gate_speed_mps,
                    ) {
                        Ok(()) => result.link.delivered += 1,
                        Err(Error::PhaseGated) => result.link.gated += 1,
                        Err(_) => {}
                    }
                } else {
                    k += 1;
                }
            }
        }
        let [wind_east, wind_north] = self.wind.at(t);
        self.model.wind_east_mps = wind_east;
        self.model.wind_north_mps = wind_north;
        let model = self.model;
        for i in 0..self.aircraft.len() {
            let ac = &mut self.aircraft[i];
            let [mut ve, mut vn] = match &ac.body {
                Airframe::FixedWing(body) => body.ground_velocity_mps(&model),
                Airframe::Rover(rover) => {
                    rover.ground_velocity_mps(self.rover.as_ref().expect("a rover's parameters"))
                }
            };
            if self.gps_noise > 0.0 {
                ac.gps_error[0] =
                    self.gps_a * ac.gps_error[0] + self.gps_b * self.gps_noise * ac.noise.normal();
                ac.gps_error[1] =
                    self.gps_a * ac.gps_error[1] + self.gps_b * self.gps_noise * ac.noise.normal();
            }
            if self.vel_noise > 0.0 {
                ve += self.vel_noise * ac.noise.normal();
                vn += self.vel_noise * ac.noise.normal();
            }
            let (mut east, mut north) = (
                ac.body.east_m() + ac.gps_error[0],
                ac.body.north_m() + ac.gps_error[1],
            );
            ac.last_glitched = false;
            for &(a, first, end, offset) in &self.glitches {
                if a == i && (first..end).contains(&step) {
                    east += offset[0];
                    north += offset[1];
                    result.faults.glitch_ticks += 1;
                    ac.last_glitched = true;
                }
            }
            for &(a, first, end) in &self.nan_positions {
                if a == i && (first..end).contains(&step) {
                    east = f64::NAN;
                    north = f64::NAN;
                    result.faults.nan_ticks += 1;
                }
            }
            let input = TickInput {
                vehicle: Vehicle {
                    position_east_m: east as f32,
                    position_north_m: north as f32,
                    velocity_east_mps: ve as f32,
                    velocity_north_mps: vn as f32,
                    pitch_rad: 0.0,
                },
                center_east_m: self.track.center_m[0] as f32,
                center_north_m: self.track.center_m[1] as f32,
                now_ms,
                ..TickInput::default()
            };
            // What the aircraft believes of the wind and its airspeed, if it flies the wind-aware
            // tick this time.
            let due = t + 1e-9 >= ac.next_wind_s;
            let believed = match self.aware {
                WindAwareMode::Off => None,
                WindAwareMode::True if !due => Some(None),
                WindAwareMode::True => {
                    let mut noisy = |sigma: f64| {
                        if sigma > 0.0 {
                            sigma * ac.aware_noise.normal()
                        } else {
                            0.0
                        }
                    };
                    Some(Some(WindInput {
                        east_mps: (wind_east + noisy(self.wind_noise)) as f32,
                        north_mps: (wind_north + noisy(self.wind_noise)) as f32,
                        airspeed_mps: (model.airspeed_mps + noisy(self.airspeed_noise)) as f32,
                    }))
                }
                WindAwareMode::Onboard => ac.estimator.as_mut().and_then(|estimator| {
                    // A refused sample (a NaN or absurd velocity) is left out, as on board.
                    let _ = estimator.update(ve as f32, vn as f32, self.dt_s as f32);
                    let e = estimator.estimate().ok()?;
                    let sums = &mut self.estimate_sums;
                    let error = (f64::from(e.east_mps) - wind_east)
                        .hypot(f64::from(e.north_mps) - wind_north);
                    sums.0 += error * error;
                    sums.1 += (f64::from(e.airspeed_mps) - model.airspeed_mps).powi(2);
                    sums.2 += 1;
                    sums.3 = sums.3.max(error);
                    let first = result.wind.estimate_ready_s[i].is_none();
                    result.wind.estimate_ready_s[i].get_or_insert(t);
                    Some((due || first).then_some(WindInput {
                        east_mps: e.east_mps,
                        north_mps: e.north_mps,
                        airspeed_mps: e.airspeed_mps,
                    }))
                }),
            };
            let mut output = TickOutput::default();
            let accepted = match &believed {
                Some(update) => {
                    if let Some(w) = update {
                        ac.next_wind_s = t + WIND_UPDATE_S;
                        ac.gate_speed_mps = w.airspeed_mps;
                        if wind::set_wind(&mut ac.state, w).is_err() {
                            result.wind.refused_winds += 1;
                        }
                    }
                    result.wind.wind_ticks += 1;
                    wind::step_wind_into(&ac.state, &input, &mut output)
                }
                None => {
                    result.wind.plain_ticks += 1;
                    ac.gate_speed_mps = ve.hypot(vn) as f32;
                    ac.state
                        .step_into(&input, &mut output)
                        .map(|degenerate| degenerate.is_some())
                }
            };
            ac.last_step_ok = accepted.is_ok() && output.is_finite();
            match accepted {
                Ok(_) if !output.is_finite() => {
                    // Never flown: counted, and the previous command is kept.
                    result.nonfinite_outputs += 1;
                }
                Ok(degenerate) => {
                    if degenerate {
                        result.degenerate_ticks += 1;
                    }
                    ac.roll_setpoint_rad = f64::from(output.gvf.roll_setpoint_rad);
                    if let Some(p) = &self.rover {
                        // The steering guidance: the turn rate at the measured ground speed.
                        let demand = steering_demand_rad(
                            f64::from(output.gvf.omega_rad_s),
                            ve.hypot(vn),
                            p.wheelbase_m,
                        );
                        ac.steering_demand_rad = demand;
                        ac.steering_command_rad = bound_steering(demand, p.max_steering_rad);
                        if let Some(stats) = result.steering.as_mut() {
                            stats.commands[i] += 1;
                            if demand.abs() > p.max_steering_rad {
                                stats.clamped[i] += 1;
                            }
                            if demand.abs() > stats.max_demand_rad[i] {
                                stats.max_demand_rad[i] = demand.abs();
                                stats.max_demand_time_s[i] = t;
                            }
                        }
                    }
                    ac.radius_command_m = f64::from(output.radius_command_m);
                    ac.theta_rad = output.theta_rad;
                    let out = &output;
                    ac.fresh_neighbors = out.neighbor_fresh_mask.count_ones() as u8;
                    for (slot, e) in ac.onboard_errors_rad.iter_mut().enumerate() {
                        *e = if out.neighbor_fresh_mask & (1 << slot) != 0 {
                            out.neighbor_error_rad[slot]
                        } else {
                            f32::NAN
                        };
                    }
                }
                Err(_) => {
                    // Nothing was written: keep flying the previous command (the glue's rule).
                    result.step_errors += 1;
                }
            }
            match &mut ac.body {
                Airframe::FixedWing(body) => body.advance(&model, ac.roll_setpoint_rad),
                Airframe::Rover(rover) => {
                    let p = self.rover.as_ref().expect("a rover's parameters");
                    rover.advance(p, ac.steering_command_rad);
                    if let Some(stats) = result.steering.as_mut() {
                        let rate = rover.turn_rate_rad_s(p).abs();
                        stats.max_turn_rate_rad_s[i] = stats.max_turn_rate_rad_s[i].max(rate);
                    }
                }
            }
        }
        self.wind.advance();
        // Broadcast phases.
        for i in 0..self.aircraft.len() {
            // The glue sends right after an accepted tick only: after a refused one the broadcast
            // waits for the next accepted tick.
            if self.aircraft[i].next_send_s > t || !self.aircraft[i].last_step_ok {
                continue;
            }
            self.aircraft[i].next_send_s += self.link_period_s;
            if self.silent[i] {
                continue;
            }
            if self.aircraft[i].last_glitched {
                result.faults.glitched_broadcasts += 1;
            }
            let (from_id, theta_rad) = (self.aircraft[i].id, self.aircraft[i].theta_rad);
            let sender_off = self.radio_off(t);
            for &to in &self.neighbors[i] {
                result.link.sent += 1;
                let mut arrival_s = t
                    + self.latency_s
                    + if self.jitter_s > 0.0 {
                        self.link_rng.range(0.0, self.jitter_s)
                    } else {
                        0.0
                    };
                if sender_off || self.radio_off(arrival_s) {
                    result.link.blacked_out += 1;
                    continue;
                }
                if self.link_rng.chance(self.loss) {
                    result.link.lost += 1;
                    continue;
                }
                if self.late_probability > 0.0 && self.fault_rng.chance(self.late_probability) {
                    result.faults.late += 1;
                    arrival_s += self.late_delay_s;
                    if self.radio_off(arrival_s) {
                        result.link.blacked_out += 1;
                        continue;
                    }
                }
                let message = Message {
                    arrival_s,
                    to,
                    from_id,
                    theta_rad,
                };
                self.pending.push(message);
                if self.duplicate > 0.0 && self.fault_rng.chance(self.duplicate) {
                    let copy_s = arrival_s + self.fault_rng.range(0.0, self.duplicate_delay_s);
                    if !self.radio_off(copy_s) {
                        result.faults.duplicated += 1;
                        self.pending.push(Message {
                            arrival_s: copy_s,
                            ..message
                        });
                    }
                }
            }
        }
    }

    fn record(&self, t: f64, trace: &mut Trace) {
        trace.t.push(t);
        for ac in &self.aircraft {
            trace.east.push(ac.body.east_m());
            trace.north.push(ac.body.north_m());
            trace.radius_command.push(ac.radius_command_m);
            trace.roll.push(ac.body.roll_rad());
            if let Some(rover) = ac.body.rover() {
                trace.steering_demand.push(ac.steering_demand_rad);
                trace.steering.push(rover.steering_rad);
            }
            trace.fresh_neighbors.push(ac.fresh_neighbors);
        }
        for &(tail, head, angle) in &self.edges {
            let e =
                wrap_pi(wrap_pi(self.true_phase(tail) - self.true_phase(head)) - self.s * angle);
            trace.polar_error_deg.push(e.to_degrees());
            if self.aware == WindAwareMode::Off {
                trace.edge_error_deg.push(e.to_degrees());
            } else {
                let (a, b) = (self.flown_phase(tail, t), self.flown_phase(head, t));
                let e = wrap_pi(wrap_pi(a - b) - self.s * angle);
                trace.edge_error_deg.push(e.to_degrees());
            }
        }
        for (&(tail, _, _), &slot) in self.edges.iter().zip(&self.edge_slots) {
            trace
                .onboard_error_deg
                .push(f64::from(self.aircraft[tail].onboard_errors_rad[slot]).to_degrees());
        }
    }
}

/// Sets up and runs a scenario.
pub fn simulate(scenario: &Scenario, record: bool) -> Result<RunResult> {
    Ok(Sim::new(scenario)?.run(record))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_stays_in_range() {
        for a in [-10.0, -3.2, -core::f64::consts::PI, 0.0, 3.2, 7.0] {
            let w = wrap_pi(a);
            assert!(w > -core::f64::consts::PI - 1e-12 && w <= core::f64::consts::PI + 1e-12);
            assert!(
                ((a - w) / core::f64::consts::TAU).fract().abs() < 1e-9
                    || ((a - w) / core::f64::consts::TAU).fract().abs() > 1.0 - 1e-9
            );
        }
    }
}
