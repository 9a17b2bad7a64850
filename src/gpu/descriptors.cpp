#include "gpu/descriptors.h"

#include <utility>

#include "gpu/buffer.h"
#include "gpu/check.h"
#include "gpu/context.h"

namespace vkmorph::gpu {

StorageBufferSet::StorageBufferSet(Context& context, const std::vector<const Buffer*>& buffers,
                                   VkShaderStageFlags stages)
    : device_(context.device()) {
    auto count = std::uint32_t(buffers.size());
    try {
        std::vector<VkDescriptorSetLayoutBinding> bindings;
        for (std::uint32_t i = 0; i < count; ++i)
            bindings.push_back({.binding = i,
                                .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                .descriptorCount = 1,
                                .stageFlags = stages});
        VkDescriptorSetLayoutCreateInfo layoutInfo{
            .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
            .bindingCount = count,
            .pBindings = bindings.data(),
        };
        check(vkCreateDescriptorSetLayout(device_, &layoutInfo, nullptr, &layout_), "vkCreateDescriptorSetLayout");

        VkDescriptorPoolSize size{.type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, .descriptorCount = count};
        VkDescriptorPoolCreateInfo poolInfo{
            .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
            .maxSets = 1,
            .poolSizeCount = 1,
            .pPoolSizes = &size,
        };
        check(vkCreateDescriptorPool(device_, &poolInfo, nullptr, &pool_), "vkCreateDescriptorPool");

        VkDescriptorSetAllocateInfo allocInfo{
            .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
            .descriptorPool = pool_,
            .descriptorSetCount = 1,
            .pSetLayouts = &layout_,
        };
        check(vkAllocateDescriptorSets(device_, &allocInfo, &set_), "vkAllocateDescriptorSets");

        std::vector<VkDescriptorBufferInfo> infos;
        for (const Buffer* buffer : buffers) infos.push_back({buffer->handle(), 0, VK_WHOLE_SIZE});
        std::vector<VkWriteDescriptorSet> writes;
        for (std::uint32_t i = 0; i < count; ++i)
            writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                              .dstSet = set_,
                              .dstBinding = i,
                              .descriptorCount = 1,
                              .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                              .pBufferInfo = &infos[i]});
        vkUpdateDescriptorSets(device_, count, writes.data(), 0, nullptr);
    } catch (...) {
        release();
        throw;
    }
}

StorageBufferSet::~StorageBufferSet() { release(); }

StorageBufferSet::StorageBufferSet(StorageBufferSet&& other) noexcept { *this = std::move(other); }

StorageBufferSet& StorageBufferSet::operator=(StorageBufferSet&& other) noexcept {
    if (this != &other) {
        release();
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        layout_ = std::exchange(other.layout_, VK_NULL_HANDLE);
        pool_ = std::exchange(other.pool_, VK_NULL_HANDLE);
        set_ = std::exchange(other.set_, VK_NULL_HANDLE);
    }
    return *this;
}

void StorageBufferSet::release() {
    if (pool_) vkDestroyDescriptorPool(device_, pool_, nullptr); // frees the set
    if (layout_) vkDestroyDescriptorSetLayout(device_, layout_, nullptr);
    pool_ = VK_NULL_HANDLE;
    layout_ = VK_NULL_HANDLE;
    set_ = VK_NULL_HANDLE;
}

} // namespace vkmorph::gpu
