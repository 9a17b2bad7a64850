#include "morph/morph_pass.h"

#include <string>

#include "core/error.h"
#include "gpu/barriers.h"
#include "gpu/context.h"
#include "gpu/shaders.h"
#include "shared.h"

namespace vkmorph {
namespace {

constexpr VkBufferUsageFlags kInputUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
// The surface pass fetches the morphed vertices as vertex attributes, the overlay passes read them in the vertex
// shader as a storage buffer.
constexpr VkPipelineStageFlags2 kReaders =
    VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT;

gpu::Buffer uploadVec3(gpu::Context& context, const std::vector<glm::vec3>& values) {
    return gpu::uploadBuffer(context, values.data(), values.size() * sizeof(glm::vec3), kInputUsage);
}

void checkStorageLimit(const gpu::Context& context, VkDeviceSize bytes, std::size_t vertices) {
    VkDeviceSize limit = context.limits().maxStorageBufferRange;
    if (bytes > limit)
        throw Error(ErrorKind::Input,
                    "the mesh has " + std::to_string(vertices) + " vertices: its morphed vertex buffer (" +
                        std::to_string(bytes >> 20) + " MiB) exceeds maxStorageBufferRange (" +
                        std::to_string(limit >> 20) + " MiB) of " + context.info().name);
}

} // namespace

MorphPass::MorphPass(gpu::Context& context, const Mesh& start, const Mesh& end) {
    if (start.vertexCount() != end.vertexCount())
        throw Error(ErrorKind::Input, start.source + " has " + std::to_string(start.vertexCount()) +
                                          " vertices and " + end.source + " has " +
                                          std::to_string(end.vertexCount()) +
                                          ": morphing meshes of different vertex counts is not supported yet");
    if (start.vertexCount() == 0) throw Error(ErrorKind::Input, start.source + ": the mesh has no vertices");

    vertexCount_ = std::uint32_t(start.vertexCount());
    VkDeviceSize outputBytes = VkDeviceSize(vertexCount_) * MORPHED_VERTEX_FLOATS * sizeof(float);
    checkStorageLimit(context, outputBytes, vertexCount_);

    startPositions_ = uploadVec3(context, start.positions);
    startNormals_ = uploadVec3(context, start.normals);
    endPositions_ = uploadVec3(context, end.positions);
    endNormals_ = uploadVec3(context, end.normals);
    morphed_ = gpu::Buffer(context, outputBytes,
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
                               VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                           gpu::MemoryUse::DeviceLocal);
    descriptors_ = gpu::StorageBufferSet(
        context, {&startPositions_, &startNormals_, &endPositions_, &endNormals_, &morphed_},
        VK_SHADER_STAGE_COMPUTE_BIT);
    pipeline_ = gpu::createComputePipeline(context, gpu::shaders::morphCompute(), descriptors_.layout(),
                                           sizeof(shader::MorphParams));
}

void MorphPass::record(VkCommandBuffer cmd, float t) const {
    // Write-after-read: the previous frame's vertex fetch must be done before this frame overwrites the buffer.
    gpu::bufferBarrier(cmd, morphed_.handle(), kReaders, 0, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);

    shader::MorphParams params{.t = t, .vertexCount = vertexCount_};
    VkDescriptorSet set = descriptors_.set();
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout(), 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
    vkCmdDispatch(cmd, (vertexCount_ + MORPH_WORKGROUP_SIZE - 1) / MORPH_WORKGROUP_SIZE, 1, 1);

    gpu::bufferBarrier(cmd, morphed_.handle(), VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kReaders,
                       VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

} // namespace vkmorph
