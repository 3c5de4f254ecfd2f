#include "candela/image/contact_sheet.h"

#include <fmt/format.h>

#include <algorithm>

#include "candela/core/error.h"
#include "candela/image/false_colour.h"
#include "candela/image/image_io.h"

namespace candela {

ContactSheetLayout contact_sheet_layout(int image_width, int image_height, size_t images,
                                        size_t differences) {
  CANDELA_CHECK(image_width > 0 && image_height > 0 && images > 0);
  constexpr int M = kSheetMargin, L = kSheetLineHeight, G = kSheetGap, B = kSheetBarHeight;
  ContactSheetLayout l;
  l.scale = std::max(1, (kSheetMinTileWidth + image_width - 1) / image_width);
  const int tw = l.scale * image_width, th = l.scale * image_height;
  const int columns = static_cast<int>(std::max(images, differences));
  l.width = M + columns * (tw + M);
  const int y1 = M + L + M;
  const int y2 = y1 + th + G + kSheetCaptionLines * L + M;
  l.height = y2 + th + G + B + (1 + kSheetCaptionLines) * L + M;
  for (size_t i = 0; i < images; ++i)
    l.images.push_back({M + static_cast<int>(i) * (tw + M), y1, tw, th});
  for (size_t j = 0; j < differences; ++j) {
    const int x = M + static_cast<int>(j) * (tw + M);
    l.differences.push_back({x, y2, tw, th});
    l.bars.push_back({x, y2 + th + G, tw, B});
  }
  return l;
}

double sheet_bar_value(int i, int width, double scale) {
  return width > 1 ? scale * (2.0 * i / (width - 1) - 1.0) : 0.0;
}

namespace {

// Copies `image` into `sheet` at `at`, each pixel a scale x scale block (nearest neighbour).
void place(Image8& sheet, const Image8& image, const SheetRect& at, int scale) {
  CANDELA_CHECK(image.width * scale == at.width && image.height * scale == at.height);
  for (int y = 0; y < at.height; ++y)
    for (int x = 0; x < at.width; ++x)
      std::copy_n(image.at(x / scale, y / scale), 3, sheet.at(at.x + x, at.y + y));
}

// Lines from `y` down, one per kSheetLineHeight, the text 1 pixel below each line's top.
void caption(Image8& sheet, const CaptionFont& font, const std::vector<SheetLine>& lines, int x,
             int y, int width) {
  for (size_t k = 0; k < std::min<size_t>(lines.size(), kSheetCaptionLines); ++k)
    font.draw(sheet, x, y + 1 + static_cast<int>(k) * kSheetLineHeight, lines[k].text,
              lines[k].colour, width);
}

// The colour bar: column i is signed_false_colour at sheet_bar_value(i) / scale, encoded as the
// difference images are (linear codes, no sRGB curve), so its ends are the images' colours at
// -scale and +scale.
Image8 colour_bar(int width, int height, double scale) {
  Image bar(width, height);
  for (int x = 0; x < width; ++x) {
    const Color c = signed_false_colour(sheet_bar_value(x, width, scale) / scale);
    for (int y = 0; y < height; ++y) bar.set(x, y, c);
  }
  WriteOptions linear;
  linear.srgb = false;
  return to_8bit(bar, linear);
}

}  // namespace

ContactSheet make_contact_sheet(const ContactSheetInput& in) {
  CANDELA_CHECK(!in.images.empty());
  const int w = in.images.front().image.width, h = in.images.front().image.height;
  auto same_size = [w, h](const Image8& i) { return i.width == w && i.height == h; };
  for (const SheetTile& t : in.images) CANDELA_CHECK(same_size(t.image));
  for (const SheetDifference& d : in.differences) CANDELA_CHECK(same_size(d.tile.image));

  ContactSheet sheet;
  sheet.layout = contact_sheet_layout(w, h, in.images.size(), in.differences.size());
  const ContactSheetLayout& l = sheet.layout;
  sheet.image = Image8(l.width, l.height);
  for (size_t i = 0; i < sheet.image.rgb.size(); ++i) sheet.image.rgb[i] = kSheetBackground[i % 3];
  const CaptionFont font(in.font_file);
  font.draw(sheet.image, kSheetMargin, kSheetMargin + 1, in.title, kSheetText,
            l.width - 2 * kSheetMargin);
  for (size_t i = 0; i < in.images.size(); ++i) {
    const SheetRect& r = l.images[i];
    place(sheet.image, in.images[i].image, r, l.scale);
    caption(sheet.image, font, in.images[i].caption, r.x, r.y + r.height + kSheetGap, r.width);
  }
  for (size_t j = 0; j < in.differences.size(); ++j) {
    const SheetDifference& d = in.differences[j];
    const SheetRect& r = l.differences[j];
    const SheetRect& b = l.bars[j];
    place(sheet.image, d.tile.image, r, l.scale);
    place(sheet.image, colour_bar(b.width, b.height, d.scale), b, 1);
    // The bar's end values under its ends, 0 under its middle.
    const int y = b.y + b.height + 1;
    const std::string low = fmt::format("{:+.3g}", -d.scale),
                      high = fmt::format("{:+.3g}", d.scale);
    font.draw(sheet.image, b.x, y, low, kSheetText, b.width / 3);
    font.draw(sheet.image, b.x + b.width / 2 - font.width("0", b.width) / 2, y, "0", kSheetText,
              b.width / 3);
    const int high_width = font.width(high, b.width / 3);
    font.draw(sheet.image, b.x + b.width - high_width, y, high, kSheetText, high_width);
    caption(sheet.image, font, d.tile.caption, r.x, b.y + b.height + kSheetLineHeight, r.width);
  }
  return sheet;
}

}  // namespace candela
