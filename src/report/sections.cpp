#include "report/sections.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "core/text.hpp"
#include "report/changes.hpp"
#include "report/charts.hpp"
#include "report/svg.hpp"

namespace wearplace::embedded {
extern const char report_css[];
}  // namespace wearplace::embedded

namespace wearplace::report {

namespace fs = std::filesystem;

namespace {

TaskGrid make_task_grid(const Folder& f) {
  TaskGrid g;
  g.locations = task_locations(f);
  std::vector<double> ff;
  for (const Location& l : g.locations) ff.push_back(l.ff);
  g.scale = colour_scale(ff);
  const Json& task = f.results["task"];
  if (!task["best"].is_null()) g.best = vec3(task["best"]["position_m"]);
  if (!task["best"].is_null() && !task["worst"].is_null()) g.worst = vec3(task["worst"]["position_m"]);
  if (!task["best"].is_null() && task["best"].has("refined")) g.refined = vec3(task["best"]["refined"]["position_m"]);
  return g;
}

}  // namespace

ReportSections::ReportSections(const Folder& f, const ReportOptions& o)
    : f_(f),
      o_(o),
      R_(f.results),
      robot_(R_["robot"]),
      grid_(R_["grid"]),
      task_(R_["task"]),
      trajectories_(R_["trajectories"].elements()),
      task_ok_(!task_["best"].is_null()),
      spacing_(grid_["spacing_m"].number()),
      candidates_(grid_["candidates"].integer()),
      task_grid_(make_task_grid(f)),
      rendered_(render_views(f, task_grid_, o)) {
  for (const Json& t : trajectories_) {
    names_.push_back(t["name"].str());
    // the time series of B and W, read once for every level of the size budget
    const Json& files = t["timeseries"];
    if (!t["best"].is_null() && files.has("best") && files.has("worst"))
      series_.emplace(names_.back(), std::make_pair(io::read_numeric_csv((fs::path(f.dir) / files["best"].str()).string()),
                                                    io::read_numeric_csv((fs::path(f.dir) / files["worst"].str()).string())));
  }
}

Data ReportSections::fixed() const {
  Data d;
  header(d);
  run_metadata(d);
  summary(d);
  conclusion(d);
  changes(d);
  trajectory_table(d);
  wear_bars(d);
  five_locations(d);
  measured(d);
  inputs(d);
  return d;
}

void ReportSections::add_sized(Data& d, const Level& level, std::vector<std::string>& left_out, std::size_t& images) const {
  views(d, level, left_out, images);
  heat_maps(d, level, left_out);
  time_series(d, level, left_out);
  d.set("budget_mb", fnum(static_cast<double>(o_.size_budget) / (1 << 20), 3));
  if (level.series_points < 1200) left_out.push_back(fmt::format("time series thinned to {} points per line (peaks kept)", level.series_points));
  std::string lo_text;
  for (const std::string& s : left_out) lo_text += (lo_text.empty() ? "" : "; ") + s;
  d.set("left_out_any", !left_out.empty());
  d.set("left_out", lo_text);
}

void ReportSections::header(Data& d) const {
  d.set("study", R_["study"].str());
  d.set("css", std::string(embedded::report_css));
  d.set("date_line", o_.date_line.empty() ? default_date_line() : o_.date_line);
  d.set("robot_name", robot_["name"].str());
  d.set("robot_urdf", robot_["urdf"].str());
  d.set("robot_hash", robot_["urdf_hash"].str());
  d.set("robot_tip", robot_["tip"].str());
  // (results.json has robot.criterion only when the motor's torque is scored)
  d.set("motor_torque", robot_.has("criterion") && robot_["criterion"]["torque"].str() == "motor");
  d.set("candidates", std::to_string(candidates_));
  d.set("trajectory_count", std::to_string(trajectories_.size()));
}

// the run: version, threads, command line, time, and the diagnostics of loading
void ReportSections::run_metadata(Data& d) const {
  if (f_.has_run) {
    d.set("version", f_.run["version"].str());
    d.set("git_revision", f_.run["git_revision"].str());
    d.set("threads", count_of(f_.run["threads"].integer(), "thread"));
    d.set("command_line", f_.run["command_line"].str());
    const Json& sec = f_.run["seconds"];
    // the search's time only: run.json's total also counts this report, written after it
    d.set("run_seconds", fmt::format("set-up {:.1f} s, search {:.1f} s", sec["setup"].number(), sec["search"].number()));
    Data diags = make_list();
    bool any = false;
    if (const Json* list = f_.run.find("diagnostics"))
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
    d.set("threads", "? threads");
    d.set("command_line", "(run.json missing)");
    d.set("run_seconds", "?");
    d.set("has_warnings", false);
  }
}

// the recommended location for the whole task
void ReportSections::summary(Data& d) const {
  if (task_ok_) {
    const Json& b = task_["best"];
    const Vector3 p = vec3(b["position_m"]);
    Data tb;
    tb.set("x", fpos(p.x()));
    tb.set("y", fpos(p.y()));
    tb.set("z", fpos(p.z()));
    tb.set("mounting", b["mounting"].str());
    tb.set("yaw_deg", deg(b["yaw_rad"].number()));
    tb.set("ff", fnum(b["ff"].number()));
    tb.set("task_valid", std::to_string(task_["valid"].integer()));
    tb.set("imp_AB", fpct(task_["imp_AB_pct"].number_or(NAN)));
    tb.set("imp_WB", fpct(task_["imp_WB_pct"].number_or(NAN)));
    tb.set("ff_mean", fnum(task_["ff_mean"].number_or(NAN)));
    tb.set("ff_worst", task_["worst"].is_null() ? "n/a" : fnum(task_["worst"]["ff"].number()));
    if (const Json* imp = task_.find("imp_reference_pct"); imp && !imp->is_null()) tb.set("imp_reference", fpct(imp->number()));
    // each trajectory's branch at the task's location, from candidates.csv
    const long c = b["candidate"].integer();
    std::string branches;
    const io::TextCsvTable& t = f_.candidates;
    const std::size_t ct = t.require_column("trajectory"), cc = t.require_column("candidate"), cb = t.require_column("branch");
    for (std::size_t i = 0; i < t.row_count(); ++i) {
      const io::TextCsvTable::Row r = t.row(i);
      if (static_cast<long>(to_double(r[cc], t, i)) == c)
        branches += fmt::format("{}{} {}", branches.empty() ? "" : ", ", r[ct], r[cb]);
    }
    tb.set("branches", branches.empty() ? std::string("n/a") : branches);
    tb.set("robustness", robustness_text(task_));
    if (b.has("refined")) tb.set("refined", refined_text(b["refined"]));
    d.set("task_best", tb);
  } else {
    d.set("task_best", false);
    d.set("task_none", "Reasons (the first trajectory that rejects a location): " + rejection_text(task_["rejections"]) +
                           ". Widen the search region, relax the checks that reject most, or review the path.");
  }

}

// the plain-language conclusion
void ReportSections::conclusion(Data& d) const {
  std::string s;
  if (task_ok_) {
    const Json& b = task_["best"];
    const std::vector<double> w = b["w"].numbers();
    const std::size_t worn = static_cast<std::size_t>(std::max_element(w.begin(), w.end()) - w.begin());
    const Json& joints = robot_["joints"];
    s = fmt::format("Mounting the {} at ({}, {}, {}) m cuts its joint wear over the whole task by {} % against an average valid "
                    "location of the searched region and by {} % against the worst. The most-worn joint there is joint {} ({}), with w = {} s.",
                    robot_["name"].str(), fpos(vec3(b["position_m"]).x()), fpos(vec3(b["position_m"]).y()), fpos(vec3(b["position_m"]).z()),
                    fpct(task_["imp_AB_pct"].number_or(NAN)), fpct(task_["imp_WB_pct"].number_or(NAN)), worn + 1,
                    worn < joints.size() ? joints[worn]["name"].str() : std::string("?"), fnum(w[worn]));
    if (const Json* imp = task_.find("imp_reference_pct"); imp && !imp->is_null())
      s += fmt::format(" Against the proposed reference location it saves {} % of the wear.", fpct(imp->number()));
    const Json& rob = task_["robustness"];
    if (rob["neighbours"].integer() > 0 && rob["invalid_neighbours"].integer() > 0)
      s += fmt::format(" {} of its {} grid neighbours are not valid: leave margin when placing the robot, or check the neighbours' reasons.",
                       rob["invalid_neighbours"].integer(), rob["neighbours"].integer());
    else if (rob["neighbours"].integer() > 0)
      s += " Every grid neighbour is valid too, so a placement error of one grid step keeps the robot able to follow the path.";
  } else {
    s = "No location of the searched region lets the robot follow every trajectory; see the rejection reasons per trajectory below.";
  }
  long failing = 0;
  for (const Json& t : trajectories_)
    if (t["best"].is_null()) ++failing;
  if (failing) s += fmt::format(" {} trajectory(ies) have no valid location at all.", failing);
  d.set("conclusion", s);
}

// changes since the last run (changes.json, written by the run that replaced or followed it)
void ReportSections::changes(Data& d) const {
  const fs::path changes_file = fs::path(f_.dir) / "changes.json";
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

}

// one row per trajectory, the task's row, and the box plots of ff
void ReportSections::trajectory_table(Data& d) const {
  Data rows = make_list();
  std::vector<BoxSeries> boxes;
  for (const Json& t : trajectories_) {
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
      row.set("bbranch", b.has("roll_rad") ? fmt::format("{}, tool roll {} deg", b["branch"].str(), deg(b["roll_rad"].number())) : b["branch"].str());
      row.set("ff_best", fnum(b["ff"].number()));
      if (b.has("refined")) {
        const Json& r = b["refined"];
        const Vector3 rp = vec3(r["position_m"]);
        row.set("refined", fmt::format("({}, {}, {})", fpos4(rp.x()), fpos4(rp.y()), fpos4(rp.z())));
        row.set("ff_refined", fmt::format("{} ({} %{})", fnum(r["ff"].number()), fpct(-r["improvement_over_grid_pct"].number()),
                                          r["budget_spent"].boolean() ? ", budget spent" : ""));
      } else {
        row.set("refined", "not refined");
        row.set("ff_refined", "n/a");
      }
      row.set("ff_worst", fnum(t["worst"]["ff"].number()));
      row.set("ff_mean", fnum(t["ff_mean"].number()));
      row.set("imp_AB", fpct(t["imp_AB_pct"].number()));
      row.set("imp_WB", fpct(t["imp_WB_pct"].number()));
    } else {
      for (const char* k : {"ff_best", "ff_worst", "ff_mean", "imp_AB", "imp_WB", "refined", "ff_refined"}) row.set(k, "n/a");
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
    tr.set("valid", std::to_string(task_["valid"].integer()));
    tr.set("ff_best", task_ok_ ? fnum(task_["best"]["ff"].number()) : "n/a");
    tr.set("ff_worst", task_ok_ ? fnum(task_["worst"]["ff"].number()) : "n/a");
    tr.set("ff_mean", task_ok_ ? fnum(task_["ff_mean"].number()) : "n/a");
    tr.set("imp_AB", task_ok_ ? fpct(task_["imp_AB_pct"].number()) : "n/a");
    tr.set("imp_WB", task_ok_ ? fpct(task_["imp_WB_pct"].number()) : "n/a");
    tr.set("rejection_text", rejection_text(task_["rejections"]));
    d.set("task_row", tr);
  }
  d.set("box_plot", box_plot_svg(boxes, "ff (s)", "ff over the valid locations of each trajectory"));

}

// the 3-D views (rendered once, in the constructor), the legends and the views' introduction
void ReportSections::views(Data& d, const Level& level, std::vector<std::string>& left_out, std::size_t& images) const {
  const ColourScale& scale = task_grid_.scale;
  d.set("ff_legend", colour_legend_svg(scale.lo, scale.hi, "task ff (s) of a valid location", scale.top_open));
  std::vector<LegendItem> markers{{"best location B (task)", "#2166ac", 1}, {"worst location W (task)", "#1e1e1e", 1}};
  if (task_grid_.refined) markers.push_back({"B refined past the grid, R (task)", "#e66101", 1});
  markers.push_back({"tool path", "#08306b", static_cast<long>(trajectories_.size())});
  d.set("marker_legend", category_legend_svg(markers, "markers (count)"));
  if (!f_.has_scene) {
    d.set("no_views", "scene.json is missing from the folder: rerun the study to get the 3-D views.");
  } else if (task_grid_.locations.empty()) {
    d.set("no_views", "No location is valid for every trajectory: only the rejection view is drawn.");
  }
  d.set("views_intro",
        fmt::format("One cube per location valid for every trajectory ({}), coloured by its task ff; the robot stands at B in the start pose "
                    "of {}; fixed obstacles are drawn translucent so that they do not hide the grid; mounts that follow the base are drawn at B.",
                    task_grid_.locations.size(), names_.empty() ? std::string("-") : names_.front()));
  Data views = make_list();
  for (const Data& v : rendered_.task) views.push_back(v);
  if (f_.has_scene && level.per_trajectory_views) {
    for (const Data& v : rendered_.per_trajectory) views.push_back(v);
  } else if (f_.has_scene && o_.per_trajectory_views) {
    left_out.push_back("the 3-D views per trajectory");
  }
  images += rendered_.task.size() + (level.per_trajectory_views ? rendered_.per_trajectory.size() : 0);
  d.set("views", views);
}

// heat maps of the task's ff per grid height
void ReportSections::heat_maps(Data& d, const Level& level, std::vector<std::string>& left_out) const {
  const std::vector<Location>& task_locs = task_grid_.locations;
  const ColourScale& scale = task_grid_.scale;
  const std::optional<Vector3>& task_b = task_grid_.best;
  const std::optional<Vector3>& task_w = task_grid_.worst;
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
    const std::optional<Vector3>& task_r = task_grid_.refined;  // on the slice it is nearest to
    if (task_r && std::abs(task_r->z() - z) <= 0.5 * spacing_) marks.push_back({task_r->x(), task_r->y(), "R", "#e66101"});
    Data m;
    m.set("svg", heatmap_svg(cells, spacing_, x0, x1, y0, y1, scale.lo, scale.hi,
                             fmt::format("z = {} m: {} valid", fpos(z), cells.size()), marks));
    maps.push_back(m);
  }
  d.set("heatmaps", maps);
  d.set("heat_legend", colour_legend_svg(scale.lo, scale.hi, "task ff (s)", scale.top_open));
  d.set("heatmap_subject", "the task; the best over mountings and yaws at each point");
}

// the wear per joint at B and W of each trajectory
void ReportSections::wear_bars(Data& d) const {
  Data bars = make_list();
  const std::size_t dof = robot_["joints"].size();
  for (const Json& t : trajectories_) {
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

  }
  d.set("wear_bars", bars);
}

// Figure 8: omega, tau and power over time at B and W, of the most-worn joint at B or of every joint
void ReportSections::time_series(Data& d, const Level& level, std::vector<std::string>& left_out) const {
  Data series = make_list();
  const Json& joints = robot_["joints"];
  const std::size_t dof = joints.size();
  for (const Json& t : trajectories_) {
    if (t["best"].is_null()) continue;
    const std::string name = t["name"].str();
    const std::vector<double> wb = t["best"]["w"].numbers();
    // Figure 8: the most-worn joint at B, or every joint
    if (const auto found = series_.find(name); found != series_.end()) {
      const io::CsvTable& sb = found->second.first;
      const io::CsvTable& sw = found->second.second;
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

  }
  if (o_.all_joints && !level.all_joints) left_out.push_back("the time series of every joint (only the most-worn joint is shown)");
  d.set("series", series);
}

// Table 3: ff at B, the locations 1, 2, 3 and W
// The paper's section 4 from comparison.json: Tables 4 and 5 (ff measured, and r = ff_real / ff_sim, per
// trajectory and location), Figure 9, every log's details and its torques against the simulated ones.
void ReportSections::measured(Data& d) const {
  d.set("measured", f_.has_comparison);
  d.set("inputs_number", f_.has_comparison ? "10" : "9");
  if (!f_.has_comparison) return;
  const Json& c = f_.comparison;
  const std::vector<Json>& entries = c["comparisons"].elements();
  const Json& s = c["summary"];
  std::string intro = fmt::format("{} compared with the simulation of {} (comparison.json). r = ff_real / ff_sim: mean {}, "
                                  "standard deviation {} (the paper's UR3: 0.745 and 0.126).",
                                  count_of(static_cast<long>(entries.size()), "recording"), entries.size() == 1 ? "its location" : "their locations", fnum(s["ratio_mean"].number_or(NAN), 3),
                                  fnum(s["ratio_std"].number_or(NAN), 3));
  for (const Json& r : s["rankings"].elements())
    if (r["locations"].integer() >= 2)
      intro += fmt::format(" {}: {} locations, rank correlation {}, {} best, {} worst.", r["trajectory"].str(), r["locations"].integer(),
                           fnum(r["rank_correlation"].number_or(NAN), 3), r["same_best"].boolean() ? "the same" : "another",
                           r["same_worst"].boolean() ? "the same" : "another");
  d.set("measured_intro", intro);
  // the columns: the paper's five locations, then positions given with --at
  std::vector<std::string> columns{"B", "1", "2", "3", "W"};
  const auto label = [](const Json& e) {
    return e["location"].str() == "at" ? fmt::format("({})", fvec(vec3(e["position_m"]), 3)) : e["location"].str();
  };
  for (const Json& e : entries)
    if (std::find(columns.begin(), columns.end(), label(e)) == columns.end()) columns.push_back(label(e));
  Data header = make_list();
  for (const std::string& col : columns) {
    Data h;
    h.set("label", col);
    header.push_back(h);
  }
  d.set("measured_columns", header);
  Data table4 = make_list(), table5 = make_list();
  std::vector<std::string> seen;
  for (const Json& e : entries) {
    const std::string name = e["trajectory"].str();
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) continue;
    seen.push_back(name);
    Data row4, row5, cells4 = make_list(), cells5 = make_list();
    row4.set("name", name);
    row5.set("name", name);
    for (const std::string& col : columns) {
      double real = 0, ratio = 0;
      int n = 0;
      for (const Json& x : entries)
        if (x["trajectory"].str() == name && label(x) == col) real += x["ff_real"].number(), ratio += x["ratio"].number(), ++n;
      Data c4, c5;
      c4.set("value", n ? fnum(real / n) : "");
      c5.set("value", n ? fnum(ratio / n, 3) : "");
      c4.set("title", n > 1 ? fmt::format("the mean of {} logs", n) : "");
      c5.set("title", n > 1 ? fmt::format("the mean of {} logs", n) : "");
      // Table 5's shading: white at the ideal r = 1 to red at 0.5 (or 1.5) and beyond
      const double t = n ? std::min(1.0, std::abs(ratio / n - 1) / 0.5) : 0.0;
      const auto fade = [t](int to) { return static_cast<unsigned char>(255 + (to - 255) * t); };
      c5.set("colour", Rgb{255, fade(120), fade(120)}.hex());
      cells4.push_back(c4);
      cells5.push_back(c5);
    }
    row4.set("cells", cells4);
    row5.set("cells", cells5);
    table4.push_back(row4);
    table5.push_back(row5);
  }
  d.set("table4", table4);
  d.set("table5", table5);
  std::vector<MeasuredBar> bars;
  Data rows = make_list(), torque = make_list();
  const std::size_t kMaxTorquePlots = 10;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Json& e = entries[i];
    bars.push_back({e["trajectory"].str() + " " + label(e), e["ff_sim"].number(), e["ff_real"].number()});
    Data row;
    row.set("trajectory", e["trajectory"].str());
    row.set("location", label(e));
    row.set("position", fvec(vec3(e["position_m"]), 4));
    row.set("branch", e["branch"].str());
    row.set("log", e["log"].str());
    row.set("runs", fmt::format("{}{}", e["runs"].size(), e["runs_detected"].boolean() ? "" : " (given)"));
    row.set("shift", fmt::format("{:.3f}", e["time_shift_s"].number()));
    row.set("ff_sim", fnum(e["ff_sim"].number()));
    row.set("ff_real", fnum(e["ff_real"].number()));
    row.set("ratio", fnum(e["ratio"].number(), 3));
    const std::vector<double> err = e["rms_tau_error_Nm"].numbers();
    row.set("tau_error", err.empty() ? "" : fnum(*std::max_element(err.begin(), err.end()), 3));
    row.set("q_rms", fnum(e["q_rms_rad"].number(), 3));
    const Json& st = e["settings"];
    row.set("settings", fmt::format("{}; g {} m/s² (the controller's {}); payload {} kg", st["log_columns"].str(),
                                    fnum(vec3(st["simulation_gravity_m_s2"]).norm()), fnum(st["controller_gravity_m_s2"].number()),
                                    fnum(st["payload_mass_kg"].number())));
    std::string warnings;
    for (const Json& w : e["warnings"].elements()) warnings += (warnings.empty() ? "" : "; ") + w.str();
    row.set("warnings", warnings);
    row.set("bad", !e["same_location"].boolean());
    rows.push_back(row);
    const std::string file = (std::filesystem::path(f_.dir) / e["series"].str()).string();
    if (i >= kMaxTorquePlots || !std::filesystem::exists(file)) continue;
    const io::CsvTable series = io::read_numeric_csv(file);
    const auto column = [&](const std::string& name) {
      std::vector<double> v;
      const std::size_t k = series.require_column(name);
      for (const auto& r : series.rows) v.push_back(r[k]);
      return v;
    };
    const std::vector<double> t = column("t");
    Data group, charts = make_list();
    group.set("title", fmt::format("{} at {}: torques of the first run, simulated and measured ({})", e["trajectory"].str(), label(e), e["log"].str()));
    for (std::size_t j = 1; series.column(fmt::format("tau_sim{}", j)) >= 0; ++j) {
      Data chart;
      chart.set("svg", line_chart_svg({{"simulated", t, column(fmt::format("tau_sim{}", j)), "#2c7fb8"},
                                       {"measured", t, column(fmt::format("tau_real{}", j)), "#d95f0e"}},
                                      "t (s)", fmt::format("joint {}: tau (N m)", j), fmt::format("{} {}: joint {} torque", e["trajectory"].str(), label(e), j),
                                      400));
      charts.push_back(chart);
    }
    group.set("charts", charts);
    torque.push_back(group);
  }
  d.set("measured_rows", rows);
  d.set("figure9", measured_bars_svg(bars, "ff simulated and measured, and their ratio r (Figure 9)"));
  d.set("measured_torques", torque);
  d.set("measured_torques_cut", entries.size() > kMaxTorquePlots ? fmt::format("Torque plots of the first {} recordings only.", kMaxTorquePlots) : "");
}

void ReportSections::five_locations(Data& d) const {
  Data five = make_list();
  for (const Json& t : trajectories_) {
    if (t["best"].is_null()) continue;
    const std::string name = t["name"].str();
    const Json& b = t["best"];
    const Json& w = t["worst"];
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
  d.set("five", five);
}

// the inputs: tool, gravity, grid, simulation settings, joints and cell objects
void ReportSections::inputs(Data& d) const {
  const Json& tool = robot_["tool"];
  d.set("tool", fmt::format("TCP {} m in tool0, mass {} kg, {} collision capsules", fvec(vec3(tool["tcp_xyz_m"])), fnum(tool["mass_kg"].number()),
                            tool["capsules"].integer()));
  d.set("gravity", fvec(vec3(R_["gravity"])));
  if (robot_.has("redundancy")) {
    const Json& r = robot_["redundancy"];
    std::string values;
    for (const Json& v : r["names"].elements()) values += (values.empty() ? "" : ", ") + v.str();
    d.set("redundancy", fmt::format("a 7-axis arm: joint {} ({}) held along the whole path at each of {}{}, each value an arm of 6 joints; "
                                    "branch names start with it (j{}=VALUE/); the held joint's w is 0",
                                    r["joint"].integer(), r["free_joint"].str(), values, r["unit"].str() == "deg" ? " deg" : "", r["joint"].integer()));
  }
  std::string mountings, yaws;
  for (const Json& m : grid_["mountings"].elements()) mountings += (mountings.empty() ? "" : ", ") + m.str();
  for (double y : grid_["yaw_rad"].numbers()) yaws += (yaws.empty() ? "" : ", ") + deg(y);
  d.set("grid", fmt::format("spacing {} m from anchor {} m; region {} to {} m{}; {} points ({} excluded); mountings {}; yaw {} deg; {} candidates; "
                            "branches: {}",
                            fnum(spacing_), fvec(vec3(grid_["anchor_m"])), fvec(vec3(grid_["region_min_m"])), fvec(vec3(grid_["region_max_m"])),
                            grid_["region_is_default"].boolean() ? " (default: the paths' box grown by the reach)" : "",
                            grid_["points"].integer(), grid_["excluded_points"].integer(), mountings, yaws, candidates_, grid_["branches"].str()));
  const Json& sim = R_["simulation"];
  d.set("simulation", fmt::format("dt {} s (the speeds of one path share its slowest one's arc lengths); exact dynamics at most {} samples "
                                  "apart, either side of breakpoints and 5 to a smooth stretch, cubic between, wear by the trapezoid rule over every sample; "
                                  "position limits {}, speed limits {}, singularity {}, collisions {}, torque limits {}",
                                  fnum(sim["dt_s"].number()), sim["dynamics_every"].integer(), sim["position_limits"].boolean() ? "on" : "off",
                                  sim["speed_limits"].boolean() ? "on" : "off",
                                  sim["singularity_threshold"].number() > 0 ? "below " + fnum(sim["singularity_threshold"].number()) : std::string("off"),
                                  sim["collisions"].boolean() ? "on" : "off", sim["torque_limits"].boolean() ? "on" : "off"));
  Data jl = make_list();
  for (const Json& j : robot_["joints"].elements()) {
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
  for (const Json& c : R_["cell"].elements()) {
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

}  // namespace wearplace::report
