#!/usr/bin/env bash
# What the decay of the flume's waves depends on: a short copy of tutorials/waveFlume (flume 3.2 m,
# damping zone from 1.7 m, ramp 1 s, run to 4.5 s, gauges at 0.3, 0.6, 0.9, 1.2 and 1.5 m) run with
# one option changed at a time. The wave height at a gauge is twice the
# amplitude of the least-squares fit a sin(wt) + b cos(wt) + c at the wave period over [3, 4.5] s;
# the number-density error is the mean over the same window of the incompressibility log.
#     benchmarks/waveDampingVariants.sh [WORK_DIR=run/waveDampingVariants] [NAME...]
# One variant takes 3 to 18 minutes on one core (the l0 = 5 mm one 18); OMP_NUM_THREADS is passed on.
set -euo pipefail
project=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-run/waveDampingVariants}; shift || true
. "$project/etc/bashrc"
. "$project/etc/setEntries"   # expandScheme: the scheme written out, for the variants' seds

variant()  # NAME SED_ON_mpsSchemes SED_ON_controlDict SED_ON_particleDict
{
    local dir="$work/$1"
    rm -rf "$dir"; mkdir -p "$work"; cp -r "$project/tutorials/waveFlume" "$dir"
    expandScheme "$dir" || exit 1
    # The standard scheme unless the variant keeps the tutorial's own (doc/waves.md)
    [ "$1" = waveFlumeTutorial ] || cp "$project/benchmarks/modules/standardScheme/system/mpsSchemes" "$dir/system/"
    sed -i 's/max: \[5.5, 0.2\]/max: [3.2, 0.2]/; s/\[5.5, 0\], \[5.5, 0.4\]/[3.2, 0], [3.2, 0.4]/;
            s/max: \[5.6, 1.0\]/max: [3.3, 1.0]/' "$dir/system/particleDict"
    sed -i 's/start: 4.0 /start: 1.7 /; s/end: 5.5 /end: 3.2 /; s/rampTime: 2.0/rampTime: 1.0/' \
        "$dir/constant/waveProperties"
    sed -i 's/^endTime:.*/endTime: 4.5/; s/^writeInterval:.*/writeInterval: 1.5/;
            s/^    x: \[.*/    x: [0.3, 0.6, 0.9, 1.2, 1.5]/' "$dir/system/controlDict"
    [ -z "$2" ] || sed -i "$2" "$dir/system/mpsSchemes"
    [ -z "$3" ] || sed -i "$3" "$dir/system/controlDict"
    [ -z "$4" ] || sed -i "$4" "$dir/system/particleDict"
    (cd "$dir" && ./Allrun > /dev/null) || echo "== $1: the run failed (see $dir/log.*)"
    /usr/bin/python3 - "$dir" "$1" <<'PY'
import sys, numpy as np
case, name = sys.argv[1], sys.argv[2]
g = np.loadtxt(case + '/postProcessing/gauges/0/surfaceHeight.dat', comments='#')
t = g[:, 0]; m = (t >= 3.0) & (t <= 4.5); w = 2 * np.pi / 1.0
A = np.c_[np.sin(w * t[m]), np.cos(w * t[m]), np.ones(m.sum())]
H = [2 * np.hypot(*np.linalg.lstsq(A, g[m, k], rcond=None)[0][:2]) for k in range(1, g.shape[1])]
e = np.loadtxt(case + '/postProcessing/incompressibility/0/incompressibility.dat', comments='#')
e = e[(e[:, 0] >= 3.0) & np.isfinite(e[:, 1])]
print('| %s | %s | %.4f | %.4f |' % (name, ' | '.join('%.4f' % h for h in H), np.mean(H), e[:, 1].mean()))
PY
}

echo "| variant | H at 0.3 m | 0.6 m | 0.9 m | 1.2 m | 1.5 m | mean | mean \|n* - n0\|/n0 |"
# want NAME: is the variant asked for (all when none is named)? Each name it is asked about is a
# variant of the script; a name asked for that is none of them is an error at the end.
variants=()
want() { variants+=("$1"); [ ${#names[@]} -eq 0 ] || [[ " ${names[*]} " == *" $1 "* ]]; }
names=("$@")
# standard: the standard scheme (tutorials/waveFlume before the wave scheme); waveFlumeTutorial: the tutorial as it is
want standard && variant standard "" "" ""
want waveFlumeTutorial && variant waveFlumeTutorial "" "" ""
want beta0.93 && variant beta0.93 's/beta: 0.97/beta: 0.93/' "" ""
want noCollision && variant noCollision 's/type: collision/type: none/' "" ""
want maxDeltaT5e-4 && variant maxDeltaT5e-4 "" 's/^maxDeltaT:.*/maxDeltaT: 5e-4/' ""
want maxDeltaT2.5e-4 && variant maxDeltaT2.5e-4 "" 's/^maxDeltaT:.*/maxDeltaT: 2.5e-4/' ""
want l0=5mm && variant l0=5mm "" "" 's/particleSpacing: 0.01 /particleSpacing: 0.005 /'
want relaxation0.1 && variant relaxation0.1 's/relaxation: 0.2 /relaxation: 0.1 /' "" ""
want relaxation0.05 && variant relaxation0.05 's/relaxation: 0.2 /relaxation: 0.05 /' "" ""
want negativePressureKept && variant negativePressureKept 's/clipNegativePressure: true/clipNegativePressure: false/' "" ""
want relaxation0.4 && variant relaxation0.4 's/relaxation: 0.2 /relaxation: 0.4 /' "" ""
want relaxation0.7 && variant relaxation0.7 's/relaxation: 0.2 /relaxation: 0.7 /' "" ""
want relaxation1 && variant relaxation1 's/relaxation: 0.2 /relaxation: 1.0 /' "" ""
want mixed && variant mixed 's/source: numberDensity /source: mixed /; /^  relaxation:/d' "" ""
want mixed0.05 && variant mixed0.05 's/source: numberDensity /source: mixed\n  mixedWeight: 0.05 /; /^  relaxation:/d' "" ""
want higherOrder && variant higherOrder 's/source: numberDensity /source: higherOrder /; /^  relaxation:/d' "" ""
# The consistent gradient, kept apart at short range by the collision model only (doc/waves.md)
want plainGradientCollision0.85 && variant plainGradientCollision0.85 's/type: minimumPressure/type: plain/; s/distance: 0.5 /distance: 0.85 /' "" ""
# The pressure step on the start-of-step positions with the mixed source, the corrected gradient
# and collisions at 0.85 l0 (doc/waves.md)
want startOfStep-corrected-collision0.85 && variant startOfStep-corrected-collision0.85 's/^  source: numberDensity.*/  configuration: startOfStep\n  source: mixed/; /^  relaxation:/d; s/type: minimumPressure/type: corrected/; s/distance: 0.5 /distance: 0.85 /' "" ""
want corrected-collision0.85 && variant corrected-collision0.85 's/type: minimumPressure/type: corrected/; s/distance: 0.5 /distance: 0.85 /' "" ""
# Shifting in place of the collisions (benchmarks/standingWave.sh, the ops variants)
for A in 0.05 0.1 0.2; do
    want startOfStep-corrected-ops$A-inward && variant startOfStep-corrected-ops$A-inward "s/^  source: numberDensity.*/  configuration: startOfStep\\n  source: mixed/; /^  relaxation:/d; s/type: minimumPressure/type: corrected/; s/type: collision .*/type: shifting\\n  diffusion: constant\\n  surface: inward/; s/distance: 0.5 .*/coefficient: $A/; /restitution: 0.2/d" "" ""
done
for n in "${names[@]}"; do
    [[ " ${variants[*]} " == *" $n "* ]] || { echo "$(basename "$0"): no variant '$n' (the names are in the script)" >&2; exit 1; }
done
exit 0
