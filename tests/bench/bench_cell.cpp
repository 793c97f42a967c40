// Clearance of the UR3 with a tool in a 100k-triangle cell: one pose (every capsule against the cell,
// self-collision pairs) and a joint trajectory with and without skipping by displacement. The cell is
// the sample work cell's layout with its surfaces finely tessellated, as CAD exports curved parts.
#include <benchmark/benchmark.h>

#include <random>

#include "cell/clearance.hpp"
#include "robot/urdf_loader.hpp"

namespace wearplace {
namespace {

// the surface of an axis-aligned box cut into n x n squares per face (12 n^2 triangles)
TriangleMesh tessellated_box(const Vector3& lo, const Vector3& hi, int n) {
  TriangleMesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int base = static_cast<int>(m.vertices.size());
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          Vector3 p;
          p[axis] = side ? hi[axis] : lo[axis];
          p[u] = lo[u] + (hi[u] - lo[u]) * i / n;
          p[v] = lo[v] + (hi[v] - lo[v]) * j / n;
          m.vertices.push_back(p);
        }
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const int a = base + i * (n + 1) + j, b = a + n + 1;
          if (side) {
            m.triangles.push_back({a, b, b + 1});
            m.triangles.push_back({a, b + 1, a + 1});
          } else {
            m.triangles.push_back({a, b + 1, b});
            m.triangles.push_back({a, a + 1, b + 1});
          }
        }
    }
  return m;
}

CellObject object(const std::string& name, ObjectRole role, TriangleMesh mesh) {
  CellObject o;
  o.spec.name = name;
  o.spec.role = role;
  o.spec.shape = ShapeKind::kMesh;
  o.info.watertight = is_watertight(mesh);
  o.info.triangles = mesh.size();
  o.bounds = mesh.bounds();
  o.mesh = std::move(mesh);
  return o;
}

// a pipe lying on the table, as a fine CAD export of a curved part: `sides` x `rings` quads
TriangleMesh tessellated_pipe(const Pose& X, double radius, double length, int sides, int rings) {
  TriangleMesh m;
  for (int r = 0; r <= rings; ++r)
    for (int k = 0; k < sides; ++k) {
      const double a = 2 * M_PI * k / sides;
      m.vertices.push_back(X * Vector3(radius * std::cos(a), radius * std::sin(a), length * (static_cast<double>(r) / rings - 0.5)));
    }
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < sides; ++k) {
      const int a = r * sides + k, b = r * sides + (k + 1) % sides;
      m.triangles.push_back({a, b, b + sides});
      m.triangles.push_back({a, b + sides, a + sides});
    }
  return m;
}

enum class Layout { kFineFlatFaces, kFineCurvedPart };

struct Fixture {
  RobotModel model = load_robot("ur3");
  Cell cell;
  std::unique_ptr<CollisionWorld> world;
  std::unique_ptr<ClearanceData> data;
  Pose X_CB = make_pose(Vector3(-0.25, 0.0, 0.8));  // on the table top
  std::vector<VectorX> clear_poses;

  explicit Fixture(bool skip, Layout layout = Layout::kFineFlatFaces) {
    if (layout == Layout::kFineFlatFaces) {
      // worst case: the flat faces the robot stands on and works over cut into 1 to 3 cm triangles
      cell.objects.push_back(object("table", ObjectRole::kMount, tessellated_box(Vector3(-0.6, -0.4, 0.76), Vector3(0.6, 0.4, 0.8), 50)));
      cell.objects.push_back(object("fixture", ObjectRole::kObstacle, tessellated_box(Vector3(0.15, -0.1, 0.8), Vector3(0.45, 0.1, 0.86), 40)));
      cell.objects.push_back(object("fence", ObjectRole::kObstacle, tessellated_box(Vector3(-1.0, 0.7, 0.0), Vector3(1.0, 0.72, 1.8), 60)));
    } else {
      // as CAD exports it: flat faces as few triangles, a curved part (a pipe on the table) finely
      cell.objects.push_back(object("table", ObjectRole::kMount, tessellated_box(Vector3(-0.6, -0.4, 0.76), Vector3(0.6, 0.4, 0.8), 1)));
      cell.objects.push_back(object("pipe", ObjectRole::kObstacle,
                                    tessellated_pipe(make_pose(Vector3(0.3, 0.0, 0.85), Vector3(M_PI / 2, 0, 0)), 0.05, 0.4, 500, 100)));
      cell.objects.push_back(object("fence", ObjectRole::kObstacle, tessellated_box(Vector3(-1.0, 0.7, 0.0), Vector3(1.0, 0.72, 1.8), 1)));
    }
    cell.collision.skip_by_displacement = skip;
    Diagnostics d;
    const std::vector<Capsule> tool = {Capsule{0, true, "tool", Vector3(0, 0, 0), Vector3(0, 0, 0.1), 0.02}};
    RobotShapes shapes = make_robot_shapes(model, tool, *model.find_frame("tool0"), cell.collision, d);
    world = std::make_unique<CollisionWorld>(model, cell, std::move(shapes));
    data = world->make_data();
    // clear poses within reach of the table and fixture
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-M_PI, M_PI);
    KinematicsData fk(model);
    while (clear_poses.size() < 256) {
      VectorX q(6);
      for (int j = 0; j < 6; ++j) q[j] = u(rng);
      q[1] = -0.5 * M_PI + 0.4 * u(rng) / M_PI;  // mostly upright, over the table
      calc_forward_kinematics(model, q, fk);
      if (!world->check_pose(fk, X_CB, *data).collision) clear_poses.push_back(q);
    }
  }
};

void clear_pose_benchmark(benchmark::State& state, Layout layout) {
  Fixture f(false, layout);
  KinematicsData fk(f.model);
  std::size_t i = 0;
  for (auto _ : state) {
    calc_forward_kinematics(f.model, f.clear_poses[i++ % f.clear_poses.size()], fk);
    benchmark::DoNotOptimize(f.world->check_pose(fk, f.X_CB, *f.data));
  }
  state.counters["triangles"] = static_cast<double>(f.cell.triangle_count());
  state.counters["capsules"] = static_cast<double>(f.world->shapes().capsules.size());
  state.counters["self_pairs"] = static_cast<double>(f.world->shapes().checked.size());
}
void BM_Clearance_ClearPose_FineFlatFaces(benchmark::State& state) { clear_pose_benchmark(state, Layout::kFineFlatFaces); }
void BM_Clearance_ClearPose_FineCurvedPart(benchmark::State& state) { clear_pose_benchmark(state, Layout::kFineCurvedPart); }
BENCHMARK(BM_Clearance_ClearPose_FineFlatFaces)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Clearance_ClearPose_FineCurvedPart)->Unit(benchmark::kMicrosecond);

// a smooth 1000-sample motion about a clear pose (8 ms samples of joint sines, up to 0.6 rad)
std::vector<JointVector> trajectory(const Fixture& f) {
  std::vector<JointVector> q;
  const VectorX q0 = f.clear_poses[7];
  for (int k = 0; k < 1000; ++k) {
    VectorX x = q0;
    for (int j = 0; j < 6; ++j) x[j] += 0.6 * std::sin((0.5 + 0.2 * j) * k * 0.008);
    q.push_back(x);
  }
  return q;
}

void trajectory_benchmark(benchmark::State& state, bool skip) {
  Fixture f(skip);
  const std::vector<JointVector> q = trajectory(f);
  TrajectoryClearance r;
  for (auto _ : state) {
    r = f.world->check_trajectory(q, f.X_CB, *f.data);
    benchmark::DoNotOptimize(r.min_clearance);
  }
  state.counters["per_sample"] = benchmark::Counter(static_cast<double>(q.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["first_collision"] = r.first_collision;
  state.counters["checks_fraction"] = static_cast<double>(r.capsule_checks) / static_cast<double>(std::max(1L, r.capsule_checks_possible));
}
void BM_Clearance_Trajectory_EverySample(benchmark::State& state) { trajectory_benchmark(state, false); }
void BM_Clearance_Trajectory_SkipByDisplacement(benchmark::State& state) { trajectory_benchmark(state, true); }
BENCHMARK(BM_Clearance_Trajectory_EverySample)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Clearance_Trajectory_SkipByDisplacement)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace wearplace

BENCHMARK_MAIN();
