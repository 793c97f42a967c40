#pragma once
// The arm as the kinematics follows it (ArmVariant): a 6-axis arm as it is, a 7-axis arm once per value of
// its free joint (robot.redundancy; docs/robot-model.md, "7-axis arms"), each with its closed form when
// the held chain has one.

#include <vector>

#include "problem/problem.hpp"

namespace wearplace {

// The free joint of a 7-axis arm when robot.redundancy names none: the chain's third joint (the
// upper-arm rotation of the SRS arms: iiwa, Panda, Kinova Gen3, Yaskawa SIA).
inline constexpr int kDefaultFreeJoint = 2;

// The variants of `model` (the whole arm) for `study`; InputError for a redundancy that does not fit the
// arm (a 6-axis arm, an unknown or locked free joint, values outside its limits or in the wrong unit).
std::vector<ArmVariant> make_arm_variants(const StudySpec& study, const RobotModel& model, Diagnostics& diagnostics);

// The values a free joint is held at for `samples` over its range [q_min, q_max] (a continuous joint's:
// one turn): the centres of `samples` equal parts, rounded to whole degrees (or millimetres), each once.
std::vector<double> free_joint_samples(const Joint& joint, int samples);

// A held joint's value as branch names show it: "+30" (degrees), "0", "+0.25m".
std::string held_value(const Joint& joint, double value);
// The branch prefix of a joint (chain index `index`) held at `value`: "j3=+30/", "j3=0/", "j1=+0.25m/".
std::string held_prefix(int index, const Joint& joint, double value);

}  // namespace wearplace
