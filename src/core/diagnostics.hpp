#pragma once
// A list of warnings and notes gathered while loading and running, each with its file and key.
// The command repeats them at the end of a run; the report shows them.

#include <string>
#include <vector>

#include "core/error.hpp"

namespace wearplace {

enum class Severity { kNote, kWarning };

struct Diagnostic {
  Severity severity = Severity::kWarning;
  SourceLocation where;
  std::string message;

  std::string to_string() const;  // "warning: file:3:1: 'key': message"
};

class Diagnostics {
 public:
  void warn(SourceLocation where, std::string message);
  void note(SourceLocation where, std::string message);
  void append(const Diagnostics& other);

  const std::vector<Diagnostic>& items() const noexcept { return items_; }
  std::size_t warning_count() const noexcept;
  bool empty() const noexcept { return items_.empty(); }

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace wearplace
