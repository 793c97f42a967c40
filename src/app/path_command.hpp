#pragma once
// `wearplace path`: a path file sampled in time, as CSV on stdout and a summary on stderr.

#include <iosfwd>
#include <optional>
#include <string>

#include "core/diagnostics.hpp"

namespace wearplace::app {

struct PathRequest {
  std::string file;              // .yaml path file or .csv timed pose list
  double dt = 0.008;             // s (125 Hz, the UR controller rate)
  std::optional<double> speed;   // replaces the nominal speed (m/s)
  bool dt_given = false;
};

void run_path(const PathRequest& request, std::ostream& out, std::ostream& summary, Diagnostics& diagnostics);

}  // namespace wearplace::app
