#include "cell/mesh_tree.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

namespace wearplace {

namespace {

constexpr int kLeafTriangles = 4;

Vector3 centroid(const Triangle& t) { return (t.a + t.b + t.c) / 3.0; }

Triangle moved(const Pose& X, const Triangle& t) { return {X * t.a, X * t.b, X * t.c}; }

double ball_radius(const Triangle& t, const Vector3& c) { return std::max({(t.a - c).norm(), (t.b - c).norm(), (t.c - c).norm()}); }

}  // namespace

double triangle_triangle_distance(const Triangle& p, const Triangle& q) {
  return std::min({segment_triangle_distance(p.a, p.b, q), segment_triangle_distance(p.b, p.c, q), segment_triangle_distance(p.c, p.a, q),
                   segment_triangle_distance(q.a, q.b, p), segment_triangle_distance(q.b, q.c, p), segment_triangle_distance(q.c, q.a, p)});
}

struct MeshTree::Fcl {
  fcl::BVHModel<fcl::OBBRSSd> model;
};

MeshTree::MeshTree(const TriangleMesh& mesh) : vertices_(mesh.vertices) {
  for (const Vector3& v : vertices_) farthest_ = std::max(farthest_, v.norm());
  if (!mesh.triangles.empty()) {
    auto f = std::make_shared<Fcl>();
    std::vector<fcl::Triangle> tris;
    for (const auto& t : mesh.triangles)
      tris.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]));
    f->model.beginModel(static_cast<int>(tris.size()), static_cast<int>(mesh.vertices.size()));
    f->model.addSubModel(mesh.vertices, tris);
    f->model.endModel();
    fcl_ = std::move(f);
  }
  for (const auto& t : mesh.triangles)
    triangles_.push_back({mesh.vertices[static_cast<std::size_t>(t[0])], mesh.vertices[static_cast<std::size_t>(t[1])],
                          mesh.vertices[static_cast<std::size_t>(t[2])]});
  if (triangles_.empty()) return;
  build(0, static_cast<int>(triangles_.size()));
  for (const Triangle& t : triangles_) {
    const Vector3 c = centroid(t);
    balls_.push_back({c, ball_radius(t, c)});
  }
}

// a node over triangles [first, first + count): split at the median centroid along the box's longest axis
int MeshTree::build(int first, int count) {
  Eigen::AlignedBox3d box, centres;
  for (int i = first; i < first + count; ++i) {
    const Triangle& t = triangles_[static_cast<std::size_t>(i)];
    box.extend(t.a), box.extend(t.b), box.extend(t.c);
    centres.extend(centroid(t));
  }
  Node node{box.center(), 0.0, first, count, -1, -1};
  for (int i = first; i < first + count; ++i) {
    const Triangle& t = triangles_[static_cast<std::size_t>(i)];
    node.radius = std::max({node.radius, (t.a - node.centre).norm(), (t.b - node.centre).norm(), (t.c - node.centre).norm()});
  }
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(node);
  if (count <= kLeafTriangles) return index;
  int axis = 0;
  centres.sizes().maxCoeff(&axis);
  const auto begin = triangles_.begin() + first, mid = begin + count / 2, end = begin + count;
  std::nth_element(begin, mid, end, [axis](const Triangle& x, const Triangle& y) {
    const double cx = centroid(x)[axis], cy = centroid(y)[axis];
    return cx < cy;
  });
  const int left = build(first, count / 2);
  const int right = build(first + count / 2, count - count / 2);
  nodes_[static_cast<std::size_t>(index)].count = 0;
  nodes_[static_cast<std::size_t>(index)].left = left;
  nodes_[static_cast<std::size_t>(index)].right = right;
  return index;
}

double MeshTree::distance(const Pose& X_W1, const MeshTree& other, const Pose& X_W2, double limit) const {
  if (empty() || other.empty()) return limit;
  const fcl::Transform3d X1(X_W1.matrix()), X2(X_W2.matrix());
  // (FCL's triangle distance is 0 for triangles that cross)
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  result.min_distance = limit;  // FCL prunes by the best so far: nothing beyond the limit is searched
  fcl::distance(&fcl_->model, X1, &other.fcl_->model, X2, request, result);
  return std::min(limit, std::max(0.0, result.min_distance));
}

// The smallest `exact(triangle)` over the tree, below `limit`: a node (and a triangle's ball) is opened
// only where `bound(centre, radius)`, a lower bound of `exact` within that sphere, is below the best so
// far. A distance stops at 0 (touching: nothing is nearer); a height goes on below it.
template <class Bound, class Exact>
double MeshTree::smallest(double limit, bool distance, const Bound& bound, const Exact& exact) const {
  if (empty()) return limit;
  double best = limit;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& n = nodes_[static_cast<std::size_t>(stack.back())];
    stack.pop_back();
    if (bound(n.centre, n.radius) >= best) continue;
    if (n.count == 0) {
      stack.push_back(n.left);
      stack.push_back(n.right);
      continue;
    }
    for (int i = n.first; i < n.first + n.count; ++i) {
      const Ball& ball = balls_[static_cast<std::size_t>(i)];
      if (bound(ball.centre, ball.radius) < best) best = std::min(best, exact(triangles_[static_cast<std::size_t>(i)]));
    }
    if (distance && best <= 0.0) return 0.0;
  }
  return best;
}

double MeshTree::distance(const Pose& X_W, const Triangle& t_W, double limit) const {
  const Triangle t = moved(X_W.inverse(), t_W);
  const Vector3 c = centroid(t);
  const double r = ball_radius(t, c);
  return smallest(
      limit, true, [&](const Vector3& centre, double radius) { return (centre - c).norm() - radius - r; },
      [&](const Triangle& mine) { return triangle_triangle_distance(mine, t); });
}

double MeshTree::distance(const Pose& X_W, const Vector3& a_W, const Vector3& b_W, double limit) const {
  const Pose X_MW = X_W.inverse();
  const Vector3 a = X_MW * a_W, b = X_MW * b_W;
  return smallest(
      limit, true, [&](const Vector3& centre, double radius) { return point_segment_distance(centre, a, b) - radius; },
      [&](const Triangle& mine) { return segment_triangle_distance(a, b, mine); });
}

double MeshTree::height(const Pose& X_W, const Vector3& n_W, const Vector3& p_W, double limit) const {
  // the plane in the mesh frame
  const Vector3 n = X_W.linear().transpose() * n_W;
  const double offset = n_W.dot(p_W - X_W.translation());
  return smallest(
      limit, false, [&](const Vector3& centre, double radius) { return n.dot(centre) - offset - radius; },
      [&](const Triangle& t) { return std::min({n.dot(t.a), n.dot(t.b), n.dot(t.c)}) - offset; });
}

double MeshTree::distance(const Pose& X_W, const Vector3& p_W, double limit) const {
  const Vector3 p = X_W.inverse() * p_W;
  return smallest(
      limit, true, [&](const Vector3& centre, double radius) { return (centre - p).norm() - radius; },
      [&](const Triangle& t) { return (closest_point_on_triangle(p, t) - p).norm(); });
}

}  // namespace wearplace
