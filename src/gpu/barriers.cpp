#include "gpu/barriers.h"

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"

namespace vkmorph::gpu {

void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    bufferBarrier(cmd, {buffer}, srcStage, srcAccess, dstStage, dstAccess);
}

void bufferBarrier(VkCommandBuffer cmd, std::initializer_list<VkBuffer> buffers, VkPipelineStageFlags2 srcStage,
                   VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    constexpr std::size_t kMost = 8;
    if (buffers.size() > kMost)
        throw Error(ErrorKind::Runtime, "a buffer barrier names " + std::to_string(buffers.size()) +
                                            " buffers; one call takes at most " + std::to_string(kMost));
    VkBufferMemoryBarrier2 barriers[kMost];
    std::uint32_t count = 0;
    for (VkBuffer buffer : buffers)
        barriers[count++] = bufferTransition(buffer, srcStage, srcAccess, dstStage, dstAccess);
    VkDependencyInfo dependency{
        .sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
        .bufferMemoryBarrierCount = count,
        .pBufferMemoryBarriers = barriers,
    };
    vkCmdPipelineBarrier2(cmd, &dependency);
}

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    VkMemoryBarrier2 barrier{
        .sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
        .srcStageMask = srcStage,
        .srcAccessMask = srcAccess,
        .dstStageMask = dstStage,
        .dstAccessMask = dstAccess,
    };
    VkDependencyInfo dependency{
        .sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
        .memoryBarrierCount = 1,
        .pMemoryBarriers = &barrier,
    };
    vkCmdPipelineBarrier2(cmd, &dependency);
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout oldLayout,
                  VkImageLayout newLayout, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                  VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    barriers(cmd, {},
             {imageTransition(image, aspect, oldLayout, newLayout, srcStage, srcAccess, dstStage, dstAccess)});
}

VkBufferMemoryBarrier2 bufferTransition(VkBuffer buffer, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                                        VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    return {
        .sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2,
        .srcStageMask = srcStage,
        .srcAccessMask = srcAccess,
        .dstStageMask = dstStage,
        .dstAccessMask = dstAccess,
        .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .buffer = buffer,
        .offset = 0,
        .size = VK_WHOLE_SIZE,
    };
}

VkImageMemoryBarrier2 imageTransition(VkImage image, VkImageAspectFlags aspect, VkImageLayout oldLayout,
                                      VkImageLayout newLayout, VkPipelineStageFlags2 srcStage,
                                      VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                                      VkAccessFlags2 dstAccess) {
    return {
        .sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
        .srcStageMask = srcStage,
        .srcAccessMask = srcAccess,
        .dstStageMask = dstStage,
        .dstAccessMask = dstAccess,
        .oldLayout = oldLayout,
        .newLayout = newLayout,
        .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .image = image,
        .subresourceRange = {.aspectMask = aspect, .baseMipLevel = 0, .levelCount = 1, .baseArrayLayer = 0,
                             .layerCount = 1},
    };
}

void barriers(VkCommandBuffer cmd, std::initializer_list<VkBufferMemoryBarrier2> buffers,
              std::initializer_list<VkImageMemoryBarrier2> images, const VkMemoryBarrier2* memory) {
    VkDependencyInfo dependency{
        .sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
        .memoryBarrierCount = memory ? 1u : 0u,
        .pMemoryBarriers = memory,
        .bufferMemoryBarrierCount = std::uint32_t(buffers.size()),
        .pBufferMemoryBarriers = buffers.begin(),
        .imageMemoryBarrierCount = std::uint32_t(images.size()),
        .pImageMemoryBarriers = images.begin(),
    };
    vkCmdPipelineBarrier2(cmd, &dependency);
}

} // namespace vkmorph::gpu
