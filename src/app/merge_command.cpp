#include "app/merge_command.hpp"

#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "app/default_study.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "distributed/parts.hpp"

namespace wearplace::app {

namespace {

// the grid spacing the parts were made with (a run's --spacing is in their inputs)
std::optional<double> parts_spacing(const distributed::Part& part) {
  for (const auto& [label, value] : part.inputs)
    if (label == "spacing_m") {
      double v = 0.0;
      if (parse_decimal(value, v) == DecimalParse::kOk && v > 0) return v;
    }
  return std::nullopt;
}

}  // namespace

int run_merge(const MergeRequest& request, std::ostream& out, std::ostream& err, Diagnostics& diagnostics) {
  const RunStart start = RunStart::now();
  std::vector<distributed::Part> parts;
  for (const std::string& folder : request.parts) parts.push_back(distributed::read_part(folder));
  if (parts.empty()) throw InputError("no part folders given", "give every folder of `run --shard i/N`");
  RunRequest run = request.run;
  std::optional<DefaultStudy> embedded;
  if (run.study.empty()) {
    if (parts.front().study_file == "embedded") {
      embedded.emplace();
      run.study = embedded->study_file();
      run.embedded = true;
    } else {
      run.study = parts.front().study_file;
      if (!std::filesystem::is_regular_file(run.study))
        throw InputError(Problem{{(std::filesystem::path(parts.front().folder) / distributed::kPartFile).string(), 0, 0, "study_file"},
                                 fmt::format("names the study '{}', which is not there", run.study), "give the study with --study"});
    }
  }
  StudySpec study = load_study_file(run.study);
  if (const std::optional<double> spacing = parts_spacing(parts.front())) study.search.spacing = *spacing;
  InterruptGuard interrupt;
  const RunDestination where(run, (std::filesystem::path("reports") / slug(study.name)).string());
  io::OutputFolder folder(where.target);
  for (const std::string& note : folder.notes()) diagnostics.note({}, note);
  SearchSession session(run, err, folder.staging());
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<PreparedProblem> problem = prepare_problem(study, session.options.stop);
  distributed::check_parts(parts, distributed::inputs_of(*problem, program_version()));
  StageTimes times;
  times.setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  auto candidates = std::make_unique<CandidateResults>(static_cast<long>(problem->candidate_count()), problem->trajectories.size(), kSearchChunk,
                                                       session.options.spool_dir);
  distributed::merge_parts(parts, *candidates);
  SearchResults results = summarise_search(std::move(problem), std::move(candidates), session.options, times);
  session.finish();
  if (!run.quiet) err << fmt::format("merged {}\n", count_of(static_cast<long>(parts.size()), "part"));
  return publish_results(run, where, results, folder, start, out, err, diagnostics);
}

}  // namespace wearplace::app
