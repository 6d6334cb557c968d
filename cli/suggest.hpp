#pragma once
/// "Did you mean": the closest known word to a mistyped one, by edit distance.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::cli {

/// Optimal-string-alignment distance: insertions, deletions, substitutions and transpositions
/// of two adjacent characters each cost 1 ("--episdoes" is 1 from "--episodes").
std::size_t EditDistance(std::string_view a, std::string_view b);

/// The candidate nearest to `word` when it is near enough to be a typo of it: at most
/// max(2, |word| / 3) edits away (the first of equally near ones); nullopt otherwise.
std::optional<std::string> Closest(std::string_view word,
                                   const std::vector<std::string>& candidates);

}  // namespace swarm::cli
