#include "app/compare_command.hpp"

#include <filesystem>
#include <ostream>
#include <set>

#include <fmt/format.h>

#include "app/report_command.hpp"
#include "core/text.hpp"
#include "io/output_folder.hpp"

namespace wearplace::app {

namespace {

std::string joints_text(const VectorX& v) {
  std::string s;
  for (Eigen::Index j = 0; j < v.size(); ++j) s += fmt::format("{}{:.3g}", j ? ", " : "", v[j]);
  return s;
}

}  // namespace

int run_compare(const FolderCompareRequest& request, std::ostream& out, Diagnostics& diagnostics) {
  const FolderComparison c = compare_folder(request, diagnostics);
  // the folder is rewritten whole (its files carried over): a failure from here on leaves it as it was;
  // a `--timestamped` series' `latest` is followed to the run it points at
  namespace fs = std::filesystem;
  io::OutputFolder folder(fs::canonical(request.folder).string());
  folder.carry_over();
  if (fs::exists(fs::path(folder.staging()) / "report.pdf")) {
    folder.remove("report.pdf");
    diagnostics.note({}, fmt::format("report.pdf removed: it no longer matches index.html; `wearplace report {} --pdf` prints it again", request.folder));
  }
  std::set<std::string> kept;
  for (const ComparisonEntry& e : c.all) kept.insert(e.series);
  std::error_code ec;
  for (auto it = fs::directory_iterator(fs::path(folder.staging()) / "comparison", ec); !ec && it != fs::directory_iterator(); it.increment(ec))
    if (!kept.count("comparison/" + it->path().filename().string())) folder.remove("comparison/" + it->path().filename().string());
  for (const auto& [name, content] : c.files) folder.write(name, content);
  write_report(folder.staging(), folder.staging(), ReportFlags{}, nullptr);
  folder.commit();

  for (const ComparisonEntry& e : c.added) {
    out << fmt::format("{} at {} ({:.4f}, {:.4f}, {:.4f}) m, branch {}: {} of {} s in {} ({})\n", e.trajectory, e.location == "at" ? "the position" : e.location,
                       e.position.x(), e.position.y(), e.position.z(), e.branch, count_of(static_cast<long>(e.runs.size()), "run"),
                       fmt::format("{:.3f}", e.real.duration), e.log,
                       e.runs_detected ? "found by the TCP's speeds" : "--repetitions");
    std::string starts;
    for (const MeasuredRun& run : e.runs) starts += fmt::format("{}{:.3f}", starts.empty() ? "" : ", ", run.start);
    out << fmt::format("  runs at t = {} s of the log's clock\n", starts);
    out << fmt::format("  ff_sim {:.4g}, ff_real {:.4g}, r = ff_real / ff_sim = {:.3f}\n", e.sim.ff, e.real.ff, e.ratio());
    out << fmt::format("  RMS torque error per joint: ({}) N m; joint positions {:.3g} rad RMS from the simulation's{}\n", joints_text(e.rms_tau_error),
                       e.q_rms, e.same_location ? "" : " (another location?)");
  }
  const ComparisonSummary s = summarise(c.all);
  out << fmt::format("comparison.json: {}, r = {:.3f} +- {:.3f}", count_of(s.count, "comparison"), s.ratio_mean, s.ratio_std);
  for (const RankAgreement& r : s.rankings)
    if (r.locations >= 2)
      out << fmt::format("; {}: {} locations, rank correlation {:.2f}{}", r.trajectory, r.locations, r.rank_correlation,
                         r.same_best ? ", the same best" : ", another best");
  out << fmt::format("\nreport: {}\n", (fs::path(folder.target()) / "index.html").string());
  return 0;
}

}  // namespace wearplace::app
