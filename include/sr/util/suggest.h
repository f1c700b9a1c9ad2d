#pragma once
/// "Did you mean …": the known word nearest to a misspelled one, for messages that say how
/// to fix a mistake (options, user-file keys, object-file keywords).
#include <string>
#include <string_view>
#include <vector>

namespace sr {

/// The candidate nearest to `word` (edit distance with adjacent transpositions, case
/// ignored), if it is near enough to be a slip: at most 1 edit for words of up to 4
/// letters, 2 up to 8, 3 beyond. Empty if none is.
std::string nearest_word(std::string_view word, const std::vector<std::string>& candidates);

/// " (did you mean 'X'?)" for the nearest candidate, or "" if none is near.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace sr
