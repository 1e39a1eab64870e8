#!/usr/bin/env python3
"""dcf_flight_plan: `dcf_flight.py plan` and `components`, the aircraft, altitude separations and take-off
times of an NPS formation flight (scripts/paparazzi-flight), checked against the formation and conf.xml.

Only the Python standard library is needed. SPDX-License-Identifier: MIT OR Apache-2.0
"""

import json
import xml.etree.ElementTree as ET

from dcf_flight_base import FlightError, components, read_record


FORMATION_PLAN = "flight_plans/gvf_dcf/dcf_formation.xml"
MIN_AIRCRAFT, MAX_AIRCRAFT = 2, 8


def default_alt_sep(n):
    """Altitude above the formation altitude of each of n aircraft (m): 0, 2, 5, 7, 10, 12, 15, 17,
    alternately 2 and 3 m apart, the paper's 0, 2, 5 for three aircraft."""
    return [5 * (k // 2) + 2 * (k % 2) for k in range(n)]


def default_takeoff(n):
    """Take-off time of each of n aircraft (s): every 15 s from 25 s, the paper's 25, 40, 55 for three."""
    return [25 + 15 * k for k in range(n)]


def number_list(text, what, kind=float):
    try:
        return [kind(x) for x in text.split(",")]
    except ValueError:
        raise FlightError("%s %r: expected comma-separated numbers" % (what, text))


def formation_aircraft(conf_path):
    """{ac_id: name} of the conf.xml's NPS formation aircraft: DCF_NPS_<id> entries with the
    formation flight plan (dcf_formation.xml)."""
    out = {}
    for a in ET.parse(conf_path).getroot().iter("aircraft"):
        name, ac = a.get("name", ""), int(a.get("ac_id", "0"))
        if name == "DCF_NPS_%d" % ac and a.get("flight_plan") == FORMATION_PLAN:
            out[ac] = name
    return out


def plan(formation_path, conf_path, aircraft=None, alt_sep=None, takeoff=None, kill=None):
    """The flight's aircraft (AC_IDs, take-off order), the formation's ids mapped onto them, each
    aircraft's altitude separation (m) and take-off time (s). `aircraft`, `alt_sep`, `takeoff`:
    comma-separated text or None (the formation's ids; default_alt_sep; default_takeoff). `kill`:
    AC_IDs stopped in flight (comma-separated or None); the formation left must keep at least two
    aircraft together. Also returns the components left ("components", lists of AC_IDs)."""
    with open(formation_path) as f:
        data = json.load(f)
    ids = [int(i) for i in data["ids"]]
    acs = number_list(aircraft, "--aircraft", int) if aircraft else list(ids)
    if not MIN_AIRCRAFT <= len(acs) <= MAX_AIRCRAFT:
        raise FlightError("%d aircraft (%s): the NPS flight flies %d to %d"
                          % (len(acs), ",".join(map(str, acs)), MIN_AIRCRAFT, MAX_AIRCRAFT))
    if len(set(acs)) != len(acs):
        raise FlightError("--aircraft %s: an aircraft twice" % ",".join(map(str, acs)))
    known = formation_aircraft(conf_path)
    unknown = [a for a in acs if a not in known]
    if unknown:
        raise FlightError("aircraft %s: not NPS formation aircraft of %s (those are %s: DCF_NPS_<id> with %s)"
                          % (unknown, conf_path, ",".join(map(str, sorted(known))), FORMATION_PLAN))
    if len(ids) != len(acs):
        raise FlightError("%s has %d aircraft (ids %s), --aircraft gives %d (%s)"
                          % (formation_path, len(ids), ids, len(acs), ",".join(map(str, acs))))
    mapping = {} if ids == acs else dict(zip(ids, acs))
    if mapping and sorted(ids) == sorted(acs):
        # the same aircraft in another take-off order: no renaming needed
        mapping = {}
    sep = number_list(alt_sep, "--alt-sep") if alt_sep else default_alt_sep(len(acs))
    tko = number_list(takeoff, "--takeoff") if takeoff else default_takeoff(len(acs))
    for name, v in (("--alt-sep", sep), ("--takeoff", tko)):
        if len(v) != len(acs):
            raise FlightError("%s has %d values for %d aircraft" % (name, len(v), len(acs)))
    if any(t < 0 for t in tko) or any(b <= a for a, b in zip(tko, tko[1:])):
        raise FlightError("--takeoff %s: times must be increasing from 0" % ",".join("%g" % t for t in tko))
    if any(abs(x) > 100 for x in sep):
        raise FlightError("--alt-sep: more than 100 m from the formation altitude")
    killed = number_list(kill, "--kill", int) if kill else []
    bad = [k for k in killed if k not in acs]
    if bad:
        raise FlightError("--kill %s: not among the aircraft %s" % (bad, ",".join(map(str, acs))))
    as_ac = dict(zip(ids, acs)) if mapping else {i: i for i in ids}
    topo = [[int(round(float(x))) for x in row] for row in data["topology"]]
    angles = data.get("desired_intervehicle_angles", [0] * (len(topo[0]) if topo else 0))
    ac_ids = [as_ac[i] for i in ids]
    alive = [i for i in ac_ids if i not in killed]
    edges = [e for e in range(len(angles)) if all(ac_ids[r] not in killed for r in range(len(ids)) if topo[r][e] != 0)]
    comps = components(alive, [[topo[ac_ids.index(i)][e] for e in edges] for i in alive])
    if killed and not any(len(c) >= 2 for c in comps):
        raise FlightError("--kill %s leaves no two aircraft linked (%s): nothing to judge"
                          % (",".join(map(str, killed)), "; ".join(",".join(map(str, c)) for c in comps)))
    return {"aircraft": acs, "map": mapping, "alt_sep": sep, "takeoff": tko, "components": comps}


def components_cmd(args):
    _, events = read_record(args.record)
    sw = next((e for e in events if e["event"] == "formation_switch"), None)
    if sw is None:
        raise FlightError("%s: no formation_switch event" % args.record)
    killed = {e["ac"] for e in events if e["event"] == "kill"}
    ids = sw["ids"]
    edges = [e for e in range(len(sw["angles_ddeg"]))
             if all(ids[r] not in killed for r in range(len(ids)) if sw["topology"][r][e] != 0)]
    alive = [i for i in ids if i not in killed]
    for c in components(alive, [[sw["topology"][ids.index(i)][e] for e in edges] for i in alive]):
        print(",".join(map(str, c)))
    return 0


def plan_cmd(args):
    p = plan(args.formation, args.conf, args.aircraft, args.alt_sep, args.takeoff, args.kill)
    g = lambda v: "%g" % v
    print("aircraft=(%s)" % " ".join(map(str, p["aircraft"])))
    print("alt_sep=(%s)" % " ".join(map(g, p["alt_sep"])))
    print("takeoff=%s" % ",".join(map(g, p["takeoff"])))
    print("formation_map=%s" % ",".join("%d=%d" % kv for kv in sorted(p["map"].items())))
    if args.kill:
        print("components_left=(%s)" % " ".join(",".join(map(str, c)) for c in p["components"]))
    return 0
