#include "render/volume_draw.h"

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "mesh/mesh.h"
#include "shared.h"

namespace vkmorph {

VolumeDraw::VolumeDraw(gpu::Context& context, const VolumeField& field, const glm::mat4& model,
                       const RenderSettings& settings, VkFormat colorFormat, VkFormat depthFormat,
                       VkSampleCountFlagBits samples, bool nativeEdges)
    : pass_(context, field, model) {
    const RenderModes& modes = settings.modes;
    if (modes.surface || modes.hiddenLine) {
        // The pass's triangles replace these at draw time; the pass needs a triangle to be made.
        MeshData placeholder;
        placeholder.source = "the volume";
        placeholder.triangles = {0, 0, 0};
        // Every frame is a closed surface, counter-clockwise from outside, unless the scene transform mirrors it.
        bool mirrored = glm::determinant(glm::mat3(model)) < 0.0f;
        surface_.emplace(context, placeholder,
                         SurfacePassConfig{.shading = settings.shading,
                                           .depthOnly = !modes.surface,
                                           .vertexColors = false,
                                           .cullBackFaces = settings.raster.backFaceCulling && !mirrored,
                                           .normalsAgainstWinding = mirrored,
                                           .baseColor = glm::vec3(toGlm(settings.baseColor)),
                                           .colorFormat = colorFormat,
                                           .depthFormat = depthFormat,
                                           .samples = samples});
    }
    constexpr VkDeviceSize kUint = sizeof(std::uint32_t);
    if (modes.wire || modes.hiddenLine)
        edges_.emplace(context, OverlayKind::Edges,
                       OverlayPass::Indirect{.elements = &pass_.edges(),
                                             .capacity = 4 * pass_.quadCapacity(),
                                             .commands = &pass_.commands(),
                                             .linesOffset = VOLUME_COMMAND_LINES * kUint,
                                             .quadsOffset = VOLUME_COMMAND_EDGE_QUADS * kUint},
                       pass_.vertices(), colorFormat, depthFormat, samples, nativeEdges);
    if (modes.points)
        points_.emplace(context, OverlayKind::Points,
                        OverlayPass::Indirect{.elements = &pass_.markers(),
                                              .capacity = pass_.vertexCapacity(),
                                              .commands = &pass_.commands(),
                                              .linesOffset = 0,
                                              .quadsOffset = VOLUME_COMMAND_MARKERS * kUint},
                        pass_.vertices(), colorFormat, depthFormat, samples);
}

void VolumeDraw::drawSurface(VkCommandBuffer cmd, const shader::RasterParams& params, std::uint32_t width,
                             std::uint32_t height) const {
    if (surface_)
        surface_->recordIndirect(cmd, pass_.vertices(), params, width, height, pass_.triangles(), pass_.commands(),
                                 VOLUME_COMMAND_SURFACE * sizeof(std::uint32_t));
}

void VolumeDraw::drawEdges(VkCommandBuffer cmd, const shader::OverlayParams& params, std::uint32_t width,
                           std::uint32_t height) const {
    if (edges_) edges_->record(cmd, params, width, height);
}

void VolumeDraw::drawPoints(VkCommandBuffer cmd, const shader::OverlayParams& params, std::uint32_t width,
                            std::uint32_t height) const {
    if (points_) points_->record(cmd, params, width, height);
}

} // namespace vkmorph
