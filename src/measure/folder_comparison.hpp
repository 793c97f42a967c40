#pragma once
// `wearplace compare`'s work on an output folder: the study of the run (checked to be the same inputs),
// each log's location simulated exactly as the search did, the log lined up with it and measured, and
// comparison.json with its series files made, the folder's earlier comparisons kept.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/diagnostics.hpp"
#include "measure/comparison_file.hpp"

namespace wearplace {

struct LogToCompare {
  std::string file;
  std::string location;         // B, W, 1, 2, 3 (results.json's locations of the trajectory); empty with `at`
  std::optional<Vector3> at;    // a base position in the cell frame (the study's first mounting and yaw)
};

struct FolderCompareRequest {
  std::string folder;           // an output folder of `wearplace run`
  std::string study;            // empty: the study run.json names
  std::string trajectory;
  std::vector<LogToCompare> logs;
  TorqueSource torque = TorqueSource::kTargetMoment;
  CompareOptions options;
};

struct FolderComparison {
  std::vector<ComparisonEntry> added;  // this compare's entries, in the order of the logs
  std::vector<ComparisonEntry> all;    // comparison.json's after it
  std::vector<std::pair<std::string, std::string>> files;  // name in the folder -> content (comparison.json, series)
};

// InputError (exit code 2) for a folder that is not an output of `run`, a study whose inputs changed
// since, an unknown trajectory or location, a location that is not valid, and any bad log. Nothing is
// written here.
FolderComparison compare_folder(const FolderCompareRequest& request, Diagnostics& diagnostics);

}  // namespace wearplace
