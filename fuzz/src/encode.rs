//! The encoding of the arguments, the inverse of their decoding (for the seed corpus): every
//! argument type's [`Encode`] writes the bytes its `Arbitrary` reads, and each call's encoder (the
//! `call!` of its table entry in `src/ops/`) writes its arguments with them, in the order it reads
//! them.

use crate::args::{
    Axis, Buf, ConfigIn, Dir, Dt, EllipseIn, F, Gate, GvfParamsIn, Id, Kind, LapIn, Latency, Ptr,
    Ratio, Size, TickArgs, Time, U, VehicleIn, WindIn,
};

/// Writes calls in the byte format [`crate::decode_ops`] reads (floats as raw bits, `u32`s as raw values).
#[derive(Default)]
pub struct Encoder {
    /// The bytes so far.
    pub bytes: Vec<u8>,
}

impl Encoder {
    pub(crate) fn u8(&mut self, v: u8) {
        self.bytes.push(v);
    }
    pub(crate) fn u16(&mut self, v: u16) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    pub(crate) fn u32(&mut self, v: u32) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    /// Appends `v` as its type's `Arbitrary` reads it.
    pub(crate) fn put<T: Encode>(&mut self, v: &T) {
        v.encode(self);
    }
}

/// The inverse of an argument type's `Arbitrary`: the bytes that decode to this value.
pub(crate) trait Encode {
    /// Appends the bytes to `e`.
    fn encode(&self, e: &mut Encoder);
}

impl Encode for u8 {
    fn encode(&self, e: &mut Encoder) {
        e.u8(*self);
    }
}

impl Encode for i16 {
    fn encode(&self, e: &mut Encoder) {
        e.u16(*self as u16);
    }
}

impl Encode for F {
    fn encode(&self, e: &mut Encoder) {
        e.u8(0);
        e.u32(self.0.to_bits());
    }
}

impl Encode for Id {
    fn encode(&self, e: &mut Encoder) {
        match *self {
            Id::Small(n) => e.u8(n % 10),
            Id::Own => e.u8(0x80),
            Id::Raw(n) => {
                e.u8(0xC0);
                e.u8(n);
            }
        }
    }
}

impl Encode for Time {
    fn encode(&self, e: &mut Encoder) {
        match *self {
            Time::Same => e.u8(0),
            Time::Advance(d) => {
                e.u8(1);
                e.u16(d);
            }
            Time::Back(d) => {
                e.u8(2);
                e.u16(d);
            }
            Time::Set(t) => {
                e.u8(3);
                e.u32(t);
            }
            Time::NearWrap(d) => {
                e.u8(4);
                e.u16(d);
            }
        }
    }
}

impl Encode for Ptr {
    fn encode(&self, e: &mut Encoder) {
        e.u8(match self {
            Ptr::Valid => 0,
            Ptr::Null => 0xF0,
            Ptr::Misaligned => 0xF8,
        });
    }
}

impl Encode for Buf {
    fn encode(&self, e: &mut Encoder) {
        match *self {
            Buf::Valid(Size::Right) => e.u8(0),
            Buf::Valid(Size::Zero) => e.u8(0xE0),
            Buf::Valid(Size::Minus4) => e.u8(0xE4),
            Buf::Valid(Size::Plus4) => e.u8(0xE8),
            Buf::Valid(Size::Raw(n)) => {
                e.u8(0xEC);
                e.u32(n);
            }
            Buf::Null => e.u8(0xF0),
            Buf::Misaligned => e.u8(0xF8),
        }
    }
}

impl Encode for Dir {
    fn encode(&self, e: &mut Encoder) {
        match self.0 {
            1 => e.u8(0),
            -1 => e.u8(1),
            0 => e.u8(2),
            s => {
                e.u8(3);
                e.u32(s as u32);
            }
        }
    }
}

impl Encode for U {
    fn encode(&self, e: &mut Encoder) {
        e.u8(2);
        e.u32(self.0);
    }
}

impl Encode for ConfigIn {
    fn encode(&self, e: &mut Encoder) {
        let mask = self.canonical_mask();
        e.u16(mask);
        let fields: [&dyn Encode; 9] = [
            &self.radius,
            &self.k,
            &self.ke,
            &self.kn,
            &self.direction,
            &self.roll,
            &self.timeout,
            &self.max_neighbors,
            &self.predict,
        ];
        for (bit, field) in fields.into_iter().enumerate() {
            if mask & (1 << bit) != 0 {
                field.encode(e);
            }
        }
    }
}

impl Encode for GvfParamsIn {
    fn encode(&self, e: &mut Encoder) {
        e.u8(0x0F);
        e.put(&self.ke);
        e.put(&self.kn);
        e.put(&self.direction);
        e.put(&self.roll);
    }
}

impl Encode for Axis {
    fn encode(&self, e: &mut Encoder) {
        let (tag, x) = match *self {
            Axis::Abs(b) => (0, b),
            Axis::Times(q) => (0xE0, q),
        };
        e.u8(tag);
        e.put(&x);
    }
}

/// A [`Ratio`], [`Gate`] or [`Dt`]: the tag of an [`F`], then the [`F`].
fn bounded(e: &mut Encoder, v: F) {
    e.u8(0xFF);
    e.put(&v);
}

impl Encode for Ratio {
    fn encode(&self, e: &mut Encoder) {
        bounded(e, self.0);
    }
}

impl Encode for Gate {
    fn encode(&self, e: &mut Encoder) {
        bounded(e, self.0);
    }
}

impl Encode for Dt {
    fn encode(&self, e: &mut Encoder) {
        bounded(e, self.0);
    }
}

impl Encode for Latency {
    fn encode(&self, e: &mut Encoder) {
        match *self {
            Latency::Value(n) => {
                e.u8(2);
                e.put(&n);
            }
            Latency::Timeout => e.u8(0xC0),
            Latency::TimeoutPlus1 => e.u8(0xE0),
        }
    }
}

impl Encode for Kind {
    fn encode(&self, e: &mut Encoder) {
        let index = Kind::ALL.iter().position(|k| k == self).expect("a kind");
        e.u8(index as u8);
    }
}

/// The structs whose `Arbitrary` is derived: their fields in order.
macro_rules! encode_fields {
    ($($ty:ty { $($field:ident),* }),* $(,)?) => {
        $(impl Encode for $ty {
            fn encode(&self, e: &mut Encoder) {
                $(e.put(&self.$field);)*
            }
        })*
    };
}

encode_fields! {
    WindIn { east, north, airspeed },
    VehicleIn { east, north, v_east, v_north, pitch },
    EllipseIn { cx, cy, a, b, alpha },
    LapIn { wind, dt, heading, turn, count },
    TickArgs { state, vehicle, cx, cy, time, input_ptr, out },
}
