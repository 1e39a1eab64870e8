//! Which side of the wind the wind tick moves each circle to, pinned on the figures the docs quote.
//!
//! Given the default configuration (clockwise, s = +1), a wind of 5 m/s towards the east at 13 m/s
//! airspeed and a bound of 0.8, when the library is asked where the circle of radius 100 m is
//! centred, then it is 38.46 m north of the formation's centre: towards the side the aircraft flies
//! downwind (clockwise, the north of the circle is flown eastwards, with the wind: the fast side),
//! so that the slow, upwind side comes nearer the centre.

use gvf_dcf::controller::Wind;
use gvf_dcf::{Config, State};

const RADIUS_M: f32 = 100.0;

fn windy_state(direction: i32) -> State {
    let config = Config {
        direction,
        ..Config::default()
    };
    let mut state = State::new(1, &config).expect("valid config");
    state.set_wind_bound(0.8).expect("valid bound");
    state
        .set_wind(&Wind {
            east_mps: 5.0,
            north_mps: 0.0,
            airspeed_mps: 13.0,
            ..Wind::default()
        })
        .expect("valid wind");
    state
}

/// The direction of travel at the point of the circle `offset` points to (unit), for `direction`
/// (+1 clockwise, -1 counter-clockwise).
fn travel_at(offset: (f32, f32), direction: f32) -> (f32, f32) {
    let n = (offset.0 * offset.0 + offset.1 * offset.1).sqrt();
    let (x, y) = (offset.0 / n, offset.1 / n);
    // clockwise travel turns the outward normal (x, y) by -90 degrees: (y, -x)
    (direction * y, -direction * x)
}

#[test]
fn clockwise_in_an_east_wind_the_circle_moves_north_to_the_fast_downwind_side() {
    let state = windy_state(1);
    let c = state.wind_center_offset_m(RADIUS_M).expect("wind active");
    let expected = RADIUS_M * 5.0 / 13.0;
    println!(
        "centre: actual ({:.3}, {:.3}) m, expected (0.000, {expected:.3}) m",
        c.x, c.y
    );
    assert!(c.x.abs() < 1e-4 && (c.y - expected).abs() < 1e-3, "{c:?}");
    // the side the centre moved to is flown with the wind (east): the fast side
    let t = travel_at((c.x, c.y), 1.0);
    assert!(t.0 > 0.99, "travel there {t:?}");
}

#[test]
fn counter_clockwise_the_circle_moves_south_which_is_then_the_fast_downwind_side() {
    let state = windy_state(-1);
    let c = state.wind_center_offset_m(RADIUS_M).expect("wind active");
    let expected = -RADIUS_M * 5.0 / 13.0;
    println!(
        "centre: actual ({:.3}, {:.3}) m, expected (0.000, {expected:.3}) m",
        c.x, c.y
    );
    assert!(c.x.abs() < 1e-4 && (c.y - expected).abs() < 1e-3, "{c:?}");
    let t = travel_at((c.x, c.y), -1.0);
    assert!(t.0 > 0.99, "travel there {t:?}");
}
