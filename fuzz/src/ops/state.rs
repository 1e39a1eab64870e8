//! The calls on the state's configuration and neighbour table: `gvf_dcf_init`,
//! `gvf_dcf_set_config`, `gvf_dcf_get_config`, the registrations, the phases received, the count
//! and the slots.

use crate::args::Ptr;
use crate::harness::Harness;
use crate::harness::check::{
    Check, angle_ok, check_out, config_refusal, config_valid, confinement, nominal_flyable,
    out_value, outcomes, refusal, written,
};
use crate::harness::model::{Model, Nbr};
use crate::op::{Call, Op, call, not_this};
use crate::{PI, SENTINEL};
use gvf_dcf::ffi::{
    GVF_DCF_STATUS_CONFINEMENT, GVF_DCF_STATUS_EMPTY_SLOT, GVF_DCF_STATUS_INVALID_CONFIG,
    GVF_DCF_STATUS_INVALID_ID, GVF_DCF_STATUS_NOT_ADDRESSED, GVF_DCF_STATUS_NOT_FINITE,
    GVF_DCF_STATUS_OK, GVF_DCF_STATUS_OUT_OF_RANGE, GVF_DCF_STATUS_TABLE_FULL,
    GVF_DCF_STATUS_UNKNOWN_NEIGHBOR, gvf_dcf_clear_neighbors, gvf_dcf_get_config,
    gvf_dcf_get_neighbor, gvf_dcf_handle_reg_table, gvf_dcf_init, gvf_dcf_neighbor_count,
    gvf_dcf_receive_phase, gvf_dcf_register_neighbor, gvf_dcf_set_config,
};
use gvf_dcf::{Config, MAX_NEIGHBORS, NeighborInfo, State};

/// `gvf_dcf_init` (tag 0).
pub(crate) const INIT: Call = call!(
    Init {
        state,
        own,
        config,
        config_ptr
    },
    Harness::run_init
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_init(&mut self, op: &Op, before: &State) {
        let Op::Init {
            state,
            own,
            config,
            config_ptr,
        } = *op
        else {
            not_this(op);
        };
        let own = self.resolve(own);
        let mut c = config.to_config();
        let sp = self.state_ptr(state);
        let cp = self.buf_arg(config_ptr, &mut c);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_init(sp, own, cp) };
        let checks = [Check::Ptr(state), Check::versioned::<Config>(config_ptr)];
        self.common(op, st, &checks, before, true);
        if refusal(&checks).is_some() {
            return;
        }
        let valid = config_valid(&c);
        if own != 0 && valid {
            ensure!(op, st == GVF_DCF_STATUS_OK, "valid init refused: {st}");
        } else {
            ensure!(op, st != GVF_DCF_STATUS_OK, "invalid init accepted");
            if own != 0 {
                let expected = config_refusal(&c);
                ensure!(op, st == expected, "init gave {st}, expected {expected}");
            } else if valid {
                ensure!(op, st == GVF_DCF_STATUS_INVALID_ID, "own id 0 gave {st}");
            }
        }
        if st == GVF_DCF_STATUS_OK {
            // A new state flies circles without wind, latency or gate, whatever the old
            // one did.
            self.model = Some(Model::new(own, c));
            self.known_uninit = false;
        }
    }
}

/// `gvf_dcf_set_config` (tag 1).
pub(crate) const SET_CONFIG: Call = call!(
    SetConfig {
        state,
        config,
        config_ptr
    },
    Harness::run_set_config
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_set_config(&mut self, op: &Op, before: &State) {
        let Op::SetConfig {
            state,
            config,
            config_ptr,
        } = *op
        else {
            not_this(op);
        };
        let mut c = config.to_config();
        let sp = self.state_ptr(state);
        let cp = self.buf_arg(config_ptr, &mut c);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_set_config(sp, cp) };
        let checks = [Check::Ptr(state), Check::versioned::<Config>(config_ptr)];
        self.common(op, st, &checks, before, true);
        if !self.check_init_status(op, st, refusal(&checks).is_none()) {
            return;
        }
        let Some(model) = self.model.as_mut() else {
            return;
        };
        let n = model.neighbors.len();
        if !config_valid(&c) {
            let expected = config_refusal(&c);
            ensure!(
                op,
                st == expected,
                "set_config gave {st}, expected {expected}"
            );
        } else {
            // The order of State::set_config: the table's size, the link latency within
            // the timeout, the nominal member of the state's shape, then the confinement
            // on it.
            let f = model.shape.inner_factor();
            let expected = outcomes(&[
                (
                    Some(n <= c.max_neighbors as usize),
                    GVF_DCF_STATUS_TABLE_FULL,
                ),
                (
                    Some(c.timeout_ms >= model.latency_ms),
                    GVF_DCF_STATUS_INVALID_CONFIG,
                ),
                (
                    nominal_flyable(f, c.radius_m),
                    GVF_DCF_STATUS_INVALID_CONFIG,
                ),
                (confinement(f, &c, n), GVF_DCF_STATUS_CONFINEMENT),
            ]);
            ensure!(
                op,
                expected.contains(&st),
                "set_config with {n} neighbours on {:?} gave {st}, expected {expected:?}",
                model.shape
            );
        }
        if st == GVF_DCF_STATUS_OK {
            model.config = c;
        }
    }
}

/// `gvf_dcf_get_config` (tag 2).
pub(crate) const GET_CONFIG: Call = call!(GetConfig { state, out }, Harness::run_get_config);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_get_config(&mut self, op: &Op, before: &State) {
        let Op::GetConfig { state, out } = *op else {
            not_this(op);
        };
        let mut o: Config = out_value(out);
        let start = o;
        let sp = self.state_ptr(state);
        let op_ = self.arg(out.ptr(), &mut o);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_get_config(sp, op_) };
        let checks = [Check::versioned::<Config>(out), Check::Ptr(state)];
        self.common(op, st, &checks, before, false);
        check_out(op, st, &o, &start);
        if self.check_init_status(op, st, refusal(&checks).is_none()) {
            ensure!(op, st == GVF_DCF_STATUS_OK, "get_config gave {st}");
        }
    }
}

/// `gvf_dcf_register_neighbor` (tag 3).
pub(crate) const REGISTER: Call = call!(Register { state, id, sigma }, Harness::run_register);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_register(&mut self, op: &Op, before: &State) {
        let Op::Register { state, id, sigma } = *op else {
            not_this(op);
        };
        let id = self.resolve(id);
        let sp = self.state_ptr(state);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_register_neighbor(sp, id, sigma.0) };
        self.common(op, st, &[Check::Ptr(state)], before, true);
        if self.check_init_status(op, st, state == Ptr::Valid) {
            self.check_register(op, st, id, sigma.0);
        }
    }
}

/// `gvf_dcf_clear_neighbors` (tag 4).
pub(crate) const CLEAR: Call = call!(Clear { state }, Harness::run_clear);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_clear(&mut self, op: &Op, before: &State) {
        let Op::Clear { state } = *op else {
            not_this(op);
        };
        let sp = self.state_ptr(state);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_clear_neighbors(sp) };
        self.common(op, st, &[Check::Ptr(state)], before, true);
        if self.check_init_status(op, st, state == Ptr::Valid) {
            ensure!(op, st == GVF_DCF_STATUS_OK, "clear gave {st}");
            if let Some(m) = self.model.as_mut() {
                m.neighbors.clear();
            }
        }
    }
}

/// `gvf_dcf_handle_reg_table` (tag 5).
pub(crate) const REG_TABLE: Call = call!(
    RegTable {
        state,
        ac,
        nei,
        sigma
    },
    Harness::run_reg_table
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_reg_table(&mut self, op: &Op, before: &State) {
        let Op::RegTable {
            state,
            ac,
            nei,
            sigma,
        } = *op
        else {
            not_this(op);
        };
        let (ac, nei) = (self.resolve(ac), self.resolve(nei));
        let sp = self.state_ptr(state);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_handle_reg_table(sp, ac, nei, sigma) };
        self.common(op, st, &[Check::Ptr(state)], before, true);
        if self.check_init_status(op, st, state == Ptr::Valid) {
            if ac != self.own_id() {
                ensure!(op, st == GVF_DCF_STATUS_NOT_ADDRESSED, "gave {st}");
            } else if nei == 0 {
                ensure!(op, st == GVF_DCF_STATUS_OK, "clearing gave {st}");
                if let Some(m) = self.model.as_mut() {
                    m.neighbors.clear();
                }
            } else {
                let sigma_rad = f32::from(sigma) * (PI / 1800.0);
                self.check_register(op, st, nei, sigma_rad);
            }
        }
    }
}

/// `gvf_dcf_receive_phase` (tag 6).
pub(crate) const RECEIVE: Call = call!(
    Receive {
        state,
        id,
        theta,
        time
    },
    Harness::run_receive
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_receive(&mut self, op: &Op, before: &State) {
        let Op::Receive {
            state,
            id,
            theta,
            time,
        } = *op
        else {
            not_this(op);
        };
        let id = self.resolve(id);
        let now = self.time(time);
        let sp = self.state_ptr(state);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_receive_phase(sp, id, theta.0, now) };
        self.common(op, st, &[Check::Ptr(state)], before, true);
        if self.check_init_status(op, st, state == Ptr::Valid) {
            let m = self.model.as_mut().expect("model mode");
            // Aged by the link latency: measured that long before it arrived.
            let measured = now.wrapping_sub(m.latency_ms);
            let slot = m.neighbors.iter_mut().find(|n| id != 0 && n.id == id);
            match (theta.0.is_finite(), slot) {
                (true, Some(slot)) => {
                    ensure!(op, st == GVF_DCF_STATUS_OK, "phase refused: {st}");
                    slot.received = Some(measured);
                    slot.gated = 0;
                }
                (true, None) => {
                    ensure!(op, st == GVF_DCF_STATUS_UNKNOWN_NEIGHBOR, "gave {st}")
                }
                (false, Some(_)) => {
                    ensure!(op, st == GVF_DCF_STATUS_NOT_FINITE, "gave {st}")
                }
                (false, None) => ensure!(
                    op,
                    st == GVF_DCF_STATUS_NOT_FINITE || st == GVF_DCF_STATUS_UNKNOWN_NEIGHBOR,
                    "gave {st}"
                ),
            }
        }
    }
}

/// `gvf_dcf_neighbor_count` (tag 8).
pub(crate) const COUNT: Call = call!(Count { state, out }, Harness::run_count);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_count(&mut self, op: &Op, before: &State) {
        let Op::Count { state, out } = *op else {
            not_this(op);
        };
        // A `uint8_t *` cannot be misaligned: one byte into the scratch buffer is valid.
        let out = if out == Ptr::Misaligned {
            Ptr::Valid
        } else {
            out
        };
        let mut o: u8 = SENTINEL;
        let sp = self.state_ptr(state);
        let op_ = self.arg(out, &mut o);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_neighbor_count(sp, op_) };
        self.common(op, st, &[Check::Ptr(out), Check::Ptr(state)], before, false);
        if !written(st) {
            ensure!(op, o == SENTINEL, "output written on {st}");
        }
        if self.check_init_status(op, st, state == Ptr::Valid && out == Ptr::Valid) {
            ensure!(op, st == GVF_DCF_STATUS_OK, "count gave {st}");
        }
        if st == GVF_DCF_STATUS_OK {
            ensure!(op, usize::from(o) <= MAX_NEIGHBORS, "count {o}");
        }
    }
}

/// `gvf_dcf_get_neighbor` (tag 9).
pub(crate) const GET_NEIGHBOR: Call = call!(
    GetNeighbor {
        state,
        index,
        time,
        out
    },
    Harness::run_get_neighbor
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_get_neighbor(&mut self, op: &Op, before: &State) {
        let Op::GetNeighbor {
            state,
            index,
            time,
            out,
        } = *op
        else {
            not_this(op);
        };
        let now = self.time(time);
        let mut o: NeighborInfo = out_value(out);
        let start = o;
        let sp = self.state_ptr(state);
        let op_ = self.arg(out.ptr(), &mut o);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_get_neighbor(sp, index.0, now, op_) };
        let checks = [Check::versioned::<NeighborInfo>(out), Check::Ptr(state)];
        self.common(op, st, &checks, before, false);
        check_out(op, st, &o, &start);
        if self.check_init_status(op, st, refusal(&checks).is_none()) {
            let m = self.model.as_ref().expect("model mode");
            let i = index.0 as usize;
            if i >= MAX_NEIGHBORS {
                ensure!(op, st == GVF_DCF_STATUS_OUT_OF_RANGE, "gave {st}");
            } else if let Some(&Nbr { id, received, .. }) = m.neighbors.get(i) {
                ensure!(op, st == GVF_DCF_STATUS_OK, "gave {st}");
                ensure!(op, o.id == id, "slot {i} holds {}, expected {id}", o.id);
                let age = received.map_or(u32::MAX, |r| now.wrapping_sub(r));
                ensure!(
                    op,
                    o.has_phase == u8::from(received.is_some()) && o.age_ms == age,
                    "info {o:?}, expected age {age}"
                );
                if received.is_none() {
                    ensure!(op, o.theta_rad == 0.0, "theta before any phase {o:?}");
                }
            } else {
                ensure!(op, st == GVF_DCF_STATUS_EMPTY_SLOT, "gave {st}");
            }
        }
        if st == GVF_DCF_STATUS_OK {
            ensure!(
                op,
                o.id != 0 && o.has_phase <= 1 && o.reserved == [0; 2],
                "bad info {o:?}"
            );
            // A slot with non-finite angles (a corrupted table) is refused.
            ensure!(
                op,
                o.sigma_rad.is_finite() && o.theta_rad.is_finite(),
                "bad info {o:?}"
            );
            if self.model.is_some() {
                ensure!(
                    op,
                    angle_ok(o.sigma_rad) && angle_ok(o.theta_rad),
                    "bad info {o:?}"
                );
            }
        }
    }
}

impl Harness {
    /// The expected outcome of registering `id` with `sigma_rad` (a register call or a
    /// `DCF_REG_TABLE`), and the model's update.
    pub(crate) fn check_register(&mut self, op: &Op, st: i32, id: u8, sigma_rad: f32) {
        let Some(m) = self.model.as_mut() else {
            return;
        };
        let bad_id = id == 0 || id == m.own_id;
        let finite = sigma_rad.is_finite();
        let known = m.neighbors.iter().any(|n| n.id == id);
        let n = m.neighbors.len();
        let room = n < (m.config.max_neighbors as usize).min(MAX_NEIGHBORS);
        let expected: &[i32] = match (bad_id, finite) {
            (true, true) => &[GVF_DCF_STATUS_INVALID_ID],
            (true, false) => &[GVF_DCF_STATUS_INVALID_ID, GVF_DCF_STATUS_NOT_FINITE],
            (false, false) => &[GVF_DCF_STATUS_NOT_FINITE],
            (false, true) if known => &[GVF_DCF_STATUS_OK],
            (false, true) => match (room, confinement(m.shape.inner_factor(), &m.config, n + 1)) {
                (true, Some(true)) => &[GVF_DCF_STATUS_OK],
                (true, Some(false)) => &[GVF_DCF_STATUS_CONFINEMENT],
                (true, None) => &[GVF_DCF_STATUS_OK, GVF_DCF_STATUS_CONFINEMENT],
                (false, Some(false) | None) => {
                    &[GVF_DCF_STATUS_TABLE_FULL, GVF_DCF_STATUS_CONFINEMENT]
                }
                (false, Some(true)) => &[GVF_DCF_STATUS_TABLE_FULL],
            },
        };
        ensure!(
            op,
            expected.contains(&st),
            "registering {id} (sigma {sigma_rad}) with {n} neighbours gave {st}, expected {expected:?}"
        );
        if st == GVF_DCF_STATUS_OK && !known {
            m.neighbors.push(Nbr::new(id));
        }
    }
}
