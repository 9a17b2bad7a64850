#include "correspond/volume_field.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>
#include <tuple>
#include <utility>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "correspond/closest_point.h"
#include "correspond/triangle_bvh.h"
#include "correspond/winding_number.h"

namespace vkmorph {
namespace {

constexpr std::uint32_t kBlock = 4;       // fine cells per coarse cell
constexpr std::uint32_t kGridMargin = 2;  // cells of margin about the union of the bounds
constexpr float kExactBand = 2.5f;        // cells about a surface where every sample is exact
// Clusters farther than this many radii count as their dipole: the sign needs the winding number only to well
// within its jump of 1 at the surface.
constexpr double kWindingAccuracy = 1.5;
constexpr float kThinReach = 0.87f; // cells: every point is this close to some sample (half a cell's diagonal)
constexpr float kThinPart = 1.0f;   // cells: a part thinner than this along its normal can fall between the samples
// Cells: how near a sample must be to a thin part beside a thick one to be taken into it. Less than kThinReach: there
// the thick part's samples already hold the thin part's base, and growing a thin part the samples half have (the
// rim of a bust's base) by the whole reach bulged it by most of a cell.
constexpr float kThinBesideReach = 0.6f;
constexpr float kThinClearance = 0.5f; // cells of outside a thin part has past it (a sliver against a body does not)

// Runs body(z) for z in [0, count) on a few threads; each z is independent, so the result does not depend on them.
template <class Body>
void forEachSlice(std::uint32_t count, const Body& body) {
    unsigned threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
    threads = std::min<unsigned>(threads, count);
    std::vector<std::thread> pool;
    for (unsigned w = 1; w < threads; ++w)
        pool.emplace_back([&, w] {
            for (std::uint32_t z = w; z < count; z += threads) body(z);
        });
    for (std::uint32_t z = 0; z < count; z += threads) body(z);
    for (std::thread& thread : pool) thread.join();
}

// Runs body(n) for n in [0, count) on a few threads, in chunks of 256; each n is independent.
template <class Body>
void forEachInChunks(std::size_t count, const Body& body) {
    constexpr std::size_t kChunk = 256;
    forEachSlice(std::uint32_t((count + kChunk - 1) / kChunk), [&](std::uint32_t chunk) {
        for (std::size_t n = chunk * kChunk; n < std::min(count, (chunk + 1) * kChunk); ++n) body(n);
    });
}

// The triangles of `mesh` that bound its inside: all but those inside it on both sides (a face of one part within
// another, as where the teapot's handle and spout go into its body, or the cow's tail through its rump). The
// inside's distance is to these: a face within the inside puts a valley of values near 0 through it, along which a
// blend that wears the shape away cuts it into pieces. A triangle is within where both sides of its centroid (a
// twentieth of a cell along its normal) are inside; so one that the inside's surface crosses mostly stays.
std::vector<std::uint32_t> boundingTriangles(const MeshData& mesh, const WindingNumber& winding, float off) {
    const std::size_t count = mesh.triangleCount();
    std::vector<std::uint8_t> within(count, 0);
    forEachInChunks(count, [&](std::size_t t) {
        const glm::vec3 &a = mesh.positions[mesh.triangles[3 * t]], &b = mesh.positions[mesh.triangles[3 * t + 1]],
                        &c = mesh.positions[mesh.triangles[3 * t + 2]];
        const glm::vec3 cross = glm::cross(b - a, c - a);
        const float length = glm::length(cross);
        if (!(length > 0.0f)) return;
        const glm::vec3 n = cross / length, centroid = (a + b + c) / 3.0f;
        within[t] = std::abs(winding.at(centroid + off * n, kWindingAccuracy)) > 0.5 &&
                    std::abs(winding.at(centroid - off * n, kWindingAccuracy)) > 0.5;
    });
    std::vector<std::uint32_t> kept;
    for (std::size_t t = 0; t < count; ++t)
        if (!within[t]) kept.insert(kept.end(), mesh.triangles.begin() + 3 * t, mesh.triangles.begin() + 3 * t + 3);
    return kept;
}

struct MeshQueries {
    WindingNumber winding;
    MeshData surface; // the mesh's positions, its boundingTriangles
    TriangleBvh bvh;  // over surface's triangles
    MeshQueries(const MeshData& mesh, float cell)
        : winding(mesh.positions, mesh.triangles), surface(bounding(mesh, winding, cell)),
          bvh(surface.positions, surface.triangles) {}
    static MeshData bounding(const MeshData& mesh, const WindingNumber& winding, float cell) {
        MeshData out;
        out.positions = mesh.positions;
        out.triangles = boundingTriangles(mesh, winding, 0.05f * cell);
        if (out.triangles.empty()) out.triangles = mesh.triangles;
        return out;
    }
    float distance(const glm::vec3& p) const { return std::sqrt(bvh.closest(p).distanceSquared); }
    // The factor that signs the distance d: 1 - 2 |w| stretched by 1.25 and clamped to [-1, 1], so d itself where
    // |w| is within 0.1 of 0 or 1 (off a closed surface, and the hierarchy's error of a few hundredths does not
    // scale the distance) and passing through 0 continuously where w passes 1/2 away from any triangle, across an
    // opening: the cap the field closes it with is a smooth zero set with a gradient of its own, not a jump from d
    // to -d. |w|: a piece wound inside out (every normal inwards, as some models come) counts -1 inside, not 0.
    float sign(const glm::vec3& p) const {
        double w = std::abs(winding.at(p, kWindingAccuracy));
        return float(std::clamp(1.25 * (1.0 - 2.0 * w), -1.0, 1.0));
    }
    float signedDistance(const glm::vec3& p) const { return sign(p) * distance(p); }
};

// Exact values on the coarse lattice (every kBlock-th sample).
struct Coarse {
    std::uint32_t cx = 0, cy = 0, cz = 0;
    std::vector<float> value; // signed distance
    std::size_t at(std::uint32_t i, std::uint32_t j, std::uint32_t k) const { return i + cx * (j + std::size_t(cy) * k); }
};

Coarse coarseLattice(const VolumeField& f, const MeshQueries& mesh) {
    Coarse c{.cx = (f.nx - 1) / kBlock + 1, .cy = (f.ny - 1) / kBlock + 1, .cz = (f.nz - 1) / kBlock + 1, .value = {}};
    c.value.resize(std::size_t(c.cx) * c.cy * c.cz);
    forEachSlice(c.cz, [&](std::uint32_t k) {
        for (std::uint32_t j = 0; j < c.cy; ++j)
            for (std::uint32_t i = 0; i < c.cx; ++i)
                c.value[c.at(i, j, k)] =
                    mesh.signedDistance(f.origin + f.cell * float(kBlock) * glm::vec3(float(i), float(j), float(k)));
    });
    return c;
}

// The unsigned distance to the mesh at every sample within `band` of it (infinity elsewhere), by scan conversion:
// each triangle visits the samples of its box widened by the band (Bridson's makelevelset; OpenVDB's meshToVolume
// does the same), so the cost is the band's volume, not a query per sample.
std::vector<float> bandDistances(const VolumeField& f, const MeshData& mesh, float band) {
    std::vector<float> squared(f.sampleCount(), INFINITY);
    const float limit = band * band;
    const std::uint32_t n[3] = {f.nx, f.ny, f.nz};
    const std::size_t triangles = mesh.triangleCount();
    unsigned threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
    auto slab = [&](unsigned w) {
        // Thread w owns the z slices [z0, z1): no two threads write a sample.
        std::uint32_t z0 = std::uint32_t(std::uint64_t(f.nz) * w / threads),
                      z1 = std::uint32_t(std::uint64_t(f.nz) * (w + 1) / threads);
        for (std::size_t t = 0; t < triangles; ++t) {
            const glm::vec3& a = mesh.positions[mesh.triangles[3 * t]];
            const glm::vec3& b = mesh.positions[mesh.triangles[3 * t + 1]];
            const glm::vec3& c = mesh.positions[mesh.triangles[3 * t + 2]];
            glm::vec3 lo = (glm::min(glm::min(a, b), c) - f.origin - band) / f.cell;
            glm::vec3 hi = (glm::max(glm::max(a, b), c) - f.origin + band) / f.cell;
            std::uint32_t from[3], to[3];
            bool empty = false;
            for (int axis = 0; axis < 3; ++axis) {
                float l = std::max(std::ceil(lo[axis]), 0.0f), h = std::min(std::floor(hi[axis]), float(n[axis] - 1));
                empty |= !(l <= h);
                from[axis] = empty ? 0 : std::uint32_t(l);
                to[axis] = empty ? 0 : std::uint32_t(h);
            }
            if (empty) continue;
            from[2] = std::max(from[2], z0);
            if (z1 == 0) continue;
            to[2] = std::min(to[2], z1 - 1);
            for (std::uint32_t k = from[2]; k <= to[2] && k < z1; ++k)
                for (std::uint32_t j = from[1]; j <= to[1]; ++j)
                    for (std::uint32_t i = from[0]; i <= to[0]; ++i) {
                        glm::vec3 p = f.origin + f.cell * glm::vec3(float(i), float(j), float(k));
                        glm::vec3 d = closestPointOnTriangle(p, a, b, c).point - p;
                        float d2 = glm::dot(d, d);
                        float& best = squared[i + f.nx * (j + std::size_t(f.ny) * k)];
                        if (d2 <= limit && d2 < best) best = d2;
                    }
        }
    };
    std::vector<std::thread> pool;
    for (unsigned w = 1; w < threads; ++w) pool.emplace_back(slab, w);
    slab(0);
    for (std::thread& thread : pool) thread.join();
    return squared;
}

// Triangles on a part thinner than kThinPart cells along their normal: from the triangle's centroid, along the
// normal one way or the other, the inside (|w| > 1/2 halfway) ends at another triangle facing about the opposite
// way (normals within 60 degrees of opposed: a plate, a rod, a cone's tip, not the other face of a right-angled
// edge) within that distance, and past it and before the triangle is outside for kThinClearance cells at least (a sliver a hundredth of a
// cell thick lying against the body, as decimation leaves folds, is no part of its own: growing it by most of a
// cell about its samples is a bulge). The samples can miss such a part whatever lies beside it.
// Each triangle is decided alone, so the set does not depend on the threads.
std::vector<std::uint32_t> thinTriangles(const VolumeField& f, const MeshData& mesh, const MeshQueries& queries) {
    const std::size_t count = mesh.triangleCount();
    const float reach = kThinPart * f.cell, past = 0.05f * f.cell;
    auto normalOf = [&](std::size_t t) {
        const glm::vec3& a = mesh.positions[mesh.triangles[3 * t]];
        return glm::cross(mesh.positions[mesh.triangles[3 * t + 1]] - a, mesh.positions[mesh.triangles[3 * t + 2]] - a);
    };
    std::vector<std::uint8_t> thin(count, 0);
    forEachInChunks(count, [&](std::size_t t) {
        const glm::vec3 cross = normalOf(t);
        const float length = glm::length(cross);
        if (!(length > 0.0f)) return;
        const glm::vec3 n = cross / length;
        const glm::vec3 centroid = (mesh.positions[mesh.triangles[3 * t]] + mesh.positions[mesh.triangles[3 * t + 1]] +
                                    mesh.positions[mesh.triangles[3 * t + 2]]) / 3.0f;
        for (float side : {-1.0f, 1.0f}) {
            const glm::vec3 direction = side * n;
            const SurfaceHit hit = queries.bvh.firstHit(centroid, direction, reach, std::uint32_t(t));
            if (!hit.found()) continue;
            const glm::vec3 other = normalOf(hit.triangle);
            const float otherLength = glm::length(other);
            if (!(otherLength > 0.0f) || std::abs(glm::dot(other, n)) < 0.5f * otherLength) continue;
            const float s = std::sqrt(hit.distanceSquared);
            const glm::vec3 beyond = centroid + (s + past) * direction;
            if (std::abs(queries.winding.at(centroid + 0.5f * s * direction, kWindingAccuracy)) > 0.5 &&
                std::abs(queries.winding.at(beyond, kWindingAccuracy)) < 0.5 &&
                !queries.bvh.firstHit(beyond, direction, kThinClearance * f.cell, hit.triangle).found() &&
                !queries.bvh.firstHit(centroid, -direction, kThinClearance * f.cell, std::uint32_t(t)).found()) {
                thin[t] = 1;
                break;
            }
        }
    });
    std::vector<std::uint32_t> triangles;
    for (std::size_t t = 0; t < count; ++t)
        if (thin[t]) triangles.insert(triangles.end(), mesh.triangles.begin() + 3 * t, mesh.triangles.begin() + 3 * t + 3);
    return triangles;
}

// A part thinner than a cell can pass between the samples, all of them outside it, and vanish from the surface
// (a tail, a horn's tip, a thin panel). An outside sample within kThinReach cells of the surface is next to such a
// part where none of its 26 neighbours is inside (had the surface been locally flat and the part a cell thick or
// more, one of them would be, since the best of the 26 steps goes at least a cell along any normal); one within
// kThinBesideReach cells whose nearest triangle is on a thin part (`thin`, a hierarchy over thinTriangles; null
// where there are none) is too, which sees a thin part beside a thick one (the horse's ears, the screwdriver's
// blade). It becomes inside by what it lacks of that reach (d - reach), so the part keeps a thin body about those
// samples. Decided on the field as it was, so the result does not depend on the order of the samples or on the
// threads.
void resolveThinParts(const VolumeField& f, const std::vector<float>& squared, const TriangleBvh* thin,
                      std::vector<float>& out) {
    const float reach = kThinReach * f.cell;
    const float besideReach = kThinBesideReach * f.cell;
    std::vector<std::vector<std::pair<std::size_t, float>>> found(f.nz);
    forEachSlice(f.nz, [&](std::uint32_t k) {
        for (std::uint32_t j = 0; j < f.ny; ++j)
            for (std::uint32_t i = 0; i < f.nx; ++i) {
                const std::size_t s = i + f.nx * (j + std::size_t(f.ny) * k);
                if (!(out[s] >= 0.0f && squared[s] < reach * reach)) continue;
                bool inside = false;
                for (int dz = -1; dz <= 1 && !inside; ++dz)
                    for (int dy = -1; dy <= 1 && !inside; ++dy)
                        for (int dx = -1; dx <= 1 && !inside; ++dx) {
                            const std::int64_t x = std::int64_t(i) + dx, y = std::int64_t(j) + dy,
                                               z = std::int64_t(k) + dz;
                            if (x < 0 || y < 0 || z < 0 || x >= f.nx || y >= f.ny || z >= f.nz) continue;
                            inside = out[std::size_t(x) + f.nx * (std::size_t(y) + std::size_t(f.ny) * std::size_t(z))] < 0.0f;
                        }
                if (!inside) {
                    found[k].push_back({s, reach});
                    continue;
                }
                // The nearest triangle is thin where a thin one lies as near (to rounding) as the nearest of all.
                if (thin && squared[s] < besideReach * besideReach &&
                    thin->anyWithin(f.origin + f.cell * glm::vec3(float(i), float(j), float(k)),
                                    std::sqrt(squared[s]) * 1.00001f + 1e-6f * f.cell))
                    found[k].push_back({s, besideReach});
            }
    });
    for (const auto& slice : found)
        for (const auto& [s, r] : slice) out[s] = std::sqrt(squared[s]) - r;
}

// The coarse lattice's blend can be wrong in sign about the middle of a part a few cells thick (a leg): there the
// true distance peaks along the medial axis, and a block whose corners all lie off it blends to a value near or
// past zero, which made a small closed bubble inside the part. A sample outside the band is farther than the band
// from the surface, so a blended value smaller than that is wrong: it is computed exactly; and as the surface
// passes between two samples only where both are within a cell of it, a sample outside the band with a neighbour
// of the other sign is too, repeated until no such pair is left (each pass over the field as it was, so the result
// does not depend on the order).
void correctInterpolated(const VolumeField& f, const MeshQueries& queries, const std::vector<float>& squared,
                         std::vector<float>& out) {
    const float band = kExactBand * f.cell;
    std::vector<std::uint8_t> exact(f.sampleCount());
    std::vector<std::size_t> todo;
    for (std::size_t s = 0; s < exact.size(); ++s) {
        exact[s] = squared[s] < INFINITY;
        if (!exact[s] && std::abs(out[s]) < band) todo.push_back(s);
    }
    const std::size_t stride[3] = {1, f.nx, std::size_t(f.nx) * f.ny};
    while (!todo.empty()) {
        std::vector<float> value(todo.size());
        forEachInChunks(todo.size(), [&](std::size_t n) {
            const std::size_t s = todo[n];
            const glm::vec3 p(float(s % f.nx), float(s / f.nx % f.ny), float(s / stride[2]));
            value[n] = queries.signedDistance(f.origin + f.cell * p);
        });
        for (std::size_t n = 0; n < todo.size(); ++n) out[todo[n]] = value[n], exact[todo[n]] = 1;
        std::vector<std::size_t> next;
        for (std::size_t s : todo) {
            const std::uint32_t at[3] = {std::uint32_t(s % f.nx), std::uint32_t(s / f.nx % f.ny), std::uint32_t(s / stride[2])};
            const std::uint32_t n[3] = {f.nx, f.ny, f.nz};
            for (int axis = 0; axis < 3; ++axis)
                for (int side : {-1, 1}) {
                    if ((side < 0 && at[axis] == 0) || (side > 0 && at[axis] + 1 >= n[axis])) continue;
                    const std::size_t q = side < 0 ? s - stride[axis] : s + stride[axis];
                    if (!exact[q] && (out[q] < 0.0f) != (out[s] < 0.0f)) next.push_back(q);
                }
        }
        std::sort(next.begin(), next.end());
        next.erase(std::unique(next.begin(), next.end()), next.end());
        todo = std::move(next);
    }
}

// One mesh's field: within the band, the exact distance signed by the winding number; elsewhere the trilinear
// blend of the exact coarse values (a signed distance is 1-Lipschitz and smooth away from the surface's medial
// axis, so that is within a small part of a block of the true value, and it keeps the coarse samples' sign).
void fillField(const VolumeField& f, const MeshData& mesh, const MeshQueries& queries, const Coarse& c,
               std::vector<float>& out) {
    std::vector<float> squared = bandDistances(f, mesh, kExactBand * f.cell);
    out.assign(f.sampleCount(), 0.0f);
    forEachSlice(f.nz, [&](std::uint32_t k) {
        for (std::uint32_t j = 0; j < f.ny; ++j)
            for (std::uint32_t i = 0; i < f.nx; ++i) {
                std::size_t s = i + f.nx * (j + std::size_t(f.ny) * k);
                if (squared[s] < INFINITY) {
                    float d = std::sqrt(squared[s]);
                    out[s] = queries.sign(f.origin + f.cell * glm::vec3(float(i), float(j), float(k))) * d;
                    continue;
                }
                std::uint32_t bi = std::min(i / kBlock, c.cx - 2), bj = std::min(j / kBlock, c.cy - 2),
                              bk = std::min(k / kBlock, c.cz - 2);
                float u = float(i - bi * kBlock) / float(kBlock), v = float(j - bj * kBlock) / float(kBlock),
                      w = float(k - bk * kBlock) / float(kBlock);
                float sum = 0;
                for (int corner = 0; corner < 8; ++corner) {
                    float weight = ((corner & 1) ? u : 1 - u) * ((corner >> 1 & 1) ? v : 1 - v) *
                                   ((corner >> 2 & 1) ? w : 1 - w);
                    sum += weight * c.value[c.at(bi + (corner & 1), bj + (corner >> 1 & 1), bk + (corner >> 2 & 1))];
                }
                out[s] = sum;
            }
    });
    correctInterpolated(f, queries, squared, out);
    const std::vector<std::uint32_t> thin = thinTriangles(f, mesh, queries);
    const TriangleBvh thinBvh(mesh.positions, thin);
    resolveThinParts(f, squared, thin.empty() ? nullptr : &thinBvh, out);
}

// See VolumeField::liveWords. A blend keeps the sign where a and b agree, so a word is dead when every corner of
// its samples' cells has one sign in both fields.
std::vector<std::uint32_t> liveWords(const VolumeField& f) {
    std::size_t samples = f.sampleCount(), words = (samples + 31) / 32;
    std::vector<std::uint32_t> live((words + 31) / 32, 0u);
    for (std::size_t w = 0; w < words; ++w) {
        bool any = false, first = true, sign = false;
        for (std::size_t s = 32 * w; s < std::min(samples, 32 * w + 32) && !any; ++s) {
            std::uint32_t i = std::uint32_t(s % f.nx), j = std::uint32_t(s / f.nx % f.ny), k = std::uint32_t(s / (std::size_t(f.nx) * f.ny));
            for (int c = 0; c < 8 && !any; ++c) {
                std::uint32_t x = std::min(i + (c & 1), f.nx - 1), y = std::min(j + (c >> 1 & 1), f.ny - 1),
                              z = std::min(k + (c >> 2 & 1), f.nz - 1);
                std::size_t q = x + f.nx * (y + std::size_t(f.ny) * z);
                bool a = f.a[q] < 0.0f, b = f.b[q] < 0.0f;
                if (first) sign = a, first = false;
                any = a != b || a != sign;
            }
        }
        if (any) live[w / 32] |= 1u << (w % 32);
    }
    return live;
}

// removeSpecks' pieces of g at `reach` (at least 1): bit 0 of a sample of an inside piece, bit 1 of a bubble's.
// A piece with a sample in `keep` (a bit per sample; empty: none) is not one.
std::vector<std::uint8_t> findSpecks(const VolumeField& f, const std::vector<float>& g, std::uint32_t reach,
                                     const std::vector<std::uint32_t>& keep) {
    const std::int64_t r = std::min(reach, kSpeckReach), n[3] = {f.nx, f.ny, f.nz}, w = 2 * r + 1;
    auto at = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return std::size_t(i + n[0] * (j + n[1] * k)); };
    auto kept = [&](std::size_t s) { return !keep.empty() && (keep[s / 32] >> (s % 32) & 1); };
    auto onGrid = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
        return i >= 0 && j >= 0 && k >= 0 && i < n[0] && j < n[1] && k < n[2];
    };
    // Off the grid counts as outside.
    auto inside = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
        return onGrid(i, j, k) && g[at(i, j, k)] < 0.0f;
    };
    // Bit 0: in an enclosed inside piece; bit 1: in an enclosed outside one (a bubble).
    std::vector<std::uint8_t> speck(g.size(), 0);
    std::vector<std::uint8_t> seen(std::size_t(w * w * w));
    std::vector<std::int64_t> stack;
    auto local = [&](std::int64_t x, std::int64_t y, std::int64_t z) { return (x + r) + w * ((y + r) + w * (z + r)); };
    for (std::int64_t k = 0; k < n[2]; ++k)
        for (std::int64_t j = 0; j < n[1]; ++j)
            for (std::int64_t i = 0; i < n[0]; ++i) {
                const float value = g[at(i, j, k)];
                // Farther than the reach from 0 (a blend of distances changes by at most a cell a cell): the sample
                // has no sample of the other sign within the reach, so its piece is larger.
                if (!(std::abs(value) <= float(r) * f.cell)) continue;
                const bool in = value < 0.0f;
                // A straight run of the sample's sign out to the shell: its piece is larger (most samples).
                bool run = false;
                for (int axis = 0; axis < 6 && !run; ++axis) {
                    const std::int64_t e = axis & 1 ? -1 : 1;
                    run = true;
                    for (std::int64_t d = 1; d <= r && run; ++d) {
                        const std::int64_t o[3] = {axis / 2 == 0 ? d * e : 0, axis / 2 == 1 ? d * e : 0,
                                                   axis / 2 == 2 ? d * e : 0};
                        run = inside(i + o[0], j + o[1], k + o[2]) == in;
                    }
                }
                if (run || kept(at(i, j, k))) continue;
                // The sample's piece: its sign's samples joined to it through cells (26 neighbours), within the
                // shell. It is enclosed when none of them is on the shell or kept (nor, for a bubble, off the grid).
                std::fill(seen.begin(), seen.end(), 0);
                stack.assign(1, local(0, 0, 0));
                seen[std::size_t(local(0, 0, 0))] = 1;
                bool enclosed = true;
                while (!stack.empty() && enclosed) {
                    const std::int64_t c = stack.back();
                    stack.pop_back();
                    const std::int64_t cx = c % w - r, cy = c / w % w - r, cz = c / (w * w) - r;
                    for (int q = 0; q < 27 && enclosed; ++q) {
                        const std::int64_t x = cx + q % 3 - 1, y = cy + q / 3 % 3 - 1, z = cz + q / 9 - 1;
                        if (seen[std::size_t(local(x, y, z))]) continue;
                        if (!onGrid(i + x, j + y, k + z)) {
                            if (!in) enclosed = false; // a bubble open to the grid's border
                            continue;
                        }
                        if ((g[at(i + x, j + y, k + z)] < 0.0f) != in) continue;
                        if (std::max({std::abs(x), std::abs(y), std::abs(z)}) == r || kept(at(i + x, j + y, k + z))) {
                            enclosed = false;
                            continue;
                        }
                        seen[std::size_t(local(x, y, z))] = 1;
                        stack.push_back(local(x, y, z));
                    }
                }
                if (!enclosed) continue;
                for (std::int64_t z = -r + 1; z < r; ++z)
                    for (std::int64_t y = -r + 1; y < r; ++y)
                        for (std::int64_t x = -r + 1; x < r; ++x)
                            if (seen[std::size_t(local(x, y, z))]) speck[at(i + x, j + y, k + z)] |= in ? 1 : 2;
            }
    return speck;
}

// The samples joined to `seed` through cells (each to its 26 neighbours) where `joins(from, to)` holds, depth first:
// `take(s)` for each as it is reached, the seed first; `take(to)` must make `joins(_, to)` false from then on.
template <class Joins, class Take>
void floodFill(const VolumeField& f, std::size_t seed, std::vector<std::size_t>& stack, const Joins& joins,
               const Take& take) {
    const std::int64_t n[3] = {f.nx, f.ny, f.nz};
    take(seed);
    stack.assign(1, seed);
    while (!stack.empty()) {
        const std::size_t c = stack.back();
        stack.pop_back();
        const std::int64_t i = std::int64_t(c % f.nx), j = std::int64_t(c / f.nx % f.ny),
                           k = std::int64_t(c / (std::size_t(f.nx) * f.ny));
        for (int q = 0; q < 27; ++q) {
            const std::int64_t x = i + q % 3 - 1, y = j + q / 3 % 3 - 1, z = k + q / 9 - 1;
            if (x < 0 || y < 0 || z < 0 || x >= n[0] || y >= n[1] || z >= n[2]) continue;
            const std::size_t d = std::size_t(x + n[0] * (y + n[1] * z));
            if (!joins(c, d)) continue;
            take(d);
            stack.push_back(d);
        }
    }
}

// The piece of `mesh` each triangle is on: triangles joined through shared corners, corners at the same position
// being one (a file often repeats a position for each normal or texture coordinate). Pieces are numbered in the
// order of their first triangles.
std::vector<std::uint32_t> meshPieces(const MeshData& mesh) {
    std::vector<std::uint32_t> corner(mesh.positions.size());
    {
        std::vector<std::uint32_t> order(mesh.positions.size());
        for (std::uint32_t v = 0; v < order.size(); ++v) order[v] = v;
        auto key = [&](std::uint32_t v) {
            const glm::vec3& p = mesh.positions[v];
            return std::tuple(std::bit_cast<std::uint32_t>(p.x), std::bit_cast<std::uint32_t>(p.y),
                              std::bit_cast<std::uint32_t>(p.z), v);
        };
        std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return key(x) < key(y); });
        for (std::size_t n = 0; n < order.size(); ++n)
            corner[order[n]] = n > 0 && mesh.positions[order[n]] == mesh.positions[order[n - 1]] ? corner[order[n - 1]]
                                                                                                  : order[n];
    }
    std::vector<std::uint32_t> parent(mesh.positions.size());
    for (std::uint32_t v = 0; v < parent.size(); ++v) parent[v] = v;
    auto find = [&](std::uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    const std::size_t count = mesh.triangleCount();
    for (std::size_t t = 0; t < count; ++t) {
        const std::uint32_t x = find(corner[mesh.triangles[3 * t]]);
        for (int c = 1; c < 3; ++c) {
            const std::uint32_t y = find(corner[mesh.triangles[3 * t + c]]);
            if (x != y) parent[std::max(x, y)] = std::min(x, y);
        }
        parent[x] = find(x);
    }
    std::vector<std::uint32_t> pieceOfRoot(mesh.positions.size(), kNoOwner), piece(count);
    std::uint32_t pieces = 0;
    for (std::size_t t = 0; t < count; ++t) {
        std::uint32_t& p = pieceOfRoot[find(corner[mesh.triangles[3 * t]])];
        if (p == kNoOwner) p = pieces++;
        piece[t] = p;
    }
    return piece;
}

// See VolumeField::owner: the parts of one field's inside, numbered from `first` in the order of their first
// samples, written to owner[0 .. sampleCount()); returns how many. A sample's mesh piece is its nearest bounding
// triangle's (boundingTriangles: a face within another piece would give that piece's inside to it).
std::uint32_t ownParts(const VolumeField& f, const MeshQueries& queries, const std::vector<float>& field,
                       std::uint32_t first, std::uint32_t* owner) {
    const std::vector<std::uint32_t> triangles = meshPieces(queries.surface);
    const bool several = std::any_of(triangles.begin(), triangles.end(), [](std::uint32_t p) { return p != 0; });
    std::vector<std::size_t> inside;
    for (std::size_t s = 0; s < field.size(); ++s)
        if (field[s] < 0.0f) inside.push_back(s);
    std::vector<std::uint32_t> piece(f.sampleCount(), kNoOwner);
    forEachInChunks(inside.size(), [&](std::size_t n) {
        const std::size_t s = inside[n];
        if (!several) {
            piece[s] = 0;
            return;
        }
        const glm::vec3 p(float(s % f.nx), float(s / f.nx % f.ny), float(s / (std::size_t(f.nx) * f.ny)));
        const SurfaceHit hit = queries.bvh.closest(f.origin + f.cell * p);
        piece[s] = hit.found() ? triangles[hit.triangle] : 0;
    });
    std::uint32_t parts = 0;
    std::vector<std::size_t> stack;
    for (std::size_t s : inside) {
        if (owner[s] != kNoOwner) continue;
        const std::uint32_t part = first + parts++;
        floodFill(
            f, s, stack,
            [&](std::size_t from, std::size_t to) { return owner[to] == kNoOwner && piece[to] == piece[from]; },
            [&](std::size_t to) { owner[to] = part; });
    }
    return parts;
}

} // namespace

VolumeField buildVolumeField(const MeshData& a, const MeshData& b, std::uint32_t grid) {
    const auto started = std::chrono::steady_clock::now();
    for (const MeshData* mesh : {&a, &b})
        if (mesh->triangles.empty())
            throw inputError(mesh->source, 0, "has no faces: a volumetric morph needs triangles on both meshes");
    if (grid < 16) throw settingError("grid", "must be at least 16 samples");
    Bounds bounds = merge(computeBounds(a), computeBounds(b));
    glm::vec3 extent = bounds.extent();
    float longest = std::max({extent.x, extent.y, extent.z, 1e-30f});
    VolumeField f;
    f.cell = longest / float(grid - 1 - 2 * kGridMargin);
    auto samples = [&](float e) {
        std::uint32_t n = std::uint32_t(std::ceil(e / f.cell)) + 1 + 2 * kGridMargin;
        return (n + kBlock - 2) / kBlock * kBlock + 1; // a whole number of blocks
    };
    f.nx = samples(extent.x);
    f.ny = samples(extent.y);
    f.nz = samples(extent.z);
    f.origin = bounds.center() - 0.5f * f.cell * glm::vec3(float(f.nx - 1), float(f.ny - 1), float(f.nz - 1));

    MeshQueries qa(a, f.cell), qb(b, f.cell);
    fillField(f, qa.surface, qa, coarseLattice(f, qa), f.a);
    fillField(f, qb.surface, qb, coarseLattice(f, qb), f.b);
    f.liveWords = liveWords(f); // the caps keep every sign, so the same words are live
    f.owner.assign(2 * f.sampleCount(), kNoOwner);
    f.ownerCount = ownParts(f, qa, f.a, 0, f.owner.data());
    f.ownerCount += ownParts(f, qb, f.b, f.ownerCount, f.owner.data() + f.sampleCount());
    f.reach = kBlendReach * f.cell;
    f.speckReach = kSpeckReach;
    // The inputs' own specks are theirs: a frame's piece with a sample of one stays.
    f.keep.assign((f.sampleCount() + 31) / 32, 0);
    for (const std::vector<float>* field : {&f.a, &f.b}) {
        const std::vector<std::uint8_t> own = findSpecks(f, *field, kSpeckReach, {});
        for (std::size_t s = 0; s < own.size(); ++s)
            if (own[s]) f.keep[s / 32] |= 1u << (s % 32);
    }
    for (int k = 0; k <= 4; ++k) {
        SurfaceNetCounts counts = countSurfaceNet(f, float(k) / 4.0f);
        f.vertexCapacity = std::max(f.vertexCapacity, counts.vertices);
        f.quadCapacity = std::max(f.quadCapacity, counts.quads);
    }
    f.vertexCapacity = f.vertexCapacity * 3 / 2 + 4096;
    f.quadCapacity = f.quadCapacity * 3 / 2 + 4096;
    f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return f;
}

BlendCaps blendCaps(float reach, float t) {
    constexpr float kNone = std::numeric_limits<float>::max();
    if (!(reach > 0.0f)) return {kNone, kNone};
    const float r = 1.0f - t;
    return {t > 0.0f ? std::min(reach / (t * t), kNone) : kNone, r > 0.0f ? std::min(reach / (r * r), kNone) : kNone};
}

void removeSpecks(const VolumeField& f, std::vector<float>& g, std::uint32_t reach) {
    if (reach == 0) return;
    const std::vector<std::uint8_t> speck = findSpecks(f, g, reach, f.keep);
    for (std::size_t s = 0; s < g.size(); ++s) {
        if (g[s] < 0.0f) {
            if (speck[s] & 1) g[s] = -g[s];
        } else if (speck[s] & 2) {
            g[s] = g[s] > 0.0f ? -g[s] : -std::numeric_limits<float>::min();
        }
    }
}

void removeFragments(const VolumeField& f, std::vector<float>& g) {
    if (f.owner.empty()) return;
    const std::size_t count = g.size();
    // The pieces of the inside, each named by its first sample.
    std::vector<std::uint32_t> piece(count, kNoOwner);
    std::vector<std::size_t> stack;
    for (std::size_t s = 0; s < count; ++s) {
        if (!(g[s] < 0.0f) || piece[s] != kNoOwner) continue;
        floodFill(
            f, s, stack, [&](std::size_t, std::size_t to) { return g[to] < 0.0f && piece[to] == kNoOwner; },
            [&](std::size_t to) { piece[to] = std::uint32_t(s); });
    }
    // Each part's deepest sample in the blend: the largest bits of a negative float are its largest magnitude.
    std::vector<std::uint32_t> depth(f.ownerCount, 0), deepest(f.ownerCount, kNoOwner);
    for (std::size_t s = 0; s < count; ++s) {
        if (!(g[s] < 0.0f)) continue;
        const std::uint32_t bits = std::bit_cast<std::uint32_t>(g[s]);
        for (std::uint32_t part : {f.owner[s], f.owner[count + s]})
            if (part != kNoOwner && bits > depth[part]) depth[part] = bits, deepest[part] = std::uint32_t(s);
    }
    std::vector<std::uint8_t> kept(count, 0);
    for (std::uint32_t s : deepest)
        if (s != kNoOwner) kept[piece[s]] = 1;
    for (std::size_t s = 0; s < count; ++s)
        if (g[s] < 0.0f && !kept[piece[s]]) g[s] = -g[s];
}

std::uint32_t speckReach(std::uint32_t most, float t) {
    // A quarter of the way in reaches the most; before, in steps of 1 / (4 most) of the way.
    const float d = std::min(t, 1.0f - t);
    if (!(d > 0.0f)) return 0;
    return std::min(most, std::uint32_t(4.0f * float(most) * d));
}

namespace {

// The blended field at t, as the device computes it (no contraction: exact at t = 0 and 1).
std::vector<float> blendField(const VolumeField& f, float t) {
    std::vector<float> g(f.sampleCount());
    BlendCaps caps = blendCaps(f.reach, t);
    for (std::size_t s = 0; s < g.size(); ++s) {
        volatile float x = (1.0f - t) * std::min(f.a[s], caps.a);
        volatile float y = t * std::min(f.b[s], caps.b);
        g[s] = x + y;
    }
    removeSpecks(f, g, speckReach(f.speckReach, t));
    if (t > 0.0f && t < 1.0f) removeFragments(f, g);
    return g;
}

struct Net {
    const VolumeField& f;
    const std::vector<float>& g;
    std::size_t at(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
        return i + f.nx * (j + std::size_t(f.ny) * k);
    }
    bool activeCell(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
        if (i + 1 >= f.nx || j + 1 >= f.ny || k + 1 >= f.nz) return false;
        int inside = 0;
        for (int c = 0; c < 8; ++c) inside += g[at(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1))] < 0.0f;
        return inside > 0 && inside < 8;
    }
    // Sign changes on the edges from sample (i, j, k) along x, y, z whose four cells all exist: bit per axis.
    unsigned quadAxes(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
        std::uint32_t n[3] = {f.nx, f.ny, f.nz}, p[3] = {i, j, k};
        unsigned axes = 0;
        bool in = g[at(i, j, k)] < 0.0f;
        for (int axis = 0; axis < 3; ++axis) {
            int u = (axis + 1) % 3, v = (axis + 2) % 3;
            if (p[axis] + 1 >= n[axis] || p[u] < 1 || p[v] < 1 || p[u] + 1 >= n[u] || p[v] + 1 >= n[v]) continue;
            std::uint32_t q[3] = {i, j, k};
            ++q[axis];
            if ((g[at(q[0], q[1], q[2])] < 0.0f) != in) axes |= 1u << axis;
        }
        return axes;
    }
};

} // namespace

double enclosedVolume(const MeshData& surface) {
    double volume = 0.0; // six times it until the end
    const std::vector<glm::vec3>& p = surface.positions;
    for (std::size_t i = 0; i + 2 < surface.triangles.size(); i += 3) {
        glm::dvec3 a(p[surface.triangles[i]]), b(p[surface.triangles[i + 1]]), c(p[surface.triangles[i + 2]]);
        volume += glm::dot(a, glm::cross(b, c));
    }
    return volume / 6.0;
}

SurfaceNetCounts countSurfaceNet(const VolumeField& field, float t) {
    std::vector<float> g = blendField(field, t);
    Net net{field, g};
    SurfaceNetCounts counts;
    for (std::uint32_t k = 0; k < field.nz; ++k)
        for (std::uint32_t j = 0; j < field.ny; ++j)
            for (std::uint32_t i = 0; i < field.nx; ++i) {
                counts.vertices += net.activeCell(i, j, k);
                counts.quads += std::size_t(std::popcount(net.quadAxes(i, j, k)));
            }
    return counts;
}

MeshData polygonise(const VolumeField& field, float t) {
    std::vector<float> g = blendField(field, t);
    Net net{field, g};
    MeshData mesh;
    mesh.source = "the volume at t = " + std::to_string(t);
    std::vector<std::uint32_t> vertexOf(field.sampleCount(), 0);
    for (std::uint32_t k = 0; k < field.nz; ++k)
        for (std::uint32_t j = 0; j < field.ny; ++j)
            for (std::uint32_t i = 0; i < field.nx; ++i) {
                if (!net.activeCell(i, j, k)) continue;
                float v[8];
                for (int c = 0; c < 8; ++c) v[c] = g[net.at(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1))];
                // The mean of the crossings on the cell's 12 edges (corner pairs that differ in one bit).
                glm::vec3 sum(0.0f);
                float count = 0;
                for (int c = 0; c < 8; ++c)
                    for (int bit = 1; bit < 8; bit <<= 1) {
                        int d = c | bit;
                        if (d == c || (v[c] < 0.0f) == (v[d] < 0.0f)) continue;
                        float s = v[c] / (v[c] - v[d]);
                        glm::vec3 pc(float(c & 1), float(c >> 1 & 1), float(c >> 2 & 1));
                        glm::vec3 pd(float(d & 1), float(d >> 1 & 1), float(d >> 2 & 1));
                        sum += pc + s * (pd - pc);
                        count += 1;
                    }
                glm::vec3 local = sum / count;
                // The gradient of the trilinear field at that point.
                glm::vec3 grad(0.0f);
                for (int c = 0; c < 8; ++c) {
                    glm::vec3 o(float(c & 1), float(c >> 1 & 1), float(c >> 2 & 1));
                    glm::vec3 w = o * local + (1.0f - o) * (1.0f - local); // per-axis weights
                    glm::vec3 dw = 2.0f * o - 1.0f;
                    grad += v[c] * glm::vec3(dw.x * w.y * w.z, w.x * dw.y * w.z, w.x * w.y * dw.z);
                }
                float length = glm::length(grad);
                vertexOf[net.at(i, j, k)] = std::uint32_t(mesh.positions.size());
                mesh.positions.push_back(field.origin + field.cell * (glm::vec3(float(i), float(j), float(k)) + local));
                mesh.normals.push_back(length > 0 ? grad / length : glm::vec3(0.0f, 0.0f, 1.0f));
            }
    for (std::uint32_t k = 0; k < field.nz; ++k)
        for (std::uint32_t j = 0; j < field.ny; ++j)
            for (std::uint32_t i = 0; i < field.nx; ++i) {
                unsigned axes = net.quadAxes(i, j, k);
                bool in = g[net.at(i, j, k)] < 0.0f;
                for (int axis = 0; axis < 3; ++axis) {
                    if (!(axes >> axis & 1)) continue;
                    int u = (axis + 1) % 3, v = (axis + 2) % 3;
                    // The four cells about the edge, counter-clockwise about +axis in the (u, v) plane.
                    std::uint32_t quad[4];
                    const int du[4] = {-1, 0, 0, -1}, dv[4] = {-1, -1, 0, 0};
                    for (int c = 0; c < 4; ++c) {
                        std::int64_t p[3] = {i, j, k};
                        p[u] += du[c];
                        p[v] += dv[c];
                        quad[c] = vertexOf[net.at(std::uint32_t(p[0]), std::uint32_t(p[1]), std::uint32_t(p[2]))];
                    }
                    // Outward is towards the positive side: +axis when the lower sample is inside.
                    if (!in) std::swap(quad[1], quad[3]);
                    mesh.triangles.insert(mesh.triangles.end(), {quad[0], quad[1], quad[2], quad[0], quad[2], quad[3]});
                }
            }
    return mesh;
}

} // namespace vkmorph
