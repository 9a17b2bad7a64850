// Renders frames of a morph: per frame, the morph pass of one segment, the surface and overlay passes the modes
// ask for, and a readback. A morph is one or more segments (the keyframes A -> B -> C ...), each a pair of meshes
// with the same topology (see buildCorrespondence), or a volume (MorphSegment::volume: its two meshes at its ends,
// the surface the volume pass makes between them). Everything a frame needs is created once in the constructor;
// renderFrame allocates nothing on the GPU.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/image.h"
#include "core/stage_clock.h"
#include "mesh/mesh.h"
#include "morph/morph_segment.h"
#include "morph/timeline.h"
#include "render/morph_pass.h"
#include "render/camera.h"
#include "render/offscreen_target.h"
#include "render/render_settings.h"

namespace vkmorph {

namespace gpu { class Context; }
class VolumeDraw;
struct ComputeRasterChoice;

class MorphRenderer {
public:
    // Throws a Usage or Input Error for settings the meshes or the device cannot honour (no faces in surface mode,
    // an MSAA count the device lacks, different vertex counts in a segment, …).
    MorphRenderer(gpu::Context& context, std::vector<MorphSegment> segments, const RenderSettings& settings);
    // One segment from start to end.
    MorphRenderer(gpu::Context& context, const MeshData& start, const MeshData& end, const RenderSettings& settings,
                  const MorphPassOptions& options = {});
    ~MorphRenderer();

    // The frame of `segment` at morph parameter `t` (0 = its start, 1 = its end), written into `into` (reused
    // between frames). `sequenceFraction` (0 at the first frame of the sequence, 1 at the last) turns the orbit.
    // Waits for the frame; no pipelined frame may be pending (see submit).
    void renderFrame(std::uint32_t segment, float t, RgbaImage& into, float sequenceFraction = 0.0f);
    void renderFrame(float t, RgbaImage& into, float sequenceFraction = 0.0f) {
        renderFrame(0, t, into, sequenceFraction);
    }
    RgbaImage renderFrame(float t, float sequenceFraction = 0.0f);
    // The frame of `segment` with explicit shape weights (see MorphWeights: blend shapes).
    void renderFrame(std::uint32_t segment, const MorphWeights& weights, RgbaImage& into, float sequenceFraction = 0.0f);

    // Pipelined frames: submit() records and submits a frame and returns at once; receive() waits for the oldest
    // submitted frame and reads it into `into`. Up to framesInFlight() frames may be pending: submit() throws a
    // Usage Error beyond that, so a caller receives one first. Frames come back in the order they were submitted.
    void submit(std::uint32_t segment, float t, float sequenceFraction = 0.0f);
    void receive(RgbaImage& into);
    // Frames 0 .. count - 1 through the pipeline: `at(n)` places frame n, `take(n, frame)` gets it, in order,
    // while the next frames are drawn. When `take` throws, the frames still in flight are waited for and dropped.
    void renderSequence(std::uint32_t count, const std::function<FramePosition(std::uint32_t)>& at,
                        const std::function<void(std::uint32_t, const RgbaImage&)>& take);
    std::uint32_t pending() const;
    std::uint32_t framesInFlight() const;

    // For the benchmark: the frame in four submissions (morph, cull, raster, readback copy), each waited for and
    // timed by GPU timestamps; the times in milliseconds (cull 0 where the segment has no cull pass).
    struct StageTimes {
        double morph = 0, cull = 0, raster = 0, readback = 0;
    };
    StageTimes renderFrameMeasured(std::uint32_t segment, float t, RgbaImage& into, float sequenceFraction = 0.0f);

    // The surface triangles of a segment and how many of them its cull pass (see CullPass) kept in the last frame
    // rendered; `kept` equals `triangles` when the segment has no cull pass. Waits for the frames in flight.
    struct TriangleCounts {
        std::uint32_t triangles = 0, kept = 0;
        bool culled = false; // the segment has a cull pass
    };
    TriangleCounts surfaceTriangles(std::uint32_t segment) const;

    // What a volumetric segment's pass made in the last frame it drew between its ends: vertices and triangles
    // (before clamping to its buffers, which hold `capacity` triangles). Zero for other segments. Waits for the
    // frames in flight.
    struct VolumeCounts {
        std::uint32_t vertices = 0, triangles = 0, capacity = 0;
    };
    VolumeCounts volumeCounts(std::uint32_t segment) const;

    // Records the frame into the application's command buffer, drawing into its image instead of reading back:
    // see ExternalColorTarget for the layouts and the barrier it needs afterwards. The image must be
    // R8G8B8A8_UNORM and of the settings' size. The command buffer must be submitted to the context's queue (family)
    // and finish before the next frame is recorded.
    void recordFrame(VkCommandBuffer cmd, std::uint32_t segment, float t, const ExternalColorTarget& target,
                     float sequenceFraction = 0.0f);

    std::uint32_t segmentCount() const;
    // The bounds the camera is fitted to: every segment's meshes after their own transforms, before the scene's.
    const Bounds& bounds() const { return bounds_; }
    // How long each stage of setting it up took (vertex-cache order, the morph pass's adjacency and upload, ...),
    // in the order they ran, each segment's in turn.
    const std::vector<StageTime>& setupStages() const { return setupStages_; }

private:
    // Into readback buffer `slot` where the compute raster pass alone draws the frame (else the caller's copy).
    void record(VkCommandBuffer cmd, std::uint32_t segment, const MorphWeights* weights, float t,
                float sequenceFraction, const ExternalColorTarget* external, std::uint32_t slot);
    struct Segment;
    Segment& segmentAt(std::uint32_t index) const;
    void recordMorph(VkCommandBuffer cmd, Segment& segment, const MorphWeights* weights, float t) const;
    CameraSetup camera(float sequenceFraction) const;
    // The cull pass, where the segment has one (before the rendering scope).
    void recordCull(VkCommandBuffer cmd, Segment& segment, const CameraSetup& camera) const;
    // The rendering scope and its draws; first the cull pass unless `withCull` is false (recorded separately).
    // With `volume`, its surface, edges and markers in place of the segment's. `slot`: see record.
    void recordRaster(VkCommandBuffer cmd, Segment& segment, float sequenceFraction,
                      const ExternalColorTarget* external, std::uint32_t slot, bool withCull = true,
                      const VolumeDraw* volume = nullptr) const;
    // A volumetric segment (see MorphSegment::volume): whether the frame at t draws the volume, and which of its
    // ends' segments it draws otherwise.
    static bool volumeFrame(const Segment& segment, const MorphWeights* weights, float t);
    static Segment& shownSegment(Segment& segment, float t);
    std::unique_ptr<Segment> buildSegment(gpu::Context& context, MorphSegment& s,
                                          const ComputeRasterChoice& computeRaster, StageClock& clock) const;

    struct Passes;
    RenderSettings settings_;
    Bounds bounds_;
    std::unique_ptr<Passes> passes_;
    std::vector<StageTime> setupStages_;
};

} // namespace vkmorph
