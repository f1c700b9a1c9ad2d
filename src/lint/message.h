#pragma once
/// What every lint check uses to word its messages: numbers, quoted names, and one warning
/// appended at a location. Internal to src/lint.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "checks.h"

namespace sr::lint {

/// A number for messages: 3 significant digits.
inline std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

inline std::string quoted(const std::string& s) { return "'" + s + "'"; }

/// The name vertex `v` of `d` was given in the file.
inline std::string vname(const Definition& d, std::uint32_t v) { return d.vertex_name(v); }

inline void warn(std::vector<Diagnostic>& out, const FileLoc& loc, std::string what) {
    out.push_back({Diagnostic::Kind::Warning, loc, std::move(what)});
}

}  // namespace sr::lint
