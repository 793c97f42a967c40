#pragma once
// `wearplace init DIR [--robot R]`: a commented starter study, path and cell that run as is.

#include <iosfwd>
#include <string>

namespace wearplace::app {

struct InitRequest {
  std::string dir;
  std::string robot = "ur3";  // written as robot.urdf
  bool force = false;         // overwrite existing files
};

int run_init(const InitRequest& request, std::ostream& out);

}  // namespace wearplace::app
