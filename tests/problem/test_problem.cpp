// The prepared problem: the grid of candidates (regions, polygons, keep-out boxes), the order of the
// candidates, and the base pose and gravity of every mounting and yaw, each against an independent
// reading (a brute-force count, rotations written out by hand).

#include "problem/problem.hpp"

#include <cmath>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::source_path;

using Index = std::array<long, 3>;

std::set<Index> indices(const Grid& g) {
  std::set<Index> out;
  for (const GridPoint& p : g.points) {
    out.insert(p.index);
    EXPECT_LT((p.p - (g.anchor + g.spacing * Vector3(static_cast<double>(p.index[0]), static_cast<double>(p.index[1]),
                                                       static_cast<double>(p.index[2]))))
                  .norm(),
              1e-12);
  }
  EXPECT_EQ(out.size(), g.points.size()) << "a point twice";
  return out;
}

// every index of the box [lo, hi] (inclusive) for which `keep` holds, by brute force
template <class Keep>
std::set<Index> brute_force(const Index& lo, const Index& hi, Keep keep) {
  std::set<Index> out;
  for (long z = lo[2]; z <= hi[2]; ++z)
    for (long y = lo[1]; y <= hi[1]; ++y)
      for (long x = lo[0]; x <= hi[0]; ++x)
        if (keep(Vector3(0.1 * static_cast<double>(x), 0.1 * static_cast<double>(y), 0.1 * static_cast<double>(z)))) out.insert({x, y, z});
  return out;
}

TEST(Grid, APolygonRegionKeepsExactlyThePointsInsideIt) {
  // an L (not convex), its corners half a step off the grid so that no point lies on an edge: the
  // union of two rectangles, [-0.45, 0.45] x [-0.45, -0.05] and [-0.45, -0.05] x [-0.05, 0.45]
  SearchSpec s;
  s.spacing = 0.1;
  s.polygon = {{-0.45, -0.45}, {0.45, -0.45}, {0.45, -0.05}, {-0.05, -0.05}, {-0.05, 0.45}, {-0.45, 0.45}};
  s.region = BoxRegion{Vector3(-0.45, -0.45, -0.2), Vector3(0.45, 0.45, 0.0)};
  const Grid g = make_grid(s, Eigen::AlignedBox3d(), 0.0);
  const std::set<Index> expected = brute_force({-4, -4, -2}, {4, 4, 0}, [](const Vector3& p) {
    const bool foot = p.x() > -0.45 && p.x() < 0.45 && p.y() > -0.45 && p.y() < -0.05;
    const bool upright = p.x() > -0.45 && p.x() < -0.05 && p.y() > -0.05 && p.y() < 0.45;
    return foot || upright;
  });
  EXPECT_EQ(indices(g), expected);
  EXPECT_EQ(expected.size(), 3u * (9 * 4 + 4 * 5));
  EXPECT_EQ(g.excluded_keep_out, static_cast<long>(9 * 9 * 3 - expected.size()));
}

TEST(Grid, KeepOutBoxesDropThePointsInsideThem) {
  // two overlapping keep-out boxes, one with a face on grid points (a point on it is inside: dropped)
  SearchSpec s;
  s.spacing = 0.1;
  s.region = BoxRegion{Vector3(-0.5, -0.3, 0.0), Vector3(0.5, 0.3, 0.2)};
  s.keep_out = {BoxRegion{Vector3(-0.25, -0.15, -1.0), Vector3(0.05, 0.15, 1.0)}, BoxRegion{Vector3(0.0, -0.05, 0.1), Vector3(0.35, 0.35, 0.35)}};
  const Grid g = make_grid(s, Eigen::AlignedBox3d(), 0.0);
  const std::set<Index> expected = brute_force({-5, -3, 0}, {5, 3, 2}, [&](const Vector3& p) {
    for (const BoxRegion& k : s.keep_out)
      if ((p.array() >= k.min.array() - 1e-12).all() && (p.array() <= k.max.array() + 1e-12).all()) return false;
    return true;
  });
  EXPECT_EQ(indices(g), expected);
  EXPECT_LT(expected.size(), 11u * 7 * 3);  // the boxes do drop points
  EXPECT_EQ(g.excluded_keep_out, static_cast<long>(11 * 7 * 3 - expected.size()));
}

// a region of 1e7 m (or 1e300 m) is refused before any grid exists, with the count it would hold
TEST(Grid, AHugeRegionIsRefusedBeforeTheGridIsMade) {
  for (const double size : {1e7, 1e300}) {
    SearchSpec s;
    s.spacing = 0.01;
    s.region = BoxRegion{Vector3(-size, -size, 0.0), Vector3(size, size, 0.0)};
    const std::string m = testing::input_error_message([&] { make_grid(s, Eigen::AlignedBox3d(), 0.0); });
    EXPECT_NE(m.find("grid points at a spacing of 0.01 m, more than wearplace makes"), std::string::npos) << m;
  }
}

Matrix3 Rx(double a) { return Eigen::AngleAxisd(a, Vector3::UnitX()).toRotationMatrix(); }
Matrix3 Ry(double a) { return Eigen::AngleAxisd(a, Vector3::UnitY()).toRotationMatrix(); }
Matrix3 Rz(double a) { return Eigen::AngleAxisd(a, Vector3::UnitZ()).toRotationMatrix(); }

TEST(Problem, MountingsAndYawsTurnTheBaseAndItsGravityAsTheirNamesSay) {
  const std::string text = fmt::format(R"(name: mountings
robot: {{urdf: ur3}}
gravity: [0.3, -0.2, -9.8]
cell:
  objects:
    - {{name: stand, plane: true, role: mount, follows_base: true}}
trajectories:
  - {{name: A1, path: {}, speed: 0.1}}
search:
  spacing: 0.1
  region: {{min: [0, 0, 0], max: [0.1, 0, 0]}}
  mounting: [floor, ceiling, {{wall: +x}}, {{wall: -y}}, {{rpy_deg: [10, 20, 30]}}]
  yaw_deg: [0, 90, -45]
)",
                                       source_path("examples/paths/A.yaml"));
  const std::unique_ptr<PreparedProblem> p = prepare_problem(parse_study(text, "study.yaml", source_path(".")));
  ASSERT_EQ(p->grid.points.size(), 2u);
  ASSERT_EQ(p->candidate_count(), 2u * 5 * 3);
  const double d = M_PI / 180;
  // R_mount written out by hand: the base's z axis up, down, along +x, along -y; rpy as fixed-axis
  // roll, then pitch, then yaw
  const std::vector<Matrix3> mounts = {Matrix3::Identity(), Rx(M_PI), Ry(M_PI / 2), Rx(M_PI / 2), Rz(30 * d) * Ry(20 * d) * Rx(10 * d)};
  const std::vector<Vector3> z_axis = {Vector3::UnitZ(), -Vector3::UnitZ(), Vector3::UnitX(), -Vector3::UnitY()};
  const std::vector<double> yaws = {0.0, 90 * d, -45 * d};
  const Vector3 g_C(0.3, -0.2, -9.8);
  for (long c = 0; c < static_cast<long>(p->candidate_count()); ++c) {
    const Candidate cand = candidate_at(*p, c);
    // (point x mountings + mounting) x yaws + yaw
    EXPECT_EQ(c, (cand.point * 5 + cand.mounting) * 3 + cand.yaw);
    const Pose X_CB = candidate_pose(*p, cand);
    const Matrix3 R = mounts[static_cast<std::size_t>(cand.mounting)] * Rz(yaws[static_cast<std::size_t>(cand.yaw)]);
    EXPECT_LT((X_CB.linear() - R).norm(), 1e-12) << c;
    EXPECT_LT((X_CB.translation() - p->grid.points[static_cast<std::size_t>(cand.point)].p).norm(), 1e-15);
    if (cand.mounting < 4) {
      EXPECT_LT((X_CB.linear().col(2) - z_axis[static_cast<std::size_t>(cand.mounting)]).norm(), 1e-12) << c;
    }
    // gravity in the base frame, g_B = R_CB^T g_C, for this mounting and yaw's dynamics
    const Vector3 g_B = p->dynamics[p->dynamics_slot(cand.mounting, cand.yaw)]->options().gravity_R;
    EXPECT_LT((g_B - R.transpose() * g_C).norm(), 1e-12) << c;
  }
  EXPECT_EQ(p->study.search.mountings[2].name, "wall+x");
  EXPECT_EQ(p->study.search.mountings[4].name, "rpy(10,20,30)");
}

TEST(Problem, AGridWithoutPointsOrOverTheLimitIsRefusedWithItsSize) {
  const std::string base = fmt::format(R"(name: sizes
robot: {{urdf: ur3}}
trajectories:
  - {{name: A1, path: {}, speed: 0.1}}
simulation: {{collisions: false}}
search:
  spacing: 0.1
)",
                                       source_path("examples/paths/A.yaml"));
  const auto empty = prepare_problem(parse_study(base + "  region: {min: [0.01, 0.01, 0.01], max: [0.02, 0.02, 0.02]}\n", "s.yaml", "."));
  EXPECT_EQ(empty->candidate_count(), 0u);
  EXPECT_THROW(check_search_size(*empty, true), InputError);
  const auto big = prepare_problem(parse_study(base + "  region: {min: [0, 0, 0], max: [1, 1, 0]}\n  max_candidates: 100\n", "s.yaml", "."));
  ASSERT_EQ(big->candidate_count(), 121u);
  try {
    check_search_size(*big, false);
    ADD_FAILURE() << "121 candidates over a limit of 100 were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("121 candidates (121 grid points x 1 mountings x 1 yaws) is more than the limit of 100"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(check_search_size(*big, true));
}

}  // namespace
}  // namespace wearplace
