#!/usr/bin/env python3
"""dcf_formation: a formation file as the ground registers it (ids mapped onto the aircraft, the
DCF_REG_TABLE registrations, each aircraft's neighbours), checked first with `dcf-sim check`: what
dcf_relay.py and dcf_register.py share.

Only the Python standard library is needed. SPDX-License-Identifier: MIT OR Apache-2.0
"""

import json
import os
import shutil
import subprocess
import tempfile


class RelayError(Exception):
    pass


# ------------------------------------------------------------------------------------ formation

def load_formation(path, aircraft_ids, mapping=None):
    """The formation JSON of the ground script: ids, topology (incidence matrix, a row per aircraft,
    a column per edge), desired_intervehicle_angles (tenths of a degree, one per edge). Returns
    (ids, topology, angles) with ids as AC_IDs: through `mapping` ({json_id: ac_id}) when given,
    else as they are, and then every id must be one of `aircraft_ids` (never remapped silently)."""
    with open(path) as f:
        data = json.load(f)
    ids = [int(i) for i in data["ids"]]
    topology = [[int(round(float(x))) for x in row] for row in data["topology"]]
    angles = [int(float(a)) for a in data.get("desired_intervehicle_angles", [])]
    if len(topology) != len(ids):
        raise RelayError("%s: %d rows of topology for %d ids" % (path, len(topology), len(ids)))
    edges = len(topology[0]) if topology else 0
    if any(len(r) != edges for r in topology) or len(angles) != edges:
        raise RelayError("%s: every topology row and desired_intervehicle_angles need %d entries"
                         % (path, edges))
    for e in range(edges):
        col = sorted(topology[r][e] for r in range(len(ids)))
        if col.count(0) != len(ids) - 2 or col[0] != -1 or col[-1] != 1:
            raise RelayError("%s: edge %d needs one +1 and one -1" % (path, e + 1))
    for a in angles:
        if not -1800 <= a <= 1800:
            raise RelayError("%s: desired angle %d outside +-1800 tenths of a degree" % (path, a))
    if mapping:
        missing = [i for i in ids if i not in mapping]
        if missing:
            raise RelayError("--map gives no aircraft for formation ids %s" % missing)
        ids = [mapping[i] for i in ids]
    extra = [i for i in ids if i not in aircraft_ids]
    if extra:
        absent = [a for a in aircraft_ids if a not in ids]
        raise RelayError(
            "%s: formation ids %s are not among the aircraft %s (extra in the formation: %s%s); "
            "fix: write the aircraft's AC_IDs in the file's ids, or map them explicitly with --map "
            "(e.g. --map %s)"
            % (path, ids, list(aircraft_ids), extra,
               "; aircraft missing from the formation: %s" % absent if absent else "",
               ",".join("%d=%d" % (a, b) for a, b in zip(ids, absent)) or "1=21,2=22"))
    return ids, topology, angles


# ------------------------------------------------------------------------------------ the check

REPO = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def dcf_sim_command(path=None):
    """The command that runs dcf-sim: `path` when given, else the newest of the repository's built
    target/release/dcf-sim and target/debug/dcf-sim, else `cargo run` of the repository's
    dcf-sim."""
    if path:
        if not os.access(path, os.X_OK):
            raise RelayError("--dcf-sim %s: not an executable" % path)
        return [path]
    targets = [os.environ.get("CARGO_TARGET_DIR") or os.path.join(REPO, "target")]
    built = [os.path.join(t, kind, "dcf-sim") for t in targets for kind in ("release", "debug")]
    built = [b for b in built if os.access(b, os.X_OK)]
    if built:
        return [max(built, key=os.path.getmtime)]
    manifest = os.path.join(REPO, "Cargo.toml")
    if os.path.exists(manifest) and shutil.which("cargo"):
        return ["cargo", "run", "--quiet", "--manifest-path", manifest, "-p", "dcf-sim", "--bin", "dcf-sim", "--"]
    raise RelayError("no dcf-sim to check the formation with: build it (cargo build --release -p dcf-sim "
                     "in %s) or give its path with --dcf-sim" % REPO)


def check_options(args):
    """The `dcf-sim check` options of the parsed `args` (a relay's or dcf_register's)."""
    out = []
    if args.allow_cycles:
        out.append("--allow-cycles")
    for flag, value in (("--altitude-separation-m", args.altitude_separation_m), ("--radius", args.radius),
                        ("--gain", args.gain), ("--min-distance-m", args.min_distance_m)):
        if value is not None:
            out += [flag, str(value)]
    if getattr(args, "vehicle", None) == "rover":
        out += ["--vehicle", "rover"]
    return out


def check_formation(formation_path, ids, aircraft_ids, options, dcf_sim=None):
    """Runs `dcf-sim check` on the formation as it will be registered (its ids replaced by `ids`,
    the AC_IDs, the rest of the file kept) with `--aircraft` the aircraft ids and `options`.
    Returns the check's output; raises RelayError with the refusals when it refuses."""
    with open(formation_path) as f:
        data = json.load(f)
    data["ids"] = list(ids)
    tmp = tempfile.NamedTemporaryFile("w", suffix=".json", prefix="dcf_formation_", delete=False)
    try:
        with tmp:
            json.dump(data, tmp)
        cmd = dcf_sim_command(dcf_sim) + ["check", tmp.name, "--aircraft", ",".join(str(i) for i in aircraft_ids)]
        cmd += options
        try:
            done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
        except OSError as e:
            raise RelayError("cannot run %s: %s (give dcf-sim's path with --dcf-sim)" % (cmd[0], e))
    finally:
        os.unlink(tmp.name)
    shown = " ".join(["dcf-sim check", formation_path] + cmd[cmd.index("--aircraft"):])
    if done.returncode == 0:
        return done.stdout
    if done.returncode == 1 and "REFUSED" in done.stdout:
        reasons = [line for line in done.stdout.splitlines()
                   if line.startswith(("REFUSED", "  fix:", "note:"))]
        raise RelayError("the formation check refused %s (%s):\n%s" % (formation_path, shown, "\n".join(reasons)))
    hint = " (an old dcf-sim? rebuild it: cargo build -p dcf-sim)" if done.returncode == 2 else ""
    raise RelayError("the formation check failed (%s, exit status %d)%s:\n%s"
                     % (shown, done.returncode, hint, (done.stderr or done.stdout).strip()))


def registrations(ids, topology, angles):
    """What dcfInitTables.py sends: a clear for every aircraft, then both ends of every edge.
    Returns [(ac_id, nei_id, desired_sigma)]."""
    out = [(i, 0, 0) for i in ids]
    for e, angle in enumerate(angles):
        ends = [r for r in range(len(ids)) if topology[r][e] != 0]
        a, b = ends
        out.append((ids[a], ids[b], topology[a][e] * angle))
        out.append((ids[b], ids[a], topology[b][e] * angle))
    return out


def neighbours(ids, topology):
    """{ac_id: set of neighbour ids} of the formation graph."""
    out = {i: set() for i in ids}
    for e in range(len(topology[0]) if topology else 0):
        a, b = [r for r in range(len(ids)) if topology[r][e] != 0]
        out[ids[a]].add(ids[b])
        out[ids[b]].add(ids[a])
    return out


def add_check_arguments(p):
    """The options passed to `dcf-sim check` (the relay's and dcf_register's)."""
    g = p.add_argument_group("formation check (dcf-sim check, before any DCF_REG_TABLE)")
    g.add_argument("--dcf-sim", metavar="PATH", help="the dcf-sim binary (default: the repository's "
                   "target/release or target/debug/dcf-sim, the newer, else cargo run)")
    g.add_argument("--allow-cycles", action="store_true", help="register a graph with cycles anyway")
    g.add_argument("--altitude-separation-m", metavar="M,M,..", help="each aircraft's altitude in --aircraft "
                   "order, e.g. 0,2,5 (default: all at one altitude)")
    g.add_argument("--radius", type=float, help="r [m] (default: the file's, else 80, the module's DCF_RADIUS)")
    g.add_argument("--gain", type=float, help="k [m/rad] (default: the file's, else 10, DCF_GAIN_K)")
    g.add_argument("--min-distance-m", type=float, help="closest two settled targets at one altitude may be "
                   "(default: 10, rovers 3)")
