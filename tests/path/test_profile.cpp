#include "path/profile.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace wearplace {
namespace {

TEST(Profile, TrapezoidHasTheHandComputedDuration) {
  // L = 0.3 m at 0.1 m/s with 1 m/s^2: T = L / v + v / a
  const SpeedProfile p = plan_profile({{0.3, 0.1, 1.0, true}});
  EXPECT_NEAR(p.duration, 0.3 / 0.1 + 0.1 / 1.0, 1e-12);
  ASSERT_EQ(p.phases.size(), 3u);
  EXPECT_NEAR(p.at(1.0).sd, 0.1, 1e-15);
  EXPECT_NEAR(p.at(0.05).sd, 0.05, 1e-15);
  EXPECT_NEAR(p.at(0.05).sdd, 1.0, 1e-15);
  EXPECT_NEAR(p.at(p.duration).s, 0.3, 1e-15);
  EXPECT_EQ(p.at(p.duration).sd, 0.0);
}

TEST(Profile, ShortIntervalIsATriangle) {
  // L < v^2 / a: accelerate to sqrt(a L) and brake: T = 2 sqrt(L / a)
  const SpeedProfile p = plan_profile({{0.004, 0.1, 1.0, true}});
  EXPECT_NEAR(p.duration, 2.0 * std::sqrt(0.004), 1e-12);
  EXPECT_NEAR(p.at(p.duration / 2).sd, std::sqrt(0.004), 1e-12);
}

TEST(Profile, SpeedLimitsAndStopsAreKept) {
  // fast, slow, fast without stops; then a stop; random-ish lengths
  const std::vector<ProfileInterval> iv = {
      {0.2, 0.2, 1.0, false}, {0.05, 0.05, 1.0, false}, {0.3, 0.2, 0.5, true}, {0.1, 0.15, 1.0, true}};
  const SpeedProfile p = plan_profile(iv);
  double s_prev = 0.0;
  for (int i = 0; i <= 20000; ++i) {
    const double t = p.duration * i / 20000.0;
    const SpeedProfile::State st = p.at(t);
    // which interval holds s
    double s0 = 0.0;
    std::size_t k = 0;
    while (k + 1 < iv.size() && st.s > s0 + iv[k].length) s0 += iv[k++].length;
    EXPECT_LE(st.sd, iv[k].max_speed + 1e-12) << "t " << t;
    EXPECT_LE(std::abs(st.sdd), iv[k].max_accel + 1e-12) << "t " << t;
    EXPECT_GE(st.s, s_prev - 1e-15);
    s_prev = st.s;
  }
  // at rest where asked
  EXPECT_NEAR(p.at(p.time_at(0.55)).sd, 0.0, 1e-9);
  EXPECT_NEAR(p.length, 0.65, 1e-15);
  // the slow interval is crossed at its limit
  EXPECT_NEAR(p.at(p.time_at(0.225)).sd, 0.05, 1e-12);
}

TEST(Profile, TimeAtInvertsPosition) {
  const SpeedProfile p = plan_profile({{0.2, 0.2, 1.0, false}, {0.1, 0.1, 1.0, true}});
  for (int i = 0; i <= 100; ++i) {
    const double s = 0.3 * i / 100.0;
    EXPECT_NEAR(p.at(p.time_at(s)).s, s, 1e-13);
  }
}

}  // namespace
}  // namespace wearplace
