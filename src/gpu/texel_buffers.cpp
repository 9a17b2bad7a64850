#include "gpu/texel_buffers.h"

#include <utility>

#include "gpu/buffer.h"
#include "gpu/check.h"
#include "gpu/context.h"

namespace vkmorph::gpu {

TexelBufferSet::TexelBufferSet(Context& context, const std::vector<TexelView>& views, VkShaderStageFlags stages,
                               const SampledImage* image, const std::vector<const Buffer*>& storage,
                               VkImageView storageImage) {
    VkDevice device = context.device();
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (std::uint32_t i = 0; i < views.size(); ++i) {
        VkBufferViewCreateInfo info{
            .sType = VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO,
            .buffer = views[i].buffer->handle(),
            .format = views[i].format,
            .offset = 0,
            .range = VK_WHOLE_SIZE,
        };
        check(vkCreateBufferView(device, &info, nullptr, views_.emplace_back().replace(device)),
              "vkCreateBufferView");
        bindings.push_back({.binding = i,
                            .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER,
                            .descriptorCount = 1,
                            .stageFlags = stages});
    }
    auto imageBinding = std::uint32_t(views.size());
    if (image)
        bindings.push_back({.binding = imageBinding,
                            .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                            .descriptorCount = 1,
                            .stageFlags = stages});
    std::uint32_t storageBinding = imageBinding + (image ? 1 : 0);
    for (std::uint32_t i = 0; i < storage.size(); ++i)
        bindings.push_back({.binding = storageBinding + i,
                            .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                            .descriptorCount = 1,
                            .stageFlags = stages});
    auto storageImageBinding = std::uint32_t(storageBinding + storage.size());
    if (storageImage != VK_NULL_HANDLE)
        bindings.push_back({.binding = storageImageBinding,
                            .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                            .descriptorCount = 1,
                            .stageFlags = stages});
    VkDescriptorSetLayoutCreateInfo layoutInfo{
        .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
        .bindingCount = std::uint32_t(bindings.size()),
        .pBindings = bindings.data(),
    };
    check(vkCreateDescriptorSetLayout(device, &layoutInfo, nullptr, layout_.replace(device)),
          "vkCreateDescriptorSetLayout");
    std::vector<VkDescriptorPoolSize> sizes = {
        {.type = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, .descriptorCount = std::uint32_t(views.size())}};
    if (image) sizes.push_back({.type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, .descriptorCount = 1});
    if (!storage.empty())
        sizes.push_back({.type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, .descriptorCount = std::uint32_t(storage.size())});
    if (storageImage != VK_NULL_HANDLE)
        sizes.push_back({.type = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, .descriptorCount = 1});
    VkDescriptorPoolCreateInfo poolInfo{
        .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
        .maxSets = 1,
        .poolSizeCount = std::uint32_t(sizes.size()),
        .pPoolSizes = sizes.data(),
    };
    check(vkCreateDescriptorPool(device, &poolInfo, nullptr, pool_.replace(device)), "vkCreateDescriptorPool");
    VkDescriptorSetLayout setLayout = layout_;
    VkDescriptorSetAllocateInfo allocInfo{
        .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
        .descriptorPool = pool_,
        .descriptorSetCount = 1,
        .pSetLayouts = &setLayout,
    };
    check(vkAllocateDescriptorSets(device, &allocInfo, &set_), "vkAllocateDescriptorSets");
    std::vector<VkBufferView> handles(views_.begin(), views_.end());
    std::vector<VkWriteDescriptorSet> writes;
    for (std::uint32_t i = 0; i < handles.size(); ++i)
        writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                          .dstSet = set_,
                          .dstBinding = i,
                          .descriptorCount = 1,
                          .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER,
                          .pTexelBufferView = &handles[i]});
    VkDescriptorImageInfo imageInfo{};
    if (image) {
        imageInfo = {.sampler = image->sampler, .imageView = image->view,
                     .imageLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                          .dstSet = set_,
                          .dstBinding = imageBinding,
                          .descriptorCount = 1,
                          .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                          .pImageInfo = &imageInfo});
    }
    std::vector<VkDescriptorBufferInfo> buffers;
    for (const Buffer* buffer : storage) buffers.push_back({.buffer = buffer->handle(), .offset = 0, .range = VK_WHOLE_SIZE});
    for (std::uint32_t i = 0; i < buffers.size(); ++i)
        writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                          .dstSet = set_,
                          .dstBinding = storageBinding + i,
                          .descriptorCount = 1,
                          .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                          .pBufferInfo = &buffers[i]});
    VkDescriptorImageInfo storageImageInfo{.imageView = storageImage, .imageLayout = VK_IMAGE_LAYOUT_GENERAL};
    if (storageImage != VK_NULL_HANDLE)
        writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                          .dstSet = set_,
                          .dstBinding = storageImageBinding,
                          .descriptorCount = 1,
                          .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                          .pImageInfo = &storageImageInfo});
    vkUpdateDescriptorSets(device, std::uint32_t(writes.size()), writes.data(), 0, nullptr);
}

} // namespace vkmorph::gpu
