#pragma once
// String helpers for messages: quoting, joining, "did you mean" suggestions.
#include <string>
#include <string_view>
#include <vector>

namespace scc {

// The candidate closest to `word` by edit distance, if it is close enough to be a likely typo.
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

// " (did you mean 'X'?)" or "".
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

// 'a', 'b' and 'c'
std::string quotedList(const std::vector<std::string>& items, std::string_view conjunction = "and");

std::string join(const std::vector<std::string>& items, std::string_view separator);

bool startsWith(std::string_view s, std::string_view prefix);
bool endsWith(std::string_view s, std::string_view suffix);
std::string_view trim(std::string_view s);

}  // namespace scc
