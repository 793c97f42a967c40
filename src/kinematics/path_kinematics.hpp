#pragma once
// Kinematics along a path for one base pose: every IK branch followed sample to sample, joint speeds
// and accelerations, and why a branch fails when it does (DESIGN.md, Conventions: branch names and the
// order of rejection reasons).

#include <optional>
#include <string>
#include <vector>

#include "kinematics/inverse_kinematics.hpp"
#include "kinematics/joint_rates.hpp"

namespace wearplace {

// Why a (base pose, branch) pair is invalid; declared in the tie-break order of DESIGN.md.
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

// Whether the tracker would start any branch at the TCP pose X_BaseTcp (its first sample): the UR's
// closed form has a solution there. True without the closed form (the numeric solver's seeds are costly
// and the tracker tries them anyway).
bool has_first_solution(const RobotModel& model, const std::optional<UrGeometry>& ur, const Pose& X_TipTcp,
                        const Pose& X_BaseTcp);

// The shared form: the TCP path against a parameter u (the arc length, shared by every speed of one
// path; or the time itself), followed once for several trajectories (timings) along it. q(u) is the same
// for all of them; joint speeds and accelerations of trajectory i are q' u_dot_i and q' u_ddot_i +
// q'' u_dot_i^2 (DESIGN.md, Numerics).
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

class SampleCheck;
// Points made on demand (for loops over many base poses, where most candidates' branches all stop
// early): before point k is first read, `prepare(k)` makes points from k on, at least point k, and
// returns the end of those now made. Called in increasing k.
class PointSource {
 public:
  virtual ~PointSource() = default;
  virtual std::size_t prepare(std::size_t k) = 0;
};
// How a branch's next sample is solved: from its prediction (the Taylor series of q in u to third order,
// the third derivative by the difference of the last two second ones), one Newton step with the Jacobian
// at the prediction. It is taken when it moves no joint more than 1e-7 rad (or m) and the last sample's
// singularity bound was at least 1e-3: q is then the solution to about 1e-13 (the error of a Newton step
// is of the order of the step squared), and q', q'' and the forward kinematics the clearance checks come
// from the prediction, within 1e-7 of q (rates within 1e-6 relative of those at q: measured 7e-7 on the
// example paths, PathKinematics.NewtonStepsGiveTheClosedFormsSolutionAndItsRates). Where that step moves
// a joint more than 1e-7 but no more than 1e-4 (after a change of curvature the prediction is off by
// that much) and the last sample's bound was at least 1e-2, a second step from the first's end, taken on
// the same terms, with the rates and the forward kinematics at the first's end. Every other sample (the
// first, a corner where the path stops, near a singular place, the wrist singularity of the UR) is
// solved by the closed form (or the numeric solver), nearest the second-order prediction. On the
// example paths the Newton steps solve 99.8 % of the samples.
// `points` holds every point, or (with `source`) has their count and is filled by it as the tracker goes
// (point 0 made before the call). Follows every branch of the first point for every timing: a check that does not depend on speed
// (reach, singularity, the extra check) stops a branch for all; a jump or a speed limit (judged in each
// timing's own time) only the timings that fail it; a branch is followed while one timing still follows it. Each timing's result
// is what following it alone would give. `out` reuses its elements' buffers.
// `solved_ddq` (per point; null: every point): where q'' must come from the bias acceleration (mark
// both samples either side of every place where q''' may jump). At the other points, a sample solved
// by one Newton step right after an unmarked one, also solved by one step and whose q'' was solved,
// takes q'' = q''_k-1 + q'''_k-1 du instead: about 1e-3 of |q''| off on the example paths at 0.8 mm, which
// moves the next prediction by some 1e-9 rad, far inside the Newton step's 1e-7. That saves half the
// bias accelerations where only some samples' q'' is used (the search's dynamics samples). q and q' are
// as without it; so is q'' at the marked points (all to the rates' 1e-6, through the predictions), which
// are then the only ones kept in SharedBranchResult::ddq.
void track_branches_shared(const RobotModel& model, const std::optional<UrGeometry>& ur, const Pose& X_TipTcp,
                           const std::vector<PathPoint>& points, const std::vector<const PathTiming*>& timings,
                           const KinematicChecks& checks, std::vector<SharedBranchResult>& out, SampleCheck* extra = nullptr,
                           PointSource* source = nullptr, const std::vector<char>* solved_ddq = nullptr);

// Follows every branch of the first sample along the samples. `ur`: the closed form when the robot is
// of the UR family, else the numeric solver. X_TipTcp: the tool's TCP in the tip frame.
std::vector<BranchResult> track_branches(const RobotModel& model, const std::optional<UrGeometry>& ur,
                                         const Pose& X_TipTcp, const std::vector<TcpSample>& samples,
                                         const KinematicChecks& checks = {});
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

// The same into `out`, reusing its elements' buffers (for loops over many base poses); `extra` (may be
// null) checks every sample a branch passes.
void track_branches(const RobotModel& model, const std::optional<UrGeometry>& ur, const Pose& X_TipTcp,
                    const std::vector<TcpSample>& samples, const KinematicChecks& checks, std::vector<BranchResult>& out,
                    SampleCheck* extra = nullptr);

}  // namespace wearplace
