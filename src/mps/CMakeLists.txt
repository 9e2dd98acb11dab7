# mpsCore: everything but the Trilinos solve, so editing a physics file never recompiles Trilinos code.
add_library(mpsCore
  core/particles.C
  core/fieldRegistry.C
  core/phaseTimers.C
  core/memoryUsage.C
  kernel/weight.C
  kernel/discretisation.C
  neighbour/neighbourList.C
  operators/operators.C
  operators/laplacian/laplacianModel/laplacianModel.C
  operators/laplacian/standard/standard.C
  operators/laplacian/leastSquares/leastSquares.C
  freeSurface/freeSurfaceCriterion/freeSurfaceCriterion.C
  freeSurface/numberDensity/numberDensity.C
  freeSurface/auxiliaryCells/auxiliaryCells.C
  freeSurface/auxiliaryCell8/auxiliaryCell8.C
  freeSurface/sprayCriterion/sprayCriterion.C
  freeSurface/auxiliaryCell24/auxiliaryCell24.C
  surfaceTension/surfaceTensionModel/surfaceTensionModel.C
  surfaceTension/nomura/nomura.C
  surfaceTension/circleFit/circleFit.C
  regularisation/particleRegularisation/particleRegularisation.C
  regularisation/collision/collision.C
  regularisation/shifting/shifting.C
  regularisation/velocityFilter/velocityFilter.C
  regularisation/leastSquaresLaplacian/leastSquaresLaplacian.C
  boundary/waveMaker/waveTheory/waveTheory.C
  boundary/waveMaker/paddleSignal/paddleSignal.C
  boundary/waveMaker/irregularSea/irregularSea.C
  boundary/waveMaker/activeAbsorption/activeAbsorption.C
  boundary/waveMaker/waveMaker/waveMaker.C
  boundary/waveMaker/piston/piston.C
  boundary/waveMaker/flap/flap.C
  boundary/waveMaker/solitary/solitary.C
  boundary/waveMaker/paddleFile/paddleFile.C
  boundary/absorption/absorption/absorption.C
  boundary/absorption/dampingZone/dampingZone.C
  functionObjects/functionObject/functionObject.C
  functionObjects/overtopping/overtopping.C
  functionObjects/waveGauges/waveGauges.C
  functionObjects/pressureProbes/pressureProbes.C
  functionObjects/runUp/runUp.C
  functionObjects/forces/forces.C
  functionObjects/energy/energy.C
  functionObjects/incompressibility/incompressibility.C
  pressure/poissonSystem.C
  pressure/gradient/pressureGradient/pressureGradient.C
  pressure/gradient/minimumPressure/minimumPressure.C
  pressure/gradient/plain/plain.C
  pressure/gradient/corrected/corrected.C
  pressure/gradient/pairSum/pairSum.C
  pressure/source/ppeSource/ppeSource.C
  pressure/source/numberDensity/numberDensity.C
  pressure/source/mixed/mixed.C
  pressure/source/higherOrder/higherOrder.C
  pressure/projection/projection.C
  generation/particleGenerator/particleGenerator.C
  io/dictionary.C
  io/readPhysicalProperties.C
  io/particleFile.C
  io/timeDirectories.C
  io/columnFile.C
  time/timeControl.C
  parallel/communicator.C
  parallel/domainDecomposition.C
  parallel/particleDistribution.C
)
target_include_directories(mpsCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mpsCore PUBLIC Eigen3::Eigen yaml-cpp
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOParallelXML MPI::MPI_CXX)
# GCC 12 reports a false -Wdangling-pointer inside yaml-cpp 0.7's node/impl.h.
target_compile_options(mpsCore PUBLIC $<$<CXX_COMPILER_ID:GNU>:-Wno-dangling-pointer>)
if(OpenMP_CXX_FOUND)
  target_link_libraries(mpsCore PUBLIC OpenMP::OpenMP_CXX)
endif()

# The scheme presets (etc/schemes) where MPS_PROJECT_DIR does not say where the project is
set_source_files_properties(io/dictionary.C PROPERTIES COMPILE_DEFINITIONS
  "MPS_DEFAULT_PROJECT_DIR=\"${PROJECT_SOURCE_DIR}\"")

# Models register themselves in their family's run-time selection table from static objects
# that nothing else references (io/runTimeSelectionTable.H): every target links the whole of
# mpsCore, through mps::core, so that the linker drops none of them.
add_library(mpsCoreWhole INTERFACE)
target_link_libraries(mpsCoreWhole INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,mpsCore>")
add_library(mps::core ALIAS mpsCoreWhole)

# mpsPressure: the one translation unit with Trilinos headers.
add_library(mpsPressure pressure/pressureSolver.C)
target_link_libraries(mpsPressure PUBLIC mps::core
  PRIVATE ${Tpetra_LIBRARIES} ${Belos_LIBRARIES} ${Ifpack2_LIBRARIES} ${MueLu_LIBRARIES} MPI::MPI_CXX)
target_include_directories(mpsPressure SYSTEM PRIVATE
  ${Tpetra_INCLUDE_DIRS} ${Belos_INCLUDE_DIRS} ${Ifpack2_INCLUDE_DIRS} ${MueLu_INCLUDE_DIRS}
  ${Tpetra_TPL_INCLUDE_DIRS} ${MueLu_TPL_INCLUDE_DIRS})
# Trilinos 13.2 headers declare constructors as template-ids (`X<T>();`), which C++20 rejects;
# this one translation unit is therefore compiled as C++17.
set_target_properties(mpsPressure PROPERTIES CXX_STANDARD 17)

# mpsDecomposition: Zoltan2's geometric partitioning, in the one translation unit with its headers.
add_library(mpsDecomposition parallel/zoltan2Partition.C)
target_link_libraries(mpsDecomposition PUBLIC mps::core PRIVATE ${Zoltan2_LIBRARIES} MPI::MPI_CXX)
target_include_directories(mpsDecomposition SYSTEM PRIVATE ${Zoltan2_INCLUDE_DIRS} ${Zoltan2_TPL_INCLUDE_DIRS})
# The Trilinos 13.2 headers want C++17 (see mpsPressure).
set_target_properties(mpsDecomposition PROPERTIES CXX_STANDARD 17)
