#!/bin/sh
# The whole test suite from a clone: set up the machine, configure and build
# build/ with Ninja, run every test (unit, scene, regression, fidelity).
#   tools/test.sh [CMAKE_ARGS...]      MASS_BUILD_DIR=dir picks another build dir
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MASS_BUILD_DIR:-$here/build}

sh "$here/tools/setup-debian.sh"
cmake -S "$here" -B "$build" -G Ninja "$@"
cmake --build "$build" -j2
# ctest's closing "N% tests passed, M tests failed out of K" line is what CI reads.
ctest --test-dir "$build" --output-on-failure -j2
