#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "process/preprocess/slow_angle_trig.hpp"

namespace helix::process {
namespace {

TEST(SlowAngleTrig, MatchesLibmOverALongSlowSweepWithJumps) {
  SlowAngleTrig trig;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> small_step(0.0, 2e-5);
  double angle = -0.6;
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    angle += small_step(rng);
    if (i % 5000 == 4999) angle += 0.3;  // a hole or a new tour: a big step
    if (i % 7919 == 0) trig.reset();
    double s = 0, c = 0;
    trig(angle, s, c);
    worst = std::max({worst, std::fabs(s - std::sin(angle)), std::fabs(c - std::cos(angle))});
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(SlowAngleTrig, BackwardAndZeroSteps) {
  SlowAngleTrig trig;
  for (double a : {1.0, 1.0, 0.9999, 1.0002, -2.0, -2.0000001}) {
    double s = 0, c = 0;
    trig(a, s, c);
    EXPECT_NEAR(s, std::sin(a), 1e-14);
    EXPECT_NEAR(c, std::cos(a), 1e-14);
  }
}

}  // namespace
}  // namespace helix::process
