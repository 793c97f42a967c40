// The recursive Newton-Euler of newton_euler.hpp: an outward pass of body velocities and accelerations,
// an inward pass of the forces each joint carries, all in root-frame vectors.
#include "dynamics/newton_euler.hpp"

#include <Eigen/Geometry>

namespace wearplace {

std::vector<MassProperties> chain_mass_properties(const RobotModel& robot, const Payload& payload) {
  const Frame& tip = robot.tip();
  const MassProperties merged = MassProperties{payload.mass, payload.p_TipCom, payload.I_com}.expressed_in(tip.X_BF);
  std::vector<MassProperties> out;
  for (int i = 0; i < robot.dof(); ++i) {
    out.push_back(robot.bodies[static_cast<std::size_t>(i) + 1].mass_properties);
    if (i + 1 == tip.body) out.back() = out.back().combined_with(merged);
  }
  return out;
}

NewtonEuler::NewtonEuler(const RobotModel& robot, const DynamicsOptions& options)
    : gravity_R_(options.gravity_R), tool_body_(robot.tip().body) {
  X_ToolTcp_ = robot.tip().X_BF * options.X_TipTcp;
  const std::vector<MassProperties> bodies = chain_mass_properties(robot, options.payload);
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& joint = robot.joints[static_cast<std::size_t>(i)];
    const MassProperties& mp = bodies[static_cast<std::size_t>(i)];
    Link link;
    link.R_PJ = joint.X_PJ.linear();
    link.p_PJ = joint.X_PJ.translation();
    link.axis_J = joint.axis_J.normalized();
    link.revolute = joint.is_revolute();
    link.mass = mp.mass;
    link.p_BoBcm = mp.p_BoBcm;
    link.I_Bcm = mp.I_Bcm;
    joints_.push_back(link);
  }
}

NewtonEuler::Data::Data(const NewtonEuler& model) {
  const std::size_t n = static_cast<std::size_t>(model.dof());
  for (std::vector<Vector3>* v : {&z, &o, &c, &F, &N}) v->assign(n, Vector3::Zero());
  I.assign(n, Matrix3::Zero());
}

void NewtonEuler::set_positions(Data& d, const Eigen::Ref<const VectorX>& q) const {
  Matrix3 R = Matrix3::Identity();  // the parent body's orientation and origin
  Vector3 p = Vector3::Zero();
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const Link& L = joints_[i];
    const Matrix3 R_J = R * L.R_PJ;
    const Vector3 o_J = p + R * L.p_PJ;
    const double qi = q[static_cast<Eigen::Index>(i)];
    d.z[i] = R_J * L.axis_J;
    if (L.revolute) {
      R = R_J * Eigen::AngleAxisd(qi, L.axis_J).toRotationMatrix();
      p = o_J;
    } else {
      R = R_J;
      p = o_J + d.z[i] * qi;
    }
    d.o[i] = p;
    d.c[i] = R * L.p_BoBcm;
    d.I[i] = R * L.I_Bcm * R.transpose();
    if (static_cast<int>(i) + 1 == tool_body_) d.R_tool = R;
  }
}

void NewtonEuler::motion_pass(Data& d, const double* qd, const double* qdd, Eigen::Ref<VectorX> tau) const {
  const std::size_t n = joints_.size();
  // outward: the parent's angular velocity, angular acceleration, origin acceleration and origin
  Vector3 w_p = Vector3::Zero(), dw_p = Vector3::Zero(), a_p = Vector3::Zero(), o_p = Vector3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Link& L = joints_[i];
    const Vector3& z = d.z[i];
    const double qd_i = qd ? qd[i] : 0.0, qdd_i = qdd ? qdd[i] : 0.0;
    const Vector3 r = d.o[i] - o_p;
    Vector3 a = a_p + dw_p.cross(r) + w_p.cross(w_p.cross(r));  // the origin as a point of the parent
    Vector3 w = w_p, dw = dw_p;
    if (L.revolute) {
      w += z * qd_i;
      dw += z * qdd_i + w_p.cross(z * qd_i);
    } else {
      a += z * qdd_i + 2.0 * w_p.cross(z * qd_i);
    }
    const Vector3& c = d.c[i];
    const Vector3 a_c = a + dw.cross(c) + w.cross(w.cross(c));
    d.F[i] = L.mass * a_c;
    d.N[i] = d.I[i] * dw + w.cross(d.I[i] * w);
    w_p = w;
    dw_p = dw;
    a_p = a;
    o_p = d.o[i];
  }
  inward_pass(d, tau);
}

void NewtonEuler::inward_pass(const Data& d, Eigen::Ref<VectorX> tau) const {
  const std::size_t n = joints_.size();
  // the force f and the moment m (about the body's origin) that joint k passes to its body
  Vector3 f = Vector3::Zero(), m = Vector3::Zero();
  for (std::size_t k = n; k-- > 0;) {
    if (k + 1 < n) m += (d.o[k + 1] - d.o[k]).cross(f);  // the child's, moved from its origin
    m += d.N[k] + d.c[k].cross(d.F[k]);
    f += d.F[k];
    tau[static_cast<Eigen::Index>(k)] = joints_[k].revolute ? d.z[k].dot(m) : d.z[k].dot(f);
  }
}

void NewtonEuler::path_terms(Data& d, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& q_s,
                             const Eigen::Ref<const VectorX>& q_ss, Eigen::Ref<VectorX> a, Eigen::Ref<VectorX> b,
                             Eigen::Ref<VectorX> g, bool with_a) const {
  set_positions(d, q);
  // b = M q_ss + c(q, q_s): the motion with speeds q_s and accelerations q_ss
  motion_pass(d, q_s.data(), q_ss.data(), b);
  // a = M q_s: accelerations q_s from rest
  if (with_a) {
    motion_pass(d, nullptr, q_s.data(), a);
  } else {
    a.setZero();
  }
  // g: at rest every body needs the force -m gravity at its centre of mass, and no moment
  for (std::size_t k = 0; k < joints_.size(); ++k) {
    d.F[k] = -joints_[k].mass * gravity_R_;
    d.N[k].setZero();
  }
  inward_pass(d, g);
}

void NewtonEuler::wrench_term(const Data& d, const Wrench& W_Tcp, Eigen::Ref<VectorX> w) const {
  const Matrix3 R_RTcp = d.R_tool * X_ToolTcp_.linear();
  const Vector3 p_tcp = d.o[static_cast<std::size_t>(tool_body_) - 1] + d.R_tool * X_ToolTcp_.translation();
  const Vector3 f = R_RTcp * W_Tcp.force, t = R_RTcp * W_Tcp.torque;
  for (std::size_t k = 0; k < joints_.size(); ++k) {
    const Eigen::Index j = static_cast<Eigen::Index>(k);
    if (static_cast<int>(k) >= tool_body_) {
      w[j] = 0.0;  // beyond the tool body: the wrench does not pass this joint
    } else if (joints_[k].revolute) {
      w[j] = -d.z[k].dot(t + (p_tcp - d.o[k]).cross(f));
    } else {
      w[j] = -d.z[k].dot(f);
    }
  }
}

}  // namespace wearplace
