#include "bench/bench_run.h"

#include <algorithm>
#include <chrono>
#include <system_error>

#include "core/error.h"
#include "io/file_pattern.h"
#include "io/png.h"
#include "io/png_sequence_sink.h"
#include "shared.h"

namespace vkmorph::bench {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double morphBytesPerVertex(const MorphSegment& segment) {
    const Mesh& a = segment.start;
    const Mesh& b = segment.end;
    // Two shapes read (the other blend-shape weights are zero and skipped), the blended vertex written: each
    // MORPHED_VERTEX_FLOATS floats, as they move through memory (8 of them, for 6 that carry data).
    double bytes = 3.0 * MORPHED_VERTEX_FLOATS * sizeof(float);
    if (!a.colors.empty() && !b.colors.empty()) bytes += 3 * 12.0;
    if (!a.texcoords.empty() && !b.texcoords.empty()) bytes += 3 * 8.0;
    if (!segment.options.phase.empty()) bytes += 4.0;
    return bytes;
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

BenchRow measureRow(gpu::Context& context, const std::string& model, std::vector<MorphSegment> segments,
                    const RenderModes& modes, const BenchOptions& options) {
    if (segments.empty()) throw Error(ErrorKind::Usage, "a benchmark row needs a morph");
    BenchRow row;
    row.model = model;
    row.mode = toString(modes);
    row.width = options.width;
    row.height = options.height;
    const Mesh& start = segments[0].start;
    row.vertices = start.vertexCount();
    row.triangles = start.triangleCount();
    row.edges = start.edges.size();
    row.bytesPerVertex = morphBytesPerVertex(segments[0]);

    RenderSettings settings;
    settings.width = options.width;
    settings.height = options.height;
    settings.modes = modes;
    settings.vertexSize = options.vertexSize;
    MorphRenderer renderer(context, std::move(segments), settings);
    RgbaImage frame;
    for (float t : {0.25f, 0.75f}) renderer.renderFrame(t, frame); // warm-up: first-use compilation, caches

    std::vector<double> morph, cull, raster, readback, encode, serial;
    auto at = [&](std::uint32_t n) { return float((n % 16) + 0.5f) / 16.0f; }; // t across the morph
    row.frames = repeat(options, [&](std::uint32_t n) {
        MorphRenderer::StageTimes times = renderer.renderFrameMeasured(0, at(n), frame);
        morph.push_back(times.morph);
        cull.push_back(times.cull);
        raster.push_back(times.raster);
        readback.push_back(times.readback);
        Clock::time_point start = Clock::now();
        std::vector<std::uint8_t> png = encodePng(frame);
        encode.push_back(millisecondsSince(start));
        start = Clock::now();
        renderer.renderFrame(at(n + 1), frame);
        serial.push_back(millisecondsSince(start));
    });
    row.morph = summarize(morph);
    row.cull = summarize(cull);
    if (modes.surface || modes.hiddenLine) {
        MorphRenderer::TriangleCounts counts = renderer.surfaceTriangles(0);
        row.trianglesKept = counts.kept;
        row.culled = counts.culled;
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
        PngSequenceSink sink(FilePattern((options.scratch / "frame_%06d.png").string()), frames,
                             options.encoderThreads);
        Clock::time_point firstReceived;
        renderer.renderSequence(
            frames, [&](std::uint32_t n) { return FramePosition{.segment = 0, .t = at(n), .sequenceFraction = 0.0f}; },
            [&](std::uint32_t n, const RgbaImage& received) {
                if (n == 0) firstReceived = Clock::now();
                sink.write(n, received);
            });
        sink.finish();
        row.pipelinedMs = millisecondsSince(firstReceived) / double(frames - 1);
    }
    std::error_code ignored;
    for (const auto& entry : std::filesystem::directory_iterator(options.scratch, ignored))
        std::filesystem::remove(entry.path(), ignored);
    return row;
}

} // namespace vkmorph::bench
