#include "gpu/image.h"

#include <utility>

#include "gpu/check.h"
#include "gpu/context.h"

namespace vkmorph::gpu {

Image::Image(Context& context, std::uint32_t width, std::uint32_t height, VkFormat format, VkImageUsageFlags usage,
             VkImageAspectFlags aspect, VkSampleCountFlagBits samples, VkFormat storageFormat)
    : format_(format), aspect_(aspect), width_(width), height_(height) {
    VkDevice device = context.device();
    std::uint32_t maxSize = context.limits().maxImageDimension2D;
    if (width == 0 || height == 0 || width > maxSize || height > maxSize)
        throw Error(ErrorKind::Input, "image size " + std::to_string(width) + "x" + std::to_string(height) +
                                          " is outside 1.." + std::to_string(maxSize) +
                                          " (maxImageDimension2D of " + context.info().name + ")");
    VkImageCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
        .flags = storageFormat != VK_FORMAT_UNDEFINED ? VkImageCreateFlags(VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT) : 0u,
        .imageType = VK_IMAGE_TYPE_2D,
        .format = format,
        .extent = {width, height, 1},
        .mipLevels = 1,
        .arrayLayers = 1,
        .samples = samples,
        .tiling = VK_IMAGE_TILING_OPTIMAL,
        .usage = usage,
        .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
        .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED,
    };
    check(vkCreateImage(device, &info, nullptr, image_.replace(device)), "vkCreateImage");
    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(device, image_, &requirements);
        VkMemoryAllocateInfo alloc{
            .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
            .allocationSize = requirements.size,
            .memoryTypeIndex = context.findMemoryType(requirements.memoryTypeBits, 0,
                                                      VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT),
        };
    check(vkAllocateMemory(device, &alloc, nullptr, memory_.replace(device)), "vkAllocateMemory (image)");
    check(vkBindImageMemory(device, image_, memory_, 0), "vkBindImageMemory");
        VkImageViewCreateInfo viewInfo{
            .sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
            .image = image_,
            .viewType = VK_IMAGE_VIEW_TYPE_2D,
            .format = format,
            .subresourceRange = {.aspectMask = aspect, .baseMipLevel = 0, .levelCount = 1, .baseArrayLayer = 0,
                                 .layerCount = 1},
        };
    check(vkCreateImageView(device, &viewInfo, nullptr, view_.replace(device)), "vkCreateImageView");
    if (storageFormat != VK_FORMAT_UNDEFINED) {
        viewInfo.format = storageFormat;
        check(vkCreateImageView(device, &viewInfo, nullptr, storageView_.replace(device)), "vkCreateImageView");
    }
}

bool supportsSampleCount(const Context& context, std::uint32_t samples, std::string* supported) {
    VkSampleCountFlags counts =
        context.limits().framebufferColorSampleCounts & context.limits().framebufferDepthSampleCounts;
    if (supported) {
        supported->clear();
        for (std::uint32_t n = 1; n <= 64; n *= 2)
            if (counts & n) *supported += (supported->empty() ? "" : ", ") + std::to_string(n);
    }
    return samples >= 1 && samples <= 64 && (samples & (samples - 1)) == 0 && (counts & samples);
}

VkFormat chooseDepthFormat(const Context& context) {
    for (VkFormat format : {VK_FORMAT_D32_SFLOAT, VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D16_UNORM}) {
        VkFormatProperties props;
        vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &props);
        if (props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) return format;
    }
    throw Error(ErrorKind::Device, "the device supports no depth attachment format");
}

} // namespace vkmorph::gpu
