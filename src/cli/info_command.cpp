#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/morph_options.h"
#include "core/error.h"
#include "correspond/align.h"
#include "correspond/correspondence.h"
#include "correspond/fidelity.h"
#include "correspond/mesh_stats.h"
#include "mesh/mesh.h"
#include "mesh/obj_loader.h"

namespace vkmorph::cli {
namespace {

void printMesh(const Mesh& mesh, const std::vector<std::string>& warnings) {
    Bounds b = computeBounds(mesh);
    MeshStats stats = analyse(mesh);
    std::printf("%s\n", mesh.source.c_str());
    std::printf("  vertices   %zu\n  triangles  %zu\n  edges      %zu\n", mesh.vertexCount(),
                mesh.triangleCount(), mesh.edges.size());
    if (!mesh.points.empty()) std::printf("  points     %zu\n", mesh.points.size());
    std::printf("  normals    %s\n", mesh.normalsFromFile ? "from the file" : "computed (area-weighted)");
    std::printf("  texcoords  %s\n  colors     %s\n", mesh.texcoords.empty() ? "no" : "yes",
                mesh.colors.empty() ? "no" : "yes");
    std::printf("  bounds     (%g, %g, %g) .. (%g, %g, %g), diagonal %g\n", b.min.x, b.min.y, b.min.z, b.max.x,
                b.max.y, b.max.z, b.diagonal());
    std::printf("  components %zu\n  boundary edges %zu, non-manifold edges %zu, non-manifold vertices %zu\n",
                stats.components, stats.boundaryEdges, stats.nonManifoldEdges, stats.nonManifoldVertices);
    std::printf("  degenerate faces %zu, loose vertices %zu\n", stats.degenerateFaces, stats.looseVertices);
    std::printf("  Euler characteristic %ld, genus %s\n", stats.eulerCharacteristic,
                stats.genus ? std::to_string(*stats.genus).c_str()
                            : "undefined (not a closed, consistently wound manifold)");
    for (const std::string& w : warnings) std::printf("  warning    %s\n", w.c_str());
}

int info(const RenderJob& job) {
    std::vector<Mesh> meshes;
    for (const std::string& file : job.meshes) {
        std::vector<std::string> warnings;
        meshes.push_back(loadObj(file, &warnings));
        printMesh(meshes.back(), warnings);
    }
    if (meshes.size() < 2) return 0;
    auto method = parseMethod(job.correspondence);
    auto alignment = parseAlignment(job.align);
    if (!method || !alignment) throw Error(ErrorKind::Usage, "--correspondence or --align: unknown name");
    std::size_t segments = job.loop ? meshes.size() : meshes.size() - 1;
    for (std::size_t s = 0; s < segments; ++s) {
        Mesh a = meshes[s], b = meshes[(s + 1) % meshes.size()];
        align(a, b, *alignment);
        MorphTopology topology = buildCorrespondence(a, b, *method);
        Fidelity fidelity = measureFidelity(topology, a, b);
        std::printf("%s -> %s (%s alignment)\n  correspondence  %s\n  shared mesh     %zu vertices, %zu triangles\n"
                    "  fidelity        t=0: %.3f %%, t=1: %.3f %% of the bounding-box diagonal (symmetric "
                    "Hausdorff)\n  preprocessing   %.0f ms\n",
                    a.source.c_str(), b.source.c_str(), std::string(alignmentName(*alignment)).c_str(),
                    topology.method.c_str(), topology.start.vertexCount(), topology.start.triangleCount(),
                    100.0 * fidelity.start, 100.0 * fidelity.end, topology.seconds * 1000.0);
    }
    return 0;
}

} // namespace

void addInfoCommand(CLI::App& app, Action& run) {
    CLI::App* cmd = app.add_subcommand(
        "info", "Describe meshes (counts, bounds, components, boundaries, genus) and, for two or more, the "
                "correspondence a morph between them would use and its measured fidelity");
    auto job = std::make_shared<RenderJob>();
    cmd->add_option("meshes", job->meshes, "OBJ files")->required();
    addMorphOptions(*cmd, *job);
    cmd->callback([&run, job] { run = [job] { return info(*job); }; });
}

} // namespace vkmorph::cli
