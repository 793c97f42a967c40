#include "report/changes.hpp"

#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "io/json_reader.hpp"
#include "io/json_writer.hpp"

namespace wearplace::report {

namespace fs = std::filesystem;
using io::Json;

bool Changes::any_counts() const {
  for (const Change& c : items)
    if (c.counts) return true;
  return false;
}

namespace {

std::string location(const Json& l) {
  const std::vector<double> p = l["position_m"].numbers();
  std::string s = fmt::format("({:.3f}, {:.3f}, {:.3f}) m {}", p[0], p[1], p[2], l["mounting"].str());
  if (l["yaw_rad"].number() != 0.0) s += fmt::format(" yaw {:.4g} deg", l["yaw_rad"].number() * 180 / M_PI);
  if (const Json* b = l.find("branch")) s += " " + b->str();
  return s;
}

double relative_pct(double before, double after) { return before != 0 ? 100.0 * (after - before) / std::abs(before) : (after == before ? 0.0 : INFINITY); }

void compare_statistics(const std::string& subject, const Json& a, const Json& b, double threshold, std::vector<Change>& out) {
  const long va = a["valid"].integer(), vb = b["valid"].integer();
  if (va != vb) {
    const double pct = relative_pct(static_cast<double>(va), static_cast<double>(vb));
    out.push_back({subject, fmt::format("valid locations {} -> {} ({:+.1f} %)", va, vb, pct), std::abs(pct) > threshold});
  }
  const bool had = !a["best"].is_null(), has = !b["best"].is_null();
  if (had != has) {
    out.push_back({subject, had ? "no valid location any more" : "a valid location now", true});
    return;
  }
  if (!had) return;
  const std::string la = location(a["best"]), lb = location(b["best"]);
  if (la != lb) out.push_back({subject, fmt::format("best location moved: {} -> {}", la, lb), true});
  const double fa = a["best"]["ff"].number(), fb = b["best"]["ff"].number();
  const double pct = relative_pct(fa, fb);
  if (fa != fb) out.push_back({subject, fmt::format("ff_best {:.5g} -> {:.5g} s ({:+.2f} %)", fa, fb, pct), std::abs(pct) > threshold});
}

// file hashes of the inputs: robot, paths, meshes
std::map<std::string, std::string> input_hashes(const Json& r) {
  std::map<std::string, std::string> h;
  h["robot " + r["robot"]["urdf"].str()] = r["robot"]["urdf_hash"].str();
  for (const Json& t : r["trajectories"].elements())
    if (const Json* ph = t.find("path_hash")) h["path " + t["path"].str()] = ph->str();
  for (const Json& c : r["cell"].elements())
    if (const Json* fh = c.find("file_hash")) h["mesh " + c["file"].str()] = fh->str();
  return h;
}

}  // namespace

Changes compare_folders(const std::string& previous_dir, const std::string& current_dir, double threshold) {
  const Json a = io::read_json_file((fs::path(previous_dir) / "results.json").string());
  const Json b = io::read_json_file((fs::path(current_dir) / "results.json").string());
  Changes c;
  c.previous = previous_dir;
  c.threshold_pct = threshold;
  if (fs::exists(fs::path(previous_dir) / "run.json")) {
    const Json run = io::read_json_file((fs::path(previous_dir) / "run.json").string());
    if (const Json* s = run.find("started_utc")) c.previous_started_utc = s->str();
  }
  if (a["study"].str() != b["study"].str())
    c.items.push_back({"study", fmt::format("another study: '{}' -> '{}'", a["study"].str(), b["study"].str()), true});
  // inputs
  const auto ha = input_hashes(a), hb = input_hashes(b);
  for (const auto& [k, v] : hb) {
    const auto it = ha.find(k);
    if (it == ha.end()) c.items.push_back({"inputs", k + " is new", false});
    else if (it->second != v) c.items.push_back({"inputs", k + " changed (hash " + it->second + " -> " + v + ")", false});
  }
  for (const auto& [k, v] : ha)
    if (!hb.count(k)) c.items.push_back({"inputs", k + " is gone", false});
  if (a["grid"]["spacing_m"].number() != b["grid"]["spacing_m"].number() || a["grid"]["candidates"].integer() != b["grid"]["candidates"].integer())
    c.items.push_back({"inputs", fmt::format("grid: spacing {:.4g} -> {:.4g} m, {} -> {} candidates", a["grid"]["spacing_m"].number(),
                                             b["grid"]["spacing_m"].number(), a["grid"]["candidates"].integer(), b["grid"]["candidates"].integer()),
                       false});
  // per trajectory, matched by name
  std::map<std::string, const Json*> before;
  for (const Json& t : a["trajectories"].elements()) before[t["name"].str()] = &t;
  for (const Json& t : b["trajectories"].elements()) {
    const auto it = before.find(t["name"].str());
    if (it == before.end()) {
      c.items.push_back({t["name"].str(), "a new trajectory", true});
      continue;
    }
    compare_statistics(t["name"].str(), *it->second, t, threshold, c.items);
    before.erase(it);
  }
  for (const auto& [name, t] : before) c.items.push_back({name, "trajectory removed", true});
  compare_statistics("task", a["task"], b["task"], threshold, c.items);
  return c;
}

std::string changes_json(const Changes& c) {
  io::JsonWriter j;
  j.begin_object().field("schema_version", 1).field("previous", c.previous).field("previous_started_utc", c.previous_started_utc);
  j.field("threshold_pct", c.threshold_pct).field("counts", c.any_counts());
  j.key("changes").begin_array();
  for (const Change& ch : c.items) j.begin_object().field("subject", ch.subject).field("what", ch.what).field("counts", ch.counts).end_object();
  j.end_array().end_object();
  return j.str() + "\n";
}

Changes read_changes_json(const std::string& file) {
  const Json j = io::read_json_file(file);
  Changes c;
  c.previous = j["previous"].str();
  c.previous_started_utc = j["previous_started_utc"].str();
  c.threshold_pct = j["threshold_pct"].number();
  for (const Json& ch : j["changes"].elements()) c.items.push_back({ch["subject"].str(), ch["what"].str(), ch["counts"].boolean()});
  return c;
}

}  // namespace wearplace::report
