#!/usr/bin/env bash
# The solver refuses a case with a mistake and names file:line:column and what was expected:
#     badInput.sh TUTORIAL_DIR WORK_DIR [WAVE_TUTORIAL_DIR]
# Each check edits (or deletes) one file of a fresh copy and greps the error message. With a wave
# tutorial, also the entries the geometry contradicts: a wave maker's depth, a wave higher than the
# water is deep, a bed that ends short of where the paddle goes back to, a gauge, a probe or a crest outside the domain, a crest on no wall, a damping zone
# beyond the water.
set -uo pipefail
tutorial=$1; work=$2; waveTutorial=${3:-}
. "${MPS_PROJECT_DIR:?}/etc/bashrc"
failures=0

expectError()  # FILE SED_EXPR REGEX
{
    rm -rf "$work"; mkdir -p "$(dirname "$work")"; cp -r "$tutorial" "$work"
    (cd "$work" && ./Allclean && mpsParticleGen -case . > /dev/null) || { echo "FAIL: setup"; failures=$((failures+1)); return; }
    if [ "$2" = delete ]; then rm -f "$work/$1"; else sed -i "$2" "$work/$1"; fi
    output=$(mpsOvertoppingFoam -case "$work" 2>&1); status=$?
    if [ $status -ne 0 ] && grep -qE "$3" <<< "$output"; then
        echo "ok:   $1 [$2] -> $(grep -E "$3" <<< "$output" | head -n 1)"
    else
        echo "FAIL: $1 [$2]: exit status $status, expected /$3/ in:"; echo "$output" | tail -n 5
        failures=$((failures+1))
    fi
}

expectError system/controlDict 's/^maxCo:/maxC0:/' "system/controlDict:[0-9]+:1: unknown keyword 'maxC0'.*did you mean 'maxCo'"
expectError system/controlDict 's/^endTime:.*/endTime: soon/' "system/controlDict:[0-9]+:10: keyword 'endTime': expected a number, found 'soon'"
expectError system/controlDict 's/^endTime:.*/endTime: [1/' "system/controlDict:[0-9]+:[0-9]+: YAML syntax error"
expectError system/controlDict 's/^stopAt:.*/stopAt: endtime/' "system/controlDict:[0-9]+:[0-9]+: .*'stopAt'.*endTime"
expectError system/controlDict 's/^adjustTimeStep:.*/adjustTimeStep: false/; s/^deltaT:.*/deltaT: 0.01/' \
    "system/controlDict:[0-9]+:[0-9]+: keyword 'deltaT': 0.01 s exceeds the Courant limit [0-9.e-]+ s .*adjustTimeStep: true"
expectError system/controlDict 's/^maxAccelerationNumber:.*//; s/^maxCo:.*/maxCo: 0.2\nmaxAccelerationNumber: 0/' \
    "system/controlDict:[0-9]+:[0-9]+: keyword 'maxAccelerationNumber': expected a value in \(0, 1\]"
expectError system/controlDict 's/^maxCo:.*/maxCo: 0.2\nwriteFields: [pressure, freeSurfce]/' \
    "system/controlDict:[0-9]+:[0-9]+: keyword 'writeFields', entry 2: unknown value 'freeSurfce'; did you mean 'freeSurface'"
expectError system/controlDict 's/^maxCo:.*/maxCo: 0.2\nwriteFields: [spray]/' \
    "system/controlDict:[0-9]+:[0-9]+: keyword 'writeFields': field 'spray' is not computed in this case; it needs freeSurface.spray"
expectError system/mpsSchemes 's/laplacian: 3.1/laplacien: 3.1/' "system/mpsSchemes:[0-9]+:[0-9]+: unknown keyword 'laplacien'.*'laplacian'"
expectError system/mpsSolution 's/type: MueLu/type: ILU/' "system/mpsSolution:[0-9]+:[0-9]+: .*'type'.*ILUT"
expectError constant/transportProperties 's/^rho:.*/rho: -1/' "constant/transportProperties:[0-9]+:[0-9]+: .*rho"
expectError constant/g 's/.*//' "constant/g"
expectError system/mpsSchemes delete "system/mpsSchemes: cannot open"
# A scheme preset: a name that is none, and a mistake in an entry that overrides the preset's
expectError system/mpsSchemes 's/^radii:/scheme: wavy\nradii:/' \
    "system/mpsSchemes:[0-9]+:9: keyword 'scheme': unknown scheme 'wavy'; did you mean 'wave'\? valid: \(standard wave\)"
expectError system/mpsSchemes 's/^.*$//; 1s/^$/scheme: wave\nvelocityFilter:\n  viscosity: much/' \
    "system/mpsSchemes:3:14: keyword 'viscosity': expected a number, found 'much'"
# A key given twice: an error naming both places (a parser alone takes one of them silently).
expectError system/mpsSchemes 's/^  beta: 0.97.*/  beta: 0.97\n  beta: 0.9/' \
    "system/mpsSchemes:[0-9]+:3: keyword 'beta' given twice in sub-dictionary 'freeSurface' of system/mpsSchemes: first at system/mpsSchemes:[0-9]+:3"
# A model name that is not registered: the family, the nearest name and the valid ones.
expectError system/mpsSchemes 's/type: minimumPressure/type: minimumPresure/' \
    "system/mpsSchemes:[0-9]+:[0-9]+: keyword 'type': unknown pressure gradient 'minimumPresure'; did you mean 'minimumPressure'\? valid: \(.*plain.*\)"
expectError system/mpsSchemes 's/^regularisation:/collision:/' \
    "system/mpsSchemes:[0-9]+:[0-9]+: keyword 'collision': the collision model is a particle regularisation now"
# The pressure step on the start-of-step positions needs a source that sees the velocity.
expectError system/mpsSchemes 's/^pressurePoisson:/pressurePoisson:\n  configuration: startOfStep/' \
    "system/mpsSchemes:[0-9]+:[0-9]+: keyword 'configuration': startOfStep needs a source that sees the velocity"
expectError system/mpsSchemes 's/^pressurePoisson:/pressurePoisson:\n  configuration: predicted_/' \
    "system/mpsSchemes:[0-9]+:[0-9]+: keyword 'configuration': expected predicted or startOfStep"
expectError 0/particles.vtp delete "0/particles.vtp"

# The particle generator: a spacing that would make more particles than the machine holds is
# refused before anything is allocated, with the estimate.
expectGeneratorError()  # FILE SED_EXPR REGEX
{
    rm -rf "$work"; mkdir -p "$(dirname "$work")"; cp -r "$tutorial" "$work"
    (cd "$work" && ./Allclean) || { echo "FAIL: setup"; failures=$((failures+1)); return; }
    sed -i "$2" "$work/$1"
    output=$(timeout 60 mpsParticleGen -case "$work" 2>&1); status=$?
    if [ $status -eq 1 ] && grep -qE "$3" <<< "$output"; then
        echo "ok:   $1 [$2] -> $(grep -E "$3" <<< "$output" | head -n 1)"
    else
        echo "FAIL: $1 [$2]: exit status $status, expected /$3/ in:"; echo "$output" | tail -n 5
        failures=$((failures+1))
    fi
}
expectGeneratorError system/particleDict 's/^particleSpacing:.*/particleSpacing: 1e-7/' \
    "system/particleDict:[0-9]+:[0-9]+: keyword 'particleSpacing': 1e-07 m would make about [0-9.e+]+ particles, which need about [0-9.e+]+ GiB .* expected a spacing of at least"

# The same, after edits of several files, the particles made after them: REGEX (FILE SED_EXPR)...
expectErrorAfterEdits()
{
    local regex=$1; shift
    local edits="$*"
    rm -rf "$work"; mkdir -p "$(dirname "$work")"; cp -r "$tutorial" "$work"
    (cd "$work" && ./Allclean > /dev/null) || { echo "FAIL: setup"; failures=$((failures+1)); return; }
    while [ $# -ge 2 ]; do sed -i "$2" "$work/$1"; shift 2; done
    mpsParticleGen -case "$work" > /dev/null || { echo "FAIL: mpsParticleGen after [$edits]"; failures=$((failures+1)); return; }
    output=$(mpsOvertoppingFoam -case "$work" 2>&1); status=$?
    if [ $status -ne 0 ] && grep -qE "$regex" <<< "$output"; then
        echo "ok:   [$edits] -> $(grep -E "$regex" <<< "$output" | head -n 1)"
    else
        echo "FAIL: [$edits]: exit status $status, expected /$regex/ in:"; echo "$output" | tail -n 5
        failures=$((failures+1))
    fi
}

if [ -n "$waveTutorial" ]; then
    tutorial=$waveTutorial
    # A bed that ends short of where the paddle goes back to (S/2 = 0.074 m behind the face)
    expectErrorAfterEdits \
        "constant/waveProperties:[0-9]+:[0-9]+: keyword 'paddle': the paddle 'paddle' goes back to x = -0.0[0-9]+ m at t = .* s \(its signal X = -0.0[0-9]+ m\), but the bed under the water ends at x = -0.0[0-9]+ m" \
        system/particleDict 's/\[\[-0.3, 0.4\], \[-0.3, 0\]/[[-0.05, 0.4], [-0.05, 0]/' \
        constant/waveProperties 's/^  waveHeight: 0.04 /  waveHeight: 0.15 /'
    expectError constant/waveProperties 's/^  waterDepth: 0.2 /  waterDepth: 0.3 /' \
        "constant/waveProperties:[0-9]+:[0-9]+: keyword 'waterDepth': 0.3 m, but the water in front of the paddle 'paddle' is 0.2 m deep"
    expectError constant/waveProperties 's/^  waveHeight: 0.04 /  waveHeight: 0.25 /' \
        "constant/waveProperties:[0-9]+:[0-9]+: keyword 'waveHeight': 0.25 m is not less than the water depth \(waterDepth: 0.2 m\)"
    expectError system/controlDict 's/^    x: \[1.0, /    x: [1.0, 99, /' \
        "system/controlDict:[0-9]+:[0-9]+: keyword 'x', entry 2: x = 99 m is outside the domain, which spans x = .* m \(system/particleDict\)"
    expectError system/controlDict 's/^functions:/functions:\n  wall:\n    type: pressureProbes\n    points: [[1, 0.1], [1, 9]]/' \
        "system/controlDict:[0-9]+:[0-9]+: keyword 'points', entry 2: \(1 9\) m is outside the domain box"
    expectError system/controlDict 's/^functions:/functions:\n  over:\n    type: overtopping\n    crest: [99, 0.3]/' \
        "system/controlDict:[0-9]+:[0-9]+: keyword 'crest': \(99 0.3\) m is outside the domain box"
    expectError system/controlDict 's/^functions:/functions:\n  over:\n    type: overtopping\n    crest: [3, 0.3]/' \
        "system/controlDict:[0-9]+:[0-9]+: keyword 'crest': \(3 0.3\) m is .* l0 from the nearest wall particle; the wall under it has its top particle at y = .*; expected the landward edge of a structure's crest"
    expectError constant/waveProperties 's/^  start: 4.0 /  start: 40 /; s/^  end: 5.5 /  end: 45 /' \
        "constant/waveProperties:[0-9]+:[0-9]+: keyword 'start': the damping zone \[40, 45\] m holds no water: the water spans x = .* m at the start"
fi

echo "badInput: $failures failure(s)"
[ $failures -eq 0 ]
