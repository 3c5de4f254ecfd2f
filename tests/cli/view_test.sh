#!/usr/bin/env bash
# Viewer tests (`candela view`), run by ctest under `xvfb-run -a` (tests/cli/cli_tests.cmake):
# the window's content after N frames against headless `candela render -i gl` of the same view,
# a scripted light orbit (exercise 6.3) against the formula for where the light went, the
# progressive CPU render against `candela render -i local`, and bad input.
# Usage: view_test.sh PATH/TO/candela TEST_NAME
set -u
bin=$1
name=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# A diffuse floor under one point light (inverse square, no ambient), and a phong sphere.
sphere=', {"type": "sphere", "center": [-1, 0.5, -1], "radius": 0.5, "material": "gold"}'
scene() {
  local extra=${SPHERE-$sphere}
  cat > "$dir/s.json" <<JSON
{
  "camera": {"position": [0, 3, 4], "look_at": [0, 0, 0], "fov": 50, "resolution": [64, 64]},
  "render": {"gl": {"tessellation": 32}},
  "ambient": [0, 0, 0],
  "materials": {"grey": {"type": "diffuse", "albedo": [0.8, 0.8, 0.8]},
                "gold": {"type": "phong", "diffuse": [1, 0.8, 0], "specular": [1, 1, 1], "shininess": 50}},
  "lights": [{"type": "point", "position": [1, 1, 0], "intensity": [0.9, 0.9, 0.9]}],
  "shapes": [
    {"type": "quad", "vertices": [[-3, 0, -3], [-3, 0, 3], [3, 0, 3], [3, 0, -3]], "material": "grey"}
    $extra
  ]
}
JSON
}

# max_diff A.png B.png: the largest per-channel difference in 8-bit codes, and the pixel count.
max_diff() {
  python3 - "$1" "$2" <<'PY'
import subprocess, sys
def rgb(path):
    data = subprocess.run(["convert", path, "-depth", "8", "ppm:-"], check=True, capture_output=True).stdout
    fields, i = [], 0
    while len(fields) < 4:  # P6, width, height, maxval
        while data[i:i+1].isspace(): i += 1
        j = i
        while not data[j:j+1].isspace(): j += 1
        fields.append(data[i:j]); i = j
    return int(fields[1]), int(fields[2]), data[i+1:]
wa, ha, a = rgb(sys.argv[1]); wb, hb, b = rgb(sys.argv[2])
assert (wa, ha) == (wb, hb), f"sizes differ: {wa}x{ha} vs {wb}x{hb}"
print(max(abs(x - y) for x, y in zip(a, b)), wa * ha)
PY
}

run_view() { "$bin" view "$@" > "$dir/view.txt" 2>&1 || fail "view failed: $(cat "$dir/view.txt")"; }

case $name in
  screenshot_matches_gl)
    # The viewer draws with the gl backend's renderer into a GLX window; the headless render uses
    # EGL. Same view, same llvmpipe: every pixel within 2/255.
    scene
    for mode in fixed per_pixel; do
      flags=(); [ $mode = per_pixel ] && flags=(--gl-per-pixel)
      run_view "$dir/s.json" --frames 3 --hide-ui "${flags[@]}" --screenshot "$dir/shot.png"
      "$bin" render "$dir/s.json" -i gl "${flags[@]}" -o "$dir/gl.png" -q || fail "gl render failed"
      read -r diff pixels < <(max_diff "$dir/shot.png" "$dir/gl.png")
      echo "$mode: max difference $diff/255 over $pixels pixels"
      [ "$diff" -le 2 ] || fail "$mode: screenshot differs from the gl render by $diff/255"
    done ;;
  orbit_light_moves_the_lit_spot)
    # --orbit-light 0 turns the light 3 degrees a frame about the vertical axis through the
    # scene's centre (0, 0, 0): after 30 frames, 90 degrees, (1, 1, 0) -> (0, 1, -1). On a diffuse
    # floor under an inverse-square point light the brightest point is the foot of the light,
    # E = I h / d^3 (seed chapter 6.1.2, 6.3.2), so the brightest pixel must move to where the
    # foot projects, and the saved scene must render to the same image.
    SPHERE="" scene
    run_view "$dir/s.json" --frames 1 --hide-ui --gl-per-pixel --screenshot "$dir/before.png"
    run_view "$dir/s.json" --frames 30 --hide-ui --gl-per-pixel --orbit-light 0 --orbit-speed 3 \
      --screenshot "$dir/after.png" --save "$dir/saved.json"
    [ -s "$dir/saved.png" ] || fail "--save wrote no image"
    python3 - "$dir" <<'PY' || fail "the lit spot is not where the light went"
import json, math, subprocess, sys
d = sys.argv[1]
s = json.load(open(f"{d}/s.json")); saved = json.load(open(f"{d}/saved.json"))
p = saved["lights"][0]["position"]
assert all(abs(a - b) < 1e-6 for a, b in zip(p, [0, 1, -1])), f"saved light at {p}, expected [0, 1, -1]"
cam = s["camera"]; W, H = cam["resolution"]
def sub(a, b): return [x - y for x, y in zip(a, b)]
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return [a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0]]
def unit(a): n = math.sqrt(dot(a, a)); return [x / n for x in a]
f = unit(sub(cam["look_at"], cam["position"])); r = unit(cross(f, [0, 1, 0])); u = cross(r, f)
t = math.tan(math.radians(cam["fov"]) / 2)
def pixel(q):  # DESIGN.md section 2: NDC ((x+0.5)/W*2-1, 1-(y+0.5)/H*2)
    v = sub(q, cam["position"]); z = dot(v, f)
    nx, ny = dot(v, r) / (z * t * W / H), dot(v, u) / (z * t)
    return (nx + 1) / 2 * W - 0.5, (1 - ny) / 2 * H - 0.5
def brightest(path):
    data = subprocess.run(["convert", path, "-depth", "8", "-colorspace", "gray", "pgm:-"], check=True, capture_output=True).stdout
    px = data[-W * H:]
    m = max(px); pts = [(i % W, i // W) for i, v in enumerate(px) if v == m]
    return sum(x for x, _ in pts) / len(pts), sum(y for _, y in pts) / len(pts)
for name, light in (("before", s["lights"][0]["position"]), ("after", p)):
    ex, ey = pixel([light[0], 0, light[2]]); gx, gy = brightest(f"{d}/{name}.png")
    print(f"{name}: brightest pixel ({gx:.1f}, {gy:.1f}), foot of the light projects to ({ex:.1f}, {ey:.1f})")
    assert math.hypot(gx - ex, gy - ey) <= 2.0, name
PY
    "$bin" render "$dir/saved.json" -i gl --gl-per-pixel -o "$dir/gl.png" -q || fail "the saved scene does not render"
    read -r diff pixels < <(max_diff "$dir/after.png" "$dir/gl.png")
    echo "saved scene vs screenshot: max difference $diff/255"
    [ "$diff" -le 2 ] || fail "the saved scene renders differently ($diff/255)"
    read -r diff pixels < <(max_diff "$dir/before.png" "$dir/after.png")
    [ "$diff" -gt 20 ] || fail "the orbit changed the image by only $diff/255" ;;
  cpu_render_matches_local)
    # The progressive CPU render (here `local`, 1 spp: one pass) shown in the window equals the
    # image `candela render -i local` writes.
    scene
    run_view "$dir/s.json" --frames 2 --hide-ui --cpu local --screenshot "$dir/shot.png"
    "$bin" render "$dir/s.json" -i local -o "$dir/local.png" -q || fail "local render failed"
    read -r diff pixels < <(max_diff "$dir/shot.png" "$dir/local.png")
    echo "cpu local: max difference $diff/255 over $pixels pixels"
    [ "$diff" -le 0 ] || fail "the CPU render in the window differs from local by $diff/255" ;;
  no_display)
    scene
    env -u DISPLAY "$bin" view "$dir/s.json" --frames 1 > "$dir/out.txt" 2>&1
    [ $? = 1 ] || fail "expected exit status 1: $(cat "$dir/out.txt")"
    grep -qF "cannot open a window" "$dir/out.txt" && grep -qF "DISPLAY" "$dir/out.txt" &&
      grep -qF "xvfb-run" "$dir/out.txt" || fail "unclear error: $(cat "$dir/out.txt")" ;;
  bad_orbit_light)
    scene
    "$bin" view "$dir/s.json" --frames 1 --orbit-light 3 > "$dir/out.txt" 2>&1
    [ $? = 1 ] || fail "expected exit status 1: $(cat "$dir/out.txt")"
    grep -qF -- "--orbit-light 3" "$dir/out.txt" && grep -qF "1 lights" "$dir/out.txt" ||
      fail "unclear error: $(cat "$dir/out.txt")" ;;
  *) fail "unknown test $name" ;;
esac
echo "PASS: $name"
