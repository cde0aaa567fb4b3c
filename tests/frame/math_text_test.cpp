#include "frame/math_text.h"

#include <gtest/gtest.h>

namespace spp::frame {
namespace {

TEST(MathText, SubAndSuperscriptsInsideDollarsOnly) {
  const std::vector<TextRun> runs = parseMathText("$h_H$ = |b|(\u03b3 \u2212 \u03b3$_c$)");
  ASSERT_EQ(runs.size(), 5u);
  EXPECT_EQ(runs[0].text, "h");
  EXPECT_EQ(runs[1].text, "H");
  EXPECT_EQ(runs[1].script, Script::kSubscript);
  EXPECT_EQ(runs[2].text, " = |b|(\u03b3 \u2212 \u03b3");
  EXPECT_EQ(runs[2].script, Script::kNormal);
  EXPECT_EQ(runs[3].text, "c");
  EXPECT_EQ(runs[4].text, ")");
  // Outside the dollars an underscore is an underscore (file names, keys).
  const std::vector<TextRun> plain = parseMathText("model.gamma_c and v_pf");
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_EQ(plain[0].text, "model.gamma_c and v_pf");
}

TEST(MathText, GroupsGreekScriptsAndEscapedDollars) {
  const std::vector<TextRun> runs = parseMathText("$v_{pf}^2$ \u03c9/\u03c9$_0$ costs \\$5");
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs[0].text, "v");
  EXPECT_EQ(runs[1].text, "pf");
  EXPECT_EQ(runs[1].script, Script::kSubscript);
  EXPECT_EQ(runs[2].text, "2");
  EXPECT_EQ(runs[2].script, Script::kSuperscript);
  EXPECT_EQ(runs[3].text, " \u03c9/\u03c9");
  EXPECT_EQ(runs[4].text, "0");
  EXPECT_EQ(runs[5].text, " costs $5");
  EXPECT_EQ(plainText("$\u03b3_c$ costs \\$5"), "\u03b3c costs $5");
  // A Greek letter as a one-character script: the whole UTF-8 character.
  const std::vector<TextRun> greek = parseMathText("$x_\u03b3$");
  ASSERT_EQ(greek.size(), 2u);
  EXPECT_EQ(greek[1].text, "\u03b3");
  // Unclosed groups and dollars end at the text's end, never past it.
  EXPECT_EQ(plainText("$v_{pf"), "vpf");
  EXPECT_EQ(plainText("$x_"), "x_");
}

}  // namespace
}  // namespace spp::frame

namespace spp::frame {
namespace {

TEST(MathText, AHyphenBeforeANumberIsAMinus) {
  EXPECT_EQ(plainText("\u03b3 = -0.5, (-1, -.5) [-2] x=-3"),
            "\u03b3 = \u22120.5, (\u22121, \u2212.5) [\u22122] x=\u22123");
  EXPECT_EQ(plainText("-1 is a minus at the start"), "\u22121 is a minus at the start");
  // Inside a word, between numbers, before a letter or at the end: a hyphen.
  EXPECT_EQ(plainText("zigzag-1, Figs 1-2, circular-drift, x -y, -"),
            "zigzag-1, Figs 1-2, circular-drift, x -y, -");
}

}  // namespace
}  // namespace spp::frame
