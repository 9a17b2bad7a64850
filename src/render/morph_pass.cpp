#include "render/morph_pass.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string>

#include "core/error.h"
#include "gpu/barriers.h"
#include "gpu/context.h"
#include "gpu/shaders.h"
#include "gpu/texel_buffers.h"
#include "shared.h"

namespace vkmorph {
namespace {

// The shaders reach every buffer by address (no descriptor range limit); storage usage is what that needs.
constexpr VkBufferUsageFlags kInputUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                           VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                                           VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;
constexpr VkBufferUsageFlags kOutputUsage = kInputUsage | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
                                            VK_BUFFER_USAGE_TRANSFER_SRC_BIT;

// The table of buffer addresses morph.comp reads (its MorphBuffers block, std430: seven uvec2).
struct MorphBuffers {
    shader::address shapes, colors, texcoords, phase, morphed, morphedColors, morphedTexcoords;
};
static_assert(sizeof(MorphBuffers) == 56);
static_assert(offsetof(shader::MorphParams, from) == 16, "std430: the vec4 array starts 16-byte aligned");
static_assert(offsetof(shader::MorphParams, softness) == 80, "std430: the float after the vec4 arrays");
static_assert(sizeof(shader::MorphParams) <= 128, "push constants: 128 bytes on every device");
// The surface pass fetches the morphed vertices as vertex attributes, the overlay passes read them in the vertex
// shader as a storage buffer.
// The cull pass and the compute raster pass read them in compute shaders (as texels, or by address).
constexpr VkPipelineStageFlags2 kReaders = VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT |
                                           VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                                           VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;

// All shapes' values of one attribute, shape after shape, as floats; `width` floats per vertex.
template <class Get>
gpu::Buffer uploadShapes(gpu::Context& context, const std::vector<const MeshData*>& shapes, std::size_t width, Get get) {
    std::size_t n = shapes[0]->vertexCount();
    std::size_t bytesPerShape = n * width * sizeof(float);
    return gpu::uploadBuffer(context, shapes.size() * bytesPerShape, kInputUsage, [&](void* destination) {
        auto* bytes = static_cast<std::byte*>(destination);
        for (std::size_t k = 0; k < shapes.size(); ++k) std::memcpy(bytes + k * bytesPerShape, get(*shapes[k]), bytesPerShape);
    });
}

// The largest buffer: the shapes' positions or normals, or the morphed vertices.
void checkBufferSize(const gpu::Context& context, VkDeviceSize bytes, std::size_t vertices) {
    VkDeviceSize limit = std::min<VkDeviceSize>(context.maxBufferSize(), context.maxAllocationSize());
    if (bytes > limit)
        throw Error(ErrorKind::Input, "the morph has " + std::to_string(vertices) + " vertices: a buffer of " +
                                          std::to_string(bytes >> 20) + " MiB exceeds the largest buffer (" +
                                          std::to_string(limit >> 20) + " MiB) of " + context.info().name);
}

// Every shape's positions and normals, shape after shape, in the layout of the morphed vertices
// (MORPHED_VERTEX_FLOATS: position xyz, normal xyz, two unused floats).
gpu::Buffer uploadVertices(gpu::Context& context, const std::vector<const MeshData*>& shapes) {
    std::size_t n = shapes[0]->vertexCount();
    VkDeviceSize bytes = VkDeviceSize(shapes.size()) * n * MORPHED_VERTEX_FLOATS * sizeof(float);
    checkBufferSize(context, bytes, n);
    return gpu::uploadBuffer(context, bytes, kInputUsage, [&](void* destination) {
        auto* out = static_cast<float*>(destination);
        for (const MeshData* shape : shapes)
            for (std::size_t v = 0; v < n; ++v, out += MORPHED_VERTEX_FLOATS) {
                const glm::vec3& p = shape->positions[v];
                const glm::vec3& normal = shape->normals[v];
                float vertex[MORPHED_VERTEX_FLOATS] = {p.x, p.y, p.z, normal.x, normal.y, normal.z, 0.0f, 0.0f};
                std::memcpy(out, vertex, sizeof vertex);
            }
    });
}

gpu::Buffer placeholder(gpu::Context& context) {
    float zero[8] = {};
    return gpu::uploadBuffer(context, zero, sizeof zero, kInputUsage);
}

bool allHave(const std::vector<const MeshData*>& shapes, bool (*has)(const MeshData&)) {
    for (const MeshData* shape : shapes)
        if (!has(*shape)) return false;
    return true;
}

} // namespace

MorphWeights MorphWeights::between(std::size_t count, std::size_t a, std::size_t b, float t) {
    MorphWeights w{std::vector<float>(count, 0.0f), std::vector<float>(count, 0.0f), t};
    w.from[a] = 1.0f;
    w.to[b] = 1.0f;
    return w;
}

MorphWeights MorphWeights::blend(const std::vector<float>& targetWeights) {
    std::vector<float> weights{1.0f};
    for (float w : targetWeights) {
        weights[0] -= w;
        weights.push_back(w);
    }
    return {weights, weights, 0.0f};
}

VertexTriangles vertexTriangles(std::size_t vertexCount, const std::vector<std::uint32_t>& triangles) {
    VertexTriangles adjacency;
    adjacency.start.assign(vertexCount + 1, 0);
    for (std::uint32_t v : triangles) ++adjacency.start[v + 1];
    for (std::size_t v = 0; v < vertexCount; ++v) adjacency.start[v + 1] += adjacency.start[v];
    adjacency.triangles.resize(triangles.size());
    std::vector<std::uint32_t> next(adjacency.start.begin(), adjacency.start.end() - 1);
    for (std::size_t i = 0; i < triangles.size(); ++i) adjacency.triangles[next[triangles[i]]++] = std::uint32_t(i / 3);
    return adjacency;
}

MorphPass::MorphPass(gpu::Context& context, const MeshData& start, const MeshData& end, const MorphPassOptions& options)
    : MorphPass(context, std::vector<const MeshData*>{&start, &end}, options) {}

MorphPass::MorphPass(gpu::Context& context, const std::vector<const MeshData*>& shapes, const MorphPassOptions& options) {
    if (shapes.size() < 2 || shapes.size() > MORPH_MAX_SHAPES)
        throw Error(ErrorKind::Usage, "a morph pass takes 2 to " + std::to_string(MORPH_MAX_SHAPES) + " shapes, not " +
                                          std::to_string(shapes.size()));
    const MeshData& base = *shapes[0];
    for (const MeshData* shape : shapes)
        if (shape->vertexCount() != base.vertexCount())
            throw Error(ErrorKind::Input, base.source + " has " + std::to_string(base.vertexCount()) +
                                              " vertices and " + shape->source + " has " +
                                              std::to_string(shape->vertexCount()) +
                                              ": shapes blended vertex by vertex need the same vertex count");
    if (base.vertexCount() == 0) throw Error(ErrorKind::Input, base.source + ": the mesh has no vertices");
    if (!options.phase.empty() && options.phase.size() != base.vertexCount())
        throw Error(ErrorKind::Input, "per-vertex timing has " + std::to_string(options.phase.size()) +
                                          " values for a morph of " + std::to_string(base.vertexCount()) + " vertices");
    if (!(options.softness > 0.0f)) throw Error(ErrorKind::Usage, "the softness of per-vertex timing must be > 0");

    context_ = &context;
    vertexCount_ = std::uint32_t(base.vertexCount());
    shapeCount_ = std::uint32_t(shapes.size());
    hasColors_ = allHave(shapes, [](const MeshData& m) { return !m.colors.empty(); });
    hasTexcoords_ = allHave(shapes, [](const MeshData& m) { return !m.texcoords.empty(); });
    hasPhase_ = !options.phase.empty();
    softness_ = options.softness;

    VkDeviceSize outputBytes = VkDeviceSize(vertexCount_) * MORPHED_VERTEX_FLOATS * sizeof(float);
    checkBufferSize(context, outputBytes, vertexCount_);
    placeholder_ = placeholder(context);
    shapes_ = uploadVertices(context, shapes);
    // Texel fetches where the device has room for the shapes' texels (the index is a 32-bit int in the shader).
    std::uint64_t texels = std::uint64_t(shapes.size()) * vertexCount_ * (MORPHED_VERTEX_FLOATS / 4);
    texelShapes_ = texels <= std::min<std::uint64_t>(context.limits().maxTexelBufferElements, 0x7fffffff);
    morphed_ = gpu::Buffer(context, outputBytes, kOutputUsage, gpu::MemoryUse::DeviceLocal);
    // The output through a storage-buffer descriptor where its range allows (see SPEC_STORAGE_OUTPUT).
    storageOutput_ = outputBytes <= context.limits().maxStorageBufferRange;
    shapeTexels_ = gpu::TexelBufferSet(
        context, {{texelShapes_ ? &shapes_ : &placeholder_, VK_FORMAT_R32G32B32A32_SFLOAT}},
        VK_SHADER_STAGE_COMPUTE_BIT, nullptr, {storageOutput_ ? &morphed_ : &placeholder_});
    colors_ = hasColors_ ? uploadShapes(context, shapes, 3, [](const MeshData& m) { return &m.colors[0].x; })
                         : placeholder(context);
    texcoords_ = hasTexcoords_ ? uploadShapes(context, shapes, 2, [](const MeshData& m) { return &m.texcoords[0].x; })
                               : placeholder(context);
    phase_ = hasPhase_ ? gpu::uploadBuffer(context, options.phase.data(), options.phase.size() * sizeof(float),
                                           kInputUsage)
                       : placeholder(context);

    morphedColors_ = gpu::Buffer(context, hasColors_ ? VkDeviceSize(vertexCount_) * 12 : 16, kOutputUsage,
                                 gpu::MemoryUse::DeviceLocal);
    morphedTexcoords_ = gpu::Buffer(context, hasTexcoords_ ? VkDeviceSize(vertexCount_) * 8 : 16, kOutputUsage,
                                    gpu::MemoryUse::DeviceLocal);
    MorphBuffers table{shapes_.address(),  colors_.address(),        texcoords_.address(),
                       phase_.address(),   morphed_.address(),       morphedColors_.address(),
                       morphedTexcoords_.address()};
    table_ = gpu::uploadBuffer(context, &table, sizeof table, kInputUsage);
    pipeline_ = gpu::createComputePipeline(context, gpu::shaders::morphCompute(), shapeTexels_.layout(),
                                           sizeof(shader::MorphParams),
                                           {{SPEC_TEXEL_SHAPES, texelShapes_ ? 1u : 0u},
                                            {SPEC_STORAGE_OUTPUT, storageOutput_ ? 1u : 0u},
                                            {SPEC_MORPH_SHAPES, shapeCount_},
                                            {SPEC_MORPH_FLAGS, (hasPhase_ ? MORPH_FLAG_PHASE : 0u) |
                                                                   (hasColors_ ? MORPH_FLAG_COLORS : 0u) |
                                                                   (hasTexcoords_ ? MORPH_FLAG_TEXCOORDS : 0u)}});

    if (options.recomputeNormals && !base.triangles.empty()) {
        VertexTriangles adjacency = vertexTriangles(base.vertexCount(), base.triangles);
        triangleCount_ = std::uint32_t(base.triangleCount());
        triangles_ = gpu::uploadBuffer(context, base.triangles.data(), base.triangles.size() * 4, kInputUsage);
        adjacencyStart_ = gpu::uploadBuffer(context, adjacency.start.data(), adjacency.start.size() * 4, kInputUsage);
        adjacency_ = gpu::uploadBuffer(context, adjacency.triangles.data(), adjacency.triangles.size() * 4, kInputUsage);
        // Through descriptors where the morph pass writes through one and the texels fit (SPEC_NORMALS_DESCRIPTORS).
        const std::uint64_t texelLimit = std::min<std::uint64_t>(context.limits().maxTexelBufferElements, 0x7fffffff);
        normalDescriptors_ = storageOutput_ && 2 * std::uint64_t(vertexCount_) <= texelLimit &&
                             base.triangles.size() <= texelLimit;
        // The shader declares the bindings either way: by address, they hold the placeholder.
        auto bound = [&](const gpu::Buffer& buffer) { return normalDescriptors_ ? &buffer : &placeholder_; };
        normalSet_ = gpu::TexelBufferSet(context,
                                         {{bound(morphed_), VK_FORMAT_R32G32B32A32_SFLOAT},
                                          {bound(triangles_), VK_FORMAT_R32_UINT},
                                          {bound(adjacencyStart_), VK_FORMAT_R32_UINT},
                                          {bound(adjacency_), VK_FORMAT_R32_UINT}},
                                         VK_SHADER_STAGE_COMPUTE_BIT, nullptr, {bound(morphed_)});
        normalPipeline_ = gpu::createComputePipeline(context, gpu::shaders::normalsCompute(), normalSet_.layout(),
                                                     sizeof(shader::NormalsParams),
                                                     {{SPEC_NORMALS_DESCRIPTORS, normalDescriptors_ ? 1u : 0u}});
    }
}

void MorphPass::record(VkCommandBuffer cmd, const MorphWeights& weights) const {
    if (weights.from.size() != shapeCount_ || weights.to.size() != shapeCount_)
        throw Error(ErrorKind::Usage, "morph weights: " + std::to_string(shapeCount_) + " shapes need as many weights");
    // Write-after-read: the previous frame's draws must be done before this frame overwrites the buffers.
    gpu::bufferBarrier(cmd, {morphed_.handle(), morphedColors_.handle()}, kReaders, 0,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);

    shader::MorphParams params{
        .buffers = table_.address(),
        .vertexCount = vertexCount_,
        .progress = weights.progress,
        .softness = softness_,
    };
    for (std::uint32_t k = 0; k < shapeCount_; ++k) {
        params.from[k / 4][k % 4] = weights.from[k];
        params.to[k / 4][k % 4] = weights.to[k];
    }
    VkDescriptorSet texels = shapeTexels_.set();
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout(), 0, 1, &texels, 0, nullptr);
    vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
    gpu::dispatchLinear(cmd, context_->limits(), vertexCount_, MORPH_WORKGROUP_SIZE);

    if (triangleCount_ > 0) {
        // The normal pass reads positions that other invocations of the morph pass wrote (as texels, or by
        // address), and writes the normals beside them. By address, the placeholder is bound where the morph
        // pass writes (as far as the descriptors say) and the normal pass reads and writes.
        gpu::bufferBarrier(cmd, {morphed_.handle(), placeholder_.handle()}, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                               VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
        shader::NormalsParams normalParams{.morphed = morphed_.address(),
                                           .triangles = triangles_.address(),
                                           .adjacencyStart = adjacencyStart_.address(),
                                           .adjacency = adjacency_.address(),
                                           .vertexCount = vertexCount_};
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, normalPipeline_.handle());
        VkDescriptorSet normalSet = normalSet_.set();
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, normalPipeline_.layout(), 0, 1, &normalSet, 0,
                                nullptr);
        vkCmdPushConstants(cmd, normalPipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(normalParams),
                           &normalParams);
        gpu::dispatchLinear(cmd, context_->limits(), vertexCount_, NORMALS_WORKGROUP_SIZE);
    }

    gpu::bufferBarrier(cmd, {morphed_.handle(), morphedColors_.handle()}, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kReaders,
                       VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                           VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

} // namespace vkmorph
