//! What is flown: the family of curves a formation state flies (circles or ellipses) and the wind
//! it accounts for, stored in the state as one value ([`TrackStore`]) and decoded in one place.
//!
//! The state is plain data that C holds, so its shape and its wind are stored as tags (`u32`)
//! beside the data they select. [`TrackStore::shape`] and [`TrackStore::wind_of`] (together
//! [`TrackStore::decode`]) are the only readers of those tags: each matches every tag value it knows
//! and refuses any other (only a state overwritten by hand holds one: a shape tag with
//! [`Error::ShapeMismatch`], no call flying that shape, and a wind tag with [`Error::OutOfRange`],
//! from the calls that read the wind), so a tag nobody decodes is never flown as some default.
//! Every dispatcher asks them: the Rust calls through [`Flown`] and [`Track`], the C ticks through
//! [`StoredShape`] (one type per shape, each naming its own tag) and [`TrackStore::wind_of`].
//!
//! Adding a shape: its family type implementing [`ClosedCurve`] (in `curve/`) and a [`Shape`]
//! variant; the compiler then asks for it in [`Shape::kind`] (its `SHAPE_*` tag), in the forwarding
//! of [`ClosedCurve`] for [`Shape`], in `From<Shape> for Track` (a [`Track`] variant, and its arm in
//! [`Track`]'s forwarding), in [`Flown::in_wind`], in [`bounded`] and in
//! [`TrackStore::store_shape`] (where its data is stored: a [`TrackStore`] field if it has any).
//! Not asked by the compiler: its arm in [`TrackStore::shape`] (without it the stored shape is
//! refused, never flown as another), and for C a [`StoredShape`] impl with its tick entry and
//! setter in `ffi`.

use nalgebra::Vector2;

use crate::controller::{Config, Wind, in_range};
use crate::curve::{
    CircleFamily, ClosedCurve, EllipseFamily, MAX_WIND_RATIO, SHAPE_CIRCLE, SHAPE_ELLIPSE, Shape,
    WindBound, WindCircleFamily,
};
use crate::error::Error;
use crate::gvf::{Degenerate, GvfCommand, GvfGains, Kinematics};
use crate::math::all_finite;
use crate::versioned::Versioned;

/// The wind tag of a state whose wind tick flies the plain circles (no wind, a bound of 0, or an
/// airspeed below 1 m/s).
pub(crate) const WIND_OFF: u32 = 0;
/// The wind tag of a state whose wind tick flies the circles moved across the wind.
pub(crate) const WIND_ON: u32 = 1;

/// Implements [`ClosedCurve`] for an enum of curve families by forwarding every item to the
/// family of the variant: `$ty`, then one `pattern => family` arm per variant (`family` a
/// `&impl ClosedCurve`; an arm may carry attributes, such as the `cfg` of its variant). The trait
/// has no default items, so an item added to it is a compile error here until it is forwarded, and
/// a variant without its arm is one too. `PHASE_ALWAYS_FINITE` is `false`: the tick then tests the
/// phase whatever the variant (the C ticks fly the families themselves).
macro_rules! closed_curve_by_variant {
    ($ty:ty, { $($(#[$meta:meta])* $pat:pat => $curve:expr),+ $(,)? }) => {
        impl ClosedCurve for $ty {
            const PHASE_ALWAYS_FINITE: bool = false;

            fn phase_rad(&self, offset: Vector2<f32>) -> f32 {
                match self { $($(#[$meta])* $pat => ClosedCurve::phase_rad($curve, offset)),+ }
            }

            fn metres_per_rad(&self, size_m: f32) -> f32 {
                match self { $($(#[$meta])* $pat => ClosedCurve::metres_per_rad($curve, size_m)),+ }
            }

            fn prediction_speed_mps(&self, ground_speed_mps: f32) -> f32 {
                match self {
                    $($(#[$meta])* $pat => ClosedCurve::prediction_speed_mps($curve, ground_speed_mps)),+
                }
            }

            fn track(
                &self,
                offset: Vector2<f32>,
                size_m: f32,
                gains: &GvfGains,
                kinematics: &Kinematics,
                speed_mps: f32,
            ) -> Option<Result<GvfCommand, Degenerate>> {
                match self {
                    $($(#[$meta])* $pat => ClosedCurve::track(
                        $curve, offset, size_m, gains, kinematics, speed_mps
                    )),+
                }
            }

            fn outer_radius_m(&self, size_m: f32) -> f32 {
                match self { $($(#[$meta])* $pat => ClosedCurve::outer_radius_m($curve, size_m)),+ }
            }

            fn inner_radius_m(&self, size_m: f32) -> f32 {
                match self { $($(#[$meta])* $pat => ClosedCurve::inner_radius_m($curve, size_m)),+ }
            }

            fn point_m(&self, phase_rad: f32, size_m: f32) -> Vector2<f32> {
                match self { $($(#[$meta])* $pat => ClosedCurve::point_m($curve, phase_rad, size_m)),+ }
            }
        }
    };
}

closed_curve_by_variant!(Shape<'_>, {
    Shape::Circle => &CircleFamily,
    Shape::Ellipse(family) => *family,
});

/// What a tick flies: the state's shape, and for the wind tick on circles the circles moved
/// across the wind.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Track<'a> {
    /// [`CircleFamily`].
    Circle,
    /// An [`EllipseFamily`].
    Ellipse(&'a EllipseFamily),
    /// The circles in a wind ([`WindCircleFamily`]).
    CircleInWind(&'a WindCircleFamily),
}

closed_curve_by_variant!(Track<'_>, {
    Track::Circle => &CircleFamily,
    Track::Ellipse(family) => *family,
    Track::CircleInWind(family) => *family,
});

/// A state's shape and wind, decoded ([`TrackStore::decode`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flown<'a> {
    /// The family of curves the state flies.
    pub shape: Shape<'a>,
    /// The circles in the wind the wind tick accounts for, if it accounts for one.
    pub wind: Option<&'a WindCircleFamily>,
}

impl<'a> From<Shape<'a>> for Track<'a> {
    /// What the plain ticks fly on `shape`, whatever the wind.
    fn from(shape: Shape<'a>) -> Self {
        match shape {
            Shape::Circle => Track::Circle,
            Shape::Ellipse(family) => Track::Ellipse(family),
        }
    }
}

impl<'a> Flown<'a> {
    /// What the plain ticks fly: the shape, whatever the wind.
    pub fn calm(&self) -> Track<'a> {
        Track::from(self.shape)
    }

    /// What the wind tick flies: the circles in the wind, or the plain circles without one;
    /// [`Error::ShapeMismatch`] on ellipses.
    pub fn in_wind(&self) -> Result<Track<'a>, Error> {
        match (self.shape, self.wind) {
            (Shape::Circle, Some(family)) => Ok(Track::CircleInWind(family)),
            (Shape::Circle, None) => Ok(Track::Circle),
            (Shape::Ellipse(_), _) => Err(Error::ShapeMismatch),
        }
    }
}

/// The family whose outer radius bounds what a formation on `shape` can command: circles are
/// flown offset across the wind by up to `ratio_max` of their radius, so their disc grows by
/// `1 + ratio_max`; the other shapes fly no wind.
pub fn bounded(shape: Shape<'_>, ratio_max: f32) -> WindBound<Shape<'_>> {
    let ratio = match shape {
        Shape::Circle => ratio_max,
        Shape::Ellipse(_) => 0.0,
    };
    WindBound {
        curve: shape,
        ratio,
    }
}

/// A shape the C ticks fly with their own entry (`gvf_dcf_step`, `gvf_dcf_step_ellipse`): its tag
/// and where the state stores it, so that each entry links its shape's code only.
pub trait StoredShape: ClosedCurve {
    /// The shape's tag ([`SHAPE_CIRCLE`], [`SHAPE_ELLIPSE`]).
    const TAG: u32;
    /// The family stored in `track`, which holds this shape (its tag checked by the caller).
    fn stored(track: &TrackStore) -> &Self;
}

impl StoredShape for CircleFamily {
    const TAG: u32 = SHAPE_CIRCLE;
    #[inline(always)]
    fn stored(_track: &TrackStore) -> &Self {
        &CircleFamily
    }
}

impl StoredShape for EllipseFamily {
    const TAG: u32 = SHAPE_ELLIPSE;
    #[inline(always)]
    fn stored(track: &TrackStore) -> &Self {
        &track.ellipse
    }
}

/// The shape and the wind as a state stores them (plain data: C memory holds it, any bit pattern
/// is a value, and [`TrackStore::decode`] refuses the ones no setter writes).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackStore {
    /// The shape's tag: [`SHAPE_CIRCLE`] or [`SHAPE_ELLIPSE`].
    shape: u32,
    /// The ellipses' aspect, rotation and arc-length table when the tag is [`SHAPE_ELLIPSE`], every
    /// field 0 otherwise.
    ellipse: EllipseFamily,
    /// The strongest wind the wind tick accounts for, `|w| / v`, in `[0, MAX_WIND_RATIO]` (0: off).
    wind_ratio_max: f32,
    /// The wind last set, as given.
    wind: Wind,
    /// The wind's tag: [`WIND_ON`] when `wind_circles` holds the circles of that wind (bounded, for
    /// the configured direction), [`WIND_OFF`] otherwise.
    wind_on: u32,
    /// The wind tick's circles, from `wind`, the bound and the direction (every field 0 when off).
    wind_circles: WindCircleFamily,
}

impl Default for TrackStore {
    /// Circles, no wind, a bound of 0.
    fn default() -> Self {
        TrackStore {
            shape: SHAPE_CIRCLE,
            ellipse: EllipseFamily::ZERO,
            wind_ratio_max: 0.0,
            wind: Wind::default(),
            wind_on: WIND_OFF,
            wind_circles: WindCircleFamily::default(),
        }
    }
}

impl TrackStore {
    /// Makes `self` the store of [`TrackStore::default`], in place (no store-sized copy).
    pub fn clear(&mut self) {
        self.shape = SHAPE_CIRCLE;
        self.ellipse.clear();
        self.wind_ratio_max = 0.0;
        self.wind = Wind::default();
        self.wind_on = WIND_OFF;
        self.wind_circles = WindCircleFamily::default();
    }

    /// The shape and the wind, every tag decoded: [`Error::ShapeMismatch`] for a shape tag no
    /// setter writes, [`Error::OutOfRange`] for such a wind tag (a state overwritten by hand).
    pub fn decode(&self) -> Result<Flown<'_>, Error> {
        Ok(Flown {
            shape: self.shape()?,
            wind: self.wind_of()?,
        })
    }

    /// The shape, its tag decoded: [`Error::ShapeMismatch`] for a tag no setter writes, a shape
    /// that no call flies (the part of [`TrackStore::decode`] that the calls which fly no wind
    /// need).
    #[inline]
    pub fn shape(&self) -> Result<Shape<'_>, Error> {
        match self.shape {
            SHAPE_CIRCLE => Ok(Shape::Circle),
            SHAPE_ELLIPSE => Ok(Shape::Ellipse(&self.ellipse)),
            _ => Err(Error::ShapeMismatch),
        }
    }

    /// The wind's circles, the wind tag decoded: `None` with the wind off, [`Error::OutOfRange`]
    /// for a tag no setter writes (as for any other value of the wind that a state overwritten by
    /// hand holds: the calls that read no wind fly on).
    #[inline(always)]
    pub fn wind_of(&self) -> Result<Option<&WindCircleFamily>, Error> {
        match self.wind_on {
            WIND_OFF => Ok(None),
            WIND_ON => Ok(Some(&self.wind_circles)),
            _ => Err(Error::OutOfRange),
        }
    }

    /// The shape's tag as stored (what `gvf_dcf_get_shape` reports: a state overwritten by hand
    /// may hold a value [`TrackStore::shape`] refuses).
    pub fn shape_tag(&self) -> u32 {
        self.shape
    }

    /// 0 when the shape's tag is `tag`, anything else otherwise (one value for the C ticks' one
    /// test; [`TrackStore::decode`] says why it is not 0).
    #[inline(always)]
    pub(crate) fn tag_bits(&self, tag: u32) -> u32 {
        self.shape ^ tag
    }

    /// Stores `shape` (checked by the caller).
    pub fn store_shape(&mut self, shape: Shape<'_>) {
        match shape {
            Shape::Circle => {
                self.shape = SHAPE_CIRCLE;
                self.ellipse.clear();
            }
            Shape::Ellipse(family) => {
                self.shape = SHAPE_ELLIPSE;
                self.ellipse = *family;
            }
        }
    }

    /// Tabulates the ellipses of aspect `aspect` turned clockwise by `alpha_rad` in place and makes
    /// them the shape: `false`, and nothing changed, for what [`EllipseFamily::accepts`] refuses.
    pub fn fill_ellipse(&mut self, aspect: f32, alpha_rad: f32) -> bool {
        if !self.ellipse.fill(aspect, alpha_rad) {
            return false;
        }
        self.shape = SHAPE_ELLIPSE;
        true
    }

    /// Sets the wind bound (checked: finite, [`Error::NotFinite`]; in `[0, MAX_WIND_RATIO]`,
    /// [`Error::InvalidConfig`]) and the circles for travel in the direction of `config`.
    pub fn set_wind_bound(&mut self, ratio_max: f32, config: &Config) -> Result<(), Error> {
        if !ratio_max.is_finite() {
            return Err(Error::NotFinite);
        }
        if !in_range(ratio_max, 0.0, MAX_WIND_RATIO) {
            return Err(Error::InvalidConfig);
        }
        self.wind_ratio_max = ratio_max;
        self.refresh_wind(config);
        Ok(())
    }

    /// Sets the wind (validated: [`Error::StructSize`], [`Error::NotFinite`],
    /// [`Error::OutOfRange`]) and the circles for travel in the direction of `config`.
    pub fn set_wind(&mut self, wind: &Wind, config: &Config) -> Result<(), Error> {
        wind.validate()?;
        self.wind = Wind {
            struct_size: Wind::STRUCT_SIZE,
            ..*wind
        };
        self.refresh_wind(config);
        Ok(())
    }

    /// The circles from the stored wind, the bound and the direction of `config` (out of line:
    /// both wind setters end here).
    #[inline(never)]
    fn refresh_wind(&mut self, config: &Config) {
        let s = config.direction as f32;
        match self.wind.family(self.wind_ratio_max, s) {
            Some(family) => {
                self.wind_circles = family;
                self.wind_on = WIND_ON;
            }
            None => {
                self.wind_circles = WindCircleFamily::default();
                self.wind_on = WIND_OFF;
            }
        }
    }

    /// The same wind for travel in the other direction: the circles move to the other side. The
    /// direction enters through its sign alone: no recomputation (which would link the wind's
    /// coefficients into every firmware that sets a configuration).
    pub fn reverse_wind(&mut self) {
        self.wind_circles.reverse();
    }

    /// The wind last set, as given.
    pub fn wind(&self) -> Wind {
        self.wind
    }

    /// The wind bound `|w| / v`, as stored.
    pub fn wind_ratio_max(&self) -> f32 {
        self.wind_ratio_max
    }

    /// The wind bound, refused ([`Error::OutOfRange`]) outside the range of
    /// [`TrackStore::set_wind_bound`] (only a state overwritten by hand holds one).
    pub fn checked_wind_ratio_max(&self) -> Result<f32, Error> {
        let ratio = self.wind_ratio_max;
        if in_range(ratio, 0.0, MAX_WIND_RATIO) {
            Ok(ratio)
        } else {
            Err(Error::OutOfRange)
        }
    }

    /// The wind with this version's `struct_size`, refused ([`Error::OutOfRange`]) when it is one
    /// [`TrackStore::set_wind`] would refuse (a state overwritten by hand).
    pub fn checked_wind(&self) -> Result<Wind, Error> {
        let wind = Wind {
            struct_size: Wind::STRUCT_SIZE,
            ..self.wind
        };
        wind.validate().map_err(|_| Error::OutOfRange)?;
        Ok(wind)
    }

    /// The centre of the wind tick's circle of radius `radius_m`, as an offset from the
    /// formation's centre (`(0, 0)` without a wind) `[m]`.
    pub fn wind_center_offset_m(&self, radius_m: f32) -> Result<Vector2<f32>, Error> {
        if !radius_m.is_finite() {
            return Err(Error::NotFinite);
        }
        let Some(family) = self.wind_of()? else {
            return Ok(Vector2::new(0.0, 0.0));
        };
        let offset = family.center_offset_m(radius_m);
        if all_finite(&[offset.x, offset.y]) {
            Ok(offset)
        } else {
            Err(Error::OutOfRange)
        }
    }

    /// The wind's circles, writable (tests that overwrite a state by hand).
    #[cfg(test)]
    pub(crate) fn wind_circles_mut(&mut self) -> &mut WindCircleFamily {
        &mut self.wind_circles
    }

    /// The raw tags, writable (tests that overwrite a state by hand): shape, wind.
    #[cfg(test)]
    pub(crate) fn tags_mut(&mut self) -> (&mut u32, &mut u32) {
        (&mut self.shape, &mut self.wind_on)
    }

    /// The raw wind bound, writable (tests that overwrite a state by hand).
    #[cfg(test)]
    pub(crate) fn wind_ratio_max_mut(&mut self) -> &mut f32 {
        &mut self.wind_ratio_max
    }

    /// The raw wind, writable (tests that overwrite a state by hand).
    #[cfg(test)]
    pub(crate) fn wind_mut(&mut self) -> &mut Wind {
        &mut self.wind
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_tag_no_setter_writes_is_refused_not_read_as_a_circle() {
        let mut store = TrackStore::default();
        assert_eq!(store.decode().map(|f| f.shape), Ok(Shape::Circle));
        for bad in [2, 3, 0x8000_0000, u32::MAX] {
            let mut poisoned = store;
            *poisoned.tags_mut().0 = bad;
            assert_eq!(poisoned.decode(), Err(Error::ShapeMismatch), "shape {bad}");
            assert_eq!(poisoned.shape_tag(), bad);
            let mut poisoned = store;
            *poisoned.tags_mut().1 = bad;
            assert_eq!(poisoned.decode(), Err(Error::OutOfRange), "wind {bad}");
            assert_eq!(poisoned.wind_of(), Err(Error::OutOfRange), "wind {bad}");
            assert_eq!(poisoned.wind_center_offset_m(80.0), Err(Error::OutOfRange));
            assert_eq!(poisoned.shape(), Ok(Shape::Circle), "the shape is read on");
        }
        store.store_shape(Shape::Circle);
        assert_eq!(store.tag_bits(SHAPE_CIRCLE), 0);
        assert_ne!(store.tag_bits(SHAPE_ELLIPSE), 0);
    }

    #[test]
    fn the_wind_tick_flies_circles_in_wind_and_refuses_ellipses() {
        let family = WindCircleFamily::new(Vector2::new(5.0, 0.0), 13.0, 1.0).expect("valid");
        let mut ellipse = EllipseFamily::ZERO;
        assert!(ellipse.fill(0.5, 0.3));
        let windy = Flown {
            shape: Shape::Circle,
            wind: Some(&family),
        };
        assert_eq!(windy.in_wind(), Ok(Track::CircleInWind(&family)));
        assert_eq!(windy.calm(), Track::Circle);
        let calm = Flown {
            shape: Shape::Circle,
            wind: None,
        };
        assert_eq!(calm.in_wind(), Ok(Track::Circle));
        let ellipses = Flown {
            shape: Shape::Ellipse(&ellipse),
            wind: Some(&family),
        };
        assert_eq!(ellipses.in_wind(), Err(Error::ShapeMismatch));
        assert_eq!(ellipses.calm(), Track::Ellipse(&ellipse));
        assert_eq!(bounded(ellipses.shape, 0.5).ratio, 0.0);
        assert_eq!(bounded(windy.shape, 0.5).ratio, 0.5);
    }

    #[test]
    fn the_forwarded_curves_are_their_families_item_by_item() {
        let family = WindCircleFamily::new(Vector2::new(3.0, -4.0), 13.0, -1.0).expect("valid");
        let mut ellipse = EllipseFamily::ZERO;
        assert!(ellipse.fill(0.5, 0.3));
        let offset = Vector2::new(60.0f32, -35.0);
        // The wind's circles predict at their own speed, not the ground speed: forwarded.
        let track = Track::CircleInWind(&family);
        assert_eq!(
            track.prediction_speed_mps(20.0),
            family.prediction_speed_mps(20.0)
        );
        assert_ne!(track.prediction_speed_mps(20.0), 20.0);
        assert_eq!(track.outer_radius_m(80.0), family.outer_radius_m(80.0));
        assert_eq!(track.point_m(0.4, 80.0), family.point_m(0.4, 80.0));
        let shape = Shape::Ellipse(&ellipse);
        assert_eq!(shape.phase_rad(offset), ellipse.phase_rad(offset));
        assert_eq!(shape.metres_per_rad(80.0), ellipse.metres_per_rad(80.0));
        assert_eq!(shape.inner_radius_m(80.0), ellipse.inner_radius_m(80.0));
        const {
            assert!(!<Track<'_> as ClosedCurve>::PHASE_ALWAYS_FINITE);
            assert!(<CircleFamily as ClosedCurve>::PHASE_ALWAYS_FINITE);
        }
    }
}
