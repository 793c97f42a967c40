#pragma once
// Reading YAML inputs with errors that name the file, line, column and key (yaml-cpp stays inside).
//
// Typical use, in a loader of some schema:
//   YamlDocument doc = YamlDocument::load_file(path);
//   YamlNode robot = doc.root().at("robot");
//   robot.check_keys({"urdf", "tip", "tool"});         // records every unknown key, with "did you mean"
//   double mass = robot.at("tool").get_double("mass", 0.0);
//   doc.finish();                                       // throws InputError listing every problem
//
// Units: values are SI; a key that ends in "_deg" holds degrees and every number read from it (or from
// the items of its sequence) is returned in radians.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/spatial.hpp"

namespace wearplace::io {

struct YamlContext;
struct YamlNodeImpl;

class YamlNode {
 public:
  // where this node's value is, with its dotted key path ("robot.tool.mass", "paths[2].speed")
  SourceLocation location() const;
  const std::string& key_path() const;

  bool is_map() const;
  bool is_sequence() const;
  bool is_scalar() const;
  bool is_null() const;

  // children of a map
  bool has(const std::string& key) const;
  YamlNode at(const std::string& key) const;  // required: a missing key is an InputError
  std::optional<YamlNode> find(const std::string& key) const;
  std::vector<std::string> keys() const;  // in file order

  // items of a sequence
  std::size_t size() const;
  YamlNode at(std::size_t index) const;

  // typed values (SI; "_deg" keys converted to radians)
  double as_double() const;
  long as_int() const;
  bool as_bool() const;
  std::string as_string() const;
  // the node's tag as written ("!degrees"), "?" for a plain scalar or any untagged collection, "!" for a
  // quoted scalar (a scalar's type is the reader's to decide from these)
  std::string tag() const;
  std::vector<double> as_doubles() const;                // a sequence of numbers
  std::vector<double> as_doubles(std::size_t n) const;   // exactly n numbers
  Vector3 as_vector3() const;

  // optional map entries with a default
  double get_double(const std::string& key, double fallback) const;
  long get_int(const std::string& key, long fallback) const;
  bool get_bool(const std::string& key, bool fallback) const;
  std::string get_string(const std::string& key, const std::string& fallback) const;
  Vector3 get_vector3(const std::string& key, const Vector3& fallback) const;

  // Record every key of this map that is not in `allowed` (and every duplicated key) as a problem of
  // the document; nothing is thrown until YamlDocument::finish() or the next type error.
  void check_keys(const std::vector<std::string>& allowed) const;

  // Throw an InputError at this node (with every problem recorded so far).
  [[noreturn]] void fail(const std::string& what, const std::string& hint = {}) const;
  // Throw `e`'s problems (from another file this node names, say) after every problem recorded so far.
  [[noreturn]] void fail(const InputError& e) const;

 private:
  friend class YamlDocument;
  explicit YamlNode(std::shared_ptr<const YamlNodeImpl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const YamlNodeImpl> impl_;
};

class YamlDocument {
 public:
  // A missing file, unreadable file or YAML syntax error is an InputError with line and column.
  static YamlDocument load_file(const std::string& path);
  // `name` stands for the file name in messages.
  static YamlDocument parse(const std::string& text, const std::string& name);

  YamlNode root() const;
  const std::string& file() const;

  // Problems recorded so far (unknown keys, duplicates, ...).
  const std::vector<Problem>& problems() const;
  // Throws an InputError listing every recorded problem, if there is any.
  void finish() const;

 private:
  explicit YamlDocument(std::shared_ptr<YamlContext> context, std::shared_ptr<const YamlNodeImpl> root);
  std::shared_ptr<YamlContext> context_;
  std::shared_ptr<const YamlNodeImpl> root_;
};

}  // namespace wearplace::io
