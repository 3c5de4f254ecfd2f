#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ (clang, ASan + UBSan + libFuzzer; the library with
# -fsanitize=fuzzer-no-link: the preset "fuzz" of CMakePresets.json) into build-fuzz/ and runs
# one target, or each (`all`), for SECONDS, printing its executions, coverage and crashes.
# Usage: scripts/fuzz.sh TARGET|all SECONDS
#   FUZZ_BUILD_DIR  build folder (default build-fuzz)
#   FUZZ_JOBS       targets run at a time with `all` (default 2)
#   FUZZ_NO_BUILD=1 run what is built
#   FUZZ_TIMEOUT    seconds one input may take before it counts as a hang (default 30, below);
#                   libFuzzer's clock is the wall clock, so a run that shares the cores with
#                   other work (the long run beside builds) needs more
#   FUZZ_RUNS       stop each target after this many executions (libFuzzer's -runs; SECONDS
#                   still bounds the time): `FUZZ_RUNS=1000000 scripts/fuzz.sh all 86400` is the
#                   long run of docs/RELIABILITY.md
#   FUZZ_MAX_LEN    the longest input libFuzzer makes (its -max_len; by default the larger of
#                   4096 bytes and the longest corpus file)
# New inputs go to BUILD/fuzz-corpus/TARGET (fuzz/corpus/TARGET are the committed seeds, read
# only); crashes, timeouts (30 s: a hang; ASan + UBSan + coverage make candela 15 to 60 times
# slower than Release, so 30 s here is 0.5 to 2 s of Release work) and out-of-memory inputs
# (2 GB) to BUILD/fuzz-crashes/TARGET/.
# Exit status 1 if any target found one. docs/RELIABILITY.md has the targets and the results.
set -euo pipefail
cd "$(dirname "$0")/.."
targets="scene_json pbrt mitsuba tungsten obj ply gltf image checkpoint lpe"
if [ $# -ne 2 ]; then
  echo "usage: scripts/fuzz.sh TARGET|all SECONDS   (targets: $targets)" >&2
  exit 2
fi
target=$1 seconds=$2
build=${FUZZ_BUILD_DIR:-build-fuzz}
if [ "$target" = all ]; then
  run=$targets
else
  case " $targets " in *" $target "*) run=$target ;; *)
    echo "fuzz: unknown target '$target' (targets: $targets)" >&2; exit 2 ;; esac
fi

if [ "${FUZZ_NO_BUILD:-0}" != 1 ]; then
  scripts/apt_install.sh clang libclang-rt-14-dev lld  # clang 14, its sanitizer and libFuzzer runtimes
  launcher=()
  command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCANDELA_FUZZ=ON -DCANDELA_SANITIZE=ON \
    -DCANDELA_WERROR=ON -DCANDELA_BUILD_BENCH=OFF "${launcher[@]}" > /dev/null
  cmake --build "$build" --target $(for t in $run; do echo "fuzz_$t"; done)
fi

# Leaks are reported (detect_leaks); UBSan stops at the first report (-fno-sanitize-recover).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
one() {
  local t=$1 corpus=$build/fuzz-corpus/$1 crashes=$build/fuzz-crashes/$1
  mkdir -p "$corpus" "$crashes"
  touch "$build/fuzz-$t.start"
  "$build/fuzz/fuzz_$t" -max_total_time="$seconds" ${FUZZ_RUNS:+-runs=$FUZZ_RUNS} ${FUZZ_MAX_LEN:+-max_len=$FUZZ_MAX_LEN} -timeout="${FUZZ_TIMEOUT:-30}" -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$crashes/" "$corpus" "fuzz/corpus/$t" \
    > "$build/fuzz-$t.log" 2>&1 || true
  local execs cov found
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build/fuzz-$t.log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$build/fuzz-$t.log" | tail -1 | cut -d' ' -f2)
  # This run's crashes, leaks, timeouts and out-of-memory inputs; not libFuzzer's slow-unit-*
  # files (over 10 s but within the timeout: slow, not stuck).
  found=$(find "$crashes" -type f -newer "$build/fuzz-$t.start" ! -name 'slow-unit-*' | wc -l)
  local took=$(( $(date +%s) - $(stat -c %Y "$build/fuzz-$t.start") ))
  printf 'fuzz %-11s %5ss  executions %10s  coverage %6s  crashes %s%s\n' "$t" "$took" \
    "${execs:-?}" "${cov:-?}" "$found" "$([ "$found" = 0 ] || echo " ($crashes; log $build/fuzz-$t.log)")"
}
export -f one
export build seconds FUZZ_RUNS FUZZ_TIMEOUT FUZZ_MAX_LEN
printf '%s\n' $run | xargs -P "${FUZZ_JOBS:-2}" -I{} bash -c 'one {}' | tee "$build/fuzz-summary.txt"
! grep -q 'crashes [1-9]' "$build/fuzz-summary.txt"
