#!/usr/bin/env bash
# Builds the library and the unit tests with AddressSanitizer + UndefinedBehaviorSanitizer
# into build-asan/ and runs them: the library at -O1 with line tables (-g1: stack traces keep file
# and line), the test sources at -O0 (tests/CMakeLists.txt); only the executables of `ctest -L unit`
# are built (target candela_unit_tests), not the CLI, the OpenGL tests or the benchmarks.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCANDELA_SANITIZE=ON \
  -DCANDELA_WERROR=ON -DCANDELA_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1"
cmake --build build-asan --target candela_unit_tests
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Left out here (they run in scripts/test.sh): the renders of whole imported Cornell boxes against
# references and against each other, which exercise the integrators (already covered here) for
# tens of seconds each under ASan; the importers' parsing is covered by their small tests. Likewise
# the renders at default settings (*Defaults.*: millions of photons, 64 passes), whose code the
# small tests of each integrator cover.
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -L unit \
  -E '^(Interchange\.|Import[A-Za-z]*Cornell\.|ImportMitsubaRender\.BitterliCornell|[A-Za-z]*Defaults\.)'
