#pragma once
// The design-review report: one self-contained index.html (inline CSS and SVG, PNG renders as data
// URIs, no script, no network) built from an output folder alone: results.json, candidates.csv,
// task.csv, timeseries/, scene.json (+ scene/*.stl) and run.json. Same folder, same bytes, except the
// date line.

#include <cstddef>
#include <string>
#include <vector>

namespace wearplace::report {

struct ReportOptions {
  bool per_trajectory_views = false;  // a 3-D view per trajectory besides the task's
  bool all_joints = false;            // time series of every joint, not only the most worn
  std::size_t size_budget = 8u << 20;  // bytes; parts are left out (and the report says which) beyond it
  std::string date_line;              // empty: "Report generated <now UTC>" (SOURCE_DATE_EPOCH honoured)
  int image_width = 960, image_height = 640;
};

struct Report {
  std::string html;
  std::vector<std::string> left_out;  // what the size budget left out
  std::size_t images = 0;
};

// Throws InputError naming the file and key when the folder is not a complete wearplace output.
Report build_report(const std::string& folder, const ReportOptions& options);

// "Report generated 2026-12-13 14:05 UTC" (the time from SOURCE_DATE_EPOCH when set)
std::string default_date_line();

}  // namespace wearplace::report
