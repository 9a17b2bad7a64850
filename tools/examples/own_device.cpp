// An application with its own Vulkan device hands it to vkmorph, which records the morph into the application's
// command buffer and draws into the application's image. The application then copies the image to host memory and
// checks that something was drawn. Exit code 0 when the frame shows the model.
//     own_device A.obj B.obj
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <vulkan/vulkan.h>

#include "vkmorph/vkmorph.hpp"

namespace {

// With VKMORPH_VALIDATE=1 the application runs under the validation layer, and every message counts as a failure.
int validationMessages = 0;

VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                         const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
    ++validationMessages;
    std::fprintf(stderr, "own_device: validation: %s\n", data->pMessage);
    return VK_FALSE;
}

void ok(VkResult result, const char* what) {
    if (result != VK_SUCCESS) throw std::runtime_error(std::string(what) + " failed: " + std::to_string(result));
}

std::uint32_t memoryType(VkPhysicalDevice gpu, std::uint32_t bits, VkMemoryPropertyFlags flags) {
    VkPhysicalDeviceMemoryProperties props;
    vkGetPhysicalDeviceMemoryProperties(gpu, &props);
    for (std::uint32_t i = 0; i < props.memoryTypeCount; ++i)
        if ((bits & (1u << i)) && (props.memoryTypes[i].propertyFlags & flags) == flags) return i;
    throw std::runtime_error("no suitable memory type");
}

// The application's own Vulkan set-up: an instance, the first device, a queue, a 256x256 RGBA8 image.
struct Application {
    static constexpr std::uint32_t size = 256;
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice gpu = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    std::uint32_t family = 0;
    VkQueue queue = VK_NULL_HANDLE;
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory imageMemory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkBuffer readback = VK_NULL_HANDLE;
    VkDeviceMemory readbackMemory = VK_NULL_HANDLE;
    VkCommandPool pool = VK_NULL_HANDLE;

    Application() {
        VkApplicationInfo app{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO, .apiVersion = VK_API_VERSION_1_3};
        const char* validate = std::getenv("VKMORPH_VALIDATE");
        bool validation = validate && std::strcmp(validate, "1") == 0;
        const char* layer = "VK_LAYER_KHRONOS_validation";
        const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
        VkDebugUtilsMessengerCreateInfoEXT messengerInfo{
            .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
            .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
            .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT,
            .pfnUserCallback = onMessage};
        VkInstanceCreateInfo instanceInfo{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
                                          .pNext = validation ? &messengerInfo : nullptr,
                                          .pApplicationInfo = &app,
                                          .enabledLayerCount = validation ? 1u : 0u,
                                          .ppEnabledLayerNames = &layer,
                                          .enabledExtensionCount = validation ? 1u : 0u,
                                          .ppEnabledExtensionNames = &extension};
        ok(vkCreateInstance(&instanceInfo, nullptr, &instance), "vkCreateInstance");
        std::uint32_t count = 1;
        VkResult enumerated = vkEnumeratePhysicalDevices(instance, &count, &gpu);
        if (count == 0 || (enumerated != VK_SUCCESS && enumerated != VK_INCOMPLETE)) throw std::runtime_error("no device");

        std::uint32_t families = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(gpu, &families, nullptr);
        std::vector<VkQueueFamilyProperties> props(families);
        vkGetPhysicalDeviceQueueFamilyProperties(gpu, &families, props.data());
        while (family < families && !(props[family].queueFlags & VK_QUEUE_GRAPHICS_BIT)) ++family;
        float priority = 1.0f;
        VkDeviceQueueCreateInfo queueInfo{.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                          .queueFamilyIndex = family, .queueCount = 1, .pQueuePriorities = &priority};
        // What vkmorph needs of an application's device.
        VkPhysicalDeviceVulkan13Features features13{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES,
                                                    .synchronization2 = VK_TRUE, .dynamicRendering = VK_TRUE,
                                                    .maintenance4 = VK_TRUE};
        VkPhysicalDeviceVulkan12Features features12{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES,
                                                    .pNext = &features13, .bufferDeviceAddress = VK_TRUE};
        VkDeviceCreateInfo deviceInfo{.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, .pNext = &features12,
                                      .queueCreateInfoCount = 1, .pQueueCreateInfos = &queueInfo};
        ok(vkCreateDevice(gpu, &deviceInfo, nullptr, &device), "vkCreateDevice");
        vkGetDeviceQueue(device, family, 0, &queue);

        VkImageCreateInfo imageInfo{.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO, .imageType = VK_IMAGE_TYPE_2D,
                                    .format = VK_FORMAT_R8G8B8A8_UNORM, .extent = {size, size, 1}, .mipLevels = 1,
                                    .arrayLayers = 1, .samples = VK_SAMPLE_COUNT_1_BIT,
                                    .tiling = VK_IMAGE_TILING_OPTIMAL,
                                    .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
        ok(vkCreateImage(device, &imageInfo, nullptr, &image), "vkCreateImage");
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(device, image, &req);
        VkMemoryAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, .allocationSize = req.size,
                                   .memoryTypeIndex = memoryType(gpu, req.memoryTypeBits, 0)};
        ok(vkAllocateMemory(device, &alloc, nullptr, &imageMemory), "vkAllocateMemory");
        ok(vkBindImageMemory(device, image, imageMemory, 0), "vkBindImageMemory");
        VkImageViewCreateInfo viewInfo{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO, .image = image,
                                       .viewType = VK_IMAGE_VIEW_TYPE_2D, .format = VK_FORMAT_R8G8B8A8_UNORM,
                                       .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1}};
        ok(vkCreateImageView(device, &viewInfo, nullptr, &view), "vkCreateImageView");

        VkBufferCreateInfo bufferInfo{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO, .size = size * size * 4,
                                      .usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT};
        ok(vkCreateBuffer(device, &bufferInfo, nullptr, &readback), "vkCreateBuffer");
        vkGetBufferMemoryRequirements(device, readback, &req);
        alloc.allocationSize = req.size;
        alloc.memoryTypeIndex = memoryType(gpu, req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                                      VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        ok(vkAllocateMemory(device, &alloc, nullptr, &readbackMemory), "vkAllocateMemory");
        ok(vkBindBufferMemory(device, readback, readbackMemory, 0), "vkBindBufferMemory");
        VkCommandPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO, .queueFamilyIndex = family};
        ok(vkCreateCommandPool(device, &poolInfo, nullptr, &pool), "vkCreateCommandPool");
    }

    ~Application() {
        vkDeviceWaitIdle(device);
        vkDestroyCommandPool(device, pool, nullptr);
        vkDestroyBuffer(device, readback, nullptr);
        vkFreeMemory(device, readbackMemory, nullptr);
        vkDestroyImageView(device, view, nullptr);
        vkDestroyImage(device, image, nullptr);
        vkFreeMemory(device, imageMemory, nullptr);
        vkDestroyDevice(device, nullptr);
        vkDestroyInstance(instance, nullptr);
    }
};

} // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: own_device A.obj B.obj\n");
        return 2;
    }
    try {
        Application app;
        std::size_t drawn = 0;
        {
            // README-BEGIN: rendering into the application's own image
            vkmorph::Engine engine(vkmorph::ApplicationDevice{app.instance, app.gpu, app.device, app.family, app.queue});
            vkmorph::Morph morph({vkmorph::loadMesh(argv[1]), vkmorph::loadMesh(argv[2])});
            vkmorph::RenderSettings settings;
            settings.width = settings.height = Application::size;
            vkmorph::Renderer renderer(engine, morph, settings);

            VkCommandBuffer cmd; // the application's command buffer
            VkCommandBufferAllocateInfo allocInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                                  .commandPool = app.pool, .commandBufferCount = 1};
            ok(vkAllocateCommandBuffers(app.device, &allocInfo, &cmd), "vkAllocateCommandBuffers");
            VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
            ok(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
            renderer.record(cmd, 0.5f, {.image = app.image, .view = app.view, .layout = VK_IMAGE_LAYOUT_UNDEFINED});
            // README-END

            // vkmorph leaves the image in COLOR_ATTACHMENT_OPTIMAL after colour-attachment writes: copy it out.
            VkImageMemoryBarrier2 toCopy{.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
                                         .srcStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                         .srcAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                         .dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT,
                                         .dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT,
                                         .oldLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                         .newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                         .image = app.image,
                                         .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1}};
            VkDependencyInfo dependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .imageMemoryBarrierCount = 1,
                                        .pImageMemoryBarriers = &toCopy};
            vkCmdPipelineBarrier2(cmd, &dependency);
            VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                     .imageExtent = {Application::size, Application::size, 1}};
            vkCmdCopyImageToBuffer(cmd, app.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, app.readback, 1, &region);
            VkMemoryBarrier2 toHost{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                                    .srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT,
                                    .srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                    .dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT,
                                    .dstAccessMask = VK_ACCESS_2_HOST_READ_BIT};
            VkDependencyInfo hostDependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .memoryBarrierCount = 1,
                                            .pMemoryBarriers = &toHost};
            vkCmdPipelineBarrier2(cmd, &hostDependency);
            ok(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
            VkSubmitInfo submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO, .commandBufferCount = 1, .pCommandBuffers = &cmd};
            ok(vkQueueSubmit(app.queue, 1, &submit, VK_NULL_HANDLE), "vkQueueSubmit");
            ok(vkQueueWaitIdle(app.queue), "vkQueueWaitIdle");

            void* mapped = nullptr;
            ok(vkMapMemory(app.device, app.readbackMemory, 0, VK_WHOLE_SIZE, 0, &mapped), "vkMapMemory");
            const auto* pixels = static_cast<const std::uint8_t*>(mapped);
            const std::uint8_t background[3] = {31, 33, 41}; // RenderSettings' default background
            for (std::size_t i = 0; i < std::size_t(Application::size) * Application::size; ++i)
                if (std::abs(pixels[4 * i] - background[0]) + std::abs(pixels[4 * i + 1] - background[1]) +
                        std::abs(pixels[4 * i + 2] - background[2]) > 12)
                    ++drawn;
            vkUnmapMemory(app.device, app.readbackMemory);
            std::printf("own_device: vkmorph drew %zu of %u pixels into the application's image on %s\n", drawn,
                        Application::size * Application::size, engine.deviceName().c_str());
        }
        if (validationMessages > 0) return 1;
        return drawn > Application::size * Application::size / 20 ? 0 : 1;
    } catch (const vkmorph::Error& e) {
        std::fprintf(stderr, "own_device: %s\n", e.what());
        return e.exitCode();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "own_device: %s\n", e.what());
        return 1;
    }
}
