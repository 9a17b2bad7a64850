// glTF 2.0 input: files the tests write (node hierarchies, primitives, index types, sparse and quantized
// accessors, morph targets, animations, .glb), the Khronos SimpleMorph sample, and malformed files.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "gltf_builder.h"
#include "mesh/mesh_file.h"
#include "mesh/scene.h"
#include "mesh_checks.h"

using Catch::Matchers::Contains;
using gltftest::GltfBuilder;
using meshtest::checkWellFormed;
using meshtest::failureOf;
using meshtest::meshErrorOf;
using meshtest::parsedMesh;
using vkmorph::MeshData;

namespace {

namespace fs = std::filesystem;
using namespace gltftest;


const std::vector<float> kGltfTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

// One triangle mesh and one node showing it.
GltfBuilder triangleScene(const std::string& primitiveExtra = "") {
    GltfBuilder b;
    const int p = b.data(kGltfTriangle, kFloat, "VEC3");
    b.members = {"\"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": " + std::to_string(p) + "}" +
                     primitiveExtra + "}]}]",
                 "\"nodes\": [{\"mesh\": 0}]", "\"scenes\": [{\"nodes\": [0]}]", "\"scene\": 0"};
    return b;
}

} // namespace

TEST_CASE("glTF: a node hierarchy places every primitive, with u8, u16, u32 and no indices", "[gltf]") {
    GltfBuilder b;
    const int p = b.data(kGltfTriangle, kFloat, "VEC3");
    const int i8 = b.data(std::vector<std::uint8_t>{0, 1, 2}, kUByte, "SCALAR");
    const int i16 = b.data(std::vector<std::uint16_t>{0, 1, 2}, kUShort, "SCALAR");
    const int i32 = b.data(std::vector<std::uint32_t>{0, 1, 2}, kUInt, "SCALAR");
    const std::string pos = "{\"POSITION\": " + std::to_string(p) + "}";
    b.members = {
        "\"meshes\": [{\"primitives\": [{\"attributes\": " + pos + ", \"indices\": " + std::to_string(i8) +
            "}, {\"attributes\": " + pos + ", \"indices\": " + std::to_string(i16) + "}]}, {\"primitives\": [" +
            "{\"attributes\": " + pos + ", \"indices\": " + std::to_string(i32) + "}, {\"attributes\": " + pos + "}]}]",
        "\"nodes\": [{\"translation\": [10, 0, 0], \"children\": [1]}, {\"scale\": [2, 2, 2], \"mesh\": 0, "
        "\"children\": [2]}, {\"matrix\": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,5,1], \"mesh\": 1}, {\"mesh\": 0}]",
        "\"scenes\": [{\"nodes\": [3]}, {\"nodes\": [0]}]", "\"scene\": 1"};
    const MeshData m = parsedMesh(b.embedded(), "tree.gltf");
    CHECK(m.format == "glTF");
    REQUIRE(m.vertexCount() == 12); // four primitives of three vertices; node 3 is in the other scene
    CHECK(m.triangleCount() == 4);
    CHECK(m.positions[1] == glm::vec3(12, 0, 0));  // 2 x (1, 0, 0) + (10, 0, 0)
    CHECK(m.positions[5] == glm::vec3(10, 2, 0));
    CHECK(m.positions[7] == glm::vec3(12, 0, 10)); // the child's (0, 0, 5) scaled by its parent
    CHECK(m.positions[11] == glm::vec3(10, 2, 10));
    CHECK(m.triangles == std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11});
    REQUIRE(m.scene);
    REQUIRE(m.scene->meshes.size() == 2);
    CHECK(m.scene->meshes[0].primitives == 2);
    CHECK(m.scene->meshes[1].instances == 1);
    CHECK(m.normals[0] == glm::vec3(0, 0, 1));
}

TEST_CASE("glTF: a rotation, and a mirroring scale that turns the winding round", "[gltf]") {
    GltfBuilder b = triangleScene();
    b.members[1] = "\"nodes\": [{\"rotation\": [0, 0, 0.7071067811865476, 0.7071067811865476], \"scale\": [1, 1, -1], \"mesh\": 0}]";
    const MeshData m = parsedMesh(b.embedded(), "turned.gltf");
    CHECK(m.positions[1].x == Approx(0.0f).margin(1e-6));
    CHECK(m.positions[1].y == Approx(1.0f));
    CHECK(m.triangles == std::vector<std::uint32_t>{0, 2, 1});
}

TEST_CASE("glTF: a sparse accessor, quantized and normalized attributes", "[gltf]") {
    GltfBuilder b;
    const int p = b.view(bytesOf(kGltfTriangle));
    const int idx = b.view(bytesOf(std::vector<std::uint8_t>{2}));
    const int val = b.view(bytesOf(std::vector<float>{0, 3, 0}));
    const int sparse = b.accessor(p, kFloat, 3, "VEC3",
                                  "\"sparse\": {\"count\": 1, \"indices\": {\"bufferView\": " + std::to_string(idx) +
                                      ", \"componentType\": 5121}, \"values\": {\"bufferView\": " + std::to_string(val) + "}}");
    const int q = b.data(std::vector<std::int16_t>{0, 0, 0, 32767, 0, 0, 0, 32767, 0}, kShort, "VEC3", "\"normalized\": true");
    const int n = b.data(std::vector<std::int8_t>{0, 0, 127, 0, 0, 127, 0, 0, -128}, kByte, "VEC3", "\"normalized\": true");
    const int uv = b.data(std::vector<std::uint16_t>{0, 0, 65535, 0, 0, 65535}, kUShort, "VEC2", "\"normalized\": true");
    const int rgb = b.data(std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255}, kUByte, "VEC4",
                           "\"normalized\": true");
    b.members = {"\"extensionsUsed\": [\"KHR_mesh_quantization\"]", "\"extensionsRequired\": [\"KHR_mesh_quantization\"]",
                 "\"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": " + std::to_string(sparse) +
                     "}}, {\"attributes\": {\"POSITION\": " + std::to_string(q) + ", \"NORMAL\": " + std::to_string(n) +
                     ", \"TEXCOORD_0\": " + std::to_string(uv) + ", \"COLOR_0\": " + std::to_string(rgb) + "}}]}]",
                 "\"nodes\": [{\"mesh\": 0}]"}; // no scenes: every root node
    const MeshData m = parsedMesh(b.embedded(), "quantized.gltf");
    REQUIRE(m.vertexCount() == 6);
    CHECK(m.positions[2] == glm::vec3(0, 3, 0)); // the sparse value
    CHECK(m.positions[1] == glm::vec3(0, 0, 0) + glm::vec3(1, 0, 0));
    CHECK(m.positions[4] == glm::vec3(1, 0, 0));
    CHECK(m.positions[5] == glm::vec3(0, 1, 0));
    CHECK(m.normalsFromFile);
    CHECK(m.normals[3] == glm::vec3(0, 0, 1));
    CHECK(m.normals[5] == glm::vec3(0, 0, -1)); // -128 is -1, as -127
    REQUIRE(m.texcoords.size() == 6);
    CHECK(m.texcoords[4] == glm::vec2(1, 1)); // glTF's v down is OBJ's up
    CHECK(m.texcoords[5] == glm::vec2(0, 0));
    REQUIRE(m.colors.size() == 6);
    CHECK(m.colors[0] == glm::vec3(1, 1, 1)); // a primitive without colours is white
    CHECK(m.colors[3] == glm::vec3(1, 0, 0));
    CHECK(m.colors[5] == glm::vec3(0, 0, 1));
}

TEST_CASE("glTF: morph targets, a sparse target, names, weights and a CUBICSPLINE animation in a .glb", "[gltf]") {
    GltfBuilder b;
    const int p = b.data(kGltfTriangle, kFloat, "VEC3");
    const int up = b.data(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}, kFloat, "VEC3");
    const int idx = b.view(bytesOf(std::vector<std::uint16_t>{2, 0}));
    const int val = b.view(bytesOf(std::vector<float>{0, 0, 2}));
    const int out = b.accessor(-1, kFloat, 3, "VEC3",
                               "\"sparse\": {\"count\": 1, \"indices\": {\"bufferView\": " + std::to_string(idx) +
                                   ", \"componentType\": 5123}, \"values\": {\"bufferView\": " + std::to_string(val) + "}}");
    const int times = b.data(std::vector<float>{0, 2}, kFloat, "SCALAR");
    // in-tangents, values, out-tangents of two targets at each keyframe
    const int weights = b.data(std::vector<float>{0, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0}, kFloat, "SCALAR");
    b.members = {"\"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": " + std::to_string(p) +
                     "}, \"targets\": [{\"POSITION\": " + std::to_string(up) + "}, {\"POSITION\": " + std::to_string(out) +
                     "}]}], \"weights\": [0.25, 0.5], \"extras\": {\"targetNames\": [\"up\", \"out\"]}}]",
                 "\"nodes\": [{\"mesh\": 0, \"weights\": [0.75, 0.5]}]", "\"scenes\": [{\"nodes\": [0]}]",
                 "\"animations\": [{\"name\": \"rise\", \"samplers\": [{\"input\": " + std::to_string(times) +
                     ", \"output\": " + std::to_string(weights) + ", \"interpolation\": \"CUBICSPLINE\"}], "
                     "\"channels\": [{\"sampler\": 0, \"target\": {\"node\": 0, \"path\": \"weights\"}}]}]"};
    const MeshData m = parsedMesh(b.glb(), "morph.glb");
    CHECK(m.format == "glTF binary (GLB)");
    REQUIRE(m.scene);
    const vkmorph::SceneContents& s = *m.scene;
    REQUIRE(s.targets.size() == 2);
    CHECK(s.targets[0].name == "up");
    CHECK(s.targets[1].name == "out");
    CHECK(s.targets[0].positions[1] == glm::vec3(0, 0, 1));
    CHECK(s.targets[1].positions == std::vector<glm::vec3>{{0, 0, 0}, {0, 0, 0}, {0, 0, 2}});
    CHECK(s.weights == std::vector<float>{0.75f, 0.5f}); // the node's, not the mesh's
    REQUIRE(s.animations.size() == 1);
    const vkmorph::WeightsAnimation& a = s.animations[0];
    CHECK(a.name == "rise");
    CHECK(a.interpolation == vkmorph::Interpolation::CubicSpline);
    CHECK(a.duration() == 2.0);
    CHECK(vkmorph::sampleWeights(a, 2, 0.0) == std::vector<float>{0, 0});
    CHECK(vkmorph::sampleWeights(a, 2, 2.0) == std::vector<float>{1, 1});
    CHECK(vkmorph::sampleWeights(a, 2, 5.0) == std::vector<float>{1, 1});
    // Halfway, s = 0.5 over 2 s: 0.5 of each value's rise, plus the out-tangent 1 of target 0 times 0.125 x 2 s.
    const std::vector<float> half = vkmorph::sampleWeights(a, 2, 1.0);
    CHECK(half[0] == Approx(0.75f));
    CHECK(half[1] == Approx(0.5f));
}

TEST_CASE("glTF: STEP and LINEAR weights between and at keyframes", "[gltf]") {
    vkmorph::WeightsAnimation a;
    a.times = {1, 2, 4};
    a.values = {0, 1, 1, 0, 0.5f, 0.5f};
    a.interpolation = vkmorph::Interpolation::Linear;
    CHECK(vkmorph::sampleWeights(a, 2, 0.0) == std::vector<float>{0, 1});
    CHECK(vkmorph::sampleWeights(a, 2, 1.5) == std::vector<float>{0.5f, 0.5f});
    CHECK(vkmorph::sampleWeights(a, 2, 3.0) == std::vector<float>{0.75f, 0.25f});
    a.interpolation = vkmorph::Interpolation::Step;
    CHECK(vkmorph::sampleWeights(a, 2, 1.5) == std::vector<float>{0, 1});
    CHECK(vkmorph::sampleWeights(a, 2, 2.0) == std::vector<float>{1, 0});
    CHECK(vkmorph::sampleWeights(a, 2, 9.0) == std::vector<float>{0.5f, 0.5f});
}

TEST_CASE("glTF: SimpleMorph, the Khronos sample", "[gltf][shared]") {
    const MeshData m = vkmorph::loadMeshFile(std::string(VKMORPH_SHARED_MODELS_DIR) + "/../gltf/SimpleMorph.gltf");
    checkWellFormed(m);
    REQUIRE(m.scene);
    REQUIRE(m.scene->targets.size() == 2);
    CHECK(m.scene->weights == std::vector<float>{0.5f, 0.5f});
    REQUIRE(m.scene->animations.size() == 1);
    const vkmorph::WeightsAnimation& a = m.scene->animations[0];
    CHECK(a.times == std::vector<float>{0, 1, 2, 3, 4});
    CHECK(vkmorph::sampleWeights(a, 2, 1.0) == std::vector<float>{0, 1});
    CHECK(vkmorph::sampleWeights(a, 2, 2.0) == std::vector<float>{1, 1});
    CHECK(vkmorph::sampleWeights(a, 2, 3.0) == std::vector<float>{1, 0});
}

TEST_CASE("glTF: a .gltf with its buffer in a file beside it, and one whose buffer is missing", "[gltf]") {
    const fs::path dir = fs::temp_directory_path() / "vkmorph-gltf-test";
    fs::create_directories(dir);
    const GltfBuilder b = triangleScene();
    std::ofstream(dir / "tri.gltf") << b.external("tri.bin");
    std::ofstream(dir / "tri.bin", std::ios::binary) << b.bin;
    std::ofstream(dir / "lost.gltf") << b.external("lost.bin");
    const MeshData m = vkmorph::loadMeshFile(dir / "tri.gltf");
    CHECK(m.vertexCount() == 3);
    const meshtest::Failure f = failureOf([&] { vkmorph::loadMeshFile(dir / "lost.gltf"); });
    CHECK(f.kind == vkmorph::ErrorKind::Input);
    CHECK_THAT(f.message, Contains((dir / "lost.gltf").string() + ": ") && Contains("lost.bin"));
    // From memory there is no directory to read a buffer from.
    CHECK_THAT(meshErrorOf(b.external("tri.bin"), "mem.gltf"), Contains("mem.gltf: ") && Contains("tri.bin"));
    fs::remove_all(dir);
}

TEST_CASE("glTF: malformed files name the file and what is wrong", "[gltf][hostile]") {
    CHECK_THAT(meshErrorOf("{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [", "bad.gltf"),
               Contains("bad.gltf:1: not valid JSON at column 42: syntax error"));
    CHECK_THAT(meshErrorOf("{\"asset\": {\"version\": \"1.0\"}}", "old.gltf"), Contains("old.gltf: glTF 1.0: vkmorph reads glTF 2.0"));
    {
        GltfBuilder b = triangleScene();
        b.accessors[0] = "{\"bufferView\": 0, \"componentType\": 5126, \"count\": 100, \"type\": \"VEC3\"}";
        CHECK_THAT(meshErrorOf(b.embedded(), "far.gltf"),
                   Contains("far.gltf: mesh 0 primitive 0 POSITION (accessor 0): 100 elements from byte 0 reach beyond "
                            "its buffer view (36 bytes)"));
    }
    {
        GltfBuilder b = triangleScene();
        CHECK_THAT(meshErrorOf(b.json("data:application/octet-stream;base64," + base64(b.bin), 1000), "short.gltf"),
                   Contains("short.gltf: not a valid glTF file"));
        b.views[0] = "{\"buffer\": 0, \"byteOffset\": 0, \"byteLength\": 400}";
        CHECK_THAT(meshErrorOf(b.embedded(), "view.gltf"), Contains("view.gltf: ") && Contains("reaches beyond buffer 0 (36 bytes)"));
        b.views[0] = "{\"buffer\": 3, \"byteOffset\": 0, \"byteLength\": 36}";
        CHECK_THAT(meshErrorOf(b.embedded(), "nobuf.gltf"), Contains("nobuf.gltf: ") && Contains("names buffer 3, which does not exist"));
    }
    {
        GltfBuilder b = triangleScene(", \"targets\": [{\"POSITION\": 1}]");
        b.data(std::vector<float>{0, 0, 1, 0, 0, 1}, kFloat, "VEC3");
        CHECK_THAT(meshErrorOf(b.embedded(), "targets.gltf"),
                   Contains("targets.gltf: mesh 0 primitive 0 target 0: POSITION has 2 elements, its primitive's POSITION 3"));
    }
    {
        GltfBuilder b = triangleScene(", \"indices\": 1");
        b.data(std::vector<std::uint16_t>{0, 1, 3}, kUShort, "SCALAR");
        CHECK_THAT(meshErrorOf(b.embedded(), "index.gltf"), Contains("index.gltf: mesh 0 primitive 0: index 3 is out of range (3 vertices)"));
    }
    {
        GltfBuilder b = triangleScene();
        b.members[1] = "\"nodes\": [{\"mesh\": 0, \"children\": [0]}]";
        CHECK_THAT(meshErrorOf(b.embedded(), "cycle.gltf"), Contains("cycle.gltf: node 0 appears twice"));
    }
    CHECK_THAT(meshErrorOf(std::string("glTF\x02\0\0\0\x10\0\0\0", 12), "cut.glb"), Contains("cut.glb: not a valid glTF file"));
}
