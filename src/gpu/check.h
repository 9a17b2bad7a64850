// Turning a failed VkResult into a vkmorph::Error that says what was being done.
#pragma once

#include <string>

#include <vulkan/vulkan.h>

#include "core/error.h"

namespace vkmorph::gpu {

// "VK_ERROR_OUT_OF_DEVICE_MEMORY" and so on.
const char* resultName(VkResult result);

[[noreturn]] void throwVkError(VkResult result, const std::string& what);

inline void check(VkResult result, const char* what) {
    if (result != VK_SUCCESS) throwVkError(result, what);
}

} // namespace vkmorph::gpu
