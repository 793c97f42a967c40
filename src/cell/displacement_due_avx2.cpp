// The clearance's due test in 4 lanes, compiled for AVX2 (this file alone has -mavx2, see
// src/CMakeLists.txt); called only where the CPU has it. No FMA: the numbers are those of the SSE2
// build. It includes nothing but the kernel, which uses no other header's inline functions.
#include "cell/displacement_due.hpp"

namespace wearplace::due {

std::uint64_t due_bits_avx2(const Items& items, std::size_t base, const double* swept, const double* known, const double* moved_at_check,
                            double* moved) {
  return due_bits<4>(items, base, swept, known, moved_at_check, moved);
}

}  // namespace wearplace::due
