#include "render/morph_renderer.h"

#include "gpu/context.h"
#include "gpu/frame_commands.h"
#include "morph/morph_pass.h"
#include "render/offscreen_target.h"
#include "render/surface_pass.h"

namespace vkmorph {

struct MorphRenderer::Passes {
    MorphPass morph;
    OffscreenTarget target;
    SurfacePass surface;
    gpu::FrameCommands commands;
};

MorphRenderer::MorphRenderer(gpu::Context& context, const Mesh& start, const Mesh& end,
                             const RenderSettings& settings)
    : context_(context), settings_(settings) {
    // Each vertex moves on a straight line between its two ends, so the union of the two boxes holds every frame
    // and the camera fitted to it never has to move.
    Bounds bounds = merge(computeBounds(start), computeBounds(end));
    camera_ = fitOrthographic(bounds, float(settings.width) / float(settings.height), settings.view);
    OffscreenTarget target(context, settings.width, settings.height);
    VkFormat depthFormat = target.depthFormat();
    passes_.reset(new Passes{
        .morph = MorphPass(context, start, end),
        .target = std::move(target),
        .surface = SurfacePass(context, start, OffscreenTarget::kColorFormat, depthFormat),
        .commands = gpu::FrameCommands(context),
    });
}

MorphRenderer::~MorphRenderer() = default;

void MorphRenderer::renderFrame(float t, RgbaImage& into) {
    shader::RasterParams params{
        .viewProjection = camera_.viewProjection,
        .lightPosition = glm::vec4(camera_.lightPosition, 1.0f),
        .baseColor = glm::vec4(settings_.baseColor, 1.0f),
        .lighting = glm::vec4(settings_.ambient, settings_.diffuse, 0.0f, 0.0f),
    };
    Passes& p = *passes_;
    VkCommandBuffer cmd = p.commands.begin();
    p.morph.record(cmd, t);
    p.target.beginRendering(cmd, settings_.background);
    p.surface.record(cmd, p.morph.output(), params, p.target.width(), p.target.height());
    p.target.endRenderingAndCopy(cmd);
    p.commands.submitAndWait();
    p.target.read(into);
}

RgbaImage MorphRenderer::renderFrame(float t) {
    RgbaImage image;
    renderFrame(t, image);
    return image;
}

} // namespace vkmorph
