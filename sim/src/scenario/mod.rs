//! Scenario files (TOML): vehicles (fixed-wing aircraft or rovers), aircraft ids, starts, circle,
//! gains, formation, link, wind, GPS, analysis, faults.
//!
//! Every key is documented in `sim/scenarios/README.md`; unknown keys are refused so that a typo is
//! an error, not a silently ignored setting. The formation is either inline (`topology`,
//! `desired_angles_ddeg`) or the upstream ground-script JSON (`formation.file`, relative to the
//! scenario file). Desired angles are in tenths of a degree everywhere (900 = 90 degrees), as the
//! ground script sends them to the aircraft.

use std::path::Path;

use anyhow::{Context, Result, bail};

use crate::graph::{Analysis, Formation};
use crate::shape::Track;
use crate::windfield::WindField;

mod spec;
mod validate;
pub use crate::windfield::WindSpec;
pub use spec::{
    AircraftSpec, AnalysisSpec, CircleSpec, Direction, EllipseSpec, FaultsSpec, FormationSpec,
    GainsSpec, GlitchSpec, GpsSpec, LateSpec, LinkSpec, NanSpec, ReconfigureSpec, RoverSpec,
    ScenarioFile, StartSpec, VehicleKind, VehicleSpec, WindAwareMode, WindAwareSpec,
};
pub use validate::{limits, within};
use validate::{refuse_fixed_wing_keys, renamed_angles};

/// The built-in scenario of the paper's flight.
pub const PAPER_TOML: &str = include_str!("../../scenarios/paper.toml");

/// A checked scenario, ready to simulate.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// Name (for the output folder).
    pub name: String,
    /// The file as written (with everything checked).
    pub spec: ScenarioFile,
    /// The formation, with rows in `ids` order.
    pub formation: Formation,
}

impl Scenario {
    /// The curves the formation flies, about the circle's centre: circles, or the ellipses of
    /// `[ellipse]` (whose values [`Scenario::validate`] has checked with the same constructor).
    pub fn track(&self) -> Track {
        let center_m = self.spec.circle.center_m;
        match &self.spec.ellipse {
            None => {
                let wind = WindField::new(&self.spec.wind, self.spec.seed, 1.0).steady_mps(0.0);
                Track::circles(center_m)
                    .with_wind_ratio(self.wind_ratio())
                    .with_wind_shift(
                        wind,
                        self.speed_mps(),
                        f64::from(self.spec.circle.direction.sign()),
                    )
            }
            Some(e) => Track::ellipses(
                center_m,
                e.b_m / self.spec.circle.radius_m,
                e.alpha_deg.to_radians(),
            )
            .unwrap_or_else(|| Track::circles(center_m)),
        }
    }

    /// The wind bound the aircraft are configured with (`State::set_wind_bound`): `ratio_max` when
    /// they fly the wind-aware tick, 0 otherwise.
    pub fn wind_ratio(&self) -> f64 {
        if self.spec.wind_aware.mode == WindAwareMode::Off {
            0.0
        } else {
            self.spec.wind_aware.ratio_max
        }
    }

    /// The vehicles' speed `v`: the fixed-wing's airspeed (`aircraft.airspeed_mps`) or the rover's
    /// ground speed (`vehicle.speed_mps`) `[m/s]`.
    pub fn speed_mps(&self) -> f64 {
        match self.spec.vehicle.rover() {
            Some(rover) => rover.speed_mps,
            None => self.spec.aircraft.airspeed_mps,
        }
    }

    /// The formation's analysis on this scenario's track, radius, gain `k` and speed (the incidence
    /// matrix, eigenvalues of `B^T B`, predicted rate, confinement disc).
    pub fn analyse_formation(&self) -> Analysis {
        self.formation.analyse(
            &self.track(),
            self.spec.circle.radius_m,
            self.spec.gains.k,
            self.speed_mps(),
        )
    }

    /// The rover's parameters; `None` for fixed-wing aircraft.
    pub fn rover(&self) -> Option<RoverSpec> {
        self.spec.vehicle.rover()
    }

    /// Aircraft ids, in formation row order.
    pub fn ids(&self) -> &[u8] {
        &self.formation.ids
    }

    /// The built-in scenario of the paper's flight.
    pub fn paper() -> Scenario {
        Scenario::from_toml_str(PAPER_TOML, "paper.toml", None)
            .unwrap_or_else(|e| panic!("the built-in paper scenario is broken: {e:#}"))
    }

    /// Reads a scenario file.
    pub fn load(path: &Path) -> Result<Scenario> {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read scenario file {}", path.display()))?;
        let is_json = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("json"))
            || text.trim_start().starts_with('{');
        if is_json {
            bail!(
                "{}: expected a scenario file (TOML, see sim/scenarios/README.md), found a formation JSON (the ground script's file); name it in a scenario with `[formation] file = \"{}\"`, or analyse it with `dcf-sim check {}`",
                path.display(),
                path.file_name()
                    .map_or_else(String::new, |f| f.to_string_lossy().into_owned()),
                path.display()
            );
        }
        let origin = path.display().to_string();
        let base = path.parent().map(Path::to_path_buf);
        let mut scenario = Scenario::from_toml_str(&text, &origin, base.as_deref())?;
        if let (None, Some(stem)) = (&scenario.spec.name, path.file_stem()) {
            scenario.name = stem.to_string_lossy().into_owned();
        }
        Ok(scenario)
    }

    /// Parses and checks scenario text; `origin` names it in errors, `base` is where a formation
    /// file is looked for.
    pub fn from_toml_str(text: &str, origin: &str, base: Option<&Path>) -> Result<Scenario> {
        let spec: ScenarioFile = toml::from_str(text)
            .map_err(|e| anyhow::anyhow!("{origin}: {}", e.to_string().trim_end()))?;
        if spec.vehicle.kind == VehicleKind::Rover {
            refuse_fixed_wing_keys(text).with_context(|| origin.to_string())?;
        }
        let formation = resolve_formation(&spec, base).with_context(|| origin.to_string())?;
        let name = spec.name.clone().unwrap_or_else(|| "scenario".to_string());
        let scenario = Scenario {
            name,
            spec,
            formation,
        };
        scenario.validate().with_context(|| origin.to_string())?;
        Ok(scenario)
    }
}

fn resolve_formation(spec: &ScenarioFile, base: Option<&Path>) -> Result<Formation> {
    let f = &spec.formation;
    if f.desired_angles_deg.is_some() {
        bail!("{}", renamed_angles("formation.desired_angles_deg"));
    }
    let formation = match (&f.file, &f.topology) {
        (Some(_), Some(_)) => {
            bail!("`formation`: expected either `file` or `topology`, found both")
        }
        (None, None) => bail!(
            "`formation`: expected `file = \"formation.json\"` (the ground script's JSON) or an inline `topology` with `desired_angles_ddeg`"
        ),
        (Some(file), None) => {
            if f.desired_angles_ddeg.is_some() {
                bail!(
                    "`formation.desired_angles_ddeg`: not allowed with `formation.file` (the file holds the angles)"
                );
            }
            let path = match base {
                Some(dir) if file.is_relative() => dir.join(file),
                _ => file.clone(),
            };
            let text = std::fs::read_to_string(&path)
                .with_context(|| format!("`formation.file`: cannot read {}", path.display()))?;
            let from_file = Formation::from_upstream_json(&text)
                .with_context(|| format!("`formation.file` {}", path.display()))?;
            let mut formation = from_file.formation;
            if let Some(ids) = &spec.aircraft.ids {
                let mut a = ids.clone();
                let mut b = formation.ids.clone();
                a.sort_unstable();
                b.sort_unstable();
                if a != b {
                    bail!(
                        "`aircraft.ids` {ids:?} and the formation file's ids {:?}: expected the same aircraft",
                        formation.ids
                    );
                }
                // Put the rows in the scenario's order.
                let order: Vec<usize> = ids
                    .iter()
                    .filter_map(|id| formation.index_of(*id))
                    .collect();
                let b = nalgebra::DMatrix::from_fn(ids.len(), formation.b.ncols(), |i, k| {
                    formation.b[(order[i], k)]
                });
                formation = Formation {
                    ids: ids.clone(),
                    b,
                    angles_ddeg: formation.angles_ddeg,
                };
            }
            formation
        }
        (None, Some(topology)) => {
            let Some(ids) = &spec.aircraft.ids else {
                bail!(
                    "`aircraft.ids`: expected the aircraft ids (needed with an inline `formation.topology`)"
                );
            };
            let Some(angles) = &f.desired_angles_ddeg else {
                bail!(
                    "`formation.desired_angles_ddeg`: expected one desired angle per edge (column of `topology`), in tenths of a degree (900 = 90 degrees)"
                );
            };
            Formation::new(ids.clone(), topology, angles.clone()).map_err(|e| {
                anyhow::anyhow!(
                    "{}",
                    e.to_string()
                        .replace("`topology`", "`formation.topology`")
                        .replace("`ids`", "`aircraft.ids`")
                        .replace("desired angles", "`formation.desired_angles_ddeg`")
                )
            })?
        }
    };
    Ok(formation)
}
