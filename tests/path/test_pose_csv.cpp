#include "path/pose_csv.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "path_test_support.hpp"

namespace wearplace {
namespace {

TEST(PoseCsv, RoundTripGivesThePosesAndVelocitiesWithinTheDocumentedAccuracy) {
  for (const std::string letter : {"A", "B", "D", "E"}) {
    const TimedPath path = testing::example_path(letter, 0.2);
    const double dt = 0.008;
    const std::vector<PathSample> original = path.sample(dt);
    testing::TempDir dir("csv");
    {
      std::ofstream out(dir.file("poses.csv"));
      write_samples_csv(original, out);
    }
    const std::vector<PathSample> imported = import_pose_csv(dir.file("poses.csv"));
    ASSERT_EQ(imported.size(), original.size());
    const std::vector<double> breaks = path.breakpoints();
    for (std::size_t i = 0; i < original.size(); ++i) {
      EXPECT_EQ(imported[i].t, original[i].t);
      EXPECT_EQ(imported[i].p, original[i].p);  // 17 digits: exact
      EXPECT_LT(imported[i].q.angularDistance(original[i].q), 1e-12);
      const double t = original[i].t;
      const double dv = (imported[i].v - original[i].v).norm();
      const double dw = (imported[i].w - original[i].w).norm();
      if (testing::distance_to_breakpoint(breaks, t) > 2.5 * dt && i > 0 && i + 1 < original.size()) {
        // the documented accuracy: |x'''| dt^2 / 6, with the jerk and the rate of alpha of the analytic path
        double jerk = 0.0, alpha_rate = 0.0;
        for (double u = t - dt; u <= t + dt; u += dt / 8) {
          const PathSample m = path.at(u - 1e-4), p = path.at(u + 1e-4);
          jerk = std::max(jerk, (p.a - m.a).norm() / 2e-4);
          alpha_rate = std::max(alpha_rate, (p.alpha - m.alpha).norm() / 2e-4);
        }
        EXPECT_LE(dv, 1.5 * jerk * dt * dt / 6 + 1e-9) << letter << " t " << t;
        EXPECT_LE(dw, 1.5 * alpha_rate * dt * dt / 6 + 1e-9) << letter << " t " << t;
      } else {
        // within a step or two of an acceleration jump: O(a dt), a <= 2 m/s^2 here
        EXPECT_LT(dv, 2.0 * 2.0 * dt) << letter << " t " << t;
      }
    }
  }
}

TEST(PoseCsv, RollPitchYawVariant) {
  testing::TempDir dir("rpy");
  testing::write_text(dir.file("rpy.csv"), "t,x,y,z,roll_deg,pitch_deg,yaw_deg\n0,0,0,0,180,0,0\n0.1,0.01,0,0,180,0,10\n0.2,0.02,0,0,180,0,20\n");
  const std::vector<PathSample> s = import_pose_csv(dir.file("rpy.csv"));
  ASSERT_EQ(s.size(), 3u);
  EXPECT_NEAR(s[1].v.x(), 0.1, 1e-12);
  // yaw turns 100 deg/s about cell z
  EXPECT_NEAR(s[1].w.z(), 100 * M_PI / 180, 1e-9);
  EXPECT_TRUE(s[0].q.toRotationMatrix().isApprox(rotation_from_rpy(M_PI, 0, 0), 1e-12));
}

TEST(PoseCsv, BadInputNamesTheRow) {
  testing::TempDir dir("badcsv");
  testing::write_text(dir.file("t.csv"), "t,x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,0,1\n0.1,0,0,0,0,0,0,1\n0.1,0,0,0,0,0,0,1\n");
  try {
    import_pose_csv(dir.file("t.csv"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir.file("t.csv") + ":4: 't': time 0.1 does not increase"), std::string::npos) << e.what();
  }
  testing::write_text(dir.file("n.csv"), "t,x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,0,1\n0.1,0,nan,0,0,0,0,1\n");
  EXPECT_THROW(import_pose_csv(dir.file("n.csv")), InputError);
  testing::write_text(dir.file("c.csv"), "t,x,y,z\n0,0,0,0\n");
  try {
    import_pose_csv(dir.file("c.csv"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing column 'roll_deg'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wearplace
