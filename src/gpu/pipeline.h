// Compute and graphics pipelines built from embedded SPIR-V, with their layouts.
// Graphics pipelines use dynamic rendering (no render pass objects) and dynamic viewport and scissor.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/owned.h"

namespace vkmorph::gpu {

class Context;

class Pipeline {
public:
    Pipeline() = default;
    Pipeline(OwnedPipelineLayout layout, OwnedPipeline pipeline, VkPipelineBindPoint bindPoint);

    VkPipeline handle() const { return pipeline_; }
    VkPipelineLayout layout() const { return layout_; }
    VkPipelineBindPoint bindPoint() const { return bindPoint_; }

private:
    OwnedPipelineLayout layout_;
    OwnedPipeline pipeline_; // destroyed before its layout
    VkPipelineBindPoint bindPoint_ = VK_PIPELINE_BIND_POINT_GRAPHICS;
};

struct VertexAttribute {
    std::uint32_t location;
    std::uint32_t binding;
    VkFormat format;
    std::uint32_t offset;
};

// Specialization constant `id` = `value`, for both shader stages: variants of one shader instead of copies.
struct SpecializationConstant {
    std::uint32_t id;
    std::uint32_t value;
};

Pipeline createComputePipeline(Context& context, std::span<const std::uint32_t> spirv,
                               VkDescriptorSetLayout setLayout, std::uint32_t pushConstantSize,
                               const std::vector<SpecializationConstant>& constants = {});

struct GraphicsPipelineDesc {
    std::span<const std::uint32_t> vertexShader;
    std::span<const std::uint32_t> fragmentShader;
    std::vector<std::uint32_t> vertexStrides;      // one per vertex binding, binding i = vertexStrides[i]
    std::vector<VertexAttribute> attributes;
    std::vector<SpecializationConstant> constants;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE; // optional: storage buffers read by the shaders
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED; // UNDEFINED: no depth attachment
    bool depthTest = true;
    bool depthWrite = true;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
    bool colorWrite = true;                     // false: a depth-only pass
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    std::uint32_t pushConstantSize = 0;         // visible to the vertex and fragment stages
};

Pipeline createGraphicsPipeline(Context& context, const GraphicsPipelineDesc& desc);

// Dispatches `count` invocations of a compute shader with `workgroupSize` invocations per workgroup, as a 2D grid
// of workgroups when one dimension cannot hold them all; the shader finds its index with LINEAR_INVOCATION_INDEX
// (shaders/shared.h) and skips those past `count`. Throws a Device Error past what the device can dispatch.
void dispatchLinear(VkCommandBuffer cmd, const VkPhysicalDeviceLimits& limits, std::uint64_t count,
                    std::uint32_t workgroupSize);

// Inside a rendering scope of width x height: `pipeline` (whose vertex shader makes one triangle over the frame
// from gl_VertexIndex) with `pushSize` bytes of push constants for the vertex and fragment stages and, where given,
// descriptor set 0, drawn once.
void drawFullScreen(VkCommandBuffer cmd, const Pipeline& pipeline, std::uint32_t width, std::uint32_t height,
                    const void* push, std::uint32_t pushSize, VkDescriptorSet set = VK_NULL_HANDLE);

} // namespace vkmorph::gpu
