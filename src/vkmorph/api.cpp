#include "vkmorph/vkmorph.hpp"

#include <algorithm>
#include <cmath>

#include "gpu/context.h"
#include "io/png.h"
#include "mesh/obj_loader.h"
#include "morph/morph_builder.h"
#include "render/morph_renderer.h"

namespace vkmorph {

const char* version() { return VKMORPH_VERSION_STRING; }

Mesh loadMesh(const std::filesystem::path& path) { return loadObj(path); }

void savePng(const std::filesystem::path& path, const RgbaImage& image) { writePng(path, image); }

Mesh meshFromArrays(std::span<const float> positions, std::span<const std::uint32_t> triangles,
                    std::span<const float> normals, const std::string& name) {
    if (positions.size() % 3 != 0 || triangles.size() % 3 != 0 || (!normals.empty() && normals.size() != positions.size()))
        throw Error(ErrorKind::Input, name + ": positions and normals need 3 floats per vertex, triangles 3 indices each");
    Mesh mesh;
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
    return mesh;
}

struct Engine::Impl {
    gpu::Context context;
};

Engine::Engine(const DeviceOptions& options)
    : impl_(new Impl{gpu::Context(gpu::ContextOptions{.validation = options.validation, .device = options.device})}) {}
Engine::Engine(const ApplicationDevice& d)
    : impl_(new Impl{gpu::Context(gpu::AdoptedDevice{.instance = d.instance,
                                                     .physicalDevice = d.physicalDevice,
                                                     .device = d.device,
                                                     .queueFamily = d.queueFamily,
                                                     .queue = d.queue})}) {}
Engine::~Engine() = default;
Engine::Engine(Engine&&) noexcept = default;
Engine& Engine::operator=(Engine&&) noexcept = default;
std::string Engine::deviceName() const { return impl_->context.info().name; }
std::uint32_t Engine::validationMessages() const { return impl_->context.validationMessageCount(); }

struct Morph::Impl {
    PreparedMorph prepared;
    bool blendShapes = false;
};

Morph::Morph(std::vector<Mesh> keyframes, const MorphSetup& setup)
    : impl_(new Impl{buildMorph(std::move(keyframes), setup), false}) {}
Morph::Morph(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Morph Morph::blendShapes(Mesh base, std::vector<Mesh> targets) {
    if (targets.empty() || targets.size() > 7)
        throw Error(ErrorKind::Usage, "blend shapes: 1 to 7 targets, not " + std::to_string(targets.size()));
    auto impl = std::make_unique<Impl>();
    MorphSegment segment{.start = std::move(base), .end = std::move(targets[0])};
    for (std::size_t k = 1; k < targets.size(); ++k) segment.moreShapes.push_back(std::move(targets[k]));
    impl->prepared.segments.push_back(std::move(segment));
    impl->prepared.methods.push_back("blend shapes, vertex by vertex");
    impl->blendShapes = true;
    return Morph(std::move(impl));
}

Morph::~Morph() = default;
Morph::Morph(Morph&&) noexcept = default;
Morph& Morph::operator=(Morph&&) noexcept = default;
std::size_t Morph::segmentCount() const { return impl_->prepared.segments.size(); }
const std::string& Morph::method(std::size_t segment) const { return impl_->prepared.methods.at(segment); }

struct Renderer::Impl {
    MorphRenderer renderer;
    std::uint32_t segments;
    Easing easing;

    // t over the whole sequence to a segment and its eased t.
    std::pair<std::uint32_t, float> locate(float t) const {
        t = std::clamp(t, 0.0f, 1.0f);
        float u = t * float(segments);
        std::uint32_t segment = std::min(std::uint32_t(u), segments - 1);
        return {segment, ease(easing, u - float(segment))};
    }
};

Renderer::Renderer(Engine& engine, const Morph& morph, const RenderSettings& settings)
    : impl_(new Impl{MorphRenderer(engine.impl().context, morph.impl().prepared.segments, settings),
                     std::uint32_t(morph.segmentCount()), morph.impl().prepared.easing}) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

void Renderer::render(float t, RgbaImage& into) {
    auto [segment, local] = impl_->locate(t);
    impl_->renderer.renderFrame(segment, local, into, t);
}

RgbaImage Renderer::render(std::span<const float> weights) {
    RgbaImage image;
    impl_->renderer.renderFrame(0, MorphWeights::blend(std::vector<float>(weights.begin(), weights.end())), image);
    return image;
}

RgbaImage Renderer::render(float t) {
    RgbaImage image;
    render(t, image);
    return image;
}

void Renderer::record(VkCommandBuffer cmd, float t, const TargetImage& target) {
    auto [segment, local] = impl_->locate(t);
    impl_->renderer.recordFrame(cmd, segment, local, {.image = target.image, .view = target.view, .layout = target.layout}, t);
}

} // namespace vkmorph
