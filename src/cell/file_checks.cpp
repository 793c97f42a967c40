#include "cell/file_checks.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace wearplace {

namespace {

// where a PLY header ends as assimp's reader finds it: a line (lines end at CR, LF, NUL or FF) whose
// first word, after blanks, is end_header; without one assimp reads past the end of the file forever
std::size_t find_end_header(const std::string& head) {
  const auto line_end = [](char c) { return c == '\r' || c == '\n' || c == '\0' || c == '\f'; };
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  static const std::string token = "end_header";
  for (std::size_t at = head.find(token); at != std::string::npos; at = head.find(token, at + 1)) {
    std::size_t before = at;
    while (before > 0 && blank(head[before - 1])) --before;
    const std::size_t after = at + token.size();
    if ((before == 0 || line_end(head[before - 1])) && (after == head.size() || line_end(head[after]) || blank(head[after]))) return at;
  }
  return std::string::npos;
}

}  // namespace

// A PLY header's element counts against the bytes that follow it: assimp believes the counts (it
// reserves and reads what they declare), so a header that promises more than the file holds is refused.
// Each item takes at least 2 bytes per property in ASCII (a digit and a separator), its size in binary.
std::optional<FileProblem> ply_header_problem(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::size_t end = find_end_header(head);
  if (end == std::string::npos) return FileProblem{"PLY without an end_header line in its first 64 KiB", "re-export the mesh"};
  const std::size_t body_start = head.find('\n', end);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  const double body = body_start == std::string::npos || ec ? 0.0 : static_cast<double>(size - (body_start + 1));
  const std::map<std::string, int> sizes = {{"char", 1},   {"uchar", 1}, {"int8", 1},    {"uint8", 1},   {"short", 2},   {"ushort", 2},
                                            {"int16", 2},  {"uint16", 2}, {"int", 4},    {"uint", 4},    {"int32", 4},   {"uint32", 4},
                                            {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  std::istringstream lines(head.substr(0, end));
  std::string line;
  bool ascii = true;
  double needed = 0.0, count = 0.0, per_item = 0.0;
  std::string element;
  auto close_element = [&] { needed += count * per_item; };
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "format") {
      words >> word;
      ascii = word == "ascii";
    } else if (word == "element") {
      close_element();
      words >> element >> count;
      if (!words || !(count >= 0) || !std::isfinite(count))
        return FileProblem{fmt::format("PLY header line '{}': not an element count", line), "re-export the mesh"};
      per_item = 0.0;
    } else if (word == "property") {
      std::string type;
      words >> type;
      if (type == "list") words >> type;  // (a list's count type: at least the count is there)
      const auto it = sizes.find(type);
      per_item += ascii ? 2.0 : (it == sizes.end() ? 1.0 : it->second);
    }
  }
  close_element();
  if (needed > body)
    return FileProblem{fmt::format("its PLY header declares elements that need at least {:.4g} bytes, and the file has {:.4g} bytes after the header", needed, body),
                       "re-export the mesh (the header's counts do not match its data)"};
  return std::nullopt;
}

// Entity definitions found as OpenCASCADE's STEP lexer finds them (StepFile/step.lex): "#N" followed by
// blanks (not line ends) and "=", outside comments (/* */) and strings; a string ends at a quote followed
// by blanks or line ends and then ',' or ')', and everything after END-ISO-10303-21; is skipped.
std::optional<FileProblem> step_entity_problem(const std::string& file) {
  enum class At { kCode, kSlash, kName, kNameGap, kString, kStringQuote, kComment, kCommentStar };
  std::ifstream in(file, std::ios::binary);
  std::vector<std::pair<std::uint64_t, std::size_t>> names;  // (N, line), in the file's order
  At at = At::kCode;
  std::uint64_t name = 0;
  bool named = false, name_fits = true, scoped = false, ended = false;
  std::string recent;  // the last characters of code, for END-ISO
  std::size_t line = 1;
  std::vector<char> block(1 << 20);
  while (in && !ended) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const std::size_t n = static_cast<std::size_t>(in.gcount());
    for (std::size_t i = 0; i < n && !ended; ++i) {
      const char c = block[i];
      if (c == '\n') ++line;
      if (at == At::kName) {
        if (c >= '0' && c <= '9') {
          name_fits = name_fits && name < (std::uint64_t(1) << 59);
          name = name * 10 + static_cast<std::uint64_t>(c - '0');
          named = true;
          continue;
        }
        at = named ? At::kNameGap : At::kCode;
      }
      if (at == At::kNameGap) {
        if (c == ' ' || c == '\t') continue;
        if (c == '=' && name_fits) names.emplace_back(name, line);
        at = At::kCode;
      }
      if (at == At::kSlash) {
        at = c == '*' ? At::kComment : At::kCode;
        if (at == At::kComment) continue;
      }
      switch (at) {
        case At::kCode:
          if (c == '#') {
            at = At::kName;
            name = 0;
            named = false;
            name_fits = true;
          } else if (c == '\'') {
            at = At::kString;
          } else if (c == '/') {
            at = At::kSlash;
          }
          recent.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
          if (recent.size() > 7) recent.erase(0, 1);
          ended = recent == "END-ISO";
          scoped = scoped || recent.compare(1, std::string::npos, "&SCOPE") == 0;
          break;
        case At::kString:
          if (c == '\'') at = At::kStringQuote;
          break;
        case At::kStringQuote:  // (a quote in a string: the string's end only if ',' or ')' comes next)
          if (c == ',' || c == ')') at = At::kCode;
          else if (c != ' ' && c != '\n' && c != '\r' && c != '\'') at = At::kString;
          break;
        case At::kComment:
        case At::kCommentStar:
          at = c == '*' ? At::kCommentStar : (at == At::kCommentStar && c == '/') ? At::kCode : At::kComment;
          break;
        default:
          break;
      }
    }
  }
  // the name whose second definition comes first in the file
  std::stable_sort(names.begin(), names.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::pair<std::uint64_t, std::size_t>* first = nullptr;
  std::size_t second_line = 0, repeated = 0;
  for (std::size_t k = 1; k < names.size(); ++k) {
    if (names[k].first != names[k - 1].first) continue;
    if (k < 2 || names[k - 2].first != names[k].first) ++repeated;
    if (!first || names[k].second < second_line) {
      first = &names[k - 1];
      second_line = names[k].second;
    }
  }
  if (!first) return std::nullopt;
  return FileProblem{fmt::format("STEP entity #{} is defined twice, on lines {} and {}{}", first->first, first->second, second_line,
                                 repeated > 1 ? fmt::format(" ({} names are defined more than once)", repeated) : std::string()),
                     scoped ? "the file uses &SCOPE, whose local names OpenCASCADE's reader mishandles: export it without scopes"
                            : "the file is corrupt, or two files joined into one: re-export it"};
}

}  // namespace wearplace
