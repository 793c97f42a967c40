// The 4-lane kernel of ArmLanes compiled for AVX2 (this file alone has -mavx2, see
// src/CMakeLists.txt); called only where the CPU has it. No FMA: the lanes' numbers are those of the
// SSE2 build. It includes nothing but the kernel, which uses no other header's inline functions.
#include "kinematics/arm_lanes_kernel.hpp"

namespace wearplace::lanes {

int kernel4_avx2(const Layout& layout, const Target& target, const double* const* c, const double* const* s, const LaneTargets& out) {
  return arm_kernel<Lane4>(layout, target, c, s, out);
}

}  // namespace wearplace::lanes
