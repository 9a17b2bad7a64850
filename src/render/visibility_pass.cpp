#include "render/visibility_pass.h"

#include "gpu/barriers.h"
#include "gpu/context.h"
#include "gpu/shaders.h"
#include "render/cull_pass.h"
#include "render/surface_pass.h"

namespace vkmorph {
namespace {

// The table of addresses vis_resolve.frag reads (its VisibilityBuffers block).
struct VisibilityBuffers {
    shader::address keys, morphed, triangles, colors;
};
static_assert(sizeof(shader::VisibilityResolveParams) <= 128, "push constants: 128 bytes on every device");

// Auto on a CPU device: from this many triangles a pixel on (docs/performance.md, "The surface in compute").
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
    if (s.raster.path == RasterPath::Compute) return true;
    // A hardware rasteriser's front end is not one thread: the graphics pipeline is kept on a GPU.
    return context.info().type == "cpu" &&
           double(triangles) >= kCpuTrianglesPerPixel * double(s.width) * double(s.height);
}

VisibilityPass::VisibilityPass(gpu::Context& context, std::uint32_t width, std::uint32_t height,
                               const gpu::Buffer& morphed, const SurfacePass& surface,
                               const gpu::Buffer* morphedColors, bool color, VkFormat colorFormat,
                               VkFormat depthFormat)
    : width_(width), height_(height), perVertexColors_(surface.perVertexColors()) {
    constexpr VkBufferUsageFlags kStorage =
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
    keys_ = gpu::Buffer(context, VkDeviceSize(width) * height * sizeof(std::uint64_t),
                        kStorage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::DeviceLocal);
    const gpu::Buffer& colors = morphedColors && perVertexColors_ ? *morphedColors : surface.colors();
    VisibilityBuffers table{keys_.address(), morphed.address(), surface.indices().address(), colors.address()};
    table_ = gpu::uploadBuffer(context, &table, sizeof table, kStorage);
    resolve_ = gpu::createGraphicsPipeline(context, {
                                                        .vertexShader = gpu::shaders::coverageResolveVertex(),
                                                        .fragmentShader = gpu::shaders::visibilityResolveFragment(),
                                                        .constants = {{SPEC_VIS_COLOR, color ? 1u : 0u}},
                                                        .colorFormat = colorFormat,
                                                        .depthFormat = depthFormat,
                                                        .depthTest = true,
                                                        .depthWrite = true,
                                                        .depthCompare = VK_COMPARE_OP_LESS,
                                                        .colorWrite = color,
                                                        .pushConstantSize = sizeof(shader::VisibilityResolveParams),
                                                    });
}

void VisibilityPass::recordClear(VkCommandBuffer cmd) const {
    // The previous frame's resolve has read the keys before they are cleared.
    gpu::bufferBarrier(cmd, keys_.handle(), VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                       VK_ACCESS_2_TRANSFER_WRITE_BIT);
    vkCmdFillBuffer(cmd, keys_.handle(), 0, VK_WHOLE_SIZE, VIS_EMPTY_WORD);
    gpu::bufferBarrier(cmd, keys_.handle(), VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

void VisibilityPass::recordRasterised(VkCommandBuffer cmd) const {
    gpu::bufferBarrier(cmd, keys_.handle(), VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

void VisibilityPass::recordResolve(VkCommandBuffer cmd, const shader::RasterParams& p) const {
    shader::VisibilityResolveParams params{
        .viewProjection = p.viewProjection,
        .lightPosition = glm::vec4(glm::vec3(p.lightPosition), p.lighting.x),
        .lightColor = glm::vec4(glm::vec3(p.lightColor), p.lighting.y),
        .viewport = glm::vec4(float(width_), float(height_), p.baseColor.a, perVertexColors_ ? 1.0f : 0.0f),
        .buffers = table_.address(),
    };
    VkViewport viewport{0.0f, 0.0f, float(width_), float(height_), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, {width_, height_}};
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, resolve_.handle());
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdPushConstants(cmd, resolve_.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(params), &params);
    vkCmdDraw(cmd, 3, 1, 0, 0);
}

} // namespace vkmorph
