#include "sr/geometry/camera.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace sr {

Camera::Camera(const UserSettings& u, int width, int height)
    : eye_(u.eye), forward_(glm::normalize(u.forward)), width_(width), height_(height) {
    right_ = glm::normalize(glm::cross(forward_, u.up));
    up_ = glm::cross(right_, forward_);
    // The vertical fov spans from the top edge of row 0 to the bottom edge of row H-1.
    scale_ = 0.5 * height / std::tan(glm::radians(u.fov) * 0.5);
    inv_scale_ = 1.0 / scale_;
}

}  // namespace sr
