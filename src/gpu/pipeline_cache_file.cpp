#include "gpu/pipeline_cache_file.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>

#include <unistd.h>

namespace vkmorph::gpu {
namespace fs = std::filesystem;

fs::path pipelineCachePath(const fs::path& directory, const VkPhysicalDeviceProperties& device) {
    if (directory.empty()) return {};
    char name[96];
    std::snprintf(name, sizeof name, "pipelines-%04x-%04x-", device.vendorID, device.deviceID);
    std::string file = name;
    for (std::uint8_t byte : device.pipelineCacheUUID) {
        char hex[3];
        std::snprintf(hex, sizeof hex, "%02x", byte);
        file += hex;
    }
    return directory / (file + ".bin");
}

// A cache is only ever a help: whatever is at its path (a directory, a device, an unreadable or damaged file) is
// passed over, never an error of the render.
std::vector<std::uint8_t> readPipelineCache(const fs::path& path, const VkPhysicalDeviceProperties& device) {
    if (path.empty()) return {};
    std::error_code error;
    if (!fs::is_regular_file(path, error)) return {};
    std::vector<std::uint8_t> data;
    try {
        std::ifstream in(path, std::ios::binary);
        if (!in) return {};
        data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    } catch (const std::exception&) {
        return {};
    }
    // VkPipelineCacheHeaderVersionOne: length, version, vendor, device, UUID. Drivers check it too, but a file
    // from another device or a damaged one is dropped here rather than handed over.
    VkPipelineCacheHeaderVersionOne header{};
    if (data.size() < sizeof header) return {};
    std::memcpy(&header, data.data(), sizeof header);
    bool ours = header.headerSize >= sizeof header && header.headerSize <= data.size() &&
                header.headerVersion == VK_PIPELINE_CACHE_HEADER_VERSION_ONE && header.vendorID == device.vendorID &&
                header.deviceID == device.deviceID &&
                std::memcmp(header.pipelineCacheUUID, device.pipelineCacheUUID, VK_UUID_SIZE) == 0;
    return ours ? data : std::vector<std::uint8_t>{};
}

bool writePipelineCache(const fs::path& path, VkDevice device, VkPipelineCache cache) {
    if (path.empty() || !cache) return false;
    std::size_t size = 0;
    if (vkGetPipelineCacheData(device, cache, &size, nullptr) != VK_SUCCESS || size == 0) return false;
    std::vector<std::uint8_t> data(size);
    if (vkGetPipelineCacheData(device, cache, &size, data.data()) != VK_SUCCESS) return false;
    data.resize(size);
    std::error_code error;
    fs::create_directories(path.parent_path(), error);
    if (error) return false;
    fs::path temporary = path;
    temporary += ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data.data()), std::streamsize(data.size()));
        out.close();
        if (!out) {
            fs::remove(temporary, error);
            return false;
        }
    }
    fs::rename(temporary, path, error);
    if (!error) return true;
    fs::remove(temporary, error);
    return false;
}

} // namespace vkmorph::gpu
