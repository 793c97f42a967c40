#include "app/inspect_command.hpp"

#include <cmath>
#include <ostream>

#include <fmt/format.h>

#include "core/text.hpp"
#include "search/results_writer.hpp"

namespace wearplace::app {

int run_inspect(const InspectRequest& request, std::ostream& out, std::ostream& summary, Diagnostics& diagnostics) {
  const StudySpec study = load_study_file(request.study);
  std::vector<std::string> names;
  std::size_t t = study.trajectories.size();
  for (std::size_t i = 0; i < study.trajectories.size(); ++i) {
    names.push_back(study.trajectories[i].name);
    if (study.trajectories[i].name == request.trajectory) t = i;
  }
  if (t == study.trajectories.size())
    throw InputError(Problem{{"", 0, 0, "--trajectory"},
                             fmt::format("no trajectory '{}' in the study{}", request.trajectory, did_you_mean(request.trajectory, names)),
                             fmt::format("trajectories: {}", quoted_list(names))});
  Candidate c;
  c.p = request.at;
  if (!request.mounting.empty()) {
    std::vector<std::string> mountings;
    c.mounting = -1;
    for (std::size_t m = 0; m < study.search.mountings.size(); ++m) {
      mountings.push_back(study.search.mountings[m].name);
      if (study.search.mountings[m].name == request.mounting) c.mounting = static_cast<int>(m);
    }
    if (c.mounting < 0)
      throw InputError(Problem{{"", 0, 0, "--mounting"}, fmt::format("mounting '{}' is not searched by the study", request.mounting),
                               fmt::format("the study's mountings: {}", quoted_list(mountings))});
  }
  if (request.yaw_deg) {
    c.yaw = -1;
    for (std::size_t y = 0; y < study.search.yaw.size(); ++y)
      if (std::abs(study.search.yaw[y] * 180 / M_PI - *request.yaw_deg) < 1e-9) c.yaw = static_cast<int>(y);
    if (c.yaw < 0)
      throw InputError(Problem{{"", 0, 0, "--yaw"}, fmt::format("yaw {} deg is not searched by the study", *request.yaw_deg),
                               "give one of search.yaw_deg"});
  }
  const std::unique_ptr<PreparedProblem> problem = prepare_problem(study);
  diagnostics.append(problem->diagnostics);
  if (request.roll_deg) {
    if (!problem->rolls.free)
      throw InputError(Problem{{"", 0, 0, "--roll"}, "the study's tool has no free roll", "give robot.tool.roll: {free: true} in the study, or leave --roll out"});
    if (!std::isfinite(*request.roll_deg) || std::abs(*request.roll_deg) > 720)
      throw InputError(Problem{{"", 0, 0, "--roll"}, fmt::format("roll {} deg is not an angle within two turns", *request.roll_deg), "e.g. --roll 30"});
    c.roll = *request.roll_deg * M_PI / 180.0;
  }
  if (!request.branch.empty())
    if (std::optional<Problem> wrong = branch_name_problem(*problem, request.branch, {"", 0, 0, "--branch"})) throw InputError(std::move(*wrong));
  EvaluationScratch scratch(*problem);
  Series series;
  const Outcome o = evaluate_candidate(*problem, c, t, scratch, &series, request.branch);
  if (o.status == Rejection::kValid) {
    const BranchOutcome& b = *o.chosen();
    out << series_csv(series, problem->model.dof()) << std::flush;
    std::string w;
    for (int j = 0; j < b.wear.w.size(); ++j) w += fmt::format("{}{:.4g}", j ? ", " : "", b.wear.w[j]);
    summary << fmt::format("{} at ({:.4f}, {:.4f}, {:.4f}) m: valid, branch {}{}, ff {:.6g}, A {:.6g}, sigma {:.6g}, w = ({}) s, "
                           "energy {:.4g} J (dynamics at every sample)\n",
                           request.trajectory, c.p.x(), c.p.y(), c.p.z(), b.name,
                           problem->rolls.free ? fmt::format(", tool roll {:.4g} deg", o.roll * 180 / M_PI) : std::string(), b.wear.ff, b.wear.A,
                           b.wear.sigma, w, b.wear.energy);
    return 0;
  }
  const BranchOutcome* b = o.chosen();
  summary << fmt::format("{} at ({:.4f}, {:.4f}, {:.4f}) m: rejected, {} at t = {:.4g} s (sample {}){}{}\n", request.trajectory,
                         c.p.x(), c.p.y(), c.p.z(), to_string(o.status), o.failed_time, o.failed_sample,
                         b ? ", branch " + b->name : std::string(o.screened ? ", by the reach screen" : ""),
                         b && !b->detail.empty() ? ": " + b->detail : std::string());
  return static_cast<int>(ExitCode::kNoValidLocation);
}

}  // namespace wearplace::app
