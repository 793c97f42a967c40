#pragma once
// The search's outputs (docs/results-format.md): results.json and candidates.csv, pure functions of the
// inputs (no time, host, thread count or absolute path in them), the time series of the best and worst
// locations, and run.json with what may differ between runs.

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "core/host.hpp"
#include "search/search.hpp"

namespace wearplace {

std::string results_json(const SearchResults& results);

// candidates.csv: a row per (trajectory, candidate) not screened out, trajectory by trajectory, each in
// candidate order. Its rows are made as the search evaluates (append_candidate_row) and streamed from
// the search's spool.
void write_candidates_csv(const SearchResults& results, std::ostream& out);
std::string candidates_csv(const SearchResults& results);  // the same, whole
void append_candidate_row(std::string& out, const PreparedProblem& problem, long candidate, std::size_t trajectory, const Record& record);

// task.csv: one row per location valid for every trajectory: candidate, x, y, z, mounting, yaw_rad, ff,
// A, sigma, w1..wN of the weighted task (the report's task views).
void write_task_csv(const SearchResults& results, std::ostream& out);
std::string task_csv(const SearchResults& results);
void append_task_row(std::string& out, const PreparedProblem& problem, long candidate, const WearMetrics& task);

// What the report's 3-D views need, so that a report is rebuilt from the folder alone: scene.json (cell
// objects, the paths' polylines, the robot's capsules at the task's best location in its start pose)
// and one binary STL per meshed object (scene/<name>.stl, metres, cell frame; base frame for a mount
// that follows the base). File name -> content.
std::vector<std::pair<std::string, std::string>> scene_files(const SearchResults& results);

// timeseries/<slug>-<which>.csv: the file of a trajectory's best or worst time series
std::string timeseries_file(const std::string& trajectory, const std::string& which);

// t, q1..qN, qd1..qdN, qdd1..qddN, tau1..tauN, p1..pN (power tau * omega): inspect's columns
std::string series_csv(const Series& series, int dof);

// The machine a run ran on, for comparing the timings of runs (a shared machine is not always the same
// kind of CPU, nor idle): empty or negative where the system does not say.
struct RunInfo {
  std::string version, git_revision, command_line, host, started_utc;
  std::string study_file;  // absolute, or "embedded" for the built-in paper study: `compare` simulates with it
  HostCpu cpu;
  double total_seconds = 0.0;
  double report_seconds = -1.0;        // < 0: no report (yet)
  int ranks = 1;                       // processes mpirun started
  std::vector<Diagnostic> diagnostics;  // warnings and notes of loading, for the report
};
std::string run_json(const SearchResults& results, const RunInfo& info);

// results.json's robot.urdf_hash of a study: FNV-1a 64 of its URDF's text
std::string urdf_hash(const StudySpec& study);

// A path as shown in outputs: relative to the study's folder when inside it, else the file name.
std::string display_path(const std::string& path, const std::string& base_dir);

}  // namespace wearplace
