#pragma once
// Runs the real `wearplace` binary for end-to-end tests and captures its exit code and output.
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "test_support.hpp"

namespace wearplace::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

// runs the binary with `args` in the working directory `cwd`; `env`: assignments put before it
inline CommandResult run_in(const std::string& cwd, const std::string& args, const std::string& env = "") {
  TempDir dir("cli");
  const std::string cmd = "cd '" + cwd + "' && " + env + (env.empty() ? "" : " ") + std::string(WEARPLACE_BINARY) + " " + args + " >" +
                          dir.file("out") + " 2>" + dir.file("err");
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(dir.file("out"));
  r.err = read_text(dir.file("err"));
  return r;
}

inline CommandResult run(const std::string& args, const std::string& env = "") { return run_in(".", args, env); }

}  // namespace wearplace::testing
