#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/render_job.h"
#include "core/error.h"
#include "gpu/context.h"
#include "io/frame_sequence.h"
#include "mesh/demo_shapes.h"
#include "mesh/obj_loader.h"
#include "render/morph_renderer.h"

namespace vkmorph::cli {
namespace {

constexpr std::uint32_t kMaxFrames = 1000000;

int render(const RenderJob& job) {
    if (job.meshes.size() == 1)
        throw Error(ErrorKind::Usage, "render takes two meshes (START.obj END.obj), or none for the built-in demo");
    if (job.frames == 0 || job.frames > kMaxFrames)
        throw Error(ErrorKind::Usage, "--frames " + std::to_string(job.frames) + ": must be 1.." +
                                          std::to_string(kMaxFrames));
    if (job.t && !(*job.t >= 0.0 && *job.t <= 1.0))
        throw Error(ErrorKind::Usage, "--t " + std::to_string(*job.t) + ": must be between 0 and 1");
    RenderSettings settings = toRenderSettings(job);
    std::uint32_t frameCount = job.t ? 1 : job.frames;

    // Everything that can be wrong with the input is found before anything is written.
    Mesh start, end;
    if (job.meshes.empty()) {
        start = demoSphere();
        end = demoCube();
    } else {
        std::vector<std::string> warnings;
        start = loadObj(job.meshes[0], &warnings);
        end = loadObj(job.meshes[1], &warnings);
        if (!job.quiet)
            for (const std::string& w : warnings) std::fprintf(stderr, "vkmorph: warning: %s\n", w.c_str());
    }
    FrameSequence sequence(job.out, frameCount);

    gpu::Context context({.validation = job.validate, .device = job.device});
    MorphRenderer renderer(context, start, end, settings);
    sequence.prepare();

    RgbaImage frame;
    for (std::uint32_t i = 0; i < frameCount; ++i) {
        float t = job.t ? float(*job.t) : sequence.t(i);
        renderer.renderFrame(t, frame, sequence.t(i));
        sequence.write(i, frame);
    }
    if (context.validationMessageCount() > 0) {
        std::fprintf(stderr, "vkmorph: error: %u validation messages\n", context.validationMessageCount());
        return 1;
    }
    if (!job.quiet)
        std::printf("vkmorph: rendered %s -> %s on %s: %u frames of %ux%u in %s\n", start.source.c_str(),
                    end.source.c_str(), context.info().name.c_str(), frameCount, settings.width, settings.height,
                    sequence.describe().c_str());
    return 0;
}

struct RenderCommand {
    RenderJob job;
    std::unique_ptr<RenderJobOptions> options;
};

} // namespace

void addRenderCommand(CLI::App& app, Action& run) {
    auto command = std::make_shared<RenderCommand>();
    CLI::App* cmd = app.add_subcommand(
        "render", "Render frames of START.obj morphing into END.obj (no meshes: the built-in demo morph)");
    command->options = std::make_unique<RenderJobOptions>(*cmd, command->job);
    cmd->callback([&run, command] {
        run = [command] {
            command->options->applyJobFile();
            if (command->options->printJobRequested()) {
                toRenderSettings(command->job); // a job that cannot run is not printed either
                std::fputs(toJson(command->job).c_str(), stdout);
                return 0;
            }
            return render(command->job);
        };
    });
}

} // namespace vkmorph::cli
