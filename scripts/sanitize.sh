#!/usr/bin/env bash
# Usage: scripts/sanitize.sh [asan|tsan]   (default asan; docs/RELIABILITY.md)
#
# asan (CI): g++ build into build-asan/ with AddressSanitizer + UndefinedBehaviorSanitizer, the
# library at -O1 with line tables (-g1: stack traces keep file and line) and the test sources at
# -O0 (tests/CMakeLists.txt); only the executables of `ctest -L unit` (target candela_unit_tests)
# are built, not the CLI, the OpenGL tests or the benchmarks. The libFuzzer targets are
# scripts/fuzz.sh's (clang, build-fuzz/), not run here.
#
# tsan: ThreadSanitizer build (clang) into build-tsan/ of the tests that render in parallel, run
# on all cores (docs/RELIABILITY.md, "ThreadSanitizer": Debian's oneTBB is not instrumented, so its
# fork-join synchronisation is invisible to TSan; scripts/tsan.supp says which reports are
# suppressed and why). Not part of CI (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-asan}
launcher=()
command -v ccache > /dev/null && [ -n "${CCACHE_DIR:-}" ] && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

if [ "$mode" = tsan ]; then
  # clang 14 and its sanitizer runtimes (Debian 12), installed if missing.
  scripts/apt_install.sh clang libclang-rt-14-dev
  tsan_tests="path_progressive_test local_render_test photon_map_test radiosity_unit_test"
  cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCANDELA_SANITIZE_THREAD=ON -DCANDELA_WERROR=ON \
    -DCANDELA_BUILD_BENCH=OFF "${launcher[@]}"
  cmake --build build-tsan --target $tsan_tests
  export TSAN_OPTIONS="halt_on_error=0:second_deadlock_stack=1:suppressions=$PWD/scripts/tsan.supp"
  status=0
  for t in $tsan_tests; do
    echo "tsan: $t"
    build-tsan/tests/$t || status=1
  done
  exit $status
fi
[ "$mode" = asan ] || { echo "usage: scripts/sanitize.sh [asan|tsan]" >&2; exit 2; }

# g++'s ASan + UBSan for the unit tests: measured in CI at 7 min for the tests. A clang build
# with libFuzzer's coverage instrumentation serving the fuzz targets too was tried (2026-12-18):
# its unit tests took 759 s instead of 437 s (trace-cmp instrumentation in the library, and
# LpeRandom's std::regex comparisons past a 400 s timeout), which with the fuzz runs does not fit
# CI's 40 minutes; the fuzz targets run from scripts/fuzz.sh (clang, build-fuzz/) instead.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCANDELA_SANITIZE=ON \
  -DCANDELA_WERROR=ON -DCANDELA_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  "${launcher[@]}"
cmake --build build-asan --target candela_unit_tests
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Left out here (they run in scripts/test.sh): the renders of whole imported Cornell boxes against
# references and against each other, which exercise the integrators (already covered here) for
# tens of seconds each under ASan; the importers' parsing is covered by their small tests. Likewise
# the renders at default settings (*Defaults.*: millions of photons, 64 passes), whose code the
# small tests of each integrator cover; and the statistical agreement tests of photon, sppm and
# radiosity with path (PhotonCaustic.CausticRegionAgreesWithPath 105 s under ASan,
# RadiosityCornellBox.AgreesWithPathInImageAndBlockMeans 57 s, PhotonCornellBox.PhotonAndSppm...
# 45 s, PhotonLpe.CausticPathsAgreeWithPath 42 s): they check statistics, not memory, and the
# Release ctest runs them; their code paths are covered here by the small tests of each integrator.
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -L unit --timeout 400 \
  -E '^(Interchange\.|Import[A-Za-z]*Cornell\.|ImportMitsubaRender\.BitterliCornell|[A-Za-z]*Defaults\.|PhotonCaustic\.CausticRegionAgreesWithPath|RadiosityCornellBox\.AgreesWithPath|PhotonCornellBox\.PhotonAndSppmAgreeWithPath|PhotonLpe\.CausticPathsAgreeWithPath)'
