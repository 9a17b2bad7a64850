#include "render/offscreen_target.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "core/error.h"
#include "gpu/barriers.h"
#include "gpu/context.h"

namespace vkmorph {
namespace {

VkImageAspectFlags depthAspect(VkFormat format) {
    return format == VK_FORMAT_D24_UNORM_S8_UINT ? VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT
                                                 : VK_IMAGE_ASPECT_DEPTH_BIT;
}

// A rendering scope over the whole target: one colour attachment, and the depth one where given.
void beginScope(VkCommandBuffer cmd, std::uint32_t width, std::uint32_t height,
                const VkRenderingAttachmentInfo& color, const VkRenderingAttachmentInfo* depth) {
    VkRenderingInfo info{
        .sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
        .renderArea = {{0, 0}, {width, height}},
        .layerCount = 1,
        .colorAttachmentCount = 1,
        .pColorAttachments = &color,
        .pDepthAttachment = depth,
    };
    vkCmdBeginRendering(cmd, &info);
}

// `background` as a colour attachment's clear stores it, one RGBA8 pixel (drivers round halfway values their own
// way: 0.7 is 178 on lavapipe, where packUnorm4x8 gives 179).
std::uint32_t clearedPixel(gpu::Context& context, const glm::vec4& background) {
    gpu::Image pixel(context, 1, 1, OffscreenTarget::kColorFormat,
                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_COLOR_BIT);
    gpu::Buffer readback(context, 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback);
    context.submitOnce([&](VkCommandBuffer cmd) {
        gpu::imageBarrier(cmd, pixel.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
        VkRenderingAttachmentInfo color{
            .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
            .imageView = pixel.view(),
            .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
            .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
            .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
            .clearValue = {.color = {{background.r, background.g, background.b, background.a}}},
        };
        beginScope(cmd, 1, 1, color, nullptr);
        vkCmdEndRendering(cmd);
        gpu::imageBarrier(cmd, pixel.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                          VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                          VK_ACCESS_2_TRANSFER_READ_BIT);
        VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, .imageExtent = {1, 1, 1}};
        vkCmdCopyImageToBuffer(cmd, pixel.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.handle(), 1,
                               &region);
        gpu::bufferBarrier(cmd, readback.handle(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    readback.invalidate();
    std::uint32_t value = 0;
    std::memcpy(&value, readback.mapped(), sizeof value);
    return value;
}

} // namespace

OffscreenTarget::OffscreenTarget(gpu::Context& context, std::uint32_t width, std::uint32_t height,
                                 std::uint32_t samples, std::uint32_t readbackSlots, bool sampledDepth,
                                 std::optional<glm::vec4> computeReadback)
    : sampledDepth_(sampledDepth && samples == 1), computeReadback_(computeReadback && samples == 1) {
    std::string supported;
    if (!gpu::supportsSampleCount(context, samples, &supported))
        throw settingError("samples", std::to_string(samples) + " samples per pixel: " + context.info().name +
                                          " supports " + supported);
    samples_ = VkSampleCountFlagBits(samples);
    // With `sampledDepth` compute shaders also write the colour image (the compute raster pass), a pixel as one
    // uint: lavapipe converts and packs each lane's RGBA8 store one lane at a time.
    color_ = gpu::Image(context, width, height, kColorFormat,
                        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                            (sampledDepth_ ? VkImageUsageFlags(VK_IMAGE_USAGE_STORAGE_BIT) : 0u),
                        VK_IMAGE_ASPECT_COLOR_BIT, VK_SAMPLE_COUNT_1_BIT,
                        sampledDepth_ ? VK_FORMAT_R32_UINT : VK_FORMAT_UNDEFINED);
    if (samples > 1)
        multisampled_ = gpu::Image(context, width, height, kColorFormat,
                                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
                                   VK_IMAGE_ASPECT_COLOR_BIT, samples_);
    VkFormat depthFormat = gpu::chooseDepthFormat(context);
    depth_ = gpu::Image(context, width, height, depthFormat,
                        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                            (sampledDepth_ ? VkImageUsageFlags(VK_IMAGE_USAGE_SAMPLED_BIT) : 0u),
                        depthAspect(depthFormat), samples_);
    VkBufferUsageFlags readbackUsage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    if (computeReadback_) readbackUsage |= VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    for (std::uint32_t i = 0; i < std::max(readbackSlots, 1u); ++i)
        readback_.emplace_back(context, VkDeviceSize(width) * height * 4, readbackUsage, gpu::MemoryUse::Readback);
    if (computeReadback_) clearedBackground_ = clearedPixel(context, *computeReadback);
}

void OffscreenTarget::beginRendering(VkCommandBuffer cmd, const glm::vec4& background,
                                     const ExternalColorTarget* external) const {
    wroteReadback_ = false;
    if (external) {
        // Whatever the application did with its image before must be finished and visible.
        gpu::imageBarrier(cmd, external->image, VK_IMAGE_ASPECT_COLOR_BIT, external->layout,
                          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                          VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
    } else {
        // Old contents are discarded (UNDEFINED), but the previous frame's copy must have read them first (or, after
        // a frame into a readback buffer, the compute shaders that had the image bound be done).
        gpu::imageBarrier(cmd, color_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                          VK_PIPELINE_STAGE_2_COPY_BIT |
                              (computeReadback_ ? VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT : VkPipelineStageFlags2(0)),
                          computeReadback_ ? VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT : VkAccessFlags2(0),
                          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    }
    VkImageView colorView = external ? external->view : color_.view();
    if (multisampled_.handle())
        gpu::imageBarrier(cmd, multisampled_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    // After the previous frame's depth tests, and its compute shaders' reads where they read it.
    gpu::imageBarrier(cmd, depth_.handle(), depth_.aspect(), VK_IMAGE_LAYOUT_UNDEFINED,
                      VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT |
                          (sampledDepth_ ? VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT : VkPipelineStageFlags2(0)),
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);

    bool msaa = multisampled_.handle() != VK_NULL_HANDLE;
    VkRenderingAttachmentInfo colorAttachment{
        .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
        .imageView = msaa ? multisampled_.view() : colorView,
        .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
        .resolveMode = msaa ? VK_RESOLVE_MODE_AVERAGE_BIT : VK_RESOLVE_MODE_NONE,
        .resolveImageView = msaa ? colorView : VK_NULL_HANDLE,
        .resolveImageLayout = msaa ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_UNDEFINED,
        .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
        // The multisampled image is only needed until it is resolved.
        .storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE,
        .clearValue = {.color = {{background.r, background.g, background.b, background.a}}},
    };
    VkRenderingAttachmentInfo depthAttachment{
        .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
        .imageView = depth_.view(),
        .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
        .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
        .storeOp = sampledDepth_ ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE,
        .clearValue = {.depthStencil = {1.0f, 0}},
    };
    beginScope(cmd, width(), height(), colorAttachment, &depthAttachment);
    rendering_ = true;
}

bool OffscreenTarget::canSampleDepth(gpu::Context& context) {
    VkFormat format = gpu::chooseDepthFormat(context);
    if (depthAspect(format) != VK_IMAGE_ASPECT_DEPTH_BIT) return false;
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &props);
    return (props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT) != 0;
}

void OffscreenTarget::endRenderingForCompute(VkCommandBuffer cmd, bool external) const {
    if (!sampledDepth_) throw Error(ErrorKind::Usage, "the target's depth is not kept for compute shaders");
    endRendering(cmd);
    // One barrier command for both images: lavapipe flushes and waits at each. And for the storage buffers the
    // compute shaders bind (another frame in flight wrote them, or has them bound).
    VkMemoryBarrier2 storage{
        .sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
        .srcStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
        .srcAccessMask = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
        .dstStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
        .dstAccessMask = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
    };
    gpu::barriers(
        cmd, {},
        {gpu::imageTransition(depth_.handle(), depth_.aspect(), VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                              VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                                  VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT),
         // Drawn into in this frame, or (unused while an external image is drawn) last read by a copy; dense
         // markers read a pixel before they store it.
         gpu::imageTransition(color_.handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                              external ? VK_IMAGE_LAYOUT_UNDEFINED : VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                              VK_IMAGE_LAYOUT_GENERAL,
                              VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                              VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                              VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT)},
        &storage);
}

void OffscreenTarget::endComputeColor(VkCommandBuffer cmd) const {
    gpu::imageBarrier(cmd, color_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_GENERAL,
                      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
}

void OffscreenTarget::endRendering(VkCommandBuffer cmd) const {
    if (!rendering_) return;
    vkCmdEndRendering(cmd);
    rendering_ = false;
}

void OffscreenTarget::resumeColorRendering(VkCommandBuffer cmd, const ExternalColorTarget* external) const {
    VkImage image = external ? external->image : color_.handle();
    gpu::imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    VkRenderingAttachmentInfo colorAttachment{
        .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
        .imageView = external ? external->view : color_.view(),
        .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
        .loadOp = VK_ATTACHMENT_LOAD_OP_LOAD,
        .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
    };
    beginScope(cmd, width(), height(), colorAttachment, nullptr);
    rendering_ = true;
}

void OffscreenTarget::beginComputeReadback(VkCommandBuffer cmd, std::uint32_t slot) const {
    if (!computeReadback_)
        throw Error(ErrorKind::Usage, "beginComputeReadback: the target was made without computeReadback");
    const gpu::Buffer& readback = readback_.at(slot);
    // The host has read the slot's previous frame before it is submitted again (FrameCommands waits).
    vkCmdFillBuffer(cmd, readback.handle(), 0, VK_WHOLE_SIZE, clearedBackground_);
    // One barrier command (lavapipe flushes and waits at each): the cleared buffer for the compute shaders, and
    // the two images, which they do not touch, put in the layouts their descriptors name (and made available to
    // them as the descriptors allow: validation cannot tell they go unused). Their old contents go;
    // the transitions come after the previous frames' uses and before the next frames' (a copy reads the colour,
    // depth tests and compute shaders use the depth: the stages beginRendering waits for).
    constexpr VkAccessFlags2 kStorage = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
    gpu::barriers(
        cmd,
        {gpu::bufferTransition(readback.handle(), VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                               VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, kStorage)},
        {gpu::imageTransition(depth_.handle(), depth_.aspect(), VK_IMAGE_LAYOUT_UNDEFINED,
                              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                              VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT),
         gpu::imageTransition(color_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                              VK_IMAGE_LAYOUT_GENERAL,
                              VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT |
                                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                              VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                              VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, kStorage)});
    wroteReadback_ = true;
}

std::vector<const gpu::Buffer*> OffscreenTarget::readbackBuffers() const {
    std::vector<const gpu::Buffer*> buffers;
    if (computeReadback_)
        for (const gpu::Buffer& b : readback_) buffers.push_back(&b);
    return buffers;
}

void OffscreenTarget::copyToReadback(VkCommandBuffer cmd, std::uint32_t slot) const {
    const gpu::Buffer& readback = readback_.at(slot);
    if (wroteReadback_) {
        gpu::bufferBarrier(cmd, readback.handle(), VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                           VK_ACCESS_2_HOST_READ_BIT);
        wroteReadback_ = false;
        return;
    }
    gpu::imageBarrier(cmd, color_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{
        .bufferOffset = 0,
        .bufferRowLength = 0,
        .bufferImageHeight = 0,
        .imageSubresource = {.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT, .mipLevel = 0, .baseArrayLayer = 0,
                             .layerCount = 1},
        .imageOffset = {0, 0, 0},
        .imageExtent = {width(), height(), 1},
    };
    vkCmdCopyImageToBuffer(cmd, color_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.handle(), 1,
                           &region);
    gpu::bufferBarrier(cmd, readback.handle(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

void OffscreenTarget::read(RgbaImage& into, std::uint32_t slot) const {
    const gpu::Buffer& readback = readback_.at(slot);
    readback.invalidate();
    into.width = width();
    into.height = height();
    into.pixels.resize(std::size_t(width()) * height() * 4);
    std::memcpy(into.pixels.data(), readback.mapped(), into.pixels.size());
}

} // namespace vkmorph
