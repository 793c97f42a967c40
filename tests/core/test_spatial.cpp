#include "core/spatial.hpp"

#include <gtest/gtest.h>

namespace wearplace {
namespace {

TEST(Spatial, RpyIsFixedAxisXYZ) {
  // URDF convention: roll about x first, then pitch about y, then yaw about z, all fixed axes
  const Matrix3 R = rotation_from_rpy(0.0, 0.0, M_PI / 2);
  EXPECT_TRUE((R * Vector3::UnitX()).isApprox(Vector3::UnitY(), 1e-15));
  const Matrix3 R2 = rotation_from_rpy(M_PI / 2, 0.0, M_PI / 2);
  // y -> (roll) z -> (yaw) z
  EXPECT_TRUE((R2 * Vector3::UnitY()).isApprox(Vector3::UnitZ(), 1e-15));
}

TEST(Spatial, WrapToPiKeepsTheHalfOpenRange) {
  EXPECT_DOUBLE_EQ(wrap_to_pi(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrap_to_pi(-M_PI), M_PI);
  EXPECT_NEAR(wrap_to_pi(3 * M_PI / 2), -M_PI / 2, 1e-15);
  EXPECT_NEAR(wrap_to_pi(-7.0), -7.0 + 2 * M_PI, 1e-15);
  EXPECT_NEAR(wrap_to_pi(20.0), 20.0 - 6 * M_PI, 1e-14);
  EXPECT_EQ(wrap_to_pi(0.5), 0.5);
}

TEST(Spatial, CombinedMassPropertiesMatchPointMassesByHand) {
  // two 1 kg point masses at x = +-1: COM at 0, Iyy = Izz = 2, Ixx = 0
  const MassProperties a{1.0, Vector3(1, 0, 0), Matrix3::Zero()};
  const MassProperties b{1.0, Vector3(-1, 0, 0), Matrix3::Zero()};
  const MassProperties c = a.combined_with(b);
  EXPECT_DOUBLE_EQ(c.mass, 2.0);
  EXPECT_TRUE(c.p_BoBcm.isZero(1e-15));
  EXPECT_TRUE(c.I_Bcm.isApprox(Vector3(0, 2, 2).asDiagonal().toDenseMatrix(), 1e-15));
  // moved by 0.5 along z: inertia about the origin grows by m d^2 off-axis
  const MassProperties d = c.expressed_in(make_pose(Vector3(0, 0, 0.5)));
  EXPECT_NEAR(d.inertia_about_origin()(0, 0), 0.5, 1e-15);
  EXPECT_NEAR(d.inertia_about_origin()(1, 1), 2.5, 1e-15);
}

TEST(Spatial, RotationAboutAnAxisIsEigensAngleAxis) {
  for (int i = 0; i < 100; ++i) {
    const Vector3 k = Vector3(std::sin(i * 1.3), std::cos(i * 0.7), std::sin(i * 0.11) + 0.2).normalized();
    const double angle = -7.0 + 0.14 * i;
    EXPECT_LT((rotation_about(k, angle) - Eigen::AngleAxisd(angle, k).toRotationMatrix()).norm(), 1e-14) << i;
  }
}

}  // namespace
}  // namespace wearplace
