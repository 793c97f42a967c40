#pragma once
// Exact distances in double between the primitives of collision checking: points, segments (capsule
// axes) and triangles. Embree only proposes candidate triangles; every distance and verdict is computed
// here, on our own double copy of the triangles.

#include "core/spatial.hpp"

namespace wearplace {

struct Triangle {
  Vector3 a, b, c;
};

// Closest point of the triangle to p (the triangle may be degenerate: then the closest point of its edges).
Vector3 closest_point_on_triangle(const Vector3& p, const Triangle& t);

// Distance between segments [p0, p1] and [q0, q1]; both may have zero length.
double segment_segment_distance(const Vector3& p0, const Vector3& p1, const Vector3& q0, const Vector3& q1);

// Distance between the segment [p0, p1] and the triangle (0 when they intersect).
double segment_triangle_distance(const Vector3& p0, const Vector3& p1, const Triangle& t);

// Distance from p to the segment [a, b].
double point_segment_distance(const Vector3& p, const Vector3& a, const Vector3& b);

}  // namespace wearplace
