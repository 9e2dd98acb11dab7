#!/usr/bin/env bash
# The numerical damping of a standing wave: a closed tank one wavelength long (1.2 m, still water
# 0.2 m, l0 = 0.01 m, kh = 1.047, T = 0.992 s by linear theory) starts at rest with its surface at
# 0.2 + a cos(k x), a = 0.02 m, and runs 6 s. Copies of tutorials/waveFlume (its solver, no wave maker,
# no damping zone) on the standard scheme (benchmarks/modules/standardScheme; variant waveFlumeTutorial:
# the tutorial's own schemes), one option changed at a time, as benchmarks/waveDampingVariants.sh
# does for the flume, but at a fifth of the cost (about 2 minutes a variant on one core). Prints, per
# variant, the amplitude of the cos(k x) mode at t = 0 (as the gauges read the particle layout, laid
# by volume: `surface: volume` in system/particleDict) and
# in each period (24 gauges, a least-squares fit at the wave period), the loss a period (the
# geometric mean of the five ratios of successive periods, (a6/a1)^(1/5)) and the same counted from
# t = 0 to the middle of the sixth period ((a6/a(0))^(1/5.5)), first period included, the kinetic
# energy at the end and the change of K + P since the start, also split into the changes of the
# free-surface particles and of those below (the energy function object's byClass): the tank has
# no wave maker, so any rise of the energy comes from the numerics (doc/waves.md).
#     benchmarks/standingWave.sh [WORK_DIR=run/standingWave] [NAME...]
# With STANDING_WAVE_CHECK="MODE LOSS" it is also a check (the validation test
# regression.standingWave): exit 1 if a variant's mode at t = 0 is further than MODE (a fraction)
# from the amplitude asked, or it loses more than LOSS a period counted from t = 0.
set -euo pipefail
project=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-run/standingWave}; shift || true
. "$project/etc/bashrc"
. "$project/etc/setEntries"   # expandScheme: the scheme written out, for the variants' seds

variant()  # NAME AMPLITUDE SED_ON_mpsSchemes SED_ON_controlDict [SED_ON_mpsSolution]
{
    local dir="$work/$1"
    rm -rf "$dir"; mkdir -p "$work"; cp -r "$project/tutorials/waveFlume" "$dir"
    expandScheme "$dir" || exit 1
    # The standard scheme unless the variant keeps the tutorial's own (doc/waves.md)
    [[ "$1" == *waveFlumeTutorial* ]] || cp "$project/benchmarks/modules/standardScheme/system/mpsSchemes" "$dir/system/"
    rm -rf "$dir/constant/waveProperties" "$dir"/[0-9]* "$dir/postProcessing" "$dir"/log.*
    /usr/bin/python3 - "$dir/system/particleDict" "$2" <<'PY'
import sys, math
path, a = sys.argv[1], float(sys.argv[2]); k = 2 * math.pi / 1.2
surface = ', '.join('[%.4f, %.5f]' % (x, 0.2 + a * math.cos(k * x))
                    for x in [1.2 - 0.01 * i for i in range(121)])
open(path, 'w').write(f'''# A closed tank one wavelength long, its surface at 0.2 + {a} cos(2 pi x / 1.2)
particleSpacing: 0.01
origin: [0, 0]
fluid:
  - {{name: water, type: polygon, surface: volume, points: [[0, 0], [1.2, 0], {surface}]}}
walls:
  - {{name: tank, type: polyline, solid: right, points: [[0, 0.4], [0, 0], [1.2, 0], [1.2, 0.4]]}}
domain: {{min: [-0.1, -0.1], max: [1.3, 0.8]}}
''')
PY
    local gauges; gauges=$(/usr/bin/python3 -c "print(', '.join('%.3f' % (0.025 + 0.05 * i) for i in range(24)))")
    sed -i "s/^endTime:.*/endTime: 6/; s/^writeInterval:.*/writeInterval: 3/;
            s/^    x: \[.*/    x: [$gauges]/" "$dir/system/controlDict"
    printf '  energy:\n    type: energy\n    byClass: true\n    writeControl: timeStep\n    writeInterval: 10\n' \
        >> "$dir/system/controlDict"
    # The force on the tank's end wall at x = 1.2 m (test/regression/standingWaveForce.py)
    printf '  wallForce:\n    type: forces\n    wall: tank\n    box: {min: [1.15, 0], max: [1.3, 0.5]}\n    writeControl: timeStep\n    writeInterval: 10\n' \
        >> "$dir/system/controlDict"
    [ -z "$3" ] || sed -i "$3" "$dir/system/mpsSchemes"
    [ -z "$4" ] || sed -i "$4" "$dir/system/controlDict"
    [ -z "${5:-}" ] || sed -i "$5" "$dir/system/mpsSolution"
    (cd "$dir" && ./Allrun > /dev/null) || echo "== $1: the run failed (see $dir/log.*)"
    /usr/bin/python3 - "$dir" "$1" "$2" "${STANDING_WAVE_CHECK:-}" <<'PY' || failed=1
import sys, math, numpy as np
case, name, asked, check = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4].split()
k = 2 * math.pi / 1.2; w = math.sqrt(9.81 * k * math.tanh(k * 0.2)); T = 2 * math.pi / w
x = 0.025 + 0.05 * np.arange(24)
g = np.loadtxt(case + '/postProcessing/gauges/0/surfaceHeight.dat', comments='#')
t = g[:, 0]; mode = (g[:, 1:] - 0.2) @ np.cos(k * x) * 2 / len(x)
amplitudes = []
for n in range(int(t[-1] / T + 1e-9)):
    m = (t >= n * T) & (t < (n + 1) * T)
    A = np.c_[np.cos(w * t[m]), np.sin(w * t[m]), np.ones(m.sum())]
    amplitudes.append(math.hypot(*np.linalg.lstsq(A, mode[m], rcond=None)[0][:2]))
e = np.loadtxt(case + '/postProcessing/energy/0/energy.dat', comments='#')
# Loss a period: the geometric mean of the ratios of successive periods' amplitudes; and counted
# from the amplitude the gauges read at t = 0 (the layout's), to the middle of the last period
loss = 1 - (amplitudes[-1] / amplitudes[0]) ** (1 / (len(amplitudes) - 1)) if len(amplitudes) > 1 else float('nan')
a0 = abs(mode[0])
loss0 = 1 - (amplitudes[-1] / a0) ** (1 / (len(amplitudes) - 0.5)) if amplitudes and a0 > 0 else float('nan')
print('| %s | %.4f | %s | %.1f %% | %.1f %% | %.3f | %+.3f | %+.3f | %+.3f |'
      % (name, a0, ' | '.join('%.4f' % a for a in amplitudes), 100 * loss, 100 * loss0, e[-1, 1], e[-1, 4],
         e[-1, 5], e[-1, 6]))
if check and asked > 0:
    mode_tolerance, loss_tolerance = map(float, check)
    failed = []
    if abs(a0 / asked - 1) > mode_tolerance:
        failed.append('the mode at t = 0 is %.4f m, %+.1f %% from the %.4f m asked' % (a0, 100 * (a0 / asked - 1), asked))
    if not loss0 <= loss_tolerance:
        failed.append('it loses %.1f %% a period from t = 0' % (100 * loss0))
    for message in failed:
        print('%s: %s: not within the tolerance' % (name, message))
    sys.exit(1 if failed else 0)
PY
}

echo "| variant | mode amplitude at t = 0 [m] | period 1 | 2 | 3 | 4 | 5 | 6 | loss a period | from t = 0 | kinetic energy at 6 s [J/m] | K + P change [J/m] | at the surface | below it |"
# want NAME: is the variant asked for (all when none is named)? Each name it is asked about is a
# variant of the script; a name asked for that is none of them is an error at the end.
variants=()
failed=0
want() { variants+=("$1"); [ ${#names[@]} -eq 0 ] || [[ " ${names[*]} " == *" $1 "* ]]; }
names=("$@")
# standard: the standard scheme (tutorials/waveFlume before the wave scheme); waveFlumeTutorial: the tutorial as it is
want standard && variant standard 0.02 "" ""
want waveFlumeTutorial && variant waveFlumeTutorial 0.02 "" ""
# The same at 1.5 l0, where the rows of a lattice would cut the mode by a fifth
want waveFlumeTutorial-a0.015 && variant waveFlumeTutorial-a0.015 0.015 "" ""
want stillWater && variant stillWater 0 "" ""
want maxDeltaT5e-4 && variant maxDeltaT5e-4 0.02 "" 's/^maxDeltaT:.*/maxDeltaT: 5e-4/'
want maxDeltaT2.5e-4 && variant maxDeltaT2.5e-4 0.02 "" 's/^maxDeltaT:.*/maxDeltaT: 2.5e-4/'
want noCollision && variant noCollision 0.02 's/type: collision/type: none/' ""
want beta0.93 && variant beta0.93 0.02 's/beta: 0.97/beta: 0.93/' ""
want relaxation0.05 && variant relaxation0.05 0.02 's/relaxation: 0.2 /relaxation: 0.05 /' ""
want negativePressureKept && variant negativePressureKept 0.02 's/clipNegativePressure: true/clipNegativePressure: false/' ""
# The consistent gradient (p_j - p_i), kept apart at short range by the collision model only
want plainGradientCollision0.85 && variant plainGradientCollision0.85 0.02 's/type: minimumPressure/type: plain/; s/distance: 0.5 /distance: 0.85 /' ""
want plainGradientCollision0.85-restitution1 && variant plainGradientCollision0.85-restitution1 0.02 's/type: minimumPressure/type: plain/; s/distance: 0.5 /distance: 0.85 /; s/restitution: 0.2/restitution: 1.0/' ""
want plainGradientCollision0.85-relaxation0.05 && variant plainGradientCollision0.85-relaxation0.05 0.02 's/type: minimumPressure/type: plain/; s/distance: 0.5 /distance: 0.85 /; s/relaxation: 0.2 /relaxation: 0.05 /' ""
want plainGradient && variant plainGradient 0.02 's/type: minimumPressure/type: plain/' ""
# The momentum-conserving pair form p_i + p_j (gradient type pairSum)
want pairSumGradient && variant pairSumGradient 0.02 's/type: minimumPressure/type: pairSum/' ""
want stillWater-pairSumGradient && variant stillWater-pairSumGradient 0 's/type: minimumPressure/type: pairSum/' ""
# Still water: where the kinetic energy and the rise of K + P come from
want stillWater-beta0.90 && variant stillWater-beta0.90 0 's/beta: 0.97/beta: 0.90/' ""
want stillWater-noCollision && variant stillWater-noCollision 0 's/type: collision/type: none/' ""
want stillWater-relaxation0.05 && variant stillWater-relaxation0.05 0 's/relaxation: 0.2 /relaxation: 0.05 /' ""
want stillWater-negativePressureKept && variant stillWater-negativePressureKept 0 's/clipNegativePressure: true/clipNegativePressure: false/' ""
want stillWater-maxDeltaT2.5e-4 && variant stillWater-maxDeltaT2.5e-4 0 "" 's/^maxDeltaT:.*/maxDeltaT: 2.5e-4/'
want stillWater-laplacian2.1 && variant stillWater-laplacian2.1 0 's/laplacian: 3.1/laplacian: 2.1/' ""
# The pressure step on the start-of-step positions (pressurePoisson.configuration: startOfStep,
# which needs a source that sees u*: the mixed one), with the gradient forms and regularisations
mixed='s/source: numberDensity/source: mixed/; s/relaxation: 0.2 .*/mixedWeight: 0.01/'
sos="s/^  source: numberDensity.*/  configuration: startOfStep\\n  source: mixed/; s/relaxation: 0.2 .*/mixedWeight: 0.01/"
shift='s/type: collision .*/type: shifting/; s/distance: 0.5 .*/coefficient: 2/; /restitution: 0.2/d'
corrected='s/type: minimumPressure/type: corrected/'
want mixed && variant mixed 0.02 "$mixed" ""
want startOfStep && variant startOfStep 0.02 "$sos" ""
want startOfStep-pairSum && variant startOfStep-pairSum 0.02 "$sos; s/type: minimumPressure/type: pairSum/" ""
want startOfStep-plain-shifting && variant startOfStep-plain-shifting 0.02 "$sos; $shift; s/type: minimumPressure/type: plain/" ""
want startOfStep-pairSum-shifting && variant startOfStep-pairSum-shifting 0.02 "$sos; $shift; s/type: minimumPressure/type: pairSum/" ""
want plain-shifting && variant plain-shifting 0.02 "$shift; s/type: minimumPressure/type: plain/" ""
want stillWater-plain-shifting && variant stillWater-plain-shifting 0 "$shift; s/type: minimumPressure/type: plain/" ""
# The corrected gradient (gradient.type: corrected), kept apart by collisions at 0.85 l0
want corrected-collision0.85 && variant corrected-collision0.85 0.02 "$corrected; s/distance: 0.5 /distance: 0.85 /" ""
want startOfStep-corrected-collision0.85 && variant startOfStep-corrected-collision0.85 0.02 "$sos; $corrected; s/distance: 0.5 /distance: 0.85 /" ""
want stillWater-startOfStep-corrected-collision0.85 && variant stillWater-startOfStep-corrected-collision0.85 0 "$sos; $corrected; s/distance: 0.5 /distance: 0.85 /" ""
want startOfStep-corrected-shifting && variant startOfStep-corrected-shifting 0.02 "$sos; $corrected; $shift" ""
want startOfStep-corrected-collision0.85-maxDeltaT2.5e-4 && variant startOfStep-corrected-collision0.85-maxDeltaT2.5e-4 0.02 "$sos; $corrected; s/distance: 0.5 /distance: 0.85 /" 's/^maxDeltaT:.*/maxDeltaT: 2.5e-4/'
want startOfStep-corrected-collision0.85-restitution1 && variant startOfStep-corrected-collision0.85-restitution1 0.02 "$sos; $corrected; s/distance: 0.5 /distance: 0.85 /; s/restitution: 0.2/restitution: 1.0/" ""
want startOfStep-corrected-collision0.7 && variant startOfStep-corrected-collision0.7 0.02 "$sos; $corrected; s/distance: 0.5 /distance: 0.7 /" ""
new="$sos; $corrected; s/distance: 0.5 /distance: 0.85 /"
want stillWater-startOfStep-corrected-collision0.85-beta0.90 && variant stillWater-startOfStep-corrected-collision0.85-beta0.90 0 "$new; s/beta: 0.97/beta: 0.90/" ""
want startOfStep-corrected-collision0.85-beta0.90 && variant startOfStep-corrected-collision0.85-beta0.90 0.02 "$new; s/beta: 0.97/beta: 0.90/" ""
want stillWater-startOfStep-corrected-collision0.85-mixedWeight0.05 && variant stillWater-startOfStep-corrected-collision0.85-mixedWeight0.05 0 "$new; s/mixedWeight: 0.01/mixedWeight: 0.05/" ""
want startOfStep-corrected-collision0.85-mixedWeight0.05 && variant startOfStep-corrected-collision0.85-mixedWeight0.05 0.02 "$new; s/mixedWeight: 0.01/mixedWeight: 0.05/" ""
want stillWater-startOfStep-corrected-collision0.85-negativePressureKept && variant stillWater-startOfStep-corrected-collision0.85-negativePressureKept 0 "$new; s/clipNegativePressure: true/clipNegativePressure: false/" ""
want startOfStep-corrected-collision0.85-maxDeltaT5e-4 && variant startOfStep-corrected-collision0.85-maxDeltaT5e-4 0.02 "$new" 's/^maxDeltaT:.*/maxDeltaT: 5e-4/'
want stillWater-startOfStep-corrected-collision0.85-mixedWeight0.003 && variant stillWater-startOfStep-corrected-collision0.85-mixedWeight0.003 0 "$new; s/mixedWeight: 0.01/mixedWeight: 0.003/" ""
want startOfStep-corrected-collision0.85-negativePressureKept && variant startOfStep-corrected-collision0.85-negativePressureKept 0.02 "$new; s/clipNegativePressure: true/clipNegativePressure: false/" ""
# ... with the corrected divergence in the mixed source (exact for a linear u on truncated stencils)
want startOfStep-corrected-collision0.85-correctedDivergence && variant startOfStep-corrected-collision0.85-correctedDivergence 0.02 "$new; s/mixedWeight: 0.01/mixedWeight: 0.01\\n  divergence: corrected/" ""
want stillWater-startOfStep-corrected-collision0.85-correctedDivergence && variant stillWater-startOfStep-corrected-collision0.85-correctedDivergence 0 "$new; s/mixedWeight: 0.01/mixedWeight: 0.01\\n  divergence: corrected/" ""
# Shifting in place of the collisions: a constant diffusion D = A l0^2 a step (as in delta+-SPH),
# and at the surface along it only (the free-surface correction of Lind et al. 2012 and
# Khayyer et al. 2017's optimised shifting)
ops() { echo "$sos; $corrected; s/type: collision .*/type: shifting\\n  diffusion: constant\\n  surface: ${2:-tangential}/; s/distance: 0.5 .*/coefficient: $1/; /restitution: 0.2/d"; }
neg='s/clipNegativePressure: true/clipNegativePressure: false/'
# ... and collisions first, at the distance given in l0 (the shifting model's `collision` entry)
guard() { echo "s/^  coefficient: \\(.*\\)/  coefficient: \\1\\n  collision: {distance: $1, restitution: 0.2}/"; }
for A in 0.02 0.05 0.1 0.2 0.4; do
    for surface in tangential inward fixed; do
        name=startOfStep-corrected-ops$A; [ $surface = tangential ] || name=$name-$surface
        want $name && variant $name 0.02 "$(ops $A $surface)" ""
        want stillWater-$name && variant stillWater-$name 0 "$(ops $A $surface)" ""
        want $name-negativePressureKept && variant $name-negativePressureKept 0.02 "$(ops $A $surface); $neg" ""
        want stillWater-$name-negativePressureKept && variant stillWater-$name-negativePressureKept 0 "$(ops $A $surface); $neg" ""
        want stillWater-$name-beta0.90 && variant stillWater-$name-beta0.90 0 "$(ops $A $surface); s/beta: 0.97/beta: 0.90/" ""
        want stillWater-$name-mixedWeight0.003 && variant stillWater-$name-mixedWeight0.003 0 "$(ops $A $surface); s/mixedWeight: 0.01/mixedWeight: 0.003/" ""
        for guard in 0.5 0.7 0.85; do
            want $name-guard$guard && variant $name-guard$guard 0.02 "$(ops $A $surface); $(guard $guard)" ""
            want stillWater-$name-guard$guard && variant stillWater-$name-guard$guard 0 "$(ops $A $surface); $(guard $guard)" ""
            for beta in 0.90 0.93; do
                want stillWater-$name-guard$guard-beta$beta && variant stillWater-$name-guard$guard-beta$beta 0 "$(ops $A $surface); $(guard $guard); s/beta: 0.97/beta: $beta/" ""
                want $name-guard$guard-beta$beta && variant $name-guard$guard-beta$beta 0.02 "$(ops $A $surface); $(guard $guard); s/beta: 0.97/beta: $beta/" ""
            done
            for dt in 5e-4 2.5e-4; do
                want $name-guard$guard-maxDeltaT$dt && variant $name-guard$guard-maxDeltaT$dt 0.02 "$(ops $A $surface); $(guard $guard)" "s/^maxDeltaT:.*/maxDeltaT: $dt/"
            done
        done
        for dt in 5e-4 2.5e-4; do
            want $name-maxDeltaT$dt && variant $name-maxDeltaT$dt 0.02 "$(ops $A $surface)" "s/^maxDeltaT:.*/maxDeltaT: $dt/"
        done
    done
done
# Lind's velocity-scaled shifting in the bulk (D = A l0 |u| dt), collisions at 0.85 l0 first
lind() { echo "$sos; $corrected; s/type: collision .*/type: shifting/; s/distance: 0.5 .*/coefficient: $1/; /restitution: 0.2$/d; $(guard 0.85)"; }
for A in 2 10; do
    want startOfStep-corrected-lind$A-guard0.85 && variant startOfStep-corrected-lind$A-guard0.85 0.02 "$(lind $A)" ""
    want stillWater-startOfStep-corrected-lind$A-guard0.85 && variant stillWater-startOfStep-corrected-lind$A-guard0.85 0 "$(lind $A)" ""
done
# The density feedback at a step-independent rate: mixedWeight scaled with dt^2 (the feedback's
# stiffness g/dt^2 fixed) or with dt (the fraction of the error corrected a second, g/dt, fixed)
guarded="$(ops 0.1 fixed); $(guard 0.85)"
for pair in 5e-4:0.0025 2.5e-4:0.000625 5e-4:0.005 2.5e-4:0.0025; do
    dt=${pair%:*} weight=${pair#*:}
    for prefix in "" stillWater-; do
        name=${prefix}startOfStep-corrected-ops0.1-fixed-guard0.85-maxDeltaT$dt-mixedWeight$weight
        want $name && variant $name "$([ -z "$prefix" ] && echo 0.02 || echo 0)" "$guarded; s/mixedWeight: 0.01/mixedWeight: $weight/" "s/^maxDeltaT:.*/maxDeltaT: $dt/"
        want $name-beta0.93 && variant $name-beta0.93 "$([ -z "$prefix" ] && echo 0.02 || echo 0)" "$guarded; s/mixedWeight: 0.01/mixedWeight: $weight/; s/beta: 0.97/beta: 0.93/" "s/^maxDeltaT:.*/maxDeltaT: $dt/"
    done
done
# The tutorial's own scheme (shifting, g = dt / 0.1 s), still water, at dt0/2 and dt0/4, and with
# p = 0 only where an auxiliary cell is empty (freeSurface.dirichlet: emptyCell; -emptyCellD: cells
# of side D l0), the flags' hysteresis (-releaseR: a flagged particle stays flagged until n* >= R n0),
# the conservative pair form of the gradient, p_i + p_j, in place of the corrected one (-pairSum),
# the negative pressures kept (-negativePressureKept),
# the shift's velocity correction (-correctVelocity),
# N defect corrections of the projection towards the divergence of the gradient (-defectN; -defect0
# reports the divergence the projection leaves, and changes nothing; -pairSum-defectN with the pair
# form, the negative adjoint of the source's divergence: towards an orthogonal projection), the mixed
# source's MPS divergence in place of the corrected one (-standardDivergence: the earlier
# tutorial), the least-squares Laplacian in the PPE and the viscosity, solved by GMRES
# (-leastSquares; -leastSquares-defect0 with the report), the tutorial's velocity filter at another
# nu_f [m^2/s] (-filterNU: -filter1e-4 ...), or without it (-noFilter),
# or with the walls in its fit at the mirrored velocity (-slipWalls) or at the particle's own
# (-zeroGradientWalls), the mixed source's density feedback at another time scale tau [s]
# (-mixedTimeScaleTAU: -mixedTimeScale1 ...); and each other part of the scheme changed alone: the
# pressure step on the predicted positions (-predicted), the minimum-pressure gradient
# (-minimumPressure), the MPS divergence in the source with the filter kept (-mpsDivergence), the
# collision distance D l0 (-collisionD), no compressibility (-incompressible), the Laplacian's
# radius R l0 (-laplacianRadiusR)
emptyCell() { echo "s/^  beta: 0.97/  beta: 0.97\\n  dirichlet: emptyCell\\n  cellSize: $1/"; }
standardDivergence='s/^  divergence: corrected .*/  divergence: standard/'
defect() { echo "s/^  clipNegativePressure: true/  defectCorrections: $1\\n  clipNegativePressure: true/"; }
correctVelocity='s/^  coefficient: 0.1 /  correctVelocity: true\n  coefficient: 0.1 /'
leastSquares='s/^  laplacian: 3.1$/  laplacian: 3.1\nlaplacian:\n  type: leastSquares/'
gmres='s/^    solver: CG .*/    solver: GMRES/'
filter() { echo "s/^  viscosity: 1e-3 .*/  viscosity: $1/"; }
noFilter='/^velocityFilter:/,/^  viscosity:/d'
slipWalls='s/^  viscosity: 1e-3 .*/  viscosity: 1e-3\n  walls: slip/'
zeroGradientWalls='s/^  viscosity: 1e-3 .*/  viscosity: 1e-3\n  walls: zeroGradient/'
# The shifting out, the collisions (0.85 l0, restitution 0.2) alone
noShift='/^regularisation:/,/^  collision:/c\
regularisation:\
  type: collision\
  distance: 0.85\
  restitution: 0.2'
biLaplacian() { echo "s/^  viscosity: 1e-3 .*/  viscosity: ${1:-1e-3}\\n  power: 2/"; }
for prefix in "" stillWater-; do
    a=$([ -z "$prefix" ] && echo 0.02 || echo 0)
    for option in "" -emptyCell -emptyCell1.5 -emptyCell2 -release0.98 -release0.99 -release1.0 -pairSum -negativePressureKept -defect0 -defect1 -defect2 -defect4 -pairSum-defect2 -standardDivergence -leastSquares -leastSquares-defect0 -filter1e-4 -filter3e-4 -filter2e-3 -filter3e-3 -noFilter -slipWalls -zeroGradientWalls -biLaplacian -biLaplacian1e-4 -biLaplacian3e-4 -noShift -beta0.90 -inward -mixedTimeScale0.3 -mixedTimeScale1 -mixedTimeScale3 -shift0.02 -shift0.05 -shift0.2 -predicted -minimumPressure -mpsDivergence -collision0.7 -collision0.95 -incompressible -laplacianRadius2.1; do
        for velocity in "" -correctVelocity; do
            solver=""
            case $option in
                "") edit="" ;;
                -leastSquares) edit=$leastSquares solver=$gmres ;;
                -filter*) edit=$(filter "${option#-filter}") ;;
                -biLaplacian*) edit=$(biLaplacian "${option#-biLaplacian}") ;;
                -noShift) edit=$noShift ;;
                -noFilter) edit=$noFilter ;;
                -slipWalls) edit=$slipWalls ;;
                -zeroGradientWalls) edit=$zeroGradientWalls ;;
                -beta0.90) edit="s/^  beta: 0.97/  beta: 0.90/" ;;
                -inward) edit="s/^  surface: fixed /  surface: inward /" ;;
                -mixedTimeScale*) edit="s/^  mixedTimeScale: 0.1 /  mixedTimeScale: ${option#-mixedTimeScale} /" ;;
                -shift*) edit="s/^  coefficient: 0.1 /  coefficient: ${option#-shift} /" ;;
                -leastSquares-defect*) edit="$leastSquares; $(defect "${option#-leastSquares-defect}")" solver=$gmres ;;
                -release*) edit="s/^  beta: 0.97/  beta: 0.97\\n  release: ${option#-release}/" ;;
                -pairSum) edit="s/^  type: corrected .*/  type: pairSum/" ;;
                -minimumPressure) edit="s/^  type: corrected .*/  type: minimumPressure/" ;;
                -predicted) edit="s/^  configuration: startOfStep .*/  configuration: predicted/" ;;
                -mpsDivergence) edit=$standardDivergence ;;
                -collision*) edit="s/distance: 0.85,/distance: ${option#-collision},/" ;;
                -incompressible) edit="s/^  compressibility: 0.45e-9 .*/  compressibility: 0/" ;;
                -laplacianRadius*) edit="s/^  laplacian: 3.1\$/  laplacian: ${option#-laplacianRadius}/" ;;
                -negativePressureKept) edit="s/clipNegativePressure: true/clipNegativePressure: false/" ;;
                -pairSum-defect*) edit="s/^  type: corrected .*/  type: pairSum/; $(defect "${option#-pairSum-defect}")" ;;
                -standardDivergence) edit="$standardDivergence; $noFilter" ;;
                -defect*) edit=$(defect "${option#-defect}") ;;
                -emptyCell) edit=$(emptyCell 1.0) ;;
                *) edit=$(emptyCell "${option#-emptyCell}") ;;
            esac
            [ -z "$velocity" ] || edit="$edit${edit:+; }$correctVelocity"
            name=${prefix}waveFlumeTutorial$option$velocity
            [ -z "$prefix$option$velocity" ] || { want $name && variant $name $a "$edit" "" "$solver"; }
            # ... at dt0/2 and dt0/4, and with the shift a step scaled with dt (A = 0.1 dt / 1e-3 s:
            # the same diffusion a second)
            for pair in 5e-4:0.05 2.5e-4:0.025; do
                dt=${pair%:*} A=${pair#*:}
                want $name-maxDeltaT$dt && variant $name-maxDeltaT$dt $a "$edit" "s/^maxDeltaT:.*/maxDeltaT: $dt/" "$solver"
                want $name-maxDeltaT$dt-shift$A && variant $name-maxDeltaT$dt-shift$A $a "$edit${edit:+; }s/coefficient: 0.1 /coefficient: $A /" "s/^maxDeltaT:.*/maxDeltaT: $dt/" "$solver"
            done
        done
    done
done
# The same physics to the solver's tolerance: how far one run's loss a period is from another's
# (the PPE tolerances of benchmarks/flumeEnsemble.sh's members)
# (and of the tutorial's scheme with the MPS divergence in the mixed source)
# (and without the velocity filter; -standardDivergence is without it too;
# and with the filter at another nu_f, or with slip walls)
for scheme in "" -standardDivergence -noFilter -filter2e-3 -filter3e-3 -slipWalls -zeroGradientWalls; do
    case $scheme in
        "") edit="" ;;
        -slipWalls) edit=$slipWalls ;;
        -zeroGradientWalls) edit=$zeroGradientWalls ;;
        -standardDivergence) edit="$standardDivergence; $noFilter" ;;
        -filter*) edit=$(filter "${scheme#-filter}") ;;
        *) edit=$noFilter ;;
    esac
    for prefix in "" stillWater-; do
        a=$([ -z "$prefix" ] && echo 0.02 || echo 0)
        for tolerance in 0.8e-8 1.25e-8; do
            name=${prefix}waveFlumeTutorial$scheme
            member="s/^    tolerance: .*/    tolerance: $tolerance/"
            want $name-tolerance$tolerance && variant $name-tolerance$tolerance $a "$edit" "" "$member"
            for dt in 5e-4 2.5e-4; do
                want $name-maxDeltaT$dt-tolerance$tolerance && variant $name-maxDeltaT$dt-tolerance$tolerance $a "$edit" "s/^maxDeltaT:.*/maxDeltaT: $dt/" "$member"
            done
        done
    done
done
for n in "${names[@]}"; do
    [[ " ${variants[*]} " == *" $n "* ]] || { echo "$(basename "$0"): no variant '$n' (the names are in the script)" >&2; exit 1; }
done
exit $failed
