#pragma once
// Small text helpers for messages: "did you mean" suggestions and lists of names.

#include <string>
#include <string_view>
#include <vector>

namespace wearplace {

// Levenshtein distance, case-sensitive.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word`, or "" when none is close enough to be a plausible typo
// (distance at most max(2, |word| / 3), or one is a case-insensitive match of the other), or else the
// only candidate that starts with `word` (3 characters or more: "upper_arm" for "upper_arm_link").
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "" when there is no close candidate.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

// "'a', 'b', 'c'" (all of them; at most `max_items`, then "... and N more")
std::string quoted_list(const std::vector<std::string>& items, std::size_t max_items = 40);

// "1 thread", "2 threads": the count and the noun, plural (`plural`, or the noun and "s") but for 1
std::string count_of(long n, std::string_view noun, std::string_view plural = {});

// true if `text` ends with `suffix`
bool ends_with(std::string_view text, std::string_view suffix);

// The whole of `text` as a decimal number (an optional sign, digits, a point, an exponent: no spaces,
// "inf", "nan" or hexadecimal), correctly rounded like strtod but several times faster (std::from_chars).
enum class DecimalParse { kOk, kNotANumber, kOutOfRange };
DecimalParse parse_decimal(std::string_view text, double& value);

}  // namespace wearplace
