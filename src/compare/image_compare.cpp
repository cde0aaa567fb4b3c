#include "compare/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace spp::compare {

std::string Comparison::summary() const {
  if (!sameSize) return "sizes differ";
  if (identical) return "identical";
  char text[160];
  std::snprintf(text, sizeof text,
                "%lld pixels (%.4f %%) beyond the threshold, largest %d, rms %.3f",
                static_cast<long long>(differing), 100.0 * fraction, largest, rms);
  return text;
}

Comparison compareImages(const output::Image& expected, const output::Image& actual, int maxDiff) {
  Comparison c;
  c.width = expected.width;
  c.height = expected.height;
  c.sameSize = expected.width == actual.width && expected.height == actual.height;
  if (!c.sameSize) return c;
  double squares = 0;
  const std::size_t pixels = static_cast<std::size_t>(expected.width) * expected.height;
  for (std::size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (std::size_t ch = 0; ch < 3; ++ch) {
      const int d = std::abs(expected.rgba[4 * p + ch] - actual.rgba[4 * p + ch]);
      worst = std::max(worst, d);
      squares += static_cast<double>(d) * d;
    }
    c.largest = std::max(c.largest, worst);
    c.differing += worst > maxDiff;
  }
  c.identical = c.largest == 0;
  c.fraction = pixels > 0 ? static_cast<double>(c.differing) / static_cast<double>(pixels) : 0.0;
  c.rms = pixels > 0 ? std::sqrt(squares / (3.0 * static_cast<double>(pixels))) : 0.0;
  return c;
}

output::Image differenceImage(const output::Image& expected, const output::Image& actual,
                              int maxDiff) {
  output::Image out;
  out.width = std::max(expected.width, actual.width);
  out.height = std::max(expected.height, actual.height);
  out.rgba.assign(static_cast<std::size_t>(out.width) * out.height * 4, 255);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      std::uint8_t* o = out.at(x, y);
      const bool inE = x < expected.width && y < expected.height;
      const bool inA = x < actual.width && y < actual.height;
      if (!inE || !inA) {
        o[0] = 255, o[1] = 0, o[2] = 0;
        continue;
      }
      const std::uint8_t* e = expected.at(x, y);
      const std::uint8_t* a = actual.at(x, y);
      int worst = 0;
      for (int ch = 0; ch < 3; ++ch) worst = std::max(worst, std::abs(e[ch] - a[ch]));
      // The expected picture, faded: where things are, for orientation.
      const int grey = 215 + (e[0] + e[1] + e[2]) / 3 * 40 / 255;
      if (worst == 0) {
        o[0] = o[1] = o[2] = static_cast<std::uint8_t>(grey);
        continue;
      }
      // One level already shows; beyond the threshold is full red.
      const double strength =
          worst > maxDiff ? 1.0 : 0.35 + 0.65 * static_cast<double>(worst) / std::max(1, maxDiff);
      o[0] = 255;
      o[1] = o[2] = static_cast<std::uint8_t>(std::lround(grey * (1.0 - strength)));
    }
  }
  return out;
}

}  // namespace spp::compare
