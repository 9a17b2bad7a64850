#include <cstdio>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "gpu/context.h"

namespace vkmorph::cli {

void addDevicesCommand(CLI::App& app, Action& run) {
    CLI::App* cmd = app.add_subcommand("devices", "List the Vulkan devices and whether vkmorph can use them");
    cmd->callback([&run] {
        run = [] {
            std::vector<gpu::DeviceInfo> devices = gpu::listDevices();
            if (devices.empty()) {
                std::fprintf(stderr, "vkmorph: no Vulkan device found; install a driver, e.g. "
                                     "`apt-get install mesa-vulkan-drivers` for lavapipe\n");
                return 1;
            }
            for (const gpu::DeviceInfo& d : devices) {
                std::printf("%u: %s (%s, Vulkan %s, %s)%s%s\n", d.index, d.name.c_str(), d.type.c_str(),
                            gpu::apiVersionString(d.apiVersion).c_str(), d.driver.c_str(),
                            d.usable ? "" : " not usable: ", d.usable ? "" : d.whyNotUsable.c_str());
            }
            return 0;
        };
    });
}

} // namespace vkmorph::cli
