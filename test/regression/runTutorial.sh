#!/usr/bin/env bash
# Runs a copy of a tutorial with dictionary entries overridden, as a user would run it:
#     runTutorial.sh TUTORIAL_DIR WORK_DIR [key value]... [-- ALLRUN_ARGS...]
# Keys as in etc/setEntries.
set -euo pipefail
tutorial=$1; work=$2; shift 2
export MPS_PROJECT_DIR=${MPS_PROJECT_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}
rm -rf "$work"
mkdir -p "$(dirname "$work")"
cp -r "$tutorial" "$work"
"$work/Allclean"
. "$MPS_PROJECT_DIR/etc/setEntries"
setEntries "$work" "$@"
"$work/Allrun" "${setEntriesRest[@]}"
