# shellcheck shell=bash
# What the scripts need, by part, and the one check they share. scripts/setup installs the parts;
# every other script only checks (`require PART...`) and, when something is missing, stops with the
# command that installs it:  scripts/setup --only PART
# Source it; it defines variables and functions and sets no options of its own.
#
# Parts:
#   rust       rustfmt and clippy for the active rustup toolchain (the formatting and lint steps)
#   c-tests    valgrind and the gcc sanitizer runtimes (scripts/c-sanitizers, scripts/host-bench)
#   xml        xmllint (scripts/validate-xml)
#   arm        gcc-arm-none-eabi, newlib and qemu-system-arm (the thumb builds and the firmware tests)
#   rust-web   Debian's rustc-web, its std and library source, unpacked in $RUST_WEB_DIR (default
#              /opt/rust-web) by scripts/setup-arm-toolchain --install: the thumb targets' core
#   fuzz       cargo-fuzz (scripts/fuzz-short)
#   paparazzi  the Debian packages of Paparazzi's generators, NPS and the ChibiOS ap build

require_repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
REQUIRE_PARTS=(rust c-tests xml arm rust-web fuzz paparazzi)

# Debian packages of each part (the parts that are Debian packages only, or partly).
require_debs() { # part
    case "$1" in
        c-tests) echo valgrind ;;
        xml) echo libxml2-utils ;;
        arm) echo gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm ;;
        paparazzi)
            echo ocaml ocaml-findlib ocamlbuild libxml-light-ocaml-dev libocamlnet-ocaml-dev \
                libocamlnet-ssl-ocaml-dev pkg-config libglib2.0-dev libpcre3-dev libgsl-dev libsdl1.2-dev \
                python3-lxml libxml2-utils bzip2 gcc-arm-none-eabi libnewlib-arm-none-eabi \
                libstdc++-arm-none-eabi-newlib ;;
    esac
}

# The Debian packages among $@ that are not installed, one a line (one dpkg-query for all).
require_missing_debs() { # pkg...
    [ $# -gt 0 ] || return 0
    local have
    have=$(dpkg-query -W -f='${Package} ${Status}\n' "$@" 2>/dev/null | awk '$NF == "installed" { print $1 }' || true)
    local p
    for p in "$@"; do grep -qx "$p" <<<"$have" || echo "$p"; done
}

# The gcc sanitizer runtimes: a trivial program links with ASan and UBSan.
require_sanitizers_link() {
    local cc=${CC:-gcc} probe
    probe=$(mktemp)
    if echo 'int main(void) { return 0; }' | "$cc" -x c -fsanitize=address,undefined - -o "$probe" 2>/dev/null; then
        rm -f "$probe"; return 0
    fi
    rm -f "$probe"; return 1
}

# Debian's rustc-web as scripts/setup-arm-toolchain --install leaves it: a stamp, a rustc that
# runs, and the library source where -Zbuild-std looks for it.
require_rust_web_ok() { # dir
    local d="${1%/}" libdir
    [ -f "$d/.setup-arm-toolchain.stamp" ] && [ -x "$d/usr/bin/rustc" ] || return 1
    libdir=$(find "$d/usr/lib" -maxdepth 2 -name 'librustc_driver-*.so' -print -quit 2>/dev/null)
    [ -n "$libdir" ] || return 1
    libdir=$(dirname "$libdir")
    LD_LIBRARY_PATH="$libdir" "$d/usr/bin/rustc" --version >/dev/null 2>&1 || return 1
    compgen -G "$d/usr/src/rustc-*/library/core/Cargo.toml" >/dev/null || return 1
    [ -x "$d/bin/rustc" ] || return 1   # the wrapper that finds libLLVM without LD_LIBRARY_PATH
    local sysroot
    sysroot=$(LD_LIBRARY_PATH="$libdir" "$d/usr/bin/rustc" --print sysroot 2>/dev/null) || return 1
    [ -f "$sysroot/lib/rustlib/src/rust/library/core/Cargo.toml" ]
}

# What of PART is missing, one item a line (nothing when the part is complete).
require_missing() { # part
    local p
    case "$1" in
        rust)
            cargo fmt --version >/dev/null 2>&1 || echo "rustfmt (cargo fmt)"
            cargo clippy --version >/dev/null 2>&1 || echo "clippy (cargo clippy)"
            ;;
        c-tests)
            # shellcheck disable=SC2046  # one word per package
            require_missing_debs $(require_debs c-tests)
            command -v valgrind >/dev/null 2>&1 || echo valgrind
            command -v "${CC:-gcc}" >/dev/null 2>&1 || echo "${CC:-gcc}"
            command -v "${CC:-gcc}" >/dev/null 2>&1 && ! require_sanitizers_link &&
                echo "the sanitizer runtimes of ${CC:-gcc} (libasan, libubsan)"
            ;;
        xml | arm | paparazzi)
            # shellcheck disable=SC2046  # one word per package
            require_missing_debs $(require_debs "$1")
            case "$1" in
                xml) command -v xmllint >/dev/null 2>&1 || echo xmllint ;;
                arm) for p in arm-none-eabi-gcc qemu-system-arm; do command -v "$p" >/dev/null 2>&1 || echo "$p"; done ;;
            esac
            ;;
        rust-web)
            require_rust_web_ok "${RUST_WEB_DIR:-/opt/rust-web}" ||
                echo "Debian's rustc-web unpacked in ${RUST_WEB_DIR:-/opt/rust-web}"
            ;;
        fuzz) cargo fuzz --version >/dev/null 2>&1 || echo "cargo-fuzz" ;;
        *) echo "unknown part '$1' (parts: ${REQUIRE_PARTS[*]})"; return 2 ;;
    esac
    return 0
}

# require PART...: stops the calling script (exit 1) when any part is incomplete, naming what is
# missing and the command that installs it. Never installs anything.
require() { # part...
    require_status "$@" || exit 1
}

# require_status PART...: the same check, returning 1 instead of exiting (for a caller that reports
# the failure itself, such as scripts/lib/paparazzi.sh's step).
require_status() { # part...
    local part missing bad=() tool=${require_tool:-${0##*/}}
    for part in "$@"; do
        missing=$(require_missing "$part" | sort -u | paste -sd, - | sed 's/,/, /g')
        if [ -n "$missing" ]; then
            echo "$tool: missing $missing" >&2
            bad+=("$part")
        fi
    done
    [ "${#bad[@]}" -eq 0 ] && return 0
    echo "$tool: run: scripts/setup --only $(IFS=,; echo "${bad[*]}")   (or scripts/setup for everything)" >&2
    return 1
}
