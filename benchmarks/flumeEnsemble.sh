#!/usr/bin/env bash
# How well one run of tutorials/waveFlume knows the wave height: the flume run as an ensemble, each
# member with another PPE tolerance (1e-8, 0.8e-8, 1.25e-8, ...: the same physics to the solver's
# accuracy, another realisation), and at each gauge over [T0, T1] s (default [7, 12], what the
# validation tests assert: the ramp's front has passed by 7 s) against the target H = 0.04 m and
# T = 1 s (build/test/waveHeight), per member and as mean +- standard deviation: the first harmonic
# H1 of the one gauge and its period, and at 2.42 and 3.03 m the incident wave over the gauges
# within half a wavelength and the period that fits them best. Two members run at a time, one core
# each (OMP_NUM_THREADS=1 unless set; doc/waves.md).
#     benchmarks/flumeEnsemble.sh [WORK_DIR=run/flumeEnsemble] [MEMBERS=3] [FIRST_MEMBER=0] [SED] [T0=7] [T1=12]
# SED, if given, edits each member's system/mpsSchemes: another scheme on the same flume, e.g.
# '/^velocityFilter:/,/^  viscosity:/d' (no velocity filter), with
# 's/^  divergence: corrected .*/  divergence: standard/' too (the standard divergence as well).
# A member takes about 20 minutes on one core. FIRST_MEMBER skips the members before it (their
# cases are kept in WORK_DIR and read again, whatever SED they were run with). Formerly the
# tutorial ran to 8 s with four gauges, and this script read [5, 8] s.
set -euo pipefail
project=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-run/flumeEnsemble}
members=${2:-3}
first=${3:-0}
schemeEdit=${4:-}
t0=${5:-7}; t1=${6:-12}
. "$project/etc/bashrc"
. "$project/etc/setEntries"   # expandScheme: the scheme written out, for the variants' seds
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
tolerances=(1e-8 0.8e-8 1.25e-8 0.64e-8 1.5625e-8)
[ "$members" -le ${#tolerances[@]} ] || { echo "flumeEnsemble: at most ${#tolerances[@]} members" >&2; exit 1; }
checker=$project/build/test/waveHeight
[ -x "$checker" ] || { echo "flumeEnsemble: $checker not built (./Allwmake)" >&2; exit 1; }

member()  # INDEX: a fresh copy of the tutorial with the member's tolerance, run
{
    local dir="$work/member$1"
    rm -rf "$dir"; mkdir -p "$work"
    cp -r "$project/tutorials/waveFlume" "$dir"
    expandScheme "$dir" || exit 1
    (cd "$dir" && ./Allclean > /dev/null)   # not the results of a run in the tutorial itself
    sed -i "s/^    tolerance: .*/    tolerance: ${tolerances[$1]}/" "$dir/system/mpsSolution"
    [ -z "$schemeEdit" ] || sed -i "$schemeEdit" "$dir/system/mpsSchemes"
    (cd "$dir" && ./Allrun > /dev/null 2>&1) || echo "flumeEnsemble: member $1 failed ($dir/log.*)"
}

for ((k = first; k < members; k += 2)); do
    member "$k" &
    if [ $((k + 1)) -lt "$members" ]; then member $((k + 1)); fi
    wait
done

echo "| member | gauge [m] | H1 vs 0.04 m | fitted period vs 1 s | incident H vs 0.04 m | R | period of the row vs 1 s |"
echo "|---:|---:|---:|---:|---:|---:|---:|"
for ((k = 0; k < members; ++k)); do
    for x in 1.0 2.42 3.03; do
        # The checker exits 1 when a figure is off by more than the tests allow: read it all the same
        measure=$([ "$x" = 1.0 ] && echo firstHarmonic || echo incidentWave)
        { "$checker" "$work/member$k" "$x" "$t0" "$t1" 0.04 1.0 0.05 0.02 $measure 2>&1 || true; } |
            /usr/bin/python3 -c "
import re, sys
text = sys.stdin.read()
h1 = re.search(r'H1 \S+ m \((\S+) %\) at the period that fits best, \S+ s \((\S+) %\)', text)
row = re.search(r'H_I \S+ m \((\S+) %\), H_R \S+ m \(R (\S+)\) at the period that fits them best, \S+ s \((\S+) %\)', text)
# nan where the checker gave no figure (a failed member; no row of gauges at 1 m)
figures = lambda m, n: [float(v) for v in m.groups()] if m else [float('nan')] * n
print('| $k | $x | %+.1f %% | %+.2f %% | %+.1f %% | %.3f | %+.2f %% |' % tuple(figures(h1, 2) + figures(row, 3)))"
    done
done | tee "$work/heights.md"
/usr/bin/python3 - "$work/heights.md" <<'PY'
import sys, numpy as np
rows = [l.strip('|\n').split('|') for l in open(sys.argv[1])]
print('\n| gauge [m] | H1 | fitted period | incident H | R | period of the row |')
print('|---:|---:|---:|---:|---:|---:|')
for x in ('1.0', '2.42', '3.03'):
    columns = [np.array([float(r[c].strip(' %')) for r in rows if r[1].strip() == x]) for c in range(2, 7)]
    sd = lambda a: a.std(ddof=1) if len(a) > 1 else float('nan')
    cells = [('%.3f +- %.3f' if i == 3 else '%+.2f +- %.2f') % (a.mean(), sd(a)) for i, a in enumerate(columns)]
    print(f'| {x} | ' + ' | '.join(c + (' %' if i != 3 else '') for i, c in enumerate(cells)) + ' |')
PY
