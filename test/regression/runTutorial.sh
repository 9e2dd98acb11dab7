#!/usr/bin/env bash
# Runs a copy of a tutorial with dictionary entries overridden, as a user would run it:
#     runTutorial.sh TUTORIAL_DIR WORK_DIR [key value]... [-- ALLRUN_ARGS...]
# Keys as in etc/setEntries. MPS_ALLRUN=Allrun-parallel runs the tutorial's Allrun-parallel instead
# (over the ranks of decomposeParDict.numberOfSubdomains).
set -euo pipefail
tutorial=$1; work=$2; shift 2
export MPS_PROJECT_DIR=${MPS_PROJECT_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}
rm -rf "$work"
mkdir -p "$(dirname "$work")"
cp -r "$tutorial" "$work"
"$work/Allclean"
. "$MPS_PROJECT_DIR/etc/setEntries"
setEntries "$work" "$@"
"$work/${MPS_ALLRUN:-Allrun}" "${setEntriesRest[@]}"
