#include "report/folder.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/text.hpp"
#include "io/stl.hpp"

namespace wearplace::report {

namespace fs = std::filesystem;

Folder load_folder(const std::string& dir) {
  Folder f;
  f.dir = dir;
  if (!fs::is_directory(dir))
    throw InputError(fmt::format("'{}' is not a folder", dir), "give the output folder of `wearplace run` (it holds results.json)");
  if (!fs::exists(fs::path(dir) / "results.json") && fs::exists(fs::path(dir) / "part.json"))
    throw InputError(fmt::format("'{}' is one shard's part folder (`run --shard`), not a run's output", dir),
                     "put every part together first: `wearplace merge PART... --out DIR`, then report DIR");
  f.results = io::read_json_file((fs::path(dir) / "results.json").string());
  if (f.results["schema_version"].integer() != 1)
    throw InputError(fmt::format("{}: schema_version {} is not 1", f.results.where(), f.results["schema_version"].integer()),
                     "this wearplace reads results of schema version 1: rerun the study");
  f.candidates = io::read_text_csv((fs::path(dir) / "candidates.csv").string());
  if (fs::exists(fs::path(dir) / "task.csv")) f.task = io::read_text_csv((fs::path(dir) / "task.csv").string());
  if (fs::exists(fs::path(dir) / "run.json")) {
    f.run = io::read_json_file((fs::path(dir) / "run.json").string());
    f.has_run = true;
  }
  if (fs::exists(fs::path(dir) / "comparison.json")) {
    f.comparison = io::read_json_file((fs::path(dir) / "comparison.json").string());
    f.has_comparison = true;
  }
  if (fs::exists(fs::path(dir) / "scene.json")) {
    f.scene = io::read_json_file((fs::path(dir) / "scene.json").string());
    f.has_scene = true;
    for (const Json& o : f.scene["objects"].elements())
      if (const Json* mesh = o.find("mesh")) f.meshes[mesh->str()] = io::read_binary_stl((fs::path(dir) / mesh->str()).string());
    if (const Json* visuals = f.scene.find("robot_visuals"))
      for (const Json& v : visuals->elements()) f.meshes[v["mesh"].str()] = io::read_binary_stl((fs::path(dir) / v["mesh"].str()).string());
  }
  return f;
}

double to_double(std::string_view s, const io::TextCsvTable& t, std::size_t row) {
  double v = 0.0;
  if (parse_decimal(s, v) != DecimalParse::kOk) {
    Problem problem;
    problem.where.file = t.file;
    problem.where.line = t.lines[row];
    problem.what = fmt::format("'{}' is not a number", s);
    problem.hint = "the file may be damaged: rerun the study";
    throw InputError(problem);
  }
  return v;
}

Vector3 vec3(const Json& j) {
  const std::vector<double> v = j.numbers();
  if (v.size() != 3) throw InputError(fmt::format("{}: expected 3 numbers, found {}", j.where(), v.size()));
  return {v[0], v[1], v[2]};
}

std::string fnum(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  return fmt::format("{:.{}g}", v, digits);
}
std::string fpct(double v) { return std::isfinite(v) ? fmt::format("{:.1f}", v) : "n/a"; }
std::string fpos(double v) { return fmt::format("{:.3f}", std::abs(v) < 5e-10 ? 0.0 : v); }
std::string fpos4(double v) { return fmt::format("{:.4f}", std::abs(v) < 5e-10 ? 0.0 : v); }
std::string fvec(const Vector3& v, int digits) { return fmt::format("({}, {}, {})", fnum(v.x(), digits), fnum(v.y(), digits), fnum(v.z(), digits)); }
std::string deg(double rad) { return fnum(rad * 180.0 / M_PI, 4); }

std::string rejection_text(const Json& rejections) {
  std::string s;
  for (const auto& [reason, count] : rejections.members()) {
    if (count.number() == 0) continue;
    if (!s.empty()) s += ", ";
    s += fmt::format("{} {}", reason, static_cast<long>(count.number()));
  }
  return s.empty() ? "none" : s;
}

std::string robustness_text(const Json& stats) {
  if (stats["best"].is_null()) return "";
  const Json& r = stats["robustness"];
  const double ff = stats["best"]["ff"].number();
  const long n = r["neighbours"].integer(), bad = r["invalid_neighbours"].integer();
  if (n == 0) return "no grid neighbour (a one-point grid)";
  return fmt::format("{} grid neighbours, {} invalid; ff over B and its valid neighbours {} to {} s (up to +{:.0f} %)", n, bad,
                     fnum(r["ff_min"].number()), fnum(r["ff_max"].number()), 100.0 * (r["ff_max"].number() / ff - 1.0));
}

std::string refined_text(const Json& r) {
  const Vector3 p = vec3(r["position_m"]);
  const Json& t = r["tolerance"];
  const double ff = r["ff"].number();
  const Vector3 start = vec3(r["start_position_m"]);
  std::string s = fmt::format(
      "Refined past the grid ({} from the grid location ({}, {}, {}) m, the best of {} starts in distinct basins, {} evaluations{}): ({}, {}, {}) m, "
      "ff = {} s, {} % below the grid's best. ",
      r["optimiser"].str(), fpos(start.x()), fpos(start.y()), fpos(start.z()), r["starts"].size(), r["evaluations"].integer(),
      r["budget_spent"].boolean() ? "; it stopped on its evaluation budget, and its best valid point is the one given" : "", fpos4(p.x()),
      fpos4(p.y()), fpos4(p.z()), fnum(ff), fpct(r["improvement_over_grid_pct"].number()));
  if (r.has("roll_rad")) s += fmt::format("The tool's roll there: {} deg. ", deg(r["roll_rad"].number()));
  if (r.has("tilt_rad")) {
    const std::vector<double> tilt = r["tilt_rad"].numbers();
    s += fmt::format("Its {} mounting is tilted {} deg about x and {} deg about y, at a yaw of {} deg. ", r["mounting"].str(), deg(tilt[0]),
                     deg(tilt[1]), deg(r["yaw_rad"].number()));
  }
  s += fmt::format("Misplaced by up to one grid step ({} m), {} of {} sampled points are not valid and ff ranges from {} to {} s (up to +{:.0f} %). ",
                   fnum(t["radius_m"].number()), t["invalid_points"].integer(), t["points"].integer(), fnum(t["ff_min"].number()),
                   fnum(t["ff_max"].number()), 100.0 * (t["ff_max"].number() / ff - 1.0));
  const std::string against = t["gain_against"].str() == "reference" ? "the reference location" : "the mean valid location";
  const double keeps = t["keeps_gain_within_m"].number();
  if (keeps <= 0.0)
    s += fmt::format("Already a quarter step away some point is invalid or wears more than {} (ff {} s): place it with care.", against,
                     fnum(t["ff_gain_lost"].number()));
  else
    s += fmt::format("Within {} m of it every sampled point stays valid and below {} (ff {} s){}.", fnum(keeps), against,
                     fnum(t["ff_gain_lost"].number()), keeps >= t["radius_m"].number() ? ", as far as the ball was sampled" : "");
  return s;
}

std::vector<Location> valid_locations(const Folder& f, const std::string& trajectory) {
  std::vector<Location> out;
  const io::TextCsvTable& c = f.candidates;
  const std::size_t ct = c.require_column("trajectory"), cc = c.require_column("candidate"), cx = c.require_column("x"),
                    cy = c.require_column("y"), cz = c.require_column("z"), cm = c.require_column("mounting"),
                    cs = c.require_column("status"), cf = c.require_column("ff");
  for (std::size_t i = 0; i < c.row_count(); ++i) {
    const io::TextCsvTable::Row r = c.row(i);
    if (r[ct] != trajectory || r[cs] != "valid") continue;
    out.push_back({static_cast<long>(to_double(r[cc], c, i)), {to_double(r[cx], c, i), to_double(r[cy], c, i), to_double(r[cz], c, i)},
                   std::string(r[cm]), to_double(r[cf], c, i)});
  }
  return out;
}

std::vector<Location> task_locations(const Folder& f) {
  std::vector<Location> out;
  if (!f.task) return out;
  const io::TextCsvTable& t = *f.task;
  const std::size_t cc = t.require_column("candidate"), cx = t.require_column("x"), cy = t.require_column("y"), cz = t.require_column("z"),
                    cm = t.require_column("mounting"), cf = t.require_column("ff");
  for (std::size_t i = 0; i < t.row_count(); ++i) {
    const io::TextCsvTable::Row r = t.row(i);
    out.push_back({static_cast<long>(to_double(r[cc], t, i)), {to_double(r[cx], t, i), to_double(r[cy], t, i), to_double(r[cz], t, i)},
                   std::string(r[cm]), to_double(r[cf], t, i)});
  }
  return out;
}

std::vector<RejectedPoint> task_rejections(const Folder& f, const std::vector<std::string>& trajectories, std::map<std::string, long>& counts,
                                           long& screened_everywhere) {
  const io::TextCsvTable& c = f.candidates;
  const std::size_t ct = c.require_column("trajectory"), cc = c.require_column("candidate"), cx = c.require_column("x"),
                    cy = c.require_column("y"), cz = c.require_column("z"), cs = c.require_column("status");
  std::map<long, std::pair<Vector3, std::vector<std::string>>> by_candidate;
  std::map<std::string, std::size_t, std::less<>> index;  // (looked up by the cells' views)
  for (std::size_t t = 0; t < trajectories.size(); ++t) index[trajectories[t]] = t;
  for (std::size_t i = 0; i < c.row_count(); ++i) {
    const io::TextCsvTable::Row r = c.row(i);
    const auto it = index.find(r[ct]);
    if (it == index.end()) continue;
    auto& entry = by_candidate[static_cast<long>(to_double(r[cc], c, i))];
    entry.first = Vector3(to_double(r[cx], c, i), to_double(r[cy], c, i), to_double(r[cz], c, i));
    entry.second.resize(trajectories.size(), "unreachable");
    entry.second[it->second] = std::string(r[cs]);
  }
  std::vector<RejectedPoint> out;
  for (const auto& [candidate, entry] : by_candidate) {
    std::string reason = "valid";
    for (const std::string& s : entry.second)
      if (s != "valid") {
        reason = s;
        break;
      }
    ++counts[reason];
    out.push_back({entry.first, reason});
  }
  const long total = f.results["grid"]["candidates"].integer();
  screened_everywhere = total - static_cast<long>(by_candidate.size());
  return out;
}

}  // namespace wearplace::report
