#pragma once

#include <string>

#include "frame/typesetting.h"
#include "render/glyph_atlas.h"

namespace spp::render {

// Text widths as the renderer sets the text: FreeType's hinted advances and
// kerning in the labels' font, sub- and superscripts at their size. What a
// figure's layout measures its labels with (frame/typesetting.h).
class FontMetrics final : public frame::TextMetrics {
 public:
  explicit FontMetrics(GlyphAtlas& atlas) : atlas_(&atlas) {}
  double width(const std::string& text, double sizePx) const override {
    return labelWidth(*atlas_, text, sizePx);
  }

 private:
  GlyphAtlas* atlas_;  // its glyph cache grows as text is measured
};

}  // namespace spp::render
