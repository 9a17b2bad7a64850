#include <catch2/catch.hpp>

#include <cstring>

#include <vulkan/vulkan.h>

#include "core/error.h"
#include "gpu/buffer.h"
#include "support/validated_context.h"

using namespace vkmorph;

TEST_CASE("a validated context comes up on a usable Vulkan 1.3 device", "[gpu]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    CHECK(context.validationEnabled());
    CHECK(context.info().usable);
    CHECK(context.info().apiVersion >= VK_API_VERSION_1_3);
    CHECK(context.limits().maxStorageBufferRange > 0);
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("the validation check can fail: a deliberate misuse is counted", "[gpu]") {
    gpu::Context context({.validation = true, .printValidationMessages = false});
    REQUIRE(context.validationMessageCount() == 0);
    // VUID-VkBufferCreateInfo-size-00912: size must be greater than 0.
    VkBufferCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
        .size = 0,
        .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
        .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
    };
    VkBuffer buffer = VK_NULL_HANDLE;
    VkResult result = vkCreateBuffer(context.device(), &info, nullptr, &buffer);
    if (result == VK_SUCCESS && buffer) vkDestroyBuffer(context.device(), buffer, nullptr);
    CHECK(context.validationMessageCount() > 0);
}

TEST_CASE("device selection by a name that matches nothing is a usage error listing the devices", "[gpu]") {
    try {
        gpu::Context context({.device = "no-such-device-xyz"});
        FAIL("a context was created");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Usage);
        CHECK_THAT(e.what(), Catch::Contains("no-such-device-xyz") && Catch::Contains("0: "));
    }
}

TEST_CASE("device selection by index and by part of the name finds the same device", "[gpu]") {
    std::vector<gpu::DeviceInfo> devices = gpu::listDevices();
    REQUIRE_FALSE(devices.empty());
    const gpu::DeviceInfo* usable = nullptr;
    for (const gpu::DeviceInfo& d : devices)
        if (d.usable) usable = &d;
    REQUIRE(usable != nullptr);
    gpu::Context byIndex({.device = std::to_string(usable->index)});
    gpu::Context byName({.device = usable->name.substr(0, 4)});
    CHECK(byIndex.info().name == usable->name);
    CHECK(byName.info().name.find(usable->name.substr(0, 4)) != std::string::npos);
    try {
        gpu::Context context({.device = std::to_string(devices.size())});
        FAIL("a context was created for an index past the end");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Usage);
    }
}

TEST_CASE("buffers round-trip through upload and download", "[gpu]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    std::vector<std::uint32_t> values(1000);
    for (std::uint32_t i = 0; i < values.size(); ++i) values[i] = i * 2654435761u;
    gpu::Buffer buffer = gpu::uploadBuffer(context, values.data(), values.size() * 4,
                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    std::vector<std::byte> back = gpu::downloadBuffer(context, buffer);
    REQUIRE(back.size() == values.size() * 4);
    CHECK(std::memcmp(back.data(), values.data(), back.size()) == 0);
    REQUIRE(validation.messages() == 0);
}
