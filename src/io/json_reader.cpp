#include "io/json_reader.hpp"

#include <stdexcept>

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/text.hpp"
#include "io/read_file.hpp"

namespace wearplace::io {

namespace {

const char* type_name(Json::Type t) {
  switch (t) {
    case Json::Type::kNull: return "null";
    case Json::Type::kBool: return "a boolean";
    case Json::Type::kNumber: return "a number";
    case Json::Type::kString: return "a string";
    case Json::Type::kArray: return "an array";
    case Json::Type::kObject: return "an object";
  }
  return "?";
}

Json convert(const nlohmann::ordered_json& j, const std::string& where) {
  using T = Json::Type;
  switch (j.type()) {
    case nlohmann::ordered_json::value_t::null:
    case nlohmann::ordered_json::value_t::discarded: return Json::make(T::kNull, where);
    case nlohmann::ordered_json::value_t::boolean: {
      Json out = Json::make(T::kBool, where);
      out.bool_value = j.get<bool>();
      return out;
    }
    case nlohmann::ordered_json::value_t::number_integer:
    case nlohmann::ordered_json::value_t::number_unsigned:
    case nlohmann::ordered_json::value_t::number_float: {
      Json out = Json::make(T::kNumber, where);
      out.number_value = j.get<double>();
      return out;
    }
    case nlohmann::ordered_json::value_t::string: {
      Json out = Json::make(T::kString, where);
      out.string_value = j.get<std::string>();
      return out;
    }
    case nlohmann::ordered_json::value_t::array: {
      Json out = Json::make(T::kArray, where);
      out.array_value.reserve(j.size());
      for (std::size_t i = 0; i < j.size(); ++i) out.array_value.push_back(convert(j[i], fmt::format("{}[{}]", where, i)));
      return out;
    }
    case nlohmann::ordered_json::value_t::object: {
      Json out = Json::make(T::kObject, where);
      const bool root = where.back() == ' ';
      for (const auto& [k, v] : j.items()) out.object_value.emplace_back(k, convert(v, root ? where + k : where + "." + k));
      return out;
    }
    case nlohmann::ordered_json::value_t::binary: break;
  }
  return Json::make(T::kNull, where);
}

}  // namespace

Json Json::make(Type type, std::string where) {
  Json j;
  j.type_ = type;
  j.where_ = std::move(where);
  return j;
}

void Json::expect(Type t) const {
  if (type_ != t)
    throw InputError(fmt::format("{}: expected {}, found {}", where_, type_name(t), type_name(type_)),
                     "the output folder may come from another version of wearplace: rerun the study");
}

double Json::number() const {
  expect(Type::kNumber);
  return number_value;
}

long Json::integer() const {
  const double v = number();
  if (v != std::floor(v)) throw InputError(fmt::format("{}: expected an integer, found {}", where_, v));
  // (a long holds every integer below 2^63 in magnitude; a cast of anything larger is undefined)
  if (!(std::abs(v) < 9.2e18)) throw InputError(fmt::format("{}: expected an integer of at most 18 digits, found {}", where_, v));
  return static_cast<long>(v);
}

bool Json::boolean() const {
  expect(Type::kBool);
  return bool_value;
}

const std::string& Json::str() const {
  expect(Type::kString);
  return string_value;
}

double Json::number_or(double fallback) const { return is_null() ? fallback : number(); }

bool Json::has(const std::string& key) const { return find(key) != nullptr; }

const Json* Json::find(const std::string& key) const {
  if (type_ != Type::kObject) return nullptr;
  for (const auto& [k, v] : object_value)
    if (k == key) return &v;
  return nullptr;
}

const Json& Json::operator[](const std::string& key) const {
  expect(Type::kObject);
  if (const Json* j = find(key)) return *j;
  std::vector<std::string> keys;
  for (const auto& kv : object_value) keys.push_back(kv.first);
  throw InputError(fmt::format("{}: missing key '{}'{}", where_, key, did_you_mean(key, keys)),
                   "the output folder may come from another version of wearplace: rerun the study");
}

const std::vector<std::pair<std::string, Json>>& Json::members() const {
  expect(Type::kObject);
  return object_value;
}

std::size_t Json::size() const {
  expect(Type::kArray);
  return array_value.size();
}

const Json& Json::operator[](std::size_t i) const {
  expect(Type::kArray);
  if (i >= array_value.size()) throw InputError(fmt::format("{}: index {} beyond its {} elements", where_, i, array_value.size()));
  return array_value[i];
}

const std::vector<Json>& Json::elements() const {
  expect(Type::kArray);
  return array_value;
}

std::vector<double> Json::numbers() const {
  std::vector<double> out;
  for (const Json& e : elements()) out.push_back(e.is_null() ? NAN : e.number());
  return out;
}

Json parse_json(const std::string& text, const std::string& name) {
  nlohmann::ordered_json j;
  // no file wearplace writes nests deeper than a few levels; a hostile one 100 000 deep would overflow
  // the stack when the value is destroyed: the parse stops at this depth
  constexpr int kMaxDepth = 64;
  bool too_deep = false;
  const auto depth_limit = [&too_deep](int depth, nlohmann::ordered_json::parse_event_t, nlohmann::ordered_json&) {
    if (depth > kMaxDepth) {
      too_deep = true;
      throw std::length_error("too deep");  // (stops the parse; reported below)
    }
    return true;
  };
  try {
    j = nlohmann::ordered_json::parse(text, depth_limit);
  } catch (const std::length_error&) {
    if (!too_deep) throw;
  } catch (const nlohmann::ordered_json::parse_error& e) {
    // the byte offset to a line and column
    const std::size_t at = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    int line = 1, column = 1;
    for (std::size_t i = 0; i < at; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw InputError(Problem{{name, line, column, {}}, "not valid JSON: " + std::string(e.what()),
                             "the file may be truncated or edited by hand: rerun the study"});
  } catch (const nlohmann::ordered_json::exception& e) {
    // a number beyond a double's range, and whatever else the parser refuses outside its syntax errors
    throw InputError(Problem{{name, 0, 0, {}}, "not readable JSON: " + std::string(e.what()),
                             "the file may be truncated or edited by hand: rerun the study"});
  }
  if (too_deep)
    throw InputError(Problem{SourceLocation{name, 0, 0, std::string()}, fmt::format("values nested more than {} deep", kMaxDepth),
                             "this is not a file wearplace wrote: rerun the study"});
  return convert(j, name + ": ");
}

Json read_json_file(const std::string& path) {
  const std::optional<std::string> text = read_file(path);
  if (!text) throw InputError(fmt::format("cannot read '{}'", path), "is this a wearplace output folder? `wearplace run` writes one");
  return parse_json(*text, path);
}

}  // namespace wearplace::io
