#include "app/validate_command.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <ostream>
#include <thread>

#include <fmt/format.h>

#include "app/progress.hpp"
#include "core/text.hpp"
#include "problem/arms.hpp"
#include "problem/problem.hpp"
#include "search/evaluate.hpp"

namespace wearplace::app {

namespace {

double clean(double v) { return std::abs(v) < 1e-12 ? 0.0 : v; }
std::string fvec(const Vector3& v) { return fmt::format("({:.4g}, {:.4g}, {:.4g})", clean(v.x()), clean(v.y()), clean(v.z())); }

}  // namespace

int run_validate(const ValidateRequest& request, std::ostream& out, Diagnostics& diagnostics) {
  const StudySpec study = load_study_file(request.study);
  const std::unique_ptr<PreparedProblem> problem = prepare_problem(study);
  const PreparedProblem& p = *problem;
  diagnostics.append(p.diagnostics);

  out << fmt::format("study '{}' ({}): understood as follows\n", study.name, request.study);
  out << fmt::format("robot: {} ({}), {} joints, tip {}\n", p.model.name, p.model.source, p.model.dof(), p.model.tip_frame);
  const bool motor = study.criterion.torque == JointTorque::kMotor;
  for (const Joint& j : p.model.joints) {
    out << fmt::format("  {:<22} tau_max {:7.4g} N m  omega_max {:6.4g} rad/s  q {}", j.name, j.tau_max, j.omega_max,
                       std::isfinite(j.q_min) ? fmt::format("[{:.4g}, {:.4g}] rad", j.q_min, j.q_max) : std::string("continuous"));
    if (motor && j.drive.given())
      out << fmt::format("  drive: armature {:.4g}, viscous {:.4g}, coulomb {:.4g}, offset {:.4g}", j.drive.armature, j.drive.viscous, j.drive.coulomb,
                         j.drive.offset);
    out << '\n';
  }
  out << (motor ? "criterion: the motor's torque (the links' with each joint's drive: armature and friction)\n"
                : "criterion: the gear's torque (the links' alone, the paper's)\n");
  for (const auto& [name, value] : p.model.locked) {
    out << fmt::format("  {:<22} locked at {:.4g} (robot.locked_joints)\n", name, value);
  }
  for (const ArmVariant& arm : p.arms) {
    const char* solver = arm.ur ? "closed form (UR family)" : arm.wrist ? "closed form (spherical wrist)" : "numeric";
    if (arm.held < 0)
      out << fmt::format("  inverse kinematics: {}\n", solver);
    else
      out << fmt::format("  {:<22} held at {}{} (branches {}...): inverse kinematics {}\n", p.model.joints[static_cast<std::size_t>(arm.held)].name,
                         held_value(p.model.joints[static_cast<std::size_t>(arm.held)], arm.value),
                         p.model.joints[static_cast<std::size_t>(arm.held)].is_revolute() ? " deg" : "", arm.prefix, solver);
  }
  out << fmt::format("tool: TCP {} m in tool0, mass {:.4g} kg, {} collision capsules\n", fvec(p.X_TipTcp.translation()), study.tool.mass,
                     study.tool.capsules.size());
  if (p.world) {
    out << fmt::format("cell: {} objects, {} triangles; margin {:.4g} m\n", p.world->cell().objects.size(), p.world->cell().triangle_count(),
                       p.world->cell().collision.margin);
    for (const CellObject& o : p.world->cell().objects) {
      out << fmt::format("  {:<14} {:<9} {:<8}", o.spec.name, to_string(o.spec.role), to_string(o.spec.shape));
      if (!o.mesh.triangles.empty())
        out << fmt::format(" {} triangles, scale {}, bounds {} to {} m{}", o.info.triangles,
                           o.info.scale_source.empty() ? fvec(o.info.scale) : o.info.scale_source, fvec(o.bounds.min()), fvec(o.bounds.max()),
                           o.spec.follows_base ? " (base frame: follows the base)" : "");
      else if (o.spec.follows_base)
        out << " follows the base";
      if (o.spec.role == ObjectRole::kMount) {
        const std::vector<std::string> touch = p.world->touch_links(static_cast<std::size_t>(&o - p.world->cell().objects.data()));
        std::string links;
        for (const std::string& l : touch) links += (links.empty() ? "" : ", ") + l;
        out << fmt::format("; may touch it: {} ({})", links.empty() ? "none" : links,
                           o.spec.touch_links ? "touch_links" : o.spec.follows_base ? "touching in every sampled pose" : "the root link");
      }
      out << '\n';
    }
  } else {
    out << "cell: collisions are off (simulation.collisions: false)\n";
  }
  long samples = 0;
  out << fmt::format("trajectories: {}\n", p.trajectories.size());
  for (std::size_t i = 0; i < p.trajectories.size(); ++i) {
    const PreparedTrajectory& t = p.trajectories[i];
    if (const std::optional<RecordedPath>& r = study.trajectories[i].recorded) {
      out << fmt::format("  {:<10} {} {}: its own times, length {:.4g} m, duration {:.4g} s (mean speed {:.4g} m/s{}), {} samples, weight {:.4g}\n",
                         t.name, r->kind, study.trajectories[i].path.file, t.length, t.duration, t.speed,
                         r->time_scale != 1 ? fmt::format(", time_scale {:.4g}", r->time_scale) : std::string(), t.samples.size(), t.weight);
      continue;
    }
    // the speeds of one path share their samples' arc lengths (kinematics once for all of them)
    const PreparedGroup& g = p.groups[t.group];
    std::string shared;
    for (const std::size_t other : g.trajectories)
      if (&p.trajectories[other] != &t) shared += (shared.empty() ? "" : ", ") + p.trajectories[other].name;
    out << fmt::format("  {:<10} length {:.4g} m, duration {:.4g} s at {:.4g} m/s, {} samples{}, weight {:.4g}\n", t.name, t.length,
                       t.duration, t.speed, t.samples.size(), shared.empty() ? "" : " (the same arc lengths as " + shared + ")", t.weight);
  }
  for (const PreparedGroup& g : p.groups) samples += static_cast<long>(g.s.size());
  const long n = static_cast<long>(p.candidate_count());
  std::string mountings;
  for (const Mounting& m : study.search.mountings) mountings += (mountings.empty() ? "" : ", ") + m.name;
  out << fmt::format("grid: spacing {:.4g} m, region {} to {} m{}, {} points ({} excluded), mountings [{}], {} yaws: {} candidates\n",
                     p.grid.spacing, fvec(p.grid.region.min), fvec(p.grid.region.max), p.grid.region_is_default ? " (default)" : "",
                     p.grid.points.size(), p.grid.excluded_keep_out, mountings, study.search.yaw.size(), n);
  check_search_size(p, false);  // what `run` would refuse

  if (request.estimate && n > 0) {
    // every trajectory at an evenly spread sample of candidates, measured on this machine
    const long want = std::min<long>(n, 200);
    EvaluationScratch scratch(p);
    const auto t0 = std::chrono::steady_clock::now();
    long evaluated = 0;
    // what the candidates' collisions hit, to name a cause most of them share
    std::map<std::string, int> causes;
    int collided = 0;
    for (long i = 0; i < want; ++i) {
      const Candidate cand = candidate_at(p, (2 * i + 1) * n / (2 * want));
      std::vector<Outcome> outcomes;
      for (std::size_t g = 0; g < p.groups.size(); ++g) evaluate_group(p, cand, g, scratch, outcomes);  // as the search does
      for (const Outcome& o : outcomes)
        if (const BranchOutcome* b = o.chosen(); b && b->status == Rejection::kCollision) {
          ++causes[b->detail.substr(0, b->detail.find(" (clearance"))];
          ++collided;
        }
      ++evaluated;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int threads = request.threads > 0 ? request.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const double estimate = seconds / static_cast<double>(evaluated) * static_cast<double>(n) / threads;
    out << fmt::format("estimate: about {} for the search on {} (measured on {} candidates spread over the grid; the report adds a "
                       "few seconds)\n",
                       format_duration(estimate), count_of(threads, "thread"), evaluated);
    const auto top = std::max_element(causes.begin(), causes.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    if (top != causes.end() && 2 * top->second > collided && 4 * collided > static_cast<int>(evaluated * p.trajectories.size()))
      out << fmt::format("  of the {} rejected for a collision, {} collide the same way: {}; if the real arm never does, give its "
                         "MoveIt SRDF as robot.srdf or list the pair in cell.allowed_self_collisions (a link that stands on an object "
                         "by design goes in its touch_links)\n",
                         count_of(collided, "trajectory of those candidates", "trajectories of those candidates"), top->second, top->first);
    if (estimate > 1800)
      out << "  that is long for one machine: `mpirun -np N wearplace run` shares it among N processes, or `run --shard i/N` and\n"
             "  `wearplace merge` split it over a scheduler's jobs (docs/scale-out.md)\n";
  }
  out << fmt::format("{} per candidate over all paths; {}\n", count_of(samples, "kinematic sample"),
                     count_of(static_cast<long>(diagnostics.warning_count()), "warning"));
  out << "valid: the study loads; `wearplace run " << request.study << "` searches it\n";
  return 0;
}

}  // namespace wearplace::app
