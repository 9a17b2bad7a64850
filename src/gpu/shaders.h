// The SPIR-V of every shader, compiled at build time and embedded in the binary.
#pragma once

#include <cstdint>
#include <span>

namespace vkmorph::gpu::shaders {

std::span<const std::uint32_t> morphCompute();
std::span<const std::uint32_t> morphReferenceCompute(); // the reference the morph pass is measured against
std::span<const std::uint32_t> normalsCompute();
std::span<const std::uint32_t> cullCompute();
std::span<const std::uint32_t> cullSplitCompute(); // the cull pass that rasterises small triangles too
std::span<const std::uint32_t> visibilityResolveFragment();
std::span<const std::uint32_t> volumeCompute();
std::span<const std::uint32_t> surfaceVertex();
std::span<const std::uint32_t> surfaceFragment();
std::span<const std::uint32_t> gouraudVertex();   // the surface pass with Gouraud shading only
std::span<const std::uint32_t> gouraudFragment();
std::span<const std::uint32_t> overlayVertex();
std::span<const std::uint32_t> overlayFragment();
std::span<const std::uint32_t> lineVertex();   // edges and markers as Vulkan lines and points
std::span<const std::uint32_t> lineFragment();
std::span<const std::uint32_t> computeRaster(); // edges and markers in compute, and their resolve
std::span<const std::uint32_t> coverageResolveVertex();
std::span<const std::uint32_t> coverageResolveFragment();

} // namespace vkmorph::gpu::shaders
