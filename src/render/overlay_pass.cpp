#include "render/overlay_pass.h"

#include "gpu/context.h"
#include "gpu/shaders.h"

namespace vkmorph {

OverlayPass::OverlayPass(gpu::Context& context, OverlayKind kind, const std::vector<std::uint32_t>& elements,
                         const gpu::Buffer& morphed, VkFormat colorFormat, VkFormat depthFormat,
                         VkSampleCountFlagBits samples) {
    std::uint32_t perElement = kind == OverlayKind::Edges ? 2 : 1;
    count_ = std::uint32_t(elements.size() / perElement);
    // An empty storage buffer is not allowed; a single unused index stands in.
    std::vector<std::uint32_t> data = elements.empty() ? std::vector<std::uint32_t>{0, 0} : elements;
    elements_ = gpu::uploadBuffer(context, data.data(), data.size() * sizeof(std::uint32_t),
                                  VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT);
    morphed_ = morphed.address();
    pipeline_ = gpu::createGraphicsPipeline(
        context, {
                     .vertexShader = gpu::shaders::overlayVertex(),
                     .fragmentShader = gpu::shaders::overlayFragment(),
                     .constants = {{SPEC_OVERLAY_KIND, std::uint32_t(kind == OverlayKind::Edges ? OVERLAY_EDGES : OVERLAY_POINTS)}},
                     .colorFormat = colorFormat,
                     .depthFormat = depthFormat,
                     // Tested against the surface, but not written: edges and markers never hide each other.
                     .depthWrite = false,
                     .depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL,
                     .samples = samples,
                     .pushConstantSize = sizeof(shader::OverlayParams),
                 });
}

void OverlayPass::record(VkCommandBuffer cmd, shader::OverlayParams params, std::uint32_t width,
                         std::uint32_t height) const {
    if (count_ == 0) return;
    VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, {width, height}};
    params.morphed = morphed_;
    params.elements = elements_.address();
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(params), &params);
    vkCmdDraw(cmd, 6 * count_, 1, 0, 0);
}

} // namespace vkmorph
