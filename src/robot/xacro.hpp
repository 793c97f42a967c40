#pragma once
// xacro, expanded by wearplace itself (Debian 12 has no ROS): the in-order processing of ROS's xacro
// (properties with scopes and lazy values, macros with defaults, forwarded `^` and block parameters,
// includes with name spaces, conditionals, xacro:element and xacro:attribute, $(arg), $(find), $(env),
// $(optenv), $(eval), $(dirname), xacro.load_yaml with !degrees and its siblings), giving URDF text.
// Errors are InputErrors naming the file, line and construct, with the include and macro chain.
// docs/robot-model.md lists what is supported and the limits.

#include <map>
#include <string>
#include <vector>

namespace wearplace {

struct XacroOptions {
  std::map<std::string, std::string> args;  // NAME:=VALUE, as `xacro FILE NAME:=VALUE` takes them
  // where $(find PKG) looks: DIR/PKG, DIR/share/PKG, DIR named PKG (the robot loader's package paths,
  // ROS_PACKAGE_PATH among them where its options say so)
  std::vector<std::string> package_dirs;
};

struct XacroExpansion {
  std::string urdf;                     // the expanded document
  std::vector<std::string> files;       // every file read: the top one, includes and YAML
  std::vector<std::string> messages;    // xacro.message / warning / error output, with its place
};

// Expands `text`, read from `file` (relative includes and $(dirname) start from its folder).
XacroExpansion expand_xacro(const std::string& file, const std::string& text, const XacroOptions& options);

}  // namespace wearplace
