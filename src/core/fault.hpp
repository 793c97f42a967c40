#pragma once
// Faults injected by tests through the environment, so that a check that guards against a bug of ours
// can be seen to fire through the real binary: WEARPLACE_FAULT=name (several: comma-separated). Each
// name is a documented place in the code (docs/architecture.md, "Injected faults"); unset, nothing changes.

#include <string_view>

namespace wearplace {

bool fault_injected(std::string_view name);
// Kills this process at once (SIGKILL: no handler, no clean-up) where the fault `name` is injected: a
// test of what a kill at that instant leaves behind.
void kill_if_injected(std::string_view name);

}  // namespace wearplace
