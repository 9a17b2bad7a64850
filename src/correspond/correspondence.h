// Morphing between any two meshes: the pair of vertex arrays and the one shared triangle list that the GPU morph
// pass interpolates, built once per morph on the CPU.
//
// The method for different topologies is a two-way closest-point projection (see projection.h for why that one):
// A's triangles are drawn with A's vertices going to their closest points on B, and B's triangles with B's
// vertices coming from their closest points on A, both refined until they lie on the surface they were projected
// onto. So at t=0 the shape is A (plus B's triangles lying on A) and at t=1 it is B (plus A's lying on B).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/report.h"
#include "core/settings.h"
#include "correspond/volume_field.h"
#include "mesh/mesh.h"

namespace vkmorph {

// "auto", "index", "project", "two-way", "sphere", "volume": for reports.
std::string_view methodName(CorrespondenceMethod method);

// Told the stage a build has reached and the share of its work done before it (0..1), for a status line.
using CorrespondenceStage = std::function<void(std::string_view stage, double done)>;

// What the GPU interpolates.
struct MorphTopology {
    MeshData start;         // positions and normals at t=0; triangles (and edges) are the shared list
    MeshData end;           // positions and normals at t=1, same vertex count, the same triangles and edges
    // Volume only: both fields. start and end are then the two meshes as they are (each its own topology), drawn
    // at t = 0 and t = 1; the frames between draw the fields' blended surface.
    std::shared_ptr<const VolumeField> volume;
    CorrespondenceMethod method = CorrespondenceMethod::VertexByVertex; // the method used (never Auto)
    std::string description;  // what was done, in words, for `vkmorph info`
    std::string sphereRefusal; // why the sphere map was not used, where Auto fell back to Volume
    std::size_t tornEdges = 0;    // edges cut open at one end where the map or projection jumps
    std::size_t edgesLeftOff = 0; // edges left off the surface at the refinement limit
    double seconds = 0; // how long building it took
    // Volume only: the grid along the longest axis and how it came (see CorrespondenceReport::volumeGrid).
    std::uint32_t grid = 0;
    bool gridAutomatic = false, gridSteppedUp = false, gridMet = false;
    std::optional<double> fieldStart, fieldEnd; // what the automatic grid measured (closed inputs that missed)
    std::string gridReason;

    CorrespondenceReport report() const;
};

// Builds the morph from a to b (as given: align them first, see align.h). Texture coordinates and colours are
// carried at an end when that end's mesh has them. Throws an Input Error naming the mesh when a method that needs
// triangles meets a mesh without any, or when a mesh has no vertices at all.
//
// Index: the shared mesh is A (its vertices, triangles, edges); end vertex i is B's vertex i % nB, so a longer B
// is truncated and a shorter one repeated cyclically. Visibly wrong unless the meshes correspond by index.
// Auto: same vertex count and same triangles gives the two meshes unchanged ("vertex by vertex"); else Sphere
// when both meshes can be made closed genus-0 manifolds (a continuous map: no cracks between the ends), else
// Volume (closed in every frame whatever the topologies), whose sphereRefusal then says why not
// ("teapot.obj: 4 pieces"). Sphere or VertexByVertex asked for by name and impossible is an Input Error with the
// reason. `grid`: the volume's samples along its longest axis (see MorphSettings::grid), 0 (kAutoVolumeGrid) for
// the one chooseVolumeGrid chooses by its default rule.
MorphTopology buildCorrespondence(const MeshData& a, const MeshData& b, CorrespondenceMethod method = CorrespondenceMethod::Auto,
                                  std::uint32_t grid = kAutoVolumeGrid, const CorrespondenceStage& stage = {});

// The morph's shape at t, on the CPU: the straight blend of start and end, or for a volume the input at an end and
// the fields' surface (polygonise) between them.
MeshData shapeAt(const MorphTopology& topology, float t);

} // namespace vkmorph
