#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/morph_options.h"
#include "cli/report_page.h"

namespace vkmorph::cli {
namespace {

int info(const RenderJob& job) {
    MorphSettings settings = toMorphSettings(job);
    std::vector<Mesh> meshes;
    for (const std::string& file : job.meshes) {
        meshes.push_back(Mesh::load(file));
        std::fputs(meshText(meshes.back().info()).c_str(), stdout);
    }
    if (meshes.size() < 2) return 0;
    // Each pair on its own, as the morph through all of them would build it.
    std::size_t segments = job.loop ? meshes.size() : meshes.size() - 1;
    for (std::size_t s = 0; s < segments; ++s) {
        const Mesh& a = meshes[s];
        const Mesh& b = meshes[(s + 1) % meshes.size()];
        MorphSettings pair = settings;
        pair.loop = false;
        Morph morph({a, b}, pair);
        const CorrespondenceReport& r = morph.report(0);
        Fidelity fidelity = morph.fidelity(0);
        if (r.method == CorrespondenceMethod::Volume) {
            // The ends are the inputs; what can differ is the fields' surface in the frames next to them.
            std::printf("%s -> %s (%s alignment)\n  correspondence  %s\n  grid            %s\n"
                        "  fidelity        the fields' surface at t=0: %.3f %%, t=1: %.3f %% of the bounding-box "
                        "diagonal (symmetric Hausdorff; the ends themselves are exact)\n"
                        "  blend           t=0.5 encloses %.1f %% of the mean volume of the fields' ends\n"
                        "  preprocessing   %.0f ms\n",
                        a.source().c_str(), b.source().c_str(), job.align.c_str(), r.description.c_str(),
                        r.volumeGridReason.c_str(), 100.0 * fidelity.start, 100.0 * fidelity.end, 100.0 * fidelity.middleVolume,
                        r.seconds * 1000.0);
            continue;
        }
        std::printf("%s -> %s (%s alignment)\n  correspondence  %s\n  shared mesh     %zu vertices, %zu triangles\n"
                    "  fidelity        t=0: %.3f %%, t=1: %.3f %% of the bounding-box diagonal (symmetric "
                    "Hausdorff)\n  preprocessing   %.0f ms\n",
                    a.source().c_str(), b.source().c_str(), job.align.c_str(), r.description.c_str(), r.vertices,
                    r.triangles, 100.0 * fidelity.start, 100.0 * fidelity.end, r.seconds * 1000.0);
    }
    return 0;
}

} // namespace

void addInfoCommand(CLI::App& app, Action& run) {
    CLI::App* cmd = app.add_subcommand(
        "info", "Describe meshes (counts, bounds, components, boundaries, genus) and, for two or more, the "
                "correspondence a morph between them would use and its measured fidelity");
    auto job = std::make_shared<RenderJob>();
    cmd->add_option("meshes", job->meshes, "Mesh files (OBJ, PLY, STL, OFF, glTF)")->required();
    addMorphOptions(*cmd, *job);
    cmd->callback([&run, job] { run = [job] { return info(*job); }; });
}

} // namespace vkmorph::cli
