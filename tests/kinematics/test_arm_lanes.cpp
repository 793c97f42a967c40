#include "kinematics/arm_lanes.hpp"

#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/simd.hpp"
#include "test_arms.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::RandomStates;

// one state's inputs and its evaluation
struct State {
  Vector6 q, c, s;
  KinematicsData data;
  ArmEvaluation eval;
  explicit State(const RobotModel& model) : data(model) {}
};

void set_angles(State& st, const VectorX& q) {
  st.q = q;
  for (int j = 0; j < 6; ++j) {
    st.c[j] = std::cos(q[j]);
    st.s[j] = std::sin(q[j]);
  }
}

void evaluate(const ArmTarget& target, std::vector<State>& states, std::size_t first, std::size_t count, bool accelerations = true) {
  std::vector<const Vector6*> c, s;
  std::vector<ArmEvaluation*> out;
  for (std::size_t i = first; i < first + count; ++i) {
    states[i].eval.data = &states[i].data;  // (the vector may have moved them)
    c.push_back(&states[i].c);
    s.push_back(&states[i].s);
    out.push_back(&states[i].eval);
  }
  ArmLanes arms(states[first].data);
  arms.set_target(target);
  arms.evaluate(c.data(), s.data(), out.data(), static_cast<int>(count), accelerations);
}

// 11 random states, twice over (every fourth with q5 near pi: its blocks fail and invert6 finishes it)
std::pair<std::vector<State>, std::vector<State>> twin_states(const RobotModel& model, RandomStates& random) {
  std::pair<std::vector<State>, std::vector<State>> out;
  for (int i = 0; i < 11; ++i) {
    out.first.emplace_back(model);
    out.second.emplace_back(model);
    VectorX q = random.uniform(6, M_PI);
    if (i % 4 == 1) q[4] = M_PI - 0.02;
    set_angles(out.first.back(), q);
    set_angles(out.second.back(), q);
  }
  return out;
}

bool same_bits(const double* a, const double* b, std::size_t n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }

// the poses, S^-1, the Newton step, the rates and the scalars of a and b have the same bits
void expect_same_bits(const State& a, const State& b, const std::string& where) {
  for (int body = 1; body <= 6; ++body) EXPECT_TRUE(same_bits(a.data.X_RB[body].data(), b.data.X_RB[body].data(), 16)) << where;
  EXPECT_TRUE(same_bits(a.data.X_RTip.data(), b.data.X_RTip.data(), 16)) << where;
  EXPECT_EQ(a.eval.invertible, b.eval.invertible) << where;
  EXPECT_TRUE(same_bits(a.eval.S_inv.data(), b.eval.S_inv.data(), 36)) << where;
  EXPECT_TRUE(same_bits(a.eval.residual.data(), b.eval.residual.data(), 6)) << where;
  EXPECT_TRUE(same_bits(a.eval.newton.data(), b.eval.newton.data(), 6)) << where;
  EXPECT_TRUE(same_bits(a.eval.rates.data(), b.eval.rates.data(), 6)) << where;
  EXPECT_TRUE(same_bits(&a.eval.newton_size, &b.eval.newton_size, 1)) << where;
  EXPECT_TRUE(same_bits(&a.eval.inv_sq_norm, &b.eval.inv_sq_norm, 1)) << where;
}

ArmTarget some_target(RandomStates& random, double reach) {
  ArmTarget t;
  const VectorX r = random.uniform(9, 1.0);
  t.R_tip = rotation_from_rpy(3 * r[0], 3 * r[1], 3 * r[2]);
  t.p_tcp = Vector3(r[3], r[4], 0.3 + 0.2 * r[5]) * 0.4;
  t.p_TipTcp = Vector3(0.01, -0.02, 0.08);
  t.inv_reach = 1.0 / reach;
  const VectorX v = random.uniform(6, 0.5);
  t.V_scaled = v;
  t.V_scaled.head<3>() *= t.inv_reach;
  t.A = random.uniform(6, 2.0);
  return t;
}

TEST(ArmLanes, TakeArmsWhoseJointFramesAreTurnedByQuarterTurnsOnly) {
  EXPECT_TRUE(ArmLanes::supports(KinematicsData(testing::ur3_arm().model)));
  // these write pi/2 to 12 digits: a cosine of 5e-12 is not a quarter turn (KinematicsData::AxisMap)
  for (const char* urdf : {"tests/data/ur5_kinematics.urdf", "tests/data/ur10_kinematics.urdf"})
    EXPECT_FALSE(ArmLanes::supports(KinematicsData(load_robot(testing::source_path(urdf))))) << urdf;
  // a calibrated UR: its joint frames are turned by small angles, not quarter turns
  EXPECT_FALSE(ArmLanes::supports(KinematicsData(load_robot(testing::source_path("tests/data/ur3_calibrated_kinematics.urdf")))));
  EXPECT_FALSE(ArmLanes::supports(KinematicsData(testing::tilted_arm().model)));
}

TEST(ArmLanes, AgreeWithTheForwardKinematicsTheJacobianAndEigensInverse) {
  // every output against an independent computation: our scalar forward kinematics (the same
  // arithmetic: bit for bit), the Jacobian to rounding, S^-1, the Newton step and the rates against
  // Eigen's inverse; q5 = 0.03 among them (near the wrist singularity, where the wrist block is too
  // close to singular for the blocks and invert6 takes over)
  const testing::Arm arm = testing::ur3_arm();
  const double reach = 0.5;
  RandomStates random(5);
  KinematicsData reference(arm.model);
  Jacobian J(6, 6);
  int checked = 0, wrist = 0;
  for (int round = 0; round < 60; ++round) {
    const ArmTarget target = some_target(random, reach);
    std::vector<State> states;
    for (int i = 0; i < 7; ++i) {
      states.emplace_back(arm.model);
      VectorX q = random.uniform(6, M_PI);
      if (i == 3) q[4] = 0.03;
      set_angles(states.back(), q);
    }
    evaluate(target, states, 0, states.size());
    for (std::size_t i = 0; i < states.size(); ++i) {
      State& st = states[i];
      const ArmEvaluation& e = st.eval;
      calc_forward_kinematics(arm.model, VectorX(st.q), VectorX(st.c), VectorX(st.s), reference);
      for (int b = 1; b <= 6; ++b)
        ASSERT_TRUE(same_bits(st.data.X_RB[b].matrix().data(), reference.X_RB[b].matrix().data(), 16)) << round << " " << i << " body " << b;
      ASSERT_TRUE(same_bits(st.data.X_RTip.matrix().data(), reference.X_RTip.matrix().data(), 16)) << round << " " << i;
      calc_tip_jacobian(arm.model, reference, target.p_TipTcp, J);
      // arm_jacobian makes it from the poses (calc_tip_jacobian itself): the test of the poses above
      EXPECT_TRUE(same_bits(arm_jacobian(st.eval, target.p_TipTcp).data(), Matrix6(J).data(), 36)) << round << " " << i;
      Matrix6 S = J;
      S.topRows<3>() *= target.inv_reach;
      const Vector3 tcp = reference.X_RTip * target.p_TipTcp;
      Vector6 residual;
      residual.head<3>() = (target.p_tcp - tcp) * target.inv_reach;
      const Matrix3 R = target.R_tip * reference.X_RTip.linear().transpose();
      residual.tail<3>() = 0.5 * Vector3(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
      EXPECT_LT((e.residual - residual).cwiseAbs().maxCoeff(), 1e-14) << round << " " << i;
      if (calc_singularity_measure(J, reach) < 1e-4) continue;
      if (std::abs(st.s[4]) < 0.05) ++wrist;
      ASSERT_TRUE(e.invertible) << round << " " << i;
      const Matrix6 eigen = S.inverse();
      const double scale = eigen.norm();
      EXPECT_LT((e.S_inv - eigen).norm() / scale, 1e-12) << round << " " << i;
      EXPECT_NEAR(e.inv_sq_norm, eigen.squaredNorm(), 1e-11 * eigen.squaredNorm()) << round << " " << i;
      const Vector6 newton = eigen * residual, rates = eigen * target.V_scaled;
      EXPECT_LT((e.newton - newton).norm(), 1e-12 * scale * residual.norm() + 1e-300) << round << " " << i;
      EXPECT_DOUBLE_EQ(e.newton_size, e.newton.cwiseAbs().maxCoeff()) << round << " " << i;
      EXPECT_LT((e.rates - rates).norm(), 1e-12 * scale * target.V_scaled.norm()) << round << " " << i;
      // q'' = J^-1 (A - Jdot qdot) with the bias acceleration of calc_tip_bias_acceleration
      Vector6 x = target.A - calc_tip_bias_acceleration(reference, rates, target.p_TipTcp);
      x.head<3>() *= target.inv_reach;
      const Vector6 accelerations = eigen * x;
      EXPECT_LT((e.accelerations - accelerations).norm(), 1e-11 * scale * (x.norm() + 1.0)) << round << " " << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);
  EXPECT_GE(wrist, 60);  // every q5 = 0.03 state (invert6's Gauss-Jordan) was checked
}

TEST(ArmLanes, GiveEachStateTheSameBitsAloneAndInLanesOfFour) {
  // 11 states: two batches of four and one of three (padded), against each alone; one in each batch
  // near the wrist singularity, whose blocks fail and which invert6 finishes. The four lanes with
  // AVX2 (where this CPU has it) and in SSE2 pairs.
  const testing::Arm arm = testing::ur3_arm();
  if (!simd::cpu_has_avx2()) std::fprintf(stderr, "NOTE: this CPU has no AVX2; only the SSE2 pairs are checked against single states\n");
  RandomStates random(9);
  for (int round = 0; round < 40; ++round) {
    const bool baseline = round % 2 == 1;
    if (baseline) simd::set_isa(simd::Isa::kBaseline);
    const ArmTarget target = some_target(random, 0.6);
    auto [together, alone] = twin_states(arm.model, random);
    evaluate(target, together, 0, together.size());
    simd::set_isa(simd::Isa::kBest);
    for (std::size_t i = 0; i < alone.size(); ++i) evaluate(target, alone, i, 1);
    for (std::size_t i = 0; i < alone.size(); ++i) {
      const std::string where = fmt::format("round {}, state {}", round, i);
      EXPECT_TRUE(same_bits(arm_jacobian(alone[i].eval, target.p_TipTcp).data(), arm_jacobian(together[i].eval, target.p_TipTcp).data(), 36));
      expect_same_bits(alone[i], together[i], where);
      EXPECT_TRUE(same_bits(alone[i].eval.accelerations.data(), together[i].eval.accelerations.data(), 6)) << where;
    }
  }
}

TEST(ArmLanes, WithoutAccelerationsEveryOtherResultHasTheSameBits) {
  // the tracker asks for no accelerations where it will extrapolate q'': the rest must not change, and
  // the accelerations are left as they were (a lane that invert6 finishes makes them anyway)
  const testing::Arm arm = testing::ur3_arm();
  RandomStates random(31);
  int kept = 0;
  for (int round = 0; round < 20; ++round) {
    if (round % 2 == 1) simd::set_isa(simd::Isa::kBaseline);
    const ArmTarget target = some_target(random, 0.6);
    auto [with, without] = twin_states(arm.model, random);
    for (State& st : without) st.eval.accelerations.setConstant(12345.0);
    evaluate(target, with, 0, with.size());
    evaluate(target, without, 0, without.size(), false);
    simd::set_isa(simd::Isa::kBest);
    for (std::size_t i = 0; i < with.size(); ++i) {
      const std::string where = fmt::format("round {}, state {}", round, i);
      expect_same_bits(with[i], without[i], where);
      const ArmEvaluation &a = with[i].eval, &b = without[i].eval;
      const bool untouched = (b.accelerations.array() == 12345.0).all();
      EXPECT_TRUE(untouched || same_bits(a.accelerations.data(), b.accelerations.data(), 6)) << where;
      kept += untouched;
    }
  }
  EXPECT_GT(kept, 100);  // most lanes skipped the accelerations
}

}  // namespace
}  // namespace wearplace
