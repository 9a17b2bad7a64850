// Reports, not tests: for every ordered pair of meshes in a folder, what the correspondence does, as Markdown tables.
//
//     vkmorph_pair_tables fidelity DIR [METHOD]   shared mesh size, Hausdorff at both ends, torn edges, build time
//     vkmorph_pair_tables cracks DIR [START]      open edges at t = 0.25 / 0.5 / 0.75 (welded) with auto and two-way
//     vkmorph_pair_tables surface DIR             auto's method, Hausdorff at both ends, open edges between the ends
//                                                 against the inputs' own, shared triangles, build time
//     vkmorph_pair_tables frames DIR [N]          the volumetric morph over N frames (default 12): the pieces of
//                                                 each frame between the ends, how far each end's fields' surface
//                                                 is from the frame next to it, the largest step between two
//                                                 frames, the volume at t = 0.5
//
// DIR holds the meshes (*.obj; e.g. ../shared/models/real), or is a comma-separated list of such folders and .obj
// files; METHOD is auto, sphere, two-way, project or index.
// The figures in docs/morphing.md come from these; the goals they report on are asserted by the test suite.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "correspond/align.h"
#include "correspond/correspondence.h"
#include "correspond/fidelity.h"
#include "correspond/mesh_stats.h"
#include "correspond/volume_field.h"
#include "mesh/obj_loader.h"

namespace fs = std::filesystem;
using namespace vkmorph;

namespace {

std::size_t openEdgesAt(const MorphTopology& m, float t) {
    return weldedOpenEdges(shapeAt(m, t));
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 3 || (std::strcmp(argv[1], "fidelity") != 0 && std::strcmp(argv[1], "cracks") != 0 &&
                     std::strcmp(argv[1], "surface") != 0 && std::strcmp(argv[1], "frames") != 0)) {
        std::fprintf(stderr,
                     "usage: vkmorph_pair_tables fidelity|cracks|surface|frames DIR[,DIR|FILE...] [METHOD|START|N]\n");
        return 2;
    }
    const bool cracks = std::strcmp(argv[1], "cracks") == 0, surface = std::strcmp(argv[1], "surface") == 0;
    const bool frames = std::strcmp(argv[1], "frames") == 0;
    std::vector<std::pair<std::string, MeshData>> meshes;
    std::vector<fs::path> files;
    const std::string list = argv[2];
    for (std::size_t from = 0; from <= list.size();) {
        const std::size_t comma = std::min(list.find(',', from), list.size());
        const fs::path path = list.substr(from, comma - from);
        from = comma + 1;
        if (!fs::is_directory(path)) {
            files.push_back(path);
            continue;
        }
        for (const auto& entry : fs::directory_iterator(path))
            if (entry.path().extension() == ".obj") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end(), [](const fs::path& x, const fs::path& y) { return x.stem() < y.stem(); });
    for (const fs::path& f : files) meshes.emplace_back(f.stem().string(), loadObj(f));
    auto method = CorrespondenceMethod::Auto;
    const char* start = nullptr;
    const int frameCount = frames && argc > 3 ? std::max(3, std::atoi(argv[3])) : 12;
    if (frames) {
        method = CorrespondenceMethod::Volume;
    } else if (argc > 3 && !cracks) {
        for (auto m : {CorrespondenceMethod::Sphere, CorrespondenceMethod::TwoWay, CorrespondenceMethod::Project,
                       CorrespondenceMethod::Index})
            if (methodName(m) == argv[3]) method = m;
    } else if (argc > 3) {
        start = argv[3];
    }
    if (frames) {
        std::printf("%d frames; pieces of the fields' surface at t = 0, each frame between, t = 1; from each end's "
                    "fields' surface to the frame next to it (directed Hausdorff, %% of the diagonal); volume at "
                    "t = 0.5 against the mean of the ends'; the largest symmetric Hausdorff distance between two "
                    "frames in a row (k: between frames k and k + 1).\n\n| A → B | pieces | t = 0 → next | "
                    "t = 1 → previous | largest step (k) | volume at ½ |\n|---|---|---:|---:|---:|---:|\n",
                    frameCount);
    } else if (surface) {
        std::printf("| A → B | method | t = 0 | t = 1 | open edges at t = 0.25 / 0.5 / 0.75 | the inputs' own | "
                    "shared triangles | build ms |\n|---|---|---:|---:|---:|---:|---:|---:|\n");
    } else if (cracks) {
        std::printf("| start | end | method | open edges t=0.25/0.5/0.75 | two-way open edges t=0.5 | t=0 | t=1 | "
                    "vertices | build ms |\n|---|---|---|---:|---:|---:|---:|---:|---:|\n");
    } else {
        std::printf("Method: %s; aligned by bounds; Hausdorff distance as %% of the bounding-box diagonal.\n\n"
                    "| start | end | vertices | triangles | t=0 | t=1 | torn edges | build ms |\n"
                    "|---|---|---:|---:|---:|---:|---:|---:|\n",
                    std::string(methodName(method)).c_str());
    }
    for (const auto& [an, ma] : meshes)
        for (const auto& [bn, mb] : meshes) {
            if ((cracks || surface || frames) && (an == bn || (start && an != start))) continue;
            MeshData a = ma, b = mb;
            align(a, b);
            // Grid 128, the automatic grid's start, as the tables in docs/morphing.md were measured.
            const MorphTopology m = buildCorrespondence(a, b, method, kDefaultVolumeGrid);
            if (frames) {
                const float step = 1.0f / float(frameCount - 1);
                std::vector<MeshData> shapes;
                std::string pieces;
                for (int k = 0; k < frameCount; ++k) {
                    shapes.push_back(polygonise(*m.volume, k + 1 == frameCount ? 1.0f : float(k) * step));
                    pieces += (k ? " " : "") + std::to_string(analyse(shapes.back()).components);
                }
                const MeshData &s0 = shapes.front(), &s1 = shapes.back();
                const double diagonal = merge(computeBounds(s0), computeBounds(s1)).diagonal();
                const double spacing = fidelitySpacing * diagonal;
                const double next = directedHausdorff(s0, shapes[1], spacing) / diagonal;
                const double previous = directedHausdorff(s1, shapes[shapes.size() - 2], spacing) / diagonal;
                double largest = 0.0;
                int where = 0;
                for (int k = 0; k + 1 < frameCount; ++k) {
                    const double d = hausdorff(shapes[k], shapes[k + 1], spacing) / diagonal;
                    if (d > largest) largest = d, where = k;
                }
                const double ends = 0.5 * (enclosedVolume(s0) + enclosedVolume(s1));
                std::printf("| %s → %s | %s | %.2f %% | %.2f %% | %.2f %% (%d) | %.1f %% |\n", an.c_str(), bn.c_str(),
                            pieces.c_str(), 100 * next, 100 * previous, 100 * largest, where,
                            100 * enclosedVolume(polygonise(*m.volume, 0.5f)) / ends);
                std::fflush(stdout);
                continue;
            }
            const Fidelity f = measureFidelity(m, a, b);
            if (surface) {
                std::printf("| %s → %s | %s | %.3f %% | %.3f %% | %zu / %zu / %zu | %zu / %zu | %zu | %.0f |\n",
                            an.c_str(), bn.c_str(), std::string(methodName(m.method)).c_str(), 100 * f.start,
                            100 * f.end, openEdgesAt(m, 0.25f), openEdgesAt(m, 0.5f), openEdgesAt(m, 0.75f),
                            weldedOpenEdges(ma), weldedOpenEdges(mb), m.start.triangleCount(), 1000 * m.seconds);
            } else if (cracks) {
                const MorphTopology two = buildCorrespondence(a, b, CorrespondenceMethod::TwoWay);
                std::printf("| %s | %s | %s | %zu / %zu / %zu | %zu | %.3f %% | %.3f %% | %zu | %.0f |\n", an.c_str(),
                            bn.c_str(), std::string(methodName(m.method)).c_str(), openEdgesAt(m, 0.25f),
                            openEdgesAt(m, 0.5f), openEdgesAt(m, 0.75f), openEdgesAt(two, 0.5f), 100 * f.start,
                            100 * f.end, m.start.vertexCount(), 1000 * m.seconds);
            } else {
                std::printf("| %s | %s | %zu | %zu | %.3f %% | %.3f %% | %zu | %.0f |\n", an.c_str(), bn.c_str(),
                            m.start.vertexCount(), m.start.triangleCount(), 100.0 * f.start, 100.0 * f.end,
                            m.tornEdges, m.seconds * 1000.0);
            }
            std::fflush(stdout);
        }
    return 0;
}
