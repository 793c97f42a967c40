#pragma once
// comparison.json (docs/results-format.md): every log compared with the simulation of an output
// folder, one entry per log, and a summary over them (the paper's Tables 4 and 5: the ratio
// ff_real / ff_sim, and whether the locations rank alike). Later compares add entries; the same log
// (by its bytes) again replaces its entry. Entries are kept in the results' order (trajectory, then
// location B, 1, 2, 3, W, then others by position), so the file does not depend on the order of compares.

#include <optional>
#include <string>
#include <vector>

#include "core/spatial.hpp"
#include "measure/comparison.hpp"

namespace wearplace {

// What a ratio depends on besides the two motions: read beside it, never without it.
struct ComparisonSettings {
  std::string torque;                   // target_moment or current
  std::vector<double> torque_constants;  // N m per A (current)
  Vector3 gravity = Vector3::Zero();     // the simulation's, cell frame (m/s^2)
  double controller_gravity = 9.82;      // what the UR controller's model uses (m/s^2)
  double tool_mass = 0.0;                // kg, the study's payload
  Vector3 tool_com = Vector3::Zero();    // m, in tool0
  std::string dynamics;                  // newton-euler or simbody
  double dt = 0.0;                       // s, the simulation's step
  std::string q_field, qd_field, tau_field;  // the log's columns used
};

struct ComparisonEntry {
  std::string trajectory;
  std::string location;    // B, W, 1, 2, 3 (results.json's), or "at" for a position given
  Vector3 position = Vector3::Zero();
  std::string mounting, branch;
  double yaw = 0.0;
  std::string log, log_hash;  // the log's name as given, and its bytes' hash (its identity)
  bool runs_detected = true;  // false: --repetitions said how many
  std::vector<MeasuredRun> runs;  // W, w, ff kept per run (runs[i].wear)
  double time_shift = 0.0;    // s: the first run's start in the log's clock
  WearMetrics sim, real;      // W, w, A, sigma, ff
  VectorX rms_tau_error, rms_omega_error;
  double q_rms = 0.0;
  bool same_location = true;
  double log_step = 0.0;
  std::vector<std::string> warnings;
  std::string series;         // the first run's torques: a CSV in the folder
  ComparisonSettings settings;
  double ratio() const { return real.ff / sim.ff; }
};

// Order of entries: the trajectory's place in `trajectories`, the location's (B, 1, 2, 3, W, at),
// then position, then log name.
void sort_entries(std::vector<ComparisonEntry>& entries, const std::vector<std::string>& trajectories);

// Replaces the entry of the same log (hash) or adds it.
void merge_entry(std::vector<ComparisonEntry>& entries, ComparisonEntry entry);

struct RankAgreement {
  std::string trajectory;
  int locations = 0;
  double rank_correlation = NAN;  // Spearman, ff_sim against ff_real; NaN below two locations
  bool same_best = false, same_worst = false;
};
struct ComparisonSummary {
  int count = 0;
  double ratio_mean = NAN, ratio_std = NAN;  // population standard deviation
  std::vector<RankAgreement> rankings;       // per trajectory with entries
  bool ranking_agrees = true;                // every trajectory with 2 locations or more ranks them alike
};
ComparisonSummary summarise(const std::vector<ComparisonEntry>& entries);

std::string comparison_json(const std::string& study, const std::vector<ComparisonEntry>& entries);
// InputError naming the key when the file is damaged
std::vector<ComparisonEntry> read_comparison_json(const std::string& path);

// the series file of an entry: comparison/<trajectory>-<location>-<hash>.csv
std::string comparison_series_file(const ComparisonEntry& entry);
// t (the simulation's time), tau_sim1..N, tau_real1..N
std::string comparison_series_csv(const Comparison& c);

}  // namespace wearplace
