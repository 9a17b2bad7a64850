#include "gpu/pipeline.h"

#include <string>
#include <utility>

#include "core/error.h"
#include "gpu/check.h"
#include "gpu/context.h"

namespace vkmorph::gpu {
namespace {

// Shader modules are only needed while the pipeline is created.
OwnedShaderModule shaderModule(VkDevice device, std::span<const std::uint32_t> spirv) {
    VkShaderModuleCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
        .codeSize = spirv.size_bytes(),
        .pCode = spirv.data(),
    };
    OwnedShaderModule module;
    check(vkCreateShaderModule(device, &info, nullptr, module.replace(device)), "vkCreateShaderModule");
    return module;
}

OwnedPipelineLayout createLayout(VkDevice device, VkDescriptorSetLayout setLayout, std::uint32_t pushSize,
                              VkShaderStageFlags pushStages) {
    VkPushConstantRange range{.stageFlags = pushStages, .offset = 0, .size = pushSize};
    VkPipelineLayoutCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
        .setLayoutCount = setLayout ? 1u : 0u,
        .pSetLayouts = setLayout ? &setLayout : nullptr,
        .pushConstantRangeCount = pushSize ? 1u : 0u,
        .pPushConstantRanges = pushSize ? &range : nullptr,
    };
    OwnedPipelineLayout layout;
    check(vkCreatePipelineLayout(device, &info, nullptr, layout.replace(device)), "vkCreatePipelineLayout");
    return layout;
}

} // namespace

Pipeline::Pipeline(OwnedPipelineLayout layout, OwnedPipeline pipeline, VkPipelineBindPoint bindPoint)
    : layout_(std::move(layout)), pipeline_(std::move(pipeline)), bindPoint_(bindPoint) {}

namespace {

// The VkSpecializationInfo of a list of 32-bit constants (it points into this object).
struct Specialization {
    std::vector<VkSpecializationMapEntry> entries;
    std::vector<std::uint32_t> values;
    VkSpecializationInfo info{};

    explicit Specialization(const std::vector<SpecializationConstant>& constants) {
        for (const SpecializationConstant& c : constants) {
            entries.push_back({.constantID = c.id, .offset = std::uint32_t(values.size() * 4), .size = 4});
            values.push_back(c.value);
        }
        info = {.mapEntryCount = std::uint32_t(entries.size()),
                .pMapEntries = entries.data(),
                .dataSize = values.size() * 4,
                .pData = values.data()};
    }
    Specialization(const Specialization&) = delete;
};

} // namespace

Pipeline createComputePipeline(Context& context, std::span<const std::uint32_t> spirv,
                               VkDescriptorSetLayout setLayout, std::uint32_t pushConstantSize,
                               const std::vector<SpecializationConstant>& constants) {
    VkDevice device = context.device();
    OwnedShaderModule shader = shaderModule(device, spirv);
    OwnedPipelineLayout layout = createLayout(device, setLayout, pushConstantSize, VK_SHADER_STAGE_COMPUTE_BIT);
    Specialization specialization(constants);
    VkComputePipelineCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
        .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                  .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                  .module = shader,
                  .pName = "main",
                  .pSpecializationInfo = &specialization.info},
        .layout = layout,
    };
    OwnedPipeline pipeline;
    check(vkCreateComputePipelines(device, context.pipelineCache(), 1, &info, nullptr, pipeline.replace(device)),
          "vkCreateComputePipelines");
    return Pipeline(std::move(layout), std::move(pipeline), VK_PIPELINE_BIND_POINT_COMPUTE);
}

Pipeline createGraphicsPipeline(Context& context, const GraphicsPipelineDesc& desc) {
    VkDevice device = context.device();
    OwnedShaderModule vertex = shaderModule(device, desc.vertexShader);
    OwnedShaderModule fragment = shaderModule(device, desc.fragmentShader);
    OwnedPipelineLayout layout = createLayout(device, desc.setLayout, desc.pushConstantSize,
                                           VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT);

    Specialization constants(desc.constants);

    VkPipelineShaderStageCreateInfo stages[] = {
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
         .stage = VK_SHADER_STAGE_VERTEX_BIT,
         .module = vertex,
         .pName = "main",
         .pSpecializationInfo = &constants.info},
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
         .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
         .module = fragment,
         .pName = "main",
         .pSpecializationInfo = &constants.info},
    };
    std::vector<VkVertexInputBindingDescription> bindings;
    for (std::uint32_t i = 0; i < desc.vertexStrides.size(); ++i)
        bindings.push_back({.binding = i, .stride = desc.vertexStrides[i], .inputRate = VK_VERTEX_INPUT_RATE_VERTEX});
    std::vector<VkVertexInputAttributeDescription> attributes;
    for (const VertexAttribute& a : desc.attributes)
        attributes.push_back({.location = a.location, .binding = a.binding, .format = a.format, .offset = a.offset});
    VkPipelineVertexInputStateCreateInfo vertexInput{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO,
        .vertexBindingDescriptionCount = std::uint32_t(bindings.size()),
        .pVertexBindingDescriptions = bindings.data(),
        .vertexAttributeDescriptionCount = std::uint32_t(attributes.size()),
        .pVertexAttributeDescriptions = attributes.data(),
    };
    VkPipelineInputAssemblyStateCreateInfo inputAssembly{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
        .topology = desc.topology,
    };
    VkPipelineViewportStateCreateInfo viewport{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO,
        .viewportCount = 1,
        .scissorCount = 1,
    };
    VkPipelineRasterizationStateCreateInfo raster{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
        .polygonMode = VK_POLYGON_MODE_FILL,
        .cullMode = desc.cullMode,
        .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE,
        .lineWidth = 1.0f,
    };
    VkPipelineMultisampleStateCreateInfo multisample{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
        .rasterizationSamples = desc.samples,
    };
    VkPipelineDepthStencilStateCreateInfo depth{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
        .depthTestEnable = desc.depthTest,
        .depthWriteEnable = desc.depthWrite,
        .depthCompareOp = desc.depthCompare,
    };
    VkPipelineColorBlendAttachmentState blendAttachment{
        .blendEnable = VK_FALSE,
        .colorWriteMask = desc.colorWrite ? VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                                VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT
                                          : 0u,
    };
    VkPipelineColorBlendStateCreateInfo blend{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
        .attachmentCount = 1,
        .pAttachments = &blendAttachment,
    };
    VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
        .dynamicStateCount = 2,
        .pDynamicStates = dynamicStates,
    };
    VkPipelineRenderingCreateInfo rendering{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
        .colorAttachmentCount = 1,
        .pColorAttachmentFormats = &desc.colorFormat,
        .depthAttachmentFormat = desc.depthFormat,
    };
    VkGraphicsPipelineCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
        .pNext = &rendering,
        .stageCount = 2,
        .pStages = stages,
        .pVertexInputState = &vertexInput,
        .pInputAssemblyState = &inputAssembly,
        .pViewportState = &viewport,
        .pRasterizationState = &raster,
        .pMultisampleState = &multisample,
        .pDepthStencilState = desc.depthFormat != VK_FORMAT_UNDEFINED ? &depth : nullptr,
        .pColorBlendState = &blend,
        .pDynamicState = &dynamic,
        .layout = layout,
    };
    OwnedPipeline pipeline;
    check(vkCreateGraphicsPipelines(device, context.pipelineCache(), 1, &info, nullptr, pipeline.replace(device)),
          "vkCreateGraphicsPipelines");
    return Pipeline(std::move(layout), std::move(pipeline), VK_PIPELINE_BIND_POINT_GRAPHICS);
}

void dispatchLinear(VkCommandBuffer cmd, const VkPhysicalDeviceLimits& limits, std::uint64_t count,
                    std::uint32_t workgroupSize) {
    std::uint64_t groups = (count + workgroupSize - 1) / workgroupSize;
    std::uint64_t maxX = limits.maxComputeWorkGroupCount[0];
    std::uint64_t y = (groups + maxX - 1) / maxX;
    if (groups == 0) return;
    if (y > limits.maxComputeWorkGroupCount[1])
        throw Error(ErrorKind::Device, std::to_string(count) + " invocations exceed what the device can dispatch");
    // x * y may pass `groups` by less than one row; the shader skips those invocations.
    auto x = std::uint32_t((groups + y - 1) / y);
    vkCmdDispatch(cmd, x, std::uint32_t(y), 1);
}

void drawFullScreen(VkCommandBuffer cmd, const Pipeline& pipeline, std::uint32_t width, std::uint32_t height,
                    const void* push, std::uint32_t pushSize, VkDescriptorSet set) {
    VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, {width, height}};
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.handle());
    if (set != VK_NULL_HANDLE)
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.layout(), 0, 1, &set, 0, nullptr);
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, pushSize,
                       push);
    vkCmdDraw(cmd, 3, 1, 0, 0);
}

} // namespace vkmorph::gpu
