#include "output/yuv420.h"

#include <algorithm>
#include <cstddef>

namespace spp::output {
namespace {

// BT.601, limited range, in 8.8 fixed point (the coefficients ffmpeg's
// swscale and every decoder assume for untagged 8-bit video).
inline std::uint8_t luma(int r, int g, int b) {
  return static_cast<std::uint8_t>(((66 * r + 129 * g + 25 * b + 128) >> 8) + 16);
}
inline std::uint8_t blue(int r, int g, int b) {
  return static_cast<std::uint8_t>(((-38 * r - 74 * g + 112 * b + 128) >> 8) + 128);
}
inline std::uint8_t red(int r, int g, int b) {
  return static_cast<std::uint8_t>(((112 * r - 94 * g - 18 * b + 128) >> 8) + 128);
}

// Rows of even-sided RGBA, both given top first: two luma rows and one
// chroma row of each plane. Plain loops over arrays, so that GCC vectorizes
// them.
void convertRowPair(const std::uint8_t* __restrict top, const std::uint8_t* __restrict bottom,
                    int w, std::uint8_t* __restrict y0, std::uint8_t* __restrict y1,
                    std::uint8_t* __restrict u, std::uint8_t* __restrict v) {
  for (int x = 0; x < w; ++x) y0[x] = luma(top[4 * x], top[4 * x + 1], top[4 * x + 2]);
  for (int x = 0; x < w; ++x) y1[x] = luma(bottom[4 * x], bottom[4 * x + 1], bottom[4 * x + 2]);
  for (int x = 0; x < w / 2; ++x) {
    const std::uint8_t* a = top + 8 * x;
    const std::uint8_t* c = bottom + 8 * x;
    // Chroma of the 2x2 block's mean colour, rounded.
    const int r = (a[0] + a[4] + c[0] + c[4] + 2) >> 2;
    const int g = (a[1] + a[5] + c[1] + c[5] + 2) >> 2;
    const int b = (a[2] + a[6] + c[2] + c[6] + 2) >> 2;
    u[x] = blue(r, g, b);
    v[x] = red(r, g, b);
  }
}

}  // namespace

void rgbaBottomUpToYuv420(const std::uint8_t* rgba, int width, int height,
                          std::vector<std::uint8_t>& yuv) {
  const int w = evenSide(width), h = evenSide(height);
  const std::size_t lumaSize = static_cast<std::size_t>(w) * h;
  const std::size_t chromaSize = lumaSize / 4;
  yuv.resize(lumaSize + 2 * chromaSize);
  std::uint8_t* y = yuv.data();
  std::uint8_t* u = y + lumaSize;
  std::uint8_t* v = u + chromaSize;
  // Odd sides: rows of the even width, white beyond the image (as ffmpeg's
  // pad filter did).
  std::vector<std::uint8_t> padded[2];
  auto rowOf = [&](int row, int slot) -> const std::uint8_t* {
    const std::uint8_t* line =
        row < height ? rgba + static_cast<std::size_t>(height - 1 - row) * width * 4 : nullptr;
    if (line && w == width) return line;
    padded[slot].assign(static_cast<std::size_t>(w) * 4, 255);
    if (line) std::copy(line, line + static_cast<std::size_t>(width) * 4, padded[slot].begin());
    return padded[slot].data();
  };
  for (int row = 0; row < h; row += 2) {
    const std::size_t at = static_cast<std::size_t>(row) * w;
    const std::size_t chroma = static_cast<std::size_t>(row / 2) * (w / 2);
    convertRowPair(rowOf(row, 0), rowOf(row + 1, 1), w, y + at, y + at + w, u + chroma, v + chroma);
  }
}

}  // namespace spp::output
