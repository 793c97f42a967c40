#include "cell/clearance.hpp"

#include <random>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "cell/displacement_due.hpp"
#include "cell_oracle.hpp"
#include "test_arms.hpp"

namespace wearplace {
namespace {

using testing::TempDir;

constexpr double kInf = std::numeric_limits<double>::infinity();

CellObjectSpec box_object(const std::string& name, ObjectRole role, const Vector3& size, const Vector3& centre,
                          bool follows_base = false) {
  CellObjectSpec o;
  o.name = name;
  o.role = role;
  o.shape = ShapeKind::kBox;
  o.size = size;
  o.X_PO = make_pose(centre);
  o.follows_base = follows_base;
  return o;
}

struct World {
  RobotModel model = load_robot("ur3");
  Cell cell;
  std::unique_ptr<CollisionWorld> world;
  std::unique_ptr<ClearanceData> data;
  KinematicsData fk{model};

  explicit World(const CellSpec& spec, std::vector<Capsule> tool = {}) {
    Diagnostics d;
    cell = build_cell(spec, d);
    RobotShapes shapes = make_robot_shapes(model, tool, *model.find_frame("tool0"), spec.collision, d);
    world = std::make_unique<CollisionWorld>(model, cell, std::move(shapes));
    data = world->make_data();
  }
  PoseClearance check(const VectorX& q, const Pose& X_CB) {
    calc_forward_kinematics(model, q, fk);
    return world->check_pose(fk, X_CB, *data);
  }
  // capsule ends in the cell frame
  std::pair<Vector3, Vector3> ends(const Capsule& c, const VectorX& q, const Pose& X_CB) {
    calc_forward_kinematics(model, q, fk);
    const Pose X = X_CB * fk.X_RB[static_cast<std::size_t>(c.body)];
    return {X * c.a, X * c.b};
  }
  std::vector<std::pair<Vector3, Vector3>> all_ends(const VectorX& q, const Pose& X_CB) {
    calc_forward_kinematics(model, q, fk);
    std::vector<std::pair<Vector3, Vector3>> e;
    for (const Capsule& c : world->shapes().capsules) {
      const Pose X = X_CB * fk.X_RB[static_cast<std::size_t>(c.body)];
      e.emplace_back(X * c.a, X * c.b);
    }
    return e;
  }
};

VectorX joints(std::initializer_list<double> v) {
  VectorX q(static_cast<int>(v.size()));
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

TEST(Clearance, AgreesWithABruteForceOracleOnRandomTriangleSoup) {
  // a soup of random triangles about the arm (not closed: no inside test), every link checked
  std::mt19937_64 rng(11);
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  CellSpec spec;
  spec.collision.self_collision = false;
  spec.collision.margin = 0.01;
  spec.collision.horizon = 0.2;
  TempDir dir("soup");
  std::string obj;
  const int triangles = 150;
  for (int i = 0; i < triangles; ++i) {
    const Vector3 c(u(-0.9, 0.9), u(-0.9, 0.9), u(-0.4, 0.9));
    for (int k = 0; k < 3; ++k) obj += fmt::format("v {} {} {}\n", c.x() + u(-0.03, 0.03), c.y() + u(-0.03, 0.03), c.z() + u(-0.03, 0.03));
    obj += fmt::format("f {} {} {}\n", 3 * i + 1, 3 * i + 2, 3 * i + 3);
  }
  testing::write_text(dir.file("soup.obj"), obj);
  CellObjectSpec soup;
  soup.name = "soup";
  soup.shape = ShapeKind::kMesh;
  soup.mesh.file = dir.file("soup.obj");
  soup.mesh.units = 1.0;
  spec.objects.push_back(soup);
  World w(spec, {Capsule{0, true, "tool", Vector3(0, 0, 0), Vector3(0, 0, 0.08), 0.015}});
  ASSERT_FALSE(w.cell.objects[0].info.watertight);
  std::vector<Triangle> tris;
  const TriangleMesh& m = w.cell.objects[0].mesh;
  for (const auto& t : m.triangles)
    tris.push_back({m.vertices[static_cast<std::size_t>(t[0])], m.vertices[static_cast<std::size_t>(t[1])], m.vertices[static_cast<std::size_t>(t[2])]});
  testing::RandomStates random(3);
  int collisions = 0, clear = 0, within_horizon = 0;
  for (int s = 0; s < 400; ++s) {
    const VectorX q = random.uniform(6, M_PI);
    const Pose X_CB = make_pose(Vector3(u(-0.3, 0.3), u(-0.3, 0.3), u(-0.1, 0.1)), Vector3(0, 0, u(-M_PI, M_PI)));
    const PoseClearance pc = w.check(q, X_CB);
    const RobotShapes& shapes = w.world->shapes();
    std::vector<double> expected(shapes.group_names.size(), kInf);
    const auto ends = w.all_ends(q, X_CB);
    for (std::size_t c = 0; c < shapes.capsules.size(); ++c) {
      const auto [a, b] = ends[c];
      double d = kInf;
      for (const Triangle& t : tris) {
        // every triangle, with a bounding-sphere shortcut that cannot change the minimum
        const Vector3 centroid = (t.a + t.b + t.c) / 3.0;
        const double rho = std::max({(t.a - centroid).norm(), (t.b - centroid).norm(), (t.c - centroid).norm()});
        if (testing::oracle_point_segment(centroid, a, b) - rho > d) continue;
        d = std::min(d, testing::oracle_segment_triangle(a, b, t));
      }
      d -= shapes.capsules[c].radius;
      double& g = expected[static_cast<std::size_t>(shapes.group_of[c])];
      g = std::min(g, d);
    }
    double expected_min = kInf;
    for (std::size_t g = 0; g < expected.size(); ++g) {
      expected_min = std::min(expected_min, expected[g]);
      if (expected[g] < spec.collision.horizon) {
        ++within_horizon;
        ASSERT_NEAR(pc.group_clearance[g], expected[g], 1e-6) << "sample " << s << " group " << shapes.group_names[g];
      } else {
        ASSERT_TRUE(pc.group_clearance[g] == kInf || std::abs(pc.group_clearance[g] - expected[g]) < 1e-6)
            << "sample " << s << " group " << shapes.group_names[g] << ": " << pc.group_clearance[g] << " vs " << expected[g];
      }
    }
    ASSERT_EQ(pc.collision, expected_min < spec.collision.margin) << s;
    (pc.collision ? collisions : clear)++;
  }
  // the samples exercise both verdicts and exact distances
  EXPECT_GT(collisions, 100);
  EXPECT_GT(clear, 100);
  EXPECT_GT(within_horizon, 1000);
}

// lowest point of the moving links in the cell frame, by hand: a capsule's lowest point is its lower
// end minus its radius
double lowest_point(World& w, const VectorX& q, const Pose& X_CB) {
  double z = kInf;
  for (const Capsule& c : w.world->shapes().capsules) {
    if (c.body == 0) continue;
    const auto [a, b] = w.ends(c, q, X_CB);
    z = std::min(z, std::min(a.z(), b.z()) - c.radius);
  }
  return z;
}

TEST(Clearance, AUr3PoseThatTouchesTheTableCollidesAndTwoCentimetresUpIsClearByTwoCentimetres) {
  // the table top at z = 0 (a 2 m box, a mount: every link but the base keeps clear); the arm reaches down
  CellSpec spec;
  spec.objects.push_back(box_object("table", ObjectRole::kMount, Vector3(2, 2, 0.1), Vector3(0, 0, -0.05)));
  World w(spec);
  const VectorX q = joints({0.3, 0.6, 0.4, -1.2, 1.0, 0.0});
  const double low = lowest_point(w, q, Pose::Identity());
  ASSERT_LT(low, -0.02);  // the pose reaches below the base plane
  const PoseClearance touching = w.check(q, make_pose(Vector3(0.1, 0.0, -low)));
  EXPECT_TRUE(touching.collision);
  EXPECT_NEAR(touching.min_clearance, 0.0, 1e-9);
  EXPECT_NE(touching.what.find("'table'"), std::string::npos) << touching.what;
  const PoseClearance lifted = w.check(q, make_pose(Vector3(0.1, 0.0, -low + 0.02)));
  EXPECT_FALSE(lifted.collision) << lifted.what;
  EXPECT_NEAR(lifted.min_clearance, 0.02, 1e-9);
  EXPECT_NEAR(lifted.min_clearance - spec.collision.margin, 0.01, 1e-9);
  // 5 mm up is inside the 10 mm margin: a collision
  EXPECT_TRUE(w.check(q, make_pose(Vector3(0.1, 0.0, -low + 0.005))).collision);
}

TEST(Clearance, TheToolMayTouchAWorkpieceTheForearmMayNot) {
  const std::vector<Capsule> tool = {Capsule{0, true, "tool", Vector3(0, 0, 0), Vector3(0, 0, 0.1), 0.01}};
  const VectorX q = joints({0.0, -1.2, 1.0, -1.4, -1.57, 0.0});
  RobotModel model = load_robot("ur3");
  KinematicsData fk(model);
  calc_forward_kinematics(model, q, fk);
  const Vector3 tool_tip = fk.X_RTip * Vector3(0, 0, 0.1);
  for (ObjectRole role : {ObjectRole::kWorkpiece, ObjectRole::kObstacle}) {
    CellSpec spec;
    spec.objects.push_back(box_object("part", role, Vector3(0.06, 0.06, 0.06), tool_tip));
    World w(spec, tool);
    const PoseClearance pc = w.check(q, Pose::Identity());
    EXPECT_EQ(pc.collision, role == ObjectRole::kObstacle) << pc.what;
    if (pc.collision) {
      EXPECT_NE(pc.what.find("tool"), std::string::npos) << pc.what;
    }
  }
  // a workpiece around the forearm's middle is a collision
  CellSpec spec;
  const Capsule* forearm = nullptr;
  World probe(spec, tool);
  for (const Capsule& c : probe.world->shapes().capsules)
    if (c.link == "forearm_link" && (c.b - c.a).norm() > 0.15) forearm = &c;
  ASSERT_NE(forearm, nullptr);
  const auto [a, b] = probe.ends(*forearm, q, Pose::Identity());
  spec.objects.push_back(box_object("part", ObjectRole::kWorkpiece, Vector3(0.05, 0.05, 0.05), 0.5 * (a + b)));
  World w(spec, tool);
  const PoseClearance pc = w.check(q, Pose::Identity());
  EXPECT_TRUE(pc.collision);
  EXPECT_NE(pc.what.find("forearm_link"), std::string::npos) << pc.what;
}

TEST(Clearance, AMountThatFollowsTheBaseMovesWithItAndNeverHitsTheBaseLink) {
  // the base link's capsule reaches below z = 0 of the base (its overhang); the mount's top is at z = 0
  CellSpec follows;
  follows.objects.push_back(box_object("stand", ObjectRole::kMount, Vector3(0.5, 0.5, 0.2), Vector3(0, 0, -0.1), true));
  World w(follows);
  const VectorX up = joints({0.0, -1.5708, 0.0, -1.5708, 0.0, 0.0});  // straight up
  for (const Vector3& p : {Vector3(0, 0, 0), Vector3(3, -2, 1), Vector3(-1, 5, -4)}) {
    const PoseClearance pc = w.check(up, make_pose(p, Vector3(0.2, -0.1, 1.0)));
    EXPECT_FALSE(pc.collision) << pc.what;
  }
  // an arm reaching below its base plane hits the stand wherever the base goes
  const VectorX down = joints({0.3, 0.6, 0.4, -1.2, 1.0, 0.0});
  for (const Vector3& p : {Vector3(0, 0, 0), Vector3(3, -2, 1)}) EXPECT_TRUE(w.check(down, make_pose(p)).collision);
  // the same stand fixed in the cell frame stays behind when the base moves away
  CellSpec fixed;
  fixed.objects.push_back(box_object("stand", ObjectRole::kMount, Vector3(0.5, 0.5, 0.2), Vector3(0, 0, -0.1), false));
  World f(fixed);
  EXPECT_TRUE(f.check(down, Pose::Identity()).collision);
  EXPECT_FALSE(f.check(down, make_pose(Vector3(3, -2, 1))).collision);
}

TEST(Clearance, ALinkInsideAClosedSolidCollidesAndAnOpenMeshOnlyCountsByItsSurface) {
  const VectorX q = joints({0.0, -1.5708, 0.0, -1.5708, 0.0, 0.0});
  CellSpec spec;
  spec.collision.self_collision = false;
  spec.objects.push_back(box_object("cabinet", ObjectRole::kObstacle, Vector3(2, 2, 2), Vector3(0, 0, 0.5)));
  World closed(spec);
  const PoseClearance pc = closed.check(q, Pose::Identity());
  EXPECT_TRUE(pc.collision);
  EXPECT_NE(pc.what.find("inside 'cabinet'"), std::string::npos) << pc.what;
  // the same box without its top face is not closed: the links inside read as clear, with a warning
  TempDir dir("open");
  const TriangleMesh box = make_box_mesh(Vector3(2, 2, 2));
  std::string obj;
  for (const Vector3& v : box.vertices) obj += fmt::format("v {} {} {}\n", v.x(), v.y(), v.z() + 0.5);
  for (std::size_t t = 0; t < box.triangles.size(); ++t)
    if (t != 2 && t != 3) obj += fmt::format("f {} {} {}\n", box.triangles[t][0] + 1, box.triangles[t][1] + 1, box.triangles[t][2] + 1);
  testing::write_text(dir.file("open.obj"), obj);
  CellSpec open;
  open.collision.self_collision = false;
  CellObjectSpec o;
  o.name = "open";
  o.shape = ShapeKind::kMesh;
  o.mesh.file = dir.file("open.obj");
  o.mesh.units = 1.0;
  open.objects.push_back(o);
  Diagnostics d;
  build_cell(open, d);
  EXPECT_EQ(d.warning_count(), 1u);
  World w(open);
  EXPECT_FALSE(w.check(q, Pose::Identity()).collision);
}

TEST(Clearance, AnalyticSphereAndPlaneDistancesAreExact) {
  CellSpec spec;
  spec.collision.self_collision = false;
  CellObjectSpec floor;
  floor.name = "floor";
  floor.shape = ShapeKind::kPlane;
  floor.role = ObjectRole::kMount;
  floor.X_PO = make_pose(Vector3(0, 0, -0.3));
  spec.objects.push_back(floor);
  World w(spec);
  const VectorX q = joints({0.3, 0.6, 0.4, -1.2, 1.0, 0.0});
  const double low = lowest_point(w, q, Pose::Identity());
  EXPECT_NEAR(w.check(q, Pose::Identity()).min_clearance, low + 0.3, 1e-12);
  CellSpec ball;
  ball.collision.self_collision = false;
  CellObjectSpec s;
  s.name = "ball";
  s.shape = ShapeKind::kSphere;
  s.radius = 0.05;
  s.X_PO = make_pose(Vector3(0.0, 0.0, 0.8));
  ball.objects.push_back(s);
  World b(ball);
  // straight up, the tip is at z = d1 + a2 + a3 + d5 ... : the sphere is met by the last links' capsules
  const PoseClearance pc = b.check(joints({0.0, -1.5708, 0.0, -1.5708, 0.0, 0.0}), Pose::Identity());
  double expected = kInf;
  for (const Capsule& c : b.world->shapes().capsules) {
    const auto [e0, e1] = b.ends(c, joints({0.0, -1.5708, 0.0, -1.5708, 0.0, 0.0}), Pose::Identity());
    expected = std::min(expected, testing::oracle_point_segment(Vector3(0, 0, 0.8), e0, e1) - 0.05 - c.radius);
  }
  ASSERT_LT(expected, 0.2);
  EXPECT_NEAR(pc.min_clearance, expected, 1e-12);
}

TEST(SelfCollision, TheSampledAllowedListExcludesNoPairThatCanCollide) {
  CellSpec spec;
  const std::vector<Capsule> tool = {Capsule{0, true, "tool", Vector3(0, 0, 0), Vector3(0, 0, 0.12), 0.02}};
  World w(spec, tool);
  const RobotShapes& shapes = w.world->shapes();
  std::set<std::pair<int, int>> checked_groups;
  for (const auto& [i, k] : shapes.checked)
    checked_groups.insert({std::min(shapes.group_of[static_cast<std::size_t>(i)], shapes.group_of[static_cast<std::size_t>(k)]),
                           std::max(shapes.group_of[static_cast<std::size_t>(i)], shapes.group_of[static_cast<std::size_t>(k)])});
  EXPECT_FALSE(checked_groups.empty());
  // a grid over the wrist and elbow joints drives the wrist links and the tool into the arm: every pair
  // of groups that touches somewhere (and is not adjacent) must be checked
  std::set<std::pair<int, int>> touching;
  const int steps = 30;
  for (int i3 = 0; i3 < steps; ++i3)
    for (int i4 = 0; i4 < steps; ++i4)
      for (int i5 = 0; i5 < steps; ++i5) {
        const VectorX q = joints({0.0, -1.2, -M_PI + 2 * M_PI * i3 / steps, -M_PI + 2 * M_PI * i4 / steps,
                                  -M_PI + 2 * M_PI * i5 / steps, 0.7});
        const std::vector<std::pair<Vector3, Vector3>> e = w.all_ends(q, Pose::Identity());
        for (std::size_t a = 0; a < e.size(); ++a)
          for (std::size_t b = a + 1; b < e.size(); ++b) {
            const int g = std::min(shapes.group_of[a], shapes.group_of[b]), h = std::max(shapes.group_of[a], shapes.group_of[b]);
            if (h - g <= 1 || (h == 7 && g == 6)) continue;  // the same or adjacent groups (the tool is group 7 on body 6)
            if (testing::oracle_segment_segment(e[a].first, e[a].second, e[b].first, e[b].second) <
                shapes.capsules[a].radius + shapes.capsules[b].radius)
              touching.insert({g, h});
          }
      }
  EXPECT_GE(touching.size(), 3u);
  for (const auto& [g, h] : touching)
    EXPECT_TRUE(checked_groups.count({g, h})) << shapes.group_names[static_cast<std::size_t>(g)] << " / "
                                              << shapes.group_names[static_cast<std::size_t>(h)] << " can collide but is not checked";
  // and a folded wrist is reported as a self-collision
  bool found = false;
  for (int i4 = 0; i4 < 72 && !found; ++i4) {
    const VectorX q = joints({0.0, -1.2, 2.6, -M_PI + 2 * M_PI * i4 / 72, 1.57, 0.0});
    const PoseClearance pc = w.check(q, Pose::Identity());
    found = pc.collision && pc.what.find("self-collision") != std::string::npos;
  }
  EXPECT_TRUE(found);
}

TEST(SelfCollision, AGivenAllowedListAddsToTheSampledOneAndUnknownLinksAreErrors) {
  CellSpec spec;
  World sampled(spec);
  std::set<std::pair<std::string, std::string>> before;
  for (const UncheckedPair& u : sampled.world->shapes().unchecked) before.insert({u.first, u.second});
  ASSERT_FALSE(before.count({"upper_arm_link", "wrist_2_link"}));
  spec.collision.allowed_pairs = {{"wrist_2_link", "upper_arm_link"}};
  World w(spec);
  const RobotShapes& shapes = w.world->shapes();
  // the sampled pairs stay, and the given one joins them, said to be the study's
  std::set<std::pair<std::string, std::string>> after;
  for (const UncheckedPair& u : shapes.unchecked) {
    after.insert({u.first, u.second});
    if (u.first == "upper_arm_link" && u.second == "wrist_2_link") {
      EXPECT_EQ(u.why, UncheckedReason::kStudy);
    }
  }
  before.insert({"upper_arm_link", "wrist_2_link"});
  EXPECT_EQ(after, before);
  int adjacent = 0;
  for (const UncheckedPair& u : shapes.unchecked) adjacent += u.why == UncheckedReason::kAdjacent;
  EXPECT_EQ(adjacent, 6);
  for (const auto& [i, k] : shapes.checked) {
    const std::string a = shapes.group_names[static_cast<std::size_t>(shapes.group_of[static_cast<std::size_t>(i)])];
    const std::string b = shapes.group_names[static_cast<std::size_t>(shapes.group_of[static_cast<std::size_t>(k)])];
    EXPECT_FALSE((a == "upper_arm_link" && b == "wrist_2_link") || (b == "upper_arm_link" && a == "wrist_2_link"));
  }
  spec.collision.allowed_pairs = {{"upper_arm", "wrist_2_link"}};
  const std::string m = testing::input_error_message([&] { World bad(spec); });
  EXPECT_NE(m.find("unknown link 'upper_arm'"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'upper_arm_link'"), std::string::npos) << m;
}

// Smooth random joint motions (1000 samples each; joint `bent` starts in [lo, hi], the others in [-1, 1],
// amplitudes up to `amplitude`) checked with and without skipping by displacement: the same first
// collision and verdict; the results with skipping.
std::vector<TrajectoryClearance> compare_skipping(const CellSpec& spec, unsigned seed, int motions, int bent, double lo,
                                                  double hi, double amplitude, long* checks_all = nullptr,
                                                  const std::vector<Capsule>& tool = {}) {
  CellSpec no_skip = spec;
  no_skip.collision.skip_by_displacement = false;
  World a(spec, tool), b(no_skip, tool);
  // (more than 64 capsules and pairs: the due test takes them 64 at a time)
  if (!tool.empty()) {
    EXPECT_GT(a.world->shapes().capsules.size() + a.world->shapes().checked.size(), 64u);
  }
  std::mt19937_64 rng(seed);
  auto u = [&](double from, double to) { return std::uniform_real_distribution<double>(from, to)(rng); };
  std::vector<TrajectoryClearance> out;
  for (int t = 0; t < motions; ++t) {
    VectorX q0(6), amp(6), f(6);
    for (int j = 0; j < 6; ++j) q0[j] = u(-1, 1), amp[j] = u(0, amplitude), f[j] = u(0.5, 2.0);
    q0[bent] = u(lo, hi);
    std::vector<JointVector> q;
    for (int k = 0; k < 1000; ++k) q.push_back(q0 + amp.cwiseProduct((f * (k * 0.004)).array().sin().matrix()));
    const TrajectoryClearance ra = a.world->check_trajectory(q, Pose::Identity(), *a.data);
    const TrajectoryClearance rb = b.world->check_trajectory(q, Pose::Identity(), *b.data);
    EXPECT_EQ(ra.first_collision, rb.first_collision) << t << ": " << ra.what << " / " << rb.what;
    EXPECT_EQ(ra.what, rb.what);
    if (ra.first_collision < 0) {
      EXPECT_GE(ra.min_clearance, rb.min_clearance - 1e-12);
    }
    if (checks_all) *checks_all += rb.capsule_checks;
    out.push_back(ra);
  }
  return out;
}

TEST(Trajectory, SkippingByDisplacementFindsTheSameFirstCollisionWithFewerChecks) {
  CellSpec spec;
  spec.objects.push_back(box_object("table", ObjectRole::kMount, Vector3(2, 2, 0.1), Vector3(0, 0, -0.05)));
  spec.objects.push_back(box_object("post", ObjectRole::kObstacle, Vector3(0.08, 0.08, 1.0), Vector3(0.35, 0.1, 0.5)));
  long checks_skip = 0, checks_all = 0;
  int collided = 0;
  for (const TrajectoryClearance& r : compare_skipping(spec, 5, 40, 1, -2.0, -1.0, 0.8, &checks_all)) {
    collided += r.first_collision >= 0;
    checks_skip += r.capsule_checks;
  }
  EXPECT_GT(collided, 3);
  EXPECT_LT(collided, 37);
  EXPECT_LT(checks_skip * 3, checks_all);  // at least 3 times fewer capsule checks
}

TEST(Trajectory, SkippingFindsTheSameFirstCollisionWithMoreThan64CapsulesAndPairs) {
  // a brush of 12 tool capsules: with the arm's own, more capsules and pairs than one 64-bit word of
  // the due test holds
  std::vector<Capsule> brush;
  for (int i = 0; i < 12; ++i) {
    Capsule c;
    c.tool = true;
    c.link = "tool";
    const double angle = 2.0 * M_PI * i / 12.0, r = 0.03;
    c.a = Vector3(r * std::cos(angle), r * std::sin(angle), 0.01);
    c.b = Vector3(r * std::cos(angle), r * std::sin(angle), 0.08 + 0.01 * (i % 3));
    c.radius = 0.008;
    brush.push_back(c);
  }
  CellSpec spec;
  spec.objects.push_back(box_object("table", ObjectRole::kMount, Vector3(2, 2, 0.1), Vector3(0, 0, -0.05)));
  spec.objects.push_back(box_object("post", ObjectRole::kObstacle, Vector3(0.08, 0.08, 1.0), Vector3(0.35, 0.1, 0.5)));
  int collided = 0, late = 0;
  for (const TrajectoryClearance& r : compare_skipping(spec, 7, 40, 1, -2.0, -1.0, 0.8, nullptr, brush)) {
    collided += r.first_collision >= 0;
    late += r.first_collision > 10;
  }
  EXPECT_GT(collided, 3);
  EXPECT_LT(collided, 37);
  EXPECT_GT(late, 2);  // after some motion, where skipping could have missed them
}

TEST(Trajectory, SkippingSelfCollisionPairsFindsTheSameFirstSelfCollision) {
  // the pairs are skipped by the motion of one link against the other (only the joints between their
  // bodies): folding motions of the elbow (half folded, swinging towards the upper arm) and the wrist, far
  // from any cell object
  CellSpec spec;
  spec.objects.push_back(box_object("floor", ObjectRole::kObstacle, Vector3(2, 2, 0.1), Vector3(0, 0, -3.0)));
  int self_collided = 0, clear = 0;
  for (const TrajectoryClearance& r : compare_skipping(spec, 11, 60, 2, 0.8, 1.8, 1.5)) {
    // a self-collision names two links, a collision with the cell the object in quotes; after some
    // motion, so that the skipping has had samples to skip
    self_collided += r.first_collision > 10 && r.what.find('\'') == std::string::npos;
    clear += r.first_collision < 0;
  }
  EXPECT_GT(self_collided, 5);
  EXPECT_GT(clear, 5);
}

TEST(Trajectory, SkippingByDisplacementCountsEveryJointThatMovesALink) {
  // one joint at a time swept by 2.5 rad from random poses, the others still: a displacement bound that
  // left out the travel of a joint moving a link (a pair's bound counts only the joints between its two
  // bodies) would skip that link into the post or into another link unseen
  CellSpec spec;
  spec.objects.push_back(box_object("post", ObjectRole::kObstacle, Vector3(0.08, 0.08, 1.0), Vector3(0.3, 0.1, 0.3)));
  CellSpec no_skip = spec;
  no_skip.collision.skip_by_displacement = false;
  World a(spec), b(no_skip);
  std::mt19937_64 rng(17);
  auto u = [&](double from, double to) { return std::uniform_real_distribution<double>(from, to)(rng); };
  int collided_late = 0;
  for (int t = 0; t < 60; ++t) {
    const int joint = t % 6;
    VectorX q0(6);
    for (int j = 0; j < 6; ++j) q0[j] = u(-2, 2);
    const double sign = u(0, 1) < 0.5 ? -1.0 : 1.0;
    std::vector<JointVector> q;
    for (int k = 0; k < 1000; ++k) {
      JointVector qk = q0;
      qk[joint] += sign * 2.5 * k / 999.0;
      q.push_back(qk);
    }
    const TrajectoryClearance ra = a.world->check_trajectory(q, Pose::Identity(), *a.data);
    const TrajectoryClearance rb = b.world->check_trajectory(q, Pose::Identity(), *b.data);
    EXPECT_EQ(ra.first_collision, rb.first_collision) << "joint " << joint + 1 << ": " << ra.what << " / " << rb.what;
    EXPECT_EQ(ra.what, rb.what);
    collided_late += ra.first_collision > 50;
  }
  EXPECT_GT(collided_late, 10);  // collisions after some motion, where skipping could have missed them
}

TEST(Trajectory, TheDueTestGivesEachItemItsOwnNumbersInEveryLaneWidth) {
  // the step's due test (displacement_due.hpp) against the item-by-item formula, in SSE2's 2 lanes and
  // AVX2's 4: random lever tables with zero runs (as a capsule's after its body, a pair's before its
  // first joint), slacks on both sides of the margin, exact ties, NaN; 6 joints (unrolled) and 7
  std::mt19937_64 rng(23);
  auto u = [&](double from, double to) { return std::uniform_real_distribution<double>(from, to)(rng); };
  const bool avx2 = __builtin_cpu_supports("avx2");
  if (!avx2) std::fprintf(stderr, "NOTE: this CPU has no AVX2; only the 2-lane due test is checked\n");
  int due_seen = 0, clear_seen = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = trial % 2 == 0 ? 6 : 7;
    const std::size_t padded = 4 * (1 + static_cast<std::size_t>(trial % 23));  // up to 92 items: two 64-bit words
    std::vector<double> lever(static_cast<std::size_t>(n) * padded), margin(padded), swept(static_cast<std::size_t>(n));
    std::vector<double> known(padded), at(padded);
    for (std::size_t i = 0; i < padded; ++i) {
      const int first = static_cast<int>(u(0, n)), end = static_cast<int>(u(first, n + 1));
      for (int j = 0; j < n; ++j) lever[static_cast<std::size_t>(j) * padded + i] = j >= first && j < end ? u(0, 0.7) : 0.0;
      margin[i] = u(0, 1) < 0.5 ? 0.01 : 0.0;
      at[i] = u(0, 0.3);
      known[i] = u(0, 0.2);
    }
    for (double& s : swept) s = u(0, 1) < 0.2 ? 0.0 : u(0, 0.5);
    std::vector<double> reference(padded);
    std::vector<char> due(padded);
    for (std::size_t i = 0; i < padded; ++i) {
      double d = 0.0;
      for (int j = n - 1; j >= 0; --j) d += lever[static_cast<std::size_t>(j) * padded + i] * swept[static_cast<std::size_t>(j)];
      reference[i] = d;
      if (i % 7 == 3) known[i] = margin[i] + (d - at[i]);  // a tie (or within an ulp): what the formula says
      if (i % 29 == 5) known[i] = std::nan("");
      due[i] = !(known[i] - (d - at[i]) >= margin[i]);
      due_seen += due[i];
      clear_seen += !due[i];
    }
    const due::Items items{padded, n, lever.data(), margin.data()};
    for (const int width : {2, 4}) {
      if (width == 4 && !avx2) continue;
      std::vector<double> moved(padded, -1.0);
      for (std::size_t base = 0; base < padded; base += 64) {
        const std::uint64_t bits = width == 2 ? due::due_bits<2>(items, base, swept.data(), known.data(), at.data(), moved.data())
                                              : due::due_bits_avx2(items, base, swept.data(), known.data(), at.data(), moved.data());
        for (std::size_t i = base; i < std::min(padded, base + 64); ++i)
          ASSERT_EQ((bits >> (i - base)) & 1, static_cast<std::uint64_t>(due[i])) << "width " << width << ", trial " << trial << ", item " << i;
        if (padded - base < 64) {
          EXPECT_EQ(bits >> (padded - base), 0u) << "bits beyond the items";
        }
      }
      for (std::size_t i = 0; i < padded; ++i) ASSERT_EQ(moved[i], reference[i]) << "width " << width << ", item " << i;  // bit for bit
    }
  }
  EXPECT_GT(due_seen, 1000);
  EXPECT_GT(clear_seen, 1000);
}

}  // namespace
}  // namespace wearplace
