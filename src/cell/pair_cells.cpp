#include "cell/pair_cells.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kinematics/forward_kinematics.hpp"

namespace wearplace {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxCells = std::size_t{1} << 18;  // per thread; the cache starts again when full
constexpr double kRounding = 1e-9;                        // m, below every bound for the poses' rounding

// how far joint l's child origin can lie from its parent's (its offset, and a prismatic joint's travel)
double offset_reach(const Joint& joint) {
  double r = joint.X_PJ.translation().norm();
  if (!joint.is_revolute()) r += std::max(std::abs(joint.q_min), std::abs(joint.q_max));
  return r;
}

// the largest distance of a mesh's vertex from the line through p along unit u
double farthest_from_line(const MeshTree& mesh, const Vector3& p, const Vector3& u) {
  double r = 0.0;
  for (const Vector3& v : mesh.vertices()) {
    const Vector3 d = v - p;
    r = std::max(r, (d - d.dot(u) * u).norm());
  }
  return r;
}

}  // namespace

std::size_t PairCellCache::Hash::operator()(const Key& k) const {
  std::uint64_t h = 1469598103934665603ull ^ static_cast<std::uint32_t>(k.pair);
  for (const std::int32_t c : k.cell) h = (h ^ static_cast<std::uint32_t>(c)) * 1099511628211ull;
  return static_cast<std::size_t>(h ^ (h >> 29));
}

PairCells::PairCells(const RobotModel& model, const std::vector<MeshTree>& trees, double margin)
    : model_(model), trees_(trees), limit_(margin + kSlack + kReach) {
  const int bodies = static_cast<int>(model.bodies.size());
  index_.assign(static_cast<std::size_t>(bodies * bodies), -1);
  auto has_mesh = [&](int body) { return static_cast<std::size_t>(body) < trees.size() && !trees[static_cast<std::size_t>(body)].empty(); };
  for (int a = 0; a < bodies; ++a) {
    for (int b = a + 1; b < bodies; ++b) {
      const int m = b - a;
      if (!has_mesh(a) || !has_mesh(b) || m > PairCellCache::kMaxJoints) continue;
      const MeshTree& ta = trees[static_cast<std::size_t>(a)];
      const MeshTree& tb = trees[static_cast<std::size_t>(b)];
      Pair pair;
      pair.a = a, pair.b = b;
      bool bounded = true;
      for (int j = a; j < b; ++j) {
        const Joint& joint = model.joints[static_cast<std::size_t>(j)];
        double lever = 1.0;  // a prismatic joint moves every point by its own travel
        if (joint.is_revolute()) {
          // body b's points from axis j (through body j + 1's origin), or body a's (the same motion seen
          // from b): exact where the axis is fixed in that body, else along the chain
          double from_b = tb.farthest();
          for (int l = j + 1; l < b; ++l) from_b += offset_reach(model.joints[static_cast<std::size_t>(l)]);
          if (j == b - 1) from_b = farthest_from_line(tb, Vector3::Zero(), joint.axis_J.normalized());
          double from_a = ta.farthest() + joint.X_PJ.translation().norm();
          for (int l = a; l < j; ++l) from_a += offset_reach(model.joints[static_cast<std::size_t>(l)]);
          if (j == a) from_a = farthest_from_line(ta, joint.X_PJ.translation(), (joint.X_PJ.linear() * joint.axis_J).normalized());
          lever = std::min(from_a, from_b);
        }
        if (!std::isfinite(lever)) bounded = false;
        pair.lever.push_back(lever);
        // each joint's share of the fall across a cell equal: the fewest cells for that slack
        pair.width.push_back(lever > 0.0 ? 2.0 * kSlack / (m * lever) : kInf);
      }
      if (!bounded) continue;
      index_[static_cast<std::size_t>(a * bodies + b)] = static_cast<int>(pairs_.size());
      pairs_.push_back(std::move(pair));
    }
  }
}

double PairCells::bound(int a, int b, const JointVector& q, PairCellCache& cache) const {
  if (a > b) std::swap(a, b);
  const int bodies = static_cast<int>(model_.bodies.size());
  const int index = index_[static_cast<std::size_t>(a * bodies + b)];
  if (index < 0) return -kInf;
  const Pair& pair = pairs_[static_cast<std::size_t>(index)];
  PairCellCache::Key key;
  key.pair = index;
  std::array<double, PairCellCache::kMaxJoints> centre{};
  double fall = 0.0;
  for (std::size_t j = 0; j < pair.width.size(); ++j) {
    const double w = pair.width[j];
    if (!std::isfinite(w)) continue;  // a joint that moves neither mesh: one cell, centred on 0
    const double cell = std::floor(q[a + static_cast<int>(j)] / w);
    if (!(std::abs(cell) < 1e9)) return -kInf;
    key.cell[j] = static_cast<std::int32_t>(cell);
    centre[j] = (cell + 0.5) * w;
    fall += std::abs(q[a + static_cast<int>(j)] - centre[j]) * pair.lever[j];
  }
  auto found = cache.distance_.find(key);
  if (found == cache.distance_.end()) {
    Pose X_ab = Pose::Identity();
    for (std::size_t j = 0; j < pair.width.size(); ++j) {
      const Joint& joint = model_.joints[static_cast<std::size_t>(a) + j];
      X_ab = X_ab * joint.X_PJ * joint_motion(joint, centre[j]);
    }
    const double d = trees_[static_cast<std::size_t>(a)].distance(Pose::Identity(), trees_[static_cast<std::size_t>(b)], X_ab, limit_);
    if (cache.distance_.size() >= kMaxCells) cache.distance_.clear();
    found = cache.distance_.emplace(key, d).first;
  }
  return std::min(found->second, limit_) - fall - kRounding;
}

}  // namespace wearplace
