//! The wind, link and wind-estimator calls (tags 21..=33) and their checks: the wind of the wind
//! tick and its bound (`gvf_dcf_set_wind`, `gvf_dcf_get_wind`, `gvf_dcf_set_wind_bound`,
//! `gvf_dcf_get_wind_bound`, `gvf_dcf_step_wind`, `gvf_dcf_get_wind_center`), the late-radio link
//! (`gvf_dcf_set_link`, `gvf_dcf_get_link`, `gvf_dcf_receive_phase_gated`) and the on-board wind
//! estimate (`gvf_dcf_wind_estimator_init`, `_update`, `_get`).

use super::*;

use gvf_dcf::controller::MAX_LATENCY_MS;
use gvf_dcf::curve::MAX_WIND_RATIO;
use gvf_dcf::formation::{GATE_MAX_REJECTS, Neighbor};
use gvf_dcf::wind_estimate::{WIND_MAX_DT_S, WIND_MAX_TAU_S, WIND_MIN_TAU_S};

/// Samples since a reset before the estimate can be ready (`MIN_SAMPLES` in
/// src/wind_estimate.rs: "at least 20 samples since the reset").
const MIN_SAMPLES: u32 = 20;

/// Largest magnitude of a velocity component and of the airspeed `[m/s]` (`GVF_DCF_STATUS_OUT_OF_RANGE`
/// beyond it).
const MAX_SPEED: f32 = 1000.0;

/// The offset of the neighbour table in a `gvf_dcf_state`: after the magic (`u32`), the own id and
/// its padding (four bytes), the configuration and the phase rate (`f32`), as the header lays
/// the state out (checked by a unit test).
pub(super) const TABLE_OFFSET: usize = 8 + size_of::<Config>() + 4;
/// The size of one neighbour slot.
pub(super) const SLOT_SIZE: usize = size_of::<Neighbor>();
/// The offset in a slot of its count of phases kept out by the gate (`id`, `has_phase`, then
/// `gated_in_row`, as the header lays the slot out).
pub(super) const GATED_FIELD: usize = 2;

/// What the harness knows of its wind estimator.
#[derive(Clone, Copy, Debug)]
pub(in crate::harness) struct EstimatorModel {
    /// Samples accepted since it was made (by `gvf_dcf_wind_estimator_init`, or zeroed as a C
    /// static); `None` for an estimator overwritten by hand.
    samples: Option<u32>,
    /// Where those samples lie.
    truth: Truth,
}

/// Where the samples since an estimator was made lie.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Truth {
    /// No sample yet.
    Empty,
    /// On the circle of one wind (east, north) and airspeed (noise-free laps, [`Op::EstimatorLap`]):
    /// the estimate is known.
    Lap(f32, f32, f32),
    /// Anywhere.
    Unknown,
}

impl EstimatorModel {
    /// A zeroed estimator (a C static): no samples, forgetting at rate 0.
    pub(in crate::harness) const ZEROED: EstimatorModel = EstimatorModel {
        samples: Some(0),
        truth: Truth::Empty,
    };
    /// An estimator overwritten by hand.
    pub(in crate::harness) const UNKNOWN: EstimatorModel = EstimatorModel {
        samples: None,
        truth: Truth::Unknown,
    };
}

/// The wind the wind tick accounts for, as the documentation says: none without an airspeed of
/// 1 m/s, with a bound of 0 or without a wind; else the wind (east, north) scaled down to at
/// most `bound` times the airspeed. The unit vector of its direction and `k = |w| / v`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(in crate::harness) struct Effect {
    unit: [f64; 2],
    k: f64,
}

/// The wind in effect for a stored wind and bound (in `f64`): `Some(None)` when the wind tick is
/// the plain one, `Some(Some(_))` when it accounts for a wind, `None` when `f32` rounding makes it
/// too close to call (a bounded wind at the library's epsilon, 1e-6 m/s).
pub(in crate::harness) fn wind_effect(wind: &Wind, bound: f32) -> Option<Option<Effect>> {
    let v = f64::from(wind.airspeed_mps);
    let (e, n) = (f64::from(wind.east_mps), f64::from(wind.north_mps));
    if !(v >= 1.0) || bound == 0.0 {
        return Some(None);
    }
    // The library needs a wind of at least the epsilon (its direction), then bounds the ratio.
    let speed = e.hypot(n);
    let epsilon = f64::from(gvf_dcf::math::EPSILON);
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
fn moved_center(m: &Model, effect: &Effect, size_m: f64) -> (f64, f64) {
    // The sense of travel sigma: +1 counter-clockwise, the direction s +1 clockwise.
    let sigma = if m.config.direction > 0 { -1.0 } else { 1.0 };
    let [ue, un] = effect.unit;
    (
        sigma * effect.k * size_m * un,
        -sigma * effect.k * size_m * ue,
    )
}

/// The smallest angle between two angles `[rad]`.
fn angle_between(a: f64, b: f64) -> f64 {
    use std::f64::consts::TAU;
    let d = (a - b).rem_euclid(TAU);
    d.min(TAU - d)
}

/// `true` when the library accepts `x` for a quantity limited to `limit` in magnitude.
fn within(x: f32, limit: f32) -> bool {
    x.is_finite() && x.abs() <= limit
}

impl Harness {
    /// The wind, its activity flag, as `gvf_dcf_get_wind` reads them (`None` if it refuses).
    pub(in crate::harness) fn read_wind(&self) -> Option<(Wind, u32)> {
        let mut wind: Wind = out_value(Buf::OK);
        let mut active: u32 = sentinel();
        // SAFETY: valid pointers to live values.
        let st = unsafe { gvf_dcf_get_wind(&self.state, &mut wind, &mut active) };
        (st == GVF_DCF_STATUS_OK).then_some((wind, active))
    }

    /// The wind bound as `gvf_dcf_get_wind_bound` reads it.
    fn read_wind_bound(&self) -> Option<f32> {
        let mut bound: f32 = sentinel();
        // SAFETY: valid pointers to live values.
        let st = unsafe { gvf_dcf_get_wind_bound(&self.state, &mut bound) };
        (st == GVF_DCF_STATUS_OK).then_some(bound)
    }

    /// The latency and the gate as `gvf_dcf_get_link` reads them.
    fn read_link(&self) -> Option<(u32, f32)> {
        let (mut latency, mut gate): (u32, f32) = (sentinel(), sentinel());
        // SAFETY: valid pointers to live values.
        let st = unsafe { gvf_dcf_get_link(&self.state, &mut latency, &mut gate) };
        (st == GVF_DCF_STATUS_OK).then_some((latency, gate))
    }

    /// The model's wind, bound and link against the library's getters (after every call).
    pub(in crate::harness) fn verify_wind_model(&self, op: &Op, model: &Model) {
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

    /// The latency a [`Latency`] stands for: the timeout of the state's configuration (the
    /// model's, else the library's, else the default 1500 ms).
    fn latency(&self, latency: Latency) -> u32 {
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

    /// For a wind tick that succeeded: `false` when the library says it accounts for no wind (the
    /// plain tick applies: the caller checks it bit for bit), else `true`, with the documented
    /// wind tick checked where the model knows the wind: the phase is the polar angle about the
    /// centre, bit for bit the library's `atan2` of the `f32` offset (the plain tick's), and the
    /// level-set error is the one of the circle of the commanded radius `S` moved by
    /// `sigma k S (w_n, -w_e) / |w|` across the wind.
    pub(in crate::harness) fn check_wind_phase(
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
        let polar = gvf_dcf::math::atan2(oy, ox);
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

    /// Makes one of the wind, link and estimator calls and checks its contract.
    #[allow(clippy::too_many_lines)]
    pub(in crate::harness) fn run_wind(&mut self, op: &Op, before: &State) {
        match *op {
            Op::SetWind {
                state,
                wind,
                wind_ptr,
            } => {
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
                ensure!(
                    op,
                    [
                        GVF_DCF_STATUS_OK,
                        GVF_DCF_STATUS_NULL_POINTER,
                        GVF_DCF_STATUS_NOT_INITIALIZED,
                        GVF_DCF_STATUS_STRUCT_SIZE,
                        GVF_DCF_STATUS_NOT_FINITE,
                        GVF_DCF_STATUS_OUT_OF_RANGE,
                    ]
                    .contains(&st),
                    "set_wind gave {st}"
                );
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
                if self.check_init_status(op, st, valid) {
                    ensure!(
                        op,
                        expected.contains(&st),
                        "set_wind({w:?}) gave {st}, expected {expected:?}"
                    );
                    if st == GVF_DCF_STATUS_OK {
                        self.model.as_mut().expect("model mode").wind = stored;
                    }
                } else if valid && init {
                    // A raw state: the wind's own checks do not depend on the state.
                    ensure!(
                        op,
                        expected.contains(&st),
                        "set_wind({w:?}) on a raw state gave {st}, expected {expected:?}"
                    );
                }
                if st == GVF_DCF_STATUS_OK {
                    let read = self.read_wind();
                    ensure!(
                        op,
                        read.is_some_and(|(r, _)| bytes_of(&r) == bytes_of(&stored)),
                        "set_wind({w:?}) then get_wind gave {read:?}"
                    );
                }
            }
            Op::GetWind {
                state,
                out,
                active_out,
            } => {
                let mut o: Wind = out_value(out);
                let start = o;
                let mut a: u32 = sentinel();
                let sp = self.state_ptr(state);
                let op_ = self.arg(out.ptr(), &mut o);
                let ap = self.arg(active_out, &mut a);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_get_wind(sp, op_, ap) };
                let checks = [
                    Check::Ptr(out.ptr()),
                    Check::Size(size_ok::<Wind>(out)),
                    Check::Ptr(active_out),
                    Check::Ptr(state),
                ];
                self.common(op, st, &checks, before, false);
                check_out(op, st, &o, &start);
                if st != GVF_DCF_STATUS_OK {
                    ensure!(op, is_sentinel(&a), "active_out written on {st}");
                }
                ensure!(
                    op,
                    [
                        GVF_DCF_STATUS_OK,
                        GVF_DCF_STATUS_NULL_POINTER,
                        GVF_DCF_STATUS_STRUCT_SIZE,
                        GVF_DCF_STATUS_NOT_INITIALIZED,
                        GVF_DCF_STATUS_OUT_OF_RANGE,
                    ]
                    .contains(&st),
                    "get_wind gave {st}"
                );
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
            Op::SetWindBound { state, ratio } => {
                let r = ratio.0.0;
                let sp = self.state_ptr(state);
                // SAFETY: as above.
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
                if self.check_init_status(op, st, ptr_ok) {
                    ensure!(
                        op,
                        expected.contains(&st),
                        "set_wind_bound({r}) gave {st}, expected {expected:?}"
                    );
                    if st == GVF_DCF_STATUS_OK {
                        self.model.as_mut().expect("model mode").wind_bound = r;
                    }
                } else if ptr_ok && self.initialised() {
                    ensure!(
                        op,
                        expected.contains(&st),
                        "set_wind_bound({r}) on a raw state gave {st}, expected {expected:?}"
                    );
                }
                if st == GVF_DCF_STATUS_OK {
                    let read = self.read_wind_bound();
                    ensure!(
                        op,
                        read.map(f32::to_bits) == Some(r.to_bits()),
                        "set_wind_bound({r}) then get_wind_bound gave {read:?}"
                    );
                }
            }
            Op::GetWindBound { state, out } => {
                let mut o: f32 = sentinel();
                let sp = self.state_ptr(state);
                let op_ = self.arg(out, &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_get_wind_bound(sp, op_) };
                let checks = [Check::Ptr(out), Check::Ptr(state)];
                self.common(op, st, &checks, before, false);
                if st != GVF_DCF_STATUS_OK {
                    ensure!(op, is_sentinel(&o), "output written on {st}");
                }
                ensure!(
                    op,
                    [
                        GVF_DCF_STATUS_OK,
                        GVF_DCF_STATUS_NULL_POINTER,
                        GVF_DCF_STATUS_NOT_INITIALIZED,
                        GVF_DCF_STATUS_OUT_OF_RANGE,
                    ]
                    .contains(&st),
                    "get_wind_bound gave {st}"
                );
                if self.check_init_status(op, st, refusal(&checks).is_none()) {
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
            Op::SetLink {
                state,
                latency,
                gate,
            } => {
                let latency = self.latency(latency);
                let g = gate.0.0;
                let timeout = self.read_config_and_shape().map(|(c, _)| c.timeout_ms);
                let sp = self.state_ptr(state);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_set_link(sp, latency, g) };
                self.common(op, st, &[Check::Ptr(state)], before, true);
                let expected = |timeout: u32| {
                    outcomes(&[
                        (Some(g.is_finite()), GVF_DCF_STATUS_NOT_FINITE),
                        (
                            Some(latency <= MAX_LATENCY_MS.min(timeout) && in_range(g, 0.0, PI)),
                            GVF_DCF_STATUS_INVALID_CONFIG,
                        ),
                    ])
                };
                let ptr_ok = state == Ptr::Valid;
                if self.check_init_status(op, st, ptr_ok) {
                    let m = self.model.as_mut().expect("model mode");
                    let expected = expected(m.config.timeout_ms);
                    ensure!(
                        op,
                        expected.contains(&st),
                        "set_link({latency}, {g}) with timeout {} gave {st}, expected {expected:?}",
                        m.config.timeout_ms
                    );
                    if st == GVF_DCF_STATUS_OK {
                        m.latency_ms = latency;
                        m.gate_rad = g;
                    }
                } else if let (true, Some(timeout)) = (ptr_ok, timeout) {
                    // A raw state whose configuration reads: the bound is its timeout.
                    let expected = expected(timeout);
                    ensure!(
                        op,
                        expected.contains(&st),
                        "set_link({latency}, {g}) on a raw state with timeout {timeout} gave {st}, \
                         expected {expected:?}"
                    );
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
            Op::GetLink {
                state,
                latency_out,
                gate_out,
            } => {
                // A `uint32_t *` and a `float *`: both can be misaligned.
                let (mut l, mut g): (u32, f32) = (sentinel(), sentinel());
                let sp = self.state_ptr(state);
                let lp = self.arg(latency_out, &mut l);
                let gp = self.arg(gate_out, &mut g);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_get_link(sp, lp, gp) };
                let checks = [
                    Check::Ptr(latency_out),
                    Check::Ptr(gate_out),
                    Check::Ptr(state),
                ];
                self.common(op, st, &checks, before, false);
                if st != GVF_DCF_STATUS_OK {
                    ensure!(
                        op,
                        is_sentinel(&l) && is_sentinel(&g),
                        "output written on {st}"
                    );
                }
                ensure!(
                    op,
                    [
                        GVF_DCF_STATUS_OK,
                        GVF_DCF_STATUS_NULL_POINTER,
                        GVF_DCF_STATUS_NOT_INITIALIZED,
                        GVF_DCF_STATUS_OUT_OF_RANGE,
                    ]
                    .contains(&st),
                    "get_link gave {st}"
                );
                if self.check_init_status(op, st, refusal(&checks).is_none()) {
                    let m = self.model.as_ref().expect("model mode");
                    ensure!(
                        op,
                        st == GVF_DCF_STATUS_OK
                            && l == m.latency_ms
                            && g.to_bits() == m.gate_rad.to_bits(),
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
            Op::ReceiveGated {
                state,
                id,
                theta,
                time,
                speed,
            } => {
                let id = self.resolve(id);
                let now = self.time(time);
                // What the gate decides, from the model and the record the library holds.
                let expected = if state == Ptr::Valid {
                    self.gate_outcome(id, theta.0, now, speed.0)
                } else {
                    None
                };
                let sp = self.state_ptr(state);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_receive_phase_gated(sp, id, theta.0, now, speed.0) };
                let gated = st == GVF_DCF_STATUS_PHASE_GATED;
                if gated {
                    self.check_gated_bytes(op, before, id);
                }
                // A gated phase changes the neighbour's count of phases kept out and nothing else
                // (checked above): the common checks see the state after it.
                let unchanged = if gated { self.state } else { *before };
                self.common(op, st, &[Check::Ptr(state)], &unchanged, true);
                ensure!(
                    op,
                    [
                        GVF_DCF_STATUS_OK,
                        GVF_DCF_STATUS_NULL_POINTER,
                        GVF_DCF_STATUS_NOT_INITIALIZED,
                        GVF_DCF_STATUS_NOT_FINITE,
                        GVF_DCF_STATUS_UNKNOWN_NEIGHBOR,
                        GVF_DCF_STATUS_PHASE_GATED,
                    ]
                    .contains(&st),
                    "receive_phase_gated gave {st}"
                );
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
            Op::EstimatorInit { out, tau } => {
                let tau = tau.0;
                let start = self.estimator;
                let ep = self.estimator_ptr(out);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_wind_estimator_init(ep, tau) };
                self.common(op, st, &[Check::Ptr(out)], before, false);
                if out == Ptr::Valid {
                    let expected = outcomes(&[
                        (Some(tau.is_finite()), GVF_DCF_STATUS_NOT_FINITE),
                        (
                            Some(in_range(tau, WIND_MIN_TAU_S, WIND_MAX_TAU_S)),
                            GVF_DCF_STATUS_INVALID_CONFIG,
                        ),
                    ]);
                    ensure!(
                        op,
                        expected.contains(&st),
                        "wind_estimator_init({tau}) gave {st}, expected {expected:?}"
                    );
                }
                if st == GVF_DCF_STATUS_OK {
                    let fresh = WindEstimator::new(tau).expect("accepted by the C call");
                    ensure!(
                        op,
                        bytes_of(&self.estimator) == bytes_of(&fresh) && fresh.samples() == 0,
                        "wind_estimator_init({tau}) wrote {:?}",
                        self.estimator
                    );
                    self.estimator_model = EstimatorModel {
                        samples: Some(0),
                        truth: Truth::Empty,
                    };
                } else {
                    ensure!(
                        op,
                        bytes_of(&self.estimator) == bytes_of(&start),
                        "wind_estimator_init({tau}) gave {st} and wrote the estimator"
                    );
                }
            }
            Op::EstimatorUpdate {
                estimator,
                east,
                north,
                dt,
            } => {
                let ep = self.estimator_ptr(estimator);
                let st = self.update_estimator(op, ep, estimator, east.0, north.0, dt.0.0);
                self.common(op, st, &[Check::Ptr(estimator)], before, false);
                if st == GVF_DCF_STATUS_OK {
                    self.estimator_model.truth = Truth::Unknown;
                }
            }
            Op::EstimatorLap(lap) => {
                let w = lap.wind;
                let (we, wn, v) = (w.east.0, w.north.0, w.airspeed.0);
                let (h0, turn) = (f64::from(lap.heading.0), f64::from(lap.turn.0));
                let mut taken = false;
                for i in 0..lap.count {
                    // The heading clockwise from north, as the course.
                    let (sin, cos) = (h0 + f64::from(i) * turn).sin_cos();
                    let east = (f64::from(v) * sin + f64::from(we)) as f32;
                    let north = (f64::from(v) * cos + f64::from(wn)) as f32;
                    let ep: *mut WindEstimator = &mut self.estimator;
                    let st = self.update_estimator(op, ep, Ptr::Valid, east, north, lap.dt.0.0);
                    taken |= st == GVF_DCF_STATUS_OK;
                }
                if taken {
                    let here = [we, wn, v.abs()];
                    let truth = &mut self.estimator_model.truth;
                    *truth = match *truth {
                        Truth::Empty => Truth::Lap(here[0], here[1], here[2]),
                        Truth::Lap(a, b, c)
                            if [a, b, c].map(f32::to_bits) == here.map(f32::to_bits) =>
                        {
                            *truth
                        }
                        _ => Truth::Unknown,
                    };
                }
                self.common(op, GVF_DCF_STATUS_OK, &[], before, false);
            }
            Op::EstimatorGet { estimator, out } => self.get_estimate(op, before, estimator, out),
            Op::GetWindCenter {
                state,
                radius,
                east_out,
                north_out,
            } => self.get_wind_center(op, before, state, radius.0, [east_out, north_out]),
            _ => unreachable!("not a wind call: {op:?}"),
        }
    }

    /// `gvf_dcf_get_wind_center`: both outputs, then the state, then its magic and a finite
    /// radius; written only on success, finite, `(0, 0)` while the wind tick accounts for no wind,
    /// and with a model the centre [`Harness::check_wind_phase`] checks the wind tick against:
    /// `sigma k S (w_n, -w_e) / |w|` for `S = radius_m`.
    fn get_wind_center(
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
        ensure!(
            op,
            [
                GVF_DCF_STATUS_OK,
                GVF_DCF_STATUS_NULL_POINTER,
                GVF_DCF_STATUS_NOT_FINITE,
                GVF_DCF_STATUS_NOT_INITIALIZED,
                GVF_DCF_STATUS_OUT_OF_RANGE,
            ]
            .contains(&st),
            "get_wind_center gave {st}"
        );
        if st != GVF_DCF_STATUS_OK {
            ensure!(
                op,
                is_sentinel(&east) && is_sentinel(&north),
                "get_wind_center wrote ({east}, {north}) on {st}"
            );
        }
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

    /// The harness's estimator as a call takes it (or NULL, or misaligned).
    fn estimator_ptr(&mut self, p: Ptr) -> *mut WindEstimator {
        match p {
            Ptr::Valid => &mut self.estimator,
            Ptr::Null => std::ptr::null_mut(),
            Ptr::Misaligned => self.misaligned(),
        }
    }

    /// One `gvf_dcf_wind_estimator_update` on `ep` (the harness's estimator as `p` says), checked:
    /// the status is the inputs' (nothing about the estimator refuses a sample), a refusal leaves
    /// the estimator as it was, a sample taken counts one more, and an estimator the harness made
    /// keeps every field finite.
    fn update_estimator(
        &mut self,
        op: &Op,
        ep: *mut WindEstimator,
        p: Ptr,
        east: f32,
        north: f32,
        dt: f32,
    ) -> i32 {
        let start = self.estimator;
        // SAFETY: as in run_unverified.
        let st = unsafe { gvf_dcf_wind_estimator_update(ep, east, north, dt) };
        if p == Ptr::Valid {
            let expected = if !(east.is_finite() && north.is_finite() && dt.is_finite()) {
                GVF_DCF_STATUS_NOT_FINITE
            } else if !(within(east, MAX_SPEED)
                && within(north, MAX_SPEED)
                && dt > 0.0
                && dt <= WIND_MAX_DT_S)
            {
                GVF_DCF_STATUS_OUT_OF_RANGE
            } else {
                GVF_DCF_STATUS_OK
            };
            ensure!(
                op,
                st == expected,
                "wind_estimator_update({east}, {north}, {dt}) gave {st}, expected {expected}"
            );
        } else {
            ensure!(
                op,
                st == GVF_DCF_STATUS_NULL_POINTER,
                "bad pointer gave {st}"
            );
        }
        if st != GVF_DCF_STATUS_OK {
            ensure!(
                op,
                bytes_of(&self.estimator) == bytes_of(&start),
                "wind_estimator_update({east}, {north}, {dt}) gave {st} and changed the estimator"
            );
            return st;
        }
        ensure!(
            op,
            self.estimator.samples() == start.samples().saturating_add(1),
            "{} samples after {}",
            self.estimator.samples(),
            start.samples()
        );
        let model = &mut self.estimator_model;
        model.samples = model.samples.map(|n| n.saturating_add(1));
        if model.samples.is_some() {
            ensure!(
                op,
                estimator_floats(&self.estimator)
                    .iter()
                    .all(|x| x.is_finite()),
                "a non-finite estimator after valid samples: {:?} (after ({east}, {north}, {dt}))",
                self.estimator
            );
        }
        st
    }

    /// `gvf_dcf_wind_estimator_get`, checked.
    fn get_estimate(&mut self, op: &Op, before: &State, estimator: Ptr, out: Buf) {
        let mut o: Wind = out_value(out);
        let start = o;
        let held = self.estimator;
        let ep = self.estimator_ptr(estimator);
        let op_ = self.arg(out.ptr(), &mut o);
        // SAFETY: as in run_unverified.
        let st = unsafe { gvf_dcf_wind_estimator_get(ep, op_) };
        let checks = [
            Check::Ptr(out.ptr()),
            Check::Size(size_ok::<Wind>(out)),
            Check::Ptr(estimator),
        ];
        self.common(op, st, &checks, before, false);
        check_out(op, st, &o, &start);
        ensure!(
            op,
            bytes_of(&self.estimator) == bytes_of(&held),
            "wind_estimator_get changed the estimator"
        );
        ensure!(
            op,
            [
                GVF_DCF_STATUS_OK,
                GVF_DCF_STATUS_NULL_POINTER,
                GVF_DCF_STATUS_STRUCT_SIZE,
                GVF_DCF_STATUS_NOT_READY,
                GVF_DCF_STATUS_OUT_OF_RANGE,
            ]
            .contains(&st),
            "wind_estimator_get gave {st}"
        );
        let model = self.estimator_model;
        if refusal(&checks).is_none() {
            let finite = estimator_floats(&held).iter().all(|x| x.is_finite());
            let ready = held.is_ready();
            if !finite {
                ensure!(
                    op,
                    st == GVF_DCF_STATUS_OUT_OF_RANGE,
                    "an estimator holding non-finite values gave {st}"
                );
            } else if !ready {
                ensure!(
                    op,
                    st == GVF_DCF_STATUS_NOT_READY,
                    "an estimator not ready gave {st}"
                );
            } else {
                ensure!(
                    op,
                    st == GVF_DCF_STATUS_OK || st == GVF_DCF_STATUS_OUT_OF_RANGE,
                    "a ready estimator gave {st}"
                );
            }
            if let Some(n) = model.samples {
                ensure!(
                    op,
                    n >= MIN_SAMPLES || st == GVF_DCF_STATUS_NOT_READY,
                    "{st} after {n} samples"
                );
                ensure!(
                    op,
                    held.samples() == n,
                    "{} samples, not {n}",
                    held.samples()
                );
            }
            if let (true, Truth::Lap(we, wn, v)) = (ready, model.truth) {
                // The samples lie on the circle of the wind (we, wn) and the airspeed v: a wind
                // clearly slower than the airspeed is a valid circle.
                if f64::from(we).hypot(f64::from(wn)) < 0.999 * f64::from(v) {
                    ensure!(
                        op,
                        st == GVF_DCF_STATUS_OK,
                        "a ready estimator on the circle of ({we}, {wn}) at {v} gave {st}"
                    );
                }
            }
        }
        if st != GVF_DCF_STATUS_OK {
            return;
        }
        let (e, n, v) = (
            f64::from(o.east_mps),
            f64::from(o.north_mps),
            f64::from(o.airspeed_mps),
        );
        ensure!(
            op,
            e.is_finite() && n.is_finite() && v.is_finite() && e.hypot(n) < v,
            "wind_estimator_get gave {o:?}: not finite, or a wind at least the airspeed"
        );
        if let Truth::Lap(we, wn, v0) = model.truth {
            let (we, wn, v0) = (f64::from(we), f64::from(wn), f64::from(v0));
            let tolerance = 1e-4 * (v0 + we.hypot(wn)) + 1e-4;
            ensure!(
                op,
                (e - we).hypot(n - wn) <= tolerance && (v - v0).abs() <= tolerance,
                "wind_estimator_get gave {o:?} on the circle of ({we}, {wn}) at {v0} (allowed \
                 {tolerance})"
            );
        }
        // Ready for gvf_dcf_set_wind: its size is right, and it is accepted unless beyond the
        // speeds set_wind takes (a fit on ground speeds near 1000 m/s can be).
        let mut fresh: State = zeroed_state();
        let config = Config::default();
        // SAFETY: valid pointers to live values.
        let (init, set) = unsafe {
            (
                gvf_dcf_init(&mut fresh, 1, &config),
                gvf_dcf_set_wind(&mut fresh, &o),
            )
        };
        let in_range = within(o.east_mps, MAX_SPEED)
            && within(o.north_mps, MAX_SPEED)
            && in_range(o.airspeed_mps, 0.0, MAX_SPEED);
        ensure!(
            op,
            init == GVF_DCF_STATUS_OK
                && set
                    == if in_range {
                        GVF_DCF_STATUS_OK
                    } else {
                        GVF_DCF_STATUS_OUT_OF_RANGE
                    },
            "set_wind refused the estimate {o:?}: {set}"
        );
    }

    /// The statuses `gvf_dcf_receive_phase_gated` may return on the model's state (`None` without
    /// a model): NOT_FINITE, UNKNOWN_NEIGHBOR, then the gate: a phase further from the prediction
    /// of the neighbour's fresh record than the gate is kept out, unless it kept out
    /// `GVF_DCF_GATE_MAX_REJECTS` in a row already; with the gate off, `speed_mps` 0 or not
    /// finite, or prediction off, no phase is gated. The prediction is checked in `f64` against the
    /// record the library holds (`gvf_dcf_get_neighbor`), and where `f32` rounding makes the
    /// comparison with the gate too close to call, both outcomes are accepted.
    fn gate_outcome(&self, id: u8, theta: f32, now: u32, speed: f32) -> Option<Vec<i32>> {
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
    fn check_gated_bytes(&self, op: &Op, before: &State, id: u8) {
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
fn phase_rate_per_mps(m: &Model) -> f64 {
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

/// The nine `f32` fields of a `gvf_dcf_wind_estimator` (the header's layout: nine floats, then the
/// sample count).
fn estimator_floats(e: &WindEstimator) -> [f32; 9] {
    let bytes = bytes_of(e);
    std::array::from_fn(|i| {
        f32::from_ne_bytes(bytes[4 * i..4 * i + 4].try_into().expect("four bytes"))
    })
}

/// An all-zero `gvf_dcf_state` (a C static before `gvf_dcf_init`).
fn zeroed_state() -> State {
    // SAFETY: all-zero bytes are a valid (uninitialised) gvf_dcf_state.
    unsafe { std::mem::zeroed() }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The layout constants of the gate's byte check: a neighbour registered in a fresh state
    /// shows its id at the first slot's offset; a phase gated twice counts 2 at its gate field.
    #[test]
    fn table_layout_constants() {
        let mut state: State = zeroed_state();
        let config = Config::default();
        // SAFETY: valid pointers to live values.
        unsafe {
            assert_eq!(gvf_dcf_init(&mut state, 1, &config), GVF_DCF_STATUS_OK);
            assert_eq!(gvf_dcf_register_neighbor(&mut state, 0x37, 1.0), 0);
            assert_eq!(gvf_dcf_register_neighbor(&mut state, 0x38, 1.0), 0);
            assert_eq!(gvf_dcf_set_link(&mut state, 0, 0.1), 0);
            assert_eq!(gvf_dcf_receive_phase(&mut state, 0x38, 0.0, 1000), 0);
            for _ in 0..2 {
                assert_eq!(
                    gvf_dcf_receive_phase_gated(&mut state, 0x38, 2.0, 1000, 13.0),
                    GVF_DCF_STATUS_PHASE_GATED
                );
            }
        }
        let b = bytes_of(&state);
        assert_eq!(b[TABLE_OFFSET], 0x37);
        assert_eq!(b[TABLE_OFFSET + SLOT_SIZE], 0x38);
        assert_eq!(b[TABLE_OFFSET + SLOT_SIZE + 1], 1, "has_phase");
        assert_eq!(b[TABLE_OFFSET + SLOT_SIZE + GATED_FIELD], 2, "gated_in_row");
        assert_eq!(size_of::<WindEstimator>(), 40);
    }

    /// The wind tick around the 80 m circle at 13 m/s in 4.94 m/s of wind (k = 0.38): the phase
    /// is the plain tick's polar angle, and the aircraft on the circle moved k r across the wind,
    /// towards its fast side, has no level-set error (the check the fuzz model makes).
    #[test]
    fn wind_tick_is_polar_on_the_moved_circle() {
        let mut state = zeroed_state();
        let config = Config::default();
        let w = Wind {
            east_mps: 13.0 * 0.38,
            north_mps: 0.0,
            airspeed_mps: 13.0,
            ..Wind::default()
        };
        // SAFETY: valid pointers to live values.
        unsafe {
            assert_eq!(gvf_dcf_init(&mut state, 1, &config), GVF_DCF_STATUS_OK);
            assert_eq!(gvf_dcf_set_wind_bound(&mut state, 0.5), GVF_DCF_STATUS_OK);
            assert_eq!(gvf_dcf_set_wind(&mut state, &w), GVF_DCF_STATUS_OK);
        }
        // Clockwise (sigma = -1), wind east: the centre moves north by 0.38 x 80 m.
        let (ce, cn) = (0.0, 0.38 * 80.0);
        for i in 0..360 {
            let theta = f64::from(i).to_radians();
            let (sin, cos) = theta.sin_cos();
            let input = TickInput {
                vehicle: Vehicle {
                    position_east_m: (ce + 80.0 * cos) as f32,
                    position_north_m: (cn + 80.0 * sin) as f32,
                    velocity_east_mps: (13.0 * sin) as f32,
                    velocity_north_mps: (-13.0 * cos) as f32,
                    pitch_rad: 0.0,
                },
                ..TickInput::default()
            };
            let (mut plain, mut windy) = (TickOutput::default(), TickOutput::default());
            // SAFETY: valid pointers to live values.
            unsafe {
                assert_eq!(gvf_dcf_step(&state, &input, &mut plain), GVF_DCF_STATUS_OK);
                assert_eq!(
                    gvf_dcf_step_wind(&state, &input, &mut windy),
                    GVF_DCF_STATUS_OK
                );
            }
            assert_eq!(windy.theta_rad.to_bits(), plain.theta_rad.to_bits());
            assert!(
                windy.gvf.error.abs() < 1e-5,
                "{i} deg: error {}",
                windy.gvf.error
            );
        }
    }
}
