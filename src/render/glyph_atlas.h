#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "frame/frame.h"

// FreeType's types, kept out of every other header.
struct FT_LibraryRec_;
struct FT_FaceRec_;

namespace spp::render {

// Glyphs rasterised by FreeType (antialiased, hinted) into one 8-bit atlas,
// on first use, shelf by shelf. CPU only: the renderer uploads the pixels.
class GlyphAtlas {
 public:
  struct Glyph {
    int x = 0, y = 0;  // in the atlas
    int width = 0, height = 0;
    int left = 0, top = 0;  // bitmap offset from the pen, y up
    double advance = 0;     // pixels
    unsigned index = 0;     // FreeType's glyph index
  };

  explicit GlyphAtlas(const std::string& fontPath, int side = 1024);
  ~GlyphAtlas();
  GlyphAtlas(const GlyphAtlas&) = delete;
  GlyphAtlas& operator=(const GlyphAtlas&) = delete;

  const Glyph& glyph(char32_t codepoint, int sizePx);
  double kerning(const Glyph& left, const Glyph& right, int sizePx);
  bool hasKerning() const;
  // The font file, for text drawn outside the atlas (vector figures) in the same font.
  const std::string& fontPath() const { return fontPath_; }

  int side() const { return side_; }
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }
  // True once after glyphs were added: the texture needs uploading again.
  bool takeDirty();

 private:
  void setSize(int sizePx);

  std::string fontPath_;
  FT_LibraryRec_* library_ = nullptr;
  FT_FaceRec_* face_ = nullptr;
  int side_;
  std::vector<std::uint8_t> pixels_;
  std::map<std::pair<char32_t, int>, Glyph> glyphs_;
  int shelfX_ = 1, shelfY_ = 1, shelfHeight_ = 0;
  int currentSize_ = 0;
  bool dirty_ = true;
};

// A glyph's quad in pixels (y down) and in the atlas (0..1).
struct PlacedGlyph {
  float x0, y0, x1, y1;
  float u0, v0, u1, v1;
};

std::u32string decodeUtf8(std::string_view text);
std::string encodeUtf8(std::u32string_view text);

// The label's glyphs on its baseline, kerned, with the anchor applied; pen
// positions are rounded to whole pixels so that the hinted glyphs stay crisp.
std::vector<PlacedGlyph> layoutLabel(GlyphAtlas& atlas, const frame::Label& label);
// The label's advance width in pixels.
double labelWidth(GlyphAtlas& atlas, const std::string& text, double sizePx);

// A label's glyphs as they are set, for drawing them outside the atlas (a
// vector figure): the renderer's layout, glyph by glyph.
struct SetGlyph {
  unsigned index;        // FreeType's glyph index in the font
  char32_t codepoint;    // the character it shows
  int sizePx;            // the em, pixels
  double x, y;           // the pen on the glyph's own baseline, pixels from the top left
};
std::vector<SetGlyph> setGlyphs(GlyphAtlas& atlas, const frame::Label& label);

// The font labels are set in: $SPP_FONT if set, else the DejaVu Sans file
// fontconfig finds (fc-match), else where Debian's fonts-dejavu-core puts it.
std::string defaultFontPath();

// "2.12.1"
std::string freetypeVersion();

}  // namespace spp::render
