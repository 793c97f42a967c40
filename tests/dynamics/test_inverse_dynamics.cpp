#include "dynamics/inverse_dynamics.hpp"

#include <filesystem>
#include <map>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "kinematics/forward_kinematics.hpp"
#include "oracles/kdl_oracle.hpp"
#include "oracles/mujoco_oracle.hpp"
#include "robot/urdf_loader.hpp"
#include "support/allocation_counter.hpp"
#include "test_arms.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::KdlOracle;
using testing::RandomStates;
using testing::relative_error;

using testing::Arm;
using testing::joint_names;
using testing::tilted_arm;
using testing::ur3_arm;

VectorX tau_of(const DynamicsModel& model, const VectorX& q, const VectorX& qd, const VectorX& qdd,
               const Wrench& w = {}) {
  DynamicsData data(model);
  VectorX tau(model.dof());
  calc_inverse_dynamics(model, data, q, qd, qdd, tau, w);
  return tau;
}

// worst relative difference (floor 1e-3 N m) to KDL over `count` seeded random states
double worst_difference_to_kdl(const DynamicsModel& model, const KdlOracle& kdl, const Vector3& gravity, unsigned seed,
                               int count) {
  const int n = model.dof();
  DynamicsData data(model);
  VectorX tau(n);
  RandomStates random(seed);
  double worst = 0.0;
  for (int s = 0; s < count; ++s) {
    const VectorX q = random.uniform(n, M_PI), qd = random.uniform(n, 3.0), qdd = random.uniform(n, 10.0);
    calc_inverse_dynamics(model, data, q, qd, qdd, tau);
    worst = std::max(worst, relative_error(tau, kdl.inverse_dynamics(q, qd, qdd, gravity), 1e-3));
  }
  return worst;
}

// ---- hand-derived values (docs/ur3.md) ---------------------------------------------

TEST(InverseDynamics, Ur3HandDerivedValues) {
  const RobotModel ur3 = load_robot("ur3");
  const VectorX zero = VectorX::Zero(6);
  const DynamicsModel bare(ur3);
  VectorX expected(6);
  expected << 0, -17.5828, -6.0972, 0, 0, 0;
  EXPECT_LT((tau_of(bare, zero, zero, zero) - expected).cwiseAbs().maxCoeff(), 5e-5);

  DynamicsOptions with_payload;
  with_payload.payload.mass = 3.0;
  const VectorX tau_payload = tau_of(DynamicsModel(ur3, with_payload), zero, zero, zero);
  EXPECT_NEAR(tau_payload[1], -31.0293, 5e-5);
  EXPECT_NEAR(tau_payload[2], -12.3732, 5e-5);

  VectorX up(6);
  up << 0, -M_PI / 2, 0, -M_PI / 2, 0, 0;
  EXPECT_LT(tau_of(bare, up, zero, zero).cwiseAbs().maxCoeff(), 1e-12);
}

// ---- KDL, an independent engine, on 1000 random states ---------------------------------------------

TEST(InverseDynamics, AgreesWithKdlOnRandomStates) {
  for (const Arm& arm : {ur3_arm(), tilted_arm()}) {
    const KdlOracle kdl(arm.urdf_text, joint_names(arm.model), "tool0");
    const Vector3 g(0.4, -1.3, -9.7);  // tilted gravity: a wall or tilted mount
    DynamicsOptions options;
    options.gravity_R = g;
    const double worst = worst_difference_to_kdl(DynamicsModel(arm.model, options), kdl, g, 2021, 1000);
    RecordProperty(arm.model.name + "_worst_relative_error", std::to_string(worst));
    std::printf("[ figures  ] %s: worst relative difference to KDL over 1000 states: %.3g\n", arm.model.name.c_str(),
                worst);
    EXPECT_LT(worst, 1e-9) << arm.model.name;
  }
}

// MuJoCo reads the URDF with an importer of its own (fixed links fused into their parents, each body's
// inertia kept in principal axes found by an iterative eigen solve): a second oracle that shares no
// code with KDL's or ours. On the tilted arm's rotated and fused inertias its principal axes leave a few
// 1e-9 of the torques; its gravity torques (masses and centres of mass alone) agree to rounding there,
// which places the difference in MuJoCo's inertia axes.
TEST(InverseDynamics, AgreesWithMujocoOnRandomStates) {
  struct Case {
    Arm arm;
    double tolerance;          // of the torques at random states
    double gravity_tolerance;  // of the torques at rest
  };
  for (const Case& c : {Case{ur3_arm(), 1e-12, 1e-12}, Case{tilted_arm(), 1e-8, 1e-12}}) {
    const Arm& arm = c.arm;
    const testing::MujocoOracle mujoco(arm.urdf_text, joint_names(arm.model));
    const Vector3 g(0.4, -1.3, -9.7);
    DynamicsOptions options;
    options.gravity_R = g;
    const DynamicsModel model(arm.model, options);
    DynamicsData data(model);
    const int n = model.dof();
    VectorX tau(n);
    const VectorX zero = VectorX::Zero(n);
    RandomStates random(1998);
    double worst = 0.0, worst_at_rest = 0.0;
    for (int s = 0; s < 1000; ++s) {
      const VectorX q = random.uniform(n, M_PI), qd = random.uniform(n, 3.0), qdd = random.uniform(n, 10.0);
      calc_inverse_dynamics(model, data, q, qd, qdd, tau);
      worst = std::max(worst, relative_error(tau, mujoco.inverse_dynamics(q, qd, qdd, g), 1e-3));
      calc_inverse_dynamics(model, data, q, zero, zero, tau);
      worst_at_rest = std::max(worst_at_rest, relative_error(tau, mujoco.inverse_dynamics(q, zero, zero, g), 1e-3));
    }
    std::printf("[ figures  ] %s: worst relative difference to MuJoCo over 1000 states: %.3g (at rest: %.3g)\n", arm.model.name.c_str(),
                worst, worst_at_rest);
    EXPECT_LT(worst, c.tolerance) << arm.model.name;
    EXPECT_LT(worst_at_rest, c.gravity_tolerance) << arm.model.name;
  }
}

// The drive (JointTorque::kMotor): armature and viscous friction against MuJoCo's own (dof_armature in its
// mass matrix, dof_damping as a passive force); Coulomb friction and the offset against their formula;
// the search's path terms with the armature and calc_drive_friction against the inverse dynamics, both
// engines; the gear's torque unchanged by the drives.
TEST(InverseDynamics, TheDrivesTermsAgreeWithMujocoAndThePathTerms) {
  Arm arm = ur3_arm();
  const int n = arm.model.dof();
  VectorX armature(n), viscous(n);
  for (int j = 0; j < n; ++j) {
    Drive& d = arm.model.joints[static_cast<std::size_t>(j)].drive;
    d.armature = 0.05 * (j + 1);
    d.viscous = 0.7 + 0.3 * j;
    armature[j] = d.armature;
    viscous[j] = d.viscous;
  }
  testing::MujocoOracle mujoco(arm.urdf_text, joint_names(arm.model));
  mujoco.set_drives(armature, viscous);
  const Vector3 g(0.4, -1.3, -9.7);
  DynamicsOptions gear, motor;
  gear.gravity_R = motor.gravity_R = g;
  motor.torque = JointTorque::kMotor;
  const DynamicsModel gear_model(arm.model, gear), motor_model(arm.model, motor), plain(load_robot("ur3"), gear);
  DynamicsData gear_data(gear_model), motor_data(motor_model), plain_data(plain);
  VectorX tau_gear(n), tau_motor(n), tau_plain(n);
  RandomStates random(41);
  double worst = 0.0;
  for (int s = 0; s < 500; ++s) {
    const VectorX q = random.uniform(n, M_PI), qd = random.uniform(n, 3.0), qdd = random.uniform(n, 10.0);
    calc_inverse_dynamics(motor_model, motor_data, q, qd, qdd, tau_motor);
    worst = std::max(worst, relative_error(tau_motor, mujoco.inverse_dynamics(q, qd, qdd, g), 1e-3));
    calc_inverse_dynamics(gear_model, gear_data, q, qd, qdd, tau_gear);
    calc_inverse_dynamics(plain, plain_data, q, qd, qdd, tau_plain);
    for (int j = 0; j < n; ++j) EXPECT_EQ(tau_gear[j], tau_plain[j]);  // the gear's torque: the drives change nothing
  }
  std::printf("[ figures  ] UR3 with drives: worst relative difference to MuJoCo over 500 states: %.3g\n", worst);
  EXPECT_LT(worst, 1e-12);

  // Coulomb and offset: their formula, smooth through zero speed
  Arm coulomb = ur3_arm();
  for (Joint& joint : coulomb.model.joints) joint.drive.coulomb = 2.0, joint.drive.offset = -0.25;
  const DynamicsModel cm(coulomb.model, motor);
  DynamicsData cd(cm);
  const VectorX q = VectorX::Constant(n, 0.3), qdd = VectorX::Zero(n);
  for (const double speed : {-1.0, -0.01, -0.001, 0.0, 0.002, 0.05, 2.0}) {
    const VectorX qd = VectorX::Constant(n, speed);
    calc_inverse_dynamics(cm, cd, q, qd, qdd, tau_motor);
    calc_inverse_dynamics(gear_model, gear_data, q, qd, qdd, tau_gear);
    for (int j = 0; j < n; ++j) EXPECT_NEAR(tau_motor[j] - tau_gear[j], 2.0 * std::tanh(speed / kCoulombSmoothingSpeed) - 0.25, 1e-12) << speed;
  }

  // the path terms (armature in a and b) plus the friction are the inverse dynamics, either engine
  for (const DynamicsEngine engine : {DynamicsEngine::kNewtonEuler, DynamicsEngine::kSimbody}) {
    DynamicsOptions o = motor;
    o.engine = engine;
    Arm both = ur3_arm();
    for (int j = 0; j < n; ++j) {
      Drive& d = both.model.joints[static_cast<std::size_t>(j)].drive;
      d.armature = armature[j], d.viscous = viscous[j], d.coulomb = 1.5, d.offset = 0.1;
    }
    const DynamicsModel m(both.model, o);
    DynamicsData d(m);
    VectorX a(n), b(n), gg(n), f(n);
    for (int s = 0; s < 100; ++s) {
      const VectorX q_at = random.uniform(n, M_PI), q_s = random.uniform(n, 2.0), q_ss = random.uniform(n, 5.0);
      const double sd = 0.7, sdd = -1.3;
      calc_path_dynamics_terms(m, d, q_at, q_s, q_ss, a, b, gg);
      calc_drive_friction(m, q_s * sd, f);
      calc_inverse_dynamics(m, d, q_at, q_s * sd, q_s * sdd + q_ss * sd * sd, tau_motor);
      const VectorX from_terms = a * sdd + b * sd * sd + gg + f;
      EXPECT_LT(relative_error(from_terms, tau_motor, 1e-3), 1e-11) << (engine == DynamicsEngine::kSimbody ? "Simbody" : "Newton-Euler");
    }
  }
}

TEST(InverseDynamics, ProcessWrenchAgreesWithKdlAndWithTheJacobianTranspose) {
  for (const Arm& arm : {ur3_arm(), tilted_arm()}) {
    const int n = arm.model.dof();
    const KdlOracle kdl(arm.urdf_text, joint_names(arm.model), "tool0");
    RandomStates random(5);
    const Wrench W{Vector3(12.0, -4.0, 30.0), Vector3(0.5, 1.5, -0.8)};
    // (1) at tool0 against KDL's external force on the tip segment
    const DynamicsModel at_tip(arm.model);
    // (2) at an offset TCP against -J^T W, J the Jacobian of the TCP point, W moved into the root frame
    DynamicsOptions offset;
    offset.X_TipTcp = make_pose(Vector3(0.02, -0.01, 0.15), Vector3(0.3, 0.2, -0.4));
    const DynamicsModel at_tcp(arm.model, offset);
    KinematicsData kin(arm.model);
    Jacobian J(6, n);
    for (int s = 0; s < 50; ++s) {
      const VectorX q = random.uniform(n, M_PI), qd = random.uniform(n, 2.0), qdd = random.uniform(n, 5.0);
      Eigen::Matrix<double, 6, 1> w;
      w << W.force, W.torque;
      const VectorX tau_kdl = kdl.inverse_dynamics(q, qd, qdd, Vector3(0, 0, -9.81), w);
      EXPECT_LT(relative_error(tau_of(at_tip, q, qd, qdd, W), tau_kdl, 1e-3), 1e-9) << arm.model.name;

      calc_forward_kinematics(arm.model, q, kin);
      const Pose X_RTcp = kin.X_RTip * offset.X_TipTcp;
      calc_tip_jacobian(arm.model, kin, offset.X_TipTcp.translation(), J);
      Eigen::Matrix<double, 6, 1> W_R;
      W_R << X_RTcp.linear() * W.force, X_RTcp.linear() * W.torque;
      const VectorX expected = tau_of(at_tcp, q, qd, qdd) - J.transpose() * W_R;
      EXPECT_LT(relative_error(tau_of(at_tcp, q, qd, qdd, W), expected, 1e-3), 1e-10) << arm.model.name;
    }
  }
}

// a s_ddot + b s_dot^2 + g (+ the wrench term) is the inverse dynamics of qd = q_s s_dot,
// qdd = q_s s_ddot + q_ss s_dot^2, for any timing: one set of terms serves every speed of a path
TEST(InverseDynamics, PathTermsGiveTheTorquesOfEveryTiming) {
  for (const Arm& arm : {ur3_arm(), tilted_arm()}) {
    const int n = arm.model.dof();
    DynamicsOptions options;
    options.X_TipTcp = make_pose(Vector3(0.02, -0.01, 0.15), Vector3(0.3, 0.2, -0.4));
    options.payload.mass = 1.2;
    options.payload.p_TipCom = Vector3(0.01, 0.0, 0.05);
    options.gravity_R = Vector3(1.0, -2.0, -9.0);
    const DynamicsModel model(arm.model, options);
    DynamicsData data(model);
    RandomStates random(11);
    const Wrench W{Vector3(12.0, -4.0, 30.0), Vector3(0.5, 1.5, -0.8)};
    VectorX a(n), b(n), g(n), w(n);
    double worst = 0.0;
    for (int s = 0; s < 50; ++s) {
      const VectorX q = random.uniform(n, M_PI), q_s = random.uniform(n, 20.0), q_ss = random.uniform(n, 200.0);
      // without a (every timing at s_ddot = 0): the same b and g, a zero
      VectorX a0 = VectorX::Constant(n, 1.0), b0(n), g0(n);
      calc_path_dynamics_terms(model, data, q, q_s, q_ss, a0, b0, g0, false);
      calc_path_dynamics_terms(model, data, q, q_s, q_ss, a, b, g);
      EXPECT_EQ(a0, VectorX::Zero(n));
      EXPECT_EQ(b0, b);
      EXPECT_EQ(g0, g);
      calc_wrench_term(model, data, W, w);
      for (const double s_dot : {0.0, 0.05, 0.2}) {
        for (const double s_ddot : {-0.5, 0.0, 1.0}) {
          const VectorX qd = q_s * s_dot, qdd = q_s * s_ddot + q_ss * s_dot * s_dot;
          worst = std::max(worst, relative_error(VectorX(a * s_ddot + b * s_dot * s_dot + g), tau_of(model, q, qd, qdd), 1e-3));
          worst = std::max(worst, relative_error(VectorX(a * s_ddot + b * s_dot * s_dot + g + w), tau_of(model, q, qd, qdd, W), 1e-3));
        }
      }
    }
    EXPECT_LT(worst, 1e-12) << arm.model.name;
  }
}

// the path terms by our Newton-Euler against KDL's RNE directly, not only through Simbody: for random
// poses, path derivatives and timings, a s_ddot + b s_dot^2 + g is KDL's inverse dynamics
TEST(InverseDynamics, PathTermsAgreeWithKdl) {
  for (const Arm& arm : {ur3_arm(), tilted_arm()}) {
    const int n = arm.model.dof();
    const KdlOracle kdl(arm.urdf_text, joint_names(arm.model), "tool0");
    const Vector3 gravity(0.4, -1.3, -9.7);
    DynamicsOptions options;
    options.gravity_R = gravity;
    const DynamicsModel model(arm.model, options);
    DynamicsData data(model);
    RandomStates random(77);
    VectorX a(n), b(n), g(n);
    double worst = 0.0;
    for (int s = 0; s < 200; ++s) {
      const VectorX q = random.uniform(n, M_PI), q_s = random.uniform(n, 20.0), q_ss = random.uniform(n, 200.0);
      const double s_dot = 0.01 + 0.1 * (s % 7), s_ddot = -1.0 + 0.3 * (s % 5);
      calc_path_dynamics_terms(model, data, q, q_s, q_ss, a, b, g);
      const VectorX tau = a * s_ddot + b * s_dot * s_dot + g;
      const VectorX qd = q_s * s_dot, qdd = q_s * s_ddot + q_ss * s_dot * s_dot;
      worst = std::max(worst, relative_error(tau, kdl.inverse_dynamics(q, qd, qdd, gravity), 1e-3));
    }
    std::printf("[ figures  ] %s: path terms against KDL, worst relative difference over 200 states: %.3g\n",
                arm.model.name.c_str(), worst);
    EXPECT_LT(worst, 1e-9) << arm.model.name;
  }
}

TEST(InverseDynamics, PayloadAgreesWithKdlOnALinkFixedToTheTip) {
  // the same payload once as our option, once as a URDF link fixed to tool0 for KDL
  const Arm arm = ur3_arm();
  const std::string payload_link = R"(<link name="payload"><inertial><origin xyz="0.01 -0.02 0.06" rpy="0 0 0"/>
    <mass value="2.5"/><inertia ixx="0.004" ixy="0.0002" ixz="0" iyy="0.005" iyz="-0.0001" izz="0.003"/></inertial></link>
  <joint name="tool0-payload" type="fixed"><parent link="tool0"/><child link="payload"/></joint>
</robot>)";
  std::string with_payload = arm.urdf_text;
  with_payload.replace(with_payload.rfind("</robot>"), 8, payload_link);
  const KdlOracle kdl(with_payload, joint_names(arm.model), "tool0");
  DynamicsOptions options;
  options.payload.mass = 2.5;
  options.payload.p_TipCom = Vector3(0.01, -0.02, 0.06);
  options.payload.I_com << 0.004, 0.0002, 0, 0.0002, 0.005, -0.0001, 0, -0.0001, 0.003;
  EXPECT_LT(worst_difference_to_kdl(DynamicsModel(arm.model, options), kdl, Vector3(0, 0, -9.81), 9, 200), 1e-9);
}

// ---- properties -----------------------------------------------------------------------------------

TEST(InverseDynamics, TorqueIsAffineInPayloadMass) {
  const RobotModel robot = load_robot(testing::source_path("tests/data/tilted_arm.urdf"));
  RandomStates random(17);
  for (int s = 0; s < 20; ++s) {
    const VectorX q = random.uniform(6, M_PI), qd = random.uniform(6, 2.0), qdd = random.uniform(6, 4.0);
    auto tau_with = [&](double mass) {
      DynamicsOptions o;
      o.payload.mass = mass;
      o.payload.p_TipCom = Vector3(0.0, 0.05, 0.1);
      return tau_of(DynamicsModel(robot, o), q, qd, qdd);
    };
    const VectorX t0 = tau_with(0.0), t1 = tau_with(1.0), t3 = tau_with(3.0);
    EXPECT_LT(relative_error(t3 - t0, 3.0 * (t1 - t0), 1e-3), 1e-10);
  }
}

TEST(InverseDynamics, GravityTermIsLinearInGravity) {
  const RobotModel robot = load_robot(testing::source_path("tests/data/tilted_arm.urdf"));
  RandomStates random(19);
  const Vector3 g1(0, 0, -9.81), g2(3.0, -1.0, 0.5);
  for (int s = 0; s < 20; ++s) {
    const VectorX q = random.uniform(6, M_PI), qd = random.uniform(6, 2.0), qdd = random.uniform(6, 4.0);
    auto tau_with = [&](const Vector3& g) {
      DynamicsOptions o;
      o.gravity_R = g;
      return tau_of(DynamicsModel(robot, o), q, qd, qdd);
    };
    const VectorX t0 = tau_with(Vector3::Zero());
    const VectorX sum = tau_with(g1 + 2.0 * g2) - t0;
    EXPECT_LT(relative_error(sum, (tau_with(g1) - t0) + 2.0 * (tau_with(g2) - t0), 1e-3), 1e-10);
  }
}

TEST(ForwardDynamics, RoundTripReproducesAccelerations) {
  for (const Arm& arm : {ur3_arm(), tilted_arm()}) {
    const int n = arm.model.dof();
    DynamicsOptions options;
    options.payload.mass = 1.0;
    const DynamicsModel model(arm.model, options);
    DynamicsData data(model);
    VectorX tau(n), qdd_back(n);
    RandomStates random(23);
    const Wrench W{Vector3(5, 0, -3), Vector3(0, 0.2, 0)};
    double worst = 0.0;
    for (int s = 0; s < 300; ++s) {
      const VectorX q = random.uniform(n, M_PI), qd = random.uniform(n, 3.0), qdd = random.uniform(n, 10.0);
      calc_inverse_dynamics(model, data, q, qd, qdd, tau, W);
      calc_forward_dynamics(model, data, q, qd, tau, qdd_back, W);
      worst = std::max(worst, relative_error(qdd_back, qdd, 1e-3));
    }
    std::printf("[ figures  ] %s: worst relative round-trip error over 300 states: %.3g\n", arm.model.name.c_str(), worst);
    EXPECT_LT(worst, 1e-9) << arm.model.name;
  }
}

TEST(InverseDynamics, MasslessBodiesAreFine) {
  // a massless link in the middle and a massless last link: inverse dynamics still agrees with KDL
  const std::string urdf = R"(<robot name="massless">
  <link name="base"/>
  <link name="a"><inertial><origin xyz="0 0 0.1"/><mass value="2"/>
    <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial></link>
  <link name="b"/>
  <link name="c"><inertial><origin xyz="0.2 0 0"/><mass value="1"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="tool0"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.2"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0.05 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <joint name="j4" type="revolute"><parent link="c"/><child link="tool0"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
</robot>)";
  const RobotModel robot = load_robot_from_string(urdf, "massless.urdf", ".");
  const KdlOracle kdl(urdf, joint_names(robot), "tool0");
  EXPECT_LT(worst_difference_to_kdl(DynamicsModel(robot), kdl, Vector3(0, 0, -9.81), 29, 100), 1e-9);
}

TEST(InverseDynamics, InvalidPayloadIsAnInputError) {
  const RobotModel robot = load_robot("ur3");
  DynamicsOptions o;
  o.payload.mass = -1.0;
  try {
    DynamicsModel model(robot, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("payload mass -1 kg"), std::string::npos) << e.what();
  }
  o.payload.mass = 1.0;
  o.payload.I_com = Vector3(0.01, 0.01, 0.05).asDiagonal();
  EXPECT_THROW(DynamicsModel(robot, o), InputError);
}

TEST(InverseDynamics, NoAllocationOfOursPerCall) {
  // Our wrapper allocates nothing per call. Simbody 3.7's calcResidualForceIgnoringConstraints makes
  // 11 temporaries of its own per call (seen with backtraces on the Debian build); its public API
  // offers no way to pass them in. So: the count is Simbody's constant, the same with and without a
  // wrench, and does not grow with the number of calls.
  const RobotModel robot = load_robot("ur3");
  const DynamicsModel model(robot);
  DynamicsData data(model);
  VectorX q = VectorX::Constant(6, 0.3), qd = VectorX::Constant(6, 0.2), qdd = VectorX::Constant(6, 0.1), tau(6);
  const Wrench W{Vector3(1, 2, 3), Vector3(0.1, 0.2, 0.3)};
  calc_inverse_dynamics(model, data, q, qd, qdd, tau, W);  // warm up the caches
  auto count = [&](int calls, bool wrench) {
    testing::start_counting_allocations();
    for (int s = 0; s < calls; ++s) {
      q[0] = 0.01 * s;
      calc_inverse_dynamics(model, data, q, qd, qdd, tau, wrench ? W : Wrench{});
    }
    return testing::stop_counting_allocations();
  };
  const long plain = count(1, false);
  const long with_wrench = count(1, true);
  EXPECT_EQ(plain, with_wrench);
  EXPECT_EQ(count(100, false), 100 * plain);
  EXPECT_LE(plain, 11) << "allocations per call grew beyond Simbody's own temporaries";
  std::printf("[ figures  ] allocations per inverse-dynamics call (all Simbody's): %ld\n", plain);

  // the search's path terms and wrench term (our Newton-Euler): none at all
  VectorX a(6), b(6), g(6), w(6);
  calc_path_dynamics_terms(model, data, q, qd, qdd, a, b, g);
  testing::start_counting_allocations();
  for (int s = 0; s < 100; ++s) {
    q[0] = 0.01 * s;
    calc_path_dynamics_terms(model, data, q, qd, qdd, a, b, g, s % 2 == 0);
    calc_wrench_term(model, data, W, w);
  }
  EXPECT_EQ(testing::stop_counting_allocations(), 0);
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

// Real robots from description packages (tests/data/robots): torques agree with KDL's on random states.
// Where the URDF lacks masses, the study's robot.links give them to our loader, and the same values
// written into the URDF as <inertial> elements give them to KDL, which reads the file itself.
TEST(InverseDynamics, RealRobotsAgreeWithKdl) {
  struct Case {
    std::string file, tip;
    std::map<std::string, RobotLoadOptions::LinkInertia> links;
    std::vector<std::string> drop;  // elements taken out of the file for both (side branches KDL's chain leaves out)
  };
  auto inertia = [](double m, Vector3 com, Vector3 diagonal) {
    RobotLoadOptions::LinkInertia in;
    in.mass = m;
    in.com = com;
    in.inertia = diagonal.asDiagonal();
    return in;
  };
  const std::map<std::string, RobotLoadOptions::LinkInertia> abb = {
      {"link_1", inertia(90, {0.05, 0, 0.3}, {4, 4, 3})},  {"link_2", inertia(40, {0, 0, 0.35}, {2, 2, 0.3})},
      {"link_3", inertia(40, {0.1, 0, 0.1}, {0.6, 0.8, 0.6})}, {"link_4", inertia(15, {0.25, 0, 0}, {0.05, 0.3, 0.3})},
      {"link_5", inertia(5, {0.02, 0, 0}, {0.01, 0.01, 0.01})}, {"link_6", inertia(1, {0.01, 0, 0}, {0.001, 0.001, 0.001})}};
  const std::map<std::string, RobotLoadOptions::LinkInertia> iiwa = {  // (tests/real_robots.hpp's)
      {"link_1", inertia(4, {0, -0.03, 0.12}, {0.1, 0.09, 0.02})},         {"link_2", inertia(4, {0.0003, 0.059, 0.042}, {0.05, 0.018, 0.044})},
      {"link_3", inertia(3, {0, 0.03, 0.13}, {0.08, 0.075, 0.01})},        {"link_4", inertia(2.7, {0, 0.067, 0.034}, {0.03, 0.01, 0.029})},
      {"link_5", inertia(1.7, {0.0001, 0.021, 0.076}, {0.02, 0.018, 0.005})}, {"link_6", inertia(1.8, {0, 0.0006, 0.0004}, {0.005, 0.0036, 0.0047})},
      {"link_7", inertia(0.3, {0, 0, 0.02}, {0.001, 0.001, 0.001})}};
  const std::vector<Case> cases = {{"example-robot-data/robots/ur_description/urdf/ur5_robot.urdf", "tool0", {}, {}},
                                   {"kuka_kr16_support/urdf/kr16_2.urdf", "tool0", {}, {}},
                                   {"abb_irb2400_support/urdf/irb2400.urdf", "tool0", abb, {}},
                                   {"fanuc_lrmate200id_support/urdf/lrmate200id.urdf", "tool0", abb, {}},
                                   // 7-axis arms: the Panda (masses in its file) without its fingers, the iiwa 14
                                   {"example-robot-data/robots/panda_description/urdf/panda.urdf", "panda_hand_tcp", {},
                                    {"<link name=\"panda_leftfinger\">", "<link name=\"panda_rightfinger\">",
                                     "<joint name=\"panda_finger_joint1\"", "<joint name=\"panda_finger_joint2\""}},
                                   {"kuka_lbr_iiwa_support/urdf/lbr_iiwa_14_r820.urdf", "tool0", iiwa, {}}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string path = testing::source_path("tests/data/robots/" + c.file);
    std::string text = testing::read_text(path);
    for (const std::string& element : c.drop) {
      const std::size_t at = text.find(element);
      ASSERT_NE(at, std::string::npos) << element;
      const std::string close = element.compare(0, 5, "<link") == 0 ? "</link>" : "</joint>";
      text.erase(at, text.find(close, at) + close.size() - at);
    }
    const std::string ours = text;  // (without the inertials written in below)
    for (const auto& [link, in] : c.links) {
      const std::string open = "<link name=\"" + link + "\">";
      const std::size_t at = text.find(open);
      ASSERT_NE(at, std::string::npos) << link;
      text.insert(at + open.size(), fmt::format("<inertial><origin xyz=\"{} {} {}\" rpy=\"0 0 0\"/><mass value=\"{}\"/>"
                                                "<inertia ixx=\"{}\" iyy=\"{}\" izz=\"{}\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>",
                                                in.com.x(), in.com.y(), in.com.z(), in.mass, in.inertia(0, 0), in.inertia(1, 1), in.inertia(2, 2)));
    }
    RobotLoadOptions options;
    options.tip = c.tip;
    options.links = c.links;
    options.use_ros_package_path = false;
    const RobotModel model = load_robot_from_string(ours, path, std::filesystem::path(path).parent_path().string(), options);
    ASSERT_GT(model.moving_mass(), 1.0);
    const KdlOracle kdl(text, joint_names(model), c.tip);
    const Vector3 g(0.4, -1.3, -9.7);
    DynamicsOptions d;
    d.gravity_R = g;
    const double worst = worst_difference_to_kdl(DynamicsModel(model, d), kdl, g, 77, 300);
    std::printf("[ figures  ] %s: worst relative difference to KDL over 300 states: %.3g\n", model.name.c_str(), worst);
    EXPECT_LT(worst, 1e-9);
  }
}

}  // namespace
}  // namespace wearplace
