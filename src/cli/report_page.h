// `vkmorph render --report DIR`: a folder that shows a run by itself, to upload as a CI artefact or open from a
// pull request. DIR/index.html (one page, its style inline: no scripts, nothing from the network, relative links
// only), DIR/morph.webp (the frames, lossless, animated), DIR/sheet.png (the contact sheet), DIR/job.json (the job,
// as --print-job writes it: `vkmorph render --job job.json` repeats the run).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vkmorph/vkmorph.hpp"

namespace vkmorph::cli {

struct RenderJob;

// The text `vkmorph info` prints for a mesh.
std::string meshText(const MeshInfo& mesh);

struct ReportSegment {
    std::string from, to;
    CorrespondenceReport correspondence;
    Fidelity fidelity;
};

struct ReportTimings {
    double prepareMs = 0;  // meshes loaded and the morph built (alignment, correspondence)
    double fidelityMs = 0; // the fidelity measured for the report
    double deviceMs = 0;   // the device and the renderer set up
    double renderMs = 0;   // every frame rendered and handed to the outputs
    double finishMs = 0;   // the outputs completed (the animation assembled, the sheet written)
};

// What the page says besides the frames.
struct ReportFacts {
    std::string title;  // "sphere -> cube"
    std::string device;
    std::vector<MeshInfo> meshes;
    std::vector<ReportSegment> segments;
    ReportTimings timings;
};

class ReportWriter {
public:
    // Checks DIR (it may exist; it must be a directory or creatable) and sets up the animation and the sheet; writes
    // nothing yet. Usage Errors name --report.
    ReportWriter(const std::string& directory, const RenderJob& job, std::uint32_t frameCount, std::uint32_t width,
                 std::uint32_t height);
    ~ReportWriter();
    void write(std::uint32_t index, const RgbaImage& frame);
    // Completes the animation and the sheet, then writes job.json and index.html (each atomically).
    void finish(const ReportFacts& facts, double outputsFinishMs);
    std::string describe() const; // "report/index.html"

private:
    std::string directory_;
    std::string jobJson_;
    std::uint32_t frameCount_, width_, height_;
    double fps_;
    std::unique_ptr<FrameWriter> frames_;
};

} // namespace vkmorph::cli
