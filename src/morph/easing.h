// Easing curves: how the morph parameter moves between two keyframes. Each maps [0, 1] onto [0, 1] with
// f(0) = 0 and f(1) = 1 exactly, so keyframes are hit exactly whatever the curve.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace vkmorph {

enum class Easing { Linear, Smoothstep, QuadInOut, CubicInOut, SineInOut };

float ease(Easing easing, float t);

// "linear", "smoothstep", "quad-in-out", "cubic-in-out", "sine-in-out".
std::string_view easingName(Easing easing);
std::optional<Easing> parseEasing(std::string_view name);
// The names, comma-separated, for messages and --help.
std::string easingNames();

} // namespace vkmorph
