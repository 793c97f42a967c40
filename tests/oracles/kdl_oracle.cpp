#include "oracles/kdl_oracle.hpp"

#include <functional>
#include <stdexcept>

#include <kdl/chain.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <urdf_parser/urdf_parser.h>

namespace wearplace::testing {

namespace {

KDL::Vector to_kdl(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

KDL::Frame to_kdl(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    to_kdl(p.position));
}

KDL::RigidBodyInertia to_kdl(const urdf::InertialSharedPtr& in) {
  if (!in) return KDL::RigidBodyInertia::Zero();
  // inertia about the COM in the inertial frame, moved into the link frame by KDL's own transform
  const KDL::RigidBodyInertia I_inertial(in->mass, KDL::Vector::Zero(),
                                         KDL::RotationalInertia(in->ixx, in->iyy, in->izz, in->ixy, in->ixz, in->iyz));
  return to_kdl(in->origin) * I_inertial;
}

}  // namespace

struct KdlOracle::Impl {
  KDL::Tree tree;
  KDL::Chain chain;
  std::vector<unsigned> tree_index;   // our joint i -> KDL tree q_nr
  std::string tip;
};

KdlOracle::KdlOracle(const std::string& urdf_text, const std::vector<std::string>& joint_names, const std::string& tip)
    : impl_(std::make_unique<Impl>()) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_text);
  if (!model) throw std::runtime_error("KdlOracle: urdfdom cannot parse the URDF");
  const urdf::LinkConstSharedPtr root = model->getRoot();
  impl_->tree = KDL::Tree(root->name);
  impl_->tip = tip;
  std::function<void(const urdf::LinkConstSharedPtr&)> add = [&](const urdf::LinkConstSharedPtr& link) {
    for (const urdf::LinkSharedPtr& child : link->child_links) {
      const urdf::Joint& j = *child->parent_joint;
      const KDL::Frame F_PJ = to_kdl(j.parent_to_joint_origin_transform);
      KDL::Vector axis = to_kdl(j.axis);
      axis.Normalize();
      KDL::Joint joint;
      if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
        joint = KDL::Joint(j.name, F_PJ.p, F_PJ.M * axis, KDL::Joint::RotAxis);
      } else if (j.type == urdf::Joint::PRISMATIC) {
        joint = KDL::Joint(j.name, F_PJ.p, F_PJ.M * axis, KDL::Joint::TransAxis);
      } else {
        joint = KDL::Joint(j.name, KDL::Joint::None);
      }
      impl_->tree.addSegment(KDL::Segment(child->name, joint, F_PJ, to_kdl(child->inertial)), link->name);
      add(child);
    }
  };
  add(root);
  for (const std::string& name : joint_names) {
    bool found = false;
    for (const auto& kv : impl_->tree.getSegments()) {
      const KDL::Segment& s = kv.second.segment;
      if (s.getJoint().getName() == name && s.getJoint().getType() != KDL::Joint::None) {
        impl_->tree_index.push_back(kv.second.q_nr);
        found = true;
      }
    }
    if (!found) throw std::runtime_error("KdlOracle: no joint " + name);
  }
  if (!impl_->tree.getChain(root->name, tip, impl_->chain)) throw std::runtime_error("KdlOracle: no chain to " + tip);
}

KdlOracle::~KdlOracle() = default;

Eigen::VectorXd KdlOracle::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                            const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity,
                                            const Eigen::Matrix<double, 6, 1>& wrench_tip) const {
  const unsigned n = impl_->tree.getNrOfJoints();
  KDL::JntArray kq(n), kqd(n), kqdd(n), tau(n);
  for (std::size_t i = 0; i < impl_->tree_index.size(); ++i) {
    kq(impl_->tree_index[i]) = q[static_cast<Eigen::Index>(i)];
    kqd(impl_->tree_index[i]) = qd[static_cast<Eigen::Index>(i)];
    kqdd(impl_->tree_index[i]) = qdd[static_cast<Eigen::Index>(i)];
  }
  KDL::WrenchMap f_ext;
  f_ext[impl_->tip] = KDL::Wrench(KDL::Vector(wrench_tip[0], wrench_tip[1], wrench_tip[2]),
                                  KDL::Vector(wrench_tip[3], wrench_tip[4], wrench_tip[5]));
  KDL::TreeIdSolver_RNE solver(impl_->tree, KDL::Vector(gravity.x(), gravity.y(), gravity.z()));
  if (solver.CartToJnt(kq, kqd, kqdd, f_ext, tau) < 0) throw std::runtime_error("KdlOracle: RNE failed");
  Eigen::VectorXd out(static_cast<Eigen::Index>(impl_->tree_index.size()));
  for (std::size_t i = 0; i < impl_->tree_index.size(); ++i) out[static_cast<Eigen::Index>(i)] = tau(impl_->tree_index[i]);
  return out;
}

Eigen::Isometry3d KdlOracle::tip_pose(const Eigen::VectorXd& q) const {
  KDL::JntArray kq(impl_->chain.getNrOfJoints());
  for (unsigned i = 0; i < kq.rows(); ++i) kq(i) = q[i];
  KDL::Frame F;
  KDL::ChainFkSolverPos_recursive(impl_->chain).JntToCart(kq, F);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    X.translation()[r] = F.p[r];
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = F.M(r, c);
  }
  return X;
}

Eigen::MatrixXd KdlOracle::tip_jacobian(const Eigen::VectorXd& q) const {
  const unsigned n = impl_->chain.getNrOfJoints();
  KDL::JntArray kq(n);
  for (unsigned i = 0; i < n; ++i) kq(i) = q[i];
  KDL::Jacobian J(n);
  KDL::ChainJntToJacSolver(impl_->chain).JntToJac(kq, J);
  Eigen::MatrixXd out(6, n);
  for (unsigned r = 0; r < 6; ++r)
    for (unsigned c = 0; c < n; ++c) out(r, c) = J(r, c);
  return out;
}

struct KdlChainRne::Impl {
  KDL::Chain chain;
  KDL::ChainIdSolver_RNE solver;
  KDL::JntArray q, qd, qdd, tau;
  KDL::Wrenches f_ext;
  Impl(const KDL::Chain& c, const Eigen::Vector3d& g)
      : chain(c),
        solver(chain, KDL::Vector(g.x(), g.y(), g.z())),
        q(c.getNrOfJoints()),
        qd(c.getNrOfJoints()),
        qdd(c.getNrOfJoints()),
        tau(c.getNrOfJoints()),
        f_ext(c.getNrOfSegments(), KDL::Wrench::Zero()) {}
};

KdlChainRne::KdlChainRne(const KdlOracle& oracle, const Eigen::Vector3d& gravity)
    : impl_(std::make_unique<Impl>(oracle.impl().chain, gravity)) {}
KdlChainRne::~KdlChainRne() = default;

void KdlChainRne::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                          Eigen::VectorXd& tau) {
  Impl& m = *impl_;
  for (unsigned i = 0; i < m.q.rows(); ++i) {
    m.q(i) = q[i];
    m.qd(i) = qd[i];
    m.qdd(i) = qdd[i];
  }
  m.solver.CartToJnt(m.q, m.qd, m.qdd, m.f_ext, m.tau);
  for (unsigned i = 0; i < m.q.rows(); ++i) tau[i] = m.tau(i);
}

struct KdlLmaIk::Impl {
  KDL::Chain chain;
  KDL::ChainIkSolverPos_LMA solver;
  KDL::JntArray seed, out;
  Impl(const KDL::Chain& c, double eps, int iterations)
      : chain(c),
        solver(chain, Eigen::Matrix<double, 6, 1>::Ones(), eps, iterations),
        seed(c.getNrOfJoints()),
        out(c.getNrOfJoints()) {}
};

KdlLmaIk::KdlLmaIk(const KdlOracle& oracle, double eps, int max_iterations)
    : impl_(std::make_unique<Impl>(oracle.impl().chain, eps, max_iterations)) {}
KdlLmaIk::~KdlLmaIk() = default;

bool KdlLmaIk::solve(const Eigen::VectorXd& seed, const Eigen::Isometry3d& X, Eigen::VectorXd& q_out) {
  Impl& m = *impl_;
  for (unsigned i = 0; i < m.seed.rows(); ++i) m.seed(i) = seed[i];
  const KDL::Rotation R(X.linear()(0, 0), X.linear()(0, 1), X.linear()(0, 2), X.linear()(1, 0), X.linear()(1, 1),
                        X.linear()(1, 2), X.linear()(2, 0), X.linear()(2, 1), X.linear()(2, 2));
  const KDL::Frame F(R, KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
  const int rc = m.solver.CartToJnt(m.seed, F, m.out);
  q_out.resize(m.out.rows());
  for (unsigned i = 0; i < m.out.rows(); ++i) q_out[i] = m.out(i);
  return rc >= 0;
}

}  // namespace wearplace::testing
