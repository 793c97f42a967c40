#pragma once
// A small streaming JSON writer with a deterministic layout: keys in the order written, two-space
// indentation, numbers in their shortest round-trip form, non-finite numbers as null. Outputs that must
// be byte-identical across runs (results.json) are written with it.

#include <string>
#include <vector>

namespace wearplace::io {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(const std::string& k);
  JsonWriter& value(double v);
  JsonWriter& value(long v);
  JsonWriter& value(int v) { return value(static_cast<long>(v)); }
  JsonWriter& value(std::size_t v) { return value(static_cast<long>(v)); }
  JsonWriter& value(bool v);
  JsonWriter& value(const std::string& v);
  JsonWriter& value(const char* v) { return value(std::string(v)); }
  JsonWriter& null();
  JsonWriter& values(const std::vector<double>& v);  // an array of numbers on one line
  template <class T>
  JsonWriter& field(const std::string& k, const T& v) {
    key(k);
    return value(v);
  }

  const std::string& str() const { return out_; }

 private:
  void before_value();
  void newline();
  std::string out_;
  std::vector<bool> first_;   // per open container: nothing written in it yet
  std::vector<bool> inline_;  // per open container: written on one line
  bool after_key_ = false;
};

// JSON string escaping (quotes included).
std::string json_quote(const std::string& s);

}  // namespace wearplace::io
