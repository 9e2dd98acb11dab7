#!/usr/bin/env bash
# One case of the stability suite: run it, then check that it stayed stable or stopped as expected.
#     runCase.sh CASE_DIR WORK_DIR EXPECT [key value]...
# EXPECT is one of
#     stable[:E]      exit 0 at endTime; fluid particles at the end + removed = at the start; the
#                     kinetic plus potential energy above its start at no time by more than E [J/m]
#                     (what other forces release: surface tension) plus 5 % of the energy in play
#                     (initial kinetic energy, the largest drop of potential energy, and E; at least
#                     M g l0, the water lifted by one spacing): no work is done on the water here;
#                     without removals, |V/V0 - 1| at most 3 % (mean of the second half of the run)
#     diagnosis       exit 2 with a FATAL ERROR naming the particle and the time, the last good
#                     state written and listed in particles.pvd, no half-written directory
#     refused:REGEX   exit 1 before the first step, with REGEX in the error and no time written
# Keys as in etc/setEntries. Prints one line of figures for doc/stability.md.
set -uo pipefail
source=$1; work=$2; expect=$3; shift 3
export MPS_PROJECT_DIR=${MPS_PROJECT_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}
. "$MPS_PROJECT_DIR/etc/bashrc"
. "$MPS_PROJECT_DIR/etc/setEntries"
. "$(dirname "$0")/../regression/waterBalance.sh"
fail() { echo "FAIL: $(basename "$work"): $*"; exit 1; }
rm -rf "$work"; mkdir -p "$(dirname "$work")"; cp -r "$source" "$work"; cd "$work" || exit 1
rm -rf 0 [1-9]* postProcessing particles.pvd log.*
setEntries . "$@" || fail "bad override"
mpsParticleGen -case . > log.mpsParticleGen 2>&1 || fail "mpsParticleGen: $(tail -n 3 log.mpsParticleGen)"
start=$(date +%s.%N)
mpsOvertoppingFoam -case . > log.mpsOvertoppingFoam 2>&1
status=$?
wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
steps=$(grep -c '^Time = ' log.mpsOvertoppingFoam)
limits=$(sed -n 's/^deltaT = [^(]*(\([^,)]*\).*/\1/p' log.mpsOvertoppingFoam | sort | uniq -c \
         | awk '{ n = $1; $1 = ""; printf "%s%s %d", sep, substr($0, 2), n; sep = ", " }')
ls -a | grep -q '\.writing' && fail "a half-written time directory was left behind"

extraEnergy=0
case "$expect" in stable:*) extraEnergy=${expect#stable:}; expect=stable ;; esac
case "$expect" in
stable)
    [ $status -eq 0 ] || fail "exit status $status, expected a stable run: $(grep -A1 FATAL log.mpsOvertoppingFoam | head -n 2)"
    grep -q '^End$' log.mpsOvertoppingFoam || fail "did not reach endTime"
    read -r initial final removed < <(waterBalance log.mpsOvertoppingFoam)
    [ -n "$initial" ] && [ -n "$final" ] || fail "no particle counts in the log"
    [ $((final + removed)) -eq "$initial" ] || fail "water not conserved: $final + $removed != $initial"
    energyFile=postProcessing/energy/0/energy.dat
    [ -f "$energyFile" ] || fail "no $energyFile"
    # The floor of the energy in play: the water lifted by one particle spacing, M g l0 (a tank at
    # rest has nothing else, and its noise is measured against the resolution).
    l0=$(sed -n 's/^particleSpacing: *\([0-9.e+-]*\).*/\1/p' system/particleDict)
    rho=$(sed -n 's/^rho: *\([0-9.e+-]*\).*/\1/p' constant/transportProperties)
    g=$(sed -n 's/^value: *\[\(.*\)\].*/\1/p' constant/g | awk -F, '{ s = 0; for (i = 1; i <= NF; ++i) s += $i * $i; print sqrt(s) }')
    floor=$(awk -v n="$initial" -v l0="$l0" -v rho="$rho" -v g="$g" 'BEGIN { printf "%.6g", n * rho * l0 * l0 * g * l0 }')
    read -r scale gain < <(awk -v extra="$extraEnergy" -v floor="$floor" '!/^#/ { if (!n++) { k0 = $2 + extra; p0 = $3 }
                                         if (p0 - $3 > drop) drop = p0 - $3
                                         if (n == 1 || $5 > gain) gain = $5 }
                                 END { s = k0 + drop; if (s < floor) s = floor; printf "%.6g %.6g\n", s, gain }' "$energyFile")
    [ -n "$scale" ] && [ -n "$gain" ] || fail "no energy figures in $energyFile"
    # The volume from n*: the state the PPE corrects, so an impact shows for a step. Judged: the
    # mean over the second half of the run, where at least 20 particles are interior (a sheet or
    # spray has no bulk to measure).
    read -r volume volumeMax < <(awk '!/^#/ && $2 != "nan" { t[++n] = $1; v[n] = $5; m[n] = $4 }
        END { for (i = 1; i <= n; ++i) { a = v[i] < 0 ? -v[i] : v[i]; if (a > mx) mx = a
                                         if (t[i] >= t[n] / 2 && m[i] >= 20) { s += v[i]; ++k } }
              if (k) printf "%.4g %.4g\n", s / k, mx; else printf "n/a %.4g\n", mx }' \
        postProcessing/incompressibility/0/incompressibility.dat)
    line="stable to $(grep '^Time = ' log.mpsOvertoppingFoam | tail -n 1 | cut -d' ' -f3) s, $steps steps, ${wall} s;"
    line="$line energy gained at most $gain of $scale J/m in play; V/V0 - 1 $volume (largest $volumeMax);"
    line="$line fluid $initial -> $final + $removed removed; step limits: $limits"
    # Kinetic plus potential may grow by what the other forces release, and no more.
    awk -v g="$gain" -v s="$scale" -v e="$extraEnergy" 'BEGIN { exit !(g <= e + 0.05 * s) }' || fail "energy grew: $line"
    if [ "$removed" -eq 0 ] && [ "$volume" != n/a ]; then
        awk -v v="$volume" 'BEGIN { exit !(v <= 0.03 && v >= -0.03) }' || fail "water volume not kept: $line"
    fi
    ;;
diagnosis)
    [ $status -eq 2 ] || fail "exit status $status, expected 2 (stopped with a diagnosis)"
    diagnosis=$(grep -A1 'FATAL ERROR' log.mpsOvertoppingFoam | head -n 1)
    grep -qE "FATAL ERROR: particle [0-9]+ \((fluid|wall)\) .* at time [0-9.e-]+ s" <<< "$diagnosis" \
        || fail "no diagnosis naming the particle and the time: $diagnosis"
    lastGood=$(sed -n 's/.*last good state: time \([0-9.e-]*\).*/\1/p' log.mpsOvertoppingFoam | head -n 1)
    [ -n "$lastGood" ] && [ -f "$lastGood/particles.vtp" ] || fail "last good state '$lastGood' not written"
    grep -q "file=\"$lastGood/particles.vtp\"" particles.pvd || fail "last good state not in particles.pvd"
    line="stopped after $steps steps, ${wall} s: ${diagnosis#*FATAL ERROR: }; last good state $lastGood written"
    ;;
refused:*)
    regex=${expect#refused:}
    [ $status -eq 1 ] || fail "exit status $status, expected 1 (refused before the run)"
    [ "$steps" -eq 0 ] || fail "ran $steps steps before refusing"
    message=$(grep -E "$regex" log.mpsOvertoppingFoam | head -n 1)
    [ -n "$message" ] || fail "no /$regex/ in: $(tail -n 3 log.mpsOvertoppingFoam)"
    [ "$(ls -d [0-9]* | wc -l)" -eq 1 ] || fail "a time directory was written"
    line="refused before the run: $message"
    ;;
*) echo "runCase.sh: EXPECT must be stable, diagnosis or refused:REGEX, not '$expect'" >&2; exit 1 ;;
esac
echo "ok: $(basename "$work"): $line"
