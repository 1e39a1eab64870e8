//! The on-board wind estimate: `gvf_dcf_wind_estimator_init`, `_update`, `_get`, and noise-free
//! laps of samples.

use crate::abi::{WIND_MAX_DT_S, WIND_MAX_TAU_S, WIND_MIN_TAU_S, Wind};
use crate::args::{Buf, Ptr};
use crate::harness::Harness;
use crate::harness::check::{
    Check, Statuses, bytes_of, check_out, in_range, out_value, outcomes, refusal, within,
    zeroed_state,
};
use crate::op::{Call, Op, call, not_this};
use gvf_dcf::ffi::{
    GVF_DCF_STATUS_INVALID_CONFIG, GVF_DCF_STATUS_NOT_FINITE, GVF_DCF_STATUS_NOT_READY,
    GVF_DCF_STATUS_NULL_POINTER, GVF_DCF_STATUS_OK, GVF_DCF_STATUS_OUT_OF_RANGE,
    GVF_DCF_STATUS_STRUCT_SIZE, gvf_dcf_init, gvf_dcf_set_wind, gvf_dcf_wind_estimator_get,
    gvf_dcf_wind_estimator_init, gvf_dcf_wind_estimator_update,
};
use gvf_dcf::{Config, State, WindEstimator};

/// Samples since a reset before the estimate can be ready (`MIN_SAMPLES` in
/// src/wind_estimate.rs: "at least 20 samples since the reset").
pub(crate) const MIN_SAMPLES: u32 = 20;

/// Largest magnitude of a velocity component and of the airspeed `[m/s]` (`GVF_DCF_STATUS_OUT_OF_RANGE`
/// beyond it).
pub(crate) const MAX_SPEED: f32 = 1000.0;

/// What the harness knows of its wind estimator.
#[derive(Clone, Copy, Debug)]
pub(crate) struct EstimatorModel {
    /// Samples accepted since it was made (by `gvf_dcf_wind_estimator_init`, or zeroed as a C
    /// static); `None` for an estimator overwritten by hand.
    samples: Option<u32>,
    /// Where those samples lie.
    truth: Truth,
}

/// Where the samples since an estimator was made lie.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Truth {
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
    pub(crate) const ZEROED: EstimatorModel = EstimatorModel {
        samples: Some(0),
        truth: Truth::Empty,
    };
    /// An estimator overwritten by hand.
    pub(crate) const UNKNOWN: EstimatorModel = EstimatorModel {
        samples: None,
        truth: Truth::Unknown,
    };
}

/// `gvf_dcf_wind_estimator_init` (on the harness's one estimator) (tag 29).
pub(crate) const ESTIMATOR_INIT: Call =
    call!(EstimatorInit { out, tau }, Harness::run_estimator_init);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_estimator_init(&mut self, op: &Op, before: &State) {
        let Op::EstimatorInit { out, tau } = *op else {
            not_this(op);
        };
        let tau = tau.0;
        let start = self.estimator;
        let ep = self.estimator_ptr(out);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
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
}

/// `gvf_dcf_wind_estimator_update` (tag 30).
pub(crate) const ESTIMATOR_UPDATE: Call = call!(
    EstimatorUpdate {
        estimator,
        east,
        north,
        dt
    },
    Harness::run_estimator_update
);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_estimator_update(&mut self, op: &Op, before: &State) {
        let Op::EstimatorUpdate {
            estimator,
            east,
            north,
            dt,
        } = *op
        else {
            not_this(op);
        };
        let ep = self.estimator_ptr(estimator);
        let st = self.update_estimator(op, ep, estimator, east.0, north.0, dt.0.0);
        self.common(op, st, &[Check::Ptr(estimator)], before, false);
        if st == GVF_DCF_STATUS_OK {
            self.estimator_model.truth = Truth::Unknown;
        }
    }
}

/// `gvf_dcf_wind_estimator_get` (tag 31).
pub(crate) const ESTIMATOR_GET: Call =
    call!(EstimatorGet { estimator, out }, Harness::run_estimator_get);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_estimator_get(&mut self, op: &Op, before: &State) {
        let Op::EstimatorGet { estimator, out } = *op else {
            not_this(op);
        };
        self.get_estimate(op, before, estimator, out)
    }
}

/// `gvf_dcf_wind_estimator_update` `count` times on the samples of a lap (see [`crate::LapIn`]) (tag 32).
pub(crate) const ESTIMATOR_LAP: Call = call!(EstimatorLap(..), Harness::run_estimator_lap);

impl Harness {
    /// Makes the call (`before`: the state before it) and checks its contract.
    pub(crate) fn run_estimator_lap(&mut self, op: &Op, before: &State) {
        let Op::EstimatorLap(lap) = *op else {
            not_this(op);
        };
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
                Truth::Lap(a, b, c) if [a, b, c].map(f32::to_bits) == here.map(f32::to_bits) => {
                    *truth
                }
                _ => Truth::Unknown,
            };
        }
        self.common(op, GVF_DCF_STATUS_OK, &[], before, false);
    }
}

impl Harness {
    /// The harness's estimator as a call takes it (or NULL, or misaligned).
    pub(crate) fn estimator_ptr(&mut self, p: Ptr) -> *mut WindEstimator {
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
    pub(crate) fn update_estimator(
        &mut self,
        op: &Op,
        ep: *mut WindEstimator,
        p: Ptr,
        east: f32,
        north: f32,
        dt: f32,
    ) -> i32 {
        let start = self.estimator;
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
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
    pub(crate) fn get_estimate(&mut self, op: &Op, before: &State, estimator: Ptr, out: Buf) {
        let mut o: Wind = out_value(out);
        let start = o;
        let held = self.estimator;
        let ep = self.estimator_ptr(estimator);
        let op_ = self.arg(out.ptr(), &mut o);
        // SAFETY: valid, NULL or misaligned pointers: the library checks them.
        let st = unsafe { gvf_dcf_wind_estimator_get(ep, op_) };
        let checks = [Check::versioned::<Wind>(out), Check::Ptr(estimator)];
        self.common(op, st, &checks, before, false);
        check_out(op, st, &o, &start);
        ensure!(
            op,
            bytes_of(&self.estimator) == bytes_of(&held),
            "wind_estimator_get changed the estimator"
        );
        Statuses(
            "wind_estimator_get",
            &[
                GVF_DCF_STATUS_OK,
                GVF_DCF_STATUS_NULL_POINTER,
                GVF_DCF_STATUS_STRUCT_SIZE,
                GVF_DCF_STATUS_NOT_READY,
                GVF_DCF_STATUS_OUT_OF_RANGE,
            ],
        )
        .check(op, st);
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
}

/// The nine `f32` fields of a `gvf_dcf_wind_estimator` (the header's layout: nine floats, then the
/// sample count).
pub(crate) fn estimator_floats(e: &WindEstimator) -> [f32; 9] {
    let bytes = bytes_of(e);
    std::array::from_fn(|i| {
        f32::from_ne_bytes(bytes[4 * i..4 * i + 4].try_into().expect("four bytes"))
    })
}
