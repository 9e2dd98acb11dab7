#!/usr/bin/env bash
# The vertical-breakwater tutorial after a run: water went over the wall, none was lost, the
# figures were drawn.
#     overtopping.sh TUTORIAL_RUN_DIR VARIANT...
set -uo pipefail
run=$1; shift
. "$(dirname "$0")/waterBalance.sh"
fail() { echo "FAIL: $*"; exit 1; }
for variant in "$@"; do
    case=$run/cases/$variant
    log=$case/log.mpsOvertoppingFoam
    [ -f "$log" ] || fail "$variant: no log"
    last=$(grep -v '^#' "$case/postProcessing/overtopping/0/overtopping.dat" | tail -n 1)
    volume=$(echo "$last" | awk '{print $3}'); count=$(echo "$last" | awk '{print $4}')
    read -r initial final removed < <(waterBalance "$log")
    echo "$variant: overtopping $volume m^2 ($count particles); fluid $initial at the start, $final at the end, $removed removed"
    awk -v v="$volume" 'BEGIN { exit !(v > 0) }' || fail "$variant: no overtopping"
    [ -n "$final" ] && [ $((final + removed)) -eq "$initial" ] || fail "$variant: water not conserved"
done
[ -s "$run/figures/waterLevelAndOvertopping.png" ] || fail "no figure waterLevelAndOvertopping.png"
cat "$run/figures/summary.dat"
echo "ok"
