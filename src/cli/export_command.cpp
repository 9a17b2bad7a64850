#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/environment.h"
#include "cli/morph_options.h"
#include "cli/option_values.h"

namespace vkmorph::cli {
namespace {

struct ExportOptions {
    RenderJob job;
    double t = 0.5;
};

int exportMorph(const ExportOptions& options) {
    if (!(options.t >= 0.0 && options.t <= 1.0))
        throw Error(ErrorKind::Usage, "--t " + formatNumber(options.t) + ": must be between 0 and 1");
    const RenderJob& job = options.job;
    if (job.out.empty()) throw Error(ErrorKind::Usage, "--out: the OBJ file to write");
    std::vector<std::string> warnings;
    Morph morph = prepareMorph(job, &warnings);
    if (!job.quiet)
        for (const std::string& w : warnings) std::fprintf(stderr, "vkmorph: warning: %s\n", w.c_str());

    Engine engine(deviceOptions(job.device, job.validate));
    Geometry geometry = morph.geometry(engine, options.t);
    saveObj(job.out, geometry);
    if (engine.validationMessages() > 0) {
        std::fprintf(stderr, "vkmorph: error: %u validation messages\n", engine.validationMessages());
        return 1;
    }
    if (!job.quiet)
        std::printf("vkmorph: wrote %s: the morph at t = %g (%zu vertices, %zu triangles; %s)\n", job.out.c_str(),
                    options.t, geometry.positions.size() / 3, geometry.triangles.size() / 3,
                    morph.report(locate(morph, options.t).segment).description.c_str());
    return 0;
}

} // namespace

void addExportCommand(CLI::App& app, Action& run) {
    auto options = std::make_shared<ExportOptions>();
    options->job.out = "morph.obj";
    CLI::App* cmd = app.add_subcommand("export", "Write the morphed geometry at t as an OBJ file");
    cmd->add_option("meshes", options->job.meshes, "Keyframes A.obj B.obj [C.obj ...] (none: the demo)")
        ->expected(0, 64);
    cmd->add_option("--t", options->t, "Where in the morph, 0..1 over all segments")->capture_default_str();
    cmd->add_option("--out,-o", options->job.out, "The OBJ file to write")->capture_default_str();
    addMorphOptions(*cmd, options->job);
    cmd->add_option("--device", options->job.device, "Vulkan device: index or part of its name");
    cmd->add_flag("--validate", options->job.validate, "Enable VK_LAYER_KHRONOS_validation");
    cmd->add_flag("--quiet,-q", options->job.quiet, "Print nothing but errors");
    cmd->callback([&run, options] { run = [options] { return exportMorph(*options); }; });
}

} // namespace vkmorph::cli
