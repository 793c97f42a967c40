#pragma once
// Clearance between the robot (capsules) and the cell, and between the robot's own links.
//
// Embree (float) proposes the triangles near each capsule; distances and verdicts are computed in double
// on our own copy of the triangles (cell/distance.hpp). Spheres and planes are analytic. A capsule is
// in collision with an object when its clearance (surface to surface) is below the margin, or when it is
// inside a closed object (ray parity; meshes that are not closed only count by their surface).
// Model/data split: a CollisionWorld is immutable and shared by threads; ClearanceData is per thread.

#include <memory>
#include <string>
#include <vector>

#include "cell/cell.hpp"
#include "cell/collision_shapes.hpp"
#include "cell/pair_cells.hpp"
#include "kinematics/forward_kinematics.hpp"

namespace wearplace {

// Per-thread scratch of a CollisionWorld (make one with CollisionWorld::make_data()).
struct ClearanceData {
  KinematicsData fk;
  std::vector<Vector3> a, b;  // capsule ends in the base frame
  PairCellCache cells;        // the narrow phase's joint cells this thread has computed
  explicit ClearanceData(const RobotModel& model) : fk(model) {}
};

struct PoseClearance {
  bool collision = false;
  std::string what;  // "forearm_link with 'fence'", "wrist_1_link with upper_arm_link"
  // per self-collision group (bodies, then the tool): the smallest clearance to the cell objects it must
  // keep clear of, exact below the horizon; +infinity means "more than the horizon"
  std::vector<double> group_clearance;
  double min_clearance = 0.0;       // over the groups (to the cell)
  double min_self_clearance = 0.0;  // over the checked pairs (+infinity when none)
};

struct TrajectoryClearance {
  int first_collision = -1;  // sample index, -1 when clear
  std::string what;
  double min_clearance = 0.0;  // over the samples checked (+infinity: more than the horizon everywhere)
  long capsule_checks = 0;     // capsule-to-cell evaluations done (for the skipping's statistics)
  long capsule_checks_possible = 0;
};

// The state of one joint trajectory's clearance checks, sample after sample (for checking a branch
// while it is being tracked). Per item (each capsule, then each self-collision pair, padded to whole
// SIMD lanes): the clearance known at its last check, its displacement bound then, and now.
struct ClearanceTrack {
  std::vector<double> known, moved_at_check, moved;
  std::vector<double> swept;  // per joint: the sum of |dq| over the samples so far
  JointVector q_prev;
  std::vector<std::size_t> placed;  // per capsule: the sample whose ends ClearanceData::a, b hold, + 1 (0: none)
  std::size_t samples = 0;  // samples stepped so far
  // per pair of bodies: the mesh clearance last computed by the narrow phase, and their relative pose
  // then (a later pose's clearance is at least that less how far the one has moved against the other)
  struct BodyPairMemo {
    bool known = false;
    double clearance = 0.0;
    Pose X_GH = Pose::Identity();
  };
  std::vector<BodyPairMemo> body_pairs;
  TrajectoryClearance result;
};

class CollisionWorld {
 public:
  // `cell` and `shapes` are copied; the model must outlive the world.
  CollisionWorld(const RobotModel& model, const Cell& cell, RobotShapes shapes);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  const RobotShapes& shapes() const;
  const Cell& cell() const;
  // the links whose capsules may touch cell object `object` (a mount: given or sampled; else none)
  std::vector<std::string> touch_links(std::size_t object) const;
  std::unique_ptr<ClearanceData> make_data() const;

  // One pose: `fk` holds the forward kinematics at that pose (robot base frame); X_CB is the base in
  // the cell frame.
  PoseClearance check_pose(const KinematicsData& fk, const Pose& X_CB, ClearanceData& data) const;

  // Every sample of a joint trajectory (base frame), or, with skip_by_displacement, only where a
  // capsule may have moved as far as its last known clearance allows (docs/cell-format.md).
  TrajectoryClearance check_trajectory(const std::vector<JointVector>& q, const Pose& X_CB, ClearanceData& data) const;

  // The same, one sample at a time: `reset` before the first; `step` with the sample's joint values and
  // their forward kinematics returns false at a collision (then track.result says where and what).
  // check_trajectory is these steps in a loop, so both give the same results.
  void reset(ClearanceTrack& track) const;
  bool step(ClearanceTrack& track, const JointVector& q, const KinematicsData& fk, const Pose& X_CB, ClearanceData& data) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The zero joint pose, each joint's 0 brought within its limits.
VectorX zero_pose(const RobotModel& model);

// The pairs of the robot's own links that collide at its zero pose (zero_pose): empty when clear. Each
// entry names the pair and their clearance, for a warning that says what to do.
std::vector<std::string> zero_pose_collisions(const RobotModel& model, const CollisionWorld& world);

}  // namespace wearplace
