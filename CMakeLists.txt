# 3.24: the WHOLE_ARCHIVE link feature (src/mps/CMakeLists.txt)
cmake_minimum_required(VERSION 3.24)
project(mpsOvertoppingFoam LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

# Executables go to bin/ so that etc/bashrc can put them on PATH.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_SOURCE_DIR}/bin)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOParallelXML)
find_package(OpenMP)
find_package(MPI REQUIRED COMPONENTS CXX)
# Debian's Trilinos: the packages the pressure solver uses, found one by one (faster than
# the full Trilinos config).
find_package(Tpetra REQUIRED)
find_package(Belos REQUIRED)
find_package(Ifpack2 REQUIRED)
find_package(MueLu REQUIRED)
find_package(Zoltan2 REQUIRED)

add_subdirectory(src/mps)
add_subdirectory(applications)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(test)
endif()
