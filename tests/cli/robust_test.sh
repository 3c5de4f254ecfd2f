#!/usr/bin/env bash
# Issue 17, the renderer's side, through the CLI: settings that need far more memory than is
# available are refused before allocating (exit 1, the setting's JSON pointer and the estimate;
# CANDELA_MEMORY_LIMIT_BYTES makes "100 times too large" deterministic), and hostile values
# inside the load-time limits render finite images.
# Usage: robust_test.sh PATH/TO/candela TEST_NAME
set -u
bin=$1
name=$2
here=$(cd "$(dirname "$0")" && pwd)
cornell=$here/../../scenes/cornell_box.json
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# The Cornell box at 16 x 16 with one change (Python on the parsed scene s), as $dir/s.json.
variant() {
  python3 -c "import json,sys; s=json.load(open('$cornell')); s['camera']['resolution']=[16,16]; exec(sys.argv[1]); json.dump(s, open('$dir/s.json','w'))" "$1"
}

# refused LIMIT PATTERN... -- ARGS: with CANDELA_MEMORY_LIMIT_BYTES=LIMIT, candela ARGS exits 1
# at once with one line holding every PATTERN.
refused() {
  local limit=$1; shift
  local patterns=()
  while [ "$1" != "--" ]; do patterns+=("$1"); shift; done
  shift
  CANDELA_MEMORY_LIMIT_BYTES=$limit "$bin" "$@" -q > "$dir/out.txt" 2>&1
  local got=$?
  [ "$got" = 1 ] || fail "exit status $got, expected 1: $(cat "$dir/out.txt")"
  for p in "${patterns[@]}" "need about" "available"; do
    grep -qF -- "$p" "$dir/out.txt" || fail "output lacks '$p': $(cat "$dir/out.txt")"
  done
  [ "$(grep -c . "$dir/out.txt")" -le 3 ] || fail "more than one error line: $(cat "$dir/out.txt")"
}

# load_error POINTER ARGS: rendering $dir/s.json with ARGS exits 1 with one line naming POINTER.
load_error() {
  local pointer=$1; shift
  "$bin" render "$dir/s.json" "$@" -q -o "$dir/o.pfm" > "$dir/out.txt" 2>&1
  local got=$?
  [ "$got" = 1 ] || fail "exit status $got, expected 1: $(cat "$dir/out.txt")"
  grep -q "^candela: error: .*s.json: $pointer: expected" "$dir/out.txt" || fail "no error at $pointer: $(cat "$dir/out.txt")"
}

# finite ARGS: candela ARGS -o $dir/o.pfm exits 0 and every value of the image is finite.
finite() {
  "$bin" render "$@" -q -o "$dir/o.pfm" > "$dir/out.txt" 2>&1 || fail "exit $?: $(cat "$dir/out.txt")"
  python3 - "$dir/o.pfm" <<'PY' || fail "non-finite image ($*): $(cat "$dir/out.txt")"
import math, struct, sys
with open(sys.argv[1], 'rb') as f:
    f.readline(); f.readline(); scale = float(f.readline()); raw = f.read()
v = struct.unpack(('<' if scale < 0 else '>') + 'f' * (len(raw) // 4), raw)
sys.exit(0 if all(math.isfinite(x) for x in v) else 1)
PY
}

case $name in
  memory_photon)  # about 2 x 10^6 photons stored x 145 bytes: 100 times the limit
    variant "s['render']['photon'] = {'count': 1e6, 'caustic_count': 0}"
    refused 2.5e6 "s.json: /render/photon/count" "photons stored" -- render "$dir/s.json" -i photon -o "$dir/o.png" ;;
  memory_sppm)  # 10^6 photons per pass x 32 bytes
    variant "s['render']['sppm'] = {'photons': 1e6}"
    refused 3.2e5 "s.json: /render/sppm/photons" "photons per pass" -- render "$dir/s.json" -i sppm -o "$dir/o.png" ;;
  memory_radiosity_patches)  # 10^6 patches x about 500 bytes
    variant "s['render']['radiosity'] = {'patches': 1e6}"
    refused 5e6 "s.json: /render/radiosity/patches" "radiosity patches" -- render "$dir/s.json" -i radiosity -o "$dir/o.png" ;;
  memory_radiosity_patch_area)  # 10^13 patches: beyond any machine, no limit needed
    variant "s['render']['radiosity'] = {'patch_area': 1e-300}"
    refused "" "s.json: /render/radiosity/patch_area" "radiosity patches" -- render "$dir/s.json" -i radiosity -o "$dir/o.png" ;;
  memory_radiosity_matrix)  # 1.77 x 10^4 patches: a 1.25 GB matrix, a 9 MB mesh
    variant "s['render']['radiosity'] = {'patches': 15000, 'method': 'full'}"
    refused 1.2e7 "s.json: /render/radiosity/patches" "form factors of the full matrix" -- render "$dir/s.json" -i radiosity -o "$dir/o.png" ;;
  memory_radiosity_links)  # a sphere of ~1900 triangles: ~10^6 initial links x 16 bytes
    variant "s['shapes'].append({'type': 'sphere', 'center': [0, 1, 0], 'radius': 0.2, 'material': 'white'}); s['render']['radiosity'] = {'method': 'hierarchical', 'patches': 200}"
    refused 1.7e5 "s.json: /render/radiosity/patches" "initial links between the" -- render "$dir/s.json" -i radiosity -o "$dir/o.png" ;;
  memory_film)  # 1000 x 1000 pixels x 68 bytes
    variant "pass"
    refused 6.8e5 "s.json: /camera/resolution" "1000 x 1000 film" -- render "$dir/s.json" --resolution 1000,1000 -o "$dir/o.png" ;;
  memory_dipole)  # a sphere of area 0.50 at dipole_spacing 1e-4: 5.0e7 samples x 176 bytes
    variant "s['materials']['skin'] = {'type': 'subsurface', 'sigma_a': [1, 1, 1], 'sigma_s': [10, 10, 10], 'method': 'dipole'}; s['shapes'].append({'type': 'sphere', 'center': [0, 1, 0], 'radius': 0.2, 'material': 'skin'}); s['render']['path'] = {'dipole_spacing': 1e-4}"
    refused 8.8e7 "s.json: /render/path/dipole_spacing" "5.03e+07 subsurface irradiance samples on material 'skin'" -- render "$dir/s.json" -i path -o "$dir/o.png"
    # 5e17 samples: more than any machine (and than size_t's count of them) without a limit.
    "$bin" render "$dir/s.json" -i path --set path.dipole_spacing=1e-9 -q -o "$dir/o.png" > "$dir/out.txt" 2>&1
    [ $? = 1 ] || fail "spacing 1e-9: not refused: $(cat "$dir/out.txt")"
    grep -qF -- "--set path.dipole_spacing=1e-9: 5.03e+17 subsurface irradiance samples on material 'skin' (area 0.503 at spacing 1e-09) are too many (at most 1e10)" "$dir/out.txt" || fail "spacing 1e-9: $(cat "$dir/out.txt")" ;;
  # The issue's reproducers are refused at load (scene/scene_limits.h: exit 1 and the JSON
  # pointer); the largest values inside the limits render finite images.
  huge_emissive_sphere)  # radius 1e200: NaN in local and whitted before
    variant "s['shapes'].append({'type': 'sphere', 'center': [0, 1, 0], 'radius': 1e200, 'material': 'light'})"
    load_error "/shapes/8/radius" -i local
    variant "s['shapes'].append({'type': 'sphere', 'center': [0, 1, 0], 'radius': 1e14, 'material': 'light'})"
    for i in local whitted; do finite "$dir/s.json" -i $i --spp 2; done ;;
  point_light_overflow)  # attenuation [1e-300, 0, 0]: f(d) = 1e300, inf in float
    variant "s['lights'] = [{'type': 'point', 'position': [0, 1.5, 0], 'intensity': [1, 1, 1], 'attenuation': [1e-300, 0, 0]}]"
    load_error "/lights/0/attenuation" -i path
    # f(d) = 1e20, the limit: radiances above the film's 1e18 are dropped as bad samples.
    variant "s['lights'] = [{'type': 'point', 'position': [0, 1.5, 0], 'intensity': [1, 1, 1], 'attenuation': [1e-20, 0, 0]}]; s['render']['photon'] = {'count': 20000, 'caustic_count': 2000}; s['render']['sppm'] = {'photons': 20000}; s['render']['radiosity'] = {'patches': 150, 'indirect_rays': 16}"
    for i in local whitted path photon sppm radiosity gl; do
      finite "$dir/s.json" -i $i --spp 2
      # photon and sppm spread the light's power over photons; gl clamps colours to [0, 1] as
      # OpenGL 2.1 does (section 2.14.1): neither meets a bad sample here.
      [ $i = photon ] || [ $i = sppm ] || [ $i = gl ] || grep -qF "replaced by black" "$dir/out.txt" || fail "$i: no bad-sample count: $(cat "$dir/out.txt")"
    done ;;
  photon_power_overflow)  # albedo 1e12, attenuation [0, 0, 1e-300] (photon), albedo 2^53+1 (sppm)
    variant "s['materials']['white']['albedo'] = [1e12, 0.7, 0.7]"
    load_error "/materials/white/albedo" -i photon
    variant "s['materials']['white']['albedo'] = [1000, 0.7, 0.7]; s['render']['photon'] = {'count': 20000, 'caustic_count': 2000}"
    finite "$dir/s.json" -i photon --spp 1
    variant "s['lights'] = [{'type': 'point', 'position': [0, 1.5, 0], 'intensity': [1, 1, 1], 'attenuation': [0, 0, 1e-300]}]"
    load_error "/lights/0/attenuation" -i photon
    variant "s['lights'] = [{'type': 'point', 'position': [0, 1.5, 0], 'intensity': [1, 1, 1], 'attenuation': [0, 0, 1e-20]}]; s['render']['photon'] = {'count': 20000, 'caustic_count': 2000}"
    finite "$dir/s.json" -i photon --spp 1
    variant "s['materials']['white']['albedo'] = [2**53 + 1, 0.7, 0.7]"
    load_error "/materials/white/albedo" -i sppm
    variant "s['materials']['white']['albedo'] = [1000, 0.7, 0.7]; s['render']['sppm'] = {'photons': 20000}"
    finite "$dir/s.json" -i sppm --spp 2 ;;
  radiosity_analytic_full)  # unoccluded analytic rows above 1 diverged (2.9e143 W, inf)
    variant "s['render']['radiosity'] = {'method': 'full', 'form_factors': 'analytic', 'reciprocal': False, 'patches': 150}"
    for solver in jacobi shooting gauss_seidel; do
      finite "$dir/s.json" -i radiosity --spp 1 --set radiosity.solver=$solver
      grep -qF "form-factor rows summed above 1" "$dir/out.txt" || fail "no row warning: $(cat "$dir/out.txt")"
    done ;;
  untraceable_rays)  # a camera at 2^63: Embree asserted ray.valid() (SIGABRT) before
    variant "s['camera']['position'] = [2.0**63, 1, 6.8]"
    load_error "/camera/position" -i path
    # Rays Embree cannot trace never reach it (geometry/accel.cpp; robustness_test.cpp builds
    # them directly, as no scene inside the limits makes them); at the limit, images are finite.
    variant "s['camera']['position'] = [1e15, 1, 6.8]"
    for i in local whitted path; do finite "$dir/s.json" -i $i --spp 1; done ;;
  mutant_reproducers)  # tests/data/mutants: what the mutation fuzzer found before issue 17's fixes
    for case in "1160 path /shapes/2/transform" "1198 photon /shapes/5/center" "425 path /materials/plastic/base"; do
      read -r index integrator pointer <<< "$case"
      file=$here/../data/mutants/mutant_${index}_${integrator}.json
      "$bin" render "$file" -i "$integrator" --resolution 16,16 --spp 1 -q -o "$dir/o.pfm" > "$dir/out.txt" 2>&1
      got=$?
      [ "$got" = 1 ] || fail "$file: exit status $got, expected 1: $(cat "$dir/out.txt")"
      grep -q "^candela: error: .*mutant_${index}_${integrator}.json: $pointer: expected" "$dir/out.txt" || fail "$file: no error at $pointer: $(cat "$dir/out.txt")"
    done ;;
  *) fail "unknown test $name" ;;
esac
echo PASS
