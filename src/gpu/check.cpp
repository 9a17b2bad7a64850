#include "gpu/check.h"

namespace vkmorph::gpu {

const char* resultName(VkResult result) {
    switch (result) {
#define VKMORPH_RESULT(name) case name: return #name;
        VKMORPH_RESULT(VK_SUCCESS)
        VKMORPH_RESULT(VK_NOT_READY)
        VKMORPH_RESULT(VK_TIMEOUT)
        VKMORPH_RESULT(VK_INCOMPLETE)
        VKMORPH_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
        VKMORPH_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        VKMORPH_RESULT(VK_ERROR_INITIALIZATION_FAILED)
        VKMORPH_RESULT(VK_ERROR_DEVICE_LOST)
        VKMORPH_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
        VKMORPH_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
        VKMORPH_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
        VKMORPH_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
        VKMORPH_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
        VKMORPH_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
        VKMORPH_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
        VKMORPH_RESULT(VK_ERROR_FRAGMENTED_POOL)
        VKMORPH_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
        VKMORPH_RESULT(VK_ERROR_UNKNOWN)
#undef VKMORPH_RESULT
    default: return "VkResult (unnamed)";
    }
}

void throwVkError(VkResult result, const std::string& what) {
    std::string message = what + " failed: " + resultName(result) + " (" + std::to_string(int(result)) + ")";
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
        message += "; the mesh or image may be too large for this device";
    else if (result == VK_ERROR_DEVICE_LOST)
        message += "; the Vulkan device was lost (driver crash or reset)";
    throw Error(ErrorKind::Device, message, int(result));
}

} // namespace vkmorph::gpu
