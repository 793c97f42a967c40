#pragma once
// `wearplace init DIR [--robot R]`: a commented starter study, path and cell that run as is.

#include <iosfwd>
#include <map>
#include <string>

namespace wearplace::app {

struct InitRequest {
  std::string dir;
  std::string robot = "ur3";  // written as robot.urdf
  bool force = false;         // overwrite existing files
  std::map<std::string, std::string> xacro_args;  // written as robot.xacro_args
};

int run_init(const InitRequest& request, std::ostream& out);

}  // namespace wearplace::app
