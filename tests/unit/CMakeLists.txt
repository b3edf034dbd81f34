# Unit tests of the pure-physics core (src-plugin/physics), no LAMMPS needed.
#
# Expects from the parent project:
#   - an INTERFACE target `sphimpact_physics` (include directory src-plugin, linked to Eigen3::Eigen)
#   - GoogleTest found (find_package(GTest)); found here if the parent did not.

if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

file(GLOB SPHIMPACT_UNIT_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")

add_executable(sphimpact_unit_tests ${SPHIMPACT_UNIT_TEST_SOURCES})
target_link_libraries(sphimpact_unit_tests PRIVATE sphimpact_physics GTest::gtest_main)
target_compile_features(sphimpact_unit_tests PRIVATE cxx_std_17)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(sphimpact_unit_tests PRIVATE -Wall -Wextra)
endif()

gtest_discover_tests(sphimpact_unit_tests PROPERTIES LABELS unit)
# and all of them in the fast tier (tests/CMakeLists.txt): a directory's labels go to its every
# test (gtest_discover_tests' PROPERTIES would split a list of labels)
set_property(DIRECTORY PROPERTY LABELS fast)
