#!/usr/bin/env bash
# The tools on inputs they cannot use: each stops with exit status 1 or 2 and a message that names
# the file or the option and what it expected; none ends in a Python traceback or a C++ abort.
#     toolInputs.sh WORK_DIR
set -uo pipefail
work=$1
export MPS_PROJECT_DIR=${MPS_PROJECT_DIR:?}
. "$MPS_PROJECT_DIR/etc/bashrc"
rm -rf "$work"; mkdir -p "$work/case/postProcessing/gauges/0" "$work/case/postProcessing/overtopping/0"
cd "$work/case" || exit 1
gauges=postProcessing/gauges/0/surfaceHeight.dat
overtopping=postProcessing/overtopping/0/overtopping.dat
failures=0

# expect PATTERN COMMAND...: fails, says PATTERN (an extended regex) on stderr, no traceback or abort
expect()
{
    local pattern=$1; shift
    "$@" > out.log 2> err.log
    local status=$?
    if [ "$status" -eq 0 ] || grep -qE 'Traceback|terminate called|Segmentation|Aborted' err.log \
        || ! grep -qE -- "$pattern" err.log; then
        echo "FAIL: $* (exit $status):"; sed 's/^/    /' err.log | tail -5
        failures=$((failures + 1))
    else
        echo "PASS: $*: $(tail -1 err.log)"
    fi
}
table() { /usr/bin/python3 -c "
import math
print('# Time y(x = 1 m) [m] y(x = 2 m) [m]')
for i in range(400): t = i * 0.01; print(t, 0.2 + 0.01 * math.sin(6.283 * t), 0.2 + 0.01 * math.cos(6.283 * t))"; }

expect "no wave-gauge record in .*postProcessing/NAME/TIME/surfaceHeight.dat.*give it with -gauges FILE" mpsWaveAnalysis -case "$work/none"
printf 'garbage\n' > $gauges
expect "surfaceHeight.dat: no gauge positions" mpsWaveAnalysis .
printf '# Time y(x = 1 m) [m]\n0 abc\n1 2\n' > $gauges
expect "surfaceHeight.dat: expected rows of numbers" mpsWaveAnalysis .
printf '# Time y(x = 1 m) [m] y(x = 2 m) [m]\n0 1\n1 2\n' > $gauges
expect "surfaceHeight.dat: 1 columns of heights for 2 gauges" mpsWaveAnalysis .
table > $gauges
expect "at least 16 are needed" mpsWaveAnalysis . -start 5 -end 1
expect "argument -start: invalid float value" mpsWaveAnalysis . -start abc
expect "argument -depth: -1 is not a depth > 0" mpsWaveAnalysis . -reflection 1,2 -depth -1
expect "argument -reflection: expected comma-separated numbers" mpsWaveAnalysis . -reflection 1,x
expect "no gauge at x = 3 m" mpsWaveAnalysis . -reflection 1,3
expect "argument -band: expected 2 comma-separated numbers" mpsWaveAnalysis . -reflection 1,2 -band 5
expect "argument -band: expected FMIN,FMAX with 0 < FMIN < FMAX" mpsWaveAnalysis . -reflection 1,2 -band 5,1
expect "argument -gap: -1 is not a time > 0" mpsWaveAnalysis . -overtopping -gap -1
expect "no overtopping record in .*give it with -overtopping FILE" mpsWaveAnalysis . -overtopping
printf 'x\n' > $overtopping
expect "overtopping.dat: expected rows of numbers" mpsWaveAnalysis . -overtopping
printf '0 1\n' > $overtopping
expect "overtopping.dat: 2 columns" mpsWaveAnalysis . -overtopping
expect "cannot write the output directory" mpsWaveAnalysis . -output /proc/none
mkdir -p postProcessing/moreGauges/0 && cp $gauges postProcessing/moreGauges/0/
expect "2 wave-gauge records in .*: gauges, moreGauges; choose one with -gauges" mpsWaveAnalysis .
rm -r postProcessing/moreGauges
table | sed 's/^\([0-9.]\+\) .*/\1 nan nan/' > $gauges
expect "every gauge is dry at some sample" mpsWaveAnalysis .

expect "-resolutions: expected comma-separated whole numbers" mpsErrorVsTime -resolutions abc
expect "-resolutions: expected whole numbers >= 1" mpsErrorVsTime -resolutions 0
expect "-solutions: no file" mpsErrorVsTime -solutions "$work/none" -resolutions 5
expect "-threads: expected a number of threads" mpsErrorVsTime -threads -1 -resolutions 5
expect "no 'nokey' in controlDict" mpsErrorVsTime -set nokey 1 -resolutions 5 -work "$work/errorVsTime"
expect "cannot write the directory" mpsErrorVsTime -output /proc/none -resolutions 5
expect "argument -case: invalid choice" mpsErrorVsTime -case foo

expect "-time NAME is required" mpsParticlesToCsv -case .
expect "9/particles.vtp: particle file not found" mpsParticlesToCsv -case . -time 9
mkdir -p 8 && echo junk > 8/particles.vtp
expect "8/particles.vtp: not a readable VTK XML PolyData" mpsParticlesToCsv -case . -time 8
expect "system/particleDict: cannot open" mpsParticleGen -case "$work/none"
expect "unknown option or missing value: '-bogus'" mpsParticleGen -bogus
expect "case directory .* does not exist" mpsOvertoppingFoam -case "$work/none"

[ "$failures" -eq 0 ] && echo "PASS (toolInputs)" || { echo "FAIL: $failures of the tools' inputs"; exit 1; }
