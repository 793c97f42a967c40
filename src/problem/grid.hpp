#pragma once
// Candidate base locations: grid points at integer multiples of the spacing from the anchor (so a grid
// never shifts when a path changes), inside the region and outside every keep-out box, times the
// mountings and base yaws of the study (docs/conventions.md, Frames and poses).

#include <array>
#include <vector>

#include "study/study.hpp"

namespace wearplace {

struct GridPoint {
  Vector3 p = Vector3::Zero();      // cell frame (m)
  std::array<long, 3> index{};      // p = anchor + spacing * index
};

struct Grid {
  std::vector<GridPoint> points;    // ordered by index z, then y, then x
  double spacing = 0.0;
  Vector3 anchor = Vector3::Zero();
  BoxRegion region;                 // the region searched (given or default)
  bool region_is_default = false;
  long excluded_keep_out = 0;       // points dropped by keep-out boxes or the polygon

  // the point at index, or -1
  long find(const std::array<long, 3>& index) const;
};

// A grid of more points than this is refused before it is made, whatever --force says.
inline constexpr double kMaxGridPoints = 1e8;

// The grid of a study: `reach` grows the paths' bounds (every TCP sample, cell frame) into the default
// region. InputError beyond kMaxGridPoints.
Grid make_grid(const SearchSpec& search, const Eigen::AlignedBox3d& path_bounds, double reach);

// Whether an off-grid point is one the grid could hold: inside the grid's region (at the search's height
// when it has one) and polygon, outside every keep-out box.
bool admits(const SearchSpec& search, const Grid& grid, const Vector3& p);

// X_CB = T(p) R_mount Rz(yaw)
Pose base_pose(const Vector3& p, const Mounting& mounting, double yaw);

}  // namespace wearplace
