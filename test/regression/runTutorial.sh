#!/usr/bin/env bash
# Runs a copy of a tutorial with dictionary entries overridden, as a user would run it:
#     runTutorial.sh TUTORIAL_DIR WORK_DIR [key value]... [-- ALLRUN_ARGS...]
# Keys as in setEntries.sh.
set -euo pipefail
tutorial=$1; work=$2; shift 2
rm -rf "$work"
mkdir -p "$(dirname "$work")"
cp -r "$tutorial" "$work"
"$work/Allclean"
. "$(dirname "$0")/setEntries.sh"
setEntries "$work" "$@"
"$work/Allrun" "${setEntriesRest[@]}"
