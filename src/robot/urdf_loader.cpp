#include "robot/urdf_loader.hpp"

#include "robot/xacro.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <fmt/format.h>
#include <urdf_parser/urdf_parser.h>

#include "core/text.hpp"
#include "io/read_file.hpp"
#include "robot/xacro.hpp"

namespace wearplace {

namespace fs = std::filesystem;

namespace {

// ---- conversions from urdfdom ---------------------------------------------------------------------

Vector3 to_eigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

Pose to_pose(const urdf::Pose& p) {
  Pose X = Pose::Identity();
  // urdfdom stores quaternions x, y, z, w; Eigen's constructor takes w, x, y, z
  Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = to_eigen(p.position);
  return X;
}

// ---- console_bridge capture: urdfdom reports parse errors there, not by exception ------------------

class CapturedConsole : public console_bridge::OutputHandler {
 public:
  CapturedConsole() { console_bridge::useOutputHandler(this); }
  ~CapturedConsole() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedConsole(const CapturedConsole&) = delete;
  CapturedConsole& operator=(const CapturedConsole&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages_.push_back(text);
  }
  std::string joined() const {
    std::string out;
    for (const std::string& m : messages_) out += (out.empty() ? "" : "; ") + m;
    return out;
  }

 private:
  std::vector<std::string> messages_;
};

// ---- checks ---------------------------------------------------------------------------------------

// Mass properties of one link (its mass, and its inertia about the centre of mass) must be physically
// possible; a mass with no inertia at all is a point mass, which real links are not (a warning).
// Tolerance: 1e-6 of the trace, for values printed with a few significant digits (exact rods and discs
// sit on the triangle inequality).
void check_inertial(double mass, const Matrix3& I, const SourceLocation& where, std::vector<Problem>& problems, Diagnostics* diagnostics) {
  auto fail = [&](const std::string& what, const std::string& hint) { problems.push_back(Problem{where, what, hint}); };
  if (!std::isfinite(mass) || !I.allFinite()) return fail("mass or inertia is not a finite number", "check the values");
  if (mass < 0.0) return fail(fmt::format("negative mass {} kg", mass), "a mass is zero or positive");
  const double trace = I.trace();
  const double tol = 1e-6 * std::abs(trace);
  if (mass == 0.0) {
    if (I.cwiseAbs().maxCoeff() > 0.0)
      fail(fmt::format("zero mass with a non-zero inertia (ixx={}, iyy={}, izz={}, ixy={}, ixz={}, iyz={})", I(0, 0), I(1, 1), I(2, 2),
                       I(0, 1), I(0, 2), I(1, 2)),
           "give the link its mass, or zero inertia for a massless frame");
    return;
  }
  if (I.cwiseAbs().maxCoeff() == 0.0) {
    if (diagnostics)
      diagnostics->warn(where, fmt::format("mass {} kg with no inertia (a point mass): implausible for a link; the torques of its "
                                           "turning are left out",
                                           mass));
    return;
  }
  Eigen::SelfAdjointEigenSolver<Matrix3> solver(I, Eigen::EigenvaluesOnly);
  const Vector3 moments = solver.eigenvalues();  // ascending
  if (moments[0] < -tol)
    return fail(fmt::format("inertia is not positive semi-definite (principal moments {:.6g}, {:.6g}, {:.6g} kg m^2)", moments[0],
                            moments[1], moments[2]),
                "the inertia must be about the centre of mass; check signs of the products of inertia");
  if (moments[0] + moments[1] < moments[2] - tol)
    fail(fmt::format("principal moments {:.6g}, {:.6g}, {:.6g} kg m^2 break the triangle inequality (I1 + I2 >= I3)", moments[0],
                     moments[1], moments[2]),
         "no rigid body has such an inertia; check the values and their units (kg m^2), or give the vendor's values in "
         "robot.links");
}

Matrix3 inertia_matrix(const urdf::Inertial& in) {
  return (Matrix3() << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz).finished();
}

MassProperties link_mass_properties(const urdf::Link& link) {
  if (!link.inertial) return {};
  const urdf::Inertial& in = *link.inertial;
  // URDF: inertia about the COM in the inertial frame, whose pose in the link is <inertial><origin>
  const Matrix3 I_inertial = (Matrix3() << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz).finished();
  const Pose X_LI = to_pose(in.origin);
  const Matrix3 R = X_LI.linear();
  return {in.mass, X_LI.translation(), R * I_inertial * R.transpose()};
}

// The deepest nesting of elements in an XML text and the line where it is first reached (a scan of tags,
// comments, CDATA and quoted attribute values; no parse). The XML parser recurses per level: a text
// nested 100 000 deep would overflow its stack.
std::pair<int, int> xml_depth(const std::string& xml) {
  int depth = 0, deepest = 0, line = 1, deepest_line = 0;
  std::size_t i = 0;
  const std::size_t n = xml.size();
  auto skip_to = [&](const char* end) {
    const std::size_t at = xml.find(end, i);
    const std::size_t stop = at == std::string::npos ? n : at + std::char_traits<char>::length(end);
    line += static_cast<int>(std::count(xml.begin() + static_cast<long>(i), xml.begin() + static_cast<long>(stop), '\n'));
    i = stop;
  };
  while (i < n) {
    const char c = xml[i];
    if (c == '\n') ++line;
    if (c != '<') {
      ++i;
      continue;
    }
    if (xml.compare(i, 4, "<!--") == 0) {
      skip_to("-->");
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      skip_to("]]>");
    } else if (i + 1 < n && (xml[i + 1] == '?' || xml[i + 1] == '!')) {
      skip_to(">");
    } else if (i + 1 < n && xml[i + 1] == '/') {
      depth = std::max(0, depth - 1);
      skip_to(">");
    } else {
      // an opening tag: to its '>' outside quotes; "/>" closes it at once
      char quote = 0;
      std::size_t k = i + 1;
      for (; k < n; ++k) {
        if (xml[k] == '\n') ++line;
        if (quote) {
          if (xml[k] == quote) quote = 0;
        } else if (xml[k] == '"' || xml[k] == '\'') {
          quote = xml[k];
        } else if (xml[k] == '>') {
          break;
        }
      }
      if (k >= n || xml[k - 1] != '/') {
        if (++depth > deepest) {
          deepest = depth;
          deepest_line = line;
        }
      }
      i = k + 1;
    }
  }
  return {deepest, deepest_line};
}

// xacro's output keeps xmlns:xacro on <robot>: only xacro elements or substitutions outside comments
// make a file xacro (a generated URDF's comments may quote the command that made it)
bool looks_like_xacro(const std::string& name, const std::string& text) {
  if (ends_with(name, ".xacro")) return true;
  std::string outside;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t open = text.find("<!--", i);
    outside.append(text, i, open == std::string::npos ? std::string::npos : open - i);
    if (open == std::string::npos) break;
    const std::size_t close = text.find("-->", open + 4);
    i = close == std::string::npos ? text.size() : close + 3;
  }
  return outside.find("<xacro:") != std::string::npos || outside.find("${") != std::string::npos || outside.find("$(") != std::string::npos;
}

// the line of every <joint name=...> and <link name=...> of the text: "joint NAME" -> line (1-based)
std::map<std::string, int> element_lines(const std::string& xml) {
  std::map<std::string, int> lines;
  int line = 1;
  for (std::size_t i = 0; i < xml.size(); ++i) {
    if (xml[i] == '\n') ++line;
    if (xml[i] != '<') continue;
    for (const char* element : {"joint", "link"}) {
      const std::size_t len = std::char_traits<char>::length(element);
      if (xml.compare(i + 1, len, element) != 0 || i + 1 + len >= xml.size() || !std::isspace(static_cast<unsigned char>(xml[i + 1 + len])))
        continue;
      const std::size_t end = xml.find('>', i);
      const std::size_t at = xml.find("name", i);
      if (at == std::string::npos || at > end) continue;
      const std::size_t quote = xml.find_first_of("\"'", at);
      if (quote == std::string::npos || quote > end) continue;
      const std::size_t close = xml.find(xml[quote], quote + 1);
      if (close == std::string::npos || close > end) continue;
      lines.emplace(std::string(element) + " " + xml.substr(quote + 1, close - quote - 1), line);
    }
  }
  return lines;
}

// the motion of a joint held at `value`: a turn about its axis, or a slide along it
Pose joint_motion(const Vector3& axis, bool revolute, double value) {
  Pose X = Pose::Identity();
  if (revolute)
    X.linear() = Eigen::AngleAxisd(value, axis).toRotationMatrix();
  else
    X.translation() = value * axis;
  return X;
}

std::vector<std::string> search_dirs(const RobotLoadOptions& options) {
  std::vector<std::string> dirs = options.package_paths;
  if (options.use_ros_package_path) {
    if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
      std::stringstream in(env);
      std::string dir;
      while (std::getline(in, dir, ':'))
        if (!dir.empty()) dirs.push_back(dir);
    }
  }
  return dirs;
}

Geometry to_geometry(const urdf::Geometry& g, const std::string& link, const Pose& X_BG, const std::string& base_dir,
                     const std::vector<std::string>& dirs, const SourceLocation& where, Diagnostics* diagnostics) {
  Geometry out;
  out.link = link;
  out.X_BG = X_BG;
  switch (g.type) {
    case urdf::Geometry::BOX:
      out.kind = Geometry::Kind::kBox;
      out.box_size = to_eigen(static_cast<const urdf::Box&>(g).dim);
      break;
    case urdf::Geometry::CYLINDER:
      out.kind = Geometry::Kind::kCylinder;
      out.radius = static_cast<const urdf::Cylinder&>(g).radius;
      out.length = static_cast<const urdf::Cylinder&>(g).length;
      break;
    case urdf::Geometry::SPHERE:
      out.kind = Geometry::Kind::kSphere;
      out.radius = static_cast<const urdf::Sphere&>(g).radius;
      break;
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(g);
      out.kind = Geometry::Kind::kMesh;
      out.mesh_uri = mesh.filename;
      out.mesh_scale = to_eigen(mesh.scale);
      out.mesh_path = resolve_mesh_uri(mesh.filename, base_dir, dirs);
      if (out.mesh_path.empty() && diagnostics)
        diagnostics->warn(where,
                          fmt::format("cannot find mesh '{}'; add its package's parent directory with --package-path "
                                      "(or ROS_PACKAGE_PATH)",
                                      mesh.filename));
      break;
    }
  }
  return out;
}

// where a key of the robot's options is written (the study's line), or at least the file and the key
SourceLocation option_location(const RobotLoadOptions& options, const std::string& key) {
  const auto it = options.where.find(key);
  return it != options.where.end() ? it->second : SourceLocation{options.options_file, 0, 0, key};
}

// tau_max, omega_max and position overrides by joint name, into the model; unknown names and bad values
// are problems
void apply_limit_overrides(RobotModel& model, const RobotLoadOptions& options, std::vector<Problem>& problems) {
  std::vector<std::string> names;
  for (const Joint& j : model.joints) names.push_back(j.name);
  auto joint_of = [&](const std::string& name, const std::string& key) -> Joint* {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it != names.end()) return &model.joints[static_cast<std::size_t>(it - names.begin())];
    if (options.locked_joints.count(name) != 0) {
      problems.push_back({option_location(options, key), fmt::format("'{}' is locked (robot.locked_joints): a locked joint has no limits to set", name),
                          "remove " + key + ", or unlock the joint"});
      return nullptr;
    }
    problems.push_back({option_location(options, key), fmt::format("no movable joint '{}' on the chain{}", name, did_you_mean(name, names)),
                        "joints: " + quoted_list(names)});
    return nullptr;
  };
  auto apply = [&](const std::map<std::string, double>& overrides, const char* what, double Joint::*field) {
    for (const auto& [name, value] : overrides) {
      const std::string key = fmt::format("robot.limits.{}.{}", what, name);
      Joint* joint = joint_of(name, key);
      if (!joint) continue;
      if (!(value > 0.0) || !std::isfinite(value))
        problems.push_back({option_location(options, key), fmt::format("{} must be a positive number, got {}", what, value), ""});
      else
        joint->*field = value;
    }
  };
  apply(options.tau_max, "tau_max", &Joint::tau_max);
  apply(options.omega_max, "omega_max", &Joint::omega_max);
  for (const auto& [name, drive] : options.drives) {
    const std::string key = "robot.drives." + name;
    Joint* joint = joint_of(name, key);
    if (!joint) continue;
    const bool finite = std::isfinite(drive.armature) && std::isfinite(drive.viscous) && std::isfinite(drive.coulomb) && std::isfinite(drive.offset);
    if (!finite || drive.armature < 0.0 || drive.viscous < 0.0 || drive.coulomb < 0.0)
      problems.push_back({option_location(options, key), "armature, viscous and coulomb must be numbers >= 0 (offset any number)",
                          "give e.g. {armature: 0.5, viscous: 2.0, coulomb: 1.5}"});
    else
      joint->drive = drive;
  }
  for (const auto& [name, range] : options.position) {
    Joint* joint = joint_of(name, "robot.limits.position." + name);
    if (!joint) continue;
    if (!(range.first <= range.second) || !std::isfinite(range.first) || !std::isfinite(range.second)) {
      problems.push_back({option_location(options, "robot.limits.position." + name),
                          fmt::format("[{}, {}] is not a range: lower above upper, or not finite", range.first, range.second), "give [lower, upper]"});
      continue;
    }
    joint->q_min = range.first;
    joint->q_max = range.second;
    if (joint->type == JointType::kContinuous) joint->type = JointType::kRevolute;  // limited now
  }
}

}  // namespace

std::string resolve_mesh_uri(const std::string& uri, const std::string& base_dir,
                             const std::vector<std::string>& package_paths) {
  auto existing = [](const fs::path& p) {
    std::error_code ec;  // (a name too long for the file system is no file either)
    return fs::is_regular_file(p, ec) ? p.lexically_normal().string() : std::string();
  };
  const std::string package = "package://";
  const std::string file = "file://";
  if (uri.rfind(package, 0) == 0) {
    const std::string rest = uri.substr(package.size());
    const auto slash = rest.find('/');
    if (slash == std::string::npos) return {};
    const std::string pkg = rest.substr(0, slash);
    const std::string rel = rest.substr(slash + 1);
    for (const std::string& dir : package_paths) {
      const fs::path d(dir);
      for (const fs::path& candidate : {d / pkg / rel, d / "share" / pkg / rel}) {
        if (std::string found = existing(candidate); !found.empty()) return found;
      }
      if (d.filename() == pkg || (d.filename().empty() && d.parent_path().filename() == pkg)) {
        if (std::string found = existing(d / rel); !found.empty()) return found;
      }
    }
    return {};
  }
  if (uri.rfind(file, 0) == 0) return existing(uri.substr(file.size()));
  const fs::path p(uri);
  return existing(p.is_absolute() ? p : fs::path(base_dir) / p);
}

namespace {

// a name with no '/' and no extension that a built-in robot has means that robot (load_robot)
bool names_builtin(const std::string& urdf) {
  return urdf.find('/') == std::string::npos && fs::path(urdf).extension().empty() && is_builtin_robot(urdf);
}

// a xacro text expanded with the load's arguments and package paths
XacroExpansion expand(const std::string& source, const std::string& text, const RobotLoadOptions& options) {
  XacroOptions xacro_options;
  xacro_options.args = options.xacro_args;
  xacro_options.package_dirs = search_dirs(options);
  return expand_xacro(source, text, xacro_options);
}

// URDF text (no xacro left) into the model
RobotModel load_urdf_text(const std::string& xml, const std::string& source, const std::string& base_dir,
                          const RobotLoadOptions& options, Diagnostics* diagnostics) {
  auto fail = [&](const std::string& what, const std::string& hint) {
    throw InputError(Problem{{source, 0, 0, {}}, what, hint});
  };

  // a robot description is a few levels deep: far deeper is no URDF (and would overflow the parser)
  if (const auto [depth, line] = xml_depth(xml); depth > kMaxUrdfDepth)
    throw InputError(Problem{{source, line, 0, {}}, fmt::format("elements nested {} deep (reached here), more than the {} a URDF may be", depth, kMaxUrdfDepth),
                             "check that the file is a URDF"});
  // parse; urdfdom's own messages explain what is malformed
  urdf::ModelInterfaceSharedPtr urdf_model;
  {
    CapturedConsole console;
    // (TinyXML steps over a UTF-8 lead byte's whole sequence: one at the very end would take it past the
    // terminator; NULs after the text keep such a read inside the buffer)
    std::string padded = xml;
    padded.append(8, '\0');
    urdf_model = urdf::parseURDF(padded);
    if (!urdf_model) {
      const std::string why = console.joined();
      fail("not a valid URDF" + (why.empty() ? std::string() : ": " + why),
           "check that the file is a complete URDF (<robot> with <link> and <joint> elements)");
    }
  }
  // urdfdom's links hold their children by shared pointers: a cycle of links (a URDF error we report)
  // would keep them alive after the model goes, so the links are cut apart when the model is done with
  struct CutLinks {
    const urdf::ModelInterfaceSharedPtr& model;
    ~CutLinks() {
      for (auto& [name, link] : model->links_) {
        link->child_links.clear();
        link->child_joints.clear();
      }
    }
  } cut_links{urdf_model};
  const urdf::LinkConstSharedPtr root = urdf_model->getRoot();
  if (!root) fail("the URDF has no root link", "a URDF needs one link that is nobody's child");

  RobotModel model;
  model.name = urdf_model->getName();
  model.source = source;
  model.root_link = root->name;
  model.tip_frame = options.tip;

  // the tip and the chain root -> tip
  const urdf::LinkConstSharedPtr tip = urdf_model->getLink(options.tip);
  if (!tip) {
    std::vector<std::string> names;
    for (const auto& kv : urdf_model->links_) names.push_back(kv.first);
    throw InputError(Problem{{source, 0, 0, "tip"},
                             fmt::format("tip frame '{}' is not a link of robot '{}'{}", options.tip, model.name,
                                         did_you_mean(options.tip, names)),
                             "frames in the model: " + quoted_list(names)});
  }
  std::vector<urdf::LinkConstSharedPtr> chain;  // root .. tip
  std::set<std::string> seen;
  for (urdf::LinkConstSharedPtr l = tip; l; l = l->getParent()) {
    if (!seen.insert(l->name).second)  // (a cycle of parents would never reach the root)
      fail(fmt::format("the links form a cycle through '{}'", l->name), "every link has one parent; the root has none");
    chain.insert(chain.begin(), l);
  }
  std::set<std::string> on_chain;
  for (const auto& l : chain) on_chain.insert(l->name);

  auto is_movable = [](int type) {
    return type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS || type == urdf::Joint::PRISMATIC;
  };
  if (std::none_of(chain.begin() + 1, chain.end(), [&](const urdf::LinkConstSharedPtr& l) {
        return l->parent_joint && is_movable(l->parent_joint->type);
      }))
    fail(fmt::format("no movable joint between root '{}' and tip '{}'", model.root_link, model.tip_frame),
         "choose a tip frame at the end of the arm, such as tool0");
  auto type_name = [](int type) -> std::string {
    switch (type) {
      case urdf::Joint::REVOLUTE: return "revolute";
      case urdf::Joint::CONTINUOUS: return "continuous";
      case urdf::Joint::PRISMATIC: return "prismatic";
      case urdf::Joint::FLOATING: return "floating";
      case urdf::Joint::PLANAR: return "planar";
      case urdf::Joint::FIXED: return "fixed";
      default: return "unknown";
    }
  };

  model.source_lines = element_lines(xml);
  auto option_key = [&](const std::string& key) { return option_location(options, key); };
  // every problem of the robot is gathered, then reported at once
  std::vector<Problem> problems;
  std::vector<std::string> movable_names, link_names;
  for (const auto& [name, joint] : urdf_model->joints_)
    if (is_movable(joint->type)) movable_names.push_back(name);
  for (const auto& [name, link] : urdf_model->links_) link_names.push_back(name);
  for (const auto& [name, held] : options.locked_joints) {
    const auto j = urdf_model->getJoint(name);
    const std::string key = "robot.locked_joints." + name;
    if (!j || !is_movable(j->type)) {
      problems.push_back({option_key(key), fmt::format("no movable joint '{}' in the URDF{}", name, did_you_mean(name, movable_names)),
                          "movable joints: " + quoted_list(movable_names)});
      continue;
    }
    const bool prismatic = j->type == urdf::Joint::PRISMATIC;
    const double shown = held.degrees ? held.value * 180 / M_PI : held.value;  // as the study wrote it
    const char* unit = held.degrees ? "deg" : "m";
    if (prismatic == held.degrees) {
      problems.push_back({option_key(key), fmt::format("value_{} for the {} joint '{}'", unit, type_name(j->type), name),
                          prismatic ? "a prismatic joint is held at value_m (metres)" : "a revolute joint is held at value_deg (degrees)"});
    } else if (j->type != urdf::Joint::CONTINUOUS && j->limits && (held.value < j->limits->lower || held.value > j->limits->upper)) {
      const double scale = held.degrees ? 180 / M_PI : 1.0;
      problems.push_back({option_key(key),
                          fmt::format("{:.6g} {} is outside the joint's limits [{:.6g}, {:.6g}] {}", shown, unit, j->limits->lower * scale,
                                      j->limits->upper * scale, unit),
                          "lock it at a value inside its limits"});
    }
  }
  for (const auto& [name, inertia] : options.links)
    if (!urdf_model->getLink(name))
      problems.push_back({option_key("robot.links." + name), fmt::format("no link '{}' in the URDF{}", name, did_you_mean(name, link_names)),
                          "links: " + quoted_list(link_names)});

  // bodies along the chain: body 0 is the root, every movable joint starts a new body
  const std::vector<std::string> dirs = search_dirs(options);
  model.bodies.push_back(Body{root->name, {}, {}, {}, {}});

  // the link's mass properties in its own frame: robot.links, else its <inertial>
  auto link_inertia = [&](const urdf::Link& link) -> MassProperties {
    if (const auto it = options.links.find(link.name); it != options.links.end()) {
      check_inertial(it->second.mass, it->second.inertia, option_key("robot.links." + link.name), problems, diagnostics);
      return {it->second.mass, it->second.com, it->second.inertia};
    }
    if (!link.inertial) return {};
    const urdf::Inertial& in = *link.inertial;
    check_inertial(in.mass, inertia_matrix(in), model.where("link", link.name, link.name + " <inertial>"), problems,
                   diagnostics);
    return link_mass_properties(link);
  };

  // depth-first over the whole tree, in the order urdfdom lists children
  std::set<std::string> visited;
  std::function<void(const urdf::Link&, int, const Pose&)> visit = [&](const urdf::Link& link, int body, const Pose& X_BL) {
    if (!visited.insert(link.name).second)  // (a link reached twice: a cycle, or two parents)
      throw InputError(Problem{model.where("link", link.name, link.name),
                               fmt::format("link '{}' is reached twice from the root: the links form a cycle or it has two parents", link.name),
                               "every link has one parent joint; the root has none"});
    model.frames.push_back(Frame{link.name, body, X_BL});
    Body& b = model.bodies[static_cast<std::size_t>(body)];
    b.links.push_back(link.name);
    b.mass_properties = b.mass_properties.combined_with(link_inertia(link).expressed_in(X_BL));
    for (const auto& c : link.collision_array)
      if (c && c->geometry)
        b.collisions.push_back(to_geometry(*c->geometry, link.name, X_BL * to_pose(c->origin), base_dir, dirs,
                                           model.where("link", link.name, link.name + " <collision>"), diagnostics));
    for (const auto& v : link.visual_array)
      if (v && v->geometry)
        b.visuals.push_back(to_geometry(*v->geometry, link.name, X_BL * to_pose(v->origin), base_dir, dirs,
                                        model.where("link", link.name, link.name + " <visual>"), nullptr));  // (drawn only where found)

    for (const auto& child : link.child_links) {
      const urdf::Joint& j = *child->parent_joint;
      const Pose X_LJ = to_pose(j.parent_to_joint_origin_transform);
      const SourceLocation where = model.where("joint", j.name, j.name);
      if (j.type == urdf::Joint::FIXED) {
        visit(*child, body, X_BL * X_LJ);
        continue;
      }
      // (a joint with a problem is followed as a fixed one, so that the problems beyond it are found too)
      if (!is_movable(j.type)) {
        problems.push_back({where, fmt::format("unsupported joint type '{}' (from '{}' to '{}')", type_name(j.type), j.parent_link_name, j.child_link_name),
                            "wearplace models revolute, continuous, prismatic and fixed joints; lock it with robot.locked_joints"});
        visit(*child, body, X_BL * X_LJ);
        continue;
      }
      Vector3 axis = to_eigen(j.axis);
      if (!(axis.norm() > 1e-12)) {
        problems.push_back({model.where("joint", j.name, j.name + " <axis>"), "the axis is zero",
                            "give a non-zero axis, such as xyz=\"0 0 1\""});
        axis = Vector3::UnitZ();
      }
      if (const auto locked = options.locked_joints.find(j.name); locked != options.locked_joints.end()) {
        // held fixed at its value: a fixed joint there
        model.locked.push_back({j.name, locked->second.value});
        visit(*child, body, X_BL * X_LJ * joint_motion(axis.normalized(), j.type != urdf::Joint::PRISMATIC, locked->second.value));
        continue;
      }
      if (on_chain.count(child->name) == 0) {
        problems.push_back({where,
                            fmt::format("movable joint '{}' ({}, from '{}' to '{}') is off the chain '{}' -> '{}'", j.name, type_name(j.type),
                                        j.parent_link_name, j.child_link_name, model.root_link, model.tip_frame),
                            "wearplace models the serial chain from the root to the tip only: lock it with robot.locked_joints "
                            "(e.g. {" + j.name + ": {value_deg: 0}}), or choose a tip past it"});
        visit(*child, body, X_BL * X_LJ);
        continue;
      }
      Joint joint;
      joint.name = j.name;
      joint.type = j.type == urdf::Joint::REVOLUTE     ? JointType::kRevolute
                   : j.type == urdf::Joint::CONTINUOUS ? JointType::kContinuous
                                                       : JointType::kPrismatic;
      joint.X_PJ = X_BL * X_LJ;
      joint.axis_J = axis.normalized();
      if (j.limits) {
        joint.velocity_limit = j.limits->velocity;
        joint.effort_limit = j.limits->effort;
        if (joint.type != JointType::kContinuous) {
          joint.q_min = j.limits->lower;
          joint.q_max = j.limits->upper;
          if (!(joint.q_min <= joint.q_max))
            problems.push_back({model.where("joint", j.name, j.name + " <limit>"),
                                fmt::format("lower limit {} is above upper limit {}", joint.q_min, joint.q_max), "swap them"});
        }
      }
      joint.tau_max = joint.effort_limit;
      joint.omega_max = joint.velocity_limit;
      if (j.dynamics) {
        joint.drive.viscous = j.dynamics->damping;
        joint.drive.coulomb = j.dynamics->friction;
        if (!std::isfinite(joint.drive.viscous) || !std::isfinite(joint.drive.coulomb) || joint.drive.viscous < 0.0 || joint.drive.coulomb < 0.0)
          problems.push_back({model.where("joint", j.name, j.name + " <dynamics>"),
                              fmt::format("damping {} and friction {} must be numbers >= 0", joint.drive.viscous, joint.drive.coulomb),
                              "fix the <dynamics> element, or give the drive with robot.drives"});
      }
      model.joints.push_back(joint);
      model.bodies.push_back(Body{child->name, {}, {}, {}, {}});
      visit(*child, static_cast<int>(model.bodies.size()) - 1, Pose::Identity());
    }
  };
  visit(*root, 0, Pose::Identity());
  if (model.joints.empty() && problems.empty())
    problems.push_back({{source, 0, 0, {}}, fmt::format("no movable joint between root '{}' and tip '{}' once the locked joints are fixed",
                                                        model.root_link, model.tip_frame),
                        "choose a tip frame at the end of the arm, such as tool0"});
  apply_limit_overrides(model, options, problems);
  if (!problems.empty()) throw InputError(std::move(problems));
  model.tip_index = *model.find_frame(options.tip);
  if (!options.srdf.empty()) model.disabled_collisions = load_srdf_disabled_collisions(options.srdf);
  return model;
}

}  // namespace

RobotModel load_robot_from_string(const std::string& xml, const std::string& source, const std::string& base_dir,
                                  const RobotLoadOptions& options, Diagnostics* diagnostics) {
  if (!looks_like_xacro(source, xml)) return load_urdf_text(xml, source, base_dir, options, diagnostics);
  // expanded here, then read as the URDF it gives (its lines are the expansion's, said in messages)
  const XacroExpansion expansion = expand(source, xml, options);
  if (diagnostics)
    for (const std::string& m : expansion.messages) diagnostics->note({source, 0, 0, {}}, "xacro: " + m);
  return load_urdf_text(expansion.urdf, source + " (as expanded)", base_dir, options, diagnostics);
}

RobotModel load_robot(const std::string& urdf, const RobotLoadOptions& options, Diagnostics* diagnostics) {
  const bool plain_name = urdf.find('/') == std::string::npos && fs::path(urdf).extension().empty();
  if (names_builtin(urdf))
    return load_robot_from_string(builtin_robot_urdf(urdf), "builtin:" + urdf, ".", options, diagnostics);
  std::error_code ec;
  if (!fs::exists(urdf, ec)) {
    if (ec && ec != std::errc::no_such_file_or_directory)
      throw InputError(Problem{{urdf, 0, 0, {}}, "cannot be read: " + ec.message(), "give the path of the .urdf file"});
    std::string hint = "give a path to a .urdf file, or a built-in robot: " + quoted_list(builtin_robot_names());
    if (plain_name) hint = fmt::format("no such file either{}; {}", did_you_mean(urdf, builtin_robot_names()), hint);
    throw InputError(Problem{{urdf, 0, 0, {}}, plain_name ? "is not a built-in robot" : "no such file", hint});
  }
  if (fs::is_directory(urdf, ec))
    throw InputError(Problem{{urdf, 0, 0, {}}, "is a directory, not a URDF file", "give the path of the .urdf file"});
  const std::string text = io::read_file(urdf).value_or(std::string());
  if (text.empty()) throw InputError(Problem{{urdf, 0, 0, {}}, "the file is empty or cannot be read", "check the file"});
  const std::string base_dir = fs::path(urdf).parent_path().string();
  return load_robot_from_string(text, urdf, base_dir.empty() ? "." : base_dir, options, diagnostics);
}

std::string robot_description_text(const std::string& urdf, const RobotLoadOptions& options) {
  if (names_builtin(urdf)) return builtin_robot_urdf(urdf);
  const std::optional<std::string> text = io::read_file(urdf);
  if (!text || text->empty()) throw InputError(Problem{{urdf, 0, 0, {}}, "the file is missing, empty or cannot be read", "give the path of the .urdf or .xacro file"});
  if (!looks_like_xacro(urdf, *text)) return *text;
  return expand(urdf, *text, options).urdf;
}

}  // namespace wearplace
