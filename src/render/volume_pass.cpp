#include "render/volume_pass.h"

#include <cstring>
#include <numeric>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "gpu/barriers.h"
#include "gpu/context.h"
#include "gpu/shaders.h"
#include "shared.h"

namespace vkmorph {
namespace {

// The table of addresses volume.comp reads (its VolumeBuffers block: nineteen uvec2).
struct VolumeBuffers {
    shader::address fields, blended, cellMasks, quadCounts, cellStarts, quadStarts, vertices, triangles, edges,
        commands, liveWords, keep, speckMasks, candidates, owner, labels, partDepth, partSample, keptPieces;
};
static_assert(sizeof(shader::VolumeParams) <= 128, "push constants: 128 bytes on every device");
static_assert(kSpeckReach == SPECK_REACH_MOST, "the specks stage's window holds the most reach");
static_assert(kNoOwner == VOLUME_NO_OWNER);

constexpr VkBufferUsageFlags kVolumeStorage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;

void volumeBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    gpu::memoryBarrier(cmd, srcStage, srcAccess, dstStage, dstAccess);
}

// What the raster passes read of the outputs: vertex attributes and indices, vertices and markers by address in
// the overlay's vertex shader, and the draw commands.
constexpr VkPipelineStageFlags2 kDrawStages = VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT |
                                              VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT |
                                              VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                                              VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT;
constexpr VkAccessFlags2 kDrawReads = VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT |
                                      VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT;

} // namespace

VolumePass::VolumePass(gpu::Context& context, const VolumeField& field, const glm::mat4& model)
    : context_(&context), nx_(field.nx), ny_(field.ny), nz_(field.nz) {
    std::size_t samples = field.sampleCount();
    if (samples == 0 || field.a.size() != samples || field.b.size() != samples)
        throw Error(ErrorKind::Usage, "a volume segment needs both fields on its grid");
    if (samples > (std::size_t(1) << 31) || field.vertexCapacity > (1u << 26) || field.quadCapacity > (1u << 26))
        throw Error(ErrorKind::Usage, "the volume's grid is larger than the device pass takes");
    vertexCapacity_ = std::uint32_t(field.vertexCapacity);
    quadCapacity_ = std::uint32_t(field.quadCapacity);
    reach_ = field.reach;
    speckReach_ = field.speckReach;
    cell_ = field.cell;
    // Grid coordinates to world: the grid's own placement, then the frame's transform.
    model_ = model * glm::translate(glm::mat4(1.0f), field.origin) * glm::scale(glm::mat4(1.0f), glm::vec3(field.cell));

    fields_ = gpu::uploadBuffer(context, VkDeviceSize(2 * samples * sizeof(float)), kVolumeStorage, [&](void* to) {
        std::memcpy(to, field.a.data(), samples * sizeof(float));
        std::memcpy(static_cast<char*>(to) + samples * sizeof(float), field.b.data(), samples * sizeof(float));
    });
    VkDeviceSize words = (VkDeviceSize(samples) + 31) / 32;
    blended_ = gpu::Buffer(context, samples * sizeof(float), kVolumeStorage, gpu::MemoryUse::DeviceLocal);
    words_ = gpu::Buffer(context, 6 * words * 4, kVolumeStorage, gpu::MemoryUse::DeviceLocal);
    vertices_ = gpu::Buffer(context, VkDeviceSize(vertexCapacity_) * MORPHED_VERTEX_FLOATS * sizeof(float),
                            kVolumeStorage | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                                VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                            gpu::MemoryUse::DeviceLocal);
    triangles_ = gpu::Buffer(context, VkDeviceSize(quadCapacity_) * 6 * 4,
                             kVolumeStorage | VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                             gpu::MemoryUse::DeviceLocal);
    edges_ = gpu::Buffer(context, VkDeviceSize(quadCapacity_) * 8 * 4,
                         kVolumeStorage | VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                         gpu::MemoryUse::DeviceLocal);
    markers_ = gpu::uploadBuffer(context, VkDeviceSize(vertexCapacity_) * 4,
                                 kVolumeStorage | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, [&](void* to) {
        auto* index = static_cast<std::uint32_t*>(to);
        std::iota(index, index + vertexCapacity_, 0u);
    });
    commands_ = gpu::Buffer(context, VOLUME_COMMAND_UINTS * 4,
                            kVolumeStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                            gpu::MemoryUse::DeviceLocal);
    if (field.liveWords.size() != (words + 31) / 32)
        throw Error(ErrorKind::Usage, "a volume segment needs its fields' live words");
    live_ = gpu::uploadBuffer(context, field.liveWords.data(), field.liveWords.size() * 4, kVolumeStorage);
    // The inputs' own specks (none kept where the field names none).
    if (!field.keep.empty() && field.keep.size() != words)
        throw Error(ErrorKind::Usage, "a volume segment's kept specks do not match its grid");
    keep_ = gpu::uploadBuffer(context, VkDeviceSize(words) * 4, kVolumeStorage, [&](void* to) {
        if (field.keep.empty()) std::memset(to, 0, words * 4);
        else std::memcpy(to, field.keep.data(), words * 4);
    });
    // Where the frames take out specks: a count, then the samples the specks stage looks at.
    if (speckReach_ > 0)
        candidates_ = gpu::Buffer(context, 4 * (VkDeviceSize(samples) + 1),
                                  kVolumeStorage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::DeviceLocal);
    // Where the frames take out fragments: the inputs' parts, a label per sample, each part's deepest value and
    // sample, and a bit per sample for the pieces kept.
    if (!field.owner.empty()) {
        if (field.owner.size() != 2 * samples || field.ownerCount == 0)
            throw Error(ErrorKind::Usage, "a volume segment's parts do not match its grid");
        parts_ = field.ownerCount;
        owner_ = gpu::uploadBuffer(context, field.owner.data(), field.owner.size() * 4, kVolumeStorage);
        labels_ = gpu::Buffer(context, VkDeviceSize(samples) * 4, kVolumeStorage, gpu::MemoryUse::DeviceLocal);
        pieces_ = gpu::Buffer(context, (2 * VkDeviceSize(parts_) + words) * 4,
                              kVolumeStorage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::DeviceLocal);
    }
    VkDeviceAddress w = words_.address(), p = parts_ > 0 ? pieces_.address() : 0;
    VolumeBuffers table{fields_.address(), blended_.address(), w,        w + 4 * words,      w + 8 * words,
                        w + 12 * words,    vertices_.address(), triangles_.address(), edges_.address(),
                        commands_.address(), live_.address(), keep_.address(), w + 16 * words,
                        speckReach_ > 0 ? candidates_.address() : 0,
                        parts_ > 0 ? owner_.address() : 0, parts_ > 0 ? labels_.address() : 0,
                        p, p ? p + 4 * VkDeviceSize(parts_) : 0, p ? p + 8 * VkDeviceSize(parts_) : 0};
    table_ = gpu::uploadBuffer(context, &table, sizeof table, kVolumeStorage);
    auto stage = [&](std::uint32_t which) {
        return gpu::createComputePipeline(context, gpu::shaders::volumeCompute(), VK_NULL_HANDLE,
                                          sizeof(shader::VolumeParams), {{SPEC_VOLUME_STAGE, which}});
    };
    blend_ = stage(VOLUME_STAGE_BLEND);
    classify_ = stage(VOLUME_STAGE_CLASSIFY);
    scan_ = stage(VOLUME_STAGE_SCAN);
    emit_ = stage(VOLUME_STAGE_EMIT);
    if (speckReach_ > 0) {
        specks_ = stage(VOLUME_STAGE_SPECKS);
        flip_ = stage(VOLUME_STAGE_FLIP);
    }
    if (parts_ > 0) {
        label_ = stage(VOLUME_STAGE_LABEL);
        unite_ = stage(VOLUME_STAGE_UNITE);
        depth_ = stage(VOLUME_STAGE_DEPTH);
        deepest_ = stage(VOLUME_STAGE_DEEPEST);
        keepPieces_ = stage(VOLUME_STAGE_KEEP);
        cut_ = stage(VOLUME_STAGE_CUT);
    }
}

void VolumePass::record(VkCommandBuffer cmd, float t) const {
    constexpr VkPipelineStageFlags2 kCompute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    constexpr VkAccessFlags2 kReadWrite = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
    BlendCaps caps = blendCaps(reach_, t);
    shader::VolumeParams params{
        .model = model_,
        .buffers = table_.address(),
        .nx = nx_,
        .ny = ny_,
        .nz = nz_,
        .t = t,
        .vertexCapacity = vertexCapacity_,
        .quadCapacity = quadCapacity_,
        .capA = caps.a,
        .capB = caps.b,
        .speckReach = speckReach(speckReach_, t),
        .cell = cell_,
        .parts = t > 0.0f && t < 1.0f ? parts_ : 0u,
    };
    // The previous frame's draws and passes are done with the buffers this one overwrites; where the frame takes
    // out specks, its list of candidates starts empty, and where it takes out fragments, each part's deepest value
    // at 0, its sample at none and no piece kept (a fill is a transfer: see VisibilityPass::recordClear).
    volumeBarrier(cmd, kDrawStages | kCompute, VK_ACCESS_2_NONE, kCompute | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                  kReadWrite | VK_ACCESS_2_TRANSFER_WRITE_BIT);
    const VkPhysicalDeviceLimits& limits = context_->limits();
    std::uint64_t samples = std::uint64_t(nx_) * ny_ * nz_, words = (samples + 31) / 32;
    if (params.speckReach > 0) vkCmdFillBuffer(cmd, candidates_.handle(), 0, 4, 0);
    if (params.parts > 0) {
        const VkDeviceSize parts = 4 * VkDeviceSize(parts_);
        vkCmdFillBuffer(cmd, pieces_.handle(), 0, parts, 0);
        vkCmdFillBuffer(cmd, pieces_.handle(), parts, parts, VOLUME_NO_OWNER);
        vkCmdFillBuffer(cmd, pieces_.handle(), 2 * parts, 4 * words, 0);
    }
    if (params.speckReach > 0 || params.parts > 0)
        volumeBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, kCompute, kReadWrite);
    auto dispatch = [&](const gpu::Pipeline& pipeline, std::uint64_t invocations) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
        vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof params, &params);
        gpu::dispatchLinear(cmd, limits, invocations, VOLUME_WORKGROUP_SIZE);
    };
    dispatch(blend_, samples);
    volumeBarrier(cmd, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kCompute, kReadWrite);
    if (params.speckReach > 0) {
        dispatch(specks_, words);
        volumeBarrier(cmd, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kCompute, kReadWrite);
        dispatch(flip_, words);
        volumeBarrier(cmd, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kCompute, kReadWrite);
    }
    if (params.parts > 0) {
        for (const gpu::Pipeline* pipeline : {&label_, &unite_, &depth_, &deepest_, &keepPieces_, &cut_}) {
            dispatch(*pipeline, pipeline == &keepPieces_ ? std::uint64_t(parts_) : words);
            volumeBarrier(cmd, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kCompute, kReadWrite);
        }
    }
    dispatch(classify_, words);
    volumeBarrier(cmd, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kCompute, kReadWrite);
    dispatch(scan_, VOLUME_WORKGROUP_SIZE);
    volumeBarrier(cmd, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kCompute, kReadWrite);
    dispatch(emit_, words);
    volumeBarrier(cmd, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kDrawStages, kDrawReads);
}

VolumePass::Made VolumePass::made() const {
    std::vector<std::byte> bytes = gpu::downloadBuffer(*context_, commands_);
    std::uint32_t commands[VOLUME_COMMAND_UINTS];
    std::memcpy(commands, bytes.data(), sizeof commands);
    return {.vertices = commands[VOLUME_COMMAND_VERTICES], .quads = commands[VOLUME_COMMAND_QUADS]};
}

} // namespace vkmorph
