#include "cli/bench_report.h"

#include <cinttypes>

#include <nlohmann/json.hpp>

namespace vkmorph::bench {

std::string number(double value, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

namespace {

double percentOfStream(const BenchReport& report, const BenchRow& row) {
    if (!report.stream || report.stream->gigabytesPerSecond <= 0) return 0;
    return 100.0 * row.morphGigabytesPerSecond() / report.stream->gigabytesPerSecond;
}

double efficiency(const BenchReport& report, const BenchRow& row) {
    return row.pipelinedMs > 0 ? row.slowestStageMs(report.encoderThreads) / row.pipelinedMs : 0;
}

nlohmann::json spread(const Spread& s) {
    return {{"median_ms", s.median}, {"p10_ms", s.p10}, {"p90_ms", s.p90}, {"samples", s.samples}};
}

// Counts as 8, 10.2k, 1.00M.
std::string shortCount(std::size_t n) {
    if (n >= 1000000) return number(double(n) / 1e6, 2) + "M";
    if (n >= 10000) return number(double(n) / 1e3, 1) + "k";
    return std::to_string(n);
}

} // namespace

std::string csvHeader() {
    return "device,model,vertices,triangles,edges,mode,width,height,frames,"
           "morph_ms,morph_p10,morph_p90,raster_ms,raster_p10,raster_p90,readback_ms,readback_p10,readback_p90,"
           "encode_ms,encode_p10,encode_p90,frame_ms,serial_ms,pipelined_ms,slowest_stage_ms,pipeline_efficiency,"
           "morph_vertices_per_s,raster_triangles_per_s,morph_gb_per_s,stream_gb_per_s,morph_pct_of_stream,"
           "cull_ms,cull_p10,cull_p90,triangles_kept,load_ms,setup_ms,first_frame_ms,build_ms\n";
}

std::string csvLine(const BenchReport& report, const BenchRow& row) {
    std::string line;
    auto add = [&](const std::string& field) { line += (line.empty() ? "" : ",") + field; };
    std::string device = report.device;
    for (char& c : device)
        if (c == ',') c = ';';
    add(device);
    add(row.model);
    add(std::to_string(row.vertices));
    add(std::to_string(row.triangles));
    add(std::to_string(row.edges));
    add(row.mode);
    add(std::to_string(row.width));
    add(std::to_string(row.height));
    add(std::to_string(row.frames));
    for (const Spread* s : {&row.morph, &row.raster, &row.readback, &row.encode}) {
        add(number(s->median));
        add(number(s->p10));
        add(number(s->p90));
    }
    add(number(row.frameMs()));
    add(number(row.serial.median));
    add(number(row.pipelinedMs));
    add(number(row.slowestStageMs(report.encoderThreads)));
    add(number(efficiency(report, row), 3));
    add(number(row.morphVerticesPerSecond(), 0));
    add(number(row.rasterTrianglesPerSecond(), 0));
    add(number(row.morphGigabytesPerSecond(), 3));
    add(report.stream ? number(report.stream->gigabytesPerSecond, 3) : "");
    add(report.stream ? number(percentOfStream(report, row), 2) : "");
    add(number(row.cull.median));
    add(number(row.cull.p10));
    add(number(row.cull.p90));
    add(std::to_string(row.trianglesKept));
    add(row.load.empty() ? "" : number(BenchRow::totalMs(row.load)));
    add(number(BenchRow::totalMs(row.setup)));
    add(number(row.firstFrameMs));
    add(number(row.buildMs, 1));
    return line + "\n";
}

static nlohmann::json stagesJson(const std::vector<StageTime>& stages) {
    nlohmann::json list = nlohmann::json::array();
    for (const StageTime& s : stages) list.push_back({{"stage", s.stage}, {"ms", s.ms}});
    return list;
}

static nlohmann::json volumeJson(const std::vector<VolumeRow>& rows) {
    nlohmann::json out = nlohmann::json::array();
    for (const VolumeRow& row : rows)
        out.push_back({{"model", row.model},
                       {"grid", row.grid},
                       {"align", row.align},
                       {"lattice", row.lattice},
                       {"build_ms", row.buildMs},
                       {"frames", row.frames},
                       {"volume", spread(row.volume)},
                       {"raster", spread(row.raster)},
                       {"triangles", row.triangles},
                       {"fidelity_start", row.fidelityStart},
                       {"fidelity_end", row.fidelityEnd},
                       {"middle_volume", row.middleVolume}});
    return out;
}

std::string toJson(const BenchReport& report) {
    nlohmann::json rows = nlohmann::json::array();
    for (const BenchRow& row : report.rows) {
        rows.push_back({
            {"model", row.model},
            {"vertices", row.vertices},
            {"triangles", row.triangles},
            {"edges", row.edges},
            {"mode", row.mode},
            {"width", row.width},
            {"height", row.height},
            {"frames", row.frames},
            {"morph", spread(row.morph)},
            {"cull", spread(row.cull)},
            {"triangles_kept", row.trianglesKept},
            {"culled", row.culled},
            {"raster", spread(row.raster)},
            {"readback", spread(row.readback)},
            {"encode", spread(row.encode)},
            {"serial_frame", spread(row.serial)},
            {"frame_ms", row.frameMs()},
            {"pipelined_ms", row.pipelinedMs},
            {"slowest_stage_ms", row.slowestStageMs(report.encoderThreads)},
            {"pipeline_efficiency", efficiency(report, row)},
            {"morph_bytes_per_vertex", row.bytesPerVertex},
            {"morph_vertices_per_s", row.morphVerticesPerSecond()},
            {"raster_triangles_per_s", row.rasterTrianglesPerSecond()},
            {"morph_gb_per_s", row.morphGigabytesPerSecond()},
            {"morph_pct_of_stream", percentOfStream(report, row)},
            {"build_ms", row.buildMs},
        });
        rows.back()["load_stages"] = stagesJson(row.load);
        rows.back()["setup_stages"] = stagesJson(row.setup);
        rows.back()["first_frame_ms"] = row.firstFrameMs;
    }
    nlohmann::json json = {
        {"device", report.device},
        {"driver", report.driver},
        {"lp_num_threads", report.lavapipeThreads},
        {"encoder_threads", report.encoderThreads},
        {"rows", rows},
    };
    if (!report.volumeRows.empty()) json["volume"] = volumeJson(report.volumeRows);
    if (report.stream)
        json["stream"] = {{"gb_per_s", report.stream->gigabytesPerSecond},
                          {"threads", report.stream->threads},
                          {"elements", report.stream->elements},
                          {"trials", report.stream->trials},
                          {"kernel", "add: a[i] = b[i] + c[i], doubles, 24 bytes per element"}};
    if (report.startup)
        json["startup"] = {{"cold", spread(report.startup->coldMs)}, {"warm", spread(report.startup->warmMs)}};
    return json.dump(2) + "\n";
}

void printRow(std::FILE* out, const BenchReport& report, const BenchRow& row, bool header) {
    if (header)
        std::fprintf(out, "%-12s %8s %-12s %9s %8s %6s %9s %8s %8s %9s %9s %9s %6s %9s %9s %6s %9s\n", "model",
                     "vertices", "mode", "morph ms", "cull ms", "kept", "raster ms", "copy ms", "png ms", "frame ms",
                     "serial ms", "piped ms", "eff", "Mvert/s", "Mtri/s", report.stream ? "%STREAM" : "", "build ms");
    std::string model = row.model.size() > 12 ? row.model.substr(0, 11) + "~" : row.model;
    std::string kept =
        row.culled && row.triangles ? number(100.0 * double(row.trianglesKept) / double(row.triangles), 0) + "%" : "";
    const std::string build = row.buildMs > 0 ? number(row.buildMs, 0) : "";
    std::fprintf(out, "%-12s %8s %-12s %9.3f %8.3f %6s %9.3f %8.3f %8.3f %9.3f %9.3f %9.3f %6.2f %9.1f %9.1f %6s %9s\n",
                 model.c_str(), shortCount(row.vertices).c_str(), row.mode.c_str(), row.morph.median,
                 row.cull.median, kept.c_str(), row.raster.median, row.readback.median, row.encode.median,
                 row.frameMs(), row.serial.median, row.pipelinedMs, efficiency(report, row), row.morphVerticesPerSecond() / 1e6,
                 row.rasterTrianglesPerSecond() / 1e6,
                 report.stream ? number(percentOfStream(report, row), 1).c_str() : "", build.c_str());
    std::fflush(out);
}

void printStages(std::FILE* out, const BenchRow& row) {
    auto line = [&](const char* what, const std::vector<StageTime>& stages, double extraMs, const char* extra) {
        std::fprintf(out, "  %-6s %9.1f ms:", what, BenchRow::totalMs(stages) + extraMs);
        for (const StageTime& s : stages) std::fprintf(out, " %s %.1f;", s.stage.c_str(), s.ms);
        if (extra) std::fprintf(out, " %s %.1f", extra, extraMs);
        std::fputc('\n', out);
    };
    if (!row.load.empty()) line("load", row.load, 0, nullptr);
    line("set-up", row.setup, row.firstFrameMs, "first frame");
    std::fflush(out);
}

void printSummary(std::FILE* out, const BenchReport& report) {
    std::fprintf(out, "device: %s (%s); LP_NUM_THREADS %s; PNG encoder threads %u\n", report.device.c_str(),
                 report.driver.c_str(), report.lavapipeThreads.c_str(), report.encoderThreads);
    if (report.stream)
        std::fprintf(out, "STREAM add: %.1f GB/s (%u threads, best of %d)\n", report.stream->gigabytesPerSecond,
                     report.stream->threads, report.stream->trials - 1);
    if (report.startup)
        std::fprintf(out, "process start to first PNG: cold %.0f ms, warm %.0f ms (medians of %zu)\n",
                     report.startup->coldMs.median, report.startup->warmMs.median, report.startup->coldMs.samples);
    std::fprintf(out, "times are medians; frame = morph + cull + raster + copy (GPU timestamps); kept = surface "
                      "triangles the cull pass keeps; serial = one frame, one submission, host clock; piped = "
                      "steady-state frame time into PNG files; eff = slowest stage / piped; build = the "
                      "correspondence of a model pair, host clock\n");
}

void printReferenceSummary(std::FILE* out, const BenchReport& report) {
    for (const BenchRow& reference : report.rows) {
        if (reference.mode != "morph-ref" || reference.morph.median <= 0) continue;
        std::vector<double> morph;
        for (const BenchRow& row : report.rows)
            if (row.mode != "morph-ref" && row.model == reference.model && row.vertices == reference.vertices)
                morph.push_back(row.morph.median);
        if (morph.empty()) continue;
        Spread spread = summarize(morph);
        std::fprintf(out, "morph pass at %s vertices: %.2f ms (median of %zu rows), %.1f M vertices/s = %.0f %% of "
                          "morph-ref (%.2f ms, %.1f M vertices/s)\n",
                     shortCount(reference.vertices).c_str(), spread.median, morph.size(),
                     double(reference.vertices) / spread.median / 1e3, 100.0 * reference.morph.median / spread.median,
                     reference.morph.median, reference.morphVerticesPerSecond() / 1e6);
    }
}

} // namespace vkmorph::bench
