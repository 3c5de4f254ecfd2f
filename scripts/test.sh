#!/usr/bin/env bash
# Builds candela (Release, warnings as errors), checks the include layers (scripts/check_layers.sh,
# docs/ARCHITECTURE.md), runs every test with ctest, then the conformance scenes of
# ../shared/conformance with every integrator.
# Usage: scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh -DCANDELA_WERROR=ON -DCANDELA_BUILD_TESTS=ON
scripts/check_layers.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"

conformance=../shared/conformance/check.sh
if [ -x "$conformance" ] || [ -f "$conformance" ]; then
  for integrator in $(build/candela integrators --names); do
    bash "$conformance" build/candela "$integrator"
  done
  # conformance/next: files.json holds the keys of the interchange issue (non-planar quad and
  # polygon, colours as one number, ply and gltf shapes), which has landed; media.json waits for
  # the media and subsurface issues (then: bash "$conformance" build/candela "$integrator" next).
  next=../shared/conformance/next
  for integrator in $(build/candela integrators --names); do
    build/candela info "$next/files.json" > /dev/null
    out=$(mktemp --suffix=.pfm)
    build/candela render "$next/files.json" -i "$integrator" --spp 1 -q -o "$out" > /dev/null
    [ -s "$out" ] || { echo "conformance next/files.json: $integrator wrote no image"; exit 1; }
    rm -f "$out"
  done
  echo "conformance next/files.json: passed with every integrator"
else
  echo "test: $conformance not found; conformance scenes skipped"
fi
