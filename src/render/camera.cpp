#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

namespace vkmorph {
namespace {

constexpr float kMargin = 1.05f; // a little room around the bounding sphere

glm::vec3 directionFromAngles(const ViewAngles& angles) {
    float yaw = glm::radians(angles.yawDegrees);
    float pitch = glm::radians(angles.pitchDegrees);
    return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
}

glm::vec3 turnAboutY(const glm::vec3& v, float degrees) {
    float a = glm::radians(degrees), c = std::cos(a), s = std::sin(a);
    return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}

} // namespace

CameraSetup setupCamera(const Bounds& bounds, float aspect, const CameraSettings& camera, const LightSettings& light,
                        float sequenceFraction) {
    glm::vec3 center = bounds.center();
    // A flat or single-point mesh still gets a usable, non-degenerate frustum: at least what a float resolves at
    // the centre's distance from the origin (a fixed floor would make a mesh a millionth across a dot).
    float radius = std::max(0.5f * bounds.diagonal(), std::max(1e-5f * glm::length(center), 1e-20f));
    bool perspective = camera.projection == Projection::Perspective;

    // The field of view across the smaller side of the frame.
    float halfFov = glm::radians(std::clamp(camera.fovDegrees, 1.0f, 179.0f)) * 0.5f;
    float fitDistance = perspective ? kMargin * radius / std::sin(halfFov) : 3.0f * radius;

    glm::vec3 offset = camera.eye ? toGlm(*camera.eye) - center : directionFromAngles(camera.view) * fitDistance;
    if (glm::length(offset) < 1e-6f * radius) offset = glm::vec3(0, 0, fitDistance);
    offset = turnAboutY(offset, camera.orbitDegrees * sequenceFraction);
    glm::vec3 eye = center + offset;
    float distance = glm::length(offset);
    glm::vec3 toEye = offset / distance;

    // Looking straight down or up, the usual up vector is parallel to the view direction.
    glm::vec3 up = std::abs(toEye.y) > 0.999f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    glm::mat4 view = glm::lookAtRH(eye, center, up);

    glm::mat4 projection;
    if (perspective) {
        float fovY = aspect >= 1.0f ? 2.0f * halfFov : 2.0f * std::atan(std::tan(halfFov) / aspect);
        float nearPlane = std::max(distance - 1.5f * radius, 1e-3f * radius);
        projection = glm::perspectiveRH_ZO(fovY, aspect, nearPlane, distance + 1.5f * radius);
    } else {
        float halfWidth = radius * kMargin, halfHeight = radius * kMargin;
        if (aspect >= 1.0f)
            halfWidth *= aspect;
        else
            halfHeight /= aspect;
        projection = glm::orthoRH_ZO(-halfWidth, halfWidth, -halfHeight, halfHeight, distance - 1.5f * radius,
                                     distance + 1.5f * radius);
    }
    projection[1][1] *= -1.0f; // Vulkan's framebuffer y points down

    glm::vec3 lightPosition;
    if (light.position) {
        lightPosition = center + toGlm(*light.position) * radius;
    } else {
        glm::vec3 right = glm::normalize(glm::cross(-toEye, up));
        glm::vec3 cameraUp = glm::cross(right, -toEye);
        lightPosition = center + glm::normalize(-0.4f * right + 0.6f * cameraUp + toEye) * (4.0f * radius);
    }
    return CameraSetup{.viewProjection = projection * view, .eye = eye, .lightPosition = lightPosition};
}

} // namespace vkmorph
