# The command-line conventions every script in scripts/ shares, sourced first thing after
# `set -euo pipefail`:
#   usage_help "$@"      with -h or --help as the first argument: prints the calling script's
#                        header (its comment lines after the shebang, up to the first line that is
#                        not a comment) and exits 0, before the script does anything
#   usage_refuse MSG     prints "SCRIPT: MSG (see SCRIPT --help)" on stderr and exits 2: for an
#                        argument the script cannot honour
#   usage_no_options "$@"  refuses any argument that starts with "-" (for scripts whose only
#                        arguments are names or paths)
#   usage_no_args "$@"   refuses any argument at all

usage_help() {
    case "${1:-}" in
        -h | --help)
            awk 'NR == 1 { next } !/^#/ { exit } { sub(/^# ?/, ""); print }' "$0"
            exit 0
            ;;
    esac
}

usage_refuse() {
    local name
    name=$(basename "$0")
    echo "$name: $1 (see $name --help)" >&2
    exit 2
}

usage_no_options() {
    local a
    for a in "$@"; do
        case "$a" in -*) usage_refuse "unknown option $a" ;; esac
    done
}

usage_no_args() {
    [ $# -eq 0 ] || usage_refuse "takes no arguments, got: $*"
}
