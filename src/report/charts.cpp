#include "report/charts.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "report/svg.hpp"

namespace wearplace::report {

namespace {

double quantile_sorted(const std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  const double h = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(h));
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (h - static_cast<double>(i)) * (v[j] - v[i]);
}

const char* kSeriesColours[] = {"#2c7fb8", "#d95f0e", "#7fbc41", "#984ea3", "#e7298a", "#666666"};

}  // namespace

BoxStats box_stats(std::vector<double> v) {
  BoxStats b;
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  b.n = v.size();
  if (v.empty()) return b;
  std::sort(v.begin(), v.end());
  b.q1 = quantile_sorted(v, 0.25);
  b.median = quantile_sorted(v, 0.5);
  b.q3 = quantile_sorted(v, 0.75);
  b.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  const double iqr = b.q3 - b.q1;
  const double lo = b.q1 - 1.5 * iqr, hi = b.q3 + 1.5 * iqr;
  b.whisker_lo = b.q1;
  b.whisker_hi = b.q3;
  for (double x : v) {
    if (x < lo || x > hi) {
      b.outliers.push_back(x);
    } else {
      b.whisker_lo = std::min(b.whisker_lo, x);
      b.whisker_hi = std::max(b.whisker_hi, x);
    }
  }
  return b;
}

std::string box_plot_svg(const std::vector<BoxSeries>& series, const std::string& y_label, const std::string& title) {
  Axes a;
  a.width = std::max(360.0, 80.0 + 64.0 * static_cast<double>(series.size()));
  a.x0 = 0;
  a.x1 = static_cast<double>(std::max<std::size_t>(series.size(), 1));
  double hi = 0;
  std::vector<BoxStats> stats;
  for (const BoxSeries& s : series) {
    stats.push_back(box_stats(s.values));
    if (stats.back().n) hi = std::max({hi, stats.back().whisker_hi, stats.back().outliers.empty() ? 0.0 : stats.back().outliers.back()});
  }
  a.y0 = 0;
  a.y1 = hi > 0 ? nice_ticks(0, hi * 1.05, 5).back() < hi * 1.05 ? hi * 1.1 : nice_ticks(0, hi * 1.05, 5).back() : 1.0;
  std::string s = svg_open(a.width, a.height, title);
  s += axes_svg(a, "", y_label, false);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const BoxStats& b = stats[i];
    const double cx = a.px(static_cast<double>(i) + 0.5), half = std::min(20.0, 0.3 * (a.px(1) - a.px(0)));
    s += svg_text(cx, a.height - a.bottom + 16, series[i].name, "text-anchor=\"middle\"");
    if (b.n == 0) {
      s += svg_text(cx, a.py(a.y1 * 0.5), "none valid", "text-anchor=\"middle\" transform-origin=\"center\" fill=\"#b00\" font-size=\"10\"");
      continue;
    }
    s += fmt::format("<g class=\"box\"><title>{}: n = {}, median {}, quartiles {} to {}, mean {}, whiskers {} to {}, {} outliers</title>\n",
                     xml_escape(series[i].name), b.n, num(b.median), num(b.q1), num(b.q3), num(b.mean), num(b.whisker_lo), num(b.whisker_hi),
                     b.outliers.size());
    s += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#333\"/>\n", num(cx, 6), num(a.py(b.whisker_lo), 6), num(a.py(b.q1), 6));
    s += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#333\"/>\n", num(cx, 6), num(a.py(b.q3), 6), num(a.py(b.whisker_hi), 6));
    for (double w : {b.whisker_lo, b.whisker_hi})
      s += fmt::format("<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"#333\"/>\n", num(cx - half / 2, 6), num(cx + half / 2, 6), num(a.py(w), 6));
    s += fmt::format("<rect class=\"iqr\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#9ecae1\" stroke=\"#333\"/>\n", num(cx - half, 6),
                     num(a.py(b.q3), 6), num(2 * half, 6), num(std::max(0.5, a.py(b.q1) - a.py(b.q3)), 6));
    s += fmt::format("<line class=\"median\" x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"#08306b\" stroke-width=\"2\"/>\n", num(cx - half, 6),
                     num(cx + half, 6), num(a.py(b.median), 6));
    const double my = a.py(b.mean);
    s += fmt::format("<path class=\"mean\" d=\"M{} {}l4 4l-4 4l-4 -4z\" fill=\"#d95f0e\"/>\n", num(cx, 6), num(my - 4, 6));
    for (double o : b.outliers)
      s += fmt::format("<circle class=\"outlier\" cx=\"{}\" cy=\"{}\" r=\"2\" fill=\"none\" stroke=\"#555\"/>\n", num(cx, 6), num(a.py(o), 6));
    s += "</g>\n";
  }
  s += "</svg>\n";
  return s;
}

std::string bar_chart_svg(const std::vector<BarGroup>& groups, const std::vector<std::string>& names, const std::string& y_label,
                          const std::string& title) {
  Axes a;
  a.width = std::max(420.0, 80.0 + 70.0 * static_cast<double>(groups.size()));
  a.top = 40;
  a.x0 = 0;
  a.x1 = static_cast<double>(std::max<std::size_t>(groups.size(), 1));
  double hi = 0;
  for (const BarGroup& g : groups)
    for (double v : g.values)
      if (std::isfinite(v)) hi = std::max(hi, v);
  a.y0 = 0;
  a.y1 = hi > 0 ? hi * 1.08 : 1.0;
  std::string s = svg_open(a.width, a.height, title);
  s += axes_svg(a, "", y_label, false);
  const double slot = a.px(1) - a.px(0);
  const double bar = 0.8 * slot / static_cast<double>(std::max<std::size_t>(names.size(), 1));
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const double x_start = a.px(static_cast<double>(g)) + 0.1 * slot;
    s += svg_text(a.px(static_cast<double>(g) + 0.5), a.height - a.bottom + 16, groups[g].label, "text-anchor=\"middle\"");
    for (std::size_t k = 0; k < groups[g].values.size() && k < names.size(); ++k) {
      const double v = std::isfinite(groups[g].values[k]) ? groups[g].values[k] : 0.0;
      s += fmt::format("<rect class=\"bar\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"><title>{} {}: {}</title></rect>\n",
                       num(x_start + bar * static_cast<double>(k), 6), num(a.py(v), 6), num(bar * 0.95, 6), num(a.py(0) - a.py(v), 6),
                       kSeriesColours[k % 6], xml_escape(names[k]), xml_escape(groups[g].label), num(v));
    }
  }
  for (std::size_t k = 0; k < names.size(); ++k) {
    const double x = a.left + 8 + 150 * static_cast<double>(k);
    s += fmt::format("<rect x=\"{}\" y=\"12\" width=\"12\" height=\"12\" fill=\"{}\"/>\n", num(x, 6), kSeriesColours[k % 6]);
    s += svg_text(x + 16, 22, names[k]);
  }
  s += "</svg>\n";
  return s;
}

std::string measured_bars_svg(const std::vector<MeasuredBar>& bars, const std::string& title) {
  Axes a;
  a.width = std::max(560.0, 100.0 + 56.0 * static_cast<double>(bars.size()));
  a.top = 40;
  a.right = 56;
  a.x0 = 0;
  a.x1 = static_cast<double>(std::max<std::size_t>(bars.size(), 1));
  double hi = 0, r_hi = 1.2;
  for (const MeasuredBar& b : bars) {
    if (std::isfinite(b.sim)) hi = std::max(hi, b.sim);
    if (std::isfinite(b.real)) hi = std::max(hi, b.real);
    if (b.sim > 0 && std::isfinite(b.real / b.sim)) r_hi = std::max(r_hi, 1.1 * b.real / b.sim);
  }
  a.y0 = 0;
  a.y1 = hi > 0 ? hi * 1.08 : 1.0;
  std::string s = svg_open(a.width, a.height, title);
  s += axes_svg(a, "", "ff (s)", false);
  // the ratio's axis on the right: 0 to r_hi, with the ideal r = 1 dashed
  const auto pr = [&](double r) { return a.py(r / r_hi * a.y1); };
  for (double r : nice_ticks(0, r_hi, 4))
    s += svg_text(a.width - a.right + 6, pr(r) + 4, num(r, 3));
  s += svg_text(a.width - a.right + 6, a.top - 6, "r");
  s += fmt::format("<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"#000\" stroke-dasharray=\"4 3\"/>\n", num(a.left, 6),
                   num(a.width - a.right, 6), num(pr(1.0), 6));
  const double slot = a.px(1) - a.px(0), bar = 0.36 * slot;
  std::string ratio_line;
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const MeasuredBar& b = bars[i];
    const double x = a.px(static_cast<double>(i)) + 0.14 * slot;
    s += svg_text(a.px(static_cast<double>(i) + 0.5), a.height - a.bottom + 16, b.label, "text-anchor=\"middle\"");
    const std::pair<double, const char*> parts[] = {{b.sim, "simulation"}, {b.real, "real robot"}};
    for (std::size_t k = 0; k < 2; ++k) {
      const double v = std::isfinite(parts[k].first) ? parts[k].first : 0.0;
      s += fmt::format("<rect class=\"bar\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"><title>{} {}: ff {}</title></rect>\n",
                       num(x + bar * static_cast<double>(k), 6), num(a.py(v), 6), num(bar * 0.95, 6), num(a.py(0) - a.py(v), 6), kSeriesColours[k],
                       xml_escape(b.label), parts[k].second, num(v));
    }
    const double r = b.sim > 0 ? b.real / b.sim : NAN;
    if (std::isfinite(r)) {
      const double cx = a.px(static_cast<double>(i) + 0.5);
      ratio_line += fmt::format("{}{},{}", ratio_line.empty() ? "" : " ", num(cx, 6), num(pr(r), 6));
      s += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"3.5\" fill=\"#000\"><title>{}: r = {}</title></circle>\n", num(cx, 6), num(pr(r), 6),
                       xml_escape(b.label), num(r, 3));
    }
  }
  if (!ratio_line.empty()) s += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"#000\" stroke-width=\"1.2\"/>\n", ratio_line);
  const char* names[] = {"ff simulated", "ff measured", "r = ff_real / ff_sim"};
  for (std::size_t k = 0; k < 3; ++k) {
    const double x = a.left + 8 + 130 * static_cast<double>(k);
    s += fmt::format("<rect x=\"{}\" y=\"12\" width=\"12\" height=\"12\" fill=\"{}\"/>\n", num(x, 6), k < 2 ? kSeriesColours[k] : "#000");
    s += svg_text(x + 16, 22, names[k]);
  }
  s += "</svg>\n";
  return s;
}

std::string line_chart_svg(const std::vector<Line>& lines, const std::string& x_label, const std::string& y_label, const std::string& title,
                           std::size_t max_points) {
  Axes a;
  a.width = 480;
  a.height = 280;
  a.top = 36;
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const Line& l : lines)
    for (std::size_t i = 0; i < l.x.size() && i < l.y.size(); ++i) {
      x0 = std::min(x0, l.x[i]);
      x1 = std::max(x1, l.x[i]);
      y0 = std::min(y0, l.y[i]);
      y1 = std::max(y1, l.y[i]);
    }
  if (!(x1 > x0)) x0 = 0, x1 = 1;
  if (!(y1 > y0)) y0 = std::isfinite(y0) ? y0 - 1 : -1, y1 = std::isfinite(y1) ? y1 + 1 : 1;
  const double pad = 0.05 * (y1 - y0);
  a.x0 = x0;
  a.x1 = x1;
  a.y0 = y0 - pad;
  a.y1 = y1 + pad;
  std::string s = svg_open(a.width, a.height, title);
  s += axes_svg(a, x_label, y_label);
  if (a.y0 < 0 && a.y1 > 0)
    s += fmt::format("<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"#888\"/>\n", num(a.left, 6), num(a.width - a.right, 6), num(a.py(0), 6));
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const Line& l = lines[k];
    const std::size_t n = std::min(l.x.size(), l.y.size());
    std::vector<std::size_t> keep;
    if (n <= max_points) {
      for (std::size_t i = 0; i < n; ++i) keep.push_back(i);
    } else {
      const std::size_t buckets = max_points / 2;
      for (std::size_t b = 0; b < buckets; ++b) {
        const std::size_t from = b * n / buckets, to = std::max(from + 1, (b + 1) * n / buckets);
        std::size_t lo = from, hi = from;
        for (std::size_t i = from; i < to; ++i) {
          if (l.y[i] < l.y[lo]) lo = i;
          if (l.y[i] > l.y[hi]) hi = i;
        }
        keep.push_back(std::min(lo, hi));
        if (lo != hi) keep.push_back(std::max(lo, hi));
      }
    }
    std::string pts;
    for (std::size_t i : keep) pts += fmt::format("{},{} ", num(a.px(l.x[i]), 6), num(a.py(l.y[i]), 6));
    if (!pts.empty()) pts.pop_back();
    s += fmt::format("<polyline class=\"series\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.2\" points=\"{}\"><title>{}</title></polyline>\n",
                     l.colour.empty() ? kSeriesColours[k % 6] : l.colour, pts, xml_escape(l.name));
    const double lx = a.left + 8 + 120 * static_cast<double>(k);
    s += fmt::format("<line x1=\"{}\" y1=\"18\" x2=\"{}\" y2=\"18\" stroke=\"{}\" stroke-width=\"2\"/>\n", num(lx, 6), num(lx + 16, 6),
                     l.colour.empty() ? kSeriesColours[k % 6] : l.colour);
    s += svg_text(lx + 20, 22, l.name);
  }
  s += "</svg>\n";
  return s;
}

std::string heatmap_svg(const std::vector<HeatCell>& cells, double spacing, double x_min, double x_max, double y_min, double y_max, double lo,
                        double hi, const std::string& title, const std::vector<HeatMark>& marks) {
  // equal scales on x and y: the plot is as wide as its extent needs
  const double span_x = x_max - x_min + spacing, span_y = y_max - y_min + spacing;
  const double scale = std::min(300.0 / std::max(span_x, 1e-9), 300.0 / std::max(span_y, 1e-9));
  Axes a;
  a.left = 56;
  a.right = 12;
  a.top = 26;
  a.bottom = 40;
  a.width = a.left + a.right + span_x * scale;
  a.height = a.top + a.bottom + span_y * scale;
  a.x0 = x_min - spacing / 2;
  a.x1 = x_max + spacing / 2;
  a.y0 = y_min - spacing / 2;
  a.y1 = y_max + spacing / 2;
  std::string s = svg_open(a.width, a.height, title);
  s += svg_text(a.left, 16, title, "class=\"label\"");
  const double side = spacing * scale;
  for (const HeatCell& c : cells) {
    const double t = hi > lo ? (c.value - lo) / (hi - lo) : 0.0;
    s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"><title>{}</title></rect>\n", num(a.px(c.x) - side / 2, 6),
                     num(a.py(c.y) - side / 2, 6), num(side, 6), num(side, 6), ff_colour(t).hex(), xml_escape(c.tooltip));
  }
  for (const HeatMark& m : marks) {
    s += fmt::format("<rect class=\"mark\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2.5\"/>\n",
                     num(a.px(m.x) - side / 2, 6), num(a.py(m.y) - side / 2, 6), num(side, 6), num(side, 6), m.colour);
    s += svg_text(a.px(m.x) + side / 2 + 2, a.py(m.y) - side / 2 + 2, m.label, fmt::format("fill=\"{}\" font-weight=\"bold\"", m.colour));
  }
  s += axes_svg(a, "x (m)", "y (m)");
  s += "</svg>\n";
  return s;
}

std::string colour_legend_svg(double lo, double hi, const std::string& label, bool top_open) {
  const double w = 320, h = 58, L = 14, R = 306;
  std::string s = svg_open(w, h, label);
  s += "<defs><linearGradient id=\"ffscale\">";
  for (int i = 0; i <= 10; ++i) s += fmt::format("<stop offset=\"{}\" stop-color=\"{}\"/>", num(i / 10.0), ff_colour(i / 10.0).hex());
  s += "</linearGradient></defs>\n";
  s += fmt::format("<rect x=\"{}\" y=\"18\" width=\"{}\" height=\"12\" fill=\"url(#ffscale)\" stroke=\"#666\"/>\n", num(L), num(R - L));
  s += svg_text(L, 12, label);
  for (double v : nice_ticks(lo, hi, 4)) {
    const double x = L + (v - lo) / (hi - lo > 0 ? hi - lo : 1) * (R - L);
    s += fmt::format("<line x1=\"{0}\" y1=\"30\" x2=\"{0}\" y2=\"34\" stroke=\"#666\"/>\n", num(x, 6));
    s += svg_text(x, 46, num(v), "text-anchor=\"middle\"");
  }
  if (top_open) s += svg_text(R, 56, "and above", "text-anchor=\"end\" font-size=\"10\"");
  s += "</svg>\n";
  return s;
}

std::string category_legend_svg(const std::vector<LegendItem>& items, const std::string& title) {
  const double w = 320, h = 22 + 18 * static_cast<double>(items.size());
  std::string s = svg_open(w, h, title);
  s += svg_text(4, 14, title);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const double y = 22 + 18 * static_cast<double>(i);
    s += fmt::format("<rect x=\"4\" y=\"{}\" width=\"12\" height=\"12\" fill=\"{}\" stroke=\"#666\"/>\n", num(y), items[i].colour);
    s += svg_text(22, y + 11, fmt::format("{}: {}", items[i].name, items[i].count));
  }
  s += "</svg>\n";
  return s;
}

}  // namespace wearplace::report
