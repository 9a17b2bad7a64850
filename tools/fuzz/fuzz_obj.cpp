// libFuzzer target for the OBJ path: bytes -> vkmorph::parseObj -> the checks every loaded mesh must pass -> a
// correspondence with a small mesh of different topology, both ways (only for small meshes, and with the
// refinement cut short: the default refines a cube against a cube to 3,500 vertices in 0.2 s, 2 s instrumented,
// which would leave the fuzzer a handful of inputs a second).
//
// A bug is: anything but a vkmorph::Error escaping, an error that does not name the source, a mesh that breaks
// the MeshData invariants (mesh/mesh.h), a sanitizer report, a hang (-timeout) or a blow-up in memory (-rss_limit_mb).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "correspond/correspondence.h"
#include "correspond/projection.h"
#include "mesh/demo_shapes.h"
#include "mesh/mesh.h"
#include "mesh/obj_loader.h"
#include "fuzz_mesh_checks.h"

namespace {

constexpr const char* kSource = "fuzz.obj";
// Correspondence builds a BVH and refines the shared mesh: cheap for this size, slow for large meshes.
constexpr std::size_t kCorrespondMaxVertices = 64;
constexpr std::size_t kCorrespondMaxTriangles = 128;

void checkTopology(const vkmorph::MorphTopology& topology) {
    if (topology.start.vertexCount() != topology.end.vertexCount()) bug("correspondence: ends differ in size");
    if (topology.start.triangles != topology.end.triangles) bug("correspondence: ends differ in triangles");
    checkMesh(topology.start, false);
    checkMesh(topology.end, false);
}

void correspond(const vkmorph::MeshData& a, const vkmorph::MeshData& b) {
    vkmorph::ProjectionOptions quick;
    quick.tolerance = 0.05;
    quick.spacing = 0.1;
    quick.maxPasses = 2;
    quick.maxVertices = 512;
    // A mesh a method cannot handle (no triangles, say) is an Input error, and that is fine.
    try {
        checkTopology(vkmorph::buildProjection(a, b, quick));
    } catch (const vkmorph::Error&) {
    }
    try {
        checkTopology(vkmorph::buildCorrespondence(a, b, vkmorph::CorrespondenceMethod::Index));
    } catch (const vkmorph::Error&) {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    vkmorph::MeshData mesh;
    try {
        mesh = vkmorph::parseObj(bytes, kSource);
    } catch (const vkmorph::Error& e) {
        if (!std::string_view(e.what()).starts_with(kSource)) {
            std::fprintf(stderr, "fuzz_obj: error without the source name: %s\n", e.what());
            std::abort();
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz_obj: not a vkmorph::Error: %s\n", e.what());
        std::abort();
    }
    checkMesh(mesh, true);

    if (!mesh.triangles.empty() && mesh.vertexCount() <= kCorrespondMaxVertices &&
        mesh.triangleCount() <= kCorrespondMaxTriangles) {
        static const vkmorph::MeshData cube = vkmorph::demoCube(1); // 8 vertices, 12 triangles
        correspond(mesh, cube);
        correspond(cube, mesh);
    }
    return 0;
}
