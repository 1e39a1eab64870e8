//! The rover model: Paparazzi's NPS steering rover (`sw/simulator/nps/nps_fdm_rover.c`) under its
//! steering guidance (`sw/airborne/firmwares/rover/guidance/rover_guidance_steering.c`).
//!
//! A kinematic bicycle at constant ground speed `v`: its heading `psi` (clockwise from north, as the
//! aircraft's) is its course, and it turns at `v tan(delta) / L`, clockwise positive, where `delta`
//! is the steering angle (within `+-MAX_DELTA`) and `L` the drive-shaft distance. The guidance turns
//! the vector field's turn rate `omega` (counter-clockwise positive, the library's
//! `gvf.omega_rad_s`) into `delta = -atan(omega L / v)`, `v` the measured ground speed bounded
//! below by `MIN_SPEED`, and bounds it to `+-MAX_DELTA` (`BoundDelta`). An unbounded command then
//! turns the rover at exactly `omega`, counter-clockwise for a positive `omega`, as the fixed-wing's
//! roll `-atan(omega v / g)` does. (Paparazzi's servo command is `-delta / MAX_DELTA` and NPS reads
//! its steering as `command * MAX_DELTA` in ENU, where a positive angle turns counter-clockwise:
//! the two signs cancel to the same law.)
//!
//! NPS integrates the rover at 1 kHz with a speed loop (throttle, rolling friction) holding the
//! commanded speed; here the speed is constant and each step is the exact arc of the step's turn
//! rate. The wheels may follow the command with a first-order lag (none by default, as NPS). There
//! is no roll and no wind: a ground vehicle.

use crate::model::roll_alpha;

/// The steering guidance's `MIN_SPEED`: the measured speed is bounded below by it before dividing
/// by it `[m/s]`.
pub const MIN_SPEED_MPS: f64 = 0.2;

/// What every rover of a run shares.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoverParams {
    /// Constant ground speed `[m/s]`.
    pub speed_mps: f64,
    /// Drive-shaft distance `L` `[m]`.
    pub wheelbase_m: f64,
    /// Steering limit `MAX_DELTA` `[rad]`.
    pub max_steering_rad: f64,
    /// Share of the steering error the wheels close per step (1: no lag).
    pub steering_alpha: f64,
    /// Integration step `[s]`.
    pub dt_s: f64,
}

impl RoverParams {
    /// The parameters for a rover at `speed_mps` with limit `max_steering_deg`, wheelbase
    /// `wheelbase_m`, steering lag `steering_tau_s` (0: none), stepped every `dt_s`.
    pub fn new(
        speed_mps: f64,
        max_steering_deg: f64,
        wheelbase_m: f64,
        steering_tau_s: f64,
        dt_s: f64,
    ) -> Self {
        RoverParams {
            speed_mps,
            wheelbase_m,
            max_steering_rad: max_steering_deg.to_radians(),
            steering_alpha: roll_alpha(steering_tau_s, dt_s),
            dt_s,
        }
    }

    /// The fastest turn, `v tan(MAX_DELTA) / L` `[rad/s]`.
    pub fn max_turn_rate_rad_s(&self) -> f64 {
        self.speed_mps * self.max_steering_rad.tan() / self.wheelbase_m
    }
}

/// The steering guidance's command for turn rate `omega_rad_s` (counter-clockwise positive) at the
/// measured ground speed `speed_mps`, before it is bounded: `-atan(omega L / max(v, MIN_SPEED))`,
/// 0 for `omega = 0` (`rover_guidance_steering_heading_ctrl`) `[rad]`.
pub fn steering_demand_rad(omega_rad_s: f64, speed_mps: f64, wheelbase_m: f64) -> f64 {
    if omega_rad_s == 0.0 {
        return 0.0;
    }
    let speed = if speed_mps >= MIN_SPEED_MPS {
        speed_mps
    } else {
        MIN_SPEED_MPS
    };
    -(omega_rad_s * wheelbase_m / speed).atan()
}

/// `BoundDelta`: the command within `+-max_rad` `[rad]`.
pub fn bound_steering(demand_rad: f64, max_rad: f64) -> f64 {
    demand_rad.clamp(-max_rad, max_rad)
}

/// A rover's true state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rover {
    /// Position east `[m]`.
    pub east_m: f64,
    /// Position north `[m]`.
    pub north_m: f64,
    /// Heading (the course), clockwise from north, in `(-pi, pi]` `[rad]`.
    heading_rad: f64,
    /// Steering angle of the wheels, positive turning clockwise `[rad]`.
    pub steering_rad: f64,
}

impl Rover {
    /// A rover at `(east_m, north_m)` heading `heading_rad` (clockwise from north), wheels straight.
    pub fn new(east_m: f64, north_m: f64, heading_rad: f64) -> Self {
        Rover {
            east_m,
            north_m,
            heading_rad: crate::angle::wrap_pi(heading_rad),
            steering_rad: 0.0,
        }
    }

    /// Heading, clockwise from north `[rad]`.
    pub fn heading_rad(&self) -> f64 {
        self.heading_rad
    }

    /// The ground velocity east and north: the speed along the heading `[m/s]`.
    pub fn ground_velocity_mps(&self, p: &RoverParams) -> [f64; 2] {
        let (sin, cos) = self.heading_rad.sin_cos();
        [p.speed_mps * sin, p.speed_mps * cos]
    }

    /// The turn rate of the present steering angle, clockwise positive: `v tan(delta) / L`
    /// `[rad/s]`.
    pub fn turn_rate_rad_s(&self, p: &RoverParams) -> f64 {
        p.speed_mps * self.steering_rad.tan() / p.wheelbase_m
    }

    /// One step of `p.dt_s` with the (bounded) steering command `command_rad`: the wheels move
    /// towards it (at once without lag), stay within `+-MAX_DELTA`, and the rover drives the arc of
    /// their turn rate.
    pub fn advance(&mut self, p: &RoverParams, command_rad: f64) {
        self.steering_rad += (command_rad - self.steering_rad) * p.steering_alpha;
        self.steering_rad = bound_steering(self.steering_rad, p.max_steering_rad);
        let turn = self.turn_rate_rad_s(p) * p.dt_s;
        let distance = p.speed_mps * p.dt_s;
        // The chord of the arc: along the mid-step heading, of length distance * sinc(turn / 2).
        let half = 0.5 * turn;
        let chord = if half.abs() > 1e-9 {
            distance * half.sin() / half
        } else {
            distance * (1.0 - half * half / 6.0)
        };
        let (sin, cos) = (self.heading_rad + half).sin_cos();
        self.east_m += chord * sin;
        self.north_m += chord * cos;
        self.heading_rad = crate::angle::wrap_pi(self.heading_rad + turn);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params(tau_s: f64) -> RoverParams {
        RoverParams::new(1.5, 15.0, 0.25, tau_s, 0.05)
    }

    #[test]
    fn given_a_positive_omega_when_steering_then_the_rover_turns_counter_clockwise_at_omega() {
        let p = params(0.0);
        let omega = 0.4;
        let demand = steering_demand_rad(omega, p.speed_mps, p.wheelbase_m);
        assert!(demand < 0.0, "counter-clockwise: a negative (left) angle");
        let mut rover = Rover::new(0.0, 0.0, 0.0);
        rover.advance(&p, bound_steering(demand, p.max_steering_rad));
        assert!((rover.turn_rate_rad_s(&p) + omega).abs() < 1e-12);
        // Heading north, turning left: the rover moves to the west of north.
        assert!(rover.east_m < 0.0 && rover.north_m > 0.0);
        assert!((rover.heading_rad() + omega * p.dt_s).abs() < 1e-12);
    }

    #[test]
    fn given_a_steady_angle_when_driving_then_the_rover_drives_a_circle_of_l_over_tan_delta() {
        let p = params(0.0);
        let delta = 0.1f64;
        let radius = p.wheelbase_m / delta.tan();
        // Heading north at (radius, 0), turning clockwise about the point (2 radius, 0).
        let mut rover = Rover::new(radius, 0.0, 0.0);
        let centre = [2.0 * radius, 0.0];
        for _ in 0..2000 {
            rover.advance(&p, delta);
            let d = (rover.east_m - centre[0]).hypot(rover.north_m - centre[1]);
            assert!((d - radius).abs() < 1e-9, "{d} vs {radius}");
        }
    }

    #[test]
    fn given_a_large_command_when_steering_then_the_limit_and_the_lag_hold() {
        let p = params(0.0);
        let mut rover = Rover::new(0.0, 0.0, 0.0);
        rover.advance(&p, 1.0);
        assert_eq!(rover.steering_rad, p.max_steering_rad);
        assert!((rover.turn_rate_rad_s(&p) - p.max_turn_rate_rad_s()).abs() < 1e-12);
        let lagged = params(0.5);
        let mut rover = Rover::new(0.0, 0.0, 0.0);
        rover.advance(&lagged, 0.2);
        let want = 0.2 * (1.0 - (-0.05f64 / 0.5).exp());
        assert!((rover.steering_rad - want).abs() < 1e-12);
        // The guidance bounds the speed it divides by.
        assert_eq!(
            steering_demand_rad(0.1, 0.0, 0.25),
            -(0.1f64 * 0.25 / MIN_SPEED_MPS).atan()
        );
        assert_eq!(steering_demand_rad(0.0, 0.0, 0.25), 0.0);
    }
}
