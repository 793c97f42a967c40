#include "app/report_command.hpp"

#include <chrono>
#include <filesystem>
#include <ostream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "pdf/print_pdf.hpp"
#include "report/changes.hpp"
#include "report/report.hpp"

namespace wearplace::app {

double write_report(const std::string& folder, const std::string& out_dir, const ReportFlags& flags, std::ostream* log) {
  const auto t0 = std::chrono::steady_clock::now();
  report::ReportOptions options;
  options.per_trajectory_views = flags.views_per_trajectory;
  options.all_joints = flags.all_joints;
  const report::Report r = report::build_report(folder, options);
  const std::string html = (std::filesystem::path(out_dir) / "index.html").string();
  io::write_file_atomically(html, r.html);
  if (log) {
    *log << fmt::format("report: {} ({:.1f} MB, {} rendered views)\n", html, static_cast<double>(r.html.size()) / (1 << 20), r.images);
    for (const std::string& s : r.left_out) *log << "report: left out to stay within the size budget: " << s << '\n';
  }
  if (flags.pdf) {
    if (log) log->flush();
    const std::string pdf = (std::filesystem::path(out_dir) / "report.pdf").string();
    pdf::print_pdf(html, pdf);
    if (log) *log << "report: " << pdf << '\n';
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run_report(const ReportRequest& request, std::ostream& out, std::ostream&) {
  write_report(request.folder, request.out.empty() ? request.folder : request.out, request.flags, &out);
  return static_cast<int>(ExitCode::kSuccess);
}

int run_diff(const DiffRequest& request, std::ostream& out) {
  const report::Changes c = report::compare_folders(request.previous, request.current, request.threshold_pct);
  out << fmt::format("{} -> {}: {} change(s); * marks a moved best location, or ff_best or a valid count changed by more than {} %\n",
                     request.previous, request.current, c.items.size(), request.threshold_pct);
  for (const report::Change& ch : c.items) out << fmt::format("{} {}: {}\n", ch.counts ? "*" : " ", ch.subject, ch.what);
  if (c.items.empty()) out << "  nothing changed\n";
  return request.fail_on_change && c.any_counts() ? static_cast<int>(ExitCode::kChangeDetected) : static_cast<int>(ExitCode::kSuccess);
}

}  // namespace wearplace::app
