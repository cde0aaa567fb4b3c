#include "render/glyph_atlas.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "frame/math_text.h"
#include "render/render_error.h"

namespace spp::render {

std::string defaultFontPath() {
  if (const char* given = std::getenv("SPP_FONT"); given != nullptr && *given != '\0') return given;
  static const std::string found = [] {
    // fontconfig knows where the font is on this machine, wherever spp was installed.
    std::string path;
    if (std::FILE* pipe = ::popen("fc-match -f '%{file}' 'DejaVu Sans' 2>/dev/null", "r")) {
      char buffer[4096];
      const std::size_t n = std::fread(buffer, 1, sizeof buffer - 1, pipe);
      ::pclose(pipe);
      path.assign(buffer, n);
    }
    std::error_code error;
    return !path.empty() && std::filesystem::exists(path, error) ? path
                                                                 : std::string(SPP_FONT_PATH);
  }();
  return found;
}

std::string freetypeVersion() {
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) != 0) return "?";
  FT_Int major = 0, minor = 0, patch = 0;
  FT_Library_Version(library, &major, &minor, &patch);
  FT_Done_FreeType(library);
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

GlyphAtlas::GlyphAtlas(const std::string& fontPath, int side)
    : fontPath_(fontPath), side_(side), pixels_(static_cast<std::size_t>(side) * side, 0) {
  if (FT_Init_FreeType(&library_) != 0) throw RenderError("FreeType could not start");
  if (FT_New_Face(library_, fontPath.c_str(), 0, &face_) != 0) {
    std::error_code missing;
    FT_Done_FreeType(library_);
    throw RenderError(
        "cannot load the font " + fontPath +
        (std::filesystem::exists(fontPath, missing) ? "" : " (install fonts-dejavu-core)"));
  }
}

GlyphAtlas::~GlyphAtlas() {
  FT_Done_Face(face_);
  FT_Done_FreeType(library_);
}



bool GlyphAtlas::hasKerning() const { return FT_HAS_KERNING(face_); }

bool GlyphAtlas::takeDirty() {
  const bool was = dirty_;
  dirty_ = false;
  return was;
}

void GlyphAtlas::setSize(int sizePx) {
  if (sizePx == currentSize_) return;
  if (FT_Set_Pixel_Sizes(face_, 0, static_cast<FT_UInt>(sizePx)) != 0) {
    throw RenderError("FreeType cannot size the font to " + std::to_string(sizePx) + " px");
  }
  currentSize_ = sizePx;
}

const GlyphAtlas::Glyph& GlyphAtlas::glyph(char32_t codepoint, int sizePx) {
  const auto key = std::make_pair(codepoint, sizePx);
  if (auto it = glyphs_.find(key); it != glyphs_.end()) return it->second;
  setSize(sizePx);
  if (FT_Load_Char(face_, codepoint, FT_LOAD_RENDER) != 0) {
    throw RenderError("FreeType cannot render U+" +
                      std::to_string(static_cast<unsigned>(codepoint)));
  }
  const FT_GlyphSlot slot = face_->glyph;
  const FT_Bitmap& bitmap = slot->bitmap;
  Glyph g;
  g.width = static_cast<int>(bitmap.width);
  g.height = static_cast<int>(bitmap.rows);
  g.left = slot->bitmap_left;
  g.top = slot->bitmap_top;
  g.advance = static_cast<double>(slot->advance.x) / 64.0;
  g.index = FT_Get_Char_Index(face_, codepoint);
  // Next shelf when the row is full; one pixel of padding against bleeding.
  if (shelfX_ + g.width + 1 > side_) {
    shelfX_ = 1;
    shelfY_ += shelfHeight_ + 1;
    shelfHeight_ = 0;
  }
  if (shelfY_ + g.height + 1 > side_) throw RenderError("the glyph atlas is full");
  g.x = shelfX_;
  g.y = shelfY_;
  for (int row = 0; row < g.height; ++row) {
    const std::uint8_t* source = bitmap.buffer + row * bitmap.pitch;
    std::copy(source, source + g.width,
              pixels_.begin() + static_cast<std::ptrdiff_t>(g.y + row) * side_ + g.x);
  }
  shelfX_ += g.width + 1;
  shelfHeight_ = std::max(shelfHeight_, g.height);
  dirty_ = true;
  return glyphs_.emplace(key, g).first->second;
}

double GlyphAtlas::kerning(const Glyph& left, const Glyph& right, int sizePx) {
  if (!hasKerning()) return 0.0;
  setSize(sizePx);
  FT_Vector delta{};
  FT_Get_Kerning(face_, left.index, right.index, FT_KERNING_DEFAULT, &delta);
  return static_cast<double>(delta.x) / 64.0;
}

std::u32string decodeUtf8(std::string_view text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const int length = c < 0x80           ? 1
                       : (c >> 5) == 0x6  ? 2
                       : (c >> 4) == 0xe  ? 3
                       : (c >> 3) == 0x1e ? 4
                                          : 0;
    if (length == 0 || i + static_cast<std::size_t>(length) > text.size()) {
      out.push_back(U'\uFFFD');  // not UTF-8: show the replacement character
      ++i;
      continue;
    }
    char32_t cp = length == 1 ? c : c & (0x7f >> length);
    for (int k = 1; k < length; ++k)
      cp = (cp << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3f);
    out.push_back(cp);
    i += static_cast<std::size_t>(length);
  }
  return out;
}

std::string encodeUtf8(std::u32string_view text) {
  std::string utf8;
  for (const char32_t c : text) {
    if (c < 0x80) {
      utf8 += static_cast<char>(c);
    } else if (c < 0x800) {
      utf8 += static_cast<char>(0xc0 | (c >> 6));
      utf8 += static_cast<char>(0x80 | (c & 0x3f));
    } else if (c < 0x10000) {
      utf8 += static_cast<char>(0xe0 | (c >> 12));
      utf8 += static_cast<char>(0x80 | ((c >> 6) & 0x3f));
      utf8 += static_cast<char>(0x80 | (c & 0x3f));
    } else {
      utf8 += static_cast<char>(0xf0 | (c >> 18));
      utf8 += static_cast<char>(0x80 | ((c >> 12) & 0x3f));
      utf8 += static_cast<char>(0x80 | ((c >> 6) & 0x3f));
      utf8 += static_cast<char>(0x80 | (c & 0x3f));
    }
  }
  return utf8;
}

namespace {

// A run of glyphs at one size and baseline offset.
struct SizedRun {
  std::u32string text;
  int size;
  double rise;  // pixels above the label's baseline
};

// The label's runs in pixels: scripts smaller, their baselines moved.
std::vector<SizedRun> sizedRuns(const std::string& text, double sizePx) {
  std::vector<SizedRun> runs;
  for (const frame::TextRun& r : frame::parseMathText(text)) {
    const double scale = r.script == frame::Script::kNormal ? 1.0 : frame::kScriptSize;
    const double rise = r.script == frame::Script::kSubscript     ? -frame::kSubscriptDrop * sizePx
                        : r.script == frame::Script::kSuperscript ? frame::kSuperscriptRise * sizePx
                                                                  : 0.0;
    runs.push_back({decodeUtf8(r.text), std::max(1, static_cast<int>(std::lround(sizePx * scale))),
                    std::round(rise)});
  }
  return runs;
}

// Walks the glyphs of the runs, kerned within a run; returns the advance.
template <class Visit>
double walk(GlyphAtlas& atlas, const std::vector<SizedRun>& runs, Visit&& visit) {
  double pen = 0.0;
  for (const SizedRun& run : runs) {
    const GlyphAtlas::Glyph* previous = nullptr;
    for (const char32_t cp : run.text) {
      const GlyphAtlas::Glyph& g = atlas.glyph(cp, run.size);
      if (previous) pen += atlas.kerning(*previous, g, run.size);
      visit(g, pen, run, cp);
      pen += g.advance;
      previous = &g;
    }
  }
  return pen;
}

double width(GlyphAtlas& atlas, const std::vector<SizedRun>& runs) {
  return walk(atlas, runs, [](const GlyphAtlas::Glyph&, double, const SizedRun&, char32_t) {});
}

// The runs cut short so that they and an ellipsis fit `maxWidth`.
std::vector<SizedRun> shortened(GlyphAtlas& atlas, std::vector<SizedRun> runs, double maxWidth) {
  if (maxWidth <= 0 || width(atlas, runs) <= maxWidth) return runs;
  const int size = runs.empty() ? 12 : runs.front().size;
  while (!runs.empty()) {
    SizedRun& last = runs.back();
    if (last.text.empty()) {
      runs.pop_back();
      continue;
    }
    last.text.pop_back();
    // No space left dangling before the ellipsis.
    while (!last.text.empty() && last.text.back() == U' ') last.text.pop_back();
    std::vector<SizedRun> candidate = runs;
    candidate.push_back({U"\u2026", size, 0.0});
    if (width(atlas, candidate) <= maxWidth) return candidate;
  }
  return {{U"\u2026", size, 0.0}};
}

}  // namespace

double labelWidth(GlyphAtlas& atlas, const std::string& text, double sizePx) {
  return width(atlas, sizedRuns(text, sizePx));
}

namespace {

// Visits the label's glyphs as they are set: each with its pen position on
// the baseline (x rounded to whole pixels, so that hinted glyphs stay crisp)
// and its code point, after the anchor and any ellipsis.
template <class Visit>
void setLabel(GlyphAtlas& atlas, const frame::Label& label, Visit&& visit) {
  const std::vector<SizedRun> runs =
      shortened(atlas, sizedRuns(label.text, label.sizePx), label.maxWidthPx);
  const double w = width(atlas, runs);
  double originX = label.position.x();
  if (label.anchor == frame::Anchor::kCenter) originX -= 0.5 * w;
  if (label.anchor == frame::Anchor::kRight) originX -= w;
  const double baseline = std::round(label.position.y());
  walk(atlas, runs, [&](const GlyphAtlas::Glyph& g, double pen, const SizedRun& run, char32_t cp) {
    visit(g, cp, run.size, std::round(originX + pen), baseline - run.rise);
  });
}

}  // namespace

std::vector<PlacedGlyph> layoutLabel(GlyphAtlas& atlas, const frame::Label& label) {
  const float inv = 1.0f / static_cast<float>(atlas.side());
  std::vector<PlacedGlyph> placed;
  setLabel(atlas, label,
           [&](const GlyphAtlas::Glyph& g, char32_t, int, double penX, double baselineY) {
             if (g.width == 0 || g.height == 0) return;  // a space
             const double x = penX + g.left;
             const double y = baselineY - g.top;
             placed.push_back({static_cast<float>(x), static_cast<float>(y),
                               static_cast<float>(x + g.width), static_cast<float>(y + g.height),
                               static_cast<float>(g.x) * inv, static_cast<float>(g.y) * inv,
                               static_cast<float>(g.x + g.width) * inv,
                               static_cast<float>(g.y + g.height) * inv});
           });
  return placed;
}

std::vector<SetGlyph> setGlyphs(GlyphAtlas& atlas, const frame::Label& label) {
  std::vector<SetGlyph> set;
  setLabel(atlas, label,
           [&](const GlyphAtlas::Glyph& g, char32_t codepoint, int sizePx, double penX,
               double baselineY) {
             set.push_back({.index = g.index,
                            .codepoint = codepoint,
                            .sizePx = sizePx,
                            .x = penX,
                            .y = baselineY});
           });
  return set;
}

}  // namespace spp::render
