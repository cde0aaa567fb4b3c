#include "render/glyph_atlas.h"

#include <gtest/gtest.h>

#include "render/render_error.h"

namespace spp::render {
namespace {

TEST(GlyphAtlas, DecodesUtf8GreekAndReplacesBadBytes) {
  EXPECT_EQ(decodeUtf8("\u03c6\u03c8 = 1"), std::u32string(U"\u03c6\u03c8 = 1"));
  EXPECT_EQ(decodeUtf8("\xff"), std::u32string(U"\uFFFD"));
}

TEST(GlyphAtlas, RendersTheGreekLettersOfThePaper) {
  GlyphAtlas atlas(defaultFontPath());
  for (char32_t c : std::u32string(U"\u03c6\u03c8\u03b3\u03ba\u03b7\u03c9\u03b8\u03c0\u2212")) {
    const GlyphAtlas::Glyph& g = atlas.glyph(c, 24);
    EXPECT_NE(g.index, 0u) << "DejaVu Sans has U+" << std::hex << static_cast<unsigned>(c);
    EXPECT_GT(g.width, 3);
    if (c != U'\u2212') {  // the minus sign is a 2-px bar
      EXPECT_GT(g.height, 3);
    }
    EXPECT_GT(g.advance, 5.0);
  }
}

TEST(GlyphAtlas, LaysOutOnTheBaselineWithAnchors) {
  GlyphAtlas atlas(defaultFontPath());
  const double width = labelWidth(atlas, "t = 12.50", 20);
  EXPECT_GT(width, 50.0);
  EXPECT_LT(width, 120.0);
  frame::Label label{"x", {200, 100}, 20, {}, frame::Anchor::kRight};
  const auto right = layoutLabel(atlas, label);
  ASSERT_EQ(right.size(), 1u);
  EXPECT_LE(right[0].x1, 200.5f) << "a right-anchored label ends at its position";
  EXPECT_NEAR(right[0].y1, 100.0f, 1.0f) << "an x sits on the baseline";
  label.anchor = frame::Anchor::kLeft;
  EXPECT_GE(layoutLabel(atlas, label)[0].x0, 199.0f);
  // Same text, same atlas: the same quads.
  EXPECT_EQ(layoutLabel(atlas, label)[0].u0, layoutLabel(atlas, label)[0].u0);
}

TEST(GlyphAtlas, KernsWhereTheFontSaysSo) {
  GlyphAtlas atlas(defaultFontPath());
  ASSERT_TRUE(atlas.hasKerning()) << "DejaVu Sans carries a kern table";
  const auto& a = atlas.glyph(U'A', 40);
  const auto& v = atlas.glyph(U'V', 40);
  EXPECT_LT(atlas.kerning(a, v, 40), 0.0) << "A and V tuck together";
}

TEST(GlyphAtlas, MissingFontSaysSo) {
  EXPECT_THROW(GlyphAtlas("/nonexistent/font.ttf"), RenderError);
}

}  // namespace
}  // namespace spp::render
