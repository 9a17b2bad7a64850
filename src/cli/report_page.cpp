#include "cli/report_page.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <span>

#include "cli/render_job.h"

namespace vkmorph::cli {
namespace fs = std::filesystem;

namespace {

std::string format(const char* pattern, auto... values) {
    char text[512];
    std::snprintf(text, sizeof text, pattern, values...);
    return text;
}

std::string html(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string row(const std::string& name, const std::string& value) {
    return "<tr><th>" + html(name) + "</th><td>" + html(value) + "</td></tr>\n";
}

const char* kStyle = R"(body{font:15px/1.45 system-ui,sans-serif;margin:24px auto;max-width:1100px;padding:0 16px;
color:#1f2129;background:#f6f6f4}h1{font-size:20px;margin:0 0 4px;overflow-wrap:anywhere}h2{font-size:17px;margin:28px 0 8px}
.lead{color:#555;margin:0 0 16px}.media{display:flex;flex-wrap:wrap;gap:20px;align-items:flex-start}
figure{margin:0;background:#fff;border:1px solid #ddd;padding:8px}figure img{display:block;max-width:100%;
height:auto}#sheet{max-width:620px}figcaption{font-size:13px;color:#555;margin-top:6px}
pre{background:#fff;border:1px solid #ddd;padding:10px;overflow:auto;font-size:12.5px;max-height:420px}
table{border-collapse:collapse;background:#fff}th,td{border:1px solid #ddd;padding:4px 10px;text-align:left;
vertical-align:top}th{background:#eee;font-weight:600}td.n{text-align:right;font-variant-numeric:tabular-nums})";

} // namespace

std::string meshText(const MeshInfo& m) {
    std::string t = m.source + (m.format.empty() || m.format == "OBJ" ? "" : " (" + m.format + ")") + "\n";
    t += format("  vertices   %zu\n  triangles  %zu\n  edges      %zu\n", m.vertices, m.triangles, m.edges);
    if (m.points > 0) t += format("  points     %zu\n", m.points);
    t += format("  normals    %s\n", m.normalsFromFile ? "from the file" : "computed (area-weighted)");
    t += format("  texcoords  %s\n  colors     %s\n", m.texcoords ? "yes" : "no", m.colors ? "yes" : "no");
    t += format("  bounds     (%g, %g, %g) .. (%g, %g, %g), diagonal %g\n", m.bounds.min.x, m.bounds.min.y,
                m.bounds.min.z, m.bounds.max.x, m.bounds.max.y, m.bounds.max.z, m.diagonal);
    t += format("  components %zu\n  boundary edges %zu, non-manifold edges %zu, non-manifold vertices %zu\n",
                m.components, m.boundaryEdges, m.nonManifoldEdges, m.nonManifoldVertices);
    t += format("  degenerate faces %zu, loose vertices %zu\n", m.degenerateFaces, m.looseVertices);
    t += format("  Euler characteristic %ld, genus %s\n", m.eulerCharacteristic,
                m.genus >= 0 ? std::to_string(m.genus).c_str()
                             : "undefined (not a closed, consistently wound manifold)");
    for (const SceneMeshInfo& s : m.sceneMeshes)
        t += format("  mesh       %s: %zu primitive%s, %zu morph target%s, placed %zu time%s\n", s.name.c_str(),
                    s.primitives, s.primitives == 1 ? "" : "s", s.targets, s.targets == 1 ? "" : "s", s.instances,
                    s.instances == 1 ? "" : "s");
    for (std::size_t k = 0; k < m.targets.size(); ++k)
        t += format("  target %zu   %s (default weight %g)\n", k, m.targets[k].name.c_str(), m.targets[k].defaultWeight);
    for (std::size_t a = 0; a < m.animations.size(); ++a) {
        const AnimationInfo& anim = m.animations[a];
        if (anim.movesWeights)
            t += format("  animation %zu %s: weights, %s, %zu keyframes over %g s\n", a, anim.name.c_str(),
                        anim.interpolation.c_str(), anim.keyframes, anim.duration);
        else
            t += format("  animation %zu %s: %zu channel%s, none of the morph's weights\n", a, anim.name.c_str(),
                        anim.channels, anim.channels == 1 ? "" : "s");
    }
    for (const std::string& w : m.warnings) t += "  warning    " + w + "\n";
    return t;
}

ReportWriter::ReportWriter(const std::string& directory, const RenderJob& job, std::uint32_t frameCount,
                           std::uint32_t width, std::uint32_t height)
    : directory_(directory), jobJson_(toJson(job)), frameCount_(frameCount), width_(width), height_(height),
      fps_(job.fps) {
    if (directory_.empty()) throw Error(ErrorKind::Usage, "--report: give the directory to write the report to");
    std::error_code error;
    if (fs::exists(directory_, error) && !fs::is_directory(directory_, error))
        throw Error(ErrorKind::Input, "--report " + directory_ + ": exists and is not a directory");
    const fs::path dir = directory_;
    // The animation loops as the morph does; the page shows it at its own size.
    frames_ = std::make_unique<FrameWriter>(OutputSettings{
        .out = (dir / "morph.webp").string(),
        .sheet = (dir / "sheet.png").string(),
        .frameCount = frameCount,
        .width = width,
        .height = height,
        .fps = job.fps,
        .loopCount = job.loop ? 0u : 1u,
    });
}

ReportWriter::~ReportWriter() = default;

void ReportWriter::write(std::uint32_t index, const RgbaImage& frame) { frames_->write(index, frame); }

void ReportWriter::finish(const ReportFacts& facts, double outputsFinishMs) {
    auto started = std::chrono::steady_clock::now();
    frames_->finish();
    double reportFinishMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    const fs::path dir = directory_;
    saveFile(dir / "job.json", std::span(reinterpret_cast<const std::uint8_t*>(jobJson_.data()), jobJson_.size()));

    std::string page = "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                       "<meta name=\"viewport\" content=\"width=device-width,initial-scale=1\">\n"
                       "<link rel=\"icon\" href=\"data:,\">\n<title>vkmorph: " + html(facts.title) +
                       "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
    page += "<h1>vkmorph: " + html(facts.title) + "</h1>\n";
    page += "<p class=\"lead\">" +
            html(format("%u frames of %ux%u at %g fps, rendered on ", frameCount_, width_, height_, fps_) +
                 facts.device) + ", by vkmorph " + html(version()) + "</p>\n";
    page += "<div class=\"media\">\n<figure id=\"animation\"><img src=\"morph.webp\" width=\"" +
            std::to_string(width_) + "\" height=\"" + std::to_string(height_) +
            "\" alt=\"the morph, animated\"><figcaption><a href=\"morph.webp\">morph.webp</a>: the frames, "
            "lossless</figcaption></figure>\n";
    page += "<figure id=\"sheet\"><img src=\"sheet.png\" alt=\"contact sheet of the morph\"><figcaption>"
            "<a href=\"sheet.png\">sheet.png</a>: frames across the morph</figcaption></figure>\n</div>\n";

    page += "<h2>Correspondence and fidelity</h2>\n<table>\n<tr><th>segment</th><th>correspondence</th>"
            "<th>shared mesh</th><th>fidelity t=0</th><th>fidelity t=1</th><th>built in</th></tr>\n";
    for (const ReportSegment& s : facts.segments) {
        std::string how = s.correspondence.description;
        if (!s.correspondence.sphereRefusal.empty()) how += " (sphere map not used: " + s.correspondence.sphereRefusal + ")";
        page += "<tr><td>" + html(s.from + " -> " + s.to) + "</td><td>" + html(how) + "</td><td>" +
                html(format("%zu vertices, %zu triangles", s.correspondence.vertices, s.correspondence.triangles)) +
                "</td><td class=\"n\">" + format("%.3f %%", 100.0 * s.fidelity.start) + "</td><td class=\"n\">" +
                format("%.3f %%", 100.0 * s.fidelity.end) + "</td><td class=\"n\">" +
                format("%.0f ms", 1000.0 * s.correspondence.seconds) + "</td></tr>\n";
    }
    page += "</table>\n<p class=\"lead\">Fidelity: the symmetric Hausdorff distance between each end of a segment "
            "and its keyframe, as a fraction of the keyframe's bounding-box diagonal.</p>\n";

    page += "<h2>Timings</h2>\n<table>\n";
    const ReportTimings& t = facts.timings;
    page += row("meshes loaded, morph built", format("%.0f ms", t.prepareMs));
    page += row("fidelity measured (for this page)", format("%.0f ms", t.fidelityMs));
    page += row("device and renderer set up", format("%.0f ms", t.deviceMs));
    page += row("frames rendered and encoded",
                format("%.0f ms, %.1f ms a frame", t.renderMs, t.renderMs / double(frameCount_)));
    page += row("outputs finished", format("%.0f ms (this page's animation and sheet %.0f ms)",
                                           outputsFinishMs + reportFinishMs, reportFinishMs));
    page += "</table>\n";

    page += "<h2>Meshes</h2>\n<pre>";
    for (const MeshInfo& m : facts.meshes) page += html(meshText(m));
    page += "</pre>\n";

    page += "<h2>Job</h2>\n<p><a href=\"job.json\">job.json</a> repeats this run: <code>vkmorph render --job "
            "job.json</code> (mesh paths are as they were given, relative to where it ran).</p>\n<pre>" +
            html(jobJson_) + "</pre>\n</body>\n</html>\n";
    saveFile(dir / "index.html", std::span(reinterpret_cast<const std::uint8_t*>(page.data()), page.size()));
}

std::string ReportWriter::describe() const { return (fs::path(directory_) / "index.html").string(); }

} // namespace vkmorph::cli
