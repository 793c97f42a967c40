#pragma once
// The lane arithmetic of ArmLanes (arm_lanes.hpp), written once for a lane type T: double (one state),
// or a GCC vector of 2 (SSE2) or 4 (AVX2) doubles. Included by arm_lanes.cpp and arm_lanes_avx2.cpp
// only, each of which compiles it for its own instruction set; everything here has internal linkage
// (an unnamed namespace), so the two compilations never stand in for each other at link time.
//
// Only +, -, *, / and comparisons of lanes (core/simd_lanes.hpp), each lane on its own; both files are
// compiled with -ffp-contract=off (no fused multiply-add). No Eigen and no other header's inline
// functions here (see simd_lanes.hpp): the arm and the target come as plain structs.

#include <cstdint>

#include "core/simd_lanes.hpp"
#include "kinematics/arm_lanes_types.hpp"

namespace wearplace {
namespace lanes {

namespace {

using simd::Lane2;
using simd::Lane4;
using simd::Lanes;
using simd::Mask2;
using simd::Mask4;

// 3 x 3 matrices as columns: M[col][row]
template <class T>
struct M3 {
  T m[3][3];
};

template <class T>
inline void cross(const T* a, const T* b, T* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// A * B, each entry summed over k in order
template <class T>
inline M3<T> product(const M3<T>& A, const M3<T>& B) {
  M3<T> out;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out.m[c][r] = A.m[0][r] * B.m[c][0] + A.m[1][r] * B.m[c][1] + A.m[2][r] * B.m[c][2];
  return out;
}

// the inverse of M where |det M| >= min_ratio |c0| |c1| |c2| (the cofactor columns), as invert3 in
// joint_rates.cpp; `ok` false elsewhere
template <class T>
inline M3<T> invert3(const M3<T>& M, double min_ratio, typename Lanes<T>::Mask& ok) {
  T c[3][3];
  cross(M.m[1], M.m[2], c[0]);
  cross(M.m[2], M.m[0], c[1]);
  cross(M.m[0], M.m[1], c[2]);
  const T det = M.m[0][0] * c[0][0] + M.m[0][1] * c[0][1] + M.m[0][2] * c[0][2];
  auto sq = [](const T* v) { return v[0] * v[0] + v[1] * v[1] + v[2] * v[2]; };
  const T scale2 = sq(M.m[0]) * sq(M.m[1]) * sq(M.m[2]);
  const double r2 = min_ratio * min_ratio;
  // det - det is 0 for a finite det, NaN otherwise
  ok = (det * det >= r2 * scale2) & (scale2 > 0.0) & (det - det == 0.0);
  const T s = 1.0 / det;
  M3<T> inv;  // row i is s times cofactor column i
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) inv.m[j][i] = s * c[i][j];
  return inv;
}

// S^-1 e, max |.|, |S^-1|_F^2 and S^-1 V for S^-1 held as inv[col][row]
template <class T>
inline void arm_products(const T (&inv)[6][6], const T* e, const T* V, T* newton, T& size, T& sq_norm, T* rates) {
  for (int r = 0; r < 6; ++r) {
    T n = inv[0][r] * e[0];
    T v = inv[0][r] * V[0];
    for (int k = 1; k < 6; ++k) {
      n = n + inv[k][r] * e[k];
      v = v + inv[k][r] * V[k];
    }
    newton[r] = n;
    rates[r] = v;
  }
  size = Lanes<T>::abs(newton[0]);
  for (int r = 1; r < 6; ++r) {
    const T a = Lanes<T>::abs(newton[r]);
    size = Lanes<T>::select(size < a, a, size);
  }
  sq_norm = inv[0][0] * inv[0][0];
  for (int c = 0; c < 6; ++c)
    for (int r = c == 0 ? 1 : 0; r < 6; ++r) sq_norm = sq_norm + inv[c][r] * inv[c][r];
}

// a 6-vector of lanes into each lane's 6 doubles
template <class T>
inline void store6(const T* v, double* const* to) {
  Lanes<T>::store4(v[0], v[1], v[2], v[3], to, 0);
  Lanes<T>::store(v[4], to, 4);
  Lanes<T>::store(v[5], to, 5);
}

// The joint accelerations q'' = S^-1 D (A - bias) of the kernel's lanes, with the bias acceleration
// Jdot qdot at qdot = the rates (a forward recursion with qddot = 0, as calc_tip_bias_acceleration),
// from the kernel's poses (R, p of bodies 0 to 6, the TCP) and S^-1
template <class T>
inline void arm_accelerations(const M3<T> (&R)[7], const T (&p)[7][3], const T (&tcp)[3], const Target& target, const T (&inv)[6][6],
                              const T (&rates)[6], const LaneTargets& out) {
  using Ln = Lanes<T>;
  T w[3], al[3], a[3], o[3], t1[3], t2[3], t3[3], u[3];
  for (int r = 0; r < 3; ++r) {
    w[r] = R[1].m[2][r] * rates[0];  // the root at rest: the first joint adds its angular velocity only
    al[r] = Ln::broadcast(0.0);
    a[r] = Ln::broadcast(0.0);
    o[r] = p[1][r];
  }
  for (int i = 1; i < 6; ++i) {
    const T* axis = R[i + 1].m[2];
    T rr[3];
    for (int r = 0; r < 3; ++r) rr[r] = p[i + 1][r] - o[r];
    cross(al, rr, t1);
    cross(w, rr, t2);
    cross(w, t2, t3);
    for (int r = 0; r < 3; ++r) {
      a[r] = a[r] + (t1[r] + t3[r]);
      u[r] = axis[r] * rates[i];
    }
    cross(w, u, t1);
    for (int r = 0; r < 3; ++r) {
      al[r] = al[r] + t1[r];
      w[r] = w[r] + u[r];
      o[r] = p[i + 1][r];
    }
  }
  T rr[3], x[6];
  for (int r = 0; r < 3; ++r) rr[r] = tcp[r] - o[r];
  cross(al, rr, t1);
  cross(w, rr, t2);
  cross(w, t2, t3);
  for (int r = 0; r < 3; ++r) {
    x[r] = (target.A[r] - (a[r] + (t1[r] + t3[r]))) * target.inv_reach;
    x[3 + r] = target.A[3 + r] - al[r];
  }
  T ddq[6];
  for (int r = 0; r < 6; ++r) {
    ddq[r] = inv[0][r] * x[0];
    for (int k = 1; k < 6; ++k) ddq[r] = ddq[r] + inv[k][r] * x[k];
  }
  store6(ddq, out.accelerations);
}

// The kernel for Lanes<T>::L states (pointers per lane); returns the lanes whose blocks failed, as
// bits: their S^-1, newton, newton_size, inv_sq_norm, rates and accelerations are to be made by the
// caller.
template <class T>
int arm_kernel(const Layout& layout, const Target& target, const double* const* q_c, const double* const* q_s,
               const LaneTargets& out) {
  using Ln = Lanes<T>;
  // forward kinematics: body i + 1 = body i * X_PJ * Rz(q_i), the joint frames' turns as axis maps
  M3<T> R[7];
  T p[7][3];
  for (int col = 0; col < 3; ++col)
    for (int r = 0; r < 3; ++r) R[0].m[col][r] = Ln::broadcast(col == r ? 1.0 : 0.0);
  for (int r = 0; r < 3; ++r) p[0][r] = Ln::broadcast(0.0);
  for (int i = 0; i < 6; ++i) {
    const Layout::Link& m = layout.links[i];
    const T c = Ln::load(q_c, i), s = Ln::load(q_s, i);
    const T* x = R[i].m[m.index[0]];
    const T* y = R[i].m[m.index[1]];
    const T* z = R[i].m[m.index[2]];
    const T cx = c * m.sign[0], sy = s * m.sign[1], cy = c * m.sign[1], sx = s * m.sign[0];
    for (int r = 0; r < 3; ++r) {
      R[i + 1].m[0][r] = cx * x[r] + sy * y[r];
      R[i + 1].m[1][r] = cy * y[r] - sx * x[r];
      R[i + 1].m[2][r] = m.sign[2] * z[r];
    }
    for (int r = 0; r < 3; ++r) {
      if (m.offset_count == 0) {
        p[i + 1][r] = p[i][r];
        continue;
      }
      T d = R[i].m[m.offset_axis[0]][r] * m.offset_value[0];
      for (int a = 1; a < m.offset_count; ++a) d = d + R[i].m[m.offset_axis[a]][r] * m.offset_value[a];
      p[i + 1][r] = p[i][r] + d;
    }
  }
  // the tip frame in body 6
  const int tb = layout.tip_body;
  M3<T> Rt;
  if (layout.tip_exact) {
    for (int col = 0; col < 3; ++col)
      for (int r = 0; r < 3; ++r) Rt.m[col][r] = layout.tip_sign[col] * R[tb].m[layout.tip_index[col]][r];
  } else {
    M3<T> B;
    for (int col = 0; col < 3; ++col)
      for (int r = 0; r < 3; ++r) B.m[col][r] = Ln::broadcast(layout.R_BTip[col][r]);
    Rt = product(R[tb], B);
  }
  T pt[3];
  for (int r = 0; r < 3; ++r) {
    if (layout.tip_offset_count == 0) {
      pt[r] = p[tb][r];
      continue;
    }
    T d = R[tb].m[layout.tip_offset_axis[0]][r] * layout.tip_offset_value[0];
    for (int a = 1; a < layout.tip_offset_count; ++a) d = d + R[tb].m[layout.tip_offset_axis[a]][r] * layout.tip_offset_value[a];
    pt[r] = d + p[tb][r];
  }
  for (int b = 0; b < 7; ++b) {
    const M3<T>& Rb = b < 6 ? R[b + 1] : Rt;
    const T* pb = b < 6 ? p[b + 1] : pt;
    // the whole 4 x 4 matrix, its bottom row [0 0 0 1] with it (unchanged: an isometry's)
    const T zero = Ln::broadcast(0.0), one = Ln::broadcast(1.0);
    for (int col = 0; col < 3; ++col) Ln::store4(Rb.m[col][0], Rb.m[col][1], Rb.m[col][2], zero, out.body[b], 4 * col);
    Ln::store4(pb[0], pb[1], pb[2], one, out.body[b], 12);
  }
  // the TCP: R_tip p_TipTcp + p_tip
  T tcp[3];
  const double* pc = target.p_TipTcp;
  for (int r = 0; r < 3; ++r) tcp[r] = Rt.m[0][r] * pc[0] + Rt.m[1][r] * pc[1] + Rt.m[2][r] * pc[2] + pt[r];
  // the Jacobian's columns [z_i x (tcp - p_i); z_i] with z_i the axis of joint i (z of body i + 1), and
  // S with the linear rows times 1 / reach (J itself is not stored: calc_tip_jacobian gives its bits
  // from the poses, where it is needed)
  T J[6][6], S[6][6];
  for (int i = 0; i < 6; ++i) {
    const T* axis = R[i + 1].m[2];
    T d[3];
    for (int r = 0; r < 3; ++r) d[r] = tcp[r] - p[i + 1][r];
    cross(axis, d, J[i]);
    for (int r = 0; r < 3; ++r) J[i][3 + r] = axis[r];
    for (int r = 0; r < 3; ++r) {
      S[i][r] = J[i][r] * target.inv_reach;
      S[i][3 + r] = J[i][3 + r];
    }
  }
  // the residual towards the target: position (scaled) and the small rotation of R_target R_tip^T
  T e[6];
  for (int r = 0; r < 3; ++r) e[r] = (target.p_tcp[r] - tcp[r]) * target.inv_reach;
  auto rot = [&](int i, int j) {  // (R_target R_tip^T)(i, j)
    const double* A = target.R_tip[i];
    return A[0] * Rt.m[0][j] + A[1] * Rt.m[1][j] + A[2] * Rt.m[2][j];
  };
  e[3] = 0.5 * (rot(2, 1) - rot(1, 2));
  e[4] = 0.5 * (rot(0, 2) - rot(2, 0));
  e[5] = 0.5 * (rot(1, 0) - rot(0, 1));
  store6(e, out.residual);
  // S^-1 by blocks S = [P Q; Rw D]: Di = D^-1, X = Q Di, C = P - X Rw, lower = -(Di Rw) C^-1,
  // S^-1 = [C^-1, -C^-1 X; lower, Di - lower X]
  M3<T> P, Q, Rw, D;
  for (int col = 0; col < 3; ++col)
    for (int r = 0; r < 3; ++r) {
      P.m[col][r] = S[col][r];
      Q.m[col][r] = S[3 + col][r];
      Rw.m[col][r] = S[col][3 + r];
      D.m[col][r] = S[3 + col][3 + r];
    }
  typename Ln::Mask ok_D, ok_C;
  const M3<T> Di = invert3(D, 0.05, ok_D);
  const M3<T> X = product(Q, Di);
  const M3<T> XR = product(X, Rw);
  M3<T> C;
  for (int col = 0; col < 3; ++col)
    for (int r = 0; r < 3; ++r) C.m[col][r] = P.m[col][r] - XR.m[col][r];
  const M3<T> Ci = invert3(C, 1e-12, ok_C);
  const M3<T> DiR = product(Di, Rw);
  const M3<T> DiRCi = product(DiR, Ci);
  const M3<T> CiX = product(Ci, X);
  M3<T> lower;
  for (int col = 0; col < 3; ++col)
    for (int r = 0; r < 3; ++r) lower.m[col][r] = -DiRCi.m[col][r];
  const M3<T> lowerX = product(lower, X);
  T inv[6][6];
  for (int col = 0; col < 3; ++col)
    for (int r = 0; r < 3; ++r) {
      inv[col][r] = Ci.m[col][r];
      inv[3 + col][r] = -CiX.m[col][r];
      inv[col][3 + r] = lower.m[col][r];
      inv[3 + col][3 + r] = Di.m[col][r] - lowerX.m[col][r];
    }
  T V[6];
  for (int r = 0; r < 6; ++r) V[r] = Ln::broadcast(target.V_scaled[r]);
  T newton[6], rates[6], size, sq_norm;
  arm_products(inv, e, V, newton, size, sq_norm, rates);
  if (out.want_accelerations) arm_accelerations<T>(R, p, tcp, target, inv, rates, out);
  // S^-1 column-major: 36 entries in 9 runs of 4
  const T* flat = &inv[0][0];
  for (int i = 0; i < 36; i += 4) Ln::store4(flat[i], flat[i + 1], flat[i + 2], flat[i + 3], out.S_inv, i);
  store6(newton, out.newton);
  store6(rates, out.rates);
  Ln::store(size, out.scalars, 0);
  Ln::store(sq_norm, out.scalars, 1);
  return Ln::failed(ok_D & ok_C);
}

}  // namespace
}  // namespace lanes
}  // namespace wearplace
