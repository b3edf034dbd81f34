# Test suite: ctest runs it all (scripts/test.sh). Labels: unit, deck, mpi, python, fast.
find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(unit)

set(SPH_IMPACT_PYTHON /usr/bin/python3 CACHE FILEPATH
  "Python with Debian's numpy, scipy, matplotlib, MDAnalysis and pytest")

# Every pytest run: -rsxX lists its skipped, xfailed and xpassed tests with their reasons, and the
# JUnit file in <build>/pytest/ lets scripts/test.sh print them after ctest (tests/pytest_summary.py),
# where ctest --output-on-failure shows no output of a passing test.
set(SPH_IMPACT_PYTEST_RESULTS ${PROJECT_BINARY_DIR}/pytest)
file(MAKE_DIRECTORY ${SPH_IMPACT_PYTEST_RESULTS})
function(sph_impact_pytest name)
  add_test(NAME ${name}
    COMMAND ${SPH_IMPACT_PYTHON} -m pytest -q -rsxX -p no:cacheprovider
            --junitxml=${SPH_IMPACT_PYTEST_RESULTS}/${name}.xml -o junit_suite_name=${name} ${ARGN})
endfunction()

# The fast tier, `ctest -L fast -j 2` or `scripts/test.sh -L fast`: the unit tests, the analysis
# pytest and the deck tests below, about 115 s on 2 idle cores, for development beside the full
# suite (about 500 s). Chosen by each test's time in the last full suite on 2 idle cores (ctest
# -j 2, 490 s, before commit eb1f769): every deck test of at most 18.5 s; left out: damage 19.7 s,
# elastic_wave 20.9, symmetry 28.8 (2 ranks), axisymmetric 31.5 (2 ranks), failure_regime 32.2,
# fracture_energy 47.0, elastic_precursor 61.0 and the regressions (2 ranks: rz 131, quick 103 with
# five cases, about 230 with the seven it runs now). The estimate: the serial tests' sum / 2 + the
# 2-rank tests' sum (which gives that suite's 490 s) = 150.1 / 2 + 30.5 + 7 = 113 s.
set(SPH_IMPACT_FAST_DECK_TESTS
  plugin_loading    # 1.4 s
  readme_deck       # 1.5
  ejecta_checks     # 2.4
  ejecta_symmetry   # 2.4, 2 ranks
  energy_consistency  # 3.4
  rigid_motion      # 4.4
  pair_candidates   # 4.8, 2 ranks
  deck_materials    # about 7, 2 ranks (newer than that suite: 11.9 s when conservation took 30.1)
  mass_and_edges    # 9.5
  input_checks      # 9.6
  ejecta            # 11.6, 2 ranks
  mpi_restart       # 11.7, 2 ranks
  hypervelocity     # 12.3
  planar_impact     # 14.5
  conservation      # 17.5
  impact_deck       # 18.3
  bad_input)        # 18.5

# pytest tests of analysis/ (no LAMMPS needed)
sph_impact_pytest(analysis_pytest ${PROJECT_SOURCE_DIR}/analysis/tests)
set_tests_properties(analysis_pytest PROPERTIES LABELS "python;fast"
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}")

# LAMMPS deck tests: each tests/decks/test_*.py runs decks through bin/sph-lmp and asserts on physics.
if(TARGET sphimpactplugin)
  file(GLOB deck_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/decks/test_*.py)
  foreach(fast ${SPH_IMPACT_FAST_DECK_TESTS})
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/decks/test_${fast}.py)
      message(FATAL_ERROR "SPH_IMPACT_FAST_DECK_TESTS: no tests/decks/test_${fast}.py")
    endif()
  endforeach()
  foreach(test_file ${deck_tests})
    get_filename_component(name ${test_file} NAME_WE)
    sph_impact_pytest(deck_${name} ${test_file})
    set(labels deck)
    set(processors 1)
    file(STRINGS ${test_file} mpi_marker REGEX "^# ctest: mpi")
    if(mpi_marker)
      list(APPEND labels mpi)
      set(processors 2)
    endif()
    # "# ctest: ... timeout <s>" in the file: a test that needs longer than the 900 s of the others
    # (the regressions: SPH_IMPACT_REGRESSION=full reruns all 15 quick cases, about 20 minutes)
    set(timeout 900)
    file(STRINGS ${test_file} timeout_marker REGEX "^# ctest:.* timeout [0-9]+")
    if(timeout_marker)
      string(REGEX REPLACE ".* timeout ([0-9]+).*" "\\1" timeout "${timeout_marker}")
    endif()
    string(REGEX REPLACE "^test_" "" short ${name})
    if(short IN_LIST SPH_IMPACT_FAST_DECK_TESTS)
      list(APPEND labels fast)
    endif()
    set_tests_properties(deck_${name} PROPERTIES LABELS "${labels}" PROCESSORS ${processors}
      ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR};SPH_IMPACT_BUILD_DIR=${PROJECT_BINARY_DIR};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
      TIMEOUT ${timeout})
  endforeach()
endif()
