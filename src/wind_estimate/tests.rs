//! The wind estimate's tests.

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
                    let airspeed_error = (f64::from(estimate.airspeed_mps) - AIRSPEED_MPS).abs();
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
