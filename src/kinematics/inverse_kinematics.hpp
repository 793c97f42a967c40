#pragma once
// Inverse kinematics of the tip frame: the closed form of the UR family (all 8 branches) and a generic
// numeric solver (Levenberg-Marquardt) for any other 6-axis arm, which also cross-checks the closed form.
//
// Branch names (docs/conventions.md): three letters, shoulder L/R, elbow U/D, wrist F/N, e.g. "LUF"; numeric
// solutions are "n0", "n1", ... in the order they are found.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/forward_kinematics.hpp"

namespace wearplace {

// The zero-configuration screw axes of a UR-type arm: axis 1 perpendicular to axes 2, 3 and 4, which are
// parallel; axis 5 perpendicular to them; axes 5 and 6 intersecting. Detected from the model's joint
// origins and axes, not from its name.
struct UrGeometry {
  std::array<Vector3, 6> w;  // axis directions at q = 0, root frame
  std::array<Vector3, 6> o;  // a point on each axis at q = 0
  Vector3 n0;                // the common direction of axes 2, 3, 4
  Vector3 p_TipW;            // the wrist point W (axes 5 and 6 meet there) in the tip frame
  Vector3 w6_Tip;            // axis 6 in the tip frame
  double c = 0.0;            // n0 . (W - o1) at q = 0, the same in every configuration
  Pose X_RTip0;              // tip pose at q = 0
  double deviation = 0.0;    // how far the model is from the ideal structure (rad or m, the larger)
  bool exact = false;        // deviation below 1e-9: the closed form is exact without Newton steps
  // constants of the closed form's equations, fixed by the structure (computed once, with the above)
  struct Constants {
    double A5 = 0, B5 = 0, m5 = 0;  // q5: A5 cos + B5 sin = n1 . z6 - m5
    double A3 = 0, B3 = 0, C3 = 0;  // elbow: A3 cos + B3 sin = |T - o2|^2 / 2 - C3 (in the plane of n0)
    Vector3 e = Vector3::Zero(), f = Vector3::Zero();  // e perpendicular to n0, f = n0 x e
    double s2 = 1, s3 = 1, s4 = 1;  // axes 2, 3, 4 along n0 (+1) or against it (-1)
  } k;
};

// Tolerances of the detection: axes within kUrAngleTolerance of parallel or perpendicular, axes 5 and 6
// within kUrDistanceTolerance of meeting. A calibrated URDF (mm-level offsets) passes and is solved by the
// closed form on its nominal structure followed by Newton steps on the true model.
inline constexpr double kUrAngleTolerance = 0.02;     // rad
inline constexpr double kUrDistanceTolerance = 0.01;  // m

std::optional<UrGeometry> detect_ur_geometry(const RobotModel& model);

// Index 0..7 of a closed-form branch name (4 shoulder + 2 elbow + wrist, with L U F = 0), -1 for
// anything else.
int ur_branch_index(const std::string& name);
int ur_branch_index(char shoulder, char elbow, char wrist);  // the same from the three letters
inline constexpr unsigned kAllUrBranches = 0xFFu;

// Every joint's axis (unit) and a point on it, and the tip's pose, root frame, at q = 0: what the
// closed forms are detected from. Empty unless the arm has 6 revolute joints.
struct ZeroAxes {
  std::vector<Vector3> axis, point;
  Pose X_RTip = Pose::Identity();
};
std::optional<ZeroAxes> six_revolute_axes_at_zero(const RobotModel& model);

struct IkSolution {
  std::string branch;      // "LUF", ... or "n0", ...
  JointVector q;           // joint angles, each in (-pi, pi]
  JointVector cos_q, sin_q;  // their cosines and sines, for forward kinematics without trigonometric calls
};
// An IkSolution of q, with its cosines and sines computed.
IkSolution make_ik_solution(std::string branch, const JointVector& q);

// All closed-form solutions for the tip pose X_RTip (up to 8; fewer where the pose is out of reach).
// At the wrist singularity (sin q5 ~ 0) joint 6 takes q6_seed; at the shoulder singularity (the wrist
// point on axis 1) joint 1 takes q1_seed. Calibrated models are polished by Levenberg-Marquardt steps
// on the true model; a solution that misses the pose by more than 1e-10 m / 1e-9 rad is dropped.
// `branches`: a bit set of ur_branch_index() values; only those branches are solved (all by default).
std::vector<IkSolution> solve_ur_ik(const RobotModel& model, const UrGeometry& ur, const Pose& X_RTip,
                                    double q6_seed = 0.0, double q1_seed = 0.0, unsigned branches = kAllUrBranches);
// The same into `out` (cleared first; its capacity is reused: no allocation per call once grown).
void solve_ur_ik(const RobotModel& model, const UrGeometry& ur, const Pose& X_RTip, std::vector<IkSolution>& out,
                 double q6_seed = 0.0, double q1_seed = 0.0, unsigned branches = kAllUrBranches);

struct NumericIkOptions {
  double position_tolerance = 1e-10;  // m
  double rotation_tolerance = 1e-9;   // rad
  int max_iterations = 200;
  // give up once stall_iterations iterations in a row cut the squared pose error by less than
  // stall_factor (a local minimum that is no solution); off, every seed runs to max_iterations (the
  // reference the tests hold the stop to: the same solutions)
  bool stop_when_stalled = true;
  double stall_factor = 0.999;
  int stall_iterations = 20;
};

// Levenberg-Marquardt from `seed`; nullopt when it does not converge to the tolerances.
std::optional<VectorX> solve_numeric_ik(const RobotModel& model, const Pose& X_RTip, const VectorX& seed,
                                        const NumericIkOptions& options = {});

// Numeric solutions from several deterministic seeds (the zero pose, then seeded random poses), distinct
// up to 2 pi per joint, named n0, n1, ... in the order found.
std::vector<IkSolution> solve_numeric_ik_all(const RobotModel& model, const Pose& X_RTip, int seeds = 32,
                                             const NumericIkOptions& options = {});

// Pose error of X against the target: (position error, rotation vector) in the root frame.
Eigen::Matrix<double, 6, 1> pose_error(const Pose& X_target, const Pose& X);

}  // namespace wearplace
