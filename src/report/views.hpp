#pragma once
// The report's 3-D views (OSMesa renders, PNG as base64): the task's valid locations from three sides,
// the rejected locations by reason, and optionally each trajectory's own. Rendered once per report.

#include <optional>
#include <string>
#include <vector>

#include <kainjow/mustache.hpp>

#include "report/folder.hpp"
#include "report/report.hpp"

namespace wearplace::report {

using Data = kainjow::mustache::data;
inline Data make_list() { return Data(Data::type::list); }

// the task's ff colours: from the lowest ff to the 95th percentile (top_open: some lie above it)
struct ColourScale {
  double lo = 0, hi = 1;
  bool top_open = false;
  double t(double ff) const { return hi > lo ? (ff - lo) / (hi - lo) : 0.0; }
};
ColourScale colour_scale(std::vector<double> ff);

// what the task's views show: its valid locations, their colours, B and W
struct TaskGrid {
  std::vector<Location> locations;
  ColourScale scale;
  std::optional<Vector3> best, worst;
  std::optional<Vector3> refined;  // the task's best refined past the grid
};

// each view as the template takes it: png, width, height, alt, caption (and reason_legend)
struct RenderedViews {
  std::vector<Data> task;            // isometric, top and front (when some location is valid), rejections
  std::vector<Data> per_trajectory;  // one per trajectory with a valid location (when asked)
};
RenderedViews render_views(const Folder& f, const TaskGrid& grid, const ReportOptions& o);

}  // namespace wearplace::report
