#!/usr/bin/env bash
# A run over 2 MPI ranks, stopped at a written time, restarted on 1 rank (serial, no mpirun) and on
# 3 ranks: each ends where the uninterrupted serial run does, within the PPE solve's round-off
# (the pieces of the 2 ranks are read whole and split again):
#     parallelRestart.sh TUTORIAL_DIR WORK_DIR COMPARE_STATES STOP_TIME END_TIME TOLERANCE
set -euo pipefail
tutorial=$1; work=$2; compare=$3; stopTime=$4; endTime=$5; tolerance=$6
here=$(dirname "$0")
export MPS_PROJECT_DIR=${MPS_PROJECT_DIR:?}
. "$MPS_PROJECT_DIR/etc/bashrc"
. "$here/mpiEnvironment.sh"
export OMP_NUM_THREADS=1
"$here/runTutorial.sh" "$tutorial" "$work/serial" endTime "$endTime" writeInterval "$stopTime" mpsSolution.maxSteps 0
MPS_ALLRUN=Allrun-parallel "$here/runTutorial.sh" "$tutorial" "$work/two" endTime "$stopTime" writeInterval "$stopTime" \
    mpsSolution.maxSteps 0 decomposeParDict.numberOfSubdomains 2
[ -f "$work/two/$stopTime/particles.pvtp" ] || { echo "the 2-rank run wrote no pieces at $stopTime" >&2; exit 1; }
for ranks in 1 3; do
    run="$work/restartOn$ranks"
    rm -rf "$run"; cp -r "$work/two" "$run"; cd "$run"
    sed -i "s|^startFrom:.*|startFrom: latestTime|; s|^endTime:.*|endTime: $endTime|" system/controlDict
    mv log.mpsOvertoppingFoam log.mpsOvertoppingFoam.0
    if [ "$ranks" = 1 ]; then
        mpsOvertoppingFoam -case . > log.mpsOvertoppingFoam 2>&1
    else
        runOnRanks "$ranks" > log.mpsOvertoppingFoam 2>&1
    fi
    grep -q "Starting from time $stopTime " log.mpsOvertoppingFoam || { echo "restart on $ranks did not start from $stopTime" >&2; exit 1; }
    file=particles.pvtp; [ "$ranks" = 1 ] && file=particles.vtp
    echo "restarted on $ranks rank(s):"
    "$compare" "$work/serial/$endTime/particles.vtp" "$run/$endTime/$file" "$tolerance"
done
