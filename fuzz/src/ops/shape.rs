//! The shape the state flies: `gvf_dcf_set_ellipse`, `gvf_dcf_set_circle`, `gvf_dcf_get_shape` and
//! `gvf_dcf_get_confinement_radius`.

use crate::abi::{SHAPE_CIRCLE, SHAPE_ELLIPSE};
use crate::args::{Buf, Ptr};
use crate::harness::Harness;
use crate::harness::check::{
    Check, Statuses, aspect_ok, config_valid, confinement, in_range, is_sentinel, nominal_flyable,
    out_value, outcomes, sentinel, tol,
};
use crate::harness::model::{EllipseModel, ShapeModel};
use crate::op::{Call, Op, call, not_this};
use gvf_dcf::ffi::{
    GVF_DCF_STATUS_CONFINEMENT, GVF_DCF_STATUS_INVALID_CONFIG, GVF_DCF_STATUS_NOT_FINITE,
    GVF_DCF_STATUS_NOT_INITIALIZED, GVF_DCF_STATUS_NULL_POINTER, GVF_DCF_STATUS_OK,
    GVF_DCF_STATUS_OUT_OF_RANGE, GVF_DCF_STATUS_SHAPE_MISMATCH, gvf_dcf_get_config,
    gvf_dcf_get_confinement_radius, gvf_dcf_get_shape, gvf_dcf_get_wind_bound, gvf_dcf_set_circle,
    gvf_dcf_set_ellipse,
};
use gvf_dcf::{Config, MAX_NEIGHBORS, State};
use std::rc::Rc;

/// `gvf_dcf_set_ellipse` (tag 16).
pub(crate) const SET_ELLIPSE: Call =
    call!(SetEllipse { state, a, b, alpha }, Harness::run_set_ellipse);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_set_ellipse(&mut self, op: &Op, before: &State) {
        let Op::SetEllipse { state, a, b, alpha } = *op else {
            not_this(op);
        };
        let (a_m, b_m, alpha_rad) = (a.0, b.value(a.0), alpha.0);
        let sp = self.state_ptr(state);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_set_ellipse(sp, a_m, b_m, alpha_rad) };
        self.common(op, st, &[Check::Ptr(state)], before, true);
        if !self.check_init_status(op, st, state == Ptr::Valid) {
            if st == GVF_DCF_STATUS_OK {
                self.check_shape_set(op, SHAPE_ELLIPSE, a_m);
            }
            return;
        }
        let m = self.model.as_mut().expect("model mode");
        let n = m.neighbors.len();
        let aspect = f64::from(b_m) / f64::from(a_m);
        let f = aspect.min(1.0);
        let sized = Config {
            radius_m: a_m,
            ..m.config
        };
        // The order of gvf_dcf_set_ellipse, then State::set_shape and check_shape.
        let expected = outcomes(&[
            (
                Some(a_m.is_finite() && b_m.is_finite() && alpha_rad.is_finite()),
                GVF_DCF_STATUS_NOT_FINITE,
            ),
            (
                Some(in_range(a_m, 1.0, 10_000.0) && in_range(b_m, 1.0, 10_000.0)),
                GVF_DCF_STATUS_INVALID_CONFIG,
            ),
            (aspect_ok(aspect), GVF_DCF_STATUS_INVALID_CONFIG),
            (nominal_flyable(f, a_m), GVF_DCF_STATUS_INVALID_CONFIG),
            (confinement(f, &sized, n), GVF_DCF_STATUS_CONFINEMENT),
        ]);
        ensure!(
            op,
            expected.contains(&st),
            "set_ellipse({a_m}, {b_m}, {alpha_rad}) with {n} neighbours (k {}) gave {st}, \
             expected {expected:?}",
            m.config.gain_k
        );
        if st == GVF_DCF_STATUS_OK {
            m.config.radius_m = a_m;
            m.shape = ShapeModel::Ellipse(Rc::new(EllipseModel::new(aspect, alpha_rad)));
        }
    }
}

/// `gvf_dcf_set_circle` (tag 17).
pub(crate) const SET_CIRCLE: Call = call!(SetCircle { state, radius }, Harness::run_set_circle);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_set_circle(&mut self, op: &Op, before: &State) {
        let Op::SetCircle { state, radius } = *op else {
            not_this(op);
        };
        let r = radius.0;
        let sp = self.state_ptr(state);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_set_circle(sp, r) };
        self.common(op, st, &[Check::Ptr(state)], before, true);
        if !self.check_init_status(op, st, state == Ptr::Valid) {
            if st == GVF_DCF_STATUS_OK {
                self.check_shape_set(op, SHAPE_CIRCLE, r);
            }
            return;
        }
        let m = self.model.as_mut().expect("model mode");
        let n = m.neighbors.len();
        let sized = Config {
            radius_m: r,
            ..m.config
        };
        // The order of State::set_shape: the configuration with the new size, then the
        // confinement on the circle (the nominal circle is flyable once r >= 1 m).
        let expected = outcomes(&[
            (Some(r.is_finite()), GVF_DCF_STATUS_NOT_FINITE),
            (
                Some(in_range(r, 1.0, 10_000.0)),
                GVF_DCF_STATUS_INVALID_CONFIG,
            ),
            (confinement(1.0, &sized, n), GVF_DCF_STATUS_CONFINEMENT),
        ]);
        ensure!(
            op,
            expected.contains(&st),
            "set_circle({r}) with {n} neighbours (k {}) gave {st}, expected {expected:?}",
            m.config.gain_k
        );
        if st == GVF_DCF_STATUS_OK {
            m.config.radius_m = r;
            m.shape = ShapeModel::Circle;
        }
    }
}

/// `gvf_dcf_get_shape` (tag 18).
pub(crate) const GET_SHAPE: Call = call!(GetShape { state, out }, Harness::run_get_shape);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_get_shape(&mut self, op: &Op, before: &State) {
        let Op::GetShape { state, out } = *op else {
            not_this(op);
        };
        let statuses = Statuses(
            "get_shape",
            &[
                GVF_DCF_STATUS_OK,
                GVF_DCF_STATUS_NULL_POINTER,
                GVF_DCF_STATUS_NOT_INITIALIZED,
            ],
        );
        let (st, o, model) = self.get_one(op, before, [state, out], statuses, |sp, o| {
            // SAFETY: valid, NULL or misaligned pointers: the library checks them.
            unsafe { gvf_dcf_get_shape(sp, o) }
        });
        if model {
            let kind = self.model.as_ref().expect("model mode").shape.kind();
            ensure!(
                op,
                st == GVF_DCF_STATUS_OK && o == kind,
                "get_shape gave {st} and {o}, expected {kind}"
            );
        }
        if st == GVF_DCF_STATUS_OK && o != SHAPE_CIRCLE && o != SHAPE_ELLIPSE {
            // a state overwritten with a shape no setter writes gets it back, and no call flies
            // it: the confinement disc of that state is refused
            let mut r: f32 = sentinel();
            // SAFETY: valid pointers to live values.
            let sc = unsafe { gvf_dcf_get_confinement_radius(&self.state, 0, &mut r) };
            ensure!(
                op,
                sc != GVF_DCF_STATUS_OK && is_sentinel(&r),
                "shape {o} that no setter writes has a confinement disc ({sc})"
            );
        }
    }
}

/// `gvf_dcf_get_confinement_radius` (tag 20).
pub(crate) const STATE_CONFINEMENT: Call = call!(
    StateConfinement {
        state,
        neighbors,
        out
    },
    Harness::run_state_confinement
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_state_confinement(&mut self, op: &Op, before: &State) {
        let Op::StateConfinement {
            state,
            neighbors,
            out,
        } = *op
        else {
            not_this(op);
        };
        let statuses = Statuses(
            "get_confinement_radius",
            &[
                GVF_DCF_STATUS_OK,
                GVF_DCF_STATUS_NULL_POINTER,
                GVF_DCF_STATUS_NOT_INITIALIZED,
                GVF_DCF_STATUS_OUT_OF_RANGE,
                GVF_DCF_STATUS_SHAPE_MISMATCH,
            ],
        );
        let (st, o, model) = self.get_one(op, before, [state, out], statuses, |sp, o| {
            // SAFETY: valid, NULL or misaligned pointers: the library checks them.
            unsafe { gvf_dcf_get_confinement_radius(sp, neighbors.0, o) }
        });
        if st == GVF_DCF_STATUS_SHAPE_MISMATCH {
            // only a state overwritten with a shape no setter writes has no disc
            let mut kind: u32 = sentinel();
            // SAFETY: valid pointers to live values.
            let gs = unsafe { gvf_dcf_get_shape(&self.state, &mut kind) };
            ensure!(
                op,
                gs == GVF_DCF_STATUS_OK && kind != SHAPE_CIRCLE && kind != SHAPE_ELLIPSE,
                "get_confinement_radius gave SHAPE_MISMATCH on a state get_shape says flies {kind} ({gs})"
            );
        }
        let n = neighbors.0 as usize;
        if st == GVF_DCF_STATUS_OK {
            ensure!(op, n <= MAX_NEIGHBORS, "{n} neighbours accepted");
        }
        let model = if model {
            let m = self.model.as_ref().expect("model mode");
            let expected = if n > MAX_NEIGHBORS {
                GVF_DCF_STATUS_OUT_OF_RANGE
            } else {
                GVF_DCF_STATUS_OK
            };
            ensure!(op, st == expected, "gave {st}, expected {expected}");
            // Circles move across the wind by up to the bound: the disc grows by 1 + it.
            let wind = match m.shape {
                ShapeModel::Circle => 1.0 + f64::from(m.wind_bound),
                ShapeModel::Ellipse(_) => 1.0,
            };
            Some(m.shape.outer_factor() * wind)
        } else {
            None
        };
        if st == GVF_DCF_STATUS_OK {
            // Without a model: a valid configuration on a state not flying ellipses is
            // the circle's disc, grown by 1 + the wind bound the state holds.
            let factor = model.or_else(|| {
                let (config, shape) = self.read_config_and_shape()?;
                let mut bound: f32 = sentinel();
                // SAFETY: valid pointers to live values.
                let gb = unsafe { gvf_dcf_get_wind_bound(&self.state, &mut bound) };
                (config_valid(&config) && shape == SHAPE_CIRCLE && gb == GVF_DCF_STATUS_OK)
                    .then_some(1.0 + f64::from(bound))
            });
            if let Some(factor) = factor {
                let mut config: Config = out_value(Buf::OK);
                // SAFETY: valid pointers to live values.
                let gc = unsafe { gvf_dcf_get_config(&self.state, &mut config) };
                ensure!(op, gc == GVF_DCF_STATUS_OK, "get_config gave {gc}");
                let expected = factor
                    * (f64::from(config.radius_m)
                        + std::f64::consts::PI * f64::from(config.gain_k) * n as f64);
                ensure!(
                    op,
                    o.is_finite() && (f64::from(o) - expected).abs() <= tol(expected),
                    "confinement radius {o}, expected {expected}"
                );
            }
        }
    }
}

impl Harness {
    /// After a `set_circle` or `set_ellipse` that succeeded on a state without a model: the state
    /// flies `kind` with nominal size `size_m`.
    pub(crate) fn check_shape_set(&self, op: &Op, kind: u32, size_m: f32) {
        let read = self.read_config_and_shape();
        ensure!(
            op,
            read.is_some_and(|(c, k)| k == kind && c.radius_m.to_bits() == size_m.to_bits()),
            "after setting shape {kind} of size {size_m} the state reads {read:?}"
        );
    }
}
