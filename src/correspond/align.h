// Putting two meshes in a common frame before a morph, so that closest points mean something and the morph does
// not fly across the scene or shrink by a factor of a hundred (the test meshes come in units from 1 to 1,000).
#pragma once

#include <optional>
#include <string_view>

#include "mesh/mesh.h"

namespace vkmorph {

enum class Alignment {
    None,   // as given
    Center, // both bounding-box centres moved to the origin
    Bounds, // centred, and b scaled uniformly so that its bounding-box diagonal equals a's (the default)
};

// "none", "center", "bounds".
std::string_view alignmentName(Alignment alignment);
std::optional<Alignment> parseAlignment(std::string_view name);

// Aligns a and b in place by moving (and for Bounds scaling) their positions. Normals need no change: a uniform
// scale and a translation leave them as they are. A mesh with a zero diagonal (one point) is centred, not scaled.
void align(Mesh& a, Mesh& b, Alignment alignment = Alignment::Bounds);

} // namespace vkmorph
