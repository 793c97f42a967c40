#pragma once
// Error types of wearplace and the exit code each one maps to (docs/conventions.md, Outputs and exit codes).
//
// User input errors are exceptions thrown at the boundary (loading files, parsing arguments) and carry
// the file, line, column and key of the problem plus a hint on how to fix it. Rejections inside the
// search are values, not exceptions. Broken invariants are bugs (exit code 1).

#include <stdexcept>
#include <string>
#include <vector>

namespace wearplace {

enum class ExitCode : int {
  kSuccess = 0,
  kUnexpected = 1,       // a bug: the message says what to attach to a report
  kBadInput = 2,         // bad input or usage, also a refused oversized grid
  kNoValidLocation = 3,  // a trajectory has no valid location (results are still written)
  kOutputFailed = 4,     // output could not be written
  kChangeDetected = 5,   // a change beyond --fail-on-change
  kPdfFailed = 6,        // run --pdf: results and index.html written, report.pdf could not be made
  kInterrupted = 130,
};

// Where in an input a problem is. Every field is optional; line and column are 1-based (0 = unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key;  // dotted key path ("robot.tool.mass") or a column name

  // "file:line:col" (as much as is known), empty if nothing is known
  std::string position() const;
};

// One problem in the user's input: where, what is wrong, how to fix it.
struct Problem {
  SourceLocation where;
  std::string what;
  std::string hint;

  // "file:12:3: key 'robot.tip': what (hint)"
  std::string to_string() const;
};

// Base of every error the command turns into an exit code.
class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message);
  ExitCode exit_code() const noexcept { return code_; }

 private:
  ExitCode code_;
};

// Bad input or usage (exit code 2). Holds every problem found, not only the first.
class InputError : public Error {
 public:
  explicit InputError(std::vector<Problem> problems);
  explicit InputError(Problem problem);
  // convenience: a problem with no location
  explicit InputError(const std::string& what, const std::string& hint = {});

  const std::vector<Problem>& problems() const noexcept { return problems_; }

 private:
  std::vector<Problem> problems_;
};

// Output could not be written (exit code 4).
class OutputError : public Error {
 public:
  explicit OutputError(const std::string& message) : Error(ExitCode::kOutputFailed, message) {}
};

// The user interrupted the run (exit code 130).
class InterruptedError : public Error {
 public:
  InterruptedError() : Error(ExitCode::kInterrupted, "interrupted: nothing was written, and an earlier output folder is as it was") {}
};

// Exit code for any exception: an Error's own code, otherwise kUnexpected.
ExitCode exit_code_of(const std::exception& error) noexcept;

}  // namespace wearplace
