#pragma once
// Reading JSON into a small tree of our own (nlohmann-json stays inside src/io): every node knows where
// it came from ("results.json: trajectories[2].best.ff"), so a missing key or a wrong type in a saved
// output folder is reported by file and key, with what was found.

#include <string>
#include <utility>
#include <vector>

namespace wearplace::io {

class Json {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::kNull; }
  const std::string& where() const { return where_; }  // file: key path

  // typed access; InputError naming where() and the type found
  double number() const;
  long integer() const;
  bool boolean() const;
  const std::string& str() const;
  // a number, or `fallback` for null (non-finite numbers are written as null)
  double number_or(double fallback) const;

  // objects: a member (InputError when missing, naming the keys there are), or nullptr
  bool has(const std::string& key) const;
  const Json& operator[](const std::string& key) const;
  const Json* find(const std::string& key) const;
  const std::vector<std::pair<std::string, Json>>& members() const;

  // arrays
  std::size_t size() const;
  const Json& operator[](std::size_t i) const;
  const std::vector<Json>& elements() const;
  std::vector<double> numbers() const;  // an array of numbers (null as NaN)

  // builders (used by the parser)
  static Json make(Type type, std::string where);
  double number_value = 0.0;
  bool bool_value = false;
  std::string string_value;
  std::vector<Json> array_value;
  std::vector<std::pair<std::string, Json>> object_value;

 private:
  void expect(Type t) const;
  Type type_ = Type::kNull;
  std::string where_;
};

// Parses `text`; `name` stands for the file in messages. InputError with the line and column of a
// syntax error.
Json parse_json(const std::string& text, const std::string& name);
// Reads and parses a file (InputError when missing or unreadable).
Json read_json_file(const std::string& path);

}  // namespace wearplace::io
