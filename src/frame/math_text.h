#pragma once

#include <string>
#include <string_view>
#include <vector>

// A small markup for the text of figures, as matplotlib's: between dollar
// signs, `_x` or `_{...}` is a subscript and `^x` or `^{...}` a superscript
// (ω/ω$_0$, $h_H$, $v_{pf}$, $γ_c$); outside them text is as written, and
// `\$` is a dollar sign. Greek letters are written as themselves (UTF-8). A
// hyphen before a number after a space, bracket or "=" is set as a true
// minus (U+2212): "γ = -0.5" reads as the journal prints it.
// The renderer and the SVG writer set the runs in the same font.
namespace spp::frame {

enum class Script { kNormal, kSubscript, kSuperscript };

struct TextRun {
  std::string text;  // UTF-8
  Script script = Script::kNormal;
};

// Sub- and superscripts: this much of the text's size, their baseline moved
// by this much of it (down for sub-, up for superscripts).
inline constexpr double kScriptSize = 0.72;
inline constexpr double kSubscriptDrop = 0.2;
inline constexpr double kSuperscriptRise = 0.38;

std::vector<TextRun> parseMathText(std::string_view text);

// The text without its markup ("ω/ω0", "h_H" for $h_H$ reads as "hH"): for
// tables and tests.
std::string plainText(std::string_view text);

}  // namespace spp::frame
