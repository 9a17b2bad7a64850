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
    for (const TexelView& view : views) {
        VkBufferViewCreateInfo info{
            .sType = VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO,
            .buffer = view.buffer->handle(),
            .format = view.format,
            .offset = 0,
            .range = VK_WHOLE_SIZE,
        };
        check(vkCreateBufferView(device, &info, nullptr, views_.emplace_back().replace(device)),
              "vkCreateBufferView");
    }
    // The bindings in order, each one descriptor: the texel buffers, the sampled image, the storage buffers, the
    // storage image. Their infos stay where they are (reserved) until the set is written.
    std::vector<VkBufferView> texels(views_.begin(), views_.end());
    std::vector<VkDescriptorBufferInfo> buffers;
    buffers.reserve(storage.size());
    std::vector<VkDescriptorImageInfo> images;
    images.reserve(2);
    std::vector<VkWriteDescriptorSet> writes;
    auto add = [&](VkDescriptorType type) -> VkWriteDescriptorSet& {
        return writes.emplace_back(VkWriteDescriptorSet{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                                        .dstBinding = std::uint32_t(writes.size()),
                                                        .descriptorCount = 1,
                                                        .descriptorType = type});
    };
    for (const VkBufferView& texel : texels) add(VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER).pTexelBufferView = &texel;
    if (image)
        add(VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER).pImageInfo =
            &images.emplace_back(VkDescriptorImageInfo{.sampler = image->sampler,
                                                       .imageView = image->view,
                                                       .imageLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
    for (const Buffer* buffer : storage)
        add(VK_DESCRIPTOR_TYPE_STORAGE_BUFFER).pBufferInfo = &buffers.emplace_back(
            VkDescriptorBufferInfo{.buffer = buffer->handle(), .offset = 0, .range = VK_WHOLE_SIZE});
    if (storageImage != VK_NULL_HANDLE)
        add(VK_DESCRIPTOR_TYPE_STORAGE_IMAGE).pImageInfo = &images.emplace_back(
            VkDescriptorImageInfo{.imageView = storageImage, .imageLayout = VK_IMAGE_LAYOUT_GENERAL});

    std::vector<VkDescriptorSetLayoutBinding> bindings;
    std::vector<VkDescriptorPoolSize> sizes;
    for (const VkWriteDescriptorSet& write : writes) {
        bindings.push_back({.binding = write.dstBinding,
                            .descriptorType = write.descriptorType,
                            .descriptorCount = 1,
                            .stageFlags = stages});
        if (sizes.empty() || sizes.back().type != write.descriptorType)
            sizes.push_back({.type = write.descriptorType, .descriptorCount = 0});
        ++sizes.back().descriptorCount;
    }
    VkDescriptorSetLayoutCreateInfo layoutInfo{
        .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
        .bindingCount = std::uint32_t(bindings.size()),
        .pBindings = bindings.data(),
    };
    check(vkCreateDescriptorSetLayout(device, &layoutInfo, nullptr, layout_.replace(device)),
          "vkCreateDescriptorSetLayout");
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
    for (VkWriteDescriptorSet& write : writes) write.dstSet = set_;
    vkUpdateDescriptorSets(device, std::uint32_t(writes.size()), writes.data(), 0, nullptr);
}

} // namespace vkmorph::gpu
