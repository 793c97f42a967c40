// The robot's collision shapes on the real arms of tests/data/robots: capsules fitted to each link's
// mesh enclose it, are tighter than the capsule of its bounding box, and never call two links apart
// by more than the fit's excess closer than their meshes are; the home pose and a real UR3e's
// recorded poses are clear. Mesh-to-mesh distances come from a brute-force oracle over triangle pairs.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "cell/capsule_fit.hpp"
#include "cell/clearance.hpp"
#include "cell/distance.hpp"
#include "cell/mesh_tree.hpp"
#include "cell/pair_cells.hpp"
#include "io/csv.hpp"
#include "io/read_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "real_robots.hpp"

namespace wearplace {
namespace {

using testing::real_arm_options;
using testing::real_arms;
using testing::real_robot;

struct BoxedTriangle {
  Triangle t;
  Eigen::AlignedBox3d box;
};

// a body's collision meshes in its own frame
std::vector<Triangle> body_triangles(const Body& body) {
  std::vector<Triangle> out;
  for (const Geometry& g : body.collisions) {
    TriangleMesh mesh;
    switch (g.kind) {
      case Geometry::Kind::kBox: mesh = make_box_mesh(g.box_size); break;
      case Geometry::Kind::kCylinder: mesh = make_cylinder_mesh(g.radius, g.length); break;
      case Geometry::Kind::kSphere: ADD_FAILURE() << "no sphere in the real arms: " << g.link; break;
      case Geometry::Kind::kMesh: {
        MeshImport import;
        import.file = g.mesh_path;
        import.scale = g.mesh_scale;
        MeshInfo info;
        Diagnostics ignored;
        mesh = load_mesh(import, info, ignored);
      }
    }
    mesh.transform(g.X_BG);
    for (const auto& t : mesh.triangles)
      out.push_back({mesh.vertices[static_cast<std::size_t>(t[0])], mesh.vertices[static_cast<std::size_t>(t[1])],
                     mesh.vertices[static_cast<std::size_t>(t[2])]});
  }
  return out;
}

std::vector<BoxedTriangle> placed(const std::vector<Triangle>& tris, const Pose& X) {
  std::vector<BoxedTriangle> out;
  for (const Triangle& t : tris) {
    BoxedTriangle b{{X * t.a, X * t.b, X * t.c}, {}};
    b.box.extend(b.t.a);
    b.box.extend(b.t.b);
    b.box.extend(b.t.c);
    out.push_back(b);
  }
  return out;
}

double box_distance(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  const Vector3 gap = (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(0.0);
  return gap.norm();
}

// two triangles' distance: the nearest points lie on an edge of one of them (0 when they cross)
double triangle_distance(const Triangle& p, const Triangle& q) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto* pair : {&p, &q}) {
    const Triangle& e = *pair;
    const Triangle& other = pair == &p ? q : p;
    d = std::min({d, segment_triangle_distance(e.a, e.b, other), segment_triangle_distance(e.b, e.c, other),
                  segment_triangle_distance(e.c, e.a, other)});
  }
  return d;
}

// the meshes' distance when below `cap` (else a value of at least `cap`): every pair of triangles whose
// boxes are nearer than the best distance so far
double mesh_distance(const std::vector<BoxedTriangle>& a, const std::vector<BoxedTriangle>& b, double cap) {
  Eigen::AlignedBox3d box_a, box_b;
  for (const BoxedTriangle& t : a) box_a.extend(t.box);
  for (const BoxedTriangle& t : b) box_b.extend(t.box);
  std::vector<const BoxedTriangle*> near_a, near_b;
  for (const BoxedTriangle& t : a)
    if (box_distance(t.box, box_b) < cap) near_a.push_back(&t);
  for (const BoxedTriangle& t : b)
    if (box_distance(t.box, box_a) < cap) near_b.push_back(&t);
  double best = cap;
  for (const BoxedTriangle* s : near_a)
    for (const BoxedTriangle* t : near_b)
      if (box_distance(s->box, t->box) < best) best = std::min(best, triangle_distance(s->t, t->t));
  return best;
}

// the capsule of a mesh's bounding box (the rule the fit replaced), for comparison
FittedCapsule bounding_box_capsule(const TriangleMesh& mesh) {
  const Eigen::AlignedBox3d box = mesh.bounds();
  const Vector3 size = box.sizes();
  int axis = 0;
  size.maxCoeff(&axis);
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  Matrix3 R;
  R.col(0) = Vector3::Unit(u);
  R.col(1) = Vector3::Unit(v);
  R.col(2) = Vector3::Unit(axis);
  Pose X = Pose::Identity();
  X.linear() = R;
  X.translation() = box.center();
  const Capsule c = fit_cylinder_capsule(X, 0.5 * std::hypot(size[u], size[v]), size[axis]);
  return {c.a, c.b, c.radius};
}

bool inside_union(const Vector3& p, const std::vector<FittedCapsule>& caps) {
  for (const FittedCapsule& c : caps)
    if (point_segment_distance(p, c.a, c.b) <= c.radius * (1 + 1e-9) + 1e-12) return true;
  return false;
}

TEST(CapsuleFit, EnclosesEveryLinkMeshOfThirteenRealArmsTighterThanItsBoundingBox) {
  std::mt19937_64 rng(40);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int meshes = 0, capsules = 0;
  double worst_excess = 0.0, worst_box_excess = 0.0, volume = 0.0, box_volume = 0.0, sum_excess = 0.0, sum_box_excess = 0.0;
  std::string worst;
  for (const auto& arm : real_arms()) {
    const RobotModel model = load_robot(real_robot(arm.urdf), real_arm_options(arm));
    for (const Body& body : model.bodies)
      for (const Geometry& g : body.collisions) {
        if (g.kind != Geometry::Kind::kMesh) continue;
        MeshImport import;
        import.file = g.mesh_path;
        import.scale = g.mesh_scale;
        MeshInfo info;
        Diagnostics ignored;
        const TriangleMesh mesh = load_mesh(import, info, ignored);
        const std::vector<FittedCapsule> fit = fit_mesh_capsules(mesh);
        ASSERT_FALSE(fit.empty());
        EXPECT_LE(static_cast<int>(fit.size()), CapsuleFitOptions{}.max_capsules);
        // every vertex, and random points of every triangle, inside the union
        int outside = 0;
        for (const auto& t : mesh.triangles) {
          const Vector3 &a = mesh.vertices[static_cast<std::size_t>(t[0])], &b = mesh.vertices[static_cast<std::size_t>(t[1])],
                        &c = mesh.vertices[static_cast<std::size_t>(t[2])];
          for (int k = 0; k < 4; ++k) {
            double x = unit(rng), y = unit(rng);
            if (x + y > 1) x = 1 - x, y = 1 - y;
            outside += !inside_union(a + x * (b - a) + y * (c - a), fit);
          }
          outside += !inside_union(a, fit) + !inside_union(b, fit) + !inside_union(c, fit);
        }
        EXPECT_EQ(outside, 0) << arm.name << " " << g.link;
        // the same bits again
        const std::vector<FittedCapsule> again = fit_mesh_capsules(mesh);
        ASSERT_EQ(again.size(), fit.size());
        for (std::size_t i = 0; i < fit.size(); ++i) EXPECT_TRUE(again[i].a == fit[i].a && again[i].b == fit[i].b && again[i].radius == fit[i].radius);
        // tighter than the box's capsule: in volume, and in how far its surface stands off the mesh
        const FittedCapsule box = bounding_box_capsule(mesh);
        double v = 0.0;
        for (const FittedCapsule& c : fit) v += c.volume();
        const double excess = capsule_fit_excess(mesh, fit, 200), box_excess = capsule_fit_excess(mesh, {box}, 200);
        sum_excess += excess, sum_box_excess += box_excess;
        if (std::getenv("WEARPLACE_FIT_DETAIL"))
          std::cout << fmt::format("  {:<22} {:<16} {:>6} triangles: {} capsules, excess {:.1f} mm (box {:.1f} mm), volume {:.0f} %\n", arm.name,
                                   g.link, mesh.size(), fit.size(), 1000 * excess, 1000 * box_excess, 100 * v / box.volume());
        if (excess > worst_excess) worst_excess = excess, worst = arm.name + " " + g.link;
        worst_box_excess = std::max(worst_box_excess, box_excess);
        volume += v, box_volume += box.volume();
        ++meshes, capsules += static_cast<int>(fit.size());
      }
  }
  std::cout << fmt::format("{} link meshes, {} capsules; volume {:.1f} % of the bounding-box capsules'; excess mean {:.1f} mm "
                           "(bounding-box capsules' {:.1f} mm), worst {:.1f} mm ({}; bounding-box capsules' {:.1f} mm)\n",
                           meshes, capsules, 100.0 * volume / box_volume, 1000 * sum_excess / meshes, 1000 * sum_box_excess / meshes,
                           1000 * worst_excess, worst, 1000 * worst_box_excess);
  // tighter as a whole: a broad phase that sends fewer poses to the meshes' narrow phase
  EXPECT_GE(meshes, 90);
  EXPECT_LT(volume, 0.6 * box_volume);
  EXPECT_LT(sum_excess, 0.8 * sum_box_excess);
}

// Every checked pair of links at the home pose and at seeded random poses within the limits, by the
// collision world (capsules, then the meshes' narrow phase) and by the oracle on the meshes: the world
// never calls a pose clear whose meshes cross, never reads a clearance above the meshes', and how often
// it calls a pose a self-collision that the meshes keep clear (the goal is never).
struct PairStatistics {
  int poses = 0, false_collisions = 0, home_false_collisions = 0, missed = 0, collisions = 0;
};

// the oracle's distances are exact below this (m)
constexpr double kNear = 0.03;

PairStatistics compare_self_collisions(const testing::RealArm& arm, int random_poses) {
  const RobotModel model = load_robot(real_robot(arm.urdf), real_arm_options(arm));
  Cell cell;
  Diagnostics notes;
  const CollisionWorld world(model, cell, make_robot_shapes(model, {}, model.tip_index, cell.collision, notes));
  const RobotShapes& shapes = world.shapes();
  const std::unique_ptr<ClearanceData> data = world.make_data();
  std::vector<std::vector<Triangle>> tris;
  for (const Body& b : model.bodies) tris.push_back(body_triangles(b));
  std::set<std::pair<int, int>> groups;
  for (const auto& [i, k] : shapes.checked)
    groups.insert({shapes.group_of[static_cast<std::size_t>(i)], shapes.group_of[static_cast<std::size_t>(k)]});
  PairStatistics s;
  KinematicsData fk(model);
  std::mt19937_64 rng(41);
  for (int pose = 0; pose <= random_poses; ++pose) {
    VectorX q = VectorX::Zero(model.dof());
    for (int j = 0; pose > 0 && j < model.dof(); ++j) {
      const Joint& joint = model.joints[static_cast<std::size_t>(j)];
      const double lo = std::isfinite(joint.q_min) ? std::max(joint.q_min, -M_PI) : -M_PI;
      const double hi = std::isfinite(joint.q_max) ? std::min(joint.q_max, M_PI) : M_PI;
      q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    calc_forward_kinematics(model, q, fk);
    const PoseClearance pc = world.check_pose(fk, Pose::Identity(), *data);
    double nearest = std::numeric_limits<double>::infinity();
    std::string pair;
    for (const auto& [g, h] : groups) {
      const double d = mesh_distance(placed(tris[static_cast<std::size_t>(g)], fk.X_RB[static_cast<std::size_t>(g)]),
                                     placed(tris[static_cast<std::size_t>(h)], fk.X_RB[static_cast<std::size_t>(h)]), kNear);
      if (d < nearest) nearest = d, pair = shapes.group_names[static_cast<std::size_t>(g)] + " / " + shapes.group_names[static_cast<std::size_t>(h)];
    }
    if (nearest < kNear) {
      EXPECT_LE(pc.min_self_clearance, nearest + 1e-9) << arm.name << " pose " << pose << ": " << pair;
    }
    const bool crossing = nearest <= 0.0;
    s.collisions += crossing;
    if (crossing && !pc.collision) {
      ++s.missed;
      ADD_FAILURE() << arm.name << " pose " << pose << ": the meshes of " << pair << " cross, the world says clear";
    }
    if (pc.collision && !crossing) {
      ++s.false_collisions;
      if (pose == 0) {
        ++s.home_false_collisions;
        ADD_FAILURE() << arm.name << " at its home pose: " << pc.what << "; the meshes are " << nearest << " m apart (" << pair << ")";
      }
    }
    ++s.poses;
  }
  return s;
}

TEST(RobotShapes, NoRealArmCollidesWithItselfAtHomeAndTheMeshesDecideEveryRandomPose) {
  int poses = 0, collisions = 0;
  for (const auto& arm : real_arms()) {
    const PairStatistics s = compare_self_collisions(arm, 40);
    std::cout << fmt::format("{:<22} self-collisions of the meshes in {} of {} random poses; false ones: home {}, random {}; missed {}\n",
                             arm.name, s.collisions, s.poses - 1, s.home_false_collisions, s.false_collisions - s.home_false_collisions,
                             s.missed);
    EXPECT_EQ(s.false_collisions, 0) << arm.name;
    poses += s.poses - 1;
    collisions += s.collisions;
  }
  // the random poses do reach real self-collisions, so the comparison means something
  EXPECT_GT(collisions, 20) << collisions << " of " << poses;
}

// A box set 4 mm beside each moving link's mesh (its face across the mesh's farthest vertex along x of
// the cell) at the home pose: the capsules mostly reach into the box, the mesh does not, so the pose is
// clear at a 1 mm margin (the link's clearance 4 mm exactly where its capsules came within the margin,
// else their lower bound) and collides at a 5 mm margin.
TEST(RobotShapes, AnObstacleBesideALinksMeshIsJudgedByTheMeshNotItsCapsules) {
  int links = 0, capsules_inside = 0, exact = 0;
  for (const auto& arm : real_arms()) {
    const RobotModel model = load_robot(real_robot(arm.urdf), real_arm_options(arm));
    KinematicsData fk(model);
    calc_forward_kinematics(model, VectorX::Zero(model.dof()), fk);
    CollisionSettings no_self;
    no_self.self_collision = false;
    Diagnostics fitted;
    const RobotShapes shapes = make_robot_shapes(model, {}, model.tip_index, no_self, fitted);
    for (int b = 1; b <= model.dof(); ++b) {
      const std::vector<Triangle> tris = body_triangles(model.bodies[static_cast<std::size_t>(b)]);
      if (tris.empty()) continue;
      double x_max = -INFINITY;
      for (const Triangle& t : tris)
        for (const Vector3& v : {t.a, t.b, t.c}) x_max = std::max(x_max, (fk.X_RB[static_cast<std::size_t>(b)] * v).x());
      for (const double margin : {0.001, 0.005}) {
        CellSpec spec;
        spec.collision.margin = margin;
        spec.collision.self_collision = false;
        CellObjectSpec box;
        box.name = "block";
        box.shape = ShapeKind::kBox;
        box.size = Vector3(1.0, 4.0, 4.0);
        box.X_PO = make_pose(Vector3(x_max + 0.004 + 0.5, 0.0, 0.0));
        spec.objects.push_back(box);
        Diagnostics notes;
        const Cell cell = build_cell(spec, notes);
        const CollisionWorld world(model, cell, shapes);
        const std::unique_ptr<ClearanceData> data = world.make_data();
        const PoseClearance pc = world.check_pose(fk, Pose::Identity(), *data);
        const double d = pc.group_clearance[static_cast<std::size_t>(b)];
        if (margin == 0.001) {
          // other links may reach the box too: this link's clearance is its own
          EXPECT_GE(d, margin) << arm.name << " " << model.bodies[static_cast<std::size_t>(b)].name;
          EXPECT_LE(d, 0.004 + 1e-9) << arm.name << " " << model.bodies[static_cast<std::size_t>(b)].name;
          exact += std::abs(d - 0.004) < 1e-9;
          ++links;
          for (const auto& c : world.shapes().capsules)
            if (c.body == b && std::max((fk.X_RB[static_cast<std::size_t>(b)] * c.a).x(), (fk.X_RB[static_cast<std::size_t>(b)] * c.b).x()) + c.radius > x_max + 0.004) {
              ++capsules_inside;
              break;
            }
        } else {
          EXPECT_TRUE(pc.collision) << arm.name << " " << model.bodies[static_cast<std::size_t>(b)].name;
        }
      }
    }
  }
  EXPECT_GE(links, 70);
  EXPECT_GE(capsules_inside, links / 2);  // the capsules alone would have called most of them collisions
  EXPECT_GE(exact, capsules_inside * 3 / 4);
}

// Every arm is clear of itself at its zero pose where its meshes are (the Panda's link 5 and hand cross at
// q6 = 0 by their collision meshes), and the warning names the pair; a link that stands in a mount that
// follows the base by design (the base casting) is found when the world is made, the rest are not.
TEST(RobotShapes, TheZeroPoseSelfCollisionsAreTheMeshesAndTheMountsTouchingLinksAreFoundAtLoad) {
  for (const auto& arm : real_arms()) {
    const RobotModel model = load_robot(real_robot(arm.urdf), real_arm_options(arm));
    CellSpec spec;
    CellObjectSpec floor;
    floor.name = "stand";
    floor.shape = ShapeKind::kPlane;
    floor.role = ObjectRole::kMount;
    floor.follows_base = true;
    spec.objects.push_back(floor);
    Diagnostics notes;
    const Cell cell = build_cell(spec, notes);
    const CollisionWorld world(model, cell, make_robot_shapes(model, {}, model.tip_index, spec.collision, notes));
    const std::vector<std::string> found = zero_pose_collisions(model, world);
    if (arm.name == "Franka Panda") {
      ASSERT_EQ(found.size(), 1u);
      EXPECT_NE(found.front().find("panda_link5 with panda_link7 (self-collision"), std::string::npos) << found.front();
    } else {
      EXPECT_TRUE(found.empty()) << arm.name << ": " << found.front();
    }
    // the root link stands in the floor; a moving link only where all of its sampled poses reach it
    const std::vector<std::string> touching = world.touch_links(0);
    EXPECT_TRUE(std::any_of(model.bodies[0].links.begin(), model.bodies[0].links.end(), [&](const std::string& l) {
      return std::find(touching.begin(), touching.end(), l) != touching.end();
    })) << arm.name;
    for (const std::string& link : touching) {
      const auto body = std::find_if(model.bodies.begin(), model.bodies.end(), [&](const Body& b) {
        return std::find(b.links.begin(), b.links.end(), link) != b.links.end();
      });
      EXPECT_TRUE(body - model.bodies.begin() <= 1) << arm.name << ": " << link;  // the root or the first link's housing
    }
  }
}

// The joint angles a real UR3e went through (tests/data/rtde/ur3e-rad, actual_q at 25 Hz): none of them is a
// self-collision of its own description (ur_description's ur3e.urdf and meshes, its MoveIt SRDF).
TEST(RobotShapes, EveryPoseARealUr3eWasRecordedInIsClearOfItself) {
  const auto arms = real_arms();
  const RobotModel model = load_robot(real_robot(arms[0].urdf), real_arm_options(arms[0]));
  ASSERT_EQ(model.name, "ur3e");
  for (bool srdf : {true, false}) {
    RobotLoadOptions options = real_arm_options(arms[0]);
    if (!srdf) options.srdf.clear();
    const RobotModel m = load_robot(real_robot(arms[0].urdf), options);
    Cell cell;
    Diagnostics notes;
    const CollisionWorld world(m, cell, make_robot_shapes(m, {}, m.tip_index, cell.collision, notes));
    const std::unique_ptr<ClearanceData> data = world.make_data();
    KinematicsData fk(m);
    int rows = 0;
    for (const char* file : {"L0L1.csv", "L1L2.csv", "L2L3.csv", "L3L4.csv", "L4L5.csv"}) {
      const std::string path = testing::source_path(std::string("tests/data/rtde/ur3e-rad/") + file);
      std::string text = *io::read_file(path);
      std::replace(text.begin(), text.end(), '\r', '\n');  // some of the files end their lines with CR alone
      const io::TextCsvTable table = io::parse_text_csv(text, path);
      std::vector<std::size_t> columns;
      for (int j = 0; j < 6; ++j) columns.push_back(table.require_column(fmt::format("actual_q_{}", j)));
      for (std::size_t r = 0; r < table.row_count(); ++r, ++rows) {
        VectorX q(6);
        for (int j = 0; j < 6; ++j) q[j] = std::stod(std::string(table.row(r)[columns[static_cast<std::size_t>(j)]]));
        calc_forward_kinematics(m, q, fk);
        const PoseClearance pc = world.check_pose(fk, Pose::Identity(), *data);
        EXPECT_FALSE(pc.collision) << file << " row " << r << (srdf ? " with" : " without") << " the SRDF: " << pc.what;
      }
    }
    EXPECT_EQ(rows, 225);
  }
}

// The joint cells' bounds of two bodies' mesh clearance (cell/pair_cells.hpp) on every pair of the real
// arms, at random joint values: never above the meshes' distance (the brute-force oracle), and within
// the stated fall of it: at least margin + kReach wherever the meshes are kSlack past the searched limit.
TEST(PairCells, EveryBoundIsBelowTheMeshesDistanceAndUsefulWhereTheyAreApart) {
  constexpr double margin = 0.0;
  const double limit = margin + PairCells::kSlack + PairCells::kReach;
  int bounds = 0, useful = 0, apart = 0;
  double worst_fall = 0.0;
  for (const auto& arm : real_arms()) {
    const RobotModel model = load_robot(real_robot(arm.urdf), real_arm_options(arm));
    Diagnostics notes;
    const RobotShapes shapes = make_robot_shapes(model, {}, model.tip_index, CollisionSettings{}, notes);
    std::vector<MeshTree> trees;
    for (const TriangleMesh& mesh : shapes.body_meshes) trees.emplace_back(mesh);
    trees.resize(model.bodies.size());
    const PairCells cells(model, trees, margin);
    PairCellCache cache;
    std::vector<std::vector<Triangle>> tris;
    for (const Body& b : model.bodies) tris.push_back(body_triangles(b));
    KinematicsData fk(model);
    std::mt19937_64 rng(44);
    for (int pose = 0; pose < 12; ++pose) {
      VectorX q(model.dof());
      for (int j = 0; j < model.dof(); ++j) {
        const Joint& joint = model.joints[static_cast<std::size_t>(j)];
        q[j] = std::uniform_real_distribution<double>(std::isfinite(joint.q_min) ? std::max(joint.q_min, -M_PI) : -M_PI,
                                                      std::isfinite(joint.q_max) ? std::min(joint.q_max, M_PI) : M_PI)(rng);
      }
      calc_forward_kinematics(model, q, fk);
      for (int a = 0; a < static_cast<int>(model.bodies.size()); ++a) {
        for (int b = a + 2; b < static_cast<int>(model.bodies.size()); ++b) {
          const double bound = cells.bound(a, b, q, cache);
          if (trees[static_cast<std::size_t>(a)].empty() || trees[static_cast<std::size_t>(b)].empty()) {
            EXPECT_EQ(bound, -INFINITY);
            continue;
          }
          const double cap = limit + 2.0 * PairCells::kSlack;
          const double d = mesh_distance(placed(tris[static_cast<std::size_t>(a)], fk.X_RB[static_cast<std::size_t>(a)]),
                                         placed(tris[static_cast<std::size_t>(b)], fk.X_RB[static_cast<std::size_t>(b)]), cap);
          ++bounds;
          EXPECT_LE(bound, d + 1e-12) << arm.name << " bodies " << a << ", " << b << " pose " << pose;
          EXPECT_LE(bound, limit);
          EXPECT_EQ(cells.bound(b, a, q, cache), bound);  // either order, the same cell
          if (d >= limit + PairCells::kSlack) {
            ++apart;
            useful += bound >= margin + PairCells::kReach - 1e-9;
            EXPECT_GE(bound, margin + PairCells::kReach - 1e-9) << arm.name << " bodies " << a << ", " << b << " pose " << pose;
          } else {
            worst_fall = std::max(worst_fall, std::min(d, limit) - bound);
          }
        }
      }
    }
  }
  std::cout << fmt::format("{} bounds; {} of {} pairs apart by the limit and kSlack were shown clear; largest fall below the distance "
                           "(nearer pairs) {:.4g} m\n",
                           bounds, useful, apart, worst_fall);
  EXPECT_GT(bounds, 1000);
  EXPECT_LE(worst_fall, 2.0 * PairCells::kSlack + 1e-9);
}

// A real mesh arm's random smooth motions, reaching self-collisions, checked with skipping (the memo
// and the joint cells) and with every sample checked exactly: the same first collision and pair.
TEST(PairCells, TrajectoriesOfRealArmsCollideAtTheSameSampleWithAndWithoutSkipping) {
  int collided = 0, motions = 0;
  for (const auto& arm : real_arms()) {
    const RobotModel model = load_robot(real_robot(arm.urdf), real_arm_options(arm));
    Cell skipping, every;
    every.collision.skip_by_displacement = false;
    Diagnostics notes;
    const CollisionWorld a(model, skipping, make_robot_shapes(model, {}, model.tip_index, skipping.collision, notes));
    const CollisionWorld b(model, every, make_robot_shapes(model, {}, model.tip_index, every.collision, notes));
    const std::unique_ptr<ClearanceData> da = a.make_data(), db = b.make_data();
    std::mt19937_64 rng(45);
    auto u = [&](double from, double to) { return std::uniform_real_distribution<double>(from, to)(rng); };
    for (int t = 0; t < 6; ++t, ++motions) {
      const int n = model.dof();
      VectorX q0(n), amp(n), f(n);
      for (int j = 0; j < n; ++j) q0[j] = u(-1.5, 1.5), amp[j] = u(0, 1.2), f[j] = u(0.5, 2.0);
      std::vector<JointVector> q;
      for (int k = 0; k < 400; ++k) {
        VectorX qk = q0 + amp.cwiseProduct((f * (k * 0.008)).array().sin().matrix());
        for (int j = 0; j < n; ++j) {
          const Joint& joint = model.joints[static_cast<std::size_t>(j)];
          qk[j] = std::clamp(qk[j], std::isfinite(joint.q_min) ? joint.q_min : -10.0, std::isfinite(joint.q_max) ? joint.q_max : 10.0);
        }
        q.push_back(qk);
      }
      const TrajectoryClearance ra = a.check_trajectory(q, Pose::Identity(), *da);
      const TrajectoryClearance rb = b.check_trajectory(q, Pose::Identity(), *db);
      EXPECT_EQ(ra.first_collision, rb.first_collision) << arm.name << " motion " << t << ": " << ra.what << " / " << rb.what;
      EXPECT_EQ(ra.what, rb.what) << arm.name << " motion " << t;
      collided += rb.first_collision >= 0;
    }
  }
  std::cout << fmt::format("{} of {} motions of the real arms collide\n", collided, motions);
  EXPECT_GT(collided, 10);
  EXPECT_LT(collided, motions - 10);
}

}  // namespace
}  // namespace wearplace
