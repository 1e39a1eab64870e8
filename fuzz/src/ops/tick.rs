//! The ticks (`gvf_dcf_step`, `gvf_dcf_step_ellipse`, `gvf_dcf_step_wind`): one harness step for
//! the three, and the documented properties of their output.

use crate::abi::{SHAPE_CIRCLE, SHAPE_ELLIPSE};
use crate::args::{Buf, TickArgs};
use crate::harness::Harness;
use crate::harness::check::{
    Check, angle_ok, bytes_of, center_valid, check_gvf_output, check_out, config_valid, out_value,
    refusal, sentinel, size_ok, tol, written,
};
use crate::harness::model::{Model, ShapeModel};
use crate::op::{Call, Op, call, not_this};
use gvf_dcf::ffi::{
    GVF_DCF_STATUS_NOT_FINITE, GVF_DCF_STATUS_NOT_INITIALIZED, GVF_DCF_STATUS_OK,
    GVF_DCF_STATUS_OUT_OF_RANGE, GVF_DCF_STATUS_SHAPE_MISMATCH, gvf_dcf_get_config,
    gvf_dcf_get_neighbor, gvf_dcf_get_shape, gvf_dcf_neighbor_count, gvf_dcf_status, gvf_dcf_step,
    gvf_dcf_step_ellipse, gvf_dcf_step_wind,
};
use gvf_dcf::{
    Config, GvfOutput, MAX_NEIGHBORS, NeighborInfo, State, TickInput, TickOutput, Versioned,
};

/// A tick function (`gvf_dcf_step`, `gvf_dcf_step_ellipse`, `gvf_dcf_step_wind`).
pub(crate) type TickFn =
    unsafe extern "C" fn(*const State, *const TickInput, *mut TickOutput) -> gvf_dcf_status;

/// Which tick a call makes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum TickKind {
    /// `gvf_dcf_step`.
    Circle,
    /// `gvf_dcf_step_ellipse`.
    Ellipse,
    /// `gvf_dcf_step_wind` (circles moved across the wind, the polar angle as the phase).
    Wind,
}

impl TickKind {
    /// The shape the state must fly for it.
    fn shape(self) -> u32 {
        match self {
            TickKind::Circle | TickKind::Wind => SHAPE_CIRCLE,
            TickKind::Ellipse => SHAPE_ELLIPSE,
        }
    }

    fn function(self) -> TickFn {
        match self {
            TickKind::Circle => gvf_dcf_step,
            TickKind::Ellipse => gvf_dcf_step_ellipse,
            TickKind::Wind => gvf_dcf_step_wind,
        }
    }
}

/// `gvf_dcf_step` (tag 7).
pub(crate) const STEP: Call = call!(Step(..), Harness::run_tick);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_tick(&mut self, op: &Op, before: &State) {
        let (Op::Step(args) | Op::StepEllipse(args) | Op::StepWind(args)) = *op else {
            not_this(op);
        };
        let TickArgs {
            state,
            vehicle,
            cx,
            cy,
            time,
            input_ptr,
            out,
        } = args;
        let kind = match op {
            Op::Step(_) => TickKind::Circle,
            Op::StepEllipse(_) => TickKind::Ellipse,
            _ => TickKind::Wind,
        };
        let (shape, tick) = (kind.shape(), kind.function());
        // The wind tick without a wind (none set, a bound of 0, an airspeed below 1 m/s;
        // as the library says, which the model checks) must be the plain tick bit for bit,
        // refusals included: made first on the same arguments, into a copy of the output.
        let plain_twin = kind == TickKind::Wind
            && match self.read_wind() {
                Some((_, active)) => active == 0,
                None => !self.initialised(),
            };
        let now = self.time(time);
        let mut input = TickInput {
            vehicle: vehicle.to_vehicle(),
            center_east_m: cx.0,
            center_north_m: cy.0,
            now_ms: now,
            ..TickInput::default()
        };
        let mut o: TickOutput = out_value(out);
        let start = o;
        let mut twin = o;
        let sp = self.state_ptr(state);
        let ip = self.buf_arg(input_ptr, &mut input);
        let twin_status = if plain_twin {
            let tp = self.arg(out.ptr(), &mut twin);
            // SAFETY: valid, NULL or misaligned pointers: the library checks them.
            Some(unsafe { gvf_dcf_step(sp, ip, tp) })
        } else {
            None
        };
        let op_ = self.arg(out.ptr(), &mut o);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { tick(sp, ip, op_) };
        if let Some(twin_status) = twin_status {
            ensure!(
                op,
                twin_status == st && bytes_of(&twin) == bytes_of(&o),
                "the wind tick without a wind gave {st} and {o:?}, the plain tick \
                 {twin_status} and {twin:?}"
            );
        }
        // The three pointers at once, then both sizes.
        let checks = [
            Check::Ptr(state),
            Check::Ptr(input_ptr.ptr()),
            Check::Ptr(out.ptr()),
            Check::Size(size_ok::<TickInput>(input_ptr)),
            Check::Size(size_ok::<TickOutput>(out)),
        ];
        self.common(op, st, &checks, before, false);
        check_out(op, st, &o, &start);
        let valid_ptrs = refusal(&checks).is_none();
        let in_range = vehicle.in_range() && center_valid(cx.0, cy.0);
        if valid_ptrs && !self.known_uninit {
            self.check_tick_status(op, st, shape, in_range);
        } else {
            self.check_init_status(op, st, valid_ptrs);
        }
        if written(st) {
            self.check_step_output(op, st, &input, &o, kind);
        }
    }
}

/// `gvf_dcf_step_ellipse` (the arguments of `gvf_dcf_step`) (tag 19).
pub(crate) const STEP_ELLIPSE: Call = call!(StepEllipse(..), Harness::run_tick);

/// `gvf_dcf_step_wind` (the arguments of `gvf_dcf_step`) (tag 25).
pub(crate) const STEP_WIND: Call = call!(StepWind(..), Harness::run_tick);

impl Harness {
    /// The status of a tick (`shape`: the one its function is for) with valid pointers and sizes
    /// on a state not known to be uninitialised: SHAPE_MISMATCH on a state flying the other shape
    /// (before the inputs are looked at), else written exactly when the inputs are in range.
    pub(crate) fn check_tick_status(&self, op: &Op, st: i32, shape: u32, in_range: bool) {
        if let Some(m) = &self.model {
            let flying = m.shape.kind();
            if flying != shape {
                ensure!(
                    op,
                    st == GVF_DCF_STATUS_SHAPE_MISMATCH,
                    "a tick for shape {shape} on a state flying {flying} gave {st}"
                );
            } else if in_range {
                ensure!(op, written(st), "in-range tick refused: {st}");
            } else {
                ensure!(
                    op,
                    st == GVF_DCF_STATUS_NOT_FINITE || st == GVF_DCF_STATUS_OUT_OF_RANGE,
                    "out-of-range tick gave {st}"
                );
            }
            return;
        }
        // Without a model, the library's own word on the state: uninitialised, or flying which
        // shape (`get_shape` says ellipses exactly when the tick for ellipses passes the shape
        // check; a foreign shape value reads as circles but flies neither).
        let mut kind: u32 = sentinel();
        // SAFETY: valid pointers to live values.
        let gs = unsafe { gvf_dcf_get_shape(&self.state, &mut kind) };
        if gs == GVF_DCF_STATUS_NOT_INITIALIZED {
            ensure!(
                op,
                st == GVF_DCF_STATUS_NOT_INITIALIZED,
                "a tick on a state get_shape calls uninitialised gave {st}"
            );
        } else {
            ensure!(op, gs == GVF_DCF_STATUS_OK, "get_shape gave {gs}");
            ensure!(
                op,
                st != GVF_DCF_STATUS_NOT_INITIALIZED,
                "a tick on a state get_shape reads gave NOT_INITIALIZED"
            );
            if kind != shape {
                ensure!(
                    op,
                    st == GVF_DCF_STATUS_SHAPE_MISMATCH,
                    "a tick for shape {shape} on a state get_shape says flies {kind} gave {st}"
                );
            } else if shape == SHAPE_ELLIPSE {
                ensure!(
                    op,
                    st != GVF_DCF_STATUS_SHAPE_MISMATCH,
                    "SHAPE_MISMATCH on a state flying ellipses"
                );
            }
        }
        if !in_range {
            ensure!(op, !written(st), "out-of-range tick accepted");
        }
    }

    /// The documented properties of a tick's output (`kind`: the tick made; the state flies its
    /// shape since it succeeded).
    pub(crate) fn check_step_output(
        &self,
        op: &Op,
        st: i32,
        input: &TickInput,
        o: &TickOutput,
        kind: TickKind,
    ) {
        // The configuration and the neighbour count, from the library itself (the model, where
        // there is one, has already been checked against them).
        let mut config: Config = out_value(Buf::OK);
        let mut count: u8 = 0;
        // SAFETY: valid pointers to live values.
        let ok = unsafe {
            gvf_dcf_get_config(&self.state, &mut config) == GVF_DCF_STATUS_OK
                && gvf_dcf_neighbor_count(&self.state, &mut count) == GVF_DCF_STATUS_OK
        };
        ensure!(
            op,
            ok,
            "a tick succeeded on a state whose config cannot be read"
        );
        ensure!(
            op,
            o.gvf.struct_size == GvfOutput::STRUCT_SIZE,
            "the tick's gvf output holds struct_size {}",
            o.gvf.struct_size
        );
        ensure!(
            op,
            [o.radius_command_m, o.formation_u_m, o.theta_rad]
                .iter()
                .chain(o.neighbor_error_rad.iter())
                .all(|x| x.is_finite()),
            "non-finite output {o:?}"
        );
        if !config_valid(&config) {
            // Only a corrupted state holds an invalid configuration. The tick checks the fields
            // that bound the command (direction, roll limit) and refuses non-finite results; the
            // rest is not validated per tick, so finiteness and the roll limit are what is promised.
            ensure!(
                op,
                self.model.is_none(),
                "invalid config {config:?} in a model state"
            );
            ensure!(
                op,
                (config.direction == 1 || config.direction == -1)
                    && config.roll_max_rad > 0.0
                    && config.roll_max_rad <= 1.5,
                "a tick succeeded with direction {} and roll limit {}",
                config.direction,
                config.roll_max_rad
            );
            check_gvf_output(op, st, &o.gvf, config.roll_max_rad);
            return;
        }
        check_gvf_output(op, st, &o.gvf, config.roll_max_rad);
        self.check_formation(op, input, o, &config, usize::from(count));
        self.check_tick_phase(op, input, o, kind);
    }

    /// The radius command and the formation term of a tick that succeeded on a state holding a
    /// valid `config` and `n` neighbours: within `[r - pi k N, r + pi k N]`, the counts and the fresh
    /// mask consistent, `u = -s k sum(e_ij)` over the fresh neighbours, and with a model
    /// [`check_modelled_command`].
    fn check_formation(
        &self,
        op: &Op,
        input: &TickInput,
        o: &TickOutput,
        config: &Config,
        n: usize,
    ) {
        let r = f64::from(config.radius_m);
        let margin = std::f64::consts::PI * f64::from(config.gain_k) * n as f64;
        let rc = f64::from(o.radius_command_m);
        let t = tol(r + margin);
        ensure!(
            op,
            rc >= r - margin - t && rc <= r + margin + t,
            "radius command {rc} outside [{}, {}] (N = {n})",
            r - margin,
            r + margin
        );
        ensure!(op, angle_ok(o.theta_rad), "theta {}", o.theta_rad);
        // A corrupted table with a free slot between neighbours: the tick may stop at the free slot
        // (finding 2 of the fuzz report), so only `<=` holds without the model.
        let count_ok = if self.model.is_some() {
            usize::from(o.neighbor_count) == n
        } else {
            usize::from(o.neighbor_count) <= n
        };
        ensure!(
            op,
            count_ok && o.fresh_count <= o.neighbor_count,
            "counts {} fresh of {} (N = {n})",
            o.fresh_count,
            o.neighbor_count
        );
        ensure!(op, o.reserved == 0, "reserved {:?}", o.reserved);
        ensure!(
            op,
            usize::from(o.neighbor_fresh_mask) < 1 << usize::from(o.neighbor_count),
            "fresh mask {:#x} beyond {} neighbours",
            o.neighbor_fresh_mask,
            o.neighbor_count
        );
        let mut fresh = 0;
        let mut sum = 0.0f64;
        for i in 0..MAX_NEIGHBORS {
            let (e, f) = (
                o.neighbor_error_rad[i],
                o.neighbor_fresh_mask & (1 << i) != 0,
            );
            ensure!(op, angle_ok(e), "error {e} outside (-pi, pi]");
            if f {
                fresh += 1;
                sum += f64::from(e);
                let mut info: NeighborInfo = out_value(Buf::OK);
                // SAFETY: valid pointers to live values.
                let st =
                    unsafe { gvf_dcf_get_neighbor(&self.state, i as u32, input.now_ms, &mut info) };
                ensure!(
                    op,
                    st == GVF_DCF_STATUS_OK && info.age_ms <= config.timeout_ms,
                    "fresh neighbour {i}: status {st}, aged {} ms",
                    info.age_ms
                );
            } else {
                ensure!(op, e == 0.0, "error {e} for a neighbour not used");
            }
        }
        ensure!(op, fresh == o.fresh_count, "fresh flags vs count");
        let s = f64::from(config.direction);
        let u = -s * f64::from(config.gain_k) * sum;
        ensure!(
            op,
            (f64::from(o.formation_u_m) - u).abs() <= tol(margin),
            "u = {}, expected -s k sum(e) = {u}",
            o.formation_u_m
        );
        if let Some(m) = &self.model {
            check_modelled_command(op, m, input, o, config, t);
        }
    }

    /// The phase of a tick that succeeded: the wind tick's ([`Harness::check_moved_circle_phase`]), the
    /// share of the ellipse's perimeter where the model knows the ellipse, else the polar angle.
    fn check_tick_phase(&self, op: &Op, input: &TickInput, o: &TickOutput, kind: TickKind) {
        let v = &input.vehicle;
        if kind == TickKind::Wind && self.check_moved_circle_phase(op, input, o) {
            return;
        }
        if kind == TickKind::Ellipse {
            // The phase on the ellipse (the share of its perimeter), where the model knows it.
            let Some(ShapeModel::Ellipse(e)) = self.model.as_ref().map(|m| &m.shape) else {
                return;
            };
            let east = f64::from(v.position_east_m) - f64::from(input.center_east_m);
            let north = f64::from(v.position_north_m) - f64::from(input.center_north_m);
            if let Some((theta, within)) = e.phase_at(east, north) {
                let d = (theta - f64::from(o.theta_rad)).rem_euclid(std::f64::consts::TAU);
                let d = d.min(std::f64::consts::TAU - d);
                ensure!(
                    op,
                    d <= within,
                    "theta {} vs the perimeter share {theta} (off by {d}, allowed {within})",
                    o.theta_rad
                );
            }
            return;
        }
        let theta = (f64::from(v.position_north_m) - f64::from(input.center_north_m))
            .atan2(f64::from(v.position_east_m) - f64::from(input.center_east_m));
        let d = (theta - f64::from(o.theta_rad)).rem_euclid(std::f64::consts::TAU);
        let d = d.min(std::f64::consts::TAU - d);
        // f32 subtraction of the centre loses up to half an ulp of 100 km: allow for it at the
        // distance the aircraft is from the centre.
        let dist = (f64::from(v.position_north_m) - f64::from(input.center_north_m))
            .hypot(f64::from(v.position_east_m) - f64::from(input.center_east_m));
        ensure!(
            op,
            d <= 1e-5 + 0.02 / dist.max(1e-30),
            "theta {} vs atan2 {theta}",
            o.theta_rad
        );
    }
}

/// With a model: each slot fresh exactly when its last phase is within the timeout, the radius
/// command `clamp(r + u)` (within `t`), and its smallest member flyable.
fn check_modelled_command(
    op: &Op,
    m: &Model,
    input: &TickInput,
    o: &TickOutput,
    config: &Config,
    t: f64,
) {
    let r = f64::from(config.radius_m);
    let rc = f64::from(o.radius_command_m);
    // Freshness slot by slot; the commanded radius r + u, clamped.
    for i in 0..MAX_NEIGHBORS {
        let received = m.neighbors.get(i).and_then(|n| n.received);
        let age = received.map_or(u32::MAX, |r| input.now_ms.wrapping_sub(r));
        let expect_fresh = received.is_some() && age <= config.timeout_ms;
        let fresh = o.neighbor_fresh_mask & (1 << i) != 0;
        ensure!(
            op,
            fresh == expect_fresh,
            "slot {i} fresh {fresh} expected {expect_fresh}"
        );
    }
    let fresh_margin = std::f64::consts::PI * f64::from(config.gain_k) * f64::from(o.fresh_count);
    let clamped = (r + f64::from(o.formation_u_m)).clamp(r - fresh_margin, r + fresh_margin);
    ensure!(
        op,
        (rc - clamped).abs() <= t,
        "radius command {rc}, expected clamp(r + u) = {clamped}"
    );
    // The smallest member commanded is flyable: inner(r + u) >= 1 m.
    let inner = m.shape.inner_factor() * rc;
    ensure!(
        op,
        inner >= 1.0 - t,
        "radius command {rc}: its smallest member {inner} is below 1 m ({:?})",
        m.shape
    );
}
