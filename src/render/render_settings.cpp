#include "render/render_settings.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace vkmorph {
namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool validColor(const Color& c) {
    for (float v : {c.r, c.g, c.b, c.a})
        if (!(v >= 0.0f && v <= 1.0f)) return false;
    return true;
}

void checkTransform(const Transform& t, const std::string& name) {
    if (!finite(t.translate) || !finite(t.rotateDegrees) || !finite(t.scale))
        throw settingError(name, "every component must be a finite number");
}

} // namespace

glm::vec4 effectiveEdgeColor(const RenderSettings& s) {
    if (s.edgeColor) return toGlm(*s.edgeColor);
    return s.modes.surface ? glm::vec4(0.08f, 0.08f, 0.1f, 1.0f) : glm::vec4(0.85f, 0.88f, 0.95f, 1.0f);
}

void checkRenderSettings(const RenderSettings& s) {
    if (s.width == 0 || s.height == 0) throw settingError("width", "the frame must be at least 1 pixel on each side");
    const RenderModes& m = s.modes;
    if (!m.surface && !m.wire && !m.points && !m.hiddenLine) throw settingError("modes", "nothing to draw");
    if (m.points && s.vertexShape == VertexShape::None)
        throw settingError("vertexShape", "none with the points mode draws nothing");
    if (!(s.edgeWidth > 0.0f && s.edgeWidth <= 64.0f)) throw settingError("edgeWidth", "must be in (0, 64] pixels");
    if (!(s.vertexSize > 0.0f && s.vertexSize <= 256.0f))
        throw settingError("vertexSize", "must be in (0, 256] pixels");
    for (const auto& [color, name] : {std::pair{s.baseColor, "baseColor"}, std::pair{s.vertexColor, "vertexColor"},
                                      std::pair{s.background, "background"}, std::pair{s.light.color, "light.color"}})
        if (!validColor(color)) throw settingError(name, "components must be in 0..1");
    if (s.edgeColor && !validColor(*s.edgeColor)) throw settingError("edgeColor", "components must be in 0..1");
    checkTransform(s.scene, "scene");
    for (std::size_t k = 0; k < s.models.size(); ++k) checkTransform(s.models[k], "models[" + std::to_string(k) + "]");
    if (s.camera.eye && !finite(*s.camera.eye)) throw settingError("camera.eye", "must be finite");
    if (!std::isfinite(s.camera.view.yawDegrees) || !std::isfinite(s.camera.view.pitchDegrees))
        throw settingError("camera.view", "must be finite");
    if (!(s.camera.fovDegrees > 0.0f && s.camera.fovDegrees < 180.0f))
        throw settingError("camera.fovDegrees", "must be between 0 and 180 degrees");
    if (!std::isfinite(s.camera.orbitDegrees)) throw settingError("camera.orbitDegrees", "must be finite");
    if (s.light.position && !finite(*s.light.position)) throw settingError("light.position", "must be finite");
    if (!(s.light.intensity >= 0.0f && std::isfinite(s.light.intensity)))
        throw settingError("light.intensity", "must be a number >= 0");
    if (!(s.light.ambient >= 0.0f && std::isfinite(s.light.ambient)))
        throw settingError("light.ambient", "must be a number >= 0");
    if (s.raster.path != RasterPath::Auto && s.raster.path != RasterPath::Graphics &&
        s.raster.path != RasterPath::Compute)
        throw settingError("raster.path", "must be auto, graphics or compute");
}

} // namespace vkmorph
