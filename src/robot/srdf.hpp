#pragma once
// The link pairs a MoveIt configuration's SRDF says are never checked for collision
// (`<disable_collisions link1 link2 reason/>`). TinyXML stays inside srdf.cpp.

#include <string>
#include <vector>

#include "core/error.hpp"

namespace wearplace {

struct DisabledCollision {
  std::string link1, link2;
  std::string reason;    // as the file gives it: Adjacent, Never, Default, User, ... ("" when absent)
  SourceLocation where;  // the SRDF and the element's line
};

// Every <disable_collisions> of the SRDF file, in file order. InputError (naming the file and line) for a
// missing or malformed file, a root that is not <robot>, or an element without link1 or link2.
std::vector<DisabledCollision> load_srdf_disabled_collisions(const std::string& file);
std::vector<DisabledCollision> parse_srdf_disabled_collisions(const std::string& xml, const std::string& source);

}  // namespace wearplace
