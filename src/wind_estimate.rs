//! On-board wind estimate from the GPS ground velocity alone.
//!
//! Frame: every velocity here is horizontal, in ENU components (east, north) `[m/s]`.
//!
//! At constant airspeed `v` the ground velocity `g = a + w` (air velocity `a`, `|a| = v`, plus the
//! wind `w`) lies on a circle of radius `v` centred on `w`. An aircraft flying a formation circle
//! sweeps every heading once per lap (about 40 s at 13 m/s on an 80 m circle), so the samples of
//! `g` trace that circle out, and fitting a circle to them gives both the wind and the airspeed.
//!
//! # Method
//!
//! A Kasa circle fit: `|g|^2 = 2 g.w + (v^2 - |w|^2)` is linear in the unknowns, so `w` is the
//! least-squares regression of `z = |g|^2` on `g`, `2 C w = c_gz`, with `C` the covariance of `g`
//! (2x2, symmetric) and `c_gz` the cross-covariance of `g` and `z`. It is exact on any arc without
//! noise, and on whole laps white noise on `g` does not bias `w` (the noise adds `sigma^2 I` to
//! `C` and `2 sigma^2 m` to `c_gz`, with `m = w` over a lap); it only raises `v^2` by `2 sigma^2`
//! (0.007 m/s at 13 m/s with 0.3 m/s of noise per component).
//!
//! The moments are kept in centred form (the mean `m` of `g`, `C` and `c_gz`), updated
//! Welford-style, so that `f32` never subtracts two large raw sums: at 13 m/s, `z` is about
//! 300 m^2/s^2 and the fit's rounding stays near 1e-5 m/s (2e-4 m/s after an hour with the longest
//! `tau`). The mean of `z` is not kept: it is `trace(C) + |m|^2` (an identity of the weighted
//! moments that the recursion keeps exactly), so the centred `z - E[z]` the update needs is
//! `(g - m).(g + m) - trace(C)`, a product of differences; one field, one load and one store fewer
//! than keeping it. The airspeed comes from `v^2 = E|g - w|^2 = trace(C) + |m - w|^2`, a sum of
//! non-negative terms (the textbook `E|g|^2 - 2 m.w + |w|^2` cancels a few hundred m^2/s^2).
//!
//! Old samples are forgotten exponentially, with the time constant `tau_s`. Two changes from the
//! plain `alpha = dt / tau` filter, both for the same cost of one division per update:
//!
//! * each sample weighs its `dt` (a time average, so a late or doubled GPS fix counts for the time
//!   it stands for, not as a sample), and
//! * the weights are normalised by their decayed total `S <- (1 - alpha) S + dt`, the sample's share
//!   being `dt / S`. From a reset the first sample has share 1 and the following ones `1/n` (an
//!   ordinary mean) until `S` reaches `tau_s`, then `dt / tau_s`: a filter that starts from zero
//!   would pull the mean towards zero for the first `tau_s` and put that pull into `C` as a
//!   spurious spread. The decay per sample is `1 - alpha`, the first-order `exp(-dt/tau)`, with
//!   `alpha = dt / tau` clamped to `[0, 1]` (a `dt` of `tau` or more keeps only the new sample).
//!
//! The estimate is exactly the weighted least-squares Kasa fit over all samples since the reset,
//! sample `i` weighing `dt_i` times the product of the later decays.
//!
//! # When the estimate is ready
//!
//! * at least `MIN_SAMPLES` (20) samples since the reset (a circle has three unknowns; with fewer
//!   samples the fit would go through the noise);
//! * the spread `trace(C)` is at least `MIN_SPREAD_MPS^2` (3 m/s squared), well above what GPS
//!   noise alone gives (`2 sigma^2`, 0.18 m^2/s^2 at 0.3 m/s): a parked or hovering aircraft has an
//!   isotropic `C` of pure noise, which the heading test alone would take for a full circle;
//! * the headings seen suffice: `det(C) >= KAPPA (trace(C) / 2)^2` with `KAPPA = 0.75`, that is
//!   the smaller eigenvalue of `C` at least a third of the larger (about 230 degrees of a lap).
//!
//! # Cost
//!
//! [`WindEstimator::update`] on the accepted path: 27 `f32` operations (one division, no square
//! root), one test per input, ten words read and nine written; 77 Thumb-2 instructions on the
//! Cortex-M4F (`thumbv7em-none-eabihf`, release): 27 arithmetic, 20 loads and stores (LLVM does
//! not merge them into `vldm`/`vstm`), 17 for the input test, 13 for the share's select, the
//! saturating count, the call and the return. [`WindEstimator::estimate`]: 83 instructions with
//! one division and one square root (about 25 of them arithmetic; the finiteness test of the state
//! is ten more); call it at the rate the wind is wanted, not necessarily every tick.

use crate::controller::MAX_SPEED_MPS;
use crate::error::Error;
use crate::math::{all_finite, checked_div, sqrt};

/// Shortest forgetting time constant of the wind estimate `[s]`. Below it, the window at 20 Hz
/// holds fewer than 20 samples (and the estimate is ready only if `tau` spans most of a lap).
pub const WIND_MIN_TAU_S: f32 = 1.0;

/// Longest forgetting time constant of the wind estimate `[s]` (an hour: the wind is no
/// longer the same wind); at 20 Hz the per-sample share `dt / tau` is then 1.4e-5, still some two
/// hundred times the `f32` resolution (6e-8), so the updates are not rounded away.
pub const WIND_MAX_TAU_S: f32 = 3600.0;

/// The recommended forgetting time constant of the wind estimate `[s]`: one and a half laps of the
/// formation circle (40 s at 13 m/s on 80 m). Over one lap the weights then differ by
/// `exp(-40/60)`, a factor of two at most, so every heading counts; the estimate is ready about two
/// thirds of a lap after a reset (26 s); the noise is averaged over some 2,400 samples at 20 Hz;
/// and a wind that turns follows with a lag of `tau`: at 10 degrees a minute, 0.17 rad, so 0.86 m/s
/// of error on 5 m/s of wind (0.93 m/s at worst with the lap's ripple). A shorter `tau` follows
/// faster (40 s: 0.65 m/s) but weighs the headings of one lap more unevenly.
pub const WIND_DEFAULT_TAU_S: f32 = 60.0;

/// Longest time step between two ground-velocity samples of the wind estimate `[s]` (the step
/// must also be positive): ten seconds without a fix is a lost GPS, and a quarter of a lap.
pub const WIND_MAX_DT_S: f32 = 10.0;

/// Samples since the reset before the estimate can be ready (a circle has three unknowns; twenty
/// samples leave seventeen to average the noise out, one second at 20 Hz).
const MIN_SAMPLES: u32 = 20;

/// Smallest root-mean-square spread of the ground velocity about its mean for the estimate to be
/// ready `[m/s]`: `trace(C) >= MIN_SPREAD_MPS^2`.
///
/// A full lap at airspeed `v` has `trace(C) = v^2` (169 m^2/s^2 at 13 m/s), the arc the heading test
/// needs about 0.8 `v^2`. GPS velocity noise of `sigma` per component gives `2 sigma^2` (0.18 at
/// 0.3 m/s, 2 at 1 m/s): 3 m/s keeps an aircraft on the ground, or a noisy fix in straight flight,
/// from passing for a circle, and is reached by any fixed wing that flies most of a lap.
const MIN_SPREAD_MPS: f32 = 3.0;

/// Least share of the headings for the estimate to be ready: `det(C) >= KAPPA (trace(C) / 2)^2`.
///
/// `4 det / trace^2 = 4 r / (1 + r)^2` for the eigenvalue ratio `r = lambda_min / lambda_max` of
/// `C`: 1 for a full lap (`C = v^2/2 I`), 0 for one heading. `KAPPA = 0.75` is `r >= 1/3`: the
/// direction the fit knows least about has at least a third of the spread of the best one. Noise
/// on `g` reaches `w` as `1 / sqrt(lambda)`: at most `sqrt(3)` times more along the worst direction
/// than along the best, and `sqrt(2)` times more than on a full lap of the same spread; a bias
/// (an airspeed that changes with the heading) as `1 / lambda`, three and two times. A uniformly
/// swept arc reaches it at about 230 degrees (a half lap gives `r = 0.19`): the estimate is ready
/// some 26 s into a 40 s lap.
const KAPPA: f32 = 0.75;

/// An exponentially weighted Kasa circle fit of the ground velocity: the wind and the airspeed.
///
/// Plain data (`f32` and `u32` fields, no padding): C holds it by value. Build it with
/// `gvf_dcf_wind_estimator_init`, feed it every navigation tick with
/// `gvf_dcf_wind_estimator_update` and read it with `gvf_dcf_wind_estimator_get`. From a state
/// built by `init` and fed only accepted input, every field stays finite; a state overwritten with
/// non-finite values is refused by `get` (`GVF_DCF_STATUS_OUT_OF_RANGE`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindEstimator {
    /// `1 / tau_s`, the forgetting rate `[1/s]`.
    rate_per_s: f32,
    /// Decayed total weight of the samples (each weighs its `dt`): `tau_s` in steady state `[s]`.
    weight_s: f32,
    /// Weighted mean of the ground velocity, east `[m/s]`.
    mean_east_mps: f32,
    /// Weighted mean of the ground velocity, north `[m/s]`.
    mean_north_mps: f32,
    /// Weighted covariance of the ground velocity, east-east `[m^2/s^2]`.
    cov_ee_m2ps2: f32,
    /// Weighted covariance of the ground velocity, east-north `[m^2/s^2]`.
    cov_en_m2ps2: f32,
    /// Weighted covariance of the ground velocity, north-north `[m^2/s^2]`.
    cov_nn_m2ps2: f32,
    /// Weighted cross-covariance of the east ground velocity and `z = |g|^2` `[m^3/s^3]`.
    cov_ez_m3ps3: f32,
    /// Weighted cross-covariance of the north ground velocity and `z = |g|^2` `[m^3/s^3]`.
    cov_nz_m3ps3: f32,
    /// Samples accepted since the reset (saturating).
    samples: u32,
}

/// The wind and the airspeed fitted by [`WindEstimator::estimate`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindEstimate {
    /// Wind velocity, east component (where the air moves to) `[m/s]`.
    pub east_mps: f32,
    /// Wind velocity, north component `[m/s]`.
    pub north_mps: f32,
    /// Airspeed, the circle's radius `[m/s]`.
    pub airspeed_mps: f32,
}

impl WindEstimator {
    /// An estimator with no samples, forgetting with the time constant `tau_s` `[s]`, in
    /// `[WIND_MIN_TAU_S, WIND_MAX_TAU_S]` ([`WIND_DEFAULT_TAU_S`] is the recommended value).
    ///
    /// # Errors
    ///
    /// [`Error::NotFinite`] for a NaN or infinite `tau_s`, [`Error::InvalidConfig`] outside the range.
    pub fn new(tau_s: f32) -> Result<Self, Error> {
        if !tau_s.is_finite() {
            return Err(Error::NotFinite);
        }
        if !(WIND_MIN_TAU_S..=WIND_MAX_TAU_S).contains(&tau_s) {
            return Err(Error::InvalidConfig);
        }
        let rate_per_s = checked_div(1.0, tau_s).ok_or(Error::InvalidConfig)?;
        Ok(Self::empty(rate_per_s))
    }

    /// Forgets every sample; the time constant stays.
    pub fn reset(&mut self) {
        *self = Self::empty(self.rate_per_s);
    }

    /// No samples, forgetting at `rate_per_s` `[1/s]`.
    const fn empty(rate_per_s: f32) -> Self {
        Self {
            rate_per_s,
            weight_s: 0.0,
            mean_east_mps: 0.0,
            mean_north_mps: 0.0,
            cov_ee_m2ps2: 0.0,
            cov_en_m2ps2: 0.0,
            cov_nn_m2ps2: 0.0,
            cov_ez_m3ps3: 0.0,
            cov_nz_m3ps3: 0.0,
            samples: 0,
        }
    }

    /// Adds one ground-velocity sample (ENU, `[m/s]`) that stands for `dt_s` `[s]` of flight (the
    /// time since the previous one).
    ///
    /// # Errors
    ///
    /// [`Error::NotFinite`] for a NaN or infinite input; [`Error::OutOfRange`] for a component
    /// beyond [`MAX_SPEED_MPS`] in magnitude or a `dt_s` outside `(0, WIND_MAX_DT_S]`. Nothing
    /// changes on an error.
    pub fn update(
        &mut self,
        velocity_east_mps: f32,
        velocity_north_mps: f32,
        dt_s: f32,
    ) -> Result<(), Error> {
        let (east, north) = (velocity_east_mps, velocity_north_mps);
        // One test per input on the accepted path: NaN fails every comparison and an infinity the
        // magnitude test, so the cold path only has to tell the two errors apart.
        if !(east.abs() <= MAX_SPEED_MPS
            && north.abs() <= MAX_SPEED_MPS
            && dt_s > 0.0
            && dt_s <= WIND_MAX_DT_S)
        {
            return Err(refusal(east, north, dt_s));
        }
        // The decayed total weight, floored at the new sample's: the floor is the clamp of the
        // decay `1 - dt / tau` at 0 (a step of `tau` or more keeps only the new sample).
        let decayed_s = self.weight_s - self.weight_s * (dt_s * self.rate_per_s) + dt_s;
        // The new sample's share of the total weight, in (0, 1]. The quotient is taken only when
        // the total exceeds dt_s > 0, so it is below 1 and cannot overflow: no epsilon needed. A
        // NaN total (an overwritten state) also takes the floor.
        let (weight_s, share) = if decayed_s > dt_s {
            (decayed_s, dt_s / decayed_s)
        } else {
            (dt_s, 1.0)
        };
        let keep = 1.0 - share;
        let (mean_east, mean_north) = (self.mean_east_mps, self.mean_north_mps);
        let d_east = east - mean_east;
        let d_north = north - mean_north;
        // z - E[z] for z = |g|^2, from the moments already kept: E[z] = trace(C) + |m|^2, so
        // z - E[z] = (e - m_e)(e + m_e) + (n - m_n)(n + m_n) - trace(C), a product of differences
        // instead of two sums of squares of 300 m^2/s^2 subtracted.
        let d_speed_sq = d_east * (east + mean_east) + d_north * (north + mean_north)
            - (self.cov_ee_m2ps2 + self.cov_nn_m2ps2);
        let (s_east, s_north) = (share * d_east, share * d_north);
        self.mean_east_mps = mean_east + s_east;
        self.mean_north_mps = mean_north + s_north;
        // West's weighted update: C <- (1 - share) (C + share d d^T), and the same for c_gz.
        self.cov_ee_m2ps2 = keep * (self.cov_ee_m2ps2 + s_east * d_east);
        self.cov_en_m2ps2 = keep * (self.cov_en_m2ps2 + s_east * d_north);
        self.cov_nn_m2ps2 = keep * (self.cov_nn_m2ps2 + s_north * d_north);
        self.cov_ez_m3ps3 = keep * (self.cov_ez_m3ps3 + s_east * d_speed_sq);
        self.cov_nz_m3ps3 = keep * (self.cov_nz_m3ps3 + s_north * d_speed_sq);
        self.weight_s = weight_s;
        self.samples = self.samples.saturating_add(1);
        Ok(())
    }

    /// `true` when the samples suffice for [`WindEstimator::estimate`]: enough of them, spread
    /// enough, over enough headings (see the module documentation).
    pub fn is_ready(&self) -> bool {
        let (trace, det) = self.trace_det();
        self.ready_with(trace, det)
    }

    /// The samples accepted since the reset (saturating at `u32::MAX`).
    pub fn samples(&self) -> u32 {
        self.samples
    }

    /// The wind and the airspeed fitted to the samples.
    ///
    /// # Errors
    ///
    /// [`Error::OutOfRange`] if the state holds a non-finite value (overwritten), if the result is
    /// not finite, or if the fit gives a wind at least as fast as the airspeed (no valid circle);
    /// otherwise [`Error::NotReady`] until [`WindEstimator::is_ready`].
    pub fn estimate(&self) -> Result<WindEstimate, Error> {
        if !all_finite(&[
            self.rate_per_s,
            self.weight_s,
            self.mean_east_mps,
            self.mean_north_mps,
            self.cov_ee_m2ps2,
            self.cov_en_m2ps2,
            self.cov_nn_m2ps2,
            self.cov_ez_m3ps3,
            self.cov_nz_m3ps3,
        ]) {
            return Err(Error::OutOfRange);
        }
        let (trace, det) = self.trace_det();
        if !self.ready_with(trace, det) {
            return Err(Error::NotReady);
        }
        // Ready means det >= KAPPA MIN_SPREAD^4 / 4 (15 m^4/s^4): the guard cannot fire.
        let half_inv_det = checked_div(0.5, det).ok_or(Error::NotReady)?;
        let (c_ez, c_nz) = (self.cov_ez_m3ps3, self.cov_nz_m3ps3);
        // w = (2 C)^-1 c_gz, by the adjugate.
        let east_mps = (self.cov_nn_m2ps2 * c_ez - self.cov_en_m2ps2 * c_nz) * half_inv_det;
        let north_mps = (self.cov_ee_m2ps2 * c_nz - self.cov_en_m2ps2 * c_ez) * half_inv_det;
        let off_east = self.mean_east_mps - east_mps;
        let off_north = self.mean_north_mps - north_mps;
        let airspeed_sq = trace + off_east * off_east + off_north * off_north;
        let wind_sq = east_mps * east_mps + north_mps * north_mps;
        // Below the airspeed by more than the rounding of the squares, the sum and the square root
        // (about 4 ulps): the wind and the airspeed returned are then a valid circle exactly.
        if !all_finite(&[east_mps, north_mps, wind_sq, airspeed_sq])
            || wind_sq >= airspeed_sq * WIND_BELOW_AIRSPEED
        {
            return Err(Error::OutOfRange);
        }
        // airspeed_sq >= trace >= MIN_SPREAD^2 > 0.
        Ok(WindEstimate {
            east_mps,
            north_mps,
            airspeed_mps: sqrt(airspeed_sq),
        })
    }

    /// `trace(C)` `[m^2/s^2]` and `det(C)` `[m^4/s^4]`.
    #[inline]
    fn trace_det(&self) -> (f32, f32) {
        let trace = self.cov_ee_m2ps2 + self.cov_nn_m2ps2;
        let det = self.cov_ee_m2ps2 * self.cov_nn_m2ps2 - self.cov_en_m2ps2 * self.cov_en_m2ps2;
        (trace, det)
    }

    /// The readiness test on `trace(C)` and `det(C)`; false for NaN.
    #[inline]
    fn ready_with(&self, trace: f32, det: f32) -> bool {
        self.samples >= MIN_SAMPLES
            && trace >= MIN_SPREAD_MPS * MIN_SPREAD_MPS
            && det >= (0.25 * KAPPA) * trace * trace
    }
}

/// The largest `|w|^2 / v^2` in `f32` that [`WindEstimator::estimate`] returns, `1 - 4 epsilon`:
/// with `|w|^2 < v^2` compared in `f32` alone, a wind within an ulp of the airspeed came back
/// with `|w| >= v` exactly (the fit gave 7.9999995 m/s of wind at 7.9999995 m/s of airspeed; the
/// fuzz harness's `finding_estimate_wind_as_fast_as_the_airspeed`). The rounding of `|w|^2`, of
/// `v^2` and of the square root that gives `v` is within `4 epsilon / 2` relative.
const WIND_BELOW_AIRSPEED: f32 = 1.0 - 4.0 * f32::EPSILON;

/// Why [`WindEstimator::update`] refused a sample (the cold path of its one range test).
#[cold]
#[inline(never)]
fn refusal(east_mps: f32, north_mps: f32, dt_s: f32) -> Error {
    if all_finite(&[east_mps, north_mps, dt_s]) {
        Error::OutOfRange
    } else {
        Error::NotFinite
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The navigation rate's time step `[s]` (20 Hz).
    const DT_S: f32 = 0.05;
    /// The formation's airspeed `[m/s]`.
    const AIRSPEED_MPS: f64 = 13.0;
    /// One lap of the formation circle: the heading turns 2 pi in this time `[s]`.
    const LAP_S: f64 = 40.0;

    /// A tiny deterministic generator (Knuth's MMIX LCG), for the noise.
    struct Lcg(u64);

    impl Lcg {
        /// Uniform in `[0, 1)`.
        fn uniform(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }

        /// Gaussian-ish (the sum of twelve uniforms, less 6): mean 0, standard deviation 1.
        fn gaussian(&mut self) -> f64 {
            (0..12).map(|_| self.uniform()).sum::<f64>() - 6.0
        }
    }

    /// What a flight gave: when the estimate first became ready and its largest errors from then on.
    #[derive(Debug)]
    struct Flight {
        ready_at_s: Option<f64>,
        max_wind_error_mps: f64,
        max_airspeed_error_mps: f64,
    }

    /// Flies `duration_s` at 20 Hz. `truth(t)` gives the aircraft's air velocity heading `[rad]`
    /// (clockwise from north) and the wind (east, north) `[m/s]` at time `t` `[s]`; `noise_mps` is the
    /// standard deviation of the noise on each ground-velocity component. Errors are counted from
    /// `judge_from_s` on (and only while the estimate is ready; every tick from then on must give one).
    fn fly(
        estimator: &mut WindEstimator,
        duration_s: f64,
        judge_from_s: f64,
        noise_mps: f64,
        rng: &mut Lcg,
        truth: impl Fn(f64) -> (f64, (f64, f64)),
    ) -> Flight {
        let mut flight = Flight {
            ready_at_s: None,
            max_wind_error_mps: 0.0,
            max_airspeed_error_mps: 0.0,
        };
        let ticks = (duration_s / f64::from(DT_S)).round() as u32;
        for tick in 1..=ticks {
            let t_s = f64::from(tick) * f64::from(DT_S);
            let (heading_rad, (wind_east, wind_north)) = truth(t_s);
            let east = AIRSPEED_MPS * heading_rad.sin() + wind_east + noise_mps * rng.gaussian();
            let north = AIRSPEED_MPS * heading_rad.cos() + wind_north + noise_mps * rng.gaussian();
            estimator
                .update(east as f32, north as f32, DT_S)
                .expect("a valid sample");
            match estimator.estimate() {
                Ok(estimate) => {
                    flight.ready_at_s.get_or_insert(t_s);
                    if t_s >= judge_from_s {
                        let wind_error = (f64::from(estimate.east_mps) - wind_east)
                            .hypot(f64::from(estimate.north_mps) - wind_north);
                        let airspeed_error =
                            (f64::from(estimate.airspeed_mps) - AIRSPEED_MPS).abs();
                        flight.max_wind_error_mps = flight.max_wind_error_mps.max(wind_error);
                        flight.max_airspeed_error_mps =
                            flight.max_airspeed_error_mps.max(airspeed_error);
                    }
                }
                Err(error) => {
                    assert_eq!(error, Error::NotReady, "t = {t_s} s");
                    assert!(
                        flight.ready_at_s.is_none() || t_s < judge_from_s,
                        "not ready again at t = {t_s} s after being ready at {:?} s",
                        flight.ready_at_s
                    );
                }
            }
        }
        flight
    }

    /// Circling: the heading sweeps 2 pi per lap from `heading0_rad`, in a steady wind.
    fn circling(heading0_rad: f64, wind: (f64, f64)) -> impl Fn(f64) -> (f64, (f64, f64)) {
        move |t_s| (heading0_rad + core::f64::consts::TAU * t_s / LAP_S, wind)
    }

    /// A wind of `speed_mps` blowing towards `direction_rad` (clockwise from north).
    fn wind_towards(speed_mps: f64, direction_rad: f64) -> (f64, f64) {
        (
            speed_mps * direction_rad.sin(),
            speed_mps * direction_rad.cos(),
        )
    }

    fn default_estimator() -> WindEstimator {
        WindEstimator::new(WIND_DEFAULT_TAU_S).expect("the default tau is valid")
    }

    fn fields(e: &WindEstimator) -> [f32; 9] {
        [
            e.rate_per_s,
            e.weight_s,
            e.mean_east_mps,
            e.mean_north_mps,
            e.cov_ee_m2ps2,
            e.cov_en_m2ps2,
            e.cov_nn_m2ps2,
            e.cov_ez_m3ps3,
            e.cov_nz_m3ps3,
        ]
    }

    #[test]
    fn given_a_circling_aircraft_in_wind_from_any_direction_when_one_to_two_laps_pass_then_wind_and_airspeed_are_within_0_2()
     {
        let mut worst = (0.0f64, 0.0f64, 0.0f64);
        for tau_s in [WIND_DEFAULT_TAU_S, 20.0, WIND_MAX_TAU_S] {
            for direction in 0..12 {
                let direction_rad = f64::from(direction) * core::f64::consts::TAU / 12.0;
                let heading0_rad = 0.7 * f64::from(direction);
                let mut estimator = WindEstimator::new(tau_s).expect("valid tau");
                let flight = fly(
                    &mut estimator,
                    2.0 * LAP_S,
                    LAP_S,
                    0.0,
                    &mut Lcg(1),
                    circling(heading0_rad, wind_towards(5.0, direction_rad)),
                );
                let ready_at_s = flight.ready_at_s.expect("ready within two laps");
                assert!(
                    ready_at_s <= LAP_S,
                    "tau {tau_s} s, wind towards {direction_rad:.2} rad: ready at {ready_at_s} s, expected within one lap ({LAP_S} s)"
                );
                assert!(
                    flight.max_wind_error_mps < 0.2 && flight.max_airspeed_error_mps < 0.2,
                    "tau {tau_s} s, wind towards {direction_rad:.2} rad: {flight:?}, expected errors below 0.2 m/s"
                );
                worst.0 = worst.0.max(ready_at_s);
                worst.1 = worst.1.max(flight.max_wind_error_mps);
                worst.2 = worst.2.max(flight.max_airspeed_error_mps);
            }
        }
        println!(
            "noise-free: ready by {:.2} s, wind error {:.2e} m/s, airspeed error {:.2e} m/s",
            worst.0, worst.1, worst.2
        );
    }

    #[test]
    fn given_a_circling_aircraft_when_ready_then_every_estimate_from_then_on_is_within_0_2() {
        // Judged from the first ready tick (two thirds of a lap), not only after a full lap.
        let mut worst = (0.0f64, 0.0f64);
        for direction in 0..12 {
            let direction_rad = f64::from(direction) * core::f64::consts::TAU / 12.0;
            let mut estimator = default_estimator();
            let flight = fly(
                &mut estimator,
                2.0 * LAP_S,
                0.0,
                0.0,
                &mut Lcg(1),
                circling(
                    -1.3 * f64::from(direction),
                    wind_towards(5.0, direction_rad),
                ),
            );
            assert!(
                flight.max_wind_error_mps < 0.2 && flight.max_airspeed_error_mps < 0.2,
                "wind towards {direction_rad:.2} rad: {flight:?}, expected errors below 0.2 m/s"
            );
            worst = (
                worst.0.max(flight.max_wind_error_mps),
                worst.1.max(flight.max_airspeed_error_mps),
            );
        }
        println!(
            "noise-free from the first ready tick: wind {:.2e}, airspeed {:.2e} m/s",
            worst.0, worst.1
        );
    }

    #[test]
    fn given_noise_of_0_3_on_each_component_when_circling_then_wind_and_airspeed_are_within_0_5() {
        let mut worst = (0.0f64, 0.0f64, 0.0f64);
        let mut rng = Lcg(2017);
        for direction in 0..12 {
            let direction_rad = f64::from(direction) * core::f64::consts::TAU / 12.0;
            let mut estimator = default_estimator();
            // Judged from the first ready tick on, for two laps.
            let flight = fly(
                &mut estimator,
                2.0 * LAP_S,
                0.0,
                0.3,
                &mut rng,
                circling(0.9 * f64::from(direction), wind_towards(5.0, direction_rad)),
            );
            assert!(
                flight.ready_at_s.is_some_and(|t| t <= LAP_S),
                "wind towards {direction_rad:.2} rad: ready at {:?} s, expected within one lap",
                flight.ready_at_s
            );
            assert!(
                flight.max_wind_error_mps < 0.5 && flight.max_airspeed_error_mps < 0.5,
                "wind towards {direction_rad:.2} rad: {flight:?}, expected errors below 0.5 m/s"
            );
            worst.0 = worst.0.max(flight.ready_at_s.unwrap_or(f64::INFINITY));
            worst.1 = worst.1.max(flight.max_wind_error_mps);
            worst.2 = worst.2.max(flight.max_airspeed_error_mps);
        }
        println!(
            "noise 0.3 m/s: ready by {:.2} s, wind error {:.3} m/s, airspeed error {:.3} m/s",
            worst.0, worst.1, worst.2
        );
    }

    #[test]
    fn given_straight_flight_when_many_samples_pass_then_the_estimate_is_never_ready() {
        for (label, airspeed_scale, noise_mps) in [
            ("straight, no noise", 1.0, 0.0),
            ("straight, noise 0.3", 1.0, 0.3),
            ("straight, noise 1.0", 1.0, 1.0),
            ("parked, noise 0.5", 0.0, 0.5),
        ] {
            let mut estimator = default_estimator();
            let mut rng = Lcg(7);
            for tick in 0..20 * 600 {
                let east = (airspeed_scale * 13.0 * 0.6 + 3.0) + noise_mps * rng.gaussian();
                let north = (airspeed_scale * 13.0 * 0.8 - 4.0) + noise_mps * rng.gaussian();
                estimator
                    .update(east as f32, north as f32, DT_S)
                    .expect("a valid sample");
                assert!(!estimator.is_ready(), "{label}: ready at tick {tick}");
                assert_eq!(
                    estimator.estimate(),
                    Err(Error::NotReady),
                    "{label}: tick {tick}"
                );
            }
            assert_eq!(estimator.samples(), 20 * 600, "{label}");
        }
    }

    #[test]
    fn given_a_wind_turning_10_degrees_a_minute_when_circling_with_tau_60_then_it_is_tracked_within_1()
     {
        let rate_rad_per_s = 10.0f64.to_radians() / 60.0;
        let mut worst = 0.0f64;
        for start in 0..4 {
            let start_rad = f64::from(start) * core::f64::consts::FRAC_PI_2;
            let mut estimator = default_estimator();
            let flight = fly(
                &mut estimator,
                20.0 * 60.0,
                2.0 * LAP_S,
                0.0,
                &mut Lcg(3),
                |t_s| {
                    (
                        core::f64::consts::TAU * t_s / LAP_S,
                        wind_towards(5.0, start_rad + rate_rad_per_s * t_s),
                    )
                },
            );
            assert!(
                flight.max_wind_error_mps < 1.0 && flight.max_airspeed_error_mps < 0.2,
                "wind from {start_rad:.2} rad: {flight:?}, expected a wind error below 1 m/s and an airspeed error below 0.2 m/s"
            );
            worst = worst.max(flight.max_wind_error_mps);
        }
        println!("turning wind, tau 60 s: wind error {worst:.3} m/s");
    }

    #[test]
    fn given_a_steady_wind_when_circling_for_an_hour_then_the_f32_fit_does_not_drift() {
        for tau_s in [WIND_DEFAULT_TAU_S, WIND_MAX_TAU_S] {
            let mut estimator = WindEstimator::new(tau_s).expect("valid tau");
            let flight = fly(
                &mut estimator,
                3600.0,
                LAP_S,
                0.0,
                &mut Lcg(4),
                circling(0.3, wind_towards(5.0, 2.0)),
            );
            assert!(
                flight.max_wind_error_mps < 0.01 && flight.max_airspeed_error_mps < 0.01,
                "tau {tau_s} s: {flight:?}, expected errors below 0.01 m/s"
            );
            println!("one hour, tau {tau_s} s: {flight:?}");
        }
    }

    #[test]
    fn given_no_wind_when_circling_then_the_wind_is_below_0_1() {
        for noise_mps in [0.0, 0.3] {
            let mut estimator = default_estimator();
            let flight = fly(
                &mut estimator,
                2.0 * LAP_S,
                LAP_S,
                noise_mps,
                &mut Lcg(5),
                circling(1.0, (0.0, 0.0)),
            );
            let estimate = estimator.estimate().expect("ready after two laps");
            let wind = f64::from(estimate.east_mps).hypot(f64::from(estimate.north_mps));
            assert!(
                wind < 0.1 && flight.max_wind_error_mps < 0.1,
                "noise {noise_mps}: final wind {wind} m/s, largest {} m/s, expected below 0.1",
                flight.max_wind_error_mps
            );
            println!(
                "zero wind, noise {noise_mps}: largest |w| {:.2e} m/s",
                flight.max_wind_error_mps
            );
        }
    }

    #[test]
    fn given_a_wind_faster_than_the_airspeed_when_estimating_then_no_circle_is_valid() {
        // Airspeed 13 m/s, wind 20 m/s: the fit finds the circle, but |w| >= v is refused.
        let mut estimator = default_estimator();
        let mut rng = Lcg(6);
        let flight = fly(
            &mut estimator,
            2.0 * LAP_S,
            2.0 * LAP_S,
            0.0,
            &mut rng,
            |_| (0.0, (0.0, 0.0)),
        );
        assert!(flight.ready_at_s.is_none(), "straight flight: {flight:?}");
        estimator.reset();
        for tick in 1..=1600 {
            let heading_rad = core::f64::consts::TAU * f64::from(tick) * f64::from(DT_S) / LAP_S;
            let east = 13.0 * heading_rad.sin() + 20.0;
            let north = 13.0 * heading_rad.cos();
            estimator
                .update(east as f32, north as f32, DT_S)
                .expect("a valid sample");
        }
        assert!(estimator.is_ready(), "a full lap was flown");
        assert_eq!(estimator.estimate(), Err(Error::OutOfRange));
    }

    #[test]
    fn given_invalid_input_when_updating_or_building_then_it_is_refused_and_nothing_changes() {
        let mut estimator = default_estimator();
        let _ = fly(
            &mut estimator,
            30.0,
            30.0,
            0.3,
            &mut Lcg(8),
            circling(0.0, (2.0, 1.0)),
        );
        let before = estimator;
        let refused = [
            ((f32::NAN, 1.0, DT_S), Error::NotFinite),
            ((1.0, f32::INFINITY, DT_S), Error::NotFinite),
            ((1.0, 1.0, f32::NAN), Error::NotFinite),
            ((1.0, 1.0, f32::NEG_INFINITY), Error::NotFinite),
            ((1000.5, 1.0, DT_S), Error::OutOfRange),
            ((1.0, -1000.5, DT_S), Error::OutOfRange),
            ((1.0, 1.0, 0.0), Error::OutOfRange),
            ((1.0, 1.0, -0.0), Error::OutOfRange),
            ((1.0, 1.0, -DT_S), Error::OutOfRange),
            ((1.0, 1.0, 10.001), Error::OutOfRange),
        ];
        for ((east, north, dt_s), expected) in refused {
            assert_eq!(
                estimator.update(east, north, dt_s),
                Err(expected),
                "update({east}, {north}, {dt_s})"
            );
            assert_eq!(
                estimator, before,
                "update({east}, {north}, {dt_s}) changed the state"
            );
        }
        // The edges are accepted.
        for (east, north, dt_s) in [(1000.0, -1000.0, 10.0), (0.0, 0.0, f32::MIN_POSITIVE)] {
            let mut copy = before;
            assert_eq!(
                copy.update(east, north, dt_s),
                Ok(()),
                "{east}, {north}, {dt_s}"
            );
        }
        for (tau_s, expected) in [
            (f32::NAN, Error::NotFinite),
            (f32::INFINITY, Error::NotFinite),
            (0.999, Error::InvalidConfig),
            (-60.0, Error::InvalidConfig),
            (3600.5, Error::InvalidConfig),
        ] {
            assert_eq!(WindEstimator::new(tau_s), Err(expected), "new({tau_s})");
        }
        for tau_s in [WIND_MIN_TAU_S, WIND_DEFAULT_TAU_S, WIND_MAX_TAU_S] {
            assert!(WindEstimator::new(tau_s).is_ok(), "new({tau_s})");
        }
    }

    #[test]
    fn given_samples_when_resetting_then_they_are_forgotten_and_tau_stays() {
        let mut estimator = WindEstimator::new(25.0).expect("valid tau");
        let _ = fly(
            &mut estimator,
            LAP_S,
            LAP_S,
            0.0,
            &mut Lcg(9),
            circling(0.0, (1.0, 1.0)),
        );
        assert!(estimator.is_ready() && estimator.samples() == 800);
        estimator.reset();
        assert_eq!(estimator, WindEstimator::new(25.0).expect("valid tau"));
        assert_eq!(estimator.samples(), 0);
        assert_eq!(estimator.estimate(), Err(Error::NotReady));
        // The count saturates.
        estimator.samples = u32::MAX;
        estimator.update(1.0, 2.0, DT_S).expect("a valid sample");
        assert_eq!(estimator.samples(), u32::MAX);
    }

    #[test]
    fn given_adversarial_finite_input_when_updating_then_the_state_stays_finite() {
        let speeds = [
            1000.0, -1000.0, 0.0, -0.0, 999.999, 1.0e-38, -1.0e-45, 13.0, 1.0e-3,
        ];
        let steps = [10.0, f32::MIN_POSITIVE, 1.0e-45, 1.0e-7, DT_S, 1.0, 9.999];
        let pick = |rng: &mut Lcg, n: usize| ((rng.uniform() * n as f64) as usize).min(n - 1);
        for tau_s in [WIND_MIN_TAU_S, WIND_DEFAULT_TAU_S, WIND_MAX_TAU_S] {
            // Alternating full-scale samples at the longest step, then zeros.
            let mut estimator = WindEstimator::new(tau_s).expect("valid tau");
            for tick in 0..2000u32 {
                let sign = if tick % 2 == 0 { 1.0 } else { -1.0 };
                let (east, north) = if tick < 1000 {
                    (1000.0 * sign, -1000.0 * sign)
                } else {
                    (0.0, 0.0)
                };
                estimator.update(east, north, 10.0).expect("accepted");
                check_finite(&estimator, tick);
            }
            // Random picks from the extremes.
            let mut rng = Lcg(u64::from(tau_s.to_bits()));
            for tick in 0..20_000u32 {
                let east = speeds
                    .get(pick(&mut rng, speeds.len()))
                    .copied()
                    .unwrap_or(0.0);
                let north = speeds
                    .get(pick(&mut rng, speeds.len()))
                    .copied()
                    .unwrap_or(0.0);
                let dt_s = steps
                    .get(pick(&mut rng, steps.len()))
                    .copied()
                    .unwrap_or(DT_S);
                estimator.update(east, north, dt_s).expect("accepted");
                check_finite(&estimator, tick);
            }
        }
    }

    /// Every field finite, and the estimate finite or an error.
    fn check_finite(estimator: &WindEstimator, tick: u32) {
        assert!(
            fields(estimator).iter().all(|x| x.is_finite()),
            "tick {tick}: {estimator:?}"
        );
        if let Ok(estimate) = estimator.estimate() {
            assert!(
                estimate.east_mps.is_finite()
                    && estimate.north_mps.is_finite()
                    && estimate.airspeed_mps.is_finite(),
                "tick {tick}: {estimate:?}"
            );
        }
    }

    #[test]
    fn given_a_state_overwritten_with_non_finite_values_when_estimating_then_it_is_out_of_range() {
        let mut estimator = default_estimator();
        let _ = fly(
            &mut estimator,
            2.0 * LAP_S,
            2.0 * LAP_S,
            0.0,
            &mut Lcg(10),
            circling(0.0, (3.0, -2.0)),
        );
        assert!(estimator.estimate().is_ok());
        for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            for field in 0..9 {
                let mut copy = estimator;
                let slot = match field {
                    0 => &mut copy.rate_per_s,
                    1 => &mut copy.weight_s,
                    2 => &mut copy.mean_east_mps,
                    3 => &mut copy.mean_north_mps,
                    4 => &mut copy.cov_ee_m2ps2,
                    5 => &mut copy.cov_en_m2ps2,
                    6 => &mut copy.cov_nn_m2ps2,
                    7 => &mut copy.cov_ez_m3ps3,
                    _ => &mut copy.cov_nz_m3ps3,
                };
                *slot = bad;
                assert_eq!(
                    copy.estimate(),
                    Err(Error::OutOfRange),
                    "field {field} = {bad}"
                );
            }
        }
    }

    #[test]
    fn the_estimator_is_plain_data_of_ten_words() {
        assert_eq!(core::mem::size_of::<WindEstimator>(), 10 * 4);
        assert_eq!(core::mem::align_of::<WindEstimator>(), 4);
    }
}
