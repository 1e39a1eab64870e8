//! What the harness knows the state must hold: the shadow model of the neighbour table, the
//! configuration, the shape flown, the wind and the link.

use crate::abi::{SHAPE_CIRCLE, SHAPE_ELLIPSE, Wind};
use gvf_dcf::Config;
use std::rc::Rc;

/// What the harness knows the state must hold (after a successful `init`).
#[derive(Clone, Debug)]
pub(crate) struct Model {
    pub(crate) own_id: u8,
    /// The configuration; `radius_m` is the size of the nominal member of `shape` (the radius, or
    /// the ellipse's semi-axis `a`).
    pub(crate) config: Config,
    /// Registered neighbours in slot order.
    pub(crate) neighbors: Vec<Nbr>,
    /// The family flown: circles after `init` and `set_circle`, ellipses after `set_ellipse`.
    pub(crate) shape: ShapeModel,
    /// The wind last set (`gvf_dcf_set_wind`, with this version's `struct_size`; no wind after
    /// `init`).
    pub(crate) wind: Wind,
    /// The wind bound (`gvf_dcf_set_wind_bound`; 0 after `init`).
    pub(crate) wind_bound: f32,
    /// The link latency `[ms]` and the phase gate `[rad]` (`gvf_dcf_set_link`; 0 after `init`).
    pub(crate) latency_ms: u32,
    pub(crate) gate_rad: f32,
}

impl Model {
    /// The state `gvf_dcf_init` makes: no neighbours, circles, no wind, no latency, no gate.
    pub(crate) fn new(own_id: u8, config: Config) -> Self {
        Model {
            own_id,
            config,
            neighbors: Vec::new(),
            shape: ShapeModel::Circle,
            wind: Wind::default(),
            wind_bound: 0.0,
            latency_ms: 0,
            gate_rad: 0.0,
        }
    }

    /// The slot of neighbour `id` (never for id 0).
    pub(crate) fn slot(&self, id: u8) -> Option<usize> {
        self.neighbors.iter().position(|n| id != 0 && n.id == id)
    }
}

/// A registered neighbour as the model knows it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Nbr {
    pub(crate) id: u8,
    /// When its last phase was measured (its arrival less the link latency), once one came.
    pub(crate) received: Option<u32>,
    /// Phases in a row the phase gate kept out since the last one taken.
    pub(crate) gated: u8,
}

impl Nbr {
    pub(crate) fn new(id: u8) -> Self {
        Nbr {
            id,
            received: None,
            gated: 0,
        }
    }
}

/// The family of curves a state flies, as the model knows it.
#[derive(Clone, Debug)]
pub(crate) enum ShapeModel {
    /// `GVF_DCF_SHAPE_CIRCLE`.
    Circle,
    /// `GVF_DCF_SHAPE_ELLIPSE`, as the last successful `set_ellipse` set it.
    Ellipse(Rc<EllipseModel>),
}

impl ShapeModel {
    /// What `gvf_dcf_get_shape` must say.
    pub(crate) fn kind(&self) -> u32 {
        match self {
            ShapeModel::Circle => SHAPE_CIRCLE,
            ShapeModel::Ellipse(_) => SHAPE_ELLIPSE,
        }
    }

    /// `inner(size) / size`: the smallest distance from the centre of a member per metre of its
    /// size (a circle: 1; an ellipse: `min(1, b/a)`).
    pub(crate) fn inner_factor(&self) -> f64 {
        match self {
            ShapeModel::Circle => 1.0,
            ShapeModel::Ellipse(e) => e.aspect.min(1.0),
        }
    }

    /// `outer(size) / size`: the largest distance (a circle: 1; an ellipse: `max(1, b/a)`).
    pub(crate) fn outer_factor(&self) -> f64 {
        match self {
            ShapeModel::Circle => 1.0,
            ShapeModel::Ellipse(e) => e.aspect.max(1.0),
        }
    }
}

/// Steps of the model's phase table over a full turn of the eccentric angle (the library has 64,
/// with cubic interpolation; 1024 with linear interpolation are exact to about 1e-5 rad here).
pub(crate) const REF_STEPS: usize = 1024;

/// An ellipse family as `gvf_dcf_set_ellipse` set it, with the documented phase (the share of the
/// perimeter, as an angle) tabulated in `f64` when a tick first needs it.
#[derive(Debug)]
pub(crate) struct EllipseModel {
    /// `b / a` of the call (in `f64`).
    pub(crate) aspect: f64,
    /// The clockwise rotation as passed `[rad]`.
    pub(crate) alpha: f32,
    /// `2 pi s(E) / L` at `REF_STEPS` equal steps of the eccentric angle `E` from `-pi` to `pi`,
    /// for the arc length `s` from the point at `E = -pi` and the perimeter `L`; and `L` for `a = 1`.
    pub(crate) phase: std::cell::OnceCell<(Vec<f64>, f64)>,
}

impl EllipseModel {
    pub(crate) fn new(aspect: f64, alpha: f32) -> Self {
        EllipseModel {
            aspect,
            alpha,
            phase: std::cell::OnceCell::new(),
        }
    }

    /// The phase table (Simpson's rule on each step, on `ds/dE = sqrt(sin^2 E + q^2 cos^2 E)`).
    pub(crate) fn phase_table(&self) -> &[f64] {
        &self.tables().0
    }

    /// The perimeter of the member of semi-axis `a = 1` `[m]`.
    pub(crate) fn unit_perimeter(&self) -> f64 {
        self.tables().1
    }

    pub(crate) fn tables(&self) -> &(Vec<f64>, f64) {
        use std::f64::consts::{PI, TAU};
        self.phase.get_or_init(|| {
            let q = self.aspect;
            let h = TAU / REF_STEPS as f64;
            // The rate at every half step.
            let rates: Vec<f64> = (0..=2 * REF_STEPS)
                .map(|i| {
                    let (s, c) = (-PI + i as f64 * 0.5 * h).sin_cos();
                    (s * s + q * q * c * c).sqrt()
                })
                .collect();
            let mut phase = Vec::with_capacity(REF_STEPS + 1);
            phase.push(0.0);
            let mut total = 0.0;
            for k in 0..REF_STEPS {
                total += h / 6.0 * (rates[2 * k] + 4.0 * rates[2 * k + 1] + rates[2 * k + 2]);
                phase.push(total);
            }
            for p in &mut phase {
                *p *= TAU / total;
            }
            (phase, total)
        })
    }

    /// The phase of the point at (`east`, `north`) from the centre `[m]`, in `(-pi, pi]`, and how
    /// far the library's `f32` value may be from it (its 64-node table is within 1e-4 rad; the
    /// rest is the rounding of the offset, the rotation and the aspect's scaling, which a thin
    /// ellipse magnifies by up to `max(b/a, a/b)`). `None` for a rotation too large to be reduced
    /// accurately in `f32` (beyond 1000 rad).
    pub(crate) fn phase_at(&self, east: f64, north: f64) -> Option<(f64, f64)> {
        use std::f64::consts::{FRAC_PI_2, PI, TAU};
        let alpha = f64::from(self.alpha);
        if !(alpha.abs() <= 1000.0) {
            return None;
        }
        // The ellipse's own axes: the ENU axes turned clockwise by alpha.
        let (s, c) = alpha.sin_cos();
        let (x, y) = (c * east - s * north, s * east + c * north);
        let e = y.atan2(self.aspect * x);
        let u = (e + PI) / TAU * REF_STEPS as f64;
        let k = (u.floor().max(0.0) as usize).min(REF_STEPS - 1);
        let t = u - k as f64;
        let table = self.phase_table();
        let theta = table[k] + t * (table[k + 1] - table[k]) - PI;
        let ratio = self.aspect.max(1.0 / self.aspect);
        let dist = east.hypot(north);
        // The eccentric angle's error (offset rounding at up to 100 km, the rotation's sine and
        // cosine and its reduction, the arctangent), times the phase's slope (at most pi/2).
        let angle =
            ratio * ((0.02 + 1e-6 * dist) / dist.max(1e-30) + 1e-6 + 2.4e-7 * alpha.abs()) + 1e-5;
        Some((theta, 5e-4 + FRAC_PI_2 * angle))
    }
}
