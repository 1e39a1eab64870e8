#!/usr/bin/env python3
"""Write a messages.xml for a Paparazzi tree of 2024 that carries pprzlink 2025's telemetry messages
GVF (10 fields since pprzlink 2025-06) and GVF_IK, and is otherwise the tree's own pinned set.

pprzlink master's whole message set does not build a 2024 tree (GPS_RTK and RC_xCH were renamed), so
this is how the module is checked against the newer GVF message inside an older tree. Installed as
conf/messages.xml, Paparazzi's `make static_h` validates and uses it.

usage: pprz_messages_2025.py PINNED_MESSAGES_XML MASTER_MESSAGES_XML OUT
"""
import re
import sys


def message_block(text, name):
    m = re.search(r'[ \t]*<message name="%s" id="(\d+)".*?</message>\n' % re.escape(name), text, re.S)
    return m


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    pinned = open(sys.argv[1], encoding="utf-8").read()
    master = open(sys.argv[2], encoding="utf-8").read()
    out = pinned
    for name in ("GVF", "GVF_IK"):
        new = message_block(master, name)
        if new is None:
            sys.exit("pprz_messages_2025: no message %s in %s" % (name, sys.argv[2]))
        old = message_block(out, name)
        if old is not None:
            out = out[: old.start()] + new.group(0) + out[old.end():]
            continue
        # a new message: its id must be free in the telemetry class of the pinned set
        tele = re.search(r'<msg_class name="telemetry".*?</msg_class>', out, re.S)
        ids = set(re.findall(r'<message name="[^"]+" id="(\d+)"', tele.group(0)))
        if new.group(1) in ids:
            sys.exit("pprz_messages_2025: id %s of %s is taken in the pinned set" % (new.group(1), name))
        gvf = message_block(out, "GVF")
        out = out[: gvf.end()] + "\n" + new.group(0) + out[gvf.end():]
    open(sys.argv[3], "w", encoding="utf-8").write(out)


if __name__ == "__main__":
    main()
