#pragma once
// A study (docs/study-format.md): the robot and its tool, gravity, the cell, the trajectories and how to
// search. Plain data read from YAML by study_file.cpp; the search stage takes it from here.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cell/cell.hpp"
#include "cell/collision_shapes.hpp"
#include "path/path_spec.hpp"
#include "path/timed_path.hpp"
#include "robot/urdf_loader.hpp"

namespace wearplace {

struct ToolSpec {
  Pose X_Tool0Tcp = Pose::Identity();  // the TCP in tool0
  double mass = 0.0;                   // kg
  Vector3 com = Vector3::Zero();       // in tool0 (m)
  Matrix3 inertia = Matrix3::Zero();   // about the COM, tool0 axes (kg m^2)
  std::vector<Capsule> capsules;       // in tool0
  SourceLocation where;                // robot.tool (its inertia's key when given), for messages
  // a round tool's free roll (robot.tool.roll): the TCP frame may turn about its z axis by a constant
  // angle per trajectory and location, sampled at `samples` angles over a turn
  struct Roll {
    bool free = false;
    int samples = 12;
    SourceLocation where;
  } roll;
};
inline constexpr int kMaxRollSamples = 72;

struct ProcessWrench {
  std::vector<int> segments;  // 0-based segment indices of the path it acts on; empty: the whole path
  Wrench W_Tcp;               // in the TCP frame, acting on the tool (N, N m)
};

// A path given as timed poses (docs/study-format.md, "Recorded paths"): a timed CSV (`wearplace path`'s
// import) or the TCP poses of a UR robot's RTDE log. Its samples are used as they are, in the cell frame
// from t = 0, with no speed of their own: time_scale multiplies the file's times.
struct RecordedPath {
  std::string kind;                 // "timed CSV" or "RTDE log"
  std::vector<PathSample> samples;  // cell frame, t from 0, time_scale applied
  double time_scale = 1.0;
  Pose placement = Pose::Identity();  // the file's frame in the cell (an RTDE log's: the recording robot's base)
};

struct TrajectorySpec {
  std::string name;
  PathSpec path;                        // path.file: where it came from (also for a recorded path)
  std::optional<RecordedPath> recorded;  // a path of timed poses
  double speed = 0.1;   // m/s, replaces the path file's nominal speed (a recorded path: its mean speed)
  double weight = 1.0;  // relative frequency of use
  std::vector<ProcessWrench> wrenches;
  SourceLocation where;
};

struct Mounting {
  std::string name;  // "floor", "ceiling", "wall+x", or "rpy(r,p,y)"
  Matrix3 R = Matrix3::Identity();  // R_mount: X_CB = T(p) R_mount Rz(yaw)
};

struct BoxRegion {
  Vector3 min = Vector3::Zero(), max = Vector3::Zero();
  bool contains(const Vector3& p) const { return (p.array() >= min.array()).all() && (p.array() <= max.array()).all(); }
};

struct SearchSpec {
  std::optional<BoxRegion> region;                // default: the paths' bounding box grown by the reach
  std::vector<Eigen::Vector2d> polygon;           // alternatively an x-y polygon with region's z range
  std::vector<BoxRegion> keep_out;
  double spacing = 0.03;                          // m
  Vector3 anchor = Vector3::Zero();               // grid points are anchor + spacing * integers
  std::optional<double> height;                   // a fixed z: a 2-D search
  std::vector<Mounting> mountings;                // default {floor}
  std::vector<double> yaw;                        // rad, default {0}
  enum class Branches { kBest, kAll, kList } branches = Branches::kBest;
  std::vector<std::string> branch_list;
  struct Reference {
    Vector3 p = Vector3::Zero();
    Mounting mounting;
    double yaw = 0.0;
  };
  std::optional<Reference> reference;
  long max_candidates = 5000000;                  // refused beyond, unless forced
  // past the grid (search.refine): a local optimiser from the best grid locations of distinct basins
  struct Refine {
    bool enabled = true;
    int starts = 5;             // per trajectory and for the task
    int max_evaluations = 200;  // per start
    double tolerance_m = 0.0005;
    SourceLocation where;
  } refine;
  SourceLocation where;
};
inline constexpr int kMaxRefineStarts = 100;
inline constexpr int kMaxRefineEvaluations = 100000;

struct SimulationSpec {
  double dt = 0.008;             // kinematic sample step (s)
  // exact dynamics at most every n-th kinematic sample, cubic between (docs/PERFORMANCE.md: how ff
  // converges with n)
  int dynamics_every = 40;
  bool position_limits = true;
  bool speed_limits = true;
  bool singularity = true;
  double singularity_threshold = 0.01;
  bool collisions = true;
  bool torque_limits = false;
  bool simbody_dynamics = false;  // the search's torques by Simbody itself, not our checked Newton-Euler
};

// What the wear criterion reads (criterion:): which torque.
struct CriterionSpec {
  JointTorque torque = JointTorque::kGear;
  SourceLocation where;  // criterion.torque, for messages
};

// A 7-axis arm's redundancy (robot.redundancy): its free joint held along the path at each of a few
// values, each value a 6-joint arm of its own (docs/robot-model.md, "7-axis arms").
struct RedundancySpec {
  std::string free_joint;      // empty: the chain's third joint
  std::vector<double> values;  // SI (rad or m), as given; empty: `samples` over the joint's range
  bool degrees = true;         // given as values_deg (else values_m)
  int samples = 7;
  bool given = false;          // robot.redundancy is in the study
  SourceLocation where;
};
inline constexpr int kMaxRedundancySamples = 64;

// How recordings of the real robot are read (docs/measurement.md): other recorders' column names for
// RTDE's fields, and the motor torque constants for torques from currents.
struct MeasurementSpec {
  // an RTDE field (rtde_fields()) -> the recorder's column name; {j} / {J}: the joint's 0- / 1-based index
  std::map<std::string, std::string> rtde_columns;
  std::vector<double> torque_constants;  // N m per A, one per joint; empty: not given
  SourceLocation where;                  // the measurement key
};
// The RTDE output fields the log reader takes: timestamp, actual_q, actual_qd, target_q, ...
const std::vector<std::string>& rtde_fields();

struct StudySpec {
  std::string name;
  std::string file;      // the study file ("" when parsed from text)
  std::string base_dir;  // relative paths resolve against it
  std::string robot_urdf = "ur3";
  RobotLoadOptions robot_options;
  RedundancySpec redundancy;
  ToolSpec tool;
  Vector3 gravity = Vector3(0.0, 0.0, -9.81);  // cell frame
  CellSpec cell;
  std::vector<TrajectorySpec> trajectories;
  SearchSpec search;
  SimulationSpec simulation;
  CriterionSpec criterion;
  MeasurementSpec measurement;
};

// The folder-safe form of a study name: lower case letters, digits and dashes.
std::string slug(const std::string& name);

// Reads a study file; every problem is an InputError (exit code 2) naming file, line and key, with every
// unknown key listed with a suggestion.
StudySpec load_study_file(const std::string& file);
// A drives file (robot.drives: FILE): a map of joint name to {armature, viscous, coulomb, offset}.
std::map<std::string, Drive> load_drive_file(const std::string& file);
StudySpec parse_study(const std::string& text, const std::string& name, const std::string& base_dir);

}  // namespace wearplace
