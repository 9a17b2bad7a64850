// libFuzzer targets for the PLY and glTF readers, one source compiled twice (VKMORPH_FUZZ_GLTF picks glTF):
// bytes -> readPly + buildPolygonMesh, or loadGltf from memory -> the checks every loaded mesh must pass, and for
// glTF the morph targets' sizes and the weights an animation gives. A bug is what it is for fuzz_obj: anything but
// a vkmorph::Error escaping, an error that does not name the source, a broken mesh, a sanitizer report, a hang or
// a blow-up in memory.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "core/error.h"
#include "fuzz_mesh_checks.h"
#include "mesh/mesh.h"
#include "mesh/scene.h"
#ifdef VKMORPH_FUZZ_GLTF
#include "mesh/gltf_loader.h"
constexpr const char* kSource = "fuzz.gltf";
#else
#include "mesh/mesh_readers.h"
constexpr const char* kSource = "fuzz.ply";
#endif

namespace {

vkmorph::MeshData load(std::string_view bytes) {
#ifdef VKMORPH_FUZZ_GLTF
    return vkmorph::loadGltf(bytes, kSource, nullptr, nullptr);
#else
    return vkmorph::buildPolygonMesh(vkmorph::readPly(bytes, kSource), kSource);
#endif
}

void checkScene(const vkmorph::MeshData& m) {
    if (!m.scene) return;
    const std::size_t n = m.vertexCount();
    for (const vkmorph::MorphTarget& t : m.scene->targets) {
        if (t.positions.size() != n) bug("a target's positions are not one per vertex", t.positions.size());
        if (!t.normals.empty() && t.normals.size() != n) bug("a target's normals are not one per vertex", t.normals.size());
    }
    for (const vkmorph::WeightsAnimation& a : m.scene->animations)
        for (double t : {-1.0, 0.0, a.duration() * 0.37, a.duration(), a.duration() + 1.0})
            if (vkmorph::sampleWeights(a, m.scene->targets.size(), t).size() != m.scene->targets.size())
                bug("an animation's weights are not one per target");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    vkmorph::MeshData mesh;
    try {
        mesh = load(bytes);
    } catch (const vkmorph::Error& e) {
        if (!std::string_view(e.what()).starts_with(kSource)) {
            std::fprintf(stderr, "fuzz: error without the source name: %s\n", e.what());
            std::abort();
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz: not a vkmorph::Error: %s\n", e.what());
        std::abort();
    }
    checkMesh(mesh, true);
    checkScene(mesh);
    return 0;
}
