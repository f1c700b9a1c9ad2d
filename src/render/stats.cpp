#include "sr/render/stats.h"

#include <iomanip>
#include <sstream>

namespace sr {

void Stats::set_seconds(const std::string& key, double s) {
    std::ostringstream ss;
    ss << std::fixed << std::setprecision(6) << s;
    entries_.emplace_back(key, ss.str());
}

std::string Stats::get(const std::string& key) const {
    for (const auto& [k, v] : entries_)
        if (k == key) return v;
    return {};
}

void Stats::print(std::ostream& out) const {
    for (const auto& [k, v] : entries_) out << k << ": " << v << "\n";
}

}  // namespace sr
