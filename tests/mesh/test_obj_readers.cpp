// The fast OBJ reader against the careful one (the checking pass and tinyobjloader) on every OBJ test file: the
// same mesh, or the same error.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "mesh/obj_build.h"
#include "mesh/obj_fast.h"
#include "mesh/obj_loader.h"
#include "mesh/obj_text.h"
#include "mesh_checks.h"

namespace fs = std::filesystem;
using vkmorph::MeshData;
using vkmorph::ObjReader;

namespace {

std::vector<fs::path> objFilesIn(const std::string& dir) {
    std::vector<fs::path> files;
    if (dir.empty() || !fs::is_directory(dir)) return files;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir))
        if (entry.path().extension() == ".obj") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

// The edge cases, the shipped models and, where they are there, the shared ones.
std::vector<fs::path> everyObjFile() {
    std::vector<fs::path> files = objFilesIn(std::string(VKMORPH_TEST_DATA_DIR) + "/obj");
    for (const char* dir : {VKMORPH_MODELS_DIR, VKMORPH_SHARED_MODELS_DIR}) {
        std::vector<fs::path> more = objFilesIn(dir);
        files.insert(files.end(), more.begin(), more.end());
    }
    return files;
}

std::string bytesOf(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// Floats rounded from the same decimal by two parsers are at most an ulp or two apart.
template <class V>
std::size_t farApart(const std::vector<V>& a, const std::vector<V>& b, float slack = 1.0f) {
    if (a.size() != b.size()) return std::max<std::size_t>(1, std::max(a.size(), b.size()));
    std::size_t far = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (int k = 0; k < V::length(); ++k)
            far += !(std::abs(a[i][k] - b[i][k]) <= slack * 4e-7f * std::max(1.0f, std::abs(a[i][k])));
    return far;
}

void checkSame(const MeshData& fast, const MeshData& careful) {
    CHECK(fast.positions.size() == careful.positions.size());
    CHECK(farApart(fast.positions, careful.positions) == 0);
    CHECK(fast.origin == careful.origin);
    CHECK(fast.triangles == careful.triangles);
    CHECK(fast.polygons == careful.polygons);
    CHECK(fast.edges == careful.edges);
    CHECK(fast.points == careful.points);
    CHECK(fast.normalsFromFile == careful.normalsFromFile);
    // Normals go through normalisation (and, computed, through cross products of the positions).
    CHECK(farApart(fast.normals, careful.normals, 50.0f) == 0);
    CHECK(farApart(fast.texcoords, careful.texcoords) == 0);
    CHECK(farApart(fast.colors, careful.colors) == 0);
    CHECK(fast.format == careful.format);
}

struct Outcome {
    std::optional<MeshData> mesh;
    std::string error;
    std::vector<std::string> warnings;
};

Outcome read(std::string_view bytes, ObjReader reader) {
    Outcome out;
    try {
        out.mesh = vkmorph::parseObj(bytes, "file.obj", &out.warnings, reader);
    } catch (const vkmorph::Error& e) {
        out.error = e.what();
    }
    return out;
}

// The fast reader on text already decoded, in pieces of at least `pieceBytes`.
std::optional<MeshData> readFastInPieces(std::string_view bytes, unsigned threads, std::size_t pieceBytes) {
    std::string decoded;
    const std::string_view text = vkmorph::decodeObjText(bytes, "file.obj", decoded);
    std::optional<vkmorph::ObjFastResult> result = vkmorph::readObjFast(text, threads, pieceBytes);
    if (!result) return std::nullopt;
    MeshData mesh = vkmorph::buildObjMesh(std::move(result->elements), "file.obj");
    mesh.format = "OBJ";
    return mesh;
}

} // namespace

TEST_CASE("OBJ readers: the fast one gives what tinyobjloader and the checking pass give, on every OBJ test file",
          "[obj][readers]") {
    const std::vector<fs::path> files = everyObjFile();
    REQUIRE(files.size() >= 17);
    std::size_t fastRead = 0, valid = 0;
    for (const fs::path& file : files) {
        INFO(file.string());
        const std::string bytes = bytesOf(file);
        const Outcome careful = read(bytes, ObjReader::Careful);
        const Outcome fast = read(bytes, ObjReader::Fast);
        CHECK(fast.error == careful.error);
        CHECK(fast.warnings == careful.warnings);
        REQUIRE(fast.mesh.has_value() == careful.mesh.has_value());
        if (!careful.mesh) continue;
        ++valid;
        meshtest::checkWellFormed(*fast.mesh);
        checkSame(*fast.mesh, *careful.mesh);

        // Read in pieces of a few hundred bytes, as a large file is read on several threads.
        for (unsigned threads : {1u, 3u}) {
            const std::optional<MeshData> pieces = readFastInPieces(bytes, threads, 256);
            if (!pieces) continue;
            fastRead += threads == 1;
            checkSame(*pieces, *careful.mesh);
        }
    }
    // Every valid one is read by the fast reader itself (the invalid ones go to the careful reader for the message).
    CHECK(fastRead == valid);
    CHECK(valid + 3 == files.size()); // invalid-empty.obj, invalid-malformed.obj, number_formats.obj (`3.1+e2`)
}

TEST_CASE("OBJ readers: relative indices, forward references, colours, texture coordinates and every corner form",
          "[obj][readers]") {
    std::string text = "mtllib none.mtl\n";
    for (int i = 0; i < 300; ++i) {
        const float x = float(i) * 0.25f;
        text += "v " + std::to_string(x) + " " + std::to_string(x * x) + " 1.5e-1 0.5 0.25 1\n";
        text += "vt " + std::to_string(x) + (i % 2 ? " 0.5\n" : "\n");
        text += "vn 1e-120 " + std::to_string(1 + i % 3) + " 1\n"; // below a float: 0
        if (i >= 3) {
            text += "f -3/-3/-3 -2//-2 -1/-1\n";
            text += "\tf " + std::to_string(i - 2) + " " + std::to_string(i) + "/1 " + std::to_string(std::min(i + 2, 300)) + "/2/3\n";
            text += "l -1 -2 -3\np -1 1\n";
        }
        if (i % 50 == 0) text += "# a comment\ng group\n\nusemtl m\r\n";
    }
    const Outcome careful = read(text, ObjReader::Careful);
    const Outcome fast = read(text, ObjReader::Fast);
    REQUIRE(careful.mesh);
    REQUIRE(fast.mesh);
    CHECK(fast.warnings == careful.warnings);
    CHECK(fast.warnings.size() == 1); // the material library: no directory to read it from
    CHECK(fast.mesh->colors.size() == fast.mesh->positions.size());
    CHECK(!fast.mesh->texcoords.empty());
    CHECK(fast.mesh->normalsFromFile);
    checkSame(*fast.mesh, *careful.mesh);
    // Relative indices in a later piece send the reader back to one piece; the result is the same.
    for (unsigned threads : {2u, 5u}) {
        const std::optional<MeshData> pieces = readFastInPieces(text, threads, 1000);
        REQUIRE(pieces);
        checkSame(*pieces, *careful.mesh);
    }
}

TEST_CASE("OBJ readers: what the fast reader leaves to the careful one, it leaves whole", "[obj][readers]") {
    const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    // Each valid in the careful reader's eyes, each a form the fast one does not read.
    for (const std::string& text : {triangle + "f 1 2 \\\n 3\n", triangle + "f 1 2 3 # a comment\n",
                                    triangle + "# a\rf 1 2 3\n", triangle + "f +1 2 3\n",
                                    triangle + "v 1e-400 0 0\nf 1 2 4\n", triangle + "g a \\\nf 1 2 3\n"}) {
        INFO(text);
        std::string decoded;
        CHECK_FALSE(vkmorph::readObjFast(vkmorph::decodeObjText(text, "t.obj", decoded)));
        const Outcome careful = read(text, ObjReader::Careful);
        const Outcome fast = read(text, ObjReader::Fast);
        REQUIRE(careful.mesh);
        REQUIRE(fast.mesh);
        checkSame(*fast.mesh, *careful.mesh);
    }
    // Errors: the careful reader's message, with its line.
    for (const std::string& text : {triangle + "f 1 2 4\n", triangle + "f 1 2\n", triangle + "v 1 2 x\n",
                                    triangle + "f 1/0 2 3\n", triangle + "f -4 2 3\n", triangle + "vt\n",
                                    triangle + "f 1/1/1/1 2 3\n", triangle + "vn 1e-120 0 1\nf 1//2 2 3\n", std::string("# nothing\n"),
                                    triangle + "v 1e39 0 0\n", triangle + "f 1 2 99999999999\n"}) {
        INFO(text);
        const Outcome careful = read(text, ObjReader::Careful);
        const Outcome fast = read(text, ObjReader::Fast);
        CHECK_FALSE(careful.error.empty());
        CHECK(fast.error == careful.error);
        CHECK_FALSE(fast.mesh);
    }
}

// tinyobjloader computes mantissa · 5^e · 2^e: zero with a large exponent came out NaN (a fuzzer's find), and a
// mantissa of hundreds of digits infinite. The careful reader has such numbers rewritten before tinyobjloader sees
// them, so both readers give the numbers themselves.
TEST_CASE("OBJ readers: numbers tinyobjloader would compute wrongly are read as what they are", "[obj][readers]") {
    const std::string one = "1" + std::string(399, '0') + "e-399";   // 1
    const std::string half = "0." + std::string(330, '0') + "5e330"; // 0.5
    const std::string text = "v -0E770155 0 0\nv 1 0e500 0 # a comment\nv 0 " + one + " " + half + "\nvt 0e999 " +
                             one + "\nvn 0E+0777 0 1\nf 1/1/1 2/1/1 3/1/1\n";
    const Outcome careful = read(text, ObjReader::Careful);
    const Outcome fast = read(text, ObjReader::Fast);
    INFO(careful.error);
    REQUIRE(careful.mesh);
    REQUIRE(fast.mesh);
    meshtest::checkWellFormed(*careful.mesh);
    checkSame(*fast.mesh, *careful.mesh);
    const MeshData& m = *careful.mesh;
    REQUIRE(m.positions.size() == 3);
    CHECK(m.positions[0] == glm::vec3(0, 0, 0));
    CHECK(std::signbit(m.positions[0].x));
    CHECK(m.positions[1] == glm::vec3(1, 0, 0));
    CHECK(m.positions[2] == glm::vec3(0, 1, 0.5f));
    CHECK(m.normals[0] == glm::vec3(0, 0, 1));
    REQUIRE(m.texcoords.size() == 3);
    CHECK(m.texcoords[0] == glm::vec2(0, 1));
}
