//! The neighbour calls: registration, received phases, the link's latency and gate.

use super::*;
use crate::error::Error;
use crate::formation::{NeighborInfo, ReceiveParams};

impl State {
    /// Registers (or updates) neighbour `id` with desired angle `sigma_rad`.
    /// Refused ([`Error::Confinement`]) if one more neighbour would break the confinement bound on
    /// the state's shape.
    pub fn register_neighbor(&mut self, id: u8, sigma_rad: f32) -> Result<(), Error> {
        self.check_initialized()?;
        let shape = self.track.shape()?;
        let c = &self.config;
        self.table.register(
            self.own_id,
            id,
            sigma_rad,
            c.max_neighbors as usize,
            &shape,
            c.radius_m,
            c.gain_k,
        )
    }

    /// [`State::link_latency_ms`] and [`State::phase_gate_rad`], refused ([`Error::OutOfRange`])
    /// outside the ranges of [`State::set_link`] (a state overwritten by hand).
    pub(crate) fn checked_link(&self) -> Result<(u32, f32), Error> {
        let (latency_ms, gate_rad) = (self.link_latency_ms, self.phase_gate_rad);
        if latency_ms <= MAX_LATENCY_MS && in_range(gate_rad, 0.0, crate::math::PI) {
            Ok((latency_ms, gate_rad))
        } else {
            Err(Error::OutOfRange)
        }
    }

    /// Sets the link's handling: `latency_ms`, how long before its arrival a received phase was
    /// measured (at most [`MAX_LATENCY_MS`] and the configuration's timeout), and `phase_gate_rad`,
    /// in `[0, pi]` (0: off), how far a received phase may be from the prediction of the
    /// neighbour's fresh record ([`State::receive_phase_gated`]). Refused, and nothing changed:
    /// [`Error::NotFinite`], [`Error::InvalidConfig`].
    pub fn set_link(&mut self, latency_ms: u32, phase_gate_rad: f32) -> Result<(), Error> {
        self.check_initialized()?;
        if !phase_gate_rad.is_finite() {
            return Err(Error::NotFinite);
        }
        if latency_ms > MAX_LATENCY_MS.min(self.config.timeout_ms)
            || !in_range(phase_gate_rad, 0.0, crate::math::PI)
        {
            return Err(Error::InvalidConfig);
        }
        self.link_latency_ms = latency_ms;
        self.phase_gate_rad = phase_gate_rad;
        Ok(())
    }

    /// The configured link latency `[ms]` ([`State::set_link`]).
    pub fn link_latency_ms(&self) -> u32 {
        self.link_latency_ms
    }

    /// The phase gate `[rad]` (0: off; [`State::set_link`]).
    pub fn phase_gate_rad(&self) -> f32 {
        self.phase_gate_rad
    }

    /// Forgets every neighbour.
    pub fn clear_neighbors(&mut self) -> Result<(), Error> {
        self.check_initialized()?;
        self.table.clear();
        Ok(())
    }

    /// Handles a `DCF_REG_TABLE` message: ignored ([`Error::NotAddressed`]) unless `ac_id` is this
    /// aircraft; `nei_id = 0` clears the table; otherwise registers `nei_id` with the desired angle
    /// `desired_sigma_decideg` in tenths of a degree (900 = 90 degrees), as the ground script sends it.
    pub fn handle_reg_table(
        &mut self,
        ac_id: u8,
        nei_id: u8,
        desired_sigma_decideg: i16,
    ) -> Result<(), Error> {
        self.check_initialized()?;
        if ac_id != self.own_id {
            return Err(Error::NotAddressed);
        }
        if nei_id == 0 {
            return self.clear_neighbors();
        }
        let sigma_rad = f32::from(desired_sigma_decideg) * (crate::math::PI / 1800.0);
        self.register_neighbor(nei_id, sigma_rad)
    }

    /// Stores a neighbour's phase (a `DCF_THETA` message from `sender_id`) received at `now_ms`.
    /// The phase is aged by the configured link latency ([`State::set_link`]); no gate (the gate
    /// needs the speed: [`State::receive_phase_gated`]).
    pub fn receive_phase(
        &mut self,
        sender_id: u8,
        theta_rad: f32,
        now_ms: u32,
    ) -> Result<(), Error> {
        self.check_initialized()?;
        let measured_ms = now_ms.wrapping_sub(self.link_latency_ms);
        self.table.receive_phase(sender_id, theta_rad, measured_ms)
    }

    /// [`State::receive_phase`] through the phase gate: the neighbour's fresh record is predicted
    /// forward at the rate of an aircraft at `speed_mps` (the ground speed) on the nominal member,
    /// or, while a wind is set ([`State::wind_active`]), at the wind phase's rate as the wind tick
    /// predicts; a phase further from that than the gate is kept out ([`Error::PhaseGated`], the
    /// record stays; after [`crate::formation::GATE_MAX_REJECTS`] in a row the next is taken). With
    /// the gate off, or `speed_mps` 0 or not finite, no phase is gated.
    pub fn receive_phase_gated(
        &mut self,
        sender_id: u8,
        theta_rad: f32,
        now_ms: u32,
        speed_mps: f32,
    ) -> Result<(), Error> {
        self.check_initialized()?;
        // While a wind is set, phases advance at the wind phase's speed (the wind tick's prediction).
        let speed_mps = match self.track.wind_of()? {
            Some(family) if finite_nonzero(speed_mps) => family.phase_speed_mps(),
            _ => speed_mps,
        };
        let rate = speed_mps * self.phase_rate_per_mps;
        let gate_rad = if finite_nonzero(rate) {
            self.phase_gate_rad
        } else {
            0.0
        };
        let params = ReceiveParams {
            latency_ms: self.link_latency_ms,
            gate_rad,
            phase_rate_rad_per_ms: rate,
            timeout_ms: self.config.timeout_ms,
        };
        self.table
            .receive_phase_with(sender_id, theta_rad, now_ms, &params)
    }

    /// The neighbour in table slot `index` (0-based), with its age at `now_ms`.
    pub fn neighbor_info(&self, index: usize, now_ms: u32) -> Result<NeighborInfo, Error> {
        self.check_initialized()?;
        self.table.info(index, now_ms)
    }
}

/// `x` is finite and not zero (of either sign), as one unsigned range test on its bits: the
/// magnitude's bits lie in `[1, f32::MAX]` (0 is zero, above are the infinities and NaNs), one
/// compare instead of the normal and subnormal ranges tested apart.
#[inline(always)]
fn finite_nonzero(x: f32) -> bool {
    (x.to_bits() & 0x7fff_ffff).wrapping_sub(1) < f32::MAX.to_bits()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::test_support::*;

    #[test]
    fn finite_nonzero_takes_every_finite_value_but_zero() {
        for x in [
            1.0,
            -1.0,
            f32::MAX,
            f32::MIN,
            f32::MIN_POSITIVE,
            1e-45,
            -1e-45,
        ] {
            assert!(finite_nonzero(x), "{x}");
        }
        for x in [
            0.0,
            -0.0,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            -f32::NAN,
        ] {
            assert!(!finite_nonzero(x), "{x}");
        }
    }

    #[test]
    fn given_reg_table_messages_when_handled_then_they_register_refuse_and_clear() {
        let mut state = State::new(1, &Config::default()).expect("valid");
        assert_eq!(state.handle_reg_table(2, 3, 900), Err(Error::NotAddressed));
        state.handle_reg_table(1, 3, 900).expect("room");
        let info = state.neighbor_info(0, 0).expect("slot");
        assert_eq!(info.id, 3);
        assert!(
            (info.sigma_rad - crate::math::PI / 2.0).abs() < 1e-6,
            "{info:?}"
        );
        state.handle_reg_table(1, 3, -1800).expect("an update");
        let sigma = state.neighbor_info(0, 0).expect("slot").sigma_rad;
        assert!((sigma - crate::math::PI).abs() < 1e-6, "wrapped: {sigma}");
        assert_eq!(state.handle_reg_table(1, 1, 0), Err(Error::InvalidId));
        // r = 80 m, k = 10: two neighbours keep the confinement, a third breaks it.
        state.handle_reg_table(1, 4, 0).expect("room");
        assert_eq!(state.handle_reg_table(1, 5, 0), Err(Error::Confinement));
        state.handle_reg_table(1, 0, 0).expect("clears");
        assert_eq!(state.neighbor_info(0, 0), Err(Error::EmptySlot));
    }

    #[test]
    fn given_a_latency_when_receiving_then_the_phase_is_aged_by_it() {
        let mut state = State::new(1, &Config::default()).expect("valid");
        state.register_neighbor(2, 0.0).expect("room");
        state.set_link(200, 0.0).expect("valid");
        state.receive_phase(2, 0.3, 1000).expect("known");
        assert_eq!(state.neighbor_info(0, 1000).expect("slot").age_ms, 200);
        // The prediction moves it forward by its true age (clockwise: -v / r per second).
        let input = tick_input();
        let out = state.step(&input).expect("flies").output;
        let speed = (4.0f32 * 4.0 + 12.0 * 12.0).sqrt();
        let predicted = 0.3 - speed / 80.0 * 0.4;
        let expected = crate::math::wrap_pi(out.theta_rad - predicted);
        assert!(
            (out.neighbor_error_rad[0] - expected).abs() < 1e-5,
            "{out:?}"
        );
        assert_eq!(
            state.set_link(1501, 0.0),
            Err(Error::InvalidConfig),
            "above the timeout"
        );
        assert_eq!(state.set_link(100, 3.2), Err(Error::InvalidConfig));
        assert_eq!(state.set_link(100, f32::NAN), Err(Error::NotFinite));
        let short = Config {
            timeout_ms: 150,
            ..Config::default()
        };
        assert_eq!(
            state.set_config(&short),
            Err(Error::InvalidConfig),
            "timeout below the latency"
        );
    }

    #[test]
    fn given_a_gate_when_a_late_phase_arrives_then_it_is_kept_out_until_it_persists() {
        let mut state = State::new(1, &Config::default()).expect("valid");
        state.register_neighbor(2, 0.0).expect("room");
        state.set_link(0, 0.1).expect("valid");
        // 13 m/s on 80 m, clockwise: -0.1625 rad/s.
        state.receive_phase_gated(2, 1.0, 0, 13.0).expect("first");
        state
            .receive_phase_gated(2, 1.0 - 0.1625 * 0.5, 500, 13.0)
            .expect("on time");
        // A message measured 2 s earlier: 0.325 rad behind its prediction.
        let late = 1.0 + 0.1625 * 1.5;
        assert_eq!(
            state.receive_phase_gated(2, late, 1000, 13.0),
            Err(Error::PhaseGated)
        );
        let kept = state.neighbor_info(0, 1000).expect("slot");
        assert_eq!((kept.theta_rad, kept.age_ms), (1.0 - 0.1625 * 0.5, 500));
        assert_eq!(
            state.receive_phase_gated(2, late, 1000, 13.0),
            Err(Error::PhaseGated)
        );
        // The third in a row is taken: the prediction is what is wrong.
        state
            .receive_phase_gated(2, late, 1000, 13.0)
            .expect("persists");
        assert_eq!(state.neighbor_info(0, 1000).expect("slot").theta_rad, late);
        // No speed, or no gate: nothing is gated.
        state
            .receive_phase_gated(2, -2.0, 1100, 0.0)
            .expect("no speed");
        state.set_link(0, 0.0).expect("valid");
        state
            .receive_phase_gated(2, 2.0, 1200, 13.0)
            .expect("no gate");
        // A stale record is no prediction.
        state.set_link(0, 0.1).expect("valid");
        state
            .receive_phase_gated(2, -1.0, 5000, 13.0)
            .expect("stale record");
    }
}
