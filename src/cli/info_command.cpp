#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "mesh/mesh.h"
#include "mesh/obj_loader.h"

namespace vkmorph::cli {
namespace {

void printMesh(const Mesh& mesh, const std::vector<std::string>& warnings) {
    Bounds b = computeBounds(mesh);
    std::printf("%s\n", mesh.source.c_str());
    std::printf("  vertices   %zu\n  triangles  %zu\n  edges      %zu\n", mesh.vertexCount(),
                mesh.triangleCount(), mesh.edges.size());
    if (!mesh.points.empty()) std::printf("  points     %zu\n", mesh.points.size());
    std::printf("  normals    %s\n", mesh.normalsFromFile ? "from the file" : "computed (area-weighted)");
    std::printf("  texcoords  %s\n  colors     %s\n", mesh.texcoords.empty() ? "no" : "yes",
                mesh.colors.empty() ? "no" : "yes");
    std::printf("  bounds     (%g, %g, %g) .. (%g, %g, %g), diagonal %g\n", b.min.x, b.min.y, b.min.z, b.max.x,
                b.max.y, b.max.z, b.diagonal());
    for (const std::string& w : warnings) std::printf("  warning    %s\n", w.c_str());
}

} // namespace

void addInfoCommand(CLI::App& app, Action& run) {
    CLI::App* cmd = app.add_subcommand("info", "Load meshes and describe them (counts, bounds, normals, morphability)");
    auto files = std::make_shared<std::vector<std::string>>();
    cmd->add_option("meshes", *files, "OBJ files")->required();
    cmd->callback([&run, files] {
        run = [files] {
            std::vector<Mesh> meshes;
            for (const std::string& file : *files) {
                std::vector<std::string> warnings;
                meshes.push_back(loadObj(file, &warnings));
                printMesh(meshes.back(), warnings);
            }
            for (std::size_t i = 1; i < meshes.size(); ++i) {
                bool same = sameTopology(meshes[0], meshes[i]);
                std::printf("%s -> %s: %s\n", meshes[0].source.c_str(), meshes[i].source.c_str(),
                            same ? "same topology, morphs vertex by vertex"
                                 : "different topology (correspondence between them is not supported yet)");
            }
            return 0;
        };
    });
}

} // namespace vkmorph::cli
