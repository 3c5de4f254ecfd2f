#!/usr/bin/env bash
# `candela compare -o DIR` writes DIR/sheet.png (image/contact_sheet.h): its size follows the
# layout rules, and the tile of each integrator is, pixel for pixel, the PNG `candela render`
# writes of the same scene, integrator, spp and seed, enlarged by the layout's integer scale.
# Usage: compare_sheet_test.sh PATH/TO/candela TEST_NAME
set -u
bin=$1
name=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
scene="$(dirname "$0")/../../scenes/cornell_box.json"
w=16 h=12  # not square, so that a swapped x and y shows

# The layout rules of image/contact_sheet.h for N images and P differences of w x h:
# margin 16, line 16, gap 4, bar 12, 3 caption lines, tiles at least 192 pixels wide.
layout() {
  local n=$1 p=$2
  s=$(( (192 + w - 1) / w )); [ "$s" -ge 1 ] || s=1
  tw=$(( s * w )) th=$(( s * h ))
  local columns=$(( n > p ? n : p ))
  sheet_w=$(( 16 + columns * (tw + 16) ))
  row1=$(( 16 + 16 + 16 ))
  row2=$(( row1 + th + 4 + 3 * 16 + 16 ))
  sheet_h=$(( row2 + th + 4 + 12 + (1 + 3) * 16 + 16 ))
}

# size FILE: "WIDTH HEIGHT" of a PNG.
size() { identify -format "%w %h" "$1"; }

# tile_matches SHEET X Y RENDER: the s tw x th block of SHEET at (X, Y) repeats each pixel of
# RENDER s x s times (decoded to raw 8-bit RGB by ImageMagick, compared in Python).
tile_matches() {
  convert "$1" -depth 8 rgb:"$dir/sheet.rgb" || fail "cannot decode $1"
  convert "$4" -depth 8 rgb:"$dir/render.rgb" || fail "cannot decode $4"
  python3 - "$dir/sheet.rgb" "$sheet_w" "$2" "$3" "$dir/render.rgb" "$w" "$h" "$s" <<'PY'
import sys
sheet = open(sys.argv[1], "rb").read()
sheet_w, x0, y0 = int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
image = open(sys.argv[5], "rb").read()
w, h, s = int(sys.argv[6]), int(sys.argv[7]), int(sys.argv[8])
assert len(image) == 3 * w * h, f"render has {len(image)} bytes, expected {3 * w * h}"
bad = 0
for y in range(s * h):
    for x in range(s * w):
        i = 3 * ((y0 + y) * sheet_w + x0 + x)
        j = 3 * ((y // s) * w + x // s)
        bad += sheet[i:i + 3] != image[j:j + 3]
sys.exit(f"{bad} of {s * s * w * h} tile pixels differ" if bad else 0)
PY
}

case $name in
  tiles_are_the_renders)
    # local and whitted at 16 x 12: two tiles, one difference; each tile is render's PNG, the
    # difference's tile the difference image compare writes.
    "$bin" compare "$scene" -i local,whitted --spp 2 --resolution $w,$h -o "$dir/cmp" > "$dir/out.txt" 2>&1
    status=$?
    [ "$status" -le 2 ] || fail "status $status: $(cat "$dir/out.txt")"
    [ "$(grep -c "^  sheet: $dir/cmp/sheet.png$" "$dir/out.txt")" = 1 ] || fail "no single 'sheet:' line: $(cat "$dir/out.txt")"
    layout 2 1
    [ "$(size "$dir/cmp/sheet.png")" = "$sheet_w $sheet_h" ] || fail "sheet is $(size "$dir/cmp/sheet.png"), expected $sheet_w $sheet_h"
    i=0
    for integrator in local whitted; do
      "$bin" render "$scene" -i $integrator --spp 2 --resolution $w,$h -q -o "$dir/$integrator.png" || fail "render $integrator failed"
      tile_matches "$dir/cmp/sheet.png" $(( 16 + i * (tw + 16) )) $row1 "$dir/$integrator.png" || fail "the $integrator tile is not its render"
      i=$(( i + 1 ))
    done
    tile_matches "$dir/cmp/sheet.png" 16 $row2 "$dir/cmp/diff_local_vs_whitted.png" || fail "the difference tile is not diff_local_vs_whitted.png" ;;
  lpe_sheets_and_write_failure)
    # --lpe: one sheet per expression (sheet_lpe1.png, sheet_lpe2.png), laid out like the
    # others. A sheet that cannot be written is one error line and exit status 1.
    "$bin" compare "$scene" -i path,whitted --lpe "L D E" --lpe "L D D+ E" --set whitted.model=brdf --spp 2 --resolution $w,$h -o "$dir/cmp" > "$dir/out.txt" 2>&1
    status=$?
    [ "$status" -le 2 ] || fail "status $status: $(cat "$dir/out.txt")"
    [ "$(grep -c "^  sheet: " "$dir/out.txt")" = 2 ] || fail "expected 2 'sheet:' lines: $(cat "$dir/out.txt")"
    layout 2 1
    for k in 1 2; do
      [ "$(size "$dir/cmp/sheet_lpe$k.png")" = "$sheet_w $sheet_h" ] || fail "sheet_lpe$k.png is $(size "$dir/cmp/sheet_lpe$k.png")"
    done
    mkdir -p "$dir/bad/sheet.png"
    "$bin" compare "$scene" -i local,local --spp 1 --resolution $w,$h -o "$dir/bad" > "$dir/out.txt" 2> "$dir/err.txt"
    status=$?
    [ "$status" = 1 ] || fail "unwritable sheet: status $status, expected 1: $(cat "$dir/err.txt")"
    [ "$(grep -c . "$dir/err.txt")" = 1 ] || fail "expected one error line: $(cat "$dir/err.txt")"
    grep -qF "candela: error: cannot write '$dir/bad/sheet.png'" "$dir/err.txt" || fail "error does not name the sheet: $(cat "$dir/err.txt")" ;;
  *) fail "unknown test $name" ;;
esac
echo "PASS: $name"
