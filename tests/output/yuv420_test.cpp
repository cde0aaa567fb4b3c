#include "output/yuv420.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace spp::output {
namespace {

std::vector<std::uint8_t> rgba(int width, int height, std::uint8_t r, std::uint8_t g,
                               std::uint8_t b) {
  std::vector<std::uint8_t> px(static_cast<std::size_t>(width) * height * 4, 255);
  for (std::size_t i = 0; i < px.size(); i += 4) {
    px[i] = r;
    px[i + 1] = g;
    px[i + 2] = b;
  }
  return px;
}

TEST(Yuv420, WhiteAndBlackAreTheLimitedRangeEnds) {
  std::vector<std::uint8_t> yuv;
  rgbaBottomUpToYuv420(rgba(4, 2, 255, 255, 255).data(), 4, 2, yuv);
  ASSERT_EQ(yuv.size(), 12u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(yuv[i], 235);
  for (int i = 8; i < 12; ++i) EXPECT_EQ(yuv[i], 128);
  rgbaBottomUpToYuv420(rgba(4, 2, 0, 0, 0).data(), 4, 2, yuv);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(yuv[i], 16);
  for (int i = 8; i < 12; ++i) EXPECT_EQ(yuv[i], 128);
}

TEST(Yuv420, RedHasBt601Chroma) {
  std::vector<std::uint8_t> yuv;
  rgbaBottomUpToYuv420(rgba(2, 2, 255, 0, 0).data(), 2, 2, yuv);
  EXPECT_EQ(yuv[0], 82);   // 16 + 0.257 * 255
  EXPECT_EQ(yuv[4], 90);   // Cb
  EXPECT_EQ(yuv[5], 240);  // Cr
}

TEST(Yuv420, TheBottomUpRowsComeOutTopFirst) {
  // Two rows of 2: the bottom one (first in memory) black, the top one white.
  std::vector<std::uint8_t> px = rgba(2, 2, 255, 255, 255);
  for (int i = 0; i < 8; ++i) px[i] = i % 4 == 3 ? 255 : 0;
  std::vector<std::uint8_t> yuv;
  rgbaBottomUpToYuv420(px.data(), 2, 2, yuv);
  EXPECT_EQ(yuv[0], 235);
  EXPECT_EQ(yuv[1], 235);
  EXPECT_EQ(yuv[2], 16);
  EXPECT_EQ(yuv[3], 16);
}

TEST(Yuv420, OddSidesArePaddedWithWhite) {
  std::vector<std::uint8_t> yuv;
  rgbaBottomUpToYuv420(rgba(3, 3, 0, 0, 0).data(), 3, 3, yuv);
  ASSERT_EQ(yuv.size(), 16u + 8u);
  // Luma 4x4: the image black, the fourth column and row white.
  for (int row = 0; row < 4; ++row) {
    for (int x = 0; x < 4; ++x) {
      EXPECT_EQ(yuv[row * 4 + x], row == 3 || x == 3 ? 235 : 16) << row << "," << x;
    }
  }
}

}  // namespace
}  // namespace spp::output
