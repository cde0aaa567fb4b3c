#include "compare/image_compare.h"

#include <gtest/gtest.h>

#include <cmath>

#include "compare/compare_files.h"

namespace spp::compare {
namespace {

output::Image blank(int w, int h, std::uint8_t level = 255) {
  output::Image image{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4, level)};
  return image;
}

TEST(ImageCompare, IdenticalImagesMatchExactly) {
  const output::Image a = blank(100, 50);
  const Comparison c = compareImages(a, a, 16);
  EXPECT_TRUE(c.identical);
  EXPECT_EQ(c.largest, 0);
  EXPECT_EQ(c.rms, 0.0);
  EXPECT_TRUE(c.matches(Thresholds{}));
}

TEST(ImageCompare, MeasuresTheLargestDifferenceTheDifferingShareAndTheRms) {
  const output::Image a = blank(100, 100);
  output::Image b = a;
  b.at(3, 4)[1] = 255 - 200;  // one channel of one pixel, by 200
  b.at(7, 7)[0] = 255 - 10;   // another, by 10: under the threshold
  const Comparison c = compareImages(a, b, 16);
  EXPECT_FALSE(c.identical);
  EXPECT_EQ(c.largest, 200);
  EXPECT_EQ(c.differing, 1);
  EXPECT_DOUBLE_EQ(c.fraction, 1e-4);
  EXPECT_NEAR(c.rms, std::sqrt((200.0 * 200 + 10.0 * 10) / 30000.0), 1e-12);
}

TEST(ImageCompare, AlphaDoesNotCount) {
  const output::Image a = blank(10, 10);
  output::Image b = a;
  for (std::size_t i = 3; i < b.rgba.size(); i += 4) b.rgba[i] = 0;
  EXPECT_TRUE(compareImages(a, b, 0).identical);
}

TEST(ImageCompare, SmallEdgeNoiseMatchesAndAVisibleChangeDoesNot) {
  output::Image a = blank(320, 180);
  output::Image noisy = a, changed = a;
  // Rounding at antialiased edges: a few levels at many pixels.
  for (int x = 0; x < 320; x += 7) noisy.at(x, 90)[2] = 255 - 9;
  EXPECT_TRUE(compareImages(a, noisy, 16).matches(Thresholds{}));
  // A letter's worth of pixels, fully changed.
  for (int x = 100; x < 104; ++x) changed.at(x, 20)[0] = 0;
  EXPECT_FALSE(compareImages(a, changed, 16).matches(Thresholds{}));
}

TEST(ImageCompare, ThresholdsDecide) {
  const output::Image a = blank(100, 100);
  output::Image b = a;
  for (int x = 0; x < 5; ++x) b.at(x, 0)[0] = 0;  // 5 pixels of 10,000
  const Thresholds strict{};
  const Thresholds lenient{16, 1e-3, 10.0};
  EXPECT_FALSE(compareImages(a, b, strict.maxDiff).matches(strict));
  EXPECT_TRUE(compareImages(a, b, lenient.maxDiff).matches(lenient));
}

TEST(ImageCompare, ImagesOfDifferentSizesAreNotComparable) {
  EXPECT_FALSE(compareImages(blank(10, 10), blank(10, 11), 16).sameSize);
  EXPECT_THROW(compareImagePair("x.png", blank(10, 10), blank(11, 10), {}), CompareInputError);
}

TEST(ImageCompare, TheDifferenceImageShowsWhereInRed) {
  const output::Image a = blank(20, 20);
  output::Image b = a;
  b.at(5, 5)[0] = b.at(5, 5)[1] = b.at(5, 5)[2] = 0;
  const output::Image d = differenceImage(a, b, 16);
  EXPECT_EQ(d.at(5, 5)[0], 255);
  EXPECT_EQ(d.at(5, 5)[1], 0) << "beyond the threshold: full red";
  EXPECT_EQ(d.at(0, 0)[0], d.at(0, 0)[1]) << "elsewhere grey";
}

}  // namespace
}  // namespace spp::compare
