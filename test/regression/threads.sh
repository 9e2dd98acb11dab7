#!/usr/bin/env bash
# The result does not depend on the number of OpenMP threads: a tutorial run with 1 and with 2
# threads ends in the same state, bit for bit:
#     threads.sh TUTORIAL_DIR WORK_DIR COMPARE_STATES END_TIME [RANKS]
# With RANKS, over that many MPI ranks (-parallel) with 1 and with 2 threads each.
set -euo pipefail
tutorial=$1; work=$2; compare=$3; endTime=$4; ranks=${5:-}
here=$(dirname "$0")
# run WORK THREADS
run()
{
    if [ -z "$ranks" ]; then
        OMP_NUM_THREADS=$2 "$here/runTutorial.sh" "$tutorial" "$1" endTime "$endTime" writeInterval "$endTime"
    else
        . "$here/mpiEnvironment.sh"
        OMP_NUM_THREADS=$2 MPS_ALLRUN=Allrun-parallel "$here/runTutorial.sh" "$tutorial" "$1" endTime "$endTime" \
            writeInterval "$endTime" decomposeParDict.numberOfSubdomains "$ranks"
    fi
}
run "$work/threads1" 1
run "$work/threads2" 2
file=particles.vtp; [ -z "$ranks" ] || file=particles.pvtp
"$compare" "$work/threads1/$endTime/$file" "$work/threads2/$endTime/$file" 0
