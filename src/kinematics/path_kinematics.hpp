#pragma once
// Kinematics along a path for one base pose: every IK branch followed sample to sample, joint speeds
// and accelerations, and why a branch fails when it does (docs/conventions.md: branch names and the
// order of rejection reasons).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/inverse_kinematics.hpp"
#include "kinematics/wrist_ik.hpp"
#include "kinematics/joint_rates.hpp"

namespace wearplace {

// Why a (base pose, branch) pair is invalid; declared in the tie-break order of docs/conventions.md.
enum class Rejection { kValid, kUnreachable, kPositionLimit, kJump, kSpeedLimit, kSingularity, kCollision, kTorqueLimit };
const char* to_string(Rejection reason);

// One sample of the TCP in the robot's base (root) frame: pose, twist and acceleration ([linear; angular]).
struct TcpSample {
  double t = 0.0;
  Pose X_BaseTcp = Pose::Identity();
  Vector6 V = Vector6::Zero();
  Vector6 A = Vector6::Zero();
};

struct KinematicChecks {
  bool position_limits = true;
  bool speed_limits = true;
  bool singularity = true;
  // smallest singular value of J with its linear rows divided by the reach: below this is singular.
  // 0.01 is about the wrist 0.6 degrees from aligned, or the wrist point 5 mm from axis 1, on a UR3
  double singularity_threshold = 0.01;
};


// Reach of the arm from the origin of body 1 (on joint 1's axis, fixed in the base): the sum of the
// distances between consecutive joint origins and to the tip, plus prismatic travel. Conservative: no
// pose beyond it is reachable, and every reachable pose passes the screen.
double arm_reach(const RobotModel& model);

struct ReachScreen {
  Vector3 p_BaseO1 = Vector3::Zero();  // body 1's origin: the same for every q1
  double reach = 0.0;                  // m
  bool passes(const Vector3& p_BaseTip) const { return (p_BaseTip - p_BaseO1).norm() <= reach * (1.0 + 1e-9) + 1e-12; }
  bool passes(const Pose& X_BaseTip) const { return passes(Vector3(X_BaseTip.translation())); }
};
ReachScreen make_reach_screen(const RobotModel& model);

// The shared form: the TCP path against a parameter u (the arc length, shared by every speed of one
// path; or the time itself), followed once for several trajectories (timings) along it. q(u) is the same
// for all of them; joint speeds and accelerations of trajectory i are q' u_dot_i and q' u_ddot_i +
// q'' u_dot_i^2 (docs/conventions.md, Numerics).
struct PathPoint {
  double u = 0.0;
  Pose X_BaseTcp = Pose::Identity();
  Vector6 V_u = Vector6::Zero();  // d/du of the pose: [linear; angular] per unit u
  Vector6 A_u = Vector6::Zero();  // d2/du2: [p''; w_u']
};
struct PathTiming {  // one trajectory over the points
  std::vector<double> t, ud, udd;
};
struct TrackedTrajectory {  // one branch on one trajectory
  Rejection status = Rejection::kValid;
  int failed_sample = -1;
  double failed_time = 0.0;
  std::string detail;
  int samples_done = 0;
  double min_singularity_measure = 0.0;
};
// One branch along one trajectory (the time as the parameter): its outcome and its joint trajectory.
struct BranchResult : TrackedTrajectory {  // status, failed_sample/time, detail ("joint 3 speed 3.3 rad/s > 3.14"), ...
  std::string name;
  int newton_steps = 0;  // samples solved by the Newton step from the prediction (the others: the closed form)
  std::vector<JointVector> q, qd, qdd;  // per tracked sample; q with the 2 pi offsets that fit the limits
};
struct SharedBranchResult {
  std::string name;
  int newton_steps = 0;  // samples solved by the Newton step from the prediction (the others: the closed form)
  std::vector<JointVector> q, dq, ddq;  // q, q', q'' per sample while any trajectory followed the branch;
                                        // q with the 2 pi offsets that fit the limits when one is valid;
                                        // q'' tracked with marked samples (solved_ddq): at those only, in
                                        // order (ddq[c] is that of the c-th marked sample)
  std::vector<TrackedTrajectory> on;    // per timing
  JointVector qd(std::size_t k, const PathTiming& t) const { return dq[k] * t.ud[k]; }
  // (q'' at every sample: tracked without marked samples)
  JointVector qdd(std::size_t k, const PathTiming& t) const { return dq[k] * t.udd[k] + ddq[k] * (t.ud[k] * t.ud[k]); }
};

// A further check of every sample a branch passes, in order, while the branch is tracked (the search's
// clearance): a branch that fails it stops there, so that no later sample is computed for it and its
// first failure is the earliest of all the checks.
class SampleCheck {
 public:
  virtual ~SampleCheck() = default;
  virtual void begin(std::size_t branches) = 0;  // before the first sample
  // branch `i` passed every kinematic check at sample k with q (fk: the forward kinematics there);
  // false rejects it at k with `reason` and `detail`
  virtual bool accept(std::size_t i, std::size_t k, const JointVector& q, const KinematicsData& fk, Rejection& reason, std::string& detail) = 0;
};

// Points made on demand (for loops over many base poses, where most candidates' branches all stop
// early): before point k is first read, `prepare(k)` makes points from k on, at least point k, and
// returns the end of those now made. Called in increasing k.
class PointSource {
 public:
  virtual ~PointSource() = default;
  virtual std::size_t prepare(std::size_t k) = 0;
};

// The tracker's working buffers, one per thread (the data of the model/data split): reused from call
// to call, so that a loop over many base poses allocates nothing once they have grown.
class TrackerData {
 public:
  TrackerData();
  ~TrackerData();
  TrackerData(TrackerData&&) noexcept;
  TrackerData& operator=(TrackerData&&) noexcept;
  struct Impl;
  Impl& impl();

 private:
  std::unique_ptr<Impl> impl_;
};

// What to follow: the TCP path `points` for a robot (its tool's TCP X_TipTcp in the tip frame; `ur`:
// the closed form when the robot is of the UR family, else the numeric solver) and its timings.
struct TrackRequest {
  const RobotModel& model;
  const std::optional<UrGeometry>& ur;
  const Pose& X_TipTcp;
  const std::vector<PathPoint>& points;  // every point, or (with `source`) their count, filled as the tracker goes
  const std::vector<const PathTiming*>& timings;
  const KinematicChecks& checks;
  SampleCheck* extra = nullptr;          // checks every sample a branch passes (may be null)
  PointSource* source = nullptr;         // makes the points on demand (point 0 made before the call)
  // per point (null: every point): where q'' must come from the bias acceleration (mark both samples
  // either side of every place where the third derivative may jump); elsewhere q'' may be extrapolated
  const std::vector<char>* solved_ddq = nullptr;
  const WristGeometry* wrist = nullptr;  // the spherical wrist's closed form, for an arm without the UR's
  int held_joint = -1;  // a 7-axis arm's joint held out of `model` (its index in the whole arm): messages number joints as the arm does
};

// Follows every branch of the first point for every timing (docs/kinematics.md, "Along a path").
// A check that does not depend on speed (reach, singularity, the extra check) stops a branch for all
// timings; a jump or a speed limit (judged in each timing's own time) only the timings that fail it; a
// branch is followed while one timing still follows it. Each timing's result is what following it alone
// would give. Each sample is solved by one or two Newton steps from the branch's prediction where they
// move no joint more than 1e-7 rad, else by the closed form (or numeric solver) nearest the prediction.
// `out` reuses its elements' buffers. With solved_ddq, q'' is kept at the marked points only.
void track_branches_shared(const TrackRequest& request, TrackerData& data, std::vector<SharedBranchResult>& out);

// Whether the tracker would start any branch at the TCP pose X_BaseTcp (its first sample): the UR's
// closed form has a solution there. True without the closed form (the numeric solver's seeds are costly
// and the tracker tries them anyway).
bool has_first_solution(const RobotModel& model, const std::optional<UrGeometry>& ur, const Pose& X_TipTcp, const Pose& X_BaseTcp,
                        TrackerData& data, const WristGeometry* wrist = nullptr);

// The time form: follows every branch of the first sample along the samples (the time as the
// parameter), into `out` (reusing its elements' buffers).
void track_branches(const RobotModel& model, const std::optional<UrGeometry>& ur, const Pose& X_TipTcp, const std::vector<TcpSample>& samples,
                    const KinematicChecks& checks, std::vector<BranchResult>& out, TrackerData& data, SampleCheck* extra = nullptr);
// The same, returning the branches (with a TrackerData of its own).
std::vector<BranchResult> track_branches(const RobotModel& model, const std::optional<UrGeometry>& ur, const Pose& X_TipTcp,
                                         const std::vector<TcpSample>& samples, const KinematicChecks& checks = {});

}  // namespace wearplace
