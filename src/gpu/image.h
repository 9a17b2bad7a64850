// A 2D image with its own memory and one view: the colour and depth attachments of an offscreen frame.
#pragma once

#include <cstdint>
#include <string>

#include <vulkan/vulkan.h>

#include "gpu/owned.h"

namespace vkmorph::gpu {

class Context;

class Image {
public:
    Image() = default;
    // `storageFormat`, where given: a second view of that (size-compatible) format, for shaders to write the image
    // through as a storage image (the image is then made with a mutable format).
    Image(Context& context, std::uint32_t width, std::uint32_t height, VkFormat format, VkImageUsageFlags usage,
          VkImageAspectFlags aspect, VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT,
          VkFormat storageFormat = VK_FORMAT_UNDEFINED);

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    VkImageView storageView() const { return storageView_; } // VK_NULL_HANDLE without a storage format
    VkFormat format() const { return format_; }
    VkImageAspectFlags aspect() const { return aspect_; }
    std::uint32_t width() const { return width_; }
    std::uint32_t height() const { return height_; }

private:
    OwnedMemory memory_;
    OwnedImage image_;    // destroyed before its memory
    OwnedImageView view_; // and its views before it
    OwnedImageView storageView_;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkImageAspectFlags aspect_ = 0;
    std::uint32_t width_ = 0;
    std::uint32_t height_ = 0;
};

// Whether colour and depth attachments with `samples` samples per pixel are supported; `supported` lists the counts
// that are, e.g. "1, 4".
bool supportsSampleCount(const Context& context, std::uint32_t samples, std::string* supported = nullptr);

// The first of D32_SFLOAT, D24_UNORM_S8_UINT, D16_UNORM that the device can render depth into.
VkFormat chooseDepthFormat(const Context& context);

} // namespace vkmorph::gpu
