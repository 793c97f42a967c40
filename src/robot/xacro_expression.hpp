#pragma once
// The Python expressions of xacro's ${...}: values as Python has them (int, float, str, bool, None,
// list, dict), the operators, comparisons, `a if c else b`, indexing and slicing, `.` on dictionaries
// (as xacro's loaded YAML allows), the math functions and the few built-ins xacro exposes. Names are
// looked up through the caller (xacro's properties), so scoping and lazy evaluation stay in xacro.cpp.
// A construct outside this subset is an error that names it; evaluation is bounded (docs/robot-model.md).

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace wearplace::xacro {

struct Value;
using List = std::vector<Value>;
using Dict = std::vector<std::pair<Value, Value>>;  // in insertion order, as Python keeps them

// A name space whose members are looked up by name (math, python, xacro, an include's ns=).
struct Scope {
  virtual ~Scope() = default;
  virtual std::optional<Value> member(const std::string& name) const = 0;
  virtual std::string describe() const = 0;
};

struct Function {
  std::string name;                    // a built-in: "sin", "xacro.load_yaml", "str.upper" ...
  std::shared_ptr<const Value> self;   // the receiver of a method ("abc".upper), else null
};

struct Value {
  std::variant<std::monostate, bool, long long, double, std::string, std::shared_ptr<List>, std::shared_ptr<Dict>,
               std::shared_ptr<const Scope>, Function>
      v;
  Value() = default;
  Value(bool b) : v(b) {}
  Value(long long i) : v(i) {}
  Value(int i) : v(static_cast<long long>(i)) {}
  Value(double d) : v(d) {}
  Value(std::string s) : v(std::move(s)) {}
  Value(const char* s) : v(std::string(s)) {}
  Value(Function f) : v(std::move(f)) {}
  static Value list(List items);
  static Value dict(Dict items);

  bool is_none() const { return v.index() == 0; }
  bool is_bool() const { return v.index() == 1; }
  bool is_int() const { return v.index() == 2; }
  bool is_float() const { return v.index() == 3; }
  bool is_string() const { return v.index() == 4; }
  bool is_list() const { return v.index() == 5; }
  bool is_dict() const { return v.index() == 6; }
  bool is_number() const { return is_bool() || is_int() || is_float(); }
  const std::string& str() const { return std::get<std::string>(v); }
  const List& items() const { return *std::get<std::shared_ptr<List>>(v); }
  const Dict& entries() const { return *std::get<std::shared_ptr<Dict>>(v); }
  double number() const;  // a bool, int or float as a double
  std::string type_name() const;
};

// Python's str() and repr() of a value (floats as Python prints them: the shortest digits that read back).
std::string to_str(const Value& value);
std::string to_repr(const Value& value);
// Python's truth of a value.
bool truth(const Value& value);
// Python's int(text) and float(text) of a string (surrounding blanks allowed): nothing where Python
// raises ValueError.
std::optional<long long> python_int(const std::string& text);
std::optional<double> python_float(const std::string& text);

// What an evaluation may call on: name lookup, and the built-ins that need the outside (load_yaml, arg).
struct Context {
  std::function<std::optional<Value>(const std::string&)> lookup;
  std::function<Value(const std::string& function, const List& args)> outside;  // xacro.load_yaml, xacro.arg ...
};

// Thrown for a malformed or failing expression; the text says what and where in the expression.
struct ExpressionError {
  std::string message;
};

// Evaluates one expression (the text between ${ and }).
Value evaluate(const std::string& expression, const Context& context);

// The built-in name spaces and functions xacro exposes at the top level (pi, sin, radians, math, python,
// xacro, len, str, ...), or nothing.
std::optional<Value> builtin(const std::string& name);

}  // namespace wearplace::xacro
