#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/render_job.h"
#include "core/error.h"
#include "gpu/context.h"
#include "io/frame_sink.h"
#include "io/frame_t.h"
#include "io/progress.h"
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
    std::unique_ptr<FrameSink> sink = makeFrameSink({
        .out = job.out,
        .format = job.format,
        .sheet = job.sheet,
        .sheetColumns = job.sheetColumns,
        .frameCount = frameCount,
        .width = settings.width,
        .height = settings.height,
        .fps = job.fps,
    });

    gpu::Context context({.validation = job.validate, .device = job.device});
    MorphRenderer renderer(context, start, end, settings);

    ProgressReporter progress(frameCount, {.quiet = job.quiet});
    RgbaImage frame;
    for (std::uint32_t i = 0; i < frameCount; ++i) {
        float fraction = frameT(i, frameCount);
        renderer.renderFrame(job.t ? float(*job.t) : fraction, frame, fraction);
        sink->write(i, frame);
        progress.update(i + 1);
    }
    if (context.validationMessageCount() > 0) {
        std::fprintf(stderr, "vkmorph: error: %u validation messages\n", context.validationMessageCount());
        return 1;
    }
    sink->finish();
    progress.finish();
    if (!job.quiet)
        // stdout may be carrying the frames themselves.
        std::fprintf(job.out == "-" ? stderr : stdout, "vkmorph: rendered %s -> %s on %s: %u frames of %ux%u: %s\n",
                     start.source.c_str(), end.source.c_str(), context.info().name.c_str(), frameCount,
                     settings.width, settings.height, sink->describe().c_str());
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
