#include "correspond/correspondence.h"

#include <chrono>
#include <exception>
#include <new>

#include "core/error.h"
#include "correspond/projection.h"
#include "correspond/volume_grid.h"

namespace vkmorph {

namespace {

// The coursework program's mode: A's mesh, with B's vertex list repeated cyclically or cut to A's length.
MorphTopology byIndex(const MeshData& a, const MeshData& b) {
    MorphTopology out;
    out.start = a;
    out.end.source = b.source;
    out.end.normalsFromFile = b.normalsFromFile;
    const std::size_t na = a.vertexCount(), nb = b.vertexCount();
    const bool uv = !b.texcoords.empty(), rgb = !b.colors.empty();
    for (std::size_t i = 0; i < na; ++i) {
        out.end.positions.push_back(b.positions[i % nb]);
        out.end.normals.push_back(b.normals[i % nb]);
        if (uv) out.end.texcoords.push_back(b.texcoords[i % nb]);
        if (rgb) out.end.colors.push_back(b.colors[i % nb]);
    }
    out.end.triangles = a.triangles;
    out.end.edges = a.edges;
    out.end.points = a.points;
    out.method = CorrespondenceMethod::Index;
    out.description = na == nb ? "by vertex index (same vertex count, different triangles: A's triangles)"
                 : na < nb ? "by vertex index: the end's last " + std::to_string(nb - na) + " vertices dropped"
                           : "by vertex index: the end's vertices repeated cyclically to " + std::to_string(na);
    return out;
}

// Both meshes as they are at the ends, the fields' surface between them, on `grid` or (kAutoVolumeGrid) the grid
// chooseVolumeGrid chooses.
MorphTopology volumeMorph(const MeshData& a, const MeshData& b, std::uint32_t grid, const std::string& whyNotSphere,
                          const std::function<void(std::string_view)>& stage) {
    MorphTopology out;
    std::shared_ptr<VolumeField> field;
    if (grid == kAutoVolumeGrid) {
        VolumeGridChoice choice = chooseVolumeGrid(a, b, {}, [&stage](std::uint32_t g) {
            if (g != kDefaultVolumeGrid) stage("volume: a finer grid, " + std::to_string(g));
        });
        field = std::make_shared<VolumeField>(std::move(choice.field));
        out.grid = choice.grid;
        out.gridAutomatic = true;
        out.gridSteppedUp = choice.grid != kDefaultVolumeGrid;
        out.gridMet = choice.met;
        out.fieldStart = choice.start;
        out.fieldEnd = choice.end;
        out.gridReason = std::move(choice.reason);
    } else {
        field = std::make_shared<VolumeField>(buildVolumeField(a, b, grid));
        out.grid = grid;
        out.gridReason = std::to_string(grid) + ", as asked";
    }
    out.description = "volume: signed distance fields on a " + std::to_string(field->nx) + " x " +
                      std::to_string(field->ny) + " x " + std::to_string(field->nz) +
                      " grid, blended and polygonised per frame; the inputs themselves at the ends";
    if (!whyNotSphere.empty()) out.description += " (no sphere map: " + whyNotSphere + ")";
    out.sphereRefusal = whyNotSphere;
    out.volume = std::move(field);
    out.start = a;
    out.end = b;
    out.method = CorrespondenceMethod::Volume;
    return out;
}

} // namespace

std::string_view methodName(CorrespondenceMethod method) {
    switch (method) {
    case CorrespondenceMethod::Auto: return "auto";
    case CorrespondenceMethod::VertexByVertex: return "vertex";
    case CorrespondenceMethod::Index: return "index";
    case CorrespondenceMethod::Project: return "project";
    case CorrespondenceMethod::TwoWay: return "two-way";
    case CorrespondenceMethod::Sphere: return "sphere";
    case CorrespondenceMethod::Volume: return "volume";
    }
    return "?";
}

CorrespondenceReport MorphTopology::report() const {
    return {.method = method,
            .description = description,
            .sphereRefusal = sphereRefusal,
            .vertices = start.vertexCount(),
            .triangles = start.triangleCount(),
            .tornEdges = tornEdges,
            .edgesLeftOff = edgesLeftOff,
            .seconds = seconds,
            .volumeGridX = volume ? volume->nx : 0,
            .volumeGridY = volume ? volume->ny : 0,
            .volumeGridZ = volume ? volume->nz : 0,
            .volumeGrid = grid,
            .volumeGridAutomatic = gridAutomatic,
            .volumeGridSteppedUp = gridSteppedUp,
            .volumeGridMet = gridMet,
            .volumeFieldStart = fieldStart,
            .volumeFieldEnd = fieldEnd,
            .volumeGridReason = gridReason};
}

MorphTopology buildCorrespondence(const MeshData& a, const MeshData& b, CorrespondenceMethod method,
                                  std::uint32_t grid, const CorrespondenceStage& stage) {
    auto reached = [&stage](std::string_view what, double done) {
        if (stage) stage(what, done);
    };
    const auto started = std::chrono::steady_clock::now();
    for (const MeshData* mesh : {&a, &b}) {
        if (mesh->positions.empty()) throw inputError(mesh->source, 0, "has no vertices: there is nothing to morph");
        if (mesh->normals.size() != mesh->positions.size())
            throw inputError(mesh->source, 0, "does not have one normal per vertex");
    }

    MorphTopology out;
    if (method == CorrespondenceMethod::VertexByVertex && !sameTopology(a, b))
        throw inputError(b.source, 0, "does not have the vertices and triangles of " + a.source +
                                          ": it cannot morph vertex by vertex");
    if ((method == CorrespondenceMethod::Auto || method == CorrespondenceMethod::VertexByVertex) &&
        sameTopology(a, b)) {
        out.start = a;
        out.end = b;
        // The same polygons, split differently by their shapes: one topology, A's triangles.
        if (out.end.triangles != a.triangles) out.end.triangles = a.triangles;
        out.method = CorrespondenceMethod::VertexByVertex;
        out.description = "same topology, vertex by vertex";
    } else if (method == CorrespondenceMethod::Index) {
        out = byIndex(a, b);
    } else if (method == CorrespondenceMethod::Volume) {
        reached("volume", 0.0);
        out = volumeMorph(a, b, grid, "", [&reached](std::string_view what) { reached(what, 0.0); });
    } else if (method == CorrespondenceMethod::Auto || method == CorrespondenceMethod::Sphere) {
        for (const MeshData* mesh : {&a, &b})
            if (mesh->triangles.empty())
                throw inputError(mesh->source, 0,
                                 "has no faces: morphing between meshes of different topology needs triangles on both");
        std::string whyNot;
        std::optional<MorphTopology> sphere;
        reached("sphere map", 0.0);
        try {
            ProjectionOptions options;
            options.stage = stage;
            sphere = buildSphereMorph(a, b, options, &whyNot);
        } catch (const std::bad_alloc&) {
            throw;
        } catch (const std::exception& e) { // a bug in the parameterisation must not lose the morph
            whyNot = std::string("the parameterisation failed (") + e.what() + ")";
        }
        if (sphere) {
            sphere->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            return std::move(*sphere);
        }
        // Asked for by name, a method that cannot be used is an error, not a silent fallback.
        if (method == CorrespondenceMethod::Sphere)
            throw Error(ErrorKind::Input, a.source + " -> " + b.source + ": the sphere map cannot be used (" +
                                              whyNot + "); the auto method would use the volume");
        reached("volume", 0.1);
        out = volumeMorph(a, b, grid, whyNot, [&reached](std::string_view what) { reached(what, 0.1); });
    } else {
        ProjectionOptions options;
        options.twoWay = method != CorrespondenceMethod::Project;
        reached(options.twoWay ? "two-way projection" : "projection", 0.0);
        return buildProjection(a, b, options); // times itself
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return out;
}

MeshData shapeAt(const MorphTopology& topology, float t) {
    if (topology.volume) return t <= 0.0f ? topology.start : t >= 1.0f ? topology.end : polygonise(*topology.volume, t);
    MeshData shape = topology.start;
    for (std::size_t v = 0; v < shape.vertexCount(); ++v)
        shape.positions[v] = (1.0f - t) * topology.start.positions[v] + t * topology.end.positions[v];
    return shape;
}

} // namespace vkmorph
