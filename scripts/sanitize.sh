#!/usr/bin/env bash
# Usage: scripts/sanitize.sh [asan|tsan]   (default asan; docs/RELIABILITY.md)
#
# asan (CI): one clang build into build-asan/ serves two checks. Everything is compiled with
# AddressSanitizer + UndefinedBehaviorSanitizer, the library at -O1 with line tables (-g1: stack
# traces keep file and line) and the test sources at -O0 (tests/CMakeLists.txt); the files of the
# library that read input also carry libFuzzer's coverage instrumentation
# (fuzz/coverage_allowlist.txt). Only the executables of `ctest -L unit` (target
# candela_unit_tests) and the libFuzzer targets of fuzz/ are built, not the CLI, the OpenGL tests
# or the benchmarks. It runs the unit tests, then every fuzz target for FUZZ_SECONDS (default 60)
# seconds, two at a time (scripts/fuzz.sh), from the committed seed corpora.
#
# tsan: ThreadSanitizer build (clang) into build-tsan/ of the tests that render in parallel, run
# on all cores (docs/RELIABILITY.md, "ThreadSanitizer"). Not part of CI (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-asan}
launcher=()
command -v ccache > /dev/null && [ -n "${CCACHE_DIR:-}" ] && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

if [ "$mode" = tsan ]; then
  # clang 14 and its sanitizer runtimes (Debian 12), installed if missing.
  scripts/apt_install.sh clang libclang-rt-14-dev lld
  # The tests that render in parallel, each executable with the gtest filter of its parallel
  # tests ("*" = all; the long statistical agreements are left out: minutes under TSan, and the
  # same parallel code runs in the small tests): tiles and progressive passes, time budgets and
  # checkpoints (path_progressive, path, render_kernel), local and whitted, photon tracing, the
  # kd-tree and the irradiance cache (photon_map, photon_emission, photon_density), photon and
  # sppm on one and two threads (photon), form factors and solvers on oneTBB (radiosity_unit),
  # and the LPE layers of each integrator.
  tsan_runs=(
    "path_progressive_test:*" "local_render_test:*" "whitted_test:*" "render_kernel_test:*"
    "photon_map_test:*" "photon_emission_test:*" "photon_density_test:*" "radiosity_unit_test:*"
    "path_lpe_test:*" "whitted_lpe_test:*"
    "path_test:PathFurnace.*:PathClosedSphere.*:PathMedia.*:PathSubsurface.FurnaceWithANonAbsorbingSphere"
    "photon_test:*SameImageOnOneAndTwoThreads:SppmConvergence.*:PhotonDirectVisualisation.*:PhotonMediaVacuum.*"
  )
  tsan_tests=$(printf '%s\n' "${tsan_runs[@]}" | cut -d: -f1 | tr '\n' ' ')
  cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCANDELA_SANITIZE_THREAD=ON -DCANDELA_WERROR=ON \
    -DCANDELA_BUILD_BENCH=OFF "${launcher[@]}"
  # shellcheck disable=SC2086
  cmake --build build-tsan --target $tsan_tests tsan_canary
  # exitcode=66: a TSan report fails the executable even when its tests pass.
  export TSAN_OPTIONS="halt_on_error=0:exitcode=66:second_deadlock_stack=1:suppressions=$PWD/scripts/tsan.supp"
  status=0
  # The self-check: a deliberate race in candela's loops must be reported (tests/tsan).
  if build-tsan/tests/tsan_canary > build-tsan/tsan_canary.log 2>&1; then
    echo "tsan: the canary's deliberate race was not reported: TSan sees nothing"; status=1
  elif grep -q "WARNING: ThreadSanitizer: data race" build-tsan/tsan_canary.log; then
    echo "tsan: the canary's deliberate race was reported (build-tsan/tsan_canary.log)"
  else
    echo "tsan: the canary failed without a report: $(tail -3 build-tsan/tsan_canary.log)"; status=1
  fi
  for run in "${tsan_runs[@]}"; do
    t=${run%%:*} filter=${run#*:}
    echo "tsan: $t --gtest_filter=$filter"
    build-tsan/tests/$t --gtest_filter="$filter" --gtest_brief=1 || status=1
  done
  [ $status = 0 ] && echo "tsan: no reports" || echo "tsan: reports or failures above"
  exit $status
fi
[ "$mode" = asan ] || { echo "usage: scripts/sanitize.sh [asan|tsan]" >&2; exit 2; }

# clang 14 and its sanitizer and libFuzzer runtimes (Debian 12), installed if missing (CI runs
# in a fresh clone as root after scripts/setup.sh).
scripts/apt_install.sh clang libclang-rt-14-dev lld
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCANDELA_SANITIZE=ON -DCANDELA_FUZZ=ON \
  -DCANDELA_WERROR=ON -DCANDELA_BUILD_BENCH=OFF "${launcher[@]}"
cmake --build build-asan --target candela_unit_tests candela_fuzz_targets
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Left out here: the tests of scripts/sanitize_skip.txt (statistics and agreements, seconds to
# minutes each under ASan; they run in scripts/test.sh, the Release ctest), one regular
# expression per line.
skip=$(grep -v -e '^#' -e '^$' scripts/sanitize_skip.txt | paste -sd'|')
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -L unit --timeout 400 -E "^($skip)"
# Every libFuzzer target for FUZZ_SECONDS, two at a time, from the committed seed corpora
# (scripts/fuzz.sh; a crash, a timeout or an out-of-memory input fails CI).
FUZZ_BUILD_DIR=build-asan FUZZ_NO_BUILD=1 FUZZ_JOBS=2 scripts/fuzz.sh all "${FUZZ_SECONDS:-60}"
