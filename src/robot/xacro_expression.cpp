#include "robot/xacro_expression.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>

#include <fmt/format.h>

namespace wearplace::xacro {

namespace {

constexpr std::size_t kMaxNodes = 20000;            // per expression
constexpr int kMaxNesting = 200;                    // brackets and operators within one another
constexpr std::size_t kMaxText = 16u << 20;         // characters of a string or list a result may have
constexpr long long kMaxRange = 1000000;            // items of range()

[[noreturn]] void fail(const std::string& message) { throw ExpressionError{message}; }

// ---- tokens -------------------------------------------------------------------------------------

enum class Tok { kEnd, kNumber, kString, kName, kOp };

struct Token {
  Tok kind = Tok::kEnd;
  std::string text;  // the operator or name; a string's value
  Value number;
  std::size_t at = 0;
};

bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::vector<Token> tokenize(const std::string& s) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    Token t;
    t.at = i;
    if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      std::size_t j = i;
      bool real = false;
      if (c == '0' && j + 1 < s.size() && (s[j + 1] == 'x' || s[j + 1] == 'X')) {
        j += 2;
        while (j < s.size() && (std::isxdigit(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
      } else {
        while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
        if (j < s.size() && s[j] == '.') {
          real = true;
          ++j;
          while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
        }
        if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
          std::size_t k = j + 1;
          if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
          if (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) {
            real = true;
            j = k;
            while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
          }
        }
      }
      std::string digits;
      for (std::size_t k = i; k < j; ++k)
        if (s[k] != '_') digits += s[k];
      t.kind = Tok::kNumber;
      t.text = s.substr(i, j - i);
      if (real) {
        t.number = std::strtod(digits.c_str(), nullptr);
      } else {
        errno = 0;
        const long long v = std::strtoll(digits.c_str(), nullptr, 0);
        if (errno == ERANGE) fail("the integer " + t.text + " is too large");
        t.number = v;
      }
      if (j < s.size() && name_char(s[j])) fail(fmt::format("'{}' is not a number", s.substr(i, j - i + 1)));
      i = j;
    } else if (c == '\'' || c == '"') {
      std::size_t j = i + 1;
      std::string value;
      while (j < s.size() && s[j] != c) {
        if (s[j] == '\\' && j + 1 < s.size()) {
          const char e = s[++j];
          switch (e) {
            case 'n': value += '\n'; break;
            case 't': value += '\t'; break;
            case 'r': value += '\r'; break;
            case '0': value += '\0'; break;
            case '\\': case '\'': case '"': value += e; break;
            default: value += '\\', value += e;
          }
          ++j;
          continue;
        }
        value += s[j++];
      }
      if (j >= s.size()) fail(fmt::format("the string that starts at character {} is not closed", i + 1));
      t.kind = Tok::kString;
      t.text = value;
      i = j + 1;
    } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t j = i;
      while (j < s.size() && name_char(s[j])) ++j;
      t.kind = Tok::kName;
      t.text = s.substr(i, j - i);
      i = j;
    } else {
      static const char* const two[] = {"**", "//", "==", "!=", "<=", ">="};
      t.kind = Tok::kOp;
      for (const char* op : two)
        if (s.compare(i, 2, op) == 0) t.text = op;
      if (t.text.empty()) {
        if (std::string("+-*/%<>()[]{},:.~=").find(c) == std::string::npos)
          fail(fmt::format("'{}' at character {} is not part of an expression xacro supports", c, i + 1));
        t.text = std::string(1, c);
      }
      i += t.text.size();
    }
    out.push_back(std::move(t));
  }
  Token end;
  end.at = s.size();
  out.push_back(end);
  return out;
}

// ---- the tree -----------------------------------------------------------------------------------

enum class Kind { kLiteral, kName, kList, kTuple, kDict, kUnary, kBinary, kCompare, kAnd, kOr, kNot, kIfElse, kCall, kIndex, kSlice, kAttr };

struct Node {
  Kind kind;
  Value literal;
  std::string text;               // a name, an attribute, an operator
  std::vector<std::string> ops;   // a comparison's operators
  std::vector<int> kids;          // -1: left out (a slice's bound)
  int depth = 1;                  // of the tree below (the evaluation recurses that deep)
};

class Parser {
 public:
  explicit Parser(const std::string& s) : tokens_(tokenize(s)) {}

  int parse_all(std::vector<Node>& nodes) {
    nodes_ = &nodes;
    const int root = expression();
    if (peek().kind != Tok::kEnd) fail(fmt::format("unexpected '{}' at character {}", peek().text, peek().at + 1));
    return root;
  }

 private:
  const Token& peek() const { return tokens_[pos_]; }
  bool is_op(const char* op) const { return peek().kind == Tok::kOp && peek().text == op; }
  bool is_word(const char* w) const { return peek().kind == Tok::kName && peek().text == w; }
  void expect(const char* op) {
    if (!is_op(op)) fail(fmt::format("expected '{}' at character {}", op, peek().at + 1));
    ++pos_;
  }
  int add(Node n) {
    if (nodes_->size() >= kMaxNodes) fail(fmt::format("the expression has more than {} parts", kMaxNodes));
    for (const int k : n.kids)
      if (k >= 0) n.depth = std::max(n.depth, (*nodes_)[static_cast<std::size_t>(k)].depth + 1);
    if (n.depth > 2 * kMaxNesting) fail(fmt::format("the expression nests deeper than {}", 2 * kMaxNesting));
    nodes_->push_back(std::move(n));
    return static_cast<int>(nodes_->size()) - 1;
  }
  struct Deeper {
    explicit Deeper(int& d) : depth(d) {
      if (++depth > kMaxNesting) fail(fmt::format("the expression nests deeper than {}", kMaxNesting));
    }
    ~Deeper() { --depth; }
    int& depth;
  };

  int expression() {
    Deeper guard(depth_);
    if (is_word("lambda")) fail("'lambda' is not supported in xacro expressions here");
    const int a = or_test();
    if (!is_word("if")) return a;
    ++pos_;
    const int cond = or_test();
    if (!is_word("else")) fail(fmt::format("expected 'else' at character {}", peek().at + 1));
    ++pos_;
    const int b = expression();
    return add({Kind::kIfElse, {}, {}, {}, {cond, a, b}});
  }
  int or_test() {
    int a = and_test();
    while (is_word("or")) {
      ++pos_;
      a = add({Kind::kOr, {}, {}, {}, {a, and_test()}});
    }
    return a;
  }
  int and_test() {
    int a = not_test();
    while (is_word("and")) {
      ++pos_;
      a = add({Kind::kAnd, {}, {}, {}, {a, not_test()}});
    }
    return a;
  }
  int not_test() {
    Deeper guard(depth_);
    if (is_word("not")) {
      ++pos_;
      return add({Kind::kNot, {}, {}, {}, {not_test()}});
    }
    return comparison();
  }
  int comparison() {
    const int first = arith();
    Node n{Kind::kCompare, {}, {}, {}, {first}};
    for (;;) {
      std::string op;
      if (peek().kind == Tok::kOp && (peek().text == "<" || peek().text == ">" || peek().text == "==" || peek().text == "!=" ||
                                      peek().text == "<=" || peek().text == ">=")) {
        op = peek().text;
        ++pos_;
      } else if (is_word("in")) {
        op = "in";
        ++pos_;
      } else if (is_word("not") && tokens_[pos_ + 1].kind == Tok::kName && tokens_[pos_ + 1].text == "in") {
        op = "not in";
        pos_ += 2;
      } else if (is_word("is")) {
        ++pos_;
        op = "is";
        if (is_word("not")) ++pos_, op = "is not";
      } else {
        break;
      }
      n.ops.push_back(op);
      n.kids.push_back(arith());
    }
    return n.ops.empty() ? first : add(std::move(n));
  }
  int arith() {
    int a = term();
    while (is_op("+") || is_op("-")) {
      const std::string op = tokens_[pos_++].text;
      a = add({Kind::kBinary, {}, op, {}, {a, term()}});
    }
    return a;
  }
  int term() {
    int a = factor();
    while (is_op("*") || is_op("/") || is_op("//") || is_op("%")) {
      const std::string op = tokens_[pos_++].text;
      a = add({Kind::kBinary, {}, op, {}, {a, factor()}});
    }
    return a;
  }
  int factor() {
    Deeper guard(depth_);
    if (is_op("-") || is_op("+") || is_op("~")) {
      const std::string op = tokens_[pos_++].text;
      return add({Kind::kUnary, {}, op, {}, {factor()}});
    }
    const int base = postfix();
    if (!is_op("**")) return base;
    ++pos_;
    return add({Kind::kBinary, {}, "**", {}, {base, factor()}});
  }
  int postfix() {
    int a = atom();
    for (;;) {
      if (is_op("(")) {
        ++pos_;
        Node call{Kind::kCall, {}, {}, {}, {a}};
        while (!is_op(")")) {
          if (peek().kind == Tok::kName && tokens_[pos_ + 1].kind == Tok::kOp && tokens_[pos_ + 1].text == "=")
            fail(fmt::format("keyword arguments ('{}=') are not supported", peek().text));
          if (is_op("*") || is_op("**")) fail("argument unpacking ('*' or '**' in a call) is not supported");
          call.kids.push_back(expression());
          if (!is_op(")")) expect(",");
        }
        ++pos_;
        a = add(std::move(call));
      } else if (is_op("[")) {
        ++pos_;
        int parts[3] = {-1, -1, -1};
        int part = 0;
        bool slice = false;
        while (!is_op("]")) {
          if (is_op(":")) {
            if (++part > 2) fail("a slice has at most three parts");
            slice = true;
            ++pos_;
            continue;
          }
          if (parts[part] >= 0) fail(fmt::format("expected ']' at character {}", peek().at + 1));
          parts[part] = expression();
        }
        ++pos_;
        if (!slice && parts[0] < 0) fail("an empty index '[]'");
        a = slice ? add({Kind::kSlice, {}, {}, {}, {a, parts[0], parts[1], parts[2]}}) : add({Kind::kIndex, {}, {}, {}, {a, parts[0]}});
      } else if (is_op(".")) {
        ++pos_;
        if (peek().kind != Tok::kName) fail(fmt::format("expected a name after '.' at character {}", peek().at + 1));
        a = add({Kind::kAttr, {}, tokens_[pos_++].text, {}, {a}});
      } else {
        return a;
      }
    }
  }
  int atom() {
    Deeper guard(depth_);
    const Token& t = peek();
    switch (t.kind) {
      case Tok::kEnd: fail("the expression ends too early");
      case Tok::kNumber: ++pos_; return add({Kind::kLiteral, t.number, {}, {}, {}});
      case Tok::kString: {
        std::string s;
        while (peek().kind == Tok::kString) s += tokens_[pos_++].text;  // adjacent literals join
        return add({Kind::kLiteral, Value(s), {}, {}, {}});
      }
      case Tok::kName: {
        static const std::set<std::string> reserved = {"for", "while", "def", "class", "import", "from", "yield", "await", "async",
                                                       "del", "global", "return", "pass", "with", "try", "except", "raise"};
        if (reserved.count(t.text)) fail(fmt::format("'{}' is not supported in xacro expressions", t.text));
        ++pos_;
        if (t.text == "True") return add({Kind::kLiteral, Value(true), {}, {}, {}});
        if (t.text == "False") return add({Kind::kLiteral, Value(false), {}, {}, {}});
        if (t.text == "None") return add({Kind::kLiteral, Value(), {}, {}, {}});
        return add({Kind::kName, {}, t.text, {}, {}});
      }
      case Tok::kOp: break;
    }
    if (is_op("(")) {
      ++pos_;
      Node tuple{Kind::kTuple, {}, {}, {}, {}};
      bool comma = false;
      while (!is_op(")")) {
        tuple.kids.push_back(expression());
        if (is_word("for")) fail("comprehensions ('for' in brackets) are not supported");
        if (!is_op(")")) expect(","), comma = true;
      }
      ++pos_;
      if (tuple.kids.size() == 1 && !comma) return tuple.kids[0];
      return add(std::move(tuple));
    }
    if (is_op("[")) {
      ++pos_;
      Node list{Kind::kList, {}, {}, {}, {}};
      while (!is_op("]")) {
        list.kids.push_back(expression());
        if (is_word("for")) fail("comprehensions ('for' in brackets) are not supported");
        if (!is_op("]")) expect(",");
      }
      ++pos_;
      return add(std::move(list));
    }
    if (is_op("{")) {
      ++pos_;
      Node dict{Kind::kDict, {}, {}, {}, {}};
      while (!is_op("}")) {
        dict.kids.push_back(expression());
        if (!is_op(":")) fail("sets ('{a, b}') are not supported; a dictionary needs 'key: value'");
        ++pos_;
        dict.kids.push_back(expression());
        if (!is_op("}")) expect(",");
      }
      ++pos_;
      return add(std::move(dict));
    }
    fail(fmt::format("unexpected '{}' at character {}", t.text, t.at + 1));
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::vector<Node>* nodes_ = nullptr;
  int depth_ = 0;
};

// ---- values -------------------------------------------------------------------------------------

std::string float_repr(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x < 0 ? "-inf" : "inf";
  if (x == 0.0) return std::signbit(x) ? "-0.0" : "0.0";
  char buf[40];
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*e", p - 1, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  std::string s(buf);
  const bool negative = s[0] == '-';
  if (negative) s.erase(0, 1);
  const std::size_t e = s.find('e');
  const int exponent = std::atoi(s.c_str() + e + 1);
  std::string digits = s.substr(0, e);
  digits.erase(std::remove(digits.begin(), digits.end(), '.'), digits.end());
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  std::string out;
  if (exponent >= -4 && exponent < 16) {
    if (exponent >= 0) {
      std::string whole = digits.substr(0, std::min<std::size_t>(digits.size(), static_cast<std::size_t>(exponent) + 1));
      whole.append(static_cast<std::size_t>(exponent) + 1 - whole.size(), '0');
      const std::string frac = digits.size() > static_cast<std::size_t>(exponent) + 1 ? digits.substr(static_cast<std::size_t>(exponent) + 1) : "0";
      out = whole + "." + frac;
    } else {
      out = "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
    }
  } else {
    out = digits.substr(0, 1) + (digits.size() > 1 ? "." + digits.substr(1) : "") + fmt::format("e{}{:02d}", exponent < 0 ? '-' : '+', std::abs(exponent));
  }
  return negative ? "-" + out : out;
}

std::string string_repr(const std::string& s) {
  const char q = s.find('\'') != std::string::npos && s.find('"') == std::string::npos ? '"' : '\'';
  std::string out(1, q);
  for (const char c : s) {
    if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (c == q) out += std::string("\\") + q;
    else out += c;
  }
  return out + q;
}

bool equal(const Value& a, const Value& b);

int compare(const Value& a, const Value& b, const std::string& op) {
  if (a.is_number() && b.is_number()) {
    if (a.is_float() || b.is_float()) {
      const double x = a.number(), y = b.number();
      if (std::isnan(x) || std::isnan(y)) return 2;  // unordered
      return x < y ? -1 : x > y ? 1 : 0;
    }
    const long long x = a.is_bool() ? std::get<bool>(a.v) : std::get<long long>(a.v);
    const long long y = b.is_bool() ? std::get<bool>(b.v) : std::get<long long>(b.v);
    return x < y ? -1 : x > y ? 1 : 0;
  }
  if (a.is_string() && b.is_string()) return a.str() < b.str() ? -1 : a.str() > b.str() ? 1 : 0;
  if (a.is_list() && b.is_list()) {
    const List &x = a.items(), &y = b.items();
    for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
      if (equal(x[i], y[i])) continue;
      return compare(x[i], y[i], op);
    }
    return x.size() < y.size() ? -1 : x.size() > y.size() ? 1 : 0;
  }
  fail(fmt::format("'{}' is not supported between {} and {}", op, a.type_name(), b.type_name()));
}

bool equal(const Value& a, const Value& b) {
  if (a.is_number() && b.is_number()) return compare(a, b, "==") == 0;
  if (a.v.index() != b.v.index()) return false;
  if (a.is_none()) return true;
  if (a.is_string()) return a.str() == b.str();
  if (a.is_list()) {
    if (a.items().size() != b.items().size()) return false;
    for (std::size_t i = 0; i < a.items().size(); ++i)
      if (!equal(a.items()[i], b.items()[i])) return false;
    return true;
  }
  if (a.is_dict()) {
    if (a.entries().size() != b.entries().size()) return false;
    for (const auto& entry : a.entries()) {
      const auto it = std::find_if(b.entries().begin(), b.entries().end(), [&](const auto& e) { return equal(e.first, entry.first); });
      if (it == b.entries().end() || !equal(it->second, entry.second)) return false;
    }
    return true;
  }
  if (std::holds_alternative<Function>(a.v)) return std::get<Function>(a.v).name == std::get<Function>(b.v).name;
  return std::get<std::shared_ptr<const Scope>>(a.v) == std::get<std::shared_ptr<const Scope>>(b.v);
}

long long as_integer(const Value& v, const char* what) {
  if (v.is_bool()) return std::get<bool>(v.v);
  if (v.is_int()) return std::get<long long>(v.v);
  fail(fmt::format("{} must be an integer, not {}", what, v.type_name()));
}

double as_real(const Value& v, const char* what) {
  if (!v.is_number()) fail(fmt::format("{} must be a number, not {} ({})", what, v.type_name(), to_repr(v)));
  return v.number();
}

Value int_result(long long a, long long b, const std::string& op) {
  long long r = 0;
  bool overflow = false;
  if (op == "+") overflow = __builtin_add_overflow(a, b, &r);
  else if (op == "-") overflow = __builtin_sub_overflow(a, b, &r);
  else if (op == "*") overflow = __builtin_mul_overflow(a, b, &r);
  else if (op == "//" || op == "%") {
    if (b == 0) fail("integer division or modulo by zero");
    if (a == std::numeric_limits<long long>::min() && b == -1) fail("integer overflow in '" + op + "'");
    long long q = a / b, m = a % b;
    if (m != 0 && ((m < 0) != (b < 0))) --q, m += b;
    return op == "//" ? Value(q) : Value(m);
  } else if (op == "**") {
    if (b < 0) return Value(std::pow(static_cast<double>(a), static_cast<double>(b)));
    r = 1;
    for (long long i = 0; i < b && !overflow; ++i) {
      overflow = __builtin_mul_overflow(r, a, &r);
      if (r == 0 || r == 1) break;
      if (r == -1) {
        r = (b % 2 == 0) ? 1 : -1;
        break;
      }
    }
  }
  if (overflow) fail(fmt::format("the integer result of {} {} {} is too large", a, op, b));
  return Value(r);
}

Value arithmetic(const Value& a, const Value& b, const std::string& op) {
  if (a.is_number() && b.is_number()) {
    if (op == "/") {
      if (b.number() == 0.0) fail("division by zero");
      return Value(a.number() / b.number());
    }
    if (!a.is_float() && !b.is_float()) return int_result(as_integer(a, "an operand"), as_integer(b, "an operand"), op);
    const double x = a.number(), y = b.number();
    if (op == "+") return Value(x + y);
    if (op == "-") return Value(x - y);
    if (op == "*") return Value(x * y);
    if (op == "**") {
      if (x < 0 && std::floor(y) != y) fail("a negative number to a fractional power is complex");
      if (x == 0.0 && y < 0) fail("0.0 cannot be raised to a negative power");
      return Value(std::pow(x, y));
    }
    if (y == 0.0) fail("float division or modulo by zero");
    if (op == "//") return Value(std::floor(x / y));
    double m = std::fmod(x, y);
    if (m != 0.0 && ((m < 0) != (y < 0))) m += y;
    return Value(m);
  }
  if (op == "+" && a.is_string() && b.is_string()) {
    if (a.str().size() + b.str().size() > kMaxText) fail("a string longer than the limit");
    return Value(a.str() + b.str());
  }
  if (op == "+" && a.is_list() && b.is_list()) {
    List out = a.items();
    out.insert(out.end(), b.items().begin(), b.items().end());
    return Value::list(std::move(out));
  }
  if (op == "*" && (a.is_string() || a.is_list()) && (b.is_int() || b.is_bool())) {
    const long long n = std::max(0LL, as_integer(b, "a repeat count"));
    const std::size_t size = a.is_string() ? a.str().size() : a.items().size();
    if (n > 0 && size > kMaxText / static_cast<std::size_t>(n)) fail("a repetition longer than the limit");
    if (a.is_string()) {
      std::string out;
      for (long long i = 0; i < n; ++i) out += a.str();
      return Value(out);
    }
    List out;
    for (long long i = 0; i < n; ++i) out.insert(out.end(), a.items().begin(), a.items().end());
    return Value::list(std::move(out));
  }
  if (op == "*" && (a.is_int() || a.is_bool()) && (b.is_string() || b.is_list())) return arithmetic(b, a, op);
  if (op == "%" && a.is_string()) fail("'%' string formatting is not supported");
  fail(fmt::format("'{}' is not supported between {} ({}) and {} ({})", op, a.type_name(), to_repr(a), b.type_name(), to_repr(b)));
}

long long index_of(const Value& index, std::size_t size) {
  long long i = as_integer(index, "an index");
  if (i < 0) i += static_cast<long long>(size);
  if (i < 0 || i >= static_cast<long long>(size)) fail(fmt::format("index {} out of range (size {})", as_integer(index, "an index"), size));
  return i;
}

const Value* dict_find(const Dict& d, const Value& key) {
  for (const auto& [k, v] : d)
    if (equal(k, key)) return &v;
  return nullptr;
}

// ---- built-ins ----------------------------------------------------------------------------------

const std::set<std::string>& math_functions() {
  static const std::set<std::string> names = {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "asinh", "acosh",
                                              "atanh", "exp", "expm1", "log", "log10", "log2", "log1p", "sqrt", "pow", "fabs", "floor", "ceil",
                                              "trunc", "radians", "degrees", "hypot", "fmod", "copysign", "isnan", "isinf", "isfinite", "isclose"};
  return names;
}

const std::set<std::string>& top_functions() {
  static const std::set<std::string> names = {"list", "dict", "len", "str", "float", "int", "min", "max", "round", "map"};
  return names;
}

const std::set<std::string>& python_functions() {
  static const std::set<std::string> names = {"list", "dict", "len", "str", "float", "int", "min", "max", "round", "abs", "all", "any", "sum",
                                              "sorted", "range", "tuple", "zip", "enumerate", "reversed", "bool", "repr", "map"};
  return names;
}

const std::set<std::string>& xacro_functions() {
  static const std::set<std::string> names = {"load_yaml", "abs_filename", "dotify", "arg", "tokenize", "fatal", "message", "warning", "error", "print_location"};
  return names;
}

struct NamedScope : Scope {
  std::string name;
  explicit NamedScope(std::string n) : name(std::move(n)) {}
  std::optional<Value> member(const std::string& m) const override {
    if (name == "math") {
      if (m == "pi") return Value(M_PI);
      if (m == "e") return Value(M_E);
      if (m == "tau") return Value(2.0 * M_PI);
      if (m == "inf") return Value(std::numeric_limits<double>::infinity());
      if (m == "nan") return Value(std::numeric_limits<double>::quiet_NaN());
      if (math_functions().count(m)) return Value{Function{m, nullptr}};
    } else if (name == "python") {
      if (m == "True") return Value(true);
      if (m == "False") return Value(false);
      if (python_functions().count(m)) return Value{Function{m, nullptr}};
    } else if (name == "xacro") {
      if (xacro_functions().count(m)) return Value{Function{"xacro." + m, nullptr}};
    }
    return std::nullopt;
  }
  std::string describe() const override { return "module '" + name + "'"; }
};

Value scope_value(const char* name) {
  Value v;
  v.v = std::shared_ptr<const Scope>(std::make_shared<NamedScope>(name));
  return v;
}

std::vector<double> numbers_of(const List& args, const char* fn) {
  std::vector<double> out;
  for (const Value& a : args) out.push_back(as_real(a, fn));
  return out;
}

const List& iterable(const Value& v, std::shared_ptr<List>& keep, const char* fn) {
  if (v.is_list()) return v.items();
  keep = std::make_shared<List>();
  if (v.is_string()) {
    for (const char c : v.str()) keep->push_back(Value(std::string(1, c)));
  } else if (v.is_dict()) {
    for (const auto& e : v.entries()) keep->push_back(e.first);
  } else {
    fail(fmt::format("{}() needs a list, string or dictionary, not {}", fn, v.type_name()));
  }
  return *keep;
}

void arity(const std::string& fn, const List& args, std::size_t lo, std::size_t hi) {
  if (args.size() < lo || args.size() > hi)
    fail(lo == hi ? fmt::format("{}() takes {} argument{} ({} given)", fn, lo, lo == 1 ? "" : "s", args.size())
                  : fmt::format("{}() takes {} to {} arguments ({} given)", fn, lo, hi, args.size()));
}

Value round_half_even(double x, long long digits, bool integer) {
  if (integer) {
    const double r = std::nearbyint(x);  // the default rounding mode: half to even, as Python's round
    if (!std::isfinite(r) || std::abs(r) > 9.2e18) fail("round() of a value too large for an integer");
    return Value(static_cast<long long>(r));
  }
  if (!std::isfinite(x)) return Value(x);
  if (digits >= 0) {
    // the decimal digits of x's exact value, rounded half to even: what Python does
    char buf[400];
    std::snprintf(buf, sizeof buf, "%.*f", static_cast<int>(std::min(digits, 300LL)), x);
    return Value(std::strtod(buf, nullptr));
  }
  const double scale = std::pow(10.0, static_cast<double>(-digits));
  return Value(std::nearbyint(x / scale) * scale);
}

Value string_method(const std::string& self, const std::string& name, const List& args) {
  auto text = [&](std::size_t i) -> const std::string& {
    if (!args[i].is_string()) fail(fmt::format("str.{}() needs string arguments, not {}", name, args[i].type_name()));
    return args[i].str();
  };
  if (name == "upper" || name == "lower") {
    arity("str." + name, args, 0, 0);
    std::string out = self;
    for (char& c : out) c = static_cast<char>(name == "upper" ? std::toupper(static_cast<unsigned char>(c)) : std::tolower(static_cast<unsigned char>(c)));
    return Value(out);
  }
  if (name == "strip" || name == "lstrip" || name == "rstrip") {
    arity("str." + name, args, 0, 1);
    const std::string chars = args.empty() ? std::string(" \t\n\r\f\v") : text(0);
    std::size_t b = 0, e = self.size();
    if (name != "rstrip")
      while (b < e && chars.find(self[b]) != std::string::npos) ++b;
    if (name != "lstrip")
      while (e > b && chars.find(self[e - 1]) != std::string::npos) --e;
    return Value(self.substr(b, e - b));
  }
  if (name == "startswith" || name == "endswith") {
    arity("str." + name, args, 1, 1);
    const std::string& p = text(0);
    const bool yes = p.size() <= self.size() && (name == "startswith" ? self.compare(0, p.size(), p) == 0 : self.compare(self.size() - p.size(), p.size(), p) == 0);
    return Value(yes);
  }
  if (name == "replace") {
    arity("str.replace", args, 2, 2);
    const std::string &from = text(0), &to = text(1);
    if (from.empty()) fail("str.replace() of an empty string is not supported");
    std::string out;
    std::size_t i = 0;
    for (std::size_t j; (j = self.find(from, i)) != std::string::npos; i = j + from.size()) {
      out += self.substr(i, j - i) + to;
      if (out.size() > kMaxText) fail("a string longer than the limit");
    }
    return Value(out + self.substr(i));
  }
  if (name == "split") {
    arity("str.split", args, 0, 1);
    List out;
    if (args.empty()) {
      std::size_t i = 0;
      while (i < self.size()) {
        while (i < self.size() && std::isspace(static_cast<unsigned char>(self[i]))) ++i;
        std::size_t j = i;
        while (j < self.size() && !std::isspace(static_cast<unsigned char>(self[j]))) ++j;
        if (j > i) out.push_back(Value(self.substr(i, j - i)));
        i = j;
      }
    } else {
      const std::string& sep = text(0);
      if (sep.empty()) fail("str.split() with an empty separator");
      std::size_t i = 0;
      for (std::size_t j; (j = self.find(sep, i)) != std::string::npos; i = j + sep.size()) out.push_back(Value(self.substr(i, j - i)));
      out.push_back(Value(self.substr(i)));
    }
    return Value::list(std::move(out));
  }
  if (name == "join") {
    arity("str.join", args, 1, 1);
    std::shared_ptr<List> keep;
    std::string out;
    bool first = true;
    for (const Value& item : iterable(args[0], keep, "str.join")) {
      if (!item.is_string()) fail("str.join() needs strings, not " + item.type_name());
      if (!first) out += self;
      out += item.str();
      first = false;
      if (out.size() > kMaxText) fail("a string longer than the limit");
    }
    return Value(out);
  }
  if (name == "format") {
    std::string out;
    std::size_t next = 0;
    for (std::size_t i = 0; i < self.size(); ++i) {
      if (self[i] == '{' && i + 1 < self.size() && self[i + 1] == '{') {
        out += '{', ++i;
      } else if (self[i] == '}' && i + 1 < self.size() && self[i + 1] == '}') {
        out += '}', ++i;
      } else if (self[i] == '{') {
        const std::size_t close = self.find('}', i);
        if (close == std::string::npos) fail("str.format(): a '{' is not closed");
        const std::string field = self.substr(i + 1, close - i - 1);
        std::size_t k = next++;
        if (!field.empty()) {
          if (!std::all_of(field.begin(), field.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
            fail("str.format(): only '{}' and '{N}' fields are supported, not '{" + field + "}'");
          k = static_cast<std::size_t>(std::stoul(field));
        }
        if (k >= args.size()) fail("str.format(): too few arguments");
        out += to_str(args[k]);
        i = close;
      } else {
        out += self[i];
      }
    }
    return Value(out);
  }
  fail("the string method '" + name + "' is not supported");
}

Value dict_method(const Value& self, const std::string& name, const List& args) {
  List out;
  if (name == "get") {
    arity("dict.get", args, 1, 2);
    const Value* found = dict_find(self.entries(), args[0]);
    return found ? *found : (args.size() > 1 ? args[1] : Value());
  }
  arity("dict." + name, args, 0, 0);
  for (const auto& [k, v] : self.entries()) {
    if (name == "keys") out.push_back(k);
    else if (name == "values") out.push_back(v);
    else if (name == "items") out.push_back(Value::list({k, v}));
    else fail("the dictionary method '" + name + "' is not supported");
  }
  return Value::list(std::move(out));
}

Value call_builtin(const Function& f, const List& args, const Context& context) {
  const std::string& fn = f.name;
  if (f.self) {
    const std::string method = fn.substr(fn.find('.') + 1);
    if (f.self->is_string()) return string_method(f.self->str(), method, args);
    return dict_method(*f.self, method, args);
  }
  if (fn.rfind("xacro.", 0) == 0) {
    const std::string m = fn.substr(6);
    if (m == "dotify") {
      arity(fn, args, 1, 1);
      return args[0];
    }
    if (m == "tokenize") {
      arity(fn, args, 1, 3);
      if (!args[0].is_string()) fail("xacro.tokenize() needs a string");
      const std::string sep = args.size() > 1 ? to_str(args[1]) : ",; ";
      const bool skip = args.size() > 2 ? truth(args[2]) : true;
      List out;
      std::string piece;
      for (const char c : args[0].str() + sep.substr(0, 1)) {
        if (sep.find(c) != std::string::npos) {
          if (!piece.empty() || !skip) out.push_back(Value(piece));
          piece.clear();
        } else {
          piece += c;
        }
      }
      return Value::list(std::move(out));
    }
    if (m == "fatal") {
      std::string text;
      for (const Value& a : args) text += (text.empty() ? "" : " ") + to_str(a);
      fail("xacro.fatal: " + text);
    }
    return context.outside(fn, args);  // load_yaml, abs_filename, arg, message, warning, error, print_location
  }
  if (math_functions().count(fn)) {
    const std::vector<double> x = numbers_of(args, fn.c_str());
    auto one = [&](double (*g)(double)) {
      arity(fn, args, 1, 1);
      const double r = g(x[0]);
      if (std::isnan(r) && !std::isnan(x[0])) fail(fmt::format("math domain error: {}({})", fn, to_repr(args[0])));
      return Value(r);
    };
    if (fn == "sin") return one(std::sin);
    if (fn == "cos") return one(std::cos);
    if (fn == "tan") return one(std::tan);
    if (fn == "asin") return one(std::asin);
    if (fn == "acos") return one(std::acos);
    if (fn == "atan") return one(std::atan);
    if (fn == "sinh") return one(std::sinh);
    if (fn == "cosh") return one(std::cosh);
    if (fn == "tanh") return one(std::tanh);
    if (fn == "asinh") return one(std::asinh);
    if (fn == "acosh") return one(std::acosh);
    if (fn == "atanh") return one(std::atanh);
    if (fn == "exp") return one(std::exp);
    if (fn == "expm1") return one(std::expm1);
    if (fn == "log10") return one(std::log10);
    if (fn == "log2") return one(std::log2);
    if (fn == "log1p") return one(std::log1p);
    if (fn == "fabs") return one(std::fabs);
    if (fn == "sqrt") {
      arity(fn, args, 1, 1);
      if (x[0] < 0) fail(fmt::format("math domain error: sqrt({})", to_repr(args[0])));
      return Value(std::sqrt(x[0]));
    }
    if (fn == "log") {
      arity(fn, args, 1, 2);
      if (x[0] <= 0 || (x.size() > 1 && (x[1] <= 0 || x[1] == 1))) fail("math domain error: log");
      return Value(x.size() > 1 ? std::log(x[0]) / std::log(x[1]) : std::log(x[0]));
    }
    if (fn == "radians") return arity(fn, args, 1, 1), Value(x[0] * (M_PI / 180.0));
    if (fn == "degrees") return arity(fn, args, 1, 1), Value(x[0] * (180.0 / M_PI));
    if (fn == "floor" || fn == "ceil" || fn == "trunc") {
      arity(fn, args, 1, 1);
      if (args[0].is_int() || args[0].is_bool()) return Value(as_integer(args[0], fn.c_str()));
      const double r = fn == "floor" ? std::floor(x[0]) : fn == "ceil" ? std::ceil(x[0]) : std::trunc(x[0]);
      if (!std::isfinite(r) || std::abs(r) > 9.2e18) fail(fmt::format("{}() of {} is not an integer", fn, to_repr(args[0])));
      return Value(static_cast<long long>(r));
    }
    if (fn == "isnan") return arity(fn, args, 1, 1), Value(static_cast<bool>(std::isnan(x[0])));
    if (fn == "isinf") return arity(fn, args, 1, 1), Value(static_cast<bool>(std::isinf(x[0])));
    if (fn == "isfinite") return arity(fn, args, 1, 1), Value(static_cast<bool>(std::isfinite(x[0])));
    arity(fn, args, 2, 2);
    if (fn == "atan2") return Value(std::atan2(x[0], x[1]));
    if (fn == "pow") return Value(std::pow(x[0], x[1]));
    if (fn == "hypot") return Value(std::hypot(x[0], x[1]));
    if (fn == "copysign") return Value(std::copysign(x[0], x[1]));
    if (fn == "isclose") return Value(std::abs(x[0] - x[1]) <= 1e-9 * std::max(std::abs(x[0]), std::abs(x[1])));
    if (x[1] == 0.0) fail("math domain error: fmod(x, 0)");
    return Value(std::fmod(x[0], x[1]));
  }
  if (fn == "len") {
    arity(fn, args, 1, 1);
    if (args[0].is_string()) return Value(static_cast<long long>(args[0].str().size()));
    if (args[0].is_list()) return Value(static_cast<long long>(args[0].items().size()));
    if (args[0].is_dict()) return Value(static_cast<long long>(args[0].entries().size()));
    fail("len() of " + args[0].type_name());
  }
  if (fn == "str" || fn == "repr") {
    arity(fn, args, 0, 1);
    return Value(args.empty() ? std::string() : fn == "str" ? to_str(args[0]) : to_repr(args[0]));
  }
  if (fn == "bool") return arity(fn, args, 0, 1), Value(!args.empty() && truth(args[0]));
  if (fn == "float") {
    arity(fn, args, 0, 1);
    if (args.empty()) return Value(0.0);
    if (args[0].is_number()) return Value(args[0].number());
    if (!args[0].is_string()) fail("float() of " + args[0].type_name());
    const std::optional<double> d = python_float(args[0].str());
    if (!d) fail("could not convert string to float: " + string_repr(args[0].str()));
    return Value(*d);
  }
  if (fn == "int") {
    arity(fn, args, 0, 1);
    if (args.empty()) return Value(0LL);
    if (args[0].is_bool() || args[0].is_int()) return Value(as_integer(args[0], "int()"));
    if (args[0].is_float()) {
      const double t = std::trunc(args[0].number());
      if (!std::isfinite(t) || std::abs(t) > 9.2e18) fail("int() of " + to_repr(args[0]));
      return Value(static_cast<long long>(t));
    }
    if (!args[0].is_string()) fail("int() of " + args[0].type_name());
    const std::optional<long long> v = python_int(args[0].str());
    if (!v) fail("invalid literal for int(): " + string_repr(args[0].str()));
    return Value(*v);
  }
  if (fn == "abs") {
    arity(fn, args, 1, 1);
    if (args[0].is_float()) return Value(std::abs(args[0].number()));
    const long long v = as_integer(args[0], "abs()");
    if (v == std::numeric_limits<long long>::min()) fail("abs() overflows");
    return Value(v < 0 ? -v : v);
  }
  if (fn == "round") {
    arity(fn, args, 1, 2);
    if (args.size() == 2 && !args[1].is_none()) {
      const long long digits = as_integer(args[1], "round()'s digits");
      if (args[0].is_int()) return args[0];
      return round_half_even(as_real(args[0], "round()"), digits, false);
    }
    if (args[0].is_int() || args[0].is_bool()) return Value(as_integer(args[0], "round()"));
    return round_half_even(as_real(args[0], "round()"), 0, true);
  }
  if (fn == "min" || fn == "max" || fn == "sum" || fn == "all" || fn == "any" || fn == "sorted" || fn == "list" || fn == "tuple" || fn == "reversed" ||
      fn == "enumerate") {
    std::shared_ptr<List> keep;
    if ((fn == "min" || fn == "max") && args.size() > 1) {
      Value best = args[0];
      for (const Value& a : args)
        if (compare(a, best, fn) == (fn == "min" ? -1 : 1)) best = a;
      return best;
    }
    if ((fn == "list" || fn == "tuple") && args.empty()) return Value::list({});
    arity(fn, args, 1, fn == "sum" ? 2 : 1);
    const List& items = iterable(args[0], keep, fn.c_str());
    if (fn == "min" || fn == "max") {
      if (items.empty()) fail(fn + "() of an empty sequence");
      Value best = items[0];
      for (const Value& a : items)
        if (compare(a, best, fn) == (fn == "min" ? -1 : 1)) best = a;
      return best;
    }
    if (fn == "sum") {
      Value total = args.size() > 1 ? args[1] : Value(0LL);
      for (const Value& a : items) total = arithmetic(total, a, "+");
      return total;
    }
    if (fn == "all") return Value(std::all_of(items.begin(), items.end(), truth));
    if (fn == "any") return Value(std::any_of(items.begin(), items.end(), truth));
    List out = items;
    if (fn == "sorted") std::stable_sort(out.begin(), out.end(), [](const Value& a, const Value& b) { return compare(a, b, "<") < 0; });
    if (fn == "reversed") std::reverse(out.begin(), out.end());
    if (fn == "enumerate")
      for (std::size_t i = 0; i < out.size(); ++i) out[i] = Value::list({Value(static_cast<long long>(i)), items[i]});
    return Value::list(std::move(out));
  }
  if (fn == "dict") {
    arity(fn, args, 0, 1);
    if (args.empty()) return Value::dict({});
    if (args[0].is_dict()) return args[0];
    Dict out;
    std::shared_ptr<List> keep;
    for (const Value& pair : iterable(args[0], keep, "dict")) {
      if (!pair.is_list() || pair.items().size() != 2) fail("dict() needs pairs");
      out.emplace_back(pair.items()[0], pair.items()[1]);
    }
    return Value::dict(std::move(out));
  }
  if (fn == "range") {
    arity(fn, args, 1, 3);
    long long start = 0, stop = 0, step = 1;
    if (args.size() == 1) stop = as_integer(args[0], "range()");
    else start = as_integer(args[0], "range()"), stop = as_integer(args[1], "range()");
    if (args.size() == 3) step = as_integer(args[2], "range()");
    if (step == 0) fail("range() step must not be zero");
    List out;
    for (long long i = start; step > 0 ? i < stop : i > stop; i += step) {
      if (static_cast<long long>(out.size()) >= kMaxRange) fail(fmt::format("range() of more than {} items", kMaxRange));
      out.push_back(Value(i));
    }
    return Value::list(std::move(out));
  }
  if (fn == "zip") {
    std::vector<std::shared_ptr<List>> keep(args.size());
    std::vector<const List*> lists;
    std::size_t n = args.empty() ? 0 : std::numeric_limits<std::size_t>::max();
    for (std::size_t i = 0; i < args.size(); ++i) {
      lists.push_back(&iterable(args[i], keep[i], "zip"));
      n = std::min(n, lists.back()->size());
    }
    List out;
    for (std::size_t k = 0; k < n; ++k) {
      List row;
      for (const List* l : lists) row.push_back((*l)[k]);
      out.push_back(Value::list(std::move(row)));
    }
    return Value::list(std::move(out));
  }
  fail("the function '" + fn + "' is not supported" + (fn == "map" ? " (it needs a function value)" : ""));
}

// ---- evaluation ---------------------------------------------------------------------------------

class Evaluator {
 public:
  Evaluator(const std::vector<Node>& nodes, const Context& context) : nodes_(nodes), context_(context) {}

  Value eval(int i) {
    const Node& n = nodes_[static_cast<std::size_t>(i)];
    switch (n.kind) {
      case Kind::kLiteral: return n.literal;
      case Kind::kName: {
        if (std::optional<Value> v = context_.lookup(n.text)) return *v;
        if (std::optional<Value> v = builtin(n.text)) return *v;
        fail(fmt::format("name '{}' is not defined", n.text));
      }
      case Kind::kList:
      case Kind::kTuple: {
        List out;
        for (const int k : n.kids) out.push_back(eval(k));
        return Value::list(std::move(out));
      }
      case Kind::kDict: {
        Dict out;
        for (std::size_t k = 0; k + 1 < n.kids.size(); k += 2) {
          Value key = eval(n.kids[k]);
          Value value = eval(n.kids[k + 1]);
          const auto it = std::find_if(out.begin(), out.end(), [&](const auto& e) { return equal(e.first, key); });
          if (it != out.end()) it->second = std::move(value);
          else out.emplace_back(std::move(key), std::move(value));
        }
        return Value::dict(std::move(out));
      }
      case Kind::kUnary: {
        const Value a = eval(n.kids[0]);
        if (n.text == "+") {
          as_real(a, "unary '+'");
          return a.is_float() ? a : Value(as_integer(a, "unary '+'"));
        }
        if (n.text == "~") return Value(~as_integer(a, "'~'"));
        if (a.is_float()) return Value(-a.number());
        const long long v = as_integer(a, "unary '-'");
        if (v == std::numeric_limits<long long>::min()) fail("integer overflow in unary '-'");
        return Value(-v);
      }
      case Kind::kBinary: return arithmetic(eval(n.kids[0]), eval(n.kids[1]), n.text);
      case Kind::kCompare: {
        Value left = eval(n.kids[0]);
        for (std::size_t k = 0; k < n.ops.size(); ++k) {
          Value right = eval(n.kids[k + 1]);
          const std::string& op = n.ops[k];
          bool yes;
          if (op == "==" || op == "is") yes = equal(left, right);
          else if (op == "!=" || op == "is not") yes = !equal(left, right);
          else if (op == "in" || op == "not in") yes = contains(right, left) == (op == "in");
          else {
            const int c = compare(left, right, op);
            yes = c != 2 && (op == "<" ? c < 0 : op == ">" ? c > 0 : op == "<=" ? c <= 0 : c >= 0);
          }
          if (!yes) return Value(false);
          left = std::move(right);
        }
        return Value(true);
      }
      case Kind::kAnd: {
        Value a = eval(n.kids[0]);
        return truth(a) ? eval(n.kids[1]) : a;
      }
      case Kind::kOr: {
        Value a = eval(n.kids[0]);
        return truth(a) ? a : eval(n.kids[1]);
      }
      case Kind::kNot: return Value(!truth(eval(n.kids[0])));
      case Kind::kIfElse: return truth(eval(n.kids[0])) ? eval(n.kids[1]) : eval(n.kids[2]);
      case Kind::kCall: {
        const Value f = eval(n.kids[0]);
        if (!std::holds_alternative<Function>(f.v)) fail(fmt::format("{} ({}) is not a function", f.type_name(), to_repr(f)));
        List args;
        for (std::size_t k = 1; k < n.kids.size(); ++k) args.push_back(eval(n.kids[k]));
        return call_builtin(std::get<Function>(f.v), args, context_);
      }
      case Kind::kIndex: {
        const Value obj = eval(n.kids[0]);
        const Value index = eval(n.kids[1]);
        if (obj.is_list()) return obj.items()[static_cast<std::size_t>(index_of(index, obj.items().size()))];
        if (obj.is_string()) return Value(std::string(1, obj.str()[static_cast<std::size_t>(index_of(index, obj.str().size()))]));
        if (obj.is_dict()) {
          if (const Value* v = dict_find(obj.entries(), index)) return *v;
          fail(fmt::format("the dictionary has no key {}", to_repr(index)));
        }
        fail(fmt::format("{} cannot be indexed", obj.type_name()));
      }
      case Kind::kSlice: return slice(eval(n.kids[0]), n.kids[1], n.kids[2], n.kids[3]);
      case Kind::kAttr: {
        Value obj = eval(n.kids[0]);
        if (obj.is_dict()) {
          if (const Value* v = dict_find(obj.entries(), Value(n.text))) return *v;
          if (n.text == "keys" || n.text == "values" || n.text == "items" || n.text == "get")
            return Value{Function{"dict." + n.text, std::make_shared<const Value>(std::move(obj))}};
          fail(fmt::format("the dictionary has no key '{}'", n.text));
        }
        if (obj.is_string()) return Value{Function{"str." + n.text, std::make_shared<const Value>(std::move(obj))}};
        if (const auto* scope = std::get_if<std::shared_ptr<const Scope>>(&obj.v)) {
          if (std::optional<Value> v = (*scope)->member(n.text)) return *v;
          fail(fmt::format("{} has no '{}'", (*scope)->describe(), n.text));
        }
        fail(fmt::format("{} ({}) has no attribute '{}'", obj.type_name(), to_repr(obj), n.text));
      }
    }
    fail("an expression xacro does not support");
  }

 private:
  static bool contains(const Value& container, const Value& item) {
    if (container.is_string()) {
      if (!item.is_string()) fail("'in <string>' needs a string on the left, not " + item.type_name());
      return container.str().find(item.str()) != std::string::npos;
    }
    if (container.is_list()) return std::any_of(container.items().begin(), container.items().end(), [&](const Value& v) { return equal(v, item); });
    if (container.is_dict()) return dict_find(container.entries(), item) != nullptr;
    fail("'in' needs a list, string or dictionary on the right, not " + container.type_name());
  }

  Value slice(const Value& obj, int lo_node, int hi_node, int step_node) {
    const long long size = obj.is_string() ? static_cast<long long>(obj.str().size()) : obj.is_list() ? static_cast<long long>(obj.items().size()) : -1;
    if (size < 0) fail(obj.type_name() + " cannot be sliced");
    const long long step = step_node < 0 ? 1 : as_integer(eval(step_node), "a slice step");
    if (step == 0) fail("a slice step must not be zero");
    auto bound = [&](int node, long long fallback) {
      if (node < 0) return fallback;
      const Value v = eval(node);
      if (v.is_none()) return fallback;
      long long i = as_integer(v, "a slice bound");
      if (i < 0) i += size;
      return step > 0 ? std::clamp(i, 0LL, size) : std::clamp(i, -1LL, size - 1);
    };
    const long long lo = bound(lo_node, step > 0 ? 0 : size - 1), hi = bound(hi_node, step > 0 ? size : -1);
    std::string s;
    List l;
    for (long long i = lo; step > 0 ? i < hi : i > hi; i += step) {
      if (obj.is_string()) s += obj.str()[static_cast<std::size_t>(i)];
      else l.push_back(obj.items()[static_cast<std::size_t>(i)]);
    }
    return obj.is_string() ? Value(s) : Value::list(std::move(l));
  }

  const std::vector<Node>& nodes_;
  const Context& context_;
};

}  // namespace

Value Value::list(List items) {
  Value v;
  v.v = std::make_shared<List>(std::move(items));
  return v;
}

Value Value::dict(Dict items) {
  Value v;
  v.v = std::make_shared<Dict>(std::move(items));
  return v;
}

double Value::number() const {
  if (is_bool()) return std::get<bool>(v) ? 1.0 : 0.0;
  if (is_int()) return static_cast<double>(std::get<long long>(v));
  return std::get<double>(v);
}

std::string Value::type_name() const {
  switch (v.index()) {
    case 0: return "None";
    case 1: return "a bool";
    case 2: return "an int";
    case 3: return "a float";
    case 4: return "a string";
    case 5: return "a list";
    case 6: return "a dictionary";
    case 7: return std::get<std::shared_ptr<const Scope>>(v)->describe();
    default: return "a function";
  }
}

std::string to_repr(const Value& value) {
  if (value.is_string()) return string_repr(value.str());
  if (value.is_list()) {
    std::string out = "[";
    for (std::size_t i = 0; i < value.items().size(); ++i) out += (i ? ", " : "") + to_repr(value.items()[i]);
    return out + "]";
  }
  if (value.is_dict()) {
    std::string out = "{";
    bool first = true;
    for (const auto& [k, v] : value.entries()) {
      out += (first ? "" : ", ") + to_repr(k) + ": " + to_repr(v);
      first = false;
    }
    return out + "}";
  }
  return to_str(value);
}

std::string to_str(const Value& value) {
  switch (value.v.index()) {
    case 0: return "None";
    case 1: return std::get<bool>(value.v) ? "True" : "False";
    case 2: return std::to_string(std::get<long long>(value.v));
    case 3: return float_repr(std::get<double>(value.v));
    case 4: return value.str();
    case 5:
    case 6: return to_repr(value);
    case 7: return "<" + std::get<std::shared_ptr<const Scope>>(value.v)->describe() + ">";
    default: return "<built-in function " + std::get<Function>(value.v).name + ">";
  }
}

namespace {

std::string without_blanks(const std::string& text) {
  const char* blanks = " \t\n\r\f\v";
  const std::size_t b = text.find_first_not_of(blanks);
  return b == std::string::npos ? std::string() : text.substr(b, text.find_last_not_of(blanks) - b + 1);
}

}  // namespace

std::optional<long long> python_int(const std::string& text) {
  const std::string t = without_blanks(text);
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(t.c_str(), &end, 10);
  if (t.empty() || *end != '\0' || errno == ERANGE) return std::nullopt;
  return v;
}

std::optional<double> python_float(const std::string& text) {
  const std::string t = without_blanks(text);
  char* end = nullptr;
  const double d = std::strtod(t.c_str(), &end);
  // (strtod also reads C's hexadecimal floats, which Python's float() does not)
  if (t.empty() || *end != '\0' || t.find_first_of("xXpP") != std::string::npos) return std::nullopt;
  return d;
}

bool truth(const Value& value) {
  switch (value.v.index()) {
    case 0: return false;
    case 1: return std::get<bool>(value.v);
    case 2: return std::get<long long>(value.v) != 0;
    case 3: return std::get<double>(value.v) != 0.0;
    case 4: return !value.str().empty();
    case 5: return !value.items().empty();
    case 6: return !value.entries().empty();
    default: return true;
  }
}

std::optional<Value> builtin(const std::string& name) {
  if (name == "math" || name == "python" || name == "xacro") return scope_value(name.c_str());
  if (std::optional<Value> m = NamedScope("math").member(name)) return m;  // math's names stand at the top too
  if (top_functions().count(name) || name == "sorted" || name == "range") return Value{Function{name, nullptr}};
  if (name == "load_yaml" || name == "abs_filename" || name == "dotify") return Value{Function{"xacro." + name, nullptr}};
  return std::nullopt;
}

Value evaluate(const std::string& expression, const Context& context) {
  std::vector<Node> nodes;
  Parser parser(expression);
  const int root = parser.parse_all(nodes);
  Evaluator evaluator(nodes, context);
  return evaluator.eval(root);
}

}  // namespace wearplace::xacro
