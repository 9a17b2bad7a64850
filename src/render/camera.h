// The camera and light of a frame, derived from the bounds of everything the morph will show.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "mesh/mesh.h"

namespace vkmorph {

struct ViewAngles {
    float yawDegrees = 30.0f;   // turn about the vertical (y) axis; 0 looks along -z
    float pitchDegrees = 20.0f; // look down from above
};

struct CameraSetup {
    glm::mat4 viewProjection{1.0f}; // world to Vulkan clip space (y down, depth 0..1)
    glm::vec3 eye{0.0f};
    glm::vec3 lightPosition{0.0f};
};

// An orthographic camera fitted to the sphere around `bounds` (so the model never leaves the frame whatever it
// does inside them), looking at its centre from `angles`, with a point light above, left of and in front of the
// camera. `aspect` is width / height.
CameraSetup fitOrthographic(const Bounds& bounds, float aspect, const ViewAngles& angles);

} // namespace vkmorph
