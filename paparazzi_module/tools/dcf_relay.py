#!/usr/bin/env python3
"""dcf_relay: the radio between simulated Paparazzi aircraft flying the gvf_dcf formation (NPS on
one computer), and the ground script's part of the flight.

In the air the modems broadcast each aircraft's DCF_THETA to its neighbours; nothing in Paparazzi's
ground segment forwards it between simulated aircraft. This relay does:

  * listens to the aircraft's telemetry (pprzlink v2 frames over UDP, what NPS sends to
    MODEM_HOST:MODEM_PORT_OUT, 127.0.0.1:4242 by default);
  * delivers every DCF_THETA to the aircraft it is addressed to (receiver id), or to all the
    sender's neighbours in the formation for a broadcast (receiver 0 or 255), unchanged, to that
    aircraft's uplink port (its MODEM_PORT_IN), with configurable loss, delay, jitter (reordering),
    late messages and blackout windows (simulated time);
  * checks the formation before it sends anything (`dcf-sim check` with the aircraft it knows,
    --allow-cycles, --altitude-separation-m, --radius, --gain, --min-distance-m passed through):
    a cycle, a disconnected graph, ids that are not the aircraft, r - pi k N < 1 m or two
    aircraft at one altitude on close targets refuse the flight (exit status 1, with the reasons);
  * plays the ground script: sends the DCF_REG_TABLE messages of a formation JSON as upstream's
    dcfInitTables.py does (a clear, nei_id = 0, to every aircraft, then for each edge both ends get
    the other as neighbour with desired_sigma = B[end][edge] x angle, in tenths of a degree), checks
    them in the DCF telemetry and sends them again when an aircraft missed one;
  * switches flight-plan blocks (BLOCK): take-off of each aircraft at its own time, the standby
    orbit after the climb, the formation block, and any block at a given time; block ids come from
    each aircraft's own flight plan (--flight-plan ID=PATH), and plans whose blocks differ are
    refused;
  * keeps each aircraft's datalink alive with a PING every --ping-s seconds (the formation block
    leaves for standby after 30 s without uplink);
  * records the telemetry it hears (JSON lines) for `dcf_flight.py export`;
  * --kill ID@T: stops that aircraft's simsitl (its pid from --pids) T s after the formation switch,
    as an aircraft lost in flight; the relay then leaves it out (no PING, no DCF_THETA to it).

Times are simulated seconds: the relay's clock runs at --time-factor times the wall clock (start
every simsitl with the same --time_factor, and the relay just before them). NPS keeps its simulated
time locked to the wall clock times the factor (it steps until it catches up), and the aircraft's
telemetry carries no usable clock of its own with fdm_fixedwing_sim (GPS itow stays put), so
`dcf_flight.py export` checks the pacing afterwards from the telemetry rates (NAVIGATION every 0.5 s
of simulated time). Only the Python standard library is needed.

Example (three aircraft built with MODEM_PORT_IN 4321, 4322, 4323; see paparazzi_module/README.md):

  dcf_relay.py --messages $PAPARAZZI_HOME/var/messages.xml \\
      --flight-plan $PAPARAZZI_HOME/var/aircrafts/DCF_NPS_21/nps/flight_plan.xml \\
      --aircraft 21:4321 --aircraft 22:4322 --aircraft 23:4323 \\
      --formation paparazzi_module/conf/formations/dcf_paper_3ac.json \\
      --takeoff 25,40,55 --loss 0.3 --blackout 200:220 --duration 600 --record flight.jsonl

Rovers (--vehicle rover, the rover firmware): the block comes from ROTORCRAFT_NAV_STATUS, the
recording keeps ROTORCRAFT_FP, ROVER_STATUS and GPS_INT instead of the fixed-wing messages, and
--poll-setting sr_delta (with --settings, the aircraft's generated settings.xml) asks for the
steering angle with GET_SETTING every --poll-s: no telemetry message carries it. There is no
take-off: --takeoff-block "Start engine" --climbed-block Standby --standby-block Standby.

SPDX-License-Identifier: MIT OR Apache-2.0
"""

import argparse
import heapq
import json
import os
import random
import re
import select
import signal
import socket
import sys
import time
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from dcf_formation import (REPO, RelayError, add_check_arguments, check_formation,  # noqa: E402,F401
                           check_options, dcf_sim_command, load_formation, neighbours, registrations)
from pprz_frames import Messages, split_frames  # noqa: E402

GROUND_ID = 0
BROADCAST_IDS = (0, 255)
RECORDED = ("NAVIGATION", "GPS", "GVF", "DCF", "DESIRED", "INFO_MSG", "PPRZ_MODE", "ESTIMATOR",
            "ATTITUDE", "DATALINK_REPORT")
# a rover (rover firmware) reports its block in ROTORCRAFT_NAV_STATUS, its position and speed in
# ROTORCRAFT_FP (and GPS_INT), its autopilot mode in ROVER_STATUS; DL_VALUE answers GET_SETTING
RECORDED_ROVER = ("ROTORCRAFT_FP", "ROTORCRAFT_NAV_STATUS", "ROVER_STATUS", "GPS_INT", "GVF", "DCF",
                  "INFO_MSG", "DL_VALUE", "DATALINK_REPORT")
# the message carrying the current block (field cur_block), per vehicle kind
BLOCK_MESSAGE = {"fixedwing": "NAVIGATION", "rover": "ROTORCRAFT_NAV_STATUS"}


def block_names(path):
    """Block names in flight-plan order (their index is the block id) from a flight-plan XML or a
    generated flight_plan.h (FP_BLOCKS)."""
    with open(path) as f:
        text = f.read()
    if path.endswith(".h"):
        m = re.search(r"#define FP_BLOCKS \{(.*?)\}", text, re.S)
        if not m:
            raise RelayError("%s: no FP_BLOCKS" % path)
        return re.findall(r'"((?:[^"\\]|\\.)*)"', m.group(1))
    root = ET.fromstring(text)
    return [b.get("name") for b in root.iter("block")]


def flight_plan_blocks(specs, aircraft_ids):
    """The block names every aircraft flies by, from --flight-plan values: PATH (every aircraft's
    plan) or ID=PATH (that aircraft's own plan; the aircraft without one take the PATH one). The
    relay sends BLOCK by id, so every aircraft must have the same blocks in the same order: plans
    that differ are refused, naming the first block that differs. [] without any plan."""
    if not specs:
        return []
    if isinstance(specs, str):
        specs = [specs]
    common, own = None, {}
    for spec in specs:
        m = re.match(r"^(\d+)=(.+)$", spec)
        if m:
            ac = int(m.group(1))
            if ac not in aircraft_ids:
                raise RelayError("--flight-plan %s: aircraft %d is not among the aircraft %s" % (spec, ac, aircraft_ids))
            if ac in own:
                raise RelayError("--flight-plan: two flight plans for aircraft %d" % ac)
            own[ac] = m.group(2)
        elif common is not None:
            raise RelayError("--flight-plan: two flight plans for every aircraft (%s, %s); give ID=PATH for "
                             "an aircraft's own plan" % (common, spec))
        else:
            common = spec
    missing = [i for i in aircraft_ids if i not in own]
    if missing and common is None:
        raise RelayError("--flight-plan: no flight plan for aircraft %s (give PATH for every aircraft or ID=PATH "
                         "for each)" % missing)
    plans = [(i, own.get(i, common)) for i in aircraft_ids]
    lists = [(i, path, block_names(path)) for i, path in plans]
    i0, p0, b0 = lists[0]
    for i, path, b in lists[1:]:
        if b != b0:
            k = next((k for k in range(min(len(b), len(b0))) if b[k] != b0[k]), min(len(b), len(b0)))
            raise RelayError(
                "the flight plans differ: aircraft %d's (%s) has block %d %r where aircraft %d's (%s) has %r; "
                "the relay switches blocks by id, so every aircraft must fly the same flight plan "
                "(the formation aircraft DCF_NPS_21..28 all fly dcf_formation.xml)"
                % (i, path, k, b[k] if k < len(b) else "(none)", i0, p0, b0[k] if k < len(b0) else "(none)"))
    return b0


def setting_index(path, name):
    """Index of a setting (by shortname or var) in an aircraft's generated settings.xml
    (var/aircrafts/<AC>/settings.xml): the index of DL_SETTING, GET_SETTING and DL_VALUE."""
    root = ET.parse(path).getroot()
    for i, s in enumerate(root.iter("dl_setting")):
        if name in (s.get("shortname"), s.get("var")):
            return i
    raise RelayError("%s: no setting %r" % (path, name))


def parse_kills(values, aircraft_ids):
    """--kill ID@T values: [(T, ID)] sorted by time (T simulated s after the formation switch)."""
    out = []
    for v in values:
        m = re.match(r"^(\d+)@(\d+(?:\.\d*)?)$", v)
        if not m:
            raise RelayError("--kill %s: expected AC_ID@T (T: seconds after the formation switch)" % v)
        ac, t = int(m.group(1)), float(m.group(2))
        if ac not in aircraft_ids:
            raise RelayError("--kill %s: aircraft %d is not among the aircraft %s" % (v, ac, list(aircraft_ids)))
        if any(a == ac for _, a in out):
            raise RelayError("--kill: aircraft %d given twice" % ac)
        out.append((t, ac))
    if out and len(out) >= len(aircraft_ids) - 1:
        raise RelayError("--kill: %d of %d aircraft stopped leaves no formation" % (len(out), len(aircraft_ids)))
    return sorted(out)


def read_pids(path):
    """{ac_id: pid} of a --pids file (lines "AC_ID PID")."""
    out = {}
    with open(path) as f:
        for line in f:
            if line.strip():
                a, b = line.split()
                out[int(a)] = int(b)
    return out


def parse_windows(values):
    out = []
    for v in values:
        try:
            a, b = (float(x) for x in v.split(":"))
        except ValueError:
            raise RelayError("--blackout %s: expected START:END (seconds after the formation switch)" % v)
        if not 0 <= a < b:
            raise RelayError("--blackout %s: expected 0 <= START < END" % v)
        out.append((a, b))
    return out


# ------------------------------------------------------------------------------------ the link

class Link:
    """Loss, delay, jitter, late messages and blackouts of the air-to-air link. Delays and windows
    are simulated; `wall_per_sim` converts them to the wall clock."""

    def __init__(self, loss=0.0, latency_ms=0.0, jitter_ms=0.0, late_p=0.0, late_ms=0.0,
                 blackouts=(), seed=0):
        for name, p in (("loss", loss), ("late probability", late_p)):
            if not 0.0 <= p <= 1.0:
                raise RelayError("%s %s outside [0, 1]" % (name, p))
        for name, v in (("latency", latency_ms), ("jitter", jitter_ms), ("late delay", late_ms)):
            if v < 0:
                raise RelayError("%s %s ms is negative" % (name, v))
        self.loss = loss
        self.latency_ms = latency_ms
        self.jitter_ms = jitter_ms
        self.late_p = late_p
        self.late_ms = late_ms
        self.blackouts = list(blackouts)
        self.rng = random.Random(seed)
        self.stats = {"delivered": 0, "lost": 0, "blackout": 0, "late": 0}

    def in_blackout(self, t_formation):
        return t_formation is not None and any(a <= t_formation < b for a, b in self.blackouts)

    def fate(self, t_formation):
        """None when the message is dropped, else its delay in simulated ms."""
        if self.in_blackout(t_formation):
            self.stats["blackout"] += 1
            return None
        if self.rng.random() < self.loss:
            self.stats["lost"] += 1
            return None
        d = self.latency_ms
        if self.jitter_ms > 0:
            d += self.rng.uniform(0.0, self.jitter_ms)
        if self.late_p > 0 and self.rng.random() < self.late_p:
            d += self.late_ms
            self.stats["late"] += 1
        self.stats["delivered"] += 1
        return d


# ------------------------------------------------------------------------------------ the relay

class Aircraft:
    def __init__(self, ac_id, host, port):
        self.id = ac_id
        self.addr = (host, port)
        self.block = None
        self.blocks_seen = []
        self.takeoff_s = None
        self.table = None          # neighbour ids in the last DCF telemetry
        self.last_block_sent = -1e9
        self.block_requests = 0
        self.in_standby_since = None
        self.heard = 0
        self.dead = False          # stopped by --kill


class Relay:
    def __init__(self, args):
        self.args = args
        self.tf = args.time_factor
        self.messages = Messages(args.messages)
        self.aircraft = {}
        for spec in args.aircraft:
            parts = spec.split(":")
            if len(parts) not in (2, 3):
                raise RelayError("--aircraft %s: expected ID:PORT[:HOST]" % spec)
            ac = Aircraft(int(parts[0]), parts[2] if len(parts) == 3 else "127.0.0.1", int(parts[1]))
            if ac.id in self.aircraft or not 1 <= ac.id <= 254:
                raise RelayError("--aircraft %s: duplicate or invalid id" % spec)
            self.aircraft[ac.id] = ac
        ids = list(self.aircraft)
        mapping = None
        if args.map:
            mapping = {}
            for pair in args.map.split(","):
                a, b = pair.split("=")
                mapping[int(a)] = int(b)
        if args.formation:
            self.ids, self.topology, self.angles = load_formation(args.formation, ids, mapping)
            # checked before anything is sent: no DCF_REG_TABLE for a formation the check refuses
            report = check_formation(args.formation, self.ids, ids, check_options(args), args.dcf_sim)
            self.check_report = report
            print("dcf_relay: formation %s checked: %s" % (args.formation, report.strip().splitlines()[-1]),
                  flush=True)
            self.nei = neighbours(self.ids, self.topology)
        else:
            self.ids, self.topology, self.angles = ids, [], []
            self.nei = {i: set(ids) - {i} for i in ids}
        self.blocks = flight_plan_blocks(args.flight_plan, list(self.aircraft))
        self.recorded = RECORDED_ROVER if args.vehicle == "rover" else RECORDED
        self.block_message = BLOCK_MESSAGE[args.vehicle]
        self.poll = []             # setting indices asked for with GET_SETTING every --poll-s
        self.poll_names = {}
        if args.poll_setting:
            if not args.settings:
                raise RelayError("--poll-setting needs --settings (the generated settings.xml)")
            self.poll = [setting_index(args.settings, n) for n in args.poll_setting]
        self.poll_names = dict(zip(args.poll_setting, self.poll))
        self.polls = 0
        self.link = Link(args.loss, args.latency_ms, args.jitter_ms, args.late_p, args.late_ms,
                         parse_windows(args.blackout), args.seed)
        self.takeoff = [float(x) for x in args.takeoff.split(",")] if args.takeoff else []
        self.kills = [[t, ac, False] for t, ac in parse_kills(args.kill, list(self.aircraft))]
        if self.kills and not args.pids:
            raise RelayError("--kill needs --pids (the file of each aircraft's simsitl pid)")
        self.switches = []
        for s in args.switch_at:
            t, name = s.split(":", 1)
            self.switches.append([float(t), name, False])
        self.queue = []
        self.seq = 0
        self.t0 = None
        self.t_switch = None       # world simulated time of the formation switch
        self.phase = "takeoff"
        self.reg_sent_at = None
        self.reg_tries = 0
        self.formation_reqs = 0
        self.record = open(args.record, "w") if args.record else None
        self.theta_in = 0
        self.theta_stats = {}
        self.pings = 0
        self.bad_frames = 0
        self.unknown_frames = 0
        self.info = []
        self.done = False
        self.rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.rx.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self.rx.bind((args.listen_host, args.listen))
        self.tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.tx.setsockopt(socket.SOL_SOCKET, socket.SO_BROADCAST, 1)

    # -------------------------------------------------------------------- helpers

    def now(self, wall=None):
        return ((time.monotonic() if wall is None else wall) - self.t0) * self.tf

    def t_formation(self, now):
        return None if self.t_switch is None else now - self.t_switch

    def say(self, now, text):
        print("dcf_relay: t=%7.1f s  %s" % (now, text), flush=True)

    def log(self, obj):
        if self.record:
            self.record.write(json.dumps(obj, separators=(",", ":")) + "\n")

    def event(self, now, name, **kw):
        kw.update({"t": round(now, 3), "event": name})
        self.log(kw)

    def block_id(self, name):
        if name not in self.blocks:
            raise RelayError("no block %r in the flight plan (blocks: %s)" % (name, ", ".join(self.blocks)))
        return self.blocks.index(name)

    def uplink(self, ac, frame):
        self.tx.sendto(frame, ac.addr)

    def send_block(self, now, ac, name):
        bid = self.block_id(name)
        self.uplink(ac, self.messages.frame("datalink", "BLOCK", GROUND_ID, ac.id, block_id=bid, ac_id=ac.id))
        ac.last_block_sent = now
        ac.block_requests += 1
        self.event(now, "block", ac=ac.id, block=name, block_id=bid)

    def send_registration(self, now):
        for ac_id, nei_id, sigma in registrations(self.ids, self.topology, self.angles):
            frame = self.messages.frame("datalink", "DCF_REG_TABLE", GROUND_ID, ac_id,
                                        ac_id=ac_id, nei_id=nei_id, desired_sigma=sigma)
            # the ground link reaches every aircraft; each takes only its own (ac_id)
            for ac in self.aircraft.values():
                self.uplink(ac, frame)
            self.event(now, "reg_table", ac=ac_id, nei=nei_id, sigma=sigma)
        self.reg_sent_at = now
        self.reg_tries += 1

    # -------------------------------------------------------------------- receiving

    def on_datagram(self, data, wall):
        frames, bad = split_frames(data)
        self.bad_frames += bad
        now = self.now(wall)
        for fr in frames:
            msg = self.messages.lookup(fr)
            if msg is None:
                self.unknown_frames += 1
                continue
            ac = self.aircraft.get(fr.sender)
            if msg.name == "DCF_THETA" and msg.class_name == "telemetry":
                self.forward_theta(fr, wall, now)
                continue
            if ac is None:
                continue
            ac.heard += 1
            if msg.name not in self.recorded and msg.name not in self.args.record_extra:
                continue
            try:
                f = msg.decode(fr.payload)
            except ValueError:
                self.bad_frames += 1
                continue
            self.log({"t": round(now, 3), "ac": fr.sender, "m": msg.name, "f": f})
            if msg.name == self.block_message:
                b = f["cur_block"]
                if b != ac.block:
                    ac.block = b
                    ac.blocks_seen.append(b)
                    name = self.blocks[b] if b < len(self.blocks) else str(b)
                    self.say(now, "aircraft %d in block %d (%s)" % (ac.id, b, name))
            elif msg.name == "DCF":
                table = f["table"]
                ac.table = {table[4 * i] for i in range(len(table) // 4) if table[4 * i] > 0}
            elif msg.name == "INFO_MSG":
                self.info.append((ac.id, f["msg"]))
                self.say(now, "INFO_MSG from %d: %s" % (ac.id, f["msg"]))

    def forward_theta(self, fr, wall, now):
        self.theta_in += 1
        if fr.receiver in BROADCAST_IDS:
            targets = sorted(self.nei.get(fr.sender, ()))
        elif fr.receiver in self.aircraft and fr.receiver != fr.sender:
            targets = [fr.receiver]
        else:
            targets = []
        for t in targets:
            if self.aircraft[t].dead:
                continue
            key = "%d->%d" % (fr.sender, t)
            st = self.theta_stats.setdefault(key, {"sent": 0, "delivered": 0})
            st["sent"] += 1
            delay_ms = self.link.fate(self.t_formation(now))
            if delay_ms is None:
                continue
            st["delivered"] += 1
            self.seq += 1
            heapq.heappush(self.queue, (wall + delay_ms / 1000.0 / self.tf, self.seq, t, fr.raw))

    # -------------------------------------------------------------------- the ground script

    def mission(self, wall):
        now = self.now(wall)
        a = self.args
        tform = self.t_formation(now)
        quiet = self.link.in_blackout(tform)
        order = list(self.aircraft.values())
        hold = self.block_id(a.holding_block) if self.blocks else None
        if self.phase == "takeoff" and self.blocks:
            for i, ac in enumerate(order):
                if i >= len(self.takeoff):
                    continue
                if now < self.takeoff[i]:
                    continue
                if ac.block == hold and now - ac.last_block_sent > a.retry_s:
                    self.say(now, "take-off of aircraft %d" % ac.id)
                    self.send_block(now, ac, a.takeoff_block)
                    ac.takeoff_s = now
            climbed = self.block_id(a.climbed_block)
            standby = self.block_id(a.standby_block)
            for ac in order:
                if climbed != standby and ac.block == climbed and now - ac.last_block_sent > a.retry_s:
                    self.say(now, "aircraft %d climbed: to %s" % (ac.id, a.standby_block))
                    self.send_block(now, ac, a.standby_block)
                if ac.block == standby:
                    if ac.in_standby_since is None:
                        ac.in_standby_since = now
                else:
                    ac.in_standby_since = None
            if (all(ac.in_standby_since is not None for ac in order)
                    and now - max(ac.in_standby_since for ac in order) >= a.standby_s):
                if a.formation:
                    self.phase = "register"
                else:
                    # no formation to register: a standby flight, done after --standby-s in standby
                    self.say(now, "every aircraft %.0f s in %s: done" % (a.standby_s, a.standby_block))
                    self.done = True
        if self.phase == "register":
            if self.reg_sent_at is None or now - self.reg_sent_at > a.retry_s:
                if self.reg_tries >= 5:
                    raise RelayError("the aircraft did not take the formation tables after 5 tries: %s"
                                     % {ac.id: sorted(ac.table or []) for ac in order})
                self.say(now, "registering the formation (DCF_REG_TABLE, try %d)" % (self.reg_tries + 1))
                self.send_registration(now)
            elif now - self.reg_sent_at > 1.0 and all(
                    self.aircraft[i].table == self.nei[i] for i in self.ids):
                self.say(now, "tables registered: %s" % ", ".join(
                    "%d: %s" % (i, sorted(self.nei[i])) for i in self.ids))
                self.phase = "switch"
        if self.phase == "switch":
            fblock = self.block_id(a.formation_block)
            for i in self.ids:
                ac = self.aircraft[i]
                if ac.block != fblock and now - ac.last_block_sent > a.retry_s:
                    self.send_block(now, ac, a.formation_block)
            if self.t_switch is None:
                self.t_switch = now
                self.say(now, "formation block for %s; flying %.0f s" % (self.ids, a.duration))
                self.event(now, "formation_switch", ids=self.ids, topology=self.topology,
                           angles_ddeg=self.angles, blackouts=self.link.blackouts,
                           loss=a.loss, latency_ms=a.latency_ms, jitter_ms=a.jitter_ms)
            if all(self.aircraft[i].block == fblock for i in self.ids):
                self.phase = "formation"
                self.say(now, "all aircraft in the formation block")
            elif now - self.t_switch > 30:
                raise RelayError("aircraft %s did not enter the formation block within 30 s" %
                                 [i for i in self.ids if self.aircraft[i].block != fblock])
        if self.t_switch is not None:
            tform = now - self.t_switch
            for sw in self.switches:
                if not sw[2] and tform >= sw[0]:
                    sw[2] = True
                    for ac in order:
                        self.send_block(now, ac, sw[1])
            for k in self.kills:
                if not k[2] and tform >= k[0]:
                    k[2] = True
                    self.kill(now, k[1], tform)
            for w in self.link.blackouts:
                key = ("blackout", w)
                if w[0] <= tform and key not in self.__dict__.setdefault("_said", set()):
                    self._said.add(key)
                    self.say(now, "blackout %.0f-%.0f s after the switch: every radio off" % w)
            if tform >= a.duration:
                self.say(now, "flew %.0f s in formation: done" % tform)
                self.done = True
        if not self.blocks and a.duration and now >= a.duration:
            # no flight plan: a plain relay (routing by the formation's neighbours) for --duration s
            self.done = True
        return quiet

    def kill(self, now, ac_id, tform):
        pids = read_pids(self.args.pids)
        if ac_id not in pids:
            raise RelayError("--kill: no pid for aircraft %d in %s" % (ac_id, self.args.pids))
        try:
            os.kill(pids[ac_id], signal.SIGTERM)
        except OSError as e:
            raise RelayError("--kill: cannot stop aircraft %d (pid %d): %s" % (ac_id, pids[ac_id], e))
        self.aircraft[ac_id].dead = True
        self.say(now, "aircraft %d stopped (--kill), %.1f s after the switch" % (ac_id, tform))
        self.event(now, "kill", ac=ac_id, t_formation=round(tform, 3))

    # -------------------------------------------------------------------- main loop

    def run(self):
        a = self.args
        self.t0 = time.monotonic()
        wall_limit = self.t0 + a.max_wall
        next_ping = self.t0
        next_poll = self.t0
        self.event(0.0, "start", aircraft={ac.id: list(ac.addr) for ac in self.aircraft.values()},
                   time_factor=self.tf, blocks=self.blocks, ids=self.ids, topology=self.topology,
                   angles_ddeg=self.angles, vehicle=a.vehicle, poll_settings=self.poll_names)
        self.say(0.0, "listening on %s:%d for %s" % (a.listen_host, a.listen, sorted(self.aircraft)))
        try:
            while not self.done:
                wall = time.monotonic()
                if wall > wall_limit:
                    raise RelayError("stopped after --max-wall %.0f s (phase %s)" % (a.max_wall, self.phase))
                timeout = 0.02
                if self.queue:
                    timeout = max(0.0, min(timeout, self.queue[0][0] - wall))
                r, _, _ = select.select([self.rx], [], [], timeout)
                wall = time.monotonic()
                if r:
                    for _ in range(256):
                        try:
                            data = self.rx.recv(4096, socket.MSG_DONTWAIT)
                        except BlockingIOError:
                            break
                        self.on_datagram(data, wall)
                while self.queue and self.queue[0][0] <= wall:
                    _, _, target, raw = heapq.heappop(self.queue)
                    self.uplink(self.aircraft[target], raw)
                quiet = self.mission(wall)
                if self.poll and wall >= next_poll:
                    next_poll = wall + a.poll_s / self.tf
                    if not quiet:
                        for ac in self.aircraft.values():
                            if ac.dead:
                                continue
                            for idx in self.poll:
                                self.uplink(ac, self.messages.frame("datalink", "GET_SETTING", GROUND_ID, ac.id,
                                                                    index=idx, ac_id=ac.id))
                                self.polls += 1
                if wall >= next_ping:
                    next_ping = wall + a.ping_s / self.tf
                    if not quiet:
                        for ac in self.aircraft.values():
                            if ac.dead:
                                continue
                            self.uplink(ac, self.messages.frame("datalink", "PING", GROUND_ID, ac.id))
                            self.pings += 1
        finally:
            self.finish()

    def finish(self):
        now = self.now() if self.t0 is not None else 0.0
        stats = {
            "theta_frames_heard": self.theta_in, "theta_per_link": self.theta_stats,
            "link": self.link.stats, "pings": self.pings, "setting_polls": self.polls,
            "vehicle": self.args.vehicle, "bad_frames": self.bad_frames,
            "unknown_frames": self.unknown_frames, "registration_tries": self.reg_tries,
            "info_msgs": [{"ac": i, "msg": m} for i, m in self.info],
            "blocks_seen": {ac.id: ac.blocks_seen for ac in self.aircraft.values()},
            "block_requests": {ac.id: ac.block_requests for ac in self.aircraft.values()},
            "frames_heard": {ac.id: ac.heard for ac in self.aircraft.values()},
            "phase": self.phase, "t_switch": self.t_switch, "done": self.done,
        }
        self.event(now, "stats", **stats)
        if self.record:
            self.record.close()
            self.record = None
        s = self.link.stats
        total = s["delivered"] + s["lost"] + s["blackout"]
        self.say(now, "DCF_THETA: %d heard, %d deliveries: %d delivered, %d lost (%.1f %%), %d in blackouts"
                 % (self.theta_in, total, s["delivered"], s["lost"],
                    100.0 * s["lost"] / max(1, total - s["blackout"]), s["blackout"]))


def parser():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog="Times are simulated seconds; see the module's README, 'Try it in simulation'.")
    p.add_argument("--messages", required=True, help="messages.xml of the tree (var/messages.xml after the build)")
    p.add_argument("--flight-plan", action="append", default=[], metavar="[ID=]PATH",
                   help="flight-plan XML or generated flight_plan.h (block names and ids); ID=PATH: that "
                   "aircraft's own plan (repeat; plans whose blocks differ are refused); "
                   "without any the relay only forwards phases and pings for --duration s")
    p.add_argument("--aircraft", action="append", default=[], required=True, metavar="ID:PORT[:HOST]",
                   help="an aircraft and its uplink port (its MODEM_PORT_IN); repeat per aircraft, in take-off order")
    p.add_argument("--listen", type=int, default=4242, help="telemetry port (MODEM_PORT_OUT, default 4242)")
    p.add_argument("--listen-host", default="127.0.0.1")
    p.add_argument("--time-factor", type=float, default=1.0, help="simsitl's --time_factor (default 1)")
    p.add_argument("--formation", help="formation JSON of the ground script (ids, topology, desired_intervehicle_angles in tenths of a degree)")
    p.add_argument("--map", help="formation ids to AC_IDs, e.g. 1=21,2=22,3=23 (default: as they are; ids that "
                   "are not among the aircraft are refused)")
    add_check_arguments(p)
    p.add_argument("--loss", type=float, default=0.0, help="probability that a DCF_THETA delivery is lost")
    p.add_argument("--latency-ms", type=float, default=0.0, help="delay of every delivery (simulated ms)")
    p.add_argument("--jitter-ms", type=float, default=0.0, help="extra uniform delay; longer than the broadcast period reorders")
    p.add_argument("--late-p", type=float, default=0.0, help="probability that a delivery is held back --late-ms more")
    p.add_argument("--late-ms", type=float, default=0.0)
    p.add_argument("--blackout", action="append", default=[], metavar="START:END",
                   help="every radio off (no phases, no uplink) from START to END seconds after the formation switch")
    p.add_argument("--seed", type=int, default=0, help="seed of the losses and delays")
    p.add_argument("--vehicle", choices=sorted(BLOCK_MESSAGE), default="fixedwing",
                   help="fixedwing (NAVIGATION, GPS, DESIRED) or rover (ROTORCRAFT_NAV_STATUS, ROTORCRAFT_FP, "
                   "ROVER_STATUS, GPS_INT): the messages recorded and the one that carries the block")
    p.add_argument("--settings", help="the aircraft's generated settings.xml (for --poll-setting)")
    p.add_argument("--poll-setting", action="append", default=[], metavar="NAME",
                   help="ask every aircraft for this setting (shortname or var) with GET_SETTING every --poll-s; "
                   "the DL_VALUE answers are recorded (e.g. sr_delta, a rover's steering angle in deg)")
    p.add_argument("--poll-s", type=float, default=0.5, help="GET_SETTING period (simulated s)")
    p.add_argument("--takeoff", help="take-off time of each aircraft (in --aircraft order), e.g. 25,40,55")
    p.add_argument("--holding-block", default="Holding point")
    p.add_argument("--takeoff-block", default="Takeoff")
    p.add_argument("--climbed-block", default="Standby", help="block the take-off ends in")
    p.add_argument("--standby-block", default="GVF standby circle", help="orbit flown before the formation")
    p.add_argument("--standby-s", type=float, default=30.0, help="time all aircraft orbit in standby before the formation")
    p.add_argument("--formation-block", default="DCF formation")
    p.add_argument("--switch-at", action="append", default=[], metavar="T:BLOCK",
                   help="switch every aircraft to BLOCK T seconds after the formation switch")
    p.add_argument("--duration", type=float, default=600.0, help="seconds to fly in formation, then stop")
    p.add_argument("--ping-s", type=float, default=2.0, help="PING period (keeps datalink_time low)")
    p.add_argument("--retry-s", type=float, default=3.0, help="resend a BLOCK or the tables after this long")
    p.add_argument("--max-wall", type=float, default=600.0, help="give up after this many wall-clock seconds")
    p.add_argument("--record", help="JSON lines of the telemetry heard and the relay's events")
    p.add_argument("--kill", action="append", default=[], metavar="AC_ID@T",
                   help="stop that aircraft's simsitl T s after the formation switch (needs --pids); repeat")
    p.add_argument("--pids", help="file of the simsitl pids, a line \"AC_ID PID\" each (read at the kill)")
    p.add_argument("--record-extra", action="append", default=[], help="record this message too")
    return p


def main(argv=None):
    args = parser().parse_args(argv)
    try:
        if args.time_factor <= 0:
            raise RelayError("--time-factor must be positive")
        relay = Relay(args)
        relay.run()
    except RelayError as e:
        print("dcf_relay: error: %s" % e, file=sys.stderr, flush=True)
        return 1
    except KeyboardInterrupt:
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
