#include "correspond/volume_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace vkmorph {

namespace {

// A fraction as the reports print it: "0.531 %".
std::string gridPercent(double fraction) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f %%", 100.0 * fraction);
    return text;
}

// A keyframe by its file name, or by its place when it has none.
std::string gridMeshName(const MeshData& mesh, const char* fallback) {
    const std::string name = std::filesystem::path(mesh.source).filename().string();
    return name.empty() ? fallback : name;
}

// The larger of the ends that missed (0 when neither did).
double worstEnd(const VolumeGridChoice& c) { return std::max(c.start.value_or(0.0), c.end.value_or(0.0)); }

// The ends that miss the goal: "horse_quad.obj 0.531 %", "a.obj 0.6 %, b.obj 0.7 %", "a.obj 0.6 % and 0.7 %".
std::string missedText(const VolumeGridChoice& c, const MeshData& a, const MeshData& b) {
    const bool startMissed = c.start.has_value(), endMissed = c.end.has_value();
    const std::string nameA = gridMeshName(a, "the start mesh"), nameB = gridMeshName(b, "the end mesh");
    if (startMissed && endMissed)
        return nameA + " " + gridPercent(*c.start) + (nameA == nameB ? " and " : ", " + nameB + " ") +
               gridPercent(*c.end);
    return startMissed ? nameA + " " + gridPercent(*c.start) : nameB + " " + gridPercent(*c.end);
}

} // namespace

VolumeGridChoice chooseVolumeGrid(const MeshData& a, const MeshData& b, const VolumeGridRule& rule,
                                  const std::function<void(std::uint32_t grid)>& building) {
    const bool closedA = isClosedSurface(a), closedB = isClosedSurface(b);
    std::vector<std::uint32_t> grids{rule.start};
    grids.insert(grids.end(), rule.steps.begin(), rule.steps.end());
    char goal[32];
    std::snprintf(goal, sizeof goal, "%g %%", 100.0 * rule.goal);
    // Two distances closer than the measure resolves are the same: the coarser grid is then the better buy.
    const double resolution = rule.spacing / std::sqrt(3.0);

    std::optional<VolumeGridChoice> best;
    std::vector<std::uint32_t> tried;
    std::string history; // "at 128: horse_quad.obj 0.531 %; ..." for the reason
    std::string stopped; // why the steps ended before the last, when they did
    double lastWorst = 0; // the previous grid's farther end
    for (std::size_t i = 0; i < grids.size(); ++i) {
        const std::uint32_t grid = grids[i];
        if (building) building(grid);
        VolumeGridChoice c;
        c.field = buildVolumeField(a, b, grid);
        c.grid = grid;
        tried.push_back(grid);
        if (!closedA && !closedB) {
            c.tried = tried;
            c.reason = std::to_string(grid) + ", automatic: neither mesh is closed (their fields close them by "
                                              "design), so there is nothing to measure against";
            return c;
        }
        if (closedA) c.start = relativeHausdorffAbove(polygonise(c.field, 0.0f), a, rule.goal, rule.spacing);
        if (closedB) c.end = relativeHausdorffAbove(polygonise(c.field, 1.0f), b, rule.goal, rule.spacing);
        const double worst = worstEnd(c);
        if (!c.start && !c.end) {
            c.tried = tried;
            c.reason = std::to_string(grid) + ", automatic: the fields' surface within " + goal + " of the closed " +
                       (closedA && closedB ? "meshes" : "mesh");
            if (i > 0) c.reason += "; " + history;
            return c;
        }
        history += std::string(history.empty() ? "" : "; ") + "at " + std::to_string(grid) + ": " +
                   missedText(c, a, b);
        if (!best || worst < worstEnd(*best) - resolution) best = std::move(c);
        if (i > 0 && i + 1 < grids.size()) {
            // Were the distance the cells', it would shrink with them; a step that gains less than half of that
            // says it is not, and the finer grids would not meet the goal either.
            const double cellGain = lastWorst * (1.0 - double(grids[i - 1]) / double(grid));
            if (lastWorst - worst < 0.5 * cellGain) {
                stopped = "; " + std::to_string(grids[i - 1]) + " to " + std::to_string(grid) +
                          " gained too little for a finer grid to help";
                break;
            }
        }
        lastWorst = worst;
    }
    VolumeGridChoice out = std::move(*best);
    out.tried = tried;
    out.met = false;
    out.reason = std::to_string(out.grid) + ", automatic: no grid tried came within " + goal + " (" + history +
                 "), the nearest kept" + stopped;
    return out;
}

} // namespace vkmorph
