#include "frame/math_text.h"

namespace spp::frame {
namespace {

// The length of the UTF-8 character that starts at `at`.
std::size_t characterLength(std::string_view text, std::size_t at) {
  const auto c = static_cast<unsigned char>(text[at]);
  const std::size_t n = c < 0x80           ? 1
                        : (c >> 5) == 0x6  ? 2
                        : (c >> 4) == 0xe  ? 3
                        : (c >> 3) == 0x1e ? 4
                                           : 1;
  return std::min(n, text.size() - at);
}

void append(std::vector<TextRun>& runs, std::string_view text, Script script) {
  if (text.empty()) return;
  if (!runs.empty() && runs.back().script == script) {
    runs.back().text += text;
  } else {
    runs.push_back({std::string(text), script});
  }
}

// A hyphen that stands for a minus: before a number and after a space, an
// opening bracket, "=" or the start ("γ = -0.5", "(-1, 0)"), not inside a
// word or between numbers ("zigzag-1", "1-2").
bool isMinus(std::string_view text, std::size_t at) {
  if (text[at] != '-' || at + 1 >= text.size()) return false;
  const char next = text[at + 1];
  if (!((next >= '0' && next <= '9') || next == '.')) return false;
  if (at == 0) return true;
  const char before = text[at - 1];
  return before == ' ' || before == '(' || before == '[' || before == '=' || before == '$';
}

}  // namespace

std::vector<TextRun> parseMathText(std::string_view text) {
  std::vector<TextRun> runs;
  bool math = false;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '\\' && i + 1 < text.size() && text[i + 1] == '$') {
      append(runs, "$", Script::kNormal);
      i += 2;
      continue;
    }
    if (c == '$') {
      math = !math;
      ++i;
      continue;
    }
    if (math && (c == '_' || c == '^') && i + 1 < text.size()) {
      const Script script = c == '_' ? Script::kSubscript : Script::kSuperscript;
      std::size_t from = i + 1, to;
      if (text[from] == '{') {
        to = text.find('}', from);
        if (to == std::string_view::npos) to = text.size();
        append(runs, text.substr(from + 1, to - from - 1), script);
        i = std::min(to + 1, text.size());
      } else {
        to = from + characterLength(text, from);
        append(runs, text.substr(from, to - from), script);
        i = to;
      }
      continue;
    }
    if (isMinus(text, i)) {
      append(runs, "\u2212", Script::kNormal);
      ++i;
      continue;
    }
    const std::size_t n = characterLength(text, i);
    append(runs, text.substr(i, n), Script::kNormal);
    i += n;
  }
  return runs;
}

std::string plainText(std::string_view text) {
  std::string out;
  for (const TextRun& r : parseMathText(text)) out += r.text;
  return out;
}

}  // namespace spp::frame
