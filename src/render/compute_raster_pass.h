// Edges and vertex markers rasterised by compute shaders instead of the graphics pipeline (RasterPath): lavapipe
// runs its graphics front end on one thread, its compute shaders on every core, and a marker or a 1-pixel edge is
// little work for a rasteriser but as much front-end work as a large triangle (docs/performance.md).
//
// A frame: the graphics pipeline draws the surface (and what this pass does not draw) into the colour and depth
// images; after that rendering scope, record() rasterises the edges, then the markers, each pixel tested against
// the depth image as the overlay pipelines test it, and writes their colours straight into the target's colour
// image. Into an application's image (ExternalColorTarget), which need not be a storage image, record() clears a
// coverage buffer of one uint per pixel and rasterises into it instead, and in a second rendering scope over that
// image recordResolve() writes the edge or marker colour where a pixel is covered. The pixels are those of the
// graphics pipeline's 1-pixel lines and marker quads (overlay_pass.h).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <vulkan/vulkan.h>

#include "core/settings.h"
#include "gpu/buffer.h"
#include "gpu/owned.h"
#include "gpu/pipeline.h"
#include "gpu/texel_buffers.h"

namespace vkmorph {

namespace gpu { class Context; }

// What a frame's edges and markers are drawn with: which of them the compute pass takes.
struct ComputeRasterChoice {
    bool edges = false;
    bool points = false;
    bool any() const { return edges || points; }
};

// Markers up to this size (pixels across) are rasterised in compute; larger ones are few pixels of work per
// primitive for the graphics pipeline and many for an invocation that loops over them.
constexpr float kComputeMarkerMaxSize = 16.0f;

// Where the pass writes a frame's edges and markers.
enum class ComputeRasterTarget : std::uint32_t {
    Image = 0,    // the target's colour image, after the surface's rendering scope
    Coverage = 1, // the coverage buffer, then recordResolve into an application's image
    Buffer = 2,   // a buffer of RGBA8 pixels row by row (the frame's readback), where nothing else draws
};

// Decides, for a morph of `vertices` vertices, `edges` edges and `markers` markers per segment (the largest
// segment's) in a frame of width x height on `context`'s device, which of the two overlays the compute pass draws
// (RasterSettings::path; Auto: by the density of what it could take, docs/performance.md). The graphics pipeline
// keeps what the compute pass cannot match: MSAA, edges wider than a pixel or dotted, quad edges, markers larger
// than kComputeMarkerMaxSize; and edges where the markers stay on it (markers are drawn over edges).
ComputeRasterChoice chooseComputeRaster(gpu::Context& context, const RenderSettings& settings, std::uint64_t edges,
                                        std::uint64_t markers);

// The per-frame values of the pass.
struct ComputeRasterFrame {
    glm::mat4 viewProjection{1.0f};
    float edgeBias = 0.0f;  // depth bias toward the camera, clip space times w (the overlay passes' bias)
    float pointBias = 0.0f;
    glm::vec4 edgeColor{0.0f};
    glm::vec4 pointColor{0.0f};
};

class ComputeRasterPass {
public:
    // `edges`: two vertex indices per edge (none: the graphics pipeline draws them); `points`: one per marker.
    // `morphed` is read as texels where it fits, else by address. `depthView`, `colorStorage`: the target's depth and
    // colour (OffscreenTarget::endRenderingForCompute, colorStorageView); `depthTested` false where nothing draws
    // depth (no surface); `markersOnEveryVertex`: `points` names every vertex (so both ends of every edge);
    // `usualTarget`: where most frames go (its pipelines are made here, the others' at their first use);
    // `frameBuffers`: the buffers of the Buffer target, one a frame slot (width * height uint, storage buffers).
    ComputeRasterPass(gpu::Context& context, const gpu::Buffer& morphed, const std::vector<std::uint32_t>* edges,
                      const std::vector<std::uint32_t>* points, const RenderSettings& settings, VkImageView depthView,
                      VkFormat depthFormat, bool depthTested, bool markersOnEveryVertex, VkImageView colorStorage,
                      VkFormat colorFormat, ComputeRasterTarget usualTarget,
                      const std::vector<const gpu::Buffer*>& frameBuffers = {});

    // Outside a rendering scope, with the depth readable and the colour image writable by compute shaders. Into
    // the coverage buffer for an external colour image, then recordResolve follows; into frame buffer `slot`
    // (cleared to the background and writable by compute shaders) for Buffer.
    void record(VkCommandBuffer cmd, const ComputeRasterFrame& frame, ComputeRasterTarget target,
                std::uint32_t slot = 0) const;
    // Inside the rendering scope that follows a record into the coverage buffer (colour only).
    void recordResolve(VkCommandBuffer cmd, const ComputeRasterFrame& frame) const;

private:
    struct Kind {
        std::uint32_t count = 0;
        gpu::Buffer elements;
        std::vector<gpu::SpecializationConstant> constants;
        // One a ComputeRasterTarget: the usual one made with the pass, the others at their first use.
        mutable std::optional<gpu::Pipeline> pipelines[3];
        // Vertices, elements, depth, the buffer stored into, colour: the coverage buffer's, then one a frame buffer.
        std::vector<gpu::TexelBufferSet> sets;
    };
    const gpu::Pipeline& pipeline(const Kind& kind, ComputeRasterTarget target) const;
    void recordKind(VkCommandBuffer cmd, const Kind& kind, const ComputeRasterFrame& frame, bool points,
                    ComputeRasterTarget target, std::uint32_t slot) const;

    gpu::Context* context_ = nullptr;
    std::uint32_t width_ = 0, height_ = 0;
    float markerSize_ = 0.0f;
    bool roundMarkers_ = true;
    float depthLevels_ = 0.0f; // 2^bits - 1 of a UNORM depth format, 0 for a float one
    VkDeviceAddress morphed_ = 0;
    gpu::Buffer coverage_;
    gpu::Buffer placeholder_;
    gpu::OwnedSampler sampler_;
    std::optional<Kind> edges_, points_;
    gpu::Pipeline resolve_;
};

} // namespace vkmorph
