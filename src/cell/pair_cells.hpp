#pragma once
// Lower bounds of the clearance between two of the robot's bodies' meshes, kept per thread and shared by
// every trajectory and candidate it evaluates (the narrow phase asked again and again about links that
// stay millimetres apart). Bodies a < b of the chain are moved against each other by joints a .. b-1
// alone; their values are cut into cells, and a cell's bound is the mesh distance at its centre less how
// far body b can move against body a from there: the sum over those joints of |q_j - centre_j| times
// the joint's lever arm (the larger distance of either body's mesh from the joint's axis, bounded along
// the chain). A cell is computed from its centre alone, so a bound never depends on which evaluation or
// thread asked first. docs/cell-format.md states the bound.

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "cell/mesh_tree.hpp"
#include "robot/robot_model.hpp"

namespace wearplace {

// The cells a thread has computed: their mesh distances at the centres (capped at the pair's limit).
class PairCellCache {
 public:
  static constexpr int kMaxJoints = 7;  // a pair with more joints between its bodies keeps no cells
  struct Key {
    std::int32_t pair = 0;
    std::array<std::int32_t, kMaxJoints> cell{};
    bool operator==(const Key& o) const { return pair == o.pair && cell == o.cell; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const;
  };
  std::size_t size() const { return distance_.size(); }

 private:
  friend class PairCells;
  std::unordered_map<Key, double, Hash> distance_;
};

class PairCells {
 public:
  // The bodies' meshes (in their own frames, by body index; empty where a body has none); `margin`:
  // the clearance below which two bodies collide.
  PairCells(const RobotModel& model, const std::vector<MeshTree>& trees, double margin);

  // A lower bound of the mesh clearance of bodies a and b at joint values q (-infinity where these
  // bodies keep no cells); at most the pair's searched limit, margin + kSlack + kReach.
  double bound(int a, int b, const JointVector& q, PairCellCache& cache) const;

  // The most a bound can fall below the centre's distance within a cell (m), and how far past the
  // margin and that fall a centre's distance is searched (m).
  static constexpr double kSlack = 0.004;
  static constexpr double kReach = 0.003;

 private:
  struct Pair {
    int a = 0, b = 0;
    std::vector<double> width, lever;  // per joint a .. b-1: the cell width (rad or m), the lever arm (m per rad, or 1)
  };
  const RobotModel& model_;
  const std::vector<MeshTree>& trees_;
  double limit_ = 0.0;
  std::vector<int> index_;  // [a * bodies + b]: the pair's index in pairs_, -1 when it keeps no cells
  std::vector<Pair> pairs_;
};

}  // namespace wearplace
