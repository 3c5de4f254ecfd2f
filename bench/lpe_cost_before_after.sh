#!/usr/bin/env bash
# The cost of light path expression support in `path` with no expression given (issue 7,
# docs/PERFORMANCE.md "Light path expressions"): BM_PathCornell/spp:16 (Cornell box 512x512,
# 16 spp, 2 threads; the time is the render pass loop) from two builds of candela_bench, run
# alternately ROUNDS times (before-after, then after-before, ...) so that both see the same
# machine load, then the medians.
#
# usage: bench/lpe_cost_before_after.sh BEFORE_BENCH AFTER_BENCH [ROUNDS]
#   e.g. git worktree add /tmp/before 881a5bd && cmake -S /tmp/before -B /tmp/before/build \
#          -G Ninja -DCMAKE_BUILD_TYPE=Release -DCANDELA_BUILD_BENCH=ON && \
#          cmake --build /tmp/before/build --target candela_bench
#        bench/lpe_cost_before_after.sh /tmp/before/build/bench/candela_bench \
#          build/bench/candela_bench 7
set -euo pipefail
before=$1
after=$2
rounds=${3:-7}
filter='BM_PathCornell/spp:16/'
out=$(mktemp -d /tmp/candela_lpe_cost.XXXXXX)
for ((i = 1; i <= rounds; ++i)); do
  order="before after"
  ((i % 2 == 0)) && order="after before"  # ABBA: neither build always runs first
  for side in $order; do
    bin=$before
    [[ $side == after ]] && bin=$after
    "$bin" --benchmark_filter="$filter" --benchmark_out="$out/$side.$i.json" \
      --benchmark_out_format=json >/dev/null 2>&1
  done
  echo "round $i of $rounds done ($(cut -d' ' -f1-3 /proc/loadavg) load)" >&2
done
python3 - "$out" "$rounds" <<'PY'
import json, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
t = {"before": [], "after": []}
for i in range(1, rounds + 1):
    for side in t:
        b = json.load(open(f"{out}/{side}.{i}.json"))["benchmarks"][0]
        t[side].append(b["real_time"])  # seconds (manual time: RenderResult::render_s)
for i in range(rounds):
    print(f"round {i + 1}: before {t['before'][i]:.3f} s, after {t['after'][i]:.3f} s, "
          f"after/before {t['after'][i] / t['before'][i]:.3f}")
mb, ma = statistics.median(t["before"]), statistics.median(t["after"])
ratios = [a / b for a, b in zip(t["after"], t["before"])]
print(f"median before {mb:.3f} s, after {ma:.3f} s: {100 * (ma / mb - 1):+.1f} %; "
      f"median of the per-round ratios {100 * (statistics.median(ratios) - 1):+.1f} %")
PY
