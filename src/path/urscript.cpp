#include "path/urscript.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "core/text.hpp"
#include "io/read_file.hpp"

namespace wearplace {

namespace {

// UR's defaults for movel, movep and movec (the URScript manual)
constexpr double kDefaultAccel = 1.2;   // m/s^2
constexpr double kDefaultSpeed = 0.25;  // m/s

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

struct Pose6 {
  Vector3 p = Vector3::Zero();
  Matrix3 R = Matrix3::Identity();
};

// One line's statement, read: where it is, and how it fails
class Statement {
 public:
  Statement(std::string text, const std::string& file, int line) : text_(std::move(text)), where_{file, line, 0, {}} {}
  const std::string& text() const { return text_; }
  const SourceLocation& where() const { return where_; }
  [[noreturn]] void fail(const std::string& what, const std::string& hint = {}) const { throw InputError(Problem{where_, what, hint}); }

  double number(const std::string& s) const {
    double v = 0.0;
    if (parse_decimal(trim(s), v) != DecimalParse::kOk || !std::isfinite(v)) fail(fmt::format("'{}' is not a number", trim(s)), "write a decimal number");
    return v;
  }

  // p[x, y, z, rx, ry, rz], or a variable assigned one
  Pose6 pose(const std::string& arg, const std::map<std::string, Pose6>& variables) const {
    const std::string a = trim(arg);
    if (a.size() > 2 && a[0] == 'p' && a[1] == '[' && a.back() == ']') {
      std::vector<double> v;
      std::stringstream in(a.substr(2, a.size() - 3));
      std::string item;
      while (std::getline(in, item, ',')) v.push_back(number(item));
      if (v.size() != 6) fail(fmt::format("a pose has 6 numbers, '{}' has {}", a, v.size()), "p[x, y, z, rx, ry, rz]: metres and a rotation vector (rad)");
      Pose6 x;
      x.p = Vector3(v[0], v[1], v[2]);
      x.R = rotation_from_vector(Vector3(v[3], v[4], v[5]));
      return x;
    }
    const auto it = variables.find(a);
    if (it == variables.end()) {
      std::vector<std::string> names;
      for (const auto& [n, p] : variables) names.push_back(n);
      fail(fmt::format("'{}' is neither a pose p[...] nor a variable assigned one above{}", a, did_you_mean(a, names)),
           "assign the variable a pose before the move, e.g. wp1 = p[0.3, 0.1, 0.2, 3.1416, 0, 0]");
    }
    return it->second;
  }

 private:
  std::string text_;
  SourceLocation where_;
};

// the arguments of a call, split at the top level's commas
std::vector<std::string> split_arguments(const std::string& inside) {
  std::vector<std::string> out;
  int depth = 0;
  std::string current;
  for (char c : inside) {
    if (c == '[' || c == '(') ++depth;
    if (c == ']' || c == ')') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(trim(current));
      current.clear();
    } else {
      current += c;
    }
  }
  if (!trim(current).empty()) out.push_back(trim(current));
  return out;
}

// A move's target(s) and its a, v, r (positional after the poses, or by name)
struct Move {
  std::string kind;  // movel, movep, movec
  std::vector<Pose6> poses;
  double a = kDefaultAccel, v = kDefaultSpeed, r = 0.0;
  SourceLocation where;
};

Move read_move(const Statement& s, const std::string& kind, const std::string& inside, const std::map<std::string, Pose6>& variables) {
  Move m;
  m.kind = kind;
  m.where = s.where();
  m.where.key = kind;
  const std::vector<std::string> args = split_arguments(inside);
  const std::size_t poses = kind == "movec" ? 2 : 1;
  if (args.size() < poses) s.fail(fmt::format("{} needs {}", kind, poses == 2 ? "a via pose and a target pose" : "a target pose"));
  for (std::size_t i = 0; i < poses; ++i) m.poses.push_back(s.pose(args[i], variables));
  // the parameters after the poses: movel(pose, a, v, t, r), movep(pose, a, v, r), movec(via, to, a, v, r, mode)
  const std::vector<std::string> order = kind == "movel" ? std::vector<std::string>{"a", "v", "t", "r"}
                                         : kind == "movep" ? std::vector<std::string>{"a", "v", "r"}
                                                           : std::vector<std::string>{"a", "v", "r", "mode"};
  for (std::size_t i = poses; i < args.size(); ++i) {
    std::string name, value = args[i];
    if (const std::size_t eq = args[i].find('='); eq != std::string::npos) {
      name = trim(args[i].substr(0, eq));
      value = args[i].substr(eq + 1);
    } else if (i - poses < order.size()) {
      name = order[i - poses];
    } else {
      s.fail(fmt::format("{} has {} arguments, more than it takes", kind, args.size()));
    }
    const double x = s.number(value);
    if (name == "a") m.a = x;
    else if (name == "v") m.v = x;
    else if (name == "r") m.r = x;
    else if (name == "t") {
      if (x != 0.0) s.fail(fmt::format("{} with t = {} s: a move timed by its duration", kind, x), "give it a and v instead (wearplace times moves by them)");
    } else if (name == "mode") {
      if (x != 0.0) s.fail("movec with mode 1 (a fixed tool orientation)", "use mode=0 (the orientation interpolated), the default");
    } else {
      s.fail(fmt::format("{} takes no argument '{}'{}", kind, name, did_you_mean(name, order)));
    }
  }
  if (!(m.a > 0)) s.fail(fmt::format("{}'s acceleration a = {} is not positive", kind, m.a), "m/s^2, e.g. a=1.2");
  if (!(m.v > 0)) s.fail(fmt::format("{}'s speed v = {} is not positive", kind, m.v), "m/s, e.g. v=0.25");
  if (!(m.r >= 0)) s.fail(fmt::format("{}'s blend radius r = {} is negative", kind, m.r), "m, 0 for none");
  return m;
}

bool is_name(const std::string& s) {
  return !s.empty() && (std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_') &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; });
}

// The program's moves, statement by statement
std::vector<Move> read_moves(const std::string& text, const std::string& name, const UrScriptOptions& o) {
  std::map<std::string, Pose6> variables;
  std::vector<Move> moves;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    if (o.lines && (line < o.lines->first || line > o.lines->second)) continue;
    std::string code = raw.substr(0, raw.find('#'));
    code = trim(code);
    if (code.empty() || code == "end") continue;
    const Statement s(code, name, line);
    if (code.rfind("def ", 0) == 0) continue;  // the program's function: its body is read
    const std::size_t open = code.find('(');
    const std::size_t eq = code.find('=');
    if (eq != std::string::npos && (open == std::string::npos || eq < open)) {
      std::string lhs = trim(code.substr(0, eq));
      if (lhs.rfind("global ", 0) == 0 || lhs.rfind("local ", 0) == 0) lhs = trim(lhs.substr(lhs.find(' ')));
      if (!is_name(lhs)) s.fail(fmt::format("'{}' is not a variable to assign", lhs));
      variables[lhs] = s.pose(code.substr(eq + 1), variables);
      continue;
    }
    const std::string call = open == std::string::npos ? code : trim(code.substr(0, open));
    if ((call == "movel" || call == "movep" || call == "movec") && code.back() == ')') {
      moves.push_back(read_move(s, call, code.substr(open + 1, code.size() - open - 2), variables));
      continue;
    }
    const std::string first = call.substr(0, call.find(' '));
    if (first == "while" || first == "for" || first == "if" || first == "elif" || first == "else" || first == "thread" || first == "run")
      s.fail(fmt::format("'{}': control flow is not a tool path", first),
             "write the moves out in order, or read only the lines of one pass with path: {urscript: FILE, lines: [FIRST, LAST]}");
    if (call == "movej" || call == "servoj" || call == "speedl" || call == "speedj" || call == "servoc")
      s.fail(fmt::format("{} is not a move along the tool path", call),
             "a study follows a tool path (movel, movep, movec): read only the lines of the path with path: {urscript: FILE, lines: [FIRST, LAST]}");
    s.fail(fmt::format("'{}' is not a tool-path move", code.size() > 60 ? code.substr(0, 60) + "..." : code),
           "only movel, movep, movec, pose assignments, def/end and comments are read; take part of the program with lines: [FIRST, LAST]");
  }
  if (moves.size() < 2)
    throw InputError(Problem{{name, 0, 0, {}}, fmt::format("the program has {} tool-path moves: a path needs a start and a move", moves.size()),
                             "the first movel, movep or movec's target is where the path starts"});
  return moves;
}

}  // namespace

PathSpec parse_urscript(const std::string& text, const std::string& name, const UrScriptOptions& o) {
  const std::vector<Move> moves = read_moves(text, name, o);
  const Pose& X = o.placement;
  PathSpec spec;
  spec.file = name;
  spec.where = o.where.file.empty() ? SourceLocation{name, 0, 0, {}} : o.where;
  const Pose6& start = moves.front().poses.back();
  spec.start = X * start.p;
  spec.orientation.kind = OrientationSpec::Kind::kFixed;
  spec.orientation.R_CT = X.linear() * start.R;
  // one trapezoid per move: the path's speed is the fastest move's, each move a fraction of it; the
  // acceleration the smallest of the moves' (the profile has one)
  double v_max = 0.0, a_min = INFINITY;
  for (std::size_t i = 1; i < moves.size(); ++i) v_max = std::max(v_max, moves[i].v), a_min = std::min(a_min, moves[i].a);
  spec.timing.speed = v_max;
  spec.timing.accel = a_min;
  for (std::size_t i = 1; i < moves.size(); ++i) {
    const Move& m = moves[i];
    SegmentSpec seg;
    seg.where = m.where;
    seg.speed_fraction = m.v / v_max;
    if (m.kind == "movec") {
      seg.kind = SegmentSpec::Kind::kArcVia;
      seg.via = X * m.poses[0].p;
    } else {
      seg.kind = SegmentSpec::Kind::kLine;
    }
    seg.to = X * m.poses.back().p;
    seg.R_end = X.linear() * m.poses.back().R;
    // UR's blend radius r: blending starts that far from the waypoint (docs/path-format.md, blend_distance)
    if (i + 1 < moves.size()) seg.blend_distance = m.r;
    spec.segments.push_back(seg);
  }
  return spec;
}

PathSpec load_urscript(const std::string& file, const UrScriptOptions& options) {
  const std::optional<std::string> text = io::read_file(file);
  if (!text) throw InputError(Problem{{file, 0, 0, {}}, "cannot open the program", "check the path and its permissions"});
  return parse_urscript(*text, file, options);
}

}  // namespace wearplace
