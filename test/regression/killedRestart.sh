#!/usr/bin/env bash
# A run killed (SIGKILL) at random moments and resumed each time from its latest written time must
# end in exactly the state of an uninterrupted run: positions, velocities and every written field
# bit for bit.
#     killedRestart.sh TUTORIAL_DIR WORK_DIR COMPARE_STATES END_TIME KILLS [key value]...
# (key value: runTutorial.sh overrides). Each kill comes after a random number of steps of the
# resumed run (1 to 3 write intervals' worth, at the step count of the uninterrupted run); the
# steps are printed, so that a failure can be replayed with MPS_KILL_STEPS="s1 s2 ...".
# MPS_RANKS=N runs both over N MPI ranks (Allrun-parallel; decomposeParDict.numberOfSubdomains N).
set -euo pipefail
tutorial=$1; work=$2; compare=$3; endTime=$4; kills=$5; shift 5
here=$(dirname "$0")
export MPS_PROJECT_DIR=${MPS_PROJECT_DIR:?}
. "$MPS_PROJECT_DIR/etc/bashrc"
ranks=${MPS_RANKS:-1}
parallelEntries=()
if [ "$ranks" -gt 1 ]; then
    . "$here/mpiEnvironment.sh"
    export MPS_ALLRUN=Allrun-parallel OMP_NUM_THREADS=1
    parallelEntries=(decomposeParDict.numberOfSubdomains "$ranks")
fi
solve() {
    if [ "$ranks" -gt 1 ]; then runOnRanks "$ranks"; else mpsOvertoppingFoam -case .; fi
}

"$here/runTutorial.sh" "$tutorial" "$work/uninterrupted" endTime "$endTime" "${parallelEntries[@]}" "$@"
steps=$(grep -c '^Time = ' "$work/uninterrupted/log.mpsOvertoppingFoam")
writes=$(grep -c '^Writing time ' "$work/uninterrupted/log.mpsOvertoppingFoam")
perWrite=$(( steps / (writes > 0 ? writes : 1) + 1 ))

# The killed run: the case as the tutorial makes it, then the solver resumed until it reaches the end
rm -rf "$work/killed"
mkdir -p "$work/killed"
"$here/runTutorial.sh" "$tutorial" "$work/killed" endTime 0 "${parallelEntries[@]}" "$@" > /dev/null
cd "$work/killed"
sed -i "s|^startFrom:.*|startFrom: latestTime|; s|^endTime:.*|endTime: $endTime|" system/controlDict
read -r -a killSteps <<< "${MPS_KILL_STEPS:-}"
if [ "${#killSteps[@]}" -eq 0 ]; then
    for _ in $(seq "$kills"); do killSteps+=( $(( perWrite + RANDOM % (2 * perWrite) )) ); done
fi
echo "killed after ${killSteps[*]} steps of each resumed run (MPS_KILL_STEPS to replay)"
set -m   # each resumed run in a process group of its own, for the kill
part=0
for at in "${killSteps[@]}"; do
    part=$((part + 1))
    log=log.mpsOvertoppingFoam.$part
    solve > "$log" 2>&1 &
    solver=$!
    while kill -0 "$solver" 2>/dev/null && [ "$(grep -c '^Time = ' "$log" || true)" -lt "$at" ]; do sleep 0.05; done
    kill -KILL -- "-$solver" 2>/dev/null || true   # its process group: the ranks under mpirun too
    wait "$solver" 2>/dev/null || true
    echo "run $part: started from $(grep -o 'Starting from time [^ ]*' "$log" | cut -d' ' -f4), killed after writing $(grep -o '^Writing time .*' "$log" | tail -1 | cut -d' ' -f3)"
done
set +m
solve > log.mpsOvertoppingFoam 2>&1
echo "last run: started from $(grep -o 'Starting from time [^ ]*' log.mpsOvertoppingFoam | cut -d' ' -f4)"
grep -q '^End' log.mpsOvertoppingFoam || { echo "the last resumed run did not end" >&2; tail -20 log.mpsOvertoppingFoam >&2; exit 1; }
cd "$work"
file=particles.vtp; [ "$ranks" -gt 1 ] && file=particles.pvtp
"$compare" "uninterrupted/$endTime/$file" "killed/$endTime/$file" 0 -fields
