#!/usr/bin/env bash
# A run stopped at a written time and restarted with startFrom latestTime must end in exactly the
# state of an uninterrupted run, every written field bit for bit:
#     restart.sh TUTORIAL_DIR WORK_DIR COMPARE_STATES STOP_TIME END_TIME [key value]...
# (key value: runTutorial.sh overrides). STOP_TIME must be a time the uninterrupted run writes too:
# a run ended at a time another run did not write matches it to the solver's tolerance only.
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
"$compare" "uninterrupted/$endTime/particles.vtp" "restarted/$endTime/particles.vtp" 0 -fields
