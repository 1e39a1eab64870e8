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
//! root), one test per input, ten words read and nine written. [`WindEstimator::estimate`]: one
//! division and one square root; call it at the rate the wind is wanted, not necessarily every
//! tick. The instruction counts on the flight processor are in the firmware benchmark's table.

use crate::controller::{MAX_SPEED_MPS, refusal_of_three};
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
/// thirds of a lap after a reset; the noise is averaged over `tau` times the sample rate; and a
/// wind that turns follows with a lag of `tau` (at 10 degrees a minute, 0.17 rad of direction). A
/// shorter `tau` follows faster but weighs the headings of one lap more unevenly.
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
            // Which error: the cold path shared with the wind's check.
            return Err(refusal_of_three(east, north, dt_s));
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

#[cfg(test)]
mod tests;
