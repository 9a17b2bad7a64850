// The options that shape a morph (as opposed to how it looks): plain values, as on the command line.
#pragma once

#include <string>

namespace vkmorph {

// The options that shape the morph itself (not how it looks); names as on the command line.
struct MorphSetup {
    std::string align = "bounds";          // none, center, bounds
    std::string correspondence = "auto";   // auto, sphere, two-way, project, index
    std::string normals = "auto";          // auto, recompute, lerp
    std::string sweep = "none";            // none, x, y, z, -x, -y, -z
    float sweepSoftness = 0.3f;
    std::string weightMap;                 // a file of per-vertex values, or empty
    std::string easing = "linear";
    bool loop = false;
};

} // namespace vkmorph
