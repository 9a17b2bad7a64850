// Everything that decides how a frame looks: size, modes, shading, edge and marker styles, camera, light, scene.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "mesh/mesh.h"
#include "mesh/transform.h"

namespace vkmorph {

// What is drawn. Any combination; hiddenLine draws the surface into the depth buffer only, so edges behind it are
// hidden and only the visible edges show.
struct RenderModes {
    bool surface = true;
    bool wire = false;
    bool points = false;
    bool hiddenLine = false;
};

// "surface", "wire", "points", "hidden-line" joined by '+', e.g. "surface+wire" or "wire+points".
// Throws a Usage Error naming the bad part.
RenderModes parseModes(const std::string& text);
std::string toString(const RenderModes& modes);

enum class Shading { Gouraud, Flat, Phong };
enum class EdgeStyle { Solid, Dotted };
enum class VertexShape { None, Circle, Square };
enum class Projection { Orthographic, Perspective };

struct ViewAngles {
    float yawDegrees = 30.0f;   // turn about the vertical (y) axis; 0 looks along -z
    float pitchDegrees = 20.0f; // look down from above
};

struct CameraSettings {
    Projection projection = Projection::Orthographic;
    std::optional<glm::vec3> eye; // world position looking at the centre of the bounds; default from `view`
    ViewAngles view;
    float fovDegrees = 40.0f;     // perspective: the field of view across the smaller side of the frame
    float orbitDegrees = 0.0f;    // a turntable: the camera turns this far about the vertical axis over the sequence
};

struct LightSettings {
    // Offset of the point light from the centre of the bounds, in units of the bounding-sphere radius, world axes.
    // Default: above, left of and in front of the camera (it follows the camera when it orbits).
    std::optional<glm::vec3> position;
    glm::vec3 color{1.0f};
    float intensity = 0.8f; // diffuse
    float ambient = 0.2f;
};

struct RenderSettings {
    std::uint32_t width = 512;
    std::uint32_t height = 512;
    std::uint32_t samples = 1; // MSAA samples per pixel, resolved before readback

    RenderModes modes;
    Shading shading = Shading::Gouraud;
    glm::vec3 baseColor{0.85f, 0.62f, 0.36f};
    bool vertexColors = true; // use the mesh's per-vertex colours when it has them

    float edgeWidth = 1.0f;   // pixels
    EdgeStyle edgeStyle = EdgeStyle::Solid;
    std::optional<glm::vec4> edgeColor; // default: dark over a surface, light over the background

    VertexShape vertexShape = VertexShape::Circle;
    float vertexSize = 5.0f;  // pixels across
    glm::vec4 vertexColor{0.95f, 0.35f, 0.2f, 1.0f};

    glm::vec4 background{0.12f, 0.13f, 0.16f, 1.0f}; // alpha 0 for a transparent background

    Transform scene;                    // applied to the whole morph, about the centre of its bounds
    std::vector<Transform> models;      // keyframe k's transform (k = 0 the start), each about its own centre
    CameraSettings camera;
    LightSettings light;
    // The bounds the camera is fitted to; default: those of every frame of the morph. Set it to frame different
    // morphs (or parts of one) identically.
    std::optional<Bounds> fitBounds;

    // The edge colour in effect.
    glm::vec4 effectiveEdgeColor() const;
};

} // namespace vkmorph
