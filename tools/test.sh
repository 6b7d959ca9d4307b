#!/bin/sh
# The whole test suite from a clone: set up the machine, configure and build
# build/ with Ninja, run every test (unit, scene, regression, fidelity), and
# the sanitizer stage below.
#   tools/test.sh [CMAKE_ARGS...]      MASS_BUILD_DIR=dir picks another build dir
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MASS_BUILD_DIR:-$here/build}

sh "$here/tools/setup-debian.sh"
cmake -S "$here" -B "$build" -G Ninja "$@"
cmake --build "$build" -j2

# Sanitizer stage (MASS_SANITIZE_STAGE=0 skips it): ASan + UBSan build in
# build-sanitize, compiled by afl-g++ so that it is also the fuzz target; the
# unit, scene and regression suites under it, then a bounded fuzz run
# (MASS_FUZZ_SECONDS, default 180). Any sanitizer report, crash or hang fails.
if [ "${MASS_SANITIZE_STAGE:-1}" = 1 ]; then
  sanitize=$here/build-sanitize
  CXX=afl-g++ cmake -S "$here" -B "$sanitize" -G Ninja -DMASS_SANITIZE=ON
  cmake --build "$sanitize" -j2
  ctest --test-dir "$sanitize" --output-on-failure -j2 -L 'unit|scene|regression'
  sh "$here/tools/fuzz.sh" "${MASS_FUZZ_SECONDS:-180}"
fi

# ctest's closing "N% tests passed, M tests failed out of K" line is what CI reads.
ctest --test-dir "$build" --output-on-failure -j2
