#pragma once
/// The vertex names of the definition being read, and the index each one was given.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace sr {

/// Names of the usual form V<n> (n written in decimal without a leading zero, as a mesh's
/// V1, V2, ...) are found through a table indexed by n, any other name through a hash map:
/// a file of millions of vertices is read without a string made or hashed for each name.
class VertexIndex {
public:
    /// Gives `name` the index `v`; false (and nothing changed) if the name has one already.
    bool add(std::string_view name, std::uint32_t v);
    /// The index of `name`, if it has one.
    std::optional<std::uint32_t> find(std::string_view name) const;
    /// Forgets every name (a new definition), and the table's memory.
    void clear();

    /// n for a name V<n> of the usual form with n < 10^9, else 0.
    static std::uint32_t number(std::string_view name);

private:
    std::vector<std::uint32_t> by_number_;  // at n: 1 + the index of V<n>, or 0
    std::unordered_map<std::string, std::uint32_t> others_;
    std::uint32_t count_ = 0;  // names given
};

}  // namespace sr
