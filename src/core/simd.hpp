#pragma once
// The instruction set of the SIMD kernels (core/simd_lanes.hpp), chosen at run time: AVX2's 4 lanes
// where the CPU has them, else SSE2's 2. The numbers are the same in either.

namespace wearplace::simd {

enum class Isa { kBest, kBaseline };  // the best the CPU has (the default), or SSE2 for tests and benchmarks

bool cpu_has_avx2();
// whether the 4-lane AVX2 kernels run: the CPU has AVX2 and no test or benchmark asked for the baseline
bool use_avx2();
void set_isa(Isa isa);

}  // namespace wearplace::simd
