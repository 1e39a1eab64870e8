#!/usr/bin/env python3
"""dcf_flight_base: what the parts of dcf_flight share: its error, angle wrapping, the relay's recording and
the formation's connected parts.

Only the Python standard library is needed. SPDX-License-Identifier: MIT OR Apache-2.0
"""

import json
import math


class FlightError(Exception):
    pass


def wrap(a):
    """Into (-pi, pi]."""
    a = math.fmod(a + math.pi, 2 * math.pi)
    if a <= 0:
        a += 2 * math.pi
    return a - math.pi


def read_record(path):
    series = {}
    events = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            o = json.loads(line)
            if "event" in o:
                events.append(o)
            else:
                series.setdefault(o["ac"], {}).setdefault(o["m"], []).append((o["t"], o["f"]))
    return series, events


def components(ids, topology):
    """Connected components of the formation graph (rows `ids`, an edge a column), each a list of
    ids in `ids` order, ordered by their first id's place."""
    parent = {i: i for i in ids}

    def root(i):
        while parent[i] != i:
            i = parent[i]
        return i
    for e in range(len(topology[0]) if topology else 0):
        a, b = [ids[r] for r in range(len(ids)) if topology[r][e] != 0]
        parent[root(a)] = root(b)
    groups = {}
    for i in ids:
        groups.setdefault(root(i), []).append(i)
    return sorted(groups.values(), key=lambda g: ids.index(g[0]))
