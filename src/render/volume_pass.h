// The volumetric morph on the device: per frame, the two signed distance fields blended at t and polygonised by
// surface nets (shaders/volume.comp) into a vertex buffer laid out as the morph pass's output, a triangle list, an
// edge list and the indirect draws of them, which the surface and overlay passes draw.
#pragma once

#include <cstdint>

#include <glm/mat4x4.hpp>
#include <vulkan/vulkan.h>

#include "gpu/buffer.h"
#include "gpu/pipeline.h"
#include "morph/morph_segment.h"

namespace vkmorph {

namespace gpu { class Context; }

class VolumePass {
public:
    // Uploads both fields once. `model` takes the grid's world positions (origin + cell * (i, j, k)) to where the
    // frame draws them (the scene transform).
    VolumePass(gpu::Context& context, const VolumeField& field, const glm::mat4& model);

    // Outside a rendering scope: the four dispatches (two more where the frame takes out specks, removeSpecks, and
    // six more where it takes out fragments, removeFragments) and their barriers, after waiting for earlier draws
    // that read the output buffers.
    void record(VkCommandBuffer cmd, float t) const;

    // MORPHED_VERTEX_FLOATS floats per vertex, the triangles (3 uint each), the edges (2 uint each), one index per
    // vertex (0, 1, 2, ... for markers), and the draw commands at the VOLUME_COMMAND_* offsets (in uints).
    const gpu::Buffer& vertices() const { return vertices_; }
    const gpu::Buffer& triangles() const { return triangles_; }
    const gpu::Buffer& edges() const { return edges_; }
    const gpu::Buffer& markers() const { return markers_; }
    const gpu::Buffer& commands() const { return commands_; }
    std::uint32_t vertexCapacity() const { return vertexCapacity_; }
    std::uint32_t quadCapacity() const { return quadCapacity_; }

    // The vertices and quads the last finished frame made (reads the commands back; for tests and the benchmark).
    struct Made {
        std::uint32_t vertices = 0, quads = 0;
    };
    Made made() const;

private:
    gpu::Context* context_ = nullptr;
    std::uint32_t nx_ = 0, ny_ = 0, nz_ = 0;
    std::uint32_t vertexCapacity_ = 0, quadCapacity_ = 0;
    float reach_ = 0.0f;
    std::uint32_t speckReach_ = 0;
    std::uint32_t parts_ = 0; // VolumeField::ownerCount; 0: fragments are kept
    float cell_ = 0.0f;
    glm::mat4 model_{1.0f};
    gpu::Buffer fields_, live_, keep_, candidates_, blended_, words_, vertices_, triangles_, edges_, markers_,
        commands_, table_, owner_, labels_, pieces_; // owner_, labels_, pieces_ only where parts_ > 0
    gpu::Pipeline blend_, classify_, scan_, emit_, specks_, flip_; // specks_, flip_ only where speckReach_ > 0
    gpu::Pipeline label_, unite_, depth_, deepest_, keepPieces_, cut_; // only where parts_ > 0
};

} // namespace vkmorph
