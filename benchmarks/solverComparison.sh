#!/usr/bin/env bash
# The PPE solver comparison of doc/benchmarks.md: mpsBenchmark with each system/mpsSolution of
# benchmarks/solvers/ (or the files given), one row per file:
#     benchmarks/solverComparison.sh [-particles N] [-steps S] [FILE.yaml...]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
particles=25000; steps=200
while [ $# -gt 0 ]; do
    case "$1" in
        -particles) particles="$2"; shift 2 ;;
        -steps) steps="$2"; shift 2 ;;
        *) break ;;
    esac
done
[ $# -gt 0 ] || set -- "$here"/solvers/*.yaml
echo "| solver (benchmarks/solvers/) | particles | set-up [us/particle-step] | Krylov | PPE total | step total | iterations (mean / max) | memory [bytes/particle] |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
for file in "$@"; do
    table=$("$here/mpsBenchmark" -particles "$particles" -steps "$steps" -solution "$file")
    row() { echo "$table" | grep -F "| $1" | head -1 | awk -F'|' '{ gsub(/[ *]/, "", $3); print $3 }'; }
    assembly=$(row "PPE assembly"); setup=$(row "preconditioner set-up"); krylov=$(row "Krylov solve")
    n=$(echo "$table" | grep -F "| phase" | awk -F'|' '{ print $3 }' | awk '{ print $1 }')
    ppe=$(awk -v a="$assembly" -v s="$setup" -v k="$krylov" 'BEGIN { printf "%.3f", a + s + k }')
    echo "| $(basename "$file" .yaml) | $n | $setup | $krylov | $ppe | $(row "**total") | $(row "PPE iterations") | $(row "memory above") |"
done
