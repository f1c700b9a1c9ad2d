#pragma once
/// Room for one polygon's corners: on the stack for the usual few, else on the heap.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace sr {

class CornerBuffer {
public:
    /// Room for n corners (what an earlier call held is lost).
    glm::dvec3* reserve(std::uint32_t n) {
        if (n <= kInline) return inline_;
        heap_.resize(n);
        return heap_.data();
    }

private:
    static constexpr std::uint32_t kInline = 16;
    glm::dvec3 inline_[kInline];
    std::vector<glm::dvec3> heap_;
};

}  // namespace sr
