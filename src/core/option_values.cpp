#include "core/option_values.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/error.h"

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

} // namespace

glm::vec4 parseColor(const std::string& option, const std::string& text) {
    const std::string expected = "a colour: #rrggbb, #rrggbbaa, r,g,b[,a] in 0..1, or transparent";
    if (text == "transparent") return glm::vec4(0.0f);
    if (!text.empty() && text[0] == '#') {
        if (text.size() != 7 && text.size() != 9) bad(option, text, expected);
        glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
        for (std::size_t i = 0; i * 2 + 1 < text.size(); ++i) {
            unsigned value = 0;
            auto [ptr, ec] = std::from_chars(text.data() + 1 + 2 * i, text.data() + 3 + 2 * i, value, 16);
            if (ec != std::errc() || ptr != text.data() + 3 + 2 * i) bad(option, text, expected);
            color[int(i)] = float(value) / 255.0f;
        }
        return color;
    }
    std::vector<float> v = splitNumbers(option, text, expected);
    if (v.size() != 3 && v.size() != 4) bad(option, text, expected);
    for (float c : v)
        if (c < 0.0f || c > 1.0f) bad(option, text, expected);
    return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f};
}

glm::vec3 parseVec3(const std::string& option, const std::vector<float>& values) {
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

void parseIndexedVec3(const std::string& option, const std::string& text, std::uint32_t& index, glm::vec3& value) {
    const std::string expected = "INDEX:x,y,z (INDEX 0 = start mesh, 1 = end mesh)";
    std::size_t colon = text.find(':');
    if (colon == std::string::npos) bad(option, text, expected);
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + colon, index);
    if (colon == 0 || ec != std::errc() || ptr != text.data() + colon) bad(option, text, expected);
    std::vector<float> v = splitNumbers(option, text.substr(colon + 1), expected);
    if (v.size() != 3) bad(option, text, expected);
    value = {v[0], v[1], v[2]};
}

std::size_t parseChoice(const std::string& option, const std::string& text, const std::vector<std::string>& choices) {
    for (std::size_t i = 0; i < choices.size(); ++i)
        if (choices[i] == text) return i;
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
    bad(option, text, "one of " + list);
}

} // namespace vkmorph
