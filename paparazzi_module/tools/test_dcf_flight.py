#!/usr/bin/env python3
"""Tests of scripts/paparazzi-flight's refusals and of the flight tools' shapes and wind
(python3 -m unittest in this folder, or run this file). They need no Paparazzi tree.
SPDX-License-Identifier: MIT OR Apache-2.0"""

import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dcf_flight  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
# a ring 21-22-23-24-21, 90 degrees per edge (k 5: r - pi k N holds)
RING = {"ids": [21, 22, 23, 24], "topology": [[1, 0, 0, -1], [-1, 1, 0, 0], [0, -1, 1, 0], [0, 0, -1, 1]],
        "desired_intervehicle_angles": [900, 900, 900, 900], "gain": 5}


class FlightCommandTest(unittest.TestCase):
    """scripts/paparazzi-flight refuses what it cannot fly before it builds anything."""

    SCRIPT = os.path.join(HERE, "..", "..", "scripts", "paparazzi-flight")

    def setUp(self):
        self.dir = tempfile.mkdtemp()

    def run_flight(self, *argv):
        work = os.path.join(self.dir, "work")
        done = subprocess.run([self.SCRIPT, "--work", work, *argv], capture_output=True, text=True, timeout=300)
        return done.returncode, done.stdout + done.stderr, os.path.exists(work)

    def test_a_ring_is_refused_with_the_reason_and_accepted_only_with_the_override(self):
        ring = os.path.join(self.dir, "ring.json")
        with open(ring, "w") as f:
            json.dump(RING, f)
        rc, out, built = self.run_flight("--formation", ring, "--aircraft", "21,22,23,24")
        self.assertEqual(rc, 2, out)
        self.assertIn("REFUSED (cycle)", out)
        self.assertIn("--allow-cycles", out)
        self.assertFalse(built, "a refused formation must not build anything")
        rc, out, built = self.run_flight("--formation", ring, "--aircraft", "21,22,23,24", "--allow-cycles", "--check-only")
        self.assertEqual(rc, 0, out)
        self.assertIn("note: --allow-cycles", out)
        self.assertIn("accepted", out)
        self.assertFalse(built)

    def test_options_it_cannot_honour_are_refused(self):
        for argv, why in ((["--ellipse", "160,80"], "--ellipse must be"),
                          (["--ellipse", "160,2,0"], "B/A from 0.05 to 20"),
                          (["--ellipse", "160,80,30", "--wind-source", "2"], "flies ellipses without the wind"),
                          (["--wind", "13,0"], "--wind must be"),
                          (["--wind", "4,360"], "--wind must be"),
                          (["--wind-source", "3"], "--wind-source must be")):
            rc, out, built = self.run_flight(*argv, "--check-only")
            self.assertEqual(rc, 2, (argv, out))
            self.assertIn(why, out, argv)
            self.assertFalse(built)
        rc, out, _ = self.run_flight("--ellipse", "160,80,30", "--wind", "4,270", "--check-only")
        self.assertEqual(rc, 0, out)
        self.assertIn('block "DCF ellipse formation"', out)
        self.assertIn("-DDCF_ELLIPSE_A=160.000f -DDCF_ELLIPSE_B=80.000f -DDCF_ELLIPSE_ALPHA=0.523599f", out)
        self.assertIn("-DNPS_WIND_SPEED=4.000 -DNPS_WIND_DIR=4.712389", out)


class ShapeAndWindTest(unittest.TestCase):
    """The ellipse phase and the wind of an NPS flight's export, and the twin they give."""

    def test_ellipse_phase_is_the_librarys_table(self):
        # the table is the library's (tests/ellipse_phase.rs checks it against the library)
        path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "testdata", "ellipse_phase.txt")
        rows = [[float(v) for v in line.split()] for line in open(path) if line.strip() and not line.startswith("#")]
        self.assertGreaterEqual(len(rows), 100)
        for q, alpha_deg, x, y, want in rows:
            got = math.degrees(dcf_flight.EllipsePhase(q, math.radians(alpha_deg)).phase_rad(x, y))
            self.assertLess(abs(math.degrees(dcf_flight.wrap(math.radians(got - want)))), 0.01, (q, alpha_deg, x, y))

    def test_ellipse_phase_on_the_axes_uniform_along_the_perimeter_and_the_circles_for_a_round_one(self):
        ph = dcf_flight.EllipsePhase(0.5, math.radians(30))
        # the ellipse's own +x axis is the ENU east axis turned 30 deg clockwise
        for ang, want in ((-30, 0), (60, 90), (150, 180), (-120, -90)):
            x, y = 50 * math.cos(math.radians(ang)), 50 * math.sin(math.radians(ang))
            self.assertAlmostEqual(abs(dcf_flight.wrap(ph.phase_rad(x, y) - math.radians(want))), 0, delta=1e-6)
        # equal arc lengths on the ellipse (a = 160, b = 80, not rotated) are equal phase steps
        flat = dcf_flight.EllipsePhase(0.5, 0.0)
        pts = [(160 * math.cos(e), 80 * math.sin(e)) for e in (i * 2 * math.pi / 20000 - math.pi for i in range(20001))]
        arc = [0.0]
        for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
            arc.append(arc[-1] + math.hypot(x1 - x0, y1 - y0))
        for frac in (0.1, 0.25, 0.4, 0.7):
            k = min(range(len(arc)), key=lambda i: abs(arc[i] - frac * arc[-1]))
            self.assertAlmostEqual(flat.phase_rad(*pts[k]), 2 * math.pi * frac - math.pi, delta=1e-3)
        # a polar angle would be wrong there: at E = 45 deg it differs by degrees
        x, y = 160 * math.cos(math.pi / 4), 80 * math.sin(math.pi / 4)
        self.assertGreater(abs(flat.phase_rad(x, y) - math.atan2(y, x)), math.radians(5))
        round_one = dcf_flight.EllipsePhase(1.0, 0.0)
        for x, y in ((3, 4), (-10, 1), (0.5, -7)):
            self.assertAlmostEqual(round_one.phase_rad(x, y), math.atan2(y, x), delta=1e-5)
        with self.assertRaises(dcf_flight.FlightError):
            dcf_flight.EllipsePhase(30.0, 0.0)

    def test_the_rates_compared_are_the_judged_modes_when_both_have_it(self):
        nps = {"measured_rate_per_s": 0.011, "predicted_rate_per_s": 0.012, "judged_mode": "slow",
               "slow_mode": {"measured_rate_per_s": 0.0104, "lambda": 0.5858, "predicted_rate_per_s": 0.012}}
        sim = {"measured_rate_per_s": 0.0177, "judged_mode": "slow", "slow_mode": {"measured_rate_per_s": 0.0120}}
        rates, what, predicted = dcf_flight.compared_rates(nps, sim)
        self.assertEqual(rates, (0.0104, 0.0120))
        self.assertIn("slow mode (lambda 0.5858)", what)
        self.assertEqual(predicted, 0.012)
        # without a judged mode on both sides: the norm's rates
        rates, what, _ = dcf_flight.compared_rates(nps, {"measured_rate_per_s": 0.0177})
        self.assertEqual((rates, what), ((0.011, 0.0177), ""))

    def test_wind_from_the_west_blows_east(self):
        speed, from_deg, (east, north) = dcf_flight.wind_vector("4,270")
        self.assertEqual((speed, from_deg), (4.0, 270.0))
        self.assertAlmostEqual(east, 4.0)
        self.assertAlmostEqual(north, 0.0)
        _, _, (east, north) = dcf_flight.wind_vector("5,0")
        self.assertAlmostEqual(north, -5.0)
        for bad in ("4", "4,400", "x,1", "-1,10"):
            with self.assertRaises(dcf_flight.FlightError):
                dcf_flight.wind_vector(bad)

    def test_the_twin_flies_the_shape_and_the_tick_the_aircraft_flew(self):
        af = dcf_flight.airframe_params(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "conf",
                                                     "airframes", "gvf_dcf", "gvf_dcf_apogee.xml"))
        flown = {"aspect": 0.5, "alpha_rad": math.radians(30), "a_m": 161.0, "b_m": 80.5}
        self.assertIn("[ellipse]\nb_m = 80.000\nalpha_deg = 30.0000", dcf_flight.shape_toml(flown, "160,80,30"))
        self.assertEqual(dcf_flight.nominal_size_m(af, "160,80,30"), 160.0)
        self.assertEqual(dcf_flight.nominal_size_m(af, None), af["RADIUS"])
        self.assertEqual(dcf_flight.shape_toml(None, None), "")
        for flown_, nominal in ((flown, None), (None, "160,80,30"), (flown, "160,100,30"), (flown, "160,80,0")):
            with self.assertRaises(dcf_flight.FlightError):
                dcf_flight.shape_toml(flown_, nominal)
        wind = dcf_flight.wind_vector("4,270")
        self.assertEqual(dcf_flight.wind_toml(None, 2, af), "")
        off = dcf_flight.wind_toml(wind, 0, af)
        self.assertIn("[wind]\nspeed_mps = 4.000\nfrom_deg = 270.000", off)
        self.assertNotIn("wind_aware", off)
        # Paparazzi's state carries no wind in NPS: source 1 flies the plain tick
        self.assertNotIn("wind_aware", dcf_flight.wind_toml(wind, 1, af))
        onboard = dcf_flight.wind_toml(wind, 2, af)
        self.assertIn('mode = "onboard"', onboard)
        self.assertIn("ratio_max = %.3f" % af["WIND_RATIO_MAX"], onboard)


if __name__ == "__main__":
    unittest.main()
