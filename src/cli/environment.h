// What the environment sets for the command-line tool (the library reads no environment variables): the device,
// validation, the pipeline cache's directory, the encoder threads and the raster switches used for comparisons.
//
//   VKMORPH_DEVICE=NAME|INDEX     the device when --device is not given
//   VKMORPH_VALIDATE=1            the validation layer, as --validate
//   VKMORPH_PIPELINE_CACHE=0      no pipeline cache on disk ($XDG_CACHE_HOME/vkmorph, else ~/.cache/vkmorph)
//   VKMORPH_ENCODER_THREADS=N     PNG encoder threads (0 to 64; default 1)
//   VKMORPH_COMPUTE_CULL=0|1      the compute cull pass off, or on wherever the device can run it
//   VKMORPH_CULL_CAPACITY=N       a smaller compacted triangle list (tests its fallback)
//   VKMORPH_NO_CULL=1             no back-face culling of closed surfaces
//   VKMORPH_QUAD_OVERLAYS=1       1-pixel edges as quads instead of Vulkan lines
//   VKMORPH_NO_REORDER=1          surface triangles in the file's order (no vertex-cache order)
//
// A switch is on when set to anything but "" or "0"; numbers that do not parse are Usage Errors naming the variable.
#pragma once

#include <cstdint>
#include <string>

#include "vkmorph/vkmorph.hpp"

namespace vkmorph::cli {

DeviceOptions deviceOptions(const std::string& device, bool validate);
// The Engine of deviceOptions(device, validate). Where a device is asked for by a name that says its driver
// (llvmpipe or lavapipe, radv, intel, nvidia, swiftshader) and the user has not chosen the loader's drivers
// (VK_LOADER_DRIVERS_SELECT, VK_DRIVER_FILES, ...), only that driver is loaded (VK_LOADER_DRIVERS_SELECT while the
// Engine is made): the loader otherwise loads every installed driver to list the devices. Should the device not
// be found that way, every driver is tried as usual.
Engine openEngine(const std::string& device, bool validate);
RasterSettings rasterSettings();
std::uint32_t encoderThreads();

} // namespace vkmorph::cli
