#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

namespace vkmorph {

CameraSetup fitOrthographic(const Bounds& bounds, float aspect, const ViewAngles& angles) {
    glm::vec3 center = bounds.center();
    // A flat or single-point mesh still gets a usable, non-degenerate frustum.
    float radius = std::max(0.5f * bounds.diagonal(), 1e-6f);

    float yaw = glm::radians(angles.yawDegrees);
    float pitch = glm::radians(angles.pitchDegrees);
    glm::vec3 toEye{std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
    glm::vec3 eye = center + toEye * (3.0f * radius);
    // Looking straight down or up, the usual up vector is parallel to the view direction.
    glm::vec3 up = std::abs(toEye.y) > 0.999f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    glm::mat4 view = glm::lookAtRH(eye, center, up);

    float margin = 1.05f;
    float halfWidth = radius * margin, halfHeight = radius * margin;
    if (aspect >= 1.0f)
        halfWidth *= aspect;
    else
        halfHeight /= aspect;
    // The bounding sphere lies between distances 2r and 4r from the eye.
    glm::mat4 projection = glm::orthoRH_ZO(-halfWidth, halfWidth, -halfHeight, halfHeight, radius, 5.0f * radius);
    projection[1][1] *= -1.0f; // Vulkan's framebuffer y points down

    glm::vec3 right = glm::normalize(glm::cross(center - eye, up));
    glm::vec3 cameraUp = glm::cross(right, glm::normalize(center - eye));
    glm::vec3 lightDirection = glm::normalize(-0.4f * right + 0.6f * cameraUp + toEye);

    return CameraSetup{
        .viewProjection = projection * view,
        .eye = eye,
        .lightPosition = center + lightDirection * (4.0f * radius),
    };
}

} // namespace vkmorph
