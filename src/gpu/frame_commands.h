// The command buffer and fence a frame is recorded into and waited for. Made once, reused every frame.
#pragma once

#include <vulkan/vulkan.h>

namespace vkmorph::gpu {

class Context;

class FrameCommands {
public:
    explicit FrameCommands(Context& context);
    ~FrameCommands();
    FrameCommands(const FrameCommands&) = delete;
    FrameCommands& operator=(const FrameCommands&) = delete;

    // Resets and begins the command buffer; the previous frame must have been waited for.
    VkCommandBuffer begin();
    // Ends, submits and blocks until the GPU has finished the frame.
    void submitAndWait();

private:
    Context& context_;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
};

} // namespace vkmorph::gpu
