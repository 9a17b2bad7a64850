// A volumetric segment's frames between its ends: the volume pass, then the surface, edges and markers it made,
// drawn through the raster passes with indirect draws. MorphRenderer draws the segment's ends, the input meshes
// themselves, as any other segment.
#pragma once

#include <optional>

#include <glm/mat4x4.hpp>
#include <vulkan/vulkan.h>

#include "render/overlay_pass.h"
#include "render/render_settings.h"
#include "render/surface_pass.h"
#include "render/volume_pass.h"

namespace vkmorph {

class VolumeDraw {
public:
    // `model`: the scene transform the frame applies to the meshes; `nativeEdges`: 1-pixel edges as Vulkan lines.
    VolumeDraw(gpu::Context& context, const VolumeField& field, const glm::mat4& model, const RenderSettings& settings,
               VkFormat colorFormat, VkFormat depthFormat, VkSampleCountFlagBits samples, bool nativeEdges);

    // Outside a rendering scope: the fields blended at t and made into triangles.
    void recordCompute(VkCommandBuffer cmd, float t) const { pass_.record(cmd, t); }
    // Inside it: what the settings' modes draw (each a no-op where its mode is off).
    void drawSurface(VkCommandBuffer cmd, const shader::RasterParams& params, std::uint32_t width,
                     std::uint32_t height) const;
    void drawEdges(VkCommandBuffer cmd, const shader::OverlayParams& params, std::uint32_t width,
                   std::uint32_t height) const;
    void drawPoints(VkCommandBuffer cmd, const shader::OverlayParams& params, std::uint32_t width,
                    std::uint32_t height) const;

    const VolumePass& pass() const { return pass_; }

private:
    VolumePass pass_;
    std::optional<SurfacePass> surface_;
    std::optional<OverlayPass> edges_, points_;
};

} // namespace vkmorph
