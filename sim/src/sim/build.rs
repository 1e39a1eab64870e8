//! A run built from its scenario: the aircraft (or rovers) on their starts, each with its library
//! state, the radio, the wind and the fault timeline.

use anyhow::{Context, Result, anyhow};
use gvf_dcf::{Config, State};

use super::{Aircraft, Airframe, Event, Sim};
use crate::graph::Formation;
use crate::model::{Body, Params, roll_alpha};
use crate::rng::Rng;
use crate::rover::{Rover, RoverParams};
use crate::scenario::{Scenario, ScenarioFile, StartSpec, WindAwareMode};
use crate::shape::Track;
use crate::wind::{self, Estimator};
use crate::windfield::WindField;

/// For each edge of `formation`, the slot of the head in the tail's table (0 if absent).
pub(super) fn find_edge_slots(aircraft: &[Aircraft], formation: &Formation) -> Vec<usize> {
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

pub(super) fn edge_angles(formation: &Formation) -> Vec<(usize, usize, f64)> {
    formation
        .edges()
        .iter()
        .map(|e| (e.tail, e.head, e.angle_rad()))
        .collect()
}

impl Sim {
    /// Sets up the aircraft and registers the formation the way the ground script does.
    pub fn new(scenario: &Scenario) -> Result<Sim> {
        let spec = &scenario.spec;
        let formation = &scenario.formation;
        let n = formation.ids.len();
        let config = config_of(spec);
        let s = f64::from(spec.circle.direction.sign());
        let track = scenario.track();
        let r = spec.circle.radius_m;
        let starts = starts(scenario, &track);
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
            let (state, estimator) = library_state(scenario, id, &track, &config)?;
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
        let neighbors = register(formation, &mut aircraft)?;
        let wind = WindField::new(&spec.wind, spec.seed, dt_s);
        let [wind_east_mps, wind_north_mps] = wind.at(0.0);
        let edges = edge_angles(formation);
        let tau = spec.aircraft.roll_time_constant_s;
        let edge_slots = find_edge_slots(&aircraft, formation);
        let faults = &spec.faults;
        let (events, glitches, nan_positions) = fault_timeline(scenario, dt_s)?;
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
}

/// The library's configuration of the scenario's circle and gains.
fn config_of(spec: &ScenarioFile) -> Config {
    Config {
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
    }
}

/// Each aircraft's start: east, north `[m]` and heading `[rad]`.
fn starts(scenario: &Scenario, track: &Track) -> Vec<(f64, f64, f64)> {
    let spec = &scenario.spec;
    let n = scenario.formation.ids.len();
    let center = track.center_m;
    let r = spec.circle.radius_m;
    let s = f64::from(spec.circle.direction.sign());
    let mut start_rng = Rng::new(spec.seed, 0);
    (0..n)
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
            StartSpec::OnCircle { phases_deg } => track.start_on(phases_deg[i].to_radians(), r, s),
        })
        .collect()
}

/// Aircraft `id`'s library state on the track, with the wind bound and link settings, and its
/// on-board wind estimator when it estimates the wind.
fn library_state(
    scenario: &Scenario,
    id: u8,
    track: &Track,
    config: &Config,
) -> Result<(State, Option<Estimator>)> {
    let spec = &scenario.spec;
    let mut state = State::new_on(track.curve.shape(), id, config)
        .map_err(|e| anyhow!("aircraft {id}: the library refused the configuration: {e:?}"))?;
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
    Ok((state, estimator))
}

/// Registers the formation the way the ground script does (one DCF_REG_TABLE per neighbour);
/// returns each aircraft's neighbours (indices) it broadcasts to.
fn register(formation: &Formation, aircraft: &mut [Aircraft]) -> Result<Vec<Vec<usize>>> {
    let n = formation.ids.len();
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
    Ok(neighbors)
}

/// The fault timeline at the tick period `dt_s`: the reconfigurations (events by tick), the GPS
/// glitches and the NaN positions (aircraft index, first tick, end tick).
#[allow(clippy::type_complexity)]
fn fault_timeline(
    scenario: &Scenario,
    dt_s: f64,
) -> Result<(
    Vec<(u64, Event)>,
    Vec<(usize, u64, u64, [f64; 2])>,
    Vec<(usize, u64, u64)>,
)> {
    let formation = &scenario.formation;
    let faults = &scenario.spec.faults;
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
    Ok((events, glitches, nan_positions))
}
