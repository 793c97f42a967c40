#include "core/text.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <numeric>

#include <fmt/format.h>

namespace wearplace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // one row of the dynamic programme at a time
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitute});
      diagonal = above;
    }
  }
  return row[b.size()];
}

namespace {
std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}
}  // namespace

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string word_lower = lower(word);
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& c : candidates) {
    if (lower(c) == word_lower) return c;
    const std::size_t d = edit_distance(word_lower, lower(c));
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  if (!best.empty() || word_lower.size() < 3) return best;
  // a shortened name ("upper_arm" for "upper_arm_link"): the one candidate that starts with it
  std::string prefixed;
  for (const std::string& c : candidates) {
    if (lower(c).rfind(word_lower, 0) != 0) continue;
    if (!prefixed.empty()) return {};
    prefixed = c;
  }
  return prefixed;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string match = closest_match(word, candidates);
  return match.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", match);
}

std::string quoted_list(const std::vector<std::string>& items, std::size_t max_items) {
  std::string out;
  const std::size_t shown = std::min(items.size(), max_items);
  for (std::size_t i = 0; i < shown; ++i) {
    if (i > 0) out += ", ";
    out += "'" + items[i] + "'";
  }
  if (items.size() > shown) out += fmt::format(" ... and {} more", items.size() - shown);
  return out;
}

bool ends_with(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

DecimalParse parse_decimal(std::string_view text, double& value) {
  // from_chars takes no '+': one is skipped where a digit or a point follows
  if (text.size() > 1 && text[0] == '+' && text[1] != '+' && text[1] != '-') text.remove_prefix(1);
  if (text.empty() || text.find_first_not_of("0123456789+-.eE") != std::string_view::npos) return DecimalParse::kNotANumber;
  const char* end = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(text.data(), end, value, std::chars_format::general);
  if (r.ec == std::errc::result_out_of_range) return DecimalParse::kOutOfRange;
  if (r.ec != std::errc() || r.ptr != end) return DecimalParse::kNotANumber;
  return DecimalParse::kOk;
}

std::string count_of(long n, std::string_view noun, std::string_view plural) {
  std::string s = std::to_string(n) + " ";
  if (n == 1) return s.append(noun);
  if (plural.empty()) return s.append(noun).append("s");
  return s.append(plural);
}

}  // namespace wearplace
