#include <algorithm>
#include <charconv>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/environment.h"
#include "cli/interrupt.h"
#include "cli/option_values.h"
#include "cli/progress.h"
#include "cli/render_job.h"
#include "cli/report_page.h"

namespace vkmorph::cli {
namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::uint32_t parseNumber(const std::string& option, const std::string& text, const std::string& part) {
    std::uint32_t value = 0;
    auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || ec != std::errc() || ptr != part.data() + part.size())
        throw Error(ErrorKind::Usage, "--" + option + " " + text + ": expected " +
                                          (option == "shard" ? "I/N, e.g. 0/4" : "A:B, e.g. 0:100"));
    return value;
}

// The frames this process renders: all of them, a shard, a range, or both.
std::vector<std::uint32_t> selectFrames(const RenderJob& job, std::uint32_t frameCount) {
    std::uint32_t first = 0, last = frameCount, shard = 0, shards = 1;
    if (!job.framesRange.empty()) {
        std::size_t colon = job.framesRange.find(':');
        std::string a = job.framesRange.substr(0, colon);
        std::string b = colon == std::string::npos ? "" : job.framesRange.substr(colon + 1);
        first = parseNumber("frames-range", job.framesRange, a);
        last = parseNumber("frames-range", job.framesRange, b);
        if (first >= last || last > frameCount)
            throw Error(ErrorKind::Usage, "--frames-range " + job.framesRange + ": must satisfy A < B <= " +
                                              std::to_string(frameCount) + " (the frame count)");
    }
    if (!job.shard.empty()) {
        std::size_t slash = job.shard.find('/');
        shard = parseNumber("shard", job.shard, job.shard.substr(0, slash));
        shards = parseNumber("shard", job.shard, slash == std::string::npos ? "" : job.shard.substr(slash + 1));
        if (shards == 0 || shard >= shards)
            throw Error(ErrorKind::Usage, "--shard " + job.shard + ": I/N needs 0 <= I < N");
    }
    std::vector<std::uint32_t> frames;
    for (std::uint32_t i = first; i < last; ++i)
        if (i % shards == shard) frames.push_back(i);
    return frames;
}

// A glTF's own morph: its base and targets as blend shapes, and the weights of each frame.
struct SceneMorph {
    std::optional<Morph> morph;
    std::vector<std::vector<float>> weights; // per frame
    std::string what;                        // for the summary line
};

std::string weightsText(const std::vector<float>& w) {
    std::string s;
    for (float x : w) s += (s.empty() ? "" : ",") + formatNumber(x);
    return s;
}

// The job plays a mesh's morph targets when it names one mesh that has them; --weights and --animation need one.
std::optional<SceneMorph> sceneMorph(const RenderJob& job, std::vector<std::string>& warnings) {
    const bool asked = !job.weights.empty() || !job.animation.empty();
    if (job.meshes.size() != 1) {
        if (asked)
            throw Error(ErrorKind::Usage, std::string(job.weights.empty() ? "--animation" : "--weights") +
                                              ": plays the morph targets of one glTF mesh, not a morph between files");
        return std::nullopt;
    }
    Mesh base = Mesh::load(job.meshes.front());
    const std::size_t targets = base.targetCount();
    if (targets == 0) {
        if (asked)
            throw Error(ErrorKind::Usage, std::string(job.weights.empty() ? "--animation" : "--weights") + ": " +
                                              job.meshes.front() + " has no morph targets");
        return std::nullopt;
    }
    if (job.t) throw Error(ErrorKind::Usage, "--t: a glTF's morph is played by --weights or --animation");
    if (!job.report.empty()) throw Error(ErrorKind::Usage, "--report: not for a glTF's own morph");
    if (!job.weights.empty() && !job.animation.empty())
        throw Error(ErrorKind::Usage, "--weights and --animation both set: choose one");
    const MeshInfo info = base.info();
    warnings.insert(warnings.end(), info.warnings.begin(), info.warnings.end());
    SceneMorph scene;
    if (!job.weights.empty()) {
        if (job.weights.size() != targets)
            throw Error(ErrorKind::Usage, "--weights " + weightsText(job.weights) + ": " + job.meshes.front() +
                                              " has " + std::to_string(targets) + " morph targets, one weight each");
        scene.weights = {job.weights};
        scene.what = "weights " + weightsText(job.weights);
    } else {
        // The animation asked for (index or name), else the first that moves the weights, else the default weights.
        std::optional<std::size_t> chosen;
        for (std::size_t a = 0; a < info.animations.size(); ++a) {
            const bool named = !job.animation.empty() &&
                               (info.animations[a].name == job.animation || std::to_string(a) == job.animation);
            if (named || (job.animation.empty() && info.animations[a].movesWeights && !chosen)) chosen = a;
            if (named) break;
        }
        if (!job.animation.empty() && !chosen)
            throw Error(ErrorKind::Usage, "--animation " + job.animation + ": " + job.meshes.front() +
                                              " has no animation of that index or name (vkmorph info lists them)");
        if (chosen && !info.animations[*chosen].movesWeights)
            throw Error(ErrorKind::Usage, "--animation " + job.animation + ": it does not move the morph's weights");
        if (chosen) {
            const AnimationInfo& a = info.animations[*chosen];
            const double frames = std::floor(a.duration * job.fps + 1e-6) + 1.0;
            if (!(frames <= double(kMaxFrames)))
                throw Error(ErrorKind::Usage, "--fps " + formatNumber(job.fps) + ": " + formatNumber(a.duration) +
                                                  " s at this rate is more than " + std::to_string(kMaxFrames) + " frames");
            for (std::uint32_t i = 0; i < std::uint32_t(frames); ++i)
                scene.weights.push_back(base.animationWeights(*chosen, std::min(i / job.fps, a.duration)));
            const bool unnamed = a.name == "animation " + std::to_string(*chosen);
            scene.what = (unnamed ? a.name : "animation '" + a.name + "'") + " (" + formatNumber(a.duration) + " s at " + formatNumber(job.fps) + " fps)";
        } else {
            scene.weights = {base.defaultWeights()};
            scene.what = "default weights " + weightsText(scene.weights.front());
        }
    }
    std::vector<Mesh> shapes;
    for (std::size_t k = 0; k < targets; ++k) shapes.push_back(base.target(k));
    scene.morph = Morph::blendShapes(std::move(base), std::move(shapes));
    return scene;
}

} // namespace

int renderJob(const RenderJob& job, Engine* shared) {
    if (job.frames == 0 || job.frames > kMaxFrames)
        throw Error(ErrorKind::Usage, "--frames " + std::to_string(job.frames) + ": must be 1.." +
                                          std::to_string(kMaxFrames));
    if (job.t && !(*job.t >= 0.0 && *job.t <= 1.0))
        throw Error(ErrorKind::Usage, "--t " + formatNumber(*job.t) + ": must be between 0 and 1");
    RenderSettings settings = toRenderSettings(job);
    const bool stream = job.out == "-";
    const bool video = stream || (job.out.size() > 4 && job.out.ends_with(".y4m"));
    if (stream && ::isatty(STDOUT_FILENO))
        throw Error(ErrorKind::Usage, "--out -: the frames are a binary stream, and stdout is a terminal: pipe it "
                                      "(vkmorph render -o - | ffmpeg -i - -pix_fmt yuv420p morph.mp4) or redirect it "
                                      "(vkmorph render -o - > morph.y4m)");
    if (video && job.format != "rgba" && (settings.width % 2 || settings.height % 2) && !job.quiet)
        std::fprintf(stderr, "vkmorph: warning: %ux%u has an odd side: a yuv420p video (H.264, H.265) needs even "
                             "sides (--size %ux%u, or ffmpeg -vf pad=ceil(iw/2)*2:ceil(ih/2)*2)\n",
                     settings.width, settings.height, settings.width + settings.width % 2,
                     settings.height + settings.height % 2);

    // Everything that can be wrong with the input is found before anything is written.
    std::vector<std::string> warnings;
    auto clock = std::chrono::steady_clock::now();
    ReportFacts facts;
    std::optional<SceneMorph> scene = sceneMorph(job, warnings);
    Morph morph = scene ? std::move(*scene->morph)
                        : prepareMorph(job, &warnings, job.report.empty() ? nullptr : &facts.meshes);
    facts.timings.prepareMs = millisecondsSince(clock);
    if (!job.quiet)
        for (const std::string& w : warnings) std::fprintf(stderr, "vkmorph: warning: %s\n", w.c_str());
    const std::uint32_t frameCount = scene ? std::uint32_t(scene->weights.size()) : job.t ? 1 : framesToRender(job);
    std::vector<double> times = scene    ? std::vector<double>(frameCount, 0.0)
                                : job.t ? std::vector<double>{*job.t}
                                        : sequenceTimes(morph, frameCount, job.hold);
    // Only a report: no frames of its own.
    std::optional<FrameWriter> writer;
    if (!job.out.empty() || !job.sheet.empty() || job.report.empty())
        writer.emplace(OutputSettings{
            .out = job.out,
            .format = job.format,
            .sheet = job.sheet,
            .sheetColumns = job.sheetColumns,
            .frameCount = frameCount,
            .width = settings.width,
            .height = settings.height,
            .fps = job.fps,
            .loopCount = job.loop ? 0u : 1u, // a morph that returns to its start plays for ever, else once
            .quality = job.quality ? std::optional<float>(float(*job.quality)) : std::nullopt,
            .dither = job.dither,
            .encoderThreads = encoderThreads(),
        });
    std::unique_ptr<ReportWriter> report;
    if (!job.report.empty())
        report = std::make_unique<ReportWriter>(job.report, job, frameCount, settings.width, settings.height);

    const OutputSettings output{.out = job.out, .format = job.format, .frameCount = frameCount,
                                .width = settings.width, .height = settings.height};
    std::vector<std::filesystem::path> stale = staleFrames(output);
    std::vector<std::uint32_t> selected = selectFrames(job, frameCount);
    bool partial = selected.size() != frameCount;
    if (partial && ((writer && !writer->framesStandAlone()) || report))
        throw Error(ErrorKind::Usage, "--shard and --frames-range write numbered PNG files: not a stream, an "
                                      "animation, a video, a sheet or a report");
    if (selected.empty()) throw Error(ErrorKind::Usage, "--shard " + job.shard + ": no frames in this shard");
    std::vector<double> selectedTimes;
    for (std::uint32_t frame : selected) selectedTimes.push_back(times[frame]);

    std::string names;
    for (std::size_t k = 0; k < morph.keyframeCount(); ++k) names += (names.empty() ? "" : " -> ") + morph.keyframeSource(k);
    if (job.loop) names += " -> " + morph.keyframeSource(0);
    if (job.meshes.size() == 1) names = job.meshes.front();
    if (scene) names += ", " + scene->what;

    if (report) {
        clock = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < morph.segmentCount(); ++i)
            facts.segments.push_back({.from = morph.keyframeSource(i),
                                      .to = morph.keyframeSource((i + 1) % morph.keyframeCount()),
                                      .correspondence = morph.report(i),
                                      .fidelity = morph.fidelity(i)});
        facts.timings.fidelityMs = millisecondsSince(clock);
        facts.title = names;
    }

    clock = std::chrono::steady_clock::now();
    std::optional<Engine> own;
    if (!shared) own.emplace(openEngine(job.device, job.validate));
    Engine& engine = shared ? *shared : *own;
    std::uint32_t messagesBefore = engine.validationMessages();
    Renderer renderer(engine, std::move(morph), settings);
    facts.timings.deviceMs = millisecondsSince(clock);
    facts.device = engine.deviceName();

    if (job.clean) {
        for (const std::filesystem::path& file : stale) std::filesystem::remove(file);
        stale.clear();
    }
    installInterruptHandlers();
    ProgressReporter progress(std::uint32_t(selected.size()), {.quiet = job.quiet});
    // Pipelined: frames are submitted ahead, so the device draws the next frames while this thread writes out
    // the oldest one.
    clock = std::chrono::steady_clock::now();
    const auto take = [&](std::size_t n, const RgbaImage& frame) {
        if (writer) writer->write(selected[n], frame);
        if (report) report->write(selected[n], frame);
        progress.update(std::uint32_t(n + 1));
        if (int signal = interruptSignal())
            throw Error(ErrorKind::Runtime, "interrupted by signal " + std::to_string(signal) + " after " +
                                                std::to_string(n + 1) + " of " + std::to_string(selected.size()) +
                                                " frames; the frames written are complete");
    };
    if (scene) {
        // Blend shapes: the compute pass forms base + sum_k w_k * delta_k for each frame's weights.
        for (std::size_t n = 0; n < selected.size(); ++n) take(n, renderer.render(std::span(scene->weights[selected[n]])));
    } else {
        renderer.renderFrames(selectedTimes, take);
    }
    if (std::uint32_t messages = engine.validationMessages() - messagesBefore) {
        std::fprintf(stderr, "vkmorph: error: %u validation messages\n", messages);
        return 1;
    }
    facts.timings.renderMs = millisecondsSince(clock);
    clock = std::chrono::steady_clock::now();
    if (writer) writer->finish();
    if (report) report->finish(facts, millisecondsSince(clock));
    progress.finish();
    if (!stale.empty() && !job.quiet)
        std::fprintf(stderr, "vkmorph: warning: %zu file%s beside the frames match the output's pattern beyond its last "
                             "frame (%s%s), left by an earlier run: a tool reading the pattern takes them too; --clean "
                             "removes them\n", stale.size(), stale.size() == 1 ? "" : "s", stale.front().c_str(),
                     stale.size() > 1 ? (" .. " + stale.back().filename().string()).c_str() : "");
    if (!job.quiet) {
        // stdout may be carrying the frames themselves.
        std::string what = writer ? writer->describe() : "";
        if (report) what += (what.empty() ? "report " : ", report ") + report->describe();
        std::fprintf(job.out == "-" ? stderr : stdout, "vkmorph: rendered %s on %s: %u frame%s of %ux%u: %s\n",
                     names.c_str(), engine.deviceName().c_str(), std::uint32_t(selected.size()),
                     selected.size() == 1 ? "" : "s", settings.width,
                     settings.height, partial ? ("selected frames of " + what).c_str() : what.c_str());
    }
    return 0;
}

namespace {

struct RenderCommand {
    RenderJob job;
    std::unique_ptr<RenderJobOptions> options;
};

} // namespace

void addRenderCommand(CLI::App& app, Action& run) {
    auto command = std::make_shared<RenderCommand>();
    CLI::App* cmd = app.add_subcommand(
        "render", "Render frames of A.obj morphing into B.obj [into C.obj ...] (one mesh: that mesh; none: the built-in demo morph)");
    command->options = std::make_unique<RenderJobOptions>(*cmd, command->job);
    cmd->callback([&run, command] {
        run = [command] {
            command->options->applyJobFile();
            if (command->options->printJobRequested()) {
                toRenderSettings(command->job); // a job that cannot run is not printed either
                RenderJob effective = command->job;
                effective.frames = framesToRender(effective);
                std::fputs(toJson(effective).c_str(), stdout);
                return 0;
            }
            return renderJob(command->job, nullptr);
        };
    });
}

} // namespace vkmorph::cli
