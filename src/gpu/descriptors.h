// A descriptor set of storage buffers (binding i = buffers[i]), with the layout and pool it needs.
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

namespace vkmorph::gpu {

class Buffer;
class Context;

class StorageBufferSet {
public:
    StorageBufferSet() = default;
    StorageBufferSet(Context& context, const std::vector<const Buffer*>& buffers, VkShaderStageFlags stages);
    ~StorageBufferSet();
    StorageBufferSet(StorageBufferSet&& other) noexcept;
    StorageBufferSet& operator=(StorageBufferSet&& other) noexcept;

    VkDescriptorSetLayout layout() const { return layout_; }
    VkDescriptorSet set() const { return set_; }

private:
    void release();

    VkDevice device_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout layout_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

} // namespace vkmorph::gpu
