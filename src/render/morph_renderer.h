// Renders frames of a morph between two meshes: per frame, the morph pass, the surface and overlay passes the
// modes ask for, and a readback. Everything a frame needs is created once in the constructor; renderFrame
// allocates nothing on the GPU.
#pragma once

#include <memory>

#include "core/image.h"
#include "mesh/mesh.h"
#include "render/camera.h"
#include "render/render_settings.h"
#include "render/render_settings.h"

namespace vkmorph {

namespace gpu { class Context; }

class MorphRenderer {
public:
    // The start and end meshes must have the same vertex count; the start mesh's triangles, edges and points are
    // drawn throughout, which is right for same-topology meshes. Throws a Usage or Input Error for settings the
    // meshes or the device cannot honour (no faces in surface mode, an MSAA count the device lacks, …).
    MorphRenderer(gpu::Context& context, const Mesh& start, const Mesh& end, const RenderSettings& settings);
    ~MorphRenderer();

    // The frame at morph parameter `t` (0 = start, 1 = end), written into `into` (reused between frames).
    // `sequenceFraction` (0 at the first frame of the sequence, 1 at the last) turns the camera's orbit.
    void renderFrame(float t, RgbaImage& into, float sequenceFraction = 0.0f);
    RgbaImage renderFrame(float t, float sequenceFraction = 0.0f);

    // The bounds the camera is fitted to: both meshes after their own transforms, before the scene transform.
    const Bounds& bounds() const { return bounds_; }

private:
    struct Passes;
    RenderSettings settings_;
    Bounds bounds_;
    std::unique_ptr<Passes> passes_;
};

} // namespace vkmorph
