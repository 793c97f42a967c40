#pragma once
// Capsules fitted to a mesh's own points: a few capsules whose union encloses every triangle.
//
// The mesh is cut into pieces by planes (each cut clips the triangles it crosses, so every piece keeps
// the exact part of the surface on its side); each piece gets the smallest capsule found about one of its
// principal axes that holds all of the piece's points. A capsule is convex, so it holds the convex hull
// of those points and with it the piece's surface: the union encloses the mesh, and a clearance measured
// on the capsules is never more than the mesh's. How much less is the fit's excess
// (`capsule_fit_excess`; docs/cell-format.md).

#include <vector>

#include "cell/mesh.hpp"

namespace wearplace {

struct FittedCapsule {
  Vector3 a = Vector3::Zero(), b = Vector3::Zero();  // segment ends in the mesh frame (m)
  double radius = 0.0;                                // m
  double volume() const;
};

struct CapsuleFitOptions {
  int max_capsules = 4;      // per mesh
  double min_gain = 0.15;    // a cut is kept when it shrinks the piece's capsule volume by this fraction
};

// The capsules of `mesh` (not empty; its frame). Deterministic: the same mesh gives the same bits.
std::vector<FittedCapsule> fit_mesh_capsules(const TriangleMesh& mesh, const CapsuleFitOptions& options = {});

// The largest distance from a point of the capsules' union surface to the mesh's surface, sampled at
// about `samples_per_capsule` points on each capsule (points inside another capsule are not on the
// union's surface and are skipped): by how much a clearance on the capsules may read short of the
// mesh's. Brute force over the triangles: for tests, `wearplace cell` and benchmarks, not the search.
double capsule_fit_excess(const TriangleMesh& mesh, const std::vector<FittedCapsule>& capsules, int samples_per_capsule = 400);

}  // namespace wearplace
