#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include <fmt/format.h>

#include "core/text.hpp"
#include "io/pose_keys.hpp"
#include "path/path_file.hpp"
#include "path/pose_csv.hpp"
#include "path/urscript.hpp"
#include "study/study.hpp"

namespace wearplace {

std::string slug(const std::string& name) {
  std::string out;
  for (unsigned char c : name) {
    if (std::isalnum(c)) out += static_cast<char>(std::tolower(c));
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "study" : out;
}

const std::vector<std::string>& rtde_fields() {
  static const std::vector<std::string> fields{"timestamp", "actual_q", "actual_qd", "target_q", "target_qd", "target_moment", "actual_current",
                                               "actual_TCP_pose"};
  return fields;
}

namespace {

using io::YamlNode;

std::string resolve(const std::string& base_dir, const std::string& file) {
  const std::filesystem::path p(file);
  return (p.is_relative() ? std::filesystem::path(base_dir) / p : p).lexically_normal().string();
}

double positive(const YamlNode& node, const std::string& unit) {
  const double v = node.as_double();
  if (!(v > 0.0) || !std::isfinite(v)) node.fail(fmt::format("must be a positive number of {}, got {}", unit, node.as_string()));
  return v;
}

double non_negative(const YamlNode& node, const std::string& unit) {
  const double v = node.as_double();
  if (!(v >= 0.0) || !std::isfinite(v)) node.fail(fmt::format("must be a number >= 0 of {}, got {}", unit, node.as_string()));
  return v;
}

// robot.redundancy: {free_joint: NAME, values_deg: [...] | values_m: [...] | samples: N}
void read_redundancy(const YamlNode& node, RedundancySpec& r) {
  if (!node.is_map()) node.fail("a map {free_joint, values_deg or samples}", "e.g. redundancy: {free_joint: panda_joint3, values_deg: [-30, 0, 30]}");
  node.check_keys({"free_joint", "values_deg", "values_m", "samples"});
  r.given = true;
  r.where = node.location();
  r.free_joint = node.get_string("free_joint", "");
  const int given = node.has("values_deg") + node.has("values_m") + node.has("samples");
  if (given > 1) node.fail("give one of values_deg, values_m (a prismatic free joint) or samples");
  for (const char* key : {"values_deg", "values_m"}) {
    const auto v = node.find(key);
    if (!v) continue;
    if (!v->is_sequence() || v->size() == 0) v->fail("a list of one or more values", "e.g. values_deg: [-30, 0, 30]");
    if (v->size() > static_cast<std::size_t>(kMaxRedundancySamples))
      v->fail(fmt::format("{} values: at most {} (each is a search of its own)", v->size(), kMaxRedundancySamples));
    r.values = v->as_doubles();
    r.degrees = std::string(key) == "values_deg";
    for (std::size_t i = 0; i < r.values.size(); ++i)
      for (std::size_t k = 0; k < i; ++k)
        if (r.values[k] == r.values[i]) v->at(i).fail(fmt::format("{} is given twice", v->at(i).as_string()), "give each value once");
  }
  if (const auto n = node.find("samples")) {
    const long v = n->as_int();
    if (v < 1 || v > kMaxRedundancySamples) n->fail(fmt::format("must be 1 to {}, got {}", kMaxRedundancySamples, v));
    r.samples = static_cast<int>(v);
  }
}

// robot.drives: {JOINT: {armature, viscous, coulomb, offset}}, or a file holding that map (what
// `wearplace calibrate` writes)
void read_drive_map(const YamlNode& map, std::map<std::string, Drive>& drives, std::map<std::string, SourceLocation>& where) {
  if (!map.is_map()) map.fail("a map of joint name to {armature, viscous, coulomb, offset}", "e.g. drives: {shoulder_pan_joint: {armature: 0.6, viscous: 4.0, coulomb: 2.5}}");
  for (const std::string& joint : map.keys()) {
    const YamlNode d = map.at(joint);
    d.check_keys({"armature", "viscous", "coulomb", "offset"});
    Drive drive;
    drive.armature = d.has("armature") ? non_negative(d.at("armature"), "kg m^2") : 0.0;
    drive.viscous = d.has("viscous") ? non_negative(d.at("viscous"), "N m s/rad") : 0.0;
    drive.coulomb = d.has("coulomb") ? non_negative(d.at("coulomb"), "N m") : 0.0;
    drive.offset = d.get_double("offset", 0.0);
    drives[joint] = drive;
    where["robot.drives." + joint] = d.location();
  }
}

void read_drives(const YamlNode& node, StudySpec& s) {
  if (!node.is_scalar()) return read_drive_map(node, s.robot_options.drives, s.robot_options.where);
  try {
    s.robot_options.drives = load_drive_file(resolve(s.base_dir, node.as_string()));
  } catch (const InputError& e) {
    node.fail(e);
  }
}

void read_criterion(const YamlNode& node, StudySpec& s) {
  node.check_keys({"torque"});
  if (const auto torque = node.find("torque")) {
    const std::string t = torque->as_string();
    if (t == "gear") s.criterion.torque = JointTorque::kGear;
    else if (t == "motor") s.criterion.torque = JointTorque::kMotor;
    else torque->fail(fmt::format("'{}' is not a torque the criterion reads", t),
                      "gear (the links' torque the gear transmits, the paper's; the default) or motor (with the drives' armature and friction: robot.drives)");
    s.criterion.where = torque->location();
  }
}

void read_robot(const YamlNode& node, StudySpec& s) {
  node.check_keys({"urdf", "tip", "package_paths", "srdf", "xacro_args", "limits", "locked_joints", "links", "drives", "redundancy", "tool"});
  s.robot_options.options_file = s.file;
  s.robot_urdf = node.get_string("urdf", "ur3");
  // a file path (not a built-in name) resolves against the study's folder
  if (s.robot_urdf.find('/') != std::string::npos || ends_with(s.robot_urdf, ".urdf") || ends_with(s.robot_urdf, ".xacro"))
    s.robot_urdf = resolve(s.base_dir, s.robot_urdf);
  s.robot_options.tip = node.get_string("tip", "tool0");
  if (const auto pp = node.find("package_paths"))
    for (std::size_t i = 0; i < pp->size(); ++i) s.robot_options.package_paths.push_back(resolve(s.base_dir, pp->at(i).as_string()));
  if (const auto args = node.find("xacro_args")) {
    if (!args->is_map()) args->fail("robot.xacro_args must be a map of NAME: VALUE", "e.g. xacro_args: {ur_type: ur5e, name: ur5e}");
    for (const std::string& key : args->keys()) s.robot_options.xacro_args[key] = args->at(key).as_string();
    s.robot_options.where["robot.xacro_args"] = args->location();
  }
  if (const auto srdf = node.find("srdf")) {
    s.robot_options.srdf = resolve(s.base_dir, srdf->as_string());
    s.robot_options.where["robot.srdf"] = srdf->location();
  }
  if (const auto limits = node.find("limits")) {
    limits->check_keys({"tau_max", "omega_max", "position_deg", "position_m"});
    for (const char* key : {"tau_max", "omega_max"}) {
      const auto m = limits->find(key);
      if (!m) continue;
      if (!m->is_map()) m->fail("a map of joint name to value", "e.g. tau_max: {shoulder_pan_joint: 56}");
      for (const std::string& joint : m->keys()) {
        (std::string(key) == "tau_max" ? s.robot_options.tau_max : s.robot_options.omega_max)[joint] =
            positive(m->at(joint), std::string(key) == "tau_max" ? "N m" : "rad/s");
        s.robot_options.where[fmt::format("robot.limits.{}.{}", key, joint)] = m->at(joint).location();
      }
    }
    // position limits: [lower, upper] in degrees for revolute joints, in metres for prismatic ones
    for (const char* key : {"position_deg", "position_m"}) {
      const auto m = limits->find(key);
      if (!m) continue;
      if (!m->is_map()) m->fail("a map of joint name to [lower, upper]", "e.g. position_deg: {shoulder_pan_joint: [-170, 170]}");
      const double scale = std::string(key) == "position_deg" ? M_PI / 180 : 1.0;
      for (const std::string& joint : m->keys()) {
        const std::vector<double> v = m->at(joint).as_doubles(2);
        if (!(v[0] <= v[1])) m->at(joint).fail(fmt::format("lower {} is above upper {}", v[0], v[1]), "give [lower, upper]");
        s.robot_options.position[joint] = {v[0] * scale, v[1] * scale};
        s.robot_options.where["robot.limits.position." + joint] = m->at(joint).location();
      }
    }
  }
  // joints held fixed: {name: value}, degrees for revolute joints (value_deg) or metres (value_m)
  if (const auto locked = node.find("locked_joints")) {
    if (!locked->is_map()) locked->fail("a map of joint name to its value", "e.g. locked_joints: {panda_finger_joint1: {value_m: 0.02}}");
    for (const std::string& joint : locked->keys()) {
      const YamlNode v = locked->at(joint);
      v.check_keys({"value_deg", "value_m"});
      if (v.has("value_deg") == v.has("value_m")) v.fail("give one of value_deg (a revolute joint) or value_m (a prismatic joint)");
      const bool degrees = v.has("value_deg");
      s.robot_options.locked_joints[joint] = {v.at(degrees ? "value_deg" : "value_m").as_double(), degrees};  // (as_double: SI)
      s.robot_options.where["robot.locked_joints." + joint] = v.location();
    }
  }
  if (const auto r = node.find("redundancy")) read_redundancy(*r, s.redundancy);
  // a link's mass properties, replacing or standing for its <inertial>
  if (const auto links = node.find("links")) {
    if (!links->is_map()) links->fail("a map of link name to {mass, com, inertia}", "e.g. links: {link_1: {mass: 4.2, com: [0, 0, 0.1], inertia: [0.02, 0.02, 0.01, 0, 0, 0]}}");
    for (const std::string& link : links->keys()) {
      const YamlNode l = links->at(link);
      l.check_keys({"mass", "com", "inertia"});
      RobotLoadOptions::LinkInertia in;
      in.mass = non_negative(l.at("mass"), "kg");
      in.com = l.get_vector3("com", Vector3::Zero());
      if (const auto I = l.find("inertia")) {
        const std::vector<double> v = I->as_doubles(6);  // ixx, iyy, izz, ixy, ixz, iyz, about the centre of mass
        in.inertia << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
      }
      s.robot_options.links[link] = in;
      s.robot_options.where["robot.links." + link] = l.location();
    }
  }
  if (const auto drives = node.find("drives")) read_drives(*drives, s);
  if (const auto tool = node.find("tool")) {
    tool->check_keys({"tcp_xyz", "tcp_rpy_deg", "mass", "com", "inertia", "capsules", "roll"});
    ToolSpec& t = s.tool;
    t.X_Tool0Tcp.translation() = tool->get_vector3("tcp_xyz", Vector3::Zero());
    if (const auto rpy = tool->find("tcp_rpy_deg")) t.X_Tool0Tcp.linear() = rotation_from_rpy(rpy->as_vector3());
    if (const auto m = tool->find("mass")) t.mass = non_negative(*m, "kg");
    t.com = tool->get_vector3("com", Vector3::Zero());
    t.where = tool->location();
    if (const auto I = tool->find("inertia")) {
      const std::vector<double> v = I->as_doubles(6);  // ixx, iyy, izz, ixy, ixz, iyz
      t.inertia << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
      t.where = I->location();
    }
    if (const auto caps = tool->find("capsules")) {
      if (!caps->is_sequence()) caps->fail("a list of {from, to, radius}", "e.g. - {from: [0, 0, 0], to: [0, 0, 0.1], radius: 0.02}");
      for (std::size_t i = 0; i < caps->size(); ++i) {
        const YamlNode c = caps->at(i);
        c.check_keys({"from", "to", "radius"});
        Capsule cap;
        cap.tool = true;
        cap.link = "tool";
        cap.a = c.at("from").as_vector3();
        cap.b = c.get_vector3("to", cap.a);
        cap.radius = positive(c.at("radius"), "metres");
        t.capsules.push_back(cap);
      }
    }
    if (const auto roll = tool->find("roll")) {
      roll->check_keys({"free", "samples"});
      t.roll.where = roll->location();
      t.roll.free = roll->get_bool("free", false);
      if (const auto n = roll->find("samples")) {
        const long v = n->as_int();
        if (v < 2 || v > kMaxRollSamples)
          n->fail(fmt::format("samples {} is not a count from 2 to {}", v, kMaxRollSamples), "e.g. 12 (every 30 degrees)");
        t.roll.samples = static_cast<int>(v);
      }
    }
  }
}

std::vector<int> read_segments(const YamlNode& node, std::size_t segment_count) {
  std::vector<int> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const long k = node.at(i).as_int();
    if (k < 1 || static_cast<std::size_t>(k) > segment_count)
      node.at(i).fail(fmt::format("segment {} does not exist: the path has segments 1 to {}", k, segment_count));
    out.push_back(static_cast<int>(k - 1));
  }
  return out;
}

bool is_csv_name(const std::string& file) {
  std::string lower = file;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ends_with(lower, ".csv");
}

// a path of timed poses: `path: FILE.csv`, or {csv: FILE | rtde_log: FILE, placement: {xyz, rpy_deg}, time_scale}
void read_recorded_path(const YamlNode& p, const StudySpec& s, TrajectorySpec& t) {
  RecordedPath r;
  std::optional<YamlNode> file_node = p;
  bool rtde = false;
  if (p.is_map()) {
    p.check_keys({"csv", "rtde_log", "placement", "time_scale"});
    const auto csv = p.find("csv"), log = p.find("rtde_log");
    if (csv && log) p.fail("both csv and rtde_log", "a recorded path comes from one file");
    rtde = log.has_value();
    file_node = rtde ? log : csv;
    if (const auto placement = p.find("placement")) {
      placement->check_keys({"xyz", "rpy_deg", "quaternion"});
      r.placement = io::read_pose(*placement);
    }
    if (const auto k = p.find("time_scale")) {
      r.time_scale = positive(*k, "(the file's times are multiplied by it)");
      if (r.time_scale < 0.01 || r.time_scale > 100) k->fail(fmt::format("time_scale {} is outside 0.01 to 100", r.time_scale), "e.g. 0.5 replays the path twice as fast");
    }
  }
  const std::string name = file_node->as_string();
  if (name.empty()) file_node->fail("an empty file name", "give the timed CSV or the RTDE log");
  const std::string file = resolve(s.base_dir, name);
  r.kind = rtde ? "RTDE log" : "timed CSV";
  try {
    r.samples = rtde ? import_rtde_tcp_poses(file, s.measurement.rtde_columns) : import_pose_csv(file);
  } catch (const InputError& e) {
    const Problem& first = e.problems().front();
    if (e.problems().size() == 1 && first.where.line == 0 && first.where.file == file)
      file_node->fail(fmt::format("{} '{}': {}", r.kind, file, first.what), first.hint);
    file_node->fail(e);
  }
  const double t0 = r.samples.front().t, k = r.time_scale;
  const Matrix3 R = r.placement.linear();
  for (PathSample& x : r.samples) {
    x.t = (x.t - t0) * k;
    x.p = r.placement * x.p;
    x.q = Eigen::Quaterniond(R * x.q.toRotationMatrix());
    x.v = R * x.v / k;
    x.w = R * x.w / k;
    x.a = R * x.a / (k * k);
    x.alpha = R * x.alpha / (k * k);
    x.sd /= k;
    x.sdd /= k * k;
  }
  for (std::size_t i = 1; i < r.samples.size(); ++i)
    if (r.samples[i].q.coeffs().dot(r.samples[i - 1].q.coeffs()) < 0) r.samples[i].q.coeffs() *= -1.0;
  t.path.file = file;
  t.path.name = t.name;
  t.path.where = p.location();
  t.recorded = std::move(r);
}

// a URScript program's tool path: `path: FILE.script`, or {urscript: FILE, placement: {xyz, rpy_deg}, lines: [FIRST, LAST]}
PathSpec read_urscript_path(const YamlNode& p, const StudySpec& s) {
  UrScriptOptions o;
  std::optional<YamlNode> file_node = p;
  if (p.is_map()) {
    p.check_keys({"urscript", "placement", "lines"});
    file_node = p.at("urscript");
    if (const auto placement = p.find("placement")) {
      placement->check_keys({"xyz", "rpy_deg", "quaternion"});
      o.placement = io::read_pose(*placement);
    }
    if (const auto lines = p.find("lines")) {
      const std::vector<double> v = lines->as_doubles(2);
      if (!(v[0] >= 1 && v[1] >= v[0] && v[1] < 1e9 && v[0] == std::floor(v[0]) && v[1] == std::floor(v[1])))
        lines->fail(fmt::format("lines [{}, {}] is not a range of line numbers", lines->at(0).as_string(), lines->at(1).as_string()),
                    "[FIRST, LAST], 1-based and inclusive");
      o.lines = std::make_pair(static_cast<int>(v[0]), static_cast<int>(v[1]));
    }
  }
  const std::string name = file_node->as_string();
  if (name.empty()) file_node->fail("an empty file name", "give the URScript program (.script)");
  o.where = file_node->location();
  const std::string file = resolve(s.base_dir, name);
  try {
    return load_urscript(file, o);
  } catch (const InputError& e) {
    const Problem& first = e.problems().front();
    if (e.problems().size() == 1 && first.where.line == 0 && first.where.file == file) file_node->fail(fmt::format("program '{}': {}", file, first.what), first.hint);
    file_node->fail(e);
  }
}

TrajectorySpec read_trajectory(const YamlNode& node, const StudySpec& s, std::size_t index) {
  node.check_keys({"name", "path", "speed", "weight", "process_wrench"});
  TrajectorySpec t;
  t.where = node.location();
  t.name = node.get_string("name", fmt::format("T{}", index + 1));
  const YamlNode p = node.at("path");
  const bool program = (p.is_scalar() && ends_with(p.as_string(), ".script")) || (p.is_map() && p.has("urscript"));
  if ((p.is_scalar() && is_csv_name(p.as_string())) || (p.is_map() && (p.has("csv") || p.has("rtde_log")))) {
    read_recorded_path(p, s, t);
  } else if (program) {
    t.path = read_urscript_path(p, s);
  } else if (p.is_scalar()) {
    if (p.as_string().empty()) p.fail("an empty file name", "give a path file (docs/path-format.md), or the path inline");
    const std::string file = resolve(s.base_dir, p.as_string());
    try {
      t.path = load_path_file(file);
    } catch (const InputError& e) {
      // a path file that cannot be read at all is named at the study's key that names it
      const Problem& first = e.problems().front();
      if (e.problems().size() == 1 && first.where.line == 0 && first.where.file == file)
        p.fail(fmt::format("path file '{}': {}", file, first.what), first.hint);
      p.fail(e);  // the path's problems after those of the study found so far
    }
  } else {
    t.path = read_path(p);
  }
  if (t.path.name.empty()) t.path.name = t.name;
  if (t.recorded) {
    if (const auto sp = node.find("speed"))
      sp->fail(fmt::format("a {} keeps its own times: speed does not apply", t.recorded->kind),
               "leave speed out; path: {csv: FILE, time_scale: 0.5} replays it twice as fast");
    const std::vector<PathSample>& r = t.recorded->samples;
    t.speed = r.back().s / r.back().t;  // the mean speed
  } else {
    if (program && node.has("speed"))
      node.at("speed").fail("a URScript program's moves keep their own speeds (v): speed does not apply", "leave speed out, or change the program's v");
    t.speed = node.has("speed") ? positive(node.at("speed"), "m/s") : t.path.timing.speed;
    t.path.timing.speed = t.speed;
  }
  if (const auto w = node.find("weight")) t.weight = positive(*w, "uses (a relative frequency)");
  if (const auto ws = node.find("process_wrench")) {
    if (!ws->is_sequence()) ws->fail("a list of {segments, force, torque}", "e.g. - {segments: [2, 3], force: [0, 0, -20]}");
    for (std::size_t i = 0; i < ws->size(); ++i) {
      const YamlNode w = ws->at(i);
      w.check_keys({"segments", "force", "torque"});
      ProcessWrench pw;
      if (const auto seg = w.find("segments")) {
        if (t.recorded) seg->fail(fmt::format("a {} has no segments", t.recorded->kind), "give the wrench without segments: it then acts along the whole path");
        pw.segments = read_segments(*seg, t.path.segments.size());
      }
      pw.W_Tcp.force = w.get_vector3("force", Vector3::Zero());
      pw.W_Tcp.torque = w.get_vector3("torque", Vector3::Zero());
      t.wrenches.push_back(pw);
    }
  }
  return t;
}

Mounting read_mounting(const YamlNode& node) {
  Mounting m;
  if (node.is_scalar()) {
    const std::string name = node.as_string();
    if (name == "floor") {
      m.name = "floor";
    } else if (name == "ceiling") {
      m.name = "ceiling";
      m.R = Eigen::AngleAxisd(M_PI, Vector3::UnitX()).toRotationMatrix();
    } else {
      node.fail(fmt::format("unknown mounting '{}'{}", name, did_you_mean(name, {"floor", "ceiling"})),
                "use floor, ceiling, {wall: +x} (or -x, +y, -y) or {rpy_deg: [r, p, y]}");
    }
    return m;
  }
  node.check_keys({"wall", "rpy_deg"});
  if (const auto wall = node.find("wall")) {
    // the base's z axis points along the given horizontal direction (a 90 degree tilt)
    const std::string d = wall->as_string();
    const std::vector<std::string> dirs = {"+x", "-x", "+y", "-y"};
    if (std::find(dirs.begin(), dirs.end(), d) == dirs.end()) wall->fail(fmt::format("wall direction '{}' is not one of +x, -x, +y, -y", d));
    m.name = "wall" + d;
    const double sign = d[0] == '+' ? 1.0 : -1.0;
    m.R = d[1] == 'x' ? Eigen::AngleAxisd(sign * M_PI / 2, Vector3::UnitY()).toRotationMatrix()
                      : Eigen::AngleAxisd(-sign * M_PI / 2, Vector3::UnitX()).toRotationMatrix();
  } else {
    const Vector3 rpy = node.at("rpy_deg").as_vector3();
    m.name = fmt::format("rpy({:g},{:g},{:g})", rpy.x() * 180 / M_PI, rpy.y() * 180 / M_PI, rpy.z() * 180 / M_PI);
    m.R = rotation_from_rpy(rpy);
  }
  return m;
}

BoxRegion read_box(const YamlNode& node) {
  node.check_keys({"min", "max"});
  BoxRegion b{node.at("min").as_vector3(), node.at("max").as_vector3()};
  if (!((b.max - b.min).array() >= 0).all()) node.fail("min must not exceed max on any axis");
  return b;
}

// search.refine: false, true, or {starts, max_evaluations, tolerance_m}
void read_refine(const YamlNode& node, SearchSpec::Refine& r) {
  r.where = node.location();
  if (!node.is_map()) {
    r.enabled = node.as_bool();
    return;
  }
  node.check_keys({"starts", "max_evaluations", "tolerance_m"});
  auto count = [&](const char* key, int fallback, int most, const char* example) {
    const auto n = node.find(key);
    if (!n) return fallback;
    const long v = n->as_int();
    if (v < 1 || v > most) n->fail(fmt::format("{} {} is not a count from 1 to {}", key, v, most), fmt::format("e.g. {}", example));
    return static_cast<int>(v);
  };
  r.starts = count("starts", r.starts, kMaxRefineStarts, "5");
  r.max_evaluations = count("max_evaluations", r.max_evaluations, kMaxRefineEvaluations, "200");
  if (const auto t = node.find("tolerance_m")) {
    r.tolerance_m = positive(*t, "metres");
    if (r.tolerance_m < 1e-6 || r.tolerance_m > 0.1)
      t->fail(fmt::format("tolerance_m {} m is not between 1 um and 0.1 m", r.tolerance_m), "e.g. 0.0005 (half a millimetre)");
  }
}

void read_search(const YamlNode& node, StudySpec& s) {
  node.check_keys({"region", "keep_out", "spacing", "anchor", "height", "mounting", "yaw_deg", "branches", "reference",
                   "max_candidates", "refine"});
  SearchSpec& g = s.search;
  g.where = node.location();
  if (const auto r = node.find("region")) {
    if (r->has("polygon")) {
      r->check_keys({"polygon", "z"});
      const YamlNode poly = r->at("polygon");
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const std::vector<double> xy = poly.at(i).as_doubles(2);
        g.polygon.emplace_back(xy[0], xy[1]);
      }
      if (g.polygon.size() < 3) poly.fail("a polygon needs at least 3 points [x, y]");
      const std::vector<double> z = r->at("z").as_doubles(2);
      BoxRegion box{Vector3(1e300, 1e300, z[0]), Vector3(-1e300, -1e300, z[1])};
      for (const auto& p : g.polygon) {
        box.min.head<2>() = box.min.head<2>().cwiseMin(p);
        box.max.head<2>() = box.max.head<2>().cwiseMax(p);
      }
      if (z[1] < z[0]) r->at("z").fail("z is [low, high]");
      g.region = box;
    } else {
      g.region = read_box(*r);
    }
  }
  if (const auto k = node.find("keep_out"))
    for (std::size_t i = 0; i < k->size(); ++i) g.keep_out.push_back(read_box(k->at(i)));
  if (const auto sp = node.find("spacing")) {
    g.spacing = positive(*sp, "metres");
    if (g.spacing < 0.001) sp->fail(fmt::format("spacing {} m is below 1 mm", g.spacing), "the paper uses 0.03 m");
  }
  g.anchor = node.get_vector3("anchor", Vector3::Zero());
  if (const auto h = node.find("height")) g.height = h->as_double();
  // (an empty list where a value is needed is an error, not the default)
  if (const auto m = node.find("mounting")) {
    if (m->is_sequence()) {
      if (m->size() == 0) m->fail("an empty list of mountings", "give at least one, e.g. [floor], or leave the key out for floor");
      for (std::size_t i = 0; i < m->size(); ++i) g.mountings.push_back(read_mounting(m->at(i)));
    } else {
      g.mountings.push_back(read_mounting(*m));
    }
  }
  if (g.mountings.empty()) g.mountings.push_back(Mounting{"floor", Matrix3::Identity()});
  if (const auto y = node.find("yaw_deg")) {
    g.yaw = y->is_sequence() ? y->as_doubles() : std::vector<double>{y->as_double()};
    if (g.yaw.empty()) y->fail("an empty list of yaws", "give at least one, e.g. [0], or leave the key out for 0");
    for (const double yaw : g.yaw)
      if (!std::isfinite(yaw) || std::abs(yaw) > 4 * M_PI)
        y->fail(fmt::format("yaw {} deg is not an angle within one turn either way", yaw * 180 / M_PI), "give yaws in degrees, -360 to 360");
  }
  if (g.yaw.empty()) g.yaw.push_back(0.0);
  if (const auto b = node.find("branches")) {
    if (b->is_sequence()) {
      g.branches = SearchSpec::Branches::kList;
      if (b->size() == 0) b->fail("an empty list of branches", "give branch names (docs/kinematics.md), or best or all");
      for (std::size_t i = 0; i < b->size(); ++i) g.branch_list.push_back(b->at(i).as_string());
    } else {
      const std::string v = b->as_string();
      if (v == "best") g.branches = SearchSpec::Branches::kBest;
      else if (v == "all") g.branches = SearchSpec::Branches::kAll;
      else b->fail(fmt::format("branches '{}' is not best, all or a list of names{}", v, did_you_mean(v, {"best", "all"})));
    }
  }
  if (const auto r = node.find("reference")) {
    r->check_keys({"xyz", "mounting", "yaw_deg"});
    SearchSpec::Reference ref;
    ref.p = r->at("xyz").as_vector3();
    ref.mounting = r->has("mounting") ? read_mounting(r->at("mounting")) : g.mountings.front();
    ref.yaw = r->get_double("yaw_deg", 0.0);
    g.reference = ref;
  }
  if (const auto mc = node.find("max_candidates")) {
    g.max_candidates = mc->as_int();
    if (g.max_candidates < 1) mc->fail(fmt::format("max_candidates {} is not a positive count", g.max_candidates), "e.g. 5000000");
  }
  if (const auto r = node.find("refine")) read_refine(*r, g.refine);
}

void read_simulation(const YamlNode& node, StudySpec& s) {
  node.check_keys({"dt", "dynamics_every", "dynamics", "position_limits", "speed_limits", "singularity_threshold", "collisions",
                   "torque_limits"});
  SimulationSpec& sim = s.simulation;
  if (const auto dt = node.find("dt")) {
    sim.dt = positive(*dt, "seconds");
    if (sim.dt > 0.1) dt->fail(fmt::format("dt {} s is coarser than 0.1 s", sim.dt), "the UR controller runs at 0.008 s");
  }
  if (const auto n = node.find("dynamics_every")) {
    const long v = n->as_int();
    if (v < 1 || v > 100) n->fail("dynamics_every is a whole number from 1 to 100");
    sim.dynamics_every = static_cast<int>(v);
  }
  sim.position_limits = node.get_bool("position_limits", true);
  sim.speed_limits = node.get_bool("speed_limits", true);
  if (const auto t = node.find("singularity_threshold")) {
    sim.singularity_threshold = non_negative(*t, "(dimensionless)");
    sim.singularity = sim.singularity_threshold > 0;
  }
  sim.collisions = node.get_bool("collisions", true);
  sim.torque_limits = node.get_bool("torque_limits", false);
  if (const auto engine = node.find("dynamics")) {
    const std::string name = engine->as_string();
    if (name != "newton-euler" && name != "simbody")
      engine->fail(fmt::format("unknown dynamics engine '{}'{}", name, did_you_mean(name, {"newton-euler", "simbody"})),
                   "newton-euler (the default, checked against Simbody) or simbody (Simbody at every dynamics sample)");
    sim.simbody_dynamics = name == "simbody";
  }
}

// measurement: {rtde_columns: {FIELD: COLUMN, ...}, torque_constants_Nm_per_A: [k1, ..., kN]}
void read_measurement(const YamlNode& node, MeasurementSpec& m) {
  if (!node.is_map()) node.fail("measurement is a mapping", "e.g. measurement: {rtde_columns: {timestamp: time, actual_q: \"q{J}\"}}");
  node.check_keys({"rtde_columns", "torque_constants_Nm_per_A"});
  m.where = node.location();
  if (const auto c = node.find("rtde_columns")) {
    if (!c->is_map()) c->fail("rtde_columns maps RTDE fields to the recorder's column names", "e.g. {timestamp: time, actual_q: \"q{J}\"}");
    c->check_keys(rtde_fields());
    for (const std::string& field : c->keys()) {
      const YamlNode name = c->at(field);
      const std::string column = name.as_string();
      if (column.empty()) name.fail("an empty column name", "give the recorder's name of the column");
      const bool vector = field != "timestamp";
      if (vector && column.find("{j}") == std::string::npos && column.find("{J}") == std::string::npos)
        name.fail(fmt::format("'{}' names one column, {} has one per joint", column, field),
                  "put {j} (0-based) or {J} (1-based) where the joint's number goes, e.g. \"q{J}\"");
      m.rtde_columns[field] = column;
    }
  }
  if (const auto k = node.find("torque_constants_Nm_per_A")) {
    m.torque_constants = k->as_doubles();
    if (m.torque_constants.empty()) k->fail("an empty list", "give one torque constant per joint (N m per A)");
    for (std::size_t j = 0; j < m.torque_constants.size(); ++j)
      if (!(m.torque_constants[j] > 0) || !std::isfinite(m.torque_constants[j]))
        k->at(j).fail(fmt::format("torque constant {} is not a positive number of N m per A", k->at(j).as_string()));
  }
}

StudySpec read_study(const io::YamlDocument& doc, const std::string& base_dir) {
  const YamlNode root = doc.root();
  if (!root.is_map()) root.fail("a study is a mapping of keys", "start from `wearplace init DIR` or examples/ur3-paper/study.yaml");
  root.check_keys({"name", "robot", "gravity", "cell", "trajectories", "search", "simulation", "criterion", "measurement"});
  StudySpec s;
  s.file = doc.file();
  s.base_dir = base_dir;
  s.name = root.get_string("name", std::filesystem::path(doc.file()).stem().string());
  if (const auto r = root.find("robot")) read_robot(*r, s);
  s.gravity = root.get_vector3("gravity", s.gravity);
  if (const auto c = root.find("cell")) {
    if (c->is_scalar()) s.cell = load_cell_file(resolve(base_dir, c->as_string()));
    else s.cell = read_cell(*c, base_dir);
  }
  if (const auto m = root.find("measurement")) read_measurement(*m, s.measurement);  // (a recorded path reads its columns)
  const YamlNode trajectories = root.at("trajectories");
  if (!trajectories.is_sequence() || trajectories.size() == 0)
    trajectories.fail("trajectories is a non-empty list", "e.g. - {name: A1, path: paths/A.yaml, speed: 0.1}");
  std::set<std::string> names;
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    TrajectorySpec t = read_trajectory(trajectories.at(i), s, i);
    if (!names.insert(t.name).second) trajectories.at(i).fail(fmt::format("trajectory name '{}' is used twice", t.name));
    s.trajectories.push_back(std::move(t));
  }
  if (const auto g = root.find("search")) read_search(*g, s);
  if (s.search.mountings.empty()) s.search.mountings.push_back(Mounting{"floor", Matrix3::Identity()});
  if (s.search.yaw.empty()) s.search.yaw.push_back(0.0);
  if (const auto sim = root.find("simulation")) read_simulation(*sim, s);
  if (const auto criterion = root.find("criterion")) read_criterion(*criterion, s);
  doc.finish();
  return s;
}

}  // namespace

std::map<std::string, Drive> load_drive_file(const std::string& file) {
  const io::YamlDocument doc = io::YamlDocument::load_file(file);
  std::map<std::string, Drive> drives;
  std::map<std::string, SourceLocation> where;
  read_drive_map(doc.root(), drives, where);
  doc.finish();
  return drives;
}

StudySpec load_study_file(const std::string& file) {
  const io::YamlDocument doc = io::YamlDocument::load_file(file);
  return read_study(doc, std::filesystem::path(file).parent_path().string());
}

StudySpec parse_study(const std::string& text, const std::string& name, const std::string& base_dir) {
  return read_study(io::YamlDocument::parse(text, name), base_dir);
}

}  // namespace wearplace
