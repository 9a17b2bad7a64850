// The volumetric morph's automatic grid: the coarsest of a few grids on which the fields' surface lies within the
// fidelity goal of each closed input, measured as Fidelity measures it (docs/morphing.md, "the grid").
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "correspond/fidelity.h"
#include "correspond/volume_field.h"
#include "mesh/mesh.h"

namespace vkmorph {

// Build on `start`; while the fields' surface at t = 0 is farther than `goal` (a fraction of the input's diagonal,
// as measureFidelity measures it) from a closed a, or that at t = 1 from a closed b, build on the next of `steps`
// (ascending), unless the last step
// gained under half of what it would have if the distance shrank with the cell (the rest is not the grid's: the
// cow's faces inside its own volume). Open inputs are not measured: their fields close them by design.
struct VolumeGridRule {
    std::uint32_t start = kDefaultVolumeGrid;
    std::vector<std::uint32_t> steps{192, 256};
    double goal = 0.005;
    double spacing = fidelitySpacing; // the measure's sampling, as measureFidelity takes it
};

struct VolumeGridChoice {
    VolumeField field;
    std::uint32_t grid = 0;            // the one chosen (field's)
    std::vector<std::uint32_t> tried;  // the grids built, in order
    // The chosen fields' surface at t = 0 against a and at t = 1 against b (fractions of each diagonal), for each
    // input that is closed and missed the goal there; one within it is proven so and not measured further
    // (relativeHausdorffAbove), nor is an open one.
    std::optional<double> start, end;
    bool met = true;                   // every closed input within the goal (also when none is closed)
    std::string reason;                // the choice in words
};

// The fields of a and b on the grid the rule chooses: the first that meets the goal, else the best tried (the
// smallest distance, the coarser of two within the measure's resolution, spacing / sqrt(3)). `building` is told
// each grid before it is built. Throws as buildVolumeField does.
VolumeGridChoice chooseVolumeGrid(const MeshData& a, const MeshData& b, const VolumeGridRule& rule = {},
                                  const std::function<void(std::uint32_t grid)>& building = {});

} // namespace vkmorph
