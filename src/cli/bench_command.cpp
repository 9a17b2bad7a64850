// `vkmorph bench`: morph throughput against vertex count, per stage, per mode (see README: Performance).
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/bench_report.h"
#include "cli/commands.h"
#include "cli/environment.h"
#include "cli/option_values.h"
#include "cli/render_job.h"

namespace vkmorph::cli {
namespace {

namespace fs = std::filesystem;

// The original program's table (8 .. 40,062 vertices), then far larger.
const char* const kDefaultCounts =
    "8,281,1136,2210,5530,7338,10194,25075,35986,40062,100000,250000,1000000,4000000,16000000";

struct BenchCommand {
    std::string counts = kDefaultCounts;
    bool countsGiven = false;
    std::string model, modelEnd;
    std::string grids; // comma-separated volume grid sizes for the model pair
    std::string align; // the volume rows' alignment (empty: bounds, the default)
    std::string modes = "surface,wire,wire+points";
    std::string raster;            // comma-separated raster paths, each row in each; empty: auto, unlabelled
    std::string size = "512x512";
    std::uint32_t frames = 5;
    float vertexSize = 5.0f;
    double seconds = 1.0;
    int encoderThreads = -1;
    std::string csv, json;
    bool noStream = false, noStartup = false;
    std::string device;
    bool validate = false;
};

std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t comma = text.find(',', start);
        if (comma == std::string::npos) comma = text.size();
        if (comma > start) parts.push_back(text.substr(start, comma - start));
        start = comma + 1;
    }
    return parts;
}

// "10194", "100k", "16M".
std::size_t parseCount(const std::string& text) {
    std::size_t value = 0, scale = 1;
    std::string digits = text;
    if (!digits.empty() && (digits.back() == 'k' || digits.back() == 'K')) scale = 1000, digits.pop_back();
    else if (!digits.empty() && digits.back() == 'M') scale = 1000000, digits.pop_back();
    auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || ec != std::errc() || ptr != digits.data() + digits.size() || value == 0 ||
        value > (std::size_t(1) << 31) / scale)
        throw Error(ErrorKind::Usage, "--counts: \"" + text + "\" is not a vertex count (e.g. 10194, 100k, 16M)");
    return value * scale;
}

// The generated sphere -> rounded cube pair, vertex by vertex: the sphere as the base shape and the cube as its one
// target (nothing is copied or built; the normals are blended, not recomputed).
// With the edge count of the mesh drawn.
std::pair<Morph, std::size_t> generatedMorph(std::size_t vertices, const RenderModes& modes) {
    auto [sphere, cube] = Mesh::generatedPair(vertices, modes.wire || modes.points || modes.hiddenLine);
    std::size_t edges = sphere.edgeCount();
    std::vector<Mesh> targets;
    targets.push_back(std::move(cube));
    return {Morph::blendShapes(std::move(sphere), std::move(targets)), edges};
}

// A model to another (through the correspondence `vkmorph render` would use), or to itself scaled by 1.5 about
// the centre of its bounds.
std::pair<Morph, std::size_t> modelMorph(const BenchCommand& c, std::vector<StageTime>& load) {
    auto loaded = [&load](const std::string& path) {
        Mesh mesh = Mesh::load(path);
        for (const StageTime& s : mesh.loadStages())
            load.push_back({fs::path(path).filename().string() + ": " + s.stage, s.ms});
        return mesh;
    };
    Mesh start = loaded(c.model);
    auto withEdges = [](Morph morph) {
        std::size_t edges = morph.segmentStart(0).edges.size() / 2;
        return std::pair<Morph, std::size_t>{std::move(morph), edges};
    };
    if (!c.modelEnd.empty()) return withEdges(Morph({start, loaded(c.modelEnd)}));
    Mesh end;
    {
        MeshInfo info = start.info();
        Vec3 center{(info.bounds.min.x + info.bounds.max.x) / 2, (info.bounds.min.y + info.bounds.max.y) / 2,
                    (info.bounds.min.z + info.bounds.max.z) / 2};
        std::vector<float> p(start.positions().begin(), start.positions().end());
        for (std::size_t i = 0; i < p.size(); i += 3) {
            p[i] = center.x + 1.5f * (p[i] - center.x);
            p[i + 1] = center.y + 1.5f * (p[i + 1] - center.y);
            p[i + 2] = center.z + 1.5f * (p[i + 2] - center.z);
        }
        end = Mesh::fromArrays(p, start.triangles(), start.normals(), start.source());
    }
    return withEdges(Morph({start, end}, {.align = Alignment::None}));
}

// "64,128,192": volume grid sizes, each in the range MorphSettings::grid takes.
std::vector<std::uint32_t> parseGrids(const std::string& text) {
    std::vector<std::uint32_t> grids;
    for (const std::string& part : split(text)) {
        std::uint32_t value = 0;
        auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
        if (ec != std::errc() || ptr != part.data() + part.size() || value < 16 || value > 512)
            throw Error(ErrorKind::Usage, "--grids: \"" + part + "\" is not a grid size from 16 to 512");
        grids.push_back(value);
    }
    if (grids.empty()) throw Error(ErrorKind::Usage, "--grids: no grid size given");
    return grids;
}

void writeOutput(const std::string& path, const std::string& text) {
    if (path.empty()) return;
    saveFile(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

int runBench(const BenchCommand& c) {
    bench::BenchOptions options;
    parseSize("size", c.size, options.width, options.height);
    if (c.frames == 0) throw Error(ErrorKind::Usage, "--frames must be at least 1");
    if (!(c.seconds >= 0 && c.seconds <= 3600)) throw Error(ErrorKind::Usage, "--seconds must be in [0, 3600]");
    options.minFrames = c.frames;
    options.maxFrames = std::max(options.maxFrames, c.frames); // --frames is at least: past the usual most too
    options.seconds = c.seconds;
    if (!(c.vertexSize > 0.0f && c.vertexSize <= 256.0f))
        throw Error(ErrorKind::Usage, "--vertex-size must be in (0, 256] pixels");
    options.vertexSize = c.vertexSize;
    options.encoderThreads = c.encoderThreads >= 0 ? std::uint32_t(c.encoderThreads) : encoderThreads();
    options.raster = rasterSettings();
    std::vector<std::string> paths = split(c.raster);
    const std::vector<std::string> pathNames = {"auto", "graphics", "compute"};
    for (const std::string& p : paths) parseChoice("raster", p, pathNames);
    bool labelled = !paths.empty();
    if (paths.empty()) paths.push_back("auto");
    std::vector<RenderModes> modes;
    for (const std::string& m : split(c.modes)) modes.push_back(parseModes("modes", m));
    if (modes.empty()) throw Error(ErrorKind::Usage, "--modes: no mode given");
    std::vector<std::size_t> counts;
    if (c.model.empty() || c.countsGiven)
        for (const std::string& n : split(c.counts)) counts.push_back(parseCount(n));
    if (!c.modelEnd.empty() && c.model.empty()) throw Error(ErrorKind::Usage, "--model-end needs --model");
    std::vector<std::uint32_t> grids;
    if (!c.grids.empty()) {
        if (c.modelEnd.empty()) throw Error(ErrorKind::Usage, "--grids needs --model and --model-end");
        grids = parseGrids(c.grids);
    }
    if (!c.align.empty() && grids.empty()) throw Error(ErrorKind::Usage, "--align needs --grids");
    const auto align = Alignment(parseChoice("align", c.align.empty() ? "bounds" : c.align, kAlignmentNames));

    std::error_code error;
    fs::path scratch = fs::temp_directory_path(error) / ("vkmorph-bench-" + std::to_string(::getpid()));
    struct Cleanup {
        fs::path dir;
        ~Cleanup() {
            std::error_code ignored;
            fs::remove_all(dir, ignored);
        }
    } cleanup{scratch};
    options.scratch = scratch / "frames";

    bench::BenchReport report;
    report.encoderThreads = options.encoderThreads;
    const char* lp = std::getenv("LP_NUM_THREADS");
    report.lavapipeThreads = lp && *lp ? lp : "default";
    // The startup probe first: the children must not share the machine with the rows.
    if (!c.noStartup) {
        fs::create_directories(scratch);
        report.startup = bench::measureStartup("/proc/self/exe", options.width, options.height, scratch, 3,
                                               c.device);
    }
    if (!c.noStream) report.stream = bench::measureStream();

    Engine engine = openEngine(c.device, c.validate);
    report.device = engine.device().name;
    report.driver = engine.device().driver;
    printSummary(stdout, report);
    bool header = true;
    std::vector<StageTime> load; // of the model files, for the rows that load them
    auto run = [&](const std::string& model, auto make) {
        for (const RenderModes& m : modes) {
            // Each path in turn on the same morph, so that they are compared in the same run.
            for (const std::string& path : paths) {
                load.clear();
                auto [morph, edges] = make(m);
                bench::BenchOptions rowOptions = options;
                rowOptions.raster.path = RasterPath(parseChoice("raster", path, pathNames));
                report.rows.push_back(bench::measureRow(engine, model, std::move(morph), edges, m, rowOptions));
                if (labelled) report.rows.back().mode += "/" + path;
                report.rows.back().load = load;
                printRow(stdout, report, report.rows.back(), header);
                printStages(stdout, report.rows.back());
                header = false;
            }
        }
    };
    for (std::size_t n : counts) {
        // The reference morph at the rows' own vertex count, once after each of their measured frames.
        std::optional<ReferenceMorph> reference;
        std::vector<double> referenceMs;
        options.afterFrame = [&](const bench::BenchRow& row) {
            if (!reference && ReferenceMorph::fits(engine, row.vertices)) reference.emplace(engine, row.vertices);
            if (!reference) return;
            float t = float(referenceMs.size() % 16 + 0.5) / 16.0f;
            if (referenceMs.empty()) reference->measure(t); // warm-up: the first use compiles
            referenceMs.push_back(reference->measure(t));
        };
        run("generated", [&](const RenderModes& m) { return generatedMorph(n, m); });
        options.afterFrame = nullptr;
        if (!referenceMs.empty()) {
            report.rows.push_back(bench::referenceRow("generated", reference->vertices(), referenceMs, options));
            printRow(stdout, report, report.rows.back(), false);
        }
    }
    if (!c.model.empty()) {
        std::string name = fs::path(c.model).filename().string();
        if (!c.modelEnd.empty()) name += "->" + fs::path(c.modelEnd).filename().string();
        if (grids.empty()) run(name, [&](const RenderModes&) { return modelMorph(c, load); });
        else { // the pair as a volume at each grid, in place of its frame rows
            Mesh start = Mesh::load(c.model), end = Mesh::load(c.modelEnd);
            for (std::uint32_t grid : grids) {
                report.volumeRows.push_back(bench::measureVolumeRow(engine, name, start, end, grid, align, options));
                bench::printVolumeRow(stdout, report.volumeRows.back(), report.volumeRows.size() == 1);
            }
        }
    }
    // The frame rows, then (after an empty line when there are both) the volume rows, each table with its header.
    std::string csv;
    if (!report.rows.empty() || report.volumeRows.empty()) {
        csv = bench::csvHeader();
        for (const bench::BenchRow& row : report.rows) csv += bench::csvLine(report, row);
    }
    if (!report.volumeRows.empty()) {
        csv += csv.empty() ? bench::volumeCsvHeader() : "\n" + bench::volumeCsvHeader();
        for (const bench::VolumeRow& row : report.volumeRows) csv += bench::volumeCsvLine(report.device, row);
    }
    printReferenceSummary(stdout, report);
    writeOutput(c.csv, csv);
    writeOutput(c.json, bench::toJson(report));
    if (std::uint32_t messages = engine.validationMessages()) {
        std::fprintf(stderr, "vkmorph: error: %u validation messages\n", messages);
        return 1;
    }
    return 0;
}

} // namespace

void addBenchCommand(CLI::App& app, Action& run) {
    auto c = std::make_shared<BenchCommand>();
    CLI::App* cmd = app.add_subcommand(
        "bench", "Measure morph and frame throughput against vertex count, per stage and per mode");
    cmd->add_option("--counts", c->counts, "Vertex counts of the generated sphere -> rounded cube morph, e.g. "
                                            "10194,100k,1M (default: the original program's table, then up to 16M)")
        ->each([c](const std::string&) { c->countsGiven = true; });
    cmd->add_option("--model", c->model, "Also measure this OBJ model, morphing into --model-end or into itself "
                                         "scaled by 1.5 (then only the model, unless --counts is given)");
    cmd->add_option("--model-end", c->modelEnd, "The model --model morphs into");
    cmd->add_option("--grids", c->grids,
                    "Comma-separated volume grid sizes, e.g. 64,128,192: measure --model -> --model-end as a "
                    "volumetric morph on each (field build, blend and surface nets per frame, triangles made, the "
                    "fields' fidelity), in place of the pair's frame rows");
    cmd->add_option("--align", c->align,
                    "How the volume rows align --model-end onto --model: none, center, bounds or principal "
                    "(default bounds; needs --grids)");
    cmd->add_option("--modes", c->modes, "Comma-separated render modes (default surface,wire,wire+points)");
    cmd->add_option("--raster", c->raster,
                    "Comma-separated raster paths, each row measured on each in turn and labelled MODE/PATH: auto, "
                    "graphics, compute (default: auto, unlabelled)");
    cmd->add_option("-s,--size", c->size, "Frame size WxH (default 512x512)");
    cmd->add_option("--vertex-size", c->vertexSize, "Marker size in pixels in point modes (default 5, as render)");
    cmd->add_option("--frames", c->frames, "Measured frames per row, at least (default 5)");
    cmd->add_option("--seconds", c->seconds, "Keep measuring a row for this long (default 1)");
    cmd->add_option("--encoder-threads", c->encoderThreads,
                    "PNG encoder threads of the pipelined path (default: VKMORPH_ENCODER_THREADS, else 1)");
    cmd->add_option("--csv", c->csv, "Write the rows as CSV to this file");
    cmd->add_option("--json", c->json, "Write everything as JSON to this file");
    cmd->add_flag("--no-stream", c->noStream, "Skip the STREAM memory-bandwidth probe");
    cmd->add_flag("--no-startup", c->noStartup, "Skip the cold and warm start-up probe");
    cmd->add_option("--device", c->device, "Vulkan device by index or name (see `vkmorph devices`)");
    cmd->add_flag("--validate", c->validate, "Run under the Vulkan validation layer (slow; for testing)");
    cmd->callback([&run, c] { run = [c] { return runBench(*c); }; });
}

} // namespace vkmorph::cli
