#include "cell/distance.hpp"

#include <random>

#include <gtest/gtest.h>

#include "cell_oracle.hpp"

namespace wearplace {
namespace {

using testing::oracle_point_triangle;
using testing::oracle_segment_segment;
using testing::oracle_segment_triangle;

// seeded random geometry around the unit cube, with the cases that break distance code made on purpose
struct Random {
  std::mt19937_64 rng{7};
  double u(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  Vector3 point(double r = 1.0) { return Vector3(u(-r, r), u(-r, r), u(-r, r)); }
  Triangle triangle() { return {point(), point(), point()}; }
};

TEST(Distance, PointTriangleAgreesWithTheOracle) {
  Random r;
  for (int i = 0; i < 20000; ++i) {
    const Triangle t = r.triangle();
    const Vector3 p = r.point(2.0);
    const double d = (p - closest_point_on_triangle(p, t)).norm();
    ASSERT_NEAR(d, oracle_point_triangle(p, t), 1e-12) << i;
  }
}

TEST(Distance, SegmentTriangleAgreesWithTheOracle) {
  Random r;
  int crossing = 0, parallel = 0;
  for (int i = 0; i < 20000; ++i) {
    const Triangle t = r.triangle();
    Vector3 p0 = r.point(1.5), p1 = r.point(1.5);
    switch (i % 5) {
      case 1: {  // through the triangle
        const double a = r.u(0, 1), b = r.u(0, 1 - a);
        const Vector3 x = t.a + a * (t.b - t.a) + b * (t.c - t.a);
        const Vector3 dir = r.point().normalized();
        p0 = x - r.u(0.01, 1) * dir;
        p1 = x + r.u(0.01, 1) * dir;
        ++crossing;
        break;
      }
      case 2: {  // parallel to the face, above it
        const Vector3 n = (t.b - t.a).cross(t.c - t.a).normalized();
        const Vector3 e = (t.b - t.a).normalized();
        p0 = t.a + r.u(-0.5, 0.5) * e + r.u(0.0, 0.3) * n;
        p1 = p0 + r.u(0.1, 1.0) * (n.cross(e) * r.u(-1, 1) + e).normalized();
        ++parallel;
        break;
      }
      case 3: p1 = p0; break;  // a point
      case 4: p1 = p0 + 1e-9 * r.point(); break;  // a tiny segment
      default: break;
    }
    const double d = segment_triangle_distance(p0, p1, t);
    ASSERT_NEAR(d, oracle_segment_triangle(p0, p1, t), 1e-9) << i;
    if (i % 5 == 1) {
      ASSERT_EQ(d, 0.0) << i;
    }
  }
  EXPECT_GT(crossing, 1000);
  EXPECT_GT(parallel, 1000);
}

TEST(Distance, SegmentSegmentAgreesWithTheOracleIncludingParallelAndPointCases) {
  Random r;
  for (int i = 0; i < 20000; ++i) {
    Vector3 p0 = r.point(), p1 = r.point(), q0 = r.point(), q1 = r.point();
    if (i % 4 == 1) {  // parallel, overlapping or not
      const Vector3 d = (p1 - p0);
      const Vector3 off = r.point(0.3);
      q0 = p0 + off + r.u(-1.5, 1.5) * d;
      q1 = q0 + r.u(-1.0, 1.0) * d;
    }
    if (i % 4 == 2) q1 = q0;
    if (i % 4 == 3) p1 = p0, q1 = q0;
    ASSERT_NEAR(segment_segment_distance(p0, p1, q0, q1), oracle_segment_segment(p0, p1, q0, q1), 1e-9) << i;
  }
}

}  // namespace
}  // namespace wearplace
