#include <gtest/gtest.h>

#include <vector>

#include "core/e2_unwrap.hpp"

namespace helix {
namespace {

TEST(E2Unwrap, ContinuesThroughTheIndexEitherWay) {
  E2Unwrapper up;
  std::vector<double> got;
  for (double e2 : {358.0, 359.5, 0.5, 2.0, 359.0}) got.push_back(up(e2));
  EXPECT_EQ(got, (std::vector<double>{358.0, 359.5, 360.5, 362.0, 359.0}));
  E2Unwrapper down;
  EXPECT_DOUBLE_EQ(down(0.5), 0.5);
  EXPECT_DOUBLE_EQ(down(359.5), -0.5);
  EXPECT_DOUBLE_EQ(down(358.0), -2.0);
}

TEST(E2Unwrap, ManyTurnsAndSmallStepsStayExact) {
  E2Unwrapper u;
  double last = 0.0;
  for (int i = 0; i <= 3 * 360 * 4; ++i) last = u(static_cast<double>(i % 1440) * 0.25);
  EXPECT_DOUBLE_EQ(last, 3 * 360.0);
  EXPECT_DOUBLE_EQ(u(0.25), 3 * 360.0 + 0.25);
}

TEST(E2Unwrap, ReduceAndSigned) {
  EXPECT_DOUBLE_EQ(reduce_e2_deg(0.000255924), 0.000255924);  // [0, 360) is left as it is
  EXPECT_DOUBLE_EQ(reduce_e2_deg(360.5), 0.5);
  EXPECT_DOUBLE_EQ(reduce_e2_deg(-0.5), 359.5);
  EXPECT_DOUBLE_EQ(reduce_e2_deg(1080.25), 0.25);
  EXPECT_EQ(reduce_e2_deg(-1e-17), 0.0);  // not 360
  EXPECT_DOUBLE_EQ(signed_e2_deg(345.0), -15.0);
  EXPECT_DOUBLE_EQ(signed_e2_deg(15.0), 15.0);
  EXPECT_DOUBLE_EQ(signed_e2_deg(180.0), -180.0);
  EXPECT_DOUBLE_EQ(signed_e2_deg(179.5), 179.5);
  EXPECT_DOUBLE_EQ(signed_e2_deg(-15.0), -15.0);
}

}  // namespace
}  // namespace helix
