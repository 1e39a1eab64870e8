//! The wind of the wind tick and its bound: `gvf_dcf_set_wind`, `gvf_dcf_get_wind`,
//! `gvf_dcf_set_wind_bound`, `gvf_dcf_get_wind_bound` and `gvf_dcf_get_wind_center`, and the wind
//! tick's own check.

use crate::abi::{EPSILON, MAX_WIND_RATIO, Wind, atan2};
use crate::args::{Buf, Ptr};
use crate::harness::check::{
    Check, Statuses, bytes_of, check_out, check_unwritten, in_range, is_sentinel, out_value,
    outcomes, refusal, sentinel, size_ok, within,
};
use crate::harness::model::Model;
use crate::harness::{Harness, fail};
use crate::op::{Call, Op, call, not_this};
use crate::ops::estimator::MAX_SPEED;
use gvf_dcf::ffi::{
    GVF_DCF_STATUS_INVALID_CONFIG, GVF_DCF_STATUS_NOT_FINITE, GVF_DCF_STATUS_NOT_INITIALIZED,
    GVF_DCF_STATUS_NULL_POINTER, GVF_DCF_STATUS_OK, GVF_DCF_STATUS_OUT_OF_RANGE,
    GVF_DCF_STATUS_STRUCT_SIZE, gvf_dcf_get_wind, gvf_dcf_get_wind_bound, gvf_dcf_get_wind_center,
    gvf_dcf_set_wind, gvf_dcf_set_wind_bound,
};
use gvf_dcf::{State, TickInput, TickOutput, Versioned};

/// The wind the wind tick accounts for, as the documentation says: none without an airspeed of
/// 1 m/s, with a bound of 0 or without a wind; else the wind (east, north) scaled down to at
/// most `bound` times the airspeed. The unit vector of its direction and `k = |w| / v`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Effect {
    pub(crate) unit: [f64; 2],
    pub(crate) k: f64,
}

/// The wind in effect for a stored wind and bound (in `f64`): `Some(None)` when the wind tick is
/// the plain one, `Some(Some(_))` when it accounts for a wind, `None` when `f32` rounding makes it
/// too close to call (a bounded wind at the library's epsilon, 1e-6 m/s).
pub(crate) fn wind_effect(wind: &Wind, bound: f32) -> Option<Option<Effect>> {
    let v = f64::from(wind.airspeed_mps);
    let (e, n) = (f64::from(wind.east_mps), f64::from(wind.north_mps));
    if !(v >= 1.0) || bound == 0.0 {
        return Some(None);
    }
    // The library needs a wind of at least the epsilon (its direction), then bounds the ratio.
    let speed = e.hypot(n);
    let epsilon = f64::from(EPSILON);
    if speed < epsilon * (1.0 - 1e-4) {
        return Some(None);
    }
    if speed <= epsilon * (1.0 + 1e-4) {
        return None;
    }
    Some(Some(Effect {
        unit: [e / speed, n / speed],
        k: (speed / v).min(f64::from(bound)),
    }))
}

/// The centre (east, north) of the member of size `size_m` the wind tick flies, from the formation's
/// centre `[m]`: `sigma k S (w_n, -w_e) / |w|`, moved across the wind towards its fast (downwind) side.
pub(crate) fn moved_center(m: &Model, effect: &Effect, size_m: f64) -> (f64, f64) {
    // The sense of travel sigma: +1 counter-clockwise, the direction s +1 clockwise.
    let sigma = if m.config.direction > 0 { -1.0 } else { 1.0 };
    let [ue, un] = effect.unit;
    (
        sigma * effect.k * size_m * un,
        -sigma * effect.k * size_m * ue,
    )
}

/// `gvf_dcf_set_wind` (tag 21).
pub(crate) const SET_WIND: Call = call!(
    SetWind {
        state,
        wind,
        wind_ptr
    },
    Harness::run_set_wind
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_set_wind(&mut self, op: &Op, before: &State) {
        let Op::SetWind {
            state,
            wind,
            wind_ptr,
        } = *op
        else {
            not_this(op);
        };
        let init = self.initialised();
        let mut w = wind.to_wind();
        let sp = self.state_ptr(state);
        let wp = self.buf_arg(wind_ptr, &mut w);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_set_wind(sp, wp) };
        // Both pointers, then the state's magic, then the wind's size (State::set_wind:
        // unlike the other calls, the size after NOT_INITIALIZED).
        let mut checks = vec![Check::Ptr(state), Check::Ptr(wind_ptr.ptr())];
        if init {
            checks.push(Check::Size(size_ok::<Wind>(wind_ptr)));
        }
        self.common(op, st, &checks, before, true);
        Statuses(
            "set_wind",
            &[
                GVF_DCF_STATUS_OK,
                GVF_DCF_STATUS_NULL_POINTER,
                GVF_DCF_STATUS_NOT_INITIALIZED,
                GVF_DCF_STATUS_STRUCT_SIZE,
                GVF_DCF_STATUS_NOT_FINITE,
                GVF_DCF_STATUS_OUT_OF_RANGE,
            ],
        )
        .check(op, st);
        let valid = refusal(&checks).is_none();
        let expected = outcomes(&[
            (
                Some(
                    [w.east_mps, w.north_mps, w.airspeed_mps]
                        .iter()
                        .all(|x| x.is_finite()),
                ),
                GVF_DCF_STATUS_NOT_FINITE,
            ),
            (
                Some(
                    within(w.east_mps, MAX_SPEED)
                        && within(w.north_mps, MAX_SPEED)
                        && in_range(w.airspeed_mps, 0.0, MAX_SPEED),
                ),
                GVF_DCF_STATUS_OUT_OF_RANGE,
            ),
        ]);
        let stored = Wind {
            struct_size: Wind::STRUCT_SIZE,
            ..w
        };
        // A raw state too: the wind's own checks do not depend on the state.
        let applies = [self.check_init_status(op, st, valid), valid && init];
        self.check_setter(op, st, applies, &expected, |m| m.wind = stored);
        if st == GVF_DCF_STATUS_OK {
            let read = self.read_wind();
            ensure!(
                op,
                read.is_some_and(|(r, _)| bytes_of(&r) == bytes_of(&stored)),
                "set_wind({w:?}) then get_wind gave {read:?}"
            );
        }
    }
}

/// `gvf_dcf_get_wind` (tag 22).
pub(crate) const GET_WIND: Call = call!(
    GetWind {
        state,
        out,
        active_out
    },
    Harness::run_get_wind
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_get_wind(&mut self, op: &Op, before: &State) {
        let Op::GetWind {
            state,
            out,
            active_out,
        } = *op
        else {
            not_this(op);
        };
        let mut o: Wind = out_value(out);
        let start = o;
        let mut a: u32 = sentinel();
        let sp = self.state_ptr(state);
        let op_ = self.arg(out.ptr(), &mut o);
        let ap = self.arg(active_out, &mut a);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_get_wind(sp, op_, ap) };
        let checks = [
            Check::versioned::<Wind>(out),
            Check::Ptr(active_out),
            Check::Ptr(state),
        ];
        self.common(op, st, &checks, before, false);
        check_out(op, st, &o, &start);
        check_unwritten(op, st, is_sentinel(&a));
        Statuses(
            "get_wind",
            &[
                GVF_DCF_STATUS_OK,
                GVF_DCF_STATUS_NULL_POINTER,
                GVF_DCF_STATUS_STRUCT_SIZE,
                GVF_DCF_STATUS_NOT_INITIALIZED,
                GVF_DCF_STATUS_OUT_OF_RANGE,
            ],
        )
        .check(op, st);
        if self.check_init_status(op, st, refusal(&checks).is_none()) {
            ensure!(op, st == GVF_DCF_STATUS_OK, "get_wind gave {st}");
        }
        if st == GVF_DCF_STATUS_OK {
            ensure!(
                op,
                [o.east_mps, o.north_mps, o.airspeed_mps]
                    .iter()
                    .all(|x| x.is_finite())
                    && a <= 1,
                "get_wind wrote {o:?}, active {a}"
            );
            if let Some(m) = &self.model {
                ensure!(
                    op,
                    bytes_of(&o) == bytes_of(&m.wind),
                    "get_wind gave {o:?}, set {:?}",
                    m.wind
                );
            }
        }
    }
}

/// `gvf_dcf_set_wind_bound` (tag 23).
pub(crate) const SET_WIND_BOUND: Call =
    call!(SetWindBound { state, ratio }, Harness::run_set_wind_bound);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_set_wind_bound(&mut self, op: &Op, before: &State) {
        let Op::SetWindBound { state, ratio } = *op else {
            not_this(op);
        };
        let r = ratio.0.0;
        let sp = self.state_ptr(state);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_set_wind_bound(sp, r) };
        self.common(op, st, &[Check::Ptr(state)], before, true);
        let expected = outcomes(&[
            (Some(r.is_finite()), GVF_DCF_STATUS_NOT_FINITE),
            (
                Some(in_range(r, 0.0, MAX_WIND_RATIO)),
                GVF_DCF_STATUS_INVALID_CONFIG,
            ),
        ]);
        let ptr_ok = state == Ptr::Valid;
        let applies = [
            self.check_init_status(op, st, ptr_ok),
            ptr_ok && self.initialised(),
        ];
        self.check_setter(op, st, applies, &expected, |m| m.wind_bound = r);
        if st == GVF_DCF_STATUS_OK {
            let read = self.read_wind_bound();
            ensure!(
                op,
                read.map(f32::to_bits) == Some(r.to_bits()),
                "set_wind_bound({r}) then get_wind_bound gave {read:?}"
            );
        }
    }
}

/// `gvf_dcf_get_wind_bound` (tag 24).
pub(crate) const GET_WIND_BOUND: Call =
    call!(GetWindBound { state, out }, Harness::run_get_wind_bound);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_get_wind_bound(&mut self, op: &Op, before: &State) {
        let Op::GetWindBound { state, out } = *op else {
            not_this(op);
        };
        let statuses = Statuses(
            "get_wind_bound",
            &[
                GVF_DCF_STATUS_OK,
                GVF_DCF_STATUS_NULL_POINTER,
                GVF_DCF_STATUS_NOT_INITIALIZED,
                GVF_DCF_STATUS_OUT_OF_RANGE,
            ],
        );
        let (st, o, model) = self.get_one(op, before, [state, out], statuses, |sp, o| {
            // SAFETY: valid, NULL or misaligned pointers: the library checks them.
            unsafe { gvf_dcf_get_wind_bound(sp, o) }
        });
        if model {
            let m = self.model.as_ref().expect("model mode");
            ensure!(
                op,
                st == GVF_DCF_STATUS_OK && o.to_bits() == m.wind_bound.to_bits(),
                "get_wind_bound gave {st} and {o}, set {}",
                m.wind_bound
            );
        }
        if st == GVF_DCF_STATUS_OK {
            ensure!(
                op,
                in_range(o, 0.0, MAX_WIND_RATIO),
                "get_wind_bound gave {o}"
            );
        }
    }
}

/// `gvf_dcf_get_wind_center` (tag 33).
pub(crate) const GET_WIND_CENTER: Call = call!(
    GetWindCenter {
        state,
        radius,
        east_out,
        north_out
    },
    Harness::run_get_wind_center
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_get_wind_center(&mut self, op: &Op, before: &State) {
        let Op::GetWindCenter {
            state,
            radius,
            east_out,
            north_out,
        } = *op
        else {
            not_this(op);
        };
        self.get_wind_center(op, before, state, radius.0, [east_out, north_out])
    }
}

impl Harness {
    /// The status of a setter whose own checks do not depend on the state: one of `expected` on
    /// the model's state and on a raw state the library takes for initialised (`[model, raw]`
    /// say which applies); with the model, an OK is applied to it by `update`.
    pub(crate) fn check_setter(
        &mut self,
        op: &Op,
        st: i32,
        [model, raw]: [bool; 2],
        expected: &[i32],
        update: impl FnOnce(&mut Model),
    ) {
        if model || raw {
            ensure!(
                op,
                expected.contains(&st),
                "gave {st} on {} state, expected {expected:?}",
                if model { "the model's" } else { "a raw" }
            );
        }
        if model && st == GVF_DCF_STATUS_OK {
            update(self.model.as_mut().expect("model mode"));
        }
    }

    /// The wind, its activity flag, as `gvf_dcf_get_wind` reads them (`None` if it refuses).
    pub(crate) fn read_wind(&self) -> Option<(Wind, u32)> {
        let mut wind: Wind = out_value(Buf::OK);
        let mut active: u32 = sentinel();
        // SAFETY: valid pointers to live values.
        let st = unsafe { gvf_dcf_get_wind(&self.state, &mut wind, &mut active) };
        (st == GVF_DCF_STATUS_OK).then_some((wind, active))
    }

    /// The wind bound as `gvf_dcf_get_wind_bound` reads it.
    pub(crate) fn read_wind_bound(&self) -> Option<f32> {
        let mut bound: f32 = sentinel();
        // SAFETY: valid pointers to live values.
        let st = unsafe { gvf_dcf_get_wind_bound(&self.state, &mut bound) };
        (st == GVF_DCF_STATUS_OK).then_some(bound)
    }

    /// The model's wind, bound and link against the library's getters (after every call).
    pub(crate) fn verify_wind_model(&self, op: &Op, model: &Model) {
        let read = self.read_wind();
        let Some((wind, active)) = read else {
            fail(op, format_args!("get_wind refused on a model state"));
        };
        ensure!(
            op,
            bytes_of(&wind) == bytes_of(&model.wind),
            "get_wind gave {wind:?}, set {:?}",
            model.wind
        );
        let expected = wind_effect(&model.wind, model.wind_bound);
        ensure!(
            op,
            active <= 1 && expected.is_none_or(|e| e.is_some() == (active == 1)),
            "wind active {active} for {:?} with bound {}: expected {expected:?}",
            model.wind,
            model.wind_bound
        );
        let bound = self.read_wind_bound();
        ensure!(
            op,
            bound.map(f32::to_bits) == Some(model.wind_bound.to_bits()),
            "get_wind_bound gave {bound:?}, set {}",
            model.wind_bound
        );
        let link = self.read_link();
        ensure!(
            op,
            link.map(|(l, g)| (l, g.to_bits()))
                == Some((model.latency_ms, model.gate_rad.to_bits())),
            "get_link gave {link:?}, set ({}, {})",
            model.latency_ms,
            model.gate_rad
        );
    }

    /// For a wind tick that succeeded: `false` when the library says it accounts for no wind (the
    /// plain tick applies: the caller checks it bit for bit), else `true`, with the documented
    /// wind tick checked where the model knows the wind: the phase is the polar angle about the
    /// centre, bit for bit the library's `atan2` of the `f32` offset (the plain tick's), and the
    /// level-set error is the one of the circle of the commanded radius `S` moved by
    /// `sigma k S (w_n, -w_e) / |w|` across the wind.
    pub(crate) fn check_moved_circle_phase(
        &self,
        op: &Op,
        input: &TickInput,
        o: &TickOutput,
    ) -> bool {
        let Some((_, active)) = self.read_wind() else {
            return true;
        };
        if active == 0 {
            return false;
        }
        let v = &input.vehicle;
        let (ox, oy) = (
            v.position_east_m - input.center_east_m,
            v.position_north_m - input.center_north_m,
        );
        let polar = atan2(oy, ox);
        ensure!(
            op,
            o.theta_rad.to_bits() == polar.to_bits(),
            "wind tick theta {} vs the polar angle {polar}",
            o.theta_rad
        );
        let Some(m) = &self.model else {
            return true;
        };
        let Some(Some(effect)) = wind_effect(&m.wind, m.wind_bound) else {
            return true;
        };
        let size = f64::from(o.radius_command_m);
        let (ce, cn) = moved_center(m, &effect, size);
        let (de, dn) = (f64::from(ox) - ce, f64::from(oy) - cn);
        let expected = (de * de + dn * dn) / (size * size) - 1.0;
        // f32 offsets and the centre's move (a few ulps of the larger of |o| and S) in a value
        // of the order (|o| / S)^2.
        let scale = (f64::from(ox).hypot(f64::from(oy)) + size) / size;
        let allowed = 1e-5 * scale * scale + 1e-6;
        ensure!(
            op,
            (f64::from(o.gvf.error) - expected).abs() <= allowed,
            "wind tick error {} vs the moved circle's {expected} (k {}, allowed {allowed})",
            o.gvf.error,
            effect.k
        );
        true
    }

    /// `gvf_dcf_get_wind_center`: both outputs, then the state, then its magic and a finite
    /// radius; written only on success, finite, `(0, 0)` while the wind tick accounts for no wind,
    /// and with a model the centre [`Harness::check_moved_circle_phase`] checks the wind tick against:
    /// `sigma k S (w_n, -w_e) / |w|` for `S = radius_m`.
    pub(crate) fn get_wind_center(
        &mut self,
        op: &Op,
        before: &State,
        state: Ptr,
        radius: f32,
        outs: [Ptr; 2],
    ) {
        let (mut east, mut north): (f32, f32) = (sentinel(), sentinel());
        let sp = self.state_ptr(state);
        let ep = self.arg(outs[0], &mut east);
        let np = self.arg(outs[1], &mut north);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_get_wind_center(sp, radius, ep, np) };
        let checks = [Check::Ptr(outs[0]), Check::Ptr(outs[1]), Check::Ptr(state)];
        self.common(op, st, &checks, before, false);
        Statuses(
            "get_wind_center",
            &[
                GVF_DCF_STATUS_OK,
                GVF_DCF_STATUS_NULL_POINTER,
                GVF_DCF_STATUS_NOT_FINITE,
                GVF_DCF_STATUS_NOT_INITIALIZED,
                GVF_DCF_STATUS_OUT_OF_RANGE,
            ],
        )
        .check(op, st);
        check_unwritten(op, st, is_sentinel(&east) && is_sentinel(&north));
        let valid = refusal(&checks).is_none();
        if valid && self.initialised() {
            // OUT_OF_RANGE only for a state overwritten by hand (checked just below otherwise).
            let expected: &[i32] = if radius.is_finite() {
                &[GVF_DCF_STATUS_OK, GVF_DCF_STATUS_OUT_OF_RANGE]
            } else {
                &[GVF_DCF_STATUS_NOT_FINITE]
            };
            ensure!(
                op,
                expected.contains(&st),
                "get_wind_center({radius}) gave {st}, expected {expected:?}"
            );
        }
        if self.check_init_status(op, st, valid) && radius.is_finite() {
            ensure!(
                op,
                st == GVF_DCF_STATUS_OK,
                "get_wind_center({radius}) gave {st} on a state the harness made"
            );
        }
        if st != GVF_DCF_STATUS_OK {
            return;
        }
        ensure!(
            op,
            east.is_finite() && north.is_finite(),
            "get_wind_center wrote ({east}, {north})"
        );
        if self.read_wind().is_some_and(|(_, active)| active == 0) {
            ensure!(
                op,
                east.to_bits() == 0 && north.to_bits() == 0,
                "get_wind_center wrote ({east}, {north}) without a wind"
            );
        }
        let Some(m) = &self.model else {
            return;
        };
        let Some(effect) = wind_effect(&m.wind, m.wind_bound) else {
            return;
        };
        let (ce, cn) = effect.map_or((0.0, 0.0), |e| moved_center(m, &e, f64::from(radius)));
        // The library computes `w (k / |w|) S` in f32: a few ulps of the result, and where `k /
        // |w|` or its product with `w` is subnormal (a bound near 1e-45), the smallest
        // subnormal's rounding times `|w|` and `|S|` (the centre moves by less than 1e-30 m then).
        let subnormal = f64::from(f32::from_bits(1));
        let w = f64::from(m.wind.east_mps).abs() + f64::from(m.wind.north_mps).abs();
        let allowed =
            1e-5 * ce.hypot(cn) + 4.0 * subnormal * (1.0 + f64::from(radius).abs()) * (1.0 + w);
        ensure!(
            op,
            (f64::from(east) - ce).abs() <= allowed && (f64::from(north) - cn).abs() <= allowed,
            "get_wind_center({radius}) gave ({east}, {north}), the moved circle's centre is \
             ({ce}, {cn})"
        );
    }
}
