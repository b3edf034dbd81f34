# sph-impact: a LAMMPS plugin for SPH simulation of hypervelocity impacts of metals.
#
#   cmake -S . -B build -DLAMMPS_SOURCE_DIR=/path/to/lammps/src [-DLAMMPS_EXECUTABLE=/path/to/lmp]
#   cmake --build build
#
# builds build/sphimpactplugin.so (load it with `plugin load`, or through bin/sph-lmp) and the tests.
# Without LAMMPS_SOURCE_DIR only the pure physics library and its unit tests are built.
cmake_minimum_required(VERSION 3.20)
project(sph-impact VERSION 0.1.0 LANGUAGES C CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are not allowed: use cmake -S . -B build")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)
# std::sqrt without errno (nothing here reads errno), and floating-point operations taken not to
# trap (no trap is enabled): the compiler may then vectorise the pair loops' square roots and the
# kernel's selects. Neither changes a value (IEEE arithmetic either way; no fast-math).
add_compile_options(-fno-math-errno -fno-trapping-math)

set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree src/ folder the plugin is compiled against")
set(LAMMPS_EXECUTABLE "" CACHE FILEPATH "lmp executable of that LAMMPS (used by bin/sph-lmp and the tests)")
option(SPH_IMPACT_TESTS "Build and register the tests" ON)
# The instruction set of the build machine (AVX2, FMA, ...): faster pair loops (measured in
# doc/benchmarks.md), but the plugin then runs only on CPUs that have them (a cluster's login node
# may differ from its compute nodes), and fused multiply-adds change results at round-off. The
# test suite runs with the default.
option(SPH_IMPACT_NATIVE "Compile for the instruction set of this machine (-march=native)" OFF)
if(SPH_IMPACT_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native SPH_IMPACT_HAS_MARCH_NATIVE)
  if(NOT SPH_IMPACT_HAS_MARCH_NATIVE)
    message(FATAL_ERROR "SPH_IMPACT_NATIVE=ON: the compiler ${CMAKE_CXX_COMPILER} does not accept -march=native")
  endif()
  add_compile_options(-march=native)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The pure physics (materials, kernels, tensor helpers): header-only, no LAMMPS include.
add_library(sphimpact_physics INTERFACE)
target_include_directories(sphimpact_physics INTERFACE ${PROJECT_SOURCE_DIR}/src-plugin)
target_link_libraries(sphimpact_physics INTERFACE Eigen3::Eigen)

if(LAMMPS_SOURCE_DIR)
  include(cmake/LAMMPSPlugin.cmake)
else()
  message(STATUS "LAMMPS_SOURCE_DIR not set: building only the physics library and its unit tests")
endif()

if(SPH_IMPACT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
