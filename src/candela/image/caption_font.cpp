// The one stb_truetype compiled into the library, static (STBTT_STATIC), so that nothing it is
// linked with (Dear ImGui bundles its own copy, imstb_truetype.h) can clash with it. stb_truetype
// trusts the font file's offsets ("NO SECURITY GUARANTEE", stb_truetype.h): candela reads only
// the font file named by the program (kDefaultCaptionFont), never one from a scene.
#include "candela/image/caption_font.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#define STBTT_STATIC
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb_truetype.h>

#include <stb_easy_font.h>

#include "candela/core/log.h"

namespace candela {

struct CaptionFont::TrueType {
  std::string bytes;
  stbtt_fontinfo info{};
  float scale = 0.0f;  // font units -> pixels
  int ascent_px = 0;   // baseline below the top of a line
};

namespace {

// Printable ASCII as it is, anything else '?': stb_easy_font indexes its tables by the byte.
std::string printable(std::string_view text) {
  std::string s(text);
  for (char& c : s)
    if (c < 32 || c > 126) c = '?';
  return s;
}

// Coverage `a` (0..255) of `colour` over the pixel: the usual "over" blend of a straight alpha
// (Porter & Duff 1984), rounded to nearest.
void blend(Image8& image, int x, int y, Rgb8 colour, int a, int clip_left, int clip_right) {
  if (a <= 0 || x < clip_left || x >= clip_right || x < 0 || y < 0 || x >= image.width ||
      y >= image.height)
    return;
  unsigned char* p = image.at(x, y);
  for (int c = 0; c < 3; ++c)
    p[c] = static_cast<unsigned char>((p[c] * (255 - a) + colour[c] * a + 127) / 255);
}

int easy_width(const std::string& s) {
  return stb_easy_font_width(const_cast<char*>(s.c_str()));
}

std::atomic<bool> warned{false};

}  // namespace

CaptionFont::CaptionFont(const std::string& font_file, int pixel_height)
    : pixel_height_(pixel_height) {
  std::ifstream in(font_file, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto tt = std::make_unique<TrueType>();
  tt->bytes = std::move(bytes);
  const auto* data = reinterpret_cast<const unsigned char*>(tt->bytes.data());
  const bool ok = in.good() || in.eof();
  const int offset = ok && tt->bytes.size() >= 12 ? stbtt_GetFontOffsetForIndex(data, 0) : -1;
  if (offset >= 0 && stbtt_InitFont(&tt->info, data, offset)) {
    tt->scale = stbtt_ScaleForPixelHeight(&tt->info, static_cast<float>(pixel_height));
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&tt->info, &ascent, &descent, &gap);
    tt->ascent_px = static_cast<int>(std::lround(ascent * tt->scale));
    truetype_ = std::move(tt);
    return;
  }
  if (!warned.exchange(true))
    log_warning(
        "font '{}' {}: captions are drawn in stb_easy_font's segment font (Debian package "
        "fonts-dejavu-core has the default font)",
        font_file, in ? "is not a TrueType font" : "cannot be read");
}

CaptionFont::~CaptionFont() = default;

bool CaptionFont::truetype() const {
  return truetype_ != nullptr;
}

int CaptionFont::width(std::string_view text, int max_width) const {
  const std::string s = printable(text);
  if (!truetype_) return std::min(max_width, easy_width(s));
  float pen = 0.0f;
  for (size_t i = 0; i < s.size(); ++i) {
    int advance = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(&truetype_->info, s[i], &advance, &lsb);
    pen += advance * truetype_->scale;
    if (i + 1 < s.size())
      pen += truetype_->scale * stbtt_GetCodepointKernAdvance(&truetype_->info, s[i], s[i + 1]);
  }
  return std::min(max_width, static_cast<int>(std::ceil(pen)));
}

void CaptionFont::draw(Image8& image, int x, int y, std::string_view text, Rgb8 colour,
                       int max_width) const {
  const std::string s = printable(text);
  const int right = x + max_width;
  if (!truetype_) {
    // Quads of 4 vertices (x, y, z as float, then 4 colour bytes), axis-aligned rectangles in
    // pixels: the glyphs are 7 pixels from the cap line to the baseline, at their native size
    // (enlarged, a caption would no longer fit its tile), centred in the line.
    std::vector<char> buffer(s.size() * 1024 + 64);
    const int quads = stb_easy_font_print(0.0f, 0.0f, const_cast<char*>(s.c_str()), nullptr,
                                          buffer.data(), static_cast<int>(buffer.size()));
    const int top = y + std::max(0, (pixel_height_ - 7) / 2);
    for (int q = 0; q < quads; ++q) {
      float v[2][2];  // the first and third vertex: opposite corners
      for (int corner = 0; corner < 2; ++corner)
        std::memcpy(v[corner], buffer.data() + 64 * q + 32 * corner, sizeof v[corner]);
      const int x0 = x + static_cast<int>(std::lround(std::min(v[0][0], v[1][0])));
      const int x1 = x + static_cast<int>(std::lround(std::max(v[0][0], v[1][0])));
      const int y0 = top + static_cast<int>(std::lround(std::min(v[0][1], v[1][1])));
      const int y1 = top + static_cast<int>(std::lround(std::max(v[0][1], v[1][1])));
      for (int py = y0; py < y1; ++py)
        for (int px = x0; px < x1; ++px) blend(image, px, py, colour, 255, x, right);
    }
    return;
  }
  const TrueType& tt = *truetype_;
  const int baseline = y + tt.ascent_px;
  float pen = static_cast<float>(x);
  std::vector<unsigned char> coverage;
  for (size_t i = 0; i < s.size(); ++i) {
    const int c = s[i];
    int advance = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(&tt.info, c, &advance, &lsb);
    const float left = std::floor(pen), shift = pen - left;
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetCodepointBitmapBoxSubpixel(&tt.info, c, tt.scale, tt.scale, shift, 0.0f, &x0, &y0, &x1,
                                        &y1);
    const int w = x1 - x0, h = y1 - y0;
    if (w > 0 && h > 0) {
      coverage.assign(static_cast<size_t>(w) * h, 0);
      stbtt_MakeCodepointBitmapSubpixel(&tt.info, coverage.data(), w, h, w, tt.scale, tt.scale,
                                        shift, 0.0f, c);
      for (int gy = 0; gy < h; ++gy)
        for (int gx = 0; gx < w; ++gx)
          blend(image, static_cast<int>(left) + x0 + gx, baseline + y0 + gy, colour,
                coverage[static_cast<size_t>(gy) * w + gx], x, right);
    }
    pen += advance * tt.scale;
    if (i + 1 < s.size()) pen += tt.scale * stbtt_GetCodepointKernAdvance(&tt.info, c, s[i + 1]);
  }
}

}  // namespace candela
