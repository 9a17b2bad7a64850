#include "render/morph_renderer.h"

#include <algorithm>
#include <cstdlib>
#include <deque>
#include <future>
#include <numeric>
#include <optional>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "gpu/context.h"
#include "gpu/frame_commands.h"
#include "gpu/timestamps.h"
#include "mesh/transform.h"
#include "mesh/vertex_cache.h"
#include "render/compute_raster_pass.h"
#include "render/cull_pass.h"
#include "render/offscreen_target.h"
#include "render/overlay_pass.h"
#include "render/surface_pass.h"
#include "render/visibility_pass.h"
#include "render/volume_draw.h"

namespace vkmorph {
namespace {

std::vector<std::uint32_t> edgeElements(const MeshData& mesh) {
    std::vector<std::uint32_t> elements;
    elements.reserve(mesh.edges.size() * 2);
    for (const Edge& e : mesh.edges) elements.insert(elements.end(), {e[0], e[1]});
    return elements;
}

// The OBJ `p` elements when there are any, else every vertex.
std::vector<std::uint32_t> pointElements(const MeshData& mesh) {
    if (!mesh.points.empty()) return mesh.points;
    std::vector<std::uint32_t> all(mesh.vertexCount());
    std::iota(all.begin(), all.end(), 0u);
    return all;
}

void checkMesh(const RenderSettings& s, const MeshData& mesh) {
    const RenderModes& m = s.modes;
    if ((m.wire || m.hiddenLine) && mesh.edges.empty())
        throw Error(ErrorKind::Input, mesh.source + ": the mesh has no edges to draw in the wire or hidden-line "
                                                    "mode; draw its points");
}

// Whether `triangles` over `positions` enclose a positive volume: wound counter-clockwise seen from outside
// (front faces outwards), not inside out as some models come (a mirroring transform turns the winding itself).
bool woundOutwards(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& triangles) {
    double volume = 0.0;
    for (std::size_t i = 0; i + 2 < triangles.size(); i += 3) {
        if (std::max({triangles[i], triangles[i + 1], triangles[i + 2]}) >= positions.size()) return false;
        glm::dvec3 a(positions[triangles[i]]), b(positions[triangles[i + 1]]), c(positions[triangles[i + 2]]);
        volume += glm::dot(a, glm::cross(b, c));
    }
    return volume > 0.0;
}

// Whether the normals point to the faces' back sides nearly everywhere (each face's normal from its winding
// against the sum of its vertex normals; more than three faces in four disagree): a file wound inside out whose
// normals point outwards. Two-sided lighting then lights the front faces with the normals reversed. Elsewhere it
// does as OpenGL's does (the back faces reversed), where a mesh's own normals may light some faces from behind on
// purpose. (A mirroring transform turns the winding with the normals: applyTransform.)
bool normalsAgainstWinding(const MeshData& mesh) {
    if (mesh.normals.size() != mesh.positions.size()) return false;
    std::size_t agree = 0, disagree = 0;
    for (std::size_t i = 0; i + 2 < mesh.triangles.size(); i += 3) {
        std::uint32_t a = mesh.triangles[i], b = mesh.triangles[i + 1], c = mesh.triangles[i + 2];
        if (std::max({a, b, c}) >= mesh.positions.size()) return false;
        glm::vec3 face = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
        float d = glm::dot(face, mesh.normals[a] + mesh.normals[b] + mesh.normals[c]);
        agree += d > 0.0f;
        disagree += d < 0.0f;
    }
    return disagree > 3 * agree;
}

// Back faces of a closed surface never show, so lavapipe need not set them up (half the triangles). The check
// sorts the edges; past a few million triangles only a mesh that says it is closed (MeshData::closed) is culled.
// Every shape of the segment (on the start's triangles) must face outwards, else its front faces would be the
// ones culled. Needs the shapes' positions (before releaseVertices).
bool cullBackFaces(const RenderSettings& s, const MorphSegment& segment) {
    const MeshData& topology = segment.start;
    if (!s.raster.backFaceCulling) return false;
    constexpr std::size_t kLargestChecked = 4'000'000;
    if (!topology.closed && topology.triangleCount() > kLargestChecked) return false;
    if (!isClosedSurface(topology)) return false;
    if (!woundOutwards(segment.start.positions, topology.triangles) ||
        !woundOutwards(segment.end.positions, topology.triangles))
        return false;
    for (const MeshData& extra : segment.moreShapes)
        if (!woundOutwards(extra.positions, topology.triangles)) return false;
    return true;
}

// Where Vulkan lines draw what the quads would (see OverlayPass): 1-pixel solid edges. Markers stay quads:
// lavapipe draws points larger than a pixel through a slower path than the quads (measured 6x slower at 100k
// markers). RasterSettings::lineEdges false always draws quads (for comparisons).
bool nativeEdges(const RenderSettings& s) {
    return s.raster.lineEdges && s.edgeWidth == 1.0f && s.edgeStyle == EdgeStyle::Solid;
}

// Frees a mesh's per-vertex arrays (not its triangles and edges, which the raster passes still upload).
void releaseVertices(MeshData& mesh) {
    std::vector<glm::vec3>().swap(mesh.positions);
    std::vector<glm::vec3>().swap(mesh.normals);
    std::vector<glm::vec2>().swap(mesh.texcoords);
}

// The compute raster pass's share (see chooseComputeRaster), by the largest segment's edges and markers.
ComputeRasterChoice chooseRaster(gpu::Context& context, const RenderSettings& s,
                                 const std::vector<MorphSegment>& segments) {
    std::uint64_t edges = 0, markers = 0;
    for (const MorphSegment& segment : segments) {
        const MeshData& mesh = segment.start;
        edges = std::max<std::uint64_t>(edges, mesh.edges.size());
        markers = std::max<std::uint64_t>(markers, mesh.points.empty() ? mesh.vertexCount() : mesh.points.size());
    }
    return chooseComputeRaster(context, s, edges, markers);
}

// Whether the compute raster pass draws every frame outside a volume's by itself (no surface, and the edges and
// markers the modes ask for all in compute) on a device whose memory is host memory: then it writes the frame
// straight into the readback buffer, without the rendering scope, its clears and the copy (docs/performance.md).
// On a GPU the readback buffer is host memory across a bus, and the frame stays in the colour image.
bool computeDrawsAlone(gpu::Context& context, const RenderSettings& s, const ComputeRasterChoice& compute) {
    const RenderModes& m = s.modes;
    return compute.any() && !m.surface && !m.hiddenLine && (!m.wire || compute.edges) &&
           (!m.points || compute.points) && context.info().type == "cpu";
}

const Transform& modelTransform(const RenderSettings& s, std::uint32_t key) {
    static const Transform identity;
    return key < s.models.size() ? s.models[key] : identity;
}

// A volume blends two fields on one grid: a transform of one keyframe alone has no place in it.
void checkVolume(const RenderSettings& s, const MorphSegment& segment) {
    for (std::uint32_t key : {segment.startKey, segment.endKey})
        if (!isIdentity(modelTransform(s, key)))
            throw settingError("models[" + std::to_string(key) + "]",
                               "a volumetric morph takes no transform of one keyframe alone: transform the scene, "
                               "or choose another correspondence");
    checkMesh(s, segment.end); // its end is drawn as a mesh of its own
}

// The vertex-cache order of a mesh's triangles (see optimizeTriangleOrder), made on a thread of its own from the
// moment this is made; the triangles must not change until apply (or the destructor, which waits) has run.
class VertexCacheOrder {
public:
    VertexCacheOrder(bool wanted, const MeshData& mesh) {
        if (wanted)
            order_ = std::async(std::launch::async, [&triangles = mesh.triangles, n = mesh.vertexCount()] {
                return vertexCacheOrder(triangles, n);
            });
    }
    // Puts the order in place, once; whether it changed anything.
    bool apply(MeshData& mesh) {
        if (!order_.valid()) return false;
        std::optional<std::vector<std::uint32_t>> ordered = order_.get();
        if (!ordered) return false;
        mesh.triangles.swap(*ordered);
        return true;
    }

private:
    std::future<std::optional<std::vector<std::uint32_t>>> order_;
};

// The surface's camera and lighting: for the surface pass, and for the small triangles the cull pass shades.
shader::RasterParams surfaceParams(const RenderSettings& s, const CameraSetup& camera) {
    return {
        .viewProjection = camera.viewProjection,
        .lightPosition = glm::vec4(camera.lightPosition, 1.0f),
        .lightColor = glm::vec4(glm::vec3(toGlm(s.light.color)), 1.0f),
        .baseColor = glm::vec4(glm::vec3(toGlm(s.baseColor)), 1.0f),
        .lighting = glm::vec4(s.light.ambient, s.light.intensity, 0.0f, 0.0f),
    };
}

} // namespace

struct MorphRenderer::Segment {
    MorphPass morph;
    std::optional<SurfacePass> surface;
    std::optional<VisibilityPass> visibility; // the surface's small triangles in compute (chooseComputeSurface)
    std::optional<CullPass> cull; // for dense surfaces (see CullPass::wanted), and with `visibility`
    std::optional<OverlayPass> edges;
    std::optional<OverlayPass> points;
    std::optional<ComputeRasterPass> compute; // edges, markers or both, where they are drawn in compute
    // A volumetric segment: this segment draws its start mesh (t = 0), volumeEnd its end mesh (t = 1), and the
    // volume the frames between.
    std::unique_ptr<VolumeDraw> volume;
    std::unique_ptr<Segment> volumeEnd;
};

// Frames in flight in the pipelined path: enough for the host to read and encode one frame while the device
// draws the next and the one after is recorded.
constexpr std::uint32_t kFramesInFlight = 3;

struct MorphRenderer::Passes {
    OffscreenTarget target;
    // One per frame slot; renderFrame and recordFrame use slot 0.
    std::vector<std::unique_ptr<gpu::FrameCommands>> slots;
    std::deque<std::uint32_t> pending; // slots submitted and not yet received, oldest first
    std::uint32_t nextSlot = 0;
    std::vector<std::unique_ptr<Segment>> segments;
    std::unique_ptr<gpu::Timestamps> timestamps; // made by the first renderFrameMeasured
    gpu::Context* context = nullptr;
};

MorphRenderer::MorphRenderer(gpu::Context& context, const MeshData& start, const MeshData& end,
                             const RenderSettings& settings, const MorphPassOptions& options)
    : MorphRenderer(context, std::vector<MorphSegment>{{start, end, 0, 1, options}}, settings) {}

MorphRenderer::MorphRenderer(gpu::Context& context, std::vector<MorphSegment> segments,
                             const RenderSettings& settings)
    : settings_(settings) {
    StageClock clock(setupStages_);
    if (segments.empty()) throw Error(ErrorKind::Usage, "a morph needs at least one segment");
    checkRenderSettings(settings);
    bool first = true;
    for (MorphSegment& segment : segments) {
        checkMesh(settings, segment.start);
        if (segment.volume) checkVolume(settings, segment);
        applyTransform(segment.start, modelTransform(settings, segment.startKey), computeBounds(segment.start).center());
        applyTransform(segment.end, modelTransform(settings, segment.endKey), computeBounds(segment.end).center());
        // Each vertex moves on a straight line between its two ends (or stays within their hull, with per-vertex
        // timing), so the union of all the boxes holds every frame and the camera fitted to it never has to move.
        Bounds both = merge(computeBounds(segment.start), computeBounds(segment.end));
        for (MeshData& extra : segment.moreShapes) {
            applyTransform(extra, modelTransform(settings, segment.endKey), computeBounds(extra).center());
            both = merge(both, computeBounds(extra));
        }
        bounds_ = first ? both : merge(bounds_, both);
        first = false;
    }
    if (settings.fitBounds) bounds_ = {toGlm(settings.fitBounds->min), toGlm(settings.fitBounds->max)};
    // The scene transform then moves the model within that view.
    for (MorphSegment& segment : segments) {
        applyTransform(segment.start, settings.scene, bounds_.center());
        applyTransform(segment.end, settings.scene, bounds_.center());
        for (MeshData& extra : segment.moreShapes) applyTransform(extra, settings.scene, bounds_.center());
    }

    clock.lap("transforms and bounds");
    ComputeRasterChoice computeRaster = chooseRaster(context, settings, segments);
    passes_.reset(new Passes{
        .target = OffscreenTarget(context, settings.width, settings.height, settings.samples, kFramesInFlight,
                                  computeRaster.any(),
                                  computeDrawsAlone(context, settings, computeRaster)
                                      ? std::optional<glm::vec4>(toGlm(settings.background))
                                      : std::nullopt),
        .slots = {},
        .pending = {},
        .nextSlot = 0,
        .segments = {},
        .timestamps = nullptr,
        .context = &context,
    });
    for (std::uint32_t i = 0; i < kFramesInFlight; ++i)
        passes_->slots.push_back(std::make_unique<gpu::FrameCommands>(context));
    VkFormat color = OffscreenTarget::kColorFormat, depth = passes_->target.depthFormat();
    VkSampleCountFlagBits samples = passes_->target.samples();
    clock.lap("render target and frame slots");
    for (MorphSegment& s : segments) {
        if (!s.volume) {
            passes_->segments.push_back(buildSegment(context, s, computeRaster, clock));
            continue;
        }
        // The ends are the meshes themselves, each a segment that morphs into itself.
        MorphSegment start{.start = s.start, .end = s.start, .startKey = s.startKey, .endKey = s.startKey};
        MorphSegment end{.start = std::move(s.end), .end = {}, .startKey = s.endKey, .endKey = s.endKey};
        end.end = end.start;
        std::unique_ptr<Segment> segment = buildSegment(context, start, computeRaster, clock);
        segment->volumeEnd = buildSegment(context, end, computeRaster, clock);
        segment->volume = std::make_unique<VolumeDraw>(context, *s.volume, transformMatrix(settings.scene, bounds_.center()),
                                                       settings, color, depth, samples, nativeEdges(settings));
        clock.lap("volume");
        passes_->segments.push_back(std::move(segment));
    }
}

std::unique_ptr<MorphRenderer::Segment> MorphRenderer::buildSegment(gpu::Context& context, MorphSegment& s,
                                                                   const ComputeRasterChoice& computeRaster,
                                                                   StageClock& clock) const {
    const RenderSettings& settings = settings_;
    const RenderModes& modes = settings.modes;
    VkFormat color = OffscreenTarget::kColorFormat, depth = passes_->target.depthFormat();
    VkSampleCountFlagBits samples = passes_->target.samples();
    // The vertex-cache order is made on a thread while the morph pass uploads the shapes and the closed-surface
    // test runs (both only read the triangles; neither depends on their order); it is in place before the
    // surface pass uploads the triangles. The normal pass gathers over each vertex's triangles in this order, so
    // where normals are recomputed it is in place before the morph pass too.
    VertexCacheOrder order((modes.surface || modes.hiddenLine) && settings.raster.vertexCacheOrder, s.start);
    if (s.options.recomputeNormals && order.apply(s.start)) clock.lap("vertex-cache order");
    std::vector<std::uint32_t> points = modes.points ? pointElements(s.start) : std::vector<std::uint32_t>{};
    std::vector<const MeshData*> shapes = {&s.start, &s.end};
    for (const MeshData& extra : s.moreShapes) shapes.push_back(&extra);
    auto segment = std::unique_ptr<Segment>(new Segment{.morph = MorphPass(context, shapes, s.options),
                                                        .surface = std::nullopt,
                                                        .cull = std::nullopt,
                                                        .edges = std::nullopt,
                                                        .points = std::nullopt});
    clock.lap("morph pass (adjacency, upload)");
    bool closed = (modes.surface || modes.hiddenLine) && cullBackFaces(settings, s);
    // Normals the morph pass recomputes follow the winding.
    bool againstWinding = (modes.surface || modes.hiddenLine) && !closed && !s.options.recomputeNormals &&
                          normalsAgainstWinding(s.start);
    if (modes.surface || modes.hiddenLine) clock.lap("closed-surface test");
    // The device holds its own copies from here on. Where device memory is host memory (lavapipe), keeping
    // the meshes' arrays as well would add their whole size to the peak (README: Performance, scale).
    for (MeshData* shape : {&s.start, &s.end}) releaseVertices(*shape);
    for (MeshData& extra : s.moreShapes) releaseVertices(extra);
    if (order.apply(s.start)) clock.lap("vertex-cache order (the wait for its thread)");
    if (modes.surface || modes.hiddenLine)
        segment->surface.emplace(context, s.start,
                                 SurfacePassConfig{.shading = settings.shading,
                                                   .depthOnly = !modes.surface,
                                                   .vertexColors = settings.vertexColors,
                                                   .cullBackFaces = closed,
                                                   .normalsAgainstWinding = againstWinding,
                                                   .baseColor = glm::vec3(toGlm(settings.baseColor)),
                                                   .colorFormat = color,
                                                   .depthFormat = depth,
                                                   .samples = samples});
    if (segment->surface) clock.lap("surface pass (index upload)");
    if (segment->surface && chooseComputeSurface(context, settings, segment->morph.vertexCount(),
                                                 segment->surface->triangleCount()))
        segment->visibility.emplace(context, settings.width, settings.height, *segment->surface,
                                    settings.vertexColors ? segment->morph.colors() : nullptr, modes.surface, color,
                                    depth);
    std::optional<CullSplit> split;
    if (segment->visibility) split = segment->visibility->split();
    if (segment->surface &&
        (segment->visibility ||
         CullPass::wanted(context, settings.raster.computeCull, segment->morph.vertexCount(),
                          segment->surface->triangleCount(), settings.width, settings.height)))
        segment->cull.emplace(context, segment->surface->indices(), segment->surface->triangleCount(),
                              segment->morph.output(), closed, samples, settings.raster.cullCapacity,
                              split ? &*split : nullptr);
    if (segment->cull) clock.lap("cull data");
    std::vector<std::uint32_t>().swap(s.start.triangles);
    std::vector<std::uint32_t> edges;
    if (modes.wire || modes.hiddenLine) {
        edges = edgeElements(s.start);
        std::vector<Edge>().swap(s.start.edges);
        if (!computeRaster.edges)
            segment->edges.emplace(context, OverlayKind::Edges, edges, segment->morph.output(), color, depth,
                                   samples, nativeEdges(settings));
    }
    if (modes.points && !computeRaster.points)
        segment->points.emplace(context, OverlayKind::Points, points, segment->morph.output(), color, depth,
                                samples);
    if (computeRaster.any())
        segment->compute.emplace(context, segment->morph.output(), computeRaster.edges ? &edges : nullptr,
                                 computeRaster.points ? &points : nullptr, settings, passes_->target.depthView(),
                                 depth, modes.surface || modes.hiddenLine, s.start.points.empty(),
                                 passes_->target.colorStorageView(), color,
                                 passes_->target.computeReadback() ? ComputeRasterTarget::Buffer
                                                                   : ComputeRasterTarget::Image,
                                 passes_->target.readbackBuffers());
    if (modes.wire || modes.hiddenLine || modes.points) clock.lap("edges and markers");
    return segment;
}

MorphRenderer::~MorphRenderer() {
    // Frames still in flight (a run that failed while writing one out) use the passes' buffers and pipelines.
    for (auto& slot : passes_->slots) {
        try {
            slot->wait();
        } catch (...) {} // a lost device: nothing more to wait for
    }
}

std::uint32_t MorphRenderer::segmentCount() const { return std::uint32_t(passes_->segments.size()); }

void MorphRenderer::renderFrame(std::uint32_t segment, float t, RgbaImage& into, float sequenceFraction) {
    if (!passes_->pending.empty())
        throw Error(ErrorKind::Usage, "renderFrame with pipelined frames pending: receive them first");
    submit(segment, t, sequenceFraction);
    receive(into);
}

void MorphRenderer::submit(std::uint32_t segment, float t, float sequenceFraction) {
    Passes& p = *passes_;
    if (p.pending.size() >= p.slots.size())
        throw Error(ErrorKind::Usage, "submit: " + std::to_string(p.slots.size()) +
                                          " frames are in flight already; receive one first");
    std::uint32_t slot = p.nextSlot;
    gpu::FrameCommands& commands = *p.slots[slot];
    VkCommandBuffer cmd = commands.begin();
    record(cmd, segment, nullptr, t, sequenceFraction, nullptr, slot);
    p.target.endRenderingAndCopy(cmd, slot);
    commands.submit();
    p.pending.push_back(slot);
    p.nextSlot = (slot + 1) % std::uint32_t(p.slots.size());
}

void MorphRenderer::receive(RgbaImage& into) {
    Passes& p = *passes_;
    if (p.pending.empty()) throw Error(ErrorKind::Usage, "receive: no frame was submitted");
    std::uint32_t slot = p.pending.front();
    p.slots[slot]->wait();
    p.pending.pop_front();
    p.target.read(into, slot);
}

void MorphRenderer::renderSequence(std::uint32_t count, const std::function<FramePosition(std::uint32_t)>& at,
                                   const std::function<void(std::uint32_t, const RgbaImage&)>& take) {
    RgbaImage frame;
    std::uint32_t received = 0;
    auto takeOldest = [&] {
        receive(frame);
        take(received++, frame);
    };
    try {
        for (std::uint32_t n = 0; n < count; ++n) {
            if (pending() == framesInFlight()) takeOldest();
            FramePosition p = at(n);
            submit(p.segment, p.t, float(p.sequenceT));
        }
        while (pending() > 0) takeOldest();
    } catch (...) {
        while (pending() > 0) receive(frame); // nothing is left in flight
        throw;
    }
}

std::uint32_t MorphRenderer::pending() const { return std::uint32_t(passes_->pending.size()); }

std::uint32_t MorphRenderer::framesInFlight() const { return std::uint32_t(passes_->slots.size()); }

MorphRenderer::StageTimes MorphRenderer::renderFrameMeasured(std::uint32_t segmentIndex, float t, RgbaImage& into,
                                                             float sequenceFraction) {
    Passes& p = *passes_;
    if (!p.pending.empty())
        throw Error(ErrorKind::Usage, "renderFrameMeasured with pipelined frames pending: receive them first");
    if (!p.timestamps) p.timestamps = std::make_unique<gpu::Timestamps>(*p.context, 4);
    Segment& chosen = segmentAt(segmentIndex);
    // A volume's frame: its pass in place of the morph pass, no cull pass.
    const VolumeDraw* volume = volumeFrame(chosen, nullptr, t) ? chosen.volume.get() : nullptr;
    Segment& segment = shownSegment(chosen, t);
    gpu::FrameCommands& commands = *p.slots[0];
    const gpu::Timestamps& clock = *p.timestamps;
    // Separate submissions: timestamps within one are written when the batch is processed, not as each part ends.
    VkCommandBuffer cmd = commands.begin();
    clock.begin(cmd, 0);
    if (volume)
        volume->recordCompute(cmd, t);
    else
        recordMorph(cmd, segment, nullptr, t);
    clock.end(cmd, 0);
    commands.submitAndWait();
    cmd = commands.begin();
    clock.begin(cmd, 1);
    if (!volume) recordCull(cmd, segment, camera(sequenceFraction));
    clock.end(cmd, 1);
    commands.submitAndWait();
    cmd = commands.begin();
    clock.begin(cmd, 2);
    recordRaster(cmd, segment, sequenceFraction, nullptr, 0, false, volume);
    p.target.endRendering(cmd);
    clock.end(cmd, 2);
    commands.submitAndWait();
    cmd = commands.begin();
    clock.begin(cmd, 3);
    p.target.copyToReadback(cmd, 0);
    clock.end(cmd, 3);
    commands.submitAndWait();
    p.target.read(into, 0);
    return {.morph = clock.milliseconds(0),
            .cull = segment.cull && !volume ? clock.milliseconds(1) : 0.0,
            .raster = clock.milliseconds(2),
            .readback = clock.milliseconds(3)};
}

MorphRenderer::VolumeCounts MorphRenderer::volumeCounts(std::uint32_t segmentIndex) const {
    const Segment& segment = segmentAt(segmentIndex);
    if (!segment.volume) return {};
    for (const auto& slot : passes_->slots) slot->wait();
    VolumePass::Made made = segment.volume->pass().made();
    return {.vertices = made.vertices, .triangles = 2 * made.quads, .capacity = 2 * segment.volume->pass().quadCapacity()};
}

MorphRenderer::TriangleCounts MorphRenderer::surfaceTriangles(std::uint32_t segmentIndex) const {
    const Segment& segment = segmentAt(segmentIndex);
    if (!segment.surface) return {};
    for (const auto& slot : passes_->slots) slot->wait();
    std::uint32_t all = segment.surface->triangleCount();
    if (!segment.cull) return {.triangles = all, .kept = all, .culled = false};
    return {.triangles = all, .kept = segment.cull->keptTriangles(), .culled = true};
}

void MorphRenderer::recordFrame(VkCommandBuffer cmd, std::uint32_t segment, float t, const ExternalColorTarget& target,
                                float sequenceFraction) {
    record(cmd, segment, nullptr, t, sequenceFraction, &target, 0);
    passes_->target.endRendering(cmd);
}

void MorphRenderer::renderFrame(std::uint32_t segment, const MorphWeights& weights, RgbaImage& into,
                                float sequenceFraction) {
    Passes& p = *passes_;
    if (!p.pending.empty())
        throw Error(ErrorKind::Usage, "renderFrame with pipelined frames pending: receive them first");
    VkCommandBuffer cmd = p.slots[0]->begin();
    record(cmd, segment, &weights, 0.0f, sequenceFraction, nullptr, 0);
    p.target.endRenderingAndCopy(cmd, 0);
    p.slots[0]->submitAndWait();
    p.target.read(into, 0);
}

MorphRenderer::Segment& MorphRenderer::segmentAt(std::uint32_t index) const {
    if (index >= passes_->segments.size())
        throw Error(ErrorKind::Usage, "segment " + std::to_string(index) + " of a morph of " +
                                          std::to_string(passes_->segments.size()));
    return *passes_->segments[index];
}

void MorphRenderer::record(VkCommandBuffer cmd, std::uint32_t segmentIndex, const MorphWeights* weights, float t,
                           float sequenceFraction, const ExternalColorTarget* external, std::uint32_t slot) {
    Segment& segment = segmentAt(segmentIndex);
    if (volumeFrame(segment, weights, t)) {
        segment.volume->recordCompute(cmd, t);
        recordRaster(cmd, segment, sequenceFraction, external, slot, false, segment.volume.get());
        return;
    }
    Segment& drawn = shownSegment(segment, t);
    recordMorph(cmd, drawn, weights, t);
    recordRaster(cmd, drawn, sequenceFraction, external, slot);
}

bool MorphRenderer::volumeFrame(const Segment& segment, const MorphWeights* weights, float t) {
    return segment.volume && !weights && t > 0.0f && t < 1.0f;
}

MorphRenderer::Segment& MorphRenderer::shownSegment(Segment& segment, float t) {
    return segment.volumeEnd && t >= 1.0f ? *segment.volumeEnd : segment;
}

void MorphRenderer::recordMorph(VkCommandBuffer cmd, Segment& segment, const MorphWeights* weights, float t) const {
    if (weights)
        segment.morph.record(cmd, *weights);
    else
        segment.morph.record(cmd, MorphWeights::between(segment.morph.shapeCount(), 0, 1, t));
}

CameraSetup MorphRenderer::camera(float sequenceFraction) const {
    const OffscreenTarget& target = passes_->target;
    // The camera holds the box as the scene's rotation turns it; the scene's scale and translation move the model
    // within that view.
    glm::mat3 turn(transformMatrix(Transform{.rotateDegrees = settings_.scene.rotateDegrees}, bounds_.center()));
    return setupCamera(bounds_, turn, float(target.width()) / float(target.height()), int(target.height()),
                       settings_.camera, settings_.light, sequenceFraction);
}

void MorphRenderer::recordCull(VkCommandBuffer cmd, Segment& segment, const CameraSetup& camera) const {
    // The small triangles are lit as the surface pass lights the others.
    const shader::RasterParams params = surfaceParams(settings_, camera);
    CullLighting lighting{.position = glm::vec4(glm::vec3(params.lightPosition), params.lighting.x),
                          .color = glm::vec4(glm::vec3(params.lightColor), params.lighting.y)};
    if (segment.visibility) segment.visibility->recordClear(cmd);
    if (segment.cull)
        segment.cull->record(cmd, camera.viewProjection, passes_->target.width(), passes_->target.height(), lighting);
    if (segment.visibility) segment.visibility->recordRasterised(cmd);
}

void MorphRenderer::recordRaster(VkCommandBuffer cmd, Segment& segment, float sequenceFraction,
                                 const ExternalColorTarget* external, std::uint32_t slot, bool withCull,
                                 const VolumeDraw* volume) const {
    const RenderSettings& s = settings_;
    Passes& p = *passes_;
    std::uint32_t width = p.target.width(), height = p.target.height();
    CameraSetup camera = this->camera(sequenceFraction);
    // Enough depth bias for an edge to win over the surface it lies on across its own width.
    float bias = (0.5f * s.edgeWidth + 1.5f) * camera.depthPerPixel;
    auto computeFrame = [&] {
        return ComputeRasterFrame{.viewProjection = camera.viewProjection,
                                  .edgeBias = bias,
                                  .pointBias = 2.0f * bias,
                                  .edgeColor = effectiveEdgeColor(s),
                                  .pointColor = toGlm(s.vertexColor)};
    };
    if (segment.compute && !volume && !external && p.target.computeReadback()) {
        // Nothing but the compute pass draws: straight into the readback buffer.
        p.target.beginComputeReadback(cmd, slot);
        segment.compute->record(cmd, computeFrame(), ComputeRasterTarget::Buffer, slot);
        return;
    }

    if (withCull) recordCull(cmd, segment, camera);
    p.target.beginRendering(cmd, toGlm(s.background), external);
    if (segment.surface || volume) {
        const shader::RasterParams params = surfaceParams(settings_, camera);
        if (volume) {
            volume->drawSurface(cmd, params, width, height);
        } else {
            segment.surface->record(cmd, segment.morph.output(), s.vertexColors ? segment.morph.colors() : nullptr,
                                    params, width, height, segment.cull ? &*segment.cull : nullptr);
            if (segment.visibility) segment.visibility->recordResolve(cmd, params.baseColor.a);
        }
    }
    glm::vec4 viewport{0.0f, 0.0f, float(width), float(height)};
    if (segment.edges || volume) {
        float dash = s.edgeStyle == EdgeStyle::Dotted ? std::max(3.0f, 2.0f * s.edgeWidth) : 0.0f;
        shader::OverlayParams params{
            .viewProjection = camera.viewProjection,
            .color = effectiveEdgeColor(s),
            .sizing = glm::vec4(s.edgeWidth, dash, viewport.z, viewport.w),
            .options = glm::vec4(bias, 0.0f, 0.0f, 0.0f),
        };
        if (volume)
            volume->drawEdges(cmd, params, width, height);
        else
            segment.edges->record(cmd, params, width, height);
    }
    if (segment.points || volume) {
        shader::OverlayParams params{
            .viewProjection = camera.viewProjection,
            .color = toGlm(s.vertexColor),
            .sizing = glm::vec4(s.vertexSize, 0.0f, viewport.z, viewport.w),
            .options = glm::vec4(2.0f * bias, s.vertexShape == VertexShape::Circle ? 1.0f : 0.0f, 0.0f, 0.0f),
        };
        if (volume)
            volume->drawPoints(cmd, params, width, height);
        else
            segment.points->record(cmd, params, width, height);
    }
    if (segment.compute && !volume) { // a volume's frame draws its own edges and markers
        ComputeRasterFrame frame = computeFrame();
        // Straight into the target's colour image; an application's through the coverage buffer and a resolve.
        p.target.endRenderingForCompute(cmd, external != nullptr);
        segment.compute->record(cmd, frame, external ? ComputeRasterTarget::Coverage : ComputeRasterTarget::Image);
        if (external) {
            p.target.resumeColorRendering(cmd, external);
            segment.compute->recordResolve(cmd, frame);
        } else {
            p.target.endComputeColor(cmd);
        }
    }
}

RgbaImage MorphRenderer::renderFrame(float t, float sequenceFraction) {
    RgbaImage image;
    renderFrame(0, t, image, sequenceFraction);
    return image;
}

} // namespace vkmorph
