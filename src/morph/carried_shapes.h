// A morph through keyframes as shapes of one mesh, the first segment's: what a glTF mesh with morph targets needs.
// Each segment between keyframes of other topologies has its own shared mesh; the first one's vertices are carried
// from segment to segment (each located on the next segment's start shape, and taken to the same place on its end
// shape), so every keyframe becomes a shape of the first mesh. No device work.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/morph_segment.h"

namespace vkmorph {

struct CarriedShape {
    std::vector<glm::vec3> positions, normals; // one per vertex of segments[0].start
    // Whether it was located through later segments' shared meshes, this one's or an earlier one's.
    bool carried = false;
    // The largest distance from a vertex carried into this segment to the segment's start shape, on which it was
    // located (0 where the segment morphs the first mesh itself). Each vertex is a point of that surface, moved
    // with the segment, plus its offset from it: between its ends the segment's carried vertices lie within this
    // distance times 1 - t of what the segment draws at t.
    double carryDistance = 0.0;
};

// The end of every segment (in order) as a shape of segments[0].start. A segment whose shared mesh is the one the
// shapes are carried on (same triangles, its start where the previous end is) gives its end as it is. Throws an
// Input Error naming the segment's keyframes (`sources`, by startKey/endKey) for one that cannot carry them: a
// volumetric segment, or one whose shared mesh has no triangles to locate the vertices on.
std::vector<CarriedShape> carryShapes(const std::vector<MorphSegment>& segments, const std::vector<std::string>& sources);

} // namespace vkmorph
