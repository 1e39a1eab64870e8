//! The late radio: `gvf_dcf_set_link`, `gvf_dcf_get_link` and `gvf_dcf_receive_phase_gated`, the
//! latency and the phase gate.

use crate::PI;
use crate::abi::{GATE_MAX_REJECTS, MAX_LATENCY_MS, Neighbor, Wind};
use crate::args::{Buf, Latency, Ptr, U};
use crate::harness::Harness;
use crate::harness::check::{
    Check, Statuses, angle_between, bytes_of, check_unwritten, in_range, is_sentinel, out_value,
    outcomes, refusal, sentinel,
};
use crate::harness::model::{Model, ShapeModel};
use crate::op::{Call, Op, call, not_this};
use crate::ops::wind::wind_effect;
use gvf_dcf::ffi::{
    GVF_DCF_STATUS_INVALID_CONFIG, GVF_DCF_STATUS_NOT_FINITE, GVF_DCF_STATUS_NOT_INITIALIZED,
    GVF_DCF_STATUS_NULL_POINTER, GVF_DCF_STATUS_OK, GVF_DCF_STATUS_OUT_OF_RANGE,
    GVF_DCF_STATUS_PHASE_GATED, GVF_DCF_STATUS_UNKNOWN_NEIGHBOR, gvf_dcf_get_link,
    gvf_dcf_get_neighbor, gvf_dcf_get_wind, gvf_dcf_receive_phase_gated, gvf_dcf_set_link,
};
use gvf_dcf::{Config, MAX_NEIGHBORS, NeighborInfo, State};
use std::mem::size_of;

/// The offset of the neighbour table in a `gvf_dcf_state`: after the magic (`u32`), the own id and
/// its padding (four bytes), the configuration and the phase rate (`f32`), as the header lays
/// the state out (checked by a unit test).
pub(crate) const TABLE_OFFSET: usize = 8 + size_of::<Config>() + 4;
/// The size of one neighbour slot.
pub(crate) const SLOT_SIZE: usize = size_of::<Neighbor>();
/// The offset in a slot of its count of phases kept out by the gate (`id`, `has_phase`, then
/// `gated_in_row`, as the header lays the slot out).
pub(crate) const GATED_FIELD: usize = 2;

/// `gvf_dcf_set_link` (tag 26).
pub(crate) const SET_LINK: Call = call!(
    SetLink {
        state,
        latency,
        gate
    },
    Harness::run_set_link
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_set_link(&mut self, op: &Op, before: &State) {
        let Op::SetLink {
            state,
            latency,
            gate,
        } = *op
        else {
            not_this(op);
        };
        let latency = self.latency(latency);
        let g = gate.0.0;
        let timeout = self.read_config_and_shape().map(|(c, _)| c.timeout_ms);
        let sp = self.state_ptr(state);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_set_link(sp, latency, g) };
        self.common(op, st, &[Check::Ptr(state)], before, true);
        let ptr_ok = state == Ptr::Valid;
        let model = self.check_init_status(op, st, ptr_ok);
        // The latency's bound is the timeout: the model's, or that of a raw state whose
        // configuration reads.
        let timeout = if model {
            self.model.as_ref().map(|m| m.config.timeout_ms)
        } else {
            timeout.filter(|_| ptr_ok)
        };
        if let Some(timeout) = timeout {
            let expected = outcomes(&[
                (Some(g.is_finite()), GVF_DCF_STATUS_NOT_FINITE),
                (
                    Some(latency <= MAX_LATENCY_MS.min(timeout) && in_range(g, 0.0, PI)),
                    GVF_DCF_STATUS_INVALID_CONFIG,
                ),
            ]);
            self.check_setter(op, st, [model, true], &expected, |m| {
                m.latency_ms = latency;
                m.gate_rad = g;
            });
        }
        if st == GVF_DCF_STATUS_OK {
            let read = self.read_link();
            ensure!(
                op,
                read.map(|(l, g)| (l, g.to_bits())) == Some((latency, g.to_bits())),
                "set_link({latency}, {g}) then get_link gave {read:?}"
            );
        }
    }
}

/// `gvf_dcf_get_link` (tag 27).
pub(crate) const GET_LINK: Call = call!(
    GetLink {
        state,
        latency_out,
        gate_out
    },
    Harness::run_get_link
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_get_link(&mut self, op: &Op, before: &State) {
        let Op::GetLink {
            state,
            latency_out,
            gate_out,
        } = *op
        else {
            not_this(op);
        };
        // A `uint32_t *` and a `float *`: both can be misaligned.
        let (mut l, mut g): (u32, f32) = (sentinel(), sentinel());
        let sp = self.state_ptr(state);
        let lp = self.arg(latency_out, &mut l);
        let gp = self.arg(gate_out, &mut g);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_get_link(sp, lp, gp) };
        let checks = [
            Check::Ptr(latency_out),
            Check::Ptr(gate_out),
            Check::Ptr(state),
        ];
        self.common(op, st, &checks, before, false);
        check_unwritten(op, st, is_sentinel(&l) && is_sentinel(&g));
        Statuses(
            "get_link",
            &[
                GVF_DCF_STATUS_OK,
                GVF_DCF_STATUS_NULL_POINTER,
                GVF_DCF_STATUS_NOT_INITIALIZED,
                GVF_DCF_STATUS_OUT_OF_RANGE,
            ],
        )
        .check(op, st);
        if self.check_init_status(op, st, refusal(&checks).is_none()) {
            let m = self.model.as_ref().expect("model mode");
            ensure!(
                op,
                st == GVF_DCF_STATUS_OK && l == m.latency_ms && g.to_bits() == m.gate_rad.to_bits(),
                "get_link gave {st}, {l} and {g}, set {} and {}",
                m.latency_ms,
                m.gate_rad
            );
        }
        if st == GVF_DCF_STATUS_OK {
            ensure!(
                op,
                l <= MAX_LATENCY_MS && in_range(g, 0.0, PI),
                "get_link gave {l} and {g}"
            );
        }
    }
}

/// `gvf_dcf_receive_phase_gated` (tag 28).
pub(crate) const RECEIVE_GATED: Call = call!(
    ReceiveGated {
        state,
        id,
        theta,
        time,
        speed
    },
    Harness::run_receive_gated
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_receive_gated(&mut self, op: &Op, before: &State) {
        let Op::ReceiveGated {
            state,
            id,
            theta,
            time,
            speed,
        } = *op
        else {
            not_this(op);
        };
        let id = self.resolve(id);
        let now = self.time(time);
        // What the gate decides, from the model and the record the library holds.
        let expected = if state == Ptr::Valid {
            self.gate_outcome(id, theta.0, now, speed.0)
        } else {
            None
        };
        let sp = self.state_ptr(state);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_receive_phase_gated(sp, id, theta.0, now, speed.0) };
        let gated = st == GVF_DCF_STATUS_PHASE_GATED;
        if gated {
            self.check_gated_bytes(op, before, id);
        }
        // A gated phase changes the neighbour's count of phases kept out and nothing else
        // (checked above): the common checks see the state after it.
        let unchanged = if gated { self.state } else { *before };
        self.common(op, st, &[Check::Ptr(state)], &unchanged, true);
        Statuses(
            "receive_phase_gated",
            &[
                GVF_DCF_STATUS_OK,
                GVF_DCF_STATUS_NULL_POINTER,
                GVF_DCF_STATUS_NOT_INITIALIZED,
                GVF_DCF_STATUS_NOT_FINITE,
                GVF_DCF_STATUS_UNKNOWN_NEIGHBOR,
                GVF_DCF_STATUS_PHASE_GATED,
                GVF_DCF_STATUS_OUT_OF_RANGE,
            ],
        )
        .check(op, st);
        if st == GVF_DCF_STATUS_OUT_OF_RANGE {
            // only a state overwritten with a wind tag no setter writes: the prediction's speed
            // reads the wind, and gvf_dcf_get_wind refuses that state the same way
            let mut wind: Wind = out_value(Buf::OK);
            let mut active: u32 = sentinel();
            // SAFETY: valid pointers to live values.
            let gw = unsafe { gvf_dcf_get_wind(&self.state, &mut wind, &mut active) };
            ensure!(
                op,
                gw == GVF_DCF_STATUS_OUT_OF_RANGE,
                "receive_phase_gated gave OUT_OF_RANGE on a state whose wind get_wind reads ({gw})"
            );
        }
        if self.check_init_status(op, st, state == Ptr::Valid) {
            let expected = expected.expect("a model state");
            ensure!(
                op,
                expected.contains(&st),
                "receive_phase_gated({id}, {}, {now}, {}) gave {st}, expected {expected:?}",
                theta.0,
                speed.0
            );
            let m = self.model.as_mut().expect("model mode");
            let measured = now.wrapping_sub(m.latency_ms);
            if let Some(i) = m.slot(id) {
                let nbr = &mut m.neighbors[i];
                if st == GVF_DCF_STATUS_OK {
                    nbr.received = Some(measured);
                    nbr.gated = 0;
                } else if gated {
                    nbr.gated += 1;
                }
            }
        }
    }
}

impl Harness {
    /// The latency and the gate as `gvf_dcf_get_link` reads them.
    pub(crate) fn read_link(&self) -> Option<(u32, f32)> {
        let (mut latency, mut gate): (u32, f32) = (sentinel(), sentinel());
        // SAFETY: valid pointers to live values.
        let st = unsafe { gvf_dcf_get_link(&self.state, &mut latency, &mut gate) };
        (st == GVF_DCF_STATUS_OK).then_some((latency, gate))
    }

    /// The latency a [`Latency`] stands for: the timeout of the state's configuration (the
    /// model's, else the library's, else the default 1500 ms).
    pub(crate) fn latency(&self, latency: Latency) -> u32 {
        let timeout = || {
            self.model
                .as_ref()
                .map(|m| m.config.timeout_ms)
                .or_else(|| self.read_config_and_shape().map(|(c, _)| c.timeout_ms))
                .unwrap_or(Config::default().timeout_ms)
        };
        match latency {
            Latency::Value(U(v)) => v,
            Latency::Timeout => timeout(),
            Latency::TimeoutPlus1 => timeout().wrapping_add(1),
        }
    }

    /// The statuses `gvf_dcf_receive_phase_gated` may return on the model's state (`None` without
    /// a model): NOT_FINITE, UNKNOWN_NEIGHBOR, then the gate: a phase further from the prediction
    /// of the neighbour's fresh record than the gate is kept out, unless it kept out
    /// `GVF_DCF_GATE_MAX_REJECTS` in a row already; with the gate off, `speed_mps` 0 or not
    /// finite, or prediction off, no phase is gated. The prediction is checked in `f64` against the
    /// record the library holds (`gvf_dcf_get_neighbor`), and where `f32` rounding makes the
    /// comparison with the gate too close to call, both outcomes are accepted.
    pub(crate) fn gate_outcome(
        &self,
        id: u8,
        theta: f32,
        now: u32,
        speed: f32,
    ) -> Option<Vec<i32>> {
        use std::f64::consts::{PI, TAU};
        let m = self.model.as_ref()?;
        if !theta.is_finite() {
            return Some(vec![GVF_DCF_STATUS_NOT_FINITE]);
        }
        let Some(i) = m.slot(id) else {
            return Some(vec![GVF_DCF_STATUS_UNKNOWN_NEIGHBOR]);
        };
        let nbr = m.neighbors[i];
        // While a wind is accounted for, the library predicts at the wind phase's mean speed
        // v (1 - k^2) / c0 (c0 the mean of sqrt(1 - k^2 cos^2), its series within 0.16 %), as the
        // wind tick does, whatever finite, non-zero speed it is given.
        let mut relative = 1e-4;
        let speed = match wind_effect(&m.wind, m.wind_bound) {
            // A wind at the epsilon: whether the library accounts for it (and so the rate it
            // predicts at) is too close to call.
            None => return Some(vec![GVF_DCF_STATUS_OK, GVF_DCF_STATUS_PHASE_GATED]),
            Some(Some(effect)) if speed != 0.0 && speed.is_finite() => {
                let k2 = effect.k * effect.k;
                let n = 2000;
                let c0 = (0..n)
                    .map(|j| {
                        let phi = std::f64::consts::TAU * (f64::from(j) + 0.5) / f64::from(n);
                        (1.0 - k2 * phi.cos().powi(2)).sqrt()
                    })
                    .sum::<f64>()
                    / f64::from(n);
                relative = 2e-3;
                (f64::from(m.wind.airspeed_mps) * (1.0 - k2) / c0) as f32
            }
            Some(_) => speed,
        };
        let rate = f64::from(speed) * phase_rate_per_mps(m);
        let considered = m.gate_rad > 0.0
            && speed.is_finite()
            && rate != 0.0
            && nbr.gated < GATE_MAX_REJECTS
            && nbr
                .received
                .is_some_and(|r| now.wrapping_sub(r) <= m.config.timeout_ms);
        if !considered {
            return Some(vec![GVF_DCF_STATUS_OK]);
        }
        let received = nbr.received.expect("considered");
        let mut info: NeighborInfo = out_value(Buf::OK);
        // SAFETY: valid pointers to live values.
        let st = unsafe { gvf_dcf_get_neighbor(&self.state, i as u32, now, &mut info) };
        assert_eq!(
            st, GVF_DCF_STATUS_OK,
            "get_neighbor on the model's slot {i}"
        );
        let measured = now.wrapping_sub(m.latency_ms);
        let age = f64::from(measured.wrapping_sub(received) as i32);
        let advance = rate * age;
        let predicted = f64::from(info.theta_rad) + advance;
        let wrapped = (f64::from(theta) + PI).rem_euclid(TAU) - PI;
        let deviation = angle_between(wrapped, predicted);
        let gate = f64::from(m.gate_rad);
        // The library's f32: the rate (an ellipse's perimeter from its table), the product, the
        // sum, the wraps of the phase and of the difference (by a whole number of f32 turns), and
        // a rate small enough to round to 0 (no gate).
        let tolerance = 1e-6
            + 3e-7 * (f64::from(theta).abs() + predicted.abs() + 4.0 * PI)
            + relative * advance.abs();
        let mut statuses = Vec::new();
        if tolerance > 0.5 || rate.abs() < 1e-37 || deviation >= gate - tolerance {
            if deviation > gate - tolerance || tolerance > 0.5 {
                statuses.push(GVF_DCF_STATUS_PHASE_GATED);
            }
            if deviation <= gate + tolerance || tolerance > 0.5 || rate.abs() < 1e-37 {
                statuses.push(GVF_DCF_STATUS_OK);
            }
        } else {
            statuses.push(GVF_DCF_STATUS_OK);
        }
        Some(statuses)
    }

    /// After PHASE_GATED: the state differs from `before` in one byte, the gate's count of the
    /// first slot holding `id` (which has a phase), one more than it was and at most
    /// `GVF_DCF_GATE_MAX_REJECTS`; with a model, in the model's slot of `id`.
    pub(crate) fn check_gated_bytes(&self, op: &Op, before: &State, id: u8) {
        let (a, b) = (bytes_of(before), bytes_of(&self.state));
        let diffs: Vec<usize> = (0..a.len()).filter(|&i| a[i] != b[i]).collect();
        ensure!(
            op,
            diffs.len() == 1,
            "PHASE_GATED changed the state at bytes {diffs:?}"
        );
        let at = diffs[0];
        let rel = at.wrapping_sub(TABLE_OFFSET);
        let (slot, field) = (rel / SLOT_SIZE, rel % SLOT_SIZE);
        ensure!(
            op,
            at >= TABLE_OFFSET && slot < MAX_NEIGHBORS && field == GATED_FIELD,
            "PHASE_GATED changed byte {at}, not a slot's gate count"
        );
        let first = (0..MAX_NEIGHBORS).find(|&j| a[TABLE_OFFSET + j * SLOT_SIZE] == id);
        ensure!(
            op,
            id != 0
                && first == Some(slot)
                && a[TABLE_OFFSET + slot * SLOT_SIZE + 1] != 0
                && a[at] < GATE_MAX_REJECTS
                && b[at] == a[at] + 1,
            "PHASE_GATED counted {} -> {} in slot {slot} (id {}, phase {}), for id {id}",
            a[at],
            b[at],
            a[TABLE_OFFSET + slot * SLOT_SIZE],
            a[TABLE_OFFSET + slot * SLOT_SIZE + 1]
        );
        if let Some(m) = &self.model {
            ensure!(
                op,
                m.slot(id) == Some(slot) && m.neighbors[slot].gated == a[at],
                "PHASE_GATED in slot {slot}, the model's {:?}",
                m.slot(id).map(|i| m.neighbors[i])
            );
        }
    }
}

/// The rate at which the model's state predicts a neighbour's phase per m/s of speed, `-s / (1000
/// L)` with `L` the nominal member's length per radian of phase (a circle: `r`; an ellipse:
/// `a` times its unit perimeter over `2 pi`), 0 with prediction off `[rad/ms / (m/s)]`.
pub(crate) fn phase_rate_per_mps(m: &Model) -> f64 {
    if m.config.predict_phase == 0 {
        return 0.0;
    }
    let r = f64::from(m.config.radius_m);
    let metres_per_rad = match &m.shape {
        ShapeModel::Circle => r,
        ShapeModel::Ellipse(e) => r * e.unit_perimeter() / std::f64::consts::TAU,
    };
    -f64::from(m.config.direction) / (1000.0 * metres_per_rad)
}
