#include "cli/morph_options.h"

#include <CLI/CLI.hpp>

#include "cli/option_values.h"

namespace vkmorph::cli {

void addMorphOptions(CLI::App& command, RenderJob& job) {
    command.add_option("--align", job.align, "none, center, bounds or principal")->capture_default_str();
    command.add_option("--correspondence", job.correspondence, "auto, vertex, sphere, volume, two-way, project or index")
        ->capture_default_str();
    command.add_option("--grid", job.grid, kGridHelp)->capture_default_str();
    command.add_option("--normals", job.normals, "auto, recompute or lerp")->capture_default_str();
    command.add_option("--sweep", job.sweep, "none, x, y, z, -x, -y or -z")->capture_default_str();
    command.add_option("--sweep-softness", job.sweepSoftness, "Width of the sweep's front")->capture_default_str();
    command.add_option("--weight-map", job.weightMap, "One value in 0..1 per vertex: when it morphs");
    command.add_flag("--loop", job.loop, "Morph back from the last keyframe to the first");
    command.add_option("--easing", job.easing, "linear, smoothstep, quad-in-out, cubic-in-out or sine-in-out")
        ->capture_default_str();
}

} // namespace vkmorph::cli
