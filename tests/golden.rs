//! Golden values: an independent `f64` evaluation of the paper's formulas, written here and not
//! sharing the library's code path, must agree with the library within 1e-5 relative or 1e-6 absolute
//! on every output, over a few hundred seeded random inputs.
//!
//! Independence: the reference takes `omega_d` (the rate at which the field's direction turns along the
//! velocity) by a central finite difference of the field's direction in `f64`, not from the library's
//! closed-form derivative, and it wraps angles with `rem_euclid` rather than by adding turns.

use std::f64::consts::PI;

use gvf_dcf::{
    Config, EllipseParams, GvfOutput, GvfParams, State, TickInput, Vehicle, gvf_ellipse,
};

const CASES: usize = 400;
const GRAVITY: f64 = 9.806;

/// A small deterministic generator (SplitMix64), so the cases are the same on every run.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    fn uniform(&mut self, low: f64, high: f64) -> f32 {
        let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        (low + (high - low) * unit) as f32
    }
}

fn wrap(angle: f64) -> f64 {
    let wrapped = (angle + PI).rem_euclid(2.0 * PI) - PI;
    if wrapped <= -PI {
        wrapped + 2.0 * PI
    } else {
        wrapped
    }
}

/// An implicit curve in f64: `phi` and its gradient and Hessian at a point.
trait Curve {
    fn phi(&self, x: f64, y: f64) -> f64;
    fn grad(&self, x: f64, y: f64) -> [f64; 2];
}

struct RefEllipse {
    cx: f64,
    cy: f64,
    a: f64,
    b: f64,
    alpha: f64,
}

impl RefEllipse {
    fn local(&self, x: f64, y: f64) -> (f64, f64) {
        let (dx, dy) = (x - self.cx, y - self.cy);
        let (c, s) = (self.alpha.cos(), self.alpha.sin());
        (dx * c - dy * s, dx * s + dy * c)
    }
}

impl Curve for RefEllipse {
    fn phi(&self, x: f64, y: f64) -> f64 {
        let (xe, ye) = self.local(x, y);
        (xe / self.a).powi(2) + (ye / self.b).powi(2) - 1.0
    }

    fn grad(&self, x: f64, y: f64) -> [f64; 2] {
        let (xe, ye) = self.local(x, y);
        let (gx, gy) = (2.0 * xe / (self.a * self.a), 2.0 * ye / (self.b * self.b));
        let (c, s) = (self.alpha.cos(), self.alpha.sin());
        // Back to ENU with the transpose of the rotation.
        [gx * c + gy * s, -gx * s + gy * c]
    }
}

/// The field `pd = s E n - ke e n`, with `E = [[0, 1], [-1, 0]]`.
fn field<C: Curve>(curve: &C, s: f64, ke: f64, x: f64, y: f64) -> [f64; 2] {
    let e = curve.phi(x, y);
    let n = curve.grad(x, y);
    [s * n[1] - ke * e * n[0], -s * n[0] - ke * e * n[1]]
}

struct RefVehicle {
    x: f64,
    y: f64,
    vx: f64,
    vy: f64,
    pitch: f64,
}

/// The paper's tracking law evaluated in f64, `omega_d` by central difference along the velocity.
fn reference_gvf<C: Curve>(
    curve: &C,
    s: f64,
    ke: f64,
    kn: f64,
    roll_max: f64,
    v: &RefVehicle,
) -> GvfOutput {
    let e = curve.phi(v.x, v.y);
    let n = curve.grad(v.x, v.y);
    let pd = field(curve, s, ke, v.x, v.y);
    let pd_angle = pd[1].atan2(pd[0]);
    let h = 1.0e-4;
    let ahead = field(curve, s, ke, v.x + v.vx * h, v.y + v.vy * h);
    let behind = field(curve, s, ke, v.x - v.vx * h, v.y - v.vy * h);
    let omega_d = wrap(ahead[1].atan2(ahead[0]) - behind[1].atan2(behind[0])) / (2.0 * h);
    let speed = v.vx.hypot(v.vy);
    let heading_error = (pd_angle - v.vy.atan2(v.vx)).sin();
    let omega = omega_d + kn * heading_error;
    let roll = (-(omega * speed / (GRAVITY * v.pitch.cos())).atan()).clamp(-roll_max, roll_max);
    let n_norm = n[0].hypot(n[1]);
    GvfOutput {
        roll_setpoint_rad: roll as f32,
        error: e as f32,
        omega_rad_s: omega as f32,
        omega_d_rad_s: omega_d as f32,
        heading_error: heading_error as f32,
        n_norm: ((ke * e).abs() * n_norm) as f32,
        t_norm: n_norm as f32,
        ..GvfOutput::default()
    }
}

fn assert_close(actual: f32, expected: f32, what: &str, case: usize) {
    let (a, e) = (f64::from(actual), f64::from(expected));
    let ok = (a - e).abs() <= 1e-6 || (a - e).abs() <= 1e-5 * e.abs();
    assert!(
        ok,
        "case {case}: {what}: actual {actual:.9e} vs expected {expected:.9e}"
    );
}

fn assert_angle_close(actual: f32, expected: f32, what: &str, case: usize) {
    let difference = wrap(f64::from(actual) - f64::from(expected)).abs();
    assert!(
        difference <= 1e-6 || difference <= 1e-5 * f64::from(expected).abs(),
        "case {case}: {what}: actual {actual:.9e} vs expected {expected:.9e}"
    );
}

fn assert_gvf_close(actual: &GvfOutput, expected: &GvfOutput, case: usize) {
    assert_close(
        actual.roll_setpoint_rad,
        expected.roll_setpoint_rad,
        "roll set point",
        case,
    );
    assert_close(actual.error, expected.error, "error", case);
    assert_close(actual.omega_rad_s, expected.omega_rad_s, "omega", case);
    assert_close(
        actual.omega_d_rad_s,
        expected.omega_d_rad_s,
        "omega_d",
        case,
    );
    assert_close(
        actual.heading_error,
        expected.heading_error,
        "heading error",
        case,
    );
    assert_close(actual.n_norm, expected.n_norm, "n_norm", case);
    assert_close(actual.t_norm, expected.t_norm, "t_norm", case);
}

fn random_vehicle(rng: &mut Rng, cx: f32, cy: f32, scale_m: f64) -> Vehicle {
    let distance = rng.uniform(0.1 * scale_m, 2.5 * scale_m);
    let bearing = rng.uniform(-PI, PI);
    let speed = rng.uniform(8.0, 25.0);
    let course = rng.uniform(-PI, PI);
    Vehicle {
        position_east_m: cx + distance * bearing.cos(),
        position_north_m: cy + distance * bearing.sin(),
        velocity_east_mps: speed * course.cos(),
        velocity_north_mps: speed * course.sin(),
        pitch_rad: rng.uniform(-0.3, 0.3),
    }
}

fn ref_vehicle(vehicle: &Vehicle) -> RefVehicle {
    RefVehicle {
        x: f64::from(vehicle.position_east_m),
        y: f64::from(vehicle.position_north_m),
        vx: f64::from(vehicle.velocity_east_mps),
        vy: f64::from(vehicle.velocity_north_mps),
        pitch: f64::from(vehicle.pitch_rad),
    }
}

#[test]
fn formation_tick_matches_the_f64_reference() {
    let mut rng = Rng(0x6766_6463_6663);
    for case in 0..CASES {
        let neighbors = (rng.next_u64() % 5) as usize;
        let radius = rng.uniform(40.0, 200.0);
        let k_max = if neighbors == 0 {
            20.0
        } else {
            0.9 * (f64::from(radius) - 1.0) / (PI * neighbors as f64)
        };
        let config = Config {
            radius_m: radius,
            gain_k: rng.uniform(0.0, k_max),
            gain_ke: rng.uniform(0.2, 3.0),
            gain_kn: rng.uniform(0.2, 3.0),
            direction: if rng.next_u64().is_multiple_of(2) {
                1
            } else {
                -1
            },
            roll_max_rad: rng.uniform(0.3, 1.2),
            timeout_ms: 1500,
            max_neighbors: 8,
            predict_phase: (rng.next_u64() % 2) as u32,
            ..Config::default()
        };
        let mut state = State::new(1, &config).expect("valid config");
        let now_ms = (rng.next_u64() % u64::from(u32::MAX)) as u32;
        let mut table = Vec::new();
        for j in 0..neighbors {
            let id = 2 + j as u8;
            let sigma = rng.uniform(-PI, PI);
            let theta = rng.uniform(-PI, PI);
            let age = (rng.next_u64() % 2000) as u32;
            state.register_neighbor(id, sigma).expect("room");
            state
                .receive_phase(id, theta, now_ms.wrapping_sub(age))
                .expect("known");
            table.push((sigma, theta, age));
        }
        let (cx, cy) = (rng.uniform(-200.0, 200.0), rng.uniform(-200.0, 200.0));
        let vehicle = random_vehicle(&mut rng, cx, cy, f64::from(radius));
        let input = TickInput {
            vehicle,
            center_east_m: cx,
            center_north_m: cy,
            now_ms,
            ..TickInput::default()
        };
        let tick = state.step(&input).expect("finite in-range input");
        assert!(tick.degenerate.is_none(), "case {case}: not degenerate");
        let out = tick.output;

        // Reference: the formation law, then the tracker on the commanded circle.
        let v = ref_vehicle(&vehicle);
        let s = f64::from(config.direction);
        let theta_i = (v.y - f64::from(cy)).atan2(v.x - f64::from(cx));
        let speed = v.vx.hypot(v.vy);
        let rate_per_ms = if config.predict_phase == 1 {
            -s * speed / f64::from(radius) / 1000.0
        } else {
            0.0
        };
        let mut error_sum = 0.0;
        for (slot, &(sigma, theta_j, age)) in table.iter().enumerate() {
            if age > config.timeout_ms {
                assert_eq!(
                    out.neighbor_fresh_mask & (1 << slot),
                    0,
                    "case {case}: slot {slot} is stale"
                );
                continue;
            }
            let predicted = f64::from(theta_j) + rate_per_ms * f64::from(age);
            let e = wrap(wrap(theta_i - predicted) - s * f64::from(sigma));
            assert_angle_close(
                out.neighbor_error_rad[slot],
                e as f32,
                "neighbour error",
                case,
            );
            assert_ne!(
                out.neighbor_fresh_mask & (1 << slot),
                0,
                "case {case}: slot {slot} is fresh"
            );
            error_sum += e;
        }
        let u = -s * f64::from(config.gain_k) * error_sum;
        let radius_command = f64::from(radius) + u;
        assert_angle_close(out.theta_rad, theta_i as f32, "theta", case);
        assert_close(out.formation_u_m, u as f32, "u", case);
        assert_close(
            out.radius_command_m,
            radius_command as f32,
            "radius command",
            case,
        );
        let circle = RefEllipse {
            cx: f64::from(cx),
            cy: f64::from(cy),
            a: radius_command,
            b: radius_command,
            alpha: 0.0,
        };
        let expected = reference_gvf(
            &circle,
            s,
            f64::from(config.gain_ke),
            f64::from(config.gain_kn),
            f64::from(config.roll_max_rad),
            &v,
        );
        assert_gvf_close(&out.gvf, &expected, case);
    }
}

#[test]
fn rotated_ellipse_matches_the_f64_reference() {
    let mut rng = Rng(0x656c_6c69_7073);
    for case in 0..CASES {
        let params = GvfParams {
            gain_ke: rng.uniform(0.2, 3.0),
            gain_kn: rng.uniform(0.2, 3.0),
            direction: if rng.next_u64().is_multiple_of(2) {
                1
            } else {
                -1
            },
            roll_max_rad: rng.uniform(0.3, 1.2),
            ..GvfParams::default()
        };
        let ellipse = EllipseParams {
            center_east_m: rng.uniform(-200.0, 200.0),
            center_north_m: rng.uniform(-200.0, 200.0),
            a_m: rng.uniform(40.0, 200.0),
            b_m: rng.uniform(40.0, 200.0),
            alpha_rad: rng.uniform(-PI, PI),
            ..EllipseParams::default()
        };
        let vehicle = random_vehicle(
            &mut rng,
            ellipse.center_east_m,
            ellipse.center_north_m,
            100.0,
        );
        let tracked = gvf_ellipse(&params, &ellipse, &vehicle).expect("finite in-range input");
        assert!(tracked.degenerate.is_none(), "case {case}: not degenerate");
        let curve = RefEllipse {
            cx: f64::from(ellipse.center_east_m),
            cy: f64::from(ellipse.center_north_m),
            a: f64::from(ellipse.a_m),
            b: f64::from(ellipse.b_m),
            alpha: f64::from(ellipse.alpha_rad),
        };
        let expected = reference_gvf(
            &curve,
            f64::from(params.direction),
            f64::from(params.gain_ke),
            f64::from(params.gain_kn),
            f64::from(params.roll_max_rad),
            &ref_vehicle(&vehicle),
        );
        assert_gvf_close(&tracked.output, &expected, case);
    }
}
