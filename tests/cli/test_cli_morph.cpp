// The morph engine through the CLI: meshes of different topology, keyframe sequences, timing, export and info.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "correspond/fidelity.h"
#include "io/png.h"
#include "mesh/obj_loader.h"
#include "support/cli_runner.h"
#include "support/models.h"
#include "support/image_compare.h"
#include "support/validated_context.h"

using namespace vkmorph;
namespace fs = std::filesystem;
using test::CliResult;
using test::runCli;

namespace {

std::string model(const std::string& name) { return test::modelFile(name); }

std::size_t count(const fs::path& dir) {
    return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

} // namespace

TEST_CASE("spot morphs into the bunny through the CLI", "[cli][gpu][correspond]") {
    fs::path dir = test::testOutputDir("cli-spot-bunny");
    std::string spot = model("spot.obj"), bunny = model("stanford-bunny.obj");
    CliResult r = runCli("render '" + spot + "' '" + bunny + "' -n 3 -s 96x96 -o morph", dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    REQUIRE(count(dir / "morph") == 3);
    const std::uint8_t background[3] = {31, 33, 41};
    CHECK(test::pixelsDifferentFrom(readPng(dir / "morph/frame_0001.png"), background, 4) > 500);
}

TEST_CASE("keyframe sequences with --loop and --hold have the frames they should", "[cli][gpu][keyframes]") {
    fs::path dir = test::testOutputDir("cli-keyframes");
    std::string cube = test::testData("obj/box.obj"), suzanne = model("suzanne.obj");
    // The segments are volumes (suzanne has 3 pieces): a coarse grid keeps them cheap.
    CliResult r = runCli("render '" + cube + "' '" + suzanne + "' '" + cube + "' --loop --hold 2 -n 14 -s 32x32 "
                         "--easing smoothstep --grid 32 -o seq -q",
                         dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK(count(dir / "seq") == 14);
    // Held keyframes repeat exactly: frames 0 and 1 show the first cube.
    CHECK(test::readText(dir / "seq/frame_0000.png") == test::readText(dir / "seq/frame_0001.png"));
    CHECK(test::readText(dir / "seq/frame_0000.png") != test::readText(dir / "seq/frame_0004.png"));
    CliResult tooFew = runCli("render '" + cube + "' '" + suzanne + "' '" + cube + "' --hold 5 -n 10 -o never", dir);
    CHECK(tooFew.exitCode == 2);
    CHECK_THAT(tooFew.output, Catch::Contains("too few"));
}

TEST_CASE("export writes the morph at t as OBJ, and with --align none the ends are the inputs", "[cli][gpu][export]") {
    fs::path dir = test::testOutputDir("cli-export");
    std::string spot = model("spot.obj"), suzanne = model("suzanne.obj");
    // A volume (suzanne has 3 pieces) whose end is spot itself whatever the grid: a coarse one keeps it cheap (the
    // automatic grid would step up to 256 for spot, small beside suzanne unaligned).
    CliResult r = runCli("export '" + suzanne + "' '" + spot + "' --t 1 --align none --grid 32 -o end.obj", dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    MeshData end = loadObj(dir / "end.obj"), real = loadObj(spot);
    double h = hausdorff(end, real, 0.002 * computeBounds(real).diagonal());
    CHECK(h / computeBounds(real).diagonal() < 0.005);
    // Same topology: vertex by vertex, exactly the file's positions at t = 0.
    REQUIRE(runCli("export '" + suzanne + "' '" + suzanne + "' --t 0 --align none -o start.obj", dir).exitCode == 0);
    MeshData start = loadObj(dir / "start.obj"), monkey = loadObj(suzanne);
    REQUIRE(start.vertexCount() == monkey.vertexCount());
    CHECK(start.positions == monkey.positions);
}

TEST_CASE("info reports topology and, for two meshes, the correspondence and its fidelity", "[cli][correspond][shared]") {
    fs::path dir = test::testOutputDir("cli-info-morph");
    CliResult r = runCli("info '" + model("cow.obj") + "' '" + model("homer.obj") + "'", dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Catch::Contains("components") && Catch::Contains("genus") &&
                             Catch::Contains("sphere map") && Catch::Contains("fidelity") && Catch::Contains("%"));
    // A pair that cannot be made genus 0 says so and falls back to the volume.
    CliResult teapot = runCli("info --grid 32 '" + model("cow.obj") + "' '" + model("teapot.obj") + "'", dir);
    INFO(teapot.output);
    REQUIRE(teapot.exitCode == 0);
    CHECK_THAT(teapot.output, Catch::Contains("volume: signed distance fields") &&
                                  Catch::Contains("(no sphere map: teapot.obj"));
}

TEST_CASE("sweeps and weight maps time the morph per vertex", "[cli][gpu][sweep]") {
    fs::path dir = test::testOutputDir("cli-sweep");
    CliResult sweep = runCli("render --sweep y --t 0.5 -s 48x48 -o sweep.png", dir);
    INFO(sweep.output);
    REQUIRE(sweep.exitCode == 0);
    REQUIRE(runCli("render --t 0.5 -s 48x48 -o plain.png", dir).exitCode == 0);
    CHECK(test::readText(dir / "sweep.png") != test::readText(dir / "plain.png"));

    // The demo has 6 * 12 * 12 + 2 = 866 vertices: a map of all zeros morphs them all at once.
    {
        std::ofstream map(dir / "zeros.txt");
        for (int i = 0; i < 866; ++i) map << "0\n";
    }
    CliResult zeros = runCli("render --weight-map zeros.txt --sweep-softness 1 --t 1 -s 48x48 -o mapped.png", dir);
    INFO(zeros.output);
    CHECK(zeros.exitCode == 0);
    {
        std::ofstream bad(dir / "bad.txt");
        bad << "0\n0.5\n1.5\n";
    }
    CliResult wrong = runCli("render --weight-map bad.txt -o never", dir);
    CHECK(wrong.exitCode == 2);
    CHECK_THAT(wrong.output, Catch::Contains("bad.txt:3") && Catch::Contains("1.5"));
}

TEST_CASE("the volume through the CLI: suzanne morphs into spot, the grid checked", "[cli][gpu][volume]") {
    fs::path dir = test::testOutputDir("cli-volume");
    CliResult r = runCli("render --correspondence volume --grid 24 --frames 3 -s 32x32 -o out/ '" +
                             model("suzanne.obj") + "' '" + model("spot.obj") + "'", dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK(fs::exists(dir / "out" / "frame_0001.png"));
    CliResult bad = runCli("info --correspondence volume --grid 8 '" + model("spot.obj") + "' '" + model("suzanne.obj") +
                               "'", dir);
    CHECK(bad.exitCode == 2);
    CHECK_THAT(bad.output, Catch::Contains("--grid") && Catch::Contains("16..512"));
    // The rigid alignment by name, and the blend's volume halfway reported.
    CliResult principal = runCli("info --correspondence volume --grid 16 --align principal '" + model("suzanne.obj") +
                                     "' '" + model("spot.obj") + "'", dir);
    INFO(principal.output);
    CHECK(principal.exitCode == 0);
    CHECK_THAT(principal.output, Catch::Contains("(principal alignment)") &&
                                     Catch::Contains("% of the mean volume of the fields' ends") &&
                                     Catch::Contains("grid            16, as asked"));
}

TEST_CASE("finite but extreme coordinates: far from the origin renders like near it, too large or small is exit 2",
          "[cli][gpu][limits]") {
    fs::path dir = test::testOutputDir("cli-extreme-coordinates");
    auto cube = [&](const std::string& name, double offset, double scale) {
        std::ofstream out(dir / name);
        out.precision(17);
        for (int i = 0; i < 8; ++i)
            out << "v " << offset + scale * (i & 1) << " " << offset + scale * ((i >> 1) & 1) << " "
                << offset + scale * ((i >> 2) & 1) << "\n";
        out << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
        return name;
    };
    // The same cube at the origin and 10 million units away: the same picture (both are centred by the
    // alignment), and `info` gives the bounds where the file has them.
    std::string near = cube("near.obj", 0.0, 1.0), far = cube("far.obj", 1e7, 1.0);
    REQUIRE(runCli("render " + near + " " + near + " --t 0.5 -s 64x64 -o near.png -q", dir).exitCode == 0);
    REQUIRE(runCli("render " + far + " " + far + " --t 0.5 -s 64x64 -o far.png -q", dir).exitCode == 0);
    CHECK(test::readText(dir / "near.png") == test::readText(dir / "far.png"));
    CliResult info = runCli("info " + far, dir);
    CHECK_THAT(info.output, Catch::Contains("(1e+07, 1e+07, 1e+07) .. (1e+07, 1e+07, 1e+07), diagonal 1.73205"));
    for (const std::string& bad : {cube("huge.obj", 0.0, 1e30), cube("tiny.obj", 0.0, 1e-12)}) {
        CliResult r = runCli("render " + bad + " " + near + " -n 2 -s 32x32 -o " + bad + "-frames/", dir);
        INFO(r.output);
        CHECK(r.exitCode == 2);
        CHECK_THAT(r.output, Catch::Contains(bad) && Catch::Contains("units across"));
        CHECK_FALSE(fs::exists(dir / (bad + "-frames")));
    }
}
