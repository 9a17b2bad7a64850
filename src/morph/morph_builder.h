// From keyframe meshes and the morph settings to the segments a renderer draws: alignment, the correspondence of
// each segment, per-vertex timing and the normal mode. No device work.
#pragma once

#include <vector>

#include "core/report.h"
#include "core/settings.h"
#include "mesh/mesh.h"
#include "morph/morph_segment.h"

namespace vkmorph {

struct PreparedMorph {
    std::vector<MeshData> keyframes;  // aligned
    std::vector<MorphSegment> segments;
    std::vector<CorrespondenceReport> reports; // per segment: how its correspondence was made
    Easing easing = Easing::Linear;
};

// Validates the settings and builds the segments of the morph through `keyframes` (at least two). Throws a Usage
// Error naming the setting for a bad value and an Input Error for meshes that cannot be morphed.
// `progress`, when set, is told each segment's stages as they begin.
PreparedMorph buildMorph(std::vector<MeshData> keyframes, const MorphSettings& settings,
                         const MorphProgressFn& progress = {});

} // namespace vkmorph
