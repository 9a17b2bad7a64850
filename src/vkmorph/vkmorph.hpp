// vkmorph: a headless Vulkan renderer that morphs 3D models. The library's one public header.
//
//     vkmorph::Engine engine;                                   // its own Vulkan device (or the application's)
//     vkmorph::Morph morph({vkmorph::loadMesh("a.obj"), vkmorph::loadMesh("b.obj")});
//     vkmorph::Renderer renderer(engine, morph, {.width = 640, .height = 480});
//     vkmorph::RgbaImage frame = renderer.render(0.5f);         // pixels in host memory
//
// Errors are exceptions of one type, vkmorph::Error (its kind() says whether the input, the usage or the device
// was at fault; vkResult() carries the VkResult of a device error). Nothing here exposes vkmorph's internal Vulkan
// wrappers: the only Vulkan types are the application's own handles.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/error.h"
#include "core/image.h"
#include "mesh/mesh.h"
#include "morph/morph_setup.h"
#include "render/render_settings.h"

#define VKMORPH_VERSION_MAJOR 0
#define VKMORPH_VERSION_MINOR 1
#define VKMORPH_VERSION_PATCH 0

namespace vkmorph {

// "0.1.0": the version of the library linked in (the macros above are the version compiled against).
const char* version();

// A Wavefront OBJ file as a mesh, validated (errors name the file and line).
Mesh loadMesh(const std::filesystem::path& path);

// A mesh from memory: `positions` holds x y z per vertex, `triangles` three vertex indices each (counter-clockwise
// seen from outside), `normals` x y z per vertex or nothing (then computed, area-weighted). Throws an Input Error
// for sizes that do not match, indices out of range or coordinates that are not finite.
Mesh meshFromArrays(std::span<const float> positions, std::span<const std::uint32_t> triangles,
                    std::span<const float> normals = {}, const std::string& name = "mesh from memory");

// Writes a frame as a PNG file, atomically (a temporary name, then rename).
void savePng(const std::filesystem::path& path, const RgbaImage& image);

struct DeviceOptions {
    bool validation = false; // VK_LAYER_KHRONOS_validation with synchronization validation
    std::string device;      // index or part of a name; empty: VKMORPH_DEVICE or the best device
};

// The application's Vulkan objects. The device must be Vulkan 1.3 with the dynamicRendering,
// synchronization2, maintenance4 and (Vulkan 1.2) bufferDeviceAddress features enabled; `queue` must do graphics and compute. vkmorph never destroys
// them, and they must outlive the Engine.
struct ApplicationDevice {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    std::uint32_t queueFamily = 0;
    VkQueue queue = VK_NULL_HANDLE;
};

// The Vulkan device vkmorph renders with.
class Engine {
public:
    explicit Engine(const DeviceOptions& options = {}); // creates its own instance and device
    explicit Engine(const ApplicationDevice& device);   // uses the application's
    ~Engine();
    Engine(Engine&&) noexcept;
    Engine& operator=(Engine&&) noexcept;

    std::string deviceName() const;
    // Validation messages (warnings and errors) so far; 0 without validation.
    std::uint32_t validationMessages() const;

    struct Impl;
    Impl& impl() const { return *impl_; }

private:
    std::unique_ptr<Impl> impl_;
};

// A morph through keyframes A -> B -> C ..., built once on the CPU: alignment and, between meshes of different
// topology, the correspondence (see MorphSetup for the options).
class Morph {
public:
    explicit Morph(std::vector<Mesh> keyframes, const MorphSetup& setup = {});
    // Blend shapes (the glTF model): a base and 1 to 7 targets of the same vertex count, rendered with
    // Renderer::render(weights) as p = base + sum_k weights[k] * (target_k - base).
    static Morph blendShapes(Mesh base, std::vector<Mesh> targets);
    ~Morph();
    Morph(Morph&&) noexcept;
    Morph& operator=(Morph&&) noexcept;

    std::size_t segmentCount() const;
    // How segment i's correspondence was made, in words.
    const std::string& method(std::size_t segment) const;

    struct Impl;
    const Impl& impl() const { return *impl_; }

private:
    explicit Morph(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

// An application's colour image to render into: R8G8B8A8_UNORM, of the renderer's size, in `layout` when the
// recorded commands run (UNDEFINED discards its contents). They leave it in VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
// last written by VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT with VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT:
// the application's next use of the image needs a barrier from there.
struct TargetImage {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
};

// Renders frames of a morph. Everything a frame needs is created here, once.
class Renderer {
public:
    Renderer(Engine& engine, const Morph& morph, const RenderSettings& settings = {});
    ~Renderer();
    Renderer(Renderer&&) noexcept;
    Renderer& operator=(Renderer&&) noexcept;

    // The frame at t in 0..1 over the whole sequence (segment after segment), in host memory; waits for the GPU.
    RgbaImage render(float t);
    void render(float t, RgbaImage& into); // reuses `into`'s storage
    // Blend shapes: one weight per target (see Morph::blendShapes), any values (not only 0..1).
    RgbaImage render(std::span<const float> weights);
    // Records the morph and raster passes into the application's command buffer, drawing into its image (see
    // TargetImage). Submit it to the engine's queue; it must complete before the next frame is recorded.
    void record(VkCommandBuffer cmd, float t, const TargetImage& target);

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

} // namespace vkmorph
