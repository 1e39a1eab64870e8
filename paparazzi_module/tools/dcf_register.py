#!/usr/bin/env python3
"""dcf_register: register a gvf_dcf formation from the ground, checked first.

Runs `dcf-sim check` on the formation JSON with the aircraft that fly (a cycle, a disconnected
graph, ids that are not the aircraft, r - pi k N < 1 m, or two aircraft at one altitude on close
targets refuse it: exit status 1, with the reasons and their fixes), then gives the DCF_REG_TABLE
registrations in the order upstream's dcfInitTables.py sends them: a clear (nei_id 0) to every
aircraft, then for each edge both ends get the other as neighbour with
desired_sigma = B[end][edge] x angle (tenths of a degree).

  --send print (default): one line per message, `ac_id nei_id desired_sigma`, on standard output
                          (the check's report goes to standard error);
  --send ivy:             the same messages on the Ivy bus, as Paparazzi's ground tools send them
                          (pprzlink's IvyMessagesInterface; needs ivy-python and pprzlink's Python,
                          found through PAPARAZZI_HOME as dcfInitTables.py finds them).

Example, the paper's formation flown at 30 / 32 / 35 m:

  dcf_register.py --formation paparazzi_module/conf/formations/dcf_paper_3ac.json \\
      --aircraft 21,22,23 --altitude-separation-m 0,2,5 --send ivy

SPDX-License-Identifier: MIT OR Apache-2.0
"""

import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dcf_relay  # noqa: E402
from dcf_relay import RelayError  # noqa: E402


def parse_ids(text):
    try:
        ids = [int(x) for x in text.split(",")]
    except ValueError:
        raise RelayError("--aircraft %s: expected AC_IDs separated by commas, e.g. 21,22,23" % text)
    if len(set(ids)) != len(ids) or not all(1 <= i <= 254 for i in ids):
        raise RelayError("--aircraft %s: duplicate or invalid id" % text)
    return ids


def parse_map(text):
    mapping = {}
    for pair in text.split(","):
        try:
            a, b = pair.split("=")
            mapping[int(a)] = int(b)
        except ValueError:
            raise RelayError("--map %s: expected FORMATION_ID=AC_ID pairs, e.g. 1=21,2=22" % text)
    return mapping


def ivy_interface(bus=None):
    """pprzlink's Ivy interface and message class, or RelayError when no Ivy binding imports."""
    home = os.environ.get("PAPARAZZI_HOME")
    if home:
        for sub in ("var/lib/python", "sw/ext/pprzlink/lib/v2.0/python"):
            sys.path.append(os.path.join(home, sub))
    try:
        from pprzlink.ivy import IvyMessagesInterface
        from pprzlink.message import PprzMessage
    except ImportError as e:
        raise RelayError(
            "--send ivy: no Ivy Python binding (%s). Use --send print and send the printed "
            "registrations yourself (dcfInitTables.py with the same JSON sends exactly these, now "
            "checked), or install ivy-python (pip install ivy-python) and set PAPARAZZI_HOME so that "
            "pprzlink's Python is found" % e)
    kwargs = {"ivy_bus": bus} if bus else {}
    return IvyMessagesInterface("dcf_register", **kwargs), PprzMessage


def send_ivy(regs, bus=None, wait_s=2.0):
    interface, PprzMessage = ivy_interface(bus)
    try:
        time.sleep(wait_s)          # let the bus connect, as dcfInitTables.py does
        for ac_id, nei_id, sigma in regs:
            msg = PprzMessage("datalink", "DCF_REG_TABLE")
            msg["ac_id"] = ac_id
            msg["nei_id"] = nei_id
            msg["desired_sigma"] = sigma
            interface.send(msg)
        time.sleep(wait_s)
    finally:
        interface.shutdown()


def parser():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog="See paparazzi_module/README.md, 'Ground side'.")
    p.add_argument("--formation", required=True, help="formation JSON (ids, topology, desired_intervehicle_angles "
                   "in tenths of a degree)")
    p.add_argument("--aircraft", required=True, metavar="ID,ID,..", help="the AC_IDs that fly, e.g. 21,22,23")
    p.add_argument("--map", help="formation ids to AC_IDs, e.g. 1=21,2=22,3=23 (default: as they are)")
    p.add_argument("--vehicle", choices=("fixedwing", "rover"), default="fixedwing",
                   help="rover: the rovers' default --min-distance-m (3 m)")
    dcf_relay.add_check_arguments(p)
    p.add_argument("--send", choices=("print", "ivy"), default="print",
                   help="print the registrations (default) or send them on the Ivy bus")
    p.add_argument("--ivy-bus", help="Ivy bus address (default: pprzlink's, as the other ground tools)")
    return p


def main(argv=None):
    args = parser().parse_args(argv)
    try:
        aircraft = parse_ids(args.aircraft)
        mapping = parse_map(args.map) if args.map else None
        ids, topology, angles = dcf_relay.load_formation(args.formation, aircraft, mapping)
        report = dcf_relay.check_formation(args.formation, ids, aircraft, dcf_relay.check_options(args),
                                           args.dcf_sim)
        sys.stderr.write(report)
        regs = dcf_relay.registrations(ids, topology, angles)
        if args.send == "ivy":
            send_ivy(regs, args.ivy_bus)
            print("dcf_register: sent %d DCF_REG_TABLE messages on the Ivy bus" % len(regs))
        else:
            print("# DCF_REG_TABLE, in the order dcfInitTables.py sends them: ac_id nei_id desired_sigma "
                  "(tenths of a degree)")
            for ac_id, nei_id, sigma in regs:
                print("%d %d %d" % (ac_id, nei_id, sigma))
    except RelayError as e:
        print("dcf_register: error: %s" % e, file=sys.stderr, flush=True)
        return 1
    except (OSError, ValueError, KeyError) as e:
        print("dcf_register: error: %s: %s" % (args.formation, e), file=sys.stderr, flush=True)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
