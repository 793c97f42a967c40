#include "measure/comparison_file.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <fmt/format.h>

#include "io/json_reader.hpp"
#include "io/json_writer.hpp"
#include "study/study.hpp"

namespace wearplace {

namespace {

int location_rank(const std::string& l) {
  static const std::vector<std::string> order{"B", "1", "2", "3", "W"};
  const auto it = std::find(order.begin(), order.end(), l);
  return it == order.end() ? static_cast<int>(order.size()) : static_cast<int>(it - order.begin());
}

std::vector<double> to_list(const VectorX& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
VectorX from_list(const io::Json& j) {
  const std::vector<double> v = j.numbers();
  return Eigen::Map<const VectorX>(v.data(), static_cast<Eigen::Index>(v.size()));
}
Vector3 vector3(const io::Json& j) {
  const VectorX v = from_list(j);
  if (v.size() != 3) throw InputError(fmt::format("{}: expected 3 numbers, found {}", j.where(), v.size()), "the file may be damaged: compare again");
  return v;
}

void write_wear(io::JsonWriter& j, const std::string& suffix, const WearMetrics& m) {
  j.field("ff_" + suffix, m.ff).field("A_" + suffix, m.A).field("sigma_" + suffix, m.sigma);
  j.key("w_" + suffix).values(to_list(m.w));
  j.key("W_" + suffix + "_J").values(to_list(m.W));
}
WearMetrics read_wear(const io::Json& e, const std::string& suffix) {
  WearMetrics m;
  m.ff = e["ff_" + suffix].number();
  m.A = e["A_" + suffix].number();
  m.sigma = e["sigma_" + suffix].number();
  m.w = from_list(e["w_" + suffix]);
  m.W = from_list(e["W_" + suffix + "_J"]);
  return m;
}

void write_settings(io::JsonWriter& j, const ComparisonSettings& s) {
  j.key("settings").begin_object();
  j.field("torque", s.torque);
  if (!s.torque_constants.empty()) j.key("torque_constants_Nm_per_A").values(s.torque_constants);
  j.field("log_columns", s.q_field + ", " + s.qd_field + ", " + s.tau_field);
  j.key("simulation_gravity_m_s2").values({s.gravity.x(), s.gravity.y(), s.gravity.z()});
  j.field("controller_gravity_m_s2", s.controller_gravity);
  j.field("payload_mass_kg", s.tool_mass);
  j.key("payload_com_m").values({s.tool_com.x(), s.tool_com.y(), s.tool_com.z()});
  j.field("dynamics", s.dynamics).field("dt_s", s.dt);
  j.end_object();
}
ComparisonSettings read_settings(const io::Json& j) {
  ComparisonSettings s;
  s.torque = j["torque"].str();
  if (const io::Json* k = j.find("torque_constants_Nm_per_A")) s.torque_constants = k->numbers();
  const std::string columns = j["log_columns"].str();
  const std::size_t a = columns.find(", "), b = columns.rfind(", ");
  if (a != std::string::npos && b != a) {
    s.q_field = columns.substr(0, a);
    s.qd_field = columns.substr(a + 2, b - a - 2);
    s.tau_field = columns.substr(b + 2);
  }
  s.gravity = vector3(j["simulation_gravity_m_s2"]);
  s.controller_gravity = j["controller_gravity_m_s2"].number();
  s.tool_mass = j["payload_mass_kg"].number();
  s.tool_com = vector3(j["payload_com_m"]);
  s.dynamics = j["dynamics"].str();
  s.dt = j["dt_s"].number();
  return s;
}

void write_entry(io::JsonWriter& j, const ComparisonEntry& e) {
  j.begin_object();
  j.field("trajectory", e.trajectory).field("location", e.location);
  j.key("position_m").values({e.position.x(), e.position.y(), e.position.z()});
  j.field("mounting", e.mounting).field("yaw_rad", e.yaw).field("branch", e.branch);
  j.field("log", e.log).field("log_hash", e.log_hash);
  j.field("runs_detected", e.runs_detected);
  j.key("runs").begin_array();
  for (const MeasuredRun& r : e.runs) {
    j.begin_object();
    j.field("start_s", r.start).field("end_s", r.end).field("speed_mismatch", r.speed_mismatch).field("q_rms_rad", r.q_rms);
    j.field("samples", r.samples).field("ff", r.wear.ff);
    j.key("W_J").values(to_list(r.wear.W));
    j.end_object();
  }
  j.end_array();
  j.field("time_shift_s", e.time_shift);
  write_wear(j, "sim", e.sim);
  write_wear(j, "real", e.real);
  j.field("ratio", e.ratio());
  j.key("rms_tau_error_Nm").values(to_list(e.rms_tau_error));
  j.key("rms_omega_error_rad_s").values(to_list(e.rms_omega_error));
  j.field("q_rms_rad", e.q_rms).field("same_location", e.same_location).field("log_step_s", e.log_step);
  j.key("warnings").begin_array();
  for (const std::string& w : e.warnings) j.value(w);
  j.end_array();
  j.field("series", e.series);
  write_settings(j, e.settings);
  j.end_object();
}

ComparisonEntry read_entry(const io::Json& j) {
  ComparisonEntry e;
  e.trajectory = j["trajectory"].str();
  e.location = j["location"].str();
  e.position = vector3(j["position_m"]);
  e.mounting = j["mounting"].str();
  e.yaw = j["yaw_rad"].number();
  e.branch = j["branch"].str();
  e.log = j["log"].str();
  e.log_hash = j["log_hash"].str();
  e.runs_detected = j["runs_detected"].boolean();
  for (const io::Json& r : j["runs"].elements()) {
    MeasuredRun m;
    m.start = r["start_s"].number();
    m.end = r["end_s"].number();
    m.speed_mismatch = r["speed_mismatch"].number();
    m.q_rms = r["q_rms_rad"].number();
    m.samples = static_cast<int>(r["samples"].integer());
    m.wear.ff = r["ff"].number();
    m.wear.W = from_list(r["W_J"]);
    e.runs.push_back(std::move(m));
  }
  e.time_shift = j["time_shift_s"].number();
  e.sim = read_wear(j, "sim");
  e.real = read_wear(j, "real");
  e.rms_tau_error = from_list(j["rms_tau_error_Nm"]);
  e.rms_omega_error = from_list(j["rms_omega_error_rad_s"]);
  e.q_rms = j["q_rms_rad"].number();
  e.same_location = j["same_location"].boolean();
  e.log_step = j["log_step_s"].number();
  for (const io::Json& w : j["warnings"].elements()) e.warnings.push_back(w.str());
  e.series = j["series"].str();
  e.settings = read_settings(j["settings"]);
  return e;
}

}  // namespace

void sort_entries(std::vector<ComparisonEntry>& entries, const std::vector<std::string>& trajectories) {
  const auto place = [&](const std::string& t) {
    const auto it = std::find(trajectories.begin(), trajectories.end(), t);
    return it - trajectories.begin();
  };
  std::stable_sort(entries.begin(), entries.end(), [&](const ComparisonEntry& a, const ComparisonEntry& b) {
    return std::make_tuple(place(a.trajectory), location_rank(a.location), a.position.x(), a.position.y(), a.position.z(), a.log, a.log_hash) <
           std::make_tuple(place(b.trajectory), location_rank(b.location), b.position.x(), b.position.y(), b.position.z(), b.log, b.log_hash);
  });
}

void merge_entry(std::vector<ComparisonEntry>& entries, ComparisonEntry entry) {
  for (ComparisonEntry& e : entries)
    if (e.log_hash == entry.log_hash) {
      e = std::move(entry);
      return;
    }
  entries.push_back(std::move(entry));
}

ComparisonSummary summarise(const std::vector<ComparisonEntry>& entries) {
  ComparisonSummary s;
  s.count = static_cast<int>(entries.size());
  if (entries.empty()) return s;
  double sum = 0, sum2 = 0;
  for (const ComparisonEntry& e : entries) sum += e.ratio();
  s.ratio_mean = sum / s.count;
  for (const ComparisonEntry& e : entries) sum2 += (e.ratio() - s.ratio_mean) * (e.ratio() - s.ratio_mean);
  s.ratio_std = std::sqrt(sum2 / s.count);
  for (const ComparisonEntry& e : entries) {
    if (std::none_of(s.rankings.begin(), s.rankings.end(), [&](const RankAgreement& r) { return r.trajectory == e.trajectory; }))
      s.rankings.push_back({e.trajectory});
  }
  for (RankAgreement& r : s.rankings) {
    std::vector<double> sim, real;
    for (const ComparisonEntry& e : entries)
      if (e.trajectory == r.trajectory) sim.push_back(e.sim.ff), real.push_back(e.real.ff);
    r.locations = static_cast<int>(sim.size());
    r.rank_correlation = rank_correlation(sim, real);
    r.same_best = std::min_element(sim.begin(), sim.end()) - sim.begin() == std::min_element(real.begin(), real.end()) - real.begin();
    r.same_worst = std::max_element(sim.begin(), sim.end()) - sim.begin() == std::max_element(real.begin(), real.end()) - real.begin();
    if (r.locations >= 2 && !(r.rank_correlation > 1 - 1e-12)) s.ranking_agrees = false;
  }
  return s;
}

std::string comparison_json(const std::string& study, const std::vector<ComparisonEntry>& entries) {
  io::JsonWriter j;
  j.begin_object();
  j.field("schema_version", 1).field("study", study);
  j.key("comparisons").begin_array();
  for (const ComparisonEntry& e : entries) write_entry(j, e);
  j.end_array();
  const ComparisonSummary s = summarise(entries);
  j.key("summary").begin_object();
  j.field("count", s.count).field("ratio_mean", s.ratio_mean).field("ratio_std", s.ratio_std);
  j.field("ranking_agrees", s.ranking_agrees);
  j.key("rankings").begin_array();
  for (const RankAgreement& r : s.rankings) {
    j.begin_object();
    j.field("trajectory", r.trajectory).field("locations", r.locations).field("rank_correlation", r.rank_correlation);
    j.field("same_best", r.same_best).field("same_worst", r.same_worst);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  j.end_object();
  return j.str() + "\n";
}

std::vector<ComparisonEntry> read_comparison_json(const std::string& path) {
  const io::Json root = io::read_json_file(path);
  if (root["schema_version"].integer() != 1)
    throw InputError(fmt::format("{}: schema_version {} is not 1", root.where(), root["schema_version"].integer()), "move the file aside and compare again");
  std::vector<ComparisonEntry> entries;
  for (const io::Json& e : root["comparisons"].elements()) entries.push_back(read_entry(e));
  return entries;
}

std::string comparison_series_file(const ComparisonEntry& e) {
  return fmt::format("comparison/{}-{}-{}.csv", slug(e.trajectory), e.location == "at" ? "at" : slug(e.location), e.log_hash.substr(0, 8));
}

std::string comparison_series_csv(const Comparison& c) {
  const Eigen::Index n = c.tau_sim.empty() ? 0 : c.tau_sim.front().size();
  std::string out = "t";
  for (Eigen::Index j = 1; j <= n; ++j) out += fmt::format(",tau_sim{}", j);
  for (Eigen::Index j = 1; j <= n; ++j) out += fmt::format(",tau_real{}", j);
  out += "\n";
  for (std::size_t i = 0; i < c.t.size(); ++i) {
    out += fmt::format("{}", c.t[i]);
    for (Eigen::Index j = 0; j < n; ++j) out += fmt::format(",{}", c.tau_sim[i][j]);
    for (Eigen::Index j = 0; j < n; ++j) out += fmt::format(",{}", c.tau_real[i][j]);
    out += "\n";
  }
  return out;
}

}  // namespace wearplace
