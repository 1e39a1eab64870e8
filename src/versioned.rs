//! Versioned C structs: the first field, `struct_size`, tells the library which version of a struct
//! the caller built.

use crate::error::Error;

/// A struct that C allocates and the library tells apart by its size: the first field, `struct_size`,
/// holds `sizeof` the struct as the caller's header declares it. The library accepts exactly the sizes
/// it knows (today one per struct) and refuses any other ([`Error::StructSize`]): a struct nobody
/// initialised, one laid out positionally against another version, or one from a newer header. A
/// later version appends fields and keeps accepting the sizes it replaced, filling the new fields
/// with defaults that give the old behaviour.
pub trait Versioned {
    /// The size of this version of the struct `[bytes]`.
    const STRUCT_SIZE: u32;
    /// The size the caller stored `[bytes]`.
    fn struct_size(&self) -> u32;
    /// `Ok` when the stored size is this version's.
    #[inline(always)]
    fn check_struct_size(&self) -> Result<(), Error> {
        check_size(self.struct_size(), Self::STRUCT_SIZE)
    }
    /// The size stored at `ptr`, read alone (the rest may not be initialised yet: an output) `[bytes]`.
    ///
    /// # Safety
    /// `ptr` is non-NULL, aligned and points to memory readable for a `Self`.
    #[allow(unsafe_code)]
    unsafe fn stored_size(ptr: *const Self) -> u32;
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

/// Implements [`Versioned`] for structs whose first field is `struct_size: u32`.
macro_rules! versioned {
    ($($name:ty),* $(,)?) => {
        $(
            impl $crate::versioned::Versioned for $name {
                const STRUCT_SIZE: u32 = core::mem::size_of::<$name>() as u32;
                #[inline(always)]
                fn struct_size(&self) -> u32 {
                    self.struct_size
                }
                #[allow(unsafe_code)]
                #[inline(always)]
                unsafe fn stored_size(ptr: *const Self) -> u32 {
                    // SAFETY: forwarded from the caller; only the first field is read.
                    unsafe { core::ptr::addr_of!((*ptr).struct_size).read() }
                }
            }
        )*
    };
}

pub(crate) use versioned;
