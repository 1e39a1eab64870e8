//! The wind the wind tick accounts for: its bound, the wind set and the circles it gives.

use nalgebra::Vector2;

use super::*;
use crate::error::Error;

impl State {
    /// The strongest wind the wind tick accounts for, as a share of the airspeed (`|w| / v`, in
    /// `[0, MAX_WIND_RATIO]`; 0, the default, turns it off): a stronger wind (a wind estimate gone
    /// wrong, or a gale) is bounded to it. The wind tick flies each circle of radius `S` offset by
    /// up to `ratio_max S` across the wind ([`crate::curve::WindCircleFamily`]), so the confinement
    /// disc is `(r + pi k N)(1 + ratio_max)` ([`State::confinement_radius_m`]); the circles
    /// themselves, and so the bound `r - pi k N >= 1 m`, do not change. Refused, and nothing
    /// changed: [`Error::NotFinite`], [`Error::InvalidConfig`] (outside the range).
    pub fn set_wind_bound(&mut self, ratio_max: f32) -> Result<(), Error> {
        self.check_initialized()?;
        self.track.set_wind_bound(ratio_max, &self.config)
    }

    /// Sets the wind the wind tick ([`State::step_wind`]) accounts for, until the next call: its
    /// circles are computed here, once, so that the tick only evaluates them. Call it when the
    /// wind estimate changes (the glue: once a second). A wind above the bound of
    /// [`State::set_wind_bound`] times the airspeed is bounded to it; no wind, a bound of 0 or an
    /// airspeed below 1 m/s turn the wind off (the tick is then the plain one). Refused, and
    /// nothing changed: [`Error::StructSize`], [`Error::NotFinite`], [`Error::OutOfRange`] (a
    /// component above 1000 m/s in magnitude, an airspeed outside `[0, 1000]`).
    pub fn set_wind(&mut self, wind: &Wind) -> Result<(), Error> {
        self.check_initialized()?;
        self.track.set_wind(wind, &self.config)
    }

    /// The wind last set ([`State::set_wind`]), as given.
    pub fn wind(&self) -> Wind {
        self.track.wind()
    }

    /// `true` when the wind tick accounts for a wind (one is set, with a bound above 0 and an
    /// airspeed of at least 1 m/s).
    pub fn wind_active(&self) -> bool {
        matches!(self.track.wind_of(), Ok(Some(_)))
    }

    /// The centre of the circle of radius `radius_m` that the wind tick flies, as an offset from
    /// the formation's centre (`(0, 0)` without a wind) `[m]`: where the GCS should draw it.
    pub fn wind_center_offset_m(&self, radius_m: f32) -> Result<Vector2<f32>, Error> {
        self.check_initialized()?;
        self.track.wind_center_offset_m(radius_m)
    }

    /// The wind bound `|w| / v` the formation is designed for ([`State::set_wind_bound`]).
    pub fn wind_ratio_max(&self) -> f32 {
        self.track.wind_ratio_max()
    }

    /// [`State::wind_ratio_max`], refused ([`Error::OutOfRange`]) outside the range of
    /// [`State::set_wind_bound`] (only a state overwritten by hand holds one): the C getters and
    /// the confinement disc pass on no such value.
    pub(crate) fn checked_wind_ratio_max(&self) -> Result<f32, Error> {
        self.track.checked_wind_ratio_max()
    }

    /// [`State::wind`] with this version's `struct_size`, refused ([`Error::OutOfRange`]) when it
    /// is a wind [`State::set_wind`] would refuse (a state overwritten by hand).
    pub(crate) fn checked_wind(&self) -> Result<Wind, Error> {
        self.track.checked_wind()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::test_support::*;
    use crate::curve::{MAX_WIND_RATIO, WindCircleFamily};

    #[test]
    fn given_no_wind_when_ticking_with_wind_then_the_plain_tick_comes_out_bit_for_bit() {
        let mut state = flying_state();
        let plain = state.step(&tick_input()).expect("flies");
        assert_eq!(state.step_wind(&tick_input()), Ok(plain), "no wind set");
        // The bound defaults to 0: a wind is then no wind.
        state.set_wind(&wind(5.0, 0.0, 13.0)).expect("valid");
        assert!(!state.wind_active());
        assert_eq!(state.step_wind(&tick_input()), Ok(plain), "bound 0");
        state.set_wind_bound(0.5).expect("in range");
        assert!(state.wind_active());
        for (calm, what) in [
            (wind(0.0, 0.0, 13.0), "no wind"),
            (wind(5.0, 0.0, 0.5), "no airspeed"),
        ] {
            state.set_wind(&calm).expect("valid");
            assert!(!state.wind_active(), "{what}");
            assert_eq!(state.step_wind(&tick_input()), Ok(plain), "{what}");
        }
    }

    #[test]
    fn given_wind_when_ticking_then_the_circle_moves_across_the_wind_and_the_phase_is_polar() {
        let mut state = flying_state();
        state.set_wind_bound(0.5).expect("in range");
        state.set_wind(&wind(5.0, -1.0, 13.0)).expect("valid");
        assert_eq!(state.wind(), wind(5.0, -1.0, 13.0));
        let plain = state.step(&tick_input()).expect("flies").output;
        let windy = state.step_wind(&tick_input()).expect("flies").output;
        assert_eq!(
            windy.theta_rad, plain.theta_rad,
            "the polar angle, as in calm air"
        );
        // Clockwise (sigma = -1): the centre moves by (S / v)(-w_n, w_e) = (S / 13)(1, 5).
        let r = windy.radius_command_m;
        let c = Vector2::new(1.0f32, 5.0) * (r / 13.0);
        let o = Vector2::new(70.0f32, 30.0) - c;
        let circle_error = o.norm_squared() / (r * r) - 1.0;
        assert!((windy.gvf.error - circle_error).abs() < 1e-5, "{windy:?}");
        // A gale is scaled down to the bound: 0.5 x 13 m/s from the same direction.
        state.set_wind(&wind(50.0, -10.0, 13.0)).expect("valid");
        let family = *state.track.wind_circles_mut();
        let expected = Vector2::new(1.0f32, 5.0) * (0.5 / 26.0f32.sqrt());
        let shift = family.center_offset_m(1.0);
        assert!(
            (shift - expected).norm() < 1e-6,
            "{shift:?} vs {expected:?}"
        );
        // The direction comes from the configuration, and follows it: the other side.
        state.set_wind(&wind(5.0, -1.0, 13.0)).expect("valid");
        let ccw = Config {
            direction: -1,
            ..Config::default()
        };
        state.set_config(&ccw).expect("valid");
        let family = WindCircleFamily::new(Vector2::new(5.0, -1.0), 13.0, -1.0).expect("valid");
        assert_eq!(*state.track.wind_circles_mut(), family);
        // The disc grows with the bound: (80 + pi 10 1)(1 + 0.5).
        let disc = state.confinement_radius_m(1).expect("valid");
        assert!(
            (disc - (80.0 + crate::math::PI * 10.0) * 1.5).abs() < 1e-3,
            "{disc}"
        );
    }

    #[test]
    fn wind_refusals_change_nothing() {
        let mut state = flying_state();
        state.set_wind_bound(0.5).expect("in range");
        let good = wind(5.0, 0.0, 13.0);
        state.set_wind(&good).expect("valid");
        let before = state;
        for (bad, expected) in [
            (
                Wind {
                    struct_size: 3,
                    ..good
                },
                Error::StructSize,
            ),
            (
                Wind {
                    east_mps: f32::NAN,
                    ..good
                },
                Error::NotFinite,
            ),
            (
                Wind {
                    airspeed_mps: f32::INFINITY,
                    ..good
                },
                Error::NotFinite,
            ),
            (
                Wind {
                    north_mps: 1001.0,
                    ..good
                },
                Error::OutOfRange,
            ),
            (
                Wind {
                    airspeed_mps: -1.0,
                    ..good
                },
                Error::OutOfRange,
            ),
        ] {
            assert_eq!(state.set_wind(&bad), Err(expected), "{bad:?}");
            assert_eq!(state, before, "{bad:?} changed the state");
        }
        let mut input = tick_input();
        input.vehicle.velocity_east_mps = f32::NAN;
        assert_eq!(state.step_wind(&input), Err(Error::NotFinite));
        // A phase table overwritten with NaN: refused, not a NaN phase.
        let mut poisoned = state;
        poisoned.track.wind_circles_mut().shift_per_m[0] = f32::NAN;
        assert_eq!(poisoned.step_wind(&tick_input()), Err(Error::OutOfRange));
        state.set_ellipse(160.0, 80.0, 0.5).expect("fits");
        assert_eq!(state.step_wind(&tick_input()), Err(Error::ShapeMismatch));
        let mut blank = state;
        blank.magic = 0;
        assert_eq!(blank.step_wind(&tick_input()), Err(Error::NotInitialized));
        assert_eq!(blank.set_wind(&good), Err(Error::NotInitialized));
        assert_eq!(state.set_wind_bound(0.81), Err(Error::InvalidConfig));
        assert_eq!(state.set_wind_bound(-0.1), Err(Error::InvalidConfig));
        assert_eq!(state.set_wind_bound(f32::NAN), Err(Error::NotFinite));
        assert_eq!(state.wind_ratio_max(), 0.5);
    }

    #[test]
    fn given_a_gale_at_the_largest_bound_when_setting_it_then_the_wind_is_accounted_for() {
        // Scaling the wind vector down to the bound gave a ratio an ulp above it about one time
        // in two, which at MAX_WIND_RATIO refused the wind (the fuzzer's finding).
        let mut state = flying_state();
        state.set_wind_bound(MAX_WIND_RATIO).expect("in range");
        for i in 0..200 {
            let angle = i as f32 * 0.0314;
            let gale = wind(
                40.0 * angle.cos(),
                40.0 * angle.sin(),
                13.0 + i as f32 * 0.01,
            );
            state.set_wind(&gale).expect("valid");
            assert!(state.wind_active(), "{gale:?}");
            assert_eq!(state.track.wind_circles_mut().ratio(), MAX_WIND_RATIO);
        }
    }

    #[test]
    fn a_state_overwritten_with_values_out_of_range_gives_them_to_no_one() {
        let mut state = flying_state();
        *state.track.wind_ratio_max_mut() = 1.0e30;
        assert_eq!(state.confinement_radius_m(1), Err(Error::OutOfRange));
        assert_eq!(state.checked_wind_ratio_max(), Err(Error::OutOfRange));
        state.track.wind_mut().east_mps = f32::NAN;
        assert_eq!(state.checked_wind(), Err(Error::OutOfRange));
        state.phase_gate_rad = -1.0;
        assert_eq!(state.checked_link(), Err(Error::OutOfRange));
    }
}
