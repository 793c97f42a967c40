#include "cell/clearance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>

#include <embree3/rtcore.h>
#include <fmt/format.h>

#include "cell/displacement_due.hpp"
#include "cell/distance.hpp"
#include "cell/mesh_tree.hpp"
#include "cell/pair_cells.hpp"
#include "core/simd.hpp"
#include "core/text.hpp"

namespace wearplace {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Embree works in float: candidate spheres are grown by this much so that rounding never loses a triangle
constexpr double kFloatSlack = 1e-4;  // m
// a fixed, irrational-looking direction for the inside test (hits on edges have measure zero)
const Vector3 kRayDirection = Vector3(0.5773502, 0.6172134, 0.5345225).normalized();
// the displacement bounds of a trajectory's step are summed this many capsules and pairs at a time
constexpr std::size_t kDueLanes = 4;
// The narrow phase: a capsule closer than its margin is checked again on its body's mesh, against the
// cell's triangles within the margin plus this of the capsule, so that its exact clearance is known up
// to the margin plus this (beyond it, it reads as that).
constexpr double kNarrowReach = 0.02;  // m
// the same for a pair of links: their meshes' distance is searched only this far past the self margin
// (FCL's search grows fast with it on nested housings)
constexpr double kNarrowPairReach = 0.003;  // m
// the clearance of two meshes that cross (their depth is not computed): below any margin, 0 included
constexpr double kCrossing = -1e-9;  // m

struct EmbreeScene {
  RTCScene scene = nullptr;
  std::vector<int> object_of_geometry;  // geomID -> cell object index
  double inflate = 0.0;                 // the largest of its objects' (CellObject::inflate)
};

}  // namespace

struct CollisionWorld::Impl {
  const RobotModel& model;
  Cell cell;
  RobotShapes shapes;
  RTCDevice device = nullptr;
  EmbreeScene fixed, base;                           // cell frame; base frame (mounts that follow the base)
  std::vector<std::vector<Triangle>> triangles;      // per object, double
  struct Bounds {
    Vector3 centre;  // of a sphere around the triangle
    double radius;
    Vector3 normal;  // unit normal of its plane
    double offset;   // normal . (any vertex)
  };
  std::vector<std::vector<Bounds>> bounds;           // per object, per triangle
  std::vector<std::vector<char>> applies;            // [capsule][object]: the capsule must keep clear of it
  std::vector<std::vector<double>> reach;            // [capsule][joint]: displacement per radian (or metre)
  // per pair: the capsule on the later body and the earlier body: only joints earlier .. later body - 1
  // move the one against the other, so the pair's displacement bound is the later capsule's bound summed
  // from joint `first` on
  std::vector<std::pair<int, int>> pair_later_first;
  // the displacement bounds of the capsules, then of the pairs ("items"), as a table by joint: item i's
  // bound is sum over j of lever[j * padded + i] * (joint j's travel), its lever arms from reach (a
  // pair's 0 before its `first` joint); padded to whole lanes with items that are never due
  std::size_t items = 0;
  std::vector<double> lever;
  std::vector<double> item_margin;  // margin for a capsule, self_margin for a pair; 0 for the padding
  due::Items due_items;             // the two above, the padded count and the joints, for the due test
  std::vector<std::vector<char>> touching;  // [object][capsule]: a mount the capsule may touch
  std::vector<MeshTree> trees;               // per body: its mesh where the capsules are only the broad phase
  std::optional<PairCells> cells;            // bounds of the meshes' clearance by joint cells (with skipping)

  // Per mount, the capsules that may touch it: those of touch_links where given; else, for a mount
  // that follows the base, those that touch it (closer than the margin) in every one of kMountSamples
  // random poses, as a housing below the base plane does by design (for a fixed mount, the root
  // link's alone). Other objects: none.
  static constexpr int kMountSamples = 64;
  std::vector<std::vector<char>> mount_touches() const {
    const std::size_t nc = shapes.capsules.size();
    std::vector<std::vector<char>> out(cell.objects.size(), std::vector<char>(nc, 0));
    std::vector<std::size_t> sampled;
    for (std::size_t o = 0; o < cell.objects.size(); ++o) {
      const CellObjectSpec& spec = cell.objects[o].spec;
      if (spec.role != ObjectRole::kMount) continue;
      if (spec.touch_links) {
        std::vector<std::string> names;
        for (const Body& b : model.bodies) names.insert(names.end(), b.links.begin(), b.links.end());
        std::vector<Problem> problems;
        for (const std::string& link : *spec.touch_links) {
          if (std::find(names.begin(), names.end(), link) == names.end()) {
            problems.push_back({spec.where, fmt::format("touch_links: no link '{}' on the robot{}", link, did_you_mean(link, names)),
                                "links: " + quoted_list(names)});
            continue;
          }
          for (std::size_t c = 0; c < nc; ++c) {
            const Body& body = model.bodies[static_cast<std::size_t>(shapes.capsules[c].body)];
            if (!shapes.capsules[c].tool && std::find(body.links.begin(), body.links.end(), link) != body.links.end()) out[o][c] = 1;
          }
        }
        if (!problems.empty()) throw InputError(std::move(problems));
        continue;
      }
      for (std::size_t c = 0; c < nc; ++c) out[o][c] = shapes.capsules[c].body == 0;
      if (spec.follows_base) sampled.push_back(o);
    }
    if (sampled.empty()) return out;
    std::vector<std::vector<int>> count(cell.objects.size(), std::vector<int>(nc, 0));
    std::mt19937_64 rng(2021);
    KinematicsData data(model);
    const int n = model.dof();
    VectorX q(n);
    for (int s = 0; s < kMountSamples; ++s) {
      for (int j = 0; j < n; ++j) {
        const Joint& joint = model.joints[static_cast<std::size_t>(j)];
        const double lo = std::isfinite(joint.q_min) ? std::max(joint.q_min, -M_PI) : -M_PI;
        const double hi = std::isfinite(joint.q_max) ? std::min(joint.q_max, M_PI) : M_PI;
        q[j] = lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
      }
      calc_forward_kinematics(model, q, data);
      for (std::size_t c = 0; c < nc; ++c) {
        const Capsule& cap = shapes.capsules[c];
        const Pose& X = data.X_RB[static_cast<std::size_t>(cap.body)];
        const Vector3 a = X * cap.a, b = X * cap.b;
        const MeshTree& tree = trees[static_cast<std::size_t>(cap.body)];
        for (const std::size_t o : sampled) {
          double d = surface_distance(o, a, b, cap.radius + cell.collision.margin) - cap.radius;
          if (d < cell.collision.margin && !cap.tool && !tree.empty()) d = body_surface_distance(o, tree, X, cell.collision.margin);
          if (d < cell.collision.margin) ++count[o][c];
        }
      }
    }
    for (const std::size_t o : sampled)
      for (std::size_t c = 0; c < nc; ++c) out[o][c] = out[o][c] || count[o][c] == kMountSamples;
    return out;
  }

  // the distance from segment [a, b] (the object's frame) to object o's surface, or `enough` as soon
  // as it is known to be at least that
  double surface_distance(std::size_t o, const Vector3& a, const Vector3& b, double enough) const {
    const CellObject& obj = cell.objects[o];
    if (obj.spec.shape == ShapeKind::kSphere) return point_segment_distance(obj.center, a, b) - obj.spec.radius;
    if (obj.spec.shape == ShapeKind::kPlane) return std::min(obj.normal.dot(a - obj.center), obj.normal.dot(b - obj.center));
    double best = INFINITY;
    for (const Triangle& t : triangles[o]) {
      best = std::min(best, segment_triangle_distance(a, b, t) - obj.inflate);
      if (best < enough) break;
    }
    return best;
  }
  // the distance from a body's mesh (at X in the object's frame) to object o's surface, or `enough` as
  // soon as it is known to be at least that (a plane: the lowest vertex's height, negative below it)
  double body_surface_distance(std::size_t o, const MeshTree& tree, const Pose& X, double enough) const {
    const CellObject& obj = cell.objects[o];
    if (obj.spec.shape == ShapeKind::kSphere) return tree.distance(X, obj.center, enough + obj.spec.radius) - obj.spec.radius;
    if (obj.spec.shape == ShapeKind::kPlane) return tree.height(X, obj.normal, obj.center, enough);
    double best = enough;
    for (const Triangle& t : triangles[o]) best = std::min(best, tree.distance(X, t, best + obj.inflate) - obj.inflate);
    return best;
  }
  std::vector<int> analytic;                         // spheres and planes

  Impl(const RobotModel& m, const Cell& cell_in, RobotShapes s) : model(m), cell(cell_in), shapes(std::move(s)) {
    // later imports (a report's visual meshes, another cell) fork no child once Embree's threads run
    start_mesh_importer();
    // no "threads=N" here: Embree would hold a process-wide TBB limit of N threads for the device's
    // lifetime and serialise the search around it
    device = rtcNewDevice(nullptr);
    if (!device) throw Error(ExitCode::kUnexpected, "Embree device could not be created");
    fixed.scene = rtcNewScene(device);
    base.scene = rtcNewScene(device);
    for (RTCScene sc : {fixed.scene, base.scene}) {
      rtcSetSceneFlags(sc, RTC_SCENE_FLAG_ROBUST);
      rtcSetSceneBuildQuality(sc, RTC_BUILD_QUALITY_HIGH);
    }
    triangles.resize(cell.objects.size());
    bounds.resize(cell.objects.size());
    for (std::size_t o = 0; o < cell.objects.size(); ++o) {
      const CellObject& obj = cell.objects[o];
      if (obj.spec.shape == ShapeKind::kSphere || obj.spec.shape == ShapeKind::kPlane) {
        analytic.push_back(static_cast<int>(o));
        continue;
      }
      std::vector<Triangle>& tris = triangles[o];
      tris.reserve(obj.mesh.size());
      for (const auto& t : obj.mesh.triangles)
        tris.push_back({obj.mesh.vertices[static_cast<std::size_t>(t[0])], obj.mesh.vertices[static_cast<std::size_t>(t[1])],
                        obj.mesh.vertices[static_cast<std::size_t>(t[2])]});
      for (const Triangle& t : tris) {
        const Vector3 mid = (t.a + t.b + t.c) / 3.0;
        const Vector3 n = (t.b - t.a).cross(t.c - t.a).normalized();  // degenerate triangles were dropped
        bounds[o].push_back({mid, std::max({(t.a - mid).norm(), (t.b - mid).norm(), (t.c - mid).norm()}), n, n.dot(t.a)});
      }
      EmbreeScene& target = obj.spec.follows_base ? base : fixed;
      RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                            obj.mesh.vertices.size()));
      for (std::size_t i = 0; i < obj.mesh.vertices.size(); ++i)
        for (int k = 0; k < 3; ++k) v[3 * i + static_cast<std::size_t>(k)] = static_cast<float>(obj.mesh.vertices[i][k]);
      auto* idx = static_cast<unsigned*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), obj.mesh.size()));
      for (std::size_t i = 0; i < obj.mesh.size(); ++i)
        for (int k = 0; k < 3; ++k) idx[3 * i + static_cast<std::size_t>(k)] = static_cast<unsigned>(obj.mesh.triangles[i][static_cast<std::size_t>(k)]);
      rtcCommitGeometry(g);
      const unsigned id = rtcAttachGeometry(target.scene, g);
      rtcReleaseGeometry(g);
      if (target.object_of_geometry.size() <= id) target.object_of_geometry.resize(id + 1, -1);
      target.object_of_geometry[id] = static_cast<int>(o);
      target.inflate = std::max(target.inflate, obj.inflate);
    }
    rtcCommitScene(fixed.scene);
    rtcCommitScene(base.scene);

    const int n = model.dof();
    for (const TriangleMesh& body_mesh : shapes.body_meshes) trees.emplace_back(body_mesh);
    trees.resize(model.bodies.size());
    if (cell.collision.skip_by_displacement) cells.emplace(model, trees, cell.collision.self_margin);
    touching = mount_touches();
    for (std::size_t ci = 0; ci < shapes.capsules.size(); ++ci) {
      const Capsule& c = shapes.capsules[ci];
      std::vector<char> row(cell.objects.size(), 0);
      for (std::size_t o = 0; o < cell.objects.size(); ++o) {
        switch (cell.objects[o].spec.role) {
          case ObjectRole::kObstacle: row[o] = 1; break;
          case ObjectRole::kWorkpiece: row[o] = !(c.tool || c.body == n); break;
          case ObjectRole::kMount: row[o] = !touching[o][ci]; break;
        }
      }
      applies.push_back(std::move(row));
      // a point of body i moves at most sum_j |dq_j| * (distance from axis j), bounded along the chain
      std::vector<double> r(static_cast<std::size_t>(n), 0.0);
      // (a mesh checked in the narrow phase lies within the capsule: its points as far as the radius out)
      const bool narrow = !c.tool && !trees[static_cast<std::size_t>(c.body)].empty();
      const double own = std::max(c.a.norm(), c.b.norm()) + (narrow ? c.radius : 0.0);
      for (int j = 0; j < n && j + 1 <= c.body; ++j) {
        if (!model.joints[static_cast<std::size_t>(j)].is_revolute()) {
          r[static_cast<std::size_t>(j)] = 1.0;
          continue;
        }
        double chain = own;
        for (int k = j + 1; k < c.body; ++k) chain += model.joints[static_cast<std::size_t>(k)].X_PJ.translation().norm();
        r[static_cast<std::size_t>(j)] = chain;
      }
      reach.push_back(std::move(r));
    }
    for (const auto& [i, k] : shapes.checked) {
      const Capsule& ci = shapes.capsules[static_cast<std::size_t>(i)];
      const Capsule& ck = shapes.capsules[static_cast<std::size_t>(k)];
      // joint j moves body j + 1, and a capsule's reach is 0 for joints at or after its body
      const bool k_later = ck.body >= ci.body;
      pair_later_first.push_back({k_later ? k : i, std::min({ci.body, ck.body, n})});
    }
    items = shapes.capsules.size() + shapes.checked.size();
    const std::size_t padded = (items + kDueLanes - 1) / kDueLanes * kDueLanes;
    lever.assign(static_cast<std::size_t>(n) * padded, 0.0);
    item_margin.assign(padded, 0.0);
    for (std::size_t i = 0; i < items; ++i) {
      const bool capsule = i < shapes.capsules.size();
      const std::size_t c = capsule ? i : static_cast<std::size_t>(pair_later_first[i - shapes.capsules.size()].first);
      const int first = capsule ? 0 : pair_later_first[i - shapes.capsules.size()].second;
      for (int j = first; j < n; ++j) lever[static_cast<std::size_t>(j) * padded + i] = reach[c][static_cast<std::size_t>(j)];
      item_margin[i] = capsule ? cell.collision.margin : cell.collision.self_margin;
    }
    due_items.padded = padded;
    due_items.n = n;
    due_items.lever = lever.data();
    due_items.margin = item_margin.data();
  }

  ~Impl() {
    if (fixed.scene) rtcReleaseScene(fixed.scene);
    if (base.scene) rtcReleaseScene(base.scene);
    if (device) rtcReleaseDevice(device);
  }

  struct Query {
    const Impl* impl;
    const EmbreeScene* scene;
    int capsule;
    Vector3 p0, p1;    // the piece of the axis this query is responsible for
    Vector3 centre;
    double h;          // half length of the piece
    double best;       // axis-to-surface distance so far
    int best_object;
  };

  // the cell object of a point query's candidate triangle, or -1 when capsule c need not keep clear of it
  int object_for(const RTCPointQueryFunctionArguments* args, const EmbreeScene& scene, int c) const {
    if (args->geomID >= scene.object_of_geometry.size()) return -1;
    const int o = scene.object_of_geometry[args->geomID];
    return o >= 0 && applies[static_cast<std::size_t>(c)][static_cast<std::size_t>(o)] ? o : -1;
  }

  static bool on_candidate(RTCPointQueryFunctionArguments* args) {
    Query& q = *static_cast<Query*>(args->userPtr);
    const int o = q.impl->object_for(args, *q.scene, q.capsule);
    if (o < 0) return false;
    // cheap lower bounds first: the piece's distance to the triangle's plane, then to its bounding sphere
    // (a tessellated object's distances are less its tessellation bound: the surface may lie that far out)
    const double inflate = q.impl->cell.objects[static_cast<std::size_t>(o)].inflate;
    const Bounds& bound = q.impl->bounds[static_cast<std::size_t>(o)][args->primID];
    const double s0 = bound.normal.dot(q.p0) - bound.offset, s1 = bound.normal.dot(q.p1) - bound.offset;
    if (s0 * s1 > 0.0 && std::min(std::abs(s0), std::abs(s1)) - inflate >= q.best) return false;
    if (point_segment_distance(bound.centre, q.p0, q.p1) - bound.radius - inflate >= q.best) return false;
    const Triangle& t = q.impl->triangles[static_cast<std::size_t>(o)][args->primID];
    const double d = segment_triangle_distance(q.p0, q.p1, t) - inflate;
    if (d < q.best) {
      q.best = d;
      q.best_object = o;
      const float r = static_cast<float>(q.best + q.h + q.scene->inflate + kFloatSlack);
      if (r < args->query->radius) {
        args->query->radius = r;
        return true;
      }
    }
    return false;
  }

  // the smallest axis-to-surface distance from the segment [A, B] to the triangles of `scene` that the
  // capsule must keep clear of, searched up to `limit`; kInf beyond it
  double mesh_distance(const EmbreeScene& scene, int capsule, const Vector3& A, const Vector3& B, double limit, int& object) const {
    if (scene.object_of_geometry.empty()) return kInf;
    const double length = (B - A).norm();
    const double r = shapes.capsules[static_cast<std::size_t>(capsule)].radius;
    // pieces about 4 radii long: fewer Embree traversals, each pruned by the exact bound in on_candidate
    const int pieces = std::max(1, std::min(16, static_cast<int>(std::ceil(length / std::max(4.0 * r, 0.04)))));
    Query q{this, &scene, capsule, A, B, A, 0.0, limit, -1};
    q.h = 0.5 * length / pieces;
    RTCPointQueryContext context;
    for (int i = 0; i < pieces; ++i) {
      q.p0 = A + (B - A) * (static_cast<double>(i) / pieces);
      q.p1 = A + (B - A) * (static_cast<double>(i + 1) / pieces);
      q.centre = 0.5 * (q.p0 + q.p1);
      RTCPointQuery pq;
      pq.x = static_cast<float>(q.centre.x());
      pq.y = static_cast<float>(q.centre.y());
      pq.z = static_cast<float>(q.centre.z());
      pq.time = 0.0f;
      pq.radius = static_cast<float>(q.best + q.h + scene.inflate + kFloatSlack);
      rtcInitPointQueryContext(&context);
      rtcPointQuery(scene.scene, &pq, &context, &Impl::on_candidate, &q);
    }
    object = q.best_object;
    return q.best_object >= 0 ? q.best : kInf;
  }

  struct Gather {
    const Impl* impl;
    const EmbreeScene* scene;
    int capsule;
    Vector3 p0, p1;
    double reach;  // axis distance below which a triangle is kept
    std::vector<std::pair<int, unsigned>>* near;
  };

  static bool on_gather(RTCPointQueryFunctionArguments* args) {
    Gather& g = *static_cast<Gather*>(args->userPtr);
    const int o = g.impl->object_for(args, *g.scene, g.capsule);
    if (o < 0) return false;
    const double inflate = g.impl->cell.objects[static_cast<std::size_t>(o)].inflate;
    const Triangle& t = g.impl->triangles[static_cast<std::size_t>(o)][args->primID];
    if (segment_triangle_distance(g.p0, g.p1, t) - inflate < g.reach) g.near->push_back({o, args->primID});
    return false;
  }

  // the triangles of `scene` that capsule c must keep clear of within `reach` of the segment [A, B]
  void gather(const EmbreeScene& scene, int c, const Vector3& A, const Vector3& B, double within,
              std::vector<std::pair<int, unsigned>>& near) const {
    if (scene.object_of_geometry.empty()) return;
    const double length = (B - A).norm();
    const int pieces = std::max(1, std::min(16, static_cast<int>(std::ceil(length / std::max(2.0 * within, 0.04)))));
    Gather g{this, &scene, c, A, B, within, &near};
    RTCPointQueryContext context;
    for (int i = 0; i < pieces; ++i) {
      g.p0 = A + (B - A) * (static_cast<double>(i) / pieces);
      g.p1 = A + (B - A) * (static_cast<double>(i + 1) / pieces);
      const Vector3 centre = 0.5 * (g.p0 + g.p1);
      RTCPointQuery pq;
      pq.x = static_cast<float>(centre.x());
      pq.y = static_cast<float>(centre.y());
      pq.z = static_cast<float>(centre.z());
      pq.time = 0.0f;
      pq.radius = static_cast<float>(within + 0.5 * length / pieces + scene.inflate + kFloatSlack);
      rtcInitPointQueryContext(&context);
      rtcPointQuery(scene.scene, &pq, &context, &Impl::on_gather, &g);
    }
  }

  // The narrow phase of capsule c against the cell: its body's mesh (at X_BBody in the base frame)
  // against the triangles near the capsule and the analytic objects; exact up to margin + kNarrowReach,
  // which it reads as beyond; -infinity when the mesh is inside a closed object.
  double exact_clearance(int c, const Vector3& a_B, const Vector3& b_B, const Pose& X_CB, const Pose& X_BBody, int& object) const {
    const Capsule& cap = shapes.capsules[static_cast<std::size_t>(c)];
    const MeshTree& tree = trees[static_cast<std::size_t>(cap.body)];
    const double margin = cell.collision.margin;
    const double within = cap.radius + margin + kNarrowReach;
    const Pose X_CBody = X_CB * X_BBody;
    double best = margin + kNarrowReach;
    object = -1;
    std::vector<std::pair<int, unsigned>> near;
    gather(fixed, c, X_CB * a_B, X_CB * b_B, within, near);
    const std::size_t fixed_count = near.size();
    gather(base, c, a_B, b_B, within, near);
    for (std::size_t i = 0; i < near.size(); ++i) {
      const auto [o, prim] = near[i];
      const double inflate = cell.objects[static_cast<std::size_t>(o)].inflate;
      const double d = tree.distance(i < fixed_count ? X_CBody : X_BBody, triangles[static_cast<std::size_t>(o)][prim], best + inflate) - inflate;
      if (d < best) best = d, object = o;
    }
    for (int o : analytic) {
      if (!applies[static_cast<std::size_t>(c)][static_cast<std::size_t>(o)]) continue;
      const bool follows = cell.objects[static_cast<std::size_t>(o)].spec.follows_base;
      const double d = body_surface_distance(static_cast<std::size_t>(o), tree, follows ? X_BBody : X_CBody, best);
      if (d < best) best = d, object = o;
    }
    if (best == 0.0) return kCrossing;
    if (best < margin) return best;
    // clear of every surface: inside a closed solid only if all of it is
    const Vector3 v = tree.vertices().front();
    const int in_fixed = inside_object(fixed, false, c, X_CBody * v);
    const int in = in_fixed >= 0 ? in_fixed : inside_object(base, true, c, X_BBody * v);
    if (in >= 0) {
      object = in;
      return -kInf;
    }
    return best;
  }

  // the closed objects of `scene` (that the capsule must avoid) containing the point p: ray parity
  int inside_object(const EmbreeScene& scene, bool base_frame, int capsule, const Vector3& p) const {
    bool candidate = false;
    for (std::size_t o = 0; o < cell.objects.size(); ++o) {
      const CellObject& obj = cell.objects[o];
      if (obj.spec.follows_base != base_frame || !obj.info.watertight || triangles[o].empty()) continue;
      if (applies[static_cast<std::size_t>(capsule)][o] && obj.bounds.contains(p)) candidate = true;
    }
    if (!candidate) return -1;
    std::vector<int> crossings(cell.objects.size(), 0);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    float tnear = 0.0f;
    for (int guard = 0; guard < 100000; ++guard) {
      RTCRayHit rh;
      rh.ray.org_x = static_cast<float>(p.x());
      rh.ray.org_y = static_cast<float>(p.y());
      rh.ray.org_z = static_cast<float>(p.z());
      rh.ray.dir_x = static_cast<float>(kRayDirection.x());
      rh.ray.dir_y = static_cast<float>(kRayDirection.y());
      rh.ray.dir_z = static_cast<float>(kRayDirection.z());
      rh.ray.tnear = tnear;
      rh.ray.tfar = std::numeric_limits<float>::infinity();
      rh.ray.mask = 0xFFFFFFFFu;
      rh.ray.flags = 0;
      rh.ray.time = 0.0f;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;  // reset before each ray (docs/dependencies.md)
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene.scene, &context, &rh);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) break;
      const int o = scene.object_of_geometry[rh.hit.geomID];
      if (o >= 0) ++crossings[static_cast<std::size_t>(o)];
      tnear = std::nextafter(rh.ray.tfar, std::numeric_limits<float>::infinity()) + 1e-7f;
    }
    for (std::size_t o = 0; o < cell.objects.size(); ++o) {
      const CellObject& obj = cell.objects[o];
      if (crossings[o] % 2 == 1 && obj.info.watertight && applies[static_cast<std::size_t>(capsule)][o] && obj.bounds.contains(p))
        return static_cast<int>(o);
    }
    return -1;
  }

  // clearance (surface to surface) of capsule c to the cell, given its ends in the base frame and its
  // body's pose there; -infinity when inside a closed object. Below the margin, a capsule on a body with
  // a mesh gives way to the mesh's exact clearance (exact_clearance). `object`: the nearest object (or -1).
  double capsule_clearance(int c, const Vector3& a_B, const Vector3& b_B, const Pose& X_CB, const Pose& X_BBody, int& object) const {
    const Capsule& cap = shapes.capsules[static_cast<std::size_t>(c)];
    const double limit = cell.collision.horizon + cap.radius;
    const Vector3 a_C = X_CB * a_B, b_C = X_CB * b_B;
    int o_fixed = -1, o_base = -1;
    double best = mesh_distance(fixed, c, a_C, b_C, limit, o_fixed);
    object = o_fixed;
    const double d_base = mesh_distance(base, c, a_B, b_B, std::min(best, limit), o_base);
    if (d_base < best) {
      best = d_base;
      object = o_base;
    }
    for (int o : analytic) {
      if (!applies[static_cast<std::size_t>(c)][static_cast<std::size_t>(o)]) continue;
      const CellObject& obj = cell.objects[static_cast<std::size_t>(o)];
      const Vector3& A = obj.spec.follows_base ? a_B : a_C;
      const Vector3& B = obj.spec.follows_base ? b_B : b_C;
      double d;
      if (obj.spec.shape == ShapeKind::kSphere) {
        d = point_segment_distance(obj.center, A, B) - obj.spec.radius;
      } else {
        d = std::min(obj.normal.dot(A - obj.center), obj.normal.dot(B - obj.center));  // negative: below the plane
      }
      if (d < best) {
        best = d;
        object = o;
      }
    }
    if (best - cap.radius < cell.collision.margin) {
      if (cap.tool || trees[static_cast<std::size_t>(cap.body)].empty()) return best - cap.radius;
      return exact_clearance(c, a_B, b_B, X_CB, X_BBody, object);
    }
    // not touching any surface: inside a closed solid only if its end is
    const int in_fixed = inside_object(fixed, false, c, a_C);
    const int in = in_fixed >= 0 ? in_fixed : inside_object(base, true, c, a_B);
    if (in >= 0) {
      object = in;
      return -kInf;
    }
    return best >= limit ? kInf : best - cap.radius;
  }

  std::string capsule_name(int c) const {
    const Capsule& cap = shapes.capsules[static_cast<std::size_t>(c)];
    return cap.tool ? std::string("tool") : cap.link;
  }

  std::string describe(int c, int object, double clearance) const {
    const std::string name = object >= 0 ? cell.objects[static_cast<std::size_t>(object)].spec.name : "?";
    if (clearance == -kInf) return fmt::format("{} inside '{}'", capsule_name(c), name);
    return fmt::format("{} with '{}' (clearance {:.4g} m < margin {:.4g} m)", capsule_name(c), name, clearance, cell.collision.margin);
  }

  // capsule i's ends in the base frame, from its body's pose
  void place_one(const KinematicsData& fk, std::size_t i, ClearanceData& data) const {
    const Pose& X = fk.X_RB[static_cast<std::size_t>(shapes.capsules[i].body)];
    data.a[i] = X.linear() * shapes.capsules[i].a + X.translation();
    data.b[i] = X.linear() * shapes.capsules[i].b + X.translation();
  }

  void place(const KinematicsData& fk, ClearanceData& data) const {
    data.a.resize(shapes.capsules.size());
    data.b.resize(shapes.capsules.size());
    for (std::size_t i = 0; i < shapes.capsules.size(); ++i) place_one(fk, i, data);
  }

  // the clearance of checked pair p: its capsules', and below the self margin its bodies' meshes'
  // (a tool capsule against the other body's mesh), exact up to self_margin + kNarrowReach; along a
  // trajectory (q given) a lower bound where the memo or the joint cells show the meshes clear
  double pair_clearance(std::size_t p, ClearanceData& data, const KinematicsData& fk, ClearanceTrack* track, const JointVector* q) const {
    const auto [i, k] = shapes.checked[p];
    const Capsule& ci = shapes.capsules[static_cast<std::size_t>(i)];
    const Capsule& ck = shapes.capsules[static_cast<std::size_t>(k)];
    const Vector3 &ai = data.a[static_cast<std::size_t>(i)], &bi = data.b[static_cast<std::size_t>(i)];
    const Vector3 &ak = data.a[static_cast<std::size_t>(k)], &bk = data.b[static_cast<std::size_t>(k)];
    const double d = segment_segment_distance(ai, bi, ak, bk) - ci.radius - ck.radius;
    const double limit = cell.collision.self_margin + kNarrowPairReach;
    if (d >= cell.collision.self_margin) return d;
    const MeshTree* ti = ci.tool ? nullptr : &trees[static_cast<std::size_t>(ci.body)];
    const MeshTree* tk = ck.tool ? nullptr : &trees[static_cast<std::size_t>(ck.body)];
    if (ti && ti->empty()) ti = nullptr;
    if (tk && tk->empty()) tk = nullptr;
    const Pose& Xi = fk.X_RB[static_cast<std::size_t>(ci.body)];
    const Pose& Xk = fk.X_RB[static_cast<std::size_t>(ck.body)];
    double exact;
    if (ti && tk) {
      if (cells && q) {
        const double bound = cells->bound(ci.body, ck.body, *q, data.cells);
        if (bound >= cell.collision.self_margin) return bound;
      }
      if (!track) {
        exact = ti->distance(Xi, *tk, Xk, limit);
      } else {
        // along a trajectory: the last narrow phase of these bodies, less how far body k has moved
        // against body i since (each of its points by at most |dt| + angle * its farthest vertex)
        const std::size_t bodies = model.bodies.size();
        ClearanceTrack::BodyPairMemo& memo = track->body_pairs[static_cast<std::size_t>(ci.body) * bodies + static_cast<std::size_t>(ck.body)];
        const Pose X_GH = Xi.inverse() * Xk;
        if (memo.known) {
          const Pose change = memo.X_GH.inverse() * X_GH;
          const double angle = Eigen::AngleAxisd(change.linear()).angle();
          const double moved = (X_GH.translation() - memo.X_GH.translation()).norm() +
                               2.0 * std::sin(std::min(0.5 * angle, 0.5 * M_PI)) * tk->farthest();
          if (memo.clearance - moved >= cell.collision.self_margin) return memo.clearance - moved;
        }
        exact = ti->distance(Xi, *tk, Xk, limit);
        memo = {true, exact, X_GH};
      }
    } else if (ti) {
      exact = ti->distance(Xi, ak, bk, limit + ck.radius) - ck.radius;
    } else if (tk) {
      exact = tk->distance(Xk, ai, bi, limit + ci.radius) - ci.radius;
    } else {
      return d;
    }
    return exact == 0.0 ? kCrossing : exact;
  }

  std::string describe_pair(std::size_t p, double clearance) const {
    const auto [i, k] = shapes.checked[p];
    return fmt::format("{} with {} (self-collision, clearance {:.4g} m < {:.4g} m)", capsule_name(i), capsule_name(k), clearance,
                       cell.collision.self_margin);
  }
};

CollisionWorld::CollisionWorld(const RobotModel& model, const Cell& cell, RobotShapes shapes)
    : impl_(std::make_unique<Impl>(model, cell, std::move(shapes))) {}
CollisionWorld::~CollisionWorld() = default;

std::vector<std::string> CollisionWorld::touch_links(std::size_t object) const {
  std::vector<std::string> links;
  for (std::size_t c = 0; c < impl_->shapes.capsules.size(); ++c)
    if (impl_->touching[object][c] && std::find(links.begin(), links.end(), impl_->shapes.capsules[c].link) == links.end())
      links.push_back(impl_->shapes.capsules[c].link);
  return links;
}

const RobotShapes& CollisionWorld::shapes() const { return impl_->shapes; }
const Cell& CollisionWorld::cell() const { return impl_->cell; }
std::unique_ptr<ClearanceData> CollisionWorld::make_data() const { return std::make_unique<ClearanceData>(impl_->model); }

PoseClearance CollisionWorld::check_pose(const KinematicsData& fk, const Pose& X_CB, ClearanceData& data) const {
  const Impl& w = *impl_;
  w.place(fk, data);
  PoseClearance out;
  out.group_clearance.assign(w.shapes.group_names.size(), kInf);
  out.min_clearance = kInf;
  out.min_self_clearance = kInf;
  for (std::size_t c = 0; c < w.shapes.capsules.size(); ++c) {
    int object = -1;
    const double d = w.capsule_clearance(static_cast<int>(c), data.a[c], data.b[c], X_CB,
                                         fk.X_RB[static_cast<std::size_t>(w.shapes.capsules[c].body)], object);
    double& g = out.group_clearance[static_cast<std::size_t>(w.shapes.group_of[c])];
    g = std::min(g, d);
    out.min_clearance = std::min(out.min_clearance, d);
    if (d < w.cell.collision.margin && !out.collision) {
      out.collision = true;
      out.what = w.describe(static_cast<int>(c), object, d);
    }
  }
  for (std::size_t p = 0; p < w.shapes.checked.size(); ++p) {
    // a bound from the capsules' enclosing spheres first: exact only where it could matter
    const auto [i, k] = w.shapes.checked[p];
    const std::size_t a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(k);
    const double bound = (0.5 * (data.a[a] + data.b[a] - data.a[b] - data.b[b])).norm() - 0.5 * (data.b[a] - data.a[a]).norm() -
                         0.5 * (data.b[b] - data.a[b]).norm() - w.shapes.capsules[a].radius - w.shapes.capsules[b].radius;
    if (bound >= out.min_self_clearance && bound >= w.cell.collision.self_margin) continue;
    const double d = w.pair_clearance(p, data, fk, nullptr, nullptr);
    out.min_self_clearance = std::min(out.min_self_clearance, d);
    if (d < w.cell.collision.self_margin && !out.collision) {
      out.collision = true;
      out.what = w.describe_pair(p, d);
    }
  }
  return out;
}

void CollisionWorld::reset(ClearanceTrack& t) const {
  const Impl& w = *impl_;
  // the padding is clear by +infinity and never moves: never due
  const std::size_t padded = w.due_items.padded;
  t.known.assign(padded, kInf);
  t.moved_at_check.assign(padded, 0.0);
  t.moved.assign(padded, 0.0);
  t.swept.assign(static_cast<std::size_t>(w.model.dof()), 0.0);
  t.placed.assign(w.shapes.capsules.size(), 0);
  t.samples = 0;
  t.body_pairs.assign(w.model.bodies.size() * w.model.bodies.size(), ClearanceTrack::BodyPairMemo{});
  t.result = TrajectoryClearance{};
  t.result.min_clearance = kInf;
}

bool CollisionWorld::step(ClearanceTrack& t, const JointVector& q, const KinematicsData& fk, const Pose& X_CB, ClearanceData& data) const {
  const Impl& w = *impl_;
  const std::size_t nc = w.shapes.capsules.size();
  const bool skip = w.cell.collision.skip_by_displacement;
  const double margin = w.cell.collision.margin, self_margin = w.cell.collision.self_margin;
  const int n = w.model.dof();
  const std::size_t k = t.samples++;
  double* swept = t.swept.data();
  if (k > 0)
    for (int j = 0; j < n; ++j) swept[j] += std::abs(q[j] - t.q_prev[j]);
  t.q_prev = q;
  // capsules are placed when a test first needs them in this sample (most samples test none or a few)
  if (data.a.size() != nc) {
    data.a.resize(nc);
    data.b.resize(nc);
  }
  std::size_t* placed = t.placed.data();
  auto place = [&](std::size_t c) {
    if (placed[c] == k + 1) return;
    w.place_one(fk, c, data);
    placed[c] = k + 1;
  };
  TrajectoryClearance& out = t.result;
  double* known = t.known.data();
  double* moved_at_check = t.moved_at_check.data();
  double* moved = t.moved.data();
  const bool skipping = skip && k > 0;
  out.capsule_checks_possible += static_cast<long>(nc);
  // Each item (capsule, then pair) whose bound leaves less than its margin of the clearance known at
  // its last check is tested (all of them at the first sample or without skipping): a capsule against
  // the cell, a pair against each other, in that order, up to the first collision.
  const std::size_t padded = w.due_items.padded;
  for (std::size_t base = 0; base < padded; base += 64) {
    std::uint64_t due = simd::use_avx2() ? due::due_bits_avx2(w.due_items, base, swept, known, moved_at_check, moved)
                                   : due::due_bits<2>(w.due_items, base, swept, known, moved_at_check, moved);
    if (!skipping) due = padded - base >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << (padded - base)) - 1;
    while (due) {
      const std::size_t i = base + static_cast<std::size_t>(__builtin_ctzll(due));
      due &= due - 1;
      if (i >= w.items) break;
      double d;
      if (i < nc) {
        ++out.capsule_checks;
        place(i);
        int object = -1;
        d = w.capsule_clearance(static_cast<int>(i), data.a[i], data.b[i], X_CB, fk.X_RB[static_cast<std::size_t>(w.shapes.capsules[i].body)],
                                object);
        out.min_clearance = std::min(out.min_clearance, d);
        if (d < margin) {
          out.first_collision = static_cast<int>(k);
          out.what = w.describe(static_cast<int>(i), object, d);
          return false;
        }
        d = std::min(d, w.cell.collision.horizon);
      } else {
        const std::size_t p = i - nc;
        place(static_cast<std::size_t>(w.shapes.checked[p].first));
        place(static_cast<std::size_t>(w.shapes.checked[p].second));
        d = w.pair_clearance(p, data, fk, &t, &q);
        if (d < self_margin) {
          out.first_collision = static_cast<int>(k);
          out.what = w.describe_pair(p, d);
          return false;
        }
      }
      known[i] = d;
      moved_at_check[i] = moved[i];
    }
  }
  return true;
}

TrajectoryClearance CollisionWorld::check_trajectory(const std::vector<JointVector>& q, const Pose& X_CB, ClearanceData& data) const {
  ClearanceTrack track;
  reset(track);
  for (const JointVector& qk : q) {
    calc_forward_kinematics(impl_->model, qk, data.fk);
    if (!step(track, qk, data.fk, X_CB, data)) break;
  }
  return track.result;
}

VectorX zero_pose(const RobotModel& model) {
  VectorX q = VectorX::Zero(model.dof());
  for (int j = 0; j < model.dof(); ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    q[j] = std::clamp(0.0, std::isfinite(joint.q_min) ? joint.q_min : 0.0, std::isfinite(joint.q_max) ? joint.q_max : 0.0);
  }
  return q;
}

std::vector<std::string> zero_pose_collisions(const RobotModel& model, const CollisionWorld& world) {
  // the robot alone: the cell depends on where it stands (a link that stands in its mount by design is
  // found when the world is made: CollisionWorld::touch_links)
  Cell nothing;
  nothing.collision = world.cell().collision;
  const CollisionWorld alone(model, nothing, world.shapes());
  const std::unique_ptr<ClearanceData> data = alone.make_data();
  KinematicsData fk(model);
  calc_forward_kinematics(model, zero_pose(model), fk);
  const PoseClearance pc = alone.check_pose(fk, Pose::Identity(), *data);
  std::vector<std::string> out;
  if (pc.collision) out.push_back(pc.what);
  return out;
}

}  // namespace wearplace
