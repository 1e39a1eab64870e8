//! The harness: each call made through `gvf_dcf::ffi` exactly as C would, and the contract checked
//! after it against a shadow model of the state ([`model`]); the calls themselves and their
//! checks are in `src/ops/`, the checks they share in [`check`].

use crate::SENTINEL;
use crate::args::{Buf, Id, Ptr, Time};
use crate::harness::check::{
    Check, DOCUMENTED, Statuses, bytes_of, check_unwritten, config_bits, config_valid, confinement,
    inner_radius, is_sentinel, out_value, refusal, sentinel, set_struct_size, stored_size,
};
use crate::harness::model::Model;
use crate::op::{Op, decode_ops};
use crate::ops::estimator::EstimatorModel;
use gvf_dcf::ffi::{
    GVF_DCF_STATUS_NOT_INITIALIZED, GVF_DCF_STATUS_NULL_POINTER, GVF_DCF_STATUS_OK,
    GVF_DCF_STATUS_STRUCT_SIZE, gvf_dcf_get_config, gvf_dcf_get_shape, gvf_dcf_neighbor_count,
};
use gvf_dcf::{Config, State, Versioned, WindEstimator};
use std::mem::size_of;

pub(crate) mod check;
pub(crate) mod model;

/// An aligned scratch buffer for misaligned pointers (one byte in).
#[repr(C, align(16))]
pub(crate) struct Scratch([u8; 512]);

/// The calls' common state: the caller-owned `gvf_dcf_state`, the clock, and the model.
pub struct Harness {
    pub(crate) state: State,
    /// `None` while the state holds bytes the harness did not make through `init` (an uninitialised
    /// or corrupted state): then only the contract's model-free checks apply.
    pub(crate) model: Option<Model>,
    /// `true` when the state is known to be uninitialised (all zero, never passed through `init`).
    pub(crate) known_uninit: bool,
    pub(crate) clock: u32,
    pub(crate) scratch: Box<Scratch>,
    /// The caller's one `gvf_dcf_wind_estimator` (all zero at first, as a C `static`).
    pub(crate) estimator: WindEstimator,
    /// What the harness knows of its samples.
    pub(crate) estimator_model: EstimatorModel,
    /// The time-share phase of the last wind the wind tick flew (the model's, in `f64`).
    /// The calls made and the statuses they gave, by the call's name (for the seeds' tests).
    #[cfg(test)]
    pub(crate) seen: std::cell::RefCell<std::collections::BTreeSet<(String, i32)>>,
}

pub(crate) fn fail(op: &Op, what: std::fmt::Arguments) -> ! {
    panic!("contract violated by {op:?}: {what}");
}

impl Default for Harness {
    fn default() -> Self {
        Self::new()
    }
}

impl Harness {
    /// A harness whose state is all zero, as a C `static gvf_dcf_state` before `gvf_dcf_init`.
    pub fn new() -> Self {
        Harness {
            // SAFETY: all-zero bytes are a valid (uninitialised) gvf_dcf_state.
            state: unsafe { std::mem::zeroed() },
            model: None,
            known_uninit: true,
            clock: 0,
            scratch: Box::new(Scratch([SENTINEL; 512])),
            // SAFETY: all-zero bytes are a valid gvf_dcf_wind_estimator (plain data).
            estimator: unsafe { std::mem::zeroed() },
            estimator_model: EstimatorModel::ZEROED,
            #[cfg(test)]
            seen: Default::default(),
        }
    }

    /// Makes the harness's wind estimator hold `bytes` (an estimator overwritten by hand; the
    /// rest, if `bytes` is short, stays zero): only the model-free checks apply to it until a
    /// successful `gvf_dcf_wind_estimator_init`.
    pub fn with_raw_estimator(mut self, bytes: &[u8]) -> Self {
        let n = bytes.len().min(size_of::<WindEstimator>());
        // SAFETY: any byte pattern is a valid gvf_dcf_wind_estimator (plain data); n is within it.
        unsafe {
            std::ptr::copy_nonoverlapping(
                bytes.as_ptr(),
                (&mut self.estimator as *mut WindEstimator).cast::<u8>(),
                n,
            );
        }
        self.estimator_model = EstimatorModel::UNKNOWN;
        self
    }

    /// A harness whose state holds `bytes` (a corrupted or foreign state); with `magic` its first
    /// four bytes say "initialised", so that the calls get past that check.
    pub fn with_raw_state(bytes: &[u8], magic: bool) -> Self {
        let mut h = Self::new();
        let n = bytes.len().min(size_of::<State>());
        // SAFETY: any byte pattern is a valid gvf_dcf_state (plain data); n is within it.
        unsafe {
            std::ptr::copy_nonoverlapping(
                bytes.as_ptr(),
                (&mut h.state as *mut State).cast::<u8>(),
                n,
            );
        }
        if magic {
            let tag = 0x4756_4644u32.to_ne_bytes();
            // SAFETY: the first four bytes of the state are its u32 magic.
            unsafe {
                std::ptr::copy_nonoverlapping(
                    tag.as_ptr(),
                    (&mut h.state as *mut State).cast::<u8>(),
                    4,
                );
            }
        }
        h.known_uninit = false;
        h
    }

    /// Runs every call of `data` (at most `limit`).
    pub fn run_bytes(&mut self, data: &[u8], limit: usize) {
        for op in decode_ops(data, limit) {
            self.run(&op);
        }
    }

    pub(crate) fn own_id(&self) -> u8 {
        self.model.as_ref().map_or(1, |m| m.own_id)
    }

    pub(crate) fn resolve(&self, id: Id) -> u8 {
        match id {
            Id::Small(n) => n,
            Id::Own => self.own_id(),
            Id::Raw(n) => n,
        }
    }

    pub(crate) fn time(&mut self, t: Time) -> u32 {
        match t {
            Time::Same => self.clock,
            Time::Advance(d) => {
                self.clock = self.clock.wrapping_add(u32::from(d));
                self.clock
            }
            Time::Back(d) => self.clock.wrapping_sub(u32::from(d)),
            Time::Set(v) => {
                self.clock = v;
                v
            }
            Time::NearWrap(d) => {
                self.clock = u32::MAX - u32::from(d);
                self.clock
            }
        }
    }

    pub(crate) fn state_ptr(&mut self, p: Ptr) -> *mut State {
        match p {
            Ptr::Valid => &mut self.state,
            Ptr::Null => std::ptr::null_mut(),
            Ptr::Misaligned => self.misaligned(),
        }
    }

    pub(crate) fn misaligned<T>(&mut self) -> *mut T {
        // SAFETY: one byte into a 512-byte buffer; never dereferenced by a correct library.
        unsafe { self.scratch.0.as_mut_ptr().add(1).cast::<T>() }
    }

    /// A pointer to `value` (or NULL, or misaligned) as the call takes it.
    pub(crate) fn arg<T>(&mut self, p: Ptr, value: &mut T) -> *mut T {
        match p {
            Ptr::Valid => value,
            Ptr::Null => std::ptr::null_mut(),
            Ptr::Misaligned => self.misaligned(),
        }
    }

    /// [`Harness::arg`] for a versioned input, with the `struct_size` `buf` says stored in it.
    pub(crate) fn buf_arg<T: Versioned>(&mut self, buf: Buf, value: &mut T) -> *mut T {
        set_struct_size(value, stored_size::<T>(buf));
        self.arg(buf.ptr(), value)
    }

    /// Checks made after every call: the status, the untouched scratch buffer, the pointer and size
    /// rules (the first failing check of `checks` gives its status), and the state left unchanged
    /// by a refusal.
    pub(crate) fn common(
        &self,
        op: &Op,
        status: i32,
        checks: &[Check],
        before: &State,
        mutating: bool,
    ) {
        #[cfg(test)]
        {
            let name = format!("{op:?}");
            let name = name.split([' ', '(', '{']).next().unwrap_or_default();
            self.seen.borrow_mut().insert((name.to_string(), status));
        }
        ensure!(
            op,
            DOCUMENTED.contains(&status),
            "undocumented status {status}"
        );
        ensure!(
            op,
            self.scratch.0.iter().all(|&b| b == SENTINEL),
            "wrote through a misaligned pointer"
        );
        match refusal(checks) {
            Some(expected) => ensure!(
                op,
                status == expected,
                "a bad pointer or struct_size gave {status}, expected {expected} (checks {checks:?})"
            ),
            None => ensure!(
                op,
                status != GVF_DCF_STATUS_NULL_POINTER && status != GVF_DCF_STATUS_STRUCT_SIZE,
                "{status} for valid pointers and sizes"
            ),
        }
        if !mutating || status != GVF_DCF_STATUS_OK {
            ensure!(
                op,
                bytes_of(before) == bytes_of(&self.state),
                "state changed although the call {} (status {status})",
                if mutating {
                    "was refused"
                } else {
                    "only reads it"
                }
            );
        }
    }

    /// A getter of one value of the state, `get(state, out)` with the pointers `[state, out]` the
    /// input chose: the common checks (the output's pointer first, then the state's), the output
    /// as the caller left it unless OK, and a status of `statuses`. Returns the status, the output
    /// and whether the model applies ([`Harness::check_init_status`]).
    pub(crate) fn get_one<T>(
        &mut self,
        op: &Op,
        before: &State,
        [state, out]: [Ptr; 2],
        statuses: Statuses,
        get: impl FnOnce(*mut State, *mut T) -> i32,
    ) -> (i32, T, bool) {
        let mut o: T = sentinel();
        let sp = self.state_ptr(state);
        let op_ = self.arg(out, &mut o);
        let st = get(sp, op_);
        let checks = [Check::Ptr(out), Check::Ptr(state)];
        self.common(op, st, &checks, before, false);
        check_unwritten(op, st, is_sentinel(&o));
        statuses.check(op, st);
        let model = self.check_init_status(op, st, refusal(&checks).is_none());
        (st, o, model)
    }

    /// For calls on the state with valid pointers: NOT_INITIALIZED exactly when it is known to be.
    pub(crate) fn check_init_status(&self, op: &Op, status: i32, ptrs_valid: bool) -> bool {
        if !ptrs_valid {
            return false;
        }
        if self.known_uninit {
            ensure!(
                op,
                status == GVF_DCF_STATUS_NOT_INITIALIZED,
                "uninitialised state gave {status}"
            );
            return false;
        }
        if self.model.is_some() {
            ensure!(
                op,
                status != GVF_DCF_STATUS_NOT_INITIALIZED,
                "initialised state reported NOT_INITIALIZED"
            );
        } else {
            // A raw state: the library's own word on its magic (no call but init changes it).
            let init = self.initialised();
            ensure!(
                op,
                (status == GVF_DCF_STATUS_NOT_INITIALIZED) != init,
                "status {status} on a state get_shape calls {}",
                if init { "initialised" } else { "uninitialised" }
            );
        }
        self.model.is_some()
    }

    /// `true` when the library takes the state for initialised (its magic: `get_shape` reads it).
    pub(crate) fn initialised(&self) -> bool {
        let mut kind: u32 = sentinel();
        // SAFETY: valid pointers to live values.
        unsafe { gvf_dcf_get_shape(&self.state, &mut kind) != GVF_DCF_STATUS_NOT_INITIALIZED }
    }

    /// Checks the whole model against what the library reports (after every call, in model mode).
    pub(crate) fn verify_model(&mut self, op: &Op) {
        let Some(model) = self.model.clone() else {
            return;
        };
        let before = self.state;
        let mut config: Config = out_value(Buf::OK);
        // SAFETY: valid pointers to live values.
        let st = unsafe { gvf_dcf_get_config(&self.state, &mut config) };
        ensure!(op, st == GVF_DCF_STATUS_OK, "get_config gave {st}");
        ensure!(
            op,
            config.struct_size == Config::STRUCT_SIZE,
            "get_config wrote struct_size {}",
            config.struct_size
        );
        ensure!(
            op,
            config_bits(&config) == config_bits(&model.config),
            "config {config:?}, expected {:?}",
            model.config
        );
        ensure!(
            op,
            config_valid(&config),
            "stored config invalid {config:?}"
        );
        let mut count: u8 = SENTINEL;
        // SAFETY: valid pointers to live values.
        let st = unsafe { gvf_dcf_neighbor_count(&self.state, &mut count) };
        ensure!(op, st == GVF_DCF_STATUS_OK, "neighbor_count gave {st}");
        let n = model.neighbors.len();
        ensure!(
            op,
            usize::from(count) == n,
            "{count} neighbours, expected {n}"
        );
        ensure!(
            op,
            count as u32 <= config.max_neighbors,
            "{count} neighbours over max_neighbors {}",
            config.max_neighbors
        );
        if n > 0 {
            ensure!(
                op,
                confinement(model.shape.inner_factor(), &config, n) != Some(false),
                "inner(r - pi k N) = {} < 1 m with {n} neighbours ({:?})",
                model.shape.inner_factor() * inner_radius(&config, n),
                model.shape
            );
        }
        let mut shape: u32 = sentinel();
        // SAFETY: valid pointers to live values.
        let st = unsafe { gvf_dcf_get_shape(&self.state, &mut shape) };
        ensure!(
            op,
            st == GVF_DCF_STATUS_OK && shape == model.shape.kind(),
            "get_shape gave {st} and shape {shape}, expected {}",
            model.shape.kind()
        );
        self.verify_wind_model(op, &model);
        ensure!(
            op,
            bytes_of(&before) == bytes_of(&self.state),
            "a read changed the state"
        );
    }

    /// Makes one call and checks its contract.
    pub fn run(&mut self, op: &Op) {
        self.run_unverified(op);
        self.verify_model(op);
    }

    /// The configuration and the shape the library reports for the state (`None` if it refuses).
    pub(crate) fn read_config_and_shape(&self) -> Option<(Config, u32)> {
        let mut config: Config = out_value(Buf::OK);
        let mut kind: u32 = sentinel();
        // SAFETY: valid pointers to live values.
        let ok = unsafe {
            gvf_dcf_get_config(&self.state, &mut config) == GVF_DCF_STATUS_OK
                && gvf_dcf_get_shape(&self.state, &mut kind) == GVF_DCF_STATUS_OK
        };
        ok.then_some((config, kind))
    }
}

/// The bytes of the state after running `ops` on a fresh harness (for the raw-state seeds).
pub fn state_after(ops: &[Op]) -> Vec<u8> {
    let mut h = Harness::new();
    for op in ops {
        h.run(op);
    }
    bytes_of(&h.state).to_vec()
}
