#include "render/surface_pass.h"

#include "core/error.h"
#include "gpu/context.h"
#include "gpu/shaders.h"

namespace vkmorph {

SurfacePass::SurfacePass(gpu::Context& context, const Mesh& topology, VkFormat colorFormat, VkFormat depthFormat) {
    if (topology.triangles.empty())
        throw Error(ErrorKind::Input, topology.source +
                                          ": the mesh has no faces (only points or lines), so there is no surface "
                                          "to render; point and wire modes are not available yet");
    indexCount_ = std::uint32_t(topology.triangles.size());
    indices_ = gpu::uploadBuffer(context, topology.triangles.data(), topology.triangles.size() * sizeof(std::uint32_t),
                                 VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    pipeline_ = gpu::createGraphicsPipeline(
        context, {
                     .vertexShader = gpu::shaders::surfaceVertex(),
                     .fragmentShader = gpu::shaders::surfaceFragment(),
                     .vertexStride = MORPHED_VERTEX_FLOATS * sizeof(float),
                     .attributes = {{0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                    {1, VK_FORMAT_R32G32B32_SFLOAT, 3 * sizeof(float)}},
                     .colorFormat = colorFormat,
                     .depthFormat = depthFormat,
                     .pushConstantSize = sizeof(shader::RasterParams),
                 });
}

void SurfacePass::record(VkCommandBuffer cmd, const gpu::Buffer& vertices, const shader::RasterParams& params,
                         std::uint32_t width, std::uint32_t height) const {
    VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, {width, height}};
    VkBuffer vertexBuffer = vertices.handle();
    VkDeviceSize offset = 0;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(params), &params);
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &offset);
    vkCmdBindIndexBuffer(cmd, indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, indexCount_, 1, 0, 0, 0);
}

} // namespace vkmorph
