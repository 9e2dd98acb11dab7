#!/usr/bin/env bash
# A tutorial over several MPI ranks (Allrun-parallel) against its serial run, at every time written:
#     parallel.sh TUTORIAL_DIR WORK_DIR SERIAL_RUN_DIR RANKS CHECKED UNTIL COMPARE_RUNS [key value]...
# (CHECKED: the figures compareRuns holds to 0.5 %, front, bottomPressure or both, at the times up
# to UNTIL; every particle once at every time)
# (key value: runTutorial.sh overrides, for both runs alike). More ranks than cores run
# oversubscribed, one OpenMP thread each, yielding the core while they wait.
set -euo pipefail
tutorial=$1; work=$2; serial=$3; ranks=$4; checked=$5; until=$6; compare=$7; shift 7
export MPS_PROJECT_DIR=${MPS_PROJECT_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}
. "$(dirname "$0")/mpiEnvironment.sh"
export OMP_NUM_THREADS=1
MPS_ALLRUN=Allrun-parallel "$(dirname "$0")/runTutorial.sh" "$tutorial" "$work" decomposeParDict.numberOfSubdomains "$ranks" "$@"
grep -q "Parallel run on $ranks ranks" "$work/log.mpsOvertoppingFoam" || { echo "not run on $ranks ranks" >&2; exit 1; }
"$compare" "$serial" "$work" 0.005 "$checked" "$until"
