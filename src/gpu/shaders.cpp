#include "gpu/shaders.h"

#include "shaders/crast_raster.comp.spv.h"
#include "shaders/crast_resolve.frag.spv.h"
#include "shaders/crast_resolve.vert.spv.h"
#include "shaders/cull.comp.spv.h"
#include "shaders/cull_split.comp.spv.h"
#include "shaders/gouraud.frag.spv.h"
#include "shaders/gouraud.vert.spv.h"
#include "shaders/line.frag.spv.h"
#include "shaders/line.vert.spv.h"
#include "shaders/morph.comp.spv.h"
#include "shaders/morph_reference.comp.spv.h"
#include "shaders/normals.comp.spv.h"
#include "shaders/overlay.frag.spv.h"
#include "shaders/overlay.vert.spv.h"
#include "shaders/surface.frag.spv.h"
#include "shaders/surface.vert.spv.h"
#include "shaders/vis_resolve.frag.spv.h"
#include "shaders/volume.comp.spv.h"

namespace vkmorph::gpu::shaders {

std::span<const std::uint32_t> morphCompute() { return spv_morph_comp; }
std::span<const std::uint32_t> morphReferenceCompute() { return spv_morph_reference_comp; }
std::span<const std::uint32_t> normalsCompute() { return spv_normals_comp; }
std::span<const std::uint32_t> cullCompute() { return spv_cull_comp; }
std::span<const std::uint32_t> cullSplitCompute() { return spv_cull_split_comp; }
std::span<const std::uint32_t> visibilityResolveFragment() { return spv_vis_resolve_frag; }
std::span<const std::uint32_t> volumeCompute() { return spv_volume_comp; }
std::span<const std::uint32_t> surfaceVertex() { return spv_surface_vert; }
std::span<const std::uint32_t> surfaceFragment() { return spv_surface_frag; }
std::span<const std::uint32_t> gouraudVertex() { return spv_gouraud_vert; }
std::span<const std::uint32_t> gouraudFragment() { return spv_gouraud_frag; }
std::span<const std::uint32_t> lineVertex() { return spv_line_vert; }
std::span<const std::uint32_t> lineFragment() { return spv_line_frag; }
std::span<const std::uint32_t> overlayVertex() { return spv_overlay_vert; }
std::span<const std::uint32_t> overlayFragment() { return spv_overlay_frag; }
std::span<const std::uint32_t> computeRaster() { return spv_crast_raster_comp; }
std::span<const std::uint32_t> coverageResolveVertex() { return spv_crast_resolve_vert; }
std::span<const std::uint32_t> coverageResolveFragment() { return spv_crast_resolve_frag; }

} // namespace vkmorph::gpu::shaders
