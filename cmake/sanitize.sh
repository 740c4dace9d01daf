#!/usr/bin/env bash
# The sanitizer stage of CI (.ci/run), runnable on its own after cmake/setup.sh has installed the
# packages: the engine and command-line tests built with AddressSanitizer and
# UndefinedBehaviorSanitizer in a second build folder, stopping at the first report.
# -O2, not -O0: unoptimised, the link fails on LEMON's declared-but-undefined dualScale
# constant. Warnings are not errors here: GCC 12 reports a false -Wmaybe-uninitialized inside
# <regex> under the sanitizers (the Release build in build/ keeps -Werror).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-"$root/build-sanitize"}
flags="-O2 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=None -DIASTUDIO_BUILD_GUI=OFF \
  -DIASTUDIO_WERROR=OFF "-DCMAKE_CXX_FLAGS=$flags" \
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
cmake --build "$build" --parallel "$(nproc)" --target iastudio_engine_tests iastudio-cli
# Leaks are not checked: OpenCASCADE and VTK keep process-lifetime singletons.
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=0:abort_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
cd "$build"
# The GUI is not built here, and renders go through Mesa, which is not ours to sanitize.
exec ctest --output-on-failure --parallel "$(nproc)" -LE "gui|render"
