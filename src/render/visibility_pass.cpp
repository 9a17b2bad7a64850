#include "render/visibility_pass.h"

#include "gpu/barriers.h"
#include "gpu/context.h"
#include "gpu/shaders.h"
#include "render/cull_pass.h"
#include "render/surface_pass.h"

namespace vkmorph {
namespace {

static_assert(sizeof(shader::VisibilityResolveParams) <= 128, "push constants: 128 bytes on every device");

// A key as the resolve reads it: (colour, depth bits).
constexpr VkFormat kKeyFormat = VK_FORMAT_R32G32_UINT;

// Auto on a CPU device: from this many triangles a pixel on (docs/performance.md, "The surface in compute": even
// at 0.3, 1.2x faster at 0.76).
constexpr double kCpuTrianglesPerPixel = 0.5;

} // namespace

bool chooseComputeSurface(gpu::Context& context, const RenderSettings& s, std::uint64_t vertices,
                          std::uint64_t triangles) {
    if (s.raster.path == RasterPath::Graphics || s.samples != 1) return false;
    const RenderModes& m = s.modes;
    if (!m.surface && !m.hiddenLine) return false;
    if (m.surface && s.shading != Shading::Gouraud) return false;
    if (!context.bufferInt64Atomics() || s.raster.computeCull == Switch::Off) return false;
    if (!CullPass::wanted(context, Switch::On, vertices, triangles, s.width, s.height)) return false;
    // The keys: a storage buffer for the rasteriser, a texel buffer for the resolve.
    std::uint64_t pixels = std::uint64_t(s.width) * s.height;
    VkFormatProperties keyTexels{};
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), kKeyFormat, &keyTexels);
    if (8 * pixels > context.limits().maxStorageBufferRange || pixels > context.limits().maxTexelBufferElements ||
        (keyTexels.bufferFeatures & VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT) == 0)
        return false;
    if (s.raster.path == RasterPath::Compute) return true;
    // A hardware rasteriser's front end is not one thread: the graphics pipeline is kept on a GPU.
    return context.info().type == "cpu" && double(triangles) >= kCpuTrianglesPerPixel * double(pixels);
}

VisibilityPass::VisibilityPass(gpu::Context& context, std::uint32_t width, std::uint32_t height,
                               const SurfacePass& surface, const gpu::Buffer* morphedColors, bool color,
                               VkFormat colorFormat, VkFormat depthFormat)
    : width_(width), height_(height), perVertexColors_(surface.perVertexColors()), twoSided_(surface.twoSided()),
      color_(color) {
    constexpr VkBufferUsageFlags kStorage =
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
    keys_ = gpu::Buffer(context, VkDeviceSize(width) * height * sizeof(std::uint64_t),
                        kStorage | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                        gpu::MemoryUse::DeviceLocal);
    keyTexels_ = gpu::TexelBufferSet(context, {{&keys_, kKeyFormat}}, VK_SHADER_STAGE_FRAGMENT_BIT);
    colors_ = morphedColors && perVertexColors_ ? morphedColors : &surface.colors();
    resolve_ = gpu::createGraphicsPipeline(context, {
                                                        .vertexShader = gpu::shaders::coverageResolveVertex(),
                                                        .fragmentShader = gpu::shaders::visibilityResolveFragment(),
                                                        .constants = {{SPEC_VIS_COLOR, color ? 1u : 0u}},
                                                        .setLayout = keyTexels_.layout(),
                                                        .colorFormat = colorFormat,
                                                        .depthFormat = depthFormat,
                                                        .depthTest = true,
                                                        .depthWrite = true,
                                                        .depthCompare = VK_COMPARE_OP_LESS,
                                                        .colorWrite = color,
                                                        .pushConstantSize = sizeof(shader::VisibilityResolveParams),
                                                    });
}

CullSplit VisibilityPass::split() const {
    return {.visibility = &keys_,
            .colors = colors_,
            .perVertexColors = perVertexColors_,
            .shade = color_,
            .smallBox = kComputeTriangleMaxBox,
            .twoSided = twoSided_};
}

void VisibilityPass::recordClear(VkCommandBuffer cmd) const {
    // The previous frame's resolve has read the keys before they are cleared.
    gpu::bufferBarrier(cmd, keys_.handle(), VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                       VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                       VK_ACCESS_2_TRANSFER_WRITE_BIT);
    // (A fill is a transfer; some validation layers count it as a copy rather than a clear.)
    vkCmdFillBuffer(cmd, keys_.handle(), 0, VK_WHOLE_SIZE, VIS_EMPTY_WORD);
    gpu::bufferBarrier(cmd, keys_.handle(), VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

void VisibilityPass::recordRasterised(VkCommandBuffer cmd) const {
    gpu::bufferBarrier(cmd, keys_.handle(), VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT); // a texel buffer
}

void VisibilityPass::recordResolve(VkCommandBuffer cmd, float alpha) const {
    shader::VisibilityResolveParams params{.width = width_, .alpha = alpha};
    gpu::drawFullScreen(cmd, resolve_, width_, height_, &params, sizeof params, keyTexels_.set());
}

} // namespace vkmorph
