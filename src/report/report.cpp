#include "report/report.hpp"

#include <cstdlib>
#include <ctime>

#include <kainjow/mustache.hpp>

#include "core/error.hpp"
#include "report/folder.hpp"
#include "report/sections.hpp"

namespace wearplace::embedded {
extern const char report_template[];
}  // namespace wearplace::embedded

namespace wearplace::report {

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

Report build_report(const std::string& dir, const ReportOptions& o) {
  const Folder f = load_folder(dir);
  const ReportSections sections(f, o);
  const Data fixed = sections.fixed();
  kainjow::mustache::mustache tmpl{std::string(embedded::report_template)};
  if (!tmpl.is_valid()) throw Error(ExitCode::kUnexpected, "the report template does not parse: " + tmpl.error_message());
  // the largest report first; then parts left out, least useful first, until it fits the budget
  const std::vector<Level> levels = {{o.per_trajectory_views, o.all_joints, 1000, 1200}, {false, o.all_joints, 1000, 1200},
                                     {false, false, 1000, 1200},                          {false, false, 12, 600},
                                     {false, false, 6, 300}};
  Report r;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    std::vector<std::string> left_out;
    std::size_t images = 0;
    Data d = fixed;
    sections.add_sized(d, levels[i], left_out, images);
    std::string html = tmpl.render(d);
    if (!tmpl.is_valid()) throw Error(ExitCode::kUnexpected, "the report template failed to render: " + tmpl.error_message());
    if (html.size() <= o.size_budget || i + 1 == levels.size()) {
      r.html = std::move(html);
      r.left_out = left_out;
      r.images = images;
      break;
    }
  }
  return r;
}

}  // namespace wearplace::report
