"""pprzlink v2 frames and message definitions, with the Python standard library only.

Frame layout (pprzlink v2 "pprz" transport): STX 0x99, length of the whole frame, sender id,
receiver id, (component << 4) | class id, message id, payload, ck_a, ck_b; the two checksum bytes
are a Fletcher sum over every byte from the length to the end of the payload. Payload fields are
little-endian in the order of messages.xml; a variable array (`type[]`) is a uint8 count followed by
its items, a fixed array (`type[N]`) its N items.

SPDX-License-Identifier: MIT OR Apache-2.0
"""

import struct
import xml.etree.ElementTree as ET

STX = 0x99

_SCALAR = {
    "uint8": "B", "int8": "b", "char": "c", "uint16": "H", "int16": "h",
    "uint32": "I", "int32": "i", "uint64": "Q", "int64": "q", "float": "f", "double": "d",
}


def checksum(data):
    """Fletcher checksum of `data` (bytes from the length byte to the end of the payload)."""
    ck_a = ck_b = 0
    for b in data:
        ck_a = (ck_a + b) & 0xFF
        ck_b = (ck_b + ck_a) & 0xFF
    return ck_a, ck_b


def pack_frame(sender, receiver, class_id, msg_id, payload, component=0):
    """A whole frame around `payload` (bytes)."""
    length = 8 + len(payload)
    if length > 255:
        raise ValueError("payload of %d bytes does not fit a pprzlink v2 frame" % len(payload))
    body = bytes([length, sender & 0xFF, receiver & 0xFF, ((component & 0x0F) << 4) | (class_id & 0x0F),
                  msg_id & 0xFF]) + bytes(payload)
    ck_a, ck_b = checksum(body)
    return bytes([STX]) + body + bytes([ck_a, ck_b])


class Frame:
    """One decoded frame: ids, class, message id, payload and the raw bytes."""

    __slots__ = ("sender", "receiver", "component", "class_id", "msg_id", "payload", "raw")

    def __init__(self, sender, receiver, component, class_id, msg_id, payload, raw):
        self.sender = sender
        self.receiver = receiver
        self.component = component
        self.class_id = class_id
        self.msg_id = msg_id
        self.payload = payload
        self.raw = raw


def split_frames(data):
    """Every valid frame in a datagram, in order; bytes outside frames and frames with a bad
    checksum are skipped. Returns (frames, bad_checksums)."""
    frames = []
    bad = 0
    i = 0
    n = len(data)
    while i < n:
        if data[i] != STX:
            i += 1
            continue
        if i + 1 >= n:
            break
        length = data[i + 1]
        if length < 8 or i + length > n:
            i += 1
            continue
        body = data[i + 1:i + length - 2]
        if checksum(body) != (data[i + length - 2], data[i + length - 1]):
            bad += 1
            i += 1
            continue
        cc = data[i + 4]
        frames.append(Frame(data[i + 2], data[i + 3], cc >> 4, cc & 0x0F, data[i + 5],
                            bytes(data[i + 6:i + length - 2]), bytes(data[i:i + length])))
        i += length
    return frames, bad


class Message:
    """A message definition: name, class, id and fields [(name, type)]."""

    def __init__(self, name, class_name, class_id, msg_id, fields):
        self.name = name
        self.class_name = class_name
        self.class_id = class_id
        self.msg_id = msg_id
        self.fields = fields

    def decode(self, payload):
        """Field values by name; raises ValueError on a short payload."""
        out = {}
        pos = 0
        try:
            for name, typ in self.fields:
                if typ.endswith("]"):
                    base, count = typ[:-1].split("[")
                    if count == "":
                        count = payload[pos]
                        pos += 1
                    else:
                        count = int(count)
                    fmt = _SCALAR[base]
                    size = struct.calcsize(fmt)
                    if base == "char":
                        out[name] = payload[pos:pos + count].decode("latin-1")
                    else:
                        out[name] = list(struct.unpack_from("<%d%s" % (count, fmt), payload, pos))
                    pos += size * count
                else:
                    fmt = _SCALAR[typ]
                    (v,) = struct.unpack_from("<" + fmt, payload, pos)
                    out[name] = v.decode("latin-1") if typ == "char" else v
                    pos += struct.calcsize(fmt)
        except (struct.error, IndexError) as e:
            raise ValueError("%s: payload of %d bytes too short (%s)" % (self.name, len(payload), e))
        return out

    def encode(self, **values):
        """The payload of this message from field values (every field required)."""
        out = bytearray()
        for name, typ in self.fields:
            if name not in values:
                raise ValueError("%s: field %s missing" % (self.name, name))
            v = values[name]
            if typ.endswith("]"):
                base, count = typ[:-1].split("[")
                items = list(v.encode("latin-1") if isinstance(v, str) else v)
                if count == "":
                    out.append(len(items))
                elif int(count) != len(items):
                    raise ValueError("%s: %s needs %s items" % (self.name, name, count))
                fmt = "B" if base == "char" else _SCALAR[base]
                out += struct.pack("<%d%s" % (len(items), fmt), *items)
            else:
                out += struct.pack("<" + _SCALAR[typ], v)
        return bytes(out)


class Messages:
    """The message set of a messages.xml (the tree's var/messages.xml after `make static_h`)."""

    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.by_name = {}
        self.by_id = {}
        for cl in root.findall("msg_class"):
            cname = cl.get("name")
            cid = int(cl.get("id"))
            for m in cl.findall("message"):
                fields = [(f.get("name"), f.get("type")) for f in m.findall("field")]
                msg = Message(m.get("name"), cname, cid, int(m.get("id")), fields)
                self.by_name[(cname, msg.name)] = msg
                self.by_id[(cid, msg.msg_id)] = msg

    def get(self, class_name, name):
        try:
            return self.by_name[(class_name, name)]
        except KeyError:
            raise KeyError("message %s of class %s is not in messages.xml" % (name, class_name))

    def lookup(self, frame):
        return self.by_id.get((frame.class_id, frame.msg_id))

    def frame(self, class_name, name, sender, receiver, **values):
        msg = self.get(class_name, name)
        return pack_frame(sender, receiver, msg.class_id, msg.msg_id, msg.encode(**values))
