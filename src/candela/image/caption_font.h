// Lines of text drawn into 8-bit images (the captions of the contact sheet, contact_sheet.h):
// a TrueType font rasterised by stb_truetype (Barrett, stb_truetype.h v1.26; DejaVu Sans from
// Debian's fonts-dejavu-core by default), or stb_easy_font's segment font (stb_easy_font.h v1.1)
// when the font file is missing or unreadable, with one warning per process. ASCII only: any
// other byte is drawn as '?'.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>

#include "candela/image/image.h"

namespace candela {

using Rgb8 = std::array<unsigned char, 3>;

inline constexpr const char* kDefaultCaptionFont =
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

class CaptionFont {
 public:
  // `pixel_height`: the TrueType font's ascent minus descent in pixels (stbtt_ScaleForPixelHeight).
  // A font file that cannot be read or parsed falls back to stb_easy_font (log_warning once).
  explicit CaptionFont(const std::string& font_file = kDefaultCaptionFont, int pixel_height = 13);
  ~CaptionFont();
  CaptionFont(const CaptionFont&) = delete;
  CaptionFont& operator=(const CaptionFont&) = delete;

  bool truetype() const;  // false: the stb_easy_font fallback
  // The width `text` takes in pixels when drawn with a clip width of `max_width`.
  int width(std::string_view text, int max_width) const;
  // Draws `text` (one line) with its top at y and its left at x, blending `colour` over the
  // image by coverage; nothing is drawn outside [x, x + max_width) or outside the image.
  void draw(Image8& image, int x, int y, std::string_view text, Rgb8 colour, int max_width) const;

 private:
  struct TrueType;
  std::unique_ptr<TrueType> truetype_;
  int pixel_height_;
};

}  // namespace candela
