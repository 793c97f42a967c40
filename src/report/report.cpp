#include "report/report.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>
#include <kainjow/mustache.hpp>

#include "core/error.hpp"
#include "core/text.hpp"
#include "io/csv.hpp"
#include "io/json_reader.hpp"
#include "io/stl.hpp"
#include "report/changes.hpp"
#include "report/charts.hpp"
#include "report/render.hpp"
#include "report/svg.hpp"

namespace wearplace::embedded {
extern const char report_template[];
extern const char report_css[];
}  // namespace wearplace::embedded

namespace wearplace::report {

namespace fs = std::filesystem;
using Data = kainjow::mustache::data;
using io::Json;

namespace {

// ---------------------------------------------------------------------------------------------
// the folder

struct Location {
  long candidate = -1;
  Vector3 p = Vector3::Zero();
  std::string mounting;
  double ff = 0.0;
};

struct Folder {
  std::string dir;
  Json results, run, scene;
  bool has_run = false, has_scene = false;
  io::TextCsvTable candidates;
  std::optional<io::TextCsvTable> task;
  std::map<std::string, std::vector<Vector3>> meshes;  // scene/*.stl by name, read once for every view
};

Folder load_folder(const std::string& dir) {
  Folder f;
  f.dir = dir;
  if (!fs::is_directory(dir))
    throw InputError(fmt::format("'{}' is not a folder", dir), "give the output folder of `wearplace run` (it holds results.json)");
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
  if (fs::exists(fs::path(dir) / "scene.json")) {
    f.scene = io::read_json_file((fs::path(dir) / "scene.json").string());
    f.has_scene = true;
    for (const Json& o : f.scene["objects"].elements())
      if (const Json* mesh = o.find("mesh")) f.meshes[mesh->str()] = io::read_binary_stl((fs::path(dir) / mesh->str()).string());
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

// ---------------------------------------------------------------------------------------------
// formatting

std::string fnum(double v, int digits = 4) {
  if (!std::isfinite(v)) return "n/a";
  return fmt::format("{:.{}g}", v, digits);
}
std::string fpct(double v) { return std::isfinite(v) ? fmt::format("{:.1f}", v) : "n/a"; }
std::string fpos(double v) { return fmt::format("{:.3f}", std::abs(v) < 5e-10 ? 0.0 : v); }
std::string fvec(const Vector3& v, int digits = 4) { return fmt::format("({}, {}, {})", fnum(v.x(), digits), fnum(v.y(), digits), fnum(v.z(), digits)); }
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

// ---------------------------------------------------------------------------------------------
// locations of the folder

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

struct RejectedPoint {
  Vector3 p;
  std::string reason;
};

// per candidate that some trajectory evaluated beyond the reach screen: the task's reason (the first
// trajectory that rejects it; a trajectory that screened it out counts as unreachable)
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

// ---------------------------------------------------------------------------------------------
// 3-D views

Rgba rgba(const Rgb& c, std::uint8_t a = 255) { return {c.r, c.g, c.b, a}; }

struct ColourScale {
  double lo = 0, hi = 1;
  bool top_open = false;
  double t(double ff) const { return hi > lo ? (ff - lo) / (hi - lo) : 0.0; }
};

ColourScale colour_scale(std::vector<double> ff) {
  ColourScale s;
  if (ff.empty()) return s;
  std::sort(ff.begin(), ff.end());
  s.lo = ff.front();
  // the 95th percentile tops the scale, so that a few extreme locations do not wash the rest out
  const double p95 = ff[static_cast<std::size_t>(std::floor(0.95 * static_cast<double>(ff.size() - 1)))];
  s.hi = ff.size() >= 20 ? p95 : ff.back();
  s.top_open = s.hi < ff.back();
  if (!(s.hi > s.lo)) s.hi = s.lo + 1e-12;
  return s;
}

struct RobotPose {
  Pose X_CB = Pose::Identity();
  std::vector<std::pair<std::pair<Vector3, Vector3>, std::pair<double, bool>>> capsules;  // (a, b), (radius, tool)
  bool present = false;
};

RobotPose robot_pose(const Folder& f, const std::string& label) {
  RobotPose r;
  if (!f.has_scene) return r;
  for (const Json& robot : f.scene["robots"].elements()) {
    if (robot["label"].str() != label) continue;
    r.present = true;
    r.X_CB.translation() = vec3(robot["position_m"]);
    const std::vector<double> R = robot["rotation"].numbers();
    if (R.size() == 9) r.X_CB.linear() << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
    for (const Json& c : robot["capsules"].elements())
      r.capsules.push_back({{vec3(c["a_m"]), vec3(c["b_m"])}, {c["radius_m"].number(), c["tool"].boolean()}});
  }
  return r;
}

// the cell, the paths and the robot at `base` (mounts that follow the base go with it)
void add_cell(const Folder& f, const RobotPose& robot, const Eigen::AlignedBox3d& grid_box, Scene3d& scene) {
  if (!f.has_scene) return;
  for (const Json& o : f.scene["objects"].elements()) {
    const std::string role = o["role"].str();
    const bool follows = o["follows_base"].boolean();
    if (follows && !robot.present) continue;
    const Pose X = follows ? robot.X_CB : Pose::Identity();
    const Rgba colour = role == "workpiece" ? Rgba{205, 170, 110, 255} : role == "mount" ? Rgba{150, 150, 160, 255} : Rgba{120, 130, 150, 70};
    TriangleBatch& batch = role == "obstacle" ? scene.translucent : scene.opaque;
    if (const Json* mesh = o.find("mesh")) {
      const std::vector<Vector3>& corners = f.meshes.at(mesh->str());
      for (std::size_t i = 0; i + 2 < corners.size(); i += 3) batch.add(X * corners[i], X * corners[i + 1], X * corners[i + 2], colour);
    } else if (const Json* centre = o.find("centre_m")) {
      batch.add_sphere(X * vec3(*centre), o["radius_m"].number(), colour, 12);
    } else if (const Json* point = o.find("point_m")) {
      // a plane: a 0.5 m square under a base that carries it, else a translucent sheet under the grid
      const Vector3 n = (X.linear() * vec3(o["normal"])).normalized();
      const Vector3 c = X * vec3(*point);
      Pose P = Pose::Identity();
      P.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3::UnitZ(), n).toRotationMatrix();
      P.translation() = c - 0.002 * n;
      const double half = follows ? 0.25 : std::max(0.5, 0.6 * grid_box.sizes().head<2>().maxCoeff());
      scene.translucent.add_box(P, Vector3(half, half, follows ? 0.002 : 0.001), Rgba{150, 150, 160, static_cast<std::uint8_t>(follows ? 110 : 60)});
    }
  }
}

void add_paths(const Folder& f, Scene3d& scene) {
  if (!f.has_scene) return;
  std::set<std::vector<double>> drawn;
  for (const Json& p : f.scene["paths"].elements()) {
    Polyline line;
    std::vector<double> key;
    for (const Json& pt : p["points_m"].elements()) {
      line.points.push_back(vec3(pt));
      key.push_back(line.points.back().x());
    }
    if (!drawn.insert(key).second) continue;  // the same path at another speed
    line.colour = {8, 48, 107, 255};
    line.width = 2.5f;
    scene.lines.push_back(std::move(line));
  }
}

void add_robot(const RobotPose& robot, Scene3d& scene) {
  for (const auto& [ends, rt] : robot.capsules)
    scene.opaque.add_capsule(ends.first, ends.second, rt.first, rt.second ? Rgba{230, 120, 20, 255} : Rgba{175, 178, 190, 255});
}

struct ViewSpec {
  std::string name;
  Vector3 direction, up;
};

const ViewSpec kIsometric{"isometric", Vector3(-1, 1, -0.75), Vector3::UnitZ()};
const ViewSpec kTop{"top", Vector3(0, 0, -1), Vector3::UnitY()};
const ViewSpec kFront{"front", Vector3(0, 1, 0), Vector3::UnitZ()};

Data view_data(const Scene3d& scene, const ViewSpec& v, const Eigen::AlignedBox3d& fit, const ReportOptions& o, const std::string& caption,
               std::size_t& images) {
  Camera cam;
  cam.view_direction = v.direction;
  cam.up = v.up;
  cam.fit = fit;
  const Image img = render_scene(scene, cam, o.image_width, o.image_height);
  ++images;
  Data d;
  d.set("png", base64(encode_png(img)));
  d.set("width", std::to_string(img.width));
  d.set("height", std::to_string(img.height));
  d.set("alt", caption);
  d.set("caption", caption);
  return d;
}

// cubes of the valid locations coloured by ff, B and W marked
Eigen::AlignedBox3d add_grid(const std::vector<Location>& locations, const ColourScale& scale, double spacing, const std::optional<Vector3>& best,
                             const std::optional<Vector3>& worst, Scene3d& scene) {
  Eigen::AlignedBox3d box;
  // the lowest ff per point when several mountings or yaws share it
  std::map<std::array<double, 3>, double> best_per_point;
  for (const Location& l : locations) {
    const std::array<double, 3> k{l.p.x(), l.p.y(), l.p.z()};
    const auto it = best_per_point.find(k);
    if (it == best_per_point.end() || l.ff < it->second) best_per_point[k] = l.ff;
  }
  for (const auto& [k, ff] : best_per_point) {
    const Vector3 p(k[0], k[1], k[2]);
    scene.opaque.add_box(p, Vector3::Constant(0.28 * spacing), rgba(ff_colour(scale.t(ff))));
    box.extend(p);
  }
  // B and W as outlines seen through the robot and the cell
  if (best) add_box_outline(scene, *best, 0.5 * spacing, Rgba{33, 102, 172, 255}, 3.0f);
  if (worst) add_box_outline(scene, *worst, 0.5 * spacing, Rgba{30, 30, 30, 255}, 3.0f);
  return box;
}

// ---------------------------------------------------------------------------------------------

Data make_list() { return Data(Data::type::list); }


}  // namespace

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) | static_cast<unsigned char>(in[i + 2]);
    out += k[v >> 18 & 63];
    out += k[v >> 12 & 63];
    out += k[v >> 6 & 63];
    out += k[v & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned v = static_cast<unsigned char>(in[i]) << 16;
    out += k[v >> 18 & 63];
    out += k[v >> 12 & 63];
    out += "==";
  } else if (i + 2 == in.size()) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8);
    out += k[v >> 18 & 63];
    out += k[v >> 12 & 63];
    out += k[v >> 6 & 63];
    out += '=';
  }
  return out;
}

std::string default_date_line() {
  std::time_t t = std::time(nullptr);
  if (const char* sde = std::getenv("SOURCE_DATE_EPOCH")) {
    char* end = nullptr;
    const long long v = std::strtoll(sde, &end, 10);
    if (end && *end == '\0' && end != sde) t = static_cast<std::time_t>(v);
  }
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return std::string("Report generated ") + buf;
}

namespace {

struct Level {
  bool per_trajectory_views, all_joints;
  std::size_t max_heatmaps, series_points;
};

std::string render_html(const Folder& f, const ReportOptions& o, const Level& level, std::vector<std::string>& left_out, std::size_t& images) {
  const Json& R = f.results;
  Data d;
  const std::string study = R["study"].str();
  d.set("study", study);
  d.set("css", std::string(embedded::report_css));
  d.set("date_line", o.date_line.empty() ? default_date_line() : o.date_line);
  const Json& robot = R["robot"];
  d.set("robot_name", robot["name"].str());
  d.set("robot_urdf", robot["urdf"].str());
  d.set("robot_hash", robot["urdf_hash"].str());
  d.set("robot_tip", robot["tip"].str());
  const Json& grid = R["grid"];
  const double spacing = grid["spacing_m"].number();
  const long candidates = grid["candidates"].integer();
  d.set("candidates", std::to_string(candidates));
  const std::vector<Json>& trajectories = R["trajectories"].elements();
  d.set("trajectory_count", std::to_string(trajectories.size()));
  std::vector<std::string> names;
  for (const Json& t : trajectories) names.push_back(t["name"].str());

  // --- run metadata
  if (f.has_run) {
    d.set("version", f.run["version"].str());
    d.set("git_revision", f.run["git_revision"].str());
    d.set("threads", std::to_string(f.run["threads"].integer()));
    d.set("command_line", f.run["command_line"].str());
    const Json& sec = f.run["seconds"];
    // the search's time only: run.json's total also counts this report, written after it
    d.set("run_seconds", fmt::format("set-up {:.1f} s, search {:.1f} s", sec["setup"].number(), sec["search"].number()));
    Data diags = make_list();
    bool any = false;
    if (const Json* list = f.run.find("diagnostics"))
      for (const Json& item : list->elements()) {
        Data di;
        di.set("severity", item["severity"].str());
        di.set("text", item["text"].str());
        diags.push_back(di);
        any = true;
      }
    d.set("diagnostics", diags);
    d.set("has_warnings", any);
  } else {
    d.set("version", "?");
    d.set("git_revision", "?");
    d.set("threads", "?");
    d.set("command_line", "(run.json missing)");
    d.set("run_seconds", "?");
    d.set("has_warnings", false);
  }

  // --- summary and the task
  const Json& task = R["task"];
  const bool task_ok = !task["best"].is_null();
  if (task_ok) {
    const Json& b = task["best"];
    const Vector3 p = vec3(b["position_m"]);
    Data tb;
    tb.set("x", fpos(p.x()));
    tb.set("y", fpos(p.y()));
    tb.set("z", fpos(p.z()));
    tb.set("mounting", b["mounting"].str());
    tb.set("yaw_deg", deg(b["yaw_rad"].number()));
    tb.set("ff", fnum(b["ff"].number()));
    tb.set("task_valid", std::to_string(task["valid"].integer()));
    tb.set("imp_AB", fpct(task["imp_AB_pct"].number_or(NAN)));
    tb.set("imp_WB", fpct(task["imp_WB_pct"].number_or(NAN)));
    tb.set("ff_mean", fnum(task["ff_mean"].number_or(NAN)));
    tb.set("ff_worst", task["worst"].is_null() ? "n/a" : fnum(task["worst"]["ff"].number()));
    if (const Json* imp = task.find("imp_reference_pct"); imp && !imp->is_null()) tb.set("imp_reference", fpct(imp->number()));
    // each trajectory's branch at the task's location, from candidates.csv
    const long c = b["candidate"].integer();
    std::string branches;
    const io::TextCsvTable& t = f.candidates;
    const std::size_t ct = t.require_column("trajectory"), cc = t.require_column("candidate"), cb = t.require_column("branch");
    for (std::size_t i = 0; i < t.row_count(); ++i) {
      const io::TextCsvTable::Row r = t.row(i);
      if (static_cast<long>(to_double(r[cc], t, i)) == c)
        branches += fmt::format("{}{} {}", branches.empty() ? "" : ", ", r[ct], r[cb]);
    }
    tb.set("branches", branches.empty() ? std::string("n/a") : branches);
    tb.set("robustness", robustness_text(task));
    d.set("task_best", tb);
  } else {
    d.set("task_best", false);
    d.set("task_none", "Reasons (the first trajectory that rejects a location): " + rejection_text(task["rejections"]) +
                           ". Widen the search region, relax the checks that reject most, or review the path.");
  }

  // the plain-language conclusion
  {
    std::string s;
    if (task_ok) {
      const Json& b = task["best"];
      const std::vector<double> w = b["w"].numbers();
      const std::size_t worn = static_cast<std::size_t>(std::max_element(w.begin(), w.end()) - w.begin());
      const Json& joints = robot["joints"];
      s = fmt::format("Mounting the {} at ({}, {}, {}) m cuts its joint wear over the whole task by {} % against an average valid "
                      "location of the searched region and by {} % against the worst. The most-worn joint there is joint {} ({}), with w = {} s.",
                      robot["name"].str(), fpos(vec3(b["position_m"]).x()), fpos(vec3(b["position_m"]).y()), fpos(vec3(b["position_m"]).z()),
                      fpct(task["imp_AB_pct"].number_or(NAN)), fpct(task["imp_WB_pct"].number_or(NAN)), worn + 1,
                      worn < joints.size() ? joints[worn]["name"].str() : std::string("?"), fnum(w[worn]));
      if (const Json* imp = task.find("imp_reference_pct"); imp && !imp->is_null())
        s += fmt::format(" Against the proposed reference location it saves {} % of the wear.", fpct(imp->number()));
      const Json& rob = task["robustness"];
      if (rob["neighbours"].integer() > 0 && rob["invalid_neighbours"].integer() > 0)
        s += fmt::format(" {} of its {} grid neighbours are not valid: leave margin when placing the robot, or check the neighbours' reasons.",
                         rob["invalid_neighbours"].integer(), rob["neighbours"].integer());
      else if (rob["neighbours"].integer() > 0)
        s += " Every grid neighbour is valid too, so a placement error of one grid step keeps the robot able to follow the path.";
    } else {
      s = "No location of the searched region lets the robot follow every trajectory; see the rejection reasons per trajectory below.";
    }
    long failing = 0;
    for (const Json& t : trajectories)
      if (t["best"].is_null()) ++failing;
    if (failing) s += fmt::format(" {} trajectory(ies) have no valid location at all.", failing);
    d.set("conclusion", s);
  }

  // --- changes since the last run (changes.json, written by the run that replaced or followed it)
  const fs::path changes_file = fs::path(f.dir) / "changes.json";
  if (fs::exists(changes_file)) {
    const Changes c = read_changes_json(changes_file.string());
    Data ch;
    ch.set("since", c.previous_started_utc.empty() ? std::string("the previous run") : "the run of " + c.previous_started_utc);
    ch.set("threshold", fnum(c.threshold_pct));
    Data items = make_list();
    for (const Change& item : c.items) {
      Data it;
      it.set("subject", item.subject);
      it.set("what", item.what);
      it.set("counts", item.counts);
      items.push_back(it);
    }
    ch.set("items", items);
    ch.set("none", c.items.empty());
    d.set("changes", ch);
  } else {
    d.set("changes", false);
  }

  // --- per trajectory rows
  Data rows = make_list();
  std::vector<BoxSeries> boxes;
  for (const Json& t : trajectories) {
    Data row;
    row.set("name", t["name"].str());
    row.set("speed", fnum(t["speed_m_s"].number()));
    row.set("weight", fnum(t["weight"].number()));
    row.set("valid", std::to_string(t["valid"].integer()));
    row.set("path", t["path"].str() + (t.has("path_hash") ? " (" + t["path_hash"].str() + ")" : std::string()));
    row.set("length", fnum(t["length_m"].number()));
    row.set("duration", fnum(t["duration_s"].number()));
    row.set("samples", std::to_string(t["samples"].integer()));
    row.set("dt", fnum(t["dt_s"].number()));
    row.set("rejection_text", rejection_text(t["rejections"]));
    const bool ok = !t["best"].is_null();
    row.set("has_best", ok);
    if (ok) {
      const Json& b = t["best"];
      const Vector3 p = vec3(b["position_m"]);
      row.set("bx", fpos(p.x()));
      row.set("by", fpos(p.y()));
      row.set("bz", fpos(p.z()));
      row.set("bmounting", b["mounting"].str());
      row.set("byaw", deg(b["yaw_rad"].number()));
      row.set("bbranch", b["branch"].str());
      row.set("ff_best", fnum(b["ff"].number()));
      row.set("ff_worst", fnum(t["worst"]["ff"].number()));
      row.set("ff_mean", fnum(t["ff_mean"].number()));
      row.set("imp_AB", fpct(t["imp_AB_pct"].number()));
      row.set("imp_WB", fpct(t["imp_WB_pct"].number()));
    } else {
      for (const char* k : {"ff_best", "ff_worst", "ff_mean", "imp_AB", "imp_WB"}) row.set(k, "n/a");
    }
    std::string ref = "none given";
    if (const Json* r = t.find("reference"); r && !r->is_null()) {
      if ((*r)["status"].str() == "valid")
        ref = fmt::format("ff {}{}", fnum((*r)["ff"].number()),
                          t.has("imp_reference_pct") && !t["imp_reference_pct"].is_null() ? fmt::format(", B saves {} %", fpct(t["imp_reference_pct"].number())) : "");
      else
        ref = fmt::format("not valid: {} at t = {} s", (*r)["status"].str(), fnum((*r)["first_failing_time_s"].number()));
    }
    row.set("reference", ref);
    row.set("robustness", robustness_text(t));
    rows.push_back(row);
    boxes.push_back({t["name"].str(), t["valid_ff"].numbers()});
  }
  d.set("trajectories", rows);
  {
    Data tr;
    tr.set("valid", std::to_string(task["valid"].integer()));
    tr.set("ff_best", task_ok ? fnum(task["best"]["ff"].number()) : "n/a");
    tr.set("ff_worst", task_ok ? fnum(task["worst"]["ff"].number()) : "n/a");
    tr.set("ff_mean", task_ok ? fnum(task["ff_mean"].number()) : "n/a");
    tr.set("imp_AB", task_ok ? fpct(task["imp_AB_pct"].number()) : "n/a");
    tr.set("imp_WB", task_ok ? fpct(task["imp_WB_pct"].number()) : "n/a");
    tr.set("rejection_text", rejection_text(task["rejections"]));
    d.set("task_row", tr);
  }
  d.set("box_plot", box_plot_svg(boxes, "ff (s)", "ff over the valid locations of each trajectory"));

  // --- 3-D views
  const std::vector<Location> task_locs = task_locations(f);
  Data views = make_list();
  std::vector<double> task_ff;
  for (const Location& l : task_locs) task_ff.push_back(l.ff);
  const ColourScale scale = colour_scale(task_ff);
  d.set("ff_legend", colour_legend_svg(scale.lo, scale.hi, "task ff (s) of a valid location", scale.top_open));
  d.set("marker_legend", category_legend_svg({{"best location B (task)", "#2166ac", 1}, {"worst location W (task)", "#1e1e1e", 1},
                                              {"tool path", "#08306b", static_cast<long>(trajectories.size())}},
                                             "markers (count)"));
  const RobotPose task_robot = robot_pose(f, "task best");
  if (!f.has_scene) {
    d.set("no_views", "scene.json is missing from the folder: rerun the study to get the 3-D views.");
  } else if (task_locs.empty()) {
    d.set("no_views", "No location is valid for every trajectory: only the rejection view is drawn.");
  }
  d.set("views_intro",
        fmt::format("One cube per location valid for every trajectory ({}), coloured by its task ff; the robot stands at B in the start pose "
                    "of {}; fixed obstacles are drawn translucent so that they do not hide the grid; mounts that follow the base are drawn at B.",
                    task_locs.size(), names.empty() ? std::string("-") : names.front()));
  std::optional<Vector3> task_b, task_w;
  if (task_ok) task_b = vec3(task["best"]["position_m"]);
  if (task_ok && !task["worst"].is_null()) task_w = vec3(task["worst"]["position_m"]);
  if (f.has_scene) {
    Scene3d scene;
    const Eigen::AlignedBox3d grid_box = add_grid(task_locs, scale, spacing, task_b, task_w, scene);
    add_cell(f, task_robot, grid_box, scene);
    add_paths(f, scene);
    add_robot(task_robot, scene);
    Eigen::AlignedBox3d fit = grid_box;
    for (const Polyline& l : scene.lines)
      for (const Vector3& p : l.points) fit.extend(p);
    for (const auto& [ends, rt] : task_robot.capsules) {
      fit.extend(ends.first);
      fit.extend(ends.second);
    }
    fit.extend(fit.min() - Vector3::Constant(spacing));
    fit.extend(fit.max() + Vector3::Constant(spacing));
    if (!task_locs.empty()) {
      views.push_back(view_data(scene, kIsometric, fit, o, "Isometric view: valid locations by task ff, the robot at B, the paths in dark blue.", images));
      views.push_back(view_data(scene, kTop, fit, o, "Top view (x to the right, y up).", images));
      views.push_back(view_data(scene, kFront, fit, o, "Front view (from -y: x to the right, z up).", images));
    }
    // rejected locations by reason
    std::map<std::string, long> counts;
    long screened = 0;
    const std::vector<RejectedPoint> rejected = task_rejections(f, names, counts, screened);
    Scene3d rscene;
    Eigen::AlignedBox3d rbox;
    // cut away the half nearer the viewer (y below B's), so that the reasons inside the volume show
    const double cut_y = task_b ? task_b->y() - 1e-9 : -INFINITY;
    for (const RejectedPoint& r : rejected) {
      if (r.p.y() < cut_y) continue;
      // out of reach: small and faint, so that the reasons near the path stay visible
      if (r.reason == "unreachable")
        rscene.translucent.add_box(r.p, Vector3::Constant(0.12 * spacing), rgba(reason_colour(r.reason), 50));
      else
        rscene.opaque.add_box(r.p, Vector3::Constant(0.22 * spacing), rgba(reason_colour(r.reason)));
      rbox.extend(r.p);
    }
    add_cell(f, RobotPose{}, rbox, rscene);  // no robot: no mount that follows one
    add_paths(f, rscene);
    if (!rbox.isEmpty()) {
      Data v = view_data(rscene, kIsometric, rbox, o,
                         fmt::format("Locations by the reason that rejects them for the task (the first trajectory that fails there){}; {} "
                                     "candidates that the reach screen rejected for every trajectory are not drawn.",
                                     task_b ? fmt::format(", cut away in front of the plane y = {} m through B", fpos(task_b->y())) : std::string(),
                                     screened),
                         images);
      std::vector<LegendItem> items;
      for (const char* reason : {"valid", "unreachable", "position limit", "jump", "speed limit", "singularity", "collision", "torque limit"})
        if (counts.count(reason)) items.push_back({reason, reason_colour(reason).hex(), counts[reason]});
      v.set("reason_legend", category_legend_svg(items, "reason (locations)"));
      views.push_back(v);
    }
    if (level.per_trajectory_views) {
      for (const Json& t : trajectories) {
        if (t["best"].is_null()) continue;
        const std::vector<Location> locs = valid_locations(f, t["name"].str());
        std::vector<double> ff;
        for (const Location& l : locs) ff.push_back(l.ff);
        const RobotPose rp = robot_pose(f, "best of " + t["name"].str());
        Scene3d ts;
        const Eigen::AlignedBox3d box = add_grid(locs, colour_scale(ff), spacing, vec3(t["best"]["position_m"]), vec3(t["worst"]["position_m"]), ts);
        add_cell(f, rp, box, ts);
        add_paths(f, ts);
        add_robot(rp, ts);
        const ColourScale cs = colour_scale(ff);
        views.push_back(view_data(ts, kIsometric, box, o,
                                  fmt::format("{}: {} valid locations coloured by its own ff from {} (green) to {} s (red); the robot at its B.",
                                              t["name"].str(), locs.size(), fnum(cs.lo), fnum(cs.hi)),
                                  images));
      }
    } else if (o.per_trajectory_views) {
      left_out.push_back("the 3-D views per trajectory");
    }
  }
  d.set("views", views);

  // --- heat maps of the task's ff per grid height
  {
    std::map<double, std::map<std::pair<double, double>, double>> slices;
    for (const Location& l : task_locs) {
      auto& cell = slices[l.p.z()];
      const auto key = std::make_pair(l.p.x(), l.p.y());
      const auto it = cell.find(key);
      if (it == cell.end() || l.ff < it->second) cell[key] = l.ff;
    }
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (const Location& l : task_locs) {
      x0 = std::min(x0, l.p.x());
      x1 = std::max(x1, l.p.x());
      y0 = std::min(y0, l.p.y());
      y1 = std::max(y1, l.p.y());
    }
    // the slices with the most valid locations when the budget binds; shown in height order
    std::vector<double> heights;
    for (const auto& kv : slices) heights.push_back(kv.first);
    if (heights.size() > level.max_heatmaps) {
      std::stable_sort(heights.begin(), heights.end(), [&](double a, double b) { return slices[a].size() > slices[b].size(); });
      left_out.push_back(fmt::format("{} of {} heat-map slices (the ones with the fewest valid locations)", heights.size() - level.max_heatmaps, heights.size()));
      heights.resize(level.max_heatmaps);
      std::sort(heights.begin(), heights.end());
    }
    Data maps = make_list();
    for (double z : heights) {
      std::vector<HeatCell> cells;
      for (const auto& [xy, ff] : slices[z])
        cells.push_back({xy.first, xy.second, ff, fmt::format("({}, {}, {}) m: ff {} s", fpos(xy.first), fpos(xy.second), fpos(z), fnum(ff))});
      std::vector<HeatMark> marks;
      if (task_b && task_b->z() == z) marks.push_back({task_b->x(), task_b->y(), "B", "#2166ac"});
      if (task_w && task_w->z() == z) marks.push_back({task_w->x(), task_w->y(), "W", "#1e1e1e"});
      Data m;
      m.set("svg", heatmap_svg(cells, spacing, x0, x1, y0, y1, scale.lo, scale.hi,
                               fmt::format("z = {} m: {} valid", fpos(z), cells.size()), marks));
      maps.push_back(m);
    }
    d.set("heatmaps", maps);
    d.set("heat_legend", colour_legend_svg(scale.lo, scale.hi, "task ff (s)", scale.top_open));
    d.set("heatmap_subject", "the task; the best over mountings and yaws at each point");
  }

  // --- wear bars, time series and the five-location table
  Data bars = make_list(), series = make_list(), five = make_list();
  const Json& joints = robot["joints"];
  const std::size_t dof = joints.size();
  for (const Json& t : trajectories) {
    if (t["best"].is_null()) continue;
    const std::string name = t["name"].str();
    const Json& b = t["best"];
    const Json& w = t["worst"];
    std::vector<BarGroup> groups;
    const std::vector<double> wb = b["w"].numbers(), ww = w["w"].numbers();
    for (std::size_t j = 0; j < dof && j < wb.size() && j < ww.size(); ++j) groups.push_back({fmt::format("w{}", j + 1), {wb[j], ww[j]}});
    groups.push_back({"ff", {b["ff"].number(), w["ff"].number()}});
    Data bar;
    bar.set("svg", bar_chart_svg(groups, {"B " + fvec(vec3(b["position_m"]), 3), "W " + fvec(vec3(w["position_m"]), 3)}, "w_j, ff (s)",
                                 name + ": wear per joint at B and W"));
    bar.set("caption", fmt::format("{}: B ff {} s ({}), W ff {} s ({})", name, fnum(b["ff"].number()), b["branch"].str(), fnum(w["ff"].number()),
                                   w["branch"].str()));
    bars.push_back(bar);

    // Figure 8: the most-worn joint at B, or every joint
    const Json& files = t["timeseries"];
    if (files.has("best") && files.has("worst")) {
      const io::CsvTable sb = io::read_numeric_csv((fs::path(f.dir) / files["best"].str()).string());
      const io::CsvTable sw = io::read_numeric_csv((fs::path(f.dir) / files["worst"].str()).string());
      const std::size_t worn = static_cast<std::size_t>(std::max_element(wb.begin(), wb.end()) - wb.begin());
      std::vector<std::size_t> js;
      if (level.all_joints)
        for (std::size_t j = 0; j < dof; ++j) js.push_back(j);
      else
        js.push_back(worn);
      for (std::size_t j : js) {
        Data group;
        group.set("title", fmt::format("{}: joint {} ({}){}", name, j + 1, joints[j]["name"].str(), j == worn ? ", the most worn at B" : ""));
        Data charts = make_list();
        auto column = [&](const io::CsvTable& tab, const std::string& col) {
          std::vector<double> v;
          const std::size_t c = tab.require_column(col);
          for (const auto& row : tab.rows) v.push_back(row[c]);
          return v;
        };
        const std::vector<double> tb_ = column(sb, "t"), tw_ = column(sw, "t");
        for (const auto& [prefix, label] : {std::pair<std::string, std::string>{"qd", "omega (rad/s)"}, {"tau", "tau (N m)"}, {"p", "power tau omega (W)"}}) {
          const std::string col = fmt::format("{}{}", prefix, j + 1);
          Data chart;
          chart.set("svg", line_chart_svg({{"B", tb_, column(sb, col), "#2166ac"}, {"W", tw_, column(sw, col), "#b2182b"}}, "t (s)", label,
                                          fmt::format("{} joint {}: {}", name, j + 1, label), level.series_points));
          charts.push_back(chart);
        }
        group.set("charts", charts);
        series.push_back(group);
      }
    }

    // Table 3
    Data row;
    row.set("name", name);
    Data cells = make_list();
    std::vector<const Json*> locs{&b};
    for (const Json& q : t["quantile_locations"].elements()) locs.push_back(&q);
    locs.push_back(&w);
    const double lo = b["ff"].number(), hi = w["ff"].number();
    for (const Json* l : locs) {
      Data c;
      const double ff = (*l)["ff"].number();
      c.set("value", fnum(ff));
      const Rgb col = ff_colour(hi > lo ? (ff - lo) / (hi - lo) : 0.0);
      // a light tint of the scale colour keeps the numbers readable
      c.set("colour", Rgb{static_cast<unsigned char>((col.r + 2 * 255) / 3), static_cast<unsigned char>((col.g + 2 * 255) / 3),
                          static_cast<unsigned char>((col.b + 2 * 255) / 3)}
                          .hex());
      c.set("title", fmt::format("{} m, {}, branch {}", fvec(vec3((*l)["position_m"]), 3), (*l)["mounting"].str(), (*l)["branch"].str()));
      cells.push_back(c);
    }
    row.set("cells", cells);
    five.push_back(row);
  }
  if (o.all_joints && !level.all_joints) left_out.push_back("the time series of every joint (only the most-worn joint is shown)");
  d.set("wear_bars", bars);
  d.set("series", series);
  d.set("five", five);

  // --- inputs
  {
    const Json& tool = robot["tool"];
    d.set("tool", fmt::format("TCP {} m in tool0, mass {} kg, {} collision capsules", fvec(vec3(tool["tcp_xyz_m"])), fnum(tool["mass_kg"].number()),
                              tool["capsules"].integer()));
    d.set("gravity", fvec(vec3(R["gravity"])));
    std::string mountings, yaws;
    for (const Json& m : grid["mountings"].elements()) mountings += (mountings.empty() ? "" : ", ") + m.str();
    for (double y : grid["yaw_rad"].numbers()) yaws += (yaws.empty() ? "" : ", ") + deg(y);
    d.set("grid", fmt::format("spacing {} m from anchor {} m; region {} to {} m{}; {} points ({} excluded); mountings {}; yaw {} deg; {} candidates; "
                              "branches: {}",
                              fnum(spacing), fvec(vec3(grid["anchor_m"])), fvec(vec3(grid["region_min_m"])), fvec(vec3(grid["region_max_m"])),
                              grid["region_is_default"].boolean() ? " (default: the paths' box grown by the reach)" : "",
                              grid["points"].integer(), grid["excluded_points"].integer(), mountings, yaws, candidates, grid["branches"].str()));
    const Json& sim = R["simulation"];
    d.set("simulation", fmt::format("dt {} s (the speeds of one path share its slowest one's arc lengths); exact dynamics at most {} samples "
                                    "apart, either side of breakpoints and 5 to a smooth stretch, cubic between, wear by the trapezoid rule over every sample; "
                                    "position limits {}, speed limits {}, singularity {}, collisions {}, torque limits {}",
                                    fnum(sim["dt_s"].number()), sim["dynamics_every"].integer(), sim["position_limits"].boolean() ? "on" : "off",
                                    sim["speed_limits"].boolean() ? "on" : "off",
                                    sim["singularity_threshold"].number() > 0 ? "below " + fnum(sim["singularity_threshold"].number()) : std::string("off"),
                                    sim["collisions"].boolean() ? "on" : "off", sim["torque_limits"].boolean() ? "on" : "off"));
    Data jl = make_list();
    for (const Json& j : joints.elements()) {
      Data row;
      row.set("name", j["name"].str());
      row.set("tau", fnum(j["tau_max"].number()));
      row.set("omega", fnum(j["omega_max"].number()));
      row.set("q", j["q_min"].is_null() && j["q_max"].is_null() ? std::string("continuous (no limit)")
                                                                  : fmt::format("[{}, {}]", fnum(j["q_min"].number_or(-INFINITY)), fnum(j["q_max"].number_or(INFINITY))));
      jl.push_back(row);
    }
    d.set("joints", jl);
    Data objs = make_list();
    for (const Json& c : R["cell"].elements()) {
      Data row;
      row.set("name", c["name"].str());
      row.set("role", c["role"].str() + (c["follows_base"].boolean() ? ", follows the base" : ""));
      row.set("shape", c["shape"].str());
      row.set("file", c.has("file") ? c["file"].str() + " (" + c["file_hash"].str() + ")" : std::string("-"));
      row.set("scale", c.has("scale") ? c["scale"].str() : std::string("-"));
      row.set("triangles", c.has("triangles") ? std::to_string(c["triangles"].integer()) : std::string("-"));
      row.set("bounds", c.has("bounds_min_m") && !c["bounds_min_m"].is_null() ? fvec(vec3(c["bounds_min_m"]), 3) + " to " + fvec(vec3(c["bounds_max_m"]), 3)
                                                                             : std::string("-"));
      objs.push_back(row);
    }
    d.set("objects", objs);
  }
  d.set("budget_mb", fnum(static_cast<double>(o.size_budget) / (1 << 20), 3));
  if (level.series_points < 1200) left_out.push_back(fmt::format("time series thinned to {} points per line (peaks kept)", level.series_points));
  std::string lo_text;
  for (const std::string& s : left_out) lo_text += (lo_text.empty() ? "" : "; ") + s;
  d.set("left_out_any", !left_out.empty());
  d.set("left_out", lo_text);

  kainjow::mustache::mustache tmpl{std::string(embedded::report_template)};
  if (!tmpl.is_valid()) throw Error(ExitCode::kUnexpected, "the report template does not parse: " + tmpl.error_message());
  std::string html = tmpl.render(d);
  if (!tmpl.is_valid()) throw Error(ExitCode::kUnexpected, "the report template failed to render: " + tmpl.error_message());
  return html;
}

}  // namespace

Report build_report(const std::string& dir, const ReportOptions& o) {
  const Folder f = load_folder(dir);
  // the largest report first; then parts left out, least useful first, until it fits the budget
  const std::vector<Level> levels = {{o.per_trajectory_views, o.all_joints, 1000, 1200}, {false, o.all_joints, 1000, 1200},
                                     {false, false, 1000, 1200},                          {false, false, 12, 600},
                                     {false, false, 6, 300}};
  Report r;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    std::vector<std::string> left_out;
    std::size_t images = 0;
    std::string html = render_html(f, o, levels[i], left_out, images);
    if (html.size() <= o.size_budget || i + 1 == levels.size()) {
      r.html = std::move(html);
      r.left_out = left_out;
      r.images = images;
      break;
    }
  }
  return r;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  const fs::path tmp = target.parent_path() / fmt::format(".{}.tmp-{}", target.filename().string(), static_cast<long>(getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      fs::remove(tmp, ec);
      throw OutputError(fmt::format("cannot write '{}': check the folder's permissions and free space", tmp.string()));
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw OutputError(fmt::format("cannot replace '{}': {} (check the folder's permissions)", target.string(), ec.message()));
  }
}

void print_pdf(const std::string& html_file, const std::string& pdf_file) {
  std::string browser;
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"})
    for (const char* dir : {"/usr/bin", "/usr/local/bin", "/snap/bin"})
      if (browser.empty() && access((fs::path(dir) / name).c_str(), X_OK) == 0) browser = (fs::path(dir) / name).string();
  if (browser.empty())
    throw InputError("--pdf needs Chromium, which is not installed", "install it (Debian: apt install chromium) or leave out --pdf; index.html is written");
  char dir_template[] = "/tmp/wearplace-chromium-XXXXXX";
  const char* profile = mkdtemp(dir_template);
  if (!profile) throw OutputError("cannot make a temporary profile folder for Chromium");
  const std::string url = "file://" + fs::absolute(html_file).string();
  const std::vector<std::string> args = {browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking", "--no-first-run",
                                         "--user-data-dir=" + std::string(profile), "--no-pdf-header-footer", "--print-to-pdf=" + fs::absolute(pdf_file).string(), url};
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(nullptr);  // else the child would write the parent's buffered output a second time
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    if (null < 0 || dup2(null, 1) < 0 || dup2(null, 2) < 0) _exit(127);
    execv(browser.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  if (pid > 0) waitpid(pid, &status, 0);
  std::error_code ec;
  fs::remove_all(profile, ec);
  if (pid < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(pdf_file) || fs::file_size(pdf_file) == 0)
    throw OutputError(fmt::format("Chromium ({}) could not print '{}' to PDF; index.html is written: open it and print from a browser", browser, html_file));
}

}  // namespace wearplace::report
