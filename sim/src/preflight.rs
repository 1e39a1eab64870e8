//! The checks a formation passes before it is registered (`dcf-sim check`, and through it the
//! relay `dcf_relay.py` and the ground command `dcf_register.py`): each refusal names the problem
//! and the fix.
//!
//! - **cycles** (unless allowed): around a cycle the law keeps the mean of the wrapped edge errors
//!   fixed, so the desired angles are reached only from starts whose mean is already right;
//! - **disconnected** graphs: aircraft in different components never see each other's phase;
//! - **ids** that are not the aircraft flying (`--aircraft`);
//! - **confinement**: `r - pi k N_i` below the 1 m the tracker flies, for any aircraft;
//! - **separation**: two aircraft at the same altitude (within [`SAME_ALTITUDE_M`]) whose target
//!   positions, once the formation has settled on the nominal curve, are closer than a minimum.

use crate::graph::{Analysis, Formation};
use crate::shape::Track;

/// Two altitudes this close are one altitude for the separation check `[m]`.
pub const SAME_ALTITUDE_M: f64 = 1.0;

/// Default minimum distance between the targets of two fixed-wing aircraft at the same altitude:
/// a small airframe's span (about 1.5 m) plus the GPS error of both (the paper's 3 m each) plus the
/// tracking wobble NPS shows (a few metres) `[m]`.
pub const MIN_DISTANCE_FIXED_WING_M: f64 = 10.0;

/// Default minimum distance between the targets of two rovers (all at one altitude): the example
/// rover is 0.25 m between its axles, about 0.5 m long; 3 m leaves room for both GPS errors (about
/// 1 m each) and the vehicles themselves. The example rover formation (60 degrees on an 8 m
/// circle: 8 m between neighbours) passes it `[m]`.
pub const MIN_DISTANCE_ROVER_M: f64 = 3.0;

/// Why a ring can trap, printed with `--allow-cycles` and in the cycle refusal.
pub const CYCLE_TRAP: &str = "around a cycle the law keeps the mean of the wrapped edge errors fixed (it changes only when an error wraps), so it reaches the desired angles only from starts whose mean is already right; a ring such as 1-2-3-4-1 started from a standby orbit often stays at the \"all together\" equilibrium, every aircraft at the same point (`dcf-sim sweep` on a ring shows how often)";

/// What the checks are told beyond the formation.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Register cycles anyway (`--allow-cycles`).
    pub allow_cycles: bool,
    /// The aircraft that fly (`--aircraft`), if given.
    pub aircraft: Option<Vec<u8>>,
    /// The altitude of each aircraft (in the order of `aircraft`, else of the formation's ids);
    /// `None`: all at one altitude `[m]`.
    pub altitudes_m: Option<Vec<f64>>,
    /// Closest two targets at the same altitude may be `[m]`.
    pub min_distance_m: f64,
    /// Direction of flight `s` (`+1` clockwise), for the targets on an ellipse.
    pub direction: f64,
    /// Rovers: all on the ground, so no altitude separates them.
    pub rover: bool,
}

/// One refusal: what is wrong, and what to do.
#[derive(Clone, Debug, PartialEq)]
pub struct Refusal {
    /// Short name: `cycle`, `disconnected`, `ids`, `confinement`, `separation`.
    pub kind: &'static str,
    /// The problem, one line.
    pub problem: String,
    /// The fix, one line.
    pub fix: String,
}

/// The outcome of the checks.
#[derive(Clone, Debug, Default)]
pub struct Verdict {
    /// What refuses the formation; empty when it may fly.
    pub refusals: Vec<Refusal>,
    /// Things worth saying that refuse nothing (an allowed cycle, an aircraft outside the formation).
    pub notes: Vec<String>,
}

fn list<T: std::fmt::Display>(items: &[T]) -> String {
    items
        .iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// The largest `x` in `[low, high]` with `ok(x)`, given `ok(low)` and `!ok(high)` (bisection).
fn boundary(mut low: f64, mut high: f64, ok: impl Fn(f64) -> bool) -> f64 {
    for _ in 0..80 {
        let mid = 0.5 * (low + high);
        if ok(mid) {
            low = mid;
        } else {
            high = mid;
        }
    }
    low
}

/// Each aircraft's phase once the formation has reached its desired angles, up to one rotation
/// per connected component (the first aircraft of each at phase 0): along every edge of a spanning
/// tree `theta_tail - theta_head = s angle` `[rad]`.
pub fn target_phases_rad(formation: &Formation, direction: f64) -> Vec<f64> {
    let n = formation.ids.len();
    let edges = formation.edges();
    let mut phase: Vec<Option<f64>> = vec![None; n];
    for root in 0..n {
        if phase[root].is_some() {
            continue;
        }
        phase[root] = Some(0.0);
        let mut stack = vec![root];
        while let Some(i) = stack.pop() {
            let pi = phase[i].unwrap_or(0.0);
            for e in &edges {
                let d = direction * e.angle_rad();
                let (other, value) = if e.tail == i {
                    (e.head, pi - d)
                } else if e.head == i {
                    (e.tail, pi + d)
                } else {
                    continue;
                };
                if phase[other].is_none() {
                    phase[other] = Some(value);
                    stack.push(other);
                }
            }
        }
    }
    phase.into_iter().map(|p| p.unwrap_or(0.0)).collect()
}

/// The closest the targets of rows `i` and `j` come on the nominal member of size `size_m` as the
/// settled formation goes round (on a circle the chord `2 r sin(|dtheta| / 2)` at every phase)
/// `[m]`.
pub fn closest_targets_m(track: &Track, size_m: f64, phase_i: f64, phase_j: f64) -> f64 {
    if track.is_circle() {
        let d = (phase_i - phase_j).rem_euclid(std::f64::consts::TAU);
        return 2.0 * size_m * (0.5 * d).sin().abs();
    }
    (0..720)
        .map(|step| {
            let turn = f64::from(step) * std::f64::consts::TAU / 720.0;
            let a = track.point_m(phase_i + turn, size_m);
            let b = track.point_m(phase_j + turn, size_m);
            (a[0] - b[0]).hypot(a[1] - b[1])
        })
        .fold(f64::INFINITY, f64::min)
}

/// Runs every check of a formation analysed for nominal size `size_m` and gain `gain_k` on `track`.
pub fn check(
    formation: &Formation,
    analysis: &Analysis,
    track: &Track,
    size_m: f64,
    gain_k: f64,
    options: &Options,
) -> Verdict {
    let mut verdict = Verdict::default();
    check_cycles(&mut verdict, formation, analysis, options);
    check_connected(&mut verdict, formation, analysis);
    check_ids(&mut verdict, formation, options);
    check_confinement(&mut verdict, formation, track, size_m, gain_k);
    check_separation(&mut verdict, formation, analysis, track, size_m, options);
    verdict
}

/// (a) Cycles: refused, or noted with `--allow-cycles`.
fn check_cycles(
    verdict: &mut Verdict,
    formation: &Formation,
    analysis: &Analysis,
    options: &Options,
) {
    let ids = &formation.ids;
    let edges = formation.edges();
    let edge_name = |k: usize| format!("{} ({}-{})", k + 1, ids[edges[k].tail], ids[edges[k].head]);
    if analysis.cycles > 0 {
        let closing: Vec<String> = analysis.cycle_edges.iter().map(|&k| edge_name(k)).collect();
        if options.allow_cycles {
            verdict.notes.push(format!(
                "--allow-cycles: {} independent cycle(s) (closed by edge(s) {}) registered anyway; why cycles can trap: {CYCLE_TRAP}",
                analysis.cycles,
                closing.join(", ")
            ));
        } else {
            verdict.refusals.push(Refusal {
                kind: "cycle",
                problem: format!(
                    "the graph has {} independent cycle(s), closed by edge(s) {}: {CYCLE_TRAP}",
                    analysis.cycles,
                    closing.join(", ")
                ),
                fix: format!(
                    "remove edge(s) {} (a column of `topology` each) so that the graph is a tree (a path or a star reaches every desired angle), or pass --allow-cycles to register it anyway",
                    closing.join(", ")
                ),
            });
        }
    }
}

/// (b) A graph in more than one component.
fn check_connected(verdict: &mut Verdict, formation: &Formation, analysis: &Analysis) {
    let ids = &formation.ids;
    let edges = formation.edges();
    if analysis.components > 1 {
        let n = ids.len();
        let mut parent: Vec<usize> = (0..n).collect();
        fn find(parent: &mut [usize], mut i: usize) -> usize {
            while parent[i] != i {
                parent[i] = parent[parent[i]];
                i = parent[i];
            }
            i
        }
        for e in &edges {
            let (a, b) = (find(&mut parent, e.tail), find(&mut parent, e.head));
            parent[a] = b;
        }
        let mut groups: Vec<(usize, Vec<u8>)> = Vec::new();
        for (i, id) in ids.iter().enumerate() {
            let root = find(&mut parent, i);
            match groups.iter_mut().find(|(r, _)| *r == root) {
                Some((_, g)) => g.push(*id),
                None => groups.push((root, vec![*id])),
            }
        }
        let shown: Vec<String> = groups
            .iter()
            .map(|(_, g)| format!("[{}]", list(g)))
            .collect();
        verdict.refusals.push(Refusal {
            kind: "disconnected",
            problem: format!(
                "the graph is not connected: {} components {}; aircraft in different components never see each other's phase, so the angles between them are not controlled",
                groups.len(),
                shown.join(" ")
            ),
            fix: format!(
                "add an edge (a column of `topology` with +1 and -1) joining the components, e.g. between aircraft {} and {}, or register each component as a formation of its own",
                groups[0].1[0], groups[1].1[0]
            ),
        });
    }
}

/// (c) The formation's ids against the aircraft that fly.
fn check_ids(verdict: &mut Verdict, formation: &Formation, options: &Options) {
    let ids = &formation.ids;
    if let Some(aircraft) = &options.aircraft {
        let extra: Vec<u8> = ids
            .iter()
            .copied()
            .filter(|i| !aircraft.contains(i))
            .collect();
        let missing: Vec<u8> = aircraft
            .iter()
            .copied()
            .filter(|a| !ids.contains(a))
            .collect();
        if !extra.is_empty() {
            let missing_text = if missing.is_empty() {
                String::new()
            } else {
                format!("; aircraft missing from the formation: {}", list(&missing))
            };
            verdict.refusals.push(Refusal {
                kind: "ids",
                problem: format!(
                    "the formation's ids {} are not all among the aircraft {} (extra in the formation: {}{missing_text}); a DCF_REG_TABLE for an id that does not fly is lost, and its neighbours wait for its phase",
                    list(ids),
                    list(aircraft),
                    list(&extra)
                ),
                fix: "write the AC_IDs of the aircraft that fly in the file's `ids` (in the row order of `topology`), or name those aircraft with --aircraft".to_string(),
            });
        } else if !missing.is_empty() {
            verdict.notes.push(format!(
                "aircraft {} are not in the formation: they get no neighbours",
                list(&missing)
            ));
        }
    }
}

/// (d) The confinement, aircraft by aircraft.
fn check_confinement(
    verdict: &mut Verdict,
    formation: &Formation,
    track: &Track,
    size_m: f64,
    gain_k: f64,
) {
    let ids = &formation.ids;
    let short: Vec<(u8, usize, f64)> = formation
        .neighbor_counts()
        .iter()
        .enumerate()
        .filter(|&(_, &n)| !track.confinement_holds(size_m, gain_k, n))
        .map(|(i, &n)| (ids[i], n, track.confinement_inner_m(size_m, gain_k, n)))
        .collect();
    if !short.is_empty() {
        let n_max = short.iter().map(|s| s.1).max().unwrap_or(1);
        let sym = track.size_symbol();
        let each: Vec<String> = short
            .iter()
            .map(|(id, n, inner)| format!("aircraft {id} (N = {n}): {inner:.1} m"))
            .collect();
        let k_max = boundary(0.0, gain_k, |k| track.confinement_holds(size_m, k, n_max));
        let size_min = boundary(size_m, 10_000.0, |s| {
            !track.confinement_holds(s, gain_k, n_max)
        });
        verdict.refusals.push(Refusal {
            kind: "confinement",
            problem: format!(
                "{sym} - pi k N < 1 m with {sym} = {size_m} m, k = {gain_k}: {}; the radius command could fall below the 1 m the tracker flies (the aircraft refuses the registration)",
                each.join(", ")
            ),
            fix: format!(
                "lower the gain to k <= {k_max:.3} (--gain, or the file's `gain`), raise the radius to {sym} >= {:.2} m (--radius, or `desired_stationary_radius_meters`), or give those aircraft fewer neighbours",
                size_min + 0.005
            ),
        });
    }
}

/// (e) The separation of the targets of aircraft at the same altitude.
fn check_separation(
    verdict: &mut Verdict,
    formation: &Formation,
    analysis: &Analysis,
    track: &Track,
    size_m: f64,
    options: &Options,
) {
    let ids = &formation.ids;
    let altitude_of = |row: usize| -> Option<f64> {
        match (&options.altitudes_m, &options.aircraft) {
            (None, _) => Some(0.0),
            (Some(alt), Some(aircraft)) => {
                aircraft.iter().position(|a| *a == ids[row]).map(|p| alt[p])
            }
            (Some(alt), None) => alt.get(row).copied(),
        }
    };
    let phases = target_phases_rad(formation, options.direction);
    for i in 0..ids.len() {
        for j in i + 1..ids.len() {
            let (Some(ai), Some(aj)) = (altitude_of(i), altitude_of(j)) else {
                continue;
            };
            if (ai - aj).abs() > SAME_ALTITUDE_M {
                continue;
            }
            // Different components: nothing holds them apart (refused above anyway).
            let distance = if analysis.components > 1
                && component_of(formation, i) != component_of(formation, j)
            {
                0.0
            } else {
                closest_targets_m(track, size_m, phases[i], phases[j])
            };
            if distance >= options.min_distance_m {
                continue;
            }
            let dtheta = (phases[i] - phases[j]).rem_euclid(std::f64::consts::TAU);
            let dtheta_deg = dtheta.min(std::f64::consts::TAU - dtheta).to_degrees();
            let on = if track.is_circle() {
                format!(
                    "on the circle r = {size_m} m ({dtheta_deg:.1} deg apart: chord 2 r sin(|angle| / 2))"
                )
            } else {
                format!("on the ellipse of a = {size_m} m ({dtheta_deg:.1} deg of phase apart)")
            };
            let spread = if track.is_circle() && options.min_distance_m <= 2.0 * size_m {
                format!(
                    "spread them to at least {:.1} deg apart on this circle (or fly a larger one)",
                    (2.0 * (options.min_distance_m / (2.0 * size_m)).asin()).to_degrees()
                )
            } else {
                "spread their desired angles, or fly a larger curve".to_string()
            };
            verdict.refusals.push(Refusal {
                kind: "separation",
                problem: format!(
                    "aircraft {} and {} fly at the same altitude ({ai} m and {aj} m, within {SAME_ALTITUDE_M} m) and their targets {on} come {distance:.1} m apart, closer than the minimum {} m",
                    ids[i], ids[j], options.min_distance_m
                ),
                fix: if options.rover {
                    format!("{spread}, or lower --min-distance-m if the rovers are smaller")
                } else {
                    format!(
                        "fly them more than {SAME_ALTITUDE_M} m apart in altitude and say so with --altitude-separation-m (one altitude per aircraft, e.g. 0,2,5 for the example's 30 / 32 / 35 m), {spread}, or lower --min-distance-m if the vehicles are smaller"
                    )
                },
            });
        }
    }
}

/// The smallest row joined to `row`: its component's name.
fn component_of(formation: &Formation, row: usize) -> usize {
    let edges = formation.edges();
    let mut seen = vec![false; formation.ids.len()];
    let mut stack = vec![row];
    seen[row] = true;
    while let Some(i) = stack.pop() {
        for e in &edges {
            for (a, b) in [(e.tail, e.head), (e.head, e.tail)] {
                if a == i && !seen[b] {
                    seen[b] = true;
                    stack.push(b);
                }
            }
        }
    }
    seen.iter().position(|s| *s).unwrap_or(row)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(f: &Formation, r: f64, k: f64, options: &Options) -> Verdict {
        let track = Track::circles([0.0, 0.0]);
        check(f, &f.analyse(&track, r, k, 13.0), &track, r, k, options)
    }

    fn options() -> Options {
        Options {
            min_distance_m: MIN_DISTANCE_FIXED_WING_M,
            direction: 1.0,
            ..Options::default()
        }
    }

    #[test]
    fn targets_follow_the_desired_angles() {
        let f = Formation::from_edges(&[1, 2, 3], &[(0, 1), (1, 2)], 600).unwrap();
        let p = target_phases_rad(&f, 1.0);
        assert!((p[0] - p[1] - 60f64.to_radians()).abs() < 1e-12);
        let track = Track::circles([0.0, 0.0]);
        assert!((closest_targets_m(&track, 8.0, p[0], p[1]) - 8.0).abs() < 1e-9);
        assert!((closest_targets_m(&track, 8.0, p[0], p[2]) - 8.0 * 3f64.sqrt()).abs() < 1e-9);
        // On an ellipse the distance changes round the lap: the closest is below the circle's.
        let ellipse = Track::ellipses([0.0, 0.0], 0.5, 0.0).unwrap();
        let d = closest_targets_m(&ellipse, 80.0, 0.0, 90f64.to_radians());
        assert!(
            d > 40.0 && d < 2.0 * 80.0 * (45f64.to_radians()).sin(),
            "{d}"
        );
    }

    #[test]
    fn each_problem_is_refused_by_name() {
        let spread = Formation::path(&[1, 2, 3], 900).unwrap();
        assert!(run(&spread, 80.0, 10.0, &options()).refusals.is_empty());
        let ring =
            Formation::from_edges(&[1, 2, 3, 4], &[(0, 1), (1, 2), (2, 3), (3, 0)], 900).unwrap();
        let v = run(&ring, 80.0, 5.0, &options());
        assert_eq!(v.refusals.len(), 1, "{v:?}");
        assert_eq!(v.refusals[0].kind, "cycle");
        assert!(v.refusals[0].fix.contains("4 (4-1)"), "{v:?}");
        let allowed = Options {
            allow_cycles: true,
            ..options()
        };
        let v = run(&ring, 80.0, 5.0, &allowed);
        assert!(
            v.refusals.is_empty() && v.notes[0].contains("all together"),
            "{v:?}"
        );
        let apart = Formation::from_edges(&[1, 2, 3, 4], &[(0, 1), (2, 3)], 900).unwrap();
        let v = run(&apart, 80.0, 10.0, &options());
        let kinds: Vec<_> = v.refusals.iter().map(|r| r.kind).collect();
        // 1 and 3 (other components) can meet: refused as close too.
        assert_eq!(kinds[0], "disconnected", "{v:?}");
        assert!(v.refusals[0].problem.contains("[1, 2] [3, 4]"), "{v:?}");
        assert!(kinds[1..].iter().all(|k| *k == "separation"), "{v:?}");
        let star = Formation::star(&[1, 2, 3, 4], 900).unwrap();
        let v = run(&star, 80.0, 10.0, &options());
        assert_eq!(v.refusals[0].kind, "confinement", "{v:?}");
        assert!(v.refusals[0].fix.contains("k <= 8.38"), "{v:?}");
        assert!(v.refusals[0].fix.contains(">= 95.25 m"), "{v:?}");
    }

    #[test]
    fn ids_must_be_the_aircraft() {
        let f = Formation::path(&[1, 2, 3], 900).unwrap();
        let o = Options {
            aircraft: Some(vec![21, 22, 23]),
            ..options()
        };
        let v = run(&f, 80.0, 10.0, &o);
        assert_eq!(v.refusals[0].kind, "ids");
        assert!(
            v.refusals[0]
                .problem
                .contains("extra in the formation: 1, 2, 3")
        );
        assert!(
            v.refusals[0]
                .problem
                .contains("missing from the formation: 21, 22, 23")
        );
        let o = Options {
            aircraft: Some(vec![1, 2, 3, 4]),
            ..options()
        };
        let v = run(&f, 80.0, 10.0, &o);
        assert!(
            v.refusals.is_empty() && v.notes[0].contains("aircraft 4"),
            "{v:?}"
        );
    }

    #[test]
    fn altitudes_separate_aircraft_on_the_same_target() {
        let f = Formation::path(&[21, 22, 23], 0).unwrap();
        let with = |alt: Vec<f64>| Options {
            aircraft: Some(vec![21, 22, 23]),
            altitudes_m: Some(alt),
            ..options()
        };
        assert!(
            run(&f, 80.0, 10.0, &with(vec![0.0, 2.0, 5.0]))
                .refusals
                .is_empty()
        );
        assert_eq!(run(&f, 80.0, 10.0, &options()).refusals.len(), 3);
        let v = run(&f, 80.0, 10.0, &with(vec![0.0, 0.5, 5.0]));
        assert_eq!(v.refusals.len(), 1, "{v:?}");
        assert!(
            v.refusals[0].problem.starts_with("aircraft 21 and 22"),
            "{v:?}"
        );
        assert!(v.refusals[0].fix.contains("7.2 deg apart"), "{v:?}");
    }
}
