#pragma once
// A path with its geometry, orientation and speed profile: the TCP pose, twist and acceleration at any
// time, computed analytically (not by finite differences), and sampled at a fixed step.
//
// Orientation is a function of arc length s, so everything geometric is shared by every speed of a path:
//   v = p' sdot,  a = p'' sdot^2 + p' sddot,  w = w_s sdot,  alpha = w_s' sdot^2 + w_s sddot.

#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "path/geometry.hpp"
#include "path/profile.hpp"

namespace wearplace {

// One sample of the TCP in the cell frame C.
struct PathSample {
  double t = 0.0;                                     // s
  Vector3 p = Vector3::Zero();                        // position (m)
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // orientation R_CT (sign kept continuous)
  Vector3 v = Vector3::Zero(), w = Vector3::Zero();   // linear (m/s) and angular (rad/s) velocity
  Vector3 a = Vector3::Zero(), alpha = Vector3::Zero();  // linear (m/s^2) and angular (rad/s^2) acceleration
  double s = 0.0, sd = 0.0, sdd = 0.0;                // path parameter (m) and its derivatives
};

struct PathSummary {
  double length = 0.0;                 // m
  double duration = 0.0;               // s
  double max_speed = 0.0;              // m/s
  double max_tangential_accel = 0.0;   // m/s^2
  double max_centripetal_accel = 0.0;  // m/s^2 (v^2 / r at cruise speed over arcs and blends)
  double max_angular_speed = 0.0;      // rad/s
  // the speed asked (the timing's, times a segment's fraction) against the most the reorientation limits
  // allow, on the piece where that ratio is lowest: 1 when they bind nowhere
  double speed_ratio = 1.0;
  double limited_speed = 0.0;          // m/s, that piece's bound
  std::string binding_limit;           // "angular_speed_deg" or "angular_accel_deg"; empty when none binds
  int limited_segment = -1;            // 0-based
};

// The pose of the path at arc length s and its derivatives with respect to s.
struct GeometricPoint {
  Vector3 p, dp, ddp;    // position, unit tangent, curvature vector
  Matrix3 R;             // R_CT
  Vector3 w_s, dw_s;     // angular velocity per unit s (rad/m) and its derivative (rad/m^2), in C
};

// Whether two paths have the same geometry and orientation (everything but their timing): their
// trajectories then share q(s), and the search follows them together (docs/conventions.md, Numerics).
bool same_geometry(const PathSpec& a, const PathSpec& b);

// Below this share of the speed asked, a path whose reorientation limits hold it back is warned of.
inline constexpr double kSpeedWarningRatio = 0.9;

// A path sampled into more samples than this is refused before the samples are made.
inline constexpr double kMaxPathSamples = 2e6;

class TimedPath {
 public:
  // Warnings (centripetal acceleration above the threshold) go to `diagnostics` when given.
  static TimedPath build(const PathSpec& spec, Diagnostics* diagnostics = nullptr);

  GeometricPoint at_s(double s) const;
  PathSample at(double t) const;
  // t = 0, dt, 2 dt, ... and the last sample exactly at T (after a shorter last step, unless T is a
  // multiple of dt within 1e-9 s); quaternion signs continuous
  std::vector<PathSample> sample(double dt) const;
  // the sample where the TCP first is at arc length s (0 <= s <= length): the geometry at exactly s, the
  // time and s derivatives from the profile
  PathSample at_arc_length(double s) const;
  // times of piece joins, profile phase changes, orientation windows and (following the tangent) the
  // ends of the turn-rate ramps on arcs, ascending, from 0 to T: where accelerations or their rates jump
  std::vector<double> breakpoints() const;
  // the arc lengths where the geometry's derivatives by s (or their rates) jump, whatever the timing:
  // piece joins, orientation windows' ends, turn-rate ramp ends; ascending, from 0 to the length
  std::vector<double> geometric_breakpoints() const;

  const PathSpec& spec() const { return spec_; }
  const PathGeometry& geometry() const { return geometry_; }
  const SpeedProfile& profile() const { return profile_; }
  double duration() const { return profile_.duration; }
  double length() const { return geometry_.length; }
  const PathSummary& summary() const { return summary_; }

 private:
  struct Window {  // orientation turns from R_a by angle theta about axis_T (tool frame) over [s_a, s_b]
    double s_a = 0.0, s_b = 0.0;
    Matrix3 R_a = Matrix3::Identity();
    Vector3 axis_T = Vector3::UnitZ();
    double theta = 0.0;
  };
  GeometricPoint orientation_at(double s, const PathPiece::Point& point) const;
  static PathSample make_sample(double t, const SpeedProfile::State& st, const GeometricPoint& g);

  PathSpec spec_;
  PathGeometry geometry_;
  SpeedProfile profile_;
  std::vector<Window> windows_;  // fixed / waypoint orientation; empty when following the tangent
  PathSummary summary_;
};

}  // namespace wearplace
