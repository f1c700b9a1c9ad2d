#include "sr/file/vertex_index.h"

#include <algorithm>

namespace sr {

namespace {
/// The table may reach this many entries more than twice the names given, so that the
/// usual numbering (V1, V2, ... in order, or nearly) lands in it, and a name with a large
/// number among few names costs no large table.
constexpr std::size_t kTableSlack = 4096;
}  // namespace

std::uint32_t VertexIndex::number(std::string_view name) {
    if (name.size() < 2 || name.size() > 10 || name[0] != 'V' || name[1] < '1' || name[1] > '9') return 0;
    std::uint32_t n = 0;
    for (std::size_t i = 1; i < name.size(); ++i) {
        const unsigned digit = static_cast<unsigned char>(name[i]) - unsigned{'0'};
        if (digit > 9) return 0;
        n = n * 10 + digit;
    }
    return n;
}

std::optional<std::uint32_t> VertexIndex::find(std::string_view name) const {
    const std::uint32_t n = number(name);
    if (n != 0 && n < by_number_.size() && by_number_[n] != 0) return by_number_[n] - 1;
    if (others_.empty()) return std::nullopt;
    auto it = others_.find(std::string(name));
    if (it == others_.end()) return std::nullopt;
    return it->second;
}

bool VertexIndex::add(std::string_view name, std::uint32_t v) {
    if (find(name)) return false;
    const std::uint32_t n = number(name);
    if (n != 0 && n < 2 * std::size_t{count_} + kTableSlack) {
        if (n >= by_number_.size()) by_number_.resize(std::max<std::size_t>(n + 1, 2 * by_number_.size()));
        by_number_[n] = v + 1;
    } else {
        others_.emplace(name, v);
    }
    ++count_;
    return true;
}

void VertexIndex::clear() {
    std::vector<std::uint32_t>().swap(by_number_);
    others_.clear();
    count_ = 0;
}

}  // namespace sr
