#include "render/morph_reference.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "gpu/barriers.h"
#include "gpu/context.h"
#include "gpu/shaders.h"

namespace vkmorph {
namespace {

constexpr std::uint32_t kWorkgroupSize = 256; // as shaders/morph_reference.comp declares
constexpr VkDeviceSize kVertexBytes = 32;     // two vec4 a vertex, in each shape and in the output

struct ReferenceParams {
    float t;
    std::uint32_t vertexCount;
};

// Shape `which` (0 or 1): points on a sphere or on a box around it, their normals unit length.
gpu::Buffer referenceShape(gpu::Context& context, std::uint32_t vertices, int which) {
    return gpu::uploadBuffer(context, VkDeviceSize(vertices) * kVertexBytes,
                             VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, [&](void* destination) {
                                 auto* out = static_cast<float*>(destination);
                                 for (std::uint32_t v = 0; v < vertices; ++v, out += 8) {
                                     float a = 0.001f * float(v), z = std::cos(a), r = std::sin(a);
                                     float n[3] = {r * std::cos(7.0f * a), r * std::sin(7.0f * a), z};
                                     float scale = which == 0 ? 1.0f : 1.5f;
                                     float vertex[8] = {scale * n[0], scale * n[1], scale * n[2], 1.0f,
                                                        n[0],         n[1],         n[2],         0.0f};
                                     std::copy(vertex, vertex + 8, out);
                                 }
                             });
}

} // namespace

bool MorphReference::fits(const gpu::Context& context, std::uint64_t vertices) {
    const VkPhysicalDeviceLimits& limits = context.limits();
    return vertices > 0 && 2 * vertices <= limits.maxTexelBufferElements &&
           vertices * kVertexBytes <= limits.maxStorageBufferRange &&
           (vertices + kWorkgroupSize - 1) / kWorkgroupSize <= limits.maxComputeWorkGroupCount[0];
}

MorphReference::MorphReference(gpu::Context& context, std::uint32_t vertices)
    : context_(&context), vertices_(vertices), commands_(context), clock_(context, 1) {
    if (!fits(context, vertices))
        throw Error(ErrorKind::Usage, "the reference morph of " + std::to_string(vertices) +
                                          " vertices exceeds the texel or storage buffer range of " +
                                          context.info().name);
    start_ = referenceShape(context, vertices, 0);
    end_ = referenceShape(context, vertices, 1);
    morphed_ = gpu::Buffer(context, VkDeviceSize(vertices) * kVertexBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                           gpu::MemoryUse::DeviceLocal);
    set_ = gpu::TexelBufferSet(context,
                               {{&start_, VK_FORMAT_R32G32B32A32_SFLOAT}, {&end_, VK_FORMAT_R32G32B32A32_SFLOAT}},
                               VK_SHADER_STAGE_COMPUTE_BIT, nullptr, {&morphed_});
    pipeline_ = gpu::createComputePipeline(context, gpu::shaders::morphReferenceCompute(), set_.layout(),
                                           sizeof(ReferenceParams));
}

double MorphReference::measure(float t) {
    VkCommandBuffer cmd = commands_.begin();
    clock_.begin(cmd, 0);
    // As the morph pass begins: a barrier after the first timestamp (lavapipe writes a timestamp when it next
    // flushes, and a dispatch alone does not), which also orders this write after the last one.
    gpu::bufferBarrier(cmd, morphed_.handle(), VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    ReferenceParams params{t, vertices_};
    VkDescriptorSet set = set_.set();
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout(), 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof params, &params);
    vkCmdDispatch(cmd, (vertices_ + kWorkgroupSize - 1) / kWorkgroupSize, 1, 1);
    gpu::bufferBarrier(cmd, morphed_.handle(), VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    clock_.end(cmd, 0);
    commands_.submitAndWait();
    return clock_.milliseconds(0);
}

} // namespace vkmorph
