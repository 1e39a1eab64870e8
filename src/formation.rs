//! The distributed circular formation (DCF) law of the paper: each aircraft sets the radius of the
//! circle it tracks from the phase errors to its neighbours, `u = -s k sum_j e_ij`, radius `r + u`.
//!
//! Phases and signs, stated once for the formation:
//! - The phase of an aircraft is `theta = atan2(y - yc, x - xc)`: from east, counter-clockwise, in
//!   `(-pi, pi]` `[rad]`, about the circle's centre `(xc, yc)` (ENU).
//! - The error to neighbour `j` is the paper's, on the circle group:
//!   `e_ij = wrap(wrap(theta_i - theta_j) - s sigma_ij)` in `(-pi, pi]`, where `sigma_ij` is the desired
//!   angle (as the ground script sends it: `+angle` at an edge's tail, `-angle` at its head) and `s` the
//!   direction of travel (`+1` clockwise). Upstream forgets the outer wrap.
//! - Because every `|e_ij| <= pi`, the size command stays in `[r - pi k N, r + pi k N]` for `N`
//!   neighbours; the table refuses any change that would make the smallest commanded curve smaller
//!   than 1 m ([`crate::curve::confinement_holds`]; for a circle the paper's `r - pi k N > 0`).
//! - Clock: `u32` milliseconds that wrap (after about 49.7 days); ages are wrapping differences.

use crate::curve::{ClosedCurve, confinement_holds};
use crate::error::Error;
use crate::math::wrap_pi;
use crate::versioned::{Versioned, versioned};

/// Capacity of the neighbour table (the header's `GVF_DCF_MAX_NEIGHBORS`).
pub const MAX_NEIGHBORS: usize = 8;

/// Phases in a row the phase gate keeps out of one neighbour's record before it takes the next one
/// whatever it says: a late or reordered message is a single event, while a neighbour that keeps
/// contradicting its prediction (it changed its radius, or the prediction rate is wrong) is right.
pub const GATE_MAX_REJECTS: u8 = 2;

/// How a received phase is aged and checked ([`NeighborTable::receive_phase_with`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ReceiveParams {
    /// The configured link latency: the phase was measured this long before it arrived `[ms]`.
    pub latency_ms: u32,
    /// The phase gate: a phase further than this from the prediction of the neighbour's fresh
    /// record is kept out (0: no gate) `[rad]`.
    pub gate_rad: f32,
    /// The rate at which the record is predicted forward to the new phase's time (as in the
    /// formation step) `[rad/ms]`.
    pub phase_rate_rad_per_ms: f32,
    /// A record older than this is not a prediction to gate against `[ms]`.
    pub timeout_ms: u32,
}

/// One slot of the neighbour table. Plain data so that C can hold it; use the functions, not the fields.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Neighbor {
    /// Aircraft id of the neighbour; 0 marks a free slot.
    id: u8,
    /// Non-zero once a phase has been received.
    has_phase: u8,
    /// Phases in a row kept out by the phase gate (at most `GVF_DCF_GATE_MAX_REJECTS`).
    gated_in_row: u8,
    /// Padding, always zero.
    reserved: u8,
    /// Desired angle to this neighbour, wrapped into `(-pi, pi]` `[rad]`.
    sigma_rad: f32,
    /// The neighbour's last received phase, wrapped into `(-pi, pi]` `[rad]`.
    theta_rad: f32,
    /// When that phase arrived `[ms]`.
    received_ms: u32,
}

impl Neighbor {
    /// Takes the wrapped phase `theta_rad` measured at `measured_ms` as the neighbour's record.
    #[inline(always)]
    fn store(&mut self, theta_rad: f32, measured_ms: u32) {
        self.theta_rad = theta_rad;
        self.received_ms = measured_ms;
        self.has_phase = 1;
        self.gated_in_row = 0;
    }
}

/// What the formation knows of one neighbour, for telemetry.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NeighborInfo {
    /// `sizeof(struct gvf_dcf_neighbor_info)`, as `gvf_dcf_neighbor_info_init` sets it; the size of an earlier version of the
    /// struct is served too (the fields it lacks take their defaults), any other value is refused
    /// with `GVF_DCF_STATUS_STRUCT_SIZE` `[bytes]`.
    pub struct_size: u32,
    /// Aircraft id.
    pub id: u8,
    /// 1 once a phase has been received, else 0.
    pub has_phase: u8,
    /// Padding, always zero.
    pub reserved: [u8; 2],
    /// Desired angle `[rad]`.
    pub sigma_rad: f32,
    /// Last received phase (0 before the first) `[rad]`.
    pub theta_rad: f32,
    /// Time since the last phase arrived; the largest `uint32_t` (4294967295) before the first `[ms]`.
    pub age_ms: u32,
}

// The first published size (see `crate::controller`'s list).
versioned!(NeighborInfo => 20; zeroed);

impl Default for NeighborInfo {
    /// No neighbour: id 0, no phase.
    fn default() -> Self {
        NeighborInfo {
            struct_size: NeighborInfo::STRUCT_SIZE,
            id: 0,
            has_phase: 0,
            reserved: [0; 2],
            sigma_rad: 0.0,
            theta_rad: 0.0,
            age_ms: 0,
        }
    }
}

/// The neighbour table: registered neighbours occupy the first slots, in registration order.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NeighborTable {
    slots: [Neighbor; MAX_NEIGHBORS],
}

impl NeighborTable {
    /// Number of registered neighbours. Out of line, its index through `black_box` (the trip
    /// count hidden, the loop not unrolled): one small count that registering and the
    /// configuration's checks share (they run when a message arrives, not per tick; the tick's
    /// loop is `formation_step_into`).
    #[inline(never)]
    pub fn len(&self) -> usize {
        let (mut index, mut count) = (0, 0);
        while let Some(slot) = self.slots.get(index) {
            count += usize::from(slot.id != 0);
            index = core::hint::black_box(index + 1);
        }
        count
    }

    /// `true` when no neighbour is registered.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Forgets every neighbour.
    pub fn clear(&mut self) {
        *self = NeighborTable::default();
    }

    /// Registers neighbour `id` with desired angle `sigma_rad`, or updates the angle of a registered one
    /// (its last phase is kept).
    ///
    /// Refused with [`Error::InvalidId`] for id 0 or `own_id`, [`Error::NotFinite`] for a NaN/Inf angle,
    /// [`Error::TableFull`] when `max_neighbors` are registered, and [`Error::Confinement`] when one more
    /// neighbour would break the confinement condition on `curve` of nominal size `size_m`
    /// ([`confinement_holds`]).
    #[allow(clippy::too_many_arguments)]
    pub fn register<C: ClosedCurve + Copy>(
        &mut self,
        own_id: u8,
        id: u8,
        sigma_rad: f32,
        max_neighbors: usize,
        curve: &C,
        size_m: f32,
        gain_k: f32,
    ) -> Result<(), Error> {
        if id == 0 || id == own_id {
            return Err(Error::InvalidId);
        }
        if !sigma_rad.is_finite() {
            return Err(Error::NotFinite);
        }
        self.insert(id, sigma_rad, max_neighbors, *curve, size_m, gain_k)
    }

    /// [`NeighborTable::register`] once its arguments are checked. Out of line, and given the
    /// curve by value: the checks before it return with no registers saved, and the call is a
    /// jump with every argument in a register.
    #[inline(never)]
    fn insert<C: ClosedCurve>(
        &mut self,
        id: u8,
        sigma_rad: f32,
        max_neighbors: usize,
        curve: C,
        size_m: f32,
        gain_k: f32,
    ) -> Result<(), Error> {
        let sigma_rad = wrap_stored(sigma_rad);
        if let Some(slot) = self.slot_mut(id) {
            slot.sigma_rad = sigma_rad;
            return Ok(());
        }
        let count = self.len();
        if count >= max_neighbors.min(MAX_NEIGHBORS) {
            return Err(Error::TableFull);
        }
        if !confinement_holds(&curve, size_m, gain_k, count + 1) {
            return Err(Error::Confinement);
        }
        // Id 0 marks a free slot: the first one.
        let slot = self.slot_mut(0).ok_or(Error::TableFull)?;
        *slot = Neighbor {
            id,
            sigma_rad,
            ..Neighbor::default()
        };
        Ok(())
    }

    /// The first slot whose id is `id` (0: the first free slot). Out of line, and its index
    /// passed through `black_box` so that the compiler neither sees the trip count nor unrolls
    /// the search: one small loop that registering and receiving share.
    #[inline(never)]
    fn slot_mut(&mut self, id: u8) -> Option<&mut Neighbor> {
        let mut index = 0;
        while let Some(slot) = self.slots.get(index) {
            if slot.id == id {
                return self.slots.get_mut(index);
            }
            index = core::hint::black_box(index + 1);
        }
        None
    }

    /// The slot of neighbour `id`, for a finite received phase: [`Error::NotFinite`],
    /// [`Error::UnknownNeighbor`] otherwise.
    #[inline(always)]
    fn receiving_slot(&mut self, id: u8, theta_rad: f32) -> Result<&mut Neighbor, Error> {
        if !theta_rad.is_finite() {
            return Err(Error::NotFinite);
        }
        if id == 0 {
            return Err(Error::UnknownNeighbor);
        }
        self.slot_mut(id).ok_or(Error::UnknownNeighbor)
    }

    /// Stores the phase `theta_rad` that neighbour `id` sent, measured at `measured_ms` (its arrival
    /// time less the link latency), with no gate.
    pub fn receive_phase(&mut self, id: u8, theta_rad: f32, measured_ms: u32) -> Result<(), Error> {
        self.receiving_slot(id, theta_rad)?
            .store(wrap_stored(theta_rad), measured_ms);
        Ok(())
    }

    /// Stores the phase `theta_rad` that neighbour `id` sent, received at `now_ms`, as measured
    /// `params.latency_ms` earlier (its age, and so its prediction and freshness, include the
    /// latency). With a gate, a phase that contradicts the prediction of the neighbour's fresh
    /// record, `|wrap(theta - (theta_j + rate age))| > gate`, is kept out ([`Error::PhaseGated`]; the
    /// record stays) unless [`GATE_MAX_REJECTS`] in a row were kept out already.
    pub fn receive_phase_with(
        &mut self,
        id: u8,
        theta_rad: f32,
        now_ms: u32,
        params: &ReceiveParams,
    ) -> Result<(), Error> {
        let slot = self.receiving_slot(id, theta_rad)?;
        let theta_rad = wrap_stored(theta_rad);
        let measured_ms = now_ms.wrapping_sub(params.latency_ms);
        let gated = params.gate_rad > 0.0
            && slot.has_phase != 0
            && slot.gated_in_row < GATE_MAX_REJECTS
            && is_fresh(slot.received_ms, now_ms, params.timeout_ms);
        if gated {
            // Signed: a latency raised since the record was stored can put it after this phase.
            let age_ms = measured_ms.wrapping_sub(slot.received_ms) as i32;
            let predicted = slot.theta_rad + params.phase_rate_rad_per_ms * age_ms as f32;
            if wrap_stored(theta_rad - predicted).abs() > params.gate_rad {
                slot.gated_in_row += 1;
                return Err(Error::PhaseGated);
            }
        }
        slot.store(theta_rad, measured_ms);
        Ok(())
    }

    /// The neighbour in slot `index`, with its age at `now_ms`.
    pub fn info(&self, index: usize, now_ms: u32) -> Result<NeighborInfo, Error> {
        let slot = self.slots.get(index).ok_or(Error::OutOfRange)?;
        if slot.id == 0 {
            return Err(Error::EmptySlot);
        }
        // Angles are wrapped and finite when stored; only a table overwritten by hand holds others.
        // Both finite, in one compare: `x * 0` is a zero for a finite `x` and NaN for the others.
        if slot.sigma_rad * 0.0 + slot.theta_rad * 0.0 != 0.0 {
            return Err(Error::OutOfRange);
        }
        Ok(NeighborInfo {
            struct_size: NeighborInfo::STRUCT_SIZE,
            id: slot.id,
            has_phase: u8::from(slot.has_phase != 0),
            reserved: [0; 2],
            sigma_rad: slot.sigma_rad,
            theta_rad: if slot.has_phase != 0 {
                slot.theta_rad
            } else {
                0.0
            },
            age_ms: if slot.has_phase != 0 {
                now_ms.wrapping_sub(slot.received_ms)
            } else {
                u32::MAX
            },
        })
    }
}

/// [`wrap_pi`] for the table's setup calls (register, receive), out of line: one copy that they
/// share instead of one inlined at each use (the tick inlines its own).
#[inline(never)]
fn wrap_stored(angle_rad: f32) -> f32 {
    wrap_pi(angle_rad)
}

/// Parameters of one formation step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FormationParams {
    /// Direction of travel `s` (`+1` clockwise, `-1` counter-clockwise).
    pub s: f32,
    /// Formation gain `k` `[m/rad]`.
    pub gain_k: f32,
    /// A phase older than this is left out `[ms]`.
    pub timeout_ms: u32,
    /// Rate at which neighbours' phases are predicted forward, `-s v / r` (0 to use them as received,
    /// as upstream does) `[rad/ms]`.
    pub phase_rate_rad_per_ms: f32,
}

/// The result of one formation step: the sums, and the error to each neighbour slot by slot in table
/// order.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FormationStep {
    /// The correction, the fresh mask and the counts.
    pub totals: FormationTotals,
    /// Error `e_ij` to each fresh neighbour, 0 for the others `[rad]`.
    pub errors_rad: [f32; MAX_NEIGHBORS],
}

/// The paper's error `e_ij = wrap(wrap(theta_i - theta_j) - s sigma_ij)` `[rad]`, with no
/// trigonometry. One wrap of the whole difference is the same element of the circle group as the two
/// wraps; [`wrap_pi`] subtracts the nearest whole turn without a branch (exactly, for angles already
/// in `(-pi, pi]` and a phase predicted a little forward).
#[inline]
pub fn phase_error(theta_i_rad: f32, theta_j_rad: f32, s: f32, sigma_rad: f32) -> f32 {
    wrap_pi(theta_i_rad - theta_j_rad - s * sigma_rad)
}

/// `true` when a phase received at `received_ms` is at most `timeout_ms` old at `now_ms`.
#[inline]
pub fn is_fresh(received_ms: u32, now_ms: u32, timeout_ms: u32) -> bool {
    now_ms.wrapping_sub(received_ms) <= timeout_ms
}

/// The sums of one formation step (the part of [`FormationStep`] that is not slot by slot).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FormationTotals {
    /// Radius correction `u = -s k sum(e_ij)` over the fresh neighbours `[m]`.
    pub u_m: f32,
    /// Bit `i` set where the neighbour in slot `i` is fresh (used).
    pub fresh_mask: u8,
    /// Number of fresh neighbours.
    pub fresh_count: u8,
    /// Number of registered neighbours.
    pub neighbor_count: u8,
}

/// The formation law for an aircraft at phase `theta_i_rad` at `now_ms`.
#[inline]
pub fn formation_step(
    table: &NeighborTable,
    theta_i_rad: f32,
    params: &FormationParams,
    now_ms: u32,
) -> FormationStep {
    let mut errors_rad = [0.0; MAX_NEIGHBORS];
    let totals = formation_step_into(table, theta_i_rad, params, now_ms, &mut errors_rad);
    FormationStep { totals, errors_rad }
}

/// [`formation_step`] writing the error of each fresh neighbour into `errors_rad` (slot by slot;
/// the other entries are left as they are: pass zeros) and returning the sums.
#[inline(always)]
pub fn formation_step_into(
    table: &NeighborTable,
    theta_i_rad: f32,
    params: &FormationParams,
    now_ms: u32,
    errors_rad: &mut [f32; MAX_NEIGHBORS],
) -> FormationTotals {
    let mut error_sum = 0.0;
    let mut fresh_count = 0u8;
    let mut mask = 0u32;
    // The slot's mask bit runs along with it (no shift by the index), and ends as the bit of the
    // first slot past the neighbours: its index is their count (no counter).
    let mut bit = 1u32;
    for (slot, error_out) in table.slots.iter().zip(errors_rad.iter_mut()) {
        if slot.id == 0 {
            // Registered neighbours occupy the first slots (`register` fills the first free one and
            // only `clear` frees slots): the rest of the table is empty.
            break;
        }
        if slot.has_phase != 0 && is_fresh(slot.received_ms, now_ms, params.timeout_ms) {
            let age_ms = now_ms.wrapping_sub(slot.received_ms);
            let predicted = slot.theta_rad + params.phase_rate_rad_per_ms * age_ms as f32;
            let e = phase_error(theta_i_rad, predicted, params.s, slot.sigma_rad);
            *error_out = e;
            mask |= bit;
            fresh_count += 1;
            error_sum += e;
        }
        bit <<= 1;
    }
    // At most `MAX_NEIGHBORS` (8) slots: the bit is at most 1 << 8, the mask within 8 bits.
    let (fresh_mask, neighbor_count) = (mask as u8, bit.trailing_zeros() as u8);
    FormationTotals {
        u_m: -params.s * params.gain_k * error_sum,
        fresh_mask,
        fresh_count,
        neighbor_count,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::CircleFamily;
    use crate::math::PI;

    const OWN: u8 = 1;

    fn params(s: f32) -> FormationParams {
        FormationParams {
            s,
            gain_k: 10.0,
            timeout_ms: 1500,
            phase_rate_rad_per_ms: 0.0,
        }
    }

    fn table_with(neighbors: &[(u8, f32)]) -> NeighborTable {
        let mut table = NeighborTable::default();
        for &(id, sigma) in neighbors {
            table
                .register(OWN, id, sigma, MAX_NEIGHBORS, &CircleFamily, 80.0, 1.0)
                .expect("registration");
        }
        table
    }

    #[test]
    fn given_no_neighbour_when_stepping_then_the_radius_is_unchanged() {
        let step = formation_step(&NeighborTable::default(), 1.0, &params(1.0), 0);
        assert_eq!(step.totals.u_m, 0.0);
        assert_eq!(
            (step.totals.fresh_count, step.totals.neighbor_count),
            (0, 0)
        );
    }

    #[test]
    fn given_one_neighbour_behind_counter_clockwise_when_stepping_then_i_widens_to_wait() {
        // Counter-clockwise (s = -1): phases grow. I am ahead by 0.2 rad, so I fly a bigger circle.
        let mut table = table_with(&[(2, 0.0)]);
        table.receive_phase(2, 0.8, 1000).expect("known");
        let step = formation_step(&table, 1.0, &params(-1.0), 1200);
        assert!(
            (step.errors_rad[0] - 0.2).abs() < 1e-6,
            "error {}",
            step.errors_rad[0]
        );
        assert!(
            (step.totals.u_m - 2.0).abs() < 1e-5,
            "u {}",
            step.totals.u_m
        );
        assert_eq!(step.totals.fresh_mask, 0b1);
    }

    #[test]
    fn given_one_neighbour_behind_clockwise_when_stepping_then_i_widens_too() {
        // Clockwise (s = +1): phases shrink. My phase is smaller by 0.2 rad: I am ahead.
        let mut table = table_with(&[(2, 0.0)]);
        table.receive_phase(2, 1.0, 0).expect("known");
        let step = formation_step(&table, 0.8, &params(1.0), 0);
        assert!(
            (step.totals.u_m - 2.0).abs() < 1e-5,
            "u {}",
            step.totals.u_m
        );
    }

    #[test]
    fn given_many_neighbours_when_stepping_then_errors_add_up() {
        let mut table = table_with(&[(2, 0.1), (3, -0.1), (4, 0.0)]);
        for id in 2..=4 {
            table.receive_phase(id, 0.0, 0).expect("known");
        }
        let step = formation_step(&table, 0.5, &params(-1.0), 10);
        let expected = [0.5 + 0.1, 0.5 - 0.1, 0.5];
        for (slot, want) in expected.iter().enumerate() {
            assert!(
                (step.errors_rad[slot] - want).abs() < 1e-6,
                "slot {slot}: {} vs {want}",
                step.errors_rad[slot]
            );
        }
        assert!(
            (step.totals.u_m - 10.0 * 1.5).abs() < 1e-4,
            "u {}",
            step.totals.u_m
        );
        assert_eq!(step.totals.fresh_count, 3);
    }

    #[test]
    fn given_a_stale_neighbour_when_stepping_then_it_is_left_out() {
        let mut table = table_with(&[(2, 0.0), (3, 0.0)]);
        table.receive_phase(2, 0.0, 0).expect("known");
        table.receive_phase(3, 0.0, 2000).expect("known");
        let step = formation_step(&table, 0.3, &params(-1.0), 2000);
        assert_eq!(step.totals.fresh_mask, 0b10);
        assert_eq!(table.info(0, 2000).expect("registered").age_ms, 2000);
        assert_eq!(step.errors_rad[0], 0.0);
        assert!((step.totals.u_m - 3.0).abs() < 1e-5);
    }

    #[test]
    fn given_a_neighbour_never_heard_when_stepping_then_its_age_is_max() {
        let table = table_with(&[(2, 0.0)]);
        let step = formation_step(&table, 0.3, &params(-1.0), 5);
        assert_eq!((step.totals.fresh_mask, step.totals.neighbor_count), (0, 1));
        assert_eq!(table.info(0, 5).expect("registered").age_ms, u32::MAX);
    }

    #[test]
    fn given_the_clock_wraps_when_stepping_then_ages_stay_small() {
        let mut table = table_with(&[(2, 0.0)]);
        table.receive_phase(2, 0.0, u32::MAX - 99).expect("known");
        let step = formation_step(&table, 0.1, &params(-1.0), 100);
        assert_eq!(
            table.info(0, 100).expect("registered").age_ms,
            200,
            "age across the wrap"
        );
        assert_eq!(step.totals.fresh_mask, 0b1, "fresh across the wrap");
        assert!(is_fresh(u32::MAX, 5, 10) && !is_fresh(u32::MAX - 20, 5, 10));
    }

    #[test]
    fn given_desired_angles_near_half_a_turn_when_stepping_then_the_error_stays_wrapped() {
        // theta_i - theta_j = 3.0, sigma = -3.0 with s = +1: upstream gets 6.0, the paper 6.0 - 2 pi.
        let e = phase_error(1.5, -1.5, 1.0, -3.0);
        assert!((e - (6.0 - 2.0 * PI)).abs() < 1e-5, "error {e}");
        assert!(e > -PI && e <= PI);
        assert!((phase_error(3.1, -3.1, 1.0, 0.0) - (6.2 - 2.0 * PI)).abs() < 1e-5);
    }

    #[test]
    fn given_phase_prediction_when_stepping_then_old_phases_move_forward() {
        let mut table = table_with(&[(2, 0.0)]);
        table.receive_phase(2, 0.5, 0).expect("known");
        let mut p = params(-1.0);
        p.phase_rate_rad_per_ms = 13.0 / 80.0 / 1000.0; // counter-clockwise: phases grow
        let step = formation_step(&table, 0.5 + 0.5 * 13.0 / 80.0, &p, 500);
        assert!(
            step.errors_rad[0].abs() < 1e-5,
            "predicted error {}",
            step.errors_rad[0]
        );
    }

    #[test]
    fn registration_refusals_are_distinct() {
        let mut table = NeighborTable::default();
        assert_eq!(
            table.register(OWN, 0, 0.0, 4, &CircleFamily, 80.0, 1.0),
            Err(Error::InvalidId)
        );
        assert_eq!(
            table.register(OWN, OWN, 0.0, 4, &CircleFamily, 80.0, 1.0),
            Err(Error::InvalidId)
        );
        assert_eq!(
            table.register(OWN, 2, f32::NAN, 4, &CircleFamily, 80.0, 1.0),
            Err(Error::NotFinite)
        );
        // A bad id is refused before a bad angle, and neither is stored.
        for id in [0, OWN] {
            assert_eq!(
                table.register(OWN, id, f32::INFINITY, 4, &CircleFamily, 80.0, 1.0),
                Err(Error::InvalidId)
            );
        }
        assert!(table.is_empty());
        for id in 2..=3 {
            table
                .register(OWN, id, 0.0, 2, &CircleFamily, 80.0, 1.0)
                .expect("room");
        }
        assert_eq!(
            table.register(OWN, 9, 0.0, 2, &CircleFamily, 80.0, 1.0),
            Err(Error::TableFull)
        );
        assert_eq!(
            table.register(OWN, 2, 1.0, 2, &CircleFamily, 80.0, 1.0),
            Ok(()),
            "updating needs no room"
        );
        // r = 80, k = 10: two neighbours give 80 - 62.8 > 0, three give 80 - 94.2 < 0.
        let mut table = NeighborTable::default();
        table
            .register(OWN, 2, 0.0, 8, &CircleFamily, 80.0, 10.0)
            .expect("one");
        table
            .register(OWN, 3, 0.0, 8, &CircleFamily, 80.0, 10.0)
            .expect("two");
        assert_eq!(
            table.register(OWN, 4, 0.0, 8, &CircleFamily, 80.0, 10.0),
            Err(Error::Confinement)
        );
        assert_eq!(table.len(), 2);
    }

    #[test]
    fn receiving_from_strangers_is_reported() {
        let mut table = table_with(&[(2, 0.0)]);
        assert_eq!(table.receive_phase(7, 0.0, 0), Err(Error::UnknownNeighbor));
        assert_eq!(table.receive_phase(0, 0.0, 0), Err(Error::UnknownNeighbor));
        assert_eq!(
            table.receive_phase(2, f32::INFINITY, 0),
            Err(Error::NotFinite)
        );
        table.receive_phase(2, 10.0, 3).expect("known");
        let info = table.info(0, 5).expect("slot 0");
        assert!((info.theta_rad - wrap_pi(10.0)).abs() < 1e-6 && info.age_ms == 2);
        assert_eq!(table.info(1, 0), Err(Error::EmptySlot));
        assert_eq!(table.info(MAX_NEIGHBORS, 0), Err(Error::OutOfRange));
    }

    #[test]
    fn given_a_table_overwritten_by_hand_when_reading_a_slot_then_only_finite_angles_are_served() {
        let mut table = table_with(&[(2, 0.0)]);
        table.receive_phase(2, 0.5, 0).expect("known");
        for (sigma, theta) in [
            (f32::NAN, 0.5),
            (0.0, f32::INFINITY),
            (f32::NEG_INFINITY, 0.5),
        ] {
            table.slots[0].sigma_rad = sigma;
            table.slots[0].theta_rad = theta;
            assert_eq!(table.info(0, 0), Err(Error::OutOfRange), "{sigma} {theta}");
        }
        // Finite but unwrapped angles are served as they are.
        table.slots[0].sigma_rad = 1e30;
        table.slots[0].theta_rad = -f32::MAX;
        let info = table.info(0, 0).expect("finite");
        assert_eq!((info.sigma_rad, info.theta_rad), (1e30, -f32::MAX));
    }

    #[test]
    fn clearing_empties_the_table() {
        let mut table = table_with(&[(2, 0.0), (3, 0.0)]);
        table.clear();
        assert!(table.is_empty());
        assert_eq!(table.receive_phase(2, 0.0, 0), Err(Error::UnknownNeighbor));
    }
}
