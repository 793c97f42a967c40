#pragma once
// `wearplace run`: a study searched, its outputs written to one folder (results.json, candidates.csv,
// time series of the best and worst locations, run.json).

#include <chrono>
#include <iosfwd>
#include <string>

#include "app/progress.hpp"
#include "app/report_command.hpp"
#include "core/diagnostics.hpp"
#include "core/host.hpp"
#include "io/output_folder.hpp"
#include "search/search.hpp"

namespace wearplace::distributed {
class Cluster;
}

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
  std::string shard;         // "i/N": the i-th of N parts only, written as a part folder for `merge`
  int ranks = 1;             // the processes mpirun started (for the summary line)
};

// Returns the exit code: 0, or 3 when a trajectory has no valid location (outputs are still written).
// Under mpirun, `cluster` shares the search among its ranks; rank 0 alone writes.
int run_study(const RunRequest& request, std::ostream& out, std::ostream& err, Diagnostics& diagnostics, const distributed::Cluster& cluster);

// "0.1.0 (git revision)": what a part records as the program that made it
std::string program_version();

// What `run` and `merge` share: when the run began, where it writes, the search's progress and options,
// and everything after the search (the output files, the comparison with the previous run, the report,
// the commit, the summary printed).
struct RunStart {
  std::chrono::steady_clock::time_point t0;
  std::string started;  // UTC
  HostCpu cpu;
  static RunStart now();
  double seconds() const;
};

struct RunDestination {
  RunDestination(const RunRequest& request, const std::string& default_base);
  std::string base, stamp, target;  // target: base, or base/stamp with --timestamped (base made)
};

class SearchSession {
 public:
  SearchSession(const RunRequest& request, std::ostream& err, const std::string& spool_dir);
  ~SearchSession();  // ends the progress line
  void finish();
  SearchOptions options;

 private:
  ProgressReporter progress_;
};

int publish_results(const RunRequest& request, const RunDestination& where, SearchResults& results, io::OutputFolder& folder, const RunStart& start,
                    std::ostream& out, std::ostream& err, Diagnostics& diagnostics);

}  // namespace wearplace::app
