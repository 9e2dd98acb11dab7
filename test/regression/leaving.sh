#!/usr/bin/env bash
# Water leaving an open domain is removed and counted, not silently dropped, with `domain: {leaving:
# remove}` in system/mpsSchemes:
#     leaving.sh TUTORIAL_DIR WORK_DIR [RANKS]
# The dam break with the tank's right wall taken away and the floor cut short at x = 0.4 m: the
# surge runs off the end of the floor and falls out of the bottom of the domain. With RANKS, over
# that many MPI ranks (-parallel): the water of every rank counted.
set -uo pipefail
tutorial=$1; work=$2; ranks=${3:-}
. "${MPS_PROJECT_DIR:?}/etc/bashrc"
. "$(dirname "$0")/mpiEnvironment.sh"
. "$(dirname "$0")/waterBalance.sh"
rm -rf "$work"; mkdir -p "$(dirname "$work")"; cp -r "$tutorial" "$work"; cd "$work" || exit 1
./Allclean
sed -i 's/points: \[\[0, 0.45\], \[0, 0\], \[0.584, 0\], \[0.584, 0.45\]\]/points: [[0, 0.45], [0, 0], [0.4, 0]]/' system/particleDict
echo "domain: {min: [-0.1, -0.1], max: [0.8, 0.6]}" >> system/particleDict
printf 'domain:\n  leaving: remove\n' >> system/mpsSchemes
sed -i 's/^endTime:.*/endTime: 0.45/' system/controlDict
fail() { echo "FAIL: $*"; exit 1; }
grep -q '\[0.4, 0\]\]' system/particleDict || fail "could not open the tank"
mpsParticleGen -case . > log.mpsParticleGen 2>&1 || fail "mpsParticleGen failed"
if [ -n "$ranks" ]; then
    runOnRanks "$ranks" > log.mpsOvertoppingFoam 2>&1 \
        || fail "the run stopped (exit $?): $(grep -A1 FATAL log.mpsOvertoppingFoam)"
else
    mpsOvertoppingFoam -case . > log.mpsOvertoppingFoam 2>&1 || fail "the run stopped (exit $?): $(grep -A1 FATAL log.mpsOvertoppingFoam)"
fi
read -r initial final removed < <(waterBalance log.mpsOvertoppingFoam)
echo "fluid particles: $initial at the start, $final at the end, $removed removed"
[ -n "$initial" ] && [ -n "$final" ] || fail "no particle counts in the log"
[ "$removed" -gt 0 ] || fail "no particle left the domain: the test case does not test anything"
[ $((final + removed)) -eq "$initial" ] || fail "water not conserved: $final + $removed != $initial"
lines=$(grep -c "fluid particle(s) that left the domain" log.mpsOvertoppingFoam)
[ "$lines" -gt 0 ] || fail "removals not reported step by step"
echo "ok: $removed particles left the domain, each reported ($lines log lines), none lost"
