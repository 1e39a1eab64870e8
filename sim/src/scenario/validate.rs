//! Checking a scenario: every value against what the simulator and the library accept, each
//! refusal naming its key.

use anyhow::{Result, bail};

use super::{Scenario, StartSpec, WindAwareMode};
use crate::graph::MAX_ANGLE_DDEG;
use crate::shape::Track;

/// The ranges every value is checked against, shared by scenario files and the command line.
pub mod limits {
    /// `circle.radius_m`, `check --radius` `[m]`.
    pub const RADIUS_M: (f64, f64) = (1.0, 10_000.0);
    /// `gains.k`, `check --gain` `[m/rad]`.
    pub const GAIN_K: (f64, f64) = (0.0, 1000.0);
    /// `aircraft.airspeed_mps`, `check --airspeed` `[m/s]`.
    pub const AIRSPEED_MPS: (f64, f64) = (1.0, 100.0);
    /// `vehicle.speed_mps` of a rover: from the steering guidance's `MIN_SPEED` `[m/s]`.
    pub const ROVER_SPEED_MPS: (f64, f64) = (crate::rover::MIN_SPEED_MPS, 30.0);
}

/// Checks that `value` is finite and within `low..=high`; `key` names it and `unit` follows the
/// bounds in the error.
pub fn within(key: &str, value: f64, low: f64, high: f64, unit: &str) -> Result<()> {
    if !(value.is_finite() && value >= low && value <= high) {
        bail!("`{key}`: expected a value from {low} to {high} {unit}, found {value}");
    }
    Ok(())
}

impl Scenario {
    /// Checks every value against what the simulator and the library accept.
    pub fn validate(&self) -> Result<()> {
        self.validate_run()?;
        self.validate_circle_and_gains()?;
        self.validate_link()?;
        self.validate_vehicle()?;
        self.validate_wind()?;
        self.validate_wind_aware()?;
        self.validate_gps_and_analysis()?;
        self.validate_faults()
    }

    /// The shape, the run's duration and rates, the aircraft and the starts.
    fn validate_run(&self) -> Result<()> {
        let s = &self.spec;
        let n = self.formation.ids.len();
        if let Some(e) = &s.ellipse {
            let aspect = e.b_m / s.circle.radius_m;
            let (lo, hi) = (gvf_dcf::curve::MIN_ASPECT, gvf_dcf::curve::MAX_ASPECT);
            // The library's own check (EllipseFamily::new), so the file means what the aircraft flies.
            if Track::ellipses(s.circle.center_m, aspect, e.alpha_deg.to_radians()).is_none() {
                bail!(
                    "`ellipse`: b_m / circle.radius_m = {aspect} and alpha_deg = {}: expected an aspect from {lo} to {hi} and a finite angle",
                    e.alpha_deg
                );
            }
        }
        positive("duration_s", s.duration_s, "a positive number of seconds")?;
        if s.duration_s > 100_000.0 {
            bail!(
                "`duration_s`: expected at most 100000 s, found {}",
                s.duration_s
            );
        }
        within("navigation_hz", s.navigation_hz, 1.0, 1000.0, "Hz")?;
        within(
            "record_hz",
            s.record_hz,
            0.1,
            s.navigation_hz,
            "Hz (at most navigation_hz)",
        )?;
        within(
            "aircraft.airspeed_mps",
            s.aircraft.airspeed_mps,
            limits::AIRSPEED_MPS.0,
            limits::AIRSPEED_MPS.1,
            "m/s",
        )?;
        within(
            "aircraft.roll_time_constant_s",
            s.aircraft.roll_time_constant_s,
            0.0,
            10.0,
            "s",
        )?;
        match &s.start {
            StartSpec::Random {
                min_distance_m,
                max_distance_m,
            } => {
                within("start.min_distance_m", *min_distance_m, 0.0, 50_000.0, "m")?;
                within(
                    "start.max_distance_m",
                    *max_distance_m,
                    *min_distance_m,
                    50_000.0,
                    "m (at least start.min_distance_m)",
                )?;
            }
            StartSpec::Positions {
                positions_m,
                headings_deg,
            } => {
                count("start.positions_m", positions_m.len(), n)?;
                count("start.headings_deg", headings_deg.len(), n)?;
                if positions_m
                    .iter()
                    .flatten()
                    .chain(headings_deg)
                    .any(|v| !v.is_finite())
                {
                    bail!("`start`: expected finite positions and headings");
                }
            }
            StartSpec::OnCircle { phases_deg } => {
                count("start.phases_deg", phases_deg.len(), n)?;
                if phases_deg.iter().any(|v| !v.is_finite()) {
                    bail!("`start.phases_deg`: expected finite angles");
                }
            }
        }
        Ok(())
    }

    /// `[circle]` and `[gains]`, with the confinement the gain leaves.
    fn validate_circle_and_gains(&self) -> Result<()> {
        let s = &self.spec;
        within(
            "circle.radius_m",
            s.circle.radius_m,
            limits::RADIUS_M.0,
            limits::RADIUS_M.1,
            "m",
        )?;
        for (i, c) in s.circle.center_m.iter().enumerate() {
            within(
                &format!("circle.center_m[{i}]"),
                *c,
                -50_000.0,
                50_000.0,
                "m",
            )?;
        }
        within(
            "gains.k",
            s.gains.k,
            limits::GAIN_K.0,
            limits::GAIN_K.1,
            "m/rad",
        )?;
        within("gains.ke", s.gains.ke, 0.0, 100.0, "")?;
        within("gains.kn", s.gains.kn, 0.0, 100.0, "1/s")?;
        within("gains.roll_max_rad", s.gains.roll_max_rad, 0.01, 1.5, "rad")?;
        if s.gains.timeout_ms > 600_000 {
            bail!(
                "`gains.timeout_ms`: expected at most 600000 ms, found {}",
                s.gains.timeout_ms
            );
        }
        if s.gains.max_neighbors as usize > gvf_dcf::MAX_NEIGHBORS {
            bail!(
                "`gains.max_neighbors`: expected at most {}, found {}",
                gvf_dcf::MAX_NEIGHBORS,
                s.gains.max_neighbors
            );
        }
        let counts = self.formation.neighbor_counts();
        for (i, c) in counts.iter().enumerate() {
            if *c > s.gains.max_neighbors as usize {
                bail!(
                    "`formation`: aircraft {} has {c} neighbours but `gains.max_neighbors` is {} (the table would refuse them)",
                    self.formation.ids[i],
                    s.gains.max_neighbors
                );
            }
        }
        let n_max = counts.iter().copied().max().unwrap_or(0);
        let track = self.track();
        let inner = track.confinement_inner_m(s.circle.radius_m, s.gains.k, n_max);
        if !track.confinement_holds(s.circle.radius_m, s.gains.k, n_max) {
            bail!(
                "`gains.k`: r - pi k max|N_i| = {} - pi * {} * {n_max} = {inner:.1} m; the paper needs it positive and the library at least 1 m: expected k below {:.3}",
                s.circle.radius_m,
                s.gains.k,
                (s.circle.radius_m - 1.0) / (core::f64::consts::PI * n_max as f64)
            );
        }
        Ok(())
    }

    /// `[link]`.
    fn validate_link(&self) -> Result<()> {
        let s = &self.spec;
        within(
            "link.rate_hz",
            s.link.rate_hz,
            0.0,
            s.navigation_hz,
            "Hz (0 = radio off, at most navigation_hz)",
        )?;
        within("link.loss", s.link.loss, 0.0, 1.0, "(a probability)")?;
        within("link.latency_ms", s.link.latency_ms, 0.0, 60_000.0, "ms")?;
        within("link.jitter_ms", s.link.jitter_ms, 0.0, 60_000.0, "ms")?;
        for (i, [t1, t2]) in s.link.blackouts_s.iter().enumerate() {
            if !(t1.is_finite() && t2.is_finite() && t1 < t2) {
                bail!(
                    "`link.blackouts_s[{i}]`: expected [start, end] with start < end in seconds, found [{t1}, {t2}]"
                );
            }
        }
        Ok(())
    }

    /// `[wind]`.
    fn validate_wind(&self) -> Result<()> {
        let s = &self.spec;
        within(
            "wind.speed_mps",
            s.wind.speed_mps,
            0.0,
            0.9 * s.aircraft.airspeed_mps,
            "m/s (below 90% of the airspeed)",
        )?;
        within("wind.from_deg", s.wind.from_deg, -360.0, 360.0, "deg")?;
        within(
            "wind.turn_deg_per_min",
            s.wind.turn_deg_per_min,
            -360.0,
            360.0,
            "deg/min",
        )?;
        within(
            "wind.gust_std_mps",
            s.wind.gust_std_mps,
            0.0,
            0.3 * s.aircraft.airspeed_mps,
            "m/s (at most 30% of the airspeed)",
        )?;
        within(
            "wind.gust_time_constant_s",
            s.wind.gust_time_constant_s,
            0.1,
            10_000.0,
            "s",
        )?;
        Ok(())
    }

    /// `[gps]` and `[analysis]`.
    fn validate_gps_and_analysis(&self) -> Result<()> {
        let s = &self.spec;
        within("gps.noise_m", s.gps.noise_m, 0.0, 1000.0, "m")?;
        within("gps.correlation_s", s.gps.correlation_s, 0.0, 10_000.0, "s")?;
        within(
            "gps.velocity_noise_mps",
            s.gps.velocity_noise_mps,
            0.0,
            100.0,
            "m/s",
        )?;
        within("analysis.band_deg", s.analysis.band_deg, 0.0, 180.0, "deg")?;
        within(
            "analysis.fit_upper_deg",
            s.analysis.fit_upper_deg,
            0.0,
            1000.0,
            "deg",
        )?;
        within(
            "analysis.fit_lower_deg",
            s.analysis.fit_lower_deg,
            0.0,
            s.analysis.fit_upper_deg,
            "deg (below analysis.fit_upper_deg)",
        )?;
        positive(
            "analysis.on_circle_tolerance_m",
            s.analysis.on_circle_tolerance_m,
            "a positive distance in m",
        )?;
        within(
            "analysis.settle_dwell_s",
            s.analysis.settle_dwell_s,
            0.0,
            s.duration_s,
            "s (at most duration_s)",
        )?;
        Ok(())
    }

    /// `[vehicle]`: the rover's keys in their ranges, none of them with a fixed-wing, and no wind
    /// with a rover.
    fn validate_vehicle(&self) -> Result<()> {
        let s = &self.spec;
        let v = &s.vehicle;
        let Some(rover) = v.rover() else {
            for (key, given) in [
                ("speed_mps", v.speed_mps.is_some()),
                ("max_steering_deg", v.max_steering_deg.is_some()),
                ("wheelbase_m", v.wheelbase_m.is_some()),
                (
                    "steering_time_constant_s",
                    v.steering_time_constant_s.is_some(),
                ),
            ] {
                if given {
                    bail!(
                        "`vehicle.{key}`: a rover key; expected `vehicle.kind = \"rover\"` with it, found \"{}\" (a fixed-wing flies `aircraft.airspeed_mps`)",
                        v.kind.as_str()
                    );
                }
            }
            return Ok(());
        };
        within(
            "vehicle.speed_mps",
            rover.speed_mps,
            limits::ROVER_SPEED_MPS.0,
            limits::ROVER_SPEED_MPS.1,
            "m/s",
        )?;
        within(
            "vehicle.max_steering_deg",
            rover.max_steering_deg,
            1.0,
            60.0,
            "deg",
        )?;
        within("vehicle.wheelbase_m", rover.wheelbase_m, 0.01, 10.0, "m")?;
        within(
            "vehicle.steering_time_constant_s",
            rover.steering_time_constant_s,
            0.0,
            10.0,
            "s",
        )?;
        let w = &s.wind;
        if w.speed_mps != 0.0 || w.gust_std_mps != 0.0 {
            bail!(
                "`wind`: a rover (`vehicle.kind = \"rover\"`) is a ground vehicle: the wind does not carry it, and the simulator does not model its drag; expected no wind (`wind.speed_mps` and `wind.gust_std_mps` 0), found {} m/s with gusts of {} m/s",
                w.speed_mps,
                w.gust_std_mps
            );
        }
        if s.wind_aware.mode != WindAwareMode::Off {
            bail!(
                "`wind_aware.mode`: the wind-aware tick is for aircraft in wind; expected \"off\" with a rover, found \"{}\"",
                s.wind_aware.mode.as_str()
            );
        }
        Ok(())
    }

    fn validate_wind_aware(&self) -> Result<()> {
        let s = &self.spec;
        let w = &s.wind_aware;
        within(
            "gains.phase_gate_deg",
            s.gains.phase_gate_deg,
            0.0,
            180.0,
            "deg (0 = off)",
        )?;
        let latency_max = crate::wind::MAX_LATENCY_MS.min(s.gains.timeout_ms);
        if s.link.compensate_ms > latency_max {
            bail!(
                "`link.compensate_ms`: expected at most {latency_max} ms (the library's {} ms and `gains.timeout_ms`), found {}",
                crate::wind::MAX_LATENCY_MS,
                s.link.compensate_ms
            );
        }
        within(
            "wind_aware.ratio_max",
            w.ratio_max,
            0.0,
            f64::from(crate::wind::MAX_WIND_RATIO),
            "(|w| / v)",
        )?;
        within(
            "wind_aware.airspeed_noise_mps",
            w.airspeed_noise_mps,
            0.0,
            0.3 * s.aircraft.airspeed_mps,
            "m/s (at most 30% of the airspeed)",
        )?;
        within(
            "wind_aware.wind_noise_mps",
            w.wind_noise_mps,
            0.0,
            0.3 * s.aircraft.airspeed_mps,
            "m/s (at most 30% of the airspeed)",
        )?;
        within(
            "wind_aware.estimator_tau_s",
            w.estimator_tau_s,
            f64::from(crate::wind::ESTIMATOR_TAU_S.0),
            f64::from(crate::wind::ESTIMATOR_TAU_S.1),
            "s",
        )?;
        if w.mode != WindAwareMode::Off && s.ellipse.is_some() {
            bail!(
                "`wind_aware.mode`: the wind-aware tick flies circles only; expected \"off\" with `[ellipse]`, found \"{}\"",
                w.mode.as_str()
            );
        }
        Ok(())
    }

    fn validate_faults(&self) -> Result<()> {
        let f = &self.spec.faults;
        let ids = &self.formation.ids;
        let duration = self.spec.duration_s;
        let known = |key: &str, id: u8| -> Result<()> {
            if !ids.contains(&id) {
                bail!("`{key}`: expected one of the aircraft ids {ids:?}, found {id}");
            }
            Ok(())
        };
        for (i, id) in f.silent_ids.iter().enumerate() {
            known(&format!("faults.silent_ids[{i}]"), *id)?;
        }
        within("faults.duplicate", f.duplicate, 0.0, 1.0, "(a probability)")?;
        within(
            "faults.duplicate_delay_ms",
            f.duplicate_delay_ms,
            0.0,
            60_000.0,
            "ms",
        )?;
        if let Some(late) = &f.late {
            within(
                "faults.late.probability",
                late.probability,
                0.0,
                1.0,
                "(a probability)",
            )?;
            within("faults.late.delay_ms", late.delay_ms, 0.0, 600_000.0, "ms")?;
        }
        let edges = self.formation.b.ncols();
        let mut previous_end = f64::NEG_INFINITY;
        for (i, r) in f.reconfigure.iter().enumerate() {
            let key = format!("faults.reconfigure[{i}]");
            within(
                &format!("{key}.t_s"),
                r.t_s,
                0.0,
                duration,
                "s (within duration_s)",
            )?;
            within(&format!("{key}.gap_s"), r.gap_s, 0.0, duration, "s")?;
            if r.t_s < previous_end {
                bail!(
                    "`{key}.t_s`: expected the reconfigurations in time order, each after the previous one's re-registration at {previous_end} s, found {}",
                    r.t_s
                );
            }
            previous_end = r.t_s + r.gap_s;
            if r.desired_angles_deg.is_some() {
                bail!("{}", renamed_angles(&format!("{key}.desired_angles_deg")));
            }
            if let Some(angles) = &r.desired_angles_ddeg {
                if angles.len() != edges {
                    bail!(
                        "`{key}.desired_angles_ddeg`: expected one angle per edge ({edges}), found {}",
                        angles.len()
                    );
                }
                for (k, a) in angles.iter().enumerate() {
                    within(
                        &format!("{key}.desired_angles_ddeg[{k}]"),
                        f64::from(*a),
                        -f64::from(MAX_ANGLE_DDEG),
                        f64::from(MAX_ANGLE_DDEG),
                        "tenths of a degree",
                    )?;
                }
            }
        }
        // A fault on one aircraft for a number of ticks from a time: the checks both kinds share.
        let timed = |key: &str, id: u8, t_s: f64, ticks: u32| -> Result<()> {
            known(&format!("{key}.id"), id)?;
            within(
                &format!("{key}.t_s"),
                t_s,
                0.0,
                duration,
                "s (within duration_s)",
            )?;
            if ticks == 0 {
                bail!("`{key}.ticks`: expected at least 1 navigation tick, found 0");
            }
            Ok(())
        };
        for (i, g) in f.gps_glitches.iter().enumerate() {
            let key = format!("faults.gps_glitches[{i}]");
            timed(&key, g.id, g.t_s, g.ticks)?;
            for (k, o) in g.offset_m.iter().enumerate() {
                within(
                    &format!("{key}.offset_m[{k}]"),
                    *o,
                    -100_000.0,
                    100_000.0,
                    "m",
                )?;
            }
        }
        for (i, g) in f.nan_positions.iter().enumerate() {
            timed(&format!("faults.nan_positions[{i}]"), g.id, g.t_s, g.ticks)?;
        }
        Ok(())
    }
}

/// The `[aircraft]` keys of the fixed-wing model, which a rover would silently ignore: refused in
/// a rover's file (`text` parsed already, so it is valid TOML).
pub(super) fn refuse_fixed_wing_keys(text: &str) -> Result<()> {
    let table: toml::Table = text.parse()?;
    let aircraft = table.get("aircraft").and_then(toml::Value::as_table);
    for (key, rover_key) in [
        ("airspeed_mps", "`vehicle.speed_mps`"),
        ("roll_time_constant_s", "`vehicle.steering_time_constant_s`"),
    ] {
        if aircraft.is_some_and(|a| a.contains_key(key)) {
            bail!(
                "`aircraft.{key}`: a fixed-wing key; a rover (`vehicle.kind = \"rover\"`) does not fly it: use {rover_key}"
            );
        }
    }
    Ok(())
}

fn positive(key: &str, value: f64, expected: &str) -> Result<()> {
    if !(value.is_finite() && value > 0.0) {
        bail!("`{key}`: expected {expected}, found {value}");
    }
    Ok(())
}

/// The error for the old degree keys of desired angles.
pub(super) fn renamed_angles(key: &str) -> String {
    format!(
        "`{key}`: desired angles are given in tenths of a degree (900 = 90 degrees), as the ground script sends them to the aircraft: write `{}` with every angle times 10",
        key.replace("desired_angles_deg", "desired_angles_ddeg")
    )
}

fn count(key: &str, found: usize, expected: usize) -> Result<()> {
    if found != expected {
        bail!("`{key}`: expected one entry per aircraft ({expected}), found {found}");
    }
    Ok(())
}
