//! The calls without a state: the plain trackers, the confinement radius, the velocity, the status
//! names and the `gvf_dcf_*_init` / `_default` functions.

use crate::args::{Kind, Ptr};
use crate::harness::Harness;
use crate::harness::check::{
    Check, DOCUMENTED, bytes_of, center_valid, check_gvf_output, check_out, check_unwritten,
    config_valid, gvf_params_valid, in_range, is_sentinel, out_value, refusal, sentinel,
    set_struct_size, tol, written,
};
use crate::op::{Call, Op, call, not_this};
use gvf_dcf::ffi::{
    GVF_DCF_STATUS_DEGENERATE, GVF_DCF_STATUS_NOT_FINITE, GVF_DCF_STATUS_OK,
    gvf_dcf_config_default, gvf_dcf_confinement_radius, gvf_dcf_ellipse_init, gvf_dcf_gvf_circle,
    gvf_dcf_gvf_ellipse, gvf_dcf_gvf_output_init, gvf_dcf_gvf_params_default,
    gvf_dcf_neighbor_info_init, gvf_dcf_status, gvf_dcf_status_name, gvf_dcf_tick_input_init,
    gvf_dcf_tick_output_init, gvf_dcf_velocity_from_course, gvf_dcf_wind_init,
};
use gvf_dcf::{Config, EllipseParams, GvfOutput, GvfParams, MAX_NEIGHBORS, State, Versioned};
use std::ffi::CStr;
use std::mem::size_of;

/// `gvf_dcf_gvf_circle` (tag 10).
pub(crate) const CIRCLE: Call = call!(
    Circle {
        params,
        params_ptr,
        cx,
        cy,
        radius,
        vehicle,
        vehicle_ptr,
        out
    },
    Harness::run_circle
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_circle(&mut self, op: &Op, before: &State) {
        let Op::Circle {
            params,
            params_ptr,
            cx,
            cy,
            radius,
            vehicle,
            vehicle_ptr,
            out,
        } = *op
        else {
            not_this(op);
        };
        let mut p = params.to_params();
        let mut v = vehicle.to_vehicle();
        let mut o: GvfOutput = out_value(out);
        let start = o;
        let pp = self.buf_arg(params_ptr, &mut p);
        let vp = self.arg(vehicle_ptr, &mut v);
        let op_ = self.arg(out.ptr(), &mut o);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_gvf_circle(pp, cx.0, cy.0, radius.0, vp, op_) };
        let checks = [
            Check::versioned::<GvfOutput>(out),
            Check::versioned::<GvfParams>(params_ptr),
            Check::Ptr(vehicle_ptr),
        ];
        self.common(op, st, &checks, before, false);
        let valid = gvf_params_valid(&p)
            && center_valid(cx.0, cy.0)
            && in_range(radius.0, 1.0, 10_000.0)
            && vehicle.in_range();
        check_tracker(op, st, &checks, valid, &o, &start, p.roll_max_rad);
    }
}

/// `gvf_dcf_gvf_ellipse` (tag 11).
pub(crate) const ELLIPSE: Call = call!(
    Ellipse {
        params,
        params_ptr,
        ellipse,
        ellipse_ptr,
        vehicle,
        vehicle_ptr,
        out
    },
    Harness::run_ellipse
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_ellipse(&mut self, op: &Op, before: &State) {
        let Op::Ellipse {
            params,
            params_ptr,
            ellipse,
            ellipse_ptr,
            vehicle,
            vehicle_ptr,
            out,
        } = *op
        else {
            not_this(op);
        };
        let mut p = params.to_params();
        let mut e = EllipseParams {
            center_east_m: ellipse.cx.0,
            center_north_m: ellipse.cy.0,
            a_m: ellipse.a.0,
            b_m: ellipse.b.0,
            alpha_rad: ellipse.alpha.0,
            ..EllipseParams::default()
        };
        let mut v = vehicle.to_vehicle();
        let mut o: GvfOutput = out_value(out);
        let start = o;
        let pp = self.buf_arg(params_ptr, &mut p);
        let ep = self.buf_arg(ellipse_ptr, &mut e);
        let vp = self.arg(vehicle_ptr, &mut v);
        let op_ = self.arg(out.ptr(), &mut o);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_gvf_ellipse(pp, ep, vp, op_) };
        let checks = [
            Check::versioned::<GvfOutput>(out),
            Check::versioned::<GvfParams>(params_ptr),
            Check::versioned::<EllipseParams>(ellipse_ptr),
            Check::Ptr(vehicle_ptr),
        ];
        self.common(op, st, &checks, before, false);
        let valid = gvf_params_valid(&p)
            && center_valid(e.center_east_m, e.center_north_m)
            && in_range(e.a_m, 1.0, 10_000.0)
            && in_range(e.b_m, 1.0, 10_000.0)
            && e.alpha_rad.is_finite()
            && vehicle.in_range();
        check_tracker(op, st, &checks, valid, &o, &start, p.roll_max_rad);
    }
}

/// The plain trackers' own contract, after [`Harness::common`]: the output `out` as the caller
/// left it (`start`) unless written; with valid pointers and sizes, written exactly when the
/// inputs are `valid`; once written, finite and within the roll limit `roll_max`.
fn check_tracker(
    op: &Op,
    st: i32,
    checks: &[Check],
    valid: bool,
    out: &GvfOutput,
    start: &GvfOutput,
    roll_max: f32,
) {
    check_out(op, st, out, start);
    if refusal(checks).is_none() {
        ensure!(op, valid == written(st), "valid {valid} but status {st}");
    }
    if written(st) {
        check_gvf_output(op, st, out, roll_max);
    }
}

/// `gvf_dcf_confinement_radius` (tag 12).
pub(crate) const CONFINEMENT: Call = call!(
    Confinement {
        config,
        config_ptr,
        neighbors,
        out
    },
    Harness::run_confinement
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_confinement(&mut self, op: &Op, before: &State) {
        let Op::Confinement {
            config,
            config_ptr,
            neighbors,
            out,
        } = *op
        else {
            not_this(op);
        };
        let mut c = config.to_config();
        let mut o: f32 = sentinel();
        let cp = self.buf_arg(config_ptr, &mut c);
        let op_ = self.arg(out, &mut o);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_confinement_radius(cp, neighbors.0, op_) };
        let checks = [Check::Ptr(out), Check::versioned::<Config>(config_ptr)];
        self.common(op, st, &checks, before, false);
        if !written(st) {
            ensure!(op, is_sentinel(&o), "output written on {st}");
        }
        if refusal(&checks).is_none() {
            let valid = config_valid(&c) && neighbors.0 as usize <= MAX_NEIGHBORS;
            ensure!(
                op,
                valid == (st == GVF_DCF_STATUS_OK),
                "valid {valid}, status {st}"
            );
        }
        if st == GVF_DCF_STATUS_OK {
            let expected = f64::from(c.radius_m)
                + std::f64::consts::PI * f64::from(c.gain_k) * f64::from(neighbors.0);
            ensure!(
                op,
                o.is_finite() && (f64::from(o) - expected).abs() <= tol(expected),
                "confinement radius {o}, expected {expected}"
            );
        }
        ensure!(
            op,
            st != GVF_DCF_STATUS_DEGENERATE,
            "DEGENERATE from confinement_radius"
        );
    }
}

/// `gvf_dcf_velocity_from_course` (tag 13).
pub(crate) const VELOCITY: Call = call!(
    Velocity {
        speed,
        course,
        east_out,
        north_out
    },
    Harness::run_velocity
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_velocity(&mut self, op: &Op, before: &State) {
        let Op::Velocity {
            speed,
            course,
            east_out,
            north_out,
        } = *op
        else {
            not_this(op);
        };
        let (mut e, mut n): (f32, f32) = (sentinel(), sentinel());
        let ep = self.arg(east_out, &mut e);
        let np = self.arg(north_out, &mut n);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_velocity_from_course(speed.0, course.0, ep, np) };
        self.common(
            op,
            st,
            &[Check::Ptr(east_out), Check::Ptr(north_out)],
            before,
            false,
        );
        check_unwritten(op, st, is_sentinel(&e) && is_sentinel(&n));
        if east_out == Ptr::Valid && north_out == Ptr::Valid {
            let finite = speed.0.is_finite() && course.0.is_finite();
            let expected = if finite {
                GVF_DCF_STATUS_OK
            } else {
                GVF_DCF_STATUS_NOT_FINITE
            };
            ensure!(op, st == expected, "gave {st}, expected {expected}");
        }
        if st == GVF_DCF_STATUS_OK {
            let (ef, nf, sf) = (f64::from(e), f64::from(n), f64::from(speed.0));
            ensure!(op, e.is_finite() && n.is_finite(), "non-finite velocity");
            ensure!(
                op,
                ((ef * ef + nf * nf).sqrt() - sf.abs()).abs() <= 1e-5 * sf.abs() + 1e-30,
                "|({e}, {n})| is not the speed {}",
                speed.0
            );
        }
    }
}

/// `gvf_dcf_status_name` (tag 14).
pub(crate) const STATUS_NAME: Call = call!(StatusName { status }, Harness::run_status_name);

impl Harness {
    pub(crate) fn run_status_name(&mut self, op: &Op, _before: &State) {
        let Op::StatusName { status } = *op else {
            not_this(op);
        };
        let s = status.0 as i32;
        let name = gvf_dcf_status_name(s);
        ensure!(op, !name.is_null(), "NULL name");
        // SAFETY: documented as a static NUL-terminated string.
        let name = unsafe { CStr::from_ptr(name) }
            .to_str()
            .expect("ASCII name");
        ensure!(op, name.starts_with("GVF_DCF_STATUS_"), "name {name}");
        ensure!(
            op,
            DOCUMENTED.contains(&s) == (name != "GVF_DCF_STATUS_UNKNOWN"),
            "status {s} named {name}"
        );
    }
}

/// One of the `gvf_dcf_*_init` / `_default` functions (tag 15).
pub(crate) const INIT_STRUCT: Call = call!(InitStruct { kind, out }, Harness::run_init_struct);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_init_struct(&mut self, op: &Op, before: &State) {
        let Op::InitStruct { kind, out } = *op else {
            not_this(op);
        };
        match kind {
            Kind::Config => {
                if let Some(c) = self.init_struct(op, out, gvf_dcf_config_default, before) {
                    ensure!(op, config_valid(&c), "default config invalid {c:?}");
                }
            }
            Kind::GvfParams => {
                let p = self.init_struct(op, out, gvf_dcf_gvf_params_default, before);
                if let Some(p) = p {
                    ensure!(op, gvf_params_valid(&p), "default params invalid {p:?}");
                }
            }
            Kind::Ellipse => self.init_zeroed(op, out, gvf_dcf_ellipse_init, before, |_| {}),
            Kind::TickInput => self.init_zeroed(op, out, gvf_dcf_tick_input_init, before, |_| {}),
            // The tracker's output inside the tick's carries its own size.
            Kind::TickOutput => self.init_zeroed(op, out, gvf_dcf_tick_output_init, before, |o| {
                o.gvf.struct_size = GvfOutput::STRUCT_SIZE;
            }),
            Kind::GvfOutput => self.init_zeroed(op, out, gvf_dcf_gvf_output_init, before, |_| {}),
            Kind::NeighborInfo => {
                self.init_zeroed(op, out, gvf_dcf_neighbor_info_init, before, |_| {})
            }
            // No wind, the airspeed unknown (0).
            Kind::Wind => self.init_zeroed(op, out, gvf_dcf_wind_init, before, |_| {}),
        }
    }
}

impl Harness {
    /// A `gvf_dcf_*_init` / `_default` call on a struct of sentinel bytes (its `struct_size` too:
    /// the call must not read it): NULL or misaligned gives NULL_POINTER and writes nothing; a valid
    /// pointer gives OK and exactly the bytes of `T::default()`, whose `struct_size` is this
    /// version's. Returns what was written.
    pub(crate) fn init_struct<T: Versioned + Default + std::fmt::Debug>(
        &mut self,
        op: &Op,
        out: Ptr,
        init: unsafe extern "C" fn(*mut T) -> gvf_dcf_status,
        before: &State,
    ) -> Option<T> {
        let mut o: T = sentinel();
        let op_ = self.arg(out, &mut o);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { init(op_) };
        self.common(op, st, &[Check::Ptr(out)], before, false);
        if out != Ptr::Valid {
            ensure!(op, is_sentinel(&o), "output written on {st}");
            return None;
        }
        ensure!(op, st == GVF_DCF_STATUS_OK, "gave {st}");
        let d = T::default();
        ensure!(
            op,
            T::STRUCT_SIZE as usize == size_of::<T>() && d.struct_size() == T::STRUCT_SIZE,
            "T::default() holds struct_size {}, sizeof {}",
            d.struct_size(),
            size_of::<T>()
        );
        ensure!(
            op,
            bytes_of(&o) == bytes_of(&d),
            "wrote {o:?}, not the default {d:?}"
        );
        Some(o)
    }

    /// [`Harness::init_struct`] for a struct documented as "its `struct_size`, every value 0":
    /// zero bytes but the `struct_size` (and those of nested versioned structs, set by `nested`).
    pub(crate) fn init_zeroed<T: Versioned + Default + std::fmt::Debug>(
        &mut self,
        op: &Op,
        out: Ptr,
        init: unsafe extern "C" fn(*mut T) -> gvf_dcf_status,
        before: &State,
        nested: fn(&mut T),
    ) {
        if let Some(o) = self.init_struct(op, out, init, before) {
            // SAFETY: all-zero bytes are a valid value of the ABI's plain-data types.
            let mut expected: T = unsafe { std::mem::zeroed() };
            set_struct_size(&mut expected, T::STRUCT_SIZE);
            nested(&mut expected);
            ensure!(
                op,
                bytes_of(&o) == bytes_of(&expected),
                "not zero but for the sizes: {o:?}"
            );
        }
    }
}
