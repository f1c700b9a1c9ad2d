#pragma once
/// The user file (docs/user-file.md): viewing and lighting parameters, one `KEY VALUES…` per line.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "sr/util/error.h"
#include "sr/util/limits.h"

namespace sr {

struct Light {
    glm::dvec3 position{0.0};
    double intensity = 1.0;   ///< Ip ≥ 0
    glm::vec3 color{1.0f};    ///< Lc, 0..1
};

/// Everything a user file says, with the defaults of docs/user-file.md filled in.
struct UserSettings {
    glm::dvec3 eye{0.0};
    glm::dvec3 forward{0.0, 0.0, -1.0};  ///< unit viewing direction (from look or dir)
    glm::dvec3 up{0.0, 1.0, 0.0};
    double fov = 45.0;                   ///< vertical, degrees
    int width = 640, height = 480;
    std::vector<Light> lights;
    double ambient = 0.1, kd = 0.7, ks = 0.3, gloss = 10.0;
    double shadow = 0.5;                 ///< raca's shadow factor, 0 ≤ f < 1
    glm::vec3 background{0.0f};
    /// Smooth shading's crease angle in degrees, 0..180: at a vertex, a polygon's corner
    /// averages only the polygons whose normals lie within it of its own. None: every
    /// polygon at the vertex (the paper's rule).
    std::optional<double> crease;
    FileLoc size_loc;                    ///< where `size` stood (for "too large" errors)
};

UserSettings parse_user_text(std::string_view text, const std::string& file_name);
/// Whether `text` starts like a user file: its first word is a user-file key.
bool looks_like_user_file(std::string_view text);
/// Reads and parses the user file at `path` ("-": standard input), at most `max_file_bytes`.
UserSettings parse_user_file(const std::string& path, std::uint64_t max_file_bytes = Limits{}.max_file_bytes);

}  // namespace sr
