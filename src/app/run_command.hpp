#pragma once
// `wearplace run`: a study searched, its outputs written to one folder (results.json, candidates.csv,
// time series of the best and worst locations, run.json).

#include <iosfwd>
#include <string>

#include "app/report_command.hpp"
#include "core/diagnostics.hpp"

namespace wearplace::app {

struct RunRequest {
  std::string study;         // study file
  bool embedded = false;     // the study is the embedded paper study (written to a temporary folder)
  std::string out;           // output folder; default reports/<slug of the study's name>
  int threads = 0;           // 0: all cores
  bool force = false;        // accept more candidates than search.max_candidates
  bool quiet = false;
  bool verbose = false;      // the time per stage at the end
  double spacing = 0.0;      // > 0: replaces search.spacing (a quick, coarse look)
  std::string command_line;  // for run.json
  bool report = true;        // index.html in the folder
  ReportFlags report_flags;
  bool timestamped = false;  // reports/<slug>/<UTC timestamp>/ and reports/<slug>/latest
  int keep = 0;              // with timestamped: keep only the newest N runs (0: all)
  double fail_on_change = -1;  // >= 0: exit code 5 when the results changed beyond this % since the last run
};

// Returns the exit code: 0, or 3 when a trajectory has no valid location (outputs are still written).
int run_study(const RunRequest& request, std::ostream& out, std::ostream& err, Diagnostics& diagnostics);

}  // namespace wearplace::app
