#pragma once
// The search's outputs (docs/results-format.md): results.json and candidates.csv, pure functions of the
// inputs (no time, host, thread count or absolute path in them), the time series of the best and worst
// locations, and run.json with what may differ between runs.

#include <string>

#include "search/search.hpp"

namespace wearplace {

std::string results_json(const SearchResults& results);
std::string candidates_csv(const SearchResults& results);

// t, q1..qN, qd1..qdN, qdd1..qddN, tau1..tauN, p1..pN (power tau * omega): inspect's columns
std::string series_csv(const Series& series, int dof);

struct RunInfo {
  std::string version, git_revision, command_line, host, started_utc;
  double total_seconds = 0.0;
};
std::string run_json(const SearchResults& results, const RunInfo& info);

// A path as shown in outputs: relative to the study's folder when inside it, else the file name.
std::string display_path(const std::string& path, const std::string& base_dir);

}  // namespace wearplace
