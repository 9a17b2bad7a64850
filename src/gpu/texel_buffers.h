// A descriptor set of uniform texel buffers (binding i = views[i]) with the views, layout and pool it needs. The
// morph pass reads its shapes through one: lavapipe fetches texels with vector gathers, while its storage-buffer
// and buffer-address loads go one SIMD lane at a time (README: Performance).
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/owned.h"

namespace vkmorph::gpu {

class Buffer;
class Context;

struct TexelView {
    const Buffer* buffer;
    VkFormat format;
};

// An image read through a sampler, in SHADER_READ_ONLY_OPTIMAL when the shaders run.
struct SampledImage {
    VkImageView view;
    VkSampler sampler;
};

class TexelBufferSet {
public:
    TexelBufferSet() = default;
    // The buffers must have VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT and hold at most maxTexelBufferElements texels.
    // `image`, where given, is one more binding (after the views): a combined image sampler. `storage` buffers
    // come after those, one storage-buffer binding each (whole buffer, within maxStorageBufferRange).
    // `storageImage`, where given, is the last binding: a storage image, in GENERAL when the shaders run.
    TexelBufferSet(Context& context, const std::vector<TexelView>& views, VkShaderStageFlags stages,
                   const SampledImage* image = nullptr, const std::vector<const Buffer*>& storage = {},
                   VkImageView storageImage = VK_NULL_HANDLE);

    VkDescriptorSetLayout layout() const { return layout_; }
    VkDescriptorSet set() const { return set_; }

private:
    std::vector<OwnedBufferView> views_;
    OwnedSetLayout layout_;
    OwnedDescriptorPool pool_; // destroying it frees the set
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

} // namespace vkmorph::gpu
