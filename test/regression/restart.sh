#!/usr/bin/env bash
# A run stopped at a written time and restarted with startFrom latestTime must end in the same state
# as an uninterrupted run, to round-off:
#     restart.sh TUTORIAL_DIR WORK_DIR COMPARE_STATES STOP_TIME END_TIME [key value]...
# (key value: runTutorial.sh overrides). A preconditioner kept across steps cannot be restarted, so
# a case that keeps one matches only to the PPE tolerance; the test runs with a new one every step.
set -euo pipefail
tutorial=$1; work=$2; compare=$3; stopTime=$4; endTime=$5; shift 5
here=$(dirname "$0")
. "${MPS_PROJECT_DIR:?}/etc/bashrc"
"$here/runTutorial.sh" "$tutorial" "$work/uninterrupted" endTime "$endTime" "$@"
"$here/runTutorial.sh" "$tutorial" "$work/restarted" endTime "$stopTime" "$@"
cd "$work/restarted"
sed -i "s|^startFrom:.*|startFrom: latestTime|; s|^endTime:.*|endTime: $endTime|" system/controlDict
mv log.mpsOvertoppingFoam log.mpsOvertoppingFoam.0
mpsOvertoppingFoam -case . > log.mpsOvertoppingFoam 2>&1
grep -q "Starting from time $stopTime " log.mpsOvertoppingFoam || { echo "restart did not start from $stopTime" >&2; exit 1; }
cd "$work"
"$compare" "uninterrupted/$endTime/particles.vtp" "restarted/$endTime/particles.vtp" 1e-12
