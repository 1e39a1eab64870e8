#!/usr/bin/env python3
"""dcf_flight_check: `dcf_flight.py check`, a flight's properties asserted and compared with dcf-sim's
flight of the same formation.

Only the Python standard library is needed. SPDX-License-Identifier: MIT OR Apache-2.0
"""

import json
import math
import os
import sys


def compared_rates(nps, sim):
    """The decay rates compared: of the mode both analyses judge (`judged_mode`, the slowest excited
    mode of the graph's Laplacian, fitted on its own projection of the errors) when both have it,
    else of the error norm. With more than one distinct eigenvalue the norm's fit mixes modes over
    a window that depends on the start (a 4-aircraft path: dcf-sim's norm decayed 1.5 times its slow
    mode's rate while the NPS flight's did not), so the norm's rates do not compare; the judged mode's
    do. Returns ((nps rate, dcf-sim rate), label, predicted rate)."""
    mode = nps.get("judged_mode")
    if mode and mode == sim.get("judged_mode"):
        a, b = nps.get("%s_mode" % mode) or {}, sim.get("%s_mode" % mode) or {}
        if a.get("measured_rate_per_s") is not None and b.get("measured_rate_per_s") is not None:
            return ((a["measured_rate_per_s"], b["measured_rate_per_s"]),
                    " of the %s mode (lambda %.4f)" % (mode, a["lambda"]), a["predicted_rate_per_s"])
    return (nps["measured_rate_per_s"], sim["measured_rate_per_s"]), "", nps["predicted_rate_per_s"]


def load_json(path):
    with open(path) as f:
        return json.load(f)


def max_error_after(csv_path, t_from):
    """Largest |edge error| from t_from to the end, from a timeseries.csv."""
    worst = 0.0
    with open(csv_path) as f:
        head = f.readline().strip().split(",")
        cols = [k for k, h in enumerate(head) if h.startswith("e") and h.endswith("_deg") and h[1].isdigit()]
        for line in f:
            v = line.strip().split(",")
            if float(v[0]) >= t_from:
                worst = max(worst, max(abs(float(v[k])) for k in cols))
    return worst


def smoothed_settle_time(csv_path, band_deg, dwell_s, window_s=5.0):
    """Start of the final stretch, lasting at least dwell_s to the end, in which every edge error
    averaged over a centred window_s window stays within +-band_deg; None if there is none.

    The settle-time comparison with dcf-sim uses this: NPS telemetry reaches the recorder in bursts,
    and an aircraft's position stamped a few hundred ms off its true time puts samples several
    degrees off, which at the 10 degree threshold moves the raw settle time by tens of seconds. A 5 s
    window (an eighth of a lap) removes that sampling jitter and keeps the convergence itself."""
    times, rows = [], []
    with open(csv_path) as f:
        head = f.readline().strip().split(",")
        cols = [k for k, h in enumerate(head) if h.startswith("e") and h.endswith("_deg") and h[1].isdigit()]
        for line in f:
            v = line.strip().split(",")
            times.append(float(v[0]))
            rows.append([float(v[k]) for k in cols])
    if not times:
        return None
    half = window_s / 2.0
    inside = []
    lo = hi = 0
    sums = [0.0] * len(cols)
    for i, t in enumerate(times):
        while hi < len(times) and times[hi] <= t + half:
            sums = [a + b for a, b in zip(sums, rows[hi])]
            hi += 1
        while times[lo] < t - half:
            sums = [a - b for a, b in zip(sums, rows[lo])]
            lo += 1
        n = hi - lo
        inside.append(all(abs(x / n) <= band_deg for x in sums))
    start = None
    for i in range(len(times) - 1, -1, -1):
        if not inside[i]:
            break
        start = times[i]
    if start is None or times[-1] - start < dwell_s:
        return None
    return start


def saturated_share(csv_path, limit_deg, t_from):
    """Share of the samples from t_from on in which some rover's steering (steering_ID_deg) is at
    its bound (within 0.05 deg of limit_deg); None without such samples."""
    if t_from is None:
        return None
    n = hit = 0
    with open(csv_path) as f:
        head = f.readline().strip().split(",")
        cols = [k for k, h in enumerate(head) if h.startswith("steering_") and h.endswith("_deg")]
        if not cols:
            return None
        for line in f:
            v = line.strip().split(",")
            if float(v[0]) >= t_from:
                n += 1
                hit += any(abs(float(v[k])) >= limit_deg - 0.05 for k in cols)
    return hit / n if n else None


def report(lines, failures, where):
    """Prints the check lines; returns the exit status (1 when a check failed, said on stderr)."""
    for line in lines:
        print(line)
    if failures:
        print("dcf_flight: %s: %d check(s) failed" % (where, len(failures)), file=sys.stderr)
        return 1
    return 0


def check(args):
    failures = []
    lines = []

    def verdict(ok, what):
        lines.append("dcf_flight: %-4s %s" % ("ok" if ok else "FAIL", what))
        if not ok:
            failures.append(what)

    nps = load_json(os.path.join(args.nps, "summary.json"))
    flight = load_json(os.path.join(args.nps, "flight.json"))
    band = nps["band_deg"]
    for i, a in flight["aircraft"].items():
        verdict(a["formation_entry_s"] is not None and a["formation_entry_s"] < 10 and a["left_formation_samples"] == 0,
                "aircraft %s entered the formation block %.1f s after the switch and stayed in it"
                % (i, a["formation_entry_s"] if a["formation_entry_s"] is not None else float("nan")))
    # in_band_from_start: within the band from the first sample to the end (after a --kill, the
    # survivors may not have left it): settled, with nothing to settle from
    settled = nps["settle_status"] in ("settled", "in_band_from_start")
    ts = nps["settle_time_s"]
    after = max_error_after(os.path.join(args.nps, "timeseries.csv"), ts) if settled else float("nan")
    verdict(settled and after <= band,
            "inter-vehicle errors settled within +-%g deg at %s s and stayed (max %.2f deg after, final %s)"
            % (band, "%.1f" % ts if ts is not None else "never", after,
               ", ".join("%.2f" % e for e in nps["final_errors_deg"])))
    verdict(bool(nps["confinement_held"]),
            "confinement: max %.1f m (ac %s at %.1f s) inside the %.1f m disc, each from its entry"
            % (nps["max_distance_m"] if nps["max_distance_m"] is not None else float("nan"),
               nps["max_distance_aircraft"], nps["max_distance_time_s"] or float("nan"),
               nps["confinement_radius_m"]))
    rover = flight.get("vehicle") == "rover"
    af = flight["airframe"]
    if rover:
        limit = af["MAX_DELTA"]
        worst = max(a["steering_max_deg"] or 0.0 for a in flight["aircraft"].values())
        n_sp = min(a["setpoint_samples_in_formation"] for a in flight["aircraft"].values())
        verdict(n_sp > 0 and worst <= limit + 0.05,
                "steering within +-%g deg (max %.2f deg over the flight, %d samples per rover in formation at least)"
                % (limit, worst, n_sp))
        share = saturated_share(os.path.join(args.nps, "timeseries.csv"), limit, ts if settled else None)
        verdict(share is not None and share <= args.max_saturated_share,
                "steering at its bound on %s of the samples after settling (allowed %.0f %%)"
                % ("%.1f %%" % (100 * share) if share is not None else "n.a.", 100 * args.max_saturated_share))
    else:
        limit = af["ROLL_MAX_SETPOINT"]
        worst = max(a["roll_setpoint_max_deg"] for a in flight["aircraft"].values())
        verdict(worst <= limit + 0.05, "roll set points within +-%g deg (max %.2f deg over the flight)" % (limit, worst))
    topo = flight.get("topology")
    if rover and topo:
        # each vehicle's commanded radius within r +- pi k N_i (N_i its neighbour count): the
        # bound the confinement disc r + pi k max N_i comes from
        r, k = af["RADIUS"], af["GAIN_K"]
        for row, i in zip(topo, flight["ids"]):
            n_i = sum(1 for x in row if x != 0)
            lo, hi = r - math.pi * k * n_i, r + math.pi * k * n_i
            rc = flight["aircraft"][str(i)]["radius_command_m"]
            verdict(rc is not None and lo - 0.01 <= rc["min"] and rc["max"] <= hi + 0.01,
                    "aircraft %s: commanded radius %s m within [%.2f, %.2f] m (r -+ pi k N, N = %d)"
                    % (i, "%.2f to %.2f" % (rc["min"], rc["max"]) if rc else "n.a.", lo, hi, n_i))
    verdict(not flight["refusals"], "no INFO_MSG refusal (%d INFO_MSG in all)" % len(flight["info_msgs"]))
    pace = [a["pacing"] for a in flight["aircraft"].values()]
    verdict(all(abs(p - 1.0) <= 0.02 for p in pace),
            "NPS kept the time factor: simulated/relay time %s" % ", ".join("%.3f" % p for p in pace))
    if not args.sim:
        lines.append("dcf_flight: --   no dcf-sim flight given (--sim): settle time and decay rate not compared")
        return report(lines, failures, args.nps)
    sim = load_json(os.path.join(args.sim, "summary.json"))
    if nps["settle_status"] == "in_band_from_start" or sim["settle_status"] == "in_band_from_start":
        # nothing converged: no settle time or decay rate to compare; both must have stayed in the band
        both = nps["settle_status"] == sim["settle_status"] == "in_band_from_start"
        verdict(both, "settle time: NPS %s, dcf-sim %s (both must be within +-%g deg from the start when "
                "one is; settle time and decay rate not compared then)"
                % (nps["settle_status"], sim["settle_status"], band))
        return report(lines, failures, args.nps)
    # against dcf-sim's flight of the same formation: settle times of the 5 s averaged errors (see
    # smoothed_settle_time; the raw errors are judged above)
    dwell = nps.get("settle_dwell_s", 60.0)
    tsm = smoothed_settle_time(os.path.join(args.nps, "timeseries.csv"), band, dwell)
    tsm_sim = smoothed_settle_time(os.path.join(args.sim, "timeseries.csv"), band, dwell)
    lo, hi = args.settle_band
    ok = tsm is not None and tsm_sim is not None and tsm_sim > 0 and lo <= tsm / tsm_sim <= hi
    verdict(ok, "settle time of the 5 s averaged errors %s s against dcf-sim's %s s: ratio %s, band [%g, %g]"
            " (raw: %s s against %s s)"
            % ("%.1f" % tsm if tsm is not None else "never", "%.1f" % tsm_sim if tsm_sim is not None else "never",
               "%.2f" % (tsm / tsm_sim) if tsm and tsm_sim else "n.a.", lo, hi,
               "%.1f" % ts if ts is not None else "never",
               "%.1f" % sim["settle_time_s"] if sim["settle_time_s"] is not None else "never"))
    (m, ms), what, predicted = compared_rates(nps, sim)
    lo, hi = args.rate_band
    ok = m is not None and ms is not None and lo <= m / ms <= hi
    verdict(ok, "decay rate%s %s 1/s against dcf-sim's %s 1/s (predicted k v lambda / r^2 = %.4f): ratio %s, band [%g, %g]"
            % (what, "%.4f" % m if m is not None else "none", "%.4f" % ms if ms is not None else "none",
               predicted, "%.2f" % (m / ms) if m and ms else "n.a.", lo, hi))
    return report(lines, failures, args.nps)
