#include "cli/option_values.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include <algorithm>
#include <map>

namespace vkmorph {
namespace {

[[noreturn]] void bad(const std::string& option, const std::string& text, const std::string& expected) {
    throw Error(ErrorKind::Usage, "--" + option + " " + text + ": expected " + expected);
}

std::vector<float> splitNumbers(const std::string& option, const std::string& text, const std::string& expected) {
    std::vector<float> values;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find(',', start);
        if (end == std::string::npos) end = text.size();
        std::string part = text.substr(start, end - start);
        float value = 0.0f;
        const char* first = part.data();
        if (!part.empty() && part[0] == '+') ++first;
        auto [ptr, ec] = std::from_chars(first, part.data() + part.size(), value);
        if (part.empty() || ec != std::errc() || ptr != part.data() + part.size() || !std::isfinite(value))
            bad(option, text, expected);
        values.push_back(value);
        start = end + 1;
    }
    return values;
}

// Edit distance of two short words (option names, keys).
std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

} // namespace

std::string formatNumber(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

std::string closestName(const std::string& word, const std::vector<std::string>& names) {
    std::string best;
    std::size_t bestDistance = std::max<std::size_t>(1, word.size() / 3) + 1; // more than this is another word
    for (const std::string& name : names) {
        // "fram" for "frames": the beginning of a name counts as one slip.
        const std::size_t d = word.size() >= 3 && name.starts_with(word) ? 1 : editDistance(word, name);
        if (d < bestDistance) {
            bestDistance = d;
            best = name;
        }
    }
    return best;
}

Color parseColor(const std::string& option, const std::string& text) {
    const std::string expected = "a colour: #rrggbb, #rrggbbaa, r,g,b[,a] in 0..1, or transparent";
    if (text == "transparent") return Color{0.0f, 0.0f, 0.0f, 0.0f};
    if (!text.empty() && text[0] == '#') {
        if (text.size() != 7 && text.size() != 9) bad(option, text, expected);
        float color[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        for (std::size_t i = 0; i * 2 + 1 < text.size(); ++i) {
            unsigned value = 0;
            auto [ptr, ec] = std::from_chars(text.data() + 1 + 2 * i, text.data() + 3 + 2 * i, value, 16);
            if (ec != std::errc() || ptr != text.data() + 3 + 2 * i) bad(option, text, expected);
            color[i] = float(value) / 255.0f;
        }
        return {color[0], color[1], color[2], color[3]};
    }
    std::vector<float> v = splitNumbers(option, text, expected);
    if (v.size() != 3 && v.size() != 4) bad(option, text, expected);
    for (float c : v)
        if (c < 0.0f || c > 1.0f) bad(option, text, expected);
    return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f};
}

Vec3 parseVec3(const std::string& option, const std::vector<float>& values) {
    if (values.size() != 3) {
        std::string text;
        for (float v : values) text += (text.empty() ? "" : ",") + std::to_string(v);
        bad(option, text, "three numbers x,y,z");
    }
    for (float v : values)
        if (!std::isfinite(v)) bad(option, std::to_string(v), "finite numbers");
    return {values[0], values[1], values[2]};
}

void parseSize(const std::string& option, const std::string& text, std::uint32_t& width, std::uint32_t& height) {
    std::size_t x = text.find_first_of("xX");
    auto number = [&](std::string_view part, std::uint32_t& out) {
        auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
        return !part.empty() && ec == std::errc() && ptr == part.data() + part.size();
    };
    std::string_view view(text);
    if (x == std::string::npos || !number(view.substr(0, x), width) || !number(view.substr(x + 1), height))
        bad(option, text, "WIDTHxHEIGHT, e.g. 512x512");
    if (width == 0 || height == 0) bad(option, text, "a width and height of at least 1");
}

void parseIndexedVec3(const std::string& option, const std::string& text, std::uint32_t& index, Vec3& value) {
    const std::string expected = "INDEX:x,y,z (INDEX 0 = start mesh, 1 = end mesh)";
    std::size_t colon = text.find(':');
    if (colon == std::string::npos) bad(option, text, expected);
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + colon, index);
    if (colon == 0 || ec != std::errc() || ptr != text.data() + colon) bad(option, text, expected);
    std::vector<float> v = splitNumbers(option, text.substr(colon + 1), expected);
    if (v.size() != 3) bad(option, text, expected);
    value = {v[0], v[1], v[2]};
}

const std::vector<std::string> kAlignmentNames = {"none", "center", "bounds", "principal"};
const std::vector<std::string> kCorrespondenceNames = {"auto", "vertex", "index", "project", "two-way", "sphere", "volume"};
const std::vector<std::string> kNormalNames = {"auto", "recompute", "lerp"};
const std::vector<std::string> kSweepNames = {"none", "x", "y", "z", "-x", "-y", "-z"};
const std::vector<std::string> kEasingNames = {"linear", "smoothstep", "quad-in-out", "cubic-in-out", "sine-in-out"};

RenderModes parseModes(const std::string& option, const std::string& text) {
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
            throw Error(ErrorKind::Usage, "--" + option + " " + text + ": unknown mode '" + part +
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

std::string flagFor(const std::string& setting) {
    static const std::map<std::string, std::string> flags = {
        {"width", "--size"},
        {"samples", "--msaa"},
        {"modes", "--mode"},
        {"edgeWidth", "--edge-width"},
        {"edgeColor", "--edge-color"},
        {"vertexShape", "--vertex-shape"},
        {"vertexSize", "--vertex-size"},
        {"vertexColor", "--vertex-color"},
        {"baseColor", "--color"},
        {"background", "--background"},
        {"scene", "--translate/--rotate/--scale"},
        {"camera.eye", "--camera"},
        {"camera.view", "--view"},
        {"camera.fovDegrees", "--fov"},
        {"camera.orbitDegrees", "--orbit"},
        {"light.position", "--light"},
        {"light.color", "--light-color"},
        {"light.intensity", "--light-intensity"},
        {"light.ambient", "--ambient"},
        {"frames", "--frames"},
        {"keyframes", "meshes"},
        {"sweepSoftness", "--sweep-softness"},
        {"grid", "--grid"},
        {"weightMap", "--weight-map"},
        {"raster.path", "--raster"},
    };
    auto found = flags.find(setting);
    if (found != flags.end()) return found->second;
    if (setting.rfind("models[", 0) == 0) return "--model-translate/--model-rotate/--model-scale";
    return setting;
}

std::string describe(const Error& error) {
    if (error.setting().empty()) return error.what();
    return flagFor(error.setting()) + ": " + error.problem();
}

std::optional<std::uint32_t> gridValue(const std::string& text) {
    if (text == "auto") return 0u;
    if (text.empty() || text.size() > 3 || text.find_first_not_of("0123456789") != std::string::npos) return {};
    const std::uint32_t samples = std::uint32_t(std::stoul(text));
    if (samples < 16 || samples > 512) return {};
    return samples;
}

std::uint32_t parseGrid(const std::string& option, const std::string& text) {
    const std::optional<std::uint32_t> samples = gridValue(text);
    if (!samples) bad(option, text, kGridExpected);
    return *samples;
}

std::size_t parseChoice(const std::string& option, const std::string& text, const std::vector<std::string>& choices) {
    for (std::size_t i = 0; i < choices.size(); ++i)
        if (choices[i] == text) return i;
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
    bad(option, text, "one of " + list);
}

} // namespace vkmorph
