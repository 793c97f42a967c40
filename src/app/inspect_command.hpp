#pragma once
// `wearplace inspect`: one candidate of a study along one trajectory, as the time series the search
// computed for it (CSV on stdout) and a summary (stderr).

#include <iosfwd>
#include <optional>
#include <string>

#include "core/diagnostics.hpp"
#include "core/spatial.hpp"

namespace wearplace::app {

struct InspectRequest {
  std::string study;
  std::string trajectory;
  Vector3 at = Vector3::Zero();   // base origin in the cell frame (m)
  std::string mounting;           // a name from the study's mountings; default its first
  std::optional<double> yaw_deg;  // one of the study's yaws; default its first
  std::string branch;             // default: the policy branch
  std::optional<double> roll_deg; // a free tool roll's angle; default its best sample
};

// Returns the exit code: 0 when the candidate is valid, 3 when it is rejected (the summary says why).
int run_inspect(const InspectRequest& request, std::ostream& out, std::ostream& summary, Diagnostics& diagnostics);

}  // namespace wearplace::app
