#include "cell/distance.hpp"

#include <algorithm>
#include <cmath>

namespace wearplace {

namespace {

double clamp01(double x) { return std::min(1.0, std::max(0.0, x)); }

Vector3 closest_on_segment(const Vector3& p, const Vector3& a, const Vector3& b) {
  const Vector3 ab = b - a;
  const double l2 = ab.squaredNorm();
  if (l2 <= 0.0) return a;
  return a + clamp01((p - a).dot(ab) / l2) * ab;
}

}  // namespace

double point_segment_distance(const Vector3& p, const Vector3& a, const Vector3& b) {
  return (p - closest_on_segment(p, a, b)).norm();
}

Vector3 closest_point_on_triangle(const Vector3& p, const Triangle& t) {
  // Voronoi regions of the vertices, edges and face, from barycentric sign tests
  const Vector3 ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return t.a;
  const Vector3 bp = p - t.b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return t.b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double den = d1 - d3;
    return den > 0.0 ? Vector3(t.a + (d1 / den) * ab) : closest_on_segment(p, t.a, t.b);
  }
  const Vector3 cp = p - t.c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return t.c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double den = d2 - d6;
    return den > 0.0 ? Vector3(t.a + (d2 / den) * ac) : closest_on_segment(p, t.a, t.c);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double den = (d4 - d3) + (d5 - d6);
    return den > 0.0 ? Vector3(t.b + ((d4 - d3) / den) * (t.c - t.b)) : closest_on_segment(p, t.b, t.c);
  }
  const double sum = va + vb + vc;
  if (!(std::abs(sum) > 0.0)) {
    // degenerate (collinear) triangle: the nearest of its edges
    const Vector3 e[3] = {closest_on_segment(p, t.a, t.b), closest_on_segment(p, t.b, t.c), closest_on_segment(p, t.c, t.a)};
    const Vector3* best = &e[0];
    for (const Vector3& x : e)
      if ((x - p).squaredNorm() < (*best - p).squaredNorm()) best = &x;
    return *best;
  }
  const double v = vb / sum, w = vc / sum;
  return t.a + ab * v + ac * w;
}

double segment_segment_distance(const Vector3& p0, const Vector3& p1, const Vector3& q0, const Vector3& q1) {
  // minimise |p0 + s d1 - q0 - t d2| over s, t in [0, 1], clamping one parameter then the other
  const Vector3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= 0.0 && e <= 0.0) return r.norm();
  if (a <= 0.0) {
    t = clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (e <= 0.0) {
      s = clamp01(-c / a);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-14 * a * e ? clamp01((b * f - c * e) / denom) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = clamp01(-c / a);
      } else if (t > 1.0) {
        t = 1.0;
        s = clamp01((b - c) / a);
      }
    }
  }
  const double d = ((p0 + s * d1) - (q0 + t * d2)).norm();
  if (a > 0.0 && e > 0.0 && d1.cross(d2).squaredNorm() <= 1e-14 * a * e) {
    // (nearly) parallel: the clamping above picked one end; the endpoint distances are exact
    return std::min({d, point_segment_distance(p0, q0, q1), point_segment_distance(p1, q0, q1),
                     point_segment_distance(q0, p0, p1), point_segment_distance(q1, p0, p1)});
  }
  return d;
}

double segment_triangle_distance(const Vector3& p0, const Vector3& p1, const Triangle& t) {
  // the segment crosses the triangle's plane inside the triangle: 0
  const Vector3 n = (t.b - t.a).cross(t.c - t.a);
  const double n2 = n.squaredNorm();
  if (n2 > 0.0) {
    const double s0 = n.dot(p0 - t.a), s1 = n.dot(p1 - t.a);
    if ((s0 <= 0.0 && s1 >= 0.0) || (s0 >= 0.0 && s1 <= 0.0)) {
      const double den = s0 - s1;
      const Vector3 x = den != 0.0 ? Vector3(p0 + (s0 / den) * (p1 - p0)) : p0;
      // inside test by the signs of the sub-triangle normals
      const bool inside = (t.b - t.a).cross(x - t.a).dot(n) >= 0.0 && (t.c - t.b).cross(x - t.b).dot(n) >= 0.0 &&
                          (t.a - t.c).cross(x - t.c).dot(n) >= 0.0;
      if (inside && (den != 0.0 || std::abs(s0) <= 0.0)) return 0.0;
    }
  }
  // otherwise the minimum is at an end of the segment against the face, or on an edge of the triangle
  return std::min({(p0 - closest_point_on_triangle(p0, t)).norm(), (p1 - closest_point_on_triangle(p1, t)).norm(),
                   segment_segment_distance(p0, p1, t.a, t.b), segment_segment_distance(p0, p1, t.b, t.c),
                   segment_segment_distance(p0, p1, t.c, t.a)});
}

}  // namespace wearplace
