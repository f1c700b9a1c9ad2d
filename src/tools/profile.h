#pragma once
/// The lathe's profile file: one `radius height` pair per line, `//` comments, blank lines
/// free (docs/tools.md). Errors are InputErrors at FILE:LINE:COL, as in the object files.
#include <string>
#include <string_view>
#include <vector>

#include "shapes.h"

namespace sr::tools {

/// Parses profile text; `file_name` names it in messages. Radii must be ≥ 0; at least two
/// distinct points are required.
std::vector<ProfilePoint> parse_profile(std::string_view text, const std::string& file_name);

}  // namespace sr::tools
