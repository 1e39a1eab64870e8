//! The C ABI: the only file with raw pointers and C-style names. `include/gvf_dcf.h` is generated from
//! it by cbindgen (`scripts/regenerate-header`).
//!
//! Conventions (the README's "C API rules"):
//! - Every symbol starts with `gvf_dcf_`, every constant with `GVF_DCF_`.
//! - Every fallible function returns a `gvf_dcf_status`: `GVF_DCF_STATUS_OK` (0) or one of the
//!   `GVF_DCF_STATUS_*` codes below, whose values are fixed and never reused.
//! - The object comes first, inputs next, `*_out` pointers last.
//! - Every pointer is checked (NULL or misaligned gives `GVF_DCF_STATUS_NULL_POINTER`), every float for
//!   finiteness (`GVF_DCF_STATUS_NOT_FINITE`), and outputs are written only on success. The one status
//!   that writes outputs is `GVF_DCF_STATUS_DEGENERATE`, whose outputs hold the documented safe command.
//! - Every struct the caller allocates and passes by pointer carries its `struct_size` as its first
//!   field: initialise it with its `gvf_dcf_*_init` (or `_default`) function, or in C with
//!   `{ .struct_size = sizeof(struct gvf_dcf_...) }` and the fields you need; a size this library does
//!   not know gives `GVF_DCF_STATUS_STRUCT_SIZE`. The exceptions are `gvf_dcf_vehicle` (frozen: new
//!   per-tick inputs go into `gvf_dcf_tick_input`) and `gvf_dcf_state` (made by `gvf_dcf_init`, marked
//!   by its magic number).
//! - State is caller-owned plain data (`gvf_dcf_state`), made by `gvf_dcf_init` and changed only through
//!   these functions; the library keeps no global state and never allocates.
#![allow(unsafe_code)]
#![allow(non_camel_case_types)]

use core::ffi::{CStr, c_char};

use crate::controller::{
    Config, EllipseParams, GvfOutput, GvfParams, State, TickInput, TickOutput, Vehicle, Versioned,
    Wind, check_size, gvf_circle_into, gvf_ellipse_into,
};
use crate::curve::{CircleFamily, SHAPE_CIRCLE, SHAPE_ELLIPSE, Shape, confinement_radius_m};
use crate::error::Error;
use crate::formation::{MAX_NEIGHBORS, NeighborInfo};
use crate::math::sin_cos;
use crate::wind_estimate::WindEstimator;

/// A status code: `GVF_DCF_STATUS_OK` or one of the `GVF_DCF_STATUS_*` errors. A plain `int32_t`, so that
/// its size is the same on every target and with `-fshort-enums`.
pub type gvf_dcf_status = i32;

/// Success; outputs were written.
pub const GVF_DCF_STATUS_OK: gvf_dcf_status = 0;
/// A pointer argument is NULL or misaligned. Nothing was changed.
pub const GVF_DCF_STATUS_NULL_POINTER: gvf_dcf_status = 1;
/// A float argument is NaN or infinite. Nothing was changed.
pub const GVF_DCF_STATUS_NOT_FINITE: gvf_dcf_status = 2;
/// A finite argument is outside its documented range (positions beyond 100 km, speeds beyond 1000 m/s,
/// a slot index beyond the table), or the result would not be finite. Nothing was changed.
pub const GVF_DCF_STATUS_OUT_OF_RANGE: gvf_dcf_status = 3;
/// A configuration or shape value is outside its documented range. Nothing was changed.
pub const GVF_DCF_STATUS_INVALID_CONFIG: gvf_dcf_status = 4;
/// The state was not made by `gvf_dcf_init` (or was overwritten). Nothing was changed.
pub const GVF_DCF_STATUS_NOT_INITIALIZED: gvf_dcf_status = 5;
/// An aircraft id is 0, or a neighbour id is this aircraft's own id. Nothing was changed.
pub const GVF_DCF_STATUS_INVALID_ID: gvf_dcf_status = 6;
/// The neighbour table already holds `max_neighbors` aircraft (or a configuration would allow fewer than
/// are registered). Nothing was changed.
pub const GVF_DCF_STATUS_TABLE_FULL: gvf_dcf_status = 7;
/// The change would break the confinement condition: the smallest member the formation can command
/// must stay flyable, `inner(r - pi k N) >= 1 m` (a circle: `r - pi k N >= 1 m`; an ellipse:
/// `min(1, b/a) (a - pi k N) >= 1 m`). Nothing was changed.
pub const GVF_DCF_STATUS_CONFINEMENT: gvf_dcf_status = 8;
/// A phase arrived from an aircraft that is not in the neighbour table; it was ignored.
pub const GVF_DCF_STATUS_UNKNOWN_NEIGHBOR: gvf_dcf_status = 9;
/// A `DCF_REG_TABLE` message for another aircraft; it was ignored.
pub const GVF_DCF_STATUS_NOT_ADDRESSED: gvf_dcf_status = 10;
/// The field cannot be followed (at the centre, or no ground speed). The outputs WERE written and hold
/// the safe command: roll set point 0 (wings level), turn rate 0, which carries the aircraft away from
/// the singular point; the telemetry terms that could be computed are filled in.
pub const GVF_DCF_STATUS_DEGENERATE: gvf_dcf_status = 11;
/// The table slot holds no neighbour. Nothing was written.
pub const GVF_DCF_STATUS_EMPTY_SLOT: gvf_dcf_status = 12;
/// A struct's `struct_size` is not the size this library knows for it: it was not initialised (by its
/// `gvf_dcf_*_init` or `_default` function, or `{ .struct_size = sizeof(struct ...) }`), or it comes
/// from another version of the header. Nothing was changed.
pub const GVF_DCF_STATUS_STRUCT_SIZE: gvf_dcf_status = 13;
/// The call is for the other shape: `gvf_dcf_step` on a state flying ellipses, or
/// `gvf_dcf_step_ellipse` on one flying circles (`gvf_dcf_set_circle`, `gvf_dcf_set_ellipse`).
/// Nothing was written.
pub const GVF_DCF_STATUS_SHAPE_MISMATCH: gvf_dcf_status = 14;
/// The on-board wind estimate (`gvf_dcf_wind_estimator_get`) has not yet seen the ground velocity
/// over enough headings to give a wind. Nothing was written.
pub const GVF_DCF_STATUS_NOT_READY: gvf_dcf_status = 15;
/// A neighbour's phase contradicts the prediction from its previous one by more than the
/// configured phase gate (a late or reordered `DCF_THETA`): it was kept out and the neighbour's
/// previous record stays. After `GVF_DCF_GATE_MAX_REJECTS` phases in a row are kept out, the next
/// one is taken (the prediction, not the neighbour, is then what is wrong).
pub const GVF_DCF_STATUS_PHASE_GATED: gvf_dcf_status = 16;

/// The status of an error. The values are part of the ABI.
fn status_of(error: Error) -> gvf_dcf_status {
    match error {
        Error::NotFinite => GVF_DCF_STATUS_NOT_FINITE,
        Error::OutOfRange => GVF_DCF_STATUS_OUT_OF_RANGE,
        Error::InvalidConfig => GVF_DCF_STATUS_INVALID_CONFIG,
        Error::NotInitialized => GVF_DCF_STATUS_NOT_INITIALIZED,
        Error::InvalidId => GVF_DCF_STATUS_INVALID_ID,
        Error::TableFull => GVF_DCF_STATUS_TABLE_FULL,
        Error::Confinement => GVF_DCF_STATUS_CONFINEMENT,
        Error::UnknownNeighbor => GVF_DCF_STATUS_UNKNOWN_NEIGHBOR,
        Error::NotAddressed => GVF_DCF_STATUS_NOT_ADDRESSED,
        Error::EmptySlot => GVF_DCF_STATUS_EMPTY_SLOT,
        Error::StructSize => GVF_DCF_STATUS_STRUCT_SIZE,
        Error::ShapeMismatch => GVF_DCF_STATUS_SHAPE_MISMATCH,
        Error::NotReady => GVF_DCF_STATUS_NOT_READY,
        Error::PhaseGated => GVF_DCF_STATUS_PHASE_GATED,
    }
}

/// A refusal on its way back to C.
struct Refused(gvf_dcf_status);

impl From<Error> for Refused {
    fn from(error: Error) -> Self {
        Refused(status_of(error))
    }
}

/// Runs a call body and turns its result into a status.
fn run(body: impl FnOnce() -> Result<gvf_dcf_status, Refused>) -> gvf_dcf_status {
    match body() {
        Ok(status) => status,
        Err(Refused(status)) => status,
    }
}

/// A pointer's address and the alignment its type needs, for [`check_pointers`].
#[derive(Clone, Copy)]
struct Pointer {
    address: usize,
    align_mask: usize,
}

impl Pointer {
    #[inline(always)]
    fn of<T>(ptr: *const T) -> Self {
        Pointer {
            address: ptr.addr(),
            align_mask: core::mem::align_of::<T>() - 1,
        }
    }
}

/// The one pointer check: `Ok` when every pointer is non-NULL and aligned for its type
/// (`align_of` is a power of two). The alignment bits of all of them are tested at once.
#[inline(always)]
fn check_pointers<const N: usize>(pointers: [Pointer; N]) -> Result<(), Refused> {
    let misaligned = pointers.iter().fold(0, |bits, pointer| {
        bits | (pointer.address & pointer.align_mask)
    });
    let null = pointers.iter().any(|pointer| pointer.address == 0);
    if null || misaligned != 0 {
        Err(Refused(GVF_DCF_STATUS_NULL_POINTER))
    } else {
        Ok(())
    }
}

/// [`check_pointers`] on one pointer.
#[inline(always)]
fn checked<T>(ptr: *const T) -> Result<*const T, Refused> {
    check_pointers([Pointer::of(ptr)])?;
    Ok(ptr)
}

/// Reads `*ptr` after the pointer check.
///
/// # Safety
/// A non-NULL aligned `ptr` must point to a readable `T` (every type here is plain data: any bit
/// pattern is a valid value).
unsafe fn read<T: Copy>(ptr: *const T) -> Result<T, Refused> {
    let ptr = checked(ptr)?;
    // SAFETY: checked non-NULL and aligned; the caller guarantees it is readable.
    Ok(unsafe { ptr.read() })
}

/// Borrows `*ptr` mutably after the pointer check.
///
/// # Safety
/// A non-NULL aligned `ptr` must point to a writable `T` that nothing else accesses during the call.
unsafe fn borrow_mut<'a, T>(ptr: *mut T) -> Result<&'a mut T, Refused> {
    let ptr = checked(ptr.cast_const())?.cast_mut();
    // SAFETY: checked non-NULL and aligned; the caller guarantees exclusive access for the call.
    Ok(unsafe { &mut *ptr })
}

/// Borrows `*ptr` after the pointer check.
///
/// # Safety
/// A non-NULL aligned `ptr` must point to a readable `T` that nothing writes during the call.
unsafe fn borrow<'a, T>(ptr: *const T) -> Result<&'a T, Refused> {
    let ptr = checked(ptr)?;
    // SAFETY: checked non-NULL and aligned; the caller guarantees it is readable.
    Ok(unsafe { &*ptr })
}

/// Writes `value` to `*ptr` after the pointer check (checked before any work, see [`out_ptr`]).
///
/// # Safety
/// `ptr` must have passed [`out_ptr`] and point to writable memory for a `T`.
unsafe fn write<T>(ptr: *mut T, value: T) {
    // SAFETY: non-NULL and aligned (checked by out_ptr); the caller guarantees it is writable.
    unsafe { ptr.write(value) }
}

/// Checks an output pointer up front, so that a bad one is refused before anything changes.
fn out_ptr<T>(ptr: *mut T) -> Result<*mut T, Refused> {
    checked(ptr.cast_const()).map(<*const T>::cast_mut)
}

/// Reads a versioned input after the pointer check and the size check.
///
/// # Safety
/// As [`read`].
unsafe fn read_versioned<T: Copy + Versioned>(ptr: *const T) -> Result<T, Refused> {
    // SAFETY: forwarded from the caller.
    let value = unsafe { read(ptr) }?;
    value.check_struct_size()?;
    Ok(value)
}

/// [`out_ptr`] for a versioned output, with the size check on the `struct_size` the caller stored.
///
/// # Safety
/// A non-NULL aligned `ptr` must point to memory readable and writable for a `T`.
unsafe fn out_versioned<T: Versioned>(ptr: *mut T) -> Result<*mut T, Refused> {
    let out = out_ptr(ptr)?;
    // SAFETY: checked non-NULL and aligned; readable per the contract.
    check_size(unsafe { T::stored_size(out) }, T::STRUCT_SIZE)?;
    Ok(out)
}

/// Writes the initial value of a versioned struct (its size, defaults elsewhere) to `ptr`.
///
/// # Safety
/// `ptr` is NULL or points to writable memory for a `T`.
unsafe fn init<T: Versioned + Default>(ptr: *mut T) -> gvf_dcf_status {
    run(|| {
        let out = out_ptr(ptr)?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe { write(out, T::default()) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// The status of a tracker result: `GVF_DCF_STATUS_DEGENERATE` for the safe command.
fn status_of_tracked(degenerate: Option<crate::gvf::DegenerateKind>) -> gvf_dcf_status {
    if degenerate.is_some() {
        GVF_DCF_STATUS_DEGENERATE
    } else {
        GVF_DCF_STATUS_OK
    }
}

/// Writes the default configuration (the paper's flight: r = 80 m, k = 10, ke = kn = 1, s = +1,
/// roll limit 0.7 rad, timeout 1500 ms, 4 neighbours, phase prediction on) and its `struct_size` to
/// `config_out`: the way to initialise a `gvf_dcf_config`.
///
/// # Safety
/// `config_out` is NULL or points to writable memory for a `gvf_dcf_config`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_config_default(config_out: *mut Config) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(config_out) }
}

/// Writes the default plain-orbit gains (those of `gvf_dcf_config_default`: ke = kn = 1, s = +1,
/// roll limit 0.7 rad) and the `struct_size` to `params_out`.
///
/// # Safety
/// `params_out` is NULL or points to writable memory for a `gvf_dcf_gvf_params`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_gvf_params_default(params_out: *mut GvfParams) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(params_out) }
}

/// Initialises `ellipse_out`: its `struct_size`, every value 0 (set the semi-axes: 0 m is refused).
///
/// # Safety
/// `ellipse_out` is NULL or points to writable memory for a `gvf_dcf_ellipse`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_ellipse_init(ellipse_out: *mut EllipseParams) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(ellipse_out) }
}

/// Initialises `input_out`: its `struct_size`, every value 0.
///
/// # Safety
/// `input_out` is NULL or points to writable memory for a `gvf_dcf_tick_input`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_tick_input_init(input_out: *mut TickInput) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(input_out) }
}

/// Initialises `output_out`: its `struct_size`, every value 0.
///
/// # Safety
/// `output_out` is NULL or points to writable memory for a `gvf_dcf_tick_output`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_tick_output_init(output_out: *mut TickOutput) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(output_out) }
}

/// Initialises `output_out`: its `struct_size`, every value 0.
///
/// # Safety
/// `output_out` is NULL or points to writable memory for a `gvf_dcf_gvf_output`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_gvf_output_init(output_out: *mut GvfOutput) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(output_out) }
}

/// Initialises `info_out`: its `struct_size`, every value 0.
///
/// # Safety
/// `info_out` is NULL or points to writable memory for a `gvf_dcf_neighbor_info`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_neighbor_info_init(info_out: *mut NeighborInfo) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(info_out) }
}

/// Initialises `state` for aircraft `own_id` (1..255) with `config` and an empty neighbour table.
///
/// # Safety
/// `state` is NULL or points to writable memory for a `gvf_dcf_state` (holding anything: it is only
/// written), not accessed elsewhere during the call; `config` is NULL or points to a readable
/// `gvf_dcf_config`, not overlapping the state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_init(
    state: *mut State,
    own_id: u8,
    config: *const Config,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract; every bit pattern is a valid `State` (plain data), and
        // `reset` writes only on success.
        let (state, config) = unsafe { (borrow_mut(state)?, borrow(config)?) };
        config.check_struct_size()?;
        state.reset(own_id, config)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Replaces the configuration. Refused (and the old one kept) if a value is out of range
/// (`GVF_DCF_STATUS_INVALID_CONFIG`), if it would break `r - pi k N >= 1 m` for the registered
/// neighbours (`GVF_DCF_STATUS_CONFINEMENT`), or if `max_neighbors` is below the number registered
/// (`GVF_DCF_STATUS_TABLE_FULL`).
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call; `config` is
/// NULL or points to a readable `gvf_dcf_config`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_set_config(
    state: *mut State,
    config: *const Config,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        let (state, config) = unsafe { (borrow_mut(state)?, read_versioned(config)?) };
        state.set_config(&config)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Copies the current configuration to `config_out`.
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `config_out` is NULL or points to a
/// readable and writable `gvf_dcf_config` whose `struct_size` is set.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_config(
    state: *const State,
    config_out: *mut Config,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: readable and writable per the contract.
        let out = unsafe { out_versioned(config_out) }?;
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        state.check_initialized()?;
        // This version's size whatever a state overwritten by hand holds: the caller's struct is that.
        let config = Config {
            struct_size: Config::STRUCT_SIZE,
            ..*state.config()
        };
        // SAFETY: checked by out_versioned; writable per the contract.
        unsafe { write(out, config) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Makes the state fly circles of nominal radius `radius_m` (`gvf_dcf_step`), keeping the neighbours
/// and every other setting (the state of `gvf_dcf_init` flies circles already). Refused, and nothing
/// changed: `GVF_DCF_STATUS_NOT_FINITE`, `GVF_DCF_STATUS_INVALID_CONFIG` (outside `[1, 10000]`),
/// `GVF_DCF_STATUS_CONFINEMENT` (`r - pi k N >= 1 m` for the registered neighbours).
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_set_circle(state: *mut State, radius_m: f32) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?.set_shape(Shape::Circle, radius_m)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Makes the state fly ellipses (`gvf_dcf_step_ellipse`): the nominal one has semi-axes `a_m` (along
/// east before the rotation) and `b_m`, turned clockwise by `alpha_rad` (radians, as Paparazzi's GVF
/// ellipse `gvf_ellipse_wp`); the formation scales it (`a + u`, `(b / a)(a + u)`). The aspect and
/// rotation are tabulated here, once (an arc-length table of `GVF_DCF_ELLIPSE_TABLE_LEN` steps in
/// the state); `config.radius_m` becomes `a_m`, the neighbours and every other setting stay.
/// Refused, and nothing changed: `GVF_DCF_STATUS_NOT_FINITE`, `GVF_DCF_STATUS_INVALID_CONFIG`
/// (a semi-axis outside `[1, 10000]`, or `b / a` outside `[GVF_DCF_MIN_ASPECT,
/// GVF_DCF_MAX_ASPECT]`), `GVF_DCF_STATUS_CONFINEMENT` (`min(1, b/a)(a - pi k N) >= 1 m` for the
/// registered neighbours).
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_set_ellipse(
    state: *mut State,
    a_m: f32,
    b_m: f32,
    alpha_rad: f32,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?.set_ellipse(a_m, b_m, alpha_rad)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the state's shape (`GVF_DCF_SHAPE_CIRCLE` or `GVF_DCF_SHAPE_ELLIPSE`) to `shape_out`.
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `shape_out` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_shape(
    state: *const State,
    shape_out: *mut u32,
) -> gvf_dcf_status {
    run(|| {
        let out = out_ptr(shape_out)?;
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        state.check_initialized()?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe { write(out, state.shape().kind()) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the radius of the confinement disc about the centre for `neighbors` neighbours on the
/// state's shape and configuration to `radius_out` `[m]`: the largest distance from the centre of
/// the largest member the formation can command, `outer(r + pi k N)` (a circle: `r + pi k N`; an
/// ellipse: `max(1, b/a)(a + pi k N)`). No commanded member ever leaves it.
/// `GVF_DCF_STATUS_OUT_OF_RANGE` for `neighbors > GVF_DCF_MAX_NEIGHBORS`.
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `radius_out` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_confinement_radius(
    state: *const State,
    neighbors: u32,
    radius_out: *mut f32,
) -> gvf_dcf_status {
    run(|| {
        let out = out_ptr(radius_out)?;
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        let neighbors =
            usize::try_from(neighbors).map_err(|_| Refused(GVF_DCF_STATUS_OUT_OF_RANGE))?;
        let radius_m = state.confinement_radius_m(neighbors)?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe { write(out, radius_m) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Registers neighbour `neighbor_id` with desired angle `sigma_rad` (wrapped into (-pi, pi]), or updates
/// the angle of one already registered. Refusals: `GVF_DCF_STATUS_INVALID_ID` (0 or the own id),
/// `GVF_DCF_STATUS_NOT_FINITE`, `GVF_DCF_STATUS_TABLE_FULL`, `GVF_DCF_STATUS_CONFINEMENT`.
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_register_neighbor(
    state: *mut State,
    neighbor_id: u8,
    sigma_rad: f32,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?.register_neighbor(neighbor_id, sigma_rad)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Forgets every neighbour.
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_clear_neighbors(state: *mut State) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?.clear_neighbors()?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Handles the fields of a `DCF_REG_TABLE` message: `GVF_DCF_STATUS_NOT_ADDRESSED` (ignored) unless
/// `ac_id` is this aircraft; `nei_id` 0 clears the table; otherwise registers `nei_id` with
/// `desired_sigma_decideg` tenths of a degree (900 = 90 degrees), with the refusals of
/// `gvf_dcf_register_neighbor`.
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_handle_reg_table(
    state: *mut State,
    ac_id: u8,
    nei_id: u8,
    desired_sigma_decideg: i16,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?.handle_reg_table(ac_id, nei_id, desired_sigma_decideg)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Stores the phase `theta_rad` (a `DCF_THETA` message) that `sender_id` sent, received at `now_ms`.
/// `GVF_DCF_STATUS_UNKNOWN_NEIGHBOR` if the sender is not registered.
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_receive_phase(
    state: *mut State,
    sender_id: u8,
    theta_rad: f32,
    now_ms: u32,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?.receive_phase(sender_id, theta_rad, now_ms)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// `gvf_dcf_receive_phase` through the phase gate of `gvf_dcf_set_link`: the neighbour's fresh
/// record is predicted forward at the rate of an aircraft at `speed_mps` (the ground speed) on the
/// nominal circle, or, while a wind is set (`gvf_dcf_get_wind` says active), at the rate the wind
/// tick predicts with; a phase further from the prediction than the gate, such as a late or reordered message, is
/// kept out: `GVF_DCF_STATUS_PHASE_GATED`, the previous record stays (count these for telemetry).
/// After `GVF_DCF_GATE_MAX_REJECTS` in a row the next phase is taken. With the gate off, or
/// `speed_mps` 0, it is `gvf_dcf_receive_phase`.
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_receive_phase_gated(
    state: *mut State,
    sender_id: u8,
    theta_rad: f32,
    now_ms: u32,
    speed_mps: f32,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?
            .receive_phase_gated(sender_id, theta_rad, now_ms, speed_mps)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the number of registered neighbours to `count_out`.
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `count_out` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_neighbor_count(
    state: *const State,
    count_out: *mut u8,
) -> gvf_dcf_status {
    run(|| {
        let out = out_ptr(count_out)?;
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        state.check_initialized()?;
        let count =
            u8::try_from(state.table().len()).map_err(|_| Refused(GVF_DCF_STATUS_OUT_OF_RANGE))?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe { write(out, count) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the neighbour in table slot `index` (0-based, slots fill in registration order) and its age at
/// `now_ms` to `info_out`. `GVF_DCF_STATUS_OUT_OF_RANGE` for `index >= GVF_DCF_MAX_NEIGHBORS`,
/// `GVF_DCF_STATUS_EMPTY_SLOT` for a free slot.
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `info_out` is NULL or points to a
/// readable and writable `gvf_dcf_neighbor_info` whose `struct_size` is set.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_neighbor(
    state: *const State,
    index: u32,
    now_ms: u32,
    info_out: *mut NeighborInfo,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: readable and writable per the contract.
        let out = unsafe { out_versioned(info_out) }?;
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        let index = usize::try_from(index).map_err(|_| Refused(GVF_DCF_STATUS_OUT_OF_RANGE))?;
        let info = state.neighbor_info(index, now_ms)?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe { write(out, info) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// One navigation tick of a state flying circles: the formation step on the aircraft's phase about
/// the centre, then the GVF tracker on the commanded circle. Writes `output_out` and returns
/// `GVF_DCF_STATUS_OK`, or `GVF_DCF_STATUS_DEGENERATE` with the safe command (wings level) at the
/// centre or without ground speed. Any other status writes nothing: keep the previous command
/// (`GVF_DCF_STATUS_SHAPE_MISMATCH`: the state flies ellipses, call `gvf_dcf_step_ellipse`).
///
/// # Safety
/// `state` and `input` are NULL or point to readable values; `output_out` is NULL or points to a
/// readable and writable `gvf_dcf_tick_output` whose `struct_size` is set, and overlaps neither.
#[unsafe(no_mangle)]
#[inline(never)]
pub unsafe extern "C" fn gvf_dcf_step(
    state: *const State,
    input: *const TickInput,
    output_out: *mut TickOutput,
) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { step_with::<SHAPE_CIRCLE, false>(state, input, output_out) }
}

/// One navigation tick of a state flying ellipses (`gvf_dcf_set_ellipse`): `gvf_dcf_step` on the
/// commanded ellipse, the phase being the share of its perimeter (it advances uniformly at constant
/// speed; scaled ellipses share it). `radius_command_m` is the commanded semi-axis `a + u` (the
/// other is `(b / a) (a + u)`). `GVF_DCF_STATUS_SHAPE_MISMATCH` on a state flying circles.
///
/// # Safety
/// As `gvf_dcf_step`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_step_ellipse(
    state: *const State,
    input: *const TickInput,
    output_out: *mut TickOutput,
) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { step_with::<SHAPE_ELLIPSE, false>(state, input, output_out) }
}

/// Why a tick was refused before it ran: a struct size, else the state (uninitialised, or flying
/// the other shape).
#[cold]
#[inline(never)]
fn step_refusal(sizes: u32, state: &State) -> Error {
    match check_size(sizes, 0) {
        Err(error) => error,
        Ok(()) => state.not_flying(),
    }
}

/// The body of the tick functions, for the state's tick on `SHAPE` (a constant: each function
/// links its shape's tick only).
///
/// # Safety
/// As `gvf_dcf_step`.
#[inline(always)]
unsafe fn step_with<const SHAPE: u32, const WIND: bool>(
    state: *const State,
    input: *const TickInput,
    output_out: *mut TickOutput,
) -> gvf_dcf_status {
    run(|| {
        check_pointers([
            Pointer::of(state),
            Pointer::of(input),
            Pointer::of(output_out.cast_const()),
        ])?;
        // SAFETY: checked non-NULL and aligned; readable, and writable for the output, per the
        // contract, and the output is not accessed elsewhere during the call. Every bit pattern
        // is a valid value of these plain-data types. The output is written only on success
        // (step_into), in place, field by field: no copy of the whole output.
        let (state, input, out) = unsafe { (&*state, &*input, &mut *output_out) };
        // Both sizes, the state's magic number and its shape in one test: one branch on the
        // tick's path; which one failed is worked out off it.
        let sizes = (input.struct_size ^ TickInput::STRUCT_SIZE)
            | (out.struct_size ^ TickOutput::STRUCT_SIZE);
        if sizes | state.flying_bits(SHAPE) != 0 {
            return Err(step_refusal(sizes, state).into());
        }
        let degenerate = if SHAPE == SHAPE_ELLIPSE {
            state.step_ellipse_checked(input, out)
        } else if WIND {
            if !state.wind_active() {
                // No wind: the circle tick itself, called (it is out of line), so that its code is
                // linked once in a firmware that flies both.
                // SAFETY: the pointers were checked above; forwarded from the contract.
                return Ok(unsafe { gvf_dcf_step(state, input, output_out) });
            }
            state.step_wind_phase_checked(input, out)
        } else {
            state.step_circle_checked(input, out)
        }?;
        Ok(status_of_tracked(degenerate))
    })
}

/// The wind-aware tick of a state flying circles: as `gvf_dcf_step`, but the circle of radius
/// `S = r + u` is flown with its centre moved by `(|w| / v) S` across the wind of
/// `gvf_dcf_set_wind` (`gvf_dcf_get_wind_center`), towards the side the aircraft flies downwind (its
/// fast side; the slow, upwind side comes nearer the input's centre), on which the phase (the polar
/// angle about the input's centre, as in calm air, sent in `DCF_THETA`) advances at nearly one rate
/// all the way round: a spread formation holds in wind. Neighbours are predicted at that rate's mean. Without a
/// wind (none set, a bound of 0, an airspeed below 1 m/s) it is `gvf_dcf_step` exactly. Every
/// aircraft of a formation must fly this tick, with (nearly) the same wind. The confinement disc is
/// `(r + pi k N)(1 + bound)`. Refusals as `gvf_dcf_step`.
///
/// # Safety
/// As `gvf_dcf_step`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_step_wind(
    state: *const State,
    input: *const TickInput,
    output_out: *mut TickOutput,
) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { step_with::<SHAPE_CIRCLE, true>(state, input, output_out) }
}

/// Sets the wind `gvf_dcf_step_wind` accounts for, until the next call: its phase is computed
/// here, once (call it when the wind estimate changes, not every tick). A wind above the bound of
/// `gvf_dcf_set_wind_bound` times the airspeed is scaled down to it; no wind, a bound of 0 or an
/// airspeed below 1 m/s turn the wind off. Refused, and nothing changed:
/// `GVF_DCF_STATUS_STRUCT_SIZE`, `GVF_DCF_STATUS_NOT_FINITE`, `GVF_DCF_STATUS_OUT_OF_RANGE` (a
/// component above 1000 m/s in magnitude, an airspeed outside `[0, 1000]`).
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call; `wind`
/// is NULL or points to a readable `gvf_dcf_wind`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_set_wind(state: *mut State, wind: *const Wind) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        let (state, wind) = unsafe { (borrow_mut(state)?, read(wind)?) };
        state.set_wind(&wind)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Copies the wind last set (`gvf_dcf_set_wind`, as given) to `wind_out`, and writes 1 to
/// `active_out` when the wind tick accounts for it (a bound above 0, an airspeed of at least
/// 1 m/s), else 0. `GVF_DCF_STATUS_OUT_OF_RANGE` (nothing written) for a state overwritten by
/// hand with a wind `gvf_dcf_set_wind` would refuse.
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `wind_out` is NULL or points to a
/// readable and writable `gvf_dcf_wind` whose `struct_size` is set; `active_out` is NULL or
/// writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_wind(
    state: *const State,
    wind_out: *mut Wind,
    active_out: *mut u32,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: readable and writable per the contract.
        let out = unsafe { out_versioned(wind_out) }?;
        let active = out_ptr(active_out)?;
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        state.check_initialized()?;
        let wind = state.checked_wind()?;
        // SAFETY: checked by out_versioned and out_ptr; writable per the contract.
        unsafe {
            write(out, wind);
            write(active, u32::from(state.wind_active()));
        }
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Initialises `wind_out`: its `struct_size`, no wind, the airspeed unknown (0).
///
/// # Safety
/// `wind_out` is NULL or points to writable memory for a `gvf_dcf_wind`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_wind_init(wind_out: *mut Wind) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(wind_out) }
}

/// Sets the strongest wind `gvf_dcf_step_wind` accounts for, as a share of the airspeed
/// (`|w| / v`, in `[0, GVF_DCF_MAX_WIND_RATIO]`; 0, the default, turns the wind off): a stronger
/// wind, such as an estimate gone wrong, is scaled down to it. The circles are moved by up to
/// `bound S` across the wind, so the confinement disc (`gvf_dcf_get_confinement_radius`) grows to
/// `(r + pi k N)(1 + bound)`; the circles' radii, and so the bound `r - pi k N >= 1 m`, do not
/// change. Refused, and nothing changed: `GVF_DCF_STATUS_NOT_FINITE`,
/// `GVF_DCF_STATUS_INVALID_CONFIG`.
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_set_wind_bound(
    state: *mut State,
    ratio_max: f32,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?.set_wind_bound(ratio_max)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the wind bound of `gvf_dcf_set_wind_bound` to `ratio_out` (`GVF_DCF_STATUS_OUT_OF_RANGE`
/// for a state overwritten by hand with a bound outside its range).
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `ratio_out` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_wind_bound(
    state: *const State,
    ratio_out: *mut f32,
) -> gvf_dcf_status {
    run(|| {
        let out = out_ptr(ratio_out)?;
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        state.check_initialized()?;
        let ratio = state.checked_wind_ratio_max()?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe { write(out, ratio) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Initialises `estimator_out`, an on-board wind estimate from the ground velocity alone (at
/// constant airspeed the ground velocities lie on a circle of radius the airspeed about the wind),
/// forgetting old samples with the time constant `tau_s` in `[GVF_DCF_WIND_MIN_TAU_S,
/// GVF_DCF_WIND_MAX_TAU_S]` (`GVF_DCF_WIND_DEFAULT_TAU_S`: 60 s, a lap and a half of the paper's
/// circle). Refused, and nothing written: `GVF_DCF_STATUS_NOT_FINITE`,
/// `GVF_DCF_STATUS_INVALID_CONFIG`.
///
/// # Safety
/// `estimator_out` is NULL or points to writable memory for a `gvf_dcf_wind_estimator`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_wind_estimator_init(
    estimator_out: *mut WindEstimator,
    tau_s: f32,
) -> gvf_dcf_status {
    run(|| {
        let out = out_ptr(estimator_out)?;
        let estimator = WindEstimator::new(tau_s)?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe { write(out, estimator) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Adds one ground-velocity sample (east, north) `[m/s]` taken `dt_s` after the previous one, in
/// `(0, GVF_DCF_WIND_MAX_DT_S]` `[s]` (the navigation period). Refused, and nothing changed:
/// `GVF_DCF_STATUS_NOT_FINITE`, `GVF_DCF_STATUS_OUT_OF_RANGE` (a component above 1000 m/s in
/// magnitude, `dt_s` outside its range).
///
/// # Safety
/// `estimator` is NULL or points to a `gvf_dcf_wind_estimator` not accessed elsewhere during the
/// call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_wind_estimator_update(
    estimator: *mut WindEstimator,
    velocity_east_mps: f32,
    velocity_north_mps: f32,
    dt_s: f32,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract; every bit pattern is a valid estimator (plain data).
        unsafe { borrow_mut(estimator) }?.update(velocity_east_mps, velocity_north_mps, dt_s)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the estimated wind and airspeed to `wind_out` (its `struct_size` set: ready for
/// `gvf_dcf_set_wind`). `GVF_DCF_STATUS_NOT_READY` until the samples span enough headings (about
/// 230 degrees of a lap), `GVF_DCF_STATUS_OUT_OF_RANGE` for an estimator overwritten by hand or a
/// fit with no valid circle; nothing is written then.
///
/// # Safety
/// `estimator` is NULL or points to a readable `gvf_dcf_wind_estimator`; `wind_out` is NULL or
/// points to a readable and writable `gvf_dcf_wind` whose `struct_size` is set.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_wind_estimator_get(
    estimator: *const WindEstimator,
    wind_out: *mut Wind,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: readable and writable per the contract.
        let out = unsafe { out_versioned(wind_out) }?;
        // SAFETY: readable per the contract.
        let estimate = unsafe { borrow(estimator) }?.estimate()?;
        let wind = Wind {
            struct_size: Wind::STRUCT_SIZE,
            east_mps: estimate.east_mps,
            north_mps: estimate.north_mps,
            airspeed_mps: estimate.airspeed_mps,
        };
        // SAFETY: checked by out_versioned; writable per the contract.
        unsafe { write(out, wind) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the centre of the circle of radius `radius_m` that `gvf_dcf_step_wind` flies, as an
/// offset from the formation's centre (east, north) `[m]`: `(|w| / v) radius_m` across the wind,
/// towards the side the aircraft flies downwind, `(0, 0)` without a wind. For telemetry (where the GCS draws the circle). Refused:
/// `GVF_DCF_STATUS_NOT_FINITE`, `GVF_DCF_STATUS_OUT_OF_RANGE` (a state overwritten by hand).
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `east_m_out` and `north_m_out` are NULL
/// or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_wind_center(
    state: *const State,
    radius_m: f32,
    east_m_out: *mut f32,
    north_m_out: *mut f32,
) -> gvf_dcf_status {
    run(|| {
        let (east_out, north_out) = (out_ptr(east_m_out)?, out_ptr(north_m_out)?);
        // SAFETY: readable per the contract.
        let offset = unsafe { borrow(state) }?.wind_center_offset_m(radius_m)?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe {
            write(east_out, offset.x);
            write(north_out, offset.y);
        }
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Sets how received phases are aged and checked: `latency_ms`, how long before its arrival a
/// phase was measured (at most `GVF_DCF_MAX_LATENCY_MS` and the configuration's timeout: the age,
/// so the prediction and the freshness, include it), and `phase_gate_rad` in `[0, pi]` (0, the
/// default, is off): how far a phase passed to `gvf_dcf_receive_phase_gated` may be from the
/// prediction of the neighbour's fresh record. Refused, and nothing changed:
/// `GVF_DCF_STATUS_NOT_FINITE`, `GVF_DCF_STATUS_INVALID_CONFIG`.
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_set_link(
    state: *mut State,
    latency_ms: u32,
    phase_gate_rad: f32,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?.set_link(latency_ms, phase_gate_rad)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the link latency `[ms]` and the phase gate `[rad]` of `gvf_dcf_set_link`
/// (`GVF_DCF_STATUS_OUT_OF_RANGE` for a state overwritten by hand with values outside their ranges).
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `latency_ms_out` and
/// `phase_gate_rad_out` are NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_link(
    state: *const State,
    latency_ms_out: *mut u32,
    phase_gate_rad_out: *mut f32,
) -> gvf_dcf_status {
    run(|| {
        let (latency_out, gate_out) = (out_ptr(latency_ms_out)?, out_ptr(phase_gate_rad_out)?);
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        state.check_initialized()?;
        let (latency_ms, gate_rad) = state.checked_link()?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe {
            write(latency_out, latency_ms);
            write(gate_out, gate_rad);
        }
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// A plain GVF circle of `radius_m` around (`center_east_m`, `center_north_m`), for standby orbits.
/// Writes `output_out` and returns `GVF_DCF_STATUS_OK` or `GVF_DCF_STATUS_DEGENERATE` (safe command).
///
/// # Safety
/// `params` and `vehicle` are NULL or readable; `output_out` is NULL or points to a readable and
/// writable `gvf_dcf_gvf_output` whose `struct_size` is set.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_gvf_circle(
    params: *const GvfParams,
    center_east_m: f32,
    center_north_m: f32,
    radius_m: f32,
    vehicle: *const Vehicle,
    output_out: *mut GvfOutput,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: readable and writable per the contract.
        let out = unsafe { out_versioned(output_out) }?;
        // SAFETY: readable per the contract.
        let (params, vehicle) = unsafe { (read_versioned(params)?, read(vehicle)?) };
        // SAFETY: checked by out_versioned; writable per the contract, and not accessed elsewhere
        // during the call; written only on success.
        let out = unsafe { &mut *out };
        let degenerate = gvf_circle_into(
            &params,
            center_east_m,
            center_north_m,
            radius_m,
            &vehicle,
            out,
        )?;
        Ok(status_of_tracked(degenerate))
    })
}

/// A plain GVF ellipse, for standby orbits. Writes `output_out` and returns `GVF_DCF_STATUS_OK` or
/// `GVF_DCF_STATUS_DEGENERATE` (safe command). Semi-axes below 1 m are refused
/// (`GVF_DCF_STATUS_INVALID_CONFIG`), where upstream silently flies 60 m.
///
/// # Safety
/// `params`, `ellipse` and `vehicle` are NULL or readable; `output_out` is NULL or points to a
/// readable and writable `gvf_dcf_gvf_output` whose `struct_size` is set.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_gvf_ellipse(
    params: *const GvfParams,
    ellipse: *const EllipseParams,
    vehicle: *const Vehicle,
    output_out: *mut GvfOutput,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: readable and writable per the contract.
        let out = unsafe { out_versioned(output_out) }?;
        // SAFETY: readable per the contract.
        let (params, ellipse, vehicle) = unsafe {
            (
                read_versioned(params)?,
                read_versioned(ellipse)?,
                read(vehicle)?,
            )
        };
        // SAFETY: as in gvf_dcf_gvf_circle.
        let out = unsafe { &mut *out };
        let degenerate = gvf_ellipse_into(&params, &ellipse, &vehicle, out)?;
        Ok(status_of_tracked(degenerate))
    })
}

/// The ENU ground velocity for a ground speed `speed_mps` and a course `course_rad` (clockwise from
/// north, as `stateGetHorizontalSpeedDir_f()` gives it): east = v sin(course), north = v cos(course).
///
/// # Safety
/// `east_out` and `north_out` are NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_velocity_from_course(
    speed_mps: f32,
    course_rad: f32,
    east_out: *mut f32,
    north_out: *mut f32,
) -> gvf_dcf_status {
    run(|| {
        let (east, north) = (out_ptr(east_out)?, out_ptr(north_out)?);
        if !(speed_mps.is_finite() && course_rad.is_finite()) {
            return Err(Refused(GVF_DCF_STATUS_NOT_FINITE));
        }
        let (sin_course, cos_course) = sin_cos(course_rad);
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe {
            write(east, speed_mps * sin_course);
            write(north, speed_mps * cos_course);
        }
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the radius of the confinement disc `r + pi k N` of a circle formation for `neighbors`
/// neighbours under `config` to `radius_out` `[m]`: no aircraft's radius command ever leaves it
/// (`gvf_dcf_get_confinement_radius` gives it for a state's shape).
///
/// # Safety
/// `config` is NULL or readable; `radius_out` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_confinement_radius(
    config: *const Config,
    neighbors: u32,
    radius_out: *mut f32,
) -> gvf_dcf_status {
    run(|| {
        let out = out_ptr(radius_out)?;
        // SAFETY: readable per the contract.
        let config = unsafe { read_versioned(config) }?;
        config.validate()?;
        let neighbors =
            usize::try_from(neighbors).map_err(|_| Refused(GVF_DCF_STATUS_OUT_OF_RANGE))?;
        if neighbors > MAX_NEIGHBORS {
            return Err(Refused(GVF_DCF_STATUS_OUT_OF_RANGE));
        }
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe {
            write(
                out,
                confinement_radius_m(&CircleFamily, config.radius_m, config.gain_k, neighbors),
            )
        };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// The name of a status (`"GVF_DCF_STATUS_OK"`, ...), or `"GVF_DCF_STATUS_UNKNOWN"`: a static,
/// NUL-terminated string, never NULL.
#[unsafe(no_mangle)]
pub extern "C" fn gvf_dcf_status_name(status: gvf_dcf_status) -> *const c_char {
    let name: &CStr = match status {
        GVF_DCF_STATUS_OK => c"GVF_DCF_STATUS_OK",
        GVF_DCF_STATUS_NULL_POINTER => c"GVF_DCF_STATUS_NULL_POINTER",
        GVF_DCF_STATUS_NOT_FINITE => c"GVF_DCF_STATUS_NOT_FINITE",
        GVF_DCF_STATUS_OUT_OF_RANGE => c"GVF_DCF_STATUS_OUT_OF_RANGE",
        GVF_DCF_STATUS_INVALID_CONFIG => c"GVF_DCF_STATUS_INVALID_CONFIG",
        GVF_DCF_STATUS_NOT_INITIALIZED => c"GVF_DCF_STATUS_NOT_INITIALIZED",
        GVF_DCF_STATUS_INVALID_ID => c"GVF_DCF_STATUS_INVALID_ID",
        GVF_DCF_STATUS_TABLE_FULL => c"GVF_DCF_STATUS_TABLE_FULL",
        GVF_DCF_STATUS_CONFINEMENT => c"GVF_DCF_STATUS_CONFINEMENT",
        GVF_DCF_STATUS_UNKNOWN_NEIGHBOR => c"GVF_DCF_STATUS_UNKNOWN_NEIGHBOR",
        GVF_DCF_STATUS_NOT_ADDRESSED => c"GVF_DCF_STATUS_NOT_ADDRESSED",
        GVF_DCF_STATUS_DEGENERATE => c"GVF_DCF_STATUS_DEGENERATE",
        GVF_DCF_STATUS_EMPTY_SLOT => c"GVF_DCF_STATUS_EMPTY_SLOT",
        GVF_DCF_STATUS_STRUCT_SIZE => c"GVF_DCF_STATUS_STRUCT_SIZE",
        GVF_DCF_STATUS_SHAPE_MISMATCH => c"GVF_DCF_STATUS_SHAPE_MISMATCH",
        GVF_DCF_STATUS_NOT_READY => c"GVF_DCF_STATUS_NOT_READY",
        GVF_DCF_STATUS_PHASE_GATED => c"GVF_DCF_STATUS_PHASE_GATED",
        _ => c"GVF_DCF_STATUS_UNKNOWN",
    };
    name.as_ptr()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_error_discriminant_is_its_status() {
        let all = [
            Error::NotFinite,
            Error::OutOfRange,
            Error::InvalidConfig,
            Error::NotInitialized,
            Error::InvalidId,
            Error::TableFull,
            Error::Confinement,
            Error::UnknownNeighbor,
            Error::NotAddressed,
            Error::EmptySlot,
            Error::StructSize,
            Error::ShapeMismatch,
        ];
        for error in all {
            assert_eq!(
                gvf_dcf_status::from(error as u8),
                status_of(error),
                "{error:?}"
            );
        }
    }
}
