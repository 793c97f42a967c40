#pragma once
// Exact distances from a link's own mesh: a tree of bounding spheres over its triangles (in double, in the
// body frame), for the narrow phase behind the capsules. Spheres, unlike axis-aligned boxes, bound the
// triangles in any pose, so two trees are compared in their own frames without refitting.

#include <vector>

#include "cell/distance.hpp"
#include "cell/mesh.hpp"

namespace wearplace {

class MeshTree {
 public:
  MeshTree() = default;
  explicit MeshTree(const TriangleMesh& mesh);

  bool empty() const { return triangles_.empty(); }
  const std::vector<Vector3>& vertices() const { return vertices_; }

  // The distance between this mesh at X_W1 and `other` at X_W2 (0 when they cross); `limit` when it is
  // at least that (the search stops there).
  double distance(const Pose& X_W1, const MeshTree& other, const Pose& X_W2, double limit) const;
  // The distance from this mesh at X_W to a triangle given in W; `limit` when at least that.
  double distance(const Pose& X_W, const Triangle& t_W, double limit) const;
  // The distance from this mesh at X_W to the segment [a_W, b_W]; `limit` when at least that.
  double distance(const Pose& X_W, const Vector3& a_W, const Vector3& b_W, double limit) const;
  // The distance from this mesh at X_W to a point given in W; `limit` when at least that.
  double distance(const Pose& X_W, const Vector3& p_W, double limit) const;

 private:
  struct Node {
    Vector3 centre;
    double radius;
    int first, count;  // a leaf's triangles (count > 0); 0 for an inner node
    int left, right;   // an inner node's children
  };
  int build(int first, int count);

  std::vector<Vector3> vertices_;
  std::vector<Triangle> triangles_;  // reordered as the tree's leaves take them
  std::vector<Node> nodes_;
};

// The distance between two triangles (0 when they cross): the nearest points lie on an edge of one.
double triangle_triangle_distance(const Triangle& p, const Triangle& q);

}  // namespace wearplace
