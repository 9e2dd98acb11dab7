#!/usr/bin/env bash
# How much of the difference between the breakwater's two variants is noise: tutorials/verticalBreakwater
# run as an ensemble, each member with another PPE tolerance (1e-8, 0.8e-8, 1.25e-8, ...: the same
# physics to the solver's accuracy, another realisation of a flow that amplifies round-off), and
# the spread of the peak water level 0.1 m seaward of the wall and of the overtopped volume at the
# end, per variant. Two members run at a time, one core each (doc/waves.md).
#     benchmarks/overtoppingEnsemble.sh [WORK_DIR=run/overtoppingEnsemble] [MEMBERS=3] [END_TIME=6] [SPACING=0.01]
# A member takes about 5 minutes a variant on one core at the tutorial's spacing and end time.
set -euo pipefail
project=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-run/overtoppingEnsemble}
members=${2:-3}
endTime=${3:-6}
spacing=${4:-0.01}
. "$project/etc/bashrc"
tolerances=(1e-8 0.8e-8 1.25e-8 0.64e-8 1.5625e-8)
[ "$members" -le ${#tolerances[@]} ] || { echo "overtoppingEnsemble: at most ${#tolerances[@]} members" >&2; exit 1; }

prepare()  # INDEX: a fresh copy of the tutorial with the member's tolerance, end time and spacing
{
    local dir="$work/member$1"
    rm -rf "$dir"; mkdir -p "$dir"
    cp -r "$project/tutorials/verticalBreakwater" "$dir/case"
    sed -i "s/^    tolerance: .*/    tolerance: ${tolerances[$1]}/" "$dir/case/system/mpsSolution"
    sed -i "s/^endTime: .*/endTime:        $endTime/" "$dir/case/system/controlDict"
    sed -i "s/^particleSpacing: [0-9.e-]*/particleSpacing: $spacing/" "$dir/case/system/particleDict"
}

member()  # INDEX VARIANT: one variant of a prepared member
{
    local dir="$work/member$1"
    (cd "$dir/case" && ./Allrun "$2" > "$dir/log.$2" 2>&1) || echo "overtoppingEnsemble: member $1 $2 failed ($dir/log.$2)"
}

mkdir -p "$work"
for ((k = 0; k < members; ++k)); do
    prepare "$k"
    member "$k" standard &
    member "$k" surfaceTension
    wait
done

/usr/bin/python3 - "$work" "$members" <<'PY'
import sys, glob, numpy as np
work, members = sys.argv[1], int(sys.argv[2])
rows = {}
for k in range(members):
    for variant in ('standard', 'surfaceTension'):
        case = f'{work}/member{k}/case/cases/{variant}'
        g = np.loadtxt(glob.glob(case + '/postProcessing/gauges/0/surfaceHeight.dat')[0], comments='#')
        o = np.loadtxt(glob.glob(case + '/postProcessing/overtopping/0/*.dat')[0], comments='#')
        rows.setdefault(variant, []).append((g[:, 2].max(), o[-1, 2], o[-1, 3]))
print('| variant | member | peak level at 2.4 m [m] | overtopped volume [m^2] | particles |')
print('|---|---:|---:|---:|---:|')
for variant, r in rows.items():
    for k, (peak, volume, count) in enumerate(r):
        print(f'| {variant} | {k} | {peak:.4f} | {volume:.4f} | {count:.0f} |')
print()
print('| variant | peak level: mean +- standard deviation [m] | overtopped volume: mean +- standard deviation [m^2] |')
print('|---|---:|---:|')
stats = {}
for variant, r in rows.items():
    a = np.array(r)
    stats[variant] = (a[:, 0].mean(), a[:, 0].std(ddof=1) if len(a) > 1 else float('nan'),
                      a[:, 1].mean(), a[:, 1].std(ddof=1) if len(a) > 1 else float('nan'), len(a))
    print('| %s | %.4f +- %.4f | %.4f +- %.4f |' % ((variant,) + stats[variant][:4]))
s, t = stats['standard'], stats['surfaceTension']
# The standard error of the difference of the two means
err = lambda i: np.hypot(s[i + 1] / np.sqrt(s[4]), t[i + 1] / np.sqrt(t[4]))
print()
print('difference (surfaceTension - standard): peak level %+.4f +- %.4f m (%+.1f %%), overtopped volume %+.4f +- %.4f m^2 (%+.1f %%); +- one standard error of the difference of the means'
      % (t[0] - s[0], err(0), 100 * (t[0] - s[0]) / s[0], t[2] - s[2], err(2), 100 * (t[2] - s[2]) / s[2]))
PY
