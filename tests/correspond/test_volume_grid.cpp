// The volumetric morph's automatic grid (correspond/volume_grid): a finer grid where the fields' surface misses the
// goal on a closed input, none for an explicit grid or open inputs. Small shapes on small grids: the rule's start,
// steps and goal are parameters.
#include <catch2/catch.hpp>

#include "correspond/correspondence.h"
#include "correspond/volume_grid.h"
#include "mesh/demo_shapes.h"
#include "correspond_checks.h"
#include "volume_shapes.h"

using vkmorph::CorrespondenceMethod;
using vkmorph::MeshData;
using vkmorph::VolumeGridRule;

namespace {

// A torus with a tube about a cell thick at grid 24: its fields' surface nears it as the grid gets finer.
MeshData thinTorus() { return volumetest::torus(32, 8, 1.0f, 0.1f); }

// The fields' surface against a closed `a` on one grid alone (a goal of 0, which every surface misses, and so is
// measured as measureFidelity measures it).
double fieldsAt(const MeshData& a, const MeshData& b, std::uint32_t grid) {
    const vkmorph::VolumeGridChoice c = vkmorph::chooseVolumeGrid(a, b, VolumeGridRule{.start = grid, .steps = {}, .goal = 0.0});
    REQUIRE(c.start);
    return *c.start;
}

} // namespace

TEST_CASE("The automatic grid steps up where a closed mesh misses the goal and not where it meets it", "[volume]") {
    const MeshData a = thinTorus(), b = a; // both ends alike: the farther is either
    const double at24 = fieldsAt(a, b, 24), at32 = fieldsAt(a, b, 32);
    INFO("the fields' surface at 24: " << at24 << ", at 32: " << at32);
    REQUIRE(at32 < at24 - 0.002); // finer is nearer, by more than the measure's resolution

    CHECK(at24 == Approx(vkmorph::measureFidelity(vkmorph::buildCorrespondence(a, b, CorrespondenceMethod::Volume, 24), a, b).start));

    // Missed at 24, met at 32: 32, proven within the goal there (not measured further).
    vkmorph::VolumeGridChoice stepped =
        vkmorph::chooseVolumeGrid(a, b, {.start = 24, .steps = {32, 40}, .goal = (at24 + at32) / 2});
    CHECK(stepped.grid == 32);
    CHECK(stepped.tried == std::vector<std::uint32_t>{24, 32});
    CHECK(stepped.met);
    CHECK_FALSE(stepped.start);
    CHECK_FALSE(stepped.end);
    CHECK(stepped.field.nx == vkmorph::buildVolumeField(a, b, 32).nx);
    CHECK_THAT(stepped.reason, Catch::StartsWith("32, automatic") && Catch::Contains("at 24: torus"));

    // Met at 24: no finer grid is built.
    vkmorph::VolumeGridChoice kept = vkmorph::chooseVolumeGrid(a, b, {.start = 24, .steps = {32}, .goal = at24 + 1e-4});
    CHECK(kept.grid == 24);
    CHECK(kept.tried == std::vector<std::uint32_t>{24});
    CHECK(kept.met);

    // Missed everywhere: the nearest kept, here the finest, with its distance measured.
    vkmorph::VolumeGridChoice missed = vkmorph::chooseVolumeGrid(a, b, {.start = 24, .steps = {32}, .goal = 1e-6});
    CHECK(missed.grid == 32);
    CHECK_FALSE(missed.met);
    REQUIRE(missed.start);
    CHECK(*missed.start == Approx(at32));
    CHECK_THAT(missed.reason, Catch::Contains("no grid tried came within"));
}

TEST_CASE("The automatic grid stops stepping where a finer grid does not help, and keeps the coarser", "[volume]") {
    // A closed cube with a second one inside: the inner one's faces are on no surface of the fields (its inside is
    // the outer one's), 0.3 from the nearest, whatever the grid.
    const MeshData nested = correspondtest::combined(correspondtest::cube(glm::vec3(-0.5f)),
                                                     correspondtest::cube(glm::vec3(-0.2f), 0.4f));
    REQUIRE(vkmorph::isClosedSurface(nested));
    vkmorph::VolumeGridChoice c = vkmorph::chooseVolumeGrid(nested, nested, {.start = 24, .steps = {32, 40}});
    CHECK(c.tried == std::vector<std::uint32_t>{24, 32}); // 40 not built: 24 -> 32 gained nothing
    CHECK(c.grid == 24);                                 // the same distance within the measure: the coarser
    CHECK_FALSE(c.met);
    REQUIRE(c.start);
    CHECK(*c.start == Approx(0.3 / std::sqrt(3.0)).epsilon(0.02));
    CHECK_THAT(c.reason, Catch::Contains("gained too little"));
}

TEST_CASE("Open meshes do not move the automatic grid: a closed one beside an open one is measured alone",
          "[volume]") {
    const MeshData open = correspondtest::grid(6, -1.0f, 1.0f, -1.0f, 1.0f), torus = thinTorus();
    const VolumeGridRule strict{.start = 24, .steps = {32}, .goal = 1e-6}; // every closed input misses it
    vkmorph::VolumeGridChoice both = vkmorph::chooseVolumeGrid(open, open, strict);
    CHECK(both.grid == 24);
    CHECK(both.tried == std::vector<std::uint32_t>{24});
    CHECK_FALSE(both.start);
    CHECK_FALSE(both.end);
    CHECK(both.met);
    CHECK_THAT(both.reason, Catch::Contains("neither mesh is closed"));

    vkmorph::VolumeGridChoice mixed = vkmorph::chooseVolumeGrid(torus, open, strict);
    CHECK(mixed.start);
    CHECK_FALSE(mixed.end);
    CHECK(mixed.grid == 32);
}

TEST_CASE("An explicit grid is used as given", "[volume]") {
    const MeshData a = thinTorus(), b = vkmorph::demoSphere(8);
    // At 24 the thin torus misses 0.5 %, and the grid stays.
    const vkmorph::CorrespondenceReport given =
        vkmorph::buildCorrespondence(a, b, CorrespondenceMethod::Volume, 24).report();
    CHECK(given.volumeGrid == 24);
    CHECK(given.volumeGridX == 25);
    CHECK_FALSE(given.volumeGridAutomatic);
    CHECK_FALSE(given.volumeGridSteppedUp);
    CHECK_FALSE(given.volumeFieldStart);
    CHECK(given.volumeGridReason == "24, as asked");
    CHECK(fieldsAt(a, a, 24) > 0.005);
}
