//! The encoding, the inverse of the decoding, for the seed corpus ([`encode_ops`]).

use super::*;

/// Writes calls in the byte format [`decode_ops`] reads (floats as raw bits, `u32`s as raw values).
#[derive(Default)]
pub struct Encoder {
    /// The bytes so far.
    pub bytes: Vec<u8>,
}

impl Encoder {
    fn u8(&mut self, v: u8) {
        self.bytes.push(v);
    }
    fn u16(&mut self, v: u16) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    fn u32(&mut self, v: u32) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    fn f(&mut self, v: F) {
        self.u8(0);
        self.u32(v.0.to_bits());
    }
    fn id(&mut self, v: Id) {
        match v {
            Id::Small(n) => self.u8(n % 10),
            Id::Own => self.u8(0x80),
            Id::Raw(n) => {
                self.u8(0xC0);
                self.u8(n);
            }
        }
    }
    fn time(&mut self, v: Time) {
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
    fn ptr(&mut self, v: Ptr) {
        self.u8(match v {
            Ptr::Valid => 0,
            Ptr::Null => 0xF0,
            Ptr::Misaligned => 0xF8,
        });
    }
    fn buf(&mut self, v: Buf) {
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
    fn dir(&mut self, v: Dir) {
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
    fn uval(&mut self, v: U) {
        self.u8(2);
        self.u32(v.0);
    }
    fn config(&mut self, c: &ConfigIn) {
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
    fn params(&mut self, p: &GvfParamsIn) {
        self.u8(0x0F);
        self.f(p.ke);
        self.f(p.kn);
        self.dir(p.direction);
        self.f(p.roll);
    }
    fn axis(&mut self, v: Axis) {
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
    /// A [`Ratio`], [`Gate`] or [`Dt`]: the tag of an [`F`], then the [`F`].
    fn bounded(&mut self, v: F) {
        self.u8(0xFF);
        self.f(v);
    }
    fn latency(&mut self, v: Latency) {
        match v {
            Latency::Value(n) => {
                self.u8(2);
                self.uval(n);
            }
            Latency::Timeout => self.u8(0xC0),
            Latency::TimeoutPlus1 => self.u8(0xE0),
        }
    }
    fn wind(&mut self, w: &WindIn) {
        self.f(w.east);
        self.f(w.north);
        self.f(w.airspeed);
    }
    fn tick_args(&mut self, a: &TickArgs) {
        self.ptr(a.state);
        self.vehicle(&a.vehicle);
        self.f(a.cx);
        self.f(a.cy);
        self.time(a.time);
        self.buf(a.input_ptr);
        self.buf(a.out);
    }

    fn vehicle(&mut self, v: &VehicleIn) {
        for x in [v.east, v.north, v.v_east, v.v_north, v.pitch] {
            self.f(x);
        }
    }

    /// Appends one call.
    pub fn op(&mut self, op: &Op) {
        match *op {
            Op::Init {
                state,
                own,
                config,
                config_ptr,
            } => {
                self.u8(0);
                self.ptr(state);
                self.id(own);
                self.config(&config);
                self.buf(config_ptr);
            }
            Op::SetConfig {
                state,
                config,
                config_ptr,
            } => {
                self.u8(1);
                self.ptr(state);
                self.config(&config);
                self.buf(config_ptr);
            }
            Op::GetConfig { state, out } => {
                self.u8(2);
                self.ptr(state);
                self.buf(out);
            }
            Op::Register { state, id, sigma } => {
                self.u8(3);
                self.ptr(state);
                self.id(id);
                self.f(sigma);
            }
            Op::Clear { state } => {
                self.u8(4);
                self.ptr(state);
            }
            Op::RegTable {
                state,
                ac,
                nei,
                sigma,
            } => {
                self.u8(5);
                self.ptr(state);
                self.id(ac);
                self.id(nei);
                self.u16(sigma as u16);
            }
            Op::Receive {
                state,
                id,
                theta,
                time,
            } => {
                self.u8(6);
                self.ptr(state);
                self.id(id);
                self.f(theta);
                self.time(time);
            }
            Op::Step(args) => {
                self.u8(7);
                self.tick_args(&args);
            }
            Op::Count { state, out } => {
                self.u8(8);
                self.ptr(state);
                self.ptr(out);
            }
            Op::GetNeighbor {
                state,
                index,
                time,
                out,
            } => {
                self.u8(9);
                self.ptr(state);
                self.uval(index);
                self.time(time);
                self.buf(out);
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
                self.u8(10);
                self.params(&params);
                self.buf(params_ptr);
                self.f(cx);
                self.f(cy);
                self.f(radius);
                self.vehicle(&vehicle);
                self.ptr(vehicle_ptr);
                self.buf(out);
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
                self.u8(11);
                self.params(&params);
                self.buf(params_ptr);
                for x in [ellipse.cx, ellipse.cy, ellipse.a, ellipse.b, ellipse.alpha] {
                    self.f(x);
                }
                self.buf(ellipse_ptr);
                self.vehicle(&vehicle);
                self.ptr(vehicle_ptr);
                self.buf(out);
            }
            Op::Confinement {
                config,
                config_ptr,
                neighbors,
                out,
            } => {
                self.u8(12);
                self.config(&config);
                self.buf(config_ptr);
                self.uval(neighbors);
                self.ptr(out);
            }
            Op::Velocity {
                speed,
                course,
                east_out,
                north_out,
            } => {
                self.u8(13);
                self.f(speed);
                self.f(course);
                self.ptr(east_out);
                self.ptr(north_out);
            }
            Op::StatusName { status } => {
                self.u8(14);
                self.uval(status);
            }
            Op::InitStruct { kind, out } => {
                self.u8(15);
                let index = Kind::ALL.iter().position(|&k| k == kind).expect("a kind");
                self.u8(index as u8);
                self.ptr(out);
            }
            Op::SetEllipse { state, a, b, alpha } => {
                self.u8(16);
                self.ptr(state);
                self.f(a);
                self.axis(b);
                self.f(alpha);
            }
            Op::SetCircle { state, radius } => {
                self.u8(17);
                self.ptr(state);
                self.f(radius);
            }
            Op::GetShape { state, out } => {
                self.u8(18);
                self.ptr(state);
                self.ptr(out);
            }
            Op::StepEllipse(args) => {
                self.u8(19);
                self.tick_args(&args);
            }
            Op::StateConfinement {
                state,
                neighbors,
                out,
            } => {
                self.u8(20);
                self.ptr(state);
                self.uval(neighbors);
                self.ptr(out);
            }
            Op::SetWind {
                state,
                wind,
                wind_ptr,
            } => {
                self.u8(21);
                self.ptr(state);
                self.wind(&wind);
                self.buf(wind_ptr);
            }
            Op::GetWind {
                state,
                out,
                active_out,
            } => {
                self.u8(22);
                self.ptr(state);
                self.buf(out);
                self.ptr(active_out);
            }
            Op::SetWindBound { state, ratio } => {
                self.u8(23);
                self.ptr(state);
                self.bounded(ratio.0);
            }
            Op::GetWindBound { state, out } => {
                self.u8(24);
                self.ptr(state);
                self.ptr(out);
            }
            Op::StepWind(args) => {
                self.u8(25);
                self.tick_args(&args);
            }
            Op::SetLink {
                state,
                latency,
                gate,
            } => {
                self.u8(26);
                self.ptr(state);
                self.latency(latency);
                self.bounded(gate.0);
            }
            Op::GetLink {
                state,
                latency_out,
                gate_out,
            } => {
                self.u8(27);
                self.ptr(state);
                self.ptr(latency_out);
                self.ptr(gate_out);
            }
            Op::ReceiveGated {
                state,
                id,
                theta,
                time,
                speed,
            } => {
                self.u8(28);
                self.ptr(state);
                self.id(id);
                self.f(theta);
                self.time(time);
                self.f(speed);
            }
            Op::EstimatorInit { out, tau } => {
                self.u8(29);
                self.ptr(out);
                self.f(tau);
            }
            Op::EstimatorUpdate {
                estimator,
                east,
                north,
                dt,
            } => {
                self.u8(30);
                self.ptr(estimator);
                self.f(east);
                self.f(north);
                self.bounded(dt.0);
            }
            Op::EstimatorGet { estimator, out } => {
                self.u8(31);
                self.ptr(estimator);
                self.buf(out);
            }
            Op::EstimatorLap(lap) => {
                self.u8(32);
                self.wind(&lap.wind);
                self.bounded(lap.dt.0);
                self.f(lap.heading);
                self.f(lap.turn);
                self.u8(lap.count);
            }
            Op::GetWindCenter {
                state,
                radius,
                east_out,
                north_out,
            } => {
                self.u8(33);
                self.ptr(state);
                self.f(radius);
                self.ptr(east_out);
                self.ptr(north_out);
            }
        }
    }
}

/// The bytes that decode to `ops`.
pub fn encode_ops(ops: &[Op]) -> Vec<u8> {
    let mut e = Encoder::default();
    for op in ops {
        e.op(op);
    }
    e.bytes
}
