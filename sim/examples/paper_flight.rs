//! The paper's formation flight in a few lines of the library's Rust API: three aircraft at 13 m/s,
//! circle r = 80 m, k = 10, path graph 1-2-3 with zero desired angles, navigation at 20 Hz, phases at
//! 2 Hz with 30 % of them lost, random starts up to 160 m from the centre. Prints the inter-vehicle
//! errors every 10 s and a verdict. (`dcf-sim paper` is the full simulator, with plots.) The aircraft
//! are the simulator's model (`dcf_sim::model`, the one the C tests fly too).
//!
//! Run with `cargo run --release -p dcf-sim --example paper_flight`.

use std::f32::consts::PI;

use dcf_sim::model::{Body, Params};
use gvf_dcf::{Config, State, TickInput, Vehicle};

const DT_S: f32 = 0.05; // 20 Hz navigation, and the aircraft model's step
const DURATION_S: f32 = 600.0;
const LOSS: f32 = 0.3;
/// Constant airspeed, no wind, roll following its set point within a step, limited to 0.7 rad.
const MODEL: Params = Params {
    airspeed_mps: 13.0,
    wind_east_mps: 0.0,
    wind_north_mps: 0.0,
    roll_alpha: 1.0,
    roll_max_rad: 0.7,
    dt_s: DT_S as f64,
};

struct Aircraft {
    body: Body,
    roll_setpoint_rad: f64,
    theta: f32,
    state: State,
}

/// A small deterministic generator (xorshift), so every run flies the same starts and losses.
struct Rng(u32);

impl Rng {
    fn unit(&mut self) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 17;
        self.0 ^= self.0 << 5;
        (self.0 >> 8) as f32 / 16_777_216.0
    }
}

fn main() {
    let config = Config::default();
    let mut rng = Rng(2017);
    let mut fleet: Vec<Aircraft> = (1..=3u8)
        .map(|id| {
            let (r, a) = (160.0 * rng.unit().sqrt(), 2.0 * PI * rng.unit());
            let state = State::new(id, &config).expect("the default config is valid");
            let heading_rad = 2.0 * PI * rng.unit();
            Aircraft {
                body: Body::new(
                    f64::from(r * a.cos()),
                    f64::from(r * a.sin()),
                    f64::from(heading_rad),
                ),
                roll_setpoint_rad: 0.0,
                theta: 0.0,
                state,
            }
        })
        .collect();
    // Path 1-2-3 with zero desired angles, as the ground script registers it.
    let edges = [(0usize, 1usize), (1, 2)];
    for &(tail, head) in &edges {
        fleet[tail]
            .state
            .register_neighbor(head as u8 + 1, 0.0)
            .expect("registration");
        fleet[head]
            .state
            .register_neighbor(tail as u8 + 1, 0.0)
            .expect("registration");
    }

    let steps = (DURATION_S / DT_S) as u32;
    let mut settled_since: Option<f32> = None;
    for step in 0..=steps {
        let t = step as f32 * DT_S;
        let now_ms = step * 50;
        for aircraft in &mut fleet {
            let [east_mps, north_mps] = aircraft.body.ground_velocity_mps(&MODEL);
            let input = TickInput {
                vehicle: Vehicle {
                    position_east_m: aircraft.body.east_m as f32,
                    position_north_m: aircraft.body.north_m as f32,
                    velocity_east_mps: east_mps as f32,
                    velocity_north_mps: north_mps as f32,
                    pitch_rad: 0.0,
                },
                now_ms,
                ..TickInput::default()
            };
            if let Ok(tick) = aircraft.state.step(&input) {
                aircraft.roll_setpoint_rad = f64::from(tick.output.gvf.roll_setpoint_rad);
                aircraft.theta = tick.output.theta_rad;
            }
        }
        if now_ms % 500 == 0 {
            for &(a, b) in &edges {
                for (from, to) in [(a, b), (b, a)] {
                    if rng.unit() >= LOSS {
                        let (id, theta) = (from as u8 + 1, fleet[from].theta);
                        fleet[to]
                            .state
                            .receive_phase(id, theta, now_ms)
                            .expect("known neighbour");
                    }
                }
            }
        }
        let errors_deg: Vec<f32> = edges
            .iter()
            .map(|&(a, b)| {
                let phase = |i: usize| fleet[i].body.north_m.atan2(fleet[i].body.east_m) as f32;
                gvf_dcf::math::wrap_pi(phase(a) - phase(b)).to_degrees()
            })
            .collect();
        let within = errors_deg.iter().all(|e| e.abs() <= 10.0);
        settled_since = match (within, settled_since) {
            (true, None) => Some(t),
            (true, since) => since,
            (false, _) => None,
        };
        if step % 200 == 0 {
            println!(
                "t = {t:5.0} s  errors: {:+7.2} {:+7.2} deg",
                errors_deg[0], errors_deg[1]
            );
        }
        for aircraft in &mut fleet {
            aircraft.body.advance(&MODEL, aircraft.roll_setpoint_rad);
        }
    }
    match settled_since {
        Some(t) => println!("verdict: formation within +-10 degrees from t = {t:.1} s to the end"),
        None => {
            println!("verdict: the formation did not settle within +-10 degrees");
            std::process::exit(1);
        }
    }
}
