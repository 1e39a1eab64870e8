//! The encoding of the arguments, the inverse of their decoding (for the seed corpus: each call's
//! own encoder in `src/ops/` writes its arguments with these).

use crate::args::{
    Axis, Buf, ConfigIn, Dir, F, GvfParamsIn, Id, Latency, Ptr, Size, TickArgs, Time, U, VehicleIn,
    WindIn,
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
    pub(crate) fn f(&mut self, v: F) {
        self.u8(0);
        self.u32(v.0.to_bits());
    }
    pub(crate) fn id(&mut self, v: Id) {
        match v {
            Id::Small(n) => self.u8(n % 10),
            Id::Own => self.u8(0x80),
            Id::Raw(n) => {
                self.u8(0xC0);
                self.u8(n);
            }
        }
    }
    pub(crate) fn time(&mut self, v: Time) {
        match v {
            Time::Same => self.u8(0),
            Time::Advance(d) => {
                self.u8(1);
                self.u16(d);
            }
            Time::Back(d) => {
                self.u8(2);
                self.u16(d);
            }
            Time::Set(t) => {
                self.u8(3);
                self.u32(t);
            }
            Time::NearWrap(d) => {
                self.u8(4);
                self.u16(d);
            }
        }
    }
    pub(crate) fn ptr(&mut self, v: Ptr) {
        self.u8(match v {
            Ptr::Valid => 0,
            Ptr::Null => 0xF0,
            Ptr::Misaligned => 0xF8,
        });
    }
    pub(crate) fn buf(&mut self, v: Buf) {
        match v {
            Buf::Valid(Size::Right) => self.u8(0),
            Buf::Valid(Size::Zero) => self.u8(0xE0),
            Buf::Valid(Size::Minus4) => self.u8(0xE4),
            Buf::Valid(Size::Plus4) => self.u8(0xE8),
            Buf::Valid(Size::Raw(n)) => {
                self.u8(0xEC);
                self.u32(n);
            }
            Buf::Null => self.u8(0xF0),
            Buf::Misaligned => self.u8(0xF8),
        }
    }
    pub(crate) fn dir(&mut self, v: Dir) {
        match v.0 {
            1 => self.u8(0),
            -1 => self.u8(1),
            0 => self.u8(2),
            s => {
                self.u8(3);
                self.u32(s as u32);
            }
        }
    }
    pub(crate) fn uval(&mut self, v: U) {
        self.u8(2);
        self.u32(v.0);
    }
    pub(crate) fn config(&mut self, c: &ConfigIn) {
        let mask = c.canonical_mask();
        self.u16(mask);
        let bit = |i: u32| mask & (1 << i) != 0;
        if bit(0) {
            self.f(c.radius);
        }
        if bit(1) {
            self.f(c.k);
        }
        if bit(2) {
            self.f(c.ke);
        }
        if bit(3) {
            self.f(c.kn);
        }
        if bit(4) {
            self.dir(c.direction);
        }
        if bit(5) {
            self.f(c.roll);
        }
        if bit(6) {
            self.uval(c.timeout);
        }
        if bit(7) {
            self.uval(c.max_neighbors);
        }
        if bit(8) {
            self.uval(c.predict);
        }
    }
    pub(crate) fn params(&mut self, p: &GvfParamsIn) {
        self.u8(0x0F);
        self.f(p.ke);
        self.f(p.kn);
        self.dir(p.direction);
        self.f(p.roll);
    }
    pub(crate) fn axis(&mut self, v: Axis) {
        match v {
            Axis::Abs(b) => {
                self.u8(0);
                self.f(b);
            }
            Axis::Times(q) => {
                self.u8(0xE0);
                self.f(q);
            }
        }
    }
    /// A [`crate::Ratio`], [`crate::Gate`] or [`crate::Dt`]: the tag of an [`crate::F`], then the [`crate::F`].
    pub(crate) fn bounded(&mut self, v: F) {
        self.u8(0xFF);
        self.f(v);
    }
    pub(crate) fn latency(&mut self, v: Latency) {
        match v {
            Latency::Value(n) => {
                self.u8(2);
                self.uval(n);
            }
            Latency::Timeout => self.u8(0xC0),
            Latency::TimeoutPlus1 => self.u8(0xE0),
        }
    }
    pub(crate) fn wind(&mut self, w: &WindIn) {
        self.f(w.east);
        self.f(w.north);
        self.f(w.airspeed);
    }
    pub(crate) fn tick_args(&mut self, a: &TickArgs) {
        self.ptr(a.state);
        self.vehicle(&a.vehicle);
        self.f(a.cx);
        self.f(a.cy);
        self.time(a.time);
        self.buf(a.input_ptr);
        self.buf(a.out);
    }

    pub(crate) fn vehicle(&mut self, v: &VehicleIn) {
        for x in [v.east, v.north, v.v_east, v.v_north, v.pitch] {
            self.f(x);
        }
    }
}
