// The raster pass for shaded surfaces: indexed triangles from the morphed vertex buffer, depth-tested, shaded
// Gouraud, flat or Phong. A depth-only variant fills the depth buffer for hidden-line rendering.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "gpu/buffer.h"
#include "gpu/pipeline.h"
#include "mesh/mesh.h"
#include "render/render_settings.h"
#include "shared.h"

namespace vkmorph {

namespace gpu { class Context; }
class CullPass;

struct SurfacePassConfig {
    Shading shading = Shading::Gouraud;
    bool depthOnly = false;
    bool vertexColors = true;    // use topology.colors when there are any
    // Skip triangles that face away: only right for closed, consistently oriented meshes, whose back faces are
    // always hidden behind front faces (see closedSurface). Where they are drawn the side of a face that is seen is
    // lit (SPEC_TWO_SIDED).
    bool cullBackFaces = false;
    // The normals point to the faces' back sides (clockwise seen from where they point): a file wound inside out
    // with outward normals, or the volume's surface under a mirroring transform.
    bool normalsAgainstWinding = false;
    glm::vec3 baseColor{1.0f};   // otherwise every vertex has this colour
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

class SurfacePass {
public:
    // Uploads the triangle indices (and colours) once. Throws an Input Error when the mesh has no triangles.
    SurfacePass(gpu::Context& context, const MeshData& topology, const SurfacePassConfig& config);

    // Draws inside an active dynamic rendering scope of a width x height target. `morphedColors` (3 floats per
    // vertex, from the morph pass) replaces the mesh's own colours when given and the pass uses vertex colours.
    // With `cull` (made on this pass's indices and recorded earlier in the frame), draws only what it kept.
    void record(VkCommandBuffer cmd, const gpu::Buffer& vertices, const gpu::Buffer* morphedColors,
                const shader::RasterParams& params, std::uint32_t width, std::uint32_t height,
                const CullPass* cull = nullptr) const;

    // The same with triangles made on the device: `indices` (3 uint each), drawn by the
    // VkDrawIndexedIndirectCommand at byte `offset` of `commands`.
    void recordIndirect(VkCommandBuffer cmd, const gpu::Buffer& vertices, const shader::RasterParams& params,
                        std::uint32_t width, std::uint32_t height, const gpu::Buffer& indices,
                        const gpu::Buffer& commands, VkDeviceSize offset) const;

    // The triangles (3 uint each), for a CullPass.
    const gpu::Buffer& indices() const { return indices_; }
    std::uint32_t triangleCount() const { return indexCount_ / 3; }
    // The colours: 3 floats a vertex where perVertexColors(), else one for every vertex.
    const gpu::Buffer& colors() const { return colors_; }
    bool perVertexColors() const { return perVertexColors_; }
    // How back faces are lit (TWO_SIDED_*, shaders/shared.h).
    std::uint32_t twoSided() const { return twoSided_; }

private:
    void bind(VkCommandBuffer cmd, const gpu::Buffer& vertices, const gpu::Buffer* morphedColors,
              const shader::RasterParams& params, std::uint32_t width, std::uint32_t height) const;

    gpu::Buffer indices_;
    gpu::Buffer colors_;
    std::uint32_t indexCount_ = 0;
    bool perVertexColors_ = false;
    std::uint32_t twoSided_ = 0;
    gpu::Pipeline pipeline_;
};

} // namespace vkmorph
