// The camera and light of a frame, derived from the bounds of everything the morph will show.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "mesh/mesh.h"
#include "render/render_settings.h"

namespace vkmorph {

struct CameraSetup {
    glm::mat4 viewProjection{1.0f}; // world to Vulkan clip space (y down, depth 0..1)
    glm::vec3 eye{0.0f};
    glm::vec3 lightPosition{0.0f};
};

// A camera fitted to the sphere around `bounds`, so the model never leaves the frame whatever it does inside them:
// orthographic (the frame just holds the sphere) or perspective (far enough that the sphere fills the field of
// view), looking at the centre from `camera.view` or from `camera.eye`, turned `camera.orbitDegrees *
// sequenceFraction` about the vertical axis through the centre. `aspect` is width / height.
CameraSetup setupCamera(const Bounds& bounds, float aspect, const CameraSettings& camera, const LightSettings& light,
                        float sequenceFraction = 0.0f);

} // namespace vkmorph
