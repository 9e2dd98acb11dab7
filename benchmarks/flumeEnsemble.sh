#!/usr/bin/env bash
# How well one run of tutorials/waveFlume knows the wave height: the flume run as an ensemble, each
# member with another PPE tolerance (1e-8, 0.8e-8, 1.25e-8, ...: the same physics to the solver's
# accuracy, another realisation), and at each gauge the first harmonic H1 and the zero up-crossing
# height over [5, 8] s against the target H = 0.04 m (build/test/waveHeight, what the validation
# tests assert), per member and as mean +- standard deviation. Two members run at a time, one core
# each (OMP_NUM_THREADS=1 unless set; doc/waves.md).
#     benchmarks/flumeEnsemble.sh [WORK_DIR=run/flumeEnsemble] [MEMBERS=3] [FIRST_MEMBER=0] [SED]
# SED, if given, edits each member's system/mpsSchemes: another scheme on the same flume, e.g.
# '/^velocityFilter:/,/^  viscosity:/d' (no velocity filter: the tutorial of session 15), with
# 's/^  divergence: corrected .*/  divergence: standard/' too (the tutorial until session 15).
# A member takes about 11 minutes on one core. FIRST_MEMBER skips the members before it (their
# cases are kept in WORK_DIR and read again, whatever SED they were run with).
set -euo pipefail
project=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-run/flumeEnsemble}
members=${2:-3}
first=${3:-0}
schemeEdit=${4:-}
. "$project/etc/bashrc"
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

echo "| member | gauge [m] | H1 vs 0.04 m | fitted period vs 1 s | zero up-crossing height | zero up-crossing period |"
echo "|---:|---:|---:|---:|---:|---:|"
for ((k = 0; k < members; ++k)); do
    for x in 1.0 2.42 3.03; do
        # The checker exits 1 when a figure is off by more than the tests allow: read it all the same
        { "$checker" "$work/member$k" "$x" 5 8 0.04 1.0 0.05 0.02 firstHarmonic 2>&1 || true; } |
            /usr/bin/python3 -c "
import re, sys
text = sys.stdin.read()
h1 = re.search(r'H1 \S+ m \((\S+) %\) at the period that fits best, \S+ s \((\S+) %\)', text)
zc = re.search(r'mean height \S+ m \(target \S+, (\S+) %\), period \S+ s \(target \S+, (\S+) %\)', text)
# nan where the checker gave no figure (a failed member; fewer than two zero up-crossing waves)
figures = lambda m: [float(v) for v in m.groups()] if m else [float('nan')] * 2
print('| $k | $x | %+.1f %% | %+.1f %% | %+.1f %% | %+.1f %% |' % tuple(figures(h1) + figures(zc)))"
    done
done | tee "$work/heights.md"
/usr/bin/python3 - "$work/heights.md" <<'PY'
import sys, numpy as np
rows = [l.strip('|\n').split('|') for l in open(sys.argv[1])]
print('\n| gauge [m] | H1: mean +- standard deviation | zero up-crossing height: mean +- standard deviation |')
print('|---:|---:|---:|')
for x in ('1.0', '2.42', '3.03'):
    h1 = np.array([float(r[2].strip(' %')) for r in rows if r[1].strip() == x])
    zc = np.array([float(r[4].strip(' %')) for r in rows if r[1].strip() == x])
    sd = lambda a: a.std(ddof=1) if len(a) > 1 else float('nan')
    print(f'| {x} | {h1.mean():+.1f} +- {sd(h1):.1f} % | {zc.mean():+.1f} +- {sd(zc):.1f} % |')
PY
