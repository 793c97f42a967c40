#pragma once
// `wearplace report DIR`: the design-review report rebuilt from a saved output folder, without
// recomputing; and the report step of `wearplace run`.

#include <iosfwd>
#include <string>

namespace wearplace::app {

struct ReportFlags {
  bool views_per_trajectory = false;  // a 3-D view per trajectory too
  bool all_joints = false;            // time series of every joint
  bool pdf = false;                   // report.pdf beside index.html through headless Chromium
};

struct ReportRequest {
  std::string folder;  // an output folder of `wearplace run`
  std::string out;     // where index.html goes (default: the folder itself)
  ReportFlags flags;
};

// Builds `folder`'s report and writes out_dir/index.html atomically (and report.pdf with flags.pdf);
// returns the seconds it took. Prints one line per file written to `log` unless null.
double write_report(const std::string& folder, const std::string& out_dir, const ReportFlags& flags, std::ostream* log);

int run_report(const ReportRequest& request, std::ostream& out, std::ostream& err);

struct DiffRequest {
  std::string previous, current;  // two output folders
  double threshold_pct = 1.0;     // ff and valid-count changes above this are marked
  bool fail_on_change = false;    // exit code 5 when a marked change is found
};

// `wearplace diff OLD NEW`: what changed between two runs, one line each (marked * when it counts).
int run_diff(const DiffRequest& request, std::ostream& out);

}  // namespace wearplace::app
