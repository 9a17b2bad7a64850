#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/morph_options.h"
#include "core/error.h"
#include "correspond/obj_writer.h"
#include "gpu/buffer.h"
#include "gpu/context.h"
#include "io/atomic_file.h"
#include "morph/morph_pass.h"
#include "shared.h"

namespace vkmorph::cli {
namespace {

struct ExportOptions {
    RenderJob job;
    double t = 0.5;
};

// The segment's shared mesh with its vertices where the GPU morph pass puts them at t.
Mesh morphOnGpu(gpu::Context& context, const MorphSegment& segment, float t) {
    MorphPass pass(context, segment.start, segment.end, segment.options);
    context.submitOnce([&](VkCommandBuffer cmd) { pass.record(cmd, t); });
    std::vector<std::byte> bytes = gpu::downloadBuffer(context, pass.output());
    std::vector<float> v(bytes.size() / sizeof(float));
    std::memcpy(v.data(), bytes.data(), bytes.size());

    Mesh mesh = segment.start;
    mesh.source = "morph";
    for (std::size_t i = 0; i < mesh.vertexCount(); ++i) {
        const float* p = &v[i * MORPHED_VERTEX_FLOATS];
        mesh.positions[i] = {p[0], p[1], p[2]};
        mesh.normals[i] = {p[3], p[4], p[5]};
    }
    auto download = [&](const gpu::Buffer* buffer, auto& into) {
        if (!buffer) {
            into.clear();
            return;
        }
        std::vector<std::byte> data = gpu::downloadBuffer(context, *buffer);
        into.resize(mesh.vertexCount());
        std::memcpy(into.data(), data.data(), into.size() * sizeof(into[0]));
    };
    download(pass.colors(), mesh.colors);
    download(pass.texcoords(), mesh.texcoords);
    return mesh;
}

int exportMorph(const ExportOptions& options) {
    if (!(options.t >= 0.0 && options.t <= 1.0))
        throw Error(ErrorKind::Usage, "--t " + std::to_string(options.t) + ": must be between 0 and 1");
    const RenderJob& job = options.job;
    if (job.out.empty()) throw Error(ErrorKind::Usage, "--out: the OBJ file to write");
    std::vector<std::string> warnings;
    PreparedMorph morph = prepareMorph(job, &warnings);
    if (!job.quiet)
        for (const std::string& w : warnings) std::fprintf(stderr, "vkmorph: warning: %s\n", w.c_str());

    auto segments = std::uint32_t(morph.segments.size());
    double u = options.t * segments;
    std::uint32_t segment = std::min(std::uint32_t(u), segments - 1);
    float t = float(u - segment);

    gpu::Context context({.validation = job.validate, .device = job.device});
    Mesh mesh = morphOnGpu(context, morph.segments[segment], t);
    std::ostringstream text;
    writeObj(text, mesh);
    std::string obj = text.str();
    writeFileAtomic(job.out, std::span(reinterpret_cast<const std::uint8_t*>(obj.data()), obj.size()));
    if (context.validationMessageCount() > 0) {
        std::fprintf(stderr, "vkmorph: error: %u validation messages\n", context.validationMessageCount());
        return 1;
    }
    if (!job.quiet)
        std::printf("vkmorph: wrote %s: the morph at t = %g (%zu vertices, %zu triangles; %s)\n", job.out.c_str(),
                    options.t, mesh.vertexCount(), mesh.triangleCount(), morph.methods[segment].c_str());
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
