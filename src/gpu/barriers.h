// One-line synchronization2 barriers: the passes say what they wait for, not how VkDependencyInfo is filled.
#pragma once

#include <initializer_list>

#include <vulkan/vulkan.h>

namespace vkmorph::gpu {

void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);
// The same for several buffers in one command (lavapipe flushes and waits at each barrier command).
void bufferBarrier(VkCommandBuffer cmd, std::initializer_list<VkBuffer> buffers, VkPipelineStageFlags2 srcStage,
                   VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

// A global memory barrier: every resource the stages touched.
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout oldLayout,
                  VkImageLayout newLayout, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                  VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

// The same barriers as values (the whole buffer; the image's first mip level and layer), for several in one command.
VkBufferMemoryBarrier2 bufferTransition(VkBuffer buffer, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                                        VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);
VkImageMemoryBarrier2 imageTransition(VkImage image, VkImageAspectFlags aspect, VkImageLayout oldLayout,
                                      VkImageLayout newLayout, VkPipelineStageFlags2 srcStage,
                                      VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                                      VkAccessFlags2 dstAccess);
// Records them in one barrier command (lavapipe flushes and waits at each), with a global memory barrier where
// given.
void barriers(VkCommandBuffer cmd, std::initializer_list<VkBufferMemoryBarrier2> buffers,
              std::initializer_list<VkImageMemoryBarrier2> images, const VkMemoryBarrier2* memory = nullptr);

} // namespace vkmorph::gpu
