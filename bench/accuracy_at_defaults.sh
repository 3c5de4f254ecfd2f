#!/usr/bin/env bash
# Accuracy and render time at DEFAULT settings (issue 18): on Bitterli's Cornell box
# (../shared/verify/cornell/bitterli_cc0/) and on scenes/cornell_box.json, every global
# illumination integrator renders with only `-i NAME` and is compared with a `path` reference
# (`candela compare --reference`: image mean within 1 %, every 4x4 and 8x8 block within 2 %, each
# + 5 standard errors of render and reference together). With BASELINE set, the default render
# times are also measured against that older build (same scene files, same machine).
#
# usage: bench/accuracy_at_defaults.sh [RESOLUTION] [BUILD_DIR]
#   RESOLUTION  image width = height (default 128; 128 uses tests/data/reference/, any other size
#               renders its reference once with bench/make_reference.sh into BUILD_DIR/references/)
# environment:
#   INTEGRATORS="path radiosity photon sppm"
#   REFERENCE_SPP=1024   samples per pixel of a reference rendered here
#   BASELINE=/path/to/older/candela   also time `render -i NAME` at defaults with it (ratio)
#   RUNS=3               timed runs per integrator and build (the median is reported)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
res=${1:-128}
build=${2:-$root/build}
[[ $build = /* ]] || build=$root/$build
candela=$build/candela
integrators=${INTEGRATORS:-"path radiosity photon sppm"}
ref_spp=${REFERENCE_SPP:-1024}
runs=${RUNS:-3}
bitterli=$root/../shared/verify/cornell/bitterli_cc0/tungsten_scene.json
[[ -x $candela ]] || { echo "accuracy_at_defaults: no $candela (build it first)" >&2; exit 2; }

echo "# accuracy at default settings: $candela, ${res}x${res}"
echo "# machine: $(nproc) CPUs, $(lscpu | sed -n 's/^Model name: *//p' | head -1), load average$(uptime | sed 's/.*load average//')"
status=0
for scene in "$bitterli" "$root/scenes/cornell_box.json"; do
  name=$(basename "$scene" .json)
  [[ $name == tungsten_scene ]] && name=bitterli_cornell
  reference=$root/tests/data/reference/${name}_path_128.exr
  if [[ $res != 128 ]]; then
    reference=$build/references/${name}_path_${res}_${ref_spp}.exr
    if [[ ! -f $reference ]]; then
      mkdir -p "$build/references"
      "$root/bench/make_reference.sh" "$scene" "$reference" "$res" "$res" "$ref_spp" "$build"
    fi
  fi
  echo
  echo "## $scene"
  # shellcheck disable=SC2086
  "$candela" compare "$scene" -i ${integrators// /,} --resolution "$res,$res" \
    --reference "$reference" || status=2
done

if [[ -n ${BASELINE:-} ]]; then
  echo
  echo "## render time at defaults (wall seconds of \`candela render SCENE -i NAME\`, median of $runs): $candela vs $BASELINE"
  tmp=$(mktemp -d /tmp/candela_defaults.XXXXXX)
  trap 'rm -rf "$tmp"' EXIT
  "$candela" convert "$bitterli" "$tmp/bitterli.json" > /dev/null
  printf '%-18s %-10s %10s %10s %8s\n' scene integrator new_s baseline_s ratio
  for scene in "$tmp/bitterli.json" "$root/scenes/cornell_box.json"; do
    for integrator in $integrators; do
      new=() old=()
      for ((r = 0; r < runs; ++r)); do
        for which in new old; do
          bin=$candela
          [[ $which == old ]] && bin=$BASELINE
          t0=$(date +%s.%N)
          "$bin" render "$scene" -i "$integrator" -q -o "$tmp/out.exr" > /dev/null 2>&1
          t=$(awk -v a="$(date +%s.%N)" -v b="$t0" 'BEGIN { print a - b }')
          if [[ $which == new ]]; then new+=("$t"); else old+=("$t"); fi
        done
      done
      median() { printf '%s\n' "$@" | sort -g | sed -n "$(( ($# + 1) / 2 ))p"; }
      n=$(median "${new[@]}") o=$(median "${old[@]}")
      printf '%-18s %-10s %10.2f %10.2f %8.2f\n' "$(basename "$scene" .json)" "$integrator" "$n" "$o" \
        "$(awk -v a="$n" -v b="$o" 'BEGIN { print a / b }')"
    done
  done
fi
exit $status
