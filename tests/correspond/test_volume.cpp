// The volumetric morph on the CPU: the generalized winding number, the signed distance fields and the surface nets
// that the device runs per frame (render/volume_pass; the same algorithm, checked against these in the GPU tests).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

#include "correspond/fidelity.h"
#include "correspond/mesh_stats.h"
#include "correspond/triangle_bvh.h"
#include "correspond/volume_field.h"
#include "correspond/winding_number.h"
#include "mesh/demo_shapes.h"
#include "correspond_checks.h"
#include "volume_shapes.h"

using vkmorph::CorrespondenceMethod;
using vkmorph::MeshData;

namespace {

// Edges used by one triangle only: 0 for a closed surface (surface nets make each vertex once, so no welding).
std::size_t openEdges(const MeshData& m) { return vkmorph::weldedOpenEdges(m); }

long eulerCharacteristic(const MeshData& m) {
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (std::size_t t = 0; t < m.triangleCount(); ++t)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = m.triangles[3 * t + k], b = m.triangles[3 * t + (k + 1) % 3];
            edges.insert({std::min(a, b), std::max(a, b)});
        }
    return long(m.vertexCount()) - long(edges.size()) + long(m.triangleCount());
}

} // namespace

TEST_CASE("The winding number is 1 inside a closed surface, 0 outside, and about 1 inside one with a hole", "[volume]") {
    MeshData sphere = vkmorph::demoSphere(12);
    vkmorph::WindingNumber w(sphere.positions, sphere.triangles);
    CHECK(w.at(glm::vec3(0.0f)) == Approx(1.0).margin(0.05));
    CHECK(w.at(glm::vec3(0.3f, -0.2f, 0.1f)) == Approx(1.0).margin(0.05));
    CHECK(std::abs(w.at(glm::vec3(2.0f, 0.0f, 0.0f))) < 0.02);
    CHECK(std::abs(w.at(glm::vec3(0.0f, 5.0f, 1.0f))) < 0.02);
    CHECK(vkmorph::WindingNumber(sphere.positions, sphere.triangles).at(glm::vec3(0.1f), 0.0) ==
          Approx(1.0).margin(1e-6)); // exact: every triangle
    // Open: a few triangles taken off the top. Inside is still inside, outside outside.
    MeshData open = sphere;
    std::vector<std::uint32_t> kept;
    for (std::size_t t = 0; t < open.triangleCount(); ++t) {
        glm::vec3 c = (open.positions[open.triangles[3 * t]] + open.positions[open.triangles[3 * t + 1]] +
                       open.positions[open.triangles[3 * t + 2]]) / 3.0f;
        if (c.y < 0.9f * glm::length(c)) kept.insert(kept.end(), open.triangles.begin() + 3 * t, open.triangles.begin() + 3 * t + 3);
    }
    REQUIRE(kept.size() < open.triangles.size());
    vkmorph::WindingNumber wo(open.positions, kept);
    CHECK(wo.at(glm::vec3(0.0f)) > 0.8);
    CHECK(wo.at(glm::vec3(0.0f, -0.5f, 0.0f)) > 0.9);
    CHECK(wo.at(glm::vec3(0.0f, 3.0f, 0.0f)) < 0.1);
}

TEST_CASE("The fields are signed distances: negative inside, exact near the surface", "[volume]") {
    MeshData sphere = vkmorph::demoSphere(16), other = sphere;
    vkmorph::VolumeField f = vkmorph::buildVolumeField(sphere, other, 32);
    REQUIRE(f.a.size() == f.sampleCount());
    REQUIRE(f.b == f.a);
    // Sample nearest the centre: about -radius; a corner sample: positive, about its distance to the sphere.
    float radius = glm::length(sphere.positions[0]);
    auto index = [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { return i + f.nx * (j + std::size_t(f.ny) * k); };
    glm::vec3 centreSample = f.origin + f.cell * glm::vec3(float(f.nx / 2), float(f.ny / 2), float(f.nz / 2));
    CHECK(f.a[index(f.nx / 2, f.ny / 2, f.nz / 2)] == Approx(glm::length(centreSample) - radius).margin(0.02 * radius));
    CHECK(f.a[index(0, 0, 0)] > 0.0f);
    CHECK(f.a[index(0, 0, 0)] == Approx(glm::length(f.origin) - radius).margin(0.05 * radius));
    CHECK_THROWS_WITH(vkmorph::buildVolumeField(sphere, other, 8), Catch::Contains("at least 16"));
}

TEST_CASE("A sphere morphs into a torus as one closed surface whose genus changes", "[volume]") {
    MeshData sphere = vkmorph::demoSphere(24), torus = volumetest::torus(48, 24, 1.0f, 0.45f);
    const auto m = vkmorph::buildCorrespondence(sphere, torus, CorrespondenceMethod::Auto, 64);
    REQUIRE(m.method == CorrespondenceMethod::Volume);
    CHECK_THAT(m.sphereRefusal, Catch::Contains("genus"));
    REQUIRE(m.volume);
    // The ends are the inputs themselves.
    CHECK(vkmorph::shapeAt(m, 0.0f).positions == sphere.positions);
    CHECK(vkmorph::shapeAt(m, 1.0f).positions == torus.positions);
    // The fields' own surfaces at the ends: the sphere (genus 0) and the torus (genus 1), closed.
    MeshData s0 = vkmorph::polygonise(*m.volume, 0.0f), s1 = vkmorph::polygonise(*m.volume, 1.0f);
    CHECK(openEdges(s0) == 0);
    CHECK(openEdges(s1) == 0);
    CHECK(eulerCharacteristic(s0) == 2);
    CHECK(eulerCharacteristic(s1) == 0);
    long before = 2;
    for (float t : {0.25f, 0.5f, 0.75f}) {
        MeshData s = vkmorph::shapeAt(m, t);
        INFO("t = " << t);
        REQUIRE(s.triangleCount() > 100);
        CHECK(openEdges(s) == 0);
        long chi = eulerCharacteristic(s);
        CHECK((chi == 2 || chi == 0)); // one piece, genus 0 or 1: the hole opens once
        CHECK(chi <= before);
        before = chi;
    }
    CHECK(before == 0);
}

TEST_CASE("Auto takes the volume for an open mesh and says why not the sphere map", "[volume]") {
    MeshData sphere = vkmorph::demoSphere(16), open = correspondtest::grid(8, -1.0f, 1.0f, -1.0f, 1.0f);
    const auto m = vkmorph::buildCorrespondence(sphere, open, CorrespondenceMethod::Auto, 32);
    CHECK(m.method == CorrespondenceMethod::Volume);
    CHECK_FALSE(m.sphereRefusal.empty());
    CHECK_THAT(m.description, Catch::StartsWith("volume"));
    // The grid as data: the lattice the fields were sampled on; none for another method.
    REQUIRE(m.volume);
    const vkmorph::CorrespondenceReport report = m.report();
    CHECK(report.volumeGridX == m.volume->nx);
    CHECK(report.volumeGridY == m.volume->ny);
    CHECK(report.volumeGridZ == m.volume->nz);
    CHECK(report.volumeGridX == 33); // 32 along the longest axis, rounded up to whole blocks of 4, plus one
    CHECK(vkmorph::buildCorrespondence(sphere, sphere, CorrespondenceMethod::VertexByVertex).report().volumeGridX == 0);
    // Two-way stays available by name.
    CHECK(vkmorph::buildCorrespondence(sphere, open, CorrespondenceMethod::TwoWay).method == CorrespondenceMethod::TwoWay);
}

TEST_CASE("Shared pairs morph through the volume with no open edges, exact ends and the fields near them",
          "[volume][shared]") {
    struct Pair {
        const char *from, *to;
        double fieldLimit; // the fields' surface at the ends, as a fraction of the diagonal
    };
    // 3holes (genus 3) and bumpy are closed and have no part thinner than a cell: their fields' surfaces are within
    // the fidelity goal. The teapot (open pieces) and the truck (50 pieces, non-manifold, some wound inside out)
    // lose their thinnest parts and get their openings closed: one closed surface still, further from the input.
    const Pair pairs[] = {{"more/3holes", "more/bumpy", 0.005}, {"real/teapot", "more/truck", 0.25}};
    for (const Pair& pair : pairs) {
        MeshData a = vkmorph::loadObj(std::string(VKMORPH_SHARED_MODELS_DIR) + "/../" + pair.from + ".obj");
        MeshData b = vkmorph::loadObj(std::string(VKMORPH_SHARED_MODELS_DIR) + "/../" + pair.to + ".obj");
        vkmorph::align(a, b, vkmorph::Alignment::Bounds);
        const auto m = vkmorph::buildCorrespondence(a, b, CorrespondenceMethod::Auto);
        INFO(pair.from << " -> " << pair.to << ": " << m.description);
        REQUIRE(m.method == CorrespondenceMethod::Volume);
        CHECK(vkmorph::shapeAt(m, 0.0f).positions == a.positions);
        CHECK(vkmorph::shapeAt(m, 1.0f).positions == b.positions);
        for (float t : {0.25f, 0.5f, 0.75f}) CHECK(openEdges(vkmorph::shapeAt(m, t)) == 0);
        const vkmorph::Fidelity f = vkmorph::measureFidelity(m, a, b);
        // The default grid is the automatic one: met at its start (3holes, bumpy), or nothing closed to measure.
        const vkmorph::CorrespondenceReport report = m.report();
        CHECK(report.volumeGridAutomatic);
        CHECK(report.volumeGrid == vkmorph::kDefaultVolumeGrid);
        CHECK(report.volumeGridMet);
        CHECK_FALSE(report.volumeFieldStart); // within the goal: proven, not measured further
        CHECK_FALSE(report.volumeFieldEnd);
        std::printf("%s -> %s: fields built in %.2f s, their surface at the ends %.3f %% / %.3f %% of the diagonal\n",
                    pair.from, pair.to, m.volume->seconds, 100 * f.start, 100 * f.end);
        CHECK(f.start <= pair.fieldLimit);
        CHECK(f.end <= pair.fieldLimit);
    }
}

TEST_CASE("the fields keep a part thinner than a cell", "[correspond][volume]") {
    // A unit cube with a rod a fifth of a cell thick beside it, on a grid of about 0.1 cells: every sample misses
    // the rod, yet the fields' surface has it (a thin body about the samples next to it).
    MeshData rod = correspondtest::cube(glm::vec3(1.3f, 0.5f, 0.5f), 1.0f);
    for (glm::vec3& p : rod.positions) p = glm::vec3(1.3f, 0.5f, 0.5f) + (p - glm::vec3(1.3f, 0.5f, 0.5f)) *
                                               glm::vec3(0.6f, 0.02f, 0.02f);
    MeshData a = correspondtest::combined(correspondtest::cube(), rod);
    vkmorph::VolumeField field = vkmorph::buildVolumeField(a, a, 24);
    REQUIRE(field.cell > 0.05f);
    MeshData surface = vkmorph::polygonise(field, 0.0f);
    float nearest = INFINITY;
    for (const glm::vec3& p : surface.positions) nearest = std::min(nearest, glm::length(p - glm::vec3(1.6f, 0.51f, 0.51f)));
    CHECK(nearest < field.cell);
    CHECK(openEdges(surface) == 0);
}

TEST_CASE("the fields keep the screwdriver's blade, thin where the samples beside it are inside", "[volume][shared]") {
    // The blade's end is thinner than a cell at grid 64, and the samples next to it have the shaft's inside among
    // their neighbours: only the blade's own thickness tells that the samples miss it (1.695 % of the diagonal
    // without that; a cell is 1.2 %).
    MeshData a = vkmorph::loadObj(std::string(VKMORPH_SHARED_MODELS_DIR) + "/../more/screwdriver.obj");
    vkmorph::VolumeField field = vkmorph::buildVolumeField(a, a, 64);
    const double diagonal = glm::length(vkmorph::computeBounds(a).extent());
    const double off = vkmorph::hausdorff(a, vkmorph::polygonise(field, 0.0f), vkmorph::fidelitySpacing * diagonal);
    CHECK(off / diagonal < 0.0145);
}

TEST_CASE("the fields have no bubble inside a part a few cells thick", "[correspond][volume]") {
    // A rod 5.2 cells across whose axis lies in the middle of a block of the coarse lattice, just beyond the exact
    // band: the blend of the block's corners, all outside the rod, would put a thin closed bubble along its axis.
    MeshData rod = volumetest::cylinder(24, 2.7f, 0.26f);
    vkmorph::VolumeField field = vkmorph::buildVolumeField(rod, rod, 32);
    REQUIRE(field.cell == Approx(0.1f));
    MeshData surface = vkmorph::polygonise(field, 0.0f);
    CHECK(vkmorph::directedHausdorff(surface, rod, 0.1 * field.cell) < field.cell);
    CHECK(openEdges(surface) == 0);
}

TEST_CASE("A part the other shape does not overlap wears away gradually, not in the first frame", "[correspond][volume]") {
    // A cube with a rod 1.3 cells thick reaching 16 cells out, into a cube alone. The linear blend keeps the rod
    // only where its distance D from the cube is below 1.3 (1 - t) / t cells: by the first frame of twelve it has
    // lost its last three cells, by the second more than half of it. With the caps on the outside distances the
    // rod is there in both, within a cell and within two of its tip, a quarter and two thirds of a cell thinner. The
    // ends are the same either way.
    MeshData rod = volumetest::cylinder(16, 1.6f, 0.12f);
    for (glm::vec3& p : rod.positions) p += glm::vec3(0.9f, 0.5f, 0.5f);
    MeshData a = correspondtest::combined(correspondtest::cube(), rod), b = correspondtest::cube();
    vkmorph::VolumeField capped = vkmorph::buildVolumeField(a, b, 32), plain = capped;
    plain.reach = 0.0f;
    REQUIRE(capped.reach == Approx(vkmorph::kBlendReach * capped.cell));
    REQUIRE(0.12f / capped.cell == Approx(1.3f).margin(0.05f));
    auto reach = [](const MeshData& m) {
        float x = -INFINITY;
        for (const glm::vec3& p : m.positions) x = std::max(x, p.x);
        return x;
    };
    const float next = 1.0f / 11.0f;
    CHECK(reach(vkmorph::polygonise(plain, next)) < 2.5f - 2.0f * capped.cell);
    CHECK(reach(vkmorph::polygonise(plain, 2.0f * next)) < 1.8f);
    CHECK(reach(vkmorph::polygonise(capped, next)) > 2.5f - capped.cell);
    CHECK(reach(vkmorph::polygonise(capped, 2.0f * next)) > 2.5f - 2.0f * capped.cell);
    const MeshData start = vkmorph::polygonise(capped, 0.0f);
    CHECK(vkmorph::directedHausdorff(start, vkmorph::polygonise(capped, next), 0.1 * capped.cell) < capped.cell);
    for (float t : {0.0f, 1.0f}) {
        const MeshData x = vkmorph::polygonise(capped, t), y = vkmorph::polygonise(plain, t);
        CHECK(x.positions == y.positions);
        CHECK(x.normals == y.normals);
        CHECK(x.triangles == y.triangles);
    }
    CHECK(openEdges(vkmorph::polygonise(capped, 0.5f)) == 0);
}

TEST_CASE("A ray through the triangle hierarchy meets the first triangle on it", "[correspond][volume]") {
    const MeshData box = correspondtest::cube();
    const vkmorph::TriangleBvh bvh(box.positions, box.triangles);
    // From inside along +x (two axes parallel to the slabs): the face x = 1 at 0.75.
    vkmorph::SurfaceHit hit = bvh.firstHit(glm::vec3(0.25f, 0.4f, 0.6f), glm::vec3(1.0f, 0.0f, 0.0f), 10.0f);
    REQUIRE(hit.found());
    CHECK(hit.point.x == Approx(1.0f));
    CHECK(std::sqrt(hit.distanceSquared) == Approx(0.75f));
    // Not beyond the limit, not behind the origin, and the triangle left out is passed over.
    CHECK_FALSE(bvh.firstHit(glm::vec3(0.25f, 0.4f, 0.6f), glm::vec3(1.0f, 0.0f, 0.0f), 0.5f).found());
    CHECK_FALSE(bvh.firstHit(glm::vec3(2.0f, 0.4f, 0.6f), glm::vec3(1.0f, 0.0f, 0.0f), 10.0f).found());
    const glm::vec3 down = glm::normalize(glm::vec3(0.1f, -1.0f, 0.2f));
    hit = bvh.firstHit(glm::vec3(0.5f, 2.0f, 0.5f), down, 10.0f);
    REQUIRE(hit.found());
    CHECK(hit.point.y == Approx(1.0f));
    const vkmorph::SurfaceHit past = bvh.firstHit(glm::vec3(0.5f, 2.0f, 0.5f), down, 10.0f, hit.triangle);
    // The top face is two triangles: leaving out the one hit, the ray goes on to the bottom face.
    REQUIRE(past.found());
    CHECK(past.point.y == Approx(0.0f).margin(1e-6));
}

TEST_CASE("A frame's small pieces and bubbles go, and nothing else changes", "[correspond][volume]") {
    // Samples on a 20^3 grid, outside (1) but for a slab (inside, -1) holding a one-sample bubble, and above it a
    // 2 x 2 x 2 speck, two single samples one sample apart (two pieces: no cell holds both), a bar of five samples
    // and one of six.
    vkmorph::VolumeField f;
    f.nx = f.ny = f.nz = 20;
    f.cell = 1.0f;
    auto at = [&](int i, int j, int k) { return std::size_t(i + 20 * (j + 20 * k)); };
    std::vector<float> g(f.sampleCount(), 1.0f);
    for (int k = 2; k <= 9; ++k)
        for (int j = 2; j <= 17; ++j)
            for (int i = 2; i <= 17; ++i) g[at(i, j, k)] = -1.0f;
    g[at(8, 8, 5)] = 0.5f;
    std::vector<std::size_t> speck, pair, five, six;
    for (int c = 0; c < 8; ++c) speck.push_back(at(4 + (c & 1), 4 + (c >> 1 & 1), 13 + (c >> 2)));
    pair = {at(12, 12, 13), at(12, 12, 15)};
    for (int i = 10; i <= 14; ++i) five.push_back(at(i, 15, 13));
    for (int i = 10; i <= 15; ++i) six.push_back(at(i, 5, 13));
    for (const auto* part : {&speck, &pair, &five, &six})
        for (std::size_t s : *part) g[s] = -0.25f;
    auto changed = [&](std::uint32_t reach) {
        std::vector<float> h = g;
        vkmorph::removeSpecks(f, h, reach);
        std::set<std::size_t> flipped;
        for (std::size_t s = 0; s < g.size(); ++s) {
            if (h[s] == g[s]) continue;
            CHECK(h[s] == -g[s]); // a change is a change of sign, the value kept
            flipped.insert(s);
        }
        return flipped;
    };
    auto join = [](std::initializer_list<const std::vector<std::size_t>*> parts) {
        std::set<std::size_t> all;
        for (const auto* part : parts) all.insert(part->begin(), part->end());
        return all;
    };
    CHECK(changed(0).empty());
    std::set<std::size_t> bubble = {at(8, 8, 5)};
    std::set<std::size_t> two = join({&speck, &pair}), three = join({&speck, &pair, &five});
    two.insert(at(8, 8, 5));
    three.insert(at(8, 8, 5));
    CHECK(changed(2) == two);
    CHECK(changed(3) == three);
    // A piece with a sample kept (an input's own speck) stays.
    f.keep.assign((f.sampleCount() + 31) / 32, 0u);
    f.keep[pair[1] / 32] |= 1u << (pair[1] % 32);
    std::set<std::size_t> kept = three;
    kept.erase(pair[1]);
    CHECK(changed(3) == kept);
    f.keep.clear();
    // A bubble open to the grid's border is the outside itself: a grid all inside but two samples, one at a
    // corner, one in the middle.
    std::vector<float> full(f.sampleCount(), -1.0f);
    full[at(0, 0, 0)] = full[at(10, 10, 10)] = 1.0f;
    vkmorph::removeSpecks(f, full, 3);
    CHECK(full[at(0, 0, 0)] == 1.0f);
    CHECK(full[at(10, 10, 10)] == -1.0f);
}

TEST_CASE("A part the blend shrinks away goes once it is a speck, an input's own speck stays", "[correspond][volume]") {
    // A cube with a box beside it eight cells wide, which the blend shrinks away, into the cube alone; both have
    // a speck of about a cell (the inputs' own, which every frame keeps).
    const MeshData speck = correspondtest::cube(glm::vec3(0.45f, 0.45f, -0.3f), 0.06f);
    const MeshData b = correspondtest::combined(correspondtest::cube(), speck);
    const MeshData a = correspondtest::combined(b, correspondtest::cube(glm::vec3(1.3f, 0.3f, 0.3f), 0.45f));
    vkmorph::VolumeField field = vkmorph::buildVolumeField(a, b, 32), plain = field, unkept = field;
    plain.speckReach = 0;
    unkept.keep.clear();
    REQUIRE(field.speckReach == vkmorph::kSpeckReach);
    CHECK(vkmorph::speckReach(vkmorph::kSpeckReach, 0.0f) == 0);
    CHECK(vkmorph::speckReach(vkmorph::kSpeckReach, 1.0f) == 0);
    CHECK(vkmorph::speckReach(vkmorph::kSpeckReach, 0.05f) == 0);
    CHECK(vkmorph::speckReach(vkmorph::kSpeckReach, 0.1f) == 1);
    CHECK(vkmorph::speckReach(vkmorph::kSpeckReach, 0.5f) == vkmorph::kSpeckReach);
    for (float t : {0.0f, 0.05f, 1.0f}) {
        const MeshData x = vkmorph::polygonise(field, t), y = vkmorph::polygonise(plain, t);
        CHECK(x.positions == y.positions);
        CHECK(x.triangles == y.triangles);
    }
    auto pieces = [](const vkmorph::VolumeField& f, float t) { return vkmorph::analyse(vkmorph::polygonise(f, t)).components; };
    CHECK(pieces(field, 0.0f) == 3);
    // The box, shrunk to a few samples across, goes (the plain blend still has it); the speck stays, as the
    // inputs' own (it would go were it not); the surface stays closed.
    CHECK(pieces(plain, 0.3f) == 3);
    const MeshData x = vkmorph::polygonise(field, 0.3f);
    CHECK(vkmorph::analyse(x).components == 2);
    CHECK(pieces(unkept, 0.3f) == 1);
    CHECK(openEdges(x) == 0);
    CHECK(vkmorph::countSurfaceNet(field, 0.3f).vertices == x.vertexCount());
    CHECK(pieces(field, 0.5f) == 2);
}

TEST_CASE("A part that comes off where the blend wears it thin goes, and a piece of the mesh of its own stays",
          "[correspond][volume]") {
    // A body with a neck a cell across and a knob ten cells across at its end, beside it a box of its own (a
    // separate piece of the mesh), into the body alone. The blend wears the neck through by t = 0.25, the knob and
    // the box still thick: the knob, cut off from the body, is a fragment of the body's part, too large for a speck;
    // the box is the start's own part.
    const MeshData body = volumetest::revolved(24, {{0.0f, 0.5f}, {1.0f, 0.5f}});
    const MeshData a = correspondtest::combined(
        volumetest::revolved(24, {{0.0f, 0.5f}, {1.0f, 0.5f}, {1.0f, 0.09f}, {1.6f, 0.09f}, {1.6f, 0.4f}, {2.2f, 0.4f}}),
        correspondtest::cube(glm::vec3(0.3f, 0.7f, -0.2f), 0.4f));
    vkmorph::VolumeField field = vkmorph::buildVolumeField(a, body, 32), kept = field;
    kept.owner.clear();
    REQUIRE(0.09f / field.cell == Approx(1.1f).margin(0.05f));
    auto pieces = [](const vkmorph::VolumeField& f, float t) { return vkmorph::analyse(vkmorph::polygonise(f, t)).components; };
    CHECK(pieces(field, 0.0f) == 2);
    CHECK(pieces(kept, 0.25f) == 3);
    const MeshData x = vkmorph::polygonise(field, 0.25f);
    CHECK(vkmorph::analyse(x).components == 2);
    CHECK(openEdges(x) == 0);
    float reach = -INFINITY;
    for (const glm::vec3& p : x.positions) reach = std::max(reach, p.x);
    CHECK(reach < 1.6f); // the knob went, the box stayed
    CHECK(vkmorph::countSurfaceNet(field, 0.25f).vertices == x.vertexCount());
    // Only the fragment changes sign; nothing at the ends.
    const MeshData y = vkmorph::polygonise(kept, 0.25f);
    CHECK(y.vertexCount() > x.vertexCount());
    for (float t : {0.0f, 1.0f}) {
        const MeshData p = vkmorph::polygonise(field, t), q = vkmorph::polygonise(kept, t);
        CHECK(p.positions == q.positions);
        CHECK(p.triangles == q.triangles);
    }
}
