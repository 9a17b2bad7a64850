#include "render/cull_pass.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <vector>
#include <string>

#include "gpu/barriers.h"
#include "gpu/context.h"
#include "gpu/shaders.h"
#include "shared.h"

namespace vkmorph {
namespace {

// The table cull.glsl reads (its CullBuffers block).
struct CullBuffers {
    shader::address masks, wordStarts, compacted, commands, colors, smallMasks, smallStarts, smallList;
};
static_assert(sizeof(shader::CullParams) <= 128, "push constants: 128 bytes on every device");

// A triangle's three indices as one texel.
constexpr VkFormat kTriangleFormat = VK_FORMAT_R32G32B32_UINT;

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;

// The pass costs about 10 ns a triangle on lavapipe (2 cores) and saves more than that only where most triangles
// cover no pixel centre: measured break-even near 2 triangles a pixel (README: Performance).
constexpr double kTrianglesPerPixel = 2.0;

// How far the rasterizer may see a triangle outside the box of its float screen positions: snapping to sub-pixel
// positions (lavapipe: 1/256 pixel) and rounding, with room to spare. With several samples a pixel, its samples
// lie anywhere inside it.
float marginFor(VkSampleCountFlagBits samples) { return samples == VK_SAMPLE_COUNT_1_BIT ? 1.0f / 64.0f : 0.5f + 1.0f / 64.0f; }

gpu::Pipeline stagePipeline(gpu::Context& context, VkDescriptorSetLayout layout, std::uint32_t stage,
                            bool backFaces, const CullSplit* split) {
    std::vector<gpu::SpecializationConstant> constants = {{SPEC_CULL_STAGE, stage},
                                                          {SPEC_CULL_BACK_FACES, backFaces ? 1u : 0u}};
    bool splitting = split != nullptr;
    if (splitting) {
        constants.push_back({SPEC_CULL_COLOR, split->shade ? 1u : 0u});
        constants.push_back({SPEC_CULL_VERTEX_COLORS, split->perVertexColors ? 1u : 0u});
        constants.push_back({SPEC_CULL_TWO_SIDED, split->twoSided});
    }
    return gpu::createComputePipeline(context, splitting ? gpu::shaders::cullSplitCompute() : gpu::shaders::cullCompute(),
                                      layout, sizeof(shader::CullParams), constants);
}

void computeBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkPipelineStageFlags2 dstStage,
                    VkAccessFlags2 dstAccess) {
    gpu::memoryBarrier(cmd, srcStage, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, dstStage, dstAccess);
}

} // namespace

bool CullPass::wanted(const gpu::Context& context, Switch choice, std::uint64_t vertexCount,
                      std::uint64_t triangleCount, std::uint32_t width, std::uint32_t height) {
    if (choice == Switch::Off) return false;
    std::uint64_t texels = context.limits().maxTexelBufferElements;
    VkFormatProperties triangleTexels{};
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), kTriangleFormat, &triangleTexels);
    bool possible = triangleCount > 0 && triangleCount <= texels && 2 * vertexCount <= texels &&
                    2 * vertexCount <= 0x7fffffffu &&
                    (triangleTexels.bufferFeatures & VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT) != 0;
    if (!possible) return false;
    if (choice == Switch::On) return true;
    return double(triangleCount) > kTrianglesPerPixel * double(width) * double(height);
}

CullPass::CullPass(gpu::Context& context, const gpu::Buffer& indices, std::uint32_t triangleCount,
                   const gpu::Buffer& morphed, bool backFaces, VkSampleCountFlagBits samples,
                   std::uint32_t capacity, const CullSplit* split)
    : context_(&context), indices_(indices.handle()), triangleCount_(triangleCount),
      margin_(marginFor(samples)), smallBox_(split ? split->smallBox : 0.0f) {
    // Room for every triangle up to a million; past that an eighth of them (at 512 x 512 a dense mesh keeps a few
    // percent), so that the copy does not add the whole index buffer again to the memory peak. More than that
    // kept in a frame, and the frame draws the full index buffer instead.
    capacity_ = std::min<std::uint32_t>(triangleCount, std::max<std::uint32_t>(1u << 20, triangleCount / 8));
    // A smaller one where asked (tests of that fallback).
    if (capacity > 0) capacity_ = std::min(capacity_, capacity);
    VkDeviceSize words = (VkDeviceSize(triangleCount) + 31) / 32;
    masks_ = gpu::Buffer(context, words * 4, kStorage, gpu::MemoryUse::DeviceLocal);
    wordStarts_ = gpu::Buffer(context, words * 4, kStorage, gpu::MemoryUse::DeviceLocal);
    compacted_ = gpu::Buffer(context, VkDeviceSize(capacity_) * 12, kStorage | VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                             gpu::MemoryUse::DeviceLocal);
    // The split variant adds the raster stage's dispatch and the small triangles' count (CULL_COMMAND_RASTER).
    commands_ = gpu::Buffer(context, 2 * sizeof(VkDrawIndexedIndirectCommand) + (split ? 16 : 0),
                            kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                            gpu::MemoryUse::DeviceLocal);
    if (split) {
        // Every triangle may be small: the list has room for all (4 bytes each, a third of the index buffer).
        smallMasks_ = gpu::Buffer(context, words * 4, kStorage, gpu::MemoryUse::DeviceLocal);
        smallStarts_ = gpu::Buffer(context, words * 4, kStorage, gpu::MemoryUse::DeviceLocal);
        smallList_ = gpu::Buffer(context, VkDeviceSize(triangleCount) * 4, kStorage, gpu::MemoryUse::DeviceLocal);
    }
    CullBuffers table{masks_.address(),
                      wordStarts_.address(),
                      compacted_.address(),
                      commands_.address(),
                      split && split->colors ? split->colors->address() : 0,
                      split ? smallMasks_.address() : 0,
                      split ? smallStarts_.address() : 0,
                      split ? smallList_.address() : 0};
    table_ = gpu::uploadBuffer(context, &table, sizeof table, kStorage);
    // The split variant's visibility buffer is binding 2, a storage buffer.
    std::vector<const gpu::Buffer*> storage;
    if (split) storage.push_back(split->visibility);
    texels_ = gpu::TexelBufferSet(context,
                                  {{&morphed, VK_FORMAT_R32G32B32A32_SFLOAT}, {&indices, kTriangleFormat}},
                                  VK_SHADER_STAGE_COMPUTE_BIT, nullptr, storage);
    classify_ = stagePipeline(context, texels_.layout(), CULL_STAGE_CLASSIFY, backFaces, split);
    scan_ = stagePipeline(context, texels_.layout(), CULL_STAGE_SCAN, backFaces, split);
    compact_ = stagePipeline(context, texels_.layout(), CULL_STAGE_COMPACT, backFaces, split);
    if (split) raster_ = stagePipeline(context, texels_.layout(), CULL_STAGE_RASTER, backFaces, split);
}

void CullPass::record(VkCommandBuffer cmd, const glm::mat4& viewProjection, std::uint32_t width,
                      std::uint32_t height, const CullLighting& lighting) const {
    // The morphed vertices (written by the morph pass) are read here; this frame's writes must also wait for the
    // previous frame's draw to have read the compacted indices and the commands, and its passes to be done.
    computeBarrier(cmd,
                   VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT |
                       VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                   VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                   VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    shader::CullParams params{
        .viewProjection = viewProjection,
        .viewport = glm::vec4(float(width), float(height), margin_, smallBox_),
        .buffers = table_.address(),
        .triangleCount = triangleCount_,
        .capacity = capacity_,
        .lightPosition = lighting.position,
        .lightColor = lighting.color,
    };
    VkDescriptorSet set = texels_.set();
    const VkPhysicalDeviceLimits& limits = context_->limits();
    auto stage = [&](const gpu::Pipeline& pipeline, std::uint64_t invocations) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 1, &set, 0, nullptr);
        vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof params, &params);
        gpu::dispatchLinear(cmd, limits, invocations, CULL_WORKGROUP_SIZE);
    };
    constexpr VkPipelineStageFlags2 kCompute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    constexpr VkAccessFlags2 kReadWrite = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
    stage(classify_, (std::uint64_t(triangleCount_) + 31) / 32);
    computeBarrier(cmd, kCompute, kCompute, kReadWrite);
    stage(scan_, CULL_WORKGROUP_SIZE);
    computeBarrier(cmd, kCompute, kCompute, kReadWrite);
    stage(compact_, (std::uint64_t(triangleCount_) + 31) / 32);
    if (raster_.handle() != VK_NULL_HANDLE) {
        // The small triangles listed, one invocation each, as many as the scan stage wrote into the dispatch.
        computeBarrier(cmd, kCompute, kCompute | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                       kReadWrite | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, raster_.handle());
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, raster_.layout(), 0, 1, &set, 0, nullptr);
        vkCmdPushConstants(cmd, raster_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof params, &params);
        vkCmdDispatchIndirect(cmd, commands_.handle(), CULL_COMMAND_RASTER * sizeof(std::uint32_t));
    }
    computeBarrier(cmd, kCompute, VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                   VK_ACCESS_2_INDEX_READ_BIT | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
}

std::uint32_t CullPass::keptTriangles() const {
    std::vector<std::byte> bytes = gpu::downloadBuffer(*context_, commands_);
    VkDrawIndexedIndirectCommand draws[2];
    std::memcpy(draws, bytes.data(), sizeof draws);
    return draws[0].instanceCount ? draws[0].indexCount / 3 : draws[1].indexCount / 3;
}

void CullPass::draw(VkCommandBuffer cmd) const {
    // One of the two has an instance count of 0 (see the scan stage of cull.comp).
    constexpr std::uint32_t kStride = sizeof(VkDrawIndexedIndirectCommand);
    vkCmdBindIndexBuffer(cmd, compacted_.handle(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexedIndirect(cmd, commands_.handle(), 0, 1, kStride);
    vkCmdBindIndexBuffer(cmd, indices_, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexedIndirect(cmd, commands_.handle(), kStride, 1, kStride);
}

} // namespace vkmorph
