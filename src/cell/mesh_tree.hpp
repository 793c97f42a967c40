#pragma once
// Exact distances from a link's own mesh (in double, in the body frame), for the narrow phase behind the
// capsules. Two meshes are compared by FCL (its OBB-RSS trees: a first contact ends a collision test at
// once, and the distance of meshes that are apart is exact); a mesh against one triangle, segment or
// point by a tree of bounding spheres of our own, which bound the triangles in any pose. FCL stays in
// mesh_tree.cpp.

#include <memory>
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
  double farthest() const { return farthest_; }  // the largest distance of a vertex from the frame's origin (m)

  // The distance between this mesh at X_W1 and `other` at X_W2 (0 when they cross); at least `limit`
  // when it is at least that (the search stops there).
  double distance(const Pose& X_W1, const MeshTree& other, const Pose& X_W2, double limit) const;
  // The distance from this mesh at X_W to a triangle given in W; `limit` when at least that.
  double distance(const Pose& X_W, const Triangle& t_W, double limit) const;
  // The distance from this mesh at X_W to the segment [a_W, b_W]; `limit` when at least that.
  double distance(const Pose& X_W, const Vector3& a_W, const Vector3& b_W, double limit) const;
  // The lowest height of this mesh at X_W above the plane through p_W with unit normal n_W (negative
  // below it); `limit` when at least that.
  double height(const Pose& X_W, const Vector3& n_W, const Vector3& p_W, double limit) const;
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
  template <class Bound, class Exact>
  double smallest(double limit, bool distance, const Bound& bound, const Exact& exact) const;

  std::vector<Vector3> vertices_;
  std::vector<Triangle> triangles_;  // reordered as the tree's leaves take them
  struct Ball {
    Vector3 centre;
    double radius;
  };
  std::vector<Ball> balls_;          // per triangle: a sphere around it (a cheap bound before the exact test)
  std::vector<Node> nodes_;
  double farthest_ = 0.0;
  struct Fcl;
  std::shared_ptr<const Fcl> fcl_;   // the same triangles as FCL's model (shared by copies: immutable)
};

// The distance between two triangles (0 when they cross): the nearest points lie on an edge of one.
double triangle_triangle_distance(const Triangle& p, const Triangle& q);

}  // namespace wearplace
