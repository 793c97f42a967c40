#include "search/wear.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace wearplace {
namespace {

VectorX vec(std::initializer_list<double> v) {
  VectorX x(static_cast<int>(v.size()));
  int i = 0;
  for (double a : v) x[i++] = a;
  return x;
}

TEST(Wear, ConstantPowerGivesWorkTimesDuration) {
  // joint 1: tau 2 N m at 3 rad/s for 1 s; joint 2 pushes against a motion the wrong way (negative power)
  WearIntegrator integ(vec({4.0, 5.0}), vec({2.0, 1.0}));
  for (int i = 0; i <= 100; ++i) integ.add(0.01 * i, vec({2.0, -1.0}), vec({3.0, 0.5}));
  const WearMetrics m = integ.finish();
  EXPECT_NEAR(m.W[0], 6.0, 1e-12);
  EXPECT_NEAR(m.W[1], 0.5, 1e-12);  // |tau omega|, not tau omega
  EXPECT_NEAR(m.w[0], 6.0 / 8.0, 1e-12);
  EXPECT_NEAR(m.w[1], 0.5 / 5.0, 1e-12);
  EXPECT_NEAR(m.energy, 6.0, 1e-12);  // only the positive power counts
  EXPECT_NEAR(m.peak_tau_ratio[0], 0.5, 1e-15);
  EXPECT_NEAR(m.peak_omega_ratio[1], 0.5, 1e-15);
  EXPECT_NEAR(m.rms_tau[1], 1.0, 1e-12);
  EXPECT_NEAR(m.duration, 1.0, 1e-12);
}

TEST(Wear, SineSeriesIntegrateToTheirHandValues) {
  // tau = sin t, omega = cos t on [0, 2 pi]: |tau omega| = |sin 2t| / 2 integrates to 2;
  // the positive part of sin t cos t to 1; RMS of sin is 1/sqrt(2)
  WearIntegrator integ(vec({1.0}), vec({1.0}));
  const int n = 20000;
  for (int i = 0; i <= n; ++i) {
    const double t = 2 * M_PI * i / n;
    integ.add(t, vec({std::sin(t)}), vec({std::cos(t)}));
  }
  const WearMetrics m = integ.finish();
  EXPECT_NEAR(m.W[0], 2.0, 1e-6);
  EXPECT_NEAR(m.energy, 1.0, 1e-6);
  EXPECT_NEAR(m.rms_tau[0], 1.0 / std::sqrt(2.0), 1e-8);
  // trapezoid rule on uneven times: the same integral
  WearIntegrator uneven(vec({1.0}), vec({1.0}));
  for (int i = 0; i <= n; ++i) {
    const double u = static_cast<double>(i) / n;
    const double t = 2 * M_PI * (u + 0.05 * std::sin(2 * M_PI * u) / (2 * M_PI));
    uneven.add(t, vec({std::sin(t)}), vec({std::cos(t)}));
  }
  EXPECT_NEAR(uneven.finish().W[0], 2.0, 1e-6);
}

TEST(Wear, SummaryIsMeanPopulationDeviationAndRms) {
  double A, sigma, ff;
  summarise_wear(vec({1.0, 2.0, 3.0}), A, sigma, ff);
  EXPECT_DOUBLE_EQ(A, 2.0);
  EXPECT_NEAR(sigma, std::sqrt(2.0 / 3.0), 1e-15);
  EXPECT_NEAR(ff, std::sqrt(14.0 / 3.0), 1e-15);  // the RMS of w
  summarise_wear(vec({0.5, 0.5}), A, sigma, ff);
  EXPECT_DOUBLE_EQ(sigma, 0.0);
  EXPECT_DOUBLE_EQ(ff, 0.5);
  EXPECT_DOUBLE_EQ(improvement_pct(0.5, 2.0), 75.0);
  EXPECT_DOUBLE_EQ(improvement_pct(0.03, 0.04), 25.0);
}

TEST(Wear, ATaskCombinesWeightedWorkBeforeNormalising) {
  WearMetrics a, b;
  a.W = vec({1.0, 2.0});
  b.W = vec({3.0, 0.0});
  const WearMetrics m = combine_work({&a, &b}, {2.0, 1.0}, vec({1.0, 2.0}), vec({1.0, 1.0}));
  EXPECT_DOUBLE_EQ(m.W[0], 5.0);
  EXPECT_DOUBLE_EQ(m.W[1], 4.0);
  EXPECT_DOUBLE_EQ(m.w[1], 2.0);
  EXPECT_DOUBLE_EQ(m.A, 3.5);
  EXPECT_NEAR(m.ff, std::sqrt((25.0 + 4.0) / 2.0), 1e-15);
}

}  // namespace
}  // namespace wearplace
