#pragma once
/// The one camera both renderers use (docs/user-file.md): rays through image-plane points for raca,
/// perspective projection of world points for softgra. Row 0 is the top of the image.
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "sr/file/user_file.h"

namespace sr {

struct Ray {
    glm::dvec3 origin;
    glm::dvec3 direction;  ///< not unit: dot(direction, forward) == 1
};

class Camera {
public:
    Camera(const UserSettings& u, int width, int height);

    /// The ray through image point (x, y): x in [0, width] from the left edge, y in
    /// [0, height] from the top edge; a pixel (i, j) spans [i, i+1] × [j, j+1].
    Ray ray(double x, double y) const {
        double cx = (x - 0.5 * width_) * inv_scale_, cy = (0.5 * height_ - y) * inv_scale_;
        return {eye_, forward_ + cx * right_ + cy * up_};
    }
    /// Camera space: (right, up, depth along the viewing direction).
    glm::dvec3 to_camera(const glm::dvec3& p) const {
        glm::dvec3 d = p - eye_;
        return {glm::dot(d, right_), glm::dot(d, up_), glm::dot(d, forward_)};
    }
    /// Image-plane position of a camera-space point with depth > 0.
    glm::dvec2 to_image(const glm::dvec3& c) const {
        double s = scale_ / c.z;
        return {0.5 * width_ + c.x * s, 0.5 * height_ - c.y * s};
    }

    const glm::dvec3& eye() const { return eye_; }
    const glm::dvec3& forward() const { return forward_; }
    const glm::dvec3& right() const { return right_; }
    const glm::dvec3& up() const { return up_; }
    int width() const { return width_; }
    int height() const { return height_; }
    /// Pixels per unit of image plane at depth 1: (height / 2) / tan(fov / 2).
    double scale() const { return scale_; }

private:
    glm::dvec3 eye_, forward_, right_, up_;
    int width_, height_;
    double scale_, inv_scale_;
};

}  // namespace sr
