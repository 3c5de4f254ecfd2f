// The contact sheet of `candela compare` (DIR/sheet.png; docs/INTEGRATORS.md, "compare"): the
// renders side by side with their captions, and under them the false-colour difference image of
// each pair with its caption and its colour bar, on a dark grey background. An 8-bit image made
// of 8-bit tiles: each tile is its image as its PNG holds it, enlarged by an integer factor with
// nearest-neighbour replication, so that a tile is an exact pixel replica of its image and a
// test can find it from the layout.
//
// Layout (pixels; every image of a sheet has the same size w x h):
//   scale s = max(1, ceil(kSheetMinTileWidth / w)); tiles are s w x s h
//   columns = max(images, differences); width = M + columns (s w + M)
//   row 0: the title, one line, at (M, M)
//   row 1 at y1 = M + L + M: image i at x = M + i (s w + M); under it a gap G, then
//          kSheetCaptionLines lines
//   row 2 at y2 = y1 + s h + G + kSheetCaptionLines L + M: difference j at x = M + j (s w + M);
//          under it G, its colour bar (s w x B), the bar's end values (one line), then
//          kSheetCaptionLines lines
//   height = y2 + s h + G + B + (1 + kSheetCaptionLines) L + M
// with M = kSheetMargin, L = kSheetLineHeight, G = kSheetGap, B = kSheetBarHeight.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "candela/image/caption_font.h"
#include "candela/image/image.h"

namespace candela {

inline constexpr int kSheetMargin = 16;
inline constexpr int kSheetMinTileWidth = 192;
inline constexpr int kSheetLineHeight = 16;
inline constexpr int kSheetGap = 4;
inline constexpr int kSheetBarHeight = 12;
inline constexpr int kSheetCaptionLines = 3;
inline constexpr Rgb8 kSheetBackground = {40, 40, 40};
inline constexpr Rgb8 kSheetText = {225, 225, 225};

struct SheetLine {
  std::string text;
  Rgb8 colour = kSheetText;
};

struct SheetTile {
  Image8 image;                    // as its PNG holds it (image_io.h to_8bit)
  std::vector<SheetLine> caption;  // up to kSheetCaptionLines lines, each clipped to the tile
};

struct SheetDifference {
  SheetTile tile;      // the false-colour image (signed_false_colour, false_colour.h)
  double scale = 1.0;  // the difference shown at full saturation: the bar runs -scale .. +scale
};

struct ContactSheetInput {
  std::string title;
  std::vector<SheetTile> images;
  std::vector<SheetDifference> differences;
  std::string font_file = kDefaultCaptionFont;
};

struct SheetRect {
  int x = 0, y = 0, width = 0, height = 0;
};

struct ContactSheetLayout {
  int width = 0, height = 0;
  int scale = 1;  // each image pixel is a scale x scale block of its tile
  std::vector<SheetRect> images, differences, bars;
};

// The layout rules above, for `images` and `differences` tiles of image_width x image_height.
ContactSheetLayout contact_sheet_layout(int image_width, int image_height, size_t images,
                                        size_t differences);

struct ContactSheet {
  Image8 image;
  ContactSheetLayout layout;
};

// Every image and difference of `input` must have the same size (CANDELA_CHECK) and there must
// be at least one image.
ContactSheet make_contact_sheet(const ContactSheetInput& input);

// The value at pixel column i of a colour bar `width` pixels wide: from -scale at column 0 to
// +scale at column width - 1, linearly.
double sheet_bar_value(int i, int width, double scale);

}  // namespace candela
