#!/usr/bin/env bash
# The fuzzing stage of CI (.ci/run), runnable on its own: the engine built by clang with coverage,
# AddressSanitizer and UndefinedBehaviorSanitizer, and each libFuzzer harness of tests/fuzz/ run
# for IASTUDIO_FUZZ_SECONDS (default 60) from its seed corpus. A crash, a sanitizer report, an
# uncaught exception other than InputError, an input taking over 10 s or 2 GB is a finding: the
# input is kept in build-fuzz/findings/ and the stage fails.
# Usage: cmake/fuzz.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-"$root/build-fuzz"}
seconds=${IASTUDIO_FUZZ_SECONDS:-60}
missing=()
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
flags="-O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=None -DIASTUDIO_FUZZ=ON \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DIASTUDIO_WERROR=OFF \
  "-DCMAKE_C_FLAGS=$flags" "-DCMAKE_CXX_FLAGS=$flags" \
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
cmake --build "$build" --parallel "$(nproc)"
# Leaks are not checked: OpenCASCADE keeps process-lifetime singletons.
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
mkdir -p "$build/findings"
status=0
for seeds in "$root"/tests/fuzz/corpus/*/; do
  name=$(basename "$seeds")
  corpus="$build/corpus/$name"  # grows across runs; the seeds stay as committed
  mkdir -p "$corpus"
  cp -n "$seeds"* "$corpus"/ 2>/dev/null || true
  # STEP also starts from the committed models, and STEP and problem files from the findings
  # kept as CLI tests in tests/data/fuzz (one copy of each, there).
  if [[ $name == step ]]; then
    cp -n "$root"/assets/l-block.step "$root"/assets/fig10-target-hole.step \
      "$root"/tests/data/fuzz/*.step "$corpus"/
  fi
  if [[ $name == problem ]]; then
    cp -n "$root"/tests/data/fuzz/problem-*.json "$corpus"/
  fi
  echo "fuzz: $name for $seconds s"
  if ! "$build/tests/fuzz/iastudio_fuzz_$name" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$build/findings/$name-" "$corpus" > "$build/findings/$name.log" 2>&1; then
    echo "fuzz: $name FOUND A PROBLEM (input and log in $build/findings/):"
    tail -40 "$build/findings/$name.log"
    status=1
  else
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/findings/$name.log" |
      sed "s/^/fuzz: $name /"
  fi
done
exit $status
