#include "cli/environment.h"

#include <cctype>
#include <charconv>
#include <cstdlib>
#include <filesystem>

namespace vkmorph::cli {
namespace {

std::string variable(const char* name) {
    const char* value = std::getenv(name);
    return value ? value : "";
}

bool on(const char* name) {
    std::string value = variable(name);
    return !value.empty() && value != "0";
}

std::uint32_t number(const char* name, std::uint32_t fallback, std::uint32_t lo, std::uint32_t hi) {
    std::string text = variable(name);
    if (text.empty()) return fallback;
    std::uint32_t value = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || value < lo || value > hi)
        throw Error(ErrorKind::Usage, std::string(name) + "=" + text + ": expected a whole number from " +
                                          std::to_string(lo) + " to " + std::to_string(hi));
    return value;
}

// The loader's driver manifest pattern (VK_LOADER_DRIVERS_SELECT) for a device name that says its driver.
const char* driverPattern(std::string device) {
    for (char& c : device) c = char(std::tolower(static_cast<unsigned char>(c)));
    struct Driver {
        const char* name;
        const char* pattern;
    };
    static const Driver drivers[] = {{"llvmpipe", "*lvp*"},      {"lavapipe", "*lvp*"}, {"radv", "*radeon*"},
                                     {"intel", "*intel*"},       {"nvidia", "*nvidia*"},
                                     {"swiftshader", "*swiftshader*"}};
    for (const Driver& d : drivers)
        if (device.find(d.name) != std::string::npos) return d.pattern;
    return nullptr;
}

} // namespace

Engine openEngine(const std::string& device, bool validate) {
    DeviceOptions options = deviceOptions(device, validate);
    const char* pattern = driverPattern(options.device);
    for (const char* chosen : {"VK_LOADER_DRIVERS_SELECT", "VK_LOADER_DRIVERS_DISABLE", "VK_DRIVER_FILES",
                               "VK_ICD_FILENAMES", "VK_ADD_DRIVER_FILES"})
        if (!variable(chosen).empty()) pattern = nullptr;
    if (!pattern) return Engine(options);
    ::setenv("VK_LOADER_DRIVERS_SELECT", pattern, 1);
    try {
        Engine engine(options);
        ::unsetenv("VK_LOADER_DRIVERS_SELECT");
        return engine;
    } catch (const Error&) {
        ::unsetenv("VK_LOADER_DRIVERS_SELECT");
    }
    return Engine(options);
}

DeviceOptions deviceOptions(const std::string& device, bool validate) {
    DeviceOptions options{.validation = validate || on("VKMORPH_VALIDATE"),
                          .device = device.empty() ? variable("VKMORPH_DEVICE") : device};
    if (variable("VKMORPH_PIPELINE_CACHE") != "0") {
        std::string xdg = variable("XDG_CACHE_HOME"), home = variable("HOME");
        if (!xdg.empty() && xdg[0] == '/') options.pipelineCacheDirectory = std::filesystem::path(xdg) / "vkmorph";
        else if (!home.empty()) options.pipelineCacheDirectory = std::filesystem::path(home) / ".cache" / "vkmorph";
    }
    return options;
}

RasterSettings rasterSettings() {
    RasterSettings raster;
    std::string cull = variable("VKMORPH_COMPUTE_CULL");
    if (cull == "0") raster.computeCull = Switch::Off;
    else if (!cull.empty()) raster.computeCull = Switch::On;
    raster.cullCapacity = number("VKMORPH_CULL_CAPACITY", 0, 1, 0xffffffffu);
    raster.backFaceCulling = !on("VKMORPH_NO_CULL");
    raster.lineEdges = !on("VKMORPH_QUAD_OVERLAYS");
    raster.vertexCacheOrder = !on("VKMORPH_NO_REORDER");
    return raster;
}

std::uint32_t encoderThreads() { return number("VKMORPH_ENCODER_THREADS", 1, 0, 64); }

} // namespace vkmorph::cli
