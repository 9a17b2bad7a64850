#include "correspond/projection.h"

#include <algorithm>
#include <chrono>
#include <future>
#include <string_view>
#include <cmath>
#include <unordered_set>

#include "core/error.h"
#include "correspond/refine.h"
#include "correspond/sphere_param.h"
#include "correspond/triangle_bvh.h"
#include "correspond/two_ended_mesh.h"
#include "mesh/edge_key.h"

namespace vkmorph {

namespace {

// Appends `mesh`'s triangles, exact at end `exactEnd` and projected onto `other` at the other end. Only the
// vertices a triangle uses come along: loose vertices (the bunny has 1,113) have no surface to stay on.
void addPart(TwoEndedMesh& m, const MeshData& mesh, int exactEnd, const ProjectionTarget& other) {
    const int projected = 1 - exactEnd;
    std::vector<std::uint32_t> remap(mesh.vertexCount(), SurfaceHit::none);
    for (const std::uint32_t v : mesh.triangles) {
        if (remap[v] != SurfaceHit::none) continue;
        remap[v] = static_cast<std::uint32_t>(m.vertexCount());
        const SurfacePoint exact = vertexPoint(mesh, v);
        m.ends[exactEnd].push_back(exact);
        m.ends[projected].push_back(other.project(exact.position));
    }
    for (const std::uint32_t v : mesh.triangles) m.triangles.push_back(remap[v]);
    m.projectedEnd.insert(m.projectedEnd.end(), mesh.triangleCount(), static_cast<std::uint8_t>(projected));
}

// Removes the vertices no triangle uses any more (tearing can orphan a corner), keeping the others' order.
void dropUnused(TwoEndedMesh& m) {
    std::vector<std::uint32_t> remap(m.vertexCount(), SurfaceHit::none);
    for (const std::uint32_t v : m.triangles) remap[v] = 0;
    std::uint32_t next = 0;
    for (std::size_t v = 0; v < remap.size(); ++v) {
        if (remap[v] == SurfaceHit::none) continue;
        remap[v] = next;
        for (auto& end : m.ends) end[next] = end[v];
        if (!m.chart.empty()) m.chart[next] = m.chart[v], m.viaClosest[next] = m.viaClosest[v];
        ++next;
    }
    for (auto& end : m.ends) end.resize(next);
    if (!m.chart.empty()) m.chart.resize(next), m.viaClosest.resize(next);
    for (std::uint32_t& v : m.triangles) v = remap[v];
}

// The shared mesh's unique undirected edges, sorted: for wireframes.
std::vector<Edge> triangleEdges(const std::vector<std::uint32_t>& triangles) {
    std::vector<Edge> edges;
    edges.reserve(triangles.size());
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t u = triangles[t + k], v = triangles[t + (k + 1) % 3];
            if (u != v) edges.push_back({std::min(u, v), std::max(u, v)});
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
}

// One end of the result: the points at that end, with the attributes the end's own mesh has.
MeshData endMesh(const std::vector<SurfacePoint>& points, const MeshData& like, const TwoEndedMesh& m,
             const std::vector<Edge>& edges) {
    MeshData out;
    out.source = like.source;
    out.normalsFromFile = like.normalsFromFile;
    const bool uv = !like.texcoords.empty(), rgb = !like.colors.empty();
    out.positions.reserve(points.size());
    out.normals.reserve(points.size());
    for (const SurfacePoint& s : points) {
        out.positions.push_back(s.position);
        out.normals.push_back(s.normal);
        if (uv) out.texcoords.push_back(s.texcoord);
        if (rgb) out.colors.push_back(s.color);
    }
    out.triangles = m.triangles;
    out.edges = edges;
    return out;
}

std::string count(std::size_t n) {
    std::string digits = std::to_string(n), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

// One end's genus-0 surface on the sphere, as a map from the common sphere onto the end's input surface.
class SphereTarget final : public ChartTarget {
public:
    // `toOwn` takes a point of the common frame into the embedding's own.
    SphereTarget(const GenusZeroMesh& g, const SphereLocator& locator, const ProjectionTarget& real,
                 const glm::dmat3& toOwn = glm::dmat3(1.0))
        : g_(g), locator_(locator), real_(real), toOwn_(toOwn), onSurface_(g.mesh.vertexCount(), 0) {
        for (std::size_t t = 0; t < g.mesh.triangleCount(); ++t)
            if (!g.filled[t])
                for (int k = 0; k < 3; ++k) onSurface_[g.mesh.triangles[3 * t + k]] = 1;
    }
    SurfacePoint map(const glm::dvec3& c, bool* viaClosest) const override {
        const SphereLocator::Hit hit = locator_.locate(toOwn_ * c);
        const bool filled = g_.filled[hit.triangle] != 0;
        if (viaClosest) *viaClosest = filled;
        if (!filled) return interpolatePoint(g_.mesh, hit.triangle, glm::vec3(hit.barycentric));
        // In a filled hole, whose fan triangles join a rim edge to the hole's centre: the fill collapses radially
        // onto the rim, continuous everywhere but at the centre, so the hole opens as one round puncture there.
        const std::uint32_t* corner = &g_.mesh.triangles[3 * std::size_t(hit.triangle)];
        int off = -1, offCount = 0;
        for (int k = 0; k < 3; ++k)
            if (!onSurface_[corner[k]]) off = k, ++offCount;
        if (offCount == 1) {
            glm::dvec3 w = hit.barycentric;
            w[off] = 0.0;
            const double sum = w.x + w.y + w.z;
            w = sum > 1e-12 ? w / sum : glm::dvec3(off != 0, off != 1, off != 2) * 0.5;
            return interpolatePoint(g_.mesh, hit.triangle, glm::vec3(w));
        }
        // Otherwise (a fill triangle split inside): the input's surface nearest to the fill.
        return real_.project(interpolatePoint(g_.mesh, hit.triangle, glm::vec3(hit.barycentric)).position);
    }
    std::optional<SurfacePoint> rimVertex(const glm::dvec3& c) const override {
        const SphereLocator::Hit hit = locator_.locate(toOwn_ * c);
        if (!g_.filled[hit.triangle]) return std::nullopt;
        const std::uint32_t* corner = &g_.mesh.triangles[3 * std::size_t(hit.triangle)];
        int nearest = -1, offCount = 0;
        for (int k = 0; k < 3; ++k) {
            if (!onSurface_[corner[k]]) ++offCount;
            else if (nearest < 0 || hit.barycentric[k] > hit.barycentric[nearest]) nearest = k;
        }
        if (offCount != 1) return std::nullopt;
        return vertexPoint(g_.mesh, corner[nearest]);
    }
    // Where the map puts own direction s, without the fall-back (for the search below).
    glm::vec3 position(const glm::dvec3& s) const {
        const SphereLocator::Hit hit = locator_.locate(s);
        const std::uint32_t* c = &g_.mesh.triangles[3 * std::size_t(hit.triangle)];
        return float(hit.barycentric.x) * g_.mesh.positions[c[0]] + float(hit.barycentric.y) * g_.mesh.positions[c[1]] +
               float(hit.barycentric.z) * g_.mesh.positions[c[2]];
    }

private:
    const GenusZeroMesh& g_;
    const SphereLocator& locator_;
    const ProjectionTarget& real_;
    glm::dmat3 toOwn_;
    std::vector<std::uint8_t> onSurface_; // per vertex: used by a triangle of the input's surface
};

glm::dmat3 axisAngle(glm::dvec3 axis, double angle) {
    axis = glm::normalize(axis);
    const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
    const double x = axis.x, y = axis.y, z = axis.z;
    // Column-major: m[col][row].
    return glm::dmat3(t * x * x + c, t * x * y + s * z, t * x * z - s * y, t * x * y - s * z, t * y * y + c,
                      t * y * z + s * x, t * x * z + s * y, t * y * z - s * x, t * z * z + c);
}

// The rotation R (B's embedding into A's: common = R * own B) under which corresponding points are nearest: the
// mean squared distance between each sampled vertex of A and the point of B at the same place on the sphere, and
// the same from B, over rotations about `start` (coarse directions and angles, then finer about the best).
glm::dmat3 bestRotation(const glm::dmat3& start, const GenusZeroMesh& ga, const std::vector<glm::dvec3>& sa,
                        const SphereTarget& onA, const GenusZeroMesh& gb, const std::vector<glm::dvec3>& sb,
                        const SphereTarget& onB) {
    auto samples = [](const GenusZeroMesh& g, std::size_t count) {
        std::vector<std::uint32_t> out;
        const std::size_t n = g.mesh.vertexCount(), stride = std::max<std::size_t>(1, n / count);
        for (std::size_t v = 0; v < n; v += stride) out.push_back(static_cast<std::uint32_t>(v));
        return out;
    };
    const std::vector<std::uint32_t> va = samples(ga, 160), vb = samples(gb, 160);
    auto cost = [&](const glm::dmat3& r) {
        double sum = 0.0;
        const glm::dmat3 back = glm::transpose(r);
        for (const std::uint32_t v : va) {
            const glm::vec3 d = ga.mesh.positions[v] - onB.position(back * sa[v]);
            sum += glm::dot(d, d) / double(va.size());
        }
        for (const std::uint32_t v : vb) {
            const glm::vec3 d = gb.mesh.positions[v] - onA.position(r * sb[v]);
            sum += glm::dot(d, d) / double(vb.size());
        }
        return sum;
    };
    glm::dmat3 best = start;
    double bestCost = cost(start);
    // Axes on a Fibonacci sphere; angles in steps, then the steps shrink about the best.
    double step = M_PI / 3.0;
    for (int round = 0; round < 4; ++round, step *= 0.4) {
        const glm::dmat3 centre = best;
        const int axes = round == 0 ? 40 : 16, angles = round == 0 ? 5 : 2;
        for (int i = 0; i < axes; ++i) {
            const double z = 1.0 - (2.0 * i + 1.0) / axes, r = std::sqrt(std::max(0.0, 1.0 - z * z));
            const double phi = i * M_PI * (3.0 - std::sqrt(5.0));
            const glm::dvec3 axis(r * std::cos(phi), r * std::sin(phi), z);
            for (int k = 1; k <= angles; ++k) {
                const glm::dmat3 candidate = axisAngle(axis, step * k) * centre;
                const double c = cost(candidate);
                if (c < bestCost) bestCost = c, best = candidate;
            }
        }
    }
    return best;
}

// The area of the chord triangle of corners k[0..2] of an embedding (a rotation does not change it).
double chartArea(const std::vector<glm::dvec3>& sphere, const std::uint32_t* k) {
    return 0.5 * glm::length(glm::cross(sphere[k[1]] - sphere[k[0]], sphere[k[2]] - sphere[k[0]]));
}

// How unevenly the embedding spreads the surface over the sphere: the root of the area-weighted mean of the
// ratio of each triangle's share of the surface to its share of the sphere (1 for an area-preserving map).
double crowding(const GenusZeroMesh& g, const std::vector<glm::dvec3>& sphere) {
    const MeshData& m = g.mesh;
    std::vector<double> surface(m.triangleCount()), onSphere(m.triangleCount());
    double surfaceTotal = 0.0, sphereTotal = 0.0;
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const std::uint32_t* k = &m.triangles[3 * t];
        const glm::dvec3 p0 = m.positions[k[0]], p1 = m.positions[k[1]], p2 = m.positions[k[2]];
        surfaceTotal += surface[t] = 0.5 * glm::length(glm::cross(p1 - p0, p2 - p0));
        sphereTotal += onSphere[t] = chartArea(sphere, k);
    }
    double sum = 0.0;
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const double share = surface[t] / std::max(surfaceTotal, 1e-300);
        sum += share * share / std::max(onSphere[t] / std::max(sphereTotal, 1e-300), 1e-300);
    }
    return std::sqrt(sum);
}

// Appends the input surface's triangles of g (not its fills), exact at end `exactEnd`, mapped through the
// sphere (`sphere`, in the common frame) onto the other end. Returns, per triangle of g, its index in m (none for a
// fill).
std::vector<std::uint32_t> addSpherePart(TwoEndedMesh& m, const GenusZeroMesh& g, const std::vector<glm::dvec3>& sphere,
                                         int exactEnd, const ChartTarget& other) {
    const int projected = 1 - exactEnd;
    std::vector<std::uint32_t> remap(g.mesh.vertexCount(), SurfaceHit::none);
    std::vector<std::uint32_t> triangleIndex(g.mesh.triangleCount(), SurfaceHit::none);
    auto next = static_cast<std::uint32_t>(m.triangles.size() / 3);
    for (std::size_t t = 0; t < g.mesh.triangleCount(); ++t) {
        if (g.filled[t]) continue;
        triangleIndex[t] = next++;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = g.mesh.triangles[3 * t + k];
            if (remap[v] == SurfaceHit::none) {
                remap[v] = static_cast<std::uint32_t>(m.vertexCount());
                bool viaClosest = false;
                m.ends[exactEnd].push_back(vertexPoint(g.mesh, v));
                m.ends[projected].push_back(other.map(sphere[v], &viaClosest));
                m.chart.push_back(sphere[v]);
                m.viaClosest.push_back(viaClosest);
            }
            m.triangles.push_back(remap[v]);
        }
    }
    m.projectedEnd.resize(m.triangles.size() / 3, static_cast<std::uint8_t>(projected));
    return triangleIndex;
}

// The points of g's input surface (not its fills) that a mesh drawn at end `end` must pass near: every vertex,
// and points along every edge at most `spacing` apart (creases, thin parts), each with its place on the sphere in
// the common frame (`sphere`, linear along the chord as the map is). Their triangles are left to the caller.
ChartSamples surfaceSamples(const GenusZeroMesh& g, const std::vector<glm::dvec3>& sphere, int end, float spacing) {
    ChartSamples out;
    out.end = end;
    const MeshData& mesh = g.mesh;
    std::vector<std::uint8_t> seen(mesh.vertexCount(), 0);
    std::unordered_set<std::uint64_t> edges;
    auto pieces = [&](float length) { // so that none is longer than the spacing, up to 64
        return spacing > 0.0f && std::isfinite(length) ? static_cast<int>(std::clamp(std::ceil(length / spacing), 1.0f, 64.0f))
                                                       : 1;
    };
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        if (g.filled[t]) continue;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t u = mesh.triangles[3 * t + k], v = mesh.triangles[3 * t + (k + 1) % 3];
            if (!seen[u]) {
                seen[u] = 1;
                out.chart.push_back(sphere[u]);
                out.position.push_back(mesh.positions[u]);
            }
            if (!edges.insert(edgeKey(u, v)).second) continue;
            const int n = pieces(glm::length(mesh.positions[u] - mesh.positions[v]));
            for (int i = 1; i < n; ++i) {
                const float f = float(i) / float(n);
                out.chart.push_back((1.0 - f) * sphere[u] + double(f) * sphere[v]);
                out.position.push_back((1.0f - f) * mesh.positions[u] + f * mesh.positions[v]);
            }
        }
    }
    return out;
}

} // namespace

std::optional<MorphTopology> buildSphereMorph(const MeshData& a, const MeshData& b, const ProjectionOptions& options,
                                              std::string* whyNot) {
    const auto started = std::chrono::steady_clock::now();
    auto refuse = [&](const MeshData& mesh, const std::string& why) -> std::optional<MorphTopology> {
        if (whyNot) {
            const auto slash = mesh.source.find_last_of('/');
            *whyNot = (slash == std::string::npos ? mesh.source : mesh.source.substr(slash + 1)) + ": " + why;
        }
        return std::nullopt;
    };
    // The stages and their usual shares of the build (estimates: the embeddings and the refinement dominate).
    auto reached = [&options](std::string_view what, double done) {
        if (options.stage) options.stage(what, done);
    };
    // The two meshes are made genus 0, embedded and indexed each on a thread of its own (they share nothing); the
    // stages are told, and refusals found, in the order of doing one after the other.
    struct Side {
        std::optional<GenusZeroMesh> g;
        std::optional<SphereEmbedding> e;
        std::optional<SphereLocator> locator;
        std::optional<TriangleBvh> bvh;
        std::string why;
    };
    auto embed = [](const MeshData& mesh, Side& side) {
        side.e = embedOnSphere(*side.g, &side.why);
        if (!side.e) return;
        side.locator.emplace(side.g->mesh.triangles, side.e->points);
        side.bvh.emplace(mesh.positions, mesh.triangles);
    };
    std::promise<bool> endGenusZero; // whether the end mesh could be made genus 0
    std::future<bool> endIsGenusZero = endGenusZero.get_future();
    std::future<Side> endSide = std::async(std::launch::async, [&b, &endGenusZero, &embed] {
        Side side;
        try {
            side.g = makeGenusZero(b, &side.why);
        } catch (...) {
            endGenusZero.set_exception(std::current_exception());
            throw;
        }
        endGenusZero.set_value(side.g.has_value());
        if (side.g) embed(b, side);
        return side;
    });
    Side sideA;
    sideA.g = makeGenusZero(a, &sideA.why);
    if (!sideA.g) return refuse(a, sideA.why);
    if (!endIsGenusZero.get()) return refuse(b, endSide.get().why);
    reached("sphere map: embedding the start mesh", 0.05);
    embed(a, sideA);
    if (!sideA.e) return refuse(a, sideA.why);
    reached("sphere map: embedding the end mesh", 0.25);
    Side sideB = endSide.get();
    if (!sideB.e) return refuse(b, sideB.why);
    reached("sphere map: aligning the embeddings", 0.45);
    std::optional<GenusZeroMesh>& ga = sideA.g;
    std::optional<GenusZeroMesh>& gb = sideB.g;
    std::optional<SphereEmbedding>& ea = sideA.e;
    std::optional<SphereEmbedding>& eb = sideB.e;
    const SphereLocator &locateA = *sideA.locator, &locateB = *sideB.locator;
    const TriangleBvh &bvhA = *sideA.bvh, &bvhB = *sideB.bvh;
    const ProjectionTarget targets[2] = {{a, bvhA}, {b, bvhB}};
    const SphereTarget ownA(*ga, locateA, targets[0]), ownB(*gb, locateB, targets[1]);
    const glm::dmat3 rotation = bestRotation(alignEmbeddings(*ga, ea->points, *gb, eb->points), *ga, ea->points,
                                             ownA, *gb, eb->points, ownB);
    for (glm::dvec3& s : eb->points) s = rotation * s; // B's part's parameters, in the common frame (A's)
    const SphereTarget mapA(*ga, locateA, targets[0]), mapB(*gb, locateB, targets[1], glm::transpose(rotation));
    // One surface: the triangles of one mesh, the base, refined until they carry the other one too. The base is a
    // mesh without filled holes (its fills would be surface that neither end has; two meshes with holes keep both
    // layers). Of two, the one whose embedding crowds its surface most (thin parts squeezed into small parts of
    // the sphere): its triangles are already small where its surface is crowded, whereas the other's would have
    // to be split until they are as small there (a shaft crowded into a few triangles of the other mesh takes
    // many passes and many triangles to carry; see docs/morphing.md).
    const GenusZeroMesh* const genusZero[2] = {&*ga, &*gb};
    const std::vector<glm::dvec3>* const embedding[2] = {&ea->points, &eb->points};
    double crowded[2] = {-1.0, -1.0};
    for (int c = 0; c < 2; ++c)
        if (genusZero[c]->holesFilled == 0 && (options.sphereBase < 0 || options.sphereBase == c))
            crowded[c] = crowding(*genusZero[c], *embedding[c]);
    const int base = crowded[0] < 0.0 && crowded[1] < 0.0 ? -1 : crowded[1] > crowded[0] ? 1 : 0;
    TwoEndedMesh m;
    std::optional<ChartSamples> samples;
    if (base < 0) {
        addSpherePart(m, *ga, ea->points, 0, mapB);
        addSpherePart(m, *gb, eb->points, 1, mapA);
    } else {
        const std::vector<std::uint32_t> triangleIndex =
            addSpherePart(m, *genusZero[base], *embedding[base], base, base == 0 ? mapB : mapA);
        // The other mesh's points, each in the base triangle that holds its place on the sphere.
        const int other = 1 - base;
        // Along its edges at half the refinement's spacing: a point of them is then within the tolerance and a
        // quarter of the spacing (0.3 % of the diagonal) of the surface drawn, the distance being 1-Lipschitz.
        samples = surfaceSamples(*genusZero[other], *embedding[other], other,
                                 static_cast<float>(0.5 * options.spacing * computeBounds(other == 0 ? a : b).diagonal()));
        const SphereLocator& locator = base == 0 ? locateA : locateB;
        const glm::dmat3 toOwn = base == 0 ? glm::dmat3(1.0) : glm::transpose(rotation); // common frame -> own
        samples->triangle.resize(samples->chart.size());
        for (std::size_t i = 0; i < samples->chart.size(); ++i)
            samples->triangle[i] = triangleIndex[locator.locate(toOwn * samples->chart[i]).triangle];
    }

    // One surface is bounded from both sides by two checks (its chords near the surface, the other mesh's points
    // near it), whose errors add where its chords dip under a crease: a little tighter than for two layers, so that
    // both distances stay within 0.37 % (0.17 % + 0.34 % / sqrt(3)) of the diagonal.
    reached("sphere map: refining", 0.55);
    const double tighter = base < 0 ? 1.0 : 0.85;
    RefineLimits limits;
    limits.tolerance[0] = static_cast<float>(tighter * options.tolerance * computeBounds(a).diagonal());
    limits.tolerance[1] = static_cast<float>(tighter * options.tolerance * computeBounds(b).diagonal());
    limits.spacing[0] = static_cast<float>(tighter * options.spacing * computeBounds(a).diagonal());
    limits.spacing[1] = static_cast<float>(tighter * options.spacing * computeBounds(b).diagonal());
    limits.maxStretch = static_cast<float>(options.maxStretch);
    // The map stretches some parts a lot (the bunny's ears grow from a small part of spot), and splitting mends
    // every edge of a continuous map eventually: more passes than for the projection; for one surface more again,
    // since it must carry the other mesh's detail where the map crowds it into a small part of the drawn one (a
    // pass only looks at the triangles the last one made, so the late passes cost little).
    limits.maxPasses = options.maxPasses + (base < 0 ? 6 : 30);
    limits.maxVertices = options.maxVertices;
    const ChartTarget* charts[2] = {&mapA, &mapB};
    const RefineReport report = refine(m, targets, limits, charts, samples ? &*samples : nullptr);
    dropUnused(m);
    MorphTopology out;
    const std::vector<Edge> edges = triangleEdges(m.triangles);
    out.start = endMesh(m.ends[0], a, m, edges);
    out.end = endMesh(m.ends[1], b, m, edges);
    auto repairs = [](const GenusZeroMesh& g) {
        std::string r;
        if (g.holesFilled > 0) r += ", " + count(g.holesFilled) + (g.holesFilled == 1 ? " hole" : " holes") + " closed";
        if (g.pinchesSplit > 0) r += ", " + count(g.pinchesSplit) + " pinched vertex split";
        return r;
    };
    out.method = CorrespondenceMethod::Sphere;
    out.tornEdges = report.tornEdges;
    out.edgesLeftOff = report.leftOff;
    out.description = "sphere map (both on one sphere, continuous): " +
                      (base < 0 ? count(a.triangleCount()) + " triangles of the start and " + count(b.triangleCount()) +
                                      " of the end, each mapped through the sphere onto the other"
                                : std::string("one surface, the ") + (base == 0 ? "start's " : "end's ") +
                                      count((base == 0 ? a : b).triangleCount()) +
                                      " triangles mapped through the sphere onto the " + (base == 0 ? "end" : "start") +
                                      " and refined to carry it") +
                      repairs(*ga) + repairs(*gb) +
                 ", refined to " + count(m.vertexCount()) + " vertices and " + count(m.triangles.size() / 3) +
                 " triangles in " + std::to_string(report.passes) + " passes";
    if (report.tornEdges > 0)
        out.description += ", " + count(report.tornEdges) + " edges torn where the map falls into a hole";
    if (report.limited > 0) out.description += " (" + count(report.limited) + " of them at the refinement limit)";
    if (report.leftOff > 0) out.description += ", " + count(report.leftOff) + " edges left off the surface at the limit";
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return out;
}

MorphTopology buildProjection(const MeshData& a, const MeshData& b, const ProjectionOptions& options) {
    const auto started = std::chrono::steady_clock::now();
    for (const MeshData* mesh : {&a, &b})
        if (mesh->triangles.empty())
            throw inputError(mesh->source, 0,
                             "has no faces: morphing between meshes of different topology needs triangles on both");

    const TriangleBvh bvhA(a.positions, a.triangles), bvhB(b.positions, b.triangles);
    const ProjectionTarget targets[2] = {{a, bvhA}, {b, bvhB}};
    TwoEndedMesh m;
    addPart(m, a, 0, targets[1]);
    if (options.twoWay) addPart(m, b, 1, targets[0]);

    RefineLimits limits;
    limits.tolerance[0] = static_cast<float>(options.tolerance * computeBounds(a).diagonal());
    limits.tolerance[1] = static_cast<float>(options.tolerance * computeBounds(b).diagonal());
    limits.spacing[0] = static_cast<float>(options.spacing * computeBounds(a).diagonal());
    limits.spacing[1] = static_cast<float>(options.spacing * computeBounds(b).diagonal());
    limits.maxStretch = static_cast<float>(options.maxStretch);
    limits.maxPasses = options.maxPasses;
    limits.maxVertices = options.maxVertices;
    const RefineReport report = refine(m, targets, limits);
    dropUnused(m);

    MorphTopology out;
    const std::vector<Edge> edges = triangleEdges(m.triangles);
    out.start = endMesh(m.ends[0], a, m, edges);
    out.end = endMesh(m.ends[1], b, m, edges);
    out.method = options.twoWay ? CorrespondenceMethod::TwoWay : CorrespondenceMethod::Project;
    out.tornEdges = report.tornEdges;
    out.description = std::string(options.twoWay ? "two-way closest-point projection: " : "closest-point projection: ") +
                 count(a.triangleCount()) + " triangles of the start onto the end" +
                 (options.twoWay ? ", " + count(b.triangleCount()) + " of the end onto the start" : std::string()) +
                 ", refined to " + count(m.vertexCount()) + " vertices and " + count(m.triangles.size() / 3) +
                 " triangles in " + std::to_string(report.passes) + " passes";
    if (report.tornEdges > 0)
        out.description += ", " + count(report.tornEdges) + " edges torn where the projection jumps";
    if (report.limited > 0) out.description += " (" + count(report.limited) + " of them at the refinement limit)";
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return out;
}

} // namespace vkmorph
