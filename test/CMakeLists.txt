# Unit tests (GoogleTest, label `unit`) and regression runs of the tutorials (label `regression`).
find_package(GTest REQUIRED)

add_executable(unitTests
  unit/main.C
  unit/latticeConstantsTest.C
  unit/operatorsTest.C
  unit/poissonSystemTest.C
  unit/pressureSolverTest.C
  unit/memoryUsageTest.C
  unit/parallelTest.C
  unit/dictionaryTest.C
  unit/particleFileTest.C
  unit/fieldRegistryTest.C
  unit/modelFamiliesTest.C
  unit/pairSumGradientTest.C
  unit/regularisedOperatorsTest.C
  unit/leastSquaresLaplacianTest.C
  unit/velocityFilterTest.C
  unit/neighbourListTest.C
  unit/surfaceTensionTest.C
  unit/auxiliaryCellTest.C
  unit/waveMakerTest.C
  unit/irregularSeaTest.C
  unit/activeAbsorptionTest.C
  unit/functionObjectsTest.C
  unit/particleGeneratorTest.C
)
target_link_libraries(unitTests PRIVATE mpsPressure GTest::gtest)
target_compile_definitions(unitTests PRIVATE MPS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MPS_DOC_DIR="${PROJECT_SOURCE_DIR}/doc")
set_target_properties(unitTests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
include(GoogleTest)
gtest_discover_tests(unitTests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Regression: the tutorials run as a user runs them (copied, Allrun), then checked.
foreach(checker damBreakFront hydrostaticPressure compareStates compareRuns droplet surfaceLayers surfaceDepth waveHeight)
  add_executable(${checker} regression/${checker}.C)
  target_link_libraries(${checker} PRIVATE mps::core)
  set_target_properties(${checker} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

# The wave-height checker on a synthetic steep wave (test/data/waveHeight: H1 = 0.04 m, T = 1 s,
# second and third harmonics of amplitudes 2.5 and 3 mm): the first harmonic is found to 0.1 %, and
# the period by the fit, while the zero up-crossing height holds the third harmonic (+15 %).
add_test(NAME unit.waveHeight.firstHarmonic
  COMMAND waveHeight ${CMAKE_CURRENT_SOURCE_DIR}/data/waveHeight 2 5 8 0.04 1.0 0.001 0.001 firstHarmonic)
add_test(NAME unit.waveHeight.fittedPeriod
  COMMAND waveHeight ${CMAKE_CURRENT_SOURCE_DIR}/data/waveHeight 2 5 8 0.04 1.03 0.001 0.02 firstHarmonic)
add_test(NAME unit.waveHeight.zeroUpCrossingHoldsHarmonics
  COMMAND waveHeight ${CMAKE_CURRENT_SOURCE_DIR}/data/waveHeight 2 5 8 0.04 1.0 0.10 0.02 zeroUpCrossing)
set_tests_properties(unit.waveHeight.fittedPeriod PROPERTIES PASS_REGULAR_EXPRESSION "H1 0.04 m .*\\(-2.9[0-9]* %\\); H1.*FAIL \\(firstHarmonic\\)")
set_tests_properties(unit.waveHeight.zeroUpCrossingHoldsHarmonics PROPERTIES PASS_REGULAR_EXPRESSION "mean height 0.046[0-9]* m.*FAIL \\(zeroUpCrossing\\)")
# ... and on an incident wave with a reflected one of R = 0.3 in phase at x = 2.42 m (test/data/incidentWave,
# nine gauges, H_I = 0.04 m, T = 1 s, a bound second harmonic): the gauge array finds the incident
# height to 0.1 %, where the one gauge's first harmonic is 30 % high.
add_test(NAME unit.waveHeight.incidentWave
  COMMAND waveHeight ${CMAKE_CURRENT_SOURCE_DIR}/data/incidentWave 2.42 1 5 0.04 1.0 0.001 0.001 incidentWave)
add_test(NAME unit.waveHeight.reflectionMisleadsOneGauge
  COMMAND waveHeight ${CMAKE_CURRENT_SOURCE_DIR}/data/incidentWave 2.42 1 5 0.04 1.0 0.05 0.02 firstHarmonic)
set_tests_properties(unit.waveHeight.incidentWave PROPERTIES PASS_REGULAR_EXPRESSION "H_R 0.012[0-9]* m \\(R 0.3[0-9]*\\).*PASS \\(incidentWave\\)")
set_tests_properties(unit.waveHeight.reflectionMisleadsOneGauge PROPERTIES PASS_REGULAR_EXPRESSION "H1 0.052 m \\(30 %\\).*FAIL \\(firstHarmonic\\)")
set_tests_properties(unit.waveHeight.firstHarmonic unit.waveHeight.fittedPeriod unit.waveHeight.zeroUpCrossingHoldsHarmonics
  unit.waveHeight.incidentWave unit.waveHeight.reflectionMisleadsOneGauge
  PROPERTIES LABELS unit)

# The developer guide's table of model families names what the solver registers (-listModels)
add_test(NAME unit.modelTable
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/modelTableCheck.py
    $<TARGET_FILE:mpsOvertoppingFoam> ${PROJECT_SOURCE_DIR}/doc/developerGuide.md)
set_tests_properties(unit.modelTable PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "PASS \\(modelTable\\)"
  FAIL_REGULAR_EXPRESSION "FAIL")

# The project speaks of itself alone: no word for a sitting of work, no issue by number, no file outside the
# repository in any tracked file (test/regression/selfContained.sh)
add_test(NAME unit.selfContained COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/selfContained.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(unit.selfContained PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "PASS \\(selfContained\\)")

# The option lists in the dictionaries' comments (`type: plain  # plain | corrected | ...`) name what
# the solver takes: a family's registered models, or the `valid:` of a value it refuses
add_test(NAME unit.dictionaryComments
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/dictionaryComments.py
    $<TARGET_FILE:mpsOvertoppingFoam> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/runs/dictionaryComments)
set_tests_properties(unit.dictionaryComments PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "PASS \\(dictionaryComments\\)")

# mpsWaveAnalysis (applications/utilities/mpsWaveAnalysis): on the regular record above it finds R =
# 0.3 within 0.02; on synthetic JONSWAP seas with and without a reflected sea of R = 0.4 it finds R,
# the incident Hm0, each gauge's Hm0 and H1/3 as linear theory has them (test/regression/waveAnalysisCheck.py).
add_test(NAME unit.mpsWaveAnalysis.regularReflection
  COMMAND ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/mpsWaveAnalysis ${CMAKE_CURRENT_SOURCE_DIR}/data/incidentWave -start 1 -end 5
    -reflection 2.02,2.22,2.42 -output ${CMAKE_CURRENT_BINARY_DIR}/waveAnalysis/regularReflection)
set_tests_properties(unit.mpsWaveAnalysis.regularReflection PROPERTIES
  PASS_REGULAR_EXPRESSION "Hm0_I = 0\\.056[0-9]* m.* R = 0\\.(2[89]|3[01])")
add_test(NAME unit.mpsWaveAnalysis.syntheticSeas
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/waveAnalysisCheck.py
    ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/mpsWaveAnalysis ${CMAKE_CURRENT_BINARY_DIR}/waveAnalysis/syntheticSeas)
set_tests_properties(unit.mpsWaveAnalysis.syntheticSeas PROPERTIES PASS_REGULAR_EXPRESSION "PASS \\(waveAnalysis\\)"
  FAIL_REGULAR_EXPRESSION "FAIL")
set_tests_properties(unit.mpsWaveAnalysis.regularReflection unit.mpsWaveAnalysis.syntheticSeas PROPERTIES LABELS unit)

set(tutorials ${PROJECT_SOURCE_DIR}/tutorials)
set(runs ${CMAKE_CURRENT_BINARY_DIR}/runs)
set(scripts ${CMAKE_CURRENT_SOURCE_DIR}/regression)

# regression_test(NAME COMMAND...): one test with label `regression`, run with the project on PATH.
function(regression_test name)
  add_test(NAME regression.${name} COMMAND ${ARGN})
  set_tests_properties(regression.${name} PROPERTIES LABELS regression
    ENVIRONMENT "MPS_PROJECT_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

# tutorial_test(CASE TUTORIAL CHECK [OVERRIDES key value...] COMMAND checker args...):
# regression.CASE.run copies and runs the tutorial into runs/CASE (controlDict or mpsSchemes.KEY
# entries overridden, see regression/runTutorial.sh); regression.CASE.CHECK checks the result.
function(tutorial_test case tutorial check)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "" "OVERRIDES;COMMAND")
  regression_test(${case}.run ${scripts}/runTutorial.sh ${tutorials}/${tutorial} ${runs}/${case} ${arg_OVERRIDES})
  regression_test(${case}.${check} ${arg_COMMAND})
  set_tests_properties(regression.${case}.run PROPERTIES FIXTURES_SETUP ${case})
  set_tests_properties(regression.${case}.${check} PROPERTIES FIXTURES_REQUIRED ${case})
endfunction()

tutorial_test(damBreak damBreak front
  COMMAND damBreakFront ${runs}/damBreak ${CMAKE_CURRENT_SOURCE_DIR}/data/koshizuka_oka_1996_front.csv 0.175 0.10)
tutorial_test(hydrostatic hydrostatic pressure COMMAND hydrostaticPressure ${runs}/hydrostatic 1.0 0.05)
# The force on the tank's right wall (the forces function object) against rho g h^2 / 2, and its
# moment about the wall's foot against -rho g h^3 / 6, each a mean over [0.5, 2] s within 5 %
regression_test(hydrostatic.wallForce /usr/bin/python3 ${scripts}/wallForce.py ${runs}/hydrostatic wallForce
  0.5 2.0 306.5625 0.05 -25.546875)
set_tests_properties(regression.hydrostatic.wallForce PROPERTIES FIXTURES_REQUIRED hydrostatic)

# Over several MPI ranks (doc/parallel.md): the dam break and the hydrostatic tank on 1, 2 and 4 ranks
# (4 oversubscribe 2 cores) against the serial runs above, at every written time: every particle
# once; the dam break's front within 0.5 % to the end, the tank's bottom pressure within 0.5 % to
# 0.5 s (after which its noise parts two serial runs as well: compareRuns.C).
foreach(ranks 1 2 4)
  regression_test(parallelDamBreak.np${ranks} ${scripts}/parallel.sh ${tutorials}/damBreak ${runs}/parallelDamBreak${ranks}
    ${runs}/damBreak ${ranks} front inf $<TARGET_FILE:compareRuns>)
  regression_test(parallelHydrostatic.np${ranks} ${scripts}/parallel.sh ${tutorials}/hydrostatic
    ${runs}/parallelHydrostatic${ranks} ${runs}/hydrostatic ${ranks} front,bottomPressure 0.5
    $<TARGET_FILE:compareRuns>)
  set_tests_properties(regression.parallelDamBreak.np${ranks} PROPERTIES FIXTURES_REQUIRED damBreak PROCESSORS 2
    LABELS "regression;mpi")
  set_tests_properties(regression.parallelHydrostatic.np${ranks} PROPERTIES FIXTURES_REQUIRED hydrostatic
    PROCESSORS 2 LABELS "regression;mpi")
endforeach()

# ... a 2-rank run restarted on 1 and on 3 ranks; a blow-up in one sub-domain and water leaving the
# domain on 2 ranks; and the errors of a parallel run, each said once by one rank, none a hang.
regression_test(parallelRestart ${scripts}/parallelRestart.sh ${tutorials}/damBreak ${runs}/parallelRestart
  $<TARGET_FILE:compareStates> 0.05 0.1 1e-6)
# ... killed at random steps and resumed on the 2 ranks that wrote it: bit for bit
regression_test(parallelKilledRestart ${scripts}/killedRestart.sh ${tutorials}/damBreak ${runs}/parallelKilledRestart
  $<TARGET_FILE:compareStates> 0.25 3)
set_tests_properties(regression.parallelKilledRestart PROPERTIES
  ENVIRONMENT "MPS_PROJECT_DIR=${PROJECT_SOURCE_DIR};MPS_RANKS=2")
# ... and the absorbing paddle's (test/cases/absorbingPaddleRestart): its correction, written by
# rank 0 to uniform/waveMaker, read back on 1 and on 3 ranks
regression_test(parallelRestartActiveAbsorption ${scripts}/parallelRestart.sh
  ${CMAKE_CURRENT_SOURCE_DIR}/cases/absorbingPaddleRestart ${runs}/parallelRestartActiveAbsorption
  $<TARGET_FILE:compareStates> 0.05 0.1 1e-6)
# ... OpenMP threads inside the ranks: the wave flume on 2 ranks of 1 and of 2 threads, bit for bit
regression_test(parallelThreads ${scripts}/threads.sh ${tutorials}/waveFlume ${runs}/parallelThreads
  $<TARGET_FILE:compareStates> 0.05 2)
regression_test(parallelBlowUp ${scripts}/blowUp.sh ${tutorials}/hydrostatic ${runs}/parallelBlowUp 2)
regression_test(parallelLeaving ${scripts}/leaving.sh ${tutorials}/damBreak ${runs}/parallelLeaving 2)
regression_test(parallelErrors ${scripts}/parallelErrors.sh ${tutorials}/damBreak ${runs}/parallelErrors)
# The function objects that reduce over the ranks (wave gauges, pressure probes, energy,
# incompressibility) write the serial run's rows, on 2 ranks, to 1e-6.
regression_test(parallelFunctionObjects ${scripts}/parallelFunctionObjects.sh ${tutorials}/hydrostatic
  ${runs}/parallelFunctionObjects 2 1e-6)
# The models of the breakwater and of the wave flume over 2 ranks, and over 4 a dam break with the
# models whose stencils read values computed at neighbours (test/cases/parallelSplash): particle by
# particle with every output field, and every function-object log, within 1e-6 of the serial run
# (parallelCase.sh; doc/parallel.md).
set(breakwaterTimes endTime 0.3 writeInterval 0.1)
regression_test(parallelBreakwater.standard ${scripts}/parallelCase.sh ${tutorials}/verticalBreakwater
  ${runs}/parallelBreakwaterStandard 2 $<TARGET_FILE:compareStates> 1e-6 ${breakwaterTimes})
regression_test(parallelBreakwater.surfaceTension ${scripts}/parallelCase.sh ${tutorials}/verticalBreakwater
  ${runs}/parallelBreakwaterSurfaceTension 2 $<TARGET_FILE:compareStates> 1e-6 variant surfaceTension
  ${breakwaterTimes})
regression_test(parallelWaveFlume ${scripts}/parallelCase.sh ${tutorials}/waveFlume ${runs}/parallelWaveFlume 2
  $<TARGET_FILE:compareStates> 1e-6 endTime 0.1 writeInterval 0.05)
regression_test(parallelIrregularSea ${scripts}/parallelCase.sh ${tutorials}/irregularWaveFlume
  ${runs}/parallelIrregularSea 2 $<TARGET_FILE:compareStates> 1e-6 endTime 0.2 writeInterval 0.1)
regression_test(parallelActiveAbsorption ${scripts}/parallelCase.sh
  ${CMAKE_CURRENT_SOURCE_DIR}/cases/absorbingPaddleRestart ${runs}/parallelActiveAbsorption 2
  $<TARGET_FILE:compareStates> 1e-6 endTime 0.2 writeInterval 0.1)
regression_test(parallelSplash ${scripts}/parallelCase.sh ${CMAKE_CURRENT_SOURCE_DIR}/cases/parallelSplash
  ${runs}/parallelSplash 4 $<TARGET_FILE:compareStates> 1e-6)
# ... and without surface tension, whose list radius would have made the halo wide enough for
# shifting's surface normal without the exchange (the surface layer then an output classification)
regression_test(parallelSplash.noSurfaceTension ${scripts}/parallelCase.sh
  ${CMAKE_CURRENT_SOURCE_DIR}/cases/parallelSplash ${runs}/parallelSplashNoSurfaceTension 4
  $<TARGET_FILE:compareStates> 1e-6 mpsSchemes.model none)
# ... and with the least-squares Laplacian (a nonsymmetric PPE, GMRES) and the pair-sum gradient
regression_test(parallelSplash.leastSquares ${scripts}/parallelCase.sh
  ${CMAKE_CURRENT_SOURCE_DIR}/cases/parallelSplash ${runs}/parallelSplashLeastSquares 4
  $<TARGET_FILE:compareStates> 1e-6 variant leastSquares)
# ... and with a defect correction, whose divergence reads the copies' corrected velocities (without
# surface tension, whose reach would widen the halo enough without their exchange)
regression_test(parallelSplash.defectCorrection ${scripts}/parallelCase.sh
  ${CMAKE_CURRENT_SOURCE_DIR}/cases/parallelSplash ${runs}/parallelSplashDefectCorrection 4
  $<TARGET_FILE:compareStates> 1e-6 mpsSchemes.defectCorrections 1 mpsSchemes.model none)
set_tests_properties(regression.parallelRestart regression.parallelKilledRestart regression.parallelRestartActiveAbsorption regression.parallelThreads
  regression.parallelBlowUp regression.parallelLeaving
  regression.parallelErrors regression.parallelFunctionObjects regression.parallelBreakwater.standard
  regression.parallelBreakwater.surfaceTension regression.parallelWaveFlume regression.parallelIrregularSea regression.parallelActiveAbsorption
  regression.parallelSplash regression.parallelSplash.noSurfaceTension regression.parallelSplash.leastSquares
  regression.parallelSplash.defectCorrection PROPERTIES PROCESSORS 2 LABELS "regression;mpi")

regression_test(restart ${scripts}/restart.sh ${tutorials}/damBreak ${runs}/restart $<TARGET_FILE:compareStates> 0.05 0.1)
# Killed (SIGKILL) at random steps and resumed from the latest written time each time: the dam break
# (its MueLu preconditioner kept across steps) serially and over 2 ranks, and the wave scheme.
regression_test(killedRestart ${scripts}/killedRestart.sh ${tutorials}/damBreak ${runs}/killedRestart
  $<TARGET_FILE:compareStates> 0.25 5)
regression_test(killedRestartWaveScheme ${scripts}/killedRestart.sh ${tutorials}/waveFlume
  ${runs}/killedRestartWaveScheme $<TARGET_FILE:compareStates> 0.6 3 writeInterval 0.1)
regression_test(badInput ${scripts}/badInput.sh ${tutorials}/damBreak ${runs}/badInput ${tutorials}/waveFlume)
# The tools (mpsWaveAnalysis, mpsErrorVsTime, mpsParticlesToCsv, mpsParticleGen, the solver) on
# inputs they cannot use: a message naming the file or option, no traceback or abort.
regression_test(toolInputs ${scripts}/toolInputs.sh ${runs}/toolInputs)
regression_test(blowUp ${scripts}/blowUp.sh ${tutorials}/hydrostatic ${runs}/blowUp)
regression_test(threads ${scripts}/threads.sh ${tutorials}/squareDroplet ${runs}/threads
  $<TARGET_FILE:compareStates> 0.0015)
# The same with the dam break's MueLu preconditioner kept across steps.
regression_test(threadsDamBreak ${scripts}/threads.sh ${tutorials}/damBreak ${runs}/threadsDamBreak
  $<TARGET_FILE:compareStates> 0.05)
# The wave scheme (start-of-step pressure step, corrected gradient; tutorials/waveFlume, paddle and
# damping zone) restarts to round-off and runs on any number of threads to the same bits.
regression_test(restartWaveScheme ${scripts}/restart.sh ${tutorials}/waveFlume ${runs}/restartWaveScheme
  $<TARGET_FILE:compareStates> 0.05 0.1 writeInterval 0.05)
regression_test(threadsWaveScheme ${scripts}/threads.sh ${tutorials}/waveFlume ${runs}/threadsWaveScheme
  $<TARGET_FILE:compareStates> 0.05)
# A paddle that absorbs (test/cases/absorbingPaddleRestart: a 1-m flume closed by a wall) restarts
# from the correction it wrote to uniform/waveMaker, to round-off.
regression_test(restartActiveAbsorption ${scripts}/restart.sh ${CMAKE_CURRENT_SOURCE_DIR}/cases/absorbingPaddleRestart
  ${runs}/restartActiveAbsorption $<TARGET_FILE:compareStates> 0.05 0.1 writeInterval 0.05)

# Free-surface criteria and surface tension (doc/surfaceTension.md); each drop also runs without
# surface tension as a control.
tutorial_test(stillTankSurface stillTankSurface layers COMMAND surfaceLayers ${runs}/stillTankSurface 1.0)
tutorial_test(staticDroplet staticDroplet laplace COMMAND droplet laplace ${runs}/staticDroplet 2e-3 0.10)
tutorial_test(staticDropletNoTension staticDroplet control OVERRIDES mpsSchemes.model none endTime 2e-3
  COMMAND droplet laplaceControl ${runs}/staticDropletNoTension 1e-3 0.10)
tutorial_test(squareDroplet squareDroplet oscillation COMMAND droplet oscillation ${runs}/squareDroplet 1.75e-3 0.10)
tutorial_test(squareDropletNoTension squareDroplet keepsSquare OVERRIDES mpsSchemes.model none endTime 3e-3
  COMMAND droplet keepsSquare ${runs}/squareDropletNoTension 1.75e-3 0.25)

# Waves (doc/waves.md): the breakwater's overtopping to t = 5 s (both variants, with the figures),
# water leaving an open domain; and, label `validation` (about 20 minutes on one core, not in the
# default ./Alltest), the flume against linear wave-maker theory 2 and 2.5 wavelengths out: the
# incident wave's height over the gauges within half a wavelength within 5 %, the period that fits
# them best within 1 %, over the five waves of [7, 12] s (by linear theory, the ramp's front has
# passed both gauges by 7 s). The period was once asserted within 2 %; three runs of
# the tutorial fit it within 0.15 % (doc/waves.md). The checker prints the one gauge's first
# harmonic and zero up-crossing height too.
tutorial_test(waveFlume waveFlume waveHeight2L
  COMMAND waveHeight ${runs}/waveFlume 2.42 7.0 12.0 0.04 1.0 0.05 0.01 incidentWave)
regression_test(waveFlume.waveHeight2.5L waveHeight ${runs}/waveFlume 3.03 7.0 12.0 0.04 1.0 0.05 0.01 incidentWave)
set_tests_properties(regression.waveFlume.waveHeight2.5L PROPERTIES FIXTURES_REQUIRED waveFlume)
set_tests_properties(regression.waveFlume.run regression.waveFlume.waveHeight2L regression.waveFlume.waveHeight2.5L
  PROPERTIES LABELS "regression;validation")
# A solitary wave on a flat bed (tutorials/solitaryWave, label `validation`, about 8 and 12 minutes
# a run on one core alone, 25 with another run beside it): H/h = 0.3 and 0.1 in 0.2 m of water, the crest at every gauge from 1 m (past
# the paddle's near field) to 5 m (20 depths on) within 3 % of the crest at 1 m, and the crest's
# celerity over them within 2 % of sqrt(g (h + H)).
tutorial_test(solitaryWave0.3 solitaryWave crest
  COMMAND /usr/bin/python3 ${tutorials}/solitaryWave/solitaryCrest.py ${runs}/solitaryWave0.3
  --height-tolerance 0.03 --celerity-tolerance 0.02)
tutorial_test(solitaryWave0.1 solitaryWave crest OVERRIDES waveProperties.waveHeight 0.02 endTime 5.6
  COMMAND /usr/bin/python3 ${tutorials}/solitaryWave/solitaryCrest.py ${runs}/solitaryWave0.1
  --height-tolerance 0.03 --celerity-tolerance 0.02)
set_tests_properties(regression.solitaryWave0.3.run regression.solitaryWave0.3.crest
  regression.solitaryWave0.1.run regression.solitaryWave0.1.crest PROPERTIES LABELS "regression;validation")
set_tests_properties(regression.solitaryWave0.3.run regression.solitaryWave0.1.run PROPERTIES TIMEOUT 3600)
# A standing wave in a closed tank from rest (benchmarks/standingWave.sh, the wave scheme of
# tutorials/waveFlume; label `validation`, about 4 minutes a variant on one core): at a = 2 l0 and
# 1.5 l0, its surface laid by volume, the mode at t = 0 within 2 % of the amplitude asked, and a loss
# of at most 2 % a period counted from t = 0, first period included.
regression_test(standingWave ${PROJECT_SOURCE_DIR}/benchmarks/standingWave.sh ${runs}/standingWave
  waveFlumeTutorial waveFlumeTutorial-a0.015)
set_tests_properties(regression.standingWave PROPERTIES LABELS "regression;validation" TIMEOUT 3600
  ENVIRONMENT "MPS_PROJECT_DIR=${PROJECT_SOURCE_DIR};STANDING_WAVE_CHECK=0.02 0.02" FIXTURES_SETUP standingWave)
# Its force on the tank's end wall (the forces function object) against linear theory: the first
# harmonic per metre of the surface mode within 5 % of rho g tanh(kh) / k; the mean is printed
# against rho g h^2 / 2 (test/regression/standingWaveForce.py)
regression_test(standingWave.wallForce /usr/bin/python3 ${scripts}/standingWaveForce.py
  ${runs}/standingWave/waveFlumeTutorial 0.05)
set_tests_properties(regression.standingWave.wallForce PROPERTIES LABELS "regression;validation"
  FIXTURES_REQUIRED standingWave)
# The wave scheme at other scales, its preset unchanged (benchmarks/flumeScales.sh; label
# `validation`): the regular-wave flume at l0 = 0.02, 0.01 and 0.005 m, and a flume of h = 0.4 m,
# T = 1.6 s at l0 = 0.02 and 0.01 m; the incident height at 2 L over [5 T, 8 T] within 5 % of the
# wave asked and its period within 1 %. About 4, 15, 60 (on 2 ranks: 25), 20 and 80 minutes.
foreach(setting l0-0.02 l0-0.01 l0-0.005 h0.4-T1.6 h0.4-T1.6-l0-0.01)
  regression_test(flumeScales.${setting} ${PROJECT_SOURCE_DIR}/benchmarks/flumeScales.sh ${runs}/flumeScales.${setting} ${setting})
  set_tests_properties(regression.flumeScales.${setting} PROPERTIES LABELS "regression;validation" TIMEOUT 7200)
endforeach()
# A solitary wave's run-up on a vertical wall in the laboratory (tutorials/solitaryRunup, the NOAA/NCTR
# benchmark 3, case C: H/d = 0.70, it breaks on the slopes; label `validation`, about 25 minutes on
# one core at its l0 = 0.02 m): the crest at the gauges of the flat part within 5 % of the measured
# H/d, the run-up R on the wall within 15 % of the measured R.
tutorial_test(solitaryRunupC solitaryRunup runUp
  COMMAND /usr/bin/python3 ${tutorials}/solitaryRunup/runUp.py ${runs}/solitaryRunupC --tolerance 0.15
  --height-tolerance 0.05)
set_tests_properties(regression.solitaryRunupC.run regression.solitaryRunupC.runUp PROPERTIES LABELS "regression;validation")
set_tests_properties(regression.solitaryRunupC.run PROPERTIES TIMEOUT 3600)
# A dam break against a wall in the laboratory (tutorials/damBreakImpact, Zhou, De Kat & Buchner
# 1999; label `validation`, about 7 minutes on one core): the impact peak and the plateau after it at
# P2 (50-ms means, the sensor's face) within 20 % of the measured ones, the water heights at H1 and H2
# within 10 % of the measured ones on average over the record, one clock offset fitted at H2.
tutorial_test(damBreakImpact damBreakImpact impact
  COMMAND /usr/bin/python3 ${tutorials}/damBreakImpact/impact.py ${runs}/damBreakImpact
  --pressure-tolerance 0.2 --height-tolerance 0.1)
set_tests_properties(regression.damBreakImpact.run regression.damBreakImpact.impact PROPERTIES LABELS "regression;validation")
set_tests_properties(regression.damBreakImpact.run PROPERTIES TIMEOUT 3600)
# An irregular sea (tutorials/irregularWaveFlume, JONSWAP Hm0 = 0.03 m, Tp = 1 s, label `validation`):
# over one repetition of the sea after the ramp, Hm0 at the gauge 1 m from the paddle and the
# incident Hm0 of the reflection analysis within 10 % of the target.
tutorial_test(irregularWaveFlume irregularWaveFlume seaState
  COMMAND /usr/bin/python3 ${scripts}/seaState.py ${runs}/irregularWaveFlume 1.0 0.03 0.10)
set_tests_properties(regression.irregularWaveFlume.run regression.irregularWaveFlume.seaState
  PROPERTIES LABELS "regression;validation")
# Active absorption (tutorials/absorbingPaddle, label `validation`, about 12 minutes a run): a flume
# closed by a wall, regular waves (H 0.02 m, T 1 s) for 20 periods. Near the paddle, once the wall's
# wave has come back, the incident wave must be the paddle's own: what the paddle sends back of the
# wall's wave, |A_I(late) - A_I(early)| / |A_R|, under 10 %; the control, the paddle not absorbing,
# sends it all back (above 50 %).
tutorial_test(absorbingPaddle absorbingPaddle absorbs
  COMMAND /usr/bin/python3 ${scripts}/paddleAbsorption.py ${runs}/absorbingPaddle 1.0 0.2 0.35 1.05 3.5 7 10 20
  absorbed 0.10)
tutorial_test(absorbingPaddleOff absorbingPaddle reflects OVERRIDES waveProperties.activeAbsorption false
  COMMAND /usr/bin/python3 ${scripts}/paddleAbsorption.py ${runs}/absorbingPaddleOff 1.0 0.2 0.35 1.05 3.5 7 10 20
  reflected 0.5)
set_tests_properties(regression.absorbingPaddle.run regression.absorbingPaddle.absorbs
  regression.absorbingPaddleOff.run regression.absorbingPaddleOff.reflects PROPERTIES LABELS "regression;validation")
# The case doc/ownFlume.md builds (tutorials/caissonBreakwater): to 1 s in the default run (its
# analysis and figures made), and whole (label `validation`, about 25 minutes on two cores): the
# incident Hm0 of the reflection analysis over [6, 30] s within 10 % of the sea asked.
tutorial_test(caissonBreakwaterShort caissonBreakwater made OVERRIDES endTime 1 -- 0.2 1
  COMMAND sh -c "test -s ${runs}/caissonBreakwaterShort/postProcessing/waveAnalysis/overtopping.dat && test -s ${runs}/caissonBreakwaterShort/figures/snapshot.png")
tutorial_test(caissonBreakwater caissonBreakwater seaState
  COMMAND /usr/bin/python3 ${scripts}/seaState.py ${runs}/caissonBreakwater 0.6 0.05 0.10 incident)
set_tests_properties(regression.caissonBreakwater.run regression.caissonBreakwater.seaState
  PROPERTIES LABELS "regression;validation")
set_tests_properties(regression.caissonBreakwater.run PROPERTIES TIMEOUT 3600)
# Mean overtopping discharge (tutorials/irregularOvertopping, label `validation`, three runs of about
# 15 minutes): an irregular sea (JONSWAP Hm0 0.04 m, Tp 1 s) on a vertical wall at Rc = 0.01, 0.02 and
# 0.03 m; q / sqrt(g Hm0^3) over one repetition of the sea within a factor 3 of EurOtop 2018 eq. 7.1
# at each (a loose bound: one 12-s window holds a handful of overtopping events).
tutorial_test(irregularOvertopping irregularOvertopping eurotop
  COMMAND /usr/bin/python3 ${scripts}/overtoppingDischarge.py ${runs}/irregularOvertopping 3)
set_tests_properties(regression.irregularOvertopping.run regression.irregularOvertopping.eurotop
  PROPERTIES LABELS "regression;validation")
tutorial_test(verticalBreakwater verticalBreakwater overtopping
  OVERRIDES endTime 5
  COMMAND ${scripts}/overtopping.sh ${runs}/verticalBreakwater standard surfaceTension)
regression_test(leaving ${scripts}/leaving.sh ${tutorials}/damBreak ${runs}/leaving)
regression_test(errorVsTime ${scripts}/errorVsTime.sh ${runs}/errorVsTime)

# The stability suite (label `stability`, doc/stability.md): small cases chosen to break weak
# solvers. Each either stays stable (water kept, energy bounded) or stops as expected with a
# diagnosis; stability/runCase.sh says what each expectation checks.
set(stability ${CMAKE_CURRENT_SOURCE_DIR}/stability)
function(stability_test name case expect)
  add_test(NAME stability.${name}
    COMMAND ${stability}/runCase.sh ${stability}/${case} ${runs}/stability/${name} ${expect} ${ARGN})
  set_tests_properties(stability.${name} PROPERTIES LABELS stability TIMEOUT 600
    ENVIRONMENT "MPS_PROJECT_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
# A square drop of sigma 10 times water's at the capillary limit (adjustTimeStep on). Relaxing to a
# circle it releases at most sigma a (4 - 2 sqrt(pi)) = 6.63e-4 J/m of surface energy (a = 2 mm).
stability_test(capillaryDrop capillaryDrop stable:6.63e-4)
# The same at twice the capillary limit (1.05e-5 s) with adjustTimeStep off: refused.
stability_test(capillaryDropBeyondLimit capillaryDrop "refused:exceeds the capillary limit"
  adjustTimeStep false deltaT 2.1e-5)
stability_test(inviscidDamBreak inviscidDamBreak stable)
# A first deltaT 500 times the Courant limit: reduced (adjustTimeStep on), refused (off).
stability_test(hugeDeltaT inviscidDamBreak stable deltaT 0.1 maxDeltaT 0.1)
stability_test(hugeDeltaTFixed inviscidDamBreak "refused:keyword 'deltaT': 0.1 s exceeds the Courant limit"
  deltaT 0.1 adjustTimeStep false)
stability_test(jetImpact jetImpact stable)
stability_test(thrownOut thrownOut diagnosis)
stability_test(thrownOutRemoved thrownOut stable mpsSchemes.leaving remove)
stability_test(sealedTank sealedTank stable)
# Sealed on every side: the PPE is pinned at one particle. Under the number-density source it
# gains energy without bound (doc/stability.md), so the case uses the mixed source, and the
# solver warns when it meets such a cluster under the number-density one.
stability_test(closedTank closedTank stable)
stability_test(thinSheet thinSheet stable)

# The tests of the distribution over MPI ranks (label `unit`), on 1 to 4 ranks (4 oversubscribes a
# 2-core machine). mpirun refuses root unless told (CI runs as root).
add_executable(mpiTests unit/mpi/main.C unit/mpi/distributionTest.C unit/mpi/poissonSystemTest.C unit/mpi/particleFileTest.C)
target_link_libraries(mpiTests PRIVATE mpsDecomposition mpsPressure GTest::gtest)
set_target_properties(mpiTests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
foreach(ranks 1 2 3 4)
  add_test(NAME unit.mpi.np${ranks}
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} --oversubscribe ${MPIEXEC_PREFLAGS}
      $<TARGET_FILE:mpiTests> ${MPIEXEC_POSTFLAGS})
  set_tests_properties(unit.mpi.np${ranks} PROPERTIES LABELS "unit;mpi" PROCESSORS 2 TIMEOUT 300
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
endforeach()
