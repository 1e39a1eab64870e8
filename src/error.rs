//! The library's error type. The C ABI maps each variant to a fixed status value (see `ffi`).

/// Why a call was refused. Nothing is changed and no output is written when a call returns an error.
///
/// Each discriminant is the variant's C status value, so that the mapping in `ffi` compiles to
/// nothing (no lookup table).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Error {
    /// A float input is NaN or infinite.
    NotFinite = 2,
    /// A finite input lies outside its documented range, or the result would not be finite.
    OutOfRange = 3,
    /// A configuration value is outside its documented range.
    InvalidConfig = 4,
    /// The state was never initialised (or has been overwritten).
    NotInitialized = 5,
    /// A neighbour id is 0 or this aircraft's own id.
    InvalidId = 6,
    /// The neighbour table already holds `max_neighbors` aircraft.
    TableFull = 7,
    /// The change would break the confinement condition (for a circle `r - pi k N >= 1 m`).
    Confinement = 8,
    /// A phase arrived from an aircraft that is not in the neighbour table.
    UnknownNeighbor = 9,
    /// A `DCF_REG_TABLE` message addressed to another aircraft: ignored.
    NotAddressed = 10,
    /// A neighbour slot index names no registered neighbour.
    EmptySlot = 12,
    /// A struct's `struct_size` is not the size of any version this library knows.
    StructSize = 13,
    /// The call is for the other shape: the state flies circles and the call is for ellipses, or
    /// the other way round; or the state holds a shape value no setter writes (overwritten by
    /// hand), which no call flies.
    ShapeMismatch = 14,
    /// The on-board wind estimate has not seen enough headings yet to give a wind.
    NotReady = 15,
    /// A neighbour's phase contradicts the prediction from its previous one by more than the phase
    /// gate (a late or reordered message): it is kept out and the previous record stays.
    PhaseGated = 16,
}
