#!/usr/bin/env bash
# Renders a reference image with `path` (an EXR whose "variance" layer holds each pixel's
# variance, so comparisons against it count its noise: film/reference_comparison.h).
# usage: bench/make_reference.sh SCENE OUT.exr WIDTH HEIGHT SPP [BUILD_DIR]
# The references in tests/data/reference/ were made with (see its README.md):
#   bench/make_reference.sh scenes/cornell_box.json tests/data/reference/cornell_box_path_128.exr 128 128 2048
#   bench/make_reference.sh ../shared/verify/cornell/bitterli_cc0/tungsten_scene.json \
#     tests/data/reference/bitterli_cornell_path_128.exr 128 128 2048
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
[[ $# -ge 5 ]] || { echo "usage: $0 SCENE OUT.exr WIDTH HEIGHT SPP [BUILD_DIR]" >&2; exit 2; }
build=${6:-$root/build}
"$build/candela" render "$1" -i path --spp "$5" --seed 20261217 --resolution "$3,$4" -q -o "$2"
echo "make_reference: $2 ($3x$4, path, $5 spp) from $1"
