#pragma once
// The due test of CollisionWorld::step (clearance.cpp), written once for a lane count W: the
// displacement bound of each item (a capsule, or a self-collision pair) and whether its slack is spent.
// Included by clearance.cpp (SSE2, W = 2) and displacement_due_avx2.cpp (AVX2, W = 4) only; internal
// linkage (an unnamed namespace), and no other header's inline functions, so that the -mavx2
// compilation never stands in for the other at link time. Only +, -, * and >= of lanes
// (core/simd_lanes.hpp), each lane on its own: every lane width gives each item the numbers it would
// have alone.

#include <cstddef>
#include <cstdint>

#include "core/simd_lanes.hpp"

namespace wearplace {
namespace due {

struct Items {
  std::size_t padded = 0;          // items, padded to whole lanes of the widest kernel
  int n = 0;                       // joints
  const double* lever = nullptr;   // [joint * padded + item]
  const double* margin = nullptr;  // [item]
};

namespace {

// Items [base, base + 64) (up to items.padded): moved[i] = the sum over joints j, from the last down,
// of lever[j][i] * swept[j]; bit i - base set where the slack known[i] - (moved[i] - moved_at_check[i])
// is not at least margin[i] (NaN: set). N: the joint count where it is known when compiling (the loop
// over joints unrolled), else 0.
template <int W, int N>
std::uint64_t due_bits_for(const Items& items, std::size_t base, const double* swept, const double* known, const double* moved_at_check,
                           double* moved) {
  using Lanes = typename simd::Width<W>::Lane;
  constexpr int kMax = N > 0 ? N : 16;
  const int n = N > 0 ? N : items.n;
  const std::size_t padded = items.padded;
  const std::size_t end = padded < base + 64 ? padded : base + 64;
  Lanes s[kMax];
  for (int j = 0; j < n; ++j) s[j] = Lanes{} + swept[j];
  std::uint64_t bits = 0;
  for (std::size_t i = base; i < end; i += W) {
    Lanes d = Lanes{} * 0.0;  // +0 in every lane
    for (int j = n - 1; j >= 0; --j) {
      Lanes r;
      __builtin_memcpy(&r, items.lever + static_cast<std::size_t>(j) * padded + i, sizeof(Lanes));
      d = d + r * s[j];
    }
    __builtin_memcpy(moved + i, &d, sizeof(Lanes));
    Lanes k, at, m;
    __builtin_memcpy(&k, known + i, sizeof(Lanes));
    __builtin_memcpy(&at, moved_at_check + i, sizeof(Lanes));
    __builtin_memcpy(&m, items.margin + i, sizeof(Lanes));
    // the lanes not surely clear (their mask is 0)
    bits |= static_cast<std::uint64_t>(simd::Lanes<Lanes>::failed((k - (d - at)) >= m)) << (i - base);
  }
  return bits;
}

template <int W>
std::uint64_t due_bits(const Items& items, std::size_t base, const double* swept, const double* known, const double* moved_at_check,
                       double* moved) {
  return items.n == 6 ? due_bits_for<W, 6>(items, base, swept, known, moved_at_check, moved)
                      : due_bits_for<W, 0>(items, base, swept, known, moved_at_check, moved);
}

}  // namespace

// due_bits<4> compiled for AVX2 (displacement_due_avx2.cpp): call only where the CPU has it
std::uint64_t due_bits_avx2(const Items& items, std::size_t base, const double* swept, const double* known, const double* moved_at_check,
                            double* moved);

}  // namespace due
}  // namespace wearplace
