// image/contact_sheet.h: the layout follows its rules, each tile is a nearest-neighbour replica
// of its image, nothing is drawn outside the tiles, bars and text bands, and a colour bar's ends
// are difference_image's colours at -scale and +scale (job/compare.h).
#include "candela/image/contact_sheet.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "candela/core/rng.h"
#include "candela/film/film.h"
#include "candela/image/image_io.h"
#include "candela/job/compare.h"

namespace candela {
namespace {

constexpr int M = kSheetMargin, L = kSheetLineHeight, G = kSheetGap, B = kSheetBarHeight;
constexpr int C = kSheetCaptionLines;

Image8 noise(int w, int h, uint64_t seed) {
  Image8 im(w, h);
  Pcg32 rng(seed, 0);
  for (unsigned char& c : im.rgb) c = static_cast<unsigned char>(rng.uniform_u32(256));
  return im;
}

bool inside(const SheetRect& r, int x, int y) {
  return x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height;
}

TEST(ContactSheet, LayoutFollowsItsRules) {
  struct Case {
    int w, h;
    size_t images, differences;
  };
  for (const Case& c : {Case{16, 12, 2, 1}, Case{64, 64, 3, 3}, Case{300, 200, 4, 6},
                        Case{191, 10, 2, 2}, Case{192, 10, 2, 1}}) {
    SCOPED_TRACE(testing::Message() << c.w << "x" << c.h);
    const ContactSheetLayout l = contact_sheet_layout(c.w, c.h, c.images, c.differences);
    // The smallest integer scale that makes a tile kSheetMinTileWidth wide, 1 for wider images.
    EXPECT_GE(l.scale * c.w, c.w >= kSheetMinTileWidth ? c.w : kSheetMinTileWidth);
    EXPECT_TRUE(l.scale == 1 || (l.scale - 1) * c.w < kSheetMinTileWidth);
    const int tw = l.scale * c.w, th = l.scale * c.h;
    const int columns = static_cast<int>(std::max(c.images, c.differences));
    EXPECT_EQ(l.width, M + columns * (tw + M));
    ASSERT_EQ(l.images.size(), c.images);
    ASSERT_EQ(l.differences.size(), c.differences);
    ASSERT_EQ(l.bars.size(), c.differences);
    for (size_t i = 0; i < c.images; ++i) {
      const SheetRect& r = l.images[i];
      EXPECT_EQ(r.x, M + static_cast<int>(i) * (tw + M));
      EXPECT_EQ(r.y, M + L + M);  // under the title line
      EXPECT_EQ(r.width, tw);
      EXPECT_EQ(r.height, th);
    }
    for (size_t j = 0; j < c.differences; ++j) {
      const SheetRect& r = l.differences[j];
      EXPECT_EQ(r.x, M + static_cast<int>(j) * (tw + M));
      // Under row 1's tiles, their captions and a margin.
      EXPECT_EQ(r.y, l.images[0].y + th + G + C * L + M);
      EXPECT_EQ(r.width, tw);
      EXPECT_EQ(r.height, th);
      const SheetRect& b = l.bars[j];
      EXPECT_EQ(b.x, r.x);
      EXPECT_EQ(b.y, r.y + th + G);
      EXPECT_EQ(b.width, tw);
      EXPECT_EQ(b.height, B);
    }
    // Below a bar: its values (one line), the caption lines and the bottom margin.
    EXPECT_EQ(l.height, l.bars[0].y + B + (1 + C) * L + M);
  }
  // One worked case: 16 x 12 images, scale ceil(192 / 16) = 12, tiles 192 x 144.
  const ContactSheetLayout l = contact_sheet_layout(16, 12, 2, 1);
  EXPECT_EQ(l.scale, 12);
  EXPECT_EQ(l.width, 16 + 2 * (192 + 16));
  EXPECT_EQ(l.height, 16 + 16 + 16 + (144 + 4 + 3 * 16) + 16 + (144 + 4 + 12 + 4 * 16) + 16);
}

// Sheets of random tiles, with the TrueType font and with the fallback font (a missing file).
TEST(ContactSheet, TilesAreReplicasAndNothingIsDrawnOutsideTheirBands) {
  for (const std::string& font :
       {std::string(kDefaultCaptionFont), std::string("/nonexistent.ttf")}) {
    SCOPED_TRACE(font);
    ContactSheetInput in;
    in.font_file = font;
    in.title =
        "a title long enough to be clipped at the right margin of the sheet, "
        "which is only a few hundred pixels wide: clipped here";
    for (uint64_t i = 0; i < 3; ++i)
      in.images.push_back(
          {noise(16, 12, i + 1),
           {{"path"}, {"render 1.234 s, 16 spp"}, {"WWWWWWWWWWWWWWWWWWWWWWWWWWWW"}}});
    for (uint64_t j = 0; j < 2; ++j)
      in.differences.push_back(
          {{noise(16, 12, 10 + j), {{"path vs photon"}, {"means +1.00%"}, {"AGREE"}}}, 0.5});
    const ContactSheet s = make_contact_sheet(in);
    const ContactSheetLayout& l = s.layout;
    ASSERT_EQ(s.image.width, l.width);
    ASSERT_EQ(s.image.height, l.height);
    auto replica = [&](const Image8& image, const SheetRect& r) {
      for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x)
          for (int c = 0; c < 3; ++c)
            ASSERT_EQ(s.image.at(r.x + x, r.y + y)[c], image.at(x / l.scale, y / l.scale)[c])
                << "tile pixel " << x << ", " << y;
    };
    for (size_t i = 0; i < in.images.size(); ++i) replica(in.images[i].image, l.images[i]);
    for (size_t j = 0; j < in.differences.size(); ++j)
      replica(in.differences[j].tile.image, l.differences[j]);
    // The bands text may use: the title line within the margins, and under each tile the
    // columns of its bar and captions.
    std::vector<SheetRect> bands = {{M, M, l.width - 2 * M, L}};
    for (const SheetRect& r : l.images) bands.push_back({r.x, r.y, r.width, r.height + G + C * L});
    for (const SheetRect& r : l.differences)
      bands.push_back({r.x, r.y, r.width, r.height + G + B + (1 + C) * L});
    int drawn = 0;
    for (int y = 0; y < l.height; ++y)
      for (int x = 0; x < l.width; ++x) {
        const unsigned char* p = s.image.at(x, y);
        const bool background = p[0] == kSheetBackground[0] && p[1] == kSheetBackground[1] &&
                                p[2] == kSheetBackground[2];
        bool in_band = false;
        for (const SheetRect& b : bands) in_band = in_band || inside(b, x, y);
        if (!in_band) {
          ASSERT_TRUE(background) << "pixel " << x << ", " << y;
        }
        if (y < M + L && !background) ++drawn;
      }
    EXPECT_GT(drawn, 0) << "no title drawn";
  }
}

TEST(ContactSheet, ColourBarEndsAreTheDifferenceImageColours) {
  // a - b is +lum(c) at pixel 0 and -lum(c) at pixel 1: the scale is lum(c), and the two pixels
  // are the fully saturated colours, red (a brighter) and blue (a darker).
  Film a(2, 1), b(2, 1);
  const Color c(0.25, 0.5, 0.125);
  a.set_pixel(0, 0, c, 1);
  a.set_pixel(1, 0, Color(0.0), 1);
  b.set_pixel(0, 0, Color(0.0), 1);
  b.set_pixel(1, 0, c, 1);
  const double scale = difference_scale(a, b);
  EXPECT_DOUBLE_EQ(scale, luminance(c));
  WriteOptions linear;
  linear.srgb = false;  // as compare writes its difference images
  const Image8 codes = to_8bit(difference_image(a, b, scale), linear);
  EXPECT_EQ(Rgb8({codes.at(0, 0)[0], codes.at(0, 0)[1], codes.at(0, 0)[2]}), Rgb8({255, 0, 0}));
  EXPECT_EQ(Rgb8({codes.at(1, 0)[0], codes.at(1, 0)[1], codes.at(1, 0)[2]}), Rgb8({0, 0, 255}));
  // The same image with the default scale (<= 0): the scale difference_scale reports.
  EXPECT_EQ(to_8bit(difference_image(a, b), linear).rgb, codes.rgb);

  ContactSheetInput in;
  in.images.push_back({codes, {}});
  in.differences.push_back({{codes, {}}, scale});
  const ContactSheet s = make_contact_sheet(in);
  const SheetRect& bar = s.layout.bars[0];
  EXPECT_DOUBLE_EQ(sheet_bar_value(0, bar.width, scale), -scale);
  EXPECT_DOUBLE_EQ(sheet_bar_value(bar.width - 1, bar.width, scale), scale);
  for (int y = bar.y; y < bar.y + bar.height; ++y)
    for (int ch = 0; ch < 3; ++ch) {
      ASSERT_EQ(s.image.at(bar.x, y)[ch], codes.at(1, 0)[ch]);                  // -scale
      ASSERT_EQ(s.image.at(bar.x + bar.width - 1, y)[ch], codes.at(0, 0)[ch]);  // +scale
    }
}

TEST(ContactSheet, MissingFontFallsBackToTheSegmentFont) {
  EXPECT_FALSE(CaptionFont("/nonexistent.ttf").truetype());
  if (!std::filesystem::exists(kDefaultCaptionFont))
    GTEST_SKIP() << kDefaultCaptionFont << " is missing (Debian package fonts-dejavu-core)";
  const CaptionFont font;
  EXPECT_TRUE(font.truetype());
  // Widths grow with the text and stop at the clip width.
  EXPECT_LT(font.width("mean", 1000), font.width("mean 0.123", 1000));
  EXPECT_EQ(font.width("mean 0.123 0.456 0.789 0.123 0.456 0.789", 50), 50);
}

}  // namespace
}  // namespace candela
