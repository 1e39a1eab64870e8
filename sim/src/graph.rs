//! The formation graph: the incidence matrix `B` (one row per aircraft, one column per edge, `+1` at
//! the edge's tail, `-1` at its head), the desired inter-vehicle angles, and the paper's analysis of
//! it (cycles, eigenvalues of `B^T B`, the linearised convergence rate and the confinement disc).
//!
//! Reads the upstream ground script's JSON (`dcfInitTables.py`):
//! `{"ids": [..], "topology": [[..], ..], "desired_intervehicle_angles": [..]}` with the angles in
//! tenths of a degree (deci-degrees, 900 = 90 degrees), one per edge: the script sends
//! `B[end][edge] * int(angle)` unchanged as the `int16` `desired_sigma` of `DCF_REG_TABLE`, which the
//! aircraft reads in tenths of a degree. The simulator reads the same numbers the same way, so a file
//! means one formation in the simulator and in the air.

use anyhow::{Result, bail};
use nalgebra::{DMatrix, SymmetricEigen};
use serde::{Deserialize, Serialize};

use crate::shape::Track;

/// Largest desired angle accepted, in tenths of a degree (180 degrees; the library wraps the angle
/// into `(-pi, pi]`, so larger values add nothing but confusion) `[ddeg]`.
pub const MAX_ANGLE_DDEG: i16 = 1800;

/// Tenths of a degree to radians, as the aircraft converts `desired_sigma` (in `f64`).
pub fn ddeg_to_rad(ddeg: i16) -> f64 {
    f64::from(ddeg) * (core::f64::consts::PI / 1800.0)
}

/// Tenths of a degree to degrees.
pub fn ddeg_to_deg(ddeg: i16) -> f64 {
    f64::from(ddeg) / 10.0
}

/// Checks one desired angle given as a number of tenths of a degree (JSON numbers may be written
/// `720.0`): a whole number within `+-MAX_ANGLE_DDEG`. `what` names it in the error.
pub fn angle_ddeg(what: &str, value: f64) -> Result<i16> {
    if !value.is_finite() || value.fract() != 0.0 || value.abs() > f64::from(MAX_ANGLE_DDEG) {
        bail!(
            "{what}: expected a whole number of tenths of a degree from -{MAX_ANGLE_DDEG} to {MAX_ANGLE_DDEG} (900 = 90 degrees; the ground script sends int(angle) as the int16 desired_sigma), found {value}"
        );
    }
    Ok(value as i16)
}

/// A formation: aircraft ids, incidence matrix and desired angles.
#[derive(Clone, Debug, PartialEq)]
pub struct Formation {
    /// Aircraft ids, in the row order of `b`.
    pub ids: Vec<u8>,
    /// Incidence matrix, `ids.len()` rows by one column per edge.
    pub b: DMatrix<f64>,
    /// Desired angle of each edge `z_k^*`, as the ground script sends it `[ddeg]` (tenths of a
    /// degree).
    pub angles_ddeg: Vec<i16>,
}

/// One edge: tail and head rows of `B`, and the desired angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    /// Row of the `+1` end.
    pub tail: usize,
    /// Row of the `-1` end.
    pub head: usize,
    /// Desired angle `[ddeg]`.
    pub angle_ddeg: i16,
}

impl Edge {
    /// Desired angle `[deg]`.
    pub fn angle_deg(&self) -> f64 {
        ddeg_to_deg(self.angle_ddeg)
    }

    /// Desired angle `[rad]`.
    pub fn angle_rad(&self) -> f64 {
        ddeg_to_rad(self.angle_ddeg)
    }
}

/// What one aircraft is told by the ground script: register `neighbor_id` with `desired_sigma`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Registration {
    /// Row (aircraft index) that receives the message.
    pub aircraft: usize,
    /// The other end of the edge.
    pub neighbor_id: u8,
    /// `desired_sigma = B[aircraft][edge] * angle`, as sent in `DCF_REG_TABLE` `[ddeg]`.
    pub sigma_ddeg: i16,
    /// The same in radians, as the aircraft reads it `[rad]`.
    pub sigma_rad: f64,
}

/// Eigenvalues of `B^T B` closer than this are taken as one (a repeated eigenvalue).
pub const EIGEN_TOLERANCE: f64 = 1e-6;

/// The smallest radius (semi-axis) the library's tracker flies, `gvf_dcf::level_set::MIN_AXIS_M`:
/// the confinement condition is `inner(r - pi k max|N_i|) >= MIN_FLYABLE_M` (the paper's `> 0`,
/// tightened) `[m]`.
pub const MIN_FLYABLE_M: f64 = gvf_dcf::level_set::MIN_AXIS_M as f64;

/// One eigenspace of `B^T B`: an error mode of the linearised formation dynamics
/// `de/dt = -(k v / (r L)) B^T B e`, which decays at `k v lambda / (r L)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Eigenspace {
    /// The eigenvalue.
    pub lambda: f64,
    /// An orthonormal basis of the eigenspace, each vector one entry per edge.
    pub basis: Vec<Vec<f64>>,
}

impl Eigenspace {
    /// The norm of the projection of the edge errors `e` onto the eigenspace (in the unit of `e`).
    pub fn amplitude(&self, e: &[f64]) -> f64 {
        self.basis
            .iter()
            .map(|v| v.iter().zip(e).map(|(a, b)| a * b).sum::<f64>().powi(2))
            .sum::<f64>()
            .sqrt()
    }
}

/// The paper's analysis of a formation for a given radius, gain and airspeed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Analysis {
    /// Number of aircraft.
    pub aircraft: usize,
    /// Number of edges.
    pub edges: usize,
    /// Number of connected components of the graph.
    pub components: usize,
    /// Number of independent cycles (`edges - aircraft + components`); the paper's lemma needs 0.
    pub cycles: usize,
    /// Edges (0-based) that close a cycle, found in column order.
    pub cycle_edges: Vec<usize>,
    /// Eigenvalues of `B^T B`, ascending.
    pub eigenvalues: Vec<f64>,
    /// Smallest eigenvalue of `B^T B` (0 with a cycle).
    pub lambda_min: f64,
    /// Linearised convergence rate of the slowest error mode, `k v lambda_min / (r L)` with `L`
    /// the nominal member's length per radian of phase (`r` for a circle: `k v lambda_min / r^2`)
    /// `[1/s]`.
    pub predicted_rate_per_s: f64,
    /// `L`: the nominal member's length per radian of phase `[m/rad]`.
    pub metres_per_rad: f64,
    /// Largest eigenvalue of `B^T B` (its fastest error mode).
    pub lambda_max: f64,
    /// Linearised convergence rate of the fastest error mode, `k v lambda_max / (r L)` `[1/s]`.
    pub predicted_fast_rate_per_s: f64,
    /// Number of neighbours of each aircraft `|N_i|`.
    pub neighbor_counts: Vec<usize>,
    /// `max |N_i|`.
    pub max_neighbors: usize,
    /// Radius of the confinement disc `r + pi k max|N_i|` `[m]`.
    pub confinement_radius_m: f64,
    /// Smallest radius command `r - pi k max|N_i|`; the paper needs it positive, the library at least
    /// [`MIN_FLYABLE_M`] `[m]`.
    pub inner_radius_m: f64,
    /// `r - pi k max|N_i| >= MIN_FLYABLE_M` (the library's `confinement_holds`).
    pub confinement_ok: bool,
}

impl Analysis {
    /// `true` when the paper's assumptions hold: no cycle and a positive inner radius.
    pub fn passes(&self) -> bool {
        self.cycles == 0 && self.confinement_ok
    }

    /// A short human report, one line per fact.
    pub fn report(&self, radius_m: f64, gain_k: f64, airspeed_mps: f64) -> String {
        let eig: Vec<String> = self.eigenvalues.iter().map(|l| format!("{l:.4}")).collect();
        let cycle_line = if self.cycles == 0 {
            "none (the paper's lemma applies: B^T B is positive definite)".to_string()
        } else {
            let edges: Vec<String> = self
                .cycle_edges
                .iter()
                .map(|e| (e + 1).to_string())
                .collect();
            format!(
                "{} independent cycle(s), closed by edge(s) {} - B^T B is singular, the lemma does not apply",
                self.cycles,
                edges.join(", ")
            )
        };
        let tau = if self.predicted_rate_per_s > 0.0 {
            format!(" (time constant {:.1} s)", 1.0 / self.predicted_rate_per_s)
        } else {
            String::new()
        };
        // A second, faster mode when B^T B has more than one distinct eigenvalue.
        let fast_line = if self.lambda_max > self.lambda_min + EIGEN_TOLERANCE {
            format!(
                "\npredicted rate of the fastest mode (lambda_max {:.4}) = {:.5} 1/s (time constant {:.1} s)",
                self.lambda_max,
                self.predicted_fast_rate_per_s,
                1.0 / self.predicted_fast_rate_per_s
            )
        } else {
            String::new()
        };
        let circle = (self.metres_per_rad - radius_m).abs() <= 1e-6 * radius_m;
        let (disc_label, inner_label) = if circle {
            ("confinement disc r + pi k N", "r - pi k N")
        } else {
            (
                "confinement disc (the member of size r + pi k N)",
                "smallest distance of the member of size r - pi k N",
            )
        };
        let rate_formula = if circle {
            format!(
                "k v lambda_min / r^2 = {gain_k} * {airspeed_mps} * {:.4} / {radius_m}^2",
                self.lambda_min
            )
        } else {
            format!(
                "k v lambda_min / (r L), L = {:.2} m of perimeter per radian of phase, = {gain_k} * {airspeed_mps} * {:.4} / ({radius_m} * {:.2})",
                self.metres_per_rad, self.lambda_min, self.metres_per_rad
            )
        };
        format!(
            "aircraft {}, edges {}, components {}\n\
             cycles: {cycle_line}\n\
             eigenvalues of B^T B: [{}]\n\
             predicted rate {rate_formula} = {:.5} 1/s{tau}{fast_line}\n\
             neighbours per aircraft: {:?}, max {}\n\
             {disc_label} = {:.1} m; {inner_label} = {:.1} m {}",
            self.aircraft,
            self.edges,
            self.components,
            eig.join(", "),
            self.predicted_rate_per_s,
            self.neighbor_counts,
            self.max_neighbors,
            self.confinement_radius_m,
            self.inner_radius_m,
            if self.confinement_ok {
                format!(">= {MIN_FLYABLE_M} m (the smallest radius the tracker flies): ok")
            } else {
                format!(
                    "< {MIN_FLYABLE_M} m (the smallest radius the tracker flies): FAILS (the radius command could fall below it)"
                )
            },
        )
    }
}

#[derive(Deserialize)]
#[serde(untagged)]
enum Angles {
    One(f64),
    Many(Vec<f64>),
}

impl Angles {
    fn into_vec(self) -> Vec<f64> {
        match self {
            Angles::One(a) => vec![a],
            Angles::Many(v) => v,
        }
    }
}

/// The keys of the formation JSON; any other key is refused by name.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct UpstreamJson {
    ids: Vec<u8>,
    topology: Vec<Vec<f64>>,
    /// What `dcfInitTables.py` sends, in tenths of a degree (one number for two aircraft, as the
    /// script allows).
    desired_intervehicle_angles: Option<Angles>,
    /// Read in degrees by upstream's ground-side formation tools (not by `dcfInitTables.py`);
    /// accepted beside `desired_intervehicle_angles` when the two agree.
    desired_intervehicle_angles_degrees: Option<Angles>,
    /// Used by other upstream tools; taken as the default gain by `check`.
    gain: Option<f64>,
    /// Used by other upstream tools; taken as the default radius by `check`.
    desired_stationary_radius_meters: Option<f64>,
}

/// The keys a formation JSON may hold, for the error message.
pub const JSON_KEYS: &str = "ids, topology, desired_intervehicle_angles (tenths of a degree), desired_intervehicle_angles_degrees, gain, desired_stationary_radius_meters";

/// A formation read from the upstream JSON, with the gain and radius it may carry.
#[derive(Clone, Debug)]
pub struct FormationFile {
    /// The formation.
    pub formation: Formation,
    /// `gain`, when present.
    pub gain: Option<f64>,
    /// `desired_stationary_radius_meters`, when present.
    pub radius_m: Option<f64>,
}

impl Formation {
    /// Builds and checks a formation. `topology` has one row per aircraft and one column per edge;
    /// `angles_ddeg` one desired angle per edge, in tenths of a degree.
    pub fn new(ids: Vec<u8>, topology: &[Vec<f64>], angles_ddeg: Vec<i16>) -> Result<Self> {
        let n = ids.len();
        if n < 2 {
            bail!("`ids`: expected at least 2 aircraft, found {n}");
        }
        for (i, id) in ids.iter().enumerate() {
            if *id == 0 {
                bail!(
                    "`ids`: expected aircraft ids from 1 to 255, found 0 at position {}",
                    i + 1
                );
            }
            if ids[..i].contains(id) {
                bail!("`ids`: aircraft id {id} appears twice");
            }
        }
        if topology.len() != n {
            bail!(
                "`topology`: expected one row per aircraft ({n} rows for ids {ids:?}), found {} rows",
                topology.len()
            );
        }
        let m = topology[0].len();
        if m == 0 {
            bail!("`topology`: expected at least one edge (column), found none");
        }
        for (row, values) in topology.iter().enumerate() {
            if values.len() != m {
                bail!(
                    "`topology`: row {} has {} entries, expected {m} (one per edge, like row 1)",
                    row + 1,
                    values.len()
                );
            }
        }
        if angles_ddeg.len() != m {
            bail!(
                "desired angles: expected one per edge ({m}), found {}",
                angles_ddeg.len()
            );
        }
        if let Some(bad) = angles_ddeg
            .iter()
            .position(|a| a.unsigned_abs() > MAX_ANGLE_DDEG.unsigned_abs())
        {
            bail!(
                "desired angles: edge {} has {} tenths of a degree; expected -{MAX_ANGLE_DDEG} to {MAX_ANGLE_DDEG}",
                bad + 1,
                angles_ddeg[bad]
            );
        }
        let b = DMatrix::from_fn(n, m, |i, k| topology[i][k]);
        for k in 0..m {
            let column: Vec<f64> = (0..n).map(|i| b[(i, k)]).collect();
            if column.iter().any(|v| *v != 0.0 && *v != 1.0 && *v != -1.0) {
                bail!(
                    "`topology`: edge (column) {} holds {column:?}; expected only 0, 1 and -1",
                    k + 1
                );
            }
            let tails = column.iter().filter(|v| **v == 1.0).count();
            let heads = column.iter().filter(|v| **v == -1.0).count();
            if tails != 1 || heads != 1 {
                bail!(
                    "`topology`: edge (column) {} holds {column:?}; expected exactly one +1 (tail) and one -1 (head)",
                    k + 1
                );
            }
        }
        let formation = Formation {
            ids,
            b,
            angles_ddeg,
        };
        let edges = formation.edges();
        for (k, e) in edges.iter().enumerate() {
            let (a, c) = (e.tail.min(e.head), e.tail.max(e.head));
            if edges[..k]
                .iter()
                .any(|f| (f.tail.min(f.head), f.tail.max(f.head)) == (a, c))
            {
                bail!(
                    "`topology`: edge {} joins aircraft {} and {} again (an earlier edge already does)",
                    k + 1,
                    formation.ids[a],
                    formation.ids[c]
                );
            }
        }
        Ok(formation)
    }

    /// Reads the upstream ground script's JSON text. `desired_intervehicle_angles` is in tenths of
    /// a degree, as `dcfInitTables.py` sends it; unknown keys are refused.
    pub fn from_upstream_json(text: &str) -> Result<FormationFile> {
        let raw: UpstreamJson = serde_json::from_str(text).map_err(|e| {
            anyhow::anyhow!(
                "formation JSON: {e}; expected {{\"ids\": [..], \"topology\": [[..], ..], \"desired_intervehicle_angles\": [..]}} (keys: {JSON_KEYS})"
            )
        })?;
        let degrees = raw
            .desired_intervehicle_angles_degrees
            .map(Angles::into_vec);
        let Some(angles) = raw.desired_intervehicle_angles.map(Angles::into_vec) else {
            bail!(
                "formation JSON: expected `desired_intervehicle_angles` (tenths of a degree, what dcfInitTables.py sends to the aircraft){}",
                if degrees.is_some() {
                    "; `desired_intervehicle_angles_degrees` alone is read by upstream's ground-side tools only, the aircraft would get no angles from it"
                } else {
                    ""
                }
            );
        };
        let angles_ddeg = angles
            .iter()
            .enumerate()
            .map(|(k, a)| angle_ddeg(&format!("`desired_intervehicle_angles[{k}]`"), *a))
            .collect::<Result<Vec<i16>>>()?;
        if let Some(deg) = degrees {
            let same = deg.len() == angles_ddeg.len()
                && deg
                    .iter()
                    .zip(&angles_ddeg)
                    .all(|(d, a)| (d * 10.0 - f64::from(*a)).abs() < 1e-6);
            if !same {
                bail!(
                    "formation JSON: `desired_intervehicle_angles_degrees` {deg:?} (degrees) and `desired_intervehicle_angles` {angles_ddeg:?} (tenths of a degree) disagree; expected degrees x 10 = tenths"
                );
            }
        }
        for (key, value) in [
            ("gain", raw.gain),
            (
                "desired_stationary_radius_meters",
                raw.desired_stationary_radius_meters,
            ),
        ] {
            if let Some(v) = value
                && !(v.is_finite() && v >= 0.0)
            {
                bail!("formation JSON: `{key}`: expected a finite number >= 0, found {v}");
            }
        }
        let formation = Formation::new(raw.ids, &raw.topology, angles_ddeg)?;
        Ok(FormationFile {
            formation,
            gain: raw.gain,
            radius_m: raw.desired_stationary_radius_meters,
        })
    }

    /// Writes the upstream JSON for this formation.
    pub fn to_upstream_json(&self) -> String {
        let topology: Vec<Vec<i32>> = (0..self.ids.len())
            .map(|i| (0..self.b.ncols()).map(|k| self.b[(i, k)] as i32).collect())
            .collect();
        serde_json::to_string_pretty(&serde_json::json!({
            "ids": self.ids,
            "topology": topology,
            "desired_intervehicle_angles": self.angles_ddeg,
        }))
        .unwrap_or_default()
    }

    /// A path `1 - 2 - ... - n` (edge `k` from aircraft `k` to `k + 1`), all desired angles
    /// `angle_ddeg` (tenths of a degree).
    pub fn path(ids: &[u8], angle_ddeg: i16) -> Result<Self> {
        let edges: Vec<(usize, usize)> = (1..ids.len()).map(|k| (k - 1, k)).collect();
        Formation::from_edges(ids, &edges, angle_ddeg)
    }

    /// A star with the first aircraft at the centre.
    pub fn star(ids: &[u8], angle_ddeg: i16) -> Result<Self> {
        let edges: Vec<(usize, usize)> = (1..ids.len()).map(|k| (0, k)).collect();
        Formation::from_edges(ids, &edges, angle_ddeg)
    }

    /// A formation from `(tail, head)` row pairs, all with the same desired angle `[ddeg]`.
    pub fn from_edges(ids: &[u8], edges: &[(usize, usize)], angle_ddeg: i16) -> Result<Self> {
        let mut topology = vec![vec![0.0; edges.len()]; ids.len()];
        for (k, &(tail, head)) in edges.iter().enumerate() {
            if tail >= ids.len() || head >= ids.len() {
                bail!("edge {} names an aircraft row out of range", k + 1);
            }
            topology[tail][k] = 1.0;
            topology[head][k] = -1.0;
        }
        Formation::new(ids.to_vec(), &topology, vec![angle_ddeg; edges.len()])
    }

    /// The edges, column by column.
    pub fn edges(&self) -> Vec<Edge> {
        (0..self.b.ncols())
            .map(|k| {
                let col = self.b.column(k);
                let tail = col.iter().position(|v| *v == 1.0).unwrap_or(0);
                let head = col.iter().position(|v| *v == -1.0).unwrap_or(0);
                Edge {
                    tail,
                    head,
                    angle_ddeg: self.angles_ddeg[k],
                }
            })
            .collect()
    }

    /// The ground script's `DCF_REG_TABLE` messages: for each edge, each end registers the other end
    /// with `desired_sigma = B[end][edge] * angle` (tenths of a degree).
    pub fn registrations(&self) -> Vec<Registration> {
        let mut out = Vec::new();
        for (k, edge) in self.edges().iter().enumerate() {
            for (end, other) in [(edge.tail, edge.head), (edge.head, edge.tail)] {
                // B is +-1 here and |angle| <= 1800, so the product fits an i16.
                let sigma_ddeg = if self.b[(end, k)] > 0.0 {
                    edge.angle_ddeg
                } else {
                    -edge.angle_ddeg
                };
                out.push(Registration {
                    aircraft: end,
                    neighbor_id: self.ids[other],
                    sigma_ddeg,
                    sigma_rad: ddeg_to_rad(sigma_ddeg),
                });
            }
        }
        out
    }

    /// `|N_i|` for each aircraft.
    pub fn neighbor_counts(&self) -> Vec<usize> {
        (0..self.ids.len())
            .map(|i| self.b.row(i).iter().filter(|v| **v != 0.0).count())
            .collect()
    }

    /// Row index of aircraft `id`.
    pub fn index_of(&self, id: u8) -> Option<usize> {
        self.ids.iter().position(|x| *x == id)
    }

    /// The paper's analysis on the curves of `track` for nominal size `r` (a circle's radius), gain
    /// `k` and airspeed `v`.
    pub fn analyse(
        &self,
        track: &Track,
        radius_m: f64,
        gain_k: f64,
        airspeed_mps: f64,
    ) -> Analysis {
        let n = self.ids.len();
        let m = self.b.ncols();
        // Union-find for components and the edges that close cycles.
        let mut parent: Vec<usize> = (0..n).collect();
        fn find(parent: &mut [usize], mut i: usize) -> usize {
            while parent[i] != i {
                parent[i] = parent[parent[i]];
                i = parent[i];
            }
            i
        }
        let mut cycle_edges = Vec::new();
        for (k, e) in self.edges().iter().enumerate() {
            let (a, b) = (find(&mut parent, e.tail), find(&mut parent, e.head));
            if a == b {
                cycle_edges.push(k);
            } else {
                parent[a] = b;
            }
        }
        let components = (0..n).filter(|&i| find(&mut parent, i) == i).count();
        let btb = self.b.transpose() * &self.b;
        let mut eigenvalues: Vec<f64> = SymmetricEigen::new(btb)
            .eigenvalues
            .iter()
            .map(|l| if l.abs() < 1e-9 { 0.0 } else { *l })
            .collect();
        eigenvalues.sort_by(f64::total_cmp);
        let lambda_min = eigenvalues.first().copied().unwrap_or(0.0);
        let lambda_max = eigenvalues.last().copied().unwrap_or(0.0);
        let neighbor_counts = self.neighbor_counts();
        let max_neighbors = neighbor_counts.iter().copied().max().unwrap_or(0);
        // The phase rate is v / L(r + u) with L the length per radian of phase; linearised about
        // u = 0 for scaled copies (L(r) proportional to r) the correction changes it by
        // -v u / (r L(r)): the paper's k v lambda / r^2 on a circle.
        let length_m = track.metres_per_rad(radius_m);
        let rate_per_lambda = gain_k * airspeed_mps / (radius_m * length_m);
        Analysis {
            aircraft: n,
            edges: m,
            components,
            cycles: m + components - n,
            cycle_edges,
            eigenvalues,
            lambda_min,
            predicted_rate_per_s: rate_per_lambda * lambda_min,
            metres_per_rad: length_m,
            lambda_max,
            predicted_fast_rate_per_s: rate_per_lambda * lambda_max,
            neighbor_counts,
            max_neighbors,
            confinement_radius_m: track.confinement_radius_m(radius_m, gain_k, max_neighbors),
            inner_radius_m: track.confinement_inner_m(radius_m, gain_k, max_neighbors),
            confinement_ok: track.confinement_holds(radius_m, gain_k, max_neighbors),
        }
    }

    /// The eigenspaces of `B^T B`, by ascending eigenvalue: each eigenvalue (eigenvalues within
    /// [`EIGEN_TOLERANCE`] of each other are one) with an orthonormal basis of its eigenspace, each
    /// vector one entry per edge. The first is the slowest error mode, the last the fastest.
    pub fn eigenspaces(&self) -> Vec<Eigenspace> {
        let eig = SymmetricEigen::new(self.b.transpose() * &self.b);
        let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
        order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
        let mut spaces: Vec<Eigenspace> = Vec::new();
        for i in order {
            let lambda = eig.eigenvalues[i];
            let vector: Vec<f64> = eig.eigenvectors.column(i).iter().copied().collect();
            match spaces.last_mut() {
                Some(last) if (lambda - last.lambda).abs() <= EIGEN_TOLERANCE => {
                    last.basis.push(vector)
                }
                _ => spaces.push(Eigenspace {
                    lambda: if lambda.abs() < 1e-9 { 0.0 } else { lambda },
                    basis: vec![vector],
                }),
            }
        }
        spaces
    }

    /// The slowest error mode: the unit eigenvector of `B^T B` for `lambda_min` (one entry per edge).
    pub fn slowest_mode(&self) -> Vec<f64> {
        let eig = SymmetricEigen::new(self.b.transpose() * &self.b);
        let (idx, _) = eig
            .eigenvalues
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))
            .unwrap_or((0, &0.0));
        eig.eigenvectors.column(idx).iter().copied().collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAPER: &str = r#"{"ids": [1, 2, 3], "topology": [[1, 0], [-1, 1], [0, -1]],
        "desired_intervehicle_angles": [0, 0]}"#;

    #[test]
    fn paper_formation_analysis() {
        let f = Formation::from_upstream_json(PAPER).unwrap().formation;
        let a = f.analyse(&Track::circles([0.0, 0.0]), 80.0, 10.0, 13.0);
        assert_eq!((a.cycles, a.components, a.max_neighbors), (0, 1, 2));
        assert!((a.eigenvalues[0] - 1.0).abs() < 1e-9 && (a.eigenvalues[1] - 3.0).abs() < 1e-9);
        assert!((a.predicted_rate_per_s - 130.0 / 6400.0).abs() < 1e-12);
        assert!((a.lambda_max - 3.0).abs() < 1e-9);
        assert!((a.predicted_fast_rate_per_s - 3.0 * 130.0 / 6400.0).abs() < 1e-12);
        // The disc comes from the library's f32 curve: f32 precision.
        assert!((a.confinement_radius_m - (80.0 + 20.0 * core::f64::consts::PI)).abs() < 1e-4);
        assert!(a.confinement_ok && a.passes());
    }

    #[test]
    fn eigenspaces_split_the_errors_into_modes() {
        // Path 1-2-3: lambda 1 along (1, 1) / sqrt 2 (the two edges off together), 3 along
        // (1, -1) / sqrt 2 (aircraft 2 off against the ends).
        let f = Formation::path(&[1, 2, 3], 0).unwrap();
        let spaces = f.eigenspaces();
        assert_eq!(spaces.len(), 2);
        assert!((spaces[0].lambda - 1.0).abs() < 1e-9 && (spaces[1].lambda - 3.0).abs() < 1e-9);
        assert!((spaces[0].amplitude(&[3.0, 3.0]) - 18f64.sqrt()).abs() < 1e-9);
        assert!(spaces[1].amplitude(&[3.0, 3.0]) < 1e-9);
        assert!((spaces[1].amplitude(&[2.0, -2.0]) - 8f64.sqrt()).abs() < 1e-9);
        // The projections split the norm: |e|^2 = sum of the squared amplitudes.
        let e = [5.0, -1.0];
        let sum: f64 = spaces.iter().map(|s| s.amplitude(&e).powi(2)).sum();
        assert!((sum - 26.0).abs() < 1e-9);
        // A star of 5: B^T B = I + 1 1^T, eigenvalue 1 three-fold and 5 once.
        let star = Formation::star(&[1, 2, 3, 4, 5], 0).unwrap().eigenspaces();
        assert_eq!(star.len(), 2);
        assert_eq!((star[0].basis.len(), star[1].basis.len()), (3, 1));
        assert!((star[0].lambda - 1.0).abs() < 1e-9 && (star[1].lambda - 5.0).abs() < 1e-9);
    }

    #[test]
    fn registrations_follow_the_ground_script() {
        let f = Formation::from_edges(&[4, 5, 6], &[(0, 1), (2, 1)], 300).unwrap();
        let regs = f.registrations();
        assert_eq!(regs.len(), 4);
        assert_eq!((regs[0].aircraft, regs[0].neighbor_id), (0, 5));
        assert_eq!(regs[0].sigma_ddeg, 300);
        assert!((regs[0].sigma_rad - 30f64.to_radians()).abs() < 1e-12);
        assert_eq!((regs[1].aircraft, regs[1].neighbor_id), (1, 4));
        assert_eq!(regs[1].sigma_ddeg, -300);
        assert!((regs[1].sigma_rad + 30f64.to_radians()).abs() < 1e-12);
        assert_eq!((regs[2].aircraft, regs[2].neighbor_id), (2, 5));
    }

    #[test]
    fn a_triangle_has_one_cycle() {
        let f = Formation::from_edges(&[1, 2, 3], &[(0, 1), (1, 2), (2, 0)], 0).unwrap();
        let a = f.analyse(&Track::circles([0.0, 0.0]), 80.0, 5.0, 13.0);
        assert_eq!((a.cycles, a.cycle_edges.clone()), (1, vec![2]));
        assert_eq!(a.lambda_min, 0.0);
        assert!(!a.passes());
    }

    #[test]
    fn bad_topologies_are_explained() {
        let err = Formation::new(vec![1, 2], &[vec![1.0], vec![1.0]], vec![0]).unwrap_err();
        assert!(err.to_string().contains("exactly one +1"), "{err}");
        let err = Formation::new(vec![1, 2, 3], &[vec![1.0], vec![-1.0]], vec![0]).unwrap_err();
        assert!(err.to_string().contains("one row per aircraft"), "{err}");
        let err = Formation::new(vec![1, 2], &[vec![1.0], vec![-1.0]], vec![1801]).unwrap_err();
        assert!(err.to_string().contains("-1800 to 1800"), "{err}");
        let err = Formation::new(vec![1, 1], &[vec![1.0], vec![-1.0]], vec![0]).unwrap_err();
        assert!(err.to_string().contains("twice"), "{err}");
        let err = Formation::new(vec![1, 2], &[vec![1.0], vec![-1.0]], vec![]).unwrap_err();
        assert!(err.to_string().contains("one per edge"), "{err}");
    }

    #[test]
    fn json_round_trip() {
        let f = Formation::star(&[1, 2, 3, 4], 450).unwrap();
        let back = Formation::from_upstream_json(&f.to_upstream_json()).unwrap();
        assert_eq!(back.formation, f);
    }

    #[test]
    fn json_angles_are_tenths_of_a_degree() {
        let f = Formation::from_upstream_json(
            r#"{"ids": [1, 2], "topology": [[1], [-1]], "desired_intervehicle_angles": 900}"#,
        )
        .unwrap()
        .formation;
        assert_eq!(f.angles_ddeg, vec![900]);
        assert!((f.edges()[0].angle_rad() - core::f64::consts::FRAC_PI_2).abs() < 1e-12);
        // Both keys, agreeing (degrees x 10 = tenths), are fine; disagreeing ones are refused.
        let both = r#"{"ids": [1, 2], "topology": [[1], [-1]], "desired_intervehicle_angles": [900],
            "desired_intervehicle_angles_degrees": [90]}"#;
        assert!(Formation::from_upstream_json(both).is_ok());
        let bad = both.replace("[90]", "[900]");
        let err = format!("{:#}", Formation::from_upstream_json(&bad).unwrap_err());
        assert!(err.contains("disagree"), "{err}");
    }

    #[test]
    fn bad_json_is_refused_by_name() {
        let cases: &[(&str, &[&str])] = &[
            (
                r#"{"ids": [1, 2], "topology": [[1], [-1]], "desired_intervehicle_angles": [0], "radius": -80}"#,
                &["unknown field `radius`", "desired_stationary_radius_meters"],
            ),
            (
                r#"{"ids": [1, 2], "topology": [[1], [-1]], "desired_intervehicle_angles": [72.5]}"#,
                &["`desired_intervehicle_angles[0]`", "whole number of tenths"],
            ),
            (
                r#"{"ids": [1, 2], "topology": [[1], [-1]], "desired_intervehicle_angles_degrees": [90]}"#,
                &[
                    "expected `desired_intervehicle_angles`",
                    "ground-side tools only",
                ],
            ),
            (
                r#"{"ids": [1, 2], "topology": [[1], [-1]], "desired_intervehicle_angles": [0], "gain": -3}"#,
                &["`gain`", "found -3"],
            ),
        ];
        for (text, wanted) in cases {
            let err = format!("{:#}", Formation::from_upstream_json(text).unwrap_err());
            for w in *wanted {
                assert!(err.contains(w), "{text}: {err} lacks {w:?}");
            }
        }
    }
}
