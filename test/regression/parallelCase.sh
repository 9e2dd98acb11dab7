#!/usr/bin/env bash
# A case over several MPI ranks against its serial run: at every time written, particle by particle
# with every output field (compareStates -fields), and every function-object log row by row
# (compareLogs.py), both to TOLERANCE:
#     parallelCase.sh CASE_DIR WORK_DIR RANKS COMPARE_STATES TOLERANCE [variant NAME] [key value]...
# (variant NAME: the dictionaries of CASE_DIR/variants/NAME over the case's, as a tutorial's Allrun
# does; key value: entries of the case overridden for both runs, etc/setEntries). More ranks than
# cores run oversubscribed, one OpenMP thread each.
set -euo pipefail
case=$1; work=$2; ranks=$3; compareStates=$4; tolerance=$5; shift 5
variant=
if [ "${1:-}" = variant ]; then variant=$2; shift 2; fi
export MPS_PROJECT_DIR=${MPS_PROJECT_DIR:?}
. "$MPS_PROJECT_DIR/etc/bashrc"
. "$MPS_PROJECT_DIR/etc/setEntries"
. "$(dirname "$0")/mpiEnvironment.sh"
export OMP_NUM_THREADS=1
make()
{
    local dir=$1; shift
    rm -rf "$dir"; mkdir -p "$(dirname "$dir")"; cp -r "$case" "$dir"
    [ ! -x "$dir/Allclean" ] || "$dir/Allclean"
    [ -z "$variant" ] || cp -r "$case/variants/$variant/." "$dir/"
    [ -f "$dir/system/decomposeParDict" ] || printf 'numberOfSubdomains: 2\nmethod: rcb\n' > "$dir/system/decomposeParDict"
    setEntries "$dir" "$@"
    (cd "$dir" && mpsParticleGen -case . > log.mpsParticleGen)
}
make "$work/serial" "$@"; make "$work/parallel" "$@"
(cd "$work/serial" && mpsOvertoppingFoam -case . > log.mpsOvertoppingFoam 2>&1) \
    || { tail -20 "$work/serial/log.mpsOvertoppingFoam"; exit 1; }
(cd "$work/parallel" && runOnRanks "$ranks" > log.mpsOvertoppingFoam 2>&1) \
    || { tail -20 "$work/parallel/log.mpsOvertoppingFoam"; exit 1; }
grep -q "Parallel run on $ranks ranks" "$work/parallel/log.mpsOvertoppingFoam" || { echo "not run on $ranks ranks"; exit 1; }
times=0
for dir in "$work"/serial/[0-9]*; do
    t=$(basename "$dir")
    echo "time $t:"
    # (the starting state is mpsParticleGen's file in both)
    other=$work/parallel/$t/particles.pvtp; [ -f "$other" ] || other=$work/parallel/$t/particles.vtp
    "$compareStates" "$dir/particles.vtp" "$other" "$tolerance" -fields
    times=$((times + 1))
done
[ $times -ge 2 ] || { echo "FAIL: $times times written"; exit 1; }
logs=0
while read -r log; do
    /usr/bin/python3 "$(dirname "$0")/compareLogs.py" "$work/serial/$log" "$work/parallel/$log" "$tolerance"
    logs=$((logs + 1))
done < <(cd "$work/serial" && find postProcessing -name '*.dat' | sort)
echo "PASS: $times times and $logs logs of $ranks ranks within $tolerance of the serial run"
