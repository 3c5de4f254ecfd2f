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
  # conformance/next: the keys of the open batch (files.json: interchange; media.json: media,
  # fog, interface, filled dielectrics, grid media, subsurface with both methods), all landed.
  for integrator in $(build/candela integrators --names); do
    bash "$conformance" build/candela "$integrator" next
  done
  # Every key with candela's own acceleration structures too (render.accel through
  # CANDELA_ACCEL; docs/ACCELERATION.md).
  for accel in bvh kdtree grid; do
    for integrator in $(build/candela integrators --names); do
      echo "accel $accel:"
      CANDELA_ACCEL=$accel bash "$conformance" build/candela "$integrator"
    done
  done
else
  echo "test: $conformance not found; conformance scenes skipped"
fi
