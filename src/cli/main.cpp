#include <csignal>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <malloc.h>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/option_values.h"

namespace {

// CLI11's help as the commands behave: "--vertex-colors,--no-vertex-colors" without the "{false}" of the negated
// name (which reads as the default), and "[meshes...]" for a list of any length rather than "[meshes(0x)]".
class HelpFormatter : public CLI::Formatter {
public:
    std::string make_option_name(const CLI::Option* option, bool positional) const override {
        std::string name = CLI::Formatter::make_option_name(option, positional);
        for (std::size_t open; (open = name.find('{')) != std::string::npos;) {
            const std::size_t close = name.find('}', open);
            name.erase(open, close == std::string::npos ? std::string::npos : close - open + 1);
        }
        return name;
    }
    std::string make_usage(const CLI::App* app, std::string name) const override {
        std::string usage = CLI::Formatter::make_usage(app, std::move(name));
        for (std::size_t at; (at = usage.find("(0x)")) != std::string::npos;) usage.replace(at, 4, "...");
        return usage;
    }
};

// An option the command does not have: the one it is most likely a slip of, as "--frames", or "".
std::string suggestOption(const CLI::App& app, const std::string& argument) {
    const std::string name = argument.substr(0, argument.find('='));
    if (!name.starts_with("--") || name.size() < 3) return "";
    const CLI::App* command = &app;
    for (const CLI::App* sub : app.get_subcommands()) command = sub;
    std::vector<std::string> names;
    for (const CLI::Option* option : command->get_options())
        for (const std::string& longName : option->get_lnames()) {
            if (name == "--" + longName) return ""; // a known one
            names.push_back(longName);
        }
    const std::string close = vkmorph::closestName(name.substr(2), names);
    return close.empty() ? "" : "--" + close;
}

// lavapipe's (llvmpipe's) worker threads allocate and free tens of MiB for every frame. With glibc's default trim
// threshold (128 KiB) each free hands the pages of the threads' arenas back to the kernel (madvise, about 10,000
// calls a frame) and they are faulted in again on the next frame: raster measured up to 4x slower and bimodal
// (README: Performance). Keeping up to 1 GiB of freed memory per arena avoids it.
void keepFreedMemory() { mallopt(M_TRIM_THRESHOLD, 1 << 30); }

} // namespace

int main(int argc, char** argv) {
    // A reader that goes away (`vkmorph render -o - | head -c 100`) becomes a write error with a message, not a
    // silent death by SIGPIPE.
    std::signal(SIGPIPE, SIG_IGN);
    keepFreedMemory();
    CLI::App app{"vkmorph: headless Vulkan renderer that morphs 3D models", "vkmorph"};
    app.set_version_flag("--version", std::string("vkmorph ") + VKMORPH_VERSION_STRING);
    app.require_subcommand(1);
    app.formatter(std::make_shared<HelpFormatter>()); // before the subcommands, which take it over

    vkmorph::cli::Action run;
    vkmorph::cli::addRenderCommand(app, run);
    vkmorph::cli::addInfoCommand(app, run);
    vkmorph::cli::addDevicesCommand(app, run);
    vkmorph::cli::addExportCommand(app, run);
    vkmorph::cli::addBatchCommand(app, run);
    vkmorph::cli::addBenchCommand(app, run);

    // CLI11 would only say "A subcommand is required" for a misspelt one.
    auto known = [&](const char* name) {
        for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
            if (sub->get_name() == name) return true;
        return false;
    };
    if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
        std::fprintf(stderr, "vkmorph: error: unknown command '%s'; commands: render, info, devices, export, batch, "
                             "bench (vkmorph --help)\n", argv[1]);
        return 2;
    }
    // CLI11's messages in the style of every other: "vkmorph: error: ...".
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
        return std::string("vkmorph: error: ") + e.what() + " (vkmorph SUBCOMMAND --help)\n";
    });
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() != 0)
            for (int i = 1; i < argc; ++i)
                if (std::string close = suggestOption(app, argv[i]); !close.empty()) {
                    std::fprintf(stderr, "vkmorph: error: unknown option %s: did you mean %s?\n", argv[i],
                                 close.c_str());
                    return 2;
                }
        int code = app.exit(e); // prints help, version or the error
        return code == 0 ? 0 : 2;
    }
    try {
        return run ? run() : 2;
    } catch (const vkmorph::Error& e) {
        std::fprintf(stderr, "vkmorph: error: %s\n", vkmorph::describe(e).c_str());
        return e.exitCode();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "vkmorph: error: %s\n", e.what());
        return 1;
    }
}
