// The narrow phase's sphere tree against brute force over every triangle: the same distances between two
// meshes, a mesh and a triangle, a segment or a point, in random poses, near and far.

#include "cell/mesh_tree.hpp"

#include <random>

#include <gtest/gtest.h>

#include "cell_oracle.hpp"

namespace wearplace {
namespace {

// a seeded soup of small triangles in a box of `size`, about `centre`
TriangleMesh soup(std::mt19937_64& rng, int count, double size) {
  std::uniform_real_distribution<double> u(-0.5 * size, 0.5 * size), v(-0.02, 0.02);
  TriangleMesh m;
  for (int i = 0; i < count; ++i) {
    const Vector3 c(u(rng), u(rng), u(rng));
    for (int k = 0; k < 3; ++k) m.vertices.push_back(c + Vector3(v(rng), v(rng), v(rng)));
    m.triangles.push_back({3 * i, 3 * i + 1, 3 * i + 2});
  }
  return m;
}

std::vector<Triangle> triangles_at(const TriangleMesh& m, const Pose& X) {
  std::vector<Triangle> out;
  for (const auto& t : m.triangles)
    out.push_back({X * m.vertices[static_cast<std::size_t>(t[0])], X * m.vertices[static_cast<std::size_t>(t[1])],
                   X * m.vertices[static_cast<std::size_t>(t[2])]});
  return out;
}

Pose random_pose(std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread), a(-M_PI, M_PI);
  return make_pose(Vector3(u(rng), u(rng), u(rng)), Vector3(a(rng), a(rng), a(rng)));
}

TEST(MeshTree, DistancesEqualBruteForceOverEveryTriangle) {
  std::mt19937_64 rng(7);
  int crossing = 0, near = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const TriangleMesh ma = soup(rng, 150, 0.3), mb = soup(rng, 120, 0.3);
    const MeshTree ta(ma), tb(mb);
    const Pose Xa = random_pose(rng, 0.2), Xb = random_pose(rng, 0.2);
    const std::vector<Triangle> wa = triangles_at(ma, Xa), wb = triangles_at(mb, Xb);
    double brute = INFINITY;
    for (const Triangle& p : wa)
      for (const Triangle& q : wb) brute = std::min(brute, triangle_triangle_distance(p, q));
    const double tree = ta.distance(Xa, tb, Xb, 10.0);
    EXPECT_NEAR(tree, brute, 1e-12) << trial;
    crossing += brute == 0.0;
    near += brute > 0.0 && brute < 0.02;
    // a limit below the distance is returned as the limit
    if (brute > 1e-3) {
      EXPECT_EQ(ta.distance(Xa, tb, Xb, 0.5 * brute), 0.5 * brute);
    }
    // a triangle, a segment and a point of b against a
    const Triangle& t = wb[static_cast<std::size_t>(trial) % wb.size()];
    double bt = INFINITY, bs = INFINITY, bp = INFINITY;
    for (const Triangle& p : wa) {
      bt = std::min(bt, triangle_triangle_distance(p, t));
      bs = std::min(bs, segment_triangle_distance(t.a, t.b, p));
      bp = std::min(bp, testing::oracle_point_triangle(t.c, p));
    }
    EXPECT_NEAR(ta.distance(Xa, t, 10.0), bt, 1e-12);
    EXPECT_NEAR(ta.distance(Xa, t.a, t.b, 10.0), bs, 1e-12);
    EXPECT_NEAR(ta.distance(Xa, t.c, 10.0), bp, 1e-9);
  }
  // the poses reach crossing and near meshes, not only far ones
  EXPECT_GT(crossing, 3);
  EXPECT_GT(near, 0);
}

TEST(MeshTree, TriangleDistanceIsZeroWhenTheyCrossAndTheGapOtherwise) {
  const Triangle flat{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_EQ(triangle_triangle_distance(flat, {{0.2, 0.2, -0.5}, {0.2, 0.2, 0.5}, {0.3, 0.25, 0.5}}), 0.0);
  EXPECT_NEAR(triangle_triangle_distance(flat, {{0.2, 0.2, 0.3}, {0.5, 0.2, 0.3}, {0.2, 0.5, 0.7}}), 0.3, 1e-15);
  EXPECT_NEAR(triangle_triangle_distance(flat, {{2, 0, 0}, {3, 0, 0}, {2, 1, 0}}), 1.0, 1e-15);
}

}  // namespace
}  // namespace wearplace
