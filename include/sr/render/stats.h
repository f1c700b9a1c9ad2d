#pragma once
/// `--stats`: what a render did, as stable `key: value` lines.
#include <cstdint>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace sr {

class Stats {
public:
    void set(const std::string& key, std::uint64_t v) { entries_.emplace_back(key, std::to_string(v)); }
    void set(const std::string& key, int v) { entries_.emplace_back(key, std::to_string(v)); }
    void set_seconds(const std::string& key, double s);
    void set_text(const std::string& key, const std::string& v) { entries_.emplace_back(key, v); }
    const std::vector<std::pair<std::string, std::string>>& entries() const { return entries_; }
    /// The value of a key, or "" (for tests).
    std::string get(const std::string& key) const;
    void print(std::ostream& out) const;

private:
    std::vector<std::pair<std::string, std::string>> entries_;
};

}  // namespace sr
