#!/usr/bin/env python3
"""Tests of the relay and the flight tools (python3 -m unittest in this folder, or run this file).
They need no Paparazzi tree: a small messages.xml and fake aircraft on local UDP ports stand in.
SPDX-License-Identifier: MIT OR Apache-2.0"""

import json
import math
import os
import socket
import subprocess
import sys
import tempfile
import threading
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dcf_flight  # noqa: E402
import dcf_register  # noqa: E402
import dcf_relay  # noqa: E402
from pprz_frames import Messages, pack_frame, split_frames  # noqa: E402

MESSAGES = """<protocol>
 <msg_class name="telemetry" id="1">
  <message name="NAVIGATION" id="10">
   <field name="cur_block" type="uint8"/><field name="cur_stage" type="uint8"/>
   <field name="pos_x" type="float"/><field name="pos_y" type="float"/>
  </message>
  <message name="DCF" id="40"><field name="table" type="int16[]"/><field name="errors" type="int16[]"/></message>
  <message name="INFO_MSG" id="215"><field name="msg" type="char[]"/></message>
  <message name="DCF_THETA" id="254"><field name="theta" type="float"/></message>
  <message name="DL_VALUE" id="31"><field name="index" type="uint8"/><field name="value" type="float"/></message>
  <message name="ROTORCRAFT_FP" id="147">
   <field name="east" type="int32"/><field name="north" type="int32"/><field name="up" type="int32"/>
   <field name="veast" type="int32"/><field name="vnorth" type="int32"/><field name="vup" type="int32"/>
   <field name="phi" type="int32"/><field name="theta" type="int32"/><field name="psi" type="int32"/>
   <field name="carrot_east" type="int32"/><field name="carrot_north" type="int32"/>
   <field name="carrot_up" type="int32"/><field name="carrot_psi" type="int32"/>
   <field name="thrust" type="int32"/><field name="flight_time" type="uint16"/>
  </message>
  <message name="ROTORCRAFT_NAV_STATUS" id="159">
   <field name="block_time" type="uint16"/><field name="stage_time" type="uint16"/>
   <field name="dist_home" type="float"/><field name="dist_wp" type="float"/>
   <field name="cur_block" type="uint8"/><field name="cur_stage" type="uint8"/><field name="horizontal_mode" type="uint8"/>
  </message>
 </msg_class>
 <msg_class name="datalink" id="2">
  <message name="BLOCK" id="5"><field name="block_id" type="uint8"/><field name="ac_id" type="uint8"/></message>
  <message name="PING" id="8"/>
  <message name="GET_SETTING" id="16"><field name="index" type="uint8"/><field name="ac_id" type="uint8"/></message>
  <message name="DCF_REG_TABLE" id="158">
   <field name="ac_id" type="uint8"/><field name="nei_id" type="uint8"/><field name="desired_sigma" type="int16"/>
  </message>
 </msg_class>
</protocol>
"""

FORMATION = {"ids": [1, 2, 3], "topology": [[1, 0], [-1, 1], [0, -1]], "desired_intervehicle_angles": [900, -450]}


def free_port():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def fake_aircraft_sockets(ids):
    """A UDP socket on a free loopback port per aircraft id, standing for its uplink."""
    socks = {}
    for ac in ids:
        sk = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        sk.bind(("127.0.0.1", 0))
        sk.settimeout(0.05)
        socks[ac] = sk
    return socks


class Files(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        self.messages_path = os.path.join(self.dir, "messages.xml")
        with open(self.messages_path, "w") as f:
            f.write(MESSAGES)
        self.formation_path = os.path.join(self.dir, "formation.json")
        with open(self.formation_path, "w") as f:
            json.dump(FORMATION, f)
        self.messages = Messages(self.messages_path)


class FramesTest(Files):
    def test_a_frame_round_trips_and_a_bad_checksum_is_dropped(self):
        msg = self.messages.get("telemetry", "DCF")
        payload = msg.encode(table=[22, 150, -900, 40], errors=[-37])
        frame = pack_frame(21, 0, 1, 40, payload)
        self.assertEqual(frame[0], 0x99)
        self.assertEqual(frame[1], len(frame))
        theta = self.messages.frame("telemetry", "DCF_THETA", 21, 22, theta=1.25)
        frames, bad = split_frames(b"\x00junk" + frame + theta)
        self.assertEqual(bad, 0)
        self.assertEqual([(f.sender, f.receiver, f.msg_id) for f in frames], [(21, 0, 40), (21, 22, 254)])
        self.assertEqual(msg.decode(frames[0].payload), {"table": [22, 150, -900, 40], "errors": [-37]})
        self.assertAlmostEqual(self.messages.lookup(frames[1]).decode(frames[1].payload)["theta"], 1.25)
        broken = bytearray(frame)
        broken[7] ^= 0xFF
        frames, bad = split_frames(bytes(broken))
        self.assertEqual((frames, bad), ([], 1))

    def test_text_and_short_payloads(self):
        info = self.messages.get("telemetry", "INFO_MSG")
        self.assertEqual(info.decode(info.encode(msg="gvf_dcf: refused")), {"msg": "gvf_dcf: refused"})
        with self.assertRaises(ValueError):
            self.messages.get("telemetry", "NAVIGATION").decode(b"\x01\x02\x03")


class GroundScriptTest(Files):
    def test_registrations_are_those_of_dcfinittables(self):
        ids, topo, angles = dcf_relay.load_formation(self.formation_path, [1, 2, 3])
        self.assertEqual(ids, [1, 2, 3])
        ids, topo, angles = dcf_relay.load_formation(self.formation_path, [21, 22, 23], {1: 21, 2: 22, 3: 23})
        self.assertEqual(ids, [21, 22, 23])
        regs = dcf_relay.registrations(ids, topo, angles)
        self.assertEqual(regs[:3], [(21, 0, 0), (22, 0, 0), (23, 0, 0)])
        self.assertEqual(regs[3:], [(21, 22, 900), (22, 21, -900), (22, 23, -450), (23, 22, 450)])
        self.assertEqual(dcf_relay.neighbours(ids, topo), {21: {22}, 22: {21, 23}, 23: {22}})
        ids, _, _ = dcf_relay.load_formation(self.formation_path, [7, 8, 9], {1: 9, 2: 8, 3: 7})
        self.assertEqual(ids, [9, 8, 7])

    def test_ids_that_are_not_the_aircraft_are_refused_not_remapped(self):
        with self.assertRaises(dcf_relay.RelayError) as e:
            dcf_relay.load_formation(self.formation_path, [21, 22, 23])
        text = str(e.exception)
        self.assertIn("extra in the formation: [1, 2, 3]", text)
        self.assertIn("aircraft missing from the formation: [21, 22, 23]", text)
        self.assertIn("--map 1=21,2=22,3=23", text)
        with self.assertRaises(dcf_relay.RelayError):
            dcf_relay.load_formation(self.formation_path, [1, 2, 4])
        ids, _, _ = dcf_relay.load_formation(self.formation_path, [1, 2, 3, 4])   # a spare aircraft
        self.assertEqual(ids, [1, 2, 3])

    def test_bad_formations_are_refused(self):
        bad = dict(FORMATION, topology=[[1, 0], [1, 1], [0, -1]])
        with open(self.formation_path, "w") as f:
            json.dump(bad, f)
        with self.assertRaises(dcf_relay.RelayError):
            dcf_relay.load_formation(self.formation_path, [1, 2, 3])
        with open(self.formation_path, "w") as f:
            json.dump(dict(FORMATION, desired_intervehicle_angles=[900]), f)
        with self.assertRaises(dcf_relay.RelayError):
            dcf_relay.load_formation(self.formation_path, [1, 2, 3])

    def test_block_names_from_xml_and_header(self):
        xml = os.path.join(self.dir, "fp.xml")
        with open(xml, "w") as f:
            f.write('<flight_plan><blocks><block name="A"/><block name="B c"/></blocks></flight_plan>')
        self.assertEqual(dcf_relay.block_names(xml), ["A", "B c"])
        h = os.path.join(self.dir, "flight_plan.h")
        with open(h, "w") as f:
            f.write('#define FP_BLOCKS { \\\n "A" , \\\n "B c" , \\\n}\n')
        self.assertEqual(dcf_relay.block_names(h), ["A", "B c"])

    def test_each_aircraft_flight_plan_read_and_differing_plans_refused(self):
        a = os.path.join(self.dir, "a.xml")
        b = os.path.join(self.dir, "b.xml")
        c = os.path.join(self.dir, "c.xml")
        for path, names in ((a, "XY"), (b, "XY"), (c, "XZ")):
            with open(path, "w") as f:
                f.write("<flight_plan><blocks>%s</blocks></flight_plan>"
                        % "".join('<block name="%s"/>' % n for n in names))
        self.assertEqual(dcf_relay.flight_plan_blocks([], [1, 2]), [])
        self.assertEqual(dcf_relay.flight_plan_blocks([a], [1, 2]), ["X", "Y"])
        self.assertEqual(dcf_relay.flight_plan_blocks(["1=" + a, "2=" + b], [1, 2]), ["X", "Y"])
        self.assertEqual(dcf_relay.flight_plan_blocks([a, "2=" + b], [1, 2]), ["X", "Y"])
        with self.assertRaises(dcf_relay.RelayError) as e:
            dcf_relay.flight_plan_blocks(["1=" + a, "2=" + c], [1, 2])
        self.assertIn("the flight plans differ: aircraft 2's", str(e.exception))
        self.assertIn("block 1 'Z' where aircraft 1's", str(e.exception))
        for bad in (["1=" + a], ["3=" + a, a], [a, b], ["1=" + a, "1=" + b, "2=" + b]):
            with self.assertRaises(dcf_relay.RelayError):
                dcf_relay.flight_plan_blocks(bad, [1, 2])


HERE = os.path.dirname(os.path.abspath(__file__))
PAPER = os.path.join(HERE, "..", "conf", "formations", "dcf_paper_3ac.json")
ROVERS = os.path.join(HERE, "..", "conf", "formations", "dcf_rover_3.json")
RING = {"ids": [21, 22, 23, 24], "topology": [[1, 0, 0, -1], [-1, 1, 0, 0], [0, -1, 1, 0], [0, 0, -1, 1]],
        "desired_intervehicle_angles": [900, 900, 900, 900], "gain": 5}


class FormationCheckTest(Files):
    """The relay and dcf_register run `dcf-sim check` (the repository's, built or through cargo) before
    any DCF_REG_TABLE, and refuse with its reasons."""

    def relay_args(self, formation, aircraft, extra=()):
        return dcf_relay.parser().parse_args(
            ["--messages", self.messages_path, "--listen", str(free_port()), "--formation", formation]
            + sum((["--aircraft", "%d:%d" % (ac, free_port())] for ac in aircraft), []) + list(extra))

    def ring_path(self):
        path = os.path.join(self.dir, "ring.json")
        with open(path, "w") as f:
            json.dump(RING, f)
        return path

    def test_the_example_flights_pass_with_their_options(self):
        # the paper flight: 30 / 32 / 35 m (DCF_ALT_SEP 0, 2, 5), r 80, k 10
        report = dcf_relay.check_formation(PAPER, [21, 22, 23], [21, 22, 23],
                                           ["--altitude-separation-m", "0,2,5"])
        self.assertTrue(report.endswith("OK\n"), report)
        # the rover flight: r 8, k 0.5 from the file, one altitude, the rovers' 3 m
        relay = dcf_relay.Relay(self.relay_args(ROVERS, [41, 42, 43], ["--vehicle", "rover"]))
        self.assertIn("minimum 3 m", relay.check_report)
        relay.rx.close()
        relay.tx.close()
        with self.assertRaises(dcf_relay.RelayError) as e:
            dcf_relay.Relay(self.relay_args(PAPER, [21, 22, 23], ["--altitude-separation-m", "0,0,0"]))
        self.assertIn("REFUSED (separation): aircraft 21 and 22", str(e.exception))
        self.assertIn("fix:", str(e.exception))

    def test_a_ring_is_refused_before_anything_is_sent_unless_cycles_are_allowed(self):
        ring = self.ring_path()
        listen = free_port()
        ac = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        ac.bind(("127.0.0.1", 0))
        ac.settimeout(0.2)
        argv = ["--messages", self.messages_path, "--listen", str(listen), "--formation", ring,
                "--duration", "1", "--max-wall", "5", "--aircraft", "21:%d" % ac.getsockname()[1]]
        argv += sum((["--aircraft", "%d:%d" % (i, free_port())] for i in (22, 23, 24)), [])
        self.assertEqual(dcf_relay.main(argv), 1)
        with self.assertRaises(socket.timeout):
            ac.recv(4096)                      # nothing reached the aircraft
        with self.assertRaises(dcf_relay.RelayError) as e:
            dcf_relay.Relay(dcf_relay.parser().parse_args(argv))
        self.assertIn("REFUSED (cycle)", str(e.exception))
        self.assertIn("--allow-cycles", str(e.exception))
        relay = dcf_relay.Relay(dcf_relay.parser().parse_args(argv + ["--allow-cycles"]))
        self.assertIn("note: --allow-cycles", relay.check_report)
        relay.rx.close()
        relay.tx.close()
        ac.close()

    def test_options_reach_the_check(self):
        # a fake dcf-sim that records its arguments and refuses
        fake = os.path.join(self.dir, "fake-dcf-sim")
        with open(fake, "w") as f:
            f.write("#!/bin/sh\necho \"$@\" > %s/args\necho 'REFUSED (confinement): told so'\n"
                    "echo '  fix: obey'\necho FAIL\nexit 1\n" % self.dir)
        os.chmod(fake, 0o755)
        with self.assertRaises(dcf_relay.RelayError) as e:
            dcf_relay.Relay(self.relay_args(self.formation_path, [21, 22, 23], [
                "--map", "1=21,2=22,3=23", "--dcf-sim", fake, "--allow-cycles", "--altitude-separation-m", "0,2,5",
                "--radius", "60", "--gain", "4", "--min-distance-m", "12", "--vehicle", "rover"]))
        self.assertIn("REFUSED (confinement): told so\n  fix: obey", str(e.exception))
        with open(os.path.join(self.dir, "args")) as f:
            args = f.read().split()
        self.assertEqual(args[0], "check")
        self.assertEqual(args[2:], ["--aircraft", "21,22,23", "--allow-cycles", "--altitude-separation-m", "0,2,5",
                                    "--radius", "60.0", "--gain", "4.0", "--min-distance-m", "12.0",
                                    "--vehicle", "rover"])

    def test_dcf_register_prints_the_checked_registrations(self):
        import contextlib
        import io
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            rc = dcf_register.main(["--formation", PAPER, "--aircraft", "21,22,23",
                                    "--altitude-separation-m", "0,2,5", "--send", "print"])
        self.assertEqual(rc, 0, err.getvalue())
        lines = [x for x in out.getvalue().splitlines() if not x.startswith("#")]
        self.assertEqual(lines, ["21 0 0", "22 0 0", "23 0 0", "21 22 0", "22 21 0", "22 23 0", "23 22 0"])
        self.assertIn("OK", err.getvalue())
        # a ring: refused without --allow-cycles, nothing printed
        ring = self.ring_path()
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            rc = dcf_register.main(["--formation", ring, "--aircraft", "21,22,23,24"])
        self.assertEqual((rc, out.getvalue()), (1, ""))
        self.assertIn("REFUSED (cycle)", err.getvalue())
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            rc = dcf_register.main(["--formation", ring, "--aircraft", "21,22,23,24", "--allow-cycles"])
        self.assertEqual(rc, 0, err.getvalue())
        self.assertEqual(len(out.getvalue().splitlines()), 1 + 4 + 8)
        # ids that are not the aircraft
        self.assertEqual(subprocess.run([sys.executable, os.path.join(HERE, "dcf_register.py"), "--formation",
                                         self.formation_path, "--aircraft", "21,22,23"],
                                        stdout=subprocess.PIPE, stderr=subprocess.PIPE).returncode, 1)

    def test_dcf_register_without_an_ivy_binding_says_what_to_do(self):
        import contextlib
        import io
        saved = {k: sys.modules.get(k) for k in ("pprzlink", "pprzlink.ivy")}
        sys.modules["pprzlink"] = None        # the import fails, whatever is installed
        sys.modules["pprzlink.ivy"] = None
        err = io.StringIO()
        try:
            with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
                rc = dcf_register.main(["--formation", PAPER, "--aircraft", "21,22,23",
                                        "--altitude-separation-m", "0,2,5", "--send", "ivy"])
        finally:
            for k, v in saved.items():
                if v is None:
                    sys.modules.pop(k, None)
                else:
                    sys.modules[k] = v
        self.assertEqual(rc, 1)
        self.assertIn("--send print", err.getvalue())
        self.assertIn("ivy-python", err.getvalue())


class LinkTest(unittest.TestCase):
    def test_loss_blackout_and_delays(self):
        link = dcf_relay.Link(loss=0.3, latency_ms=50, jitter_ms=100, blackouts=[(10, 20)], seed=3)
        fates = [link.fate(5.0) for _ in range(20000)]
        lost = sum(1 for f in fates if f is None) / len(fates)
        self.assertAlmostEqual(lost, 0.3, delta=0.02)
        kept = [f for f in fates if f is not None]
        self.assertTrue(all(50 <= f <= 150 for f in kept))
        self.assertTrue(all(link.fate(t) is None for t in (10.0, 15.0, 19.99)))
        self.assertIsNotNone(dcf_relay.Link().fate(None))
        late = dcf_relay.Link(late_p=1.0, late_ms=2500)
        self.assertEqual(late.fate(0.0), 2500)
        with self.assertRaises(dcf_relay.RelayError):
            dcf_relay.Link(loss=1.5)


class RelayTest(Files):
    """The relay between fake aircraft: phases go where they are addressed, or to the neighbours."""

    def test_phases_are_delivered_to_their_receiver_or_the_neighbours(self):
        listen = free_port()
        socks = fake_aircraft_sockets((21, 22, 23))
        record = os.path.join(self.dir, "rec.jsonl")
        args = dcf_relay.parser().parse_args(
            ["--messages", self.messages_path, "--listen", str(listen), "--formation", self.formation_path,
             "--map", "1=21,2=22,3=23", "--time-factor", "10", "--duration", "6", "--max-wall", "20", "--record", record, "--ping-s", "100"]
            + sum((["--aircraft", "%d:%d" % (ac, s.getsockname()[1])] for ac, s in socks.items()), []))
        relay = dcf_relay.Relay(args)
        th = threading.Thread(target=relay.run)
        th.start()
        tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        time.sleep(0.1)
        addressed = self.messages.frame("telemetry", "DCF_THETA", 21, 22, theta=0.5)
        broadcast = self.messages.frame("telemetry", "DCF_THETA", 22, 0, theta=1.5)
        nav = self.messages.frame("telemetry", "NAVIGATION", 23, 0, cur_block=4, cur_stage=0, pos_x=1.0, pos_y=2.0)
        tx.sendto(addressed + nav, ("127.0.0.1", listen))
        tx.sendto(broadcast, ("127.0.0.1", listen))
        got = {ac: [] for ac in socks}
        end = time.time() + 0.5
        while time.time() < end:
            for ac, s in socks.items():
                try:
                    data = s.recv(4096)
                except socket.timeout:
                    continue
                frames, _ = split_frames(data)
                got[ac] += [(f.sender, f.receiver, self.messages.lookup(f).name) for f in frames]
        th.join(5)
        self.assertFalse(th.is_alive())
        theta = {ac: [g for g in v if g[2] == "DCF_THETA"] for ac, v in got.items()}
        self.assertEqual(theta[22], [(21, 22, "DCF_THETA")])                 # addressed: 22 only
        self.assertEqual(theta[21], [(22, 0, "DCF_THETA")])                  # broadcast: 22's neighbours
        self.assertEqual(theta[23], [(22, 0, "DCF_THETA")])
        with open(record) as f:
            lines = [json.loads(x) for x in f]
        navs = [x for x in lines if x.get("m") == "NAVIGATION"]
        self.assertEqual(navs[0]["ac"], 23)
        self.assertAlmostEqual(navs[0]["f"]["pos_y"], 2.0)
        stats = [x for x in lines if x.get("event") == "stats"][0]
        self.assertEqual(stats["theta_frames_heard"], 2)
        self.assertEqual(stats["link"]["delivered"], 3)

    def test_kill_stops_the_aircraft_at_its_time_and_leaves_it_out(self):
        with self.assertRaises(dcf_relay.RelayError):
            dcf_relay.parse_kills(["22"], [21, 22, 23])
        with self.assertRaises(dcf_relay.RelayError):
            dcf_relay.parse_kills(["24@10"], [21, 22, 23])
        with self.assertRaises(dcf_relay.RelayError):
            dcf_relay.parse_kills(["21@10", "22@20"], [21, 22, 23])   # one left: no formation
        self.assertEqual(dcf_relay.parse_kills(["23@20", "22@10.5"], [21, 22, 23, 24]), [(10.5, 22), (20.0, 23)])
        socks = fake_aircraft_sockets((21, 22, 23))
        base = ["--messages", self.messages_path, "--listen", str(free_port()), "--formation", self.formation_path,
                "--map", "1=21,2=22,3=23", "--kill", "22@50"] + sum(
                    (["--aircraft", "%d:%d" % (ac, sk.getsockname()[1])] for ac, sk in socks.items()), [])
        with self.assertRaises(dcf_relay.RelayError):
            dcf_relay.Relay(dcf_relay.parser().parse_args(base))      # no --pids
        victim = subprocess.Popen(["sleep", "30"])
        pids = os.path.join(self.dir, "pids")
        with open(pids, "w") as f:
            f.write("21 1\n22 %d\n23 1\n" % victim.pid)
        record = os.path.join(self.dir, "kill.jsonl")
        relay = dcf_relay.Relay(dcf_relay.parser().parse_args(base + ["--pids", pids, "--record", record]))
        relay.t0 = time.monotonic()
        relay.t_switch = 0.0
        relay.phase = "formation"
        relay.mission(relay.t0 + 49.0)
        self.assertIsNone(victim.poll())                              # not yet
        relay.mission(relay.t0 + 50.5)
        self.assertEqual(victim.wait(5), -15)                         # SIGTERM at 50 s
        self.assertTrue(relay.aircraft[22].dead)
        self.assertFalse(relay.aircraft[21].dead)
        fr, _ = split_frames(self.messages.frame("telemetry", "DCF_THETA", 21, 0, theta=0.5))
        relay.forward_theta(fr[0], time.monotonic(), 60.0)
        self.assertEqual([t for _, _, t, _ in relay.queue], [])      # 21's only neighbour is 22: gone
        relay.finish()
        relay.rx.close()
        relay.tx.close()
        for sk in socks.values():
            sk.close()
        with open(record) as f:
            kills = [json.loads(x) for x in f if '"kill"' in x]
        self.assertEqual([(k["ac"], k["t_formation"]) for k in kills], [(22, 50.5)])


SETTINGS = """<settings><dl_settings><dl_settings NAME="a">
 <dl_setting var="rover_speed" min="0" max="5" step="0.1"/>
 <dl_setting var="autopilot_mode_ap" shortname="ap" min="0" max="4" step="1"/>
</dl_settings><dl_settings NAME="SR Guidance">
 <dl_setting var="guidance_control.cmd.delta" shortname="sr_delta" min="-15" max="15" step="0.1"/>
</dl_settings></dl_settings></settings>"""


class RoverRelayTest(Files):
    """A rover: its block from ROTORCRAFT_NAV_STATUS, its telemetry recorded, its steering polled."""

    def test_rover_block_recording_and_setting_polls(self):
        settings = os.path.join(self.dir, "settings.xml")
        with open(settings, "w") as f:
            f.write(SETTINGS)
        self.assertEqual(dcf_relay.setting_index(settings, "sr_delta"), 2)
        self.assertEqual(dcf_relay.setting_index(settings, "rover_speed"), 0)
        with self.assertRaises(dcf_relay.RelayError):
            dcf_relay.setting_index(settings, "no_such_setting")
        fp_xml = os.path.join(self.dir, "fp.xml")
        with open(fp_xml, "w") as f:
            f.write('<flight_plan><blocks><block name="Wait GPS"/><block name="Holding point"/>'
                    '<block name="Start engine"/><block name="Standby"/><block name="DCF formation"/>'
                    '</blocks></flight_plan>')
        listen = free_port()
        rover = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        rover.bind(("127.0.0.1", 0))
        rover.settimeout(0.05)
        record = os.path.join(self.dir, "rec.jsonl")
        args = dcf_relay.parser().parse_args(
            ["--messages", self.messages_path, "--listen", str(listen), "--flight-plan", fp_xml,
             "--vehicle", "rover", "--settings", settings, "--poll-setting", "sr_delta", "--poll-s", "1",
             "--takeoff", "0", "--takeoff-block", "Start engine", "--climbed-block", "Standby",
             "--standby-block", "Standby", "--standby-s", "3", "--time-factor", "10", "--max-wall", "20",
             "--record", record, "--ping-s", "100", "--aircraft", "41:%d" % rover.getsockname()[1]])
        relay = dcf_relay.Relay(args)
        th = threading.Thread(target=relay.run)
        th.start()
        tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        time.sleep(0.1)

        def status(block):
            return self.messages.frame("telemetry", "ROTORCRAFT_NAV_STATUS", 41, 0, block_time=0, stage_time=0,
                                       dist_home=0.0, dist_wp=0.0, cur_block=block, cur_stage=0, horizontal_mode=0)
        fp = self.messages.frame("telemetry", "ROTORCRAFT_FP", 41, 0, east=256 * 3, north=-256 * 2, up=0,
                                 veast=1 << 19, vnorth=0, vup=0, phi=0, theta=0, psi=0, carrot_east=0,
                                 carrot_north=0, carrot_up=0, carrot_psi=0, thrust=0, flight_time=0)
        nav = self.messages.frame("telemetry", "NAVIGATION", 41, 0, cur_block=4, cur_stage=0, pos_x=1.0, pos_y=2.0)
        got = []
        block = 1
        end = time.time() + 3
        while th.is_alive() and time.time() < end:
            tx.sendto(status(block) + fp + nav, ("127.0.0.1", listen))
            try:
                frames, _ = split_frames(rover.recv(4096))
            except socket.timeout:
                continue
            for fr in frames:
                m = self.messages.lookup(fr)
                f = m.decode(fr.payload)
                got.append((m.name, f))
                if m.name == "BLOCK" and f["block_id"] == 2:
                    block = 3          # "Start engine" derouted to "Standby"
        th.join(5)
        self.assertFalse(th.is_alive())
        names = [n for n, _ in got]
        self.assertIn(("BLOCK", {"block_id": 2, "ac_id": 41}), got)                # start engine, no take-off
        self.assertNotIn(("BLOCK", {"block_id": 3, "ac_id": 41}), got)             # Standby not sent again
        self.assertIn(("GET_SETTING", {"index": 2, "ac_id": 41}), got)
        self.assertGreater(names.count("GET_SETTING"), 0)
        with open(record) as f:
            lines = [json.loads(x) for x in f]
        recorded = {x["m"] for x in lines if "m" in x}
        self.assertEqual(recorded, {"ROTORCRAFT_NAV_STATUS", "ROTORCRAFT_FP"})   # no fixed-wing NAVIGATION
        start = [x for x in lines if x.get("event") == "start"][0]
        self.assertEqual((start["vehicle"], start["poll_settings"]), ("rover", {"sr_delta": 2}))
        stats = [x for x in lines if x.get("event") == "stats"][0]
        self.assertEqual(stats["blocks_seen"], {"41": [1, 3]})
        self.assertGreater(stats["setting_polls"], 0)


class RoverFlightToolsTest(unittest.TestCase):
    def test_rover_telemetry_in_metres_and_degrees(self):
        msgs = {"ROTORCRAFT_FP": [(1.0, {"east": 256 * 3 + 128, "north": -256 * 2, "veast": 3 << 18,
                                          "vnorth": 1 << 19})],
                "ROTORCRAFT_NAV_STATUS": [(1.2, {"cur_block": 5})],
                "DL_VALUE": [(1.3, {"index": 16, "value": -4.5}), (1.3, {"index": 2, "value": 2.0})]}
        tel = dcf_flight.Telemetry(msgs, "rover", steering_index=16)
        self.assertEqual(tel.pos, [(1.0, 3.5, -2.0)])
        self.assertAlmostEqual(tel.speed[0][1], math.hypot(1.5, 1.0))
        self.assertEqual(tel.block, [(1.2, 5)])
        self.assertEqual(tel.setpoint, [(1.3, -4.5)])   # sr_delta only, in degrees as sent
        self.assertEqual(tel.alt, [])
        fw = dcf_flight.Telemetry({"NAVIGATION": [(2.0, {"pos_x": 1.0, "pos_y": 2.0, "cur_block": 4})],
                                   "GPS": [(2.0, {"speed": 1300, "alt": 215000})],
                                   "DESIRED": [(2.0, {"roll": math.radians(20.0)})]}, "fixedwing", 185.0)
        self.assertEqual((fw.pos, fw.block, fw.speed), ([(2.0, 1.0, 2.0)], [(2.0, 4)], [(2.0, 13.0)]))
        self.assertAlmostEqual(fw.alt[0][1], 30.0)
        self.assertAlmostEqual(fw.setpoint[0][1], 20.0)

    def test_rover_messages_get_their_sending_times_back_from_the_distance_driven(self):
        # NPS's bursts: pairs of messages at once, then 0.5 s of nothing; 1.8 m/s, one message lost
        period, v = 0.25, 1.8
        sent = [10.0 + period * k for k in range(400)]
        xy = [(v * t, 0.0) for t in sent]
        got = [sent[k - k % 2 + 1] + 0.02 for k in range(400)]
        for lst in (sent, xy, got):
            del lst[250]
        times = dcf_flight.motion_slotted_times(got, xy, [v] * len(got), period)
        off = sorted(a - b for a, b in zip(times, sent))[len(sent) // 2]
        self.assertTrue(all(abs(a - b - off) < 1e-6 for a, b in zip(times, sent)))
        nearest = dcf_flight.regular_times(got, period)
        off = sorted(a - b for a, b in zip(nearest, sent))[len(sent) // 2]
        self.assertLess(sum(1 for a, b in zip(nearest, sent) if abs(a - b - off) < 0.05), 0.9 * len(sent))

    def test_rover_airframe_parameters(self):
        here = os.path.dirname(os.path.abspath(__file__))
        af = dcf_flight.airframe_params(os.path.join(here, "..", "conf", "airframes", "gvf_dcf", "gvf_dcf_rover.xml"))
        self.assertEqual((af["RADIUS"], af["GAIN_K"], af["MAX_DELTA"], af["DRIVE_SHAFT_DISTANCE"]), (8.0, 0.5, 15.0, 0.25))

    def test_saturated_share_and_a_band_that_fails(self):
        d = tempfile.mkdtemp()
        csv = os.path.join(d, "timeseries.csv")
        with open(csv, "w") as f:
            f.write("t_s,steering_41_deg,steering_42_deg\n")
            for k in range(100):
                f.write("%.1f,%.2f,%.2f\n" % (k, 15.0 if k in (60, 61) else 2.0, -3.0))
        self.assertAlmostEqual(dcf_flight.saturated_share(csv, 15.0, 50.0), 2 / 50)
        self.assertEqual(dcf_flight.saturated_share(csv, 15.0, 70.0), 0.0)
        self.assertIsNone(dcf_flight.saturated_share(csv, 15.0, None))   # never settled


class FlightToolsTest(unittest.TestCase):
    def test_wrap_and_interpolation(self):
        self.assertAlmostEqual(dcf_flight.wrap(3 * math.pi / 2), -math.pi / 2)
        self.assertAlmostEqual(dcf_flight.wrap(math.pi), math.pi)
        self.assertAlmostEqual(dcf_flight.interp([0, 1], [0, 10], 0.25), 2.5)
        self.assertIsNone(dcf_flight.interp([0, 5], [0, 10], 1.0))   # a telemetry gap
        self.assertIsNone(dcf_flight.interp([0, 1], [0, 10], 2.0))

    def test_periodic_messages_get_their_sending_times_back(self):
        import random
        rng = random.Random(1)
        sent = [3.0 + 0.5 * k for k in range(400)]
        # delays up to 0.3 s, a few of 0.6 s, two frames of one datagram at the same time
        got = [t + rng.uniform(0.0, 0.3) + (0.6 if k % 97 == 5 else 0.0) for k, t in enumerate(sent)]
        got[200] = got[201]
        del got[300:303]   # three messages lost
        del sent[300:303]
        times = dcf_flight.regular_times(got, 0.5)
        med = sorted(a - b for a, b in zip(times, sent))[len(sent) // 2]
        placed = sum(1 for a, b in zip(times, sent) if abs(a - b - med) < 0.06)
        self.assertGreater(placed, 0.95 * len(sent))          # a 0.6 s late one may take the next slot
        self.assertTrue(all(b >= a for a, b in zip(times, times[1:])))
        raw = [abs(a - b - 0.15) < 0.06 for a, b in zip(got, sent)]
        self.assertLess(sum(raw), 0.5 * len(sent))            # reception times alone are far worse

    def test_airframe_parameters(self):
        here = os.path.dirname(os.path.abspath(__file__))
        af = dcf_flight.airframe_params(os.path.join(here, "..", "conf", "airframes", "gvf_dcf", "gvf_dcf_apogee.xml"))
        self.assertEqual((af["RADIUS"], af["GAIN_K"], af["ROLL_MAX_SETPOINT"], af["BROADTIME"]), (80.0, 10.0, 35.0, 200.0))


class SurvivorsTest(unittest.TestCase):
    """dcf_flight.py: the formation judged after dcf_relay.py --kill."""
    PATH = ([21, 22, 23, 24], [[1, 0, 0], [-1, 1, 0], [0, -1, 1], [0, 0, -1]], [900, 450, -300])

    def test_components(self):
        ids, topo, _ = self.PATH
        self.assertEqual(dcf_flight.components(ids, topo), [[21, 22, 23, 24]])
        self.assertEqual(dcf_flight.components([1, 2, 3], [[], [], []]), [[1], [2], [3]])

    def test_an_end_of_the_path_lost_leaves_a_connected_formation(self):
        ids, topo, angles = dcf_flight.survivors(*self.PATH, killed=[24])
        self.assertEqual((ids, topo, angles), ([21, 22, 23], [[1, 0], [-1, 1], [0, -1]], [900, 450]))
        ids, topo, angles = dcf_flight.survivors(*self.PATH, killed=[21])
        self.assertEqual((ids, topo, angles), ([22, 23, 24], [[1, 0], [-1, 1], [0, -1]], [450, -300]))

    def test_a_middle_aircraft_lost_splits_the_formation_and_each_part_is_judged(self):
        with self.assertRaises(dcf_flight.FlightError) as e:
            dcf_flight.survivors(*self.PATH, killed=[22])
        self.assertIn("disconnected the formation into 2 components (21; 23,24)", str(e.exception))
        ids, topo, angles = dcf_flight.survivors(*self.PATH, killed=[22], keep=[24, 23])
        self.assertEqual((ids, topo, angles), ([23, 24], [[1], [-1]], [-300]))
        self.assertEqual(dcf_flight.survivors(*self.PATH, killed=[22], keep=[21])[0], [21])
        with self.assertRaises(dcf_flight.FlightError):
            dcf_flight.survivors(*self.PATH, killed=[22], keep=[21, 23])   # not a component
        # a ring keeps its survivors together
        ring = ([1, 2, 3, 4], [[1, 0, 0, -1], [-1, 1, 0, 0], [0, -1, 1, 0], [0, 0, -1, 1]], [900] * 4)
        ids, topo, angles = dcf_flight.survivors(*ring, killed=[2])
        self.assertEqual((ids, angles), ([1, 3, 4], [900, 900]))

    def test_components_command_reads_the_recorded_kill(self):
        d = tempfile.mkdtemp()
        rec = os.path.join(d, "r.jsonl")
        ids, topo, angles = self.PATH
        with open(rec, "w") as f:
            f.write(json.dumps({"t": 1, "event": "formation_switch", "ids": ids, "topology": topo,
                                "angles_ddeg": angles}) + "\n")
            f.write(json.dumps({"t": 9, "event": "kill", "ac": 23, "t_formation": 8}) + "\n")
        out = subprocess.run([sys.executable, os.path.join(HERE, "dcf_flight.py"), "components", "--record", rec],
                             stdout=subprocess.PIPE, universal_newlines=True, check=True).stdout
        self.assertEqual(out, "21,22\n24\n")

    def write_flight(self, d, status, settle, errors, rate=0.02):
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, "summary.json"), "w") as f:
            json.dump({"band_deg": 10, "settle_status": status, "settle_time_s": settle, "final_errors_deg": [errors[-1]],
                       "confinement_held": True, "max_distance_m": 90.0, "max_distance_aircraft": 23,
                       "max_distance_time_s": 5.0, "confinement_radius_m": 111.4, "measured_rate_per_s": rate,
                       "predicted_rate_per_s": 0.02, "settle_dwell_s": 60.0}, f)
        with open(os.path.join(d, "flight.json"), "w") as f:
            json.dump({"ids": [23, 24], "topology": [[1], [-1]], "vehicle": "fixedwing", "refusals": [], "info_msgs": [],
                       "airframe": {"ROLL_MAX_SETPOINT": 35.0},
                       "aircraft": {str(i): {"formation_entry_s": 0.2, "left_formation_samples": 0,
                                             "roll_setpoint_max_deg": 30.0, "pacing": 1.0} for i in (23, 24)}}, f)
        with open(os.path.join(d, "timeseries.csv"), "w") as f:
            f.write("t_s,e1_23_24_deg\n")
            for k, e in enumerate(errors):
                f.write("%.1f,%.3f\n" % (k * 0.5, e))

    def test_check_of_survivors_that_never_left_the_band(self):
        d = tempfile.mkdtemp()
        calm = [3.0] * 400
        self.write_flight(os.path.join(d, "nps"), "in_band_from_start", 0.0, calm)
        self.write_flight(os.path.join(d, "sim"), "in_band_from_start", 0.0, calm)
        argv = ["check", "--nps", os.path.join(d, "nps"), "--sim", os.path.join(d, "sim")]
        self.assertEqual(dcf_flight.main(argv), 0)
        # dcf-sim's twin converged from outside the band while NPS did not leave it: a discrepancy
        self.write_flight(os.path.join(d, "sim"), "settled", 40.0, [30.0] * 80 + [3.0] * 320)
        self.assertEqual(dcf_flight.main(argv), 1)
        # NPS left the band after all: not settled
        self.write_flight(os.path.join(d, "sim"), "in_band_from_start", 0.0, calm)
        self.write_flight(os.path.join(d, "nps"), "not_settled", None, calm[:300] + [20.0] * 100)
        self.assertEqual(dcf_flight.main(argv), 1)


CONF = os.path.join(HERE, "..", "conf", "conf_gvf_dcf.xml")
PATH4 = os.path.join(HERE, "..", "conf", "formations", "dcf_path_4ac.json")


class FlightPlanTest(unittest.TestCase):
    """dcf_flight.py plan: what scripts/paparazzi-flight flies."""

    def test_eight_formation_aircraft_with_one_flight_plan(self):
        known = dcf_flight.formation_aircraft(CONF)
        self.assertEqual(sorted(known), list(range(21, 29)))
        import xml.etree.ElementTree as ET
        ids = [int(a.get("ac_id")) for a in ET.parse(CONF).getroot().iter("aircraft")]
        self.assertEqual(len(ids), len(set(ids)))

    def test_defaults_are_the_papers_for_three(self):
        p = dcf_flight.plan(PAPER, CONF)
        self.assertEqual((p["aircraft"], p["map"], p["alt_sep"], p["takeoff"]), ([21, 22, 23], {}, [0, 2, 5], [25, 40, 55]))
        p = dcf_flight.plan(PATH4, CONF, "21,22,23,24")
        self.assertEqual((p["alt_sep"], p["takeoff"]), ([0, 2, 5, 7], [25, 40, 55, 70]))
        self.assertEqual(dcf_flight.default_alt_sep(8), [0, 2, 5, 7, 10, 12, 15, 17])
        self.assertTrue(all(b - a >= 2 for a, b in zip(dcf_flight.default_alt_sep(8), dcf_flight.default_alt_sep(8)[1:])))
        p = dcf_flight.plan(PAPER, CONF, "26,27,28", "0,3,6", "10,30,50")
        self.assertEqual((p["map"], p["alt_sep"], p["takeoff"]), ({21: 26, 22: 27, 23: 28}, [0, 3, 6], [10, 30, 50]))
        self.assertEqual(dcf_flight.plan(PAPER, CONF, "23,21,22")["map"], {})   # only the order differs

    def test_refusals(self):
        for aircraft, sep, tko, what in (
                ("21", None, None, "the NPS flight flies 2 to 8"),
                ("21,22,35", None, None, "not NPS formation aircraft"),
                ("21,22,31", None, None, "not NPS formation aircraft"),   # DCF_APOGEE: not NPS
                ("21,22,22", None, None, "an aircraft twice"),
                ("21,22,23,24", None, None, "has 3 aircraft"),
                (None, "0,2", None, "2 values for 3 aircraft"),
                (None, None, "25,20,55", "increasing"),
                (None, "0,x,2", None, "comma-separated numbers")):
            with self.assertRaises(dcf_flight.FlightError) as e:
                dcf_flight.plan(PAPER, CONF, aircraft, sep, tko)
            self.assertIn(what, str(e.exception))

    def test_kill_must_leave_two_aircraft_linked(self):
        p = dcf_flight.plan(PATH4, CONF, kill="22")
        self.assertEqual(p["components"], [[21], [23, 24]])
        self.assertEqual(dcf_flight.plan(PATH4, CONF, kill="24")["components"], [[21, 22, 23]])
        with self.assertRaises(dcf_flight.FlightError) as e:
            dcf_flight.plan(PAPER, CONF, kill="22")
        self.assertIn("leaves no two aircraft linked (21; 23)", str(e.exception))
        with self.assertRaises(dcf_flight.FlightError):
            dcf_flight.plan(PAPER, CONF, kill="24")
        # mapped ids: the kill names the AC_ID flown
        self.assertEqual(dcf_flight.plan(PAPER, CONF, "26,27,28", kill="28")["components"], [[26, 27]])

    def test_plan_command_prints_shell_lines(self):
        out = subprocess.run([sys.executable, os.path.join(HERE, "dcf_flight.py"), "plan", "--formation", PATH4,
                              "--conf", CONF], stdout=subprocess.PIPE, universal_newlines=True, check=True).stdout
        self.assertEqual(out, "aircraft=(21 22 23 24)\nalt_sep=(0 2 5 7)\ntakeoff=25,40,55,70\nformation_map=\n")
        bad = subprocess.run([sys.executable, os.path.join(HERE, "dcf_flight.py"), "plan", "--formation", PATH4,
                              "--conf", CONF, "--aircraft", "21,22,23,34"], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, universal_newlines=True)
        self.assertEqual(bad.returncode, 1)
        self.assertIn("aircraft [34]", bad.stderr)


if __name__ == "__main__":
    unittest.main()
