#pragma once
// Small text helpers for messages.
#include <string>
#include <vector>

namespace oristudio {

/// Levenshtein edit distance.
int edit_distance(const std::string& a, const std::string& b);
/// The closest candidate to `word` if it is plausibly a typo of it (distance <= max(2, |word|/3)),
/// else "".
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);
/// " (did you mean 'x'?)" or "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace oristudio
