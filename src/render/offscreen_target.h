// Where a frame is drawn: an RGBA8 colour image, a depth image, and the host buffers the colour is copied into (one
// per frame slot, so that the host can read one frame while the next ones are drawn).
// With MSAA the colour and depth images are multisampled and the colour is resolved into a single-sample image at
// the end of rendering, before the copy.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec4.hpp>
#include <vulkan/vulkan.h>

#include "core/image.h"
#include "gpu/buffer.h"
#include "gpu/image.h"

namespace vkmorph {

namespace gpu { class Context; }

// An application's colour image to draw into instead of the target's own (R8G8B8A8_UNORM, the target's size).
// It must be in `layout` when the commands run (UNDEFINED discards its contents); they leave it in
// COLOR_ATTACHMENT_OPTIMAL, written by the COLOR_ATTACHMENT_OUTPUT stage: the application's next use needs a
// barrier from there.
struct ExternalColorTarget {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
};

class OffscreenTarget {
public:
    static constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;

    // Throws a Usage Error when the device cannot render with `samples` samples per pixel. `sampledDepth`: the
    // depth is kept after rendering for compute shaders to read (see endRenderingForCompute); single-sampled only.
    // `computeReadback`: compute shaders may also write a frame straight into a readback buffer, on this
    // background (see beginComputeReadback); single-sampled only.
    OffscreenTarget(gpu::Context& context, std::uint32_t width, std::uint32_t height, std::uint32_t samples = 1,
                    std::uint32_t readbackSlots = 1, bool sampledDepth = false,
                    std::optional<glm::vec4> computeReadback = std::nullopt);

    // Whether the device's depth format can be read by compute shaders (sampled, one aspect).
    static bool canSampleDepth(gpu::Context& context);

    // Transitions both attachments, clears them (colour to `background`, depth to 1) and begins rendering, into
    // the target's own colour image or into `external`.
    void beginRendering(VkCommandBuffer cmd, const glm::vec4& background,
                        const ExternalColorTarget* external = nullptr) const;
    // Ends rendering and copies the colour image into readback buffer `slot`, visible to the host afterwards.
    void endRenderingAndCopy(VkCommandBuffer cmd, std::uint32_t slot = 0) const {
        endRendering(cmd);
        copyToReadback(cmd, slot);
    }
    // Ends rendering and makes the depth readable by compute shaders (SHADER_READ_ONLY_OPTIMAL, depthView) and the
    // target's own colour image writable by them (GENERAL, colorStorageView) for the rest of the frame, in one barrier;
    // needs `sampledDepth`. With `external` the own colour image's contents are discarded (it is only bound).
    void endRenderingForCompute(VkCommandBuffer cmd, bool external = false) const;
    // After compute shaders wrote the own colour image: back to COLOR_ATTACHMENT_OPTIMAL, as rendering leaves it.
    void endComputeColor(VkCommandBuffer cmd) const;
    // Begins a second rendering scope of the frame over what it drew: the colour image only, loaded.
    void resumeColorRendering(VkCommandBuffer cmd, const ExternalColorTarget* external = nullptr) const;
    // Ends the rendering scope the recorded commands have open, if any (into an external image, see
    // ExternalColorTarget, nothing more is needed).
    void endRendering(VkCommandBuffer cmd) const;
    // Copies the rendered colour image into readback buffer `slot`; after beginComputeReadback, copies nothing and
    // makes what the compute shaders wrote visible to the host.
    void copyToReadback(VkCommandBuffer cmd, std::uint32_t slot = 0) const;
    // For a frame drawn by compute shaders alone, in place of the rendering scope, the colour image and the copy:
    // clears readback buffer `slot` to the `computeReadback` background (RGBA8, as the colour attachment's clear
    // stores it) and makes it writable by compute shaders (readbackBuffers), one uint a pixel row by row.
    // Needs `computeReadback`; endRenderingAndCopy or copyToReadback ends the frame.
    void beginComputeReadback(VkCommandBuffer cmd, std::uint32_t slot) const;
    bool computeReadback() const { return computeReadback_; }
    // With `computeReadback`: the readback buffers, one a slot (storage buffers).
    std::vector<const gpu::Buffer*> readbackBuffers() const;
    // The frame copied into `slot`; call after the copy's commands have been waited for.
    void read(RgbaImage& into, std::uint32_t slot = 0) const;

    std::uint32_t width() const { return color_.width(); }
    std::uint32_t height() const { return color_.height(); }
    VkFormat depthFormat() const { return depth_.format(); }
    VkImageView depthView() const { return depth_.view(); }
    // With `sampledDepth`: the colour image as a storage image of one R32_UINT (RGBA8 packed) a pixel.
    VkImageView colorStorageView() const { return color_.storageView(); }
    VkSampleCountFlagBits samples() const { return samples_; }

private:
    VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
    gpu::Image multisampled_; // only with MSAA
    gpu::Image color_;        // single-sampled: rendered into, or resolved into with MSAA
    gpu::Image depth_;
    std::vector<gpu::Buffer> readback_;
    bool sampledDepth_ = false;
    bool computeReadback_ = false;
    std::uint32_t clearedBackground_ = 0; // with computeReadback: its background, cleared by the device
    // Whether the commands being recorded wrote the frame into a readback buffer (beginComputeReadback).
    mutable bool wroteReadback_ = false;
    // Whether the commands being recorded have a rendering scope open (endRenderingForCompute leaves none).
    mutable bool rendering_ = false;
};

} // namespace vkmorph
