add_executable(mpsOvertoppingFoam
  solvers/mpsOvertoppingFoam/mpsOvertoppingFoam.C
  solvers/mpsOvertoppingFoam/createFields.C
  solvers/mpsOvertoppingFoam/setDeltaT.C
  solvers/mpsOvertoppingFoam/predictor.C solvers/mpsOvertoppingFoam/surfaceLayer.C
  solvers/mpsOvertoppingFoam/pressureCorrector.C
  solvers/mpsOvertoppingFoam/checkParticles.C
  solvers/mpsOvertoppingFoam/neighbours.C
  solvers/mpsOvertoppingFoam/runStatistics.C
  solvers/mpsOvertoppingFoam/writeFields.C
)
target_link_libraries(mpsOvertoppingFoam PRIVATE mpsPressure mpsDecomposition)

add_executable(mpsParticleGen utilities/mpsParticleGen/mpsParticleGen.C)
target_link_libraries(mpsParticleGen PRIVATE mps::core)

add_executable(mpsParticlesToCsv utilities/mpsParticlesToCsv/mpsParticlesToCsv.C)
target_link_libraries(mpsParticlesToCsv PRIVATE mps::core)

# A script: copied to bin/ (it finds the project from there).
configure_file(utilities/mpsErrorVsTime/mpsErrorVsTime.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/mpsErrorVsTime COPYONLY)
configure_file(utilities/mpsWaveAnalysis/mpsWaveAnalysis.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/mpsWaveAnalysis COPYONLY)
