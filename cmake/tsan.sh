#!/usr/bin/env bash
# The ThreadSanitizer stage of CI (.ci/run), runnable on its own after cmake/setup.sh has
# installed the packages: the engine tests built with -fsanitize=thread in their own build folder,
# running the suites that really use several threads (the solver's workers with a shared cache,
# lp_solve models solved at once, an interrupt from another thread), stopping at the first report.
# Usage: cmake/tsan.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-"$root/build-tsan"}
flags="-O2 -g -fsanitize=thread"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=None -DIASTUDIO_BUILD_GUI=OFF \
  -DIASTUDIO_WERROR=ON "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread"
cmake --build "$build" --parallel "$(nproc)" --target iastudio_engine_tests
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1"
exec "$build/tests/iastudio_engine_tests" \
  --gtest_filter='SolverThreads.*:SolverLimits.*:SolveCache*'
