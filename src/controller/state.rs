//! The formation state: its storage, construction, configuration and shape.

use super::*;
use crate::curve::{EllipseFamily, Shape, confinement_holds_with, confinement_radius_m};
use crate::error::Error;
use crate::formation::{MAX_NEIGHBORS, NeighborTable};
use crate::track::{Flown, TrackStore, bounded};

/// The formation controller's state, owned by the caller (one per aircraft). C holds it as the
/// opaque storage `gvf_dcf_state` (`crate::ffi::StateStorage`): its fields are the library's.
///
/// cbindgen:ignore
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// Set by `gvf_dcf_init`; anything else means uninitialised.
    pub(super) magic: u32,
    /// This aircraft's id.
    pub(super) own_id: u8,
    /// Padding, always zero.
    pub(super) reserved: [u8; 3],
    /// Current configuration (always valid).
    pub(super) config: Config,
    /// Derived from `config`: the rate at which neighbours' phases are predicted per metre per
    /// second of ground speed, `-s / (1000 r)` with prediction on, 0 with it off `[rad/ms / (m/s)]`.
    pub(super) phase_rate_per_mps: f32,
    /// The neighbour table.
    pub(super) table: NeighborTable,
    /// What is flown: the shape and the wind, stored and decoded by [`crate::track`]
    /// (`config.radius_m` is the nominal member's size: the radius, or the ellipse's semi-axis `a`).
    pub(super) track: TrackStore,
    /// The configured link latency: a received phase was measured this long before it arrived
    /// (`gvf_dcf_set_link`) `[ms]`.
    pub(super) link_latency_ms: u32,
    /// The phase gate (0: off; `gvf_dcf_set_link`) `[rad]`.
    pub(super) phase_gate_rad: f32,
}

/// `Ok` when `shape`'s member of `size_m` can be flown with `neighbors` neighbours at gain
/// `gain_k`: it is flyable ([`Error::InvalidConfig`] otherwise) and so is the smallest one the
/// formation can command ([`Error::Confinement`]).
pub(crate) fn check_shape(
    shape: &Shape<'_>,
    size_m: f32,
    gain_k: f32,
    neighbors: usize,
) -> Result<(), Error> {
    check_inner(inner_aspect(shape), size_m, gain_k, neighbors)
}

/// The aspect whose [`EllipseFamily::inner_radius_of`] is `shape`'s inner radius: the ellipses'
/// own, 1 for circles (whose inner radius is the size itself, as the ellipses' of aspect 1).
fn inner_aspect(shape: &Shape<'_>) -> f32 {
    match shape {
        Shape::Circle => 1.0,
        Shape::Ellipse(family) => family.aspect(),
    }
}

/// [`check_shape`] for the shape of inner radius [`EllipseFamily::inner_radius_of`] `aspect`
/// (checked before it is built). Out of line: every setter checks through it.
#[inline(never)]
pub(crate) fn check_inner(
    aspect: f32,
    size_m: f32,
    gain_k: f32,
    neighbors: usize,
) -> Result<(), Error> {
    // The inner radius is the size times this factor (`aspect` below 1, else 1: a product by 1
    // is exact, so this is `inner_radius_of(aspect, size)` bit for bit), taken once: the compiler
    // then tests the aspect once instead of making a copy of the checks for each side of it.
    let scale = EllipseFamily::inner_radius_of(aspect, 1.0);
    let inner_radius_m = |size| scale * size;
    if !confinement_holds_with(inner_radius_m, size_m, 0.0, 0) {
        return Err(Error::InvalidConfig);
    }
    if neighbors > 0 && !confinement_holds_with(inner_radius_m, size_m, gain_k, neighbors) {
        return Err(Error::Confinement);
    }
    Ok(())
}

impl State {
    /// A state for aircraft `own_id` (not 0) with a validated `config` and an empty table, flying
    /// circles.
    pub fn new(own_id: u8, config: &Config) -> Result<Self, Error> {
        State::new_on(Shape::Circle, own_id, config)
    }

    /// [`State::new`] flying the members of `shape` (of nominal size `config.radius_m`), which the
    /// state keeps: the confinement bound, the phase prediction and the tick follow it.
    pub fn new_on(shape: Shape<'_>, own_id: u8, config: &Config) -> Result<Self, Error> {
        let mut state = State {
            magic: 0,
            own_id: 0,
            reserved: [0; 3],
            config: Config::default(),
            phase_rate_per_mps: 0.0,
            table: NeighborTable::default(),
            track: TrackStore::default(),
            link_latency_ms: 0,
            phase_gate_rad: 0.0,
        };
        state.reset_on(shape, own_id, config)?;
        Ok(state)
    }

    /// Makes `self` (whatever it held: C memory starts as anything) the state of [`State::new`], in
    /// place: no state-sized copy (on the flight processor that copy is a `memcpy` call the library
    /// would otherwise link for this alone). On an error `self` is left as it was.
    pub fn reset(&mut self, own_id: u8, config: &Config) -> Result<(), Error> {
        if own_id == 0 {
            return Err(Error::InvalidId);
        }
        config.validate()?;
        self.magic = STATE_MAGIC;
        self.own_id = own_id;
        self.reserved = [0; 3];
        self.config = *config;
        self.phase_rate_per_mps = config.phase_rate_per_mps(&Shape::Circle);
        self.table.clear();
        self.track.clear();
        self.link_latency_ms = 0;
        self.phase_gate_rad = 0.0;
        Ok(())
    }

    /// [`State::reset`] flying the members of `shape`, as [`State::new_on`].
    pub fn reset_on(&mut self, shape: Shape<'_>, own_id: u8, config: &Config) -> Result<(), Error> {
        // Both checked before anything changes: a refused shape leaves `self` as it was.
        if own_id == 0 {
            return Err(Error::InvalidId);
        }
        config.validate()?;
        check_shape(&shape, config.radius_m, config.gain_k, 0)?;
        self.reset(own_id, config)?;
        self.store_shape(shape);
        Ok(())
    }

    /// The family of curves this state flies ([`Error::NotInitialized`] for a state not
    /// initialised, [`Error::ShapeMismatch`] for one whose stored shape no setter writes).
    pub fn shape(&self) -> Result<Shape<'_>, Error> {
        self.check_initialized()?;
        self.track.shape()
    }

    /// The state's shape and wind, decoded ([`crate::track::TrackStore::decode`]), once the state
    /// is checked to be initialised.
    pub fn flown(&self) -> Result<Flown<'_>, Error> {
        self.check_initialized()?;
        self.track.decode()
    }

    /// Stores `shape` (checked) and the phase prediction for it.
    pub(super) fn store_shape(&mut self, shape: Shape<'_>) {
        self.track.store_shape(shape);
        self.phase_rate_per_mps = self.config.phase_rate_per_mps(&shape);
    }

    /// The shape setters' one check, which makes the configuration the one it checks: the
    /// current configuration with nominal size `size_m` (and this version's struct size, whatever
    /// a state overwritten by hand holds: the shape setters are passed no config) validated, then
    /// the shape of inner radius [`EllipseFamily::inner_radius_of`] `aspect` with the registered
    /// neighbours ([`check_inner`]). Refused, it puts the old size and radius back: nothing
    /// changed. Out of line: the circle's and the ellipses' setters share it; the configuration
    /// is checked where it lies, resized in place (a resized copy to check would be built on the
    /// stack, field by field).
    #[inline(never)]
    fn resize_checked(&mut self, size_m: f32, aspect: f32) -> Result<(), Error> {
        let (struct_size, radius_m) = (self.config.struct_size, self.config.radius_m);
        self.config.struct_size = Config::STRUCT_SIZE;
        self.config.radius_m = size_m;
        let checked = match self.config.validate() {
            Ok(()) => check_inner(aspect, size_m, self.config.gain_k, self.table.len()),
            Err(error) => Err(error),
        };
        if checked.is_err() {
            self.config.struct_size = struct_size;
            self.config.radius_m = radius_m;
        }
        checked
    }

    /// Makes the state fly the members of `shape` with nominal size `size_m` (the radius, or the
    /// ellipse's semi-axis `a`), keeping the neighbours and every other setting. Refused, and
    /// nothing changed, if `size_m` is out of the configuration's range or the nominal member not
    /// flyable ([`Error::InvalidConfig`], [`Error::NotFinite`]), or if the registered neighbours
    /// would break the confinement bound on it ([`Error::Confinement`]).
    ///
    /// Inlined, so that a caller with a constant shape (`gvf_dcf_set_circle`) links that shape's
    /// branch only.
    #[inline]
    pub fn set_shape(&mut self, shape: Shape<'_>, size_m: f32) -> Result<(), Error> {
        self.check_initialized()?;
        self.resize_checked(size_m, inner_aspect(&shape))?;
        self.store_shape(shape);
        Ok(())
    }

    /// Makes the state fly the ellipses of semi-axes `a_m` (the nominal size) and `b_m` turned
    /// clockwise by `alpha_rad`, tabulated in place in the state (`gvf_dcf_set_ellipse`: no
    /// family-sized temporary on the flight processor's stack); the neighbours and every other
    /// setting stay. Refused, and nothing changed: [`Error::NotFinite`], [`Error::InvalidConfig`]
    /// (a semi-axis outside `[1, 10000]` m, `b / a` outside [`crate::curve::MIN_ASPECT`],
    /// [`crate::curve::MAX_ASPECT`]), [`Error::Confinement`] (the registered neighbours on it).
    pub fn set_ellipse(&mut self, a_m: f32, b_m: f32, alpha_rad: f32) -> Result<(), Error> {
        self.check_initialized()?;
        check_ellipse_args(a_m, b_m, alpha_rad)?;
        let aspect = b_m / a_m; // a_m >= 1 m: nothing to guard
        if !EllipseFamily::accepts(aspect, alpha_rad) {
            return Err(Error::InvalidConfig);
        }
        let (struct_size, radius_m) = (self.config.struct_size, self.config.radius_m);
        self.resize_checked(a_m, aspect)?;
        // Every check passed: the table is written in place (`fill` refuses, writing nothing,
        // only what `accepts` refused above; the old size and radius are then put back).
        if !self.track.fill_ellipse(aspect, alpha_rad) {
            self.config.struct_size = struct_size;
            self.config.radius_m = radius_m;
            return Err(Error::InvalidConfig);
        }
        self.phase_rate_per_mps = self.config.phase_rate_per_mps(&self.track.shape()?);
        Ok(())
    }

    /// The radius of the confinement disc about the centre for `neighbors` neighbours on this
    /// state's shape and configuration: the largest distance from the centre of the largest member
    /// the formation can command, `outer(r + pi k N)`, times `1 + ratio_max` on circles with a wind
    /// bound ([`State::set_wind_bound`]: the wind tick offsets them across the wind) `[m]`.
    pub fn confinement_radius_m(&self, neighbors: usize) -> Result<f32, Error> {
        let shape = self.shape()?;
        if neighbors > MAX_NEIGHBORS {
            return Err(Error::OutOfRange);
        }
        let c = &self.config;
        // Circles are flown offset across the wind (up to the bound): the disc grows by 1 + bound.
        let bounded = bounded(shape, self.track.checked_wind_ratio_max()?);
        Ok(confinement_radius_m(
            &bounded, c.radius_m, c.gain_k, neighbors,
        ))
    }

    /// `Ok` when the state was made by [`State::new`] or [`State::reset`].
    pub fn check_initialized(&self) -> Result<(), Error> {
        if self.magic == STATE_MAGIC {
            Ok(())
        } else {
            Err(Error::NotInitialized)
        }
    }

    /// This aircraft's id.
    pub fn own_id(&self) -> u8 {
        self.own_id
    }

    /// The current configuration.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The neighbour table.
    pub fn table(&self) -> &NeighborTable {
        &self.table
    }

    /// Replaces the configuration; refused if invalid, if it would break `r - pi k N > 0` for the
    /// registered neighbours, or if it allows fewer neighbours than are registered.
    ///
    /// The bounds are those of the state's shape ([`State::shape`]; `config.radius_m` is the size
    /// of its nominal member).
    pub fn set_config(&mut self, config: &Config) -> Result<(), Error> {
        self.check_initialized()?;
        config.validate()?;
        let count = self.table.len();
        if count > config.max_neighbors as usize {
            return Err(Error::TableFull);
        }
        if config.timeout_ms < self.link_latency_ms {
            return Err(Error::InvalidConfig);
        }
        let shape = self.track.shape()?;
        check_shape(&shape, config.radius_m, config.gain_k, count)?;
        self.phase_rate_per_mps = config.phase_rate_per_mps(&shape);
        if config.direction != self.config.direction {
            self.track.reverse_wind();
        }
        self.config = *config;
        Ok(())
    }
}

/// Writable views of a state, for the tests that overwrite one by hand.
#[cfg(test)]
#[allow(unsafe_code)]
impl State {
    pub(crate) fn config_mut(&mut self) -> &mut Config {
        &mut self.config
    }

    pub(crate) fn track_mut(&mut self) -> &mut TrackStore {
        &mut self.track
    }

    pub(crate) fn magic_mut(&mut self) -> &mut u32 {
        &mut self.magic
    }

    /// The state as words (it is plain data of 4-byte fields and byte arrays, its size a multiple
    /// of 4 and its alignment 4).
    pub(crate) fn words_mut(&mut self) -> &mut [u32] {
        const { assert!(core::mem::size_of::<State>().is_multiple_of(4)) };
        let len = core::mem::size_of::<State>() / 4;
        // SAFETY: the state is `len` words of plain data, aligned for `u32`, borrowed mutably.
        unsafe { core::slice::from_raw_parts_mut((self as *mut State).cast::<u32>(), len) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::test_support::flying_state;

    #[test]
    fn a_refused_shape_leaves_the_state_as_it_was_and_an_accepted_one_resizes_it() {
        let mut state = flying_state();
        // Overwritten by hand with another struct size: the setters check this version's, and
        // a refusal puts the stored one back.
        state.config_mut().struct_size = 3;
        let before = state;
        // One neighbour at k = 10: r - pi k >= 1 m needs r >= 32.5 m.
        for (size_m, expected) in [
            (f32::NAN, Error::NotFinite),
            (0.5, Error::InvalidConfig),
            (20_000.0, Error::InvalidConfig),
            (20.0, Error::Confinement),
        ] {
            assert_eq!(
                state.set_shape(Shape::Circle, size_m),
                Err(expected),
                "circle {size_m}"
            );
            assert_eq!(state, before, "circle {size_m}");
            if (1.0..=10_000.0).contains(&size_m) {
                assert_eq!(
                    state.set_ellipse(size_m, size_m * 0.5, 0.0),
                    Err(expected),
                    "ellipse {size_m}"
                );
                assert_eq!(state, before, "ellipse {size_m}");
            }
        }
        state.set_shape(Shape::Circle, 90.0).expect("fits");
        assert_eq!(state.config().struct_size, Config::STRUCT_SIZE);
        assert_eq!(state.config().radius_m, 90.0);
        state.set_ellipse(160.0, 80.0, 0.5).expect("fits");
        assert_eq!(state.config().radius_m, 160.0);
    }
}
