#!/usr/bin/env bash
# Times candela's `whitted` integrator against POV-Ray 3.7 on the same scenes at 1024x1024,
# 2 threads each, no antialiasing (docs/PERFORMANCE_WHITTED.md).
#
#   bench/whitted_vs_povray.sh                # whitted_1980 and glass, 3 runs each
#   RUNS=5 bench/whitted_vs_povray.sh glass   # one scene, 5 runs
#
# Builds nothing: it uses $CANDELA (default build/candela) and $POVRAY (default povray).
# scenes/NAME.json is rendered by candela from a temporary copy whose camera.resolution is
# [SIZE, SIZE] (candela has no --resolution flag); bench/pov/NAME.pov is the same scene for
# POV-Ray, rendered with +W$SIZE +H$SIZE. The two are run alternately RUNS times and the median
# is reported. The renders are left in $OUT_DIR as NAME.candela.png and NAME.povray.png.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
CANDELA="${CANDELA:-$ROOT/build/candela}"
POVRAY="${POVRAY:-povray}"
RUNS="${RUNS:-3}"
THREADS="${THREADS:-2}"
SIZE="${SIZE:-1024}"
OUT_DIR="${OUT_DIR:-/tmp/whitted_vs_povray}"
SCENES=("$@")
[[ ${#SCENES[@]} -gt 0 ]] || SCENES=(whitted_1980 glass)

[[ -x "$CANDELA" ]] || { echo "error: $CANDELA not found; build candela first (ninja -C build)" >&2; exit 1; }
command -v "$POVRAY" > /dev/null || { echo "error: $POVRAY not found (Debian: apt-get install povray)" >&2; exit 1; }
[[ -x /usr/bin/time ]] || { echo "error: /usr/bin/time not found (Debian: apt-get install time)" >&2; exit 1; }
mkdir -p "$OUT_DIR"

# One run of "$@", its output appended to $LOG; prints "WALL CPU" in seconds (CPU = user + sys
# of all threads, from /usr/bin/time).
run_timed() {
  local tf="$OUT_DIR/time.txt"
  /usr/bin/time -f '%e %U %S' -o "$tf" "$@" >> "$LOG" 2>&1 ||
    { echo "error: failed: $* (see $LOG)" >&2; exit 1; }
  awk '{ printf "%.3f %.3f\n", $1, $2 + $3 }' "$tf"
}
median() {
  printf '%s\n' "$@" | sort -g |
    awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }

echo "candela: $CANDELA; $("$POVRAY" --version 2>&1 | grep -m1 POV-Ray)"
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p' | head -1);" \
  "$THREADS threads, ${SIZE}x${SIZE}, median of $RUNS runs; load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
printf '%-13s %9s %9s %7s   %9s %9s %7s   %9s %9s\n' scene "candela s" "povray s" ratio \
  "cand cpu" "pov cpu" ratio "cand rnd" "pov rnd"
for name in "${SCENES[@]}"; do
  scene="$ROOT/scenes/$name.json"
  pov="$ROOT/bench/pov/$name.pov"
  [[ -f "$scene" && -f "$pov" ]] || { echo "error: need $scene and $pov" >&2; exit 1; }
  json="$OUT_DIR/$name.$SIZE.json"
  python3 -c '
import json, sys
src, dst, size = sys.argv[1], sys.argv[2], int(sys.argv[3])
with open(src) as f:
    scene = json.load(f)
scene["camera"]["resolution"] = [size, size]
with open(dst, "w") as f:
    json.dump(scene, f, indent=1)
' "$scene" "$json" "$SIZE"
  LOG="$OUT_DIR/$name.log"
  : > "$LOG"
  candela=("$CANDELA" render "$json" -i whitted --threads "$THREADS" -o "$OUT_DIR/$name.candela.png")
  # -D: no display; -A: no antialiasing; -V: no progress lines (the statistics, with POV-Ray's
  # own trace time, still go to the log); File_Gamma=1.0 writes the linear values unencoded, as
  # candela writes its OpenGL-model (display-referred) output.
  povray=("$POVRAY" "+I$pov" "+W$SIZE" "+H$SIZE" "+WT$THREADS" -D -A -V +FN File_Gamma=1.0
          "+O$OUT_DIR/$name.povray.png")
  cw=() cc=() pw=() pc=()
  for ((i = 0; i < RUNS; ++i)); do  # alternately, so that a change in machine load hits both
    read -r w c < <(run_timed "${candela[@]}" -q); cw+=("$w"); cc+=("$c")
    read -r w c < <(run_timed "${povray[@]}"); pw+=("$w"); pc+=("$c")
  done
  # Each renderer's own account of its render phase: candela's "render X s" (one more run,
  # untimed, without -q), POV-Ray's "Trace Time" statistic (median of the runs above).
  run_timed "${candela[@]}" > /dev/null
  c_rnd=$(tr '\r' '\n' < "$LOG" | sed -n 's/.*, render \([0-9.]*\) s).*/\1/p' | tail -1)
  # shellcheck disable=SC2046  # one number per word
  p_rnd=$(median $(sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$LOG"))
  c=$(median "${cw[@]}") p=$(median "${pw[@]}")
  c_cpu=$(median "${cc[@]}") p_cpu=$(median "${pc[@]}")
  printf '%-13s %9.3f %9.3f %7s   %9.3f %9.3f %7s   %9.3f %9.3f\n' "$name" "$c" "$p" \
    "$(ratio "$p" "$c")" "$c_cpu" "$p_cpu" "$(ratio "$p_cpu" "$c_cpu")" "$c_rnd" "$p_rnd"
  echo "    $name wall s: candela ${cw[*]}; povray ${pw[*]}" >&2
done
echo
echo "s: wall-clock seconds from start to exit (parse, render, PNG); ratio: povray / candela"
echo "(> 1: candela is faster); cpu: user + sys seconds of all threads; rnd: each renderer's own"
echo "render time (candela 'render', POV-Ray 'Trace Time'). Load average after: $(cut -d' ' -f1-3 /proc/loadavg)."
echo "Renders: $OUT_DIR/NAME.candela.png, $OUT_DIR/NAME.povray.png"
