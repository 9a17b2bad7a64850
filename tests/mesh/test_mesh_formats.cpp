// Format detection, and the PLY, STL and OFF readers: files the tests write (ASCII and binary), the OFF copies of
// shared meshes against their OBJ copies, and malformed files.
#include <catch2/catch.hpp>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "mesh/mesh_file.h"
#include "mesh/obj_loader.h"
#include "mesh_checks.h"

using Catch::Matchers::Contains;
using meshtest::checkWellFormed;
using meshtest::failureOf;
using meshtest::meshErrorOf;
using meshtest::parsedMesh;
using vkmorph::MeshData;
using vkmorph::MeshFormat;

namespace {

namespace fs = std::filesystem;


// A unit cube of 6 quads, counter-clockwise from outside.
const float kCube[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const int kQuads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};

std::string asciiPly() {
    std::string s = "ply\nformat ascii 1.0\ncomment a cube\nelement vertex 8\nproperty float x\nproperty float y\n"
                    "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                    "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& v : kCube) s += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + " 255 0 51\n";
    for (const auto& q : kQuads) s += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " + std::to_string(q[3]) + "\n";
    return s;
}

template <class T> void put(std::string& s, T value, bool bigEndian) {
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof b);
    if (bigEndian) std::reverse(b, b + sizeof b);
    s.append(b, sizeof b);
}

std::string binaryPly(bool bigEndian) {
    std::string s = std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex 8\nproperty double x\nproperty double y\nproperty double z\n"
                    "property float nx\nproperty float ny\nproperty float nz\n"
                    "element face 6\nproperty list uchar uint vertex_indices\nproperty int flags\nend_header\n";
    for (const auto& v : kCube) {
        for (float c : v) put<double>(s, c, bigEndian);
        for (float c : v) put<float>(s, c - 0.5f, bigEndian);
    }
    for (const auto& q : kQuads) {
        put<std::uint8_t>(s, 4, bigEndian);
        for (int i : q) put<std::uint32_t>(s, std::uint32_t(i), bigEndian);
        put<std::int32_t>(s, -1, bigEndian);
    }
    return s;
}

// The cube's quads as 12 triangles, each with its own three corners, as STL stores them.
std::vector<std::array<int, 3>> cubeTriangles() {
    std::vector<std::array<int, 3>> t;
    for (const auto& q : kQuads) {
        t.push_back({q[0], q[1], q[2]});
        t.push_back({q[0], q[2], q[3]});
    }
    return t;
}

std::string asciiStl() {
    std::string s = "solid cube\n";
    for (const auto& t : cubeTriangles()) {
        s += "  facet normal 0 0 0\n    outer loop\n";
        for (int i : t)
            s += "      vertex " + std::to_string(kCube[i][0]) + " " + std::to_string(kCube[i][1]) + " " +
                 std::to_string(kCube[i][2]) + "\n";
        s += "    endloop\n  endfacet\n";
    }
    return s + "endsolid cube\n";
}

std::string binaryStl(const std::string& header = "binary cube") {
    std::string s = header;
    s.resize(80, ' ');
    const auto triangles = cubeTriangles();
    put<std::uint32_t>(s, std::uint32_t(triangles.size()), false);
    for (const auto& t : triangles) {
        for (int k = 0; k < 3; ++k) put<float>(s, 0.0f, false);
        for (int i : t)
            for (float c : kCube[i]) put<float>(s, c, false);
        put<std::uint16_t>(s, 0, false);
    }
    return s;
}

void checkCube(const MeshData& m, bool quads) {
    REQUIRE(m.vertexCount() == 8);
    CHECK(m.triangleCount() == 12);
    CHECK(m.edges.size() == (quads ? 12u : 18u));
    CHECK(vkmorph::isClosedSurface(m));
    CHECK(m.polygons.size() == (quads ? 30u : 0u));
}

} // namespace

TEST_CASE("formats: by content where it says, by extension otherwise", "[formats]") {
    using vkmorph::detectFormat;
    CHECK(detectFormat("ply\nformat ascii 1.0\n", "a.obj", std::nullopt) == MeshFormat::Ply);
    CHECK(detectFormat("glTF\x02\0\0\0", "a", std::nullopt) == MeshFormat::Glb);
    CHECK(detectFormat("  {\"asset\": {}}", "model", std::nullopt) == MeshFormat::Gltf);
    CHECK(detectFormat("OFF\n3 1 0\n", "a.ply", std::nullopt) == MeshFormat::Off);
    CHECK(detectFormat("# comment\nCOFF 3 1 0\n", "a", std::nullopt) == MeshFormat::Off);
    CHECK(detectFormat("solid x\n facet normal 0 0 1\n", "a.txt", std::nullopt) == MeshFormat::Stl);
    const std::string stl = binaryStl("solid but binary");
    CHECK(detectFormat(stl, "cube.obj", stl.size()) == MeshFormat::Stl);
    CHECK(detectFormat("v 0 0 0\nf 1 1 1\n", "tri.ply", std::nullopt) == MeshFormat::Obj); // OBJ text, wrong name
    CHECK(detectFormat("v 0 0 0\n", "noextension", std::nullopt) == MeshFormat::Obj);
    CHECK(detectFormat("", "empty", std::nullopt) == MeshFormat::Obj);      // "no vertices: the file is empty"
    CHECK(detectFormat("\x01\x02garbage", "a.obj", std::nullopt) == MeshFormat::Obj); // the OBJ reader says what
    CHECK(detectFormat("plyx", "a.ply", std::nullopt) == MeshFormat::Ply);  // the PLY reader says what
    CHECK(detectFormat("\x01\x02garbage", "a.bin", std::nullopt) == MeshFormat::Unknown);
    CHECK_THAT(meshErrorOf("\x01\x02garbage", "a.bin"),
               Contains("a.bin: not a mesh file vkmorph reads: it reads OBJ, PLY, STL, OFF, glTF"));
}

TEST_CASE("formats: PLY, ASCII and binary, little and big endian", "[formats][ply]") {
    const MeshData ascii = parsedMesh(asciiPly(), "cube.ply");
    checkCube(ascii, true);
    CHECK(ascii.format == "PLY");
    REQUIRE(ascii.colors.size() == 8);
    CHECK(ascii.colors[3].r == Approx(1.0f));
    CHECK(ascii.colors[3].b == Approx(0.2f));
    CHECK_FALSE(ascii.normalsFromFile);
    for (bool big : {false, true}) {
        const MeshData m = parsedMesh(binaryPly(big), big ? "be.ply" : "le.ply");
        checkCube(m, true);
        CHECK(m.normalsFromFile);
        CHECK(m.positions == ascii.positions);
        CHECK(m.triangles == ascii.triangles);
        CHECK(m.normals[6].x == Approx(1.0f / std::sqrt(3.0f)));
    }
}

TEST_CASE("formats: STL, ASCII and binary, welded into a closed surface", "[formats][stl]") {
    const MeshData ascii = parsedMesh(asciiStl(), "cube.stl");
    checkCube(ascii, false);
    const MeshData binary = parsedMesh(binaryStl("solid cube, a binary header that starts like ASCII"), "cube.stl");
    checkCube(binary, false);
    CHECK(binary.positions == ascii.positions);
    CHECK(binary.triangles == ascii.triangles);
    CHECK(binary.format == "STL");
}

TEST_CASE("formats: OFF with colours, polygons kept", "[formats][off]") {
    std::string off = "COFF\n# the cube\n8 6 0\n";
    for (const auto& v : kCube) off += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + " 0 255 0 255\n";
    for (const auto& q : kQuads) off += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " + std::to_string(q[3]) + " 1 0 0\n";
    const MeshData m = parsedMesh(off, "cube.off");
    checkCube(m, true);
    REQUIRE(m.colors.size() == 8);
    CHECK(m.colors[0] == glm::vec3(0, 1, 0));
}

TEST_CASE("formats: bumpy.off and 3holes.off load as their OBJ copies", "[formats][off][shared]") {
    for (const char* name : {"bumpy", "3holes"}) {
        const std::string dir = std::string(VKMORPH_SHARED_MODELS_DIR) + "/../more/";
        const MeshData off = vkmorph::loadMeshFile(dir + name + ".off");
        const MeshData obj = vkmorph::loadObj(dir + name + ".obj");
        checkWellFormed(off);
        INFO(name);
        CHECK(off.format == "OFF");
        CHECK(off.vertexCount() == obj.vertexCount());
        CHECK(off.positions == obj.positions);
        CHECK(off.triangles == obj.triangles);
        CHECK(off.polygons == obj.polygons);
        CHECK(off.edges == obj.edges);
    }
}

TEST_CASE("formats: files of the wrong extension load by their content", "[formats]") {
    const fs::path dir = fs::temp_directory_path() / "vkmorph-formats-test";
    fs::create_directories(dir);
    std::ofstream(dir / "cube.obj", std::ios::binary) << binaryPly(false);
    std::ofstream(dir / "cube", std::ios::binary) << binaryStl();
    std::ofstream(dir / "tri.ply", std::ios::binary) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    CHECK(vkmorph::loadMeshFile(dir / "cube.obj").format == "PLY");
    CHECK(vkmorph::loadMeshFile(dir / "cube").format == "STL");
    CHECK(vkmorph::loadMeshFile(dir / "tri.ply").format == "OBJ");
    fs::remove_all(dir);
}

TEST_CASE("formats: malformed PLY, STL and OFF name the file, line and problem", "[formats][hostile]") {
    const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const std::string verts = "0 0 0\n1 0 0\n0 1 0\n";
    CHECK_THAT(meshErrorOf(head + verts + "3 0 1 7\n", "a.ply"), Contains("a.ply:13: vertex index 7 is out of range (3 vertices)"));
    CHECK_THAT(meshErrorOf(head + verts + "2 0 1\n", "a.ply"), Contains("a.ply:13: a face of fewer than 3 vertices"));
    CHECK_THAT(meshErrorOf(head + "0 0 nan\n" + verts, "a.ply"), Contains("a.ply:10: 'nan' is not a finite number"));
    CHECK_THAT(meshErrorOf(head + "0 0 1.2.3\n" + verts, "a.ply"), Contains("a.ply:10: '1.2.3' is not a number"));
    CHECK_THAT(meshErrorOf(head + verts + "3 0 1 2 3\n", "a.ply"), Contains("a.ply:13: more values on the line"));
    CHECK_THAT(meshErrorOf(head + verts, "a.ply"), Contains("a.ply:7: declares 1 face entries, more than the rest"));
    CHECK_THAT(meshErrorOf("ply\nformat ascii 1.0\nelement vertex 100000000\nproperty float x\nend_header\n0\n", "a.ply"),
               Contains("a.ply:3: declares 100000000 vertex entries, more than the rest of the file can hold"));
    CHECK_THAT(meshErrorOf("ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                       "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" +
                           std::string(12, '\0') + "\x03", "b.ply"),
               Contains("b.ply: at byte 182: a list longer than the rest of the file can hold"));
    CHECK_THAT(meshErrorOf("ply\nformat ascii 2.0\n", "a.ply"), Contains("a.ply:2: expected 'format ENCODING 1.0'"));
    CHECK_THAT(meshErrorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float q\nend_header\n1\n", "a.ply"),
               Contains("a.ply:3: the vertex element has no x, y and z properties"));
    CHECK_THAT(meshErrorOf("ply\nformat ascii 1.0\n", "a.ply"), Contains("a.ply: the PLY header has no end_header line"));
    CHECK_THAT(meshErrorOf("plyx\n", "a.ply"), Contains("a.ply:1: not a PLY file"));

    std::string stl = binaryStl();
    CHECK_THAT(meshErrorOf(stl.substr(0, stl.size() - 7), "cut.stl"),
               Contains("cut.stl: a binary STL file that declares 12 triangles (684 bytes) but has 677 bytes"));
    std::string nan = stl;
    const float inf = INFINITY;
    std::memcpy(nan.data() + 84 + 12, &inf, 4);
    CHECK_THAT(meshErrorOf(nan, "nan.stl"), Contains("nan.stl: triangle 1 (at byte 96): a coordinate that is not finite"));
    CHECK_THAT(meshErrorOf("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n", "a.stl"),
               Contains("a.stl:6: a facet of 2 vertices: STL facets are triangles"));
    CHECK_THAT(meshErrorOf("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 x\n", "a.stl"), Contains("a.stl:4: 'x' is not a number"));
    CHECK_THAT(meshErrorOf("solid x\nfacet normal 0 0 1\n", "a.stl"), Contains("a.stl:2: the file ends inside a solid"));

    CHECK_THAT(meshErrorOf("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "a.off"), Contains("a.off:6: vertex index 3 is out of range"));
    CHECK_THAT(meshErrorOf("OFF\n3 0 0\n0 0 0\n1 0 0\n# the file is cut here\n", "a.off"),
               Contains("a.off:5: the file ends before its last vertex"));
    CHECK_THAT(meshErrorOf("OFF\n99999999 1 0\n0 0 0\n", "a.off"), Contains("a.off:2: declares 99999999 vertices"));
    CHECK_THAT(meshErrorOf("OFF BINARY\n", "a.off"), Contains("a.off:1: binary OFF is not read"));
    CHECK_THAT(meshErrorOf("OFF\n3 1 0\n0 0 inf\n1 0 0\n0 1 0\n3 0 1 2\n", "a.off"), Contains("a.off:3: 'inf' is not a finite number"));
}
