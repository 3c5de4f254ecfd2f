#!/usr/bin/env bash
# CLI tests: bad input gives one clear error and exit status 1; Ctrl-C writes the image so far
# and exits 130; renders are identical whatever the thread count.
# Usage: cli_test.sh PATH/TO/candela TEST_NAME
set -u
bin=$1
name=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# A small valid scene: a sphere on a quad, one point light.
scene() {
  cat > "$dir/s.json" <<JSON
{
  "camera": {"position": [0, 1, 5], "look_at": [0, 0.5, 0], "fov": 40, "resolution": [${W:-64}, ${H:-48}]},
  "render": {"integrator": "${INTEGRATOR:-local}", "spp": ${SPP:-1}},
  "materials": {"grey": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]},
                "gold": {"type": "phong", "diffuse": [1, 0.8, 0], "specular": [1, 1, 1], "shininess": 50}},
  "lights": [{"type": "point", "position": [2, 4, 3], "intensity": [10, 10, 10]}],
  "shapes": [
    {"type": "sphere", "center": [0, 0.5, 0], "radius": 0.5, "material": "${MATERIAL:-gold}"},
    {"type": "quad", "vertices": [[-2, 0, -2], [-2, 0, 2], [2, 0, 2], [2, 0, -2]], "material": "grey"}
  ]
}
JSON
}

# expect_error STATUS PATTERN... -- ARGS: runs candela ARGS, checks the exit status and that the
# output contains every PATTERN (fixed strings).
expect_error() {
  local status=$1; shift
  local patterns=()
  while [ "$1" != "--" ]; do patterns+=("$1"); shift; done
  shift
  "$bin" "$@" > "$dir/out.txt" 2>&1
  local got=$?
  [ "$got" = "$status" ] || fail "exit status $got, expected $status: $(cat "$dir/out.txt")"
  for p in "${patterns[@]}"; do
    grep -qF -- "$p" "$dir/out.txt" || fail "output lacks '$p': $(cat "$dir/out.txt")"
  done
  [ "$(grep -c . "$dir/out.txt")" -le 3 ] || fail "more than one error line: $(cat "$dir/out.txt")"
}

# interrupt MAX_SECONDS ARGS...: runs candela ARGS (output in $dir/log.txt) in the background,
# sends SIGINT after 1 s, waits; fails if it took MAX_SECONDS or more to end after the signal.
# Sets $status to candela's exit status.
interrupt() {
  local max=$1; shift
  "$bin" "$@" > "$dir/log.txt" 2>&1 &
  local pid=$!
  sleep 1
  kill -INT $pid
  local start end
  start=$(date +%s.%N)
  wait $pid
  status=$?
  end=$(date +%s.%N)
  python3 -c "import sys; sys.exit(0 if $end - $start < $max else 1)" || fail "$*: took $(python3 -c "print($end - $start)") s to stop"
}

# A scene file with one key replaced, written to $dir/bad.json.
bad() { python3 -c "import json,sys; s=json.load(open('$dir/s.json')); exec(sys.argv[1]); json.dump(s, open('$dir/bad.json','w'))" "$1"; }

case $name in
  unknown_integrator)
    scene
    expect_error 1 "unknown integrator 'phtoon'" "known: local" -- render "$dir/s.json" -i phtoon -o "$dir/o.png" ;;
  unknown_integrator_in_file)
    INTEGRATOR=pth scene
    expect_error 1 "s.json" "/render/integrator" "unknown integrator 'pth'" "known: local" -- render "$dir/s.json" -o "$dir/o.png" ;;
  missing_scene)
    expect_error 1 "$dir/nope.json" -- render "$dir/nope.json" -o "$dir/o.png" ;;
  malformed_json)
    printf '{\n  "camera": {\n    "fov": 40,,\n  }\n}\n' > "$dir/bad.json"
    expect_error 1 "bad.json:3" "invalid JSON" -- render "$dir/bad.json" -o "$dir/o.png" ;;
  scene_not_a_file)
    # /dev/zero never ends: refused before reading (issue 17); so is a directory.
    expect_error 1 "/dev/zero: not a regular file" -- render /dev/zero -o "$dir/o.png"
    mkdir "$dir/d.json"
    expect_error 1 "d.json: not a regular file" -- render "$dir/d.json" -o "$dir/o.png" ;;
  huge_string_value)
    # A 10 MB string: quoted with at most 100 characters, in well under the 20 s it took.
    scene; bad "s['shapes'][0]['type'] = 'x' * 10000000"
    expect_error 1 "/shapes/0/type" "... (10000000 characters)" "valid shape types: sphere" -- render "$dir/bad.json" -o "$dir/o.png"
    [ "$(wc -c < "$dir/out.txt")" -lt 400 ] || fail "error line longer than 400 bytes" ;;
  deep_nesting)
    # 10^5 levels of [[[...]]] at "lights" overflowed the stack (SIGSEGV).
    scene; python3 -c "import sys; t=open('$dir/s.json').read().rstrip().rstrip('}'); open('$dir/bad.json','w').write(t + ', \"extra\": ' + '['*100000 + ']'*100000 + '}')"
    expect_error 1 "bad.json:" "nested deeper than 256 levels" -- render "$dir/bad.json" -o "$dir/o.png" ;;
  unknown_key)
    scene; bad "s['lights'][0]['postion'] = s['lights'][0].pop('position')"
    expect_error 1 "bad.json" "/lights/0/postion" "did you mean 'position'" -- render "$dir/bad.json" -o "$dir/o.png" ;;
  non_finite_number)
    scene; sed 's/"radius": 0.5/"radius": 1e999/' "$dir/s.json" > "$dir/bad.json"
    # JSON has no NaN; an overflowing literal is the way a non-finite number reaches a file.
    expect_error 1 "bad.json:" "1e999" -- render "$dir/bad.json" -o "$dir/o.png" ;;
  negative_radius)
    scene; bad "s['shapes'][0]['radius'] = -1"
    expect_error 1 "/shapes/0/radius" "-1" -- render "$dir/bad.json" -o "$dir/o.png" ;;
  bad_cutoff)
    scene; bad "s['lights'][0].update({'type': 'spot', 'direction': [0, -1, 0], 'cutoff': 120})"
    expect_error 1 "/lights/0/cutoff" "120" -- render "$dir/bad.json" -o "$dir/o.png" ;;
  unknown_material)
    MATERIAL=gld scene
    expect_error 1 "/shapes/0/material" "gld" "did you mean 'gold'" -- render "$dir/s.json" -o "$dir/o.png" ;;
  missing_mesh_file)
    scene; bad "s['shapes'].append({'type': 'obj', 'file': 'meshes/missing.obj', 'material': 'grey'})"
    expect_error 1 "/shapes/2/file" "missing.obj" -- render "$dir/bad.json" -o "$dir/o.png" ;;
  empty_scene)
    scene; bad "s['shapes'] = []"
    expect_error 1 "bad.json" "no shapes" -- render "$dir/bad.json" -o "$dir/o.png" ;;
  wrong_length)
    scene; bad "s['lights'][0]['position'] = [1, 2]"
    expect_error 1 "/lights/0/position" "3" -- render "$dir/bad.json" -o "$dir/o.png" ;;
  bad_output_format)
    scene
    expect_error 1 "o.tga" ".exr, .pfm, .png" -- render "$dir/s.json" -o "$dir/o.tga"
    [ ! -e "$dir/o.tga" ] || fail "wrote a file in an unknown format" ;;
  accel_choices_and_heatmap)
    scene
    expect_error 1 "--accel bvhh" "embree, bvh, kdtree, grid, brute" -- render "$dir/s.json" --accel bvhh -o "$dir/o.png"
    expect_error 1 "--accel-heatmap" "Embree does not count" -- render "$dir/s.json" --accel-heatmap "$dir/h.png" -o "$dir/o.png"
    CANDELA_ACCEL=nope expect_error 1 "unknown acceleration structure 'nope'" "CANDELA_ACCEL" -- render "$dir/s.json" -o "$dir/o.png"
    # candela's structures share one primitive test: bit-identical images; Embree's differs only
    # at silhouettes (float rounding), so its image mean agrees closely.
    for a in embree bvh kdtree grid brute; do
      INTEGRATOR=whitted SPP=4 scene
      "$bin" render "$dir/s.json" -q --accel $a -o "$dir/$a.pfm" || fail "render --accel $a"
    done
    for a in kdtree grid brute; do cmp -s "$dir/bvh.pfm" "$dir/$a.pfm" || fail "--accel $a differs from bvh"; done
    python3 - "$dir/embree.pfm" "$dir/bvh.pfm" <<'PY' || fail "embree and bvh images differ"
import struct, sys
def mean(path):
    with open(path, 'rb') as f:
        f.readline(); w, h = map(int, f.readline().split()); scale = float(f.readline())
        data = f.read()
    v = struct.unpack(('<' if scale < 0 else '>') + 'f' * (3 * w * h), data)
    return sum(v) / len(v)
a, b = mean(sys.argv[1]), mean(sys.argv[2])
sys.exit(0 if abs(a - b) <= 1e-3 * a else 1)
PY
    "$bin" render "$dir/s.json" --accel kdtree --accel-heatmap "$dir/h.png" -o "$dir/o.exr" > "$dir/log.txt" 2>&1 || fail "heat map: $(cat "$dir/log.txt")"
    [ -s "$dir/h.png" ] || fail "no heat map"
    grep -q "wrote '$dir/h.png': work per camera sample" "$dir/log.txt" || fail "no heat map line: $(cat "$dir/log.txt")"
    grep -q "accel kdtree: 3 primitives" "$dir/log.txt" || fail "no structure report: $(cat "$dir/log.txt")"
    grep -q "traversal.nodes" "$dir/o.exr" || fail "no traversal layer in the EXR" ;;
  bad_setting)
    scene
    expect_error 1 "modle" "model" -- render "$dir/s.json" --set local.modle=brdf -o "$dir/o.png"
    expect_error 1 "opengl, brdf" -- render "$dir/s.json" --set local.model=phong -o "$dir/o.png" ;;
  settings_in_file_checked)
    scene; bad "s['render']['local'] = {'shadow': True}"
    expect_error 1 "/render/local/shadow" "did you mean 'shadows'" -- render "$dir/bad.json" -o "$dir/o.png" ;;
  info)
    scene
    "$bin" info "$dir/s.json" > "$dir/info.txt" 2>&1 || fail "info failed: $(cat "$dir/info.txt")"
    grep -q "shapes *2" "$dir/info.txt" || fail "$(cat "$dir/info.txt")"
    grep -q "triangles *2" "$dir/info.txt" || fail "$(cat "$dir/info.txt")"
    grep -q "lights *1" "$dir/info.txt" || fail "$(cat "$dir/info.txt")" ;;
  threads_identical)
    SPP=4 scene
    "$bin" render "$dir/s.json" --threads 1 -q -o "$dir/t1.pfm" || fail "render failed"
    "$bin" render "$dir/s.json" --threads 2 -q -o "$dir/t2.pfm" || fail "render failed"
    cmp -s "$dir/t1.pfm" "$dir/t2.pfm" || fail "images differ between 1 and 2 threads" ;;
  sigint_writes_partial_image)
    # Large enough to run for minutes; Ctrl-C after 1 s must stop it at the next tile and write
    # the image and the checkpoint. The bound is generous (a loaded 2-core CI machine writes the
    # 56 MiB checkpoint slowly): it only tells stopping from running to the end.
    W=1024 H=1024 SPP=4096 scene
    interrupt 10.0 render "$dir/s.json" --threads 2 -o "$dir/partial.pfm"
    [ "$status" = 130 ] || fail "exit status $status, expected 130: $(cat "$dir/log.txt")"
    [ -s "$dir/partial.pfm" ] || fail "no partial image written"
    head -c 20 "$dir/partial.pfm" | head -2 | tail -1 | grep -q "1024 1024" || fail "bad PFM header"
    grep -q "interrupted" "$dir/log.txt" || fail "no interruption message: $(cat "$dir/log.txt")" ;;
  path_interrupt_resume_identical)
    # Ctrl-C writes the image and a checkpoint; --resume continues to the same image, byte for
    # byte (EXR with its AOV layers), as a render that was never interrupted.
    INTEGRATOR=path W=256 H=192 SPP=256 MATERIAL=grey scene
    "$bin" render "$dir/s.json" --threads 2 -o "$dir/a.exr" > "$dir/log.txt" 2>&1 &
    pid=$!
    # A background job of a script starts with SIGINT ignored until candela installs its handler:
    # signal once the render is under way (its progress line), not after a fixed sleep.
    for _ in $(seq 100); do grep -q "path 256x192:" "$dir/log.txt" && break; sleep 0.1; done
    sleep 0.3
    kill -INT $pid
    wait $pid
    status=$?
    [ "$status" = 130 ] || fail "exit status $status, expected 130 (interrupted): $(cat "$dir/log.txt")"
    [ -s "$dir/a.exr.ckpt" ] || fail "no checkpoint written: $(cat "$dir/log.txt")"
    grep -qF -- "--resume $dir/a.exr.ckpt" "$dir/log.txt" || fail "no resume hint: $(cat "$dir/log.txt")"
    "$bin" render "$dir/s.json" --threads 2 -q -o "$dir/a.exr" --resume "$dir/a.exr.ckpt" || fail "resume failed"
    "$bin" render "$dir/s.json" --threads 1 -q -o "$dir/b.exr" || fail "full render failed"
    cmp -s "$dir/a.exr" "$dir/b.exr" || fail "resumed image differs from the uninterrupted one" ;;
  path_time_budget)
    # --time alone renders passes until the time is up (a whole number of passes) and leaves a
    # checkpoint to continue from.
    INTEGRATOR=path MATERIAL=grey scene
    "$bin" render "$dir/s.json" --time 0.5 -o "$dir/t.exr" > "$dir/log.txt" 2>&1 || fail "status $?: $(cat "$dir/log.txt")"
    grep -q "spp in the time budget" "$dir/log.txt" || fail "no time-budget summary: $(cat "$dir/log.txt")"
    [ -s "$dir/t.exr.ckpt" ] || fail "no checkpoint after the time budget" ;;
  resume_bad_checkpoint)
    INTEGRATOR=path MATERIAL=grey SPP=2 scene
    expect_error 1 "cannot read checkpoint '$dir/none.ckpt'" -- render "$dir/s.json" -o "$dir/o.exr" --resume "$dir/none.ckpt"
    printf 'not a checkpoint' > "$dir/junk.ckpt"
    expect_error 1 "is not a candela checkpoint" -- render "$dir/s.json" -o "$dir/o.exr" --resume "$dir/junk.ckpt"
    "$bin" render "$dir/s.json" -q --time 0.2 -o "$dir/o.exr" || fail "render failed"
    expect_error 1 "different render" "seed=5" -- render "$dir/s.json" -o "$dir/o.exr" --seed 5 --resume "$dir/o.exr.ckpt" ;;
  compare_reports_and_exits)
    # Two path renders agree (exit 0, AGREE, a difference image); path against local differs
    # (exit 2); an unknown integrator is an error before any work (exit 1).
    INTEGRATOR=path W=32 H=24 SPP=8 MATERIAL=grey scene
    "$bin" compare "$dir/s.json" -i path,path --spp 8 -o "$dir/cmp" > "$dir/out.txt" 2>&1 || fail "status $?: $(cat "$dir/out.txt")"
    grep -q "AGREE" "$dir/out.txt" || fail "no AGREE: $(cat "$dir/out.txt")"
    [ -s "$dir/cmp/diff_path_1_vs_path_2.png" ] || fail "no difference image: $(ls "$dir/cmp")"
    "$bin" compare "$dir/s.json" -i path,local --spp 8 -o "$dir/cmp" > "$dir/out.txt" 2>&1
    [ "$?" = 2 ] || fail "path vs local: expected exit 2: $(cat "$dir/out.txt")"
    grep -q "DIFFER" "$dir/out.txt" || fail "no DIFFER: $(cat "$dir/out.txt")"
    expect_error 1 "unknown integrator 'pth'" -- compare "$dir/s.json" -i path,pth -o "$dir/cmp" ;;
  compare_reference)
    # --reference: a long path render (EXR with its variance layer) as the reference; path at
    # fewer samples is within the bound (exit 0, WITHIN), local (direct light only) is not (exit
    # 2, OUTSIDE); --resolution renders at another size; bad sizes and references are errors.
    INTEGRATOR=path W=32 H=24 MATERIAL=grey scene
    "$bin" render "$dir/s.json" -i path --spp 256 --resolution 16,12 -q -o "$dir/ref.exr" || fail "reference render failed"
    "$bin" compare "$dir/s.json" -i path --spp 16 --resolution 16,12 --reference "$dir/ref.exr" > "$dir/out.txt" 2>&1 || fail "status $?: $(cat "$dir/out.txt")"
    grep -q "WITHIN" "$dir/out.txt" || fail "no WITHIN: $(cat "$dir/out.txt")"
    grep -q "at 16x12 (with its variance layer" "$dir/out.txt" || fail "variance layer not used: $(cat "$dir/out.txt")"
    "$bin" compare "$dir/s.json" -i local --resolution 16,12 --reference "$dir/ref.exr" > "$dir/out.txt" 2>&1
    [ "$?" = 2 ] || fail "local: expected exit 2: $(cat "$dir/out.txt")"
    grep -q "OUTSIDE" "$dir/out.txt" || fail "no OUTSIDE: $(cat "$dir/out.txt")"
    expect_error 1 "--resolution 0,12: expected WIDTH,HEIGHT" -- compare "$dir/s.json" -i path --resolution 0,12 --reference "$dir/ref.exr"
    expect_error 1 "ref.exr: the reference is 16x12, smaller than the render's 32x24" -- compare "$dir/s.json" -i path --reference "$dir/ref.exr"
    expect_error 1 "not the aspect ratio of the 8x8 render" -- compare "$dir/s.json" -i path --resolution 8,8 --reference "$dir/ref.exr"
    expect_error 1 "$dir/none.exr" -- compare "$dir/s.json" -i path --resolution 16,12 --reference "$dir/none.exr"
    expect_error 1 "--reference and --against cannot be combined" -- compare "$dir/s.json" -i path --against "$dir/s.json" --reference "$dir/ref.exr"
    "$bin" render "$dir/s.json" --resolution 20,10 -q -o "$dir/r.pfm" || fail "render --resolution failed"
    head -c 20 "$dir/r.pfm" | grep -q "20 10" || fail "render --resolution 20,10 wrote $(head -c 20 "$dir/r.pfm")" ;;
  compare_against_two_scenes)
    # --against: Bitterli's Cornell box from pbrt-v4 and from Tungsten, each integrator rendering
    # both (exit 0, one AGREE per integrator, a difference image each); with --lpe an error.
    bitterli="$(dirname "$0")/../../../shared/verify/cornell/bitterli_cc0"
    "$bin" compare "$bitterli/pbrt-v4_scene.pbrt" --against "$bitterli/tungsten_scene.json" -i local,path --spp 4 -o "$dir/cmp" > "$dir/out.txt" 2>&1 || fail "status $?: $(cat "$dir/out.txt")"
    [ "$(grep -c "AGREE" "$dir/out.txt")" = 2 ] || fail "expected 2 AGREE: $(cat "$dir/out.txt")"
    [ -s "$dir/cmp/diff_path.pbrt-v4_scene_vs_path.tungsten_scene.png" ] || fail "no difference image: $(ls "$dir/cmp")"
    expect_error 1 "--against and --lpe cannot be combined" -- compare "$bitterli/pbrt-v4_scene.pbrt" --against "$bitterli/tungsten_scene.json" -i path --lpe "L D E" -o "$dir/cmp" ;;
  compare_lpe_reports_per_expression)
    # --lpe: one report per expression. path and whitted agree on L D E (both render only those
    # paths); whitted has no L D D+ E (its ray tree lights by shadow rays only), path does, so
    # that report differs (exit 2). Bad expressions and integrators without support are errors
    # before any work (exit 1).
    INTEGRATOR=path W=32 H=24 SPP=8 scene
    "$bin" compare "$dir/s.json" -i path,whitted --lpe "L D E" --spp 8 --set whitted.model=brdf -o "$dir/cmp" > "$dir/out.txt" 2>&1 || fail "status $?: $(cat "$dir/out.txt")"
    grep -q "Light path expression 1: L D E" "$dir/out.txt" || fail "no expression header: $(cat "$dir/out.txt")"
    grep -q "AGREE" "$dir/out.txt" || fail "no AGREE: $(cat "$dir/out.txt")"
    [ -s "$dir/cmp/diff_path_vs_whitted_lpe1.png" ] || fail "no difference image: $(ls "$dir/cmp")"
    "$bin" compare "$dir/s.json" -i path,whitted --lpe "L D E" --lpe "L D D+ E" --spp 8 --set whitted.model=brdf -o "$dir/cmp" > "$dir/out.txt" 2>&1
    [ "$?" = 2 ] || fail "L D D+ E: expected exit 2: $(cat "$dir/out.txt")"
    grep -q "Light path expression 2: L D D+ E" "$dir/out.txt" || fail "no second report: $(cat "$dir/out.txt")"
    [ "$(grep -c "DIFFER" "$dir/out.txt")" = 1 ] || fail "expected exactly one DIFFER: $(cat "$dir/out.txt")"
    [ -s "$dir/cmp/diff_path_vs_whitted_lpe2.png" ] || fail "no second difference image: $(ls "$dir/cmp")"
    expect_error 1 "column 5" "expected one of L E D G S" -- compare "$dir/s.json" -i path,whitted --lpe "L D Q E" -o "$dir/cmp"
    expect_error 1 "--lpe needs at least one integrator that supports light path expressions (whitted, path, radiosity, photon, sppm)" -- compare "$dir/s.json" -i local,local --lpe "L D E" -o "$dir/cmp"
    expect_error 1 "integrator 'local' does not support light path expressions" "supported by: whitted, path, radiosity" -- render "$dir/s.json" -i local --paths "L D E" -o "$dir/o.png" ;;
  photon_and_sppm)
    # Both render from the CLI; sppm refuses --resume and an interrupted sppm writes its image
    # but no checkpoint; a bad filter names the valid ones.
    W=32 H=24 scene
    "$bin" render "$dir/s.json" -i photon --spp 2 --set photon.count=20000 --set photon.caustic_count=0 -o "$dir/p.pfm" > "$dir/out.txt" 2>&1 || fail "photon: $(cat "$dir/out.txt")"
    [ -s "$dir/p.pfm" ] || fail "no photon image"
    "$bin" render "$dir/s.json" -i sppm --spp 4 --set sppm.photons=20000 -o "$dir/s.pfm" > "$dir/out.txt" 2>&1 || fail "sppm: $(cat "$dir/out.txt")"
    [ -s "$dir/s.pfm" ] || fail "no sppm image"
    "$bin" render "$dir/s.json" -i sppm --spp 100000 --time 1 --set sppm.photons=20000 -o "$dir/t.pfm" > "$dir/out.txt" 2>&1 || fail "sppm --time: $(cat "$dir/out.txt")"
    [ -s "$dir/t.pfm" ] || fail "no image after the time budget"
    [ ! -e "$dir/t.pfm.ckpt" ] || fail "sppm wrote a checkpoint"
    grep -q "cannot resume" "$dir/out.txt" || fail "no note that sppm cannot resume: $(cat "$dir/out.txt")"
    expect_error 1 "integrator 'sppm' cannot resume from a checkpoint" -- render "$dir/s.json" -i sppm --resume "$dir/x.ckpt" -o "$dir/o.png"
    expect_error 1 "photon.filter" "cone, box, epanechnikov" -- render "$dir/s.json" -i photon --set photon.filter=gaussian -o "$dir/o.png" ;;
  gl_render_headless)
    # `-i gl` needs no display: EGL surfaceless (src/candela/gl/headless_context.h).
    scene
    env -u DISPLAY "$bin" render "$dir/s.json" -i gl -o "$dir/gl.png" > "$dir/out.txt" 2>&1 ||
      fail "gl render failed: $(cat "$dir/out.txt")"
    [ -s "$dir/gl.png" ] || fail "no image"
    env -u DISPLAY "$bin" render "$dir/s.json" -i gl --gl-per-pixel -o "$dir/pp.png" -q ||
      fail "per-pixel render failed" ;;
  gl_too_many_lights)
    scene
    bad "s['lights'] = [{'type': 'point', 'position': [i, 3, 1], 'intensity': [1, 1, 1]} for i in range(9)]"
    expect_error 1 "9 lights" "GL_MAX_LIGHTS = 8" "/lights/8" "-i local" -- render "$dir/bad.json" -i gl -o "$dir/o.png" ;;
  gl_spot_exponent_beyond_opengl)
    scene
    bad "s['lights'] = [{'type': 'spot', 'position': [0, 3, 0], 'direction': [0, -1, 0], 'cutoff': 30, 'exponent': 200}]"
    expect_error 1 "/lights/0" "spot exponent 200" "[0, 128]" -- render "$dir/bad.json" -i gl -o "$dir/o.png" ;;
  gl_no_context)
    # glvnd with no EGL vendor library: no OpenGL at all. One clear error, exit status 1.
    scene
    __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json expect_error 1 "gl: no OpenGL context" "libegl-mesa0" -- render "$dir/s.json" -i gl -o "$dir/o.png" ;;
  sigint_stops_photon_tracing)
    # Ctrl-C during photon tracing (photon.count 5e7, seconds of work) and during sppm's first
    # photon pass (5e7 photons; both a few GB, under the memory check) ends the render within a
    # second: exit 130, a message that nothing was rendered, no image. The bound is wide (2 s):
    # a behaviour check, not a speed test.
    W=32 H=24 scene
    for args in "-i photon --set photon.count=5e7" "-i sppm --set sppm.photons=5e7"; do
      # shellcheck disable=SC2086
      interrupt 2.0 render "$dir/s.json" $args --threads 2 -o "$dir/p.pfm"
      [ "$status" = 130 ] || fail "$args: exit status $status, expected 130: $(cat "$dir/log.txt")"
      grep -q "before any pass was finished: nothing to write" "$dir/log.txt" || fail "$args: no message: $(cat "$dir/log.txt")"
      [ ! -e "$dir/p.pfm" ] || fail "$args: wrote an image of nothing"
    done
    grep -q "interrupted during the first pass of 'sppm'" "$dir/log.txt" || fail "sppm: $(cat "$dir/log.txt")" ;;
  sigint_stops_loading)
    # Ctrl-C while a large pbrt-v4 file is imported (300 000 spheres: seconds of parsing, in a
    # reader that polls nothing) ends candela at once: exit 130, a message, no image. SIGINT is
    # sent once candela catches it (bit 2 of SigCgt in /proc/PID/status: its handler is set),
    # so the signal reaches the loading phase, not the shell's default of a background job.
    awk 'BEGIN { print "LookAt 0 0 -5  0 0 0  0 1 0"; print "Camera \"perspective\""
                 print "Film \"rgb\" \"integer xresolution\" 16 \"integer yresolution\" 16"
                 print "WorldBegin"; print "LightSource \"point\" \"rgb I\" [1 1 1]"
                 for (i = 0; i < 300000; i++)
                   printf "AttributeBegin\nTranslate %d 0 0\nShape \"sphere\"\nAttributeEnd\n", i % 1000 }' > "$dir/big.pbrt"
    "$bin" render "$dir/big.pbrt" -o "$dir/p.pfm" > "$dir/log.txt" 2>&1 &
    pid=$!
    for _ in $(seq 200); do
      mask=$(sed -n 's/^SigCgt:\s*//p' "/proc/$pid/status" 2>/dev/null)
      [ -n "$mask" ] && [ $(( 0x$mask & 2 )) != 0 ] && break
      sleep 0.01
    done
    kill -INT $pid
    start=$(date +%s.%N)
    wait $pid
    status=$?
    end=$(date +%s.%N)
    [ "$status" = 130 ] || fail "exit status $status, expected 130: $(cat "$dir/log.txt")"
    python3 -c "import sys; sys.exit(0 if $end - $start < 2.0 else 1)" || fail "took $(python3 -c "print($end - $start)") s to stop"
    grep -qx "candela: interrupted while loading the scene; nothing rendered" "$dir/log.txt" || fail "no message: $(cat "$dir/log.txt")"
    [ ! -e "$dir/p.pfm" ] || fail "wrote an image" ;;
  time_budget_stops_photon_tracing)
    # --time 1 counts the photon tracing: a 5e7-photon phase ends after 1 s (under 3 s in all),
    # with a clear error and no image; --time that is not a positive finite number is refused.
    W=32 H=24 scene
    start=$(date +%s.%N)
    "$bin" render "$dir/s.json" -i photon --set photon.count=5e7 --threads 2 --time 1 -o "$dir/p.pfm" > "$dir/log.txt" 2>&1
    status=$?
    end=$(date +%s.%N)
    [ "$status" = 1 ] || fail "exit status $status, expected 1: $(cat "$dir/log.txt")"
    python3 -c "import sys; sys.exit(0 if $end - $start < 3.0 else 1)" || fail "took $(python3 -c "print($end - $start)") s"
    grep -qF "candela: error: the time budget (1 s) ended while preparing 'photon'" "$dir/log.txt" || fail "no message: $(cat "$dir/log.txt")"
    grep -q "photon tracing stopped after [0-9]* of [0-9]* photons" "$dir/log.txt" || fail "no photon count: $(cat "$dir/log.txt")"
    [ ! -e "$dir/p.pfm" ] || fail "wrote an image of nothing"
    for t in nan inf 0 -1 abc; do
      expect_error 1 "--time: expected a positive finite number of seconds, found '$t'" -- render "$dir/s.json" --time "$t" -o "$dir/o.png"
    done
    expect_error 1 "--time: expected a positive finite number of seconds" -- compare "$dir/s.json" -i local,local --time nan -o "$dir/cmp" ;;
  checkpoint_damaged_refused)
    # A checkpoint ends with the FNV-1a hash of its bytes: a flipped byte in the film data, in
    # the header, or a truncated file is refused before anything is rendered or written.
    INTEGRATOR=path MATERIAL=grey scene
    "$bin" render "$dir/s.json" -q --spp 100000 --time 0.2 -o "$dir/o.exr" || fail "render failed"
    python3 - "$dir/o.exr.ckpt" "$dir" <<'PY'
import sys
d = bytearray(open(sys.argv[1], 'rb').read())
for name, pos in (('film', len(d) // 2), ('head', 30)):
    e = bytearray(d); e[pos] ^= 0x10; open(f'{sys.argv[2]}/{name}.ckpt', 'wb').write(e)
open(f'{sys.argv[2]}/short.ckpt', 'wb').write(d[:len(d) - 1000])
open(f'{sys.argv[2]}/v1.ckpt', 'wb').write(d.replace(b'candela-checkpoint 2', b'candela-checkpoint 1', 1))
PY
    expect_error 1 "checkpoint '$dir/film.ckpt' is damaged (checksum" "render again without --resume" -- render "$dir/s.json" --spp 100000 --time 0.2 -o "$dir/r.exr" --resume "$dir/film.ckpt"
    expect_error 1 "checkpoint '$dir/head.ckpt' is damaged (checksum" -- render "$dir/s.json" --spp 100000 --time 0.2 -o "$dir/r.exr" --resume "$dir/head.ckpt"
    expect_error 1 "checkpoint '$dir/short.ckpt' is damaged (truncated" -- render "$dir/s.json" --spp 100000 --time 0.2 -o "$dir/r.exr" --resume "$dir/short.ckpt"
    expect_error 1 "from another version of candela" -- render "$dir/s.json" --spp 100000 --time 0.2 -o "$dir/r.exr" --resume "$dir/v1.ckpt"
    [ ! -e "$dir/r.exr" ] || fail "wrote an image from a damaged checkpoint" ;;
  resume_hint_is_a_command)
    # The "continue with:" hint repeats every option the checkpoint depends on (-i, --spp,
    # --time, --set, --seed, quoted where needed): run as printed, it resumes. A checkpoint with
    # more samples than --spp asks for is written as it is, and says so.
    scene; mv "$dir/s.json" "$dir/my scene.json"
    "$bin" render "$dir/my scene.json" -i path --spp 100000 --time 0.3 --seed 5 --set path.rr_depth=2 --max-depth 3 -o "$dir/out put.exr" > "$dir/log.txt" 2>&1 || fail "status $?: $(cat "$dir/log.txt")"
    hint=$(sed -n 's/.*; continue with: //p' "$dir/log.txt")
    [ -n "$hint" ] || fail "no hint: $(cat "$dir/log.txt")"
    case $hint in *"-i path --spp 100000 --time 0.3 --max-depth 3 --seed 5 --set path.rr_depth=2 --resume '$dir/out put.exr.ckpt'"*) ;; *) fail "hint: $hint" ;; esac
    eval "$hint" > "$dir/log2.txt" 2>&1 || fail "the hint failed: $hint: $(cat "$dir/log2.txt")"
    grep -q "resuming from '$dir/out put.exr.ckpt': [0-9.]* of 100000 spp done; [0-9]* samples to render, or as many as 0.3 s allow" "$dir/log2.txt" || fail "$(cat "$dir/log2.txt")"
    "$bin" render "$dir/my scene.json" -i path --spp 4 --seed 5 --set path.rr_depth=2 --max-depth 3 -o "$dir/four.exr" --resume "$dir/out put.exr.ckpt" > "$dir/log3.txt" 2>&1 || fail "status $?: $(cat "$dir/log3.txt")"
    grep -q "it already has [0-9]* spp, at least the 4 asked for: nothing to render, the image is written as it is" "$dir/log3.txt" || fail "$(cat "$dir/log3.txt")"
    [ -s "$dir/four.exr" ] || fail "no image" ;;
  image_write_failure_rescued)
    # An image that cannot be written (here the path is a directory) goes to
    # ./candela-rescue-STEM.exr, said so, exit 1; past `ulimit -f` (a full disk) every write
    # fails: a clear error, exit 1, no temporary files left.
    scene
    mkdir -p "$dir/out/o.png" "$dir/work"
    (cd "$dir/work" && "$bin" render "$dir/s.json" -q -o "$dir/out/o.png") > "$dir/log.txt" 2>&1
    [ "$?" = 1 ] || fail "exit status $?, expected 1: $(cat "$dir/log.txt")"
    grep -qF "cannot write '$dir/out/o.png': Is a directory; the image is in '$dir/work/candela-rescue-o.exr' instead" "$dir/log.txt" || fail "$(cat "$dir/log.txt")"
    [ -s "$dir/work/candela-rescue-o.exr" ] || fail "no rescue image"
    INTEGRATOR=path scene
    mkdir -p "$dir/full"
    (cd "$dir/full" && ulimit -f 4 && "$bin" render "$dir/s.json" -q --spp 100000 --time 0.2 -o "$dir/full/o.pfm") > "$dir/log.txt" 2>&1
    [ "$?" = 1 ] || fail "exit status $?, expected 1: $(cat "$dir/log.txt")"
    grep -qF "cannot write '$dir/full/o.pfm': File too large" "$dir/log.txt" || fail "$(cat "$dir/log.txt")"
    grep -qF "the render is lost" "$dir/log.txt" || fail "$(cat "$dir/log.txt")"
    [ -z "$(ls "$dir/full")" ] || fail "files left: $(ls "$dir/full")" ;;
  radiosity_export_failure_keeps_image)
    # The PLY export fails after the solve: the image is still written, the failure reported
    # after it, exit 1.
    scene; bad "s['shapes'] = [s['shapes'][1]]"
    "$bin" render "$dir/bad.json" -i radiosity --set radiosity.patches=16 -q --radiosity-export "$dir/none/x.ply" -o "$dir/r.png" > "$dir/log.txt" 2>&1
    [ "$?" = 1 ] || fail "exit status $?, expected 1: $(cat "$dir/log.txt")"
    grep -qF "candela: error: radiosity.export: cannot write '$dir/none/x.ply'" "$dir/log.txt" || fail "$(cat "$dir/log.txt")"
    [ -s "$dir/r.png" ] || fail "the image was lost" ;;
  output_is_not_an_input)
    # -o naming the scene file (here a scene called s.png), directly, by another path or by a
    # link, is refused before any work; the scene is untouched.
    scene; cp "$dir/s.json" "$dir/s.png"; ln -s "$dir/s.png" "$dir/link.png"
    expect_error 1 "-o '$dir/s.png' is the scene file" "choose another output" -- render "$dir/s.png" -o "$dir/s.png"
    expect_error 1 "is the scene file" -- render "$dir/s.png" -o "$dir/./s.png"
    expect_error 1 "-o '$dir/link.png' is the scene file" -- render "$dir/s.png" -o "$dir/link.png"
    cmp -s "$dir/s.json" "$dir/s.png" || fail "the scene was overwritten" ;;
  compare_bad_lists_and_outputs)
    # -i with empty names and -o naming a file are clear errors (compare -o names a folder).
    scene; touch "$dir/file"
    expect_error 1 "compare: -i ',,,': an empty integrator name (at character 1)" -- compare "$dir/s.json" -i ",,," --spp 2
    expect_error 1 "compare: -i 'path,': an empty integrator name (at character 6)" -- compare "$dir/s.json" -i "path," --spp 2
    expect_error 1 "compare: -o '$dir/file' is a file; -o names the folder" -- compare "$dir/s.json" -i local,local --spp 1 -o "$dir/file" ;;
  *) fail "unknown test $name" ;;
esac
echo "PASS: $name"
