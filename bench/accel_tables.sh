#!/usr/bin/env bash
# The measurements of docs/ACCELERATION.md in one run: bench/accel_bench's tables (build time,
# memory, SAH cost, single-thread Mrays/s of camera, diffuse and shadow rays for each
# render.accel structure on the Cornell box, the trefoil knot, the teapot in a stadium and 100k-
# and 1M-triangle terrains) and the traversal heat maps of docs/accel_heatmap_*.png.
# Usage: bench/accel_tables.sh [SCENE...]   (after the README's set-up command; prints Markdown)
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bench/accel_bench ] || cmake --build build --target accel_bench candela_cli
echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'); $(date -u +%Y-%m-%d); commit $(git rev-parse --short HEAD)"
build/bench/accel_bench "$@" 2> /dev/null
# Heat maps: `local` (camera and shadow rays only), 320x240, one sample per pixel.
if [ $# -eq 0 ]; then
  for a in bvh kdtree grid; do
    for s in stadium cornell; do
      scene=scenes/teapot_in_stadium.json res=320,240
      [ $s = cornell ] && scene=scenes/cornell_box.json res=256,256
      build/candela render $scene -i local --spp 1 --resolution $res --accel "$a" \
        --accel-heatmap "docs/accel_heatmap_${s}_$a.png" -o "/tmp/candela_${s}_$a.png" 2>&1 |
        grep -E "wrote 'docs|\(local" | sed 's/^/    /'
    done
  done
  echo
  echo "Heat maps written: docs/accel_heatmap_{stadium,cornell}_{bvh,kdtree,grid}.png"
fi
