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

        const test::CliResult v = validate(dir / name, dir);
        INFO(v.output);
        if (v.exitCode == 3) {
            WARN("the Khronos glTF Validator did not run: " << v.output);
        } else {
            CHECK(v.exitCode == 0);
            CHECK_THAT(v.output, Contains("errors 0"));
        }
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
