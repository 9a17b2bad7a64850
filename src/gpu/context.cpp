#include "gpu/context.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "gpu/check.h"
#include "gpu/pipeline_cache_file.h"

namespace vkmorph::gpu {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr const char* kInstallDriverHint =
    "install a Vulkan driver, e.g. `apt-get install mesa-vulkan-drivers` for lavapipe, the CPU driver";

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

bool hasLayer(const char* name) {
    std::uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(),
                       [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

bool layerHasExtension(const char* layer, const char* extension) {
    std::uint32_t count = 0;
    vkEnumerateInstanceExtensionProperties(layer, &count, nullptr);
    std::vector<VkExtensionProperties> extensions(count);
    vkEnumerateInstanceExtensionProperties(layer, &count, extensions.data());
    return std::any_of(extensions.begin(), extensions.end(),
                       [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, extension) == 0; });
}

VkInstance createInstance(const void* next, const std::vector<const char*>& layers,
                          const std::vector<const char*>& extensions) {
    VkApplicationInfo app{
        .sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
        .pApplicationName = "vkmorph",
        .applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0),
        .pEngineName = "vkmorph",
        .engineVersion = VK_MAKE_API_VERSION(0, 0, 1, 0),
        .apiVersion = VK_API_VERSION_1_3,
    };
    VkInstanceCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
        .pNext = next,
        .pApplicationInfo = &app,
        .enabledLayerCount = std::uint32_t(layers.size()),
        .ppEnabledLayerNames = layers.data(),
        .enabledExtensionCount = std::uint32_t(extensions.size()),
        .ppEnabledExtensionNames = extensions.data(),
    };
    VkInstance instance = VK_NULL_HANDLE;
    VkResult result = vkCreateInstance(&info, nullptr, &instance);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER)
        throw Error(ErrorKind::Device, std::string("no Vulkan driver found (VK_ERROR_INCOMPATIBLE_DRIVER): ") +
                                           kInstallDriverHint, int(result));
    check(result, "vkCreateInstance");
    return instance;
}

const char* typeName(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
    }
}

int typeRank(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
    }
}

// The first queue family that can do both graphics and compute (every Vulkan device has one in practice).
bool findQueueFamily(VkPhysicalDevice device, std::uint32_t& family) {
    std::uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    for (std::uint32_t i = 0; i < count; ++i) {
        VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if ((families[i].queueFlags & need) == need) {
            family = i;
            return true;
        }
    }
    return false;
}

DeviceInfo describe(VkPhysicalDevice device, std::uint32_t index) {
    VkPhysicalDeviceVulkan13Features features13{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceVulkan12Features features12{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES,
                                                .pNext = &features13};
    VkPhysicalDeviceFeatures2 features{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &features12};
    VkPhysicalDeviceDriverProperties driver{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, .pNext = &driver};
    vkGetPhysicalDeviceProperties2(device, &props);

    DeviceInfo info;
    info.index = index;
    info.name = props.properties.deviceName;
    info.type = typeName(props.properties.deviceType);
    info.driver = std::string(driver.driverName) + " " + driver.driverInfo;
    info.apiVersion = props.properties.apiVersion;

    std::uint32_t family = 0;
    if (info.apiVersion < VK_API_VERSION_1_3) {
        info.whyNotUsable = "supports Vulkan " + apiVersionString(info.apiVersion) + ", vkmorph needs 1.3";
        return info;
    }
    vkGetPhysicalDeviceFeatures2(device, &features);
    if (!features13.dynamicRendering || !features13.synchronization2 || !features13.maintenance4 ||
        !features12.bufferDeviceAddress)
        info.whyNotUsable = "lacks dynamicRendering, synchronization2, maintenance4 or bufferDeviceAddress";
    else if (!findQueueFamily(device, family))
        info.whyNotUsable = "has no queue family with graphics and compute";
    else
        info.usable = true;
    return info;
}

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
    std::uint32_t count = 0;
    check(vkEnumeratePhysicalDevices(instance, &count, nullptr), "vkEnumeratePhysicalDevices");
    std::vector<VkPhysicalDevice> devices(count);
    check(vkEnumeratePhysicalDevices(instance, &count, devices.data()), "vkEnumeratePhysicalDevices");
    devices.resize(count);
    return devices;
}

// Index in `infos` of the device `wanted` names (index or part of a name), or the best usable one.
std::uint32_t chooseDevice(const std::vector<DeviceInfo>& infos, const std::vector<VkPhysicalDevice>& devices,
                           const std::string& wanted) {
    if (infos.empty())
        throw Error(ErrorKind::Device, std::string("no Vulkan device found: ") + kInstallDriverHint);

    std::string list;
    for (const DeviceInfo& info : infos) list += "\n  " + std::to_string(info.index) + ": " + info.name;

    auto usableOrThrow = [&](std::uint32_t i) {
        if (!infos[i].usable)
            throw Error(ErrorKind::Device, "device " + std::to_string(i) + " (" + infos[i].name + ") " +
                                               infos[i].whyNotUsable);
        return i;
    };
    if (!wanted.empty()) {
        bool numeric = std::all_of(wanted.begin(), wanted.end(), [](unsigned char c) { return std::isdigit(c); });
        if (numeric) {
            unsigned long index = std::strtoul(wanted.c_str(), nullptr, 10);
            if (index >= infos.size())
                throw Error(ErrorKind::Usage, "no Vulkan device with index " + wanted + "; devices:" + list);
            return usableOrThrow(std::uint32_t(index));
        }
        for (const DeviceInfo& info : infos)
            if (lower(info.name).find(lower(wanted)) != std::string::npos) return usableOrThrow(info.index);
        throw Error(ErrorKind::Usage, "no Vulkan device named like '" + wanted + "'; devices:" + list);
    }

    std::int64_t best = -1;
    int bestRank = 1 << 30;
    for (const DeviceInfo& info : infos) {
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(devices[info.index], &props);
        if (info.usable && typeRank(props.deviceType) < bestRank) {
            best = info.index;
            bestRank = typeRank(props.deviceType);
        }
    }
    if (best < 0) {
        std::string reasons;
        for (const DeviceInfo& info : infos) reasons += "\n  " + info.name + ": " + info.whyNotUsable;
        throw Error(ErrorKind::Device, "no usable Vulkan 1.3 device:" + reasons);
    }
    return std::uint32_t(best);
}

} // namespace

std::string apiVersionString(std::uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
           std::to_string(VK_API_VERSION_PATCH(v));
}

std::vector<DeviceInfo> listDevices() {
    VkInstance instance = createInstance(nullptr, {}, {});
    std::vector<DeviceInfo> infos;
    try {
        std::vector<VkPhysicalDevice> devices = physicalDevices(instance);
        for (std::uint32_t i = 0; i < devices.size(); ++i) infos.push_back(describe(devices[i], i));
    } catch (...) {
        vkDestroyInstance(instance, nullptr);
        throw;
    }
    vkDestroyInstance(instance, nullptr);
    return infos;
}

Context::Context(const ContextOptions& options) : printMessages_(options.printValidationMessages) {
    bool validation = options.validation;
    std::vector<const char*> layers;
    std::vector<const char*> extensions;

    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{
        .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
        .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
        .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
        .pfnUserCallback = &Context::onValidationMessage,
        .pUserData = this,
    };
    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT validationFeatures{
        .sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT,
        .pNext = &messengerInfo,
        .enabledValidationFeatureCount = 1,
        .pEnabledValidationFeatures = enables,
    };
    const void* next = nullptr;
    if (validation) {
        if (!hasLayer(kValidationLayer))
            throw Error(ErrorKind::Device, std::string(kValidationLayer) +
                                               " is not installed: `apt-get install vulkan-validationlayers`");
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        next = &messengerInfo;
        if (layerHasExtension(kValidationLayer, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME)) {
            extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
            next = &validationFeatures;
        }
    }
    instance_ = createInstance(next, layers, extensions);

    try {
        if (validation) {
            auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
            check(create(instance_, &messengerInfo, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT");
        }

        std::vector<VkPhysicalDevice> devices = physicalDevices(instance_);
        std::vector<DeviceInfo> infos;
        for (std::uint32_t i = 0; i < devices.size(); ++i) infos.push_back(describe(devices[i], i));
        const std::string& wanted = options.device;
        std::uint32_t chosen = chooseDevice(infos, devices, wanted);
        physical_ = devices[chosen];
        info_ = infos[chosen];
        findQueueFamily(physical_, queueFamily_);

        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(physical_, &props);
        limits_ = props.limits;
        queryBufferLimits();
        vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);

        float priority = 1.0f;
        VkDeviceQueueCreateInfo queueInfo{
            .sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
            .queueFamilyIndex = queueFamily_,
            .queueCount = 1,
            .pQueuePriorities = &priority,
        };
        VkPhysicalDeviceVulkan13Features features13{
            .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES,
            .synchronization2 = VK_TRUE,
            .dynamicRendering = VK_TRUE,
            // glslang's SPIR-V 1.6 output declares workgroup sizes with LocalSizeId, which needs maintenance4.
            .maintenance4 = VK_TRUE,
        };
        // The morph and overlay shaders reach their buffers by address: no descriptor range limit
        // (maxStorageBufferRange, 128 MiB on lavapipe) caps the vertex count.
        VkPhysicalDeviceVulkan12Features features12{
            .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES,
            .pNext = &features13,
            .bufferDeviceAddress = VK_TRUE,
        };
        // 64-bit atomics where the device has them: the surface's visibility buffer (visibility_pass.h).
        VkPhysicalDeviceVulkan12Features has12{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
        VkPhysicalDeviceFeatures2 has{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &has12};
        vkGetPhysicalDeviceFeatures2(physical_, &has);
        bufferInt64Atomics_ = has.features.shaderInt64 && has12.shaderBufferInt64Atomics;
        features12.shaderBufferInt64Atomics = bufferInt64Atomics_ ? VK_TRUE : VK_FALSE;
        VkPhysicalDeviceFeatures2 enabled{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &features12};
        enabled.features.shaderInt64 = bufferInt64Atomics_ ? VK_TRUE : VK_FALSE;
        VkDeviceCreateInfo deviceInfo{
            .sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
            .pNext = &enabled,
            .queueCreateInfoCount = 1,
            .pQueueCreateInfos = &queueInfo,
        };
        check(vkCreateDevice(physical_, &deviceInfo, nullptr, &device_), "vkCreateDevice");
        vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
        createOwnObjects(options.pipelineCacheDirectory);
    } catch (...) {
        release();
        throw;
    }
}

void Context::queryBufferLimits() {
    VkPhysicalDeviceMaintenance4Properties maintenance4{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_PROPERTIES};
    VkPhysicalDeviceMaintenance3Properties maintenance3{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES, .pNext = &maintenance4};
    VkPhysicalDeviceProperties2 props{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, .pNext = &maintenance3};
    vkGetPhysicalDeviceProperties2(physical_, &props);
    maxBufferSize_ = maintenance4.maxBufferSize;
    maxAllocationSize_ = maintenance3.maxMemoryAllocationSize;
}

Context::Context(const AdoptedDevice& adopted) : adopted_(true) {
    if (!adopted.instance || !adopted.physicalDevice || !adopted.device || !adopted.queue)
        throw Error(ErrorKind::Usage, "an adopted device needs its instance, physical device, device and queue");
    instance_ = adopted.instance;
    physical_ = adopted.physicalDevice;
    device_ = adopted.device;
    queue_ = adopted.queue;
    queueFamily_ = adopted.queueFamily;
    info_ = describe(physical_, 0);
    if (!info_.usable) throw Error(ErrorKind::Device, "the application's device " + info_.name + " " + info_.whyNotUsable);
    std::uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, families.data());
    VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
    if (queueFamily_ >= count || (families[queueFamily_].queueFlags & need) != need)
        throw Error(ErrorKind::Device, "the adopted queue's family " + std::to_string(queueFamily_) +
                                           " does not support both graphics and compute");
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(physical_, &props);
    limits_ = props.limits;
    queryBufferLimits();
    vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
    try {
        createOwnObjects(adopted.pipelineCacheDirectory);
    } catch (...) {
        release();
        throw;
    }
}

void Context::createOwnObjects(const std::filesystem::path& cacheDirectory) {
    VkCommandPoolCreateInfo poolInfo{
        .sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
        .flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT,
        .queueFamilyIndex = queueFamily_,
    };
    check(vkCreateCommandPool(device_, &poolInfo, nullptr, &setupPool_), "vkCreateCommandPool");
    // Seeded from the file an earlier run saved (see pipeline_cache_file.h); saved again in release().
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(physical_, &props);
    pipelineCachePath_ = pipelineCachePath(cacheDirectory, props);
    std::vector<std::uint8_t> saved = readPipelineCache(pipelineCachePath_, props);
    VkPipelineCacheCreateInfo cacheInfo{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO,
        .initialDataSize = saved.size(),
        .pInitialData = saved.empty() ? nullptr : saved.data(),
    };
    if (vkCreatePipelineCache(device_, &cacheInfo, nullptr, &pipelineCache_) != VK_SUCCESS) {
        cacheInfo.initialDataSize = 0; // a driver may still refuse data it wrote itself: start empty
        cacheInfo.pInitialData = nullptr;
        check(vkCreatePipelineCache(device_, &cacheInfo, nullptr, &pipelineCache_), "vkCreatePipelineCache");
    }
}

Context::~Context() { release(); }

void Context::release() {
    if (device_ && pipelineCache_) {
        writePipelineCache(pipelineCachePath_, device_, pipelineCache_);
        vkDestroyPipelineCache(device_, pipelineCache_, nullptr);
    }
    pipelineCache_ = VK_NULL_HANDLE;
    if (adopted_) {
        // Only what vkmorph made; the application's queue may be busy with its own work, so wait for ours only.
        if (setupPool_) vkDestroyCommandPool(device_, setupPool_, nullptr);
        setupPool_ = VK_NULL_HANDLE;
        return;
    }
    if (device_) {
        vkDeviceWaitIdle(device_);
        if (setupPool_) vkDestroyCommandPool(device_, setupPool_, nullptr);
        vkDestroyDevice(device_, nullptr);
        device_ = VK_NULL_HANDLE;
    }
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        destroy(instance_, messenger_, nullptr);
        messenger_ = VK_NULL_HANDLE;
    }
    if (instance_) {
        vkDestroyInstance(instance_, nullptr);
        instance_ = VK_NULL_HANDLE;
    }
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                            VkDebugUtilsMessageTypeFlagsEXT,
                                                            const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                            void* user) {
    auto* self = static_cast<Context*>(user);
    self->validationMessages_.fetch_add(1);
    if (self->printMessages_) {
        const char* level = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
        std::fprintf(stderr, "vkmorph: validation %s: %s\n", level, data->pMessage ? data->pMessage : "");
    }
    return VK_FALSE;
}

std::uint32_t Context::findMemoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required,
                                      VkMemoryPropertyFlags preferred) const {
    std::int64_t fallback = -1;
    for (std::uint32_t i = 0; i < memory_.memoryTypeCount; ++i) {
        VkMemoryPropertyFlags flags = memory_.memoryTypes[i].propertyFlags;
        if (!(typeBits & (1u << i)) || (flags & required) != required) continue;
        if ((flags & preferred) == preferred) return i;
        if (fallback < 0) fallback = i;
    }
    if (fallback < 0) throw Error(ErrorKind::Device, "no Vulkan memory type with the properties needed");
    return std::uint32_t(fallback);
}

void Context::submitOnce(const std::function<void(VkCommandBuffer)>& record) {
    VkCommandBufferAllocateInfo allocInfo{
        .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
        .commandPool = setupPool_,
        .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
        .commandBufferCount = 1,
    };
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    check(vkAllocateCommandBuffers(device_, &allocInfo, &cmd), "vkAllocateCommandBuffers");
    struct Free {
        VkDevice device;
        VkCommandPool pool;
        VkCommandBuffer cmd;
        ~Free() { vkFreeCommandBuffers(device, pool, 1, &cmd); }
    } freeLater{device_, setupPool_, cmd};

    VkCommandBufferBeginInfo begin{
        .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
        .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT,
    };
    check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
    record(cmd);
    check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");

    VkCommandBufferSubmitInfo cmdInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO, .commandBuffer = cmd};
    VkSubmitInfo2 submit{
        .sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2,
        .commandBufferInfoCount = 1,
        .pCommandBufferInfos = &cmdInfo,
    };
    check(vkQueueSubmit2(queue_, 1, &submit, VK_NULL_HANDLE), "vkQueueSubmit2");
    check(vkQueueWaitIdle(queue_), "vkQueueWaitIdle");
}

} // namespace vkmorph::gpu
