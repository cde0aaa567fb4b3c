#include "distributed/wire.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "distributed/farm.h"

namespace spp::distributed {
namespace {

TEST(Wire, AClassificationTravelsBitForBit) {
  analysis::Classification c;
  c.motion = analysis::Motion::kZigzag2;
  c.periodic = true;
  c.settled = true;
  c.period = 18.468124821234567;
  c.omega = std::nextafter(0.34, 1.0);
  c.omega0 = -0.0;
  c.vMean = std::numeric_limits<double>::denorm_min();
  c.eta = std::numeric_limits<double>::infinity();
  c.elongation = "parallel";
  constexpr char kReason[] = "a reason\0 with a NUL in it";
  c.reason = std::string(kReason, sizeof kReason - 1);
  Writer out;
  put(out, c);
  const std::string bytes = out.take();
  Reader in(bytes);
  const analysis::Classification back = getClassification(in);
  EXPECT_TRUE(in.done());
  EXPECT_EQ(back.motion, c.motion);
  EXPECT_EQ(back.periodic, c.periodic);
  EXPECT_EQ(back.settled, c.settled);
  EXPECT_EQ(*back.period, *c.period);
  EXPECT_EQ(*back.omega, *c.omega);
  EXPECT_TRUE(std::signbit(*back.omega0));
  EXPECT_EQ(*back.vMean, *c.vMean);
  EXPECT_FALSE(back.sMean.has_value());
  EXPECT_TRUE(std::isinf(*back.eta));
  EXPECT_FALSE(back.phi.has_value());
  EXPECT_EQ(back.elongation, c.elongation);
  EXPECT_EQ(back.reason, c.reason);
}

TEST(Wire, AShortMessageIsAnErrorNotAGuess) {
  Writer out;
  out.u64(3).str("abcdef");
  std::string bytes = out.take();
  bytes.resize(bytes.size() - 2);
  Reader in(bytes);
  EXPECT_EQ(in.u64(), 3u);
  EXPECT_THROW(in.str(), WireError);
  const std::string motion = Writer().u64(99).take();
  Reader bad(motion);
  EXPECT_THROW(getClassification(bad), WireError);
}

TEST(Wire, FingerprintsTellRunsApart) {
  simulation::RunSpec a, b;
  b.parameters.g = std::nextafter(a.parameters.g, 1.0);
  Writer wa, wb;
  put(wa, a);
  put(wb, b);
  EXPECT_NE(fingerprint(wa.bytes()), fingerprint(wb.bytes()));
  Writer again;
  put(again, a);
  EXPECT_EQ(fingerprint(again.bytes()), fingerprint(wa.bytes()));
}

TEST(Farm, IndexRangesAreShort) {
  EXPECT_EQ(indexRanges({}), "");
  EXPECT_EQ(indexRanges({4}), "#4");
  EXPECT_EQ(indexRanges({3, 4, 5, 7, 9, 10}), "#3-5, #7, #9-10");
}

}  // namespace
}  // namespace spp::distributed
