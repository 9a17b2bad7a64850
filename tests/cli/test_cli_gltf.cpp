// A glTF's own morph through the command line: its weights animation, fixed weights, and the options' errors.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "io/png.h"
#include "support/cli_runner.h"
#include "support/image_compare.h"
#include "vkmorph/vkmorph.hpp"
#include "correspond/fidelity.h"
#include "support/models.h"
#include "support/validated_context.h"

using namespace vkmorph;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

std::string simpleMorph() {
    return "'" + std::string(VKMORPH_SHARED_MODELS_DIR) + "/../gltf/SimpleMorph.gltf'";
}

} // namespace

// SimpleMorph's one animation: LINEAR weights (0, 0), (0, 1), (1, 1), (1, 0), (0, 0) at 0, 1, 2, 3 and 4 s. At 1 fps
// the frames fall on its keyframes; each must be the frame of those weights given by hand.
TEST_CASE("glTF: SimpleMorph plays its animation, each keyframe's frame the frame of the file's weights",
          "[cli][gltf][shared]") {
    const fs::path dir = test::testOutputDir("gltf-simple-morph");
    const test::CliResult r = test::runCli("render " + simpleMorph() + " --fps 1 --size 48x48 -o anim/", dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Contains(", animation 0 (4 s at 1 fps)") && Contains("5 frames"));
    CHECK_FALSE(fs::exists(dir / "anim/frame_0005.png"));
    const char* weights[] = {"0,0", "0,1", "1,1", "1,0", "0,0"};
    std::vector<std::string> frames;
    for (int k = 0; k < 5; ++k) {
        const std::string name = "w" + std::to_string(k) + ".png";
        const test::CliResult w = test::runCli("render " + simpleMorph() + " --weights " + weights[k] + " --size 48x48 -o " + name, dir);
        INFO(w.output);
        REQUIRE(w.exitCode == 0);
        char frame[32];
        std::snprintf(frame, sizeof frame, "anim/frame_%04d.png", k);
        frames.push_back(test::readText(dir / frame));
        CHECK(frames.back() == test::readText(dir / name));
    }
    CHECK(frames[0] != frames[1]); // the weights move the triangle
    CHECK(frames[1] != frames[2]);
    CHECK(frames[0] == frames[4]);
}

TEST_CASE("glTF: --weights and --animation errors", "[cli][gltf][shared]") {
    const fs::path dir = test::testOutputDir("gltf-weights-errors");
    const struct {
        std::string args, message;
    } cases[] = {
        {"--weights 0.5", "--weights 0.5: " + std::string(VKMORPH_SHARED_MODELS_DIR) + "/../gltf/SimpleMorph.gltf has 2 morph targets, one weight each"},
        {"--animation 3", "--animation 3: "},
        {"--animation 0 --weights 1,0", "--weights and --animation both set"},
        {"--t 0.5", "--t: a glTF's morph is played by --weights or --animation"},
    };
    for (const auto& c : cases) {
        const test::CliResult r = test::runCli("render " + simpleMorph() + " " + c.args + " -o never.png", dir);
        INFO(c.args << "\n" << r.output);
        CHECK(r.exitCode == 2);
        CHECK_THAT(r.output, Contains(c.message));
        CHECK_FALSE(fs::exists(dir / "never.png"));
    }
    const test::CliResult obj = test::runCli("render " + test::quotedTestData("obj/box.obj") + " --weights 1 -o never.png", dir);
    CHECK(obj.exitCode == 2);
    CHECK_THAT(obj.output, Contains("box.obj has no morph targets"));
}

namespace {

// The Khronos glTF Validator on `file`: its exit code (0: no errors; 3: not installed) and output.
test::CliResult validate(const fs::path& file, const fs::path& dir) {
    return test::runScript("command -v node >/dev/null || { echo 'node is not installed'; exit 3; }\n"
                           "NODE_PATH=$(npm root -g 2>/dev/null) node '" VKMORPH_TEST_DATA_DIR "/../cli/validate_gltf.js' '" +
                               file.string() + "'\n",
                           dir);
}

// The validator finds no error in `file`; a warning where it is not installed.
void checkValid(const fs::path& file, const fs::path& dir) {
    const test::CliResult v = validate(file, dir);
    INFO(v.output);
    if (v.exitCode == 3) {
        WARN("the Khronos glTF Validator did not run: " << v.output);
    } else {
        CHECK(v.exitCode == 0);
        CHECK_THAT(v.output, Contains("errors 0"));
    }
}

} // namespace

// A morph between two topologies as one glTF mesh: the base is the first keyframe's shape of the shared mesh, the
// target reaches the second, the animation's weights follow the sequence; it loads back as it was written.
TEST_CASE("glTF: export writes the morph as morph targets, valid and read back as written", "[cli][gltf]") {
    const fs::path dir = test::testOutputDir("gltf-export");
    const std::string a = test::quotedTestData("obj/box.obj"), b = "'" + test::modelFile("suzanne.obj") + "'";
    for (const char* name : {"m.glb", "m.gltf"}) {
        const test::CliResult r =
            test::runCli("export " + a + " " + b + " --correspondence two-way --frames 5 --fps 10 -o " + name, dir);
        INFO(r.output);
        REQUIRE(r.exitCode == 0);
        CHECK_THAT(r.output, Contains("one mesh of 1 morph target, a weights animation of 5 frames at 10 fps"));
        const Mesh m = Mesh::load(dir / name);
        REQUIRE(m.targetCount() == 1);
        const MeshInfo info = m.info();
        REQUIRE(info.animations.size() == 1);
        CHECK(info.animations[0].keyframes == 5);
        CHECK(info.animations[0].duration == Approx(0.4));
        CHECK(m.animationWeights(0, 0.0) == std::vector<float>{0.0f});
        CHECK(m.animationWeights(0, 0.2)[0] == Approx(0.5f));
        CHECK(m.animationWeights(0, 0.4) == std::vector<float>{1.0f});

        // The base and the target are the ends of the correspondence the morph builds.
        MorphSettings twoWay;
        twoWay.correspondence = CorrespondenceMethod::TwoWay;
        Morph morph({Mesh::load(test::testData("obj/box.obj")), Mesh::load(test::modelFile("suzanne.obj"))}, twoWay);
        const Geometry start = morph.segmentStart(0), end = morph.segmentEnd(0);
        REQUIRE(m.positions().size() == start.positions.size());
        const Mesh target = m.target(0);
        float worst = 0.0f;
        for (std::size_t i = 0; i < start.positions.size(); ++i) {
            worst = std::max(worst, std::abs(m.positions()[i] - start.positions[i]));
            worst = std::max(worst, std::abs(target.positions()[i] - end.positions[i]));
        }
        CHECK(worst < 1e-5f);
        CHECK(std::vector<std::uint32_t>(m.triangles().begin(), m.triangles().end()) == start.triangles);

        checkValid(dir / name, dir);
    }
    // --t: one static shape, no targets.
    const test::CliResult r = test::runCli("export " + a + " " + b + " --t 0.5 -o half.glb", dir); // the volume too
    REQUIRE(r.exitCode == 0);
    CHECK(Mesh::load(dir / "half.glb").targetCount() == 0);
}

// The round trip: the exported morph played by its weights is the OBJ morph at the same t (a channel step at most:
// base + w x delta and the morph pass's mix round differently).
TEST_CASE("glTF: render of an exported morph at weight W is the OBJ morph at t = W", "[cli][gltf]") {
    const fs::path dir = test::testOutputDir("gltf-round-trip");
    // Suzanne's pieces would take the volume, which no glTF morph can carry (an error, below).
    const std::string meshes = test::quotedTestData("obj/box.obj") + " '" + test::modelFile("suzanne.obj") +
                               "' --correspondence two-way";
    const test::CliResult volume = test::runCli("export " + test::quotedTestData("obj/box.obj") + " '" +
                                                    test::modelFile("suzanne.obj") + "' -q -o v.glb",
                                                dir);
    CHECK(volume.exitCode == 2);
    CHECK_THAT(volume.output, Contains("a volumetric morph") && Contains("glTF morph targets cannot carry it"));
    CHECK_FALSE(fs::exists(dir / "v.glb"));
    REQUIRE(test::runCli("export " + meshes + " -q -o m.glb", dir).exitCode == 0);
    for (const char* w : {"0.3", "1"}) {
        REQUIRE(test::runCli("render m.glb -q --size 64x64 --weights " + std::string(w) + " -o g.png", dir).exitCode == 0);
        REQUIRE(test::runCli("render " + meshes + " -q --size 64x64 --t " + w + " -o o.png", dir).exitCode == 0);
        const test::ImageDifference d = test::compareImages(readPng(dir / "g.png"), readPng(dir / "o.png"), 2);
        INFO("weight " << w << ": max channel difference " << d.maxChannelDifference);
        CHECK(d.sameSize);
        CHECK(d.failingPixels == 0);
    }
}

namespace {

// A box of six quads, its sides scaled by sx, sy, sz and its top turned by `twist` radians about y.
void writeBox(const fs::path& path, float sx, float sy, float sz, float twist) {
    std::ofstream out(path);
    for (int i = 0; i < 8; ++i) {
        float x = (i & 4 ? 0.5f : -0.5f) * sx, y = (i & 2 ? 0.5f : -0.5f) * sy, z = (i & 1 ? 0.5f : -0.5f) * sz;
        const float turn = i & 2 ? twist : 0.0f, c = std::cos(turn), s = std::sin(turn);
        out << "v " << c * x + s * z << " " << y << " " << -s * x + c * z << "\n";
    }
    out << "f 1 2 4 3\nf 5 7 8 6\nf 1 5 6 2\nf 3 4 8 7\nf 1 3 7 5\nf 2 6 8 4\n";
}

} // namespace

// Three keyframes of one topology: the glTF export's animation plays back frame for frame as the OBJ sequence does.
TEST_CASE("glTF: a three-keyframe export plays back frame for frame like the OBJ sequence", "[cli][gltf]") {
    const fs::path dir = test::testOutputDir("gltf-three-keyframes");
    writeBox(dir / "a.obj", 1.0f, 1.0f, 1.0f, 0.0f);
    writeBox(dir / "b.obj", 1.6f, 0.8f, 1.0f, 0.0f);
    writeBox(dir / "c.obj", 1.0f, 1.4f, 0.7f, 0.6f);
    const test::CliResult e = test::runCli("export a.obj b.obj c.obj --frames 5 --fps 4 -q -o m.glb", dir);
    INFO(e.output);
    REQUIRE(e.exitCode == 0);
    CHECK(Mesh::load(dir / "m.glb").targetCount() == 2);
    fs::remove_all(dir / "g");
    fs::remove_all(dir / "o");
    // 5 frames at 4 fps: 1 s, played at the same rate.
    REQUIRE(test::runCli("render m.glb --fps 4 -q --size 48x48 -o g/", dir).exitCode == 0);
    // glTF blends the targets' normals; the OBJ sequence does so with --normals lerp (by default it recomputes them
    // from the moving triangles, which differs where the twist turns the faces).
    REQUIRE(test::runCli("render a.obj b.obj c.obj -n 5 --normals lerp -q --size 48x48 -o o/", dir).exitCode == 0);
    for (int i = 0; i < 5; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", i);
        REQUIRE(fs::exists(dir / "g" / name));
        const test::ImageDifference d = test::compareImages(readPng(dir / "g" / name), readPng(dir / "o" / name), 2);
        INFO("frame " << i << ": max channel difference " << d.maxChannelDifference);
        CHECK(d.sameSize);
        CHECK(d.failingPixels == 0);
    }
    CHECK_FALSE(fs::exists(dir / "g/frame_0005.png"));
}

namespace {

// A UV sphere of radius r (rings x segments quads, triangles at the poles), squashed by `sy` along y.
void writeSphere(const fs::path& path, float r, float sy, int rings, int segments) {
    std::ofstream out(path);
    const float pi = 3.14159265f;
    out << "v 0 " << r * sy << " 0\n";
    for (int i = 1; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const float a = pi * float(i) / float(rings), b = 2.0f * pi * float(j) / float(segments);
            out << "v " << r * std::sin(a) * std::cos(b) << " " << r * sy * std::cos(a) << " "
                << -r * std::sin(a) * std::sin(b) << "\n";
        }
    out << "v 0 " << -r * sy << " 0\n";
    auto at = [&](int i, int j) { return 2 + (i - 1) * segments + (j % segments); }; // 1-based, ring i >= 1
    const int last = 2 + (rings - 1) * segments;
    for (int j = 0; j < segments; ++j) {
        out << "f 1 " << at(1, j) << " " << at(1, j + 1) << "\n";
        for (int i = 1; i + 1 < rings; ++i)
            out << "f " << at(i, j) << " " << at(i + 1, j) << " " << at(i + 1, j + 1) << " " << at(i, j + 1) << "\n";
        out << "f " << at(rings - 1, j + 1) << " " << at(rings - 1, j) << " " << last << "\n";
    }
}

MeshData shapeOf(std::span<const float> positions, std::span<const std::uint32_t> triangles) {
    MeshData m;
    for (std::size_t i = 0; i + 2 < positions.size(); i += 3)
        m.positions.emplace_back(positions[i], positions[i + 1], positions[i + 2]);
    m.triangles.assign(triangles.begin(), triangles.end());
    return m;
}

} // namespace

// Three keyframes of three topologies: each segment has its own shared mesh, and the first one's vertices are
// carried through the second onto the third keyframe. The glTF's frames are the OBJ sequence's: exactly in the first
// segment (the same mesh), and in the second within the carried target's stated fidelity (plus the spacing of the
// Hausdorff samples) of the surface the sequence draws.
TEST_CASE("glTF: a three-keyframe export of three topologies carries the first mesh through every segment",
          "[cli][gltf]") {
    const fs::path dir = test::testOutputDir("gltf-three-topologies");
    writeBox(dir / "a.obj", 1.0f, 1.0f, 1.0f, 0.0f);
    writeSphere(dir / "b.obj", 0.6f, 1.0f, 6, 12);
    writeSphere(dir / "c.obj", 0.5f, 1.5f, 4, 7);
    const test::CliResult e = test::runCli("export a.obj b.obj c.obj --frames 9 --fps 4 -o m.glb", dir);
    INFO(e.output);
    REQUIRE(e.exitCode == 0);
    CHECK_THAT(e.output, Contains("one mesh of 2 morph targets") &&
                             Contains("target c carried onto the first segment's mesh: within"));
    const Mesh m = Mesh::load(dir / "m.glb");
    REQUIRE(m.targetCount() == 2);

    Morph morph({Mesh::load(dir / "a.obj"), Mesh::load(dir / "b.obj"), Mesh::load(dir / "c.obj")});
    const GltfMorphReport report = saveGltf(dir / "again.glb", morph);
    REQUIRE(report.targets.size() == 2);
    CHECK_FALSE(report.targets[0].carried);
    CHECK(report.targets[1].carried);
    CHECK(report.targets[1].keyframe == 2);
    INFO("carried target's fidelity " << report.targets[1].fidelity);
    CHECK(report.targets[1].fidelity < 0.05);

    const std::vector<double> times = sequenceTimes(morph, 9);
    const std::span<const std::uint32_t> triangles = m.triangles();
    const double diagonal = std::sqrt(3.0 * 0.5 * 0.5 + 1.5 * 1.5); // c's bounding box, 1 x 1.5 x 1 (close enough)
    for (std::size_t i = 0; i < times.size(); ++i) {
        const std::vector<float> w = m.animationWeights(0, double(i) / 4.0);
        std::vector<float> played(m.positions().begin(), m.positions().end());
        for (std::size_t k = 0; k < w.size(); ++k) {
            const Mesh target = m.target(k);
            for (std::size_t j = 0; j < played.size(); ++j)
                played[j] += w[k] * (target.positions()[j] - m.positions()[j]);
        }
        const MorphPosition at = locate(morph, times[i]);
        const Geometry start = morph.segmentStart(at.segment), end = morph.segmentEnd(at.segment);
        std::vector<float> drawn(start.positions.size());
        for (std::size_t j = 0; j < drawn.size(); ++j)
            drawn[j] = start.positions[j] + at.local * (end.positions[j] - start.positions[j]);
        INFO("frame " << i << " (segment " << at.segment << ", at " << at.local << ")");
        if (at.segment == 0) {
            REQUIRE(drawn.size() == played.size());
            float worst = 0.0f;
            for (std::size_t j = 0; j < drawn.size(); ++j) worst = std::max(worst, std::abs(drawn[j] - played[j]));
            CHECK(worst < 1e-5f);
        } else {
            const double d = hausdorff(shapeOf(played, triangles), shapeOf(drawn, start.triangles), 0.001 * diagonal);
            CHECK(d / diagonal <= report.targets[1].fidelity + 0.002);
        }
    }

    // A loop's last segment, carried, ends at one more target: the first keyframe reached again.
    const test::CliResult loop = test::runCli("export a.obj b.obj c.obj --loop --frames 7 -q -o loop.glb", dir);
    REQUIRE(loop.exitCode == 0);
    const Mesh looped = Mesh::load(dir / "loop.glb");
    REQUIRE(looped.targetCount() == 3);
    CHECK(looped.info().targets[2].name == "a");
    const std::vector<float> last = looped.animationWeights(0, 6.0 / 30.0); // the last frame: t = 1
    CHECK(last[0] == Approx(0.0f).margin(1e-5));
    CHECK(last[1] == Approx(0.0f).margin(1e-5));
    CHECK(last[2] == Approx(1.0f));

    // Per-vertex timing has no glTF form: refused, nothing written.
    const test::CliResult sweep = test::runCli("export a.obj a.obj --sweep y -o s.glb", dir);
    CHECK(sweep.exitCode == 2);
    CHECK_THAT(sweep.output, Contains("per-vertex timing") && Contains("has no glTF form"));
    CHECK_FALSE(fs::exists(dir / "s.glb"));

    // The render plays every frame of the animation.
    fs::remove_all(dir / "g");
    REQUIRE(test::runCli("render m.glb --fps 4 -q --size 32x32 -o g/", dir).exitCode == 0);
    CHECK(fs::exists(dir / "g/frame_0008.png"));
    CHECK_FALSE(fs::exists(dir / "g/frame_0009.png"));

    checkValid(dir / "m.glb", dir);
}
