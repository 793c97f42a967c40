#include "core/diagnostics.hpp"

#include <algorithm>

namespace wearplace {

std::string Diagnostic::to_string() const {
  std::string out = severity == Severity::kWarning ? "warning: " : "note: ";
  return out + Problem{where, message, {}}.to_string();
}

void Diagnostics::warn(SourceLocation where, std::string message) {
  items_.push_back({Severity::kWarning, std::move(where), std::move(message)});
}

void Diagnostics::note(SourceLocation where, std::string message) {
  items_.push_back({Severity::kNote, std::move(where), std::move(message)});
}

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

std::size_t Diagnostics::warning_count() const noexcept {
  return static_cast<std::size_t>(std::count_if(
      items_.begin(), items_.end(), [](const Diagnostic& d) { return d.severity == Severity::kWarning; }));
}

}  // namespace wearplace
