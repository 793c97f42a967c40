#pragma once
// A brute-force distance oracle, written independently of src/cell/distance.cpp: point-triangle by
// projection onto the plane (barycentric coordinates from the normal equations) or else the nearest
// edge; segment-to-anything by a ternary search of the distance along the segment, which is a convex
// function of the segment parameter (the distance to a convex set is convex along a line).

#include <algorithm>
#include <limits>

#include "cell/distance.hpp"

namespace wearplace::testing {

inline double oracle_point_segment(const Vector3& p, const Vector3& a, const Vector3& b) {
  const Vector3 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

inline double oracle_point_triangle(const Vector3& p, const Triangle& t) {
  const Vector3 e1 = t.b - t.a, e2 = t.c - t.a;
  Eigen::Matrix2d G;
  G << e1.dot(e1), e1.dot(e2), e1.dot(e2), e2.dot(e2);
  const Eigen::Vector2d rhs(e1.dot(p - t.a), e2.dot(p - t.a));
  if (std::abs(G.determinant()) > 1e-18 * G.norm() * G.norm()) {
    const Eigen::Vector2d uv = G.ldlt().solve(rhs);
    if (uv.x() >= 0 && uv.y() >= 0 && uv.sum() <= 1) return (t.a + uv.x() * e1 + uv.y() * e2 - p).norm();
  }
  return std::min({oracle_point_segment(p, t.a, t.b), oracle_point_segment(p, t.b, t.c), oracle_point_segment(p, t.c, t.a)});
}

template <class F>
double ternary_minimum(F f) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 120; ++i) {  // (2/3)^120 ~ 1e-21 of the segment
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (f(m1) < f(m2)) hi = m2;
    else lo = m1;
  }
  return std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))});
}

inline double oracle_segment_triangle(const Vector3& p0, const Vector3& p1, const Triangle& t) {
  return ternary_minimum([&](double s) { return oracle_point_triangle(p0 + s * (p1 - p0), t); });
}

inline double oracle_segment_segment(const Vector3& p0, const Vector3& p1, const Vector3& q0, const Vector3& q1) {
  return ternary_minimum([&](double s) { return oracle_point_segment(p0 + s * (p1 - p0), q0, q1); });
}

}  // namespace wearplace::testing
