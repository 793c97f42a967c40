#pragma once
// `wearplace validate STUDY.yaml`: everything of a study loaded (robot, tool, cell, paths, grid) and
// printed as understood, with a time estimate measured on a sample of candidates; no search.

#include <iosfwd>
#include <string>

#include "core/diagnostics.hpp"

namespace wearplace::app {

struct ValidateRequest {
  std::string study;
  int threads = 0;           // for the estimate; 0: all cores
  bool estimate = true;      // evaluate a sample of candidates to estimate the search's time
};

// 0 when all is well; InputError (exit 2) with every problem found otherwise.
int run_validate(const ValidateRequest& request, std::ostream& out, Diagnostics& diagnostics);

}  // namespace wearplace::app
