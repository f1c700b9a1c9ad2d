#pragma once
/// "Did you mean …": the known word nearest to a misspelled one, for messages that say how
/// to fix a mistake (options, user-file keys, object-file keywords).
#include <string>
#include <string_view>
#include <vector>

namespace sr {

/// The candidate `word` most likely stands for, case ignored: the one candidate it begins
/// (a word cut short, at least 3 letters after any leading dashes); else the nearest by
/// edit distance with adjacent transpositions, if near enough to be a slip (at most 1 edit
/// for words of up to 4 letters, 2 up to 8, 3 beyond); else the one candidate that begins
/// with all of it but its last letter (at least 4 letters). Empty if none is.
std::string nearest_word(std::string_view word, const std::vector<std::string>& candidates);

/// " (did you mean 'X'?)" for the nearest candidate, or "" if none is near.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace sr
