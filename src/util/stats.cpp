#include "sr/util/stats.h"

#include <iomanip>
#include <sstream>

namespace sr {

void Stats::set_seconds(const std::string& key, double s) {
    std::ostringstream ss;
    ss << std::fixed << std::setprecision(6) << s;
    add(key, ss.str(), false);
}

std::string Stats::get(const std::string& key) const {
    for (const auto& [k, v] : entries_)
        if (k == key) return v;
    return {};
}

void Stats::print(std::ostream& out) const {
    for (const auto& [k, v] : entries_) out << k << ": " << v << "\n";
}

void Stats::print_json(std::ostream& out) const {
    auto quoted = [&](const std::string& t) {
        out << '"';
        for (char c : t) {
            if (c == '"' || c == '\\') out << '\\' << c;
            else if (static_cast<unsigned char>(c) < 0x20) out << ' ';
            else out << c;
        }
        out << '"';
    };
    out << "{";
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        const auto& [k, v] = entries_[i];
        out << (i ? ",\n  " : "\n  ");
        quoted(k);
        out << ": ";
        if (text_[i]) quoted(v);
        else out << v;
    }
    out << "\n}\n";
}

}  // namespace sr
