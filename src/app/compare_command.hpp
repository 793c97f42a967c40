#pragma once
// `wearplace compare`: recordings of the real robot (UR RTDE logs) against the simulation of a run's
// locations, into the run's folder (comparison.json, comparison/, the report's "Predicted and measured").

#include <iosfwd>

#include "core/diagnostics.hpp"
#include "measure/folder_comparison.hpp"

namespace wearplace::app {

// Returns the exit code (0); bad input throws, and leaves the folder as it was.
int run_compare(const FolderCompareRequest& request, std::ostream& out, Diagnostics& diagnostics);

}  // namespace wearplace::app
