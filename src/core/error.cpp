#include "core/error.hpp"

#include <fmt/format.h>

namespace wearplace {

std::string SourceLocation::position() const {
  if (file.empty() && line == 0) return {};
  std::string out = file.empty() ? std::string("<input>") : file;
  if (line > 0) out += fmt::format(":{}", line);
  if (line > 0 && column > 0) out += fmt::format(":{}", column);
  return out;
}

std::string Problem::to_string() const {
  std::string out = where.position();
  if (!out.empty()) out += ": ";
  if (!where.key.empty()) out += fmt::format("'{}': ", where.key);
  out += what;
  if (!hint.empty()) out += fmt::format(" ({})", hint);
  return out;
}

Error::Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}

namespace {
std::string join_problems(const std::vector<Problem>& problems) {
  if (problems.size() == 1) return problems.front().to_string();
  std::string out = fmt::format("{} problems:", problems.size());
  for (const Problem& p : problems) out += "\n  " + p.to_string();
  return out;
}
}  // namespace

InputError::InputError(std::vector<Problem> problems)
    : Error(ExitCode::kBadInput, join_problems(problems)), problems_(std::move(problems)) {}

InputError::InputError(Problem problem) : InputError(std::vector<Problem>{std::move(problem)}) {}

InputError::InputError(const std::string& what, const std::string& hint)
    : InputError(Problem{SourceLocation{}, what, hint}) {}

ExitCode exit_code_of(const std::exception& error) noexcept {
  if (const auto* e = dynamic_cast<const Error*>(&error)) return e->exit_code();
  return ExitCode::kUnexpected;
}

}  // namespace wearplace
