//! Confinement: each aircraft's radius commands against their bound, and its distance from the
//! centre once it has joined.

use serde::Serialize;

use crate::shape::Track;
use crate::sim::Trace;

/// The largest distance from the centre over a stretch, and where it was.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Excursion {
    /// Distance from the centre `[m]`.
    pub distance_m: f64,
    /// When `[s]`.
    pub time_s: f64,
    /// Which aircraft (id).
    pub aircraft: u8,
}

/// Index from which aircraft `a`'s confinement is measured against `disc_m`: its first sample
/// inside the disc, moved on past the inbound leg (while the distance keeps falling); `None` if it
/// never enters. `dist(i)` is its distance at sample `i`.
pub fn confinement_start(len: usize, disc_m: f64, dist: impl Fn(usize) -> f64) -> Option<usize> {
    let mut i = (0..len).find(|&i| dist(i) <= disc_m)?;
    while i + 1 < len && dist(i + 1) < dist(i) {
        i += 1;
    }
    Some(i)
}

/// Index at which an aircraft joins the formation against `disc_m` (its confinement is measured
/// from there on); `None` if it never does. One that starts outside the disc joins where
/// [`confinement_start`] says (its entry, past the inbound leg). One that starts inside it was put
/// there, it did not enter: it joins at its first sample within the tolerance of its commanded
/// curve (`on_curve(i)`) that does not move away from the centre (the next sample no farther out),
/// so that a start near the circle heading out does not count as joined. `dist(i)` is its distance
/// at sample `i`.
pub fn join_index(
    len: usize,
    disc_m: f64,
    dist: impl Fn(usize) -> f64,
    on_curve: impl Fn(usize) -> bool,
) -> Option<usize> {
    if len == 0 {
        return None;
    }
    if dist(0) > disc_m {
        return confinement_start(len, disc_m, dist);
    }
    (0..len).find(|&i| on_curve(i) && (i + 1 == len || dist(i + 1) <= dist(i)))
}

/// Slack on the bound of the radius commands, `r +- pi k N_i`: the library computes them in `f32`
/// and an imported CSV holds them to the centimetre `[m]`.
pub const RADIUS_COMMAND_TOLERANCE_M: f64 = 0.01;

/// The radius (size) commands of one aircraft against the bound `r +- pi k N_i` (`summary.json`'s
/// `radius_commands`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RadiusCommands {
    /// Aircraft id.
    pub aircraft: u8,
    /// `r - pi k N_i`, `r + pi k N_i` `[m]`.
    pub bounds_m: [f64; 2],
    /// The smallest and largest finite command over the whole run; `null` if none `[m]`.
    pub range_m: Option<[f64; 2]>,
    /// How far the farthest command lies beyond the bound (negative: inside, by that much) `[m]`.
    pub excess_m: f64,
    /// Every finite command within the bound, give or take [`RADIUS_COMMAND_TOLERANCE_M`].
    pub held: bool,
}

/// The recorded paths of a run, as the confinement measures them: distances from the centre, and
/// when each aircraft joined.
pub(super) struct Paths<'a> {
    /// The run's time series.
    pub(super) trace: &'a Trace,
    /// The curves flown.
    pub(super) track: &'a Track,
    /// The centre, east and north `[m]`.
    pub(super) center_m: [f64; 2],
    /// Aircraft ids, in formation row order.
    pub(super) ids: &'a [u8],
    /// How near its commanded curve an aircraft counts as on it `[m]`.
    pub(super) on_curve_tolerance_m: f64,
}

impl Paths<'_> {
    /// Distance from the centre of aircraft `a` at sample `i` `[m]`.
    fn dist(&self, i: usize, a: usize) -> f64 {
        let idx = i * self.trace.aircraft + a;
        (self.trace.east[idx] - self.center_m[0]).hypot(self.trace.north[idx] - self.center_m[1])
    }

    /// Whether aircraft `a` is on its commanded curve at sample `i`.
    fn on_curve(&self, i: usize, a: usize) -> bool {
        let idx = i * self.trace.aircraft + a;
        let t = self.trace;
        self.track
            .distance_to_member_m(t.east[idx], t.north[idx], t.radius_command[idx])
            .abs()
            <= self.on_curve_tolerance_m
    }

    fn aircraft(&self) -> std::ops::Range<usize> {
        0..self.trace.aircraft
    }

    /// The first sample with every aircraft inside the disc of radius `disc_m`.
    pub(super) fn all_entered(&self, disc_m: f64) -> Option<usize> {
        (0..self.trace.len()).find(|&i| self.aircraft().all(|a| self.dist(i, a) <= disc_m))
    }

    /// Each aircraft's first sample inside the disc of radius `disc_m`.
    pub(super) fn entered_per_aircraft(&self, disc_m: f64) -> Vec<Option<usize>> {
        self.aircraft()
            .map(|a| (0..self.trace.len()).find(|&i| self.dist(i, a) <= disc_m))
            .collect()
    }

    /// When aircraft `a` joined for the disc of radius `disc_m` ([`join_index`]).
    fn joined(&self, a: usize, disc_m: f64) -> Option<usize> {
        join_index(
            self.trace.len(),
            disc_m,
            |i| self.dist(i, a),
            |i| self.on_curve(i, a),
        )
    }

    /// When each aircraft joined for the disc of radius `disc_m`.
    pub(super) fn joined_per_aircraft(&self, disc_m: f64) -> Vec<Option<usize>> {
        self.aircraft().map(|a| self.joined(a, disc_m)).collect()
    }

    /// Whether each aircraft starts inside the disc of radius `disc_m`.
    pub(super) fn started_inside(&self, disc_m: f64) -> Vec<bool> {
        let len = self.trace.len();
        self.aircraft()
            .map(|a| len > 0 && self.dist(0, a) <= disc_m)
            .collect()
    }

    /// The largest distance over samples `from[a]..` of each aircraft; `None` if one never starts.
    pub(super) fn largest(&self, from: &[Option<usize>]) -> Option<Excursion> {
        let mut best: Option<Excursion> = None;
        for (a, start) in from.iter().enumerate() {
            let start = (*start)?;
            for i in start..self.trace.len() {
                let d = self.dist(i, a);
                if best.is_none_or(|b| d > b.distance_m) {
                    best = Some(Excursion {
                        distance_m: d,
                        time_s: self.trace.t[i],
                        aircraft: self.ids[a],
                    });
                }
            }
        }
        best
    }

    /// The largest distance before joining of the aircraft that started inside (one that never
    /// joined: over the whole run).
    pub(super) fn start_excursion(
        &self,
        started_inside: &[bool],
        joined: &[Option<usize>],
    ) -> Option<Excursion> {
        let len = self.trace.len();
        let mut start_excursion: Option<Excursion> = None;
        for a in self.aircraft().filter(|&a| started_inside[a]) {
            for i in 0..joined[a].unwrap_or(len) {
                let d = self.dist(i, a);
                if start_excursion.is_none_or(|b| d > b.distance_m) {
                    start_excursion = Some(Excursion {
                        distance_m: d,
                        time_s: self.trace.t[i],
                        aircraft: self.ids[a],
                    });
                }
            }
        }
        start_excursion
    }

    /// Each aircraft's radius commands against `r +- pi k N_i` (`neighbor_counts[a]` = `N_i`).
    pub(super) fn radius_commands(
        &self,
        r: f64,
        k: f64,
        neighbor_counts: &[usize],
    ) -> Vec<RadiusCommands> {
        let (n, len) = (self.trace.aircraft, self.trace.len());
        self.aircraft()
            .map(|a| {
                let (lo, hi) = self.track.size_command_bounds_m(r, k, neighbor_counts[a]);
                let range = (0..len)
                    .map(|i| self.trace.radius_command[i * n + a])
                    .filter(|c| c.is_finite())
                    .fold(None, |acc: Option<[f64; 2]>, c| {
                        Some(acc.map_or([c, c], |[l, h]| [l.min(c), h.max(c)]))
                    });
                let excess_m = range.map_or(f64::NEG_INFINITY, |[l, h]| (lo - l).max(h - hi));
                RadiusCommands {
                    aircraft: self.ids[a],
                    bounds_m: [lo, hi],
                    range_m: range,
                    excess_m,
                    held: excess_m <= RADIUS_COMMAND_TOLERANCE_M,
                }
            })
            .collect()
    }

    /// The largest distance from the settle time `settle_time_s`, and not before every aircraft's
    /// confinement measurement (`joined`) started.
    pub(super) fn after_settle(
        &self,
        settle_time_s: Option<f64>,
        joined: &[Option<usize>],
    ) -> Option<Excursion> {
        settle_time_s.and_then(|ts| {
            let i0 = self.trace.t.iter().position(|t| *t >= ts)?;
            let from = joined
                .iter()
                .map(|c| c.map(|c| c.max(i0)))
                .collect::<Vec<_>>();
            self.largest(&from)
        })
    }

    /// Each aircraft's largest distance once it joined for its own disc (`own_disc_m[a]`); NaN
    /// for one that never joined `[m]`.
    pub(super) fn max_distance_per_aircraft(&self, own_disc_m: &[f64]) -> Vec<f64> {
        let len = self.trace.len();
        self.aircraft()
            .map(|a| match self.joined(a, own_disc_m[a]) {
                Some(e) => (e..len).map(|i| self.dist(i, a)).fold(0.0, f64::max),
                None => f64::NAN,
            })
            .collect()
    }
}
