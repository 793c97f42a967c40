#include "app/path_command.hpp"

#include <ostream>
#include <sstream>

#include <fmt/format.h>

#include "core/text.hpp"
#include "path/path_file.hpp"
#include "path/pose_csv.hpp"
#include "path/urscript.hpp"

namespace wearplace::app {

void run_path(const PathRequest& request, std::ostream& out, std::ostream& summary, Diagnostics& diagnostics) {
  std::ostringstream csv;
  if (ends_with(request.file, ".csv")) {
    if (request.speed || request.dt_given)
      throw InputError("--speed and --dt apply to YAML path files; a timed pose list keeps its own times",
                       "drop the option, or resample the recording elsewhere");
    const std::vector<PathSample> samples = import_pose_csv(request.file);
    write_samples_csv(samples, csv);
    out << csv.str() << std::flush;
    summary << fmt::format("timed poses {}: {} samples over {:.6g} s, polyline length {:.6g} m\n", request.file,
                           samples.size(), samples.back().t - samples.front().t, samples.back().s);
    return;
  }
  if (!(request.dt > 0)) throw InputError(Problem{{{}, 0, 0, "--dt"}, fmt::format("{} s is not a positive time step", request.dt), "e.g. --dt 0.008"});
  PathSpec spec = ends_with(request.file, ".script") ? load_urscript(request.file) : load_path_file(request.file);
  if (request.speed) {
    if (!(*request.speed > 0))
      throw InputError(Problem{{{}, 0, 0, "--speed"}, fmt::format("{} m/s is not a positive speed", *request.speed), "e.g. --speed 0.1"});
    spec.timing.speed = *request.speed;
  }
  const TimedPath path = TimedPath::build(spec, &diagnostics);
  std::vector<PathSample> samples;
  try {
    samples = path.sample(request.dt);
  } catch (const InputError& e) {  // (the sample count's limit): name the file
    Problem p = e.problems().front();
    p.where.file = request.file;
    throw InputError(p);
  }
  write_samples_csv(samples, csv);
  out << csv.str() << std::flush;
  const PathSummary& s = path.summary();
  summary << fmt::format(
      "path {}: length {:.6g} m, duration {:.6g} s, max speed {:.6g} m/s, max tangential accel {:.6g} m/s^2, "
      "max centripetal accel {:.6g} m/s^2, {} samples at dt {:.6g} s\n",
      spec.name.empty() ? request.file : spec.name, s.length, s.duration, s.max_speed, s.max_tangential_accel,
      s.max_centripetal_accel, samples.size(), request.dt);
}

}  // namespace wearplace::app
