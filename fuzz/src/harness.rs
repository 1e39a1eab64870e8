//! The harness: each call made through `gvf_dcf::ffi` exactly as C would, and the contract checked
//! after it against a shadow model of the state. The wind, link and wind-estimator calls are in
//! [`wind`].

use super::*;

/// What the harness knows the state must hold (after a successful `init`).
#[derive(Clone, Debug)]
struct Model {
    own_id: u8,
    /// The configuration; `radius_m` is the size of the nominal member of `shape` (the radius, or
    /// the ellipse's semi-axis `a`).
    config: Config,
    /// Registered neighbours in slot order.
    neighbors: Vec<Nbr>,
    /// The family flown: circles after `init` and `set_circle`, ellipses after `set_ellipse`.
    shape: ShapeModel,
    /// The wind last set (`gvf_dcf_set_wind`, with this version's `struct_size`; no wind after
    /// `init`).
    wind: Wind,
    /// The wind bound (`gvf_dcf_set_wind_bound`; 0 after `init`).
    wind_bound: f32,
    /// The link latency `[ms]` and the phase gate `[rad]` (`gvf_dcf_set_link`; 0 after `init`).
    latency_ms: u32,
    gate_rad: f32,
}

impl Model {
    /// The state `gvf_dcf_init` makes: no neighbours, circles, no wind, no latency, no gate.
    fn new(own_id: u8, config: Config) -> Self {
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
    fn slot(&self, id: u8) -> Option<usize> {
        self.neighbors.iter().position(|n| id != 0 && n.id == id)
    }
}

/// A registered neighbour as the model knows it.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Nbr {
    id: u8,
    /// When its last phase was measured (its arrival less the link latency), once one came.
    received: Option<u32>,
    /// Phases in a row the phase gate kept out since the last one taken.
    gated: u8,
}

impl Nbr {
    fn new(id: u8) -> Self {
        Nbr {
            id,
            received: None,
            gated: 0,
        }
    }
}

/// The family of curves a state flies, as the model knows it.
#[derive(Clone, Debug)]
enum ShapeModel {
    /// `GVF_DCF_SHAPE_CIRCLE`.
    Circle,
    /// `GVF_DCF_SHAPE_ELLIPSE`, as the last successful `set_ellipse` set it.
    Ellipse(Rc<EllipseModel>),
}

impl ShapeModel {
    /// What `gvf_dcf_get_shape` must say.
    fn kind(&self) -> u32 {
        match self {
            ShapeModel::Circle => SHAPE_CIRCLE,
            ShapeModel::Ellipse(_) => SHAPE_ELLIPSE,
        }
    }

    /// `inner(size) / size`: the smallest distance from the centre of a member per metre of its
    /// size (a circle: 1; an ellipse: `min(1, b/a)`).
    fn inner_factor(&self) -> f64 {
        match self {
            ShapeModel::Circle => 1.0,
            ShapeModel::Ellipse(e) => e.aspect.min(1.0),
        }
    }

    /// `outer(size) / size`: the largest distance (a circle: 1; an ellipse: `max(1, b/a)`).
    fn outer_factor(&self) -> f64 {
        match self {
            ShapeModel::Circle => 1.0,
            ShapeModel::Ellipse(e) => e.aspect.max(1.0),
        }
    }
}

/// Steps of the model's phase table over a full turn of the eccentric angle (the library has 64,
/// with cubic interpolation; 1024 with linear interpolation are exact to about 1e-5 rad here).
const REF_STEPS: usize = 1024;

/// An ellipse family as `gvf_dcf_set_ellipse` set it, with the documented phase (the share of the
/// perimeter, as an angle) tabulated in `f64` when a tick first needs it.
#[derive(Debug)]
struct EllipseModel {
    /// `b / a` of the call (in `f64`).
    aspect: f64,
    /// The clockwise rotation as passed `[rad]`.
    alpha: f32,
    /// `2 pi s(E) / L` at `REF_STEPS` equal steps of the eccentric angle `E` from `-pi` to `pi`,
    /// for the arc length `s` from the point at `E = -pi` and the perimeter `L`; and `L` for `a = 1`.
    phase: std::cell::OnceCell<(Vec<f64>, f64)>,
}

impl EllipseModel {
    fn new(aspect: f64, alpha: f32) -> Self {
        EllipseModel {
            aspect,
            alpha,
            phase: std::cell::OnceCell::new(),
        }
    }

    /// The phase table (Simpson's rule on each step, on `ds/dE = sqrt(sin^2 E + q^2 cos^2 E)`).
    fn phase_table(&self) -> &[f64] {
        &self.tables().0
    }

    /// The perimeter of the member of semi-axis `a = 1` `[m]`.
    fn unit_perimeter(&self) -> f64 {
        self.tables().1
    }

    fn tables(&self) -> &(Vec<f64>, f64) {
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
    fn phase_at(&self, east: f64, north: f64) -> Option<(f64, f64)> {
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

/// An aligned scratch buffer for misaligned pointers (one byte in).
#[repr(C, align(16))]
struct Scratch([u8; 512]);

/// The calls' common state: the caller-owned `gvf_dcf_state`, the clock, and the model.
pub struct Harness {
    state: State,
    /// `None` while the state holds bytes the harness did not make through `init` (an uninitialised
    /// or corrupted state): then only the contract's model-free checks apply.
    model: Option<Model>,
    /// `true` when the state is known to be uninitialised (all zero, never passed through `init`).
    known_uninit: bool,
    clock: u32,
    scratch: Box<Scratch>,
    /// The caller's one `gvf_dcf_wind_estimator` (all zero at first, as a C `static`).
    estimator: WindEstimator,
    /// What the harness knows of its samples.
    estimator_model: EstimatorModel,
    /// The time-share phase of the last wind the wind tick flew (the model's, in `f64`).
    /// The calls made and the statuses they gave, by the call's name (for the seeds' tests).
    #[cfg(test)]
    seen: std::cell::RefCell<std::collections::BTreeSet<(String, i32)>>,
}

fn fail(op: &Op, what: std::fmt::Arguments) -> ! {
    panic!("contract violated by {op:?}: {what}");
}

macro_rules! ensure {
    ($op:expr, $cond:expr, $($fmt:tt)+) => {
        if !$cond {
            fail($op, format_args!($($fmt)+));
        }
    };
}

// After the macro: the module uses it.
mod wind;

use wind::EstimatorModel;

/// The bytes of a plain-data value (every type of the C ABI is `#[repr(C)]` without implicit padding:
/// the header's `_Static_assert`s on the sizes and tests/c/api_test.c say so).
fn bytes_of<T>(value: &T) -> &[u8] {
    // SAFETY: T is one of the ABI's plain-data types, all of whose bytes are initialised.
    unsafe { std::slice::from_raw_parts((value as *const T).cast::<u8>(), size_of::<T>()) }
}

/// A value of a plain-data type with every byte set to the sentinel.
fn sentinel<T>() -> T {
    let mut v = MaybeUninit::<T>::uninit();
    // SAFETY: every bit pattern is a valid value of the ABI's plain-data types (u8/u32/i32/f32 fields).
    unsafe {
        v.as_mut_ptr().write_bytes(SENTINEL, 1);
        v.assume_init()
    }
}

fn is_sentinel<T>(value: &T) -> bool {
    bytes_of(value).iter().all(|&b| b == SENTINEL)
}

/// Stores `size` in the `struct_size` of a versioned struct.
fn set_struct_size<T: Versioned>(value: &mut T, size: u32) {
    // SAFETY: every `Versioned` struct is `#[repr(C)]` with `struct_size: u32` as its first field.
    unsafe { (value as *mut T).cast::<u32>().write(size) }
}

/// The `struct_size` a caller stores for `buf` (this version's size when it is not a valid pointer:
/// then the library cannot read it).
fn stored_size<T: Versioned>(buf: Buf) -> u32 {
    match buf {
        Buf::Valid(size) => size.value(T::STRUCT_SIZE),
        Buf::Null | Buf::Misaligned => T::STRUCT_SIZE,
    }
}

/// `false` when `buf` points to a struct whose `struct_size` the library must refuse.
fn size_ok<T: Versioned>(buf: Buf) -> bool {
    stored_size::<T>(buf) == T::STRUCT_SIZE
}

/// An output struct as the caller passes it: sentinel bytes, but the `struct_size` `buf` says (the
/// right one unless the input chose otherwise). A refusal must leave it exactly so.
fn out_value<T: Versioned>(buf: Buf) -> T {
    let mut value: T = sentinel();
    set_struct_size(&mut value, stored_size::<T>(buf));
    value
}

/// One of the checks a call makes before any work, in the order `src/ffi.rs` makes them.
#[derive(Clone, Copy, Debug)]
enum Check {
    /// A pointer: NULL or misaligned gives `GVF_DCF_STATUS_NULL_POINTER`.
    Ptr(Ptr),
    /// A `struct_size` (read only once its pointer passed): wrong gives
    /// `GVF_DCF_STATUS_STRUCT_SIZE`.
    Size(bool),
}

/// The status of the first of `checks` that fails, if one does.
fn refusal(checks: &[Check]) -> Option<i32> {
    checks.iter().find_map(|&check| match check {
        Check::Ptr(Ptr::Valid) | Check::Size(true) => None,
        Check::Ptr(_) => Some(GVF_DCF_STATUS_NULL_POINTER),
        Check::Size(false) => Some(GVF_DCF_STATUS_STRUCT_SIZE),
    })
}

const DOCUMENTED: std::ops::RangeInclusive<i32> = GVF_DCF_STATUS_OK..=GVF_DCF_STATUS_PHASE_GATED;

fn written(status: i32) -> bool {
    status == GVF_DCF_STATUS_OK || status == GVF_DCF_STATUS_DEGENERATE
}

fn in_range(x: f32, lo: f32, hi: f32) -> bool {
    x >= lo && x <= hi
}

/// The configuration's fields are finite and inside the ranges the header documents.
fn config_valid(c: &Config) -> bool {
    in_range(c.radius_m, 1.0, 10_000.0)
        && in_range(c.gain_k, 0.0, 1000.0)
        && in_range(c.gain_ke, 0.0, 100.0)
        && in_range(c.gain_kn, 0.0, 100.0)
        && (c.direction == 1 || c.direction == -1)
        && c.roll_max_rad > 0.0
        && c.roll_max_rad <= 1.5
        && c.timeout_ms <= 600_000
        && c.max_neighbors <= MAX_NEIGHBORS as u32
        && c.predict_phase <= 1
}

fn config_finite(c: &Config) -> bool {
    [c.radius_m, c.gain_k, c.gain_ke, c.gain_kn, c.roll_max_rad]
        .iter()
        .all(|x| x.is_finite())
}

fn config_bits(c: &Config) -> [u32; 9] {
    [
        c.radius_m.to_bits(),
        c.gain_k.to_bits(),
        c.gain_ke.to_bits(),
        c.gain_kn.to_bits(),
        c.direction as u32,
        c.roll_max_rad.to_bits(),
        c.timeout_ms,
        c.max_neighbors,
        c.predict_phase,
    ]
}

/// `r - pi k n` computed in `f64` (the library computes it in `f32`; the checks allow for that).
fn inner_radius(c: &Config, n: usize) -> f64 {
    f64::from(c.radius_m) - std::f64::consts::PI * f64::from(c.gain_k) * n as f64
}

/// Margin for comparisons with the library's `f32` arithmetic on values of magnitude `scale`.
fn tol(scale: f64) -> f64 {
    1e-5 * scale.abs().max(1.0)
}

/// `value >= 1 m` clearly (`Some(true)`), clearly not (`Some(false)`), or too close to call
/// against `f32` rounding at the magnitude `scale` (`None`).
fn at_least_min_axis(value: f64, scale: f64) -> Option<bool> {
    let t = tol(scale);
    if value >= f64::from(MIN_AXIS_M) + t {
        Some(true)
    } else if value < f64::from(MIN_AXIS_M) - t {
        Some(false)
    } else {
        None
    }
}

/// The confinement condition `inner(r - pi k n) >= 1 m` for `n` neighbours on a shape whose
/// inner radius is `inner_factor` times the size (a circle: 1; an ellipse: `min(1, b/a)`):
/// clearly holds, clearly not, or too close to call (`None`).
fn confinement(inner_factor: f64, c: &Config, n: usize) -> Option<bool> {
    if n == 0 {
        // Not checked without neighbours (the nominal member's own test is `nominal_flyable`).
        return Some(true);
    }
    at_least_min_axis(inner_factor * inner_radius(c, n), f64::from(c.radius_m))
}

/// The nominal member of size `size_m` is flyable, `inner(size) >= 1 m` (the check of
/// `set_config`, `set_circle` and `set_ellipse` before the confinement). Exact when the inner radius
/// is the size itself (a circle, or an ellipse with `b >= a`: the library multiplies by 1).
fn nominal_flyable(inner_factor: f64, size_m: f32) -> Option<bool> {
    if inner_factor >= 1.0 {
        Some(size_m >= MIN_AXIS_M)
    } else {
        at_least_min_axis(inner_factor * f64::from(size_m), f64::from(size_m))
    }
}

/// `b / a` within `[GVF_DCF_MIN_ASPECT, GVF_DCF_MAX_ASPECT]` clearly, clearly not, or too close to
/// call (the library divides in `f32`).
fn aspect_ok(aspect: f64) -> Option<bool> {
    let (lo, hi, t) = (f64::from(MIN_ASPECT), f64::from(MAX_ASPECT), 1e-6);
    if aspect >= lo * (1.0 + t) && aspect <= hi * (1.0 - t) {
        Some(true)
    } else if aspect < lo * (1.0 - t) || aspect > hi * (1.0 + t) {
        Some(false)
    } else {
        None
    }
}

/// The statuses a call may return whose checks, in the order the library makes them, each pass
/// (`Some(true)`), fail (`Some(false)`: its status, and nothing after it) or are too close to call
/// (`None`: its status, or whatever comes after it); OK when every one passes.
fn outcomes(checks: &[(Option<bool>, i32)]) -> Vec<i32> {
    let mut statuses = Vec::new();
    for &(holds, status) in checks {
        match holds {
            Some(true) => {}
            Some(false) => {
                statuses.push(status);
                return statuses;
            }
            None => statuses.push(status),
        }
    }
    statuses.push(GVF_DCF_STATUS_OK);
    statuses
}

/// A tick function (`gvf_dcf_step`, `gvf_dcf_step_ellipse`, `gvf_dcf_step_wind`).
type TickFn =
    unsafe extern "C" fn(*const State, *const TickInput, *mut TickOutput) -> gvf_dcf_status;

/// Which tick a call makes.
#[derive(Clone, Copy, Debug, PartialEq)]
enum TickKind {
    /// `gvf_dcf_step`.
    Circle,
    /// `gvf_dcf_step_ellipse`.
    Ellipse,
    /// `gvf_dcf_step_wind` (circles moved across the wind, the polar angle as the phase).
    Wind,
}

impl TickKind {
    /// The shape the state must fly for it.
    fn shape(self) -> u32 {
        match self {
            TickKind::Circle | TickKind::Wind => SHAPE_CIRCLE,
            TickKind::Ellipse => SHAPE_ELLIPSE,
        }
    }

    fn function(self) -> TickFn {
        match self {
            TickKind::Circle => gvf_dcf_step,
            TickKind::Ellipse => gvf_dcf_step_ellipse,
            TickKind::Wind => gvf_dcf_step_wind,
        }
    }
}

fn gvf_params_valid(p: &GvfParams) -> bool {
    in_range(p.gain_ke, 0.0, 100.0)
        && in_range(p.gain_kn, 0.0, 100.0)
        && (p.direction == 1 || p.direction == -1)
        && p.roll_max_rad > 0.0
        && p.roll_max_rad <= 1.5
}

fn center_valid(x: f32, y: f32) -> bool {
    x.is_finite() && y.is_finite() && x.abs() <= 100_000.0 && y.abs() <= 100_000.0
}

fn angle_ok(x: f32) -> bool {
    // The documented range is (-pi, pi]; -pi itself is the same angle and is accepted here.
    x.is_finite() && (-PI..=PI).contains(&x)
}

/// Checks a tracker output: finite, the roll within its limit, the safe command when degenerate.
fn check_gvf_output(op: &Op, status: i32, out: &GvfOutput, roll_max: f32) {
    let fields = [
        out.roll_setpoint_rad,
        out.error,
        out.omega_rad_s,
        out.omega_d_rad_s,
        out.heading_error,
        out.n_norm,
        out.t_norm,
    ];
    ensure!(
        op,
        fields.iter().all(|x| x.is_finite()),
        "non-finite output {out:?}"
    );
    ensure!(
        op,
        out.roll_setpoint_rad.abs() <= roll_max,
        "roll {} beyond its limit {roll_max}",
        out.roll_setpoint_rad
    );
    ensure!(
        op,
        out.n_norm >= 0.0 && out.t_norm >= 0.0,
        "negative norms {out:?}"
    );
    if status == GVF_DCF_STATUS_DEGENERATE {
        ensure!(
            op,
            out.roll_setpoint_rad == 0.0 && out.omega_rad_s == 0.0,
            "the safe command is wings level: {out:?}"
        );
    }
}

/// A versioned output after a call: on a refusal exactly as the caller left it (`start`); when
/// written, its `struct_size` is this version's (the library writes no other).
fn check_out<T: Versioned>(op: &Op, status: i32, out: &T, start: &T) {
    if written(status) {
        ensure!(
            op,
            out.struct_size() == T::STRUCT_SIZE,
            "output written with struct_size {}, not {}",
            out.struct_size(),
            T::STRUCT_SIZE
        );
    } else {
        ensure!(
            op,
            bytes_of(out) == bytes_of(start),
            "output written on {status}"
        );
    }
}

impl Default for Harness {
    fn default() -> Self {
        Self::new()
    }
}

impl Harness {
    /// A harness whose state is all zero, as a C `static gvf_dcf_state` before `gvf_dcf_init`.
    pub fn new() -> Self {
        Harness {
            // SAFETY: all-zero bytes are a valid (uninitialised) gvf_dcf_state.
            state: unsafe { std::mem::zeroed() },
            model: None,
            known_uninit: true,
            clock: 0,
            scratch: Box::new(Scratch([SENTINEL; 512])),
            // SAFETY: all-zero bytes are a valid gvf_dcf_wind_estimator (plain data).
            estimator: unsafe { std::mem::zeroed() },
            estimator_model: EstimatorModel::ZEROED,
            #[cfg(test)]
            seen: Default::default(),
        }
    }

    /// Makes the harness's wind estimator hold `bytes` (an estimator overwritten by hand; the
    /// rest, if `bytes` is short, stays zero): only the model-free checks apply to it until a
    /// successful `gvf_dcf_wind_estimator_init`.
    pub fn with_raw_estimator(mut self, bytes: &[u8]) -> Self {
        let n = bytes.len().min(size_of::<WindEstimator>());
        // SAFETY: any byte pattern is a valid gvf_dcf_wind_estimator (plain data); n is within it.
        unsafe {
            std::ptr::copy_nonoverlapping(
                bytes.as_ptr(),
                (&mut self.estimator as *mut WindEstimator).cast::<u8>(),
                n,
            );
        }
        self.estimator_model = EstimatorModel::UNKNOWN;
        self
    }

    /// A harness whose state holds `bytes` (a corrupted or foreign state); with `magic` its first
    /// four bytes say "initialised", so that the calls get past that check.
    pub fn with_raw_state(bytes: &[u8], magic: bool) -> Self {
        let mut h = Self::new();
        let n = bytes.len().min(size_of::<State>());
        // SAFETY: any byte pattern is a valid gvf_dcf_state (plain data); n is within it.
        unsafe {
            std::ptr::copy_nonoverlapping(
                bytes.as_ptr(),
                (&mut h.state as *mut State).cast::<u8>(),
                n,
            );
        }
        if magic {
            let tag = 0x4756_4644u32.to_ne_bytes();
            // SAFETY: the first four bytes of the state are its u32 magic.
            unsafe {
                std::ptr::copy_nonoverlapping(
                    tag.as_ptr(),
                    (&mut h.state as *mut State).cast::<u8>(),
                    4,
                );
            }
        }
        h.known_uninit = false;
        h
    }

    /// Runs every call of `data` (at most `limit`).
    pub fn run_bytes(&mut self, data: &[u8], limit: usize) {
        for op in decode_ops(data, limit) {
            self.run(&op);
        }
    }

    fn own_id(&self) -> u8 {
        self.model.as_ref().map_or(1, |m| m.own_id)
    }

    fn resolve(&self, id: Id) -> u8 {
        match id {
            Id::Small(n) => n,
            Id::Own => self.own_id(),
            Id::Raw(n) => n,
        }
    }

    fn time(&mut self, t: Time) -> u32 {
        match t {
            Time::Same => self.clock,
            Time::Advance(d) => {
                self.clock = self.clock.wrapping_add(u32::from(d));
                self.clock
            }
            Time::Back(d) => self.clock.wrapping_sub(u32::from(d)),
            Time::Set(v) => {
                self.clock = v;
                v
            }
            Time::NearWrap(d) => {
                self.clock = u32::MAX - u32::from(d);
                self.clock
            }
        }
    }

    fn state_ptr(&mut self, p: Ptr) -> *mut State {
        match p {
            Ptr::Valid => &mut self.state,
            Ptr::Null => std::ptr::null_mut(),
            Ptr::Misaligned => self.misaligned(),
        }
    }

    fn misaligned<T>(&mut self) -> *mut T {
        // SAFETY: one byte into a 512-byte buffer; never dereferenced by a correct library.
        unsafe { self.scratch.0.as_mut_ptr().add(1).cast::<T>() }
    }

    /// A pointer to `value` (or NULL, or misaligned) as the call takes it.
    fn arg<T>(&mut self, p: Ptr, value: &mut T) -> *mut T {
        match p {
            Ptr::Valid => value,
            Ptr::Null => std::ptr::null_mut(),
            Ptr::Misaligned => self.misaligned(),
        }
    }

    /// [`Harness::arg`] for a versioned input, with the `struct_size` `buf` says stored in it.
    fn buf_arg<T: Versioned>(&mut self, buf: Buf, value: &mut T) -> *mut T {
        set_struct_size(value, stored_size::<T>(buf));
        self.arg(buf.ptr(), value)
    }

    /// Checks made after every call: the status, the untouched scratch buffer, the pointer and size
    /// rules (the first failing check of `checks` gives its status), and the state left unchanged
    /// by a refusal.
    fn common(&self, op: &Op, status: i32, checks: &[Check], before: &State, mutating: bool) {
        #[cfg(test)]
        {
            let name = format!("{op:?}");
            let name = name.split([' ', '(', '{']).next().unwrap_or_default();
            self.seen.borrow_mut().insert((name.to_string(), status));
        }
        ensure!(
            op,
            DOCUMENTED.contains(&status),
            "undocumented status {status}"
        );
        ensure!(
            op,
            self.scratch.0.iter().all(|&b| b == SENTINEL),
            "wrote through a misaligned pointer"
        );
        match refusal(checks) {
            Some(expected) => ensure!(
                op,
                status == expected,
                "a bad pointer or struct_size gave {status}, expected {expected} (checks {checks:?})"
            ),
            None => ensure!(
                op,
                status != GVF_DCF_STATUS_NULL_POINTER && status != GVF_DCF_STATUS_STRUCT_SIZE,
                "{status} for valid pointers and sizes"
            ),
        }
        if !mutating || status != GVF_DCF_STATUS_OK {
            ensure!(
                op,
                bytes_of(before) == bytes_of(&self.state),
                "state changed although the call {} (status {status})",
                if mutating {
                    "was refused"
                } else {
                    "only reads it"
                }
            );
        }
    }

    /// For calls on the state with valid pointers: NOT_INITIALIZED exactly when it is known to be.
    fn check_init_status(&self, op: &Op, status: i32, ptrs_valid: bool) -> bool {
        if !ptrs_valid {
            return false;
        }
        if self.known_uninit {
            ensure!(
                op,
                status == GVF_DCF_STATUS_NOT_INITIALIZED,
                "uninitialised state gave {status}"
            );
            return false;
        }
        if self.model.is_some() {
            ensure!(
                op,
                status != GVF_DCF_STATUS_NOT_INITIALIZED,
                "initialised state reported NOT_INITIALIZED"
            );
        } else {
            // A raw state: the library's own word on its magic (no call but init changes it).
            let init = self.initialised();
            ensure!(
                op,
                (status == GVF_DCF_STATUS_NOT_INITIALIZED) != init,
                "status {status} on a state get_shape calls {}",
                if init { "initialised" } else { "uninitialised" }
            );
        }
        self.model.is_some()
    }

    /// `true` when the library takes the state for initialised (its magic: `get_shape` reads it).
    fn initialised(&self) -> bool {
        let mut kind: u32 = sentinel();
        // SAFETY: valid pointers to live values.
        unsafe { gvf_dcf_get_shape(&self.state, &mut kind) != GVF_DCF_STATUS_NOT_INITIALIZED }
    }

    /// Checks the whole model against what the library reports (after every call, in model mode).
    fn verify_model(&mut self, op: &Op) {
        let Some(model) = self.model.clone() else {
            return;
        };
        let before = self.state;
        let mut config: Config = out_value(Buf::OK);
        // SAFETY: valid pointers to live values.
        let st = unsafe { gvf_dcf_get_config(&self.state, &mut config) };
        ensure!(op, st == GVF_DCF_STATUS_OK, "get_config gave {st}");
        ensure!(
            op,
            config.struct_size == Config::STRUCT_SIZE,
            "get_config wrote struct_size {}",
            config.struct_size
        );
        ensure!(
            op,
            config_bits(&config) == config_bits(&model.config),
            "config {config:?}, expected {:?}",
            model.config
        );
        ensure!(
            op,
            config_valid(&config),
            "stored config invalid {config:?}"
        );
        let mut count: u8 = SENTINEL;
        // SAFETY: valid pointers to live values.
        let st = unsafe { gvf_dcf_neighbor_count(&self.state, &mut count) };
        ensure!(op, st == GVF_DCF_STATUS_OK, "neighbor_count gave {st}");
        let n = model.neighbors.len();
        ensure!(
            op,
            usize::from(count) == n,
            "{count} neighbours, expected {n}"
        );
        ensure!(
            op,
            count as u32 <= config.max_neighbors,
            "{count} neighbours over max_neighbors {}",
            config.max_neighbors
        );
        if n > 0 {
            ensure!(
                op,
                confinement(model.shape.inner_factor(), &config, n) != Some(false),
                "inner(r - pi k N) = {} < 1 m with {n} neighbours ({:?})",
                model.shape.inner_factor() * inner_radius(&config, n),
                model.shape
            );
        }
        let mut shape: u32 = sentinel();
        // SAFETY: valid pointers to live values.
        let st = unsafe { gvf_dcf_get_shape(&self.state, &mut shape) };
        ensure!(
            op,
            st == GVF_DCF_STATUS_OK && shape == model.shape.kind(),
            "get_shape gave {st} and shape {shape}, expected {}",
            model.shape.kind()
        );
        self.verify_wind_model(op, &model);
        ensure!(
            op,
            bytes_of(&before) == bytes_of(&self.state),
            "a read changed the state"
        );
    }

    /// Makes one call and checks its contract.
    pub fn run(&mut self, op: &Op) {
        self.run_unverified(op);
        self.verify_model(op);
    }

    #[allow(clippy::too_many_lines)]
    fn run_unverified(&mut self, op: &Op) {
        let before = self.state;
        match *op {
            Op::Init {
                state,
                own,
                config,
                config_ptr,
            } => {
                let own = self.resolve(own);
                let mut c = config.to_config();
                let sp = self.state_ptr(state);
                let cp = self.buf_arg(config_ptr, &mut c);
                // SAFETY: valid, NULL or misaligned pointers: the library checks them.
                let st = unsafe { gvf_dcf_init(sp, own, cp) };
                let checks = [
                    Check::Ptr(state),
                    Check::Ptr(config_ptr.ptr()),
                    Check::Size(size_ok::<Config>(config_ptr)),
                ];
                self.common(op, st, &checks, &before, true);
                if refusal(&checks).is_some() {
                    return;
                }
                let valid = config_valid(&c);
                if own != 0 && valid {
                    ensure!(op, st == GVF_DCF_STATUS_OK, "valid init refused: {st}");
                } else {
                    ensure!(op, st != GVF_DCF_STATUS_OK, "invalid init accepted");
                    if own != 0 {
                        let expected = if config_finite(&c) {
                            GVF_DCF_STATUS_INVALID_CONFIG
                        } else {
                            GVF_DCF_STATUS_NOT_FINITE
                        };
                        ensure!(op, st == expected, "init gave {st}, expected {expected}");
                    } else if valid {
                        ensure!(op, st == GVF_DCF_STATUS_INVALID_ID, "own id 0 gave {st}");
                    }
                }
                if st == GVF_DCF_STATUS_OK {
                    // A new state flies circles without wind, latency or gate, whatever the old
                    // one did.
                    self.model = Some(Model::new(own, c));
                    self.known_uninit = false;
                }
            }
            Op::SetConfig {
                state,
                config,
                config_ptr,
            } => {
                let mut c = config.to_config();
                let sp = self.state_ptr(state);
                let cp = self.buf_arg(config_ptr, &mut c);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_set_config(sp, cp) };
                let checks = [
                    Check::Ptr(state),
                    Check::Ptr(config_ptr.ptr()),
                    Check::Size(size_ok::<Config>(config_ptr)),
                ];
                self.common(op, st, &checks, &before, true);
                if !self.check_init_status(op, st, refusal(&checks).is_none()) {
                    return;
                }
                let Some(model) = self.model.as_mut() else {
                    return;
                };
                let n = model.neighbors.len();
                if !config_valid(&c) {
                    let expected = if config_finite(&c) {
                        GVF_DCF_STATUS_INVALID_CONFIG
                    } else {
                        GVF_DCF_STATUS_NOT_FINITE
                    };
                    ensure!(
                        op,
                        st == expected,
                        "set_config gave {st}, expected {expected}"
                    );
                } else {
                    // The order of State::set_config: the table's size, the link latency within
                    // the timeout, the nominal member of the state's shape, then the confinement
                    // on it.
                    let f = model.shape.inner_factor();
                    let expected = outcomes(&[
                        (
                            Some(n <= c.max_neighbors as usize),
                            GVF_DCF_STATUS_TABLE_FULL,
                        ),
                        (
                            Some(c.timeout_ms >= model.latency_ms),
                            GVF_DCF_STATUS_INVALID_CONFIG,
                        ),
                        (
                            nominal_flyable(f, c.radius_m),
                            GVF_DCF_STATUS_INVALID_CONFIG,
                        ),
                        (confinement(f, &c, n), GVF_DCF_STATUS_CONFINEMENT),
                    ]);
                    ensure!(
                        op,
                        expected.contains(&st),
                        "set_config with {n} neighbours on {:?} gave {st}, expected {expected:?}",
                        model.shape
                    );
                }
                if st == GVF_DCF_STATUS_OK {
                    model.config = c;
                }
            }
            Op::GetConfig { state, out } => {
                let mut o: Config = out_value(out);
                let start = o;
                let sp = self.state_ptr(state);
                let op_ = self.arg(out.ptr(), &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_get_config(sp, op_) };
                let checks = [
                    Check::Ptr(out.ptr()),
                    Check::Size(size_ok::<Config>(out)),
                    Check::Ptr(state),
                ];
                self.common(op, st, &checks, &before, false);
                check_out(op, st, &o, &start);
                if self.check_init_status(op, st, refusal(&checks).is_none()) {
                    ensure!(op, st == GVF_DCF_STATUS_OK, "get_config gave {st}");
                }
            }
            Op::Register { state, id, sigma } => {
                let id = self.resolve(id);
                let sp = self.state_ptr(state);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_register_neighbor(sp, id, sigma.0) };
                self.common(op, st, &[Check::Ptr(state)], &before, true);
                if self.check_init_status(op, st, state == Ptr::Valid) {
                    self.check_register(op, st, id, sigma.0);
                }
            }
            Op::Clear { state } => {
                let sp = self.state_ptr(state);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_clear_neighbors(sp) };
                self.common(op, st, &[Check::Ptr(state)], &before, true);
                if self.check_init_status(op, st, state == Ptr::Valid) {
                    ensure!(op, st == GVF_DCF_STATUS_OK, "clear gave {st}");
                    if let Some(m) = self.model.as_mut() {
                        m.neighbors.clear();
                    }
                }
            }
            Op::RegTable {
                state,
                ac,
                nei,
                sigma,
            } => {
                let (ac, nei) = (self.resolve(ac), self.resolve(nei));
                let sp = self.state_ptr(state);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_handle_reg_table(sp, ac, nei, sigma) };
                self.common(op, st, &[Check::Ptr(state)], &before, true);
                if self.check_init_status(op, st, state == Ptr::Valid) {
                    if ac != self.own_id() {
                        ensure!(op, st == GVF_DCF_STATUS_NOT_ADDRESSED, "gave {st}");
                    } else if nei == 0 {
                        ensure!(op, st == GVF_DCF_STATUS_OK, "clearing gave {st}");
                        if let Some(m) = self.model.as_mut() {
                            m.neighbors.clear();
                        }
                    } else {
                        let sigma_rad = f32::from(sigma) * (PI / 1800.0);
                        self.check_register(op, st, nei, sigma_rad);
                    }
                }
            }
            Op::Receive {
                state,
                id,
                theta,
                time,
            } => {
                let id = self.resolve(id);
                let now = self.time(time);
                let sp = self.state_ptr(state);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_receive_phase(sp, id, theta.0, now) };
                self.common(op, st, &[Check::Ptr(state)], &before, true);
                if self.check_init_status(op, st, state == Ptr::Valid) {
                    let m = self.model.as_mut().expect("model mode");
                    // Aged by the link latency: measured that long before it arrived.
                    let measured = now.wrapping_sub(m.latency_ms);
                    let slot = m.neighbors.iter_mut().find(|n| id != 0 && n.id == id);
                    match (theta.0.is_finite(), slot) {
                        (true, Some(slot)) => {
                            ensure!(op, st == GVF_DCF_STATUS_OK, "phase refused: {st}");
                            slot.received = Some(measured);
                            slot.gated = 0;
                        }
                        (true, None) => {
                            ensure!(op, st == GVF_DCF_STATUS_UNKNOWN_NEIGHBOR, "gave {st}")
                        }
                        (false, Some(_)) => {
                            ensure!(op, st == GVF_DCF_STATUS_NOT_FINITE, "gave {st}")
                        }
                        (false, None) => ensure!(
                            op,
                            st == GVF_DCF_STATUS_NOT_FINITE
                                || st == GVF_DCF_STATUS_UNKNOWN_NEIGHBOR,
                            "gave {st}"
                        ),
                    }
                }
            }
            Op::Step(args) | Op::StepEllipse(args) | Op::StepWind(args) => {
                let TickArgs {
                    state,
                    vehicle,
                    cx,
                    cy,
                    time,
                    input_ptr,
                    out,
                } = args;
                let kind = match op {
                    Op::Step(_) => TickKind::Circle,
                    Op::StepEllipse(_) => TickKind::Ellipse,
                    _ => TickKind::Wind,
                };
                let (shape, tick) = (kind.shape(), kind.function());
                // The wind tick without a wind (none set, a bound of 0, an airspeed below 1 m/s;
                // as the library says, which the model checks) must be the plain tick bit for bit,
                // refusals included: made first on the same arguments, into a copy of the output.
                let plain_twin = kind == TickKind::Wind
                    && match self.read_wind() {
                        Some((_, active)) => active == 0,
                        None => !self.initialised(),
                    };
                let now = self.time(time);
                let mut input = TickInput {
                    vehicle: vehicle.to_vehicle(),
                    center_east_m: cx.0,
                    center_north_m: cy.0,
                    now_ms: now,
                    ..TickInput::default()
                };
                let mut o: TickOutput = out_value(out);
                let start = o;
                let mut twin = o;
                let sp = self.state_ptr(state);
                let ip = self.buf_arg(input_ptr, &mut input);
                let twin_status = if plain_twin {
                    let tp = self.arg(out.ptr(), &mut twin);
                    // SAFETY: as above.
                    Some(unsafe { gvf_dcf_step(sp, ip, tp) })
                } else {
                    None
                };
                let op_ = self.arg(out.ptr(), &mut o);
                // SAFETY: as above.
                let st = unsafe { tick(sp, ip, op_) };
                if let Some(twin_status) = twin_status {
                    ensure!(
                        op,
                        twin_status == st && bytes_of(&twin) == bytes_of(&o),
                        "the wind tick without a wind gave {st} and {o:?}, the plain tick \
                         {twin_status} and {twin:?}"
                    );
                }
                // The three pointers at once, then both sizes.
                let checks = [
                    Check::Ptr(state),
                    Check::Ptr(input_ptr.ptr()),
                    Check::Ptr(out.ptr()),
                    Check::Size(size_ok::<TickInput>(input_ptr)),
                    Check::Size(size_ok::<TickOutput>(out)),
                ];
                self.common(op, st, &checks, &before, false);
                check_out(op, st, &o, &start);
                let valid_ptrs = refusal(&checks).is_none();
                let in_range = vehicle.in_range() && center_valid(cx.0, cy.0);
                if valid_ptrs && !self.known_uninit {
                    self.check_tick_status(op, st, shape, in_range);
                } else {
                    self.check_init_status(op, st, valid_ptrs);
                }
                if written(st) {
                    self.check_step_output(op, st, &input, &o, kind);
                }
            }
            Op::Count { state, out } => {
                // A `uint8_t *` cannot be misaligned: one byte into the scratch buffer is valid.
                let out = if out == Ptr::Misaligned {
                    Ptr::Valid
                } else {
                    out
                };
                let mut o: u8 = SENTINEL;
                let sp = self.state_ptr(state);
                let op_ = self.arg(out, &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_neighbor_count(sp, op_) };
                self.common(
                    op,
                    st,
                    &[Check::Ptr(out), Check::Ptr(state)],
                    &before,
                    false,
                );
                if !written(st) {
                    ensure!(op, o == SENTINEL, "output written on {st}");
                }
                if self.check_init_status(op, st, state == Ptr::Valid && out == Ptr::Valid) {
                    ensure!(op, st == GVF_DCF_STATUS_OK, "count gave {st}");
                }
                if st == GVF_DCF_STATUS_OK {
                    ensure!(op, usize::from(o) <= MAX_NEIGHBORS, "count {o}");
                }
            }
            Op::GetNeighbor {
                state,
                index,
                time,
                out,
            } => {
                let now = self.time(time);
                let mut o: NeighborInfo = out_value(out);
                let start = o;
                let sp = self.state_ptr(state);
                let op_ = self.arg(out.ptr(), &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_get_neighbor(sp, index.0, now, op_) };
                let checks = [
                    Check::Ptr(out.ptr()),
                    Check::Size(size_ok::<NeighborInfo>(out)),
                    Check::Ptr(state),
                ];
                self.common(op, st, &checks, &before, false);
                check_out(op, st, &o, &start);
                if self.check_init_status(op, st, refusal(&checks).is_none()) {
                    let m = self.model.as_ref().expect("model mode");
                    let i = index.0 as usize;
                    if i >= MAX_NEIGHBORS {
                        ensure!(op, st == GVF_DCF_STATUS_OUT_OF_RANGE, "gave {st}");
                    } else if let Some(&Nbr { id, received, .. }) = m.neighbors.get(i) {
                        ensure!(op, st == GVF_DCF_STATUS_OK, "gave {st}");
                        ensure!(op, o.id == id, "slot {i} holds {}, expected {id}", o.id);
                        let age = received.map_or(u32::MAX, |r| now.wrapping_sub(r));
                        ensure!(
                            op,
                            o.has_phase == u8::from(received.is_some()) && o.age_ms == age,
                            "info {o:?}, expected age {age}"
                        );
                        if received.is_none() {
                            ensure!(op, o.theta_rad == 0.0, "theta before any phase {o:?}");
                        }
                    } else {
                        ensure!(op, st == GVF_DCF_STATUS_EMPTY_SLOT, "gave {st}");
                    }
                }
                if st == GVF_DCF_STATUS_OK {
                    ensure!(
                        op,
                        o.id != 0 && o.has_phase <= 1 && o.reserved == [0; 2],
                        "bad info {o:?}"
                    );
                    // A slot with non-finite angles (a corrupted table) is refused.
                    ensure!(
                        op,
                        o.sigma_rad.is_finite() && o.theta_rad.is_finite(),
                        "bad info {o:?}"
                    );
                    if self.model.is_some() {
                        ensure!(
                            op,
                            angle_ok(o.sigma_rad) && angle_ok(o.theta_rad),
                            "bad info {o:?}"
                        );
                    }
                }
            }
            Op::Circle {
                params,
                params_ptr,
                cx,
                cy,
                radius,
                vehicle,
                vehicle_ptr,
                out,
            } => {
                let mut p = params.to_params();
                let mut v = vehicle.to_vehicle();
                let mut o: GvfOutput = out_value(out);
                let start = o;
                let pp = self.buf_arg(params_ptr, &mut p);
                let vp = self.arg(vehicle_ptr, &mut v);
                let op_ = self.arg(out.ptr(), &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_gvf_circle(pp, cx.0, cy.0, radius.0, vp, op_) };
                let checks = [
                    Check::Ptr(out.ptr()),
                    Check::Size(size_ok::<GvfOutput>(out)),
                    Check::Ptr(params_ptr.ptr()),
                    Check::Size(size_ok::<GvfParams>(params_ptr)),
                    Check::Ptr(vehicle_ptr),
                ];
                self.common(op, st, &checks, &before, false);
                check_out(op, st, &o, &start);
                let valid_ptrs = refusal(&checks).is_none();
                let valid = gvf_params_valid(&p)
                    && center_valid(cx.0, cy.0)
                    && in_range(radius.0, 1.0, 10_000.0)
                    && vehicle.in_range();
                if valid_ptrs {
                    ensure!(op, valid == written(st), "valid {valid} but status {st}");
                }
                if written(st) {
                    check_gvf_output(op, st, &o, p.roll_max_rad);
                }
            }
            Op::Ellipse {
                params,
                params_ptr,
                ellipse,
                ellipse_ptr,
                vehicle,
                vehicle_ptr,
                out,
            } => {
                let mut p = params.to_params();
                let mut e = EllipseParams {
                    center_east_m: ellipse.cx.0,
                    center_north_m: ellipse.cy.0,
                    a_m: ellipse.a.0,
                    b_m: ellipse.b.0,
                    alpha_rad: ellipse.alpha.0,
                    ..EllipseParams::default()
                };
                let mut v = vehicle.to_vehicle();
                let mut o: GvfOutput = out_value(out);
                let start = o;
                let pp = self.buf_arg(params_ptr, &mut p);
                let ep = self.buf_arg(ellipse_ptr, &mut e);
                let vp = self.arg(vehicle_ptr, &mut v);
                let op_ = self.arg(out.ptr(), &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_gvf_ellipse(pp, ep, vp, op_) };
                let checks = [
                    Check::Ptr(out.ptr()),
                    Check::Size(size_ok::<GvfOutput>(out)),
                    Check::Ptr(params_ptr.ptr()),
                    Check::Size(size_ok::<GvfParams>(params_ptr)),
                    Check::Ptr(ellipse_ptr.ptr()),
                    Check::Size(size_ok::<EllipseParams>(ellipse_ptr)),
                    Check::Ptr(vehicle_ptr),
                ];
                self.common(op, st, &checks, &before, false);
                check_out(op, st, &o, &start);
                let valid = gvf_params_valid(&p)
                    && center_valid(e.center_east_m, e.center_north_m)
                    && in_range(e.a_m, 1.0, 10_000.0)
                    && in_range(e.b_m, 1.0, 10_000.0)
                    && e.alpha_rad.is_finite()
                    && vehicle.in_range();
                if refusal(&checks).is_none() {
                    ensure!(op, valid == written(st), "valid {valid} but status {st}");
                }
                if written(st) {
                    check_gvf_output(op, st, &o, p.roll_max_rad);
                }
            }
            Op::Confinement {
                config,
                config_ptr,
                neighbors,
                out,
            } => {
                let mut c = config.to_config();
                let mut o: f32 = sentinel();
                let cp = self.buf_arg(config_ptr, &mut c);
                let op_ = self.arg(out, &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_confinement_radius(cp, neighbors.0, op_) };
                let checks = [
                    Check::Ptr(out),
                    Check::Ptr(config_ptr.ptr()),
                    Check::Size(size_ok::<Config>(config_ptr)),
                ];
                self.common(op, st, &checks, &before, false);
                if !written(st) {
                    ensure!(op, is_sentinel(&o), "output written on {st}");
                }
                if refusal(&checks).is_none() {
                    let valid = config_valid(&c) && neighbors.0 as usize <= MAX_NEIGHBORS;
                    ensure!(
                        op,
                        valid == (st == GVF_DCF_STATUS_OK),
                        "valid {valid}, status {st}"
                    );
                }
                if st == GVF_DCF_STATUS_OK {
                    let expected = f64::from(c.radius_m)
                        + std::f64::consts::PI * f64::from(c.gain_k) * f64::from(neighbors.0);
                    ensure!(
                        op,
                        o.is_finite() && (f64::from(o) - expected).abs() <= tol(expected),
                        "confinement radius {o}, expected {expected}"
                    );
                }
                ensure!(
                    op,
                    st != GVF_DCF_STATUS_DEGENERATE,
                    "DEGENERATE from confinement_radius"
                );
            }
            Op::Velocity {
                speed,
                course,
                east_out,
                north_out,
            } => {
                let (mut e, mut n): (f32, f32) = (sentinel(), sentinel());
                let ep = self.arg(east_out, &mut e);
                let np = self.arg(north_out, &mut n);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_velocity_from_course(speed.0, course.0, ep, np) };
                self.common(
                    op,
                    st,
                    &[Check::Ptr(east_out), Check::Ptr(north_out)],
                    &before,
                    false,
                );
                if st != GVF_DCF_STATUS_OK {
                    ensure!(
                        op,
                        is_sentinel(&e) && is_sentinel(&n),
                        "output written on {st}"
                    );
                }
                if east_out == Ptr::Valid && north_out == Ptr::Valid {
                    let finite = speed.0.is_finite() && course.0.is_finite();
                    let expected = if finite {
                        GVF_DCF_STATUS_OK
                    } else {
                        GVF_DCF_STATUS_NOT_FINITE
                    };
                    ensure!(op, st == expected, "gave {st}, expected {expected}");
                }
                if st == GVF_DCF_STATUS_OK {
                    let (ef, nf, sf) = (f64::from(e), f64::from(n), f64::from(speed.0));
                    ensure!(op, e.is_finite() && n.is_finite(), "non-finite velocity");
                    ensure!(
                        op,
                        ((ef * ef + nf * nf).sqrt() - sf.abs()).abs() <= 1e-5 * sf.abs() + 1e-30,
                        "|({e}, {n})| is not the speed {}",
                        speed.0
                    );
                }
            }
            Op::SetEllipse { state, a, b, alpha } => {
                let (a_m, b_m, alpha_rad) = (a.0, b.value(a.0), alpha.0);
                let sp = self.state_ptr(state);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_set_ellipse(sp, a_m, b_m, alpha_rad) };
                self.common(op, st, &[Check::Ptr(state)], &before, true);
                if !self.check_init_status(op, st, state == Ptr::Valid) {
                    if st == GVF_DCF_STATUS_OK {
                        self.check_shape_set(op, SHAPE_ELLIPSE, a_m);
                    }
                    return;
                }
                let m = self.model.as_mut().expect("model mode");
                let n = m.neighbors.len();
                let aspect = f64::from(b_m) / f64::from(a_m);
                let f = aspect.min(1.0);
                let sized = Config {
                    radius_m: a_m,
                    ..m.config
                };
                // The order of gvf_dcf_set_ellipse, then State::set_shape and check_shape.
                let expected = outcomes(&[
                    (
                        Some(a_m.is_finite() && b_m.is_finite() && alpha_rad.is_finite()),
                        GVF_DCF_STATUS_NOT_FINITE,
                    ),
                    (
                        Some(in_range(a_m, 1.0, 10_000.0) && in_range(b_m, 1.0, 10_000.0)),
                        GVF_DCF_STATUS_INVALID_CONFIG,
                    ),
                    (aspect_ok(aspect), GVF_DCF_STATUS_INVALID_CONFIG),
                    (nominal_flyable(f, a_m), GVF_DCF_STATUS_INVALID_CONFIG),
                    (confinement(f, &sized, n), GVF_DCF_STATUS_CONFINEMENT),
                ]);
                ensure!(
                    op,
                    expected.contains(&st),
                    "set_ellipse({a_m}, {b_m}, {alpha_rad}) with {n} neighbours (k {}) gave {st}, \
                     expected {expected:?}",
                    m.config.gain_k
                );
                if st == GVF_DCF_STATUS_OK {
                    m.config.radius_m = a_m;
                    m.shape = ShapeModel::Ellipse(Rc::new(EllipseModel::new(aspect, alpha_rad)));
                }
            }
            Op::SetCircle { state, radius } => {
                let r = radius.0;
                let sp = self.state_ptr(state);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_set_circle(sp, r) };
                self.common(op, st, &[Check::Ptr(state)], &before, true);
                if !self.check_init_status(op, st, state == Ptr::Valid) {
                    if st == GVF_DCF_STATUS_OK {
                        self.check_shape_set(op, SHAPE_CIRCLE, r);
                    }
                    return;
                }
                let m = self.model.as_mut().expect("model mode");
                let n = m.neighbors.len();
                let sized = Config {
                    radius_m: r,
                    ..m.config
                };
                // The order of State::set_shape: the configuration with the new size, then the
                // confinement on the circle (the nominal circle is flyable once r >= 1 m).
                let expected = outcomes(&[
                    (Some(r.is_finite()), GVF_DCF_STATUS_NOT_FINITE),
                    (
                        Some(in_range(r, 1.0, 10_000.0)),
                        GVF_DCF_STATUS_INVALID_CONFIG,
                    ),
                    (confinement(1.0, &sized, n), GVF_DCF_STATUS_CONFINEMENT),
                ]);
                ensure!(
                    op,
                    expected.contains(&st),
                    "set_circle({r}) with {n} neighbours (k {}) gave {st}, expected {expected:?}",
                    m.config.gain_k
                );
                if st == GVF_DCF_STATUS_OK {
                    m.config.radius_m = r;
                    m.shape = ShapeModel::Circle;
                }
            }
            Op::GetShape { state, out } => {
                let mut o: u32 = sentinel();
                let sp = self.state_ptr(state);
                let op_ = self.arg(out, &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_get_shape(sp, op_) };
                let checks = [Check::Ptr(out), Check::Ptr(state)];
                self.common(op, st, &checks, &before, false);
                if st != GVF_DCF_STATUS_OK {
                    ensure!(op, is_sentinel(&o), "output written on {st}");
                }
                ensure!(
                    op,
                    [
                        GVF_DCF_STATUS_OK,
                        GVF_DCF_STATUS_NULL_POINTER,
                        GVF_DCF_STATUS_NOT_INITIALIZED
                    ]
                    .contains(&st),
                    "get_shape gave {st}"
                );
                if self.check_init_status(op, st, refusal(&checks).is_none()) {
                    let kind = self.model.as_ref().expect("model mode").shape.kind();
                    ensure!(
                        op,
                        st == GVF_DCF_STATUS_OK && o == kind,
                        "get_shape gave {st} and {o}, expected {kind}"
                    );
                }
                if st == GVF_DCF_STATUS_OK {
                    ensure!(
                        op,
                        o == SHAPE_CIRCLE || o == SHAPE_ELLIPSE,
                        "undocumented shape {o}"
                    );
                }
            }
            Op::StateConfinement {
                state,
                neighbors,
                out,
            } => {
                let mut o: f32 = sentinel();
                let sp = self.state_ptr(state);
                let op_ = self.arg(out, &mut o);
                // SAFETY: as above.
                let st = unsafe { gvf_dcf_get_confinement_radius(sp, neighbors.0, op_) };
                let checks = [Check::Ptr(out), Check::Ptr(state)];
                self.common(op, st, &checks, &before, false);
                if st != GVF_DCF_STATUS_OK {
                    ensure!(op, is_sentinel(&o), "output written on {st}");
                }
                ensure!(
                    op,
                    [
                        GVF_DCF_STATUS_OK,
                        GVF_DCF_STATUS_NULL_POINTER,
                        GVF_DCF_STATUS_NOT_INITIALIZED,
                        GVF_DCF_STATUS_OUT_OF_RANGE
                    ]
                    .contains(&st),
                    "get_confinement_radius gave {st}"
                );
                let n = neighbors.0 as usize;
                if st == GVF_DCF_STATUS_OK {
                    ensure!(op, n <= MAX_NEIGHBORS, "{n} neighbours accepted");
                }
                let model = if self.check_init_status(op, st, refusal(&checks).is_none()) {
                    let m = self.model.as_ref().expect("model mode");
                    let expected = if n > MAX_NEIGHBORS {
                        GVF_DCF_STATUS_OUT_OF_RANGE
                    } else {
                        GVF_DCF_STATUS_OK
                    };
                    ensure!(op, st == expected, "gave {st}, expected {expected}");
                    // Circles move across the wind by up to the bound: the disc grows by 1 + it.
                    let wind = match m.shape {
                        ShapeModel::Circle => 1.0 + f64::from(m.wind_bound),
                        ShapeModel::Ellipse(_) => 1.0,
                    };
                    Some(m.shape.outer_factor() * wind)
                } else {
                    None
                };
                if st == GVF_DCF_STATUS_OK {
                    // Without a model: a valid configuration on a state not flying ellipses is
                    // the circle's disc, grown by 1 + the wind bound the state holds.
                    let factor = model.or_else(|| {
                        let (config, shape) = self.read_config_and_shape()?;
                        let mut bound: f32 = sentinel();
                        // SAFETY: valid pointers to live values.
                        let gb = unsafe { gvf_dcf_get_wind_bound(&self.state, &mut bound) };
                        (config_valid(&config) && shape == SHAPE_CIRCLE && gb == GVF_DCF_STATUS_OK)
                            .then_some(1.0 + f64::from(bound))
                    });
                    if let Some(factor) = factor {
                        let mut config: Config = out_value(Buf::OK);
                        // SAFETY: valid pointers to live values.
                        let gc = unsafe { gvf_dcf_get_config(&self.state, &mut config) };
                        ensure!(op, gc == GVF_DCF_STATUS_OK, "get_config gave {gc}");
                        let expected = factor
                            * (f64::from(config.radius_m)
                                + std::f64::consts::PI * f64::from(config.gain_k) * n as f64);
                        ensure!(
                            op,
                            o.is_finite() && (f64::from(o) - expected).abs() <= tol(expected),
                            "confinement radius {o}, expected {expected}"
                        );
                    }
                }
            }
            Op::StatusName { status } => {
                let s = status.0 as i32;
                let name = gvf_dcf_status_name(s);
                ensure!(op, !name.is_null(), "NULL name");
                // SAFETY: documented as a static NUL-terminated string.
                let name = unsafe { CStr::from_ptr(name) }
                    .to_str()
                    .expect("ASCII name");
                ensure!(op, name.starts_with("GVF_DCF_STATUS_"), "name {name}");
                ensure!(
                    op,
                    DOCUMENTED.contains(&s) == (name != "GVF_DCF_STATUS_UNKNOWN"),
                    "status {s} named {name}"
                );
            }
            Op::InitStruct { kind, out } => match kind {
                Kind::Config => {
                    if let Some(c) = self.init_struct(op, out, gvf_dcf_config_default, &before) {
                        ensure!(op, config_valid(&c), "default config invalid {c:?}");
                    }
                }
                Kind::GvfParams => {
                    let p = self.init_struct(op, out, gvf_dcf_gvf_params_default, &before);
                    if let Some(p) = p {
                        ensure!(op, gvf_params_valid(&p), "default params invalid {p:?}");
                    }
                }
                Kind::Ellipse => self.init_zeroed(op, out, gvf_dcf_ellipse_init, &before, |_| {}),
                Kind::TickInput => {
                    self.init_zeroed(op, out, gvf_dcf_tick_input_init, &before, |_| {})
                }
                // The tracker's output inside the tick's carries its own size.
                Kind::TickOutput => {
                    self.init_zeroed(op, out, gvf_dcf_tick_output_init, &before, |o| {
                        o.gvf.struct_size = GvfOutput::STRUCT_SIZE;
                    })
                }
                Kind::GvfOutput => {
                    self.init_zeroed(op, out, gvf_dcf_gvf_output_init, &before, |_| {})
                }
                Kind::NeighborInfo => {
                    self.init_zeroed(op, out, gvf_dcf_neighbor_info_init, &before, |_| {})
                }
                // No wind, the airspeed unknown (0).
                Kind::Wind => self.init_zeroed(op, out, gvf_dcf_wind_init, &before, |_| {}),
            },
            Op::SetWind { .. }
            | Op::GetWind { .. }
            | Op::SetWindBound { .. }
            | Op::GetWindBound { .. }
            | Op::SetLink { .. }
            | Op::GetLink { .. }
            | Op::ReceiveGated { .. }
            | Op::EstimatorInit { .. }
            | Op::EstimatorUpdate { .. }
            | Op::EstimatorGet { .. }
            | Op::EstimatorLap(_)
            | Op::GetWindCenter { .. } => self.run_wind(op, &before),
        }
    }

    /// A `gvf_dcf_*_init` / `_default` call on a struct of sentinel bytes (its `struct_size` too:
    /// the call must not read it): NULL or misaligned gives NULL_POINTER and writes nothing; a valid
    /// pointer gives OK and exactly the bytes of `T::default()`, whose `struct_size` is this
    /// version's. Returns what was written.
    fn init_struct<T: Versioned + Default + std::fmt::Debug>(
        &mut self,
        op: &Op,
        out: Ptr,
        init: unsafe extern "C" fn(*mut T) -> gvf_dcf_status,
        before: &State,
    ) -> Option<T> {
        let mut o: T = sentinel();
        let op_ = self.arg(out, &mut o);
        // SAFETY: as in run_unverified.
        let st = unsafe { init(op_) };
        self.common(op, st, &[Check::Ptr(out)], before, false);
        if out != Ptr::Valid {
            ensure!(op, is_sentinel(&o), "output written on {st}");
            return None;
        }
        ensure!(op, st == GVF_DCF_STATUS_OK, "gave {st}");
        let d = T::default();
        ensure!(
            op,
            T::STRUCT_SIZE as usize == size_of::<T>() && d.struct_size() == T::STRUCT_SIZE,
            "T::default() holds struct_size {}, sizeof {}",
            d.struct_size(),
            size_of::<T>()
        );
        ensure!(
            op,
            bytes_of(&o) == bytes_of(&d),
            "wrote {o:?}, not the default {d:?}"
        );
        Some(o)
    }

    /// [`Harness::init_struct`] for a struct documented as "its `struct_size`, every value 0":
    /// zero bytes but the `struct_size` (and those of nested versioned structs, set by `nested`).
    fn init_zeroed<T: Versioned + Default + std::fmt::Debug>(
        &mut self,
        op: &Op,
        out: Ptr,
        init: unsafe extern "C" fn(*mut T) -> gvf_dcf_status,
        before: &State,
        nested: fn(&mut T),
    ) {
        if let Some(o) = self.init_struct(op, out, init, before) {
            // SAFETY: all-zero bytes are a valid value of the ABI's plain-data types.
            let mut expected: T = unsafe { std::mem::zeroed() };
            set_struct_size(&mut expected, T::STRUCT_SIZE);
            nested(&mut expected);
            ensure!(
                op,
                bytes_of(&o) == bytes_of(&expected),
                "not zero but for the sizes: {o:?}"
            );
        }
    }

    /// The expected outcome of registering `id` with `sigma_rad` (a register call or a
    /// `DCF_REG_TABLE`), and the model's update.
    fn check_register(&mut self, op: &Op, st: i32, id: u8, sigma_rad: f32) {
        let Some(m) = self.model.as_mut() else {
            return;
        };
        let bad_id = id == 0 || id == m.own_id;
        let finite = sigma_rad.is_finite();
        let known = m.neighbors.iter().any(|n| n.id == id);
        let n = m.neighbors.len();
        let room = n < (m.config.max_neighbors as usize).min(MAX_NEIGHBORS);
        let expected: &[i32] = match (bad_id, finite) {
            (true, true) => &[GVF_DCF_STATUS_INVALID_ID],
            (true, false) => &[GVF_DCF_STATUS_INVALID_ID, GVF_DCF_STATUS_NOT_FINITE],
            (false, false) => &[GVF_DCF_STATUS_NOT_FINITE],
            (false, true) if known => &[GVF_DCF_STATUS_OK],
            (false, true) => match (room, confinement(m.shape.inner_factor(), &m.config, n + 1)) {
                (true, Some(true)) => &[GVF_DCF_STATUS_OK],
                (true, Some(false)) => &[GVF_DCF_STATUS_CONFINEMENT],
                (true, None) => &[GVF_DCF_STATUS_OK, GVF_DCF_STATUS_CONFINEMENT],
                (false, Some(false) | None) => {
                    &[GVF_DCF_STATUS_TABLE_FULL, GVF_DCF_STATUS_CONFINEMENT]
                }
                (false, Some(true)) => &[GVF_DCF_STATUS_TABLE_FULL],
            },
        };
        ensure!(
            op,
            expected.contains(&st),
            "registering {id} (sigma {sigma_rad}) with {n} neighbours gave {st}, expected {expected:?}"
        );
        if st == GVF_DCF_STATUS_OK && !known {
            m.neighbors.push(Nbr::new(id));
        }
    }

    /// The status of a tick (`shape`: the one its function is for) with valid pointers and sizes
    /// on a state not known to be uninitialised: SHAPE_MISMATCH on a state flying the other shape
    /// (before the inputs are looked at), else written exactly when the inputs are in range.
    fn check_tick_status(&self, op: &Op, st: i32, shape: u32, in_range: bool) {
        if let Some(m) = &self.model {
            let flying = m.shape.kind();
            if flying != shape {
                ensure!(
                    op,
                    st == GVF_DCF_STATUS_SHAPE_MISMATCH,
                    "a tick for shape {shape} on a state flying {flying} gave {st}"
                );
            } else if in_range {
                ensure!(op, written(st), "in-range tick refused: {st}");
            } else {
                ensure!(
                    op,
                    st == GVF_DCF_STATUS_NOT_FINITE || st == GVF_DCF_STATUS_OUT_OF_RANGE,
                    "out-of-range tick gave {st}"
                );
            }
            return;
        }
        // Without a model, the library's own word on the state: uninitialised, or flying which
        // shape (`get_shape` says ellipses exactly when the tick for ellipses passes the shape
        // check; a foreign shape value reads as circles but flies neither).
        let mut kind: u32 = sentinel();
        // SAFETY: valid pointers to live values.
        let gs = unsafe { gvf_dcf_get_shape(&self.state, &mut kind) };
        if gs == GVF_DCF_STATUS_NOT_INITIALIZED {
            ensure!(
                op,
                st == GVF_DCF_STATUS_NOT_INITIALIZED,
                "a tick on a state get_shape calls uninitialised gave {st}"
            );
        } else {
            ensure!(op, gs == GVF_DCF_STATUS_OK, "get_shape gave {gs}");
            ensure!(
                op,
                st != GVF_DCF_STATUS_NOT_INITIALIZED,
                "a tick on a state get_shape reads gave NOT_INITIALIZED"
            );
            if kind != shape {
                ensure!(
                    op,
                    st == GVF_DCF_STATUS_SHAPE_MISMATCH,
                    "a tick for shape {shape} on a state get_shape says flies {kind} gave {st}"
                );
            } else if shape == SHAPE_ELLIPSE {
                ensure!(
                    op,
                    st != GVF_DCF_STATUS_SHAPE_MISMATCH,
                    "SHAPE_MISMATCH on a state flying ellipses"
                );
            }
        }
        if !in_range {
            ensure!(op, !written(st), "out-of-range tick accepted");
        }
    }

    /// After a `set_circle` or `set_ellipse` that succeeded on a state without a model: the state
    /// flies `kind` with nominal size `size_m`.
    fn check_shape_set(&self, op: &Op, kind: u32, size_m: f32) {
        let read = self.read_config_and_shape();
        ensure!(
            op,
            read.is_some_and(|(c, k)| k == kind && c.radius_m.to_bits() == size_m.to_bits()),
            "after setting shape {kind} of size {size_m} the state reads {read:?}"
        );
    }

    /// The configuration and the shape the library reports for the state (`None` if it refuses).
    fn read_config_and_shape(&self) -> Option<(Config, u32)> {
        let mut config: Config = out_value(Buf::OK);
        let mut kind: u32 = sentinel();
        // SAFETY: valid pointers to live values.
        let ok = unsafe {
            gvf_dcf_get_config(&self.state, &mut config) == GVF_DCF_STATUS_OK
                && gvf_dcf_get_shape(&self.state, &mut kind) == GVF_DCF_STATUS_OK
        };
        ok.then_some((config, kind))
    }

    /// The documented properties of a tick's output (`kind`: the tick made; the state flies its
    /// shape since it succeeded).
    fn check_step_output(
        &self,
        op: &Op,
        st: i32,
        input: &TickInput,
        o: &TickOutput,
        kind: TickKind,
    ) {
        // The configuration and the neighbour count, from the library itself (the model, where
        // there is one, has already been checked against them).
        let mut config: Config = out_value(Buf::OK);
        let mut count: u8 = 0;
        // SAFETY: valid pointers to live values.
        let ok = unsafe {
            gvf_dcf_get_config(&self.state, &mut config) == GVF_DCF_STATUS_OK
                && gvf_dcf_neighbor_count(&self.state, &mut count) == GVF_DCF_STATUS_OK
        };
        ensure!(
            op,
            ok,
            "a tick succeeded on a state whose config cannot be read"
        );
        ensure!(
            op,
            o.gvf.struct_size == GvfOutput::STRUCT_SIZE,
            "the tick's gvf output holds struct_size {}",
            o.gvf.struct_size
        );
        ensure!(
            op,
            [o.radius_command_m, o.formation_u_m, o.theta_rad]
                .iter()
                .chain(o.neighbor_error_rad.iter())
                .all(|x| x.is_finite()),
            "non-finite output {o:?}"
        );
        if !config_valid(&config) {
            // Only a corrupted state holds an invalid configuration. The tick checks the fields
            // that bound the command (direction, roll limit) and refuses non-finite results; the
            // rest is not validated per tick, so finiteness and the roll limit are what is promised.
            ensure!(
                op,
                self.model.is_none(),
                "invalid config {config:?} in a model state"
            );
            ensure!(
                op,
                (config.direction == 1 || config.direction == -1)
                    && config.roll_max_rad > 0.0
                    && config.roll_max_rad <= 1.5,
                "a tick succeeded with direction {} and roll limit {}",
                config.direction,
                config.roll_max_rad
            );
            check_gvf_output(op, st, &o.gvf, config.roll_max_rad);
            return;
        }
        check_gvf_output(op, st, &o.gvf, config.roll_max_rad);
        let n = usize::from(count);
        let r = f64::from(config.radius_m);
        let margin = std::f64::consts::PI * f64::from(config.gain_k) * n as f64;
        let rc = f64::from(o.radius_command_m);
        let t = tol(r + margin);
        ensure!(
            op,
            rc >= r - margin - t && rc <= r + margin + t,
            "radius command {rc} outside [{}, {}] (N = {n})",
            r - margin,
            r + margin
        );
        ensure!(op, angle_ok(o.theta_rad), "theta {}", o.theta_rad);
        // A corrupted table with a free slot between neighbours: the tick may stop at the free slot
        // (finding 2 of the fuzz report), so only `<=` holds without the model.
        let count_ok = if self.model.is_some() {
            usize::from(o.neighbor_count) == n
        } else {
            usize::from(o.neighbor_count) <= n
        };
        ensure!(
            op,
            count_ok && o.fresh_count <= o.neighbor_count,
            "counts {} fresh of {} (N = {n})",
            o.fresh_count,
            o.neighbor_count
        );
        ensure!(op, o.reserved == 0, "reserved {:?}", o.reserved);
        ensure!(
            op,
            usize::from(o.neighbor_fresh_mask) < 1 << usize::from(o.neighbor_count),
            "fresh mask {:#x} beyond {} neighbours",
            o.neighbor_fresh_mask,
            o.neighbor_count
        );
        let mut fresh = 0;
        let mut sum = 0.0f64;
        for i in 0..MAX_NEIGHBORS {
            let (e, f) = (
                o.neighbor_error_rad[i],
                o.neighbor_fresh_mask & (1 << i) != 0,
            );
            ensure!(op, angle_ok(e), "error {e} outside (-pi, pi]");
            if f {
                fresh += 1;
                sum += f64::from(e);
                let mut info: NeighborInfo = out_value(Buf::OK);
                // SAFETY: valid pointers to live values.
                let st =
                    unsafe { gvf_dcf_get_neighbor(&self.state, i as u32, input.now_ms, &mut info) };
                ensure!(
                    op,
                    st == GVF_DCF_STATUS_OK && info.age_ms <= config.timeout_ms,
                    "fresh neighbour {i}: status {st}, aged {} ms",
                    info.age_ms
                );
            } else {
                ensure!(op, e == 0.0, "error {e} for a neighbour not used");
            }
        }
        ensure!(op, fresh == o.fresh_count, "fresh flags vs count");
        let s = f64::from(config.direction);
        let u = -s * f64::from(config.gain_k) * sum;
        ensure!(
            op,
            (f64::from(o.formation_u_m) - u).abs() <= tol(margin),
            "u = {}, expected -s k sum(e) = {u}",
            o.formation_u_m
        );
        if let Some(m) = &self.model {
            // Freshness slot by slot; the commanded radius r + u, clamped.
            for i in 0..MAX_NEIGHBORS {
                let received = m.neighbors.get(i).and_then(|n| n.received);
                let age = received.map_or(u32::MAX, |r| input.now_ms.wrapping_sub(r));
                let expect_fresh = received.is_some() && age <= config.timeout_ms;
                let fresh = o.neighbor_fresh_mask & (1 << i) != 0;
                ensure!(
                    op,
                    fresh == expect_fresh,
                    "slot {i} fresh {fresh} expected {expect_fresh}"
                );
            }
            let fresh_margin =
                std::f64::consts::PI * f64::from(config.gain_k) * f64::from(o.fresh_count);
            let clamped =
                (r + f64::from(o.formation_u_m)).clamp(r - fresh_margin, r + fresh_margin);
            ensure!(
                op,
                (rc - clamped).abs() <= t,
                "radius command {rc}, expected clamp(r + u) = {clamped}"
            );
            // The smallest member commanded is flyable: inner(r + u) >= 1 m.
            let inner = m.shape.inner_factor() * rc;
            ensure!(
                op,
                inner >= 1.0 - t,
                "radius command {rc}: its smallest member {inner} is below 1 m ({:?})",
                m.shape
            );
        }
        let v = &input.vehicle;
        if kind == TickKind::Wind && self.check_wind_phase(op, input, o) {
            return;
        }
        if kind == TickKind::Ellipse {
            // The phase on the ellipse (the share of its perimeter), where the model knows it.
            let Some(ShapeModel::Ellipse(e)) = self.model.as_ref().map(|m| &m.shape) else {
                return;
            };
            let east = f64::from(v.position_east_m) - f64::from(input.center_east_m);
            let north = f64::from(v.position_north_m) - f64::from(input.center_north_m);
            if let Some((theta, within)) = e.phase_at(east, north) {
                let d = (theta - f64::from(o.theta_rad)).rem_euclid(std::f64::consts::TAU);
                let d = d.min(std::f64::consts::TAU - d);
                ensure!(
                    op,
                    d <= within,
                    "theta {} vs the perimeter share {theta} (off by {d}, allowed {within})",
                    o.theta_rad
                );
            }
            return;
        }
        let theta = (f64::from(v.position_north_m) - f64::from(input.center_north_m))
            .atan2(f64::from(v.position_east_m) - f64::from(input.center_east_m));
        let d = (theta - f64::from(o.theta_rad)).rem_euclid(std::f64::consts::TAU);
        let d = d.min(std::f64::consts::TAU - d);
        // f32 subtraction of the centre loses up to half an ulp of 100 km: allow for it at the
        // distance the aircraft is from the centre.
        let dist = (f64::from(v.position_north_m) - f64::from(input.center_north_m))
            .hypot(f64::from(v.position_east_m) - f64::from(input.center_east_m));
        ensure!(
            op,
            d <= 1e-5 + 0.02 / dist.max(1e-30),
            "theta {} vs atan2 {theta}",
            o.theta_rad
        );
    }
}

/// The bytes of the state after running `ops` on a fresh harness (for the raw-state seeds).
pub fn state_after(ops: &[Op]) -> Vec<u8> {
    let mut h = Harness::new();
    for op in ops {
        h.run(op);
    }
    bytes_of(&h.state).to_vec()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn encoding_round_trips() {
        for (name, ops) in crate::seeds::all() {
            let bytes = encode_ops(&ops);
            assert_eq!(decode_ops(&bytes, usize::MAX), ops, "seed {name}");
        }
    }

    /// The `raw_state` seeds as `examples/seeds.rs` writes them, through the target's own entry.
    #[test]
    fn raw_states_pass_the_harness() {
        for seed in crate::seeds::raw_states() {
            assert_eq!(seed.state.len(), size_of::<State>(), "seed {}", seed.name);
            let estimator = if seed.flags & 2 != 0 {
                size_of::<WindEstimator>()
            } else {
                0
            };
            assert_eq!(seed.estimator.len(), estimator, "seed {}", seed.name);
            crate::run_raw_state(&seed.bytes(), usize::MAX);
        }
    }

    /// The committed corpus is what `examples/seeds.rs` writes from `src/seeds.rs`, byte for byte
    /// (so the seeds the tests check are the ones the fuzzers start from).
    #[test]
    fn committed_corpus_is_the_seeds() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus");
        for (name, ops) in crate::seeds::all() {
            let path = dir.join("api_sequence").join(format!("seed_{name}"));
            let file = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            assert!(
                file == encode_ops(&ops),
                "{} is not the seed",
                path.display()
            );
        }
        for seed in crate::seeds::raw_states() {
            let path = dir.join("raw_state").join(format!("seed_{}", seed.name));
            let file = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            assert!(file == seed.bytes(), "{} is not the seed", path.display());
        }
    }

    /// A corrupted state (with the magic) whose configuration's `struct_size` is wrong:
    /// `get_config` must still write this version's size into `config_out`.
    #[test]
    fn get_config_on_a_corrupted_state_writes_the_right_size() {
        let mut h = Harness::with_raw_state(&[0xFF; size_of::<State>()], true);
        h.run(&Op::GetConfig {
            state: Ptr::Valid,
            out: Buf::OK,
        });
    }

    /// Every call of the decoder is made by some seed (the first byte of a call's encoding is its
    /// tag).
    #[test]
    fn seeds_reach_every_call() {
        let mut seen = [false; OP_KINDS as usize];
        for (_, ops) in crate::seeds::all() {
            for op in &ops {
                seen[usize::from(encode_ops(std::slice::from_ref(op))[0])] = true;
            }
        }
        let missing: Vec<usize> = (0..seen.len()).filter(|&t| !seen[t]).collect();
        assert!(
            missing.is_empty(),
            "no seed makes the calls of tags {missing:?}"
        );
    }

    #[test]
    fn seeds_pass_the_harness() {
        for (name, ops) in crate::seeds::all() {
            let mut h = Harness::new();
            for op in &ops {
                h.run(op);
            }
            eprintln!("seed {name}: {} calls", ops.len());
        }
    }

    /// The wind, link and estimator seeds reach the outcomes their checks are about: the gate
    /// keeping a phase out, the estimate not ready and ready, the wind tick flying (with the wind
    /// on and off) and refused, every refusal of the new calls.
    #[test]
    fn wind_seeds_reach_their_outcomes() {
        let mut seen = std::collections::BTreeSet::new();
        for (name, ops) in crate::seeds::all() {
            if ![
                "wind_flight",
                "wind_refusals",
                "link_gate",
                "wind_estimator",
            ]
            .contains(&name)
            {
                continue;
            }
            let mut h = Harness::new();
            for op in &ops {
                h.run(op);
            }
            seen.extend(h.seen.take());
        }
        eprintln!("{seen:?}");
        let expected: &[(&str, &[i32])] = &[
            ("SetWind", &[0, 1, 2, 3, 5, 13]),
            ("GetWind", &[0, 1, 5, 13]),
            ("SetWindBound", &[0, 1, 2, 4, 5]),
            ("GetWindBound", &[0, 1, 5]),
            ("GetWindCenter", &[0, 1, 2, 5]),
            ("StepWind", &[0, 1, 2, 3, 5, 11, 13, 14]),
            ("SetLink", &[0, 1, 2, 4, 5]),
            ("GetLink", &[0, 1, 5]),
            ("ReceiveGated", &[0, 1, 2, 5, 9, 16]),
            ("EstimatorInit", &[0, 1, 2, 4]),
            ("EstimatorUpdate", &[0, 1, 2, 3]),
            ("EstimatorGet", &[0, 1, 13, 15]),
            ("SetConfig", &[0, 4]),
        ];
        for &(call, statuses) in expected {
            for &status in statuses {
                assert!(
                    seen.contains(&(call.to_string(), status)),
                    "no seed makes {call} return {status}"
                );
            }
        }
    }

    // Library findings of the ellipse calls (fixed: the tracker tests flyability as the bounds do,
    // the ellipse tick refuses a NaN phase, the shape setters check this version's config size),
    // kept as regression tests: each failed on the check it violated.

    fn tick_at(east: f32, north: f32) -> Op {
        Op::StepEllipse(TickArgs {
            state: Ptr::Valid,
            vehicle: VehicleIn {
                east: F(east),
                north: F(north),
                v_east: F(0.0),
                v_north: F(-13.0),
                pitch: F(0.0),
            },
            cx: F(0.0),
            cy: F(0.0),
            time: Time::Same,
            input_ptr: Buf::OK,
            out: Buf::OK,
        })
    }

    /// `set_ellipse(1.5000038, 1, 0)` is accepted (`a * fl(b/a) >= 1` in `f32`), but every tick on
    /// it is refused with OUT_OF_RANGE: the tracker's `1/b^2 = (1/a^2)(a/b)^2` rounds above 1.
    /// The same mismatch sits at the confinement bound (a = 12.232502, b = 0.11 a, k = 1, N = 1:
    /// the bound holds, the member `a - pi k` is refused), reached by a command clamped to it.
    #[test]
    fn finding_accepted_ellipse_tick_refused() {
        let mut h = Harness::new();
        for op in [
            Op::Init {
                state: Ptr::Valid,
                own: Id::Small(1),
                config: ConfigIn::default_config(),
                config_ptr: Buf::OK,
            },
            Op::SetEllipse {
                state: Ptr::Valid,
                a: F(f32::from_bits(0x3FC0_0020)),
                b: Axis::Abs(F(1.0)),
                alpha: F(0.0),
            },
            tick_at(50.0, 0.0),
        ] {
            h.run(&op);
        }
    }

    /// A state flying an ellipse whose arc-length table is overwritten with NaN: without fresh
    /// neighbours `step_ellipse` returns OK with `theta_rad` NaN (the phase's NaN is refused only
    /// when it reaches the radius command).
    #[test]
    fn finding_corrupted_ellipse_table_nan_phase() {
        let made = [
            Op::Init {
                state: Ptr::Valid,
                own: Id::Small(1),
                config: ConfigIn::default_config(),
                config_ptr: Buf::OK,
            },
            Op::SetEllipse {
                state: Ptr::Valid,
                a: F(160.0),
                b: Axis::Abs(F(80.0)),
                alpha: F(0.3),
            },
        ];
        let mut bytes = state_after(&made);
        // The ellipse's phase and slope tables: the 2 x 65 floats before the wind's and the
        // link's fields (the bound, the wind, its flag and phase, the latency and the gate: all
        // zero here, as init left them).
        let tail = 4 + size_of::<Wind>() + 4 + size_of::<gvf_dcf::curve::WindCircleFamily>() + 8;
        let n = bytes.len();
        let table = n - tail - 2 * gvf_dcf::curve::ELLIPSE_TABLE_NODES * 4..n - tail;
        let circle = state_after(&made[..1]);
        assert_eq!(
            bytes[n - tail..],
            circle[n - tail..],
            "the tail is not init's"
        );
        assert!(
            bytes[table.clone()]
                .chunks(4)
                .zip(circle[table.clone()].chunks(4))
                .skip(1)
                .all(|(e, c)| e != c),
            "not the tables"
        );
        bytes[table].fill(0xFF);
        Harness::with_raw_state(&bytes, false).run(&tick_at(150.0, 10.0));
    }

    /// A state with the magic whose stored configuration's `struct_size` is not this version's
    /// (every byte 0xFF): `set_circle` and `set_ellipse` return STRUCT_SIZE, which no argument of
    /// theirs can carry (`State::set_shape` validates the stored configuration, `struct_size`
    /// included; `get_config` was mended for the same case).
    #[test]
    fn finding_set_shape_struct_size_from_the_state() {
        Harness::with_raw_state(&[0xFF; size_of::<State>()], true).run(&Op::SetCircle {
            state: Ptr::Valid,
            radius: F(80.0),
        });
    }

    // Library findings of the wind calls (fixed), kept as regression tests: each failed on the
    // check it violated.

    /// A gale at the largest bound (`set_wind_bound(0.8)`, 20 m/s at 13 m/s) was scaled down to
    /// the bound as a vector, whose ratio rounded to 0.80000001 > `GVF_DCF_MAX_WIND_RATIO`: the
    /// wind was refused and turned off (`get_wind` said inactive, `gvf_dcf_step_wind` flew the
    /// plain tick) instead of being accounted for at the bound. About one wind in two above the
    /// bound did so at 0.8.
    #[test]
    fn finding_wind_at_the_largest_bound_turned_off() {
        let mut h = Harness::new();
        for op in [
            Op::Init {
                state: Ptr::Valid,
                own: Id::Small(1),
                config: ConfigIn::default_config(),
                config_ptr: Buf::OK,
            },
            Op::SetWindBound {
                state: Ptr::Valid,
                ratio: Ratio(F(0.8)),
            },
            Op::SetWind {
                state: Ptr::Valid,
                wind: WindIn {
                    east: F(20.0),
                    north: F(-3.0),
                    airspeed: F(13.0),
                },
                wind_ptr: Buf::OK,
            },
        ] {
            h.run(&op);
        }
    }

    /// Samples on the circle of a wind as fast as the airspeed (8 m/s at 8 m/s: the circle
    /// through the origin; 192 samples, 19 laps of 10, with the shortest time constant):
    /// `gvf_dcf_wind_estimator_get` returned OK with (7.9999995, 6.05e-8)
    /// m/s of wind at 7.9999995 m/s of airspeed, `|w| >= v` (the test `|w|^2 < v^2` was made in
    /// `f32` on the squares, before the square root that gives `v`).
    #[test]
    fn finding_estimate_wind_as_fast_as_the_airspeed() {
        let mut h = Harness::new();
        for op in [
            Op::EstimatorInit {
                out: Ptr::Valid,
                tau: F(1.0),
            },
            Op::EstimatorLap(LapIn {
                wind: WindIn {
                    east: F(8.0),
                    north: F(0.0),
                    airspeed: F(8.0),
                },
                dt: Dt(F(0.05)),
                heading: F(0.3),
                turn: F(std::f32::consts::TAU / 10.0),
                count: 192,
            }),
            Op::EstimatorGet {
                estimator: Ptr::Valid,
                out: Buf::OK,
            },
        ] {
            h.run(&op);
        }
    }

    /// A corrupted state (every byte 0xFF, with the magic): `gvf_dcf_get_wind`,
    /// `gvf_dcf_get_wind_bound` and `gvf_dcf_get_link` returned OK with NaN (and a latency of
    /// 4294967295 ms) copied from the state; they now refuse a stored value their setter refuses
    /// (OUT_OF_RANGE, as `gvf_dcf_get_neighbor` refuses a slot with non-finite angles).
    #[test]
    fn harness_finding_gate_with_a_wind_at_the_epsilon() {
        // The long api_sequence run (2.39 million executions) stopped on the harness itself: with
        // a wind at the epsilon the model could not say which rate the gate predicts at, and
        // expected a status anyway. The library was right; the model now accepts both outcomes.
        let data = include_bytes!("../regressions/api_sequence_gate_at_epsilon_wind");
        Harness::new().run_bytes(data, 512);
    }

    #[test]
    fn finding_ellipse_tick_gave_an_infinite_radius_command() {
        // The raw_state run on fd8f489 (5.29 million executions): a state overwritten by hand
        // with a huge gain flying an ellipse made `gvf_dcf_step_ellipse` return OK with an
        // infinite radius command and formation term (the circle's tracker refused the infinite
        // member, the ellipse's did not). The ellipse's tracker now refuses it: OUT_OF_RANGE.
        crate::run_raw_state(
            include_bytes!("../regressions/raw_state_ellipse_infinite_radius"),
            512,
        );
    }

    #[test]
    fn harness_findings_wind_center_with_a_subnormal_ratio() {
        // The runs on the new call stopped three times on the harness itself: with a bound of a
        // few 1e-45 the centre's move per metre, `w (k / |w|)`, is subnormal and rounds to a
        // few bits in f32 (to 0 in the first), and the model's tolerance had no room for that
        // rounding times `|w|` and the radius. The library was right (the centre moves by less
        // than 1e-30 m); the tolerance now has that room.
        crate::run_raw_state(
            include_bytes!("../regressions/raw_state_wind_center_subnormal_ratio"),
            512,
        );
        crate::run_raw_state(
            include_bytes!("../regressions/raw_state_wind_center_subnormal_ratio_2"),
            512,
        );
        Harness::new().run_bytes(
            include_bytes!("../regressions/api_sequence_wind_center_subnormal_ratio"),
            512,
        );
    }

    #[test]
    fn finding_getters_pass_on_nan_from_a_corrupted_state() {
        let mut h = Harness::with_raw_state(&[0xFF; size_of::<State>()], true);
        for op in [
            Op::GetWind {
                state: Ptr::Valid,
                out: Buf::OK,
                active_out: Ptr::Valid,
            },
            Op::GetWindBound {
                state: Ptr::Valid,
                out: Ptr::Valid,
            },
            Op::GetLink {
                state: Ptr::Valid,
                latency_out: Ptr::Valid,
                gate_out: Ptr::Valid,
            },
        ] {
            h.run(&op);
        }
    }
}
