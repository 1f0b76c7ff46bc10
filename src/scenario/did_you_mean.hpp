// Private: edit distance and the "did you mean" hint for unknown keys and enum values.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rcmsim::scenario::detail {

/// Optimal-string-alignment distance (insertions, deletions, substitutions, adjacent swaps).
int editDistance(const std::string& a, const std::string& b);

/// The candidate nearest to `word` when it is near enough to be a typo (distance <= 1 for words
/// of up to 4 characters, else <= 2, compared case-insensitively), else nothing.
std::optional<std::string> closestMatch(const std::string& word,
                                        const std::vector<std::string>& candidates);

}  // namespace rcmsim::scenario::detail
