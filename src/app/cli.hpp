#pragma once
// The `wearplace` command line: parses arguments, calls the library, maps errors to exit codes.

#include <iosfwd>

namespace wearplace::app {

// Runs the command; returns the process exit code (docs/conventions.md, Outputs and exit codes).
int run_cli(int argc, char** argv, std::ostream& out, std::ostream& err);

}  // namespace wearplace::app
