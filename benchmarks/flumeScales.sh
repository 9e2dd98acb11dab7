#!/usr/bin/env bash
# Does the wave scheme carry to another scale unchanged? tutorials/waveFlume (its `scheme: wave`
# line untouched) at other particle spacings, and in a flume of another depth and period, each
# against linear wave-maker theory: the incident height over the row of gauges within half a
# wavelength of 2 L (Mansard & Funke; build/test/waveHeight incidentWave) over [5 T, 8 T], and
# its period.
#     benchmarks/flumeScales.sh [WORK_DIR=run/flumeScales] [SETTING...]
# Settings (default: all): l0-0.02, l0-0.01, l0-0.005 (h = 0.2 m, T = 1 s, H = 0.04 m, the
# tutorial's flume), h0.4-T1.6 and h0.4-T1.6-l0-0.01 (h = 0.4 m, T = 1.6 s, H = 0.08 m: the flume
# 2.34 times as long, so that 2 L and the damping zone stand where they stand in wavelengths, at
# l0 = 0.02 and 0.01 m). MPS_RANKS=N runs each over N MPI ranks (else one core,
# OMP_NUM_THREADS=1 unless set). Exits 1 when a setting is off by more than 5 % in height or 1 %
# in period. Cost on one core: l0-0.02 about 3 min, l0-0.01 15, l0-0.005 about an hour,
# h0.4-T1.6 15, h0.4-T1.6-l0-0.01 about an hour and a half (59 500 particles).
set -uo pipefail
project=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-run/flumeScales}; shift || true
settings=("$@")
[ ${#settings[@]} -eq 0 ] && settings=(l0-0.02 l0-0.01 l0-0.005 h0.4-T1.6 h0.4-T1.6-l0-0.01)
export MPS_PROJECT_DIR=$project
. "$project/etc/bashrc"
. "$project/etc/setEntries"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
ranks=${MPS_RANKS:-1}
[ "$ranks" -gt 1 ] && . "$project/test/regression/mpiEnvironment.sh"
checker=$project/build/test/waveHeight
[ -x "$checker" ] || { echo "flumeScales: $checker not built (./Allwmake)" >&2; exit 1; }
mkdir -p "$work"

# setting NAME: the case in WORK/NAME, and H T (the wave asked) and X (2 L) in the globals
setting()
{
    local name=$1 dir="$work/$1" l0=0.01
    rm -rf "$dir"; cp -r "$project/tutorials/waveFlume" "$dir"
    (cd "$dir" && ./Allclean > /dev/null)
    case "$name" in
        l0-*) l0=${name#l0-}; H=0.04; T=1.0; x=2.42
              setEntries "$dir" particleDict.particleSpacing "$l0" endTime 8 ;;
        h0.4-T1.6*)
            [ "$name" = h0.4-T1.6 ] && l0=0.02 || l0=${name#h0.4-T1.6-l0-}
            H=0.08; T=1.6; x=5.67   # L = 2.836 m at h = 0.4 m, T = 1.6 s
            # The tutorial's flume in wavelengths: water to 4.54 L, damping zone from 3.3 L
            cat > "$dir/system/particleDict" <<EOF
# mpsParticleGen: system/particleDict (benchmarks/flumeScales.sh: h = 0.4 m, T = 1.6 s)
particleSpacing: $l0
origin: [0, 0]
fluid:
  - {name: water, type: box, min: [0, 0], max: [12.88, 0.4]}
walls:
  - {name: paddle, type: polyline, solid: right, points: [[0, 0.8], [0, 0]]}
  - {name: flume, type: polyline, solid: right,
     points: [[-0.6, 0.8], [-0.6, 0], [12.88, 0], [12.88, 0.8]]}
domain: {min: [-0.8, -0.2], max: [13.08, 2.0]}
EOF
            setEntries "$dir" endTime 12.8 waveProperties.waveHeight 0.08 waveProperties.wavePeriod 1.6 \
                waveProperties.waterDepth 0.4 waveProperties.rampTime 3.2 waveProperties.start 9.36 \
                waveProperties.end 12.88 waveProperties.strength 6.25
            # The gauges of the tutorial at the same places in wavelengths
            sed -i -E "s|^    x: \[.*|    x: [$(/usr/bin/python3 -c "
print(', '.join('%.3f' % (x * 2.836 / 1.212) for x in (1.0, 1.9, 2.0, 2.1, 2.2, 2.3, 2.4, 2.42, 2.5, 2.6, 2.7, 2.8, 2.9, 3.0)))")]|" \
                "$dir/system/controlDict"
            x=$(/usr/bin/python3 -c "print('%.3f' % (2.42 * 2.836 / 1.212))") ;;
        *) echo "flumeScales: unknown setting '$name'" >&2; return 1 ;;
    esac
    if [ "$ranks" -gt 1 ]; then
        setEntries "$dir" decomposeParDict.numberOfSubdomains "$ranks"
        (cd "$dir" && ./Allrun-parallel > /dev/null 2>&1) || echo "flumeScales: $name failed ($dir/log.*)"
    else
        (cd "$dir" && ./Allrun > /dev/null 2>&1) || echo "flumeScales: $name failed ($dir/log.*)"
    fi
}

echo "| setting | l0 [m] | particles | incident H vs target | R | period vs target | wall time | us/particle-step |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
for name in "${settings[@]}"; do
    setting "$name" || continue
    dir="$work/$name"
    t0=$(/usr/bin/python3 -c "print(5 * $T)"); t1=$(/usr/bin/python3 -c "print(8 * $T)")
    out=$("$checker" "$dir" "$x" "$t0" "$t1" "$H" "$T" 0.05 0.01 incidentWave 2>&1)
    echo "$out" > "$dir/waveHeight.txt"
    summary=$(grep '^Run summary' "$dir/log.mpsOvertoppingFoam")
    /usr/bin/python3 - "$name" "$(sed -n 's/^particleSpacing: *\([^ ]*\).*/\1/p' "$dir/system/particleDict")" \
        "$out" "$summary" <<'PY'
import re, sys
name, l0, text, summary = sys.argv[1:]
row = re.search(r'H_I \S+ m \((\S+) %\), H_R \S+ m \(R (\S+)\) at the period that fits them best, \S+ s \((\S+) %\)', text)
run = re.search(r'(\d+) particles, wall time (\S+) s, \S+ ms/step, (\S+) us/particle-step', summary)
h, r, t = (float(v) for v in row.groups()) if row else (float('nan'),) * 3
n, wall, us = run.groups() if run else ('?', 'nan', '?')
print('| %s | %s | %s | %+.1f %% | %.3f | %+.2f %% | %.0f s | %s |' % (name, l0, n, h, r, t, float(wall), us))
PY
done | tee "$work/scales.md"
# Within 5 % in height and 1 % in period, every setting asked for
/usr/bin/python3 - "$work/scales.md" "${#settings[@]}" <<'PY'
import sys
rows = [l.split('|') for l in open(sys.argv[1]) if l.startswith('| ') and not l.startswith('| setting')]
ok = len(rows) == int(sys.argv[2]) and all(abs(float(r[4].strip(' %'))) <= 5.0 and abs(float(r[6].strip(" %"))) <= 1.0
                                         for r in rows)
print('PASS (flumeScales)' if ok else 'FAIL (flumeScales): a setting off by more than 5 % in height or 1 % in period, or not run')
sys.exit(0 if ok else 1)
PY
