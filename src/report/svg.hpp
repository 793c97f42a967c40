#pragma once
// SVG building blocks of the report's charts: escaping, number formatting, axes with round ticks, and
// the colour scale shared with the 3-D views. Every user string goes through xml_escape.

#include <array>
#include <string>
#include <vector>

namespace wearplace::report {

// &, <, >, " and ' as entities (text and attribute values alike)
std::string xml_escape(const std::string& s);
// a coordinate or value with at most `digits` significant digits, no exponent for usual magnitudes
std::string num(double v, int digits = 4);

// round tick values covering [lo, hi], about `count` of them
std::vector<double> nice_ticks(double lo, double hi, int count = 5);

struct Rgb {
  unsigned char r = 0, g = 0, b = 0;
  std::string hex() const;
};
// the ff scale: green (t = 0, least wear) through yellow to red (t = 1)
Rgb ff_colour(double t);
// distinct colours of the rejection reasons, in the order of to_string(Rejection)
Rgb reason_colour(const std::string& reason);

// A chart area: pixel box of the plot inside an SVG of width x height, with linear x and y scales.
struct Axes {
  double width = 640, height = 360;
  double left = 64, right = 16, top = 28, bottom = 48;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;  // data ranges
  double px(double x) const { return left + (x - x0) / (x1 - x0) * (width - left - right); }
  double py(double y) const { return height - bottom - (y - y0) / (y1 - y0) * (height - top - bottom); }
};

// <svg ...> with a title (tooltip of the whole chart) and an accessible label
std::string svg_open(double width, double height, const std::string& title);
// the frame, grid lines, tick labels and axis labels; x ticks given as (value, label) or automatic
std::string axes_svg(const Axes& a, const std::string& x_label, const std::string& y_label, bool x_ticks = true);
std::string svg_text(double x, double y, const std::string& text, const std::string& attrs = {});

}  // namespace wearplace::report
