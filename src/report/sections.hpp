#pragma once
// The report's sections, each filling its part of the template's data. The sections the size budget
// may shrink (views, heat maps, time series) take a Level; the 3-D views are rendered once, when the
// sections are made, and only chosen per level.

#include <cstddef>
#include <map>
#include <utility>
#include <string>
#include <vector>

#include "report/folder.hpp"
#include "report/report.hpp"
#include "report/views.hpp"

namespace wearplace::report {

// how much of the shrinkable sections a report holds
struct Level {
  bool per_trajectory_views, all_joints;
  std::size_t max_heatmaps, series_points;
};

class ReportSections {
 public:
  ReportSections(const Folder& f, const ReportOptions& o);
  // every section that the size budget leaves whole
  Data fixed() const;
  // the shrinkable sections at `level`, and the note of what is left out; images counts the views
  void add_sized(Data& d, const Level& level, std::vector<std::string>& left_out, std::size_t& images) const;

 private:
  void header(Data& d) const;
  void run_metadata(Data& d) const;
  void summary(Data& d) const;
  void conclusion(Data& d) const;
  void changes(Data& d) const;
  void trajectory_table(Data& d) const;
  void views(Data& d, const Level& level, std::vector<std::string>& left_out, std::size_t& images) const;
  void heat_maps(Data& d, const Level& level, std::vector<std::string>& left_out) const;
  void wear_bars(Data& d) const;
  void time_series(Data& d, const Level& level, std::vector<std::string>& left_out) const;
  void five_locations(Data& d) const;
  void measured(Data& d) const;
  void inputs(Data& d) const;

  const Folder& f_;
  const ReportOptions& o_;
  const Json& R_;
  const Json& robot_;
  const Json& grid_;
  const Json& task_;
  const std::vector<Json>& trajectories_;
  bool task_ok_;
  double spacing_;
  long candidates_;
  std::vector<std::string> names_;
  TaskGrid task_grid_;
  RenderedViews rendered_;
  std::map<std::string, std::pair<io::CsvTable, io::CsvTable>> series_;  // per trajectory: B's and W's time series
};

}  // namespace wearplace::report
