#include "cell/mesh_tree.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace wearplace {

namespace {

constexpr int kLeafTriangles = 4;

Vector3 centroid(const Triangle& t) { return (t.a + t.b + t.c) / 3.0; }

Triangle moved(const Pose& X, const Triangle& t) { return {X * t.a, X * t.b, X * t.c}; }

}  // namespace

double triangle_triangle_distance(const Triangle& p, const Triangle& q) {
  return std::min({segment_triangle_distance(p.a, p.b, q), segment_triangle_distance(p.b, p.c, q), segment_triangle_distance(p.c, p.a, q),
                   segment_triangle_distance(q.a, q.b, p), segment_triangle_distance(q.b, q.c, p), segment_triangle_distance(q.c, q.a, p)});
}

MeshTree::MeshTree(const TriangleMesh& mesh) : vertices_(mesh.vertices) {
  for (const auto& t : mesh.triangles)
    triangles_.push_back({mesh.vertices[static_cast<std::size_t>(t[0])], mesh.vertices[static_cast<std::size_t>(t[1])],
                          mesh.vertices[static_cast<std::size_t>(t[2])]});
  if (!triangles_.empty()) build(0, static_cast<int>(triangles_.size()));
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
  // the other tree in this tree's frame
  const Pose X_12 = X_W1.inverse() * X_W2;
  double best = limit;
  std::vector<std::pair<int, int>> stack{{0, 0}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const Node& na = nodes_[static_cast<std::size_t>(a)];
    const Node& nb = other.nodes_[static_cast<std::size_t>(b)];
    if ((na.centre - X_12 * nb.centre).norm() - na.radius - nb.radius >= best) continue;
    if (na.count > 0 && nb.count > 0) {
      for (int j = nb.first; j < nb.first + nb.count; ++j) {
        const Triangle t = moved(X_12, other.triangles_[static_cast<std::size_t>(j)]);
        for (int i = na.first; i < na.first + na.count; ++i) best = std::min(best, triangle_triangle_distance(triangles_[static_cast<std::size_t>(i)], t));
      }
      if (best == 0.0) return 0.0;
      continue;
    }
    // open the larger sphere (a leaf is never opened)
    if (nb.count > 0 || (na.count == 0 && na.radius >= nb.radius)) {
      stack.push_back({na.left, b});
      stack.push_back({na.right, b});
    } else {
      stack.push_back({a, nb.left});
      stack.push_back({a, nb.right});
    }
  }
  return best;
}

double MeshTree::distance(const Pose& X_W, const Triangle& t_W, double limit) const {
  if (empty()) return limit;
  const Triangle t = moved(X_W.inverse(), t_W);
  const Vector3 c = centroid(t);
  const double r = std::max({(t.a - c).norm(), (t.b - c).norm(), (t.c - c).norm()});
  double best = limit;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& n = nodes_[static_cast<std::size_t>(stack.back())];
    stack.pop_back();
    if ((n.centre - c).norm() - n.radius - r >= best) continue;
    if (n.count > 0) {
      for (int i = n.first; i < n.first + n.count; ++i) best = std::min(best, triangle_triangle_distance(triangles_[static_cast<std::size_t>(i)], t));
      if (best == 0.0) return 0.0;
      continue;
    }
    stack.push_back(n.left);
    stack.push_back(n.right);
  }
  return best;
}

double MeshTree::distance(const Pose& X_W, const Vector3& a_W, const Vector3& b_W, double limit) const {
  if (empty()) return limit;
  const Pose X_MW = X_W.inverse();
  const Vector3 a = X_MW * a_W, b = X_MW * b_W;
  double best = limit;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& n = nodes_[static_cast<std::size_t>(stack.back())];
    stack.pop_back();
    if (point_segment_distance(n.centre, a, b) - n.radius >= best) continue;
    if (n.count > 0) {
      for (int i = n.first; i < n.first + n.count; ++i) best = std::min(best, segment_triangle_distance(a, b, triangles_[static_cast<std::size_t>(i)]));
      if (best == 0.0) return 0.0;
      continue;
    }
    stack.push_back(n.left);
    stack.push_back(n.right);
  }
  return best;
}

double MeshTree::distance(const Pose& X_W, const Vector3& p_W, double limit) const {
  if (empty()) return limit;
  const Vector3 p = X_W.inverse() * p_W;
  double best = limit;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& n = nodes_[static_cast<std::size_t>(stack.back())];
    stack.pop_back();
    if ((n.centre - p).norm() - n.radius >= best) continue;
    if (n.count > 0) {
      for (int i = n.first; i < n.first + n.count; ++i)
        best = std::min(best, (closest_point_on_triangle(p, triangles_[static_cast<std::size_t>(i)]) - p).norm());
      continue;
    }
    stack.push_back(n.left);
    stack.push_back(n.right);
  }
  return best;
}

}  // namespace wearplace
