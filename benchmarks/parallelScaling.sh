#!/usr/bin/env bash
# Strong and weak scaling of mpsOvertoppingFoam -parallel (doc/parallel.md):
#     benchmarks/parallelScaling.sh [WORK_DIR]
# CASE=damBreak (default): for each size (column width N l0; N = 100, 147, 210, 430 make about
# 25k, 50k, 100k and 400k particles). CASE=verticalBreakwater: the breakwater tutorial (standard
# variant) with l0 = 1 cm divided by each size (1, 2, 4 make about 7k, 27k and 110k particles).
# Runs the first END_TIME seconds (default 0.02) on 1 rank with 1 and 2 OpenMP threads, and on 2
# and 4 ranks of one thread (4 oversubscribe a 2-core machine; RUNS picks some, as "1x1 2x1"), and
# prints a row a run: the wall time per step and per particle-step, the PPE iterations, and the
# share of the step in the migration / halo build and in the halo updates (the largest of the
# ranks'). SIZES, END_TIME and RUNS may be set in the environment.
set -euo pipefail
project=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$(mktemp -d)}
mkdir -p "$work"
case=${CASE:-damBreak}
case $case in
    damBreak) sizes=${SIZES:-"100 147 210 430"} ;;
    verticalBreakwater) sizes=${SIZES:-"1 2 4"} ;;
    *) echo "parallelScaling.sh: CASE is damBreak or verticalBreakwater, not '$case'" >&2; exit 1 ;;
esac
endTime=${END_TIME:-0.02}
runs=${RUNS:-"1x1 1x2 2x1 4x1"}
. "$project/etc/bashrc"
. "$project/test/regression/mpiEnvironment.sh"
echo "| particles | ranks x threads | steps | ms/step | us/particle-step | PPE iterations (mean) | migration + halo build | halo updates | halo / own particles (largest) |"
echo "|---:|---|---:|---:|---:|---:|---:|---:|---:|"
for n in $sizes; do
    base="$work/$case$n"
    rm -rf "$base"; cp -r "$project/tutorials/$case" "$base"; (cd "$base" && ./Allclean > /dev/null)
    if [ "$case" = damBreak ]; then
        l0=$(awk "BEGIN { printf \"%.6g\", 0.146 / $n }")
    else
        l0=$(awk "BEGIN { printf \"%.6g\", 0.01 / $n }")
    fi
    sed -i "s|^particleSpacing:.*|particleSpacing: $l0|" "$base/system/particleDict"
    sed -i "s|^endTime:.*|endTime: $endTime|; s|^writeInterval:.*|writeInterval: $endTime|" "$base/system/controlDict"
    (cd "$base" && mpsParticleGen -case . > log.mpsParticleGen)
    for run in $runs; do
        ranks=${run%x*}; threads=${run#*x}
        dir="$base.$run"; rm -rf "$dir"; cp -r "$base" "$dir"
        sed -i "s/^numberOfSubdomains:.*/numberOfSubdomains: $ranks/" "$dir/system/decomposeParDict"
        if [ "$ranks" = 1 ]; then
            (cd "$dir" && OMP_NUM_THREADS=$threads mpsOvertoppingFoam -case . > log.mpsOvertoppingFoam 2>&1)
        else
            # shellcheck disable=SC2086
            (cd "$dir" && OMP_NUM_THREADS=$threads mpirun -np "$ranks" $MPS_MPIRUN_OPTIONS mpsOvertoppingFoam -parallel \
                -case . > log.mpsOvertoppingFoam 2>&1)
        fi
        log="$dir/log.mpsOvertoppingFoam"
        summary=$(grep "^Run summary" "$log")
        steps=$(echo "$summary" | sed -n 's/Run summary: \([0-9]*\) steps, \([0-9]*\) particles.*/\1/p')
        particles=$(echo "$summary" | sed -n 's/Run summary: \([0-9]*\) steps, \([0-9]*\) particles.*/\2/p')
        msStep=$(echo "$summary" | sed -n 's/.* \([0-9.e+-]*\) ms\/step.*/\1/p')
        usPs=$(echo "$summary" | sed -n 's/.* \([0-9.e+-]*\) us\/particle-step.*/\1/p')
        iterations=$(sed -n 's/^PPE iterations: mean \([0-9.]*\),.*/\1/p' "$log")
        migration=$(sed -n 's/^migration\/halo build .* \([0-9.]* %\)$/\1/p' "$log")
        halo=$(sed -n 's/^halo update .* \([0-9.]* %\)$/\1/p' "$log")
        share=$(sed -n 's/.*the largest \([0-9.e+-]*\) of a rank.s own particles.*/\1/p' "$log")
        echo "| $particles | $ranks x $threads | $steps | $msStep | $usPs | $iterations | $migration | $halo | ${share:--} |"
    done
done
echo
echo "Machine: $(nproc) cores, $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1); cases in $work"
