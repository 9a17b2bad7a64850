#include "render/compute_raster_pass.h"

#include <glm/packing.hpp>

#include "gpu/barriers.h"
#include "gpu/check.h"
#include "gpu/context.h"
#include "gpu/shaders.h"
#include "render/offscreen_target.h"
#include "shared.h"

namespace vkmorph {

static_assert(std::uint32_t(ComputeRasterTarget::Image) == CRAST_TARGET_IMAGE &&
              std::uint32_t(ComputeRasterTarget::Coverage) == CRAST_TARGET_COVERAGE &&
              std::uint32_t(ComputeRasterTarget::Buffer) == CRAST_TARGET_BUFFER);

namespace {

// Auto (docs/performance.md): on a CPU device the compute pass wins from about 1/64 edge or marker per pixel on
// (below, over a surface, the barrier between the surface and the pass costs more than the front-end work it
// saves; without one it is even); on a GPU the graphics pipeline's fixed-function rasteriser is kept until
// primitives are denser than pixels.
constexpr double kCpuMinPerPixel = 1.0 / 64.0;
constexpr double kGpuMinPerPixel = 1.0;
// Markers whose squares add up to this many times the frame's pixels are read before they are stored.
constexpr double kSkipSameMarkerCover = 2.0;

bool denseEnough(gpu::Context& context, std::uint64_t primitives, std::uint64_t pixels) {
    double perPixel = double(primitives) / double(pixels);
    return perPixel >= (context.info().type == "cpu" ? kCpuMinPerPixel : kGpuMinPerPixel);
}

} // namespace

ComputeRasterChoice chooseComputeRaster(gpu::Context& context, const RenderSettings& s, std::uint64_t edges,
                                        std::uint64_t markers) {
    if (s.raster.path == RasterPath::Graphics || s.samples != 1) return {};
    const RenderModes& m = s.modes;
    bool pointsFit = m.points && s.vertexSize <= kComputeMarkerMaxSize;
    bool edgesFit = (m.wire || m.hiddenLine) && s.edgeWidth == 1.0f && s.edgeStyle == EdgeStyle::Solid &&
                    s.raster.lineEdges;
    // Markers are drawn over edges: edges in compute only with the markers after them.
    if (m.points && !pointsFit) edgesFit = false;
    if (!pointsFit && !edgesFit) return {};
    if (!OffscreenTarget::canSampleDepth(context)) return {};
    if (s.raster.path == RasterPath::Auto) {
        std::uint64_t primitives = (pointsFit ? markers : 0) + (edgesFit ? edges : 0);
        if (!denseEnough(context, primitives, std::uint64_t(s.width) * s.height)) return {};
    }
    return {.edges = edgesFit, .points = pointsFit};
}

ComputeRasterPass::ComputeRasterPass(gpu::Context& context, const gpu::Buffer& morphed,
                                     const std::vector<std::uint32_t>* edges, const std::vector<std::uint32_t>* points,
                                     const RenderSettings& settings, VkImageView depthView, VkFormat depthFormat,
                                     bool depthTested, bool markersOnEveryVertex, VkImageView colorStorage,
                                     VkFormat colorFormat, ComputeRasterTarget usualTarget,
                                     const std::vector<const gpu::Buffer*>& frameBuffers)
    : context_(&context), width_(settings.width), height_(settings.height), markerSize_(settings.vertexSize),
      roundMarkers_(settings.vertexShape == VertexShape::Circle), morphed_(morphed.address()) {
    depthLevels_ = depthFormat == VK_FORMAT_D16_UNORM ? 65535.0f : 0.0f;
    coverage_ = gpu::Buffer(context, VkDeviceSize(width_) * height_ * sizeof(std::uint32_t),
                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                                VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            gpu::MemoryUse::DeviceLocal);
    constexpr VkBufferUsageFlags kUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                          VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                                          VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;
    std::uint32_t zero[4] = {};
    placeholder_ = gpu::uploadBuffer(context, zero, sizeof zero, kUsage);

    VkSamplerCreateInfo samplerInfo{
        .sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
        .magFilter = VK_FILTER_NEAREST,
        .minFilter = VK_FILTER_NEAREST,
        .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
        .addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
        .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
        .addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
        .maxLod = 0.0f,
    };
    VkDevice device = context.device();
    gpu::check(vkCreateSampler(device, &samplerInfo, nullptr, sampler_.replace(device)), "vkCreateSampler");

    // Texel fetches where both fit in maxTexelBufferElements (the morphed vertices are two texels each).
    std::uint64_t limit = context.limits().maxTexelBufferElements;
    gpu::SampledImage depth{.view = depthView, .sampler = sampler_};
    // Markers pile up where there are several a marker's area (in the pixels they cover, each of them stored
    // several times): there the pass reads a pixel before it stores it.
    bool denseMarkers = points && double(points->size()) * markerSize_ * markerSize_ >=
                                      kSkipSameMarkerCover * double(width_) * height_;
    // Every edge's endpoints carry markers drawn over it, and nothing tests depth: the edges leave the markers'
    // pixels to them.
    bool underMarkers = points && markersOnEveryVertex && !depthTested;
    auto makeKind = [&](const std::vector<std::uint32_t>& elements, std::uint32_t perElement, std::uint32_t kind) {
        Kind k;
        k.count = std::uint32_t(elements.size() / perElement);
        // An empty buffer is not allowed; a single unused element stands in.
        std::vector<std::uint32_t> data = elements.empty() ? std::vector<std::uint32_t>{0, 0} : elements;
        k.elements = gpu::uploadBuffer(context, data.data(), data.size() * sizeof(std::uint32_t), kUsage);
        bool texels = morphed.size() / 16 <= limit && data.size() <= limit;
        // Binding 3 is the buffer the Coverage and Buffer targets store into (lavapipe stores through a
        // descriptor with 32-bit offsets, through an address lane by lane): set 0 binds the coverage buffer, then
        // a set per frame buffer.
        std::vector<const gpu::Buffer*> pixelBuffers = {&coverage_};
        pixelBuffers.insert(pixelBuffers.end(), frameBuffers.begin(), frameBuffers.end());
        for (const gpu::Buffer* pixels : pixelBuffers)
            k.sets.emplace_back(context,
                                std::vector<gpu::TexelView>{
                                    {texels ? &morphed : &placeholder_, VK_FORMAT_R32G32B32A32_SFLOAT},
                                    {texels ? &k.elements : &placeholder_, VK_FORMAT_R32_UINT}},
                                VK_SHADER_STAGE_COMPUTE_BIT, &depth, std::vector<const gpu::Buffer*>{pixels},
                                colorStorage);
        k.constants = {{SPEC_CRAST_KIND, kind},
                       {SPEC_CRAST_TEXELS, texels ? 1u : 0u},
                       {SPEC_CRAST_DEPTH_TEST, depthTested ? 1u : 0u},
                       {SPEC_CRAST_UNDER_MARKERS, kind == CRAST_EDGES && underMarkers ? 1u : 0u},
                       {SPEC_CRAST_SKIP_SAME, kind == CRAST_POINTS && denseMarkers ? 1u : 0u}};
        return k;
    };
    if (edges) edges_.emplace(makeKind(*edges, 2, CRAST_EDGES));
    if (points) points_.emplace(makeKind(*points, 1, CRAST_POINTS));
    if (edges_) pipeline(*edges_, usualTarget);
    if (points_) pipeline(*points_, usualTarget);

    resolve_ = gpu::createGraphicsPipeline(context, {
                                                        .vertexShader = gpu::shaders::coverageResolveVertex(),
                                                        .fragmentShader = gpu::shaders::coverageResolveFragment(),
                                                        .colorFormat = colorFormat,
                                                        .depthFormat = VK_FORMAT_UNDEFINED,
                                                        .depthTest = false,
                                                        .depthWrite = false,
                                                        .pushConstantSize = sizeof(shader::CoverageResolveParams),
                                                    });
}

const gpu::Pipeline& ComputeRasterPass::pipeline(const Kind& kind, ComputeRasterTarget target) const {
    std::optional<gpu::Pipeline>& made = kind.pipelines[std::size_t(target)];
    if (!made) {
        std::vector<gpu::SpecializationConstant> constants = kind.constants;
        constants.push_back({SPEC_CRAST_TARGET, std::uint32_t(target)});
        made = gpu::createComputePipeline(*context_, gpu::shaders::computeRaster(), kind.sets.front().layout(),
                                          sizeof(shader::ComputeRasterParams), constants);
    }
    return *made;
}

void ComputeRasterPass::recordKind(VkCommandBuffer cmd, const Kind& kind, const ComputeRasterFrame& frame,
                                   bool points, ComputeRasterTarget target, std::uint32_t slot) const {
    if (kind.count == 0) return;
    shader::ComputeRasterParams params{
        .viewProjection = frame.viewProjection,
        .sizing = glm::vec4(markerSize_, roundMarkers_ ? 1.0f : 0.0f, float(width_), float(height_)),
        .depthBias = points ? frame.pointBias : frame.edgeBias,
        .depthLevels = depthLevels_,
        .edgeColor = glm::packUnorm4x8(frame.edgeColor),
        .pointColor = glm::packUnorm4x8(frame.pointColor),
        .morphed = morphed_,
        .elements = kind.elements.address(),
        .count = kind.count,
        .markerBias = frame.pointBias,
    };
    const gpu::Pipeline& pipeline = this->pipeline(kind, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
    VkDescriptorSet set = kind.sets.at(target == ComputeRasterTarget::Buffer ? 1 + slot : 0).set();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
    gpu::dispatchLinear(cmd, context_->limits(), kind.count, CRAST_WORKGROUP_SIZE);
}

void ComputeRasterPass::record(VkCommandBuffer cmd, const ComputeRasterFrame& frame, ComputeRasterTarget target,
                               std::uint32_t slot) const {
    bool coverage = target == ComputeRasterTarget::Coverage;
    if (coverage) {
        // The previous frame's rasterisation and resolve are done with the coverage before it is cleared.
        gpu::bufferBarrier(cmd, coverage_.handle(),
                           VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                           VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                           VK_ACCESS_2_TRANSFER_WRITE_BIT);
        vkCmdFillBuffer(cmd, coverage_.handle(), 0, VK_WHOLE_SIZE, 0);
        gpu::bufferBarrier(cmd, coverage_.handle(), VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                           VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    }
    // Edges, then markers over them (into the colour image, the coverage buffer or the buffer).
    if (edges_) recordKind(cmd, *edges_, frame, false, target, slot);
    if (edges_ && points_) // (dense markers read the pixels they store)
        gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    if (points_) recordKind(cmd, *points_, frame, true, target, slot);
    if (coverage)
        gpu::bufferBarrier(cmd, coverage_.handle(), VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                           VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

void ComputeRasterPass::recordResolve(VkCommandBuffer cmd, const ComputeRasterFrame& frame) const {
    shader::CoverageResolveParams params{
        .edgeColor = frame.edgeColor,
        .pointColor = frame.pointColor,
        .coverage = coverage_.address(),
        .width = width_,
    };
    gpu::drawFullScreen(cmd, resolve_, width_, height_, &params, sizeof params);
}

} // namespace vkmorph
