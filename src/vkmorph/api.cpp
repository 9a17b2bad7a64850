#include "vkmorph/vkmorph.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include <glm/geometric.hpp>

#include "correspond/fidelity.h"
#include "correspond/mesh_stats.h"
#include "correspond/obj_writer.h"
#include "gpu/buffer.h"
#include "gpu/context.h"
#include "io/atomic_file.h"
#include "io/frame_sink.h"
#include "io/png.h"
#include "mesh/demo_shapes.h"
#include "mesh/gltf_loader.h"
#include "mesh/mesh_file.h"
#include "mesh/scene.h"
#include "mesh/sphere_pair.h"
#include "morph/carried_shapes.h"
#include "morph/morph_builder.h"
#include "morph/timeline.h"
#include "render/morph_pass.h"
#include "render/morph_reference.h"
#include "render/morph_renderer.h"
#include "shared.h"

namespace vkmorph {

const char* version() { return VKMORPH_VERSION_STRING; }

namespace {

// Where t (0..1 over the whole morph) falls; anything else, NaN included, is the caller's mistake.
FramePosition locateChecked(double t, std::uint32_t segments, Easing easing) {
    if (!(t >= 0.0 && t <= 1.0)) {
        char value[32];
        std::snprintf(value, sizeof value, "%g", t);
        throw settingError("t", std::string("must be in 0..1, not ") + value);
    }
    return locate(t, segments, easing);
}

} // namespace

// --- Meshes --------------------------------------------------------------------------------------------------------

namespace {

Mesh wrap(MeshData data) { return Mesh(std::make_shared<MeshData>(std::move(data))); }

template <class Vec> std::span<const float> floats(const std::vector<Vec>& v) {
    static_assert(sizeof(Vec) == Vec::length() * sizeof(float));
    return {reinterpret_cast<const float*>(v.data()), v.size() * Vec::length()};
}

template <class Vec> std::vector<float> flatten(const std::vector<Vec>& v) {
    std::span<const float> f = floats(v);
    return {f.begin(), f.end()};
}

Geometry toGeometry(const MeshData& mesh) {
    Geometry g{.positions = flatten(mesh.positions),
               .normals = flatten(mesh.normals),
               .colors = flatten(mesh.colors),
               .texcoords = flatten(mesh.texcoords),
               .triangles = mesh.triangles,
               .edges = {}};
    g.edges.reserve(mesh.edges.size() * 2);
    for (const Edge& e : mesh.edges) g.edges.insert(g.edges.end(), {e[0], e[1]});
    return g;
}

template <class Vec> std::vector<Vec> unflatten(const std::vector<float>& v, const char* what, std::size_t vertices) {
    constexpr auto n = std::size_t(Vec::length());
    if (v.empty()) return {};
    if (v.size() != vertices * n)
        throw settingError(std::string("geometry.") + what, "needs " + std::to_string(n) + " floats per vertex");
    std::vector<Vec> out(vertices);
    std::memcpy(out.data(), v.data(), v.size() * sizeof(float));
    return out;
}

MeshData fromGeometry(const Geometry& g) {
    if (g.positions.size() % 3 != 0) throw settingError("geometry.positions", "needs 3 floats per vertex");
    std::size_t vertices = g.positions.size() / 3;
    MeshData mesh;
    mesh.source = "morph";
    mesh.positions = unflatten<glm::vec3>(g.positions, "positions", vertices);
    mesh.normals = unflatten<glm::vec3>(g.normals, "normals", vertices);
    if (mesh.normals.empty()) mesh.normals = computeNormals(mesh.positions, g.triangles);
    mesh.colors = unflatten<glm::vec3>(g.colors, "colors", vertices);
    mesh.texcoords = unflatten<glm::vec2>(g.texcoords, "texcoords", vertices);
    mesh.triangles = g.triangles;
    if (g.edges.size() % 2 != 0) throw settingError("geometry.edges", "needs 2 indices per edge");
    for (std::size_t i = 0; i < g.edges.size(); i += 2)
        mesh.edges.push_back({std::min(g.edges[i], g.edges[i + 1]), std::max(g.edges[i], g.edges[i + 1])});
    for (std::uint32_t index : mesh.triangles)
        if (index >= vertices) throw settingError("geometry.triangles", "index " + std::to_string(index) + " is out of range");
    return mesh;
}

} // namespace

Mesh::Mesh() : data_(std::make_shared<MeshData>()) {}
Mesh::Mesh(std::shared_ptr<MeshData> data) : data_(std::move(data)) {}
const MeshData& Mesh::data() const { return *data_; }
const std::vector<StageTime>& Mesh::loadStages() const { return data_->loadStages; }
const std::vector<std::string>& Mesh::warnings() const { return data_->warnings; }

Mesh Mesh::load(const std::filesystem::path& path) {
    std::vector<std::string> warnings;
    MeshData data = loadMeshFile(path, &warnings);
    data.warnings = std::move(warnings);
    return wrap(std::move(data));
}

Mesh Mesh::parse(std::span<const std::uint8_t> bytes, const std::string& name) {
    std::vector<std::string> warnings;
    MeshData data = parseMeshBytes({reinterpret_cast<const char*>(bytes.data()), bytes.size()}, name, &warnings);
    data.warnings = std::move(warnings);
    return wrap(std::move(data));
}

std::size_t Mesh::targetCount() const { return data_->scene ? data_->scene->targets.size() : 0; }

Mesh Mesh::target(std::size_t k) const {
    if (k >= targetCount())
        throw settingError("target", std::to_string(k) + " is not one of the mesh's " + std::to_string(targetCount()) +
                                         " morph targets");
    const MorphTarget& t = data_->scene->targets[k];
    MeshData m = *data_;
    m.scene = nullptr;
    m.source = data_->source + " (" + t.name + ")";
    for (std::size_t i = 0; i < m.positions.size(); ++i) m.positions[i] += t.positions[i];
    if (t.normals.empty()) {
        m.normals = computeNormals(m.positions, m.triangles);
    } else {
        for (std::size_t i = 0; i < m.normals.size(); ++i) {
            const glm::vec3 n = m.normals[i] + t.normals[i];
            const float len = glm::length(n);
            m.normals[i] = len > 1e-6f && std::isfinite(len) ? n / len : data_->normals[i];
        }
    }
    return wrap(std::move(m));
}

std::vector<float> Mesh::defaultWeights() const {
    return data_->scene ? data_->scene->weights : std::vector<float>{};
}

std::vector<float> Mesh::animationWeights(std::size_t animation, double seconds) const {
    if (!data_->scene || animation >= data_->scene->animations.size())
        throw settingError("animation", std::to_string(animation) + " is not one of the mesh's animations");
    return sampleWeights(data_->scene->animations[animation], targetCount(), seconds);
}

Mesh Mesh::fromArrays(std::span<const float> positions, std::span<const std::uint32_t> triangles,
                      std::span<const float> normals, const std::string& name) {
    if (positions.size() % 3 != 0 || triangles.size() % 3 != 0 || (!normals.empty() && normals.size() != positions.size()))
        throw Error(ErrorKind::Input, name + ": positions and normals need 3 floats per vertex, triangles 3 indices each");
    MeshData mesh;
    mesh.source = name;
    for (std::size_t i = 0; i < positions.size(); i += 3) {
        glm::vec3 p{positions[i], positions[i + 1], positions[i + 2]};
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw Error(ErrorKind::Input, name + ": vertex " + std::to_string(i / 3) + " is not finite");
        mesh.positions.push_back(p);
    }
    for (std::uint32_t index : triangles)
        if (index >= mesh.vertexCount())
            throw Error(ErrorKind::Input, name + ": triangle index " + std::to_string(index) + " is out of range (" +
                                              std::to_string(mesh.vertexCount()) + " vertices)");
    mesh.triangles.assign(triangles.begin(), triangles.end());
    for (std::size_t t = 0; t < mesh.triangles.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = mesh.triangles[t + k], b = mesh.triangles[t + (k + 1) % 3];
            mesh.edges.push_back(a < b ? Edge{a, b} : Edge{b, a});
        }
    std::sort(mesh.edges.begin(), mesh.edges.end());
    mesh.edges.erase(std::unique(mesh.edges.begin(), mesh.edges.end()), mesh.edges.end());
    if (normals.empty()) {
        mesh.normals = computeNormals(mesh.positions, mesh.triangles);
    } else {
        mesh.normalsFromFile = true;
        for (std::size_t i = 0; i < normals.size(); i += 3) {
            glm::vec3 n{normals[i], normals[i + 1], normals[i + 2]};
            float length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
            mesh.normals.push_back(length > 0.0f && std::isfinite(length) ? n / length : glm::vec3(0, 0, 1));
        }
    }
    return wrap(std::move(mesh));
}

Mesh Mesh::demoSphere() { return wrap(vkmorph::demoSphere()); }
Mesh Mesh::demoCube() { return wrap(vkmorph::demoCube()); }

std::pair<Mesh, Mesh> Mesh::generatedPair(std::size_t vertices, bool withEdges) {
    SpherePair pair = makeSpherePair(vertices, withEdges);
    return {wrap(std::move(pair.sphere)), wrap(std::move(pair.cube))};
}

const std::string& Mesh::source() const { return data_->source; }
std::size_t Mesh::vertexCount() const { return data_->vertexCount(); }
std::size_t Mesh::triangleCount() const { return data_->triangleCount(); }
std::size_t Mesh::edgeCount() const { return data_->edges.size(); }
std::span<const float> Mesh::positions() const { return floats(data_->positions); }
std::span<const float> Mesh::normals() const { return floats(data_->normals); }
std::span<const std::uint32_t> Mesh::triangles() const { return data_->triangles; }

MeshInfo Mesh::info() const {
    const MeshData& m = *data_;
    Bounds b = computeBounds(m);
    MeshStats stats = analyse(m);
    MeshInfo info{.source = m.source,
                    .format = m.format,
                    .vertices = m.vertexCount(),
                    .triangles = m.triangleCount(),
                    .edges = m.edges.size(),
                    .points = m.points.size(),
                    .normalsFromFile = m.normalsFromFile,
                    .texcoords = !m.texcoords.empty(),
                    .colors = !m.colors.empty(),
                    .bounds = {fromGlm(glm::dvec3(b.min) + m.origin), fromGlm(glm::dvec3(b.max) + m.origin)},
                    .diagonal = b.diagonal(),
                    .components = stats.components,
                    .boundaryEdges = stats.boundaryEdges,
                    .nonManifoldEdges = stats.nonManifoldEdges,
                    .nonManifoldVertices = stats.nonManifoldVertices,
                    .degenerateFaces = stats.degenerateFaces,
                    .looseVertices = stats.looseVertices,
                    .eulerCharacteristic = stats.eulerCharacteristic,
                    .genus = stats.genus.value_or(-1),
                    .warnings = m.warnings};
    if (m.scene) {
        const SceneContents& scene = *m.scene;
        for (const SceneMeshSummary& s : scene.meshes)
            info.sceneMeshes.push_back({.name = s.name, .instances = s.instances, .primitives = s.primitives, .targets = s.targets});
        for (std::size_t k = 0; k < scene.targets.size(); ++k)
            info.targets.push_back({.name = scene.targets[k].name,
                                    .defaultWeight = k < scene.weights.size() ? scene.weights[k] : 0.0f});
        static constexpr const char* kInterpolation[] = {"LINEAR", "STEP", "CUBICSPLINE"};
        for (const WeightsAnimation& a : scene.animations)
            info.animations.push_back({.name = a.name,
                                       .channels = a.channels,
                                       .movesWeights = !a.times.empty(),
                                       .interpolation = a.times.empty() ? "" : kInterpolation[int(a.interpolation)],
                                       .duration = a.duration(),
                                       .keyframes = a.times.size()});
    }
    return info;
}

Mesh loadMesh(const std::filesystem::path& path) { return Mesh::load(path); }

Mesh meshFromArrays(std::span<const float> positions, std::span<const std::uint32_t> triangles,
                    std::span<const float> normals, const std::string& name) {
    return Mesh::fromArrays(positions, triangles, normals, name);
}

namespace {

template <class Vec> std::vector<Vec> vectors(const std::vector<float>& v) {
    std::vector<Vec> out(v.size() / std::size_t(Vec::length()));
    std::memcpy(out.data(), v.data(), out.size() * sizeof(Vec));
    return out;
}

// The geometry checked (sizes, indices) as the base of a glTF mesh.
GltfMorphOut gltfBase(const Geometry& g) {
    MeshData m = fromGeometry(g);
    GltfMorphOut out;
    out.positions = std::move(m.positions);
    out.normals = std::move(m.normals);
    out.colors = std::move(m.colors);
    out.texcoords = std::move(m.texcoords);
    out.triangles = std::move(m.triangles);
    return out;
}

bool isBinaryGltf(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".glb";
}

} // namespace

void saveGltf(const std::filesystem::path& path, const Geometry& geometry) {
    saveFile(path, encodeGltf(gltfBase(geometry), isBinaryGltf(path)));
}

void saveObj(const std::filesystem::path& path, const Geometry& geometry) {
    std::ostringstream text;
    writeObj(text, fromGeometry(geometry));
    std::string obj = text.str();
    writeFileAtomic(path, std::span(reinterpret_cast<const std::uint8_t*>(obj.data()), obj.size()));
}

void saveFile(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) { writeFileAtomic(path, bytes); }
void savePng(const std::filesystem::path& path, const RgbaImage& image) { writePng(path, image); }
// encodePng is io/png.cpp's, exported as it is.

// --- The device ----------------------------------------------------------------------------------------------------

namespace {

DeviceDescription describe(const gpu::DeviceInfo& d) {
    return {.index = d.index,
            .name = d.name,
            .type = d.type,
            .driver = d.driver,
            .apiVersion = d.apiVersion,
            .usable = d.usable,
            .whyNotUsable = d.whyNotUsable};
}

} // namespace

std::vector<DeviceDescription> listDevices() {
    std::vector<DeviceDescription> out;
    for (const gpu::DeviceInfo& d : gpu::listDevices()) out.push_back(describe(d));
    return out;
}

struct Engine::Impl {
    gpu::Context context;
    DeviceDescription description;
};

Engine::Engine(const DeviceOptions& options)
    : impl_(new Impl{gpu::Context(gpu::ContextOptions{.validation = options.validation,
                                                      .device = options.device,
                                                      .pipelineCacheDirectory = options.pipelineCacheDirectory,
                                                      .printValidationMessages = true}),
                     {}}) {
    impl_->description = describe(impl_->context.info());
}
Engine::Engine(const ApplicationDevice& d)
    : impl_(new Impl{gpu::Context(gpu::AdoptedDevice{.instance = d.instance,
                                                     .physicalDevice = d.physicalDevice,
                                                     .device = d.device,
                                                     .queueFamily = d.queueFamily,
                                                     .queue = d.queue,
                                                     .pipelineCacheDirectory = d.pipelineCacheDirectory}),
                     {}}) {
    impl_->description = describe(impl_->context.info());
}
Engine::~Engine() = default;
Engine::Engine(Engine&&) noexcept = default;
Engine& Engine::operator=(Engine&&) noexcept = default;
const DeviceDescription& Engine::device() const { return impl_->description; }
std::string Engine::deviceName() const { return impl_->context.info().name; }
std::uint32_t Engine::validationMessages() const { return impl_->context.validationMessageCount(); }

// --- The morph ---------------------------------------------------------------------------------------------------

struct Morph::Impl {
    PreparedMorph prepared;
    std::vector<std::string> sources; // the keyframes' names
    bool blendShapes = false;
};

std::vector<MeshData> Morph::takeData(std::vector<Mesh>& meshes) {
    std::vector<MeshData> out;
    out.reserve(meshes.size());
    for (Mesh& m : meshes) {
        std::shared_ptr<MeshData> data = std::exchange(m.data_, std::make_shared<MeshData>());
        out.push_back(data.use_count() == 1 ? std::move(*data) : *data);
    }
    return out;
}

Morph::Morph(std::vector<Mesh> keyframes, const MorphSettings& settings, const MorphProgressFn& progress)
    : impl_(new Impl) {
    for (const Mesh& m : keyframes) impl_->sources.push_back(m.source());
    impl_->prepared = buildMorph(takeData(keyframes), settings, progress);
}
Morph::Morph(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Morph Morph::blendShapes(Mesh base, std::vector<Mesh> targets) {
    if (targets.empty() || targets.size() > 7)
        throw settingError("targets", "blend shapes take 1 to 7 targets, not " + std::to_string(targets.size()));
    auto impl = std::make_unique<Impl>();
    impl->sources.push_back(base.source());
    for (const Mesh& t : targets) impl->sources.push_back(t.source());
    std::vector<Mesh> all{std::move(base)};
    all.insert(all.end(), targets.begin(), targets.end());
    targets.clear();
    std::vector<MeshData> data = takeData(all);
    MorphSegment segment{.start = std::move(data[0]), .end = std::move(data[1])};
    for (std::size_t k = 2; k < data.size(); ++k) segment.moreShapes.push_back(std::move(data[k]));
    impl->prepared.reports.push_back({.method = CorrespondenceMethod::VertexByVertex,
                                      .description = "blend shapes, vertex by vertex",
                                      .vertices = segment.start.vertexCount(),
                                      .triangles = segment.start.triangleCount()});
    impl->prepared.segments.push_back(std::move(segment));
    impl->blendShapes = true;
    return Morph(std::move(impl));
}

Morph::~Morph() = default;
Morph::Morph(Morph&&) noexcept = default;
Morph& Morph::operator=(Morph&&) noexcept = default;
std::size_t Morph::segmentCount() const { return impl_->prepared.segments.size(); }
std::size_t Morph::keyframeCount() const { return impl_->sources.size(); }
const std::string& Morph::keyframeSource(std::size_t keyframe) const { return impl_->sources.at(keyframe); }
const CorrespondenceReport& Morph::report(std::size_t segment) const { return impl_->prepared.reports.at(segment); }

namespace {

const MorphSegment& segmentOf(const Morph::Impl& impl, std::size_t segment) {
    if (segment >= impl.prepared.segments.size())
        throw settingError("segment", std::to_string(segment) + " does not exist (the morph has " +
                                          std::to_string(impl.prepared.segments.size()) + ")");
    const MorphSegment& s = impl.prepared.segments[segment];
    if (s.start.positions.empty()) throw settingError("morph", "was moved into a renderer and holds no meshes");
    return s;
}

} // namespace

Fidelity Morph::fidelity(std::size_t segment) const {
    const MorphSegment& s = segmentOf(*impl_, segment);
    const std::vector<MeshData>& keys = impl_->prepared.keyframes;
    if (s.endKey >= keys.size()) throw settingError("segment", "the morph keeps no keyframes to compare with");
    if (s.volume) { // the ends draw the inputs: the fields' surface next to them is what can differ
        MeshData start = polygonise(*s.volume, 0.0f), end = polygonise(*s.volume, 1.0f);
        // The automatic grid measured the closed ends already, as this does.
        const CorrespondenceReport* built =
            segment < impl_->prepared.reports.size() ? &impl_->prepared.reports[segment] : nullptr;
        Fidelity f;
        f.start = built && built->volumeFieldStart ? *built->volumeFieldStart : relativeHausdorff(start, keys[s.startKey]);
        f.end = built && built->volumeFieldEnd ? *built->volumeFieldEnd : relativeHausdorff(end, keys[s.endKey]);
        double ends = (enclosedVolume(start) + enclosedVolume(end)) / 2.0;
        f.middleVolume = ends > 0.0 ? enclosedVolume(polygonise(*s.volume, 0.5f)) / ends : 0.0;
        return f;
    }
    return measureFidelity(s.start, s.end, keys[s.startKey], keys[s.endKey]);
}

Geometry Morph::segmentStart(std::size_t segment) const { return toGeometry(segmentOf(*impl_, segment).start); }

Geometry Morph::segmentEnd(std::size_t segment) const {
    const MorphSegment& s = segmentOf(*impl_, segment);
    Geometry g = toGeometry(s.end);
    if (s.volume) return g; // the end mesh as it is
    g.triangles = s.start.triangles; // one topology: the shared mesh's
    g.edges = toGeometry(s.start).edges;
    return g;
}

Geometry Morph::geometry(Engine& engine, double t) const {
    FramePosition at = locateChecked(t, std::uint32_t(segmentCount()), impl_->prepared.easing);
    const MorphSegment& segment = segmentOf(*impl_, at.segment);
    if (segment.volume) // the surface the device makes between the ends, by the same algorithm
        return toGeometry(at.t <= 0.0f   ? segment.start
                          : at.t >= 1.0f ? segment.end
                                         : polygonise(*segment.volume, float(at.t)));
    gpu::Context& context = engine.impl().context;
    MorphPass pass(context, segment.start, segment.end, segment.options);
    context.submitOnce([&](VkCommandBuffer cmd) { pass.record(cmd, at.t); });
    std::vector<std::byte> bytes = gpu::downloadBuffer(context, pass.output());
    std::vector<float> v(bytes.size() / sizeof(float));
    std::memcpy(v.data(), bytes.data(), bytes.size());

    Geometry g = segmentStart(at.segment);
    for (std::size_t i = 0; i < segment.start.vertexCount(); ++i) {
        const float* p = &v[i * MORPHED_VERTEX_FLOATS];
        std::copy(p, p + 3, g.positions.begin() + std::ptrdiff_t(3 * i));
        std::copy(p + 3, p + 6, g.normals.begin() + std::ptrdiff_t(3 * i));
    }
    auto download = [&](const gpu::Buffer* buffer, std::vector<float>& into, std::size_t perVertex) {
        into.clear();
        if (!buffer) return;
        std::vector<std::byte> data = gpu::downloadBuffer(context, *buffer);
        into.resize(segment.start.vertexCount() * perVertex);
        std::memcpy(into.data(), data.data(), into.size() * sizeof(float));
    };
    download(pass.colors(), g.colors, 3);
    download(pass.texcoords(), g.texcoords, 2);
    return g;
}

MorphPosition locate(const Morph& morph, double t) {
    FramePosition at = locateChecked(t, std::uint32_t(morph.segmentCount()), morph.impl().prepared.easing);
    return {.segment = at.segment, .local = at.t};
}

GltfMorphReport saveGltf(const std::filesystem::path& path, const Morph& morph, std::span<const double> times,
                         double fps) {
    if (!(fps > 0.0 && std::isfinite(fps))) throw settingError("fps", "must be a positive number");
    const std::size_t keyframes = morph.keyframeCount();
    if (keyframes < 2) throw Error(ErrorKind::Usage, "a glTF morph needs two keyframes or more");
    GltfMorphOut out = gltfBase(morph.segmentStart(0)); // an error for a morph moved into a renderer
    const PreparedMorph& prepared = morph.impl().prepared;
    for (const MorphSegment& segment : prepared.segments)
        if (!segment.options.phase.empty())
            throw Error(ErrorKind::Usage, "a morph with per-vertex timing (a sweep or a weight map) has no glTF form: "
                                          "glTF weights move the whole mesh at once (write one shape at a t instead)");
    const std::vector<CarriedShape> shapes = carryShapes(prepared.segments, morph.impl().sources);
    GltfMorphReport report;
    // Which target each segment ends at; -1: the base (a loop of one shared mesh back to the first keyframe).
    std::vector<int> endTarget(shapes.size(), -1);
    for (std::size_t s = 0; s < shapes.size(); ++s) {
        const MorphSegment& segment = prepared.segments[s];
        if (segment.endKey == 0 && shapes[s].positions == prepared.segments[0].start.positions) continue;
        endTarget[s] = int(out.targetPositions.size());
        out.targetPositions.push_back(shapes[s].positions);
        out.targetNormals.push_back(shapes[s].normals);
        GltfTargetReport target{.name = std::filesystem::path(morph.keyframeSource(segment.endKey)).stem().string(),
                                .keyframe = segment.endKey,
                                .carried = shapes[s].carried};
        if (target.carried) {
            MeshData shape;
            shape.positions = shapes[s].positions;
            shape.triangles = prepared.segments[0].start.triangles;
            target.fidelity = relativeHausdorff(shape, prepared.keyframes.at(segment.endKey));
        }
        out.targetNames.push_back(target.name);
        report.targets.push_back(std::move(target));
        // Blend shapes (Morph::blendShapes): the targets beyond the first.
        for (std::size_t k = 0; k < segment.moreShapes.size(); ++k) {
            out.targetPositions.push_back(segment.moreShapes[k].positions);
            out.targetNormals.push_back(segment.moreShapes[k].normals);
            const std::size_t key = std::size_t(segment.endKey) + 1 + k;
            report.targets.push_back({.name = std::filesystem::path(morph.keyframeSource(key)).stem().string(), .keyframe = key});
            out.targetNames.push_back(report.targets.back().name);
        }
    }
    // Each frame a keyframe of the animation: the segment's two ends weighted by where in it the frame is.
    for (std::size_t i = 0; i < times.size(); ++i) {
        const MorphPosition at = locate(morph, times[i]);
        std::vector<float> w(out.targetPositions.size(), 0.0f);
        const int from = at.segment == 0 ? -1 : endTarget[at.segment - 1], to = endTarget[at.segment];
        if (from >= 0) w[std::size_t(from)] += 1.0f - at.local;
        if (to >= 0) w[std::size_t(to)] += at.local;
        out.times.push_back(float(double(i) / fps));
        out.weights.insert(out.weights.end(), w.begin(), w.end());
    }
    saveFile(path, encodeGltf(out, isBinaryGltf(path)));
    return report;
}

std::vector<double> sequenceTimes(const Morph& morph, std::uint32_t frames, std::uint32_t hold) {
    if (frames == 0) throw settingError("frames", "must be at least 1");
    Timeline timeline(frames, std::uint32_t(morph.segmentCount()), hold, morph.impl().prepared.easing);
    std::vector<double> times(frames);
    for (std::uint32_t i = 0; i < frames; ++i) times[i] = timeline.sequenceT(i);
    return times;
}

// --- Frames --------------------------------------------------------------------------------------------------------

namespace {

double morphBytesPerVertex(const MorphSegment& segment) {
    const MeshData& a = segment.start;
    const MeshData& b = segment.end;
    // Two shapes read (the other blend-shape weights are zero and skipped), the blended vertex written: each
    // MORPHED_VERTEX_FLOATS floats, as they move through memory (8 of them, for 6 that carry data).
    double bytes = 3.0 * MORPHED_VERTEX_FLOATS * sizeof(float);
    if (!a.colors.empty() && !b.colors.empty()) bytes += 3 * 12.0;
    if (!a.texcoords.empty() && !b.texcoords.empty()) bytes += 3 * 8.0;
    if (!segment.options.phase.empty()) bytes += 4.0;
    return bytes;
}

} // namespace

struct Renderer::Impl {
    std::uint32_t segments;
    Easing easing;
    double bytesPerVertex;
    MorphRenderer renderer;

    FramePosition at(double t) const { return locateChecked(t, segments, easing); }
};

Renderer::Renderer(Engine& engine, const Morph& morph, const RenderSettings& settings)
    : impl_(new Impl{std::uint32_t(morph.segmentCount()), morph.impl().prepared.easing,
                     morph.segmentCount() ? morphBytesPerVertex(morph.impl().prepared.segments[0]) : 0.0,
                     MorphRenderer(engine.impl().context, morph.impl().prepared.segments, settings)}) {}

Renderer::Renderer(Engine& engine, Morph&& morph, const RenderSettings& settings)
    : impl_(new Impl{std::uint32_t(morph.segmentCount()), morph.impl().prepared.easing,
                     morph.segmentCount() ? morphBytesPerVertex(morph.impl().prepared.segments[0]) : 0.0,
                     MorphRenderer(engine.impl().context, std::move(morph.impl_->prepared.segments), settings)}) {
    morph.impl_->prepared.keyframes.clear();
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

void Renderer::render(double t, RgbaImage& into) {
    FramePosition at = impl_->at(t);
    impl_->renderer.renderFrame(at.segment, at.t, into, float(at.sequenceT));
}

RgbaImage Renderer::render(double t) {
    RgbaImage image;
    render(t, image);
    return image;
}

RgbaImage Renderer::render(std::span<const float> weights) {
    RgbaImage image;
    impl_->renderer.renderFrame(0, MorphWeights::blend(std::vector<float>(weights.begin(), weights.end())), image);
    return image;
}

void Renderer::renderFrames(std::span<const double> times,
                            const std::function<void(std::size_t, const RgbaImage&)>& take) {
    for (double t : times) (void)impl_->at(t); // every t checked before any frame is recorded
    impl_->renderer.renderSequence(
        std::uint32_t(times.size()), [&](std::uint32_t n) { return impl_->at(times[n]); },
        [&](std::uint32_t n, const RgbaImage& frame) { take(n, frame); });
}

const std::vector<StageTime>& Renderer::setupStages() const { return impl_->renderer.setupStages(); }

FrameTimings Renderer::renderMeasured(double t, RgbaImage& into) {
    FramePosition at = impl_->at(t);
    MorphRenderer::StageTimes times = impl_->renderer.renderFrameMeasured(at.segment, at.t, into, float(at.sequenceT));
    MorphRenderer::TriangleCounts counts = impl_->renderer.surfaceTriangles(at.segment);
    if (at.t > 0.0f && at.t < 1.0f) // a volume's frame draws what its pass made, not the start mesh
        if (MorphRenderer::VolumeCounts made = impl_->renderer.volumeCounts(at.segment); made.capacity > 0)
            counts = {.triangles = made.triangles, .kept = made.triangles, .culled = false};
    return {.morphMs = times.morph,
            .cullMs = times.cull,
            .rasterMs = times.raster,
            .readbackMs = times.readback,
            .triangles = counts.triangles,
            .trianglesKept = counts.kept,
            .culled = counts.culled,
            .morphBytesPerVertex = impl_->bytesPerVertex};
}

void Renderer::record(VkCommandBuffer cmd, double t, const TargetImage& target) {
    FramePosition at = impl_->at(t);
    impl_->renderer.recordFrame(cmd, at.segment, at.t, {.image = target.image, .view = target.view, .layout = target.layout},
                                float(at.sequenceT));
}

struct ReferenceMorph::Impl {
    MorphReference reference;
    std::size_t vertices;
};

bool ReferenceMorph::fits(Engine& engine, std::size_t vertices) {
    return MorphReference::fits(engine.impl().context, vertices);
}
ReferenceMorph::ReferenceMorph(Engine& engine, std::size_t vertices)
    : impl_(new Impl{MorphReference(engine.impl().context, std::uint32_t(std::min<std::size_t>(vertices, 0xffffffffu))),
                     vertices}) {}
ReferenceMorph::~ReferenceMorph() = default;
ReferenceMorph::ReferenceMorph(ReferenceMorph&&) noexcept = default;
ReferenceMorph& ReferenceMorph::operator=(ReferenceMorph&&) noexcept = default;
std::size_t ReferenceMorph::vertices() const { return impl_->vertices; }
double ReferenceMorph::measure(float t) { return impl_->reference.measure(t); }

// --- Outputs -------------------------------------------------------------------------------------------------------

struct FrameWriter::Impl {
    std::unique_ptr<FrameSink> sink;
    std::uint32_t frameCount, width, height;
};

FrameWriter::FrameWriter(const OutputSettings& settings, std::FILE* stream)
    : impl_(new Impl{makeFrameSink(settings, stream ? stream : stdout), settings.frameCount, settings.width,
                     settings.height}) {}
FrameWriter::~FrameWriter() = default;
FrameWriter::FrameWriter(FrameWriter&&) noexcept = default;
FrameWriter& FrameWriter::operator=(FrameWriter&&) noexcept = default;
void FrameWriter::write(std::uint32_t index, const RgbaImage& frame) {
    if (index >= impl_->frameCount)
        throw Error(ErrorKind::Usage, "FrameWriter::write: frame " + std::to_string(index) + " of a sequence of " +
                                          std::to_string(impl_->frameCount) + " frames (0.." +
                                          std::to_string(impl_->frameCount - 1) + ")");
    if (frame.width != impl_->width || frame.height != impl_->height ||
        frame.pixels.size() != std::size_t(frame.width) * frame.height * 4)
        throw Error(ErrorKind::Usage, "FrameWriter::write: a " + std::to_string(frame.width) + "x" +
                                          std::to_string(frame.height) + " frame where the output is " +
                                          std::to_string(impl_->width) + "x" + std::to_string(impl_->height));
    impl_->sink->write(index, frame);
}
void FrameWriter::finish() { impl_->sink->finish(); }
std::string FrameWriter::describe() const { return impl_->sink->describe(); }
bool FrameWriter::framesStandAlone() const { return impl_->sink->framesStandAlone(); }

std::vector<std::filesystem::path> staleFrames(const OutputSettings& settings) { return framesBeyond(settings); }

} // namespace vkmorph
