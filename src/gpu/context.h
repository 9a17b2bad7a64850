// The Vulkan instance, the chosen physical device, its logical device and the one queue vkmorph uses.
// Headless: no surface and no window-system extensions are ever requested.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace vkmorph::gpu {

struct ContextOptions {
    // Enable VK_LAYER_KHRONOS_validation (with synchronization validation) and count its messages.
    bool validation = false;
    // Device by index (as `vkmorph devices` lists them) or by a case-insensitive part of its name.
    // Empty: the first discrete, integrated, virtual, then CPU device.
    std::string device;
    // Where the pipeline cache is kept between runs (see pipeline_cache_file.h); empty: not on disk.
    std::filesystem::path pipelineCacheDirectory;
    // Print each validation message to stderr as it comes (the count is kept either way).
    bool printValidationMessages = true;
};

struct DeviceInfo {
    std::uint32_t index = 0;
    std::string name;
    std::string type;        // "discrete", "integrated", "virtual", "cpu", "other"
    std::string driver;      // driver name and version info, e.g. "llvmpipe Mesa 22.3.6 (LLVM 15.0.6)"
    std::uint32_t apiVersion = 0;
    bool usable = false;     // supports Vulkan 1.3 with the features vkmorph needs
    std::string whyNotUsable;
};

// The Vulkan devices this machine has, whether or not vkmorph can use them.
std::vector<DeviceInfo> listDevices();

std::string apiVersionString(std::uint32_t version);

// An application's own Vulkan objects, for vkmorph to render with instead of creating its own. The device must be
// Vulkan 1.3 with dynamicRendering, synchronization2, maintenance4 and bufferDeviceAddress (Vulkan 1.2) enabled,
// and `queue` (of `queueFamily`) must support graphics and compute. vkmorph never destroys them; they must outlive the Context.
struct AdoptedDevice {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    std::uint32_t queueFamily = 0;
    VkQueue queue = VK_NULL_HANDLE;
    std::filesystem::path pipelineCacheDirectory; // as in ContextOptions
};

class Context {
public:
    explicit Context(const ContextOptions& options = {});
    // Uses the application's device; throws a Device Error when it lacks what vkmorph needs.
    explicit Context(const AdoptedDevice& adopted);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physical_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    std::uint32_t queueFamily() const { return queueFamily_; }
    const DeviceInfo& info() const { return info_; }
    const VkPhysicalDeviceLimits& limits() const { return limits_; }
    // The largest VkBuffer and the largest single allocation the device allows.
    VkDeviceSize maxBufferSize() const { return maxBufferSize_; }
    VkDeviceSize maxAllocationSize() const { return maxAllocationSize_; }
    bool validationEnabled() const { return messenger_ != VK_NULL_HANDLE; }
    // Whether shaders may use 64-bit integers and 64-bit atomics on storage buffers (shaderInt64 and
    // shaderBufferInt64Atomics, enabled where the device has them; an adopted device: not assumed).
    bool bufferInt64Atomics() const { return bufferInt64Atomics_; }
    // Shared by every pipeline made on this context, so that renderers made one after another (a batch of jobs)
    // find their pipelines compiled already where the driver caches them; loaded from and saved to disk between
    // runs (see pipeline_cache_file.h).
    VkPipelineCache pipelineCache() const { return pipelineCache_; }

    // Validation messages of severity warning or error since the context was made.
    std::uint32_t validationMessageCount() const { return validationMessages_.load(); }

    // A memory type among `typeBits` with all of `required`; among those, one with `preferred` if any.
    std::uint32_t findMemoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required,
                                 VkMemoryPropertyFlags preferred = 0) const;

    // Records with `record` into a fresh command buffer, submits it and waits: for uploads and set-up, not frames.
    void submitOnce(const std::function<void(VkCommandBuffer)>& record);

private:
    void release();
    // The set-up command pool and the pipeline cache, on either kind of device.
    void createOwnObjects(const std::filesystem::path& cacheDirectory);
    void queryBufferLimits();
    static VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                              VkDebugUtilsMessageTypeFlagsEXT type,
                                                              const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                              void* self);

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    std::uint32_t queueFamily_ = 0;
    VkCommandPool setupPool_ = VK_NULL_HANDLE;
    VkPipelineCache pipelineCache_ = VK_NULL_HANDLE;
    std::filesystem::path pipelineCachePath_; // where it is saved (empty: not saved)
    DeviceInfo info_;
    VkPhysicalDeviceLimits limits_{};
    VkDeviceSize maxBufferSize_ = 0, maxAllocationSize_ = 0;
    VkPhysicalDeviceMemoryProperties memory_{};
    bool printMessages_ = true;
    bool adopted_ = false; // the instance and device belong to the application
    bool bufferInt64Atomics_ = false;
    std::atomic<std::uint32_t> validationMessages_{0};
};

} // namespace vkmorph::gpu
