// The camera and light of a frame, derived from the bounds of everything the morph will show.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "mesh/mesh.h"
#include "render/render_settings.h"

namespace vkmorph {

struct CameraSetup {
    glm::mat4 viewProjection{1.0f}; // world to Vulkan clip space (y down, depth 0..1)
    glm::vec3 eye{0.0f};
    glm::vec3 lightPosition{0.0f};
    // The depth-buffer span of one pixel's width in the world at the centre of the bounds: what a depth bias of
    // "a pixel toward the camera" is, whatever the projection and the shape of the model.
    float depthPerPixel = 0.0f;
};

// A camera fitted to the projection of the box `bounds`, turned by `turn` about its centre (the scene's rotation),
// so the model never leaves the frame whatever it does inside the box, and fills it up to a small margin:
// orthographic (the frame holds the projected corners, centred on them) or perspective (looking at the centre, just
// far enough that every corner is inside the field of view). The camera looks at the centre from `camera.view` or
// from `camera.eye`, turned `camera.orbitDegrees * sequenceFraction` about the vertical axis through the centre; when
// it orbits, the fit holds the upright cylinder around the box instead, so one fit serves every frame of the turn.
// `aspect` is width / height, `heightPixels` the frame's height.
CameraSetup setupCamera(const Bounds& bounds, const glm::mat3& turn, float aspect, int heightPixels,
                        const CameraSettings& camera, const LightSettings& light, float sequenceFraction = 0.0f);

} // namespace vkmorph
