#!/usr/bin/env bash
# Where the flume's waves are made short: a copy of tutorials/waveFlume (its own wave scheme) shortened
# to 3.2 m (damping zone from 1.7 m, as long as the tutorial's), run to 7 s with 13 gauges from 0.2 to
# 1.4 m, then benchmarks/incidentWave.py over [4, 7] s: the incident first harmonic against the
# target H = 0.04 m, and the reflection. Variants:
#   l0=10mm   the tutorial's spacing (about 6 minutes on one core)
#   l0=5mm    half of it, the same step (about 35 minutes)
#   flux[-standardDivergence|-noFilter]
#             l0 = 10 mm to 4 s, particle files every 0.05 s, then benchmarks/paddleFlux.py over
#             [2, 4] s: how much of the paddle's velocity and flux the water takes up
#   l0=10mm-standardDivergence, l0=10mm-noFilter, l0=10mm-tau0.02
#             the tutorial's spacing with the mixed source's MPS divergence in place of the
#             corrected one and no velocity filter (the earlier tutorial), without the
#             velocity filter only, or a density feedback five times
#             as strong (mixedTimeScale 0.02 s)
#   l0=10mm[-standardDivergence]-tolerance0.8e-8, ...-tolerance1.25e-8
#             members of an ensemble: the same physics to the PPE's tolerance
#     benchmarks/paddleFlume.sh [WORK_DIR=run/paddleFlume] [NAME...]
set -euo pipefail
project=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-run/paddleFlume}; shift || true
. "$project/etc/bashrc"
. "$project/etc/setEntries"   # expandScheme: the scheme written out, for the variants' seds

variant()  # NAME SED_ON_particleDict SED_ON_controlDict [SED_ON_mpsSchemes [SED_ON_mpsSolution]]
{
    local dir="$work/$1"
    rm -rf "$dir"; mkdir -p "$work"; cp -r "$project/tutorials/waveFlume" "$dir"
    expandScheme "$dir" || exit 1
    (cd "$dir" && ./Allclean > /dev/null)
    sed -i 's/max: \[5.5, 0.2\]/max: [3.2, 0.2]/; s/\[5.5, 0\], \[5.5, 0.4\]/[3.2, 0], [3.2, 0.4]/;
            s/max: \[5.6, 1.0\]/max: [3.3, 1.0]/' "$dir/system/particleDict"
    sed -i 's/start: 4.0 /start: 1.7 /; s/end: 5.5 /end: 3.2 /' "$dir/constant/waveProperties"
    sed -i 's/^endTime:.*/endTime: 7/; s/^writeInterval:.*/writeInterval: 1/;
            s/^    x: \[.*/    x: [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4]/' \
        "$dir/system/controlDict"
    [ -z "$2" ] || sed -i "$2" "$dir/system/particleDict"
    [ -z "$3" ] || sed -i "$3" "$dir/system/controlDict"
    [ -z "${4:-}" ] || sed -i "$4" "$dir/system/mpsSchemes"
    [ -z "${5:-}" ] || sed -i "$5" "$dir/system/mpsSolution"
    (cd "$dir" && ./Allrun > /dev/null) || echo "== $1: the run failed (see $dir/log.*)"
    echo "== $1"
    if [[ "$1" == flux* ]]; then
        /usr/bin/python3 "$project/benchmarks/paddleFlux.py" "$dir" 2 4
    else
        /usr/bin/python3 "$project/benchmarks/incidentWave.py" "$dir" 4 7 1.4
    fi
}

variants=()
want() { variants+=("$1"); [ ${#names[@]} -eq 0 ] || [[ " ${names[*]} " == *" $1 "* ]]; }
names=("$@")
want l0=10mm && variant l0=10mm "" ""
want l0=5mm && variant l0=5mm 's/particleSpacing: 0.01 /particleSpacing: 0.005 /' ""
noFilter='/^velocityFilter:/,/^  viscosity:/d'
standard="s/^  divergence: corrected .*/  divergence: standard/; $noFilter"
want l0=10mm-standardDivergence && variant l0=10mm-standardDivergence "" "" "$standard"
want l0=10mm-noFilter && variant l0=10mm-noFilter "" "" "$noFilter"
for tolerance in 0.8e-8 1.25e-8; do
    member="s/^    tolerance: .*/    tolerance: $tolerance/"
    want l0=10mm-tolerance$tolerance && variant l0=10mm-tolerance$tolerance "" "" "" "$member"
    want l0=10mm-standardDivergence-tolerance$tolerance \
        && variant l0=10mm-standardDivergence-tolerance$tolerance "" "" "$standard" "$member"
done
want l0=10mm-tau0.02 && variant l0=10mm-tau0.02 "" "" 's/mixedTimeScale: 0.1 /mixedTimeScale: 0.02 /'
flux='s/^endTime:.*/endTime: 4/; s/^writeInterval:.*/writeInterval: 0.05/'
want flux && variant flux "" "$flux"
want flux-standardDivergence && variant flux-standardDivergence "" "$flux" "$standard"
want flux-noFilter && variant flux-noFilter "" "$flux" "$noFilter"
for n in "${names[@]}"; do
    [[ " ${variants[*]} " == *" $n "* ]] || { echo "$(basename "$0"): no variant '$n' (the names are in the script)" >&2; exit 1; }
done
exit 0
