// The raster pass for shaded surfaces: indexed triangles from the morphed vertex buffer, depth-tested.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "gpu/buffer.h"
#include "gpu/pipeline.h"
#include "mesh/mesh.h"
#include "shared.h"

namespace vkmorph {

namespace gpu { class Context; }

class SurfacePass {
public:
    // Uploads the triangle indices once; `depthFormat` is the target's.
    SurfacePass(gpu::Context& context, const Mesh& topology, VkFormat colorFormat, VkFormat depthFormat);

    // Draws inside an active dynamic rendering scope of a width x height target.
    void record(VkCommandBuffer cmd, const gpu::Buffer& vertices, const shader::RasterParams& params,
                std::uint32_t width, std::uint32_t height) const;

private:
    gpu::Buffer indices_;
    std::uint32_t indexCount_ = 0;
    gpu::Pipeline pipeline_;
};

} // namespace vkmorph
