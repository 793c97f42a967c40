#include "problem/grid.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"

namespace wearplace {

namespace {

// even-odd rule
bool inside_polygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) in = !in;
  }
  return in;
}

// outside the search's polygon, or inside one of its keep-out boxes: no grid point, on or off the grid
bool shaped_out(const SearchSpec& search, const Vector3& p) {
  if (!search.polygon.empty() && !inside_polygon(search.polygon, p.head<2>())) return true;
  for (const BoxRegion& k : search.keep_out)
    if (k.contains(p)) return true;
  return false;
}

}  // namespace

long Grid::find(const std::array<long, 3>& index) const {
  const auto it = std::lower_bound(points.begin(), points.end(), index, [](const GridPoint& g, const std::array<long, 3>& i) {
    return std::make_tuple(g.index[2], g.index[1], g.index[0]) < std::make_tuple(i[2], i[1], i[0]);
  });
  if (it == points.end() || it->index != index) return -1;
  return static_cast<long>(it - points.begin());
}

bool admits(const SearchSpec& search, const Grid& grid, const Vector3& p) {
  if (search.height && p.z() != *search.height) return false;
  return grid.region.contains(p) && !shaped_out(search, p);
}

Grid make_grid(const SearchSpec& search, const Eigen::AlignedBox3d& path_bounds, double reach) {
  Grid g;
  g.spacing = search.spacing;
  g.anchor = search.anchor;
  if (search.region) {
    g.region = *search.region;
  } else {
    g.region_is_default = true;
    g.region.min = path_bounds.min().array() - reach;
    g.region.max = path_bounds.max().array() + reach;
  }
  if (search.height) g.region.min.z() = g.region.max.z() = *search.height;
  // integer index ranges (a tolerance keeps a boundary point that rounding would drop), counted in
  // floating point first: the work is bounded before the grid is made (a region of 1e7 m would not
  // fit in memory, one of 1e300 m not in a long)
  std::array<double, 3> lo_d{}, hi_d{};
  double count = 1.0;
  for (std::size_t k = 0; k < 3; ++k) {
    lo_d[k] = std::ceil((g.region.min[static_cast<int>(k)] - g.anchor[static_cast<int>(k)]) / g.spacing - 1e-9);
    hi_d[k] = std::floor((g.region.max[static_cast<int>(k)] - g.anchor[static_cast<int>(k)]) / g.spacing + 1e-9);
    if (!(k == 2 && search.height)) count *= std::max(0.0, hi_d[k] - lo_d[k] + 1.0);
  }
  if (!(count <= kMaxGridPoints))
    throw InputError(Problem{search.where,
                             fmt::format("the region holds {:.3g} grid points at a spacing of {} m, more than wearplace makes ({:.3g})", count,
                                         g.spacing, kMaxGridPoints),
                             "shrink search.region or raise search.spacing"});
  std::array<long, 3> lo{}, hi{};
  for (std::size_t k = 0; k < 3; ++k) {
    lo[k] = static_cast<long>(lo_d[k]);
    hi[k] = static_cast<long>(hi_d[k]);
  }
  if (search.height) {
    // a 2-D search at exactly the given height, which need not be on the grid
    lo[2] = hi[2] = 0;
  }
  for (long iz = lo[2]; iz <= hi[2]; ++iz)
    for (long iy = lo[1]; iy <= hi[1]; ++iy)
      for (long ix = lo[0]; ix <= hi[0]; ++ix) {
        GridPoint gp;
        gp.index = {ix, iy, iz};
        gp.p = g.anchor + g.spacing * Vector3(static_cast<double>(ix), static_cast<double>(iy), static_cast<double>(iz));
        if (search.height) gp.p.z() = *search.height;
        if (shaped_out(search, gp.p)) {
          ++g.excluded_keep_out;
          continue;
        }
        g.points.push_back(gp);
      }
  return g;
}

Pose base_pose(const Vector3& p, const Mounting& mounting, double yaw) {
  Pose X = Pose::Identity();
  X.translation() = p;
  X.linear() = mounting.R * Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
  return X;
}

}  // namespace wearplace
