// Putting two meshes in a common frame before a morph, so that closest points mean something and the morph does
// not fly across the scene or shrink by a factor of a hundred (the test meshes come in units from 1 to 1,000).
#pragma once

#include <string_view>

#include "core/settings.h"
#include "mesh/mesh.h"

namespace vkmorph {

// "none", "center", "bounds", "principal": for reports.
std::string_view alignmentName(Alignment alignment);

// Aligns a and b in place by moving (and for Bounds scaling) their positions. Normals need no change: a uniform
// scale and a translation leave them as they are. A mesh with a zero diagonal (one point) is centred, not scaled.
// Principal also turns b (its normals with it) and centres both on their surface centroids; a mesh without
// surface area is aligned by its bounds instead.
void align(MeshData& a, MeshData& b, Alignment alignment = Alignment::Bounds);

} // namespace vkmorph
