#pragma once
// What changed between two runs of a study (two output folders): the best location of each trajectory
// and of the task, ff_best, the valid counts, and the inputs (hashes of the robot, paths and meshes).
// `wearplace diff` prints it; a run compares itself with the run it replaces (or the latest of a
// --timestamped series) and keeps the comparison in changes.json for its report; --fail-on-change PCT
// turns a change into exit code 5.

#include <string>
#include <vector>

namespace wearplace::report {

struct Change {
  std::string subject;  // "A1", "task", "inputs"
  std::string what;     // one line, plain text
  bool counts = false;  // beyond the threshold (a best location moved, ff or a valid count changed more)
};

struct Changes {
  std::string previous;  // the earlier folder as given
  std::string previous_started_utc;
  double threshold_pct = 0.0;
  std::vector<Change> items;
  bool any_counts() const;
};

// Compares the results.json of `previous_dir` with that of `current_dir`; changes in ff or a valid
// count count when above threshold_pct (relative, %); a moved best location always counts.
Changes compare_folders(const std::string& previous_dir, const std::string& current_dir, double threshold_pct);

std::string changes_json(const Changes& changes);
Changes read_changes_json(const std::string& file);

}  // namespace wearplace::report
