// Simbody model of a RobotModel. This file is compiled with NDEBUG undefined (src/CMakeLists.txt):
// Debian's Simbody is built without NDEBUG and its State's layout depends on it.
#include "dynamics/inverse_dynamics.hpp"

#include "dynamics/simbody_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/fault.hpp"

namespace wearplace {

namespace {

SimTK::Vec3 to_simtk(const Vector3& v) { return {v.x(), v.y(), v.z()}; }

SimTK::Rotation to_simtk(const Matrix3& R) {
  SimTK::Mat33 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = R(r, c);
  return SimTK::Rotation(m);
}

SimTK::Transform to_simtk(const Pose& X) { return {to_simtk(Matrix3(X.linear())), to_simtk(Vector3(X.translation()))}; }

// a rotation whose column `column` (0 = x, 2 = z) is the unit vector `axis`
Matrix3 frame_with_axis(const Vector3& axis, int column) {
  const Vector3 a = axis.normalized();
  const Vector3 helper = std::abs(a.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY();
  const Vector3 b = a.cross(helper).normalized();
  const Vector3 c = a.cross(b);
  Matrix3 R;
  if (column == 2) {
    R << b, c, a;  // x = b, y = c, z = a: right-handed since b x c = a
  } else {
    R << a, b, c;  // x = a, y = b, z = c: right-handed since a x b = c
  }
  return R;
}

SimTK::MassProperties to_simtk(const MassProperties& mp) {
  const Matrix3 I = mp.inertia_about_origin();  // Simbody wants inertia about the body origin
  return SimTK::MassProperties(mp.mass, to_simtk(mp.p_BoBcm),
                               SimTK::Inertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
}

void check_payload(const Payload& p) {
  const SourceLocation& where = p.where;
  if (!std::isfinite(p.mass) || p.mass < 0.0)
    throw InputError(Problem{where, fmt::format("payload mass {} kg is not a mass", p.mass), "give a mass >= 0"});
  if (!p.p_TipCom.allFinite() || !p.I_com.allFinite())
    throw InputError(Problem{where, "payload centre of mass or inertia is not finite", "check the values"});
  if (!p.I_com.isApprox(p.I_com.transpose(), 1e-12))
    throw InputError(Problem{where, "payload inertia is not symmetric", "give a symmetric inertia"});
  if (!SimTK::Inertia::isValidInertiaMatrix(SimTK::SymMat33(p.I_com(0, 0), p.I_com(1, 0), p.I_com(1, 1), p.I_com(2, 0),
                                                             p.I_com(2, 1), p.I_com(2, 2))))
    throw InputError(Problem{where, "payload inertia is not physically possible",
                             "the inertia about the centre of mass must satisfy the triangle inequality"});
}

// the per-thread buffers of a model (also used by the model's own check, before it is complete)
void init_data(const DynamicsModel::Impl& m, DynamicsData::Impl& d) {
  d.state = m.default_state;
  m.system.realize(d.state, SimTK::Stage::Instance);
  d.udot.resize(m.dof);
  d.tau.resize(m.dof);
  d.body_forces.resize(m.matter.getNumBodies());
  d.wrench_forces.resize(m.matter.getNumBodies());
  d.body_accelerations.resize(m.matter.getNumBodies());
  for (const SimTK::MobilizedBody& body : m.mobods) {
    d.mass.push_back(body.getBodyMass(d.state));
    d.mass_center.push_back(body.getBodyMassCenterStation(d.state));
  }
  d.newton_euler.emplace(*m.newton_euler);
  for (VectorX& v : d.terms) v = VectorX::Zero(m.dof);
}

void check_newton_euler(const DynamicsModel::Impl& m, const RobotModel& robot);

}  // namespace

// ---- model ----------------------------------------------------------------------------------------


DynamicsModel::DynamicsModel(const RobotModel& robot, const DynamicsOptions& options) : impl_(std::make_unique<Impl>()) {
  check_payload(options.payload);
  Impl& m = *impl_;
  m.options = options;
  m.dof = robot.dof();
  m.gravity = SimTK::Force::Gravity(m.forces, m.matter, to_simtk(options.gravity_R));

  // the payload merges into the body that carries the tip frame
  const Frame& tip = robot.tip();
  const std::vector<MassProperties> bodies = chain_mass_properties(robot, options.payload);

  // one mobilizer per joint; Pin turns about z of its frames, Slider moves along x
  SimTK::MobilizedBody parent = m.matter.Ground();
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& joint = robot.joints[static_cast<std::size_t>(i)];
    const Matrix3 R_JM = frame_with_axis(joint.axis_J, joint.is_revolute() ? 2 : 0);
    Pose X_PF = joint.X_PJ;
    X_PF.linear() = joint.X_PJ.linear() * R_JM;
    Pose X_BM = Pose::Identity();
    X_BM.linear() = R_JM;
    const SimTK::Body::Rigid body(to_simtk(bodies[static_cast<std::size_t>(i)]));
    if (joint.is_revolute()) {
      m.mobods.push_back(SimTK::MobilizedBody::Pin(parent, to_simtk(X_PF), body, to_simtk(X_BM)));
    } else {
      m.mobods.push_back(SimTK::MobilizedBody::Slider(parent, to_simtk(X_PF), body, to_simtk(X_BM)));
    }
    parent = m.mobods.back();
  }
  m.tool_index = m.mobods[static_cast<std::size_t>(tip.body) - 1].getMobilizedBodyIndex();
  m.motor = options.torque == JointTorque::kMotor;
  for (const Joint& joint : robot.joints) m.drives.push_back(joint.drive);
  m.X_ToolTcp = to_simtk(tip.X_BF * options.X_TipTcp);
  m.system.realizeTopology();
  m.default_state = m.system.getDefaultState();
  m.system.realizeModel(m.default_state);
  if (fault_injected("newton-euler-inertia")) {
    // the Newton-Euler alone gets a wrong inertia, so that a test sees the check below stop the run
    RobotModel wrong = robot;
    wrong.bodies.back().mass_properties.I_Bcm *= 1.5;
    m.newton_euler.emplace(wrong, options);
  } else {
    m.newton_euler.emplace(robot, options);
  }
  check_newton_euler(m, robot);
}

DynamicsModel::~DynamicsModel() = default;
DynamicsModel::DynamicsModel(DynamicsModel&&) noexcept = default;
DynamicsModel& DynamicsModel::operator=(DynamicsModel&&) noexcept = default;
int DynamicsModel::dof() const { return impl_->dof; }
const DynamicsOptions& DynamicsModel::options() const { return impl_->options; }

// ---- per-thread data ------------------------------------------------------------------------------


DynamicsData::DynamicsData(const DynamicsModel& model) : impl_(std::make_unique<Impl>()) { init_data(model.impl(), *impl_); }

DynamicsData::~DynamicsData() = default;
DynamicsData::DynamicsData(DynamicsData&&) noexcept = default;
DynamicsData& DynamicsData::operator=(DynamicsData&&) noexcept = default;

namespace {

// the wrench on the tool at the TCP as Simbody wants it: in Ground, moment about the body origin
SimTK::SpatialVec tool_force(const DynamicsModel::Impl& m, const DynamicsData::Impl& d, const Wrench& W_Tcp) {
  const SimTK::Transform& X_GTool = m.matter.getMobilizedBody(m.tool_index).getBodyTransform(d.state);
  const SimTK::Rotation R_GTcp = X_GTool.R() * m.X_ToolTcp.R();
  const SimTK::Vec3 p_ToolTcp_G = X_GTool.R() * m.X_ToolTcp.p();
  const SimTK::Vec3 f_G = R_GTcp * to_simtk(W_Tcp.force);
  const SimTK::Vec3 t_G = R_GTcp * to_simtk(W_Tcp.torque) + SimTK::cross(p_ToolTcp_G, f_G);
  return SimTK::SpatialVec(t_G, f_G);
}

// write q and qd into the state (which invalidates everything computed from them)
void set_state(const DynamicsModel::Impl& m, DynamicsData::Impl& d, const Eigen::Ref<const VectorX>& q,
               const Eigen::Ref<const VectorX>& qd) {
  SimTK::Vector& Q = d.state.updQ();
  for (int i = 0; i < m.dof; ++i) Q[i] = q[i];
  SimTK::Vector& U = d.state.updU();
  for (int i = 0; i < m.dof; ++i) U[i] = qd[i];
}

// write q and qd into the state, realize velocities, and gather gravity plus the process wrench
void prepare(const DynamicsModel::Impl& m, DynamicsData::Impl& d, const Eigen::Ref<const VectorX>& q,
             const Eigen::Ref<const VectorX>& qd, const Wrench& W_Tcp) {
  set_state(m, d, q, qd);
  m.system.realize(d.state, SimTK::Stage::Velocity);

  const SimTK::Vector_<SimTK::SpatialVec>& gravity = m.gravity.getBodyForces(d.state);
  for (int b = 0; b < gravity.size(); ++b) d.body_forces[b] = gravity[b];
  if (!W_Tcp.is_zero()) d.body_forces[m.tool_index] += tool_force(m, d, W_Tcp);
}

// the same for calc_path_dynamics_terms, whose operators read only the bodies' poses and velocities:
// those realized alone (Simbody's position and velocity kinematics, not the whole stages), and
// gravity on each body, m g at its centre of mass, from its pose
void prepare_kinematics(const DynamicsModel::Impl& m, DynamicsData::Impl& d, const Eigen::Ref<const VectorX>& q,
                        const Eigen::Ref<const VectorX>& qd) {
  set_state(m, d, q, qd);
  m.matter.realizePositionKinematics(d.state);
  m.matter.realizeVelocityKinematics(d.state);
  const SimTK::Vec3 g = m.gravity.getDefaultGravityVector();
  d.body_forces[0] = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));  // Ground
  for (std::size_t i = 0; i < m.mobods.size(); ++i) {
    const SimTK::MobilizedBody& body = m.mobods[i];
    const SimTK::Rotation& R_GB = body.getBodyRotation(d.state);
    const SimTK::Vec3 f = d.mass[i] * g;
    d.body_forces[body.getMobilizedBodyIndex()] = SimTK::SpatialVec(SimTK::cross(R_GB * d.mass_center[i], f), f);
  }
}

// The Newton-Euler terms against Simbody's on a few fixed states spread over the joint ranges: a
// disagreement is a bug of ours (some model feature the recursion misreads), so no search runs on it.
void check_newton_euler(const DynamicsModel::Impl& m, const RobotModel& robot) {
  DynamicsData::Impl d;
  init_data(m, d);
  const int n = m.dof;
  VectorX q(n), q_s(n), q_ss(n);
  VectorX terms[4] = {VectorX(n), VectorX(n), VectorX(n), VectorX(n)}, ref[4] = {VectorX(n), VectorX(n), VectorX(n), VectorX(n)};
  const char* names[4] = {"a (M q')", "b (M q'' + c)", "g (gravity)", "the process wrench's"};
  const Wrench W{Vector3(20.0, -10.0, 40.0), Vector3(1.0, -2.0, 0.5)};
  constexpr int kStates = 8;
  std::vector<VectorX> ours, theirs;  // per state: a, b, g, w
  double scale[4] = {0.0, 0.0, 0.0, 0.0};
  for (int s = 0; s < kStates; ++s) {
    for (int j = 0; j < n; ++j) {
      const double u = std::sin(1.7 * s + 0.9 * j + 0.3), v = std::cos(2.3 * s + 0.7 * j), t = std::sin(0.8 * s - 1.1 * j);
      q[j] = robot.joints[static_cast<std::size_t>(j)].is_revolute() ? 3.0 * u : 0.3 * u;  // rad, m
      q_s[j] = 2.0 * v;
      q_ss[j] = 10.0 * t;
    }
    simbody_path_terms(m, d, q, q_s, q_ss, ref[0], ref[1], ref[2]);
    simbody_wrench_term(m, d, W, ref[3]);
    m.newton_euler->path_terms(*d.newton_euler, q, q_s, q_ss, terms[0], terms[1], terms[2], true);
    m.newton_euler->wrench_term(*d.newton_euler, W, terms[3]);
    for (int k = 0; k < 4; ++k) {
      scale[k] = std::max(scale[k], ref[k].cwiseAbs().maxCoeff());
      ours.push_back(terms[k]);
      theirs.push_back(ref[k]);
    }
  }
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const int k = static_cast<int>(i % 4);
    for (int j = 0; j < n; ++j) {
      const double diff = std::abs(ours[i][j] - theirs[i][j]);
      if (!(diff <= 1e-9 * scale[k] + 1e-12))
        throw Error(ExitCode::kUnexpected,
                    fmt::format("internal check failed: the dynamics term {} of joint {} of robot '{}' is {:.10g} by our "
                                "Newton-Euler and {:.10g} by Simbody (check state {}). This is a bug of wearplace: "
                                "please report it with the URDF and the study file",
                                names[k], j + 1, robot.name, ours[i][j], theirs[i][j], i / 4));
    }
  }
}

}  // namespace

void simbody_wrench_term(const DynamicsModel::Impl& m, DynamicsData::Impl& d, const Wrench& W_Tcp, VectorX& w) {
  for (int b = 0; b < d.wrench_forces.size(); ++b) d.wrench_forces[b] = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
  d.wrench_forces[m.tool_index] = tool_force(m, d, W_Tcp);
  m.matter.multiplyBySystemJacobianTranspose(d.state, d.wrench_forces, d.tau);
  for (int i = 0; i < m.dof; ++i) w[i] = -d.tau[i];
}

void simbody_path_terms(const DynamicsModel::Impl& m, DynamicsData::Impl& d, const VectorX& q, const VectorX& q_s,
                        const VectorX& q_ss, VectorX& a, VectorX& b, VectorX& g) {
  prepare_kinematics(m, d, q, q_s);  // the speeds q_s: c(q, q_s)
  // b: the residual with udot = q_ss and no applied force, M q_ss + c(q, q_s)
  for (int i = 0; i < m.dof; ++i) d.udot[i] = q_ss[i];
  m.matter.calcResidualForceIgnoringConstraints(d.state, d.no_mobility_forces, d.no_body_forces, d.udot, d.tau);
  for (int i = 0; i < m.dof; ++i) b[i] = d.tau[i];
  // a = M q_s
  for (int i = 0; i < m.dof; ++i) d.udot[i] = q_s[i];
  m.matter.multiplyByM(d.state, d.udot, d.tau);
  for (int i = 0; i < m.dof; ++i) a[i] = d.tau[i];
  // g = -J^T F_gravity: the applied forces enter the residual with a minus sign
  m.matter.multiplyBySystemJacobianTranspose(d.state, d.body_forces, d.tau);
  for (int i = 0; i < m.dof; ++i) g[i] = -d.tau[i];
}

void calc_inverse_dynamics(const DynamicsModel& model, DynamicsData& data, const Eigen::Ref<const VectorX>& q,
                           const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd,
                           Eigen::Ref<VectorX> tau, const Wrench& W_Tcp) {
  const DynamicsModel::Impl& m = model.impl();
  DynamicsData::Impl& d = data.impl();
  prepare(m, d, q, qd, W_Tcp);
  for (int i = 0; i < m.dof; ++i) d.udot[i] = qdd[i];
  // residual = M qdd + c - applied: the joint forces that produce qdd
  m.matter.calcResidualForceIgnoringConstraints(d.state, d.no_mobility_forces, d.body_forces, d.udot, d.tau);
  for (int i = 0; i < m.dof; ++i) tau[i] = d.tau[i];
  if (m.motor)
    for (int i = 0; i < m.dof; ++i) {
      const Drive& drive = m.drives[static_cast<std::size_t>(i)];
      tau[i] += drive.armature * qdd[i] + friction_force(drive, qd[i]);
    }
}

namespace {

// the drives' armature in the path terms: J_a qdd = J_a q_s s_ddot + J_a q_ss s_dot^2
void add_armature(const DynamicsModel::Impl& m, const Eigen::Ref<const VectorX>& q_s, const Eigen::Ref<const VectorX>& q_ss,
                  Eigen::Ref<VectorX> a, Eigen::Ref<VectorX> b, bool with_a) {
  if (!m.motor) return;
  for (int i = 0; i < m.dof; ++i) {
    const double J = m.drives[static_cast<std::size_t>(i)].armature;
    if (J == 0.0) continue;
    if (with_a) a[i] += J * q_s[i];
    b[i] += J * q_ss[i];
  }
}

}  // namespace

void calc_drive_friction(const DynamicsModel& model, const Eigen::Ref<const VectorX>& qd, Eigen::Ref<VectorX> f) {
  const DynamicsModel::Impl& m = model.impl();
  for (int i = 0; i < m.dof; ++i) f[i] = m.motor ? friction_force(m.drives[static_cast<std::size_t>(i)], qd[i]) : 0.0;
}

void calc_path_dynamics_terms(const DynamicsModel& model, DynamicsData& data, const Eigen::Ref<const VectorX>& q,
                              const Eigen::Ref<const VectorX>& q_s, const Eigen::Ref<const VectorX>& q_ss,
                              Eigen::Ref<VectorX> a, Eigen::Ref<VectorX> b, Eigen::Ref<VectorX> g, bool with_a) {
  const DynamicsModel::Impl& m = model.impl();
  DynamicsData::Impl& d = data.impl();
  if (m.options.engine == DynamicsEngine::kNewtonEuler) {
    m.newton_euler->path_terms(*d.newton_euler, q, q_s, q_ss, a, b, g, with_a);
  } else {
    d.terms[0] = q;
    d.terms[1] = q_s;
    d.terms[2] = q_ss;
    simbody_path_terms(m, d, d.terms[0], d.terms[1], d.terms[2], d.terms[3], d.terms[4], d.terms[5]);
    a = with_a ? d.terms[3] : VectorX::Zero(m.dof);
    b = d.terms[4];
    g = d.terms[5];
  }
  add_armature(m, q_s, q_ss, a, b, with_a);
}

void calc_wrench_term(const DynamicsModel& model, DynamicsData& data, const Wrench& W_Tcp, Eigen::Ref<VectorX> w) {
  const DynamicsModel::Impl& m = model.impl();
  DynamicsData::Impl& d = data.impl();
  if (m.options.engine == DynamicsEngine::kNewtonEuler) {
    m.newton_euler->wrench_term(*d.newton_euler, W_Tcp, w);
    return;
  }
  simbody_wrench_term(m, d, W_Tcp, d.terms[3]);  // (after calc_path_dynamics_terms at the same state)
  w = d.terms[3];
}

void calc_forward_dynamics(const DynamicsModel& model, DynamicsData& data, const Eigen::Ref<const VectorX>& q,
                           const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& tau,
                           Eigen::Ref<VectorX> qdd, const Wrench& W_Tcp) {
  const DynamicsModel::Impl& m = model.impl();
  DynamicsData::Impl& d = data.impl();
  prepare(m, d, q, qd, W_Tcp);
  m.system.realize(d.state, SimTK::Stage::Dynamics);
  for (int i = 0; i < m.dof; ++i) d.tau[i] = tau[i];
  m.matter.calcAccelerationIgnoringConstraints(d.state, d.tau, d.body_forces, d.udot, d.body_accelerations);
  for (int i = 0; i < m.dof; ++i) qdd[i] = d.udot[i];
}

}  // namespace wearplace
