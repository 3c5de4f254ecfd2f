#!/usr/bin/env bash
# Times whole CLI renders of every scene in scenes/ and prints a table: scene, resolution,
# integrator, seconds (wall clock of `candela render`, so loading, BVH build, render and image
# write). Uses hyperfine when it is installed, else bash's `time` builtin.
#
# usage: bench/render_times.sh [BUILD_DIR] [-- extra render arguments...]
#   BUILD_DIR  where the candela executable is (default: build-bench, else build)
# environment:
#   RUNS=3     timed runs per scene (after one warm-up run); the table shows mean and min
#   FORMAT=exr output image format (exr, pfm or png); images go to a temporary folder
# e.g.  bench/render_times.sh build-bench -- --threads 1
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=""
if [[ $# -gt 0 && $1 != "--" ]]; then build=$1; shift; fi
if [[ $# -gt 0 && $1 == "--" ]]; then shift; fi
extra=("$@")
if [[ -z $build ]]; then
  if [[ -x $root/build-bench/candela ]]; then build=$root/build-bench; else build=$root/build; fi
fi
[[ $build = /* ]] || build=$root/$build
candela=$build/candela
if [[ ! -x $candela ]]; then
  echo "render_times.sh: no candela executable at $candela (build it first)" >&2
  exit 2
fi
runs=${RUNS:-3}
format=${FORMAT:-exr}
out=$(mktemp -d /tmp/candela_render_times.XXXXXX)
trap 'rm -rf "$out"' EXIT

if command -v hyperfine >/dev/null 2>&1; then timer=hyperfine; else timer="bash time"; fi
echo "# candela render times: $candela, $runs runs + 1 warm-up per scene, timer: $timer"
echo "# machine: $(nproc) CPUs, $(lscpu | sed -n 's/^Model name: *//p' | head -1), load average$(uptime | sed 's/.*load average//')"
printf '%-24s %-10s %-10s %10s %10s\n' scene resolution integrator mean_s min_s
printf '%-24s %-10s %-10s %10s %10s\n' ------------------------ ---------- ---------- ---------- ----------

# Seconds of one run of "$@" (wall clock), or "failed".
time_once() {
  local TIMEFORMAT=%R t
  if t=$( { time "$@" >/dev/null 2>"$out/stderr" ; } 2>&1 ); then echo "$t"; else echo failed; fi
}

for scene in "$root"/scenes/*.json; do
  name=$(basename "$scene" .json)
  info=$("$candela" info "$scene" 2>/dev/null) || info=""
  # `candela info` prints "camera ... WxH" and "render integrator NAME, spp N, seed S".
  resolution=$(sed -n 's/^camera .*, \([0-9]*x[0-9]*\)$/\1/p' <<<"$info")
  integrator=$(sed -n 's/^render *integrator \([^,]*\),.*/\1/p' <<<"$info")
  cmd=("$candela" render "$scene" -o "$out/$name.$format" -q "${extra[@]}")
  for arg in "${extra[@]}"; do  # an --integrator override is what runs
    if [[ ${prev:-} == "-i" || ${prev:-} == "--integrator" ]]; then integrator=$arg; fi
    prev=$arg
  done
  if [[ $timer == hyperfine ]]; then
    if hyperfine --style none --warmup 1 --runs "$runs" --export-json "$out/$name.json" \
         -- "$(printf '%q ' "${cmd[@]}")" >/dev/null 2>&1; then
      read -r mean min < <(python3 -c 'import json,sys; r=json.load(open(sys.argv[1]))["results"][0]; print(f"{r[\"mean\"]:.3f} {r[\"min\"]:.3f}")' "$out/$name.json")
    else
      mean=failed min=failed
    fi
  else
    warm=$(time_once "${cmd[@]}")
    if [[ $warm == failed ]]; then
      mean=failed min=failed
    else
      times=()
      for ((i = 0; i < runs; ++i)); do times+=("$(time_once "${cmd[@]}")"); done
      read -r mean min < <(printf '%s\n' "${times[@]}" |
        awk '/failed/ {bad=1} {s+=$1; if (NR==1 || $1<m) m=$1} END {if (bad) print "failed failed"; else printf "%.3f %.3f\n", s/NR, m}')
    fi
  fi
  printf '%-24s %-10s %-10s %10s %10s\n' "$name" "${resolution:-?}" "${integrator:-?}" "$mean" "$min"
  if [[ $mean == failed && -s $out/stderr ]]; then sed 's/^/#   /' "$out/stderr" | head -3; fi
done
