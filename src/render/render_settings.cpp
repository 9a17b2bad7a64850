#include "render/render_settings.h"

#include "core/error.h"

namespace vkmorph {

RenderModes parseModes(const std::string& text) {
    RenderModes modes{.surface = false};
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('+', start);
        if (end == std::string::npos) end = text.size();
        std::string part = text.substr(start, end - start);
        if (part == "surface") modes.surface = true;
        else if (part == "wire") modes.wire = true;
        else if (part == "points") modes.points = true;
        else if (part == "hidden-line") modes.hiddenLine = true;
        else
            throw Error(ErrorKind::Usage, "--mode " + text + ": unknown mode '" + part +
                                              "' (modes: surface, wire, points, hidden-line, joined by '+')");
        start = end + 1;
    }
    return modes;
}

std::string toString(const RenderModes& modes) {
    std::string text;
    auto add = [&](bool on, const char* name) {
        if (on) text += (text.empty() ? "" : "+") + std::string(name);
    };
    add(modes.surface, "surface");
    add(modes.wire, "wire");
    add(modes.points, "points");
    add(modes.hiddenLine, "hidden-line");
    return text;
}

glm::vec4 RenderSettings::effectiveEdgeColor() const {
    if (edgeColor) return *edgeColor;
    return modes.surface ? glm::vec4(0.08f, 0.08f, 0.1f, 1.0f) : glm::vec4(0.85f, 0.88f, 0.95f, 1.0f);
}

} // namespace vkmorph
