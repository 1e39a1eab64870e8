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
//!   `{ .struct_size = sizeof(struct gvf_dcf_...) }` and the fields you need. The library reads the
//!   size alone first and serves every version from the first published one on: it reads at most
//!   `struct_size` bytes of an input (the fields an older version lacks take their defaults) and
//!   writes at most `struct_size` bytes of an output; any other size gives
//!   `GVF_DCF_STATUS_STRUCT_SIZE`. The `_init` and `_default` functions write the first published
//!   version (a caller of a later header that wants the fields added since sets `struct_size` to
//!   `sizeof` its struct). The exceptions are `gvf_dcf_vehicle` (frozen: new per-tick inputs go into
//!   `gvf_dcf_tick_input`) and `gvf_dcf_state` (made by `gvf_dcf_init`, marked by its magic number).
//! - State is caller-owned opaque storage (`gvf_dcf_state`, `GVF_DCF_STATE_WORDS` 8-byte words), made
//!   by `gvf_dcf_init` and read and changed only through these functions; the library keeps no global
//!   state and never allocates.
#![allow(unsafe_code)]
#![allow(non_camel_case_types)]

use core::ffi::c_char;

use crate::controller::{
    Config, EllipseParams, GvfOutput, GvfParams, State, TickInput, TickOutput, Vehicle, Versioned,
    Wind, gvf_ellipse_into,
};
use crate::curve::{CircleFamily, Shape, confinement_radius_m};
use crate::error::Error;
use crate::formation::{MAX_NEIGHBORS, NeighborInfo};
use crate::math::sin_cos;
use crate::versioned::{accepts_size, read_prefix, write_prefix};
use crate::wind_estimate::WindEstimator;

mod neighbors;
mod plain;
mod setup;
mod tick;
mod wind;

pub use neighbors::*;
pub use plain::*;
pub use setup::*;
pub use tick::*;
pub use wind::*;

/// Words (8 bytes each) of the storage `gvf_dcf_state`: room for the library's state and space
/// for it to grow, so that its layout can change without a change of the header.
pub const GVF_DCF_STATE_WORDS: usize = 128;

/// The formation state as C holds it: storage sized and aligned for the library's state, made by
/// `gvf_dcf_init` and read and changed only through the `gvf_dcf_*` functions (its contents are the
/// library's, and change between versions). One per aircraft, caller-owned: a static, or any
/// memory of this size and alignment.
/// (`uint64_t` words: aligned to 8 bytes on every target the library is built for.)
#[repr(C)]
pub struct StateStorage {
    /// The library's state; not to be read or written by the caller.
    pub _opaque: [u64; GVF_DCF_STATE_WORDS],
}

// The library's state fits the storage C declares, at an alignment the storage gives.
const _: () = {
    assert!(core::mem::size_of::<State>() <= core::mem::size_of::<StateStorage>());
    assert!(core::mem::align_of::<State>() <= core::mem::align_of::<StateStorage>());
    assert!(core::mem::align_of::<StateStorage>() == 8);
};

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
/// A struct's `struct_size` is not the size of a version of it this library serves (from the first
/// published one to this library's): it was not initialised (by its `gvf_dcf_*_init` or `_default`
/// function, or `{ .struct_size = sizeof(struct ...) }`), or it comes from a newer header. Nothing
/// was changed.
pub const GVF_DCF_STATUS_STRUCT_SIZE: gvf_dcf_status = 13;
/// The call is for the other shape: `gvf_dcf_step` on a state flying ellipses, or
/// `gvf_dcf_step_ellipse` on one flying circles (`gvf_dcf_set_circle`, `gvf_dcf_set_ellipse`), or
/// any call that flies a shape on a state overwritten by hand with a shape value no setter writes
/// (never flown as some default). Nothing was written.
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

/// The size a versioned struct at `ptr` stores, after the pointer check, read alone (nothing past
/// it is read yet): refused unless this library serves that version ([`accepts_size`]).
///
/// # Safety
/// A non-NULL aligned `ptr` must point to at least four readable bytes.
#[inline(always)]
unsafe fn versioned_size<T: Versioned>(ptr: *const T) -> Result<u32, Refused> {
    let ptr = checked(ptr)?;
    // SAFETY: checked non-NULL and aligned; the first four bytes are readable per the contract.
    let size = unsafe { T::stored_size(ptr) };
    if accepts_size::<T>(size) {
        Ok(size)
    } else {
        Err(Refused(GVF_DCF_STATUS_STRUCT_SIZE))
    }
}

/// Runs `body` on a versioned input read by its `struct_size` first: borrowed in place when it is
/// this version (no copy), else its first `struct_size` bytes copied over the defaults.
///
/// # Safety
/// A non-NULL aligned `ptr` must point to as many readable bytes as its `struct_size` says, not
/// written during the call.
#[inline(always)]
unsafe fn with_versioned<T: Versioned, R>(
    ptr: *const T,
    body: impl FnOnce(&T) -> Result<R, Refused>,
) -> Result<R, Refused> {
    // SAFETY: forwarded.
    let size = unsafe { versioned_size(ptr) }?;
    if size == T::STRUCT_SIZE {
        // SAFETY: the caller's struct is this version: a whole `T` is readable.
        body(unsafe { &*ptr })
    } else {
        // SAFETY: the size was accepted; that many bytes are readable per the contract.
        body(&unsafe { read_prefix(ptr, size) })
    }
}

/// Reads a versioned input by its `struct_size` first ([`with_versioned`]).
///
/// # Safety
/// As [`with_versioned`].
#[inline(always)]
unsafe fn read_versioned<T: Versioned>(ptr: *const T) -> Result<T, Refused> {
    // SAFETY: forwarded.
    unsafe { with_versioned(ptr, |value| Ok(*value)) }
}

/// A versioned output whose pointer and `struct_size` were checked: written up to that size only.
struct VersionedOut<T> {
    ptr: *mut T,
    size: u32,
}

/// Checks a versioned output up front (the pointer, then the `struct_size` the caller stored, read
/// alone), so that a bad one is refused before anything changes.
///
/// # Safety
/// A non-NULL aligned `ptr` must point to as many readable and writable bytes as its
/// `struct_size` says.
#[inline(always)]
unsafe fn out_versioned<T: Versioned>(ptr: *mut T) -> Result<VersionedOut<T>, Refused> {
    // SAFETY: forwarded.
    let size = unsafe { versioned_size(ptr.cast_const()) }?;
    Ok(VersionedOut { ptr, size })
}

impl<T: Versioned> VersionedOut<T> {
    /// Writes `value`, up to the caller's size (its `struct_size` then the caller's).
    ///
    /// # Safety
    /// As [`out_versioned`], and the memory not accessed elsewhere during the call.
    #[inline(always)]
    unsafe fn write(self, value: T) {
        if self.size == T::STRUCT_SIZE {
            // SAFETY: the caller's struct is this version: a whole `T` is writable.
            unsafe { self.ptr.write(value) }
        } else {
            // SAFETY: the size was accepted; that many bytes are writable per the contract.
            unsafe { write_prefix(self.ptr, self.size, value) }
        }
    }

    /// Runs `body` on the output: in place when it is this version (no copy; `body` writes only
    /// on success), else on a default value whose first `struct_size` bytes are written on success.
    ///
    /// # Safety
    /// As [`VersionedOut::write`].
    #[inline(always)]
    unsafe fn fill<R>(self, body: impl FnOnce(&mut T) -> Result<R, Refused>) -> Result<R, Refused> {
        if self.size == T::STRUCT_SIZE {
            // SAFETY: the caller's struct is this version, writable and not accessed elsewhere.
            body(unsafe { &mut *self.ptr })
        } else {
            let mut value = T::default();
            let result = body(&mut value)?;
            // SAFETY: forwarded.
            unsafe { self.write(value) };
            Ok(result)
        }
    }
}

/// Writes the initial value of a versioned struct (its size, defaults elsewhere) to `ptr`: the
/// first published version of it, whose size a caller of any header can hold (a caller of a later
/// header that wants the fields added since sets `struct_size` to `sizeof` its struct).
///
/// # Safety
/// `ptr` is NULL or points to writable memory for the first published version of a `T`.
unsafe fn init<T: Versioned>(ptr: *mut T) -> gvf_dcf_status {
    if T::ZEROED_DEFAULT {
        // SAFETY: forwarded; the default is zero bytes but the size (`ZEROED_DEFAULT`).
        return unsafe {
            init_zeroed(
                ptr.cast::<u32>(),
                core::mem::align_of::<T>() - 1,
                T::FIRST_STRUCT_SIZE,
            )
        };
    }
    run(|| {
        let out = out_ptr(ptr)?;
        if T::FIRST_STRUCT_SIZE == T::STRUCT_SIZE {
            // SAFETY: checked by out_ptr; writable per the contract.
            unsafe { write(out, T::default()) };
        } else {
            // SAFETY: checked by out_ptr; the first version's size is writable per the contract.
            unsafe { write_prefix(out, T::FIRST_STRUCT_SIZE, T::default()) };
        }
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// [`init`] for a struct whose default is zero bytes but its size: the pointer checked (NULL, or
/// an address with a bit of `align_mask` set, is refused), `size` bytes cleared and the size
/// stored in the first word. Out of line: every such `_init` function is this one body.
///
/// # Safety
/// `ptr` is NULL or points to `size` writable bytes (a multiple of four, at least four).
#[inline(never)]
unsafe fn init_zeroed(ptr: *mut u32, align_mask: usize, size: u32) -> gvf_dcf_status {
    if ptr.is_null() || ptr.addr() & align_mask != 0 {
        return GVF_DCF_STATUS_NULL_POINTER;
    }
    // SAFETY: non-NULL and aligned for the struct (so for its words); `size` bytes writable per
    // the contract.
    unsafe {
        ptr.write_bytes(0, size as usize / 4);
        ptr.write(size);
    }
    GVF_DCF_STATUS_OK
}

/// The status of a tracker result: `GVF_DCF_STATUS_DEGENERATE` for the safe command.
fn status_of_tracked(degenerate: Option<crate::gvf::DegenerateKind>) -> gvf_dcf_status {
    if degenerate.is_some() {
        GVF_DCF_STATUS_DEGENERATE
    } else {
        GVF_DCF_STATUS_OK
    }
}

/// Every status name, NUL-terminated, in status order from `GVF_DCF_STATUS_OK` (0) to
/// `GVF_DCF_STATUS_PHASE_GATED`, then the name of any other value: one string, so that the names
/// take their bytes and nothing else (a table of pointers would add a pointer per name).
const STATUS_NAMES: &[u8] = b"GVF_DCF_STATUS_OK\0\
GVF_DCF_STATUS_NULL_POINTER\0\
GVF_DCF_STATUS_NOT_FINITE\0\
GVF_DCF_STATUS_OUT_OF_RANGE\0\
GVF_DCF_STATUS_INVALID_CONFIG\0\
GVF_DCF_STATUS_NOT_INITIALIZED\0\
GVF_DCF_STATUS_INVALID_ID\0\
GVF_DCF_STATUS_TABLE_FULL\0\
GVF_DCF_STATUS_CONFINEMENT\0\
GVF_DCF_STATUS_UNKNOWN_NEIGHBOR\0\
GVF_DCF_STATUS_NOT_ADDRESSED\0\
GVF_DCF_STATUS_DEGENERATE\0\
GVF_DCF_STATUS_EMPTY_SLOT\0\
GVF_DCF_STATUS_STRUCT_SIZE\0\
GVF_DCF_STATUS_SHAPE_MISMATCH\0\
GVF_DCF_STATUS_NOT_READY\0\
GVF_DCF_STATUS_PHASE_GATED\0\
GVF_DCF_STATUS_UNKNOWN\0";

/// Where each name of [`STATUS_NAMES`] starts, less 16 bytes a name before it (every name is
/// longer than 16 bytes, so the rest fits a byte): the start of name `n` is `16 n + STARTS[n]`.
const STATUS_NAME_STARTS: [u8; 18] = {
    let mut starts = [0u8; 18];
    let (mut at, mut name) = (0, 1);
    while at + 1 < STATUS_NAMES.len() {
        if STATUS_NAMES[at] == 0 {
            let rest = at + 1 - 16 * name;
            assert!(rest <= u8::MAX as usize);
            starts[name] = rest as u8;
            name += 1;
        }
        at += 1;
    }
    assert!(name == starts.len());
    starts
};

/// The name of a status (`"GVF_DCF_STATUS_OK"`, ...), or `"GVF_DCF_STATUS_UNKNOWN"`: a static,
/// NUL-terminated string, never NULL.
#[unsafe(no_mangle)]
pub extern "C" fn gvf_dcf_status_name(status: gvf_dcf_status) -> *const c_char {
    // The names in order, the unknown one last.
    let index = if (GVF_DCF_STATUS_OK..=GVF_DCF_STATUS_PHASE_GATED).contains(&status) {
        status.unsigned_abs() as usize
    } else {
        STATUS_NAME_STARTS.len() - 1
    };
    let start = STATUS_NAME_STARTS
        .get(index)
        .map_or(0, |&rest| 16 * index + usize::from(rest));
    STATUS_NAMES.as_ptr().wrapping_add(start).cast()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_status_has_its_name_and_any_other_value_the_unknown_one() {
        let named = [
            (GVF_DCF_STATUS_OK, "OK"),
            (GVF_DCF_STATUS_NULL_POINTER, "NULL_POINTER"),
            (GVF_DCF_STATUS_NOT_FINITE, "NOT_FINITE"),
            (GVF_DCF_STATUS_OUT_OF_RANGE, "OUT_OF_RANGE"),
            (GVF_DCF_STATUS_INVALID_CONFIG, "INVALID_CONFIG"),
            (GVF_DCF_STATUS_NOT_INITIALIZED, "NOT_INITIALIZED"),
            (GVF_DCF_STATUS_INVALID_ID, "INVALID_ID"),
            (GVF_DCF_STATUS_TABLE_FULL, "TABLE_FULL"),
            (GVF_DCF_STATUS_CONFINEMENT, "CONFINEMENT"),
            (GVF_DCF_STATUS_UNKNOWN_NEIGHBOR, "UNKNOWN_NEIGHBOR"),
            (GVF_DCF_STATUS_NOT_ADDRESSED, "NOT_ADDRESSED"),
            (GVF_DCF_STATUS_DEGENERATE, "DEGENERATE"),
            (GVF_DCF_STATUS_EMPTY_SLOT, "EMPTY_SLOT"),
            (GVF_DCF_STATUS_STRUCT_SIZE, "STRUCT_SIZE"),
            (GVF_DCF_STATUS_SHAPE_MISMATCH, "SHAPE_MISMATCH"),
            (GVF_DCF_STATUS_NOT_READY, "NOT_READY"),
            (GVF_DCF_STATUS_PHASE_GATED, "PHASE_GATED"),
            (GVF_DCF_STATUS_PHASE_GATED + 1, "UNKNOWN"),
            (-1, "UNKNOWN"),
            (i32::MIN, "UNKNOWN"),
            (i32::MAX, "UNKNOWN"),
        ];
        for (status, suffix) in named {
            // SAFETY: a static NUL-terminated string (the function's contract, tested here).
            let name = unsafe { core::ffi::CStr::from_ptr(gvf_dcf_status_name(status)) };
            assert_eq!(
                name.to_str(),
                Ok(format!("GVF_DCF_STATUS_{suffix}").as_str()),
                "status {status}"
            );
        }
        // One name per status and the unknown one: nothing after the last NUL.
        let nuls = STATUS_NAMES.iter().filter(|&&b| b == 0).count();
        assert_eq!(nuls, 18);
        assert_eq!(STATUS_NAMES.last(), Some(&0));
    }

    /// `true` when `T`'s default, past its `struct_size`, is all zero bytes.
    fn default_is_zeroed<T: Versioned>() -> bool {
        let value = T::default();
        // SAFETY: plain data of `size_of::<T>()` bytes, read as bytes.
        let bytes = unsafe {
            core::slice::from_raw_parts((&raw const value).cast::<u8>(), core::mem::size_of::<T>())
        };
        bytes.iter().skip(4).all(|&b| b == 0)
    }

    #[test]
    fn a_struct_marked_zeroed_has_a_zero_default_and_its_init_writes_it() {
        fn check<T: Versioned + PartialEq + core::fmt::Debug>() {
            assert_eq!(default_is_zeroed::<T>(), T::ZEROED_DEFAULT);
            // The init function's result, in memory holding anything: the first version's
            // size, the default elsewhere, nothing written past the first version.
            let mut memory = [0xA5A5_A5A5u32; 64];
            let ptr = memory.as_mut_ptr().cast::<T>();
            // SAFETY: 256 writable bytes, aligned for every struct here (4 bytes).
            assert_eq!(unsafe { init(ptr) }, GVF_DCF_STATUS_OK);
            let first = T::FIRST_STRUCT_SIZE as usize / 4;
            assert_eq!(memory[0], T::FIRST_STRUCT_SIZE);
            assert!(memory[first..].iter().all(|&w| w == 0xA5A5_A5A5));
            // SAFETY: the first version's bytes were written, the rest of the struct is plain data.
            let mut value = unsafe { ptr.read() };
            value.set_struct_size(T::STRUCT_SIZE);
            if T::FIRST_STRUCT_SIZE == T::STRUCT_SIZE {
                assert_eq!(value, T::default());
            }
            // SAFETY: NULL and a misaligned pointer are refused before any write.
            assert_eq!(
                unsafe { init(core::ptr::null_mut::<T>()) },
                GVF_DCF_STATUS_NULL_POINTER
            );
            let misaligned = memory.as_mut_ptr().cast::<u8>().wrapping_add(1).cast::<T>();
            // SAFETY: refused before any write.
            assert_eq!(unsafe { init(misaligned) }, GVF_DCF_STATUS_NULL_POINTER);
        }
        check::<Config>();
        check::<GvfParams>();
        check::<EllipseParams>();
        check::<GvfOutput>();
        check::<TickInput>();
        check::<TickOutput>();
        check::<Wind>();
        check::<NeighborInfo>();
    }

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
