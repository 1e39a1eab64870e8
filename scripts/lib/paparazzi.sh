# shellcheck shell=bash
# Shared by scripts/paparazzi-check and the flight scripts: find a Paparazzi tree, check that what its
# generators and NPS need is installed, make a scratch copy and build its generators there. Source it; it
# defines functions and sets no options of its own.
#
# Environment:
#   PAPARAZZI_HOME     a Paparazzi tree of your own (read only: work happens in a copy). Without it,
#                      the fixture beside the clone (../shared/paparazzi-src/paparazzi) is used when
#                      it is there.
#   PAPARAZZI_FIXTURE  the folder holding ivy-c/, ivy-ocaml/, patches/, pprzlink-master/ and
#                      overlay-gvf2025/ (default ../shared/paparazzi-src when it exists). Ivy is built
#                      from there only when it is not installed already (pkg-config ivy-glib,
#                      ocamlfind ivy).
#   CI                 CI=true: a missing tree (or overlay, or message set) is a failure, not a skip.

pprz_repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
# shellcheck source=scripts/lib/require.sh
. "$pprz_repo/scripts/lib/require.sh"

pprz_log() { echo "$pprz_tool: $*" >&2; }

# step NAME CMD...: runs CMD (in this shell, so that what it exports stays) with its output in
# $logs/NAME.log, prints one line, stops the script on failure with the end of the log.
step() {
    local name=$1; shift
    local t0 rc
    t0=$(date +%s.%N)
    if "$@" >"$logs/$name.log" 2>&1; then rc=0; else rc=$?; fi
    printf '%s: %-4s %-44s %6.1f s\n' "$pprz_tool" "$([ "$rc" -eq 0 ] && echo ok || echo FAIL)" "$name" \
        "$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')"
    if [ "$rc" -ne 0 ]; then
        tail -n 40 "$logs/$name.log" | sed 's/^/    /' >&2
        echo "$pprz_tool: FAILED at $name (log: $logs/$name.log)" >&2
        exit "$rc"
    fi
}

# pprz_stop_on_exit: every process a flight script adds to the array pids (simsitl, relay) is stopped
# when the script exits, whatever the reason; INT and TERM exit with 130.
pprz_stop_on_exit() {
    pids=()
    trap pprz_stop_pids EXIT
    trap 'exit 130' INT TERM
}
pprz_stop_pids() {
    local p
    for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
    for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
}

# pmake ARGS...: Paparazzi's make in the scratch tree $tree.
pmake() { (cd "$tree" && PAPARAZZI_SRC="$tree" PAPARAZZI_HOME="$tree" make "$@"); }
pprz_die() { pprz_log "error: $*"; exit 1; }

# CI=true (or 1, yes): the Paparazzi steps must run, so what they need missing is a failure.
pprz_ci() { case "${CI:-}" in true | TRUE | True | 1 | yes) return 0 ;; *) return 1 ;; esac; }

# pprz_missing WHAT: something a step needs is not there. Under CI: prints FAILED and exits 1;
# otherwise prints SKIPPED and returns (the caller exits 0 or goes on without that part).
pprz_missing() {
    if pprz_ci; then
        echo "$pprz_tool: FAILED: $* (CI=true: this must not be skipped; set PAPARAZZI_HOME or PAPARAZZI_FIXTURE)" >&2
        exit 1
    fi
    echo "$pprz_tool: SKIPPED: $*"
}

# Sets PPRZ_SRC_TREE (the tree to copy), PPRZ_FIXTURE (may be empty), PPRZ_LAYOUT (its GVF layout,
# see pprz_layout) and PPRZ_OVERLAY (the fixture's overlay-gvf2025 folder, or empty). Returns 1 when
# there is no tree at all (the caller says SKIPPED, or FAILED under CI: pprz_missing).
pprz_find_tree() {
    local shared="$pprz_repo/../shared/paparazzi-src"
    PPRZ_FIXTURE="${PAPARAZZI_FIXTURE:-}"
    if [ -z "$PPRZ_FIXTURE" ] && [ -d "$shared" ]; then PPRZ_FIXTURE=$(cd "$shared" && pwd); fi
    PPRZ_OVERLAY=""
    if [ -n "$PPRZ_FIXTURE" ] && [ -f "$PPRZ_FIXTURE/overlay-gvf2025/apply.sh" ]; then
        PPRZ_OVERLAY=$(cd "$PPRZ_FIXTURE/overlay-gvf2025" && pwd)
    fi
    if [ -n "${PAPARAZZI_HOME:-}" ]; then
        [ -d "$PAPARAZZI_HOME" ] || pprz_die "PAPARAZZI_HOME=$PAPARAZZI_HOME is not a folder"
        PPRZ_SRC_TREE=$(cd "$PAPARAZZI_HOME" && pwd)
    elif [ -n "$PPRZ_FIXTURE" ] && [ -d "$PPRZ_FIXTURE/paparazzi" ]; then
        PPRZ_SRC_TREE="$PPRZ_FIXTURE/paparazzi"
    else
        return 1
    fi
    [ -f "$PPRZ_SRC_TREE/Makefile.ac" ] && [ -d "$PPRZ_SRC_TREE/sw/airborne" ] ||
        pprz_die "$PPRZ_SRC_TREE is not a Paparazzi tree (no Makefile.ac or sw/airborne)"
    PPRZ_LAYOUT=$(pprz_layout "$PPRZ_SRC_TREE")
}

# The GVF layout of a tree: gvf2025 after upstream's 2025 GVF refactor (conf/modules/gvf_classic.xml:
# gvf_classic and gvf_common, guidance/trajectories, nav_gvf_*), 2024 before it (gvf_module).
pprz_layout() { # tree
    if [ -f "$1/conf/modules/gvf_classic.xml" ]; then echo gvf2025; else echo 2024; fi
}
pprz_layout_name() { # 2024|gvf2025
    case "$1" in
        gvf2025) echo "post-2025 GVF (conf/modules/gvf_classic.xml: gvf_classic, gvf_common, nav_gvf_*)" ;;
        *) echo "2024 GVF (conf/modules/gvf_module.xml)" ;;
    esac
}

# One line per path under each folder (path, type, size, mtime, mode, link target), sorted: two
# listings that differ show that something was written under the folders.
pprz_tree_listing() { # dir...
    local d
    for d in "$@"; do find "$d" -printf '%p\t%y\t%s\t%T@\t%m\t%l\n'; done | LC_ALL=C sort
}

# The Debian packages of Paparazzi's generators, NPS and the ChibiOS ap build are there (a check:
# scripts/setup --only paparazzi installs them).
pprz_require_packages() {
    require_status paparazzi
}

# Ivy (C library and OCaml bindings): installed already, or built from the fixture into $1.
pprz_ivy() { # prefix
    local prefix=$1
    export PATH="$prefix/bin:$PATH"
    export PKG_CONFIG_PATH="$prefix/lib/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}"
    export LIBRARY_PATH="$prefix/lib${LIBRARY_PATH:+:$LIBRARY_PATH}"
    export LD_LIBRARY_PATH="$prefix/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
    export OCAMLPATH="$prefix/lib/ocaml${OCAMLPATH:+:$OCAMLPATH}"
    export CAML_LD_LIBRARY_PATH="$prefix/lib/ocaml/ivy:$prefix/lib/ocaml/glibivy${CAML_LD_LIBRARY_PATH:+:$CAML_LD_LIBRARY_PATH}"
    if pkg-config --exists ivy-glib 2>/dev/null && ocamlfind query ivy glibivy >/dev/null 2>&1; then
        return 0
    fi
    [ -n "$PPRZ_FIXTURE" ] && [ -d "$PPRZ_FIXTURE/ivy-c" ] && [ -d "$PPRZ_FIXTURE/ivy-ocaml" ] ||
        pprz_die "Ivy is not installed (pkg-config ivy-glib, ocamlfind ivy) and no ivy-c/ivy-ocaml sources were found; set PAPARAZZI_FIXTURE"
    local b="$prefix.build"
    rm -rf "$b" "$prefix"; mkdir -p "$b" "$prefix/lib/ocaml" "$prefix/bin"
    cp -a "$PPRZ_FIXTURE/ivy-c" "$PPRZ_FIXTURE/ivy-ocaml" "$b/"
    (
        cd "$b/ivy-c/src"
        make PREFIX="$prefix" libivy.a libglibivy.a libivy.so.3.15 libglibivy.so.3.15 pkgconf
        make -C ../tools ivyprobe
        make PREFIX="$prefix" includes installpkgconf
        cp -a libivy.a libglibivy.a libivy.so.3.15 libglibivy.so.3.15 "$prefix/lib/"
        cp ../tools/ivyprobe "$prefix/bin/"
        cd "$prefix/lib"
        for l in ivy glibivy; do ln -sf "lib$l.so.3.15" "lib$l.so.3"; ln -sf "lib$l.so.3.15" "lib$l.so"; done
    )
    (
        cd "$b/ivy-ocaml"
        # ivy-ocaml 1.3.1 predates OCaml's safe strings; the fixture carries the fix
        patch -p1 <"$PPRZ_FIXTURE/patches/ivy-ocaml-1.3.1-safe-string.patch"
        make ivy glibivy
        mkdir -p _i/ivy _i/glibivy
        cp ivy.mli ivyLoop.mli ivy.cmi ivyLoop.cmi ivy.cmx ivyLoop.cmx ivy-ocaml.cma ivy-ocaml.cmxa \
            libivy-ocaml.a ivy-ocaml.a dllivy-ocaml.so _i/ivy/
        cp META.ivy _i/ivy/META
        cp ivy.mli glibIvy.mli ivy.cmi glibIvy.cmi ivy.cmx glibIvy.cmx glibivy-ocaml.cma \
            glibivy-ocaml.cmxa libglibivy-ocaml.a glibivy-ocaml.a dllglibivy-ocaml.so _i/glibivy/
        cp META.glibivy _i/glibivy/META
        # ocamlfind refuses to install while a META.<pkg> sits in the current folder
        (cd _i/ivy && ocamlfind install -destdir "$prefix/lib/ocaml" -ldconf ignore ivy ./*)
        (cd _i/glibivy && ocamlfind install -destdir "$prefix/lib/ocaml" -ldconf ignore glibivy ./*)
    )
    rm -rf "$b"
}

# A copy that went through a tool that does not keep symbolic links (the fixture as laid on CI
# machines) has each link as a small file holding the link's target; Paparazzi's build needs them
# as links again (pprzlink's OCaml `common`, NPS's arch/sim/mcu_periph sources). Turns every file
# whose whole content is a relative path to an existing file or folder beside it back into a link.
pprz_restore_symlinks() { # dir
    local f c
    while IFS= read -r -d '' f; do
        c=$(<"$f")   # no cat per file: a user's tree has thousands of small files
        if [[ "$c" =~ ^[A-Za-z0-9_.][A-Za-z0-9_./-]*$ ]] && [ -e "$(dirname "$f")/$c" ]; then
            rm -f "$f" && ln -s "$c" "$f"
        fi
    done < <(find "$1" -type f -size -200c -print0)
}

# A scratch copy of the tree at $1 (without its var/ and .git), with Paparazzi's OCaml libraries,
# generators and static headers built. $2: optional messages.xml to install as conf/messages.xml;
# $3: optional overlay folder (overlay-gvf2025) whose apply.sh is run on the copy first.
pprz_scratch_tree() { # dest [messages.xml] [overlay]
    local dest=$1 messages=${2:-} overlay=${3:-}
    rm -rf "$dest"; mkdir -p "$dest"
    tar -C "$PPRZ_SRC_TREE" --exclude=./var --exclude=./.git -cf - . | tar -C "$dest" -xf -
    chmod -R u+w "$dest"
    pprz_restore_symlinks "$dest"
    if [ -n "$overlay" ]; then bash "$overlay/apply.sh" "$dest"; fi
    if [ -n "$messages" ]; then cp "$messages" "$dest/conf/messages.xml"; fi
    (
        cd "$dest"
        export PAPARAZZI_SRC="$dest" PAPARAZZI_HOME="$dest"
        unset PREFIX   # conf/Makefile.arm-embedded-toolchain reads PREFIX as the cross-compiler prefix
        make -s libpprz && make -s generators && make -s static_h
    )
}

# Installs the module into the scratch tree $2 the way paparazzi_module/README.md says, with the
# example airframes, flight plans, telemetry and conf.xml; the crate is linked at sw/ext/gvf_dcf.
# in-tree: XML in conf/modules, sources in sw/airborne/modules/gvf_dcf. out-of-tree: nothing of the
# module in the tree (the caller exports PAPARAZZI_MODULES_PATH=<repo>/paparazzi_module).
pprz_install_module() { # in-tree|out-of-tree tree
    local tree=$2 conf="$2/conf" m="$pprz_repo/paparazzi_module"
    mkdir -p "$conf/airframes/gvf_dcf" "$conf/flight_plans/gvf_dcf" "$conf/telemetry/gvf_dcf"
    cp "$m"/conf/airframes/gvf_dcf/*.xml "$conf/airframes/gvf_dcf/"
    cp "$m"/conf/flight_plans/gvf_dcf/*.xml "$conf/flight_plans/gvf_dcf/"
    cp "$m"/conf/telemetry/gvf_dcf/*.xml "$conf/telemetry/gvf_dcf/"
    cp "$m/conf/conf_gvf_dcf.xml" "$conf/conf.xml"
    # the crate where the module looks for it by default
    mkdir -p "$tree/sw/ext"
    ln -sfn "$pprz_repo" "$tree/sw/ext/gvf_dcf"
    if [ "$1" = in-tree ]; then
        cp "$m/modules/gvf_dcf/gvf_dcf.xml" "$conf/modules/"
        mkdir -p "$tree/sw/airborne/modules/gvf_dcf"
        cp "$m"/modules/gvf_dcf/*.[ch] "$tree/sw/airborne/modules/gvf_dcf/"
    else
        # nothing of the module inside the tree: Paparazzi finds the XML and the sources in
        # $PAPARAZZI_MODULES_PATH/modules/gvf_dcf/; settings_modules names the XML by that path
        sed -i "s|modules/gvf_dcf.xml|$m/modules/gvf_dcf/gvf_dcf.xml|g" "$conf/conf.xml"
    fi
    echo "installed $1"
}

# pprz_free_ports N: N distinct ports, free for UDP and TCP on every address right now (a bind without
# SO_REUSEADDR fails on a port that a simsitl, a relay or an Ivy agent holds, even with their
# SO_REUSEADDR/SO_REUSEPORT), one a line, from a random start in 20000-29999 (below Linux's ephemeral
# range, away from the fixed 42xx/43xx ports of the other scripts). pprz_ports_free PORT...: 0 when
# every one is still free.
pprz_free_ports() { # n
    python3 - "$1" <<'PY'
import random, socket, sys
n = int(sys.argv[1])
def free(p):
    for kind in (socket.SOCK_DGRAM, socket.SOCK_STREAM):
        s = socket.socket(socket.AF_INET, kind)
        try:
            s.bind(("0.0.0.0", p))
        except OSError:
            return False
        finally:
            s.close()
    return True
start = random.SystemRandom().randrange(20000, 30000)
got = []
for k in range(10000):
    p = 20000 + (start - 20000 + k) % 10000
    if free(p):
        got.append(p)
        if len(got) == n:
            break
if len(got) < n:
    sys.exit("no %d free ports in 20000-29999" % n)
print("\n".join(map(str, got)))
PY
}
pprz_ports_free() { # port...
    python3 - "$@" <<'PY'
import socket, sys
busy = []
for p in map(int, sys.argv[1:]):
    for kind in (socket.SOCK_DGRAM, socket.SOCK_STREAM):
        s = socket.socket(socket.AF_INET, kind)
        try:
            s.bind(("0.0.0.0", p))
        except OSError:
            busy.append(p)
            break
        finally:
            s.close()
if busy:
    sys.exit("ports taken since they were chosen: %s" % ", ".join(map(str, busy)))
PY
}
