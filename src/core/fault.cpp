#include "core/fault.hpp"

#include <csignal>
#include <cstdlib>

namespace wearplace {

bool fault_injected(std::string_view name) {
  const char* faults = std::getenv("WEARPLACE_FAULT");
  if (!faults) return false;
  std::string_view rest(faults);
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    if (rest.substr(0, comma) == name) return true;
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return false;
}

void kill_if_injected(std::string_view name) {
  if (fault_injected(name)) std::raise(SIGKILL);
}

}  // namespace wearplace
