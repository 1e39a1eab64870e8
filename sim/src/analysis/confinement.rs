//! Confinement: each aircraft's radius commands against their bound, and its distance from the
//! centre once it has joined.

use serde::Serialize;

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
