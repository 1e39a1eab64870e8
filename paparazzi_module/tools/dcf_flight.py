#!/usr/bin/env python3
"""dcf_flight: turn a formation flight recorded by dcf_relay.py into dcf-sim's formats, and judge it.

  export  the recording (JSON lines) -> timeseries.csv in dcf-sim's columns (positions relative to
          the formation centre, radius command, roll set point, edge errors from the positions,
          the on-board errors of the DCF telemetry), scenario.toml (the same flight for dcf-sim:
          radius, gain, measured speed, link rate, loss, blackouts, the aircraft's positions and
          headings at the formation switch) and flight.json (what the CSV does not carry: blocks,
          altitude, roll set points over the whole flight, INFO_MSG, relay counters, pacing).
          `dcf-sim analyze scenario.toml --csv timeseries.csv --out DIR` then writes summary.json
          and the plots; `dcf-sim run scenario.toml` flies the same flight in dcf-sim.
  check   asserts a flight's properties and compares it with dcf-sim's flight (see --help).
  plan    the aircraft, altitude separations and take-off times of an NPS formation flight
          (scripts/paparazzi-flight): checked against the formation and conf.xml, as shell lines.

Only the Python standard library is needed. SPDX-License-Identifier: MIT OR Apache-2.0
"""

import argparse
import bisect
import json
import math
import os
import statistics
import sys
import types
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from dcf_flight_base import FlightError, components, read_record, wrap  # noqa: E402,F401
from dcf_flight_check import (check, compared_rates, load_json, max_error_after,  # noqa: E402,F401
                              report, saturated_share, smoothed_settle_time)
from dcf_flight_plan import (FORMATION_PLAN, MAX_AIRCRAFT, MIN_AIRCRAFT, components_cmd,  # noqa: E402,F401
                             default_alt_sep, default_takeoff, formation_aircraft, number_list,
                             plan, plan_cmd)
from dcf_flight_shapes import (EllipsePhase, circle_phase_rad, nominal_size_m, shape_toml,  # noqa: E402,F401
                               wind_toml, wind_vector)


# Paparazzi's fixed-point units (math/pprz_algebra_int.h): positions INT32_POS_FRAC 8, speeds
# INT32_SPEED_FRAC 19
POS_M_PER_UNIT = 1.0 / (1 << 8)
SPEED_MPS_PER_UNIT = 1.0 / (1 << 19)


def airframe_params(path):
    """The DCF section and the roll limit of an airframe XML (defaults of the module otherwise);
    for a rover also the steering guidance's MAX_DELTA and DRIVE_SHAFT_DISTANCE."""
    p = {"RADIUS": 80.0, "GAIN_K": 10.0, "KE": 1.0, "KN": 1.0, "S": 1.0, "TIMEOUT": 1500.0,
         "BROADTIME": 200.0, "MAX_NEIGHBORS": 4.0, "ROLL_MAX_SETPOINT": 35.0, "NOMINAL_AIRSPEED": 13.0,
         "MAX_DELTA": 15.0, "DRIVE_SHAFT_DISTANCE": 0.25, "WIND_RATIO_MAX": 0.5, "WIND_TAU": 60.0}
    root = ET.parse(path).getroot()
    for mod in root.iter("module"):
        if mod.get("name") == "guidance" and mod.get("type") == "rover_steering":
            for d in mod.findall("define"):
                if d.get("name") in ("MAX_DELTA", "DRIVE_SHAFT_DISTANCE"):
                    p[d.get("name")] = float(d.get("value"))
    for sec in root.iter("section"):
        prefix = sec.get("prefix") or ""
        for d in sec.findall("define"):
            name = d.get("name")
            key = name if prefix in ("DCF_", "H_CTL_") else None
            if sec.get("name") == "MISC" and name == "NOMINAL_AIRSPEED":
                key = name
            if key in p:
                try:
                    p[key] = float(d.get("value"))
                except ValueError:
                    pass
    return p


def flight_plan_ground_alt(path):
    return float(ET.parse(path).getroot().get("ground_alt", "0"))


def last_before(samples, times, t):
    """The last sample at or before t (samples sorted by time), or None."""
    i = bisect.bisect_right(times, t) - 1
    return samples[i][1] if i >= 0 else None


def interp(times, values, t):
    i = bisect.bisect_right(times, t)
    if i == 0 or i >= len(times):
        return None
    t0, t1 = times[i - 1], times[i]
    if t1 - t0 > 2.0:      # a gap in the telemetry: no position
        return None
    w = (t - t0) / (t1 - t0) if t1 > t0 else 0.0
    return values[i - 1] + w * (values[i] - values[i - 1])


def regular_times(received, period, window=41):
    """The times at which an aircraft sent a periodic message, from the times the relay received
    them. The aircraft sends it every `period` s of its simulated time; reception adds a delay (UDP,
    the relay's loop, several frames in one datagram) of up to a few tenths of a simulated second
    at time factor 10, which would put a 13 m/s aircraft metres off its place on the circle. Each
    message gets the slot of the period grid nearest to its reception (never an earlier one than the
    previous message's), the grid's offset being the running median of the recent receptions'
    offsets. (Counting messages instead is thrown off for good by one lost or extra message; NPS
    sends in bursts, every 0.4 s of simulated time at time factor 10, and catches up after a stall.)"""
    out = []
    recent = []
    last = None
    for t in received:
        offset = sorted(recent)[len(recent) // 2] if recent else t
        k = int(round((t - offset) / period))
        if last is not None and k < last:
            k = last
        last = k
        out.append(offset + k * period)
        recent.append(t - k * period)
        if len(recent) > window:
            recent.pop(0)
    return out


class Telemetry:
    """What export needs from one vehicle's recorded messages, whichever firmware sent them:
    positions (m, east and north of the local frame), the current block, ground speeds (m/s),
    altitudes above the ground (m, fixed-wing only) and the set point judged against a limit (deg:
    the fixed-wing's roll set point of DESIRED, the rover's steering angle sr_delta)."""

    def __init__(self, msgs, vehicle, ground_alt=0.0, steering_index=None):
        self.vehicle = vehicle
        if vehicle == "rover":
            fp = msgs.get("ROTORCRAFT_FP", [])
            self.pos = [(t, f["east"] * POS_M_PER_UNIT, f["north"] * POS_M_PER_UNIT) for t, f in fp]
            self.speed = [(t, math.hypot(f["veast"], f["vnorth"]) * SPEED_MPS_PER_UNIT) for t, f in fp]
            self.block = [(t, f["cur_block"]) for t, f in msgs.get("ROTORCRAFT_NAV_STATUS", [])]
            self.alt = []
            self.velocity = []
            self.setpoint = [(t, f["value"]) for t, f in msgs.get("DL_VALUE", [])
                             if steering_index is not None and f["index"] == steering_index]
        else:
            nav = msgs.get("NAVIGATION", [])
            self.pos = [(t, f["pos_x"], f["pos_y"]) for t, f in nav]
            gps = msgs.get("GPS", [])
            self.speed = [(t, f["speed"] / 100.0) for t, f in gps]
            # the ground velocity (east, north) [m/s] from the course (decideg, clockwise from north)
            self.velocity = [(t, f["speed"] / 100.0 * math.sin(math.radians(f["course"] / 10.0)),
                              f["speed"] / 100.0 * math.cos(math.radians(f["course"] / 10.0))) for t, f in gps
                             if "course" in f]
            self.block = [(t, f["cur_block"]) for t, f in nav]
            self.alt = [(t, f["alt"] / 1000.0 - ground_alt) for t, f in gps]
            self.setpoint = [(t, math.degrees(f["roll"])) for t, f in msgs.get("DESIRED", [])]


# the period of each vehicle kind's position message (NAVIGATION, ROTORCRAFT_FP) in its telemetry
POSITION_PERIOD_S = {"fixedwing": 0.5, "rover": 0.25}


def motion_slotted_times(received, xy, speeds, period, window=41, min_speed_mps=0.2):
    """Send times of a periodic position message that also carries the speed (a rover's
    ROTORCRAFT_FP), from the relay's reception times. Consecutive messages are `period` apart in
    the vehicle's time, or a multiple of it when some were lost: the distance driven between them
    over the speed says how many periods, where reception times cannot (NPS sends in bursts: two
    messages at once, then none for 0.4 s, which regular_times' nearest slot splits the wrong way
    half of the time, 0.25 s off, 3 degrees of phase at 13 deg/s). Standing still (below
    min_speed_mps) the reception times count. The grid's offset is the minimum of the receptions'
    offsets over the `window` messages around each one: a message is never received before it was sent,
    and a median of offsets that come in two groups (the burst's first and second message) would
    flip between them."""
    slots = []
    k = 0
    for i, t in enumerate(received):
        if i > 0:
            v = 0.5 * (speeds[i] + speeds[i - 1])
            if v >= min_speed_mps:
                d = math.hypot(xy[i][0] - xy[i - 1][0], xy[i][1] - xy[i - 1][1])
                gap = int(round(d / (v * period)))
            else:
                gap = int(round((t - received[i - 1]) / period))
            k += max(1, gap)
        slots.append(k)
    offsets = [t - k * period for t, k in zip(received, slots)]
    half = window // 2
    return [min(offsets[max(0, i - half):i + half + 1]) + k * period for i, k in enumerate(slots)]


def survivors(ids, topology, angles, killed, keep=None):
    """The formation without the `killed` aircraft and their edges, cut to the component `keep` (a
    list of ids; default: the survivors, which must then be connected). Returns (ids, topology,
    angles)."""
    alive = [i for i in ids if i not in killed]
    edges = [e for e in range(len(angles))
             if all(ids[r] not in killed for r in range(len(ids)) if topology[r][e] != 0)]
    rows = {i: [topology[ids.index(i)][e] for e in edges] for i in alive}
    comps = components(alive, [rows[i] for i in alive])
    if keep is None:
        if len(comps) > 1:
            raise FlightError("stopping aircraft %s disconnected the formation into %d components (%s): "
                              "judge each with --ids"
                              % (sorted(killed), len(comps), "; ".join(",".join(map(str, c)) for c in comps)))
        keep = comps[0]
    keep = [int(i) for i in keep]
    if sorted(keep) not in [sorted(c) for c in comps]:
        raise FlightError("--ids %s is not a component of the surviving formation (components: %s)"
                          % (",".join(map(str, keep)), "; ".join(",".join(map(str, c)) for c in comps)))
    keep = [i for i in alive if i in keep]
    cols = [k for k, e in enumerate(edges) if any(rows[i][k] != 0 for i in keep)]
    return keep, [[rows[i][k] for k in cols] for i in keep], [angles[edges[k]] for k in cols]


def load_flight(args):
    """The recording and what the export needs around it, as one namespace: the airframe, the
    formation at the switch (the survivors after a --kill, from the last stop), each aircraft's
    telemetry."""
    f = types.SimpleNamespace(af=airframe_params(args.airframe), ground=flight_plan_ground_alt(args.flight_plan))
    f.series, f.events = read_record(args.record)
    ev = {e["event"]: e for e in f.events}
    if "formation_switch" not in ev:
        raise FlightError("%s: the relay never switched to the formation (no formation_switch event)" % args.record)
    f.start, f.sw = ev["start"], ev["formation_switch"]
    f.stats = ev.get("stats", {})
    f.blocks = f.start["blocks"]
    f.ids, f.topology, f.angles, f.t_sw = f.sw["ids"], f.sw["topology"], f.sw["angles_ddeg"], f.sw["t"]
    # aircraft stopped in flight (dcf_relay.py --kill): the survivors are judged from the last stop
    f.kills = [e for e in f.events if e["event"] == "kill"]
    killed = sorted(e["ac"] for e in f.kills)
    f.t0 = f.t_sw + max(e["t_formation"] for e in f.kills) if f.kills else f.t_sw
    keep = [int(x) for x in args.ids.split(",")] if args.ids else None
    if f.kills or keep:
        f.ids, f.topology, f.angles = survivors(f.ids, f.topology, f.angles, killed, keep)
        if len(f.ids) < 2:
            raise FlightError("aircraft %s alone: no inter-vehicle error to judge" % f.ids)
    f.fblock = f.blocks.index(args.formation_block)
    f.s = 1.0 if f.af["S"] >= 0 else -1.0
    for i in f.ids:
        if i not in f.series and str(i) not in f.series:
            raise FlightError("no telemetry from aircraft %d" % i)
    f.ser = {i: f.series.get(i) or f.series.get(str(i)) for i in f.ids}
    f.vehicle = args.vehicle or f.start.get("vehicle", "fixedwing")
    steering_index = (f.start.get("poll_settings") or {}).get("sr_delta")
    if f.vehicle == "rover" and steering_index is None:
        raise FlightError("%s: a rover flight needs the steering angle (dcf_relay.py --poll-setting sr_delta)"
                          % args.record)
    f.tel = {i: Telemetry(f.ser[i], f.vehicle, f.ground, steering_index) for i in f.ids}
    f.nav_period = args.nav_period or POSITION_PERIOD_S[f.vehicle]
    return f


def flown_shape(f, args):
    """The formation's centre (GVF p[0], p[1] while flying the formation block), the shape flown
    (p = centre, a, b, alpha: circles have a = b, alpha 0), its phase and the wind."""
    centres, shapes = [], []
    for i in f.ids:
        g = [(t, m) for t, m in f.ser[i].get("GVF", []) if t >= f.t_sw + 2.0]
        if not g:
            raise FlightError("aircraft %d sent no GVF telemetry in the formation" % i)
        centres.append((g[0][1]["p"][0], g[0][1]["p"][1]))
        shapes.append(tuple(g[-1][1]["p"][2:5]) if len(g[-1][1]["p"]) >= 5 else None)
    f.cx, f.cy = centres[0]
    if any(math.hypot(x - f.cx, y - f.cy) > 0.5 for x, y in centres):
        raise FlightError("the aircraft fly around different centres: %s" % centres)
    f.ellipse = None
    if shapes[0] is not None and (abs(shapes[0][0] - shapes[0][1]) > 1e-3 * shapes[0][0] or abs(shapes[0][2]) > 1e-6):
        a0, b0, alpha0 = shapes[0]
        for sh in shapes[1:]:
            if sh is None or abs(sh[1] / sh[0] - b0 / a0) > 1e-3 or abs(sh[2] - alpha0) > 1e-4:
                raise FlightError("the aircraft fly different ellipse families: %s" % shapes)
        f.ellipse = {"aspect": b0 / a0, "alpha_rad": alpha0, "a_m": a0, "b_m": b0}
    f.phase_of = (EllipsePhase(f.ellipse["aspect"], f.ellipse["alpha_rad"]).phase_rad if f.ellipse
                  else circle_phase_rad)
    f.wind = wind_vector(args.wind) if args.wind else None
    f.size_m = nominal_size_m(f.af, args.ellipse)


def positions(f, args):
    """Each aircraft's positions around the centre on the times they were sent, the window judged
    (f.duration from f.t0) and the formation's edges."""
    f.nav = {}
    for i in f.ids:
        n = f.tel[i].pos
        if not n:
            raise FlightError("no position telemetry from aircraft %d" % i)
        if f.vehicle == "rover":
            times = motion_slotted_times([t for t, _, _ in n], [(x, y) for _, x, y in n],
                                         [v for _, v in f.tel[i].speed], f.nav_period)
        else:
            times = regular_times([t for t, _, _ in n], f.nav_period)
        f.nav[i] = (times, [x - f.cx for _, x, _ in n], [y - f.cy for _, _, y in n])
    t_end = min(f.nav[i][0][-1] for i in f.ids)
    f.duration = min(args.duration - (f.t0 - f.t_sw), t_end - f.t0) if args.duration else t_end - f.t0
    if f.duration < 60:
        raise FlightError("only %.0f s recorded after the formation switch%s" % (
            f.duration, " and the last aircraft stopped" if f.kills else ""))
    f.edges = []
    for k in range(len(f.angles)):
        tail = next(r for r in range(len(f.ids)) if f.topology[r][k] == 1)
        head = next(r for r in range(len(f.ids)) if f.topology[r][k] == -1)
        f.edges.append((tail, head, math.radians(f.angles[k] / 10.0)))


def csv_header(f):
    head = ["t_s"]
    for i in f.ids:
        head += ["east_%d_m" % i, "north_%d_m" % i, "distance_%d_m" % i, "radius_cmd_%d_m" % i, "roll_%d_deg" % i]
        if f.vehicle == "rover":
            head.append("steering_%d_deg" % i)
    for k, (a, b, _) in enumerate(f.edges):
        head.append("e%d_%d_%d_deg" % (k + 1, f.ids[a], f.ids[b]))
    for k, (a, b, _) in enumerate(f.edges):
        head.append("onboard_e%d_%d_%d_deg" % (k + 1, f.ids[a], f.ids[b]))
    head.append("error_norm_deg")
    return head + ["fresh_%d" % i for i in f.ids]


def fresh_slots(table, timeout):
    """The DCF telemetry's table (id, ..., age per slot): the slots of a neighbour whose phase is
    younger than the timeout."""
    return [slot for slot in range(len(table) // 4) if table[4 * slot] > 0 and table[4 * slot + 3] <= timeout]


def csv_rows(f, args):
    """timeseries.csv's rows at args.hz over the judged window: positions, size commands, set
    points, the edge errors from the positions (on the phase flown) and as computed on board."""

    def since(samples, after):
        smp = [(t, v) for t, v in samples if t >= after]
        return smp, [t for t, _ in smp]

    # the formation's GVF telemetry only (around its centre): the first samples after the switch can
    # still be the standby orbit's; before the first, the size command is the nominal one
    gvf = {i: since([(t, m) for t, m in f.ser[i].get("GVF", []) if len(m["p"]) >= 3
                     and math.hypot(m["p"][0] - f.cx, m["p"][1] - f.cy) <= 0.5], f.t_sw) for i in f.ids}
    des = {i: since(f.tel[i].setpoint, f.t_sw - 5) for i in f.ids}
    dcf = {i: since(f.ser[i].get("DCF", []), f.t_sw) for i in f.ids}
    timeout = f.af["TIMEOUT"]
    dt = 1.0 / args.hz
    rows = []
    for step in range(int(math.floor(f.duration / dt + 1e-9)) + 1):
        t = f.t0 + step * dt
        pos = {}
        for i in f.ids:
            ts, xs, ys = f.nav[i]
            pos[i] = (interp(ts, xs, t), interp(ts, ys, t))
        if any(x is None or y is None for x, y in pos.values()):
            continue
        row = ["%.2f" % (step * dt)]
        for i in f.ids:
            x, y = pos[i]
            g = last_before(*gvf[i], t)
            r = g["p"][2] if g else f.size_m
            d = last_before(*des[i], t)
            sp = d if d is not None else 0.0
            row += ["%.2f" % x, "%.2f" % y, "%.2f" % math.hypot(x, y), "%.2f" % r]
            # a rover does not roll: roll 0, and its steering angle in a column of its own
            row += ["0.00", "%.2f" % sp] if f.vehicle == "rover" else ["%.2f" % sp]
        phase = {i: f.phase_of(pos[i][0], pos[i][1]) for i in f.ids}
        errs = [math.degrees(wrap(wrap(phase[f.ids[a]] - phase[f.ids[b]]) - f.s * ang)) for a, b, ang in f.edges]
        row += ["%.3f" % e for e in errs]
        for a, b, _ in f.edges:
            m = last_before(*dcf[f.ids[a]], t)
            slots = [k for k in fresh_slots(m["table"], timeout) if m["table"][4 * k] == f.ids[b]
                     and k < len(m["errors"])] if m else []
            row.append("%.3f" % (m["errors"][slots[-1]] / 10.0) if slots else "")
        row.append("%.3f" % math.sqrt(sum(e * e for e in errs)))
        for i in f.ids:
            m = last_before(*dcf[i], t)
            row.append(str(len(fresh_slots(m["table"], timeout)) if m else 0))
        rows.append(row)
    return rows


def in_window(f, samples):
    return [s for s in samples if f.t0 <= s[0] <= f.t0 + f.duration]


def aircraft_summary(f, i):
    """flight.json's record of aircraft i: blocks, formation entry and exits, altitude, speed, set
    points, size commands and NPS's pacing."""
    n = f.tel[i].block
    seen = []
    for _, b in n:
        if not seen or seen[-1] != b:
            seen.append(b)
    # the first block report in the formation block after the switch, and any later one elsewhere
    k0 = next((k for k, (t, b) in enumerate(n) if t >= f.t_sw and b == f.fblock), None)
    entry = n[k0][0] - f.t_sw if k0 is not None else None
    left = [] if k0 is None else [round(t - f.t_sw, 1) for t, b in n[k0 + 1:]
                                  if t <= f.t0 + f.duration and b != f.fblock]
    sp = [v for _, v in in_window(f, f.tel[i].speed)]
    alt = [v for _, v in in_window(f, f.tel[i].alt)]
    roll_all = [abs(v) for t, v in f.tel[i].setpoint]
    roll_form = [abs(v) for _, v in in_window(f, f.tel[i].setpoint)]
    # the position message comes every nav_period s of the aircraft's simulated time: its count
    # over the window against the relay's clock tells whether NPS kept the time factor
    pacing = len(in_window(f, f.tel[i].pos)) * f.nav_period / f.duration
    radii = [m["p"][2] for t, m in f.ser[i].get("GVF", []) if max(f.t_sw + 2, f.t0) <= t <= f.t0 + f.duration]
    rover = f.vehicle == "rover"
    return {
        "blocks_seen": [f.blocks[b] if b < len(f.blocks) else str(b) for b in seen],
        "formation_entry_s": entry,
        "left_formation_at_s": left[:20],
        "left_formation_samples": len(left),
        "altitude_above_ground_m": {"mean": round(statistics.mean(alt), 2), "min": round(min(alt), 2),
                                    "max": round(max(alt), 2)} if alt else None,
        "ground_speed_mps": {"mean": round(statistics.mean(sp), 3), "min": min(sp), "max": max(sp)} if sp else None,
        ("steering_max_deg" if rover else "roll_setpoint_max_deg"): round(max(roll_all), 2) if roll_all else None,
        ("steering_max_in_formation_deg" if rover else "roll_setpoint_max_in_formation_deg"):
            round(max(roll_form), 2) if roll_form else None,
        "setpoint_samples_in_formation": len(roll_form),
        "radius_command_m": {"min": round(min(radii), 2), "max": round(max(radii), 2)} if radii else None,
        "pacing": round(pacing, 4),
    }


def speeds(f):
    """The mean ground speed over the window, and the twin's airspeed: the measured one in wind
    (the ground velocity less the wind NPS blew), else the ground speed (the same without wind)."""
    ground = [v for i in f.ids for _, v in in_window(f, f.tel[i].speed)]
    speed = statistics.mean(ground) if ground else (1.5 if f.vehicle == "rover" else f.af["NOMINAL_AIRSPEED"])
    air = [math.hypot(ve - f.wind[2][0], vn - f.wind[2][1]) for i in f.ids
           for _, ve, vn in in_window(f, f.tel[i].velocity)] if f.wind else []
    return speed, statistics.mean(air) if air else speed


def flight_record(f, args):
    """flight.json: what the CSV does not carry."""
    info = f.stats.get("info_msgs", [])
    wind = f.wind
    return {
        "ids": f.ids, "topology": f.topology, "angles_ddeg": f.angles, "vehicle": f.vehicle,
        "time_factor": f.start.get("time_factor"), "formation_switch_s": f.t_sw,
        "duration_s": f.duration, "center_m": [f.cx, f.cy], "ground_alt_m": f.ground,
        "killed": [{"ac": e["ac"], "t_formation_s": e["t_formation"]} for e in f.kills],
        "judged_from_s": round(f.t0 - f.t_sw, 3),
        "predict_phase": args.predict_phase, "airframe": f.af,
        "aircraft": {str(i): aircraft_summary(f, i) for i in f.ids},
        "mean_ground_speed_mps": round(f.speed, 3),
        "mean_airspeed_mps": round(f.airspeed, 3),
        "ellipse": f.ellipse,
        "wind": {"speed_mps": wind[0], "from_deg": wind[1], "east_mps": round(wind[2][0], 4),
                 "north_mps": round(wind[2][1], 4), "source": args.wind_source} if wind else None,
        "info_msgs": info, "refusals": [m for m in info if "refused" in m.get("msg", "")],
        "relay": {k: f.stats.get(k) for k in ("theta_frames_heard", "link", "pings", "setting_polls", "bad_frames",
                                               "unknown_frames", "registration_tries", "theta_per_link",
                                               "block_requests")},
        "link": {"loss": f.sw.get("loss"), "latency_ms": f.sw.get("latency_ms"), "jitter_ms": f.sw.get("jitter_ms"),
                 "blackouts_s": f.sw.get("blackouts")},
    }


TWIN_TOML = """# The NPS formation flight of dcf_relay.py (%s) as a dcf-sim scenario: same radius, gain,
# gains, roll limit, measured ground speed, phase rate (DCF_BROADTIME), loss, latency and blackouts,
# starting where the NPS aircraft were at the formation switch (positions relative to the centre).
name = "%s"
duration_s = %.1f
seed = %d
navigation_hz = 20.0
record_hz = %.1f

%s
[start]
mode = "positions"
positions_m = [%s]
headings_deg = [%s]

[circle]
center_m = [0.0, 0.0]
radius_m = %.1f
direction = "%s"
%s
[gains]
k = %.3f
ke = %.3f
kn = %.3f
%stimeout_ms = %d
max_neighbors = %d
predict_phase = %s

[formation]
topology = [%s]
desired_angles_ddeg = [%s]

[link]
rate_hz = %.3f
loss = %.3f
latency_ms = %.1f
jitter_ms = %.1f
blackouts_s = [%s]
"""


def twin_toml(f, args):
    """scenario.toml: the same flight for dcf-sim, started where the aircraft were at the switch
    (from the last stop with --kill), with the shape, the wind and the tick they flew."""
    af, starts, headings = f.af, [], []
    for i in f.ids:
        ts, xs, ys = f.nav[i]
        x0, y0 = interp(ts, xs, f.t0), interp(ts, ys, f.t0)
        x1, y1 = interp(ts, xs, f.t0 + 1.0), interp(ts, ys, f.t0 + 1.0)
        starts.append([round(x0, 2), round(y0, 2)])
        headings.append(round(math.degrees(math.atan2(x1 - x0, y1 - y0)) % 360.0, 2))
    id_list = ", ".join(str(i) for i in f.ids)
    if f.vehicle == "rover":
        # dcf-sim's rover: NPS's kinematic bicycle under the steering guidance, at the measured speed
        vehicle_toml = ('[vehicle]\nkind = "rover"\nspeed_mps = %.3f\nmax_steering_deg = %.2f\nwheelbase_m = %.3f\n\n'
                        '[aircraft]\nids = [%s]\n' % (f.speed, af["MAX_DELTA"], af["DRIVE_SHAFT_DISTANCE"], id_list))
        roll_toml = ""
    else:
        vehicle_toml = "[aircraft]\nids = [%s]\nairspeed_mps = %.3f\nroll_time_constant_s = 0.5\n" % (id_list, f.airspeed)
        roll_toml = "roll_max_rad = %.4f\n" % math.radians(af["ROLL_MAX_SETPOINT"])
    # the blackouts on the clock of the judged window (from the last stop with --kill)
    shift = f.t0 - f.t_sw
    bl = ", ".join("[%.1f, %.1f]" % (max(0.0, a - shift), b - shift) for a, b in (f.sw.get("blackouts") or [])
                   if b - shift > 0)
    sw = f.sw
    toml = TWIN_TOML % (
        os.path.basename(args.record), args.name, math.floor(f.duration * 10) / 10, args.seed, args.hz,
        vehicle_toml,
        ", ".join("[%.2f, %.2f]" % tuple(p) for p in starts), ", ".join("%.2f" % h for h in headings),
        f.size_m, "clockwise" if f.s > 0 else "counter_clockwise", shape_toml(f.ellipse, args.ellipse),
        af["GAIN_K"], af["KE"], af["KN"], roll_toml, int(af["TIMEOUT"]),
        int(af["MAX_NEIGHBORS"]), "true" if args.predict_phase else "false",
        ", ".join("[%s]" % ", ".join(str(int(v)) for v in r) for r in f.topology),
        ", ".join(str(a) for a in f.angles),
        1000.0 / af["BROADTIME"], sw.get("loss") or 0.0, sw.get("latency_ms") or 0.0,
        sw.get("jitter_ms") or 0.0, bl)
    return toml + wind_toml(f.wind, args.wind_source, af)


def export(args):
    f = load_flight(args)
    flown_shape(f, args)
    positions(f, args)
    rows = csv_rows(f, args)
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "timeseries.csv"), "w") as out:
        out.write(",".join(csv_header(f)) + "\n")
        for r in rows:
            out.write(",".join(r) + "\n")
    f.speed, f.airspeed = speeds(f)
    with open(os.path.join(args.out, "flight.json"), "w") as out:
        json.dump(flight_record(f, args), out, indent=2)
        out.write("\n")
    with open(os.path.join(args.out, "scenario.toml"), "w") as out:
        out.write(twin_toml(f, args))
    print("dcf_flight: %s: %d samples over %.0f s after the switch, centre (%.1f, %.1f), %.2f m/s"
          % (args.out, len(rows), f.duration, f.cx, f.cy, f.speed))
    return 0


def band(text):
    try:
        lo, hi = (float(x) for x in text.split(":"))
    except ValueError:
        raise argparse.ArgumentTypeError("expected LOW:HIGH")
    if not 0 < lo <= hi:
        raise argparse.ArgumentTypeError("expected 0 < LOW <= HIGH")
    return lo, hi


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    e = sub.add_parser("export", help="recording -> timeseries.csv, scenario.toml, flight.json")
    e.add_argument("--record", required=True, help="dcf_relay.py --record file")
    e.add_argument("--airframe", required=True, help="the aircraft's airframe XML (DCF section, roll limit)")
    e.add_argument("--flight-plan", required=True, help="the flight plan XML (ground_alt)")
    e.add_argument("--formation-block", default="DCF formation")
    e.add_argument("--predict-phase", type=int, choices=(0, 1), default=1)
    e.add_argument("--duration", type=float, default=0.0, help="seconds after the switch to keep (default all)")
    e.add_argument("--vehicle", choices=sorted(POSITION_PERIOD_S),
                   help="fixedwing or rover (default: the relay's --vehicle, in the recording)")
    e.add_argument("--nav-period", type=float, default=None,
                   help="period of the position message (s; default NAVIGATION 0.5, ROTORCRAFT_FP 0.25)")
    e.add_argument("--hz", type=float, default=2.0, help="rate of the CSV (default 2: the telemetry's)")
    e.add_argument("--name", default="nps", help="scenario name")
    e.add_argument("--seed", type=int, default=1, help="seed of the dcf-sim scenario")
    e.add_argument("--ids", help="judge only these aircraft, a component of the formation left after "
                   "dcf_relay.py --kill (default: the survivors, when they are connected)")
    e.add_argument("--ellipse", metavar="A,B,ALPHA_DEG", help="the flight plan's nominal ellipse, when the "
                   "formation flew one (the twin's [ellipse]; checked against the family in the GVF telemetry)")
    e.add_argument("--wind", metavar="SPEED,FROM_DEG", help="the wind NPS blew (the twin's [wind]; the "
                   "airspeed measured as ground velocity less the wind)")
    e.add_argument("--wind-source", type=int, choices=(0, 1, 2), default=0,
                   help="the aircraft's DCF_WIND_SOURCE (the twin's [wind_aware]; default 0)")
    e.add_argument("--out", required=True)
    k = sub.add_parser("components", help="the formation left after the recorded --kill: a line per component")
    k.add_argument("--record", required=True, help="dcf_relay.py --record file")
    c = sub.add_parser("check", help="assert a flight's properties against dcf-sim's flight")
    c.add_argument("--nps", required=True, help="folder with summary.json (dcf-sim analyze), flight.json, timeseries.csv")
    c.add_argument("--sim", help="folder with dcf-sim's summary.json of scenario.toml (without it: no comparison)")
    c.add_argument("--max-saturated-share", type=float, default=0.05,
                   help="rovers: largest share of the samples after settling with the steering at its bound")
    c.add_argument("--settle-band", type=band, default=(0.5, 2.0), metavar="LOW:HIGH",
                   help="allowed ratio of the settle times, NPS / dcf-sim")
    c.add_argument("--rate-band", type=band, default=(0.5, 2.0), metavar="LOW:HIGH",
                   help="allowed ratio of the measured decay rates, NPS / dcf-sim")
    q = sub.add_parser("plan", help="the aircraft, altitude separations and take-offs of an NPS flight")
    q.add_argument("--formation", required=True, help="formation JSON (ids, topology, angles)")
    q.add_argument("--conf", required=True, help="conf.xml with the NPS formation aircraft (conf_gvf_dcf.xml)")
    q.add_argument("--aircraft", help="AC_IDs in take-off order, e.g. 21,22,23,24 (default: the formation's ids)")
    q.add_argument("--alt-sep", help="m above the formation altitude per aircraft (default 0,2,5,7,10,..)")
    q.add_argument("--takeoff", help="take-off times (s) per aircraft (default 25,40,55,70,..)")
    q.add_argument("--kill", help="AC_IDs stopped in flight (dcf_relay.py --kill), comma-separated")
    args = p.parse_args(argv)
    try:
        if args.cmd == "plan":
            return plan_cmd(args)
        if args.cmd == "components":
            return components_cmd(args)
        return export(args) if args.cmd == "export" else check(args)
    except (FlightError, OSError, KeyError, ValueError, ET.ParseError) as err:
        print("dcf_flight: error: %s" % err, file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
