#include "cli/bench_run.h"

#include <algorithm>
#include <chrono>
#include <system_error>

#include "cli/option_values.h"

namespace vkmorph::bench {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Frames to measure: at least options.minFrames, then until options.seconds have passed, at most maxFrames.
template <class Frame>
std::uint32_t repeat(const BenchOptions& options, Frame frame) {
    Clock::time_point start = Clock::now();
    std::uint32_t n = 0;
    while (n < options.maxFrames && (n < options.minFrames || millisecondsSince(start) < options.seconds * 1e3))
        frame(n++);
    return n;
}

} // namespace

double BenchRow::slowestStageMs(std::uint32_t encoderThreads) const {
    return std::max(frameMs(), encode.median / std::max(1u, encoderThreads));
}

BenchRow measureRow(Engine& engine, const std::string& model, Morph morph, std::size_t edges, const RenderModes& modes,
                    const BenchOptions& options) {
    BenchRow row;
    row.model = model;
    row.mode = toString(modes);
    row.width = options.width;
    row.height = options.height;
    const CorrespondenceReport& shared = morph.report(0);
    row.vertices = shared.vertices;
    row.triangles = shared.triangles;
    row.edges = edges;
    row.buildMs = 1000.0 * shared.seconds;

    RenderSettings settings;
    settings.width = options.width;
    settings.height = options.height;
    settings.modes = modes;
    settings.vertexSize = options.vertexSize;
    settings.raster = options.raster;
    Renderer renderer(engine, std::move(morph), settings);
    row.setup = renderer.setupStages();
    RgbaImage frame;
    {
        const auto first = std::chrono::steady_clock::now();
        renderer.render(0.25, frame);
        row.firstFrameMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - first).count();
    }
    renderer.render(0.75, frame); // warm-up: first-use compilation, caches

    std::vector<double> morphMs, cull, raster, readback, encode, serial;
    auto at = [&](std::uint32_t n) { return ((n % 16) + 0.5) / 16.0; }; // t across the morph
    FrameTimings last;
    row.frames = repeat(options, [&](std::uint32_t n) {
        last = renderer.renderMeasured(at(n), frame);
        morphMs.push_back(last.morphMs);
        cull.push_back(last.cullMs);
        raster.push_back(last.rasterMs);
        readback.push_back(last.readbackMs);
        Clock::time_point start = Clock::now();
        std::vector<std::uint8_t> png = encodePng(frame);
        encode.push_back(millisecondsSince(start));
        start = Clock::now();
        renderer.render(at(n + 1), frame);
        serial.push_back(millisecondsSince(start));
        if (options.afterFrame) options.afterFrame(row);
    });
    row.bytesPerVertex = last.morphBytesPerVertex;
    row.morph = summarize(morphMs);
    row.cull = summarize(cull);
    if (modes.surface || modes.hiddenLine) {
        row.trianglesKept = last.trianglesKept;
        row.culled = last.culled;
    }
    row.raster = summarize(raster);
    row.readback = summarize(readback);
    row.encode = summarize(encode);
    row.serial = summarize(serial);

    // The pipelined path as `vkmorph render` runs it, into real files. Timed from the first frame received to
    // the last written, so that the frames in flight at the start do not count as a cost of the steady state.
    std::uint32_t frames = std::max(row.frames, 6u);
    std::filesystem::create_directories(options.scratch);
    {
        FrameWriter writer({.out = (options.scratch / "frame_%06d.png").string(),
                            .frameCount = frames,
                            .width = options.width,
                            .height = options.height,
                            .encoderThreads = options.encoderThreads});
        std::vector<double> times(frames);
        for (std::uint32_t n = 0; n < frames; ++n) times[n] = at(n);
        Clock::time_point firstReceived;
        renderer.renderFrames(times, [&](std::size_t n, const RgbaImage& received) {
            if (n == 0) firstReceived = Clock::now();
            writer.write(std::uint32_t(n), received);
        });
        writer.finish();
        row.pipelinedMs = millisecondsSince(firstReceived) / double(frames - 1);
    }
    std::error_code ignored;
    for (const auto& entry : std::filesystem::directory_iterator(options.scratch, ignored))
        std::filesystem::remove(entry.path(), ignored);
    return row;
}

BenchRow referenceRow(const std::string& model, std::size_t vertices, std::vector<double> ms,
                      const BenchOptions& options) {
    BenchRow row;
    row.model = model;
    row.vertices = vertices;
    row.mode = "morph-ref";
    row.width = options.width;
    row.height = options.height;
    row.frames = std::uint32_t(ms.size());
    row.morph = summarize(std::move(ms));
    row.bytesPerVertex = 96;
    return row;
}

} // namespace vkmorph::bench
