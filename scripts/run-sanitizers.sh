#!/usr/bin/env bash
# The test suite once more under AddressSanitizer + UndefinedBehaviorSanitizer (gcc), and the
# configuration loader's libFuzzer target (clang) for a bounded time. Run by CI after
# scripts/run-tests.sh. The command-line and rendering stages are left out here: they are thin
# wrappers that the Release suite covers, and building them twice would double CI's build time.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
LIPWALK_EXTRA_PACKAGES="clang-14 libclang-rt-14-dev" "$here/scripts/install-deps.sh"
build_dir=${LIPWALK_SANITIZE_BUILD_DIR:-$here/build-sanitize}
fuzz_seconds=${LIPWALK_FUZZ_SECONDS:-60}

# No Python module here: an ASan-built extension cannot be loaded into Debian's python3, and the
# Python tests are not among these targets (the Release suite runs them).
# -O1 -g1: this build is most of CI's time and -O2 -g about doubles it; line tables are enough for
# the sanitizers' file:line reports.
cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DLIPWALK_SANITIZE=ON \
  -DLIPWALK_BUILD_BENCHMARKS=OFF -DLIPWALK_PYTHON=OFF >/dev/null
stages=(lip adaptation qp robot trajectory ik control estimation config sim hardware)
targets=()
for stage in "${stages[@]}"; do targets+=("test_$stage"); done
cmake --build "$build_dir" -j "$(nproc)" --target "${targets[@]}"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for stage in "${stages[@]}"; do
  echo "== sanitizers: test_$stage"
  "$build_dir/tests/test_$stage" --gtest_brief=1
done

echo "== fuzzing the configuration loader for ${fuzz_seconds} s"
fuzz_dir="$build_dir/fuzz"
mkdir -p "$fuzz_dir/corpus"
clang++-14 -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -I "$here/src" \
  -I /usr/include/eigen3 -DLIPWALK_SOURCE_DIR="\"$here\"" \
  "$here/fuzz/config_fuzzer.cc" "$here"/src/config/*.cc "$here"/src/common/*.cc -lyaml-cpp -o "$fuzz_dir/config_fuzzer"
"$fuzz_dir/config_fuzzer" -max_total_time="$fuzz_seconds" -timeout=5 -rss_limit_mb=2048 \
  -dict="$here/fuzz/config.dict" -artifact_prefix="$fuzz_dir/" -print_final_stats=1 \
  "$fuzz_dir/corpus" "$here/configs" 2>&1 | tail -n 15
echo "sanitizers and fuzzing: passed"
