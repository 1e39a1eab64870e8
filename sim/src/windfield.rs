//! The wind the aircraft meet (`[wind]` of the scenario), uniform in space: a steady wind that may
//! turn slowly (`turn_deg_per_min`), plus gusts, a first-order Gauss-Markov process per axis
//! (`gust_std_mps`, `gust_time_constant_s`) from its own seeded stream, so the gusts are the same
//! for a seed whatever else the scenario changes.

use serde::Deserialize;

use crate::rng::Rng;

/// `[wind]`: the wind every aircraft meets (uniform in space), meteorological convention: a steady
/// wind that may turn slowly, plus gusts.
#[derive(Clone, Debug, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WindSpec {
    /// Steady wind speed `[m/s]`.
    pub speed_mps: f64,
    /// Where it blows from at `t = 0`, clockwise from north (180 = from the south) `[deg]`.
    pub from_deg: f64,
    /// The steady wind turns at this rate, clockwise seen from above (the direction it comes from
    /// grows) `[deg/min]`.
    pub turn_deg_per_min: f64,
    /// Gusts: standard deviation of each axis (east, north) of a first-order Gauss-Markov process
    /// added to the steady wind; 0 for none `[m/s]`.
    pub gust_std_mps: f64,
    /// Correlation time of the gusts `[s]`.
    pub gust_time_constant_s: f64,
}

impl Default for WindSpec {
    fn default() -> Self {
        WindSpec {
            speed_mps: 0.0,
            from_deg: 0.0,
            turn_deg_per_min: 0.0,
            gust_std_mps: 0.0,
            gust_time_constant_s: 10.0,
        }
    }
}

/// The wind over a run, advanced one navigation tick at a time.
#[derive(Clone, Debug)]
pub struct WindField {
    speed_mps: f64,
    from_rad: f64,
    turn_rad_per_s: f64,
    gust_std_mps: f64,
    /// `exp(-dt / tau)`.
    gust_a: f64,
    /// `sqrt(1 - a^2)`: keeps the process's variance at `gust_std^2`.
    gust_b: f64,
    gust_mps: [f64; 2],
    rng: Rng,
}

impl WindField {
    /// The wind of `spec` for a run seeded `seed`, sampled every `dt_s`.
    pub fn new(spec: &WindSpec, seed: u64, dt_s: f64) -> Self {
        let mut rng = Rng::new(seed, 4);
        let gust_std_mps = spec.gust_std_mps;
        let gust_a = (-dt_s / spec.gust_time_constant_s).exp();
        // Started from the stationary distribution: no transient at t = 0.
        let gust_mps = if gust_std_mps > 0.0 {
            [gust_std_mps * rng.normal(), gust_std_mps * rng.normal()]
        } else {
            [0.0; 2]
        };
        WindField {
            speed_mps: spec.speed_mps,
            from_rad: spec.from_deg.to_radians(),
            turn_rad_per_s: spec.turn_deg_per_min.to_radians() / 60.0,
            gust_std_mps,
            gust_a,
            gust_b: (1.0 - gust_a * gust_a).sqrt(),
            gust_mps,
            rng,
        }
    }

    /// The steady part at `t_s`, towards east and north `[m/s]`.
    pub fn steady_mps(&self, t_s: f64) -> [f64; 2] {
        let from = self.from_rad + self.turn_rad_per_s * t_s;
        // Blowing from `from`: towards `from + 180 deg`.
        [-self.speed_mps * from.sin(), -self.speed_mps * from.cos()]
    }

    /// The wind at `t_s` (steady plus the current gust), towards east and north `[m/s]`.
    pub fn at(&self, t_s: f64) -> [f64; 2] {
        let [e, n] = self.steady_mps(t_s);
        [e + self.gust_mps[0], n + self.gust_mps[1]]
    }

    /// Moves the gusts on by one tick.
    pub fn advance(&mut self) {
        if self.gust_std_mps > 0.0 {
            for g in &mut self.gust_mps {
                *g = self.gust_a * *g + self.gust_b * self.gust_std_mps * self.rng.normal();
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(speed: f64, from: f64, turn: f64, gust: f64, tau: f64) -> WindSpec {
        WindSpec {
            speed_mps: speed,
            from_deg: from,
            turn_deg_per_min: turn,
            gust_std_mps: gust,
            gust_time_constant_s: tau,
        }
    }

    #[test]
    fn a_steady_wind_blows_away_from_where_it_comes_from_and_turns() {
        // From the south: towards the north.
        let w = WindField::new(&spec(5.0, 180.0, 0.0, 0.0, 10.0), 1, 0.05);
        let [e, n] = w.at(123.0);
        assert!(e.abs() < 1e-9 && (n - 5.0).abs() < 1e-9, "{e} {n}");
        // 90 degrees a minute: from the west after one minute, towards the east.
        let w = WindField::new(&spec(5.0, 180.0, 90.0, 0.0, 10.0), 1, 0.05);
        let [e, n] = w.at(60.0);
        assert!((e - 5.0).abs() < 1e-9 && n.abs() < 1e-9, "{e} {n}");
    }

    #[test]
    fn gusts_have_the_given_spread_and_correlation_and_repeat_per_seed() {
        let (dt, tau, sigma) = (0.05, 5.0, 1.5);
        let run = |seed| {
            let mut w = WindField::new(&spec(0.0, 0.0, 0.0, sigma, tau), seed, dt);
            (0..200_000)
                .map(|_| {
                    w.advance();
                    w.at(0.0)[0]
                })
                .collect::<Vec<_>>()
        };
        let x = run(3);
        assert_eq!(x, run(3));
        assert_ne!(x, run(4));
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let var = x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n;
        assert!(
            (var.sqrt() - sigma).abs() < 0.1 * sigma,
            "std {}",
            var.sqrt()
        );
        // Correlation after one time constant: 1/e.
        let lag = (tau / dt) as usize;
        let cov = (0..x.len() - lag)
            .map(|i| (x[i] - mean) * (x[i + lag] - mean))
            .sum::<f64>()
            / (n - lag as f64);
        let rho = cov / var;
        assert!((rho - (-1.0f64).exp()).abs() < 0.08, "correlation {rho}");
    }
}
