#include "kinematics/joint_rates.hpp"

#include <gtest/gtest.h>

#include "test_arms.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::RandomStates;

TEST(JointRates, BiasAccelerationMatchesTheDerivativeOfJacobianTimesSpeed) {
  // Jdot qdot = d/dt (J(q(t)) qdot) at qddot = 0: centred differences along q + qdot t
  for (const testing::Arm& arm : {testing::ur3_arm(), testing::tilted_arm()}) {
    const int n = arm.model.dof();
    const Vector3 p_TipP(0.02, -0.03, 0.1);
    KinematicsData data(arm.model);
    Jacobian Jp(6, n), Jm(6, n);
    RandomStates random(31);
    for (int s = 0; s < 50; ++s) {
      const VectorX q = random.uniform(n, M_PI), qd = random.uniform(n, 2.0);
      const double h = 1e-6;
      calc_forward_kinematics(arm.model, q + h * qd, data);
      calc_tip_jacobian(arm.model, data, p_TipP, Jp);
      calc_forward_kinematics(arm.model, q - h * qd, data);
      calc_tip_jacobian(arm.model, data, p_TipP, Jm);
      const Vector6 fd = (Jp - Jm) * qd / (2 * h);
      calc_forward_kinematics(arm.model, q, data);
      const Vector6 bias = calc_tip_bias_acceleration(arm.model, data, qd, p_TipP);
      EXPECT_LT((bias - fd).norm(), 1e-6 * std::max(1.0, fd.norm())) << arm.model.name << " sample " << s;
    }
  }
}

TEST(JointRates, RatesReproduceTheTwistAndAcceleration) {
  // choose q, qd, qdd; make V = J qd and A = J qdd + Jdot qd; recover qd and qdd
  const testing::Arm arm = testing::ur3_arm();
  KinematicsData data(arm.model);
  Jacobian J(6, 6);
  RandomStates random(37);
  for (int s = 0; s < 100; ++s) {
    const VectorX q = random.uniform(6, M_PI), qd = random.uniform(6, 2.0), qdd = random.uniform(6, 5.0);
    calc_forward_kinematics(arm.model, q, data);
    calc_tip_jacobian(arm.model, data, Vector3::Zero(), J);
    if (calc_singularity_measure(J, 0.5) < 0.02) continue;
    const Vector6 V = J * qd;
    const Vector6 A = J * qdd + calc_tip_bias_acceleration(arm.model, data, qd, Vector3::Zero());
    VectorX qd_out(6), qdd_out(6);
    ASSERT_TRUE(calc_joint_rates(arm.model, data, Vector3::Zero(), V, A, qd_out, qdd_out));
    EXPECT_LT((qd_out - qd).norm(), 1e-9);
    EXPECT_LT((qdd_out - qdd).norm(), 1e-8);
  }
}

TEST(JointRates, Invert6AgreesWithEigenAndRefusesASingularMatrix) {
  RandomStates random(5);
  for (int s = 0; s < 200; ++s) {
    Matrix6 A;
    for (int c = 0; c < 6; ++c) A.col(c) = random.uniform(6, 1.0);
    if (s % 3 == 0) A.row(s % 6).setZero(), A(s % 6, (s + 1) % 6) = 1e-3;  // a small pivot, to be swapped
    Matrix6 inv;
    ASSERT_TRUE(invert6(A, inv));
    const Matrix6 eigen = A.inverse();
    EXPECT_LT((inv - eigen).norm() / eigen.norm(), 1e-11) << s;
    EXPECT_LT((A * inv - Matrix6::Identity()).norm(), 1e-10 * eigen.norm()) << s;
  }
  Matrix6 singular = Matrix6::Identity();
  singular.col(4) = singular.col(2);
  Matrix6 inv;
  EXPECT_FALSE(invert6(singular, inv));
}

TEST(JointRates, Invert6OfArmJacobiansAgreesWithEigenOnBothSidesOfTheWristBlocksThreshold) {
  // invert6 pivots on the wrist block (the angular rows of joints 4 to 6) while its columns are far
  // from dependent (the UR: |sin q5| >= 0.05) and eliminates with partial pivoting elsewhere: both
  // must give the inverse, for the scaled Jacobians the tracker inverts
  for (const testing::Arm& arm : {testing::ur3_arm(), testing::tilted_arm()}) {
    if (arm.model.dof() != 6) continue;
    KinematicsData data(arm.model);
    Jacobian J(6, 6);
    RandomStates random(43);
    int checked = 0;
    for (int s = 0; s < 300; ++s) {
      VectorX q = random.uniform(6, M_PI);
      if (s % 3 == 1) q[4] = (s % 2 ? 1 : -1) * 0.049;  // just inside the elimination side
      if (s % 3 == 2) q[4] = (s % 2 ? 1 : -1) * 0.051;  // just inside the block side
      calc_forward_kinematics(arm.model, q, data);
      calc_tip_jacobian(arm.model, data, Vector3(0.0, 0.0, 0.1), J);
      Matrix6 S = J;
      S.topRows<3>() /= 0.5;
      if (calc_singularity_measure(J, 0.5) < 1e-3) continue;
      Matrix6 inv;
      ASSERT_TRUE(invert6(S, inv)) << arm.model.name << " sample " << s;
      const Matrix6 eigen = S.inverse();
      EXPECT_LT((inv - eigen).norm() / eigen.norm(), 1e-11) << arm.model.name << " sample " << s;
      EXPECT_LT((S * inv - Matrix6::Identity()).norm(), 1e-11 * eigen.norm()) << arm.model.name << " sample " << s;
      ++checked;
    }
    EXPECT_GT(checked, 250) << arm.model.name;
  }
}

TEST(JointRates, Invert6TakesTheSharedAxisOfTheUrsParallelJointsAndAgreesWithTheGeneralBlocks) {
  // the UR's joints 2, 3 and 4 turn about parallel axes: their angular columns are one vector, bit for
  // bit, and invert6 then leaves out a third of its block products. Its inverse must be Eigen's, and
  // that of the general block form (reached by moving one entry by an ulp)
  const testing::Arm arm = testing::ur3_arm();
  KinematicsData data(arm.model);
  Jacobian J(6, 6);
  RandomStates random(11);
  int checked = 0;
  for (int s = 0; s < 300; ++s) {
    const VectorX q = random.uniform(6, M_PI);
    calc_forward_kinematics(arm.model, q, data);
    calc_tip_jacobian(arm.model, data, Vector3(0.0, 0.0, 0.1), J);
    Matrix6 S = J;
    S.topRows<3>() /= 0.5;
    const bool shared_axis = S.block<3, 1>(3, 1) == S.block<3, 1>(3, 3) && S.block<3, 1>(3, 2) == S.block<3, 1>(3, 3);
    ASSERT_TRUE(shared_axis) << s;
    if (calc_singularity_measure(J, 0.5) < 1e-3 || std::abs(std::sin(q[4])) < 0.06) continue;
    Matrix6 shared, general;
    ASSERT_TRUE(invert6(S, shared)) << s;
    Matrix6 nudged = S;
    nudged(4, 2) = std::nextafter(nudged(4, 2), 2.0);
    ASSERT_TRUE(invert6(nudged, general)) << s;
    const Matrix6 eigen = S.inverse();
    EXPECT_LT((shared - eigen).norm() / eigen.norm(), 1e-12) << s;
    EXPECT_LT((shared - general).norm() / eigen.norm(), 1e-12) << s;
    EXPECT_LT((S * shared - Matrix6::Identity()).norm(), 1e-12 * eigen.norm()) << s;
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

// The UR3's Jacobian at q, scaled (linear rows / reach), and the scaled one's inverse
struct Scaled {
  Matrix6 J, S, S_inv;
  bool invertible = false;
};
struct ScaledUr3 {
  testing::Arm arm = testing::ur3_arm();
  double reach = 0.5;
  KinematicsData data{arm.model};
  Scaled at(const VectorX& q) {
    Jacobian J(6, 6);
    calc_forward_kinematics(arm.model, q, data);
    calc_tip_jacobian(arm.model, data, Vector3::Zero(), J);
    Scaled out;
    out.J = J;
    out.S = out.J;
    out.S.topRows<3>() *= 1.0 / reach;
    out.invertible = invert6(out.S, out.S_inv);
    return out;
  }
};

TEST(JointRates, SingularityBoundsHoldEverywhereAndAreTightNearTheWristSingularity) {
  // lower <= the eigen solve's measure <= upper at random poses; within 1e-5 of each other where q5
  // is near 0 (one singular value far below the others); a few steps along a path from the last vector
  ScaledUr3 ur3;
  RandomStates random(41);
  int tight = 0, near = 0;
  for (int s = 0; s < 400; ++s) {
    VectorX q = random.uniform(6, M_PI);
    const bool near_wrist = s % 2 == 0;
    if (near_wrist) q[4] = 0.02 + 0.04 * std::abs(random.uniform(1, 1.0)[0]);
    const VectorX qd = random.uniform(6, 1.0);
    Vector6 v;
    for (int step = 0; step < 5; ++step) {
      const VectorX q_k = q + 1e-3 * step * qd;
      const Scaled m = ur3.at(q_k);
      const double exact = calc_singularity_measure(m.J, ur3.reach);
      ASSERT_TRUE(m.invertible);
      if (exact < 1e-3) continue;
      const MeasureBounds b = bound_singularity_measure(m.S_inv, m.S_inv.squaredNorm(), v, step == 0);
      EXPECT_LE(b.lower, exact) << "pose " << s << " step " << step;
      EXPECT_GE(b.upper, exact) << "pose " << s << " step " << step;
      if (near_wrist && step > 0) {
        ++near;
        if (b.upper - b.lower < 1e-5 * exact) ++tight;
      }
    }
  }
  EXPECT_GT(near, 600);
  EXPECT_GT(tight, near * 9 / 10) << tight << " of " << near;
}

TEST(JointRates, SingularityMinimumIsTheLeastMeasureOfAPathWithFewSolves) {
  // smooth joint paths that pass near the wrist singularity and away from it: the least measure equals
  // the least of the eigen solves at every sample (the same numbers), with far fewer solves
  ScaledUr3 ur3;
  RandomStates random(43);
  long samples = 0, solves = 0;
  for (int path = 0; path < 40; ++path) {
    const VectorX q0 = random.uniform(6, M_PI), amplitude = random.uniform(6, 0.6);
    SingularityMinimum least;
    least.reset(ur3.reach);
    Vector6 v;
    double brute = 1e300;
    for (int k = 0; k < 400; ++k) {
      VectorX q = q0;
      for (int j = 0; j < 6; ++j) q[j] += amplitude[j] * std::sin(0.01 * k * (j + 1));
      if (path % 2 == 0) q[4] = 0.3 * std::sin(0.01 * k);  // through q5 = 0 and back
      const Scaled m = ur3.at(q);
      const double exact = calc_singularity_measure(m.J, ur3.reach);
      if (!m.invertible || exact < 1e-3) {
        least.add_exact(exact);  // as the tracker does where the bounds are not used
      } else {
        least.add(m.J, bound_singularity_measure(m.S_inv, m.S_inv.squaredNorm(), v, k == 0));
      }
      brute = std::min(brute, exact);
      if (k % 100 == 99) {
        EXPECT_EQ(least.value(), brute) << "path " << path << " sample " << k;
      }
      ++samples;
    }
    EXPECT_EQ(least.value(), brute) << "path " << path;
    solves += least.solves();
  }
  EXPECT_LT(solves, samples / 20) << solves << " solves for " << samples << " samples";
}

TEST(JointRates, SingularityMeasureIsZeroAtTheWristSingularity) {
  const testing::Arm arm = testing::ur3_arm();
  KinematicsData data(arm.model);
  Jacobian J(6, 6);
  VectorX q(6);
  q << 0.2, -1.0, 1.2, -0.5, 0.0, 0.3;  // q5 = 0: axes 4 and 6 line up
  calc_forward_kinematics(arm.model, q, data);
  calc_tip_jacobian(arm.model, data, Vector3::Zero(), J);
  EXPECT_LT(calc_singularity_measure(J, 0.5), 1e-7);  // sqrt of a rounded eigenvalue: ~sqrt(eps)
  q[4] = 0.5;
  calc_forward_kinematics(arm.model, q, data);
  calc_tip_jacobian(arm.model, data, Vector3::Zero(), J);
  EXPECT_GT(calc_singularity_measure(J, 0.5), 0.01);
}

}  // namespace
}  // namespace wearplace
