//! Versioned C structs: the first field, `struct_size`, tells the library which version of a struct
//! the caller built.

use crate::error::Error;

/// A struct that C allocates and the library tells apart by its size: the first field, `struct_size`,
/// holds `sizeof` the struct as the caller's header declares it. A later version only appends
/// fields. The library accepts every size from the first published version's,
/// [`Versioned::FIRST_STRUCT_SIZE`], to this version's, [`Versioned::STRUCT_SIZE`]: it reads the
/// size alone first, then at most that many bytes of an input, the fields the caller's version
/// lacks taking their [`Default`] values (which give the older behaviour), and writes at most that
/// many bytes of an output. Any other size is refused ([`Error::StructSize`]): a struct nobody
/// initialised, or one from a newer header.
pub trait Versioned: Copy + Default {
    /// The size of this version of the struct `[bytes]`.
    const STRUCT_SIZE: u32;
    /// The size of the struct's first published version `[bytes]`.
    const FIRST_STRUCT_SIZE: u32;
    /// `true` when the [`Default`] value is all zero bytes but its `struct_size` (its `_init`
    /// function then clears the memory and stores the size: one shared body for all such structs).
    const ZEROED_DEFAULT: bool;
    /// The size the caller stored `[bytes]`.
    fn struct_size(&self) -> u32;
    /// Sets the stored size `[bytes]`.
    fn set_struct_size(&mut self, size: u32);
    /// `Ok` when the stored size is this version's.
    #[inline(always)]
    fn check_struct_size(&self) -> Result<(), Error> {
        check_size(self.struct_size(), Self::STRUCT_SIZE)
    }
    /// The size stored at `ptr`, read alone: the first four bytes, whatever the rest holds or
    /// however short the caller's struct is `[bytes]`.
    ///
    /// # Safety
    /// `ptr` is non-NULL, aligned and points to at least four readable bytes.
    #[allow(unsafe_code)]
    #[inline(always)]
    unsafe fn stored_size(ptr: *const Self) -> u32 {
        // SAFETY: forwarded from the caller; `struct_size` is the first field of a `repr(C)`
        // struct, at offset 0, and only its four bytes are read.
        unsafe { ptr.cast::<u32>().read() }
    }
}

/// `Ok` when `stored` is `known`, else [`Error::StructSize`].
#[inline(always)]
pub fn check_size(stored: u32, known: u32) -> Result<(), Error> {
    if stored == known {
        Ok(())
    } else {
        Err(Error::StructSize)
    }
}

/// `true` when `size` is the size of a version of `T` this library serves: from the first
/// published one to this one (a constant-false test while the two are one size).
#[inline(always)]
pub fn accepts_size<T: Versioned>(size: u32) -> bool {
    size >= T::FIRST_STRUCT_SIZE && size <= T::STRUCT_SIZE
}

/// `value` read from the `size` bytes at `source` (a version of `T` no later than this one): the
/// fields past `size` keep `T`'s defaults, and the stored size becomes this version's.
///
/// # Safety
/// `size` passed [`accepts_size`]; `source` points to `size` readable bytes.
#[allow(unsafe_code)]
pub unsafe fn read_prefix<T: Versioned>(source: *const T, size: u32) -> T {
    let mut value = T::default();
    let len = (size as usize).min(core::mem::size_of::<T>());
    // SAFETY: `len` bytes are readable at `source` (the caller's size) and writable in `value`
    // (at most its size); a local cannot overlap the caller's memory. Every type here is plain
    // data: any bytes are a value.
    unsafe {
        core::ptr::copy_nonoverlapping(source.cast::<u8>(), (&raw mut value).cast::<u8>(), len);
    }
    value.set_struct_size(T::STRUCT_SIZE);
    value
}

/// Writes the first `size` bytes of `value` to `target` (a version of `T` no later than this
/// one), its stored size the caller's.
///
/// # Safety
/// `size` passed [`accepts_size`]; `target` points to `size` writable bytes.
#[allow(unsafe_code)]
pub unsafe fn write_prefix<T: Versioned>(target: *mut T, size: u32, mut value: T) {
    value.set_struct_size(size);
    let len = (size as usize).min(core::mem::size_of::<T>());
    // SAFETY: `len` bytes are writable at `target` (the caller's size) and readable in `value`.
    unsafe {
        core::ptr::copy_nonoverlapping((&raw const value).cast::<u8>(), target.cast::<u8>(), len);
    }
}

/// Implements [`Versioned`] for structs whose first field is `struct_size: u32`, each given with the
/// size of its first published version: `Type => first_size`, followed by `zeroed` when its
/// default is zero bytes but the size ([`Versioned::ZEROED_DEFAULT`]; a test checks the claim).
macro_rules! versioned {
    (@zeroed) => { false };
    (@zeroed zeroed) => { true };
    ($($name:ty => $first:expr $(; $zeroed:ident)?),* $(,)?) => {
        $(
            impl $crate::versioned::Versioned for $name {
                const STRUCT_SIZE: u32 = core::mem::size_of::<$name>() as u32;
                const FIRST_STRUCT_SIZE: u32 = $first;
                const ZEROED_DEFAULT: bool = $crate::versioned::versioned!(@zeroed $($zeroed)?);
                #[inline(always)]
                fn struct_size(&self) -> u32 {
                    self.struct_size
                }
                #[inline(always)]
                fn set_struct_size(&mut self, size: u32) {
                    self.struct_size = size;
                }
            }
            const _: () = {
                assert!(
                    <$name as $crate::versioned::Versioned>::FIRST_STRUCT_SIZE
                        <= <$name as $crate::versioned::Versioned>::STRUCT_SIZE
                );
                assert!(<$name as $crate::versioned::Versioned>::FIRST_STRUCT_SIZE >= 4);
                assert!(core::mem::offset_of!($name, struct_size) == 0);
            };
        )*
    };
}

pub(crate) use versioned;

#[cfg(test)]
#[allow(unsafe_code)]
mod tests {
    use super::*;

    /// A struct with a second version: `b` appended.
    #[repr(C)]
    #[derive(Clone, Copy, Debug, PartialEq)]
    struct Grown {
        struct_size: u32,
        a: f32,
        b: f32,
    }

    impl Default for Grown {
        fn default() -> Self {
            Grown {
                struct_size: Self::STRUCT_SIZE,
                a: 1.0,
                b: 2.0,
            }
        }
    }

    versioned!(Grown => 8);

    #[test]
    fn given_an_older_version_when_reading_then_the_missing_tail_takes_its_default() {
        assert!(!accepts_size::<Grown>(4));
        assert!(accepts_size::<Grown>(8) && accepts_size::<Grown>(12));
        assert!(!accepts_size::<Grown>(16));
        // The caller's version 1: two fields, and nothing readable after them.
        let old: [u32; 2] = [8, 5.0f32.to_bits()];
        let source = old.as_ptr().cast::<Grown>();
        // SAFETY: 4 readable bytes at least, aligned for u32 (Grown's alignment).
        assert_eq!(unsafe { Grown::stored_size(source) }, 8);
        // SAFETY: 8 bytes readable.
        let value = unsafe { read_prefix(source, 8) };
        assert_eq!(
            value,
            Grown {
                struct_size: 12,
                a: 5.0,
                b: 2.0
            }
        );
    }

    #[test]
    fn given_an_older_version_when_writing_then_nothing_past_its_size_changes() {
        let mut memory: [u32; 3] = [8, 0, 0xDEAD_BEEF];
        let target = memory.as_mut_ptr().cast::<Grown>();
        let value = Grown {
            struct_size: 12,
            a: 7.0,
            b: 9.0,
        };
        // SAFETY: 8 writable bytes (12 in fact: the third word shows what was not written).
        unsafe { write_prefix(target, 8, value) };
        assert_eq!(memory, [8, 7.0f32.to_bits(), 0xDEAD_BEEF]);
    }
}
