#include "core/simd.hpp"

#include <atomic>

namespace wearplace::simd {

namespace {
std::atomic<bool> baseline_only{false};
}  // namespace

bool cpu_has_avx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}

bool use_avx2() { return cpu_has_avx2() && !baseline_only.load(std::memory_order_relaxed); }

void set_isa(Isa isa) { baseline_only = isa == Isa::kBaseline; }

}  // namespace wearplace::simd
