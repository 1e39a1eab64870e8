//! One navigation tick of every aircraft (the library's tick on what it senses and hears), the
//! radio between them, the model over one period, and the sample recorded.

use gvf_dcf::{Error, TickInput, TickOutput, Vehicle};

use super::{Airframe, Message, RunResult, Sim, Trace, WIND_UPDATE_S};
use crate::angle::wrap_pi;
use crate::rover::{bound_steering, steering_demand_rad};
use crate::scenario::WindAwareMode;
use crate::wind::{self, WindInput};

impl Sim {
    /// One navigation tick at time `t` for every aircraft, then the model over one period.
    pub fn tick(&mut self, t: f64, result: &mut RunResult) {
        let now_ms = self.clock_ms(t);
        let step = (t / self.dt_s).round() as u64;
        if self.next_event < self.events.len() {
            self.run_events(step, &mut result.faults);
        }
        self.deliver(t, result);
        let [wind_east, wind_north] = self.wind.at(t);
        self.model.wind_east_mps = wind_east;
        self.model.wind_north_mps = wind_north;
        for i in 0..self.aircraft.len() {
            self.tick_aircraft(i, t, now_ms, step, result);
        }
        self.wind.advance();
        self.broadcast(t, result);
    }

    /// Delivers the messages that have arrived by `t`, through each receiver's phase gate.
    fn deliver(&mut self, t: f64, result: &mut RunResult) {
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
    }

    /// Aircraft `i`'s tick: what it senses, the wind it believes, the library's tick, the command
    /// it then flies, and its model over one period.
    fn tick_aircraft(&mut self, i: usize, t: f64, now_ms: u32, step: u64, result: &mut RunResult) {
        let model = self.model;
        let (input, ve, vn) = self.sense(i, step, now_ms, result);
        let believed = self.believed_wind(i, t, ve, vn, result);
        let ac = &mut self.aircraft[i];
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
                self.follow(i, t, &output, ve.hypot(vn), result);
            }
            Err(_) => {
                // Nothing was written: keep flying the previous command (the glue's rule).
                result.step_errors += 1;
            }
        }
        let ac = &mut self.aircraft[i];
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

    /// What aircraft `i` senses at `step` (its GPS position with its error, glitches and NaN
    /// faults, its ground velocity with its noise), as the tick's input, and the velocity east and
    /// north `[m/s]`.
    fn sense(
        &mut self,
        i: usize,
        step: u64,
        now_ms: u32,
        result: &mut RunResult,
    ) -> (TickInput, f64, f64) {
        let model = self.model;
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
        (input, ve, vn)
    }

    /// What aircraft `i` believes of the wind and its airspeed, if it flies the wind-aware tick this
    /// time (`None`: the plain tick; `Some(None)`: the wind-aware tick on the wind last given).
    fn believed_wind(
        &mut self,
        i: usize,
        t: f64,
        ve: f64,
        vn: f64,
        result: &mut RunResult,
    ) -> Option<Option<WindInput>> {
        let model = self.model;
        let (wind_east, wind_north) = (model.wind_east_mps, model.wind_north_mps);
        let ac = &mut self.aircraft[i];
        let due = t + 1e-9 >= ac.next_wind_s;
        match self.aware {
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
                let error =
                    (f64::from(e.east_mps) - wind_east).hypot(f64::from(e.north_mps) - wind_north);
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
        }
    }

    /// Aircraft `i` takes the accepted `output` of its tick at `t`: the roll (or, for a rover, the
    /// steering at `ground_speed_mps`), and what it reports.
    fn follow(
        &mut self,
        i: usize,
        t: f64,
        output: &TickOutput,
        ground_speed_mps: f64,
        result: &mut RunResult,
    ) {
        let ac = &mut self.aircraft[i];
        ac.roll_setpoint_rad = f64::from(output.gvf.roll_setpoint_rad);
        if let Some(p) = &self.rover {
            // The steering guidance: the turn rate at the measured ground speed.
            let demand = steering_demand_rad(
                f64::from(output.gvf.omega_rad_s),
                ground_speed_mps,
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
        let out = output;
        ac.fresh_neighbors = out.neighbor_fresh_mask.count_ones() as u8;
        for (slot, e) in ac.onboard_errors_rad.iter_mut().enumerate() {
            *e = if out.neighbor_fresh_mask & (1 << slot) != 0 {
                out.neighbor_error_rad[slot]
            } else {
                f32::NAN
            };
        }
    }

    /// Broadcasts the phases due at `t`, through the link's loss, blackouts, latency and faults.
    fn broadcast(&mut self, t: f64, result: &mut RunResult) {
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

    pub(super) fn record(&self, t: f64, trace: &mut Trace) {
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
