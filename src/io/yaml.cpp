#include "io/yaml.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/text.hpp"
#include "io/read_file.hpp"

namespace wearplace::io {

// shared by every node of one document: the file name and the problems recorded so far
struct YamlContext {
  std::string file;
  std::vector<Problem> problems;
};

struct YamlNodeImpl {
  std::shared_ptr<YamlContext> context;
  YAML::Node node;
  std::string key_path;  // "robot.tool.mass", "" for the root
  bool degrees = false;  // the value (or its items) is in degrees: the key ends in "_deg"
  SourceLocation fallback_location;  // for a null node without a mark
};

namespace {

SourceLocation location_of(const YAML::Mark& mark, const std::string& file, const std::string& key) {
  SourceLocation where{file, 0, 0, key};
  if (mark.line >= 0) {
    where.line = mark.line + 1;
    where.column = mark.column + 1;
  }
  return where;
}

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

const char* kind_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Null: return "nothing (null)";
    default: return "an undefined node";
  }
}

std::string describe_value(const YAML::Node& n) {
  if (n.IsScalar()) return fmt::format("'{}'", n.Scalar());
  return kind_name(n);
}

// a map's key as text: YAML allows a list or a map as a key ({[1, 2]: x}), which no key of ours is
std::string key_text(const YAML::Node& key, const std::string& file, const std::string& key_path) {
  if (key.IsScalar()) return key.Scalar();
  if (key.IsNull()) return std::string();
  throw InputError(Problem{location_of(key.Mark(), file, key_path), fmt::format("a key must be a name, got {}", kind_name(key)),
                           "check the brackets and commas: a list or a map stands where a key should"});
}

// "add it", or, when an existing key looks like a typo of the missing one, say so
std::string misspelling_hint(const std::string& missing, const std::vector<std::string>& present) {
  const std::string near = closest_match(missing, present);
  if (near.empty()) return "add it";
  return fmt::format("add it; is '{}' a misspelling of it?", near);
}

}  // namespace

// ---- YamlNode -------------------------------------------------------------------------------------

SourceLocation YamlNode::location() const {
  const YAML::Mark mark = impl_->node.Mark();
  if (mark.line < 0) {
    SourceLocation where = impl_->fallback_location;
    where.key = impl_->key_path;
    return where;
  }
  return location_of(mark, impl_->context->file, impl_->key_path);
}

const std::string& YamlNode::key_path() const { return impl_->key_path; }

bool YamlNode::is_map() const { return impl_->node.IsMap(); }
bool YamlNode::is_sequence() const { return impl_->node.IsSequence(); }
bool YamlNode::is_scalar() const { return impl_->node.IsScalar(); }
bool YamlNode::is_null() const { return impl_->node.IsNull(); }

void YamlNode::fail(const std::string& what, const std::string& hint) const {
  std::vector<Problem> problems = impl_->context->problems;
  problems.push_back({location(), what, hint});
  throw InputError(std::move(problems));
}

void YamlNode::fail(const InputError& e) const {
  std::vector<Problem> problems = impl_->context->problems;
  problems.insert(problems.end(), e.problems().begin(), e.problems().end());
  throw InputError(std::move(problems));
}

bool YamlNode::has(const std::string& key) const {
  return impl_->node.IsMap() && static_cast<bool>(impl_->node[key]);
}

std::optional<YamlNode> YamlNode::find(const std::string& key) const {
  if (!impl_->node.IsMap()) fail(fmt::format("expected a mapping with key '{}', got {}", key, kind_name(impl_->node)));
  const YAML::Node child = impl_->node[key];
  if (!child) return std::nullopt;
  auto impl = std::make_shared<YamlNodeImpl>();
  impl->context = impl_->context;
  impl->node = child;
  impl->key_path = child_path(impl_->key_path, key);
  impl->degrees = ends_with(key, "_deg");
  impl->fallback_location = location();
  return YamlNode(std::move(impl));
}

YamlNode YamlNode::at(const std::string& key) const {
  std::optional<YamlNode> child = find(key);
  if (!child) {
    SourceLocation where = location();
    std::vector<Problem> problems = impl_->context->problems;
    const std::string parent = impl_->key_path.empty() ? "the top level" : fmt::format("'{}'", impl_->key_path);
    where.key = child_path(impl_->key_path, key);
    problems.push_back({where, fmt::format("required key '{}' is missing in {}", key, parent),
                        misspelling_hint(key, keys())});
    throw InputError(std::move(problems));
  }
  return *child;
}

std::vector<std::string> YamlNode::keys() const {
  std::vector<std::string> out;
  if (!impl_->node.IsMap()) return out;
  for (const auto& kv : impl_->node) out.push_back(key_text(kv.first, impl_->context->file, impl_->key_path));
  return out;
}

std::size_t YamlNode::size() const {
  if (!impl_->node.IsSequence()) fail(fmt::format("expected a sequence, got {}", describe_value(impl_->node)));
  return impl_->node.size();
}

YamlNode YamlNode::at(std::size_t index) const {
  if (index >= size()) fail(fmt::format("index {} is past the end of a sequence of {}", index, size()));
  auto impl = std::make_shared<YamlNodeImpl>();
  impl->context = impl_->context;
  impl->node = impl_->node[index];
  impl->key_path = fmt::format("{}[{}]", impl_->key_path, index);
  impl->degrees = impl_->degrees;
  impl->fallback_location = location();
  return YamlNode(std::move(impl));
}

double YamlNode::as_double() const {
  if (!impl_->node.IsScalar()) fail(fmt::format("expected a number, got {}", describe_value(impl_->node)));
  const std::string& text = impl_->node.Scalar();
  // no input of wearplace is infinite or NaN: YAML's spellings of them (.inf, .nan) are refused here, where
  // the number enters, with the key
  double value = 0.0;
  if (text.find("inf") != std::string::npos || text.find("Inf") != std::string::npos || text.find("INF") != std::string::npos ||
      text.find("nan") != std::string::npos || text.find("NaN") != std::string::npos || text.find("NAN") != std::string::npos) {
    fail(fmt::format("expected a finite number, got '{}'", text));
  } else {
    errno = 0;
    char* end = nullptr;
    value = std::strtod(text.c_str(), &end);
    const bool consumed = end != text.c_str() && *end == '\0';
    // strtod also takes "nan", "inf" and hex floats: allow only decimal notation
    const bool decimal = text.find_first_not_of("0123456789+-.eE") == std::string::npos;
    if (!consumed || !decimal || std::isinf(value))
      fail(fmt::format("expected a number, got '{}'", text));
  }
  return impl_->degrees ? value * M_PI / 180.0 : value;
}

long YamlNode::as_int() const {
  if (!impl_->node.IsScalar()) fail(fmt::format("expected an integer, got {}", describe_value(impl_->node)));
  const std::string& text = impl_->node.Scalar();
  errno = 0;
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || errno == ERANGE) fail(fmt::format("expected an integer, got '{}'", text));
  return value;
}

bool YamlNode::as_bool() const {
  if (impl_->node.IsScalar()) {
    const std::string& t = impl_->node.Scalar();
    if (t == "true" || t == "True" || t == "TRUE" || t == "yes" || t == "on") return true;
    if (t == "false" || t == "False" || t == "FALSE" || t == "no" || t == "off") return false;
  }
  fail(fmt::format("expected true or false, got {}", describe_value(impl_->node)));
}

std::string YamlNode::as_string() const {
  if (!impl_->node.IsScalar()) fail(fmt::format("expected a text value, got {}", describe_value(impl_->node)));
  return impl_->node.Scalar();
}

std::string YamlNode::tag() const { return impl_->node.Tag(); }

std::vector<double> YamlNode::as_doubles() const {
  std::vector<double> out;
  const std::size_t n = size();
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(at(i).as_double());
  return out;
}

std::vector<double> YamlNode::as_doubles(std::size_t n) const {
  if (!impl_->node.IsSequence() || impl_->node.size() != n)
    fail(fmt::format("expected a list of {} numbers, got {}", n,
                     impl_->node.IsSequence() ? fmt::format("{} items", impl_->node.size()) : describe_value(impl_->node)),
         n == 3 ? "write it as [x, y, z]" : "");
  return as_doubles();
}

Vector3 YamlNode::as_vector3() const {
  const std::vector<double> v = as_doubles(3);
  return {v[0], v[1], v[2]};
}

double YamlNode::get_double(const std::string& key, double fallback) const {
  const auto child = find(key);
  return child ? child->as_double() : fallback;
}

long YamlNode::get_int(const std::string& key, long fallback) const {
  const auto child = find(key);
  return child ? child->as_int() : fallback;
}

bool YamlNode::get_bool(const std::string& key, bool fallback) const {
  const auto child = find(key);
  return child ? child->as_bool() : fallback;
}

std::string YamlNode::get_string(const std::string& key, const std::string& fallback) const {
  const auto child = find(key);
  return child ? child->as_string() : fallback;
}

Vector3 YamlNode::get_vector3(const std::string& key, const Vector3& fallback) const {
  const auto child = find(key);
  return child ? child->as_vector3() : fallback;
}

void YamlNode::check_keys(const std::vector<std::string>& allowed) const {
  if (!impl_->node.IsMap()) fail(fmt::format("expected a mapping, got {}", describe_value(impl_->node)));
  const std::set<std::string> known(allowed.begin(), allowed.end());
  std::set<std::string> seen;
  for (const auto& kv : impl_->node) {
    const std::string key = key_text(kv.first, impl_->context->file, impl_->key_path);
    const SourceLocation where = location_of(kv.first.Mark(), impl_->context->file, child_path(impl_->key_path, key));
    if (!seen.insert(key).second) {
      impl_->context->problems.push_back({where, fmt::format("key '{}' is given twice", key), "keep one of them"});
    } else if (known.count(key) == 0) {
      const std::string where_text = impl_->key_path.empty() ? "at the top level" : "in '" + impl_->key_path + "'";
      std::string hint = did_you_mean(key, allowed);
      hint = hint.empty() ? "known keys: " + quoted_list(allowed) : hint.substr(2, hint.size() - 3) + "; known keys: " + quoted_list(allowed);
      impl_->context->problems.push_back({where, fmt::format("unknown key '{}' {}", key, where_text), hint});
    }
  }
}

// ---- YamlDocument ---------------------------------------------------------------------------------

YamlDocument::YamlDocument(std::shared_ptr<YamlContext> context, std::shared_ptr<const YamlNodeImpl> root)
    : context_(std::move(context)), root_(std::move(root)) {}

YamlDocument YamlDocument::parse(const std::string& text, const std::string& name) {
  auto context = std::make_shared<YamlContext>();
  context->file = name;
  auto root = std::make_shared<YamlNodeImpl>();
  root->context = context;
  root->fallback_location = SourceLocation{name, 1, 1, {}};
  try {
    root->node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    SourceLocation where = location_of(e.mark, name, {});
    throw InputError(Problem{where, fmt::format("YAML syntax error: {}", e.msg), "check indentation, colons and brackets"});
  }
  return YamlDocument(std::move(context), std::move(root));
}

YamlDocument YamlDocument::load_file(const std::string& path) {
  const std::optional<std::string> text = read_file(path);
  if (!text) throw InputError(Problem{{path, 0, 0, {}}, "cannot open the file", "check the path and its permissions"});
  return parse(*text, path);
}

YamlNode YamlDocument::root() const { return YamlNode(root_); }
const std::string& YamlDocument::file() const { return context_->file; }
const std::vector<Problem>& YamlDocument::problems() const { return context_->problems; }

void YamlDocument::finish() const {
  if (!context_->problems.empty()) throw InputError(context_->problems);
}

}  // namespace wearplace::io
