#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "core/error.h"
#include "gpu/context.h"
#include "io/frame_sequence.h"
#include "mesh/demo_shapes.h"
#include "mesh/obj_loader.h"
#include "render/morph_renderer.h"

namespace vkmorph::cli {
namespace {

struct RenderOptions {
    std::vector<std::string> meshes;
    std::uint32_t frames = 30;
    std::string size = "512x512";
    std::string out = "vkmorph-frames";
    std::string device;
    bool validate = false;
    bool quiet = false;
};

constexpr std::uint32_t kMaxFrames = 1000000;

void parseSize(const std::string& text, RenderSettings& settings) {
    unsigned width = 0, height = 0;
    char x = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%u%c%u%c", &width, &x, &height, &extra) != 3 || (x != 'x' && x != 'X') ||
        text.find('-') != std::string::npos)
        throw Error(ErrorKind::Usage, "--size " + text + ": expected WIDTHxHEIGHT, e.g. 512x512");
    if (width == 0 || height == 0)
        throw Error(ErrorKind::Usage, "--size " + text + ": width and height must be at least 1");
    settings.width = width;
    settings.height = height;
}

int render(const RenderOptions& options) {
    if (options.meshes.size() == 1)
        throw Error(ErrorKind::Usage, "render takes two meshes (START.obj END.obj), or none for the built-in demo");
    if (options.frames == 0 || options.frames > kMaxFrames)
        throw Error(ErrorKind::Usage, "--frames " + std::to_string(options.frames) + ": must be 1.." +
                                          std::to_string(kMaxFrames));
    RenderSettings settings;
    parseSize(options.size, settings);

    // Everything that can be wrong with the input is found before anything is written.
    Mesh start, end;
    if (options.meshes.empty()) {
        start = demoSphere();
        end = demoCube();
    } else {
        std::vector<std::string> warnings;
        start = loadObj(options.meshes[0], &warnings);
        end = loadObj(options.meshes[1], &warnings);
        if (!options.quiet)
            for (const std::string& w : warnings) std::fprintf(stderr, "vkmorph: warning: %s\n", w.c_str());
    }
    FrameSequence sequence(options.out, options.frames);

    gpu::Context context({.validation = options.validate, .device = options.device});
    MorphRenderer renderer(context, start, end, settings);
    sequence.prepare();

    RgbaImage frame;
    for (std::uint32_t i = 0; i < options.frames; ++i) {
        renderer.renderFrame(sequence.t(i), frame);
        sequence.write(i, frame);
    }
    if (context.validationMessageCount() > 0) {
        std::fprintf(stderr, "vkmorph: error: %u validation messages\n", context.validationMessageCount());
        return 1;
    }
    if (!options.quiet)
        std::printf("vkmorph: rendered %s -> %s on %s: %u frames of %ux%u in %s\n", start.source.c_str(),
                    end.source.c_str(), context.info().name.c_str(), options.frames, settings.width,
                    settings.height, sequence.describe().c_str());
    return 0;
}

} // namespace

void addRenderCommand(CLI::App& app, Action& run) {
    auto options = std::make_shared<RenderOptions>();
    CLI::App* cmd = app.add_subcommand(
        "render", "Render PNG frames of START.obj morphing into END.obj (no meshes: the built-in demo morph)");
    cmd->add_option("meshes", options->meshes, "START.obj END.obj (same vertex count)")->expected(0, 2);
    cmd->add_option("--frames,-n", options->frames, "Number of frames; frame i is at t = i / (frames - 1)")
        ->capture_default_str();
    cmd->add_option("--size,-s", options->size, "Frame size WIDTHxHEIGHT")->capture_default_str();
    cmd->add_option("--out,-o", options->out, "Output directory (frames are DIR/frame_0000.png, ...)")
        ->capture_default_str();
    cmd->add_option("--device", options->device,
                    "Vulkan device: index or part of its name (default: $VKMORPH_DEVICE, else the best one)");
    cmd->add_flag("--validate", options->validate,
                  "Enable VK_LAYER_KHRONOS_validation (also VKMORPH_VALIDATE=1); any message fails the run");
    cmd->add_flag("--quiet,-q", options->quiet, "Print nothing but errors");
    cmd->callback([&run, options] { run = [options] { return render(*options); }; });
}

} // namespace vkmorph::cli
