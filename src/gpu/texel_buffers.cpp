#include "gpu/texel_buffers.h"

#include <utility>

#include "gpu/buffer.h"
#include "gpu/check.h"
#include "gpu/context.h"

namespace vkmorph::gpu {

TexelBufferSet::TexelBufferSet(Context& context, const std::vector<TexelView>& views, VkShaderStageFlags stages)
    : device_(context.device()) {
    try {
        std::vector<VkDescriptorSetLayoutBinding> bindings;
        for (std::uint32_t i = 0; i < views.size(); ++i) {
            VkBufferViewCreateInfo info{
                .sType = VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO,
                .buffer = views[i].buffer->handle(),
                .format = views[i].format,
                .offset = 0,
                .range = VK_WHOLE_SIZE,
            };
            VkBufferView view = VK_NULL_HANDLE;
            check(vkCreateBufferView(device_, &info, nullptr, &view), "vkCreateBufferView");
            views_.push_back(view);
            bindings.push_back({.binding = i,
                                .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER,
                                .descriptorCount = 1,
                                .stageFlags = stages});
        }
        VkDescriptorSetLayoutCreateInfo layoutInfo{
            .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
            .bindingCount = std::uint32_t(bindings.size()),
            .pBindings = bindings.data(),
        };
        check(vkCreateDescriptorSetLayout(device_, &layoutInfo, nullptr, &layout_), "vkCreateDescriptorSetLayout");
        VkDescriptorPoolSize size{.type = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER,
                                  .descriptorCount = std::uint32_t(views.size())};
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
        std::vector<VkWriteDescriptorSet> writes;
        for (std::uint32_t i = 0; i < views_.size(); ++i)
            writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                              .dstSet = set_,
                              .dstBinding = i,
                              .descriptorCount = 1,
                              .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER,
                              .pTexelBufferView = &views_[i]});
        vkUpdateDescriptorSets(device_, std::uint32_t(writes.size()), writes.data(), 0, nullptr);
    } catch (...) {
        release();
        throw;
    }
}

TexelBufferSet::~TexelBufferSet() { release(); }

TexelBufferSet::TexelBufferSet(TexelBufferSet&& other) noexcept { *this = std::move(other); }

TexelBufferSet& TexelBufferSet::operator=(TexelBufferSet&& other) noexcept {
    if (this != &other) {
        release();
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        views_ = std::exchange(other.views_, {});
        layout_ = std::exchange(other.layout_, VK_NULL_HANDLE);
        pool_ = std::exchange(other.pool_, VK_NULL_HANDLE);
        set_ = std::exchange(other.set_, VK_NULL_HANDLE);
    }
    return *this;
}

void TexelBufferSet::release() {
    if (!device_) return;
    if (pool_) vkDestroyDescriptorPool(device_, pool_, nullptr); // frees the set
    if (layout_) vkDestroyDescriptorSetLayout(device_, layout_, nullptr);
    for (VkBufferView view : views_) vkDestroyBufferView(device_, view, nullptr);
    views_.clear();
    pool_ = VK_NULL_HANDLE;
    layout_ = VK_NULL_HANDLE;
    set_ = VK_NULL_HANDLE;
}

} // namespace vkmorph::gpu
