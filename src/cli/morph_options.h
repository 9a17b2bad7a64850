// The options that decide the morph itself (not how it looks), shared by `export` and `info`; `render` has them
// through RenderJobOptions.
#pragma once

#include "cli/render_job.h"

namespace CLI { class App; }

namespace vkmorph::cli {

// --align, --correspondence, --grid, --normals, --sweep, --sweep-softness, --weight-map, --loop, --easing, bound to `job`.
void addMorphOptions(CLI::App& command, RenderJob& job);

} // namespace vkmorph::cli
