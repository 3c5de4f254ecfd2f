#!/usr/bin/env bash
# Usage: scripts/sanitize.sh [asan|tsan]   (default asan; docs/RELIABILITY.md)
#
# asan: one clang build into build-asan/ serves two checks. The library at -O1 with line tables
# (-g1: stack traces keep file and line) and the test sources at -O0 (tests/CMakeLists.txt), all
# with AddressSanitizer + UndefinedBehaviorSanitizer and libFuzzer's coverage instrumentation
# (-fsanitize=fuzzer-no-link, which executables without libFuzzer ignore); only the executables
# of `ctest -L unit` (target candela_unit_tests) and the fuzz targets of fuzz/ are built, not the
# CLI, the OpenGL tests or the benchmarks. It runs the unit tests, then every fuzz target for
# FUZZ_SECONDS (default 60) s, two at a time (scripts/fuzz.sh).
#
# tsan: ThreadSanitizer build (clang) into build-tsan/ of the tests that render in parallel, run
# on all cores (docs/RELIABILITY.md, "ThreadSanitizer": Debian's oneTBB is not instrumented, so its
# fork-join synchronisation is invisible to TSan; scripts/tsan.supp says which reports are
# suppressed and why). Not part of CI (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-asan}
# clang 14 and its sanitizer and libFuzzer runtimes (Debian 12), installed if missing (CI runs
# in a fresh clone as root after scripts/setup.sh).
scripts/apt_install.sh clang libclang-rt-14-dev
launcher=()
command -v ccache > /dev/null && [ -n "${CCACHE_DIR:-}" ] && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

if [ "$mode" = tsan ]; then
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

cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCANDELA_SANITIZE=ON -DCANDELA_FUZZ=ON \
  -DCANDELA_WERROR=ON -DCANDELA_BUILD_BENCH=OFF "${launcher[@]}"
cmake --build build-asan --target candela_unit_tests candela_fuzz_targets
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
# And LpeRandom.AutomatonAgreesWithStdRegexOnFiftyExpressions: std::regex's backtracking matcher
# (header code at -O0) ran over 5 minutes under clang's ASan (30 s under g++'s); the automata it
# checks run here in the other LPE tests and in the lpe fuzz target.
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -L unit --timeout 400 \
  -E '^(Interchange\.|Import[A-Za-z]*Cornell\.|ImportMitsubaRender\.BitterliCornell|[A-Za-z]*Defaults\.|PhotonCaustic\.CausticRegionAgreesWithPath|RadiosityCornellBox\.AgreesWithPath|PhotonCornellBox\.PhotonAndSppmAgreeWithPath|PhotonLpe\.CausticPathsAgreeWithPath|LpeRandom\.AutomatonAgreesWithStdRegex)'
FUZZ_BUILD_DIR=build-asan FUZZ_NO_BUILD=1 FUZZ_JOBS=2 scripts/fuzz.sh all "${FUZZ_SECONDS:-60}"
