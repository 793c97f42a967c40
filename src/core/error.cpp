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

namespace {
// a part of a message longer than this (a 2 MB value echoed back, a file name of 5000 characters) shows
// its start and end only
constexpr std::size_t kMaxMessagePart = 400;
std::string cut_long(const std::string& s) {
  if (s.size() <= kMaxMessagePart) return s;
  const std::size_t head = kMaxMessagePart - 100, tail = 60;
  return fmt::format("{}...[{} characters cut]...{}", s.substr(0, head), s.size() - head - tail, s.substr(s.size() - tail));
}
}  // namespace

std::string Problem::to_string() const {
  std::string out = cut_long(where.position());
  if (!out.empty()) out += ": ";
  if (!where.key.empty()) out += fmt::format("'{}': ", cut_long(where.key));
  out += cut_long(what);
  if (!hint.empty()) out += fmt::format(" ({})", cut_long(hint));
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
