#include "render/surface_pass.h"

#include <vector>

#include "core/error.h"
#include "gpu/context.h"
#include "gpu/shaders.h"
#include "render/cull_pass.h"

namespace vkmorph {
namespace {

// The visibility pass's resolve reads the triangles and colours by address (visibility_pass.h).
constexpr VkBufferUsageFlags kReadByAddress =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;

std::uint32_t shadingConstant(Shading shading) {
    switch (shading) {
    case Shading::Flat: return SHADING_FLAT;
    case Shading::Phong: return SHADING_PHONG;
    case Shading::Gouraud: break;
    }
    return SHADING_GOURAUD;
}

} // namespace

SurfacePass::SurfacePass(gpu::Context& context, const MeshData& topology, const SurfacePassConfig& config) {
    if (topology.triangles.empty())
        throw Error(ErrorKind::Input, topology.source +
                                          ": the mesh has no faces, so there is no surface to render; draw its "
                                          "points or its wire");
    indexCount_ = std::uint32_t(topology.triangles.size());
    indices_ = gpu::uploadBuffer(context, topology.triangles.data(), topology.triangles.size() * sizeof(std::uint32_t),
                                 VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT |
                                     kReadByAddress);

    // One colour per vertex, or a single colour that every vertex reads (binding stride 0).
    bool perVertex = config.vertexColors && !topology.colors.empty();
    perVertexColors_ = perVertex;
    std::vector<glm::vec3> colors = perVertex ? topology.colors : std::vector<glm::vec3>{config.baseColor};
    colors_ = gpu::uploadBuffer(context, colors.data(), colors.size() * sizeof(glm::vec3),
                                VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | kReadByAddress);

    twoSided_ = config.cullBackFaces           ? TWO_SIDED_NONE
                : config.normalsAgainstWinding ? TWO_SIDED_AGAINST
                                               : TWO_SIDED_FOLLOW;
    // Gouraud (the default) has shaders of its own with a single varying: cheaper per triangle on lavapipe.
    bool gouraud = config.shading == Shading::Gouraud;
    pipeline_ = gpu::createGraphicsPipeline(
        context, {
                     .vertexShader = gouraud ? gpu::shaders::gouraudVertex() : gpu::shaders::surfaceVertex(),
                     .fragmentShader = gouraud ? gpu::shaders::gouraudFragment() : gpu::shaders::surfaceFragment(),
                     .vertexStrides = {MORPHED_VERTEX_FLOATS * sizeof(float),
                                       perVertex ? std::uint32_t(sizeof(glm::vec3)) : 0u},
                     .attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                    {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 3 * sizeof(float)},
                                    {2, 1, VK_FORMAT_R32G32B32_SFLOAT, 0}},
                     .constants = {{SPEC_SHADING, shadingConstant(config.shading)}, {SPEC_TWO_SIDED, twoSided_}},
                     .cullMode = VkCullModeFlags(config.cullBackFaces ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE),
                     .colorFormat = config.colorFormat,
                     .depthFormat = config.depthFormat,
                     .colorWrite = !config.depthOnly,
                     .samples = config.samples,
                     .pushConstantSize = sizeof(shader::RasterParams),
                 });
}

void SurfacePass::bind(VkCommandBuffer cmd, const gpu::Buffer& vertices, const gpu::Buffer* morphedColors,
                       const shader::RasterParams& params, std::uint32_t width, std::uint32_t height) const {
    VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, {width, height}};
    bool morphed = morphedColors && perVertexColors_;
    VkBuffer buffers[] = {vertices.handle(), morphed ? morphedColors->handle() : colors_.handle()};
    VkDeviceSize offsets[] = {0, 0};
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(params), &params);
    vkCmdBindVertexBuffers(cmd, 0, 2, buffers, offsets);
}

void SurfacePass::recordIndirect(VkCommandBuffer cmd, const gpu::Buffer& vertices, const shader::RasterParams& params,
                                 std::uint32_t width, std::uint32_t height, const gpu::Buffer& indices,
                                 const gpu::Buffer& commands, VkDeviceSize offset) const {
    bind(cmd, vertices, nullptr, params, width, height);
    vkCmdBindIndexBuffer(cmd, indices.handle(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexedIndirect(cmd, commands.handle(), offset, 1, 0);
}

void SurfacePass::record(VkCommandBuffer cmd, const gpu::Buffer& vertices, const gpu::Buffer* morphedColors,
                         const shader::RasterParams& params, std::uint32_t width, std::uint32_t height,
                         const CullPass* cull) const {
    bind(cmd, vertices, morphedColors, params, width, height);
    if (cull) {
        cull->draw(cmd);
        return;
    }
    vkCmdBindIndexBuffer(cmd, indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, indexCount_, 1, 0, 0, 0);
}

} // namespace vkmorph
