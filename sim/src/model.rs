//! The aircraft model, from its one source `model/aircraft_model.h` (C, shared with the C tests, the
//! firmware closed loop and the Paparazzi glue stub), compiled by `build.rs`: constant airspeed,
//! coordinated turn, first-order roll lag, wind. Frames and signs are the header's: ENU metres, heading
//! clockwise from north, roll positive right wing down (turning clockwise).
#![allow(unsafe_code)]

/// The aircraft's true state (`dcf_model_aircraft`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Body {
    /// Position east `[m]`.
    pub east_m: f64,
    /// Position north `[m]`.
    pub north_m: f64,
    /// Sine and cosine of the heading (clockwise from north), advanced by the C model.
    sin_heading: f64,
    cos_heading: f64,
    /// Roll, positive right wing down `[rad]`.
    pub roll_rad: f64,
}

/// What every aircraft of a flight shares (`dcf_model_params`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Constant airspeed `[m/s]`.
    pub airspeed_mps: f64,
    /// Wind towards the east `[m/s]`.
    pub wind_east_mps: f64,
    /// Wind towards the north `[m/s]`.
    pub wind_north_mps: f64,
    /// Share of the roll error closed per step ([`roll_alpha`]).
    pub roll_alpha: f64,
    /// Roll limit `[rad]`.
    pub roll_max_rad: f64,
    /// Integration step `[s]`.
    pub dt_s: f64,
}

unsafe extern "C" {
    fn dcf_model_start_extern(ac: *mut Body, east_m: f64, north_m: f64, heading_rad: f64);
    fn dcf_model_advance_extern(ac: *mut Body, p: *const Params, roll_setpoint_rad: f64);
    fn dcf_model_roll_alpha_extern(roll_tau_s: f64, dt_s: f64) -> f64;
    fn dcf_model_ground_velocity_extern(
        ac: *const Body,
        p: *const Params,
        east_mps: *mut f64,
        north_mps: *mut f64,
    );
    fn dcf_model_heading_rad_extern(ac: *const Body) -> f64;
}

/// The share of the roll error a lag of time constant `roll_tau_s` closes in `dt_s` (1 without lag).
pub fn roll_alpha(roll_tau_s: f64, dt_s: f64) -> f64 {
    // SAFETY: a pure function of two doubles.
    unsafe { dcf_model_roll_alpha_extern(roll_tau_s, dt_s) }
}

impl Body {
    /// An aircraft at `(east_m, north_m)` heading `heading_rad` (clockwise from north), wings level.
    pub fn new(east_m: f64, north_m: f64, heading_rad: f64) -> Self {
        let mut body = Body::default();
        // SAFETY: `body` is a valid, exclusive `dcf_model_aircraft` (same `repr(C)` layout).
        unsafe { dcf_model_start_extern(&mut body, east_m, north_m, heading_rad) };
        body
    }

    /// Heading, clockwise from north `[rad]`.
    pub fn heading_rad(&self) -> f64 {
        // SAFETY: `self` is a valid `dcf_model_aircraft` (same `repr(C)` layout).
        unsafe { dcf_model_heading_rad_extern(self) }
    }

    /// The true ground velocity east and north `[m/s]`.
    pub fn ground_velocity_mps(&self, p: &Params) -> [f64; 2] {
        let mut velocity = [0.0; 2];
        let [east, north] = &mut velocity;
        // SAFETY: valid values of the header's `repr(C)` types; the outputs are two distinct doubles.
        unsafe { dcf_model_ground_velocity_extern(self, p, east, north) };
        velocity
    }

    /// One step of `p.dt_s` towards the roll set point.
    pub fn advance(&mut self, p: &Params, roll_setpoint_rad: f64) {
        // SAFETY: both point to valid values of the header's `repr(C)` types; `self` is exclusive.
        unsafe { dcf_model_advance_extern(self, p, roll_setpoint_rad) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn given_a_right_roll_when_flying_then_the_aircraft_turns_clockwise_at_g_tan_roll_over_v() {
        let p = Params {
            airspeed_mps: 13.0,
            wind_east_mps: 0.0,
            wind_north_mps: 0.0,
            roll_alpha: 1.0,
            roll_max_rad: 0.7,
            dt_s: 0.01,
        };
        let mut body = Body::new(0.0, 0.0, 0.0);
        for _ in 0..100 {
            body.advance(&p, 0.3);
        }
        let expected = 9.806 * 0.3f64.tan() / 13.0;
        assert!(
            (body.heading_rad() - expected).abs() < 1e-9,
            "heading {} after 1 s, expected {expected}",
            body.heading_rad()
        );
        // The roll limit holds, and the lag closes its share per step.
        body.advance(&p, 2.0);
        assert_eq!(body.roll_rad, 0.7);
        let half = Params {
            roll_alpha: roll_alpha(0.25, 0.01),
            ..p
        };
        let before = body.roll_rad;
        body.advance(&half, 0.0);
        let want = before * (-0.01f64 / 0.25).exp();
        assert!(
            (body.roll_rad - want).abs() < 1e-12,
            "{} vs {want}",
            body.roll_rad
        );
        // Wind carries the aircraft.
        let windy = Params {
            wind_east_mps: 5.0,
            ..p
        };
        let v = Body::new(0.0, 0.0, 0.0).ground_velocity_mps(&windy);
        assert!((v[0] - 5.0).abs() < 1e-12 && (v[1] - 13.0).abs() < 1e-12);
    }
}
