#pragma once
// `wearplace merge`: the part folders of `run --shard i/N` put together into the output folder a single
// run would write, report included (docs/scale-out.md).

#include <iosfwd>
#include <string>
#include <vector>

#include "app/run_command.hpp"
#include "core/diagnostics.hpp"

namespace wearplace::app {

struct MergeRequest {
  std::vector<std::string> parts;  // part folders
  RunRequest run;                  // the output (out, report, threads, ...); run.study: the study when not the one the parts name
};

// Returns the exit code as `run` does; missing, duplicate, foreign or damaged parts are InputError (exit 2).
int run_merge(const MergeRequest& request, std::ostream& out, std::ostream& err, Diagnostics& diagnostics);

}  // namespace wearplace::app
