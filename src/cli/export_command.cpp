#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/environment.h"
#include "cli/morph_options.h"
#include "cli/option_values.h"
#include "cli/render_job.h"

namespace vkmorph::cli {
namespace {

struct ExportOptions {
    RenderJob job;
    double t = 0.5;
    bool tGiven = false;
};

bool isGltfName(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".glb" || ext == ".gltf";
}

int exportMorph(const ExportOptions& options) {
    if (!(options.t >= 0.0 && options.t <= 1.0))
        throw Error(ErrorKind::Usage, "--t " + formatNumber(options.t) + ": must be between 0 and 1");
    const RenderJob& job = options.job;
    if (job.out.empty()) throw Error(ErrorKind::Usage, "--out: the OBJ file to write");
    if (job.frames == 0 || job.frames > kMaxFrames)
        throw Error(ErrorKind::Usage, "--frames " + std::to_string(job.frames) + ": must be 1.." + std::to_string(kMaxFrames));
    if (!(job.fps > 0.0 && job.fps <= 1000.0)) throw Error(ErrorKind::Usage, "--fps " + formatNumber(job.fps) + ": must be in (0, 1000]");
    std::vector<std::string> warnings;
    Morph morph = prepareMorph(job, &warnings);
    if (!job.quiet)
        for (const std::string& w : warnings) std::fprintf(stderr, "vkmorph: warning: %s\n", w.c_str());
    const bool gltf = isGltfName(job.out);
    if (gltf && !options.tGiven) {
        // The morph itself: targets and the sequence's weights; no device work.
        const std::vector<double> times = sequenceTimes(morph, job.frames, job.hold);
        const GltfMorphReport report = saveGltf(job.out, morph, times, job.fps);
        if (job.quiet) return 0;
        const std::size_t targets = report.targets.size();
        std::printf("vkmorph: wrote %s: one mesh of %zu morph target%s, a weights animation of %u frames at %g fps\n",
                    job.out.c_str(), targets, targets == 1 ? "" : "s", job.frames, job.fps);
        for (const GltfTargetReport& t : report.targets)
            if (t.carried)
                std::printf("vkmorph: target %s carried onto the first segment's mesh: within %.3g %% of the diagonal "
                            "of %s\n",
                            t.name.c_str(), 100.0 * t.fidelity,
                            morph.keyframeSource(t.keyframe).c_str());
        return 0;
    }

    Engine engine = openEngine(job.device, job.validate);
    Geometry geometry = morph.geometry(engine, options.t);
    if (gltf) saveGltf(job.out, geometry);
    else saveObj(job.out, geometry);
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
    CLI::App* cmd = app.add_subcommand("export", "Write the morphed geometry at t as an OBJ file, or the morph as glTF "
                                                 "morph targets (-o morph.glb)");
    cmd->add_option("meshes", options->job.meshes, "Keyframes A.obj B.obj [C.obj ...] (none: the demo)")
        ->expected(0, 64);
    cmd->add_option_function<double>("--t", [o = options.get()](const double& t) { o->t = t, o->tGiven = true; },
                                     "Where in the morph, 0..1 over all segments (default 0.5; for glTF output: one "
                                     "static shape instead of the morph)");
    cmd->add_option("--out,-o", options->job.out,
                    "The file to write: OBJ (the shape at --t), or .glb / .gltf (the morph as morph targets and a "
                    "weights animation)")->capture_default_str();
    cmd->add_option("--frames,-n", options->job.frames, "glTF: frames of the weights animation")->capture_default_str();
    cmd->add_option("--hold", options->job.hold, "glTF: frames each keyframe is held")->capture_default_str();
    cmd->add_option("--fps", options->job.fps, "glTF: frames per second of the weights animation")->capture_default_str();
    addMorphOptions(*cmd, options->job);
    cmd->add_option("--device", options->job.device, "Vulkan device: index or part of its name");
    cmd->add_flag("--validate", options->job.validate, "Enable VK_LAYER_KHRONOS_validation");
    cmd->add_flag("--quiet,-q", options->job.quiet, "Print nothing but errors");
    cmd->callback([&run, options] { run = [options] { return exportMorph(*options); }; });
}

} // namespace vkmorph::cli
