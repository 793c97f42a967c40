#include "report/svg.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace wearplace::report {

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string num(double v, int digits) {
  if (!std::isfinite(v)) return "0";
  if (v == 0) return "0";
  std::string s = fmt::format("{:.{}g}", v, digits);
  if (s.find('e') != std::string::npos) s = fmt::format("{:.{}f}", v, std::max(0, digits - 1 - static_cast<int>(std::floor(std::log10(std::abs(v))))));
  if (s == "-0") s = "0";
  return s;
}

std::vector<double> nice_ticks(double lo, double hi, int count) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, count);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> ticks;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return ticks;
}

std::string Rgb::hex() const { return fmt::format("#{:02x}{:02x}{:02x}", r, g, b); }

Rgb ff_colour(double t) {
  t = std::clamp(std::isfinite(t) ? t : 1.0, 0.0, 1.0);
  // green (26, 152, 80) -> yellow (254, 224, 79) -> red (215, 48, 39)
  auto mix = [](double a, double b, double u) { return static_cast<unsigned char>(std::lround(a + (b - a) * u)); };
  if (t < 0.5) {
    const double u = t / 0.5;
    return {mix(26, 254, u), mix(152, 224, u), mix(80, 79, u)};
  }
  const double u = (t - 0.5) / 0.5;
  return {mix(254, 215, u), mix(224, 48, u), mix(79, 39, u)};
}

Rgb reason_colour(const std::string& reason) {
  if (reason == "valid") return {26, 152, 80};
  if (reason == "unreachable") return {189, 189, 189};
  if (reason == "position limit") return {117, 107, 177};
  if (reason == "jump") return {255, 127, 0};
  if (reason == "speed limit") return {49, 130, 189};
  if (reason == "singularity") return {222, 45, 38};
  if (reason == "collision") return {99, 57, 19};
  if (reason == "torque limit") return {231, 41, 138};
  return {0, 0, 0};
}

std::string svg_open(double width, double height, const std::string& title) {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {} {}\" width=\"{}\" height=\"{}\" role=\"img\" aria-label=\"{}\" "
      "font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\"><title>{}</title>\n",
      num(width), num(height), num(width), num(height), xml_escape(title), xml_escape(title));
}

std::string svg_text(double x, double y, const std::string& text, const std::string& attrs) {
  return fmt::format("<text x=\"{}\" y=\"{}\"{}{}>{}</text>\n", num(x, 6), num(y, 6), attrs.empty() ? "" : " ", attrs, xml_escape(text));
}

std::string axes_svg(const Axes& a, const std::string& x_label, const std::string& y_label, bool x_ticks) {
  std::string s;
  const double L = a.left, R = a.width - a.right, T = a.top, B = a.height - a.bottom;
  s += "<g class=\"axes\" stroke=\"#999\" stroke-width=\"0.5\">\n";
  for (double v : nice_ticks(a.y0, a.y1, 5)) {
    const double y = a.py(v);
    s += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#ddd\"/>\n", num(L, 6), num(y, 6), num(R, 6), num(y, 6));
  }
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\"/>\n", num(L, 6), num(T, 6), num(R - L, 6), num(B - T, 6));
  s += "</g>\n<g class=\"ticks\" fill=\"#333\">\n";
  for (double v : nice_ticks(a.y0, a.y1, 5)) s += svg_text(L - 6, a.py(v) + 4, num(v), "text-anchor=\"end\"");
  if (x_ticks)
    for (double v : nice_ticks(a.x0, a.x1, 6)) s += svg_text(a.px(v), B + 16, num(v), "text-anchor=\"middle\"");
  s += "</g>\n";
  if (!x_label.empty()) s += svg_text((L + R) / 2, a.height - 10, x_label, "text-anchor=\"middle\" class=\"label\"");
  if (!y_label.empty())
    s += fmt::format("<text transform=\"translate(14,{}) rotate(-90)\" text-anchor=\"middle\" class=\"label\">{}</text>\n", num((T + B) / 2, 6),
                     xml_escape(y_label));
  return s;
}

}  // namespace wearplace::report
