#include "render/camera.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec2.hpp>

#include "mesh/transform.h"

namespace vkmorph {
namespace {

constexpr float kMargin = 1.05f;   // a little room around the projected box
constexpr int kCylinderSides = 32; // the prism that stands for the cylinder of a turntable

glm::vec3 directionFromAngles(const ViewAngles& angles) {
    float yaw = glm::radians(angles.yawDegrees);
    float pitch = glm::radians(angles.pitchDegrees);
    return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
}

glm::vec3 turnAboutY(const glm::vec3& v, float degrees) {
    float a = glm::radians(degrees), c = std::cos(a), s = std::sin(a);
    return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}

// The points whose hull the camera must hold, relative to the centre: the box's corners turned about its centre,
// or for a turntable a prism around the upright cylinder that holds them (the camera turns about the vertical
// axis, which leaves that cylinder where it is, so a fit that holds the prism holds every frame of the turn).
std::vector<glm::vec3> pointsToHold(const Bounds& bounds, const glm::mat3& turn, bool orbit) {
    glm::vec3 half = 0.5f * bounds.extent();
    std::vector<glm::vec3> corners;
    for (int i = 0; i < 8; ++i)
        corners.push_back(turn * glm::vec3(i & 1 ? half.x : -half.x, i & 2 ? half.y : -half.y,
                                           i & 4 ? half.z : -half.z));
    if (!orbit) return corners;

    float around = 0.0f, low = std::numeric_limits<float>::max(), high = -low;
    for (const glm::vec3& p : corners) {
        around = std::max(around, glm::length(glm::vec2(p.x, p.z)));
        low = std::min(low, p.y);
        high = std::max(high, p.y);
    }
    around /= std::cos(glm::pi<float>() / kCylinderSides); // the prism's faces touch the circle
    std::vector<glm::vec3> prism;
    for (int i = 0; i < kCylinderSides; ++i) {
        float a = 2.0f * glm::pi<float>() * float(i) / kCylinderSides;
        glm::vec2 rim = around * glm::vec2(std::cos(a), std::sin(a));
        prism.emplace_back(rim.x, low, rim.y);
        prism.emplace_back(rim.x, high, rim.y);
    }
    return prism;
}

// Vulkan's framebuffer y points down: flip the row that makes clip-space y (an off-centre window has a
// translation there too).
void flipY(glm::mat4& projection) {
    for (int column = 0; column < 4; ++column) projection[column][1] = -projection[column][1];
}

} // namespace

CameraSetup setupCamera(const Bounds& bounds, const glm::mat3& turn, float aspect, int heightPixels,
                        const CameraSettings& camera, const LightSettings& light, float sequenceFraction) {
    glm::vec3 center = bounds.center();
    // A flat or single-point mesh still gets a usable, non-degenerate frustum: at least what a float resolves at
    // the centre's distance from the origin (a fixed floor would make a mesh a millionth across a dot).
    float radius = std::max(0.5f * bounds.diagonal(), std::max(1e-5f * glm::length(center), 1e-20f));
    bool perspective = camera.projection == Projection::Perspective;

    // The view before the turntable turns it: where the eye is, and the camera's axes.
    glm::vec3 toEye = directionFromAngles(camera.view);
    float distance = 0.0f; // from the centre; 0 until fitted
    if (camera.eye && glm::length(toGlm(*camera.eye) - center) >= 1e-6f * radius) {
        distance = glm::length(toGlm(*camera.eye) - center);
        toEye = (toGlm(*camera.eye) - center) / distance;
    }
    // Looking straight down or up, the usual up vector is parallel to the view direction.
    glm::vec3 up = std::abs(toEye.y) > 0.999f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    glm::vec3 right = glm::normalize(glm::cross(-toEye, up));
    glm::vec3 cameraUp = glm::cross(right, -toEye);

    // The field of view across the smaller side of the frame, as tangents of its half angles.
    float halfFov = glm::radians(std::clamp(camera.fovDegrees, 1.0f, 179.0f)) * 0.5f;
    float tanY = aspect >= 1.0f ? std::tan(halfFov) : std::tan(halfFov) / aspect;
    float tanX = tanY * aspect;

    // The held points in the camera's axes: x right, y up, z toward the eye.
    std::vector<glm::vec3> held;
    glm::vec2 low(std::numeric_limits<float>::max()), high(-std::numeric_limits<float>::max());
    float fitDistance = 0.0f, nearest = -std::numeric_limits<float>::max();
    for (const glm::vec3& p : pointsToHold(bounds, turn, camera.orbitDegrees != 0.0f)) {
        glm::vec3 q{glm::dot(p, right), glm::dot(p, cameraUp), glm::dot(p, toEye)};
        held.push_back(q);
        low = glm::min(low, glm::vec2(q));
        high = glm::max(high, glm::vec2(q));
        nearest = std::max(nearest, q.z);
        // Far enough that the point is inside the field of view narrowed by the margin.
        fitDistance = std::max(fitDistance, q.z + kMargin * std::max(std::abs(q.x) / tanX, std::abs(q.y) / tanY));
    }
    // A point or a segment seen end-on still gets a frame a little larger than nothing.
    float floorHalf = 0.05f * radius;
    fitDistance = std::max(fitDistance, nearest + floorHalf / std::min(tanX, tanY));
    bool fitted = distance == 0.0f;
    if (fitted) distance = perspective ? fitDistance : 3.0f * radius;

    // Perspective: the window's centre in tangents of the view direction. A fitted camera then comes nearer
    // until the points, centred in the frame, fill it up to the margin (the field of view stays as asked).
    glm::vec2 shift(0.0f);
    if (perspective && fitted) {
        auto fill = [&](float d, glm::vec2& centre) { // the share of the frame the points span at distance d
            glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
            for (const glm::vec3& q : held) {
                glm::vec2 tangent = glm::vec2(q) / (d - q.z);
                lo = glm::min(lo, tangent);
                hi = glm::max(hi, tangent);
            }
            centre = 0.5f * (lo + hi);
            return std::max((hi.x - lo.x) / (2.0f * tanX), (hi.y - lo.y) / (2.0f * tanY));
        };
        float nearer = nearest + 1e-3f * radius, farther = fitDistance;
        for (int step = 0; step < 40; ++step) {
            float middle = 0.5f * (nearer + farther);
            glm::vec2 centre;
            float span = fill(middle, centre);
            // Still held with the margin once centred: every point inside the frame narrowed by the margin.
            if (kMargin * span <= 1.0f)
                farther = middle;
            else
                nearer = middle;
        }
        distance = farther;
        fill(distance, shift);
    }

    glm::vec3 offset = turnAboutY(toEye * distance, camera.orbitDegrees * sequenceFraction);
    glm::vec3 eye = center + offset;
    glm::vec3 turnedToEye = offset / distance;
    glm::mat4 view = glm::lookAtRH(eye, center, up);

    // The depth range leaves room for the scene transform to move the model within the view.
    float nearPlane = distance - 1.5f * radius, farPlane = distance + 1.5f * radius;
    glm::mat4 projection;
    float depthPerPixel = 0.0f;
    if (perspective) {
        nearPlane = std::max(nearPlane, 1e-3f * radius);
        glm::vec2 lowTangent = shift - glm::vec2(tanX, tanY), highTangent = shift + glm::vec2(tanX, tanY);
        projection = glm::frustumRH_ZO(lowTangent.x * nearPlane, highTangent.x * nearPlane, lowTangent.y * nearPlane,
                                       highTangent.y * nearPlane, nearPlane, farPlane);
        // Depth of a pixel's height at the centre: d(depth)/dz = far * near / ((far - near) z^2).
        float pixel = 2.0f * distance * tanY / float(heightPixels);
        depthPerPixel = pixel * farPlane * nearPlane / ((farPlane - nearPlane) * distance * distance);
    } else {
        // The window holds the projected points, centred on them, in the frame's aspect.
        glm::vec2 middle = 0.5f * (low + high);
        glm::vec2 half = glm::max(0.5f * kMargin * (high - low), glm::vec2(floorHalf));
        if (half.x < half.y * aspect)
            half.x = half.y * aspect;
        else
            half.y = half.x / aspect;
        projection = glm::orthoRH_ZO(middle.x - half.x, middle.x + half.x, middle.y - half.y, middle.y + half.y,
                                     nearPlane, farPlane);
        depthPerPixel = 2.0f * half.y / float(heightPixels) / (farPlane - nearPlane);
    }
    flipY(projection);

    glm::vec3 lightPosition;
    if (light.position) {
        lightPosition = center + toGlm(*light.position) * radius;
    } else {
        glm::vec3 lightRight = glm::normalize(glm::cross(-turnedToEye, up));
        glm::vec3 lightUp = glm::cross(lightRight, -turnedToEye);
        lightPosition = center + glm::normalize(-0.4f * lightRight + 0.6f * lightUp + turnedToEye) * (4.0f * radius);
    }
    return CameraSetup{.viewProjection = projection * view,
                       .eye = eye,
                       .lightPosition = lightPosition,
                       .depthPerPixel = depthPerPixel};
}

} // namespace vkmorph
