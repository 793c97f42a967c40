#include "oracles/mujoco_oracle.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <mujoco/mujoco.h>

namespace wearplace::testing {

namespace {

// MuJoCo's importer would load the meshes of <visual> and <collision>: the oracle needs neither
std::string without_geometry(std::string urdf) {
  for (const std::string element : {"visual", "collision"}) {
    const std::string open = "<" + element, close = "</" + element + ">";
    for (std::size_t at = urdf.find(open); at != std::string::npos; at = urdf.find(open, at)) {
      const std::size_t end = urdf.find(close, at);
      if (end == std::string::npos) break;
      urdf.erase(at, end + close.size() - at);
    }
  }
  return urdf;
}

}  // namespace

struct MujocoOracle::Impl {
  mjModel* model = nullptr;
  mjData* data = nullptr;
  std::vector<int> qpos, dof;  // per joint of the caller's order: its place in qpos and in qvel
};

MujocoOracle::MujocoOracle(const std::string& urdf_text, const std::vector<std::string>& joint_names) : impl_(std::make_unique<Impl>()) {
  char path[] = "/tmp/wearplace-mujoco-XXXXXX.urdf";
  const int fd = mkstemps(path, 5);
  if (fd < 0) throw std::runtime_error("cannot make a temporary URDF for MuJoCo");
  close(fd);
  {
    std::ofstream out(path);
    out << without_geometry(urdf_text);
  }
  char error[1000] = "";
  impl_->model = mj_loadXML(path, nullptr, error, sizeof error);
  std::remove(path);
  if (!impl_->model) throw std::runtime_error(std::string("MuJoCo cannot compile the URDF: ") + error);
  mjModel* m = impl_->model;
  m->opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_PASSIVE | mjDSBL_CONTACT;
  impl_->data = mj_makeData(m);
  for (const std::string& name : joint_names) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0) throw std::runtime_error("MuJoCo's model has no joint '" + name + "'");
    impl_->qpos.push_back(m->jnt_qposadr[j]);
    impl_->dof.push_back(m->jnt_dofadr[j]);
  }
}

void MujocoOracle::set_drives(const Eigen::VectorXd& armature, const Eigen::VectorXd& damping) {
  mjModel* m = impl_->model;
  for (std::size_t i = 0; i < impl_->dof.size(); ++i) {
    m->dof_armature[impl_->dof[i]] = armature[static_cast<Eigen::Index>(i)];
    m->dof_damping[impl_->dof[i]] = damping[static_cast<Eigen::Index>(i)];
  }
  m->opt.disableflags &= ~mjDSBL_PASSIVE;
}

MujocoOracle::~MujocoOracle() {
  if (impl_->data) mj_deleteData(impl_->data);
  if (impl_->model) mj_deleteModel(impl_->model);
}

Eigen::VectorXd MujocoOracle::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                               const Eigen::Vector3d& gravity) const {
  mjModel* m = impl_->model;
  mjData* d = impl_->data;
  for (int k = 0; k < 3; ++k) m->opt.gravity[k] = gravity[k];
  mj_resetData(m, d);
  for (std::size_t i = 0; i < impl_->qpos.size(); ++i) {
    d->qpos[impl_->qpos[i]] = q[static_cast<Eigen::Index>(i)];
    d->qvel[impl_->dof[i]] = qd[static_cast<Eigen::Index>(i)];
    d->qacc[impl_->dof[i]] = qdd[static_cast<Eigen::Index>(i)];
  }
  mj_inverse(m, d);
  Eigen::VectorXd tau(static_cast<Eigen::Index>(impl_->dof.size()));
  for (std::size_t i = 0; i < impl_->dof.size(); ++i) tau[static_cast<Eigen::Index>(i)] = d->qfrc_inverse[impl_->dof[i]];
  return tau;
}

}  // namespace wearplace::testing
