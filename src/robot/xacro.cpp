#include "robot/xacro.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>

#include <fmt/format.h>
#include <tinyxml.h>

#include "core/error.hpp"
#include "io/read_file.hpp"
#include "io/yaml.hpp"
#include "robot/xacro_expression.hpp"

namespace wearplace {

namespace fs = std::filesystem;
using xacro::Value;

namespace {

constexpr int kMaxIncludeDepth = 64;
constexpr int kMaxMacroDepth = 200;
constexpr long kMaxNodes = 2000000;              // elements and texts the expansion may make
constexpr std::size_t kMaxFileBytes = 64u << 20;  // an included file

// ---- symbols: properties in nested scopes, evaluated when first read --------------------------------

struct Table;

struct Symbol {
  Value value;
  std::string raw;       // a lazy property's text, evaluated at its first use
  bool lazy = false;
  bool resolving = false;
  std::shared_ptr<TiXmlElement> block;  // a block parameter or a property with a body
};

struct Table {
  std::shared_ptr<Table> parent;
  bool name_space = false;  // an include's ns= (a macro's scope is not one)
  std::string name;
  std::map<std::string, Symbol> symbols;

  // the table that holds `key` along the chain, or null
  Table* holder(const std::string& key) {
    for (Table* t = this; t; t = t->parent.get())
      if (t->symbols.count(key)) return t;
    return nullptr;
  }
  Table* top() {
    Table* t = this;
    while (t->parent) t = t->parent.get();
    return t;
  }
};

struct Macro {
  struct Param {
    std::string name;           // with its stars for a block: "*origin", "**content"
    bool forward = false;       // name:=^ (take the caller's property of that name)
    std::optional<std::string> fallback;
  };
  std::string name;
  std::vector<Param> params;
  std::shared_ptr<TiXmlElement> body;
  std::string file;
  int line = 0;
};

struct Macros {
  std::shared_ptr<Macros> parent;
  std::map<std::string, std::shared_ptr<Macro>> macros;
  std::map<std::string, std::pair<std::shared_ptr<Macros>, std::shared_ptr<Table>>> name_spaces;

  std::shared_ptr<Macro> find(const std::string& name) const {
    for (const Macros* m = this; m; m = m->parent.get())
      if (auto it = m->macros.find(name); it != m->macros.end()) return it->second;
    return nullptr;
  }
  const std::pair<std::shared_ptr<Macros>, std::shared_ptr<Table>>* space(const std::string& name) const {
    for (const Macros* m = this; m; m = m->parent.get())
      if (auto it = m->name_spaces.find(name); it != m->name_spaces.end()) return &it->second;
    return nullptr;
  }
};

// Python's reading of a property's literal text: a quoted string, else an int, a float or a bool
// where the whole text is one (text with an underscore stays text), else the text itself.
Value literal(const Value& value) {
  if (!value.is_string()) return value;
  const std::string& s = value.str();
  if (s.size() >= 2 && s.front() == '\'' && s.back() == '\'') return Value(s.substr(1, s.size() - 2));
  if (s.find('_') != std::string::npos) return value;
  if (const std::optional<long long> i = xacro::python_int(s)) return Value(*i);
  if (const std::optional<double> d = xacro::python_float(s)) return Value(*d);
  const std::size_t b = s.find_first_not_of(" \t\n\r\f\v");
  const std::string t = b == std::string::npos ? std::string() : s.substr(b, s.find_last_not_of(" \t\n\r\f\v") - b + 1);
  if (t == "true" || t == "True") return Value(true);
  if (t == "false" || t == "False") return Value(false);
  return value;
}

// ---- YAML as Python's yaml.safe_load reads it, with xacro's unit tags ------------------------------

Value yaml_scalar(const std::string& text, const std::string& tag, const std::string& where) {
  static const std::map<std::string, double> units = {{"!radians", 1.0},     {"!degrees", M_PI / 180.0}, {"!meters", 1.0},
                                                      {"!millimeters", 1e-3}, {"!foot", 0.3048},         {"!inches", 0.0254}};
  if (auto u = units.find(tag); u != units.end()) {
    try {
      const Value v = xacro::evaluate(text, {[](const std::string&) { return std::optional<Value>(); }, {}});
      if (!v.is_number()) throw xacro::ExpressionError{"not a number"};
      return Value(v.number() * u->second);
    } catch (const xacro::ExpressionError& e) {
      throw InputError(Problem{{where, 0, 0, {}}, fmt::format("'{} {}' is not a number: {}", tag, text, e.message), "give a number after the tag"});
    }
  }
  if (tag == "!") return Value(text);  // quoted
  if (tag != "?" && tag != "tag:yaml.org,2002:str" && tag != "!!str")
    throw InputError(Problem{{where, 0, 0, {}}, fmt::format("the YAML tag '{}' is not one xacro reads", tag),
                             "use !radians, !degrees, !meters, !millimeters, !foot or !inches, or no tag"});
  if (tag != "?") return Value(text);
  // YAML 1.1's plain scalars, as PyYAML resolves them
  if (text.empty() || text == "~" || text == "null" || text == "Null" || text == "NULL") return Value();
  static const std::set<std::string> yes = {"yes", "Yes", "YES", "true", "True", "TRUE", "on", "On", "ON"};
  static const std::set<std::string> no = {"no", "No", "NO", "false", "False", "FALSE", "off", "Off", "OFF"};
  if (yes.count(text)) return Value(true);
  if (no.count(text)) return Value(false);
  std::string digits;
  for (const char c : text)
    if (c != '_') digits += c;
  const bool sign = digits[0] == '+' || digits[0] == '-';
  const std::string body = digits.substr(sign ? 1 : 0);
  if (!body.empty() && std::all_of(body.begin(), body.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
    errno = 0;
    const long long v = std::strtoll(digits.c_str(), nullptr, body.size() > 1 && body[0] == '0' ? 8 : 10);
    if (errno == 0) return Value(v);
  }
  if (body.size() > 2 && body[0] == '0' && (body[1] == 'x' || body[1] == 'X')) {
    char* end = nullptr;
    const long long v = std::strtoll(digits.c_str(), &end, 16);
    if (*end == '\0') return Value(v);
  }
  if (body == ".inf" || body == ".Inf" || body == ".INF") return Value(digits[0] == '-' ? -INFINITY : INFINITY);
  if (text == ".nan" || text == ".NaN" || text == ".NAN") return Value(NAN);
  // a float needs a dot, and an exponent a sign (PyYAML's rule: "1e3" is text)
  const std::size_t dot = body.find('.');
  if (dot != std::string::npos) {
    const std::size_t e = body.find_first_of("eE");
    const std::string mantissa = body.substr(0, e);
    const bool mantissa_ok = std::count(mantissa.begin(), mantissa.end(), '.') == 1 && mantissa.size() > 1 &&
                             std::all_of(mantissa.begin(), mantissa.end(), [](char c) { return c == '.' || std::isdigit(static_cast<unsigned char>(c)); });
    bool exponent_ok = e == std::string::npos;
    if (!exponent_ok && e + 2 < body.size() + 1 && (body[e + 1] == '+' || body[e + 1] == '-')) {
      const std::string x = body.substr(e + 2);
      exponent_ok = !x.empty() && std::all_of(x.begin(), x.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    }
    if (mantissa_ok && exponent_ok) return Value(std::strtod(digits.c_str(), nullptr));
  }
  return Value(text);
}

Value yaml_value(const io::YamlNode& node, int depth) {
  if (depth > 200) node.fail("YAML nested deeper than 200");
  const std::string where = node.location().file;
  if (node.is_map()) {
    xacro::Dict d;
    for (const std::string& key : node.keys()) d.emplace_back(yaml_scalar(key, "?", where), yaml_value(node.at(key), depth + 1));
    return Value::dict(std::move(d));
  }
  if (node.is_sequence()) {
    xacro::List l;
    for (std::size_t i = 0; i < node.size(); ++i) l.push_back(yaml_value(node.at(i), depth + 1));
    return Value::list(std::move(l));
  }
  if (node.is_null()) return Value();
  return yaml_scalar(node.as_string(), node.tag(), where);
}

// ---- the expansion ------------------------------------------------------------------------------

// A place in the chain of includes and macro calls, for messages.
struct Frame {
  std::string file;
  int line = 0;
  std::string what;  // "included from", "in macro 'x' called from"
};

class Expander {
 public:
  explicit Expander(const XacroOptions& options) : options_(options), args_(options.args) {}

  XacroExpansion run(const std::string& file, const std::string& text) {
    file_ = file;
    include_stack_.push_back(file);
    out_.files.push_back(file);
    TiXmlDocument doc;
    parse(doc, text, file);
    TiXmlElement* root = doc.RootElement();
    if (!root) fail_at(file, 0, "the file has no root element", "a xacro file is XML with a <robot> root");
    auto macros = std::make_shared<Macros>();
    auto symbols = std::make_shared<Table>();
    eval_all(root, macros, symbols);
    root->RemoveAttribute("xmlns:xacro");
    TiXmlPrinter printer;
    printer.SetIndent("  ");
    doc.Accept(&printer);
    out_.urdf = printer.CStr();
    return std::move(out_);
  }

 private:
  // ---- messages
  std::string chain() const {
    std::string out;
    for (auto it = frames_.rbegin(); it != frames_.rend(); ++it) out += fmt::format(", {} {}:{}", it->what, it->file, it->line);
    return out;
  }
  [[noreturn]] void fail_at(const std::string& file, int line, const std::string& what, const std::string& hint) const {
    throw InputError(Problem{{file, line, 0, {}}, what + chain(), hint});
  }
  [[noreturn]] void fail(const TiXmlNode* node, const std::string& what, const std::string& hint = {}) const {
    fail_at(file_, node ? node->Row() : 0, what, hint);
  }
  void count(const TiXmlNode* node) {
    long n = 0;
    std::vector<const TiXmlNode*> todo{node};
    while (!todo.empty()) {
      const TiXmlNode* x = todo.back();
      todo.pop_back();
      ++n;
      for (const TiXmlNode* c = x->FirstChild(); c; c = c->NextSibling()) todo.push_back(c);
    }
    made_ += n;
    if (made_ > kMaxNodes)
      fail(node, fmt::format("the expansion grows past {} elements", kMaxNodes), "check for a macro that expands itself or a runaway loop of includes");
  }

  void parse(TiXmlDocument& doc, const std::string& text, const std::string& file) {
    std::string padded = text;  // (TinyXML may step past a trailing multi-byte lead: NULs keep it inside)
    padded.append(8, '\0');
    doc.Parse(padded.c_str(), nullptr, TIXML_ENCODING_UTF8);
    if (doc.Error()) fail_at(file, doc.ErrorRow(), fmt::format("not well-formed XML: {}", doc.ErrorDesc()), "fix the XML of the file");
  }

  // ---- text: ${expr}, $(subst), $${ and $$( escapes
  Value eval_text(const std::string& text, const std::shared_ptr<Table>& table, const TiXmlNode* node) {
    std::vector<Value> parts;
    std::size_t i = 0;
    std::string plain;
    auto flush = [&] {
      if (!plain.empty()) parts.push_back(Value(plain)), plain.clear();
    };
    while (i < text.size()) {
      if (text[i] != '$') {
        plain += text[i++];
        continue;
      }
      std::size_t j = i;
      while (j < text.size() && text[j] == '$') ++j;
      if (j - i >= 2 && j < text.size() && (text[j] == '{' || text[j] == '(')) {
        plain += text.substr(i + 1, j - i);  // one $ fewer, the bracket kept
        i = j + 1;
        continue;
      }
      if (j - i == 1 && j < text.size() && (text[j] == '{' || text[j] == '(')) {
        const char close = text[j] == '{' ? '}' : ')';
        const std::size_t end = text.find(close, j + 1);
        if (end == std::string::npos)
          fail(node, fmt::format("'{}' is not closed: \"{}\"", text.substr(i, 2), text.substr(i, 60)), fmt::format("end it with '{}'", close));
        const std::string inner = to_str(eval_text(text.substr(j + 1, end - j - 1), table, node));
        flush();
        parts.push_back(close == '}' ? expression(inner, table, node) : Value(substitution(inner, table, node)));
        i = end + 1;
        continue;
      }
      plain += text.substr(i, j - i);
      i = j;
    }
    flush();
    if (parts.size() == 1) return parts[0];
    std::string joined;
    for (const Value& p : parts) joined += xacro::to_str(p);
    return Value(joined);
  }
  static std::string to_str(const Value& v) { return xacro::to_str(v); }
  std::string text_of(const std::string& text, const std::shared_ptr<Table>& table, const TiXmlNode* node) {
    return to_str(eval_text(text, table, node));
  }

  Value expression(const std::string& expr, const std::shared_ptr<Table>& table, const TiXmlNode* node) {
    xacro::Context context;
    context.lookup = [&](const std::string& name) { return lookup(name, table, node); };
    context.outside = [&](const std::string& fn, const xacro::List& args) { return outside(fn, args, node); };
    try {
      return xacro::evaluate(expr, context);
    } catch (const xacro::ExpressionError& e) {
      fail(node, fmt::format("in '${{{}}}': {}", expr, e.message));
    }
  }

  std::optional<Value> lookup(const std::string& name, const std::shared_ptr<Table>& table, const TiXmlNode* node) {
    Table* holder = table->holder(name);
    if (!holder) return std::nullopt;
    Symbol& s = holder->symbols[name];
    if (s.block) fail(node, fmt::format("'{}' is a block, not a value", name), "insert it with <xacro:insert_block name=\"...\"/>");
    if (s.lazy) {
      if (s.resolving) fail(node, fmt::format("the property '{}' is defined by itself (a circular definition)", name), "give it a value that does not use it");
      s.resolving = true;
      // (the table that holds it evaluates it: its own scope, as ROS's xacro does)
      std::shared_ptr<Table> owner = own(holder, table);
      Value v = literal(eval_text(s.raw, owner, node));
      Symbol& again = holder->symbols[name];
      again.value = std::move(v);
      again.lazy = false;
      again.resolving = false;
      return again.value;
    }
    return s.value;
  }
  // a shared pointer to `t`, which lies on `from`'s chain
  static std::shared_ptr<Table> own(Table* t, const std::shared_ptr<Table>& from) {
    for (std::shared_ptr<Table> p = from; p; p = p->parent)
      if (p.get() == t) return p;
    return from;
  }

  Value outside(const std::string& fn, const xacro::List& args, const TiXmlNode* node) {
    auto text_arg = [&](std::size_t i) {
      if (i >= args.size() || !args[i].is_string()) throw xacro::ExpressionError{fn + "() needs a text argument"};
      return args[i].str();
    };
    if (fn == "xacro.load_yaml") {
      const std::string file = absolute(text_arg(0));
      out_.files.push_back(file);
      try {
        const io::YamlDocument doc = io::YamlDocument::load_file(file);
        return yaml_value(doc.root(), 0);
      } catch (const InputError& e) {
        fail(node, fmt::format("xacro.load_yaml('{}'): {}", text_arg(0), e.what()));
      }
    }
    if (fn == "xacro.abs_filename") return Value(absolute(text_arg(0)));
    if (fn == "xacro.arg") {
      const auto it = args_.find(text_arg(0));
      if (it == args_.end()) throw xacro::ExpressionError{"no argument '" + text_arg(0) + "'"};
      return Value(it->second);
    }
    if (fn == "xacro.subst") return Value(substitution(text_arg(0), nullptr, node));
    if (fn == "xacro.message" || fn == "xacro.warning" || fn == "xacro.error" || fn == "xacro.print_location") {
      std::string text;
      for (const Value& a : args) text += (text.empty() ? "" : " ") + to_str(a);
      out_.messages.push_back(fmt::format("{}:{}: {}{}", file_, node ? node->Row() : 0, text, chain()));
      return Value("");
    }
    throw xacro::ExpressionError{"the function '" + fn + "' is not supported"};
  }

  std::string absolute(const std::string& path) const {
    const fs::path p(path);
    return p.is_absolute() ? path : (fs::path(include_stack_.back()).parent_path() / p).lexically_normal().string();
  }

  std::string find_package(const std::string& pkg, const TiXmlNode* node) const {
    const std::vector<std::string>& dirs = options_.package_dirs;
    std::error_code ec;
    for (const std::string& dir : dirs) {
      const fs::path d(dir);
      for (const fs::path& c : {d / pkg, d / "share" / pkg})
        if (fs::is_directory(c, ec)) return fs::absolute(c, ec).lexically_normal().string();
      if (d.filename() == pkg || (d.filename().empty() && d.parent_path().filename() == pkg)) return fs::absolute(d, ec).lexically_normal().string();
    }
    fail(node, fmt::format("$(find {}): no package '{}' in the package paths{}", pkg, pkg, dirs.empty() ? " (none given)" : ""),
         "give the folder that holds the package with robot.package_paths or --package-path (or ROS_PACKAGE_PATH)");
  }

  // $(command args): arg, find, env, optenv, eval, dirname, cwd
  std::string substitution(const std::string& inner, const std::shared_ptr<Table>& table, const TiXmlNode* node) {
    const std::size_t b = inner.find_first_not_of(" \t\n");
    const std::size_t e = inner.find_first_of(" \t\n", b);
    const std::string command = b == std::string::npos ? std::string() : inner.substr(b, e == std::string::npos ? std::string::npos : e - b);
    std::string rest = e == std::string::npos ? std::string() : inner.substr(e + 1);
    rest.erase(0, rest.find_first_not_of(" \t\n"));
    const std::string word = rest.substr(0, rest.find_first_of(" \t\n"));
    if (command == "arg") {
      const auto it = args_.find(word);
      if (it == args_.end())
        fail(node, fmt::format("$(arg {}): the argument '{}' is not defined", word, word),
             fmt::format("give it: robot.xacro_args: {{{}: VALUE}} or --xacro-arg {}:=VALUE (or a <xacro:arg name=\"{}\" default=\"...\"/>)", word, word, word));
      return it->second;
    }
    if (command == "find") return find_package(word, node);
    if (command == "env" || command == "optenv") {
      if (const char* v = std::getenv(word.c_str())) return v;
      if (command == "env") fail(node, fmt::format("$(env {}): the environment variable is not set", word), "set it, or use $(optenv NAME default)");
      const std::size_t d = rest.find_first_of(" \t\n");
      return d == std::string::npos ? std::string() : rest.substr(rest.find_first_not_of(" \t\n", d));
    }
    if (command == "dirname") return fs::path(include_stack_.back()).parent_path().string();
    if (command == "cwd") return fs::current_path().string();
    if (command == "eval") {
      xacro::Context context;
      context.lookup = [&](const std::string& name) -> std::optional<Value> {
        if (auto it = args_.find(name); it != args_.end()) return Value(it->second);
        if (name == "arg") return Value{xacro::Function{"xacro.arg", nullptr}};
        return std::nullopt;
      };
      context.outside = [&](const std::string& fn, const xacro::List& a) { return outside(fn, a, node); };
      try {
        return to_str(xacro::evaluate(rest, context));
      } catch (const xacro::ExpressionError& err) {
        fail(node, fmt::format("in '$(eval {})': {}", rest, err.message));
      }
    }
    (void)table;
    fail(node, fmt::format("'$({})' is not a substitution xacro has", inner),
         "use $(arg NAME), $(find PKG), $(env NAME), $(optenv NAME DEFAULT), $(eval EXPR), $(dirname) or $(cwd)");
  }

  bool boolean(const Value& v, const std::string& condition, const TiXmlNode* node) {
    if (v.is_string()) {
      const std::string& s = v.str();
      if (s == "true" || s == "True") return true;
      if (s == "false" || s == "False") return false;
      const Value n = literal(v);
      if (n.is_int()) return std::get<long long>(n.v) != 0;
      fail(node, fmt::format("the condition \"{}\" is \"{}\", which is not a boolean", condition, s), "make it true, false, 1 or 0");
    }
    return xacro::truth(v);
  }

  // ---- the tree
  static std::string attribute(const TiXmlElement* e, const char* name) {
    const char* v = e->Attribute(name);
    return v ? std::string(v) : std::string();
  }
  std::string required(const TiXmlElement* e, const char* name) const {
    const char* v = e->Attribute(name);
    if (!v) fail(e, fmt::format("<{}> needs the attribute '{}'", e->Value(), name));
    return v;
  }

  // replace `node` by `by` (or by its children), evaluated already; returns nothing: `node` is gone
  void replace(TiXmlNode* node, const TiXmlNode* by, bool content_only) {
    TiXmlNode* parent = node->Parent();
    if (by) {
      if (content_only) {
        for (const TiXmlNode* c = by->FirstChild(); c; c = c->NextSibling()) parent->InsertBeforeChild(node, *c);
      } else {
        parent->InsertBeforeChild(node, *by);
      }
    }
    parent->RemoveChild(node);
  }

  void eval_all(TiXmlElement* element, const std::shared_ptr<Macros>& macros, const std::shared_ptr<Table>& symbols) {
    std::vector<std::string> drop;
    for (TiXmlAttribute* a = element->FirstAttribute(); a; a = a->Next()) {
      const std::string name = a->Name();
      if (name.rfind("xacro:", 0) == 0) drop.push_back(name);
      else if (name != "xmlns:xacro") a->SetValue(text_of(a->ValueStr(), symbols, element));
    }
    for (const std::string& name : drop) element->RemoveAttribute(name.c_str());
    element->RemoveAttribute("xmlns:xacro");

    TiXmlNode* node = element->FirstChild();
    while (node) {
      TiXmlNode* next = node->NextSibling();
      if (TiXmlText* text = node->ToText()) {
        text->SetValue(text_of(text->ValueStr(), symbols, text));
      } else if (TiXmlElement* e = node->ToElement()) {
        const std::string tag = e->ValueStr();
        if (tag.rfind("xacro:", 0) != 0) {
          eval_all(e, macros, symbols);
        } else if (!xacro_element(e, macros, symbols)) {
          continue;  // renamed by xacro:element: processed again under its new name
        }
      }
      node = next;
    }
  }

  // one xacro:* element; false when it stays to be processed again
  bool xacro_element(TiXmlElement* e, const std::shared_ptr<Macros>& macros, const std::shared_ptr<Table>& symbols) {
    const std::string tag = e->ValueStr();
    if (tag == "xacro:property") {
      property(e, symbols);
      e->Parent()->RemoveChild(e);
    } else if (tag == "xacro:macro") {
      define_macro(e, macros);
      e->Parent()->RemoveChild(e);
    } else if (tag == "xacro:arg") {
      const std::string name = required(e, "name");
      if (!args_.count(name)) args_[name] = text_of(required(e, "default"), symbols, e);
      e->Parent()->RemoveChild(e);
    } else if (tag == "xacro:include") {
      include(e, macros, symbols);
    } else if (tag == "xacro:if" || tag == "xacro:unless") {
      const std::string condition = required(e, "value");
      bool keep = boolean(eval_text(condition, symbols, e), condition, e);
      if (tag == "xacro:unless") keep = !keep;
      if (keep) {
        eval_all(e, macros, symbols);
        replace(e, e, true);
      } else {
        e->Parent()->RemoveChild(e);
      }
    } else if (tag == "xacro:insert_block") {
      const std::string name = required(e, "name");
      Table* multi = symbols->holder("**" + name);
      Table* single = multi ? nullptr : symbols->holder("*" + name);
      if (!multi && !single) fail(e, fmt::format("xacro:insert_block: no block '{}' here", name), "pass it to the macro as a *block or **block parameter");
      const std::shared_ptr<TiXmlElement> block = (multi ? multi : single)->symbols[(multi ? "**" : "*") + name].block;
      std::unique_ptr<TiXmlNode> copy(block->Clone());
      count(copy.get());
      eval_all(copy->ToElement(), macros, symbols);
      replace(e, copy.get(), multi != nullptr);
    } else if (tag == "xacro:element") {
      const std::string name = text_of(required(e, "xacro:name"), symbols, e);
      if (name.empty()) fail(e, "xacro:element: the name is empty");
      e->RemoveAttribute("xacro:name");
      e->SetValue(name);
      return false;
    } else if (tag == "xacro:attribute") {
      const std::string name = text_of(required(e, "name"), symbols, e);
      const std::string value = text_of(required(e, "value"), symbols, e);
      if (name.empty()) fail(e, "xacro:attribute: the name is empty");
      if (TiXmlElement* parent = e->Parent()->ToElement()) parent->SetAttribute(name, value);
      e->Parent()->RemoveChild(e);
    } else if (tag == "xacro:call") {
      const std::string name = text_of(required(e, "macro"), symbols, e);
      e->RemoveAttribute("macro");
      e->SetValue("xacro:" + name);
      call_macro(e, macros, symbols);
    } else if (tag == "xacro:loop" || tag == "xacro:eval-comments" || tag == "xacro:targetNamespace") {
      fail(e, fmt::format("<{}> is not supported", tag), "expand this part with ROS's xacro, or write it out");
    } else {
      call_macro(e, macros, symbols);
    }
    return true;
  }

  void property(TiXmlElement* e, const std::shared_ptr<Table>& table) {
    const std::string name = text_of(required(e, "name"), table, e);
    const bool valid = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
                       std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
    if (!valid || name.rfind("__", 0) == 0) fail(e, fmt::format("'{}' is not a property name (a Python identifier, not starting with __)", name));
    const char* value = e->Attribute("value");
    const char* fallback = e->Attribute("default");
    const char* scope = e->Attribute("scope");
    const bool remove = e->Attribute("remove") && boolean(eval_text(attribute(e, "remove"), table, e), attribute(e, "remove"), e);
    if ((value != nullptr) + (fallback != nullptr) + remove > 1) fail(e, fmt::format("the property '{}' has more than one of value, default and remove", name));
    if (remove) {
      for (Table* t = table.get(); t; t = t->parent.get()) t->symbols.erase(name);
      return;
    }
    std::string text;
    if (fallback) {
      if (table->holder(name) || xacro::builtin(name)) return;
      text = fallback;
    } else if (value) {
      text = value;
    }
    bool lazy = !e->Attribute("lazy_eval") || boolean(eval_text(attribute(e, "lazy_eval"), table, e), attribute(e, "lazy_eval"), e);
    Table* target = table.get();
    if (scope && std::string(scope) == "global") {
      target = table->top();
      lazy = false;
    } else if (scope && std::string(scope) == "parent") {
      if (!table->parent) return;  // (ROS's xacro warns: no parent scope at the top)
      target = table->parent.get();
      lazy = false;
      if (!table->name_space)
        while (target->name_space && target->parent) target = target->parent.get();
    } else if (scope) {
      fail(e, fmt::format("scope=\"{}\" is not a scope", scope), "use scope=\"parent\" or scope=\"global\", or leave it out");
    }
    Symbol s;
    if (!value && !fallback) {
      // a property with a body: a block for xacro:insert_block
      s.block.reset(e->Clone()->ToElement());
      count(s.block.get());
      target->symbols["**" + name] = std::move(s);
      return;
    }
    Value v = lazy ? literal(Value(text)) : literal(eval_text(text, table, e));
    if (lazy && v.is_string()) {
      s.lazy = true;
      s.raw = v.str();  // (a quoted literal's quotes are gone before it is evaluated)
    }
    s.value = std::move(v);
    target->symbols[name] = std::move(s);
  }

  void define_macro(TiXmlElement* e, const std::shared_ptr<Macros>& macros) {
    std::string name = required(e, "name");
    if (name.rfind("xacro:", 0) == 0) name = name.substr(6);
    if (name == "call" || name.find('.') != std::string::npos) fail(e, fmt::format("'{}' cannot name a macro", name));
    auto m = std::make_shared<Macro>();
    m->name = name;
    m->file = file_;
    m->line = e->Row();
    const std::string params = attribute(e, "params");
    std::size_t i = 0;
    while (i < params.size()) {
      while (i < params.size() && std::isspace(static_cast<unsigned char>(params[i]))) ++i;
      if (i >= params.size()) break;
      std::size_t j = i;
      while (j < params.size() && !std::isspace(static_cast<unsigned char>(params[j])) && params[j] != ':' && params[j] != '=') ++j;
      Macro::Param p;
      p.name = params.substr(i, j - i);
      i = j;
      if (i < params.size() && (params[i] == ':' || params[i] == '=')) {
        i += params[i] == ':' ? 1 : 0;
        if (i >= params.size() || params[i] != '=') fail(e, fmt::format("the macro '{}': parameter '{}' has ':' without '='", name, p.name));
        ++i;
        if (i < params.size() && params[i] == '^') {
          p.forward = true;
          ++i;
          if (i < params.size() && params[i] == '|') ++i;
        }
        // the default: up to the next blank outside quotes, ${} and $()
        std::string d;
        while (i < params.size() && !std::isspace(static_cast<unsigned char>(params[i]))) {
          const char c = params[i];
          if (c == '\'' || c == '"') {
            const std::size_t close = params.find(c, i + 1);
            if (close == std::string::npos) fail(e, fmt::format("the macro '{}': a quote in the default of '{}' is not closed", name, p.name));
            d += params.substr(i, close - i + 1);
            i = close + 1;
          } else if (c == '$' && i + 1 < params.size() && (params[i + 1] == '{' || params[i + 1] == '(')) {
            const std::size_t close = params.find(params[i + 1] == '{' ? '}' : ')', i);
            if (close == std::string::npos) fail(e, fmt::format("the macro '{}': the default of '{}' is not closed", name, p.name));
            d += params.substr(i, close - i + 1);
            i = close + 1;
          } else {
            d += c;
            ++i;
          }
        }
        if (!d.empty()) p.fallback = d;  // (`name:=` with nothing after it is no default, as in ROS's xacro)
      }
      m->params.push_back(std::move(p));
    }
    m->body.reset(e->Clone()->ToElement());
    macros->macros[name] = std::move(m);
  }

  void call_macro(TiXmlElement* e, const std::shared_ptr<Macros>& macros, const std::shared_ptr<Table>& symbols) {
    const std::string full = e->ValueStr().substr(6);
    std::shared_ptr<Macros> where = macros;
    std::shared_ptr<Table> scope = symbols;
    std::shared_ptr<Macro> m = macros->find(full);
    if (!m) {
      // ns.name: the include's name spaces, one after another
      std::string rest = full;
      for (std::size_t dot; (dot = rest.find('.')) != std::string::npos; rest = rest.substr(dot + 1)) {
        const auto* space = where->space(rest.substr(0, dot));
        if (!space) break;
        where = space->first;
        scope = space->second;
      }
      if (rest != full) m = where->find(rest);
    }
    if (!m) fail(e, fmt::format("unknown macro '{}'", e->ValueStr()), "define it with <xacro:macro name=\"...\">, or include the file that does");
    if (static_cast<int>(frames_.size()) > kMaxMacroDepth)
      fail(e, fmt::format("macros call one another more than {} deep (the macro '{}')", kMaxMacroDepth, m->name), "check for a macro that calls itself without end");

    auto local = std::make_shared<Table>();
    local->parent = scope;
    std::vector<Macro::Param> params = m->params;
    auto param_named = [&](const std::string& n) { return std::find_if(params.begin(), params.end(), [&](const Macro::Param& p) { return p.name == n; }); };
    std::vector<std::pair<std::string, std::string>> given;
    for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next()) given.emplace_back(a->Name(), a->ValueStr());
    for (const auto& [name, value] : given) {
      if (name.rfind("xmlns", 0) == 0) continue;
      const auto p = param_named(name);
      if (p == params.end())
        fail(e, fmt::format("the macro '{}' has no parameter '{}'", m->name, name), fmt::format("its parameters: {}", describe_params(*m)));
      params.erase(p);
      Symbol s;
      s.value = literal(eval_text(value, scope, e));
      local->symbols[name] = std::move(s);
      e->RemoveAttribute(name.c_str());
    }
    eval_all(e, where, scope);  // the blocks, in the caller's scope (the macro's name space for ns.macro)
    TiXmlElement* block = e->FirstChildElement();
    for (auto p = params.begin(); p != params.end();) {
      if (p->name[0] != '*') {
        ++p;
        continue;
      }
      if (!block) fail(e, fmt::format("the macro '{}' needs the block '{}' and was given too few", m->name, p->name), "give one child element per block parameter, in order");
      Symbol s;
      s.block.reset(block->Clone()->ToElement());
      local->symbols[p->name] = std::move(s);
      block = block->NextSiblingElement();
      p = params.erase(p);
    }
    if (block) fail(block, fmt::format("the macro '{}' was given a block <{}> it has no parameter for", m->name, block->Value()));
    for (auto p = params.begin(); p != params.end();) {
      Symbol s;
      if (p->forward) {
        if (scope->holder(p->name)) {
          s.value = literal(*lookup(p->name, scope, e));
        } else if (p->fallback) {
          s.value = literal(eval_text(*p->fallback, scope, e));
        } else {
          fail(e, fmt::format("the macro '{}' forwards '{}' (^) and the caller has no property of that name", m->name, p->name));
        }
      } else if (p->fallback) {
        s.value = literal(eval_text(*p->fallback, scope, e));
      } else {
        ++p;
        continue;
      }
      local->symbols[p->name] = std::move(s);
      p = params.erase(p);
    }
    if (!params.empty()) {
      std::string missing;
      for (const auto& p : params) missing += (missing.empty() ? "" : ", ") + p.name;
      fail(e, fmt::format("the macro '{}' is called without {}", m->name, missing), "give every parameter that has no default");
    }
    std::unique_ptr<TiXmlNode> body(m->body->Clone());
    count(body.get());
    auto local_macros = std::make_shared<Macros>();
    local_macros->parent = where;
    frames_.push_back({file_, e->Row(), fmt::format("in macro '{}' called from", m->name)});
    const std::string caller_file = file_;
    file_ = m->file;
    eval_all(body->ToElement(), local_macros, local);
    file_ = caller_file;
    frames_.pop_back();
    replace(e, body.get(), true);
  }

  static std::string describe_params(const Macro& m) {
    std::string out;
    for (const auto& p : m.params) out += (out.empty() ? "" : " ") + p.name;
    return out.empty() ? "none" : out;
  }

  void include(TiXmlElement* e, const std::shared_ptr<Macros>& macros, const std::shared_ptr<Table>& symbols) {
    const std::string spec = text_of(required(e, "filename"), symbols, e);
    if (spec.find_first_of("*?[") != std::string::npos) fail(e, fmt::format("xacro:include of a pattern ('{}') is not supported", spec), "include each file by name");
    const bool optional = e->Attribute("optional") && boolean(eval_text(attribute(e, "optional"), symbols, e), attribute(e, "optional"), e);
    const std::string file = absolute(spec);
    if (std::find(include_stack_.begin(), include_stack_.end(), file) != include_stack_.end())
      fail(e, fmt::format("'{}' includes itself (an include cycle)", file), "remove the include that closes the cycle");
    if (static_cast<int>(include_stack_.size()) > kMaxIncludeDepth) fail(e, fmt::format("includes nest deeper than {}", kMaxIncludeDepth));
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) {
      if (optional) {
        e->Parent()->RemoveChild(e);
        return;
      }
      fail(e, fmt::format("xacro:include: no file '{}'", file), "check the filename, its package path (--package-path) or the arguments");
    }
    if (fs::file_size(file, ec) > kMaxFileBytes) fail(e, fmt::format("xacro:include: '{}' is larger than {} MB", file, kMaxFileBytes >> 20));
    const std::optional<std::string> text = io::read_file(file);
    if (!text) fail(e, fmt::format("xacro:include: '{}' cannot be read", file));
    out_.files.push_back(file);
    auto doc = std::make_unique<TiXmlDocument>();
    parse(*doc, *text, file);
    TiXmlElement* root = doc->RootElement();
    if (!root) fail_at(file, 0, "the included file has no root element", "a xacro file is XML with a <robot> root");
    std::shared_ptr<Macros> into_macros = macros;
    std::shared_ptr<Table> into_symbols = symbols;
    if (const char* ns = e->Attribute("ns")) {
      const std::string name = text_of(ns, symbols, e);
      into_macros = std::make_shared<Macros>();
      into_symbols = std::make_shared<Table>();
      into_symbols->parent = symbols;
      into_symbols->name_space = true;
      into_symbols->name = name;
      macros->name_spaces[name] = {into_macros, into_symbols};
      Symbol s;
      s.value.v = std::shared_ptr<const xacro::Scope>(std::make_shared<TableScope>(this, into_symbols, name));
      symbols->symbols[name] = std::move(s);
    }
    frames_.push_back({file_, e->Row(), "included from"});
    include_stack_.push_back(file);
    const std::string includer = file_;
    file_ = file;
    eval_all(root, into_macros, into_symbols);
    file_ = includer;
    include_stack_.pop_back();
    frames_.pop_back();
    replace(e, root, true);
  }

  // an include's name space as a value: ns.property (weakly: the including table holds this value and
  // is the name space's parent, so a strong pointer would be a cycle that is never freed)
  struct TableScope : xacro::Scope {
    TableScope(Expander* x, const std::shared_ptr<Table>& t, std::string n) : expander(x), table(t), name(std::move(n)) {}
    std::optional<Value> member(const std::string& m) const override {
      const std::shared_ptr<Table> t = table.lock();
      return t ? expander->lookup(m, t, nullptr) : std::nullopt;
    }
    std::string describe() const override { return "the name space '" + name + "'"; }
    Expander* expander;
    std::weak_ptr<Table> table;
    std::string name;
  };

  const XacroOptions& options_;
  std::map<std::string, std::string> args_;
  std::string file_;                        // the file whose elements are being expanded (messages)
  std::vector<std::string> include_stack_;  // the files included, for relative paths and cycles
  std::vector<Frame> frames_;
  long made_ = 0;
  XacroExpansion out_;
};

}  // namespace

XacroExpansion expand_xacro(const std::string& file, const std::string& text, const XacroOptions& options) {
  Expander expander(options);
  return expander.run(file, text);
}

}  // namespace wearplace
