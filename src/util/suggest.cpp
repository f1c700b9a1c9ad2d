#include "sr/util/suggest.h"

#include <algorithm>
#include <cctype>

namespace sr {

namespace {

/// Whether two characters are the same letter, case ignored.
bool same_letter(char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
}

/// Optimal string alignment distance: insertions, deletions, substitutions and swaps of
/// two neighbours each cost 1; letters compared without case.
std::size_t distance(std::string_view a, std::string_view b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
        for (std::size_t j = 1; j <= b.size(); ++j) {
            d[i][j] = std::min(
                {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (same_letter(a[i - 1], b[j - 1]) ? 0 : 1)});
            if (i > 1 && j > 1 && same_letter(a[i - 1], b[j - 2]) && same_letter(a[i - 2], b[j - 1]))
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

/// The characters of `word` after its leading dashes.
std::size_t letters_of(std::string_view word) {
    return word.size() - std::min(word.find_first_not_of('-'), word.size());
}

/// The one candidate `fits`; empty if none or several do.
template <class Fits>
std::string the_one(const std::vector<std::string>& candidates, Fits&& fits) {
    std::string found;
    for (const std::string& c : candidates) {
        if (!fits(std::string_view(c))) continue;
        if (!found.empty() && found != c) return {};
        found = c;
    }
    return found;
}

/// The one candidate that begins with `stem` (case ignored), if `stem` has at least
/// `letters` characters after its leading dashes; empty if none or several do.
std::string only_one_beginning(std::string_view stem, const std::vector<std::string>& candidates, std::size_t letters) {
    if (letters_of(stem) < letters) return {};
    return the_one(candidates, [&](std::string_view c) {
        return c.size() >= stem.size() && std::equal(stem.begin(), stem.end(), c.begin(), same_letter);
    });
}

/// The one candidate that holds every character of `word` in order, with at most as many
/// more as `word` has letters (a word with letters left out: "lit" for "light"), if `word`
/// has at least 3 letters after its leading dashes; empty if none or several do.
std::string only_one_holding(std::string_view word, const std::vector<std::string>& candidates) {
    const std::size_t letters = letters_of(word);
    if (letters < 3) return {};
    return the_one(candidates, [&](std::string_view c) {
        if (c.size() <= word.size() || c.size() > word.size() + letters) return false;
        std::size_t i = 0;
        for (std::size_t j = 0; j < c.size() && i < word.size(); ++j)
            if (same_letter(word[i], c[j])) ++i;
        return i == word.size();
    });
}

}  // namespace

std::string nearest_word(std::string_view word, const std::vector<std::string>& candidates) {
    if (word.size() > 64) return {};
    // A word cut short ("--wire", "amb"): the one candidate it begins, nearer in intent than
    // any slip of as many letters ("--size").
    if (std::string whole = only_one_beginning(word, candidates, 3); !whole.empty()) return whole;
    const std::size_t allowed = word.size() <= 4 ? 1 : word.size() <= 8 ? 2 : 3;
    std::string best;
    std::size_t best_distance = allowed + 1;
    for (const std::string& c : candidates) {
        const std::size_t dist = distance(word, c);
        if (dist < best_distance) {
            best_distance = dist;
            best = c;
        }
    }
    // A short word with the wrong ending ("--shade"): the one candidate that begins with all
    // of it but its last letter.
    if (best.empty() && !word.empty()) best = only_one_beginning(word.substr(0, word.size() - 1), candidates, 4);
    // Letters left out, more than the allowance ("lit", "--wrfrm"): the one candidate that
    // holds the word's letters in order.
    if (best.empty()) best = only_one_holding(word, candidates);
    return best;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
    const std::string best = nearest_word(word, candidates);
    return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
}

}  // namespace sr
