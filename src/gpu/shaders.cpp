#include "gpu/shaders.h"

#include "shaders/morph.comp.spv.h"
#include "shaders/surface.frag.spv.h"
#include "shaders/surface.vert.spv.h"

namespace vkmorph::gpu::shaders {

std::span<const std::uint32_t> morphCompute() { return spv_morph_comp; }
std::span<const std::uint32_t> surfaceVertex() { return spv_surface_vert; }
std::span<const std::uint32_t> surfaceFragment() { return spv_surface_frag; }

} // namespace vkmorph::gpu::shaders
