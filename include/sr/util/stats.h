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
    void set(const std::string& key, std::uint64_t v) { add(key, std::to_string(v), false); }
    void set(const std::string& key, int v) { add(key, std::to_string(v), false); }
    void set_seconds(const std::string& key, double s);
    void set_text(const std::string& key, const std::string& v) { add(key, v, true); }
    const std::vector<std::pair<std::string, std::string>>& entries() const { return entries_; }
    /// The value of a key, or "" (for tests).
    std::string get(const std::string& key) const;
    void print(std::ostream& out) const;
    /// One JSON object: counts and times as numbers, texts as strings.
    void print_json(std::ostream& out) const;

private:
    void add(const std::string& key, std::string value, bool text) {
        entries_.emplace_back(key, std::move(value));
        text_.push_back(text);
    }
    std::vector<std::pair<std::string, std::string>> entries_;
    std::vector<bool> text_;
};

}  // namespace sr
