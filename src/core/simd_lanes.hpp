#pragma once
// SIMD lanes of doubles for the kernels written once for a lane width and compiled once per instruction
// set (the tracker's arm lanes, kinematics/arm_lanes_kernel.hpp; the clearance's due test,
// cell/displacement_due.hpp): GCC vectors of 2 (SSE2, every x86-64) or 4 (AVX2) doubles, or one plain
// double, and the per-lane operations the kernels use. Each lane does its own IEEE operations, so a
// value is the same bit for bit in any width. simd.hpp chooses the width at run time.
//
// Everything here has internal linkage (an unnamed namespace) and no other header's inline functions:
// a -mavx2 compilation of an inline function shared with other files could be the copy the linker
// keeps for all of them, and fault on a CPU without AVX2.

#include <cstdint>

namespace wearplace {
namespace simd {

namespace {

using Lane4 = double __attribute__((vector_size(32)));  // AVX2 registers
using Mask4 = std::int64_t __attribute__((vector_size(32)));
using Lane2 = double __attribute__((vector_size(16)));  // SSE2 registers (every x86-64)
using Mask2 = std::int64_t __attribute__((vector_size(16)));

// lane shuffles: GCC's __builtin_shuffle, clang's __builtin_shufflevector (the fuzz build is clang's)
#if defined(__clang__)
#define WEARPLACE_SHUFFLE2(a, b, i, j) __builtin_shufflevector(a, b, i, j)
#define WEARPLACE_SHUFFLE4(a, b, i, j, k, l) __builtin_shufflevector(a, b, i, j, k, l)
#else
#define WEARPLACE_SHUFFLE2(a, b, i, j) __builtin_shuffle(a, b, Mask2{i, j})
#define WEARPLACE_SHUFFLE4(a, b, i, j, k, l) __builtin_shuffle(a, b, Mask4{i, j, k, l})
#endif

// the lane type of a width (GCC takes a vector size only where it is not a template's parameter)
template <int W>
struct Width;
template <>
struct Width<2> {
  using Lane = Lane2;
};
template <>
struct Width<4> {
  using Lane = Lane4;
};

// per lane type: its width L, its comparison mask, loads and stores through one pointer per lane,
// select, abs, and `failed` (the lanes whose mask is not set, as bits)
template <class T>
struct Lanes;

template <>
struct Lanes<double> {
  static constexpr int L = 1;
  using Mask = bool;
  static double load(const double* const* p, int offset) { return p[0][offset]; }
  static double broadcast(double v) { return v; }
  static void store(double v, double* const* p, int offset) { p[0][offset] = v; }
  static void store4(double v0, double v1, double v2, double v3, double* const* p, int offset) {
    double* d = p[0] + offset;
    d[0] = v0;
    d[1] = v1;
    d[2] = v2;
    d[3] = v3;
  }
  static double select(bool m, double a, double b) { return m ? a : b; }
  static double abs(double x) { return x < 0.0 ? -x : x; }
  static int failed(bool ok) { return ok ? 0 : 1; }
};

#ifdef __AVX__  // (the 4-lane operations only where they are compiled for AVX)
template <>
struct Lanes<Lane4> {
  static constexpr int L = 4;
  using Mask = Mask4;
  static Lane4 load(const double* const* p, int offset) { return Lane4{p[0][offset], p[1][offset], p[2][offset], p[3][offset]}; }
  static Lane4 broadcast(double v) { return Lane4{v, v, v, v}; }
  static void store(Lane4 v, double* const* p, int offset) {
    p[0][offset] = v[0];
    p[1][offset] = v[1];
    p[2][offset] = v[2];
    p[3][offset] = v[3];
  }
  // p[l][offset + i] = v_i[l], i = 0..3: the 4 x 4 block transposed in registers, one store per lane
  // (data movement only: the values are the lanes' own)
  static void store4(Lane4 v0, Lane4 v1, Lane4 v2, Lane4 v3, double* const* p, int offset) {
    const Lane4 t0 = WEARPLACE_SHUFFLE4(v0, v1, 0, 4, 2, 6), t1 = WEARPLACE_SHUFFLE4(v0, v1, 1, 5, 3, 7);
    const Lane4 t2 = WEARPLACE_SHUFFLE4(v2, v3, 0, 4, 2, 6), t3 = WEARPLACE_SHUFFLE4(v2, v3, 1, 5, 3, 7);
    const Lane4 l0 = WEARPLACE_SHUFFLE4(t0, t2, 0, 1, 4, 5), l1 = WEARPLACE_SHUFFLE4(t1, t3, 0, 1, 4, 5);
    const Lane4 l2 = WEARPLACE_SHUFFLE4(t0, t2, 2, 3, 6, 7), l3 = WEARPLACE_SHUFFLE4(t1, t3, 2, 3, 6, 7);
    __builtin_memcpy(p[0] + offset, &l0, sizeof(Lane4));
    __builtin_memcpy(p[1] + offset, &l1, sizeof(Lane4));
    __builtin_memcpy(p[2] + offset, &l2, sizeof(Lane4));
    __builtin_memcpy(p[3] + offset, &l3, sizeof(Lane4));
  }
  static Lane4 select(Mask4 m, Lane4 a, Lane4 b) {
    return reinterpret_cast<Lane4>((reinterpret_cast<Mask4>(a) & m) | (reinterpret_cast<Mask4>(b) & ~m));
  }
  static Lane4 abs(Lane4 x) { return select(x < 0.0, -x, x); }
  static int failed(Mask4 ok) { return __builtin_ia32_movmskpd256(reinterpret_cast<Lane4>(ok)) ^ 0xF; }
};
#endif

template <>
struct Lanes<Lane2> {
  static constexpr int L = 2;
  using Mask = Mask2;
  static Lane2 load(const double* const* p, int offset) { return Lane2{p[0][offset], p[1][offset]}; }
  static Lane2 broadcast(double v) { return Lane2{v, v}; }
  static void store(Lane2 v, double* const* p, int offset) {
    p[0][offset] = v[0];
    p[1][offset] = v[1];
  }
  // p[l][offset + i] = v_i[l], i = 0..3 (pairs transposed in registers)
  static void store4(Lane2 v0, Lane2 v1, Lane2 v2, Lane2 v3, double* const* p, int offset) {
    const Lane2 a0 = WEARPLACE_SHUFFLE2(v0, v1, 0, 2), b0 = WEARPLACE_SHUFFLE2(v2, v3, 0, 2);
    const Lane2 a1 = WEARPLACE_SHUFFLE2(v0, v1, 1, 3), b1 = WEARPLACE_SHUFFLE2(v2, v3, 1, 3);
    __builtin_memcpy(p[0] + offset, &a0, sizeof(Lane2));
    __builtin_memcpy(p[0] + offset + 2, &b0, sizeof(Lane2));
    __builtin_memcpy(p[1] + offset, &a1, sizeof(Lane2));
    __builtin_memcpy(p[1] + offset + 2, &b1, sizeof(Lane2));
  }
  static Lane2 select(Mask2 m, Lane2 a, Lane2 b) {
    return reinterpret_cast<Lane2>((reinterpret_cast<Mask2>(a) & m) | (reinterpret_cast<Mask2>(b) & ~m));
  }
  static Lane2 abs(Lane2 x) { return select(x < 0.0, -x, x); }
  static int failed(Mask2 ok) { return __builtin_ia32_movmskpd(reinterpret_cast<Lane2>(ok)) ^ 0x3; }
};

}  // namespace

}  // namespace simd
}  // namespace wearplace
