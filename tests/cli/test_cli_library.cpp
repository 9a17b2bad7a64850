// The command line is a client of the library: the same job renders the same bytes through both, and every way of
// asking for the morph at some t (a frame of a sequence, `render --t`, the library's render(t), `export --t` and
// Morph::geometry) places it alike, whatever the easing, the holds and the keyframes.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "support/cli_runner.h"
#include "support/validated_context.h"
#include "vkmorph/vkmorph.hpp"

namespace fs = std::filesystem;
using vkmorph::test::runCli;

namespace {

std::string bytesOf(const fs::path& path) { return vkmorph::test::readText(path); }

std::string exact(double t) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", t);
    return text;
}

// The mesh as an OBJ file the CLI can read.
fs::path writeMesh(const vkmorph::Mesh& mesh, const fs::path& path) {
    vkmorph::Geometry g;
    g.positions.assign(mesh.positions().begin(), mesh.positions().end());
    g.normals.assign(mesh.normals().begin(), mesh.normals().end());
    g.triangles.assign(mesh.triangles().begin(), mesh.triangles().end());
    vkmorph::saveObj(path, g);
    return path;
}

} // namespace

TEST_CASE("render --t, a sequence's frame at the same t, the library's render(t) and export --t agree",
          "[cli][gpu][api]") {
    fs::path dir = vkmorph::test::testOutputDir("cli-library-agree");
    vkmorph::Engine engine({.validation = true});
    // A sphere, Suzanne (another topology, several pieces: the segments on both sides of it are volumes, on a coarse
    // grid so that each run stays cheap) and a cube.
    std::string sphere = writeMesh(vkmorph::Mesh::demoSphere(), dir / "sphere.obj").string();
    std::string cube = writeMesh(vkmorph::Mesh::demoCube(), dir / "cube.obj").string();
    std::string suzanne = std::string(VKMORPH_MODELS_DIR) + "/suzanne.obj";

    struct Case {
        std::vector<std::string> files;
        const char* easing;
        vkmorph::Easing value;
        std::uint32_t hold;
        std::uint32_t frames;
        bool loop = false;
    };
    const Case cases[] = {
        {{sphere, cube}, "cubic-in-out", vkmorph::Easing::CubicInOut, 0, 6},
        {{sphere, suzanne, cube}, "sine-in-out", vkmorph::Easing::SineInOut, 2, 10},
        {{sphere, suzanne, cube}, "quad-in-out", vkmorph::Easing::QuadInOut, 1, 9, true}, // back to the sphere
    };
    int index = 0;
    for (const Case& c : cases) {
        std::string meshes, name = "case" + std::to_string(index++);
        std::vector<vkmorph::Mesh> keyframes;
        for (const std::string& f : c.files) {
            meshes += " '" + f + "'";
            keyframes.push_back(vkmorph::Mesh::load(f));
        }
        INFO(name << ": " << meshes << " --easing " << c.easing << " --hold " << c.hold << (c.loop ? " --loop" : ""));
        std::string options = std::string(" --easing ") + c.easing + (c.loop ? " --loop" : "") + " --grid 16";
        std::string common = meshes + options + " -s 48x40 -q";

        vkmorph::Morph morph(keyframes, {.grid = 16, .easing = c.value, .loop = c.loop});
        std::vector<double> times = vkmorph::sequenceTimes(morph, c.frames, c.hold);
        auto sequence = runCli("render" + common + " -n " + std::to_string(c.frames) + " --hold " +
                                   std::to_string(c.hold) + " -o " + name + "/",
                               dir);
        INFO(sequence.output);
        REQUIRE(sequence.exitCode == 0);
        vkmorph::Renderer renderer(engine, morph, {.width = 48, .height = 40});

        // A frame inside the last segment (so its segment and eased t are placed after the keyframes before it) and
        // the last frame; few frames, as each CLI run takes seconds under the sanitizers.
        const double segments = double(morph.segmentCount());
        std::uint32_t inside = 0;
        for (std::uint32_t i = 0; i < c.frames; ++i)
            if (std::abs(times[i] * segments - std::round(times[i] * segments)) > 1e-6) inside = i;
        REQUIRE(times[inside] * segments > segments - 1.0);
        for (std::uint32_t frame : {inside, c.frames - 1}) {
            double t = times[frame];
            INFO("frame " << frame << " at t = " << exact(t));
            char file[32];
            std::snprintf(file, sizeof file, "frame_%04u.png", frame);
            std::string ofSequence = bytesOf(dir / name / file);

            std::string single = name + "-single.png";
            auto r = runCli("render" + common + " --t " + exact(t) + " -o " + single, dir);
            INFO(r.output);
            REQUIRE(r.exitCode == 0);
            CHECK(bytesOf(dir / single) == ofSequence);

            vkmorph::savePng(dir / (name + "-library.png"), renderer.render(t));
            CHECK(bytesOf(dir / (name + "-library.png")) == ofSequence);

            std::string exported = name + "-export.obj";
            auto e = runCli("export" + meshes + options + " --t " + exact(t) + " -q -o " + exported, dir);
            INFO(e.output);
            REQUIRE(e.exitCode == 0);
            vkmorph::saveObj(dir / (name + "-geometry.obj"), morph.geometry(engine, t));
            CHECK(bytesOf(dir / exported) == bytesOf(dir / (name + "-geometry.obj")));
        }
    }
    CHECK(engine.validationMessages() == 0);
}

TEST_CASE("the library's defaults are the command line's: the same job, the same bytes", "[cli][gpu][api]") {
    fs::path dir = vkmorph::test::testOutputDir("cli-library-defaults");
    auto r = runCli("render --t 0.4 -o cli.png -q", dir); // the demo morph, every option at its default
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    vkmorph::Engine engine({.validation = true});
    vkmorph::Morph morph({vkmorph::Mesh::demoSphere(), vkmorph::Mesh::demoCube()});
    vkmorph::Renderer renderer(engine, morph);
    vkmorph::savePng(dir / "library.png", renderer.render(0.4));
    CHECK(bytesOf(dir / "cli.png") == bytesOf(dir / "library.png"));
    CHECK(engine.validationMessages() == 0);
}

TEST_CASE("errors about a setting name it in the library and its flag on the command line", "[cli][gpu][api]") {
    fs::path dir = vkmorph::test::testOutputDir("cli-library-errors");
    vkmorph::Engine engine({.validation = true});
    vkmorph::Morph morph({vkmorph::Mesh::demoSphere(), vkmorph::Mesh::demoCube()});
    try {
        vkmorph::Renderer renderer(engine, morph, {.edgeWidth = 100.0f});
        FAIL("an edge width of 100 pixels was accepted");
    } catch (const vkmorph::Error& e) {
        CHECK(e.kind() == vkmorph::ErrorKind::Usage);
        CHECK(e.setting() == "edgeWidth");
        CHECK(std::string(e.what()) == "edgeWidth: must be in (0, 64] pixels");
    }
    auto r = runCli("render --edge-width 100 -o x.png --t 0", dir);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.output, Catch::Contains("vkmorph: error: --edge-width: must be in (0, 64] pixels"));
    CHECK_FALSE(fs::exists(dir / "x.png"));
    CHECK_THROWS_WITH(vkmorph::Morph({vkmorph::Mesh::demoSphere(), vkmorph::Mesh::demoCube()}, {.sweepSoftness = 0}),
                      "sweepSoftness: must be in (0, 10]");
}
