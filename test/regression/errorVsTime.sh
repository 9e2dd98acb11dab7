#!/usr/bin/env bash
# mpsErrorVsTime runs a case over resolutions and writes its table and plot:
#     errorVsTime.sh WORK_DIR
# The dam break at N = 8 and 10 (about 5 s): two rows with the particle counts of the runs, a
# wall time and an error in (0, 1) each, the observed order in the header, a PNG.
set -uo pipefail
work=$1
. "${MPS_PROJECT_DIR:?}/etc/bashrc"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
mpsErrorVsTime -case damBreak -resolutions 8,10 -tolerances 1e-8 -output . -work runs > log.mpsErrorVsTime 2>&1 \
    || fail "mpsErrorVsTime failed: $(tail -n 3 log.mpsErrorVsTime)"
cat log.mpsErrorVsTime
dat=errorVsTime_damBreak.dat
[ -f "$dat" ] || fail "no $dat"
[ -s errorVsTime_damBreak.png ] || fail "no plot"
grep -q '^# observed order .*: [-0-9.]*$' "$dat" || fail "no observed order in the header"
rows=$(grep -vc '^#' "$dat")
[ "$rows" -eq 2 ] || fail "$rows rows, expected 2"
for n in 8 10; do
    particles=$(grep -o "^Wrote .*" runs/N${n}_tol1e-8/log.mpsParticleGen | grep -o '[0-9]* particles' | cut -d' ' -f1)
    awk -F'\t' -v n="$n" -v p="$particles" '!/^#/ && $1 == n {
            found = 1
            if ($5 != p || $4 != "1e-8" || !($7 > 0) || !($9 > 0 && $9 < 1)) exit 1 }
        END { exit !found }' "$dat" || fail "row N = $n wrong (expected $particles particles): $(grep "^$n" "$dat")"
done
echo "ok: $rows rows, $(grep '^# observed' "$dat")"
