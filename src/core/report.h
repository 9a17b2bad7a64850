// What the library reports back as data (the public header carries it). Standard headers only.
#pragma once
#ifndef VKMORPH_CORE_REPORT_H
#define VKMORPH_CORE_REPORT_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "core/settings.h"

namespace vkmorph {

// How one segment's correspondence was made.
struct CorrespondenceReport {
    CorrespondenceMethod method = CorrespondenceMethod::VertexByVertex; // the method used (never Auto)
    std::string description;   // what was done, in words
    std::string sphereRefusal; // why the sphere map was not used, where Auto or Sphere fell back to TwoWay
    std::size_t vertices = 0, triangles = 0; // of the shared mesh the device morphs
    std::size_t tornEdges = 0;    // edges cut open at one end where the map or projection jumps
    std::size_t edgesLeftOff = 0; // edges left off the surface at the refinement limit
    double seconds = 0;           // how long building it took
    // A volume's grid: samples along x, y and z (the lattice MorphSettings::grid made); 0 for the other methods.
    std::uint32_t volumeGridX = 0, volumeGridY = 0, volumeGridZ = 0;
    // A volume's samples along the longest axis: MorphSettings::grid as given, or the one the automatic grid chose
    // (MorphSettings::grid 0; docs/morphing.md, "the grid").
    std::uint32_t volumeGrid = 0;
    bool volumeGridAutomatic = false; // chosen by the automatic rule
    bool volumeGridSteppedUp = false; // finer than the rule's start: a closed keyframe's fields missed the goal there
    bool volumeGridMet = false;       // the automatic grid's fields within the goal of every closed keyframe
    // What the automatic rule measured at the grid it chose: the fields' surface at t = 0 against the start keyframe
    // and at t = 1 against the end one, as Fidelity::start and Fidelity::end (which reuse it), for a closed keyframe
    // whose fields missed the goal; unset where they met it (proven, not measured further), for an open keyframe,
    // an explicit grid and the other methods.
    std::optional<double> volumeFieldStart, volumeFieldEnd;
    std::string volumeGridReason; // the grid and why, in words (empty for the other methods)
};

// Where building a morph has got to, for a status line: segment `segment` (from 0) of `segments`, at `stage` (e.g.
// "sphere map: embedding the start mesh"), with `fraction` of the whole build done before it (0..1, counting each
// segment alike and each stage by its usual share of a segment's time).
struct MorphProgress {
    std::size_t segment = 0, segments = 1;
    std::string stage;
    double fraction = 0;
};
// Called on the building thread, at each stage; an exception thrown from it stops the build and is passed on.
using MorphProgressFn = std::function<void(const MorphProgress&)>;

// One stage of loading a mesh or setting up a renderer, and the wall-clock time it took.
struct StageTime {
    std::string stage; // "read", "parse", "triangles and edges", "vertex-cache order", ...
    double ms = 0;
};

// How faithful a segment's ends are to its keyframes: symmetric Hausdorff distance between the surfaces, each as a
// fraction of the keyframe's bounding-box diagonal (sampled to within 0.06 % of the diagonal, never above).
struct Fidelity {
    double start = 0; // the segment at t = 0 against its start keyframe (aligned)
    double end = 0;   // at t = 1 against its end keyframe
    // A volumetric morph's blend halfway: the volume its surface encloses at t = 1/2 over the mean of what the
    // fields' surfaces enclose at t = 0 and t = 1 (below 1 where the blend shrinks); 0 for other methods.
    double middleVolume = 0;
};

} // namespace vkmorph

#endif // VKMORPH_CORE_REPORT_H
