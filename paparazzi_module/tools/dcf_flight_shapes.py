#!/usr/bin/env python3
"""dcf_flight_shapes: the shape and the wind of an NPS formation flight, as the library defines them, and
the dcf-sim twin's sections for them.

Only the Python standard library is needed. SPDX-License-Identifier: MIT OR Apache-2.0
"""

import math

from dcf_flight_base import FlightError, wrap


class EllipsePhase:
    """The phase of a formation flown on ellipses, as the library defines it (src/curve/ellipse.rs):
    the share of the perimeter from the member's point on the -x axis of the ellipse's own frame, as
    an angle, theta = 2 pi s(E) / L - pi, with E = atan2(y, q x) the eccentric angle of the ray
    through the offset in the ellipse's axes (the ENU axes turned clockwise by alpha), q = b / a.
    The same for every member of the family (scaled ellipses), so the semi-axis a does not enter.
    The arc length is integrated here finely (Simpson, 4096 steps) where the library tabulates it
    at 64 nodes: the two agree to well under 0.01 deg."""

    STEPS = 4096

    def __init__(self, aspect, alpha_rad):
        if not 0.05 <= aspect <= 20.0:
            raise FlightError("ellipse aspect b / a = %g: the library flies 0.05 to 20" % aspect)
        self.q = aspect
        self.sin_a, self.cos_a = math.sin(alpha_rad), math.cos(alpha_rad)
        n, h = self.STEPS, 2 * math.pi / self.STEPS
        speed = [math.sqrt(math.sin(-math.pi + k * h / 2) ** 2 + (aspect * math.cos(-math.pi + k * h / 2)) ** 2)
                 for k in range(2 * n + 1)]
        self.arc = [0.0]
        for k in range(n):
            self.arc.append(self.arc[-1] + h / 6 * (speed[2 * k] + 4 * speed[2 * k + 1] + speed[2 * k + 2]))
        self.step = h

    def phase_rad(self, x, y):
        lx = self.cos_a * x - self.sin_a * y
        ly = self.sin_a * x + self.cos_a * y
        e = math.atan2(ly, self.q * lx) + math.pi
        k = min(int(e / self.step), self.STEPS - 1)
        f = (e - k * self.step) / self.step
        s = self.arc[k] + f * (self.arc[k + 1] - self.arc[k])
        return wrap(2 * math.pi * s / self.arc[-1] - math.pi)


def circle_phase_rad(x, y):
    return math.atan2(y, x)


def wind_vector(text):
    """SPEED,FROM_DEG (the wind blows from FROM_DEG, 0 north, 90 east) -> (east, north) m/s."""
    try:
        speed, from_deg = (float(v) for v in text.split(","))
    except ValueError:
        raise FlightError("--wind %s: expected SPEED,FROM_DEG, e.g. 5,270" % text)
    if not (0 <= speed < 100 and 0 <= from_deg < 360):
        raise FlightError("--wind %s: expected a speed from 0 to 100 m/s and FROM_DEG from 0 to 360" % text)
    to = math.radians(from_deg) + math.pi
    return speed, from_deg, (speed * math.sin(to), speed * math.cos(to))


def nominal_size_m(af, ellipse_arg):
    """The twin's `circle.radius_m`: the module's DCF_RADIUS for circles, the flight plan's semi-axis
    A for ellipses (`distributed_elliptical` takes its size from the flight plan)."""
    if ellipse_arg:
        try:
            return float(ellipse_arg.split(",")[0])
        except ValueError:
            raise FlightError("--ellipse %s: expected A,B,ALPHA_DEG" % ellipse_arg)
    return af["RADIUS"]


def shape_toml(ellipse, nominal):
    """The twin's `[ellipse]` (empty for circles): the nominal ellipse of --ellipse A,B,ALPHA_DEG (the
    flight plan's; the telemetry's semi-axes are the formation's commands), which must be the family
    the aircraft flew."""
    if ellipse is None:
        if nominal:
            raise FlightError("--ellipse %s given, but the aircraft flew circles (GVF telemetry a = b)" % nominal)
        return ""
    if not nominal:
        raise FlightError("the aircraft flew ellipses (aspect %.3f, alpha %.4f rad): give the flight plan's "
                          "nominal ellipse with --ellipse A,B,ALPHA_DEG" % (ellipse["aspect"], ellipse["alpha_rad"]))
    try:
        a, b, alpha_deg = (float(v) for v in nominal.split(","))
    except ValueError:
        raise FlightError("--ellipse %s: expected A,B,ALPHA_DEG" % nominal)
    if abs(b / a - ellipse["aspect"]) > 1e-3 or abs(math.radians(alpha_deg) - ellipse["alpha_rad"]) > 1e-4:
        raise FlightError("--ellipse %s is not the family flown (aspect %.4f, alpha %.4f rad)"
                          % (nominal, ellipse["aspect"], ellipse["alpha_rad"]))
    return "\n[ellipse]\nb_m = %.3f\nalpha_deg = %.4f\n" % (b, alpha_deg)


def wind_toml(wind, source, af):
    """The twin's `[wind]` and `[wind_aware]`: NPS's wind, and the tick the aircraft flew with it
    (DCF_WIND_SOURCE 0: the plain tick; 1: Paparazzi's state, which carries no wind in NPS with the
    example airframe, so the plain tick too; 2: the on-board estimate)."""
    if wind is None:
        return ""
    mode = {0: "off", 1: "off", 2: "onboard"}[source]
    out = "\n[wind]\nspeed_mps = %.3f\nfrom_deg = %.3f\n" % (wind[0], wind[1])
    if mode != "off":
        out += "\n[wind_aware]\nmode = \"%s\"\nratio_max = %.3f\nestimator_tau_s = %.1f\n" % (
            mode, af["WIND_RATIO_MAX"], af["WIND_TAU"])
    return out
