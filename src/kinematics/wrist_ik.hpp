#pragma once
// The closed-form inverse kinematics of 6R industrial arms with a spherical wrist (the ortho-parallel
// basis of ABB, KUKA, Fanuc, Staubli, Yaskawa and Kawasaki arms, after Brandstoetter, Angerer and
// Hofbaur 2014): axis 2 perpendicular to axis 1, axis 3 parallel to axis 2, axes 4, 5 and 6 meeting in
// the wrist centre with 4 and 6 parallel and 5 perpendicular to both at q = 0. Detected from the joint
// frames of the model at q = 0, whatever their offsets and axis signs; solved by the product of
// exponentials of those axes, so no parameter table is needed.
//
// Branch names, three letters: shoulder F/B (the two solutions of joint 1, F for the larger root of
// its equation), elbow U/D (the two of joints 2 and 3, U for the positive angle at joint 3 in the plane
// of axis 2), wrist P/N (q5 positive or negative).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/inverse_kinematics.hpp"

namespace wearplace {

struct WristGeometry {
  std::array<Vector3, 6> a;  // axis directions at q = 0, root frame (unit, with the URDF's signs)
  Vector3 o1, o2, o3;        // a point on axes 1, 2 and 3 at q = 0
  Vector3 c0;                // the wrist centre at q = 0
  Vector3 d_Tip;             // the wrist centre in the tip frame (constant)
  Matrix3 R_Tip0;            // the tip's orientation at q = 0
  double b = 0.0;            // a2 . (c0 - o1): the lateral offset of the wrist from axis 1
  double s3 = 1.0, s6 = 1.0; // axis 3 along axis 2 (+1) or against it; axis 6 along axis 4 or against
  double deviation = 0.0;    // how far the model is from the ideal structure (rad or m)
};

// Within these of parallel, perpendicular and meeting, an arm takes the closed form.
inline constexpr double kWristTolerance = 1e-9;

std::optional<WristGeometry> detect_wrist_geometry(const RobotModel& model);

// Every closed-form solution for the tip pose X_RTip (up to 8), each with its branch name; at the
// wrist singularity (sin q5 ~ 0) joint 4 takes q4_seed.
void solve_wrist_ik(const WristGeometry& g, const Pose& X_RTip, std::vector<IkSolution>& out, double q4_seed = 0.0);

}  // namespace wearplace
