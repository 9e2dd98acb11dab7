#!/usr/bin/env bash
# A run that goes unstable stops with a diagnosis (which particle, where, at what time), writes the
# last good state, and leaves the times already written intact:
#     blowUp.sh TUTORIAL_DIR WORK_DIR [RANKS]
# The unstable run is the hydrostatic tank with the plain (not minimum-pressure) gradient, which is
# known to let particles cluster and fly apart within a fraction of a second. With RANKS, over that
# many MPI ranks (-parallel): the rank whose sub-domain blows up stops them all, with one
# diagnosis, and the last good state is written by all of them.
set -uo pipefail
tutorial=$1; work=$2; ranks=${3:-}
. "${MPS_PROJECT_DIR:?}/etc/bashrc"
. "$(dirname "$0")/mpiEnvironment.sh"
rm -rf "$work"; mkdir -p "$(dirname "$work")"; cp -r "$tutorial" "$work"; cd "$work" || exit 1
./Allclean
sed -i 's/type: minimumPressure/type: plain/' system/mpsSchemes
sed -i 's/^endTime:.*/endTime: 1.0/' system/controlDict
mpsParticleGen -case . > log.mpsParticleGen 2>&1 || exit 1
file=particles.vtp
if [ -n "$ranks" ]; then
    file=particles.pvtp
    runOnRanks "$ranks" > log.mpsOvertoppingFoam 2>&1
else
    mpsOvertoppingFoam -case . > log.mpsOvertoppingFoam 2>&1
fi
status=$?
grep -A1 "FATAL ERROR" log.mpsOvertoppingFoam
fail() { echo "FAIL: $*"; exit 1; }
[ $status -eq 2 ] || fail "exit status $status, expected 2 (stopped with a diagnosis)"
grep -qE "FATAL ERROR: (on rank [0-9]+: )?particle [0-9]+ \((fluid|wall)\) .* at time [0-9.e-]+ s" log.mpsOvertoppingFoam \
    || fail "no diagnosis naming the particle and the time"
[ "$(grep -c "FATAL" log.mpsOvertoppingFoam)" -eq 1 ] || fail "not one diagnosis: $(grep -c FATAL log.mpsOvertoppingFoam)"
lastGood=$(sed -n 's/.*last good state: time \([0-9.e-]*\).*/\1/p' log.mpsOvertoppingFoam | head -n 1)
[ -n "$lastGood" ] && [ -f "$lastGood/$file" ] || fail "last good state '$lastGood' not written"
grep -q "file=\"$lastGood/$file\"" particles.pvd || fail "last good state not in particles.pvd"
for d in 0.05 0.1; do
    [ -f "$d/$file" ] && [ -f "$d/uniform/time" ] || fail "time $d was lost"
done
[ -f 0/particles.vtp ] || fail "time 0 was lost"
ls -a | grep -q '\.writing' && fail "a half-written time directory was left behind"
echo "ok: stopped with a diagnosis, last good state $lastGood written, earlier times intact"
