// Renders frames of a morph between two meshes: per frame, the morph pass, the surface pass and a readback.
// Everything a frame needs is created once in the constructor; renderFrame allocates nothing on the GPU.
#pragma once

#include <cstdint>
#include <memory>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/image.h"
#include "mesh/mesh.h"
#include "render/camera.h"

namespace vkmorph {

namespace gpu { class Context; }

struct RenderSettings {
    std::uint32_t width = 512;
    std::uint32_t height = 512;
    glm::vec3 baseColor{0.85f, 0.62f, 0.36f};
    glm::vec4 background{0.12f, 0.13f, 0.16f, 1.0f};
    float ambient = 0.2f;
    float diffuse = 0.8f;
    ViewAngles view;
};

class MorphRenderer {
public:
    // The start and end meshes must have the same vertex count; the end mesh's triangles are not used (the start
    // mesh's are drawn throughout), which is right for same-topology meshes.
    MorphRenderer(gpu::Context& context, const Mesh& start, const Mesh& end, const RenderSettings& settings);
    ~MorphRenderer();

    // The frame at `t` (0 = start, 1 = end), written into `into` (reused between frames).
    void renderFrame(float t, RgbaImage& into);
    RgbaImage renderFrame(float t);

    const CameraSetup& camera() const { return camera_; }

private:
    struct Passes;
    gpu::Context& context_;
    RenderSettings settings_;
    CameraSetup camera_;
    std::unique_ptr<Passes> passes_;
};

} // namespace vkmorph
