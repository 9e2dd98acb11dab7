#!/usr/bin/env bash
# Runs a copy of a tutorial with dictionary entries overridden, as a user would run it:
#     runTutorial.sh TUTORIAL_DIR WORK_DIR [key value]... [-- ALLRUN_ARGS...]
# A key is a top-level entry of system/controlDict, or DICT.KEY for the (first) entry KEY at any
# depth of the dictionary DICT in system/ or constant/ (mpsSchemes.beta, particleDict.particleSpacing).
set -euo pipefail
tutorial=$1; work=$2; shift 2
rm -rf "$work"
mkdir -p "$(dirname "$work")"
cp -r "$tutorial" "$work"
"$work/Allclean"
while [ $# -ge 2 ] && [ "$1" != "--" ]; do
    case "$1" in
        *.*)
            dict=${1%%.*}; key=${1#*.}
            file="$work/system/$dict"; [ -f "$file" ] || file="$work/constant/$dict"
            [ -f "$file" ] || { echo "runTutorial: no dictionary '$dict' in system/ or constant/" >&2; exit 1; }
            grep -qE "^ *$key:" "$file" || { echo "runTutorial: no '$key' in $dict" >&2; exit 1; }
            sed -i -E "0,/^( *)$key:.*/s//\\1$key: $2/" "$file" ;;
        *)
            grep -q "^$1:" "$work/system/controlDict" || { echo "runTutorial: no '$1' in controlDict" >&2; exit 1; }
            sed -i "s|^$1:.*|$1: $2|" "$work/system/controlDict" ;;
    esac
    shift 2
done
[ "${1:-}" = "--" ] && shift
"$work/Allrun" "$@"
