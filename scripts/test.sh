#!/usr/bin/env bash
# Run the whole test suite through ctest: GoogleTest unit tests of the physics, LAMMPS deck tests
# (serial and on 2 MPI ranks) and pytest tests of analysis/. Sets everything up first (cached).
# Extra arguments go to ctest, e.g. `scripts/test.sh -L fast` (the fast tier, about 2 minutes),
# `scripts/test.sh -L unit` or `scripts/test.sh -R restart`. After ctest it lists the skipped and
# xfailed pytest tests of the run (tests/pytest_summary.py).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="${SPH_IMPACT_BUILD_DIR:-$repo/build}"
"$repo/scripts/setup.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
start=$(date +%s)
# --no-tests=error: a run that finds no test fails instead of passing silently.
status=0
ctest --test-dir "$build_dir" --output-on-failure --no-tests=error -j "${SPH_IMPACT_JOBS:-$(nproc)}" "$@" \
  || status=$?
# --output-on-failure shows nothing of a passing test: list the pytest tests of this run that
# skipped or xfailed, with their reasons (from the JUnit files the pytest runs wrote).
python3 "$repo/tests/pytest_summary.py" "$build_dir/pytest" --since "$start" || true
exit "$status"
