#pragma once
// The report's charts as self-contained SVG strings (no script, no external reference): the paper's
// Figure 5 (box plots of ff), Figure 7 (per-joint wear bars), Figure 8 (time series) and the heat-map
// slices of ff over x-y. Pure functions of their data: same data, same bytes.

#include <string>
#include <vector>

namespace wearplace::report {

// Tukey box statistics; quartiles by linear interpolation between order statistics (type 7)
struct BoxStats {
  double q1 = 0, median = 0, q3 = 0, mean = 0, whisker_lo = 0, whisker_hi = 0;
  std::vector<double> outliers;  // beyond 1.5 IQR from the box
  std::size_t n = 0;
};
BoxStats box_stats(std::vector<double> values);

struct BoxSeries {
  std::string name;
  std::vector<double> values;
};
// one box per series; an empty series is drawn as "no valid location"
std::string box_plot_svg(const std::vector<BoxSeries>& series, const std::string& y_label, const std::string& title);

struct BarGroup {
  std::string label;            // "w1" ... "ff"
  std::vector<double> values;   // one per series
};
std::string bar_chart_svg(const std::vector<BarGroup>& groups, const std::vector<std::string>& series_names, const std::string& y_label,
                          const std::string& title);

// The paper's Figure 9: per compared location, ff from the simulation and from the real robot side by
// side, and r = ff_real / ff_sim as black marks on a right-hand axis
struct MeasuredBar {
  std::string label;  // "A1 B"
  double sim = 0, real = 0;
};
std::string measured_bars_svg(const std::vector<MeasuredBar>& bars, const std::string& title);

struct Line {
  std::string name;
  std::vector<double> x, y;
  std::string colour;
};
// lines over a shared x axis; more than `max_points` points per line are thinned by keeping the
// minimum and maximum of each bucket (peaks survive)
std::string line_chart_svg(const std::vector<Line>& lines, const std::string& x_label, const std::string& y_label, const std::string& title,
                           std::size_t max_points = 1200);

struct HeatCell {
  double x = 0, y = 0, value = 0;
  std::string tooltip;
};
struct HeatMark {
  double x = 0, y = 0;
  std::string label, colour;  // drawn as an outlined cell with its label
};
// square cells of side `spacing` centred on (x, y), coloured by (value - lo) / (hi - lo) on the ff
// scale; the extent covers [x_min, x_max] x [y_min, y_max] so that slices of one grid align
std::string heatmap_svg(const std::vector<HeatCell>& cells, double spacing, double x_min, double x_max, double y_min, double y_max, double lo,
                        double hi, const std::string& title, const std::vector<HeatMark>& marks = {});

// a horizontal colour bar from lo to hi with its ticks (the 3-D views' and heat maps' legend)
std::string colour_legend_svg(double lo, double hi, const std::string& label, bool top_open);

// categorical legend: (name, colour hex, count)
struct LegendItem {
  std::string name, colour;
  long count = 0;
};
std::string category_legend_svg(const std::vector<LegendItem>& items, const std::string& title);

}  // namespace wearplace::report
