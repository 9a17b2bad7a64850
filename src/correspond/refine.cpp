#include "correspond/refine.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include <glm/geometric.hpp>
#include "mesh/edge_key.h"

namespace vkmorph {

namespace {

constexpr std::uint32_t noVertex = 0xffffffffu;

float distance(const glm::vec3& x, const glm::vec3& y) { return glm::length(x - y); }

struct Split {
    std::uint32_t u, v;
    std::uint8_t projectedEnd;
};

// The vertex placed on edge (u, v) of a triangle projected at end e.
void addMidpoint(TwoEndedMesh& m, const Split& s, const ProjectionTarget& target, const ChartTarget* chart) {
    const int e = s.projectedEnd, x = 1 - e;
    const SurfacePoint exact = midpoint(m.ends[x][s.u], m.ends[x][s.v]);
    if (chart != nullptr) {
        const glm::dvec3 c = 0.5 * (m.chart[s.u] + m.chart[s.v]);
        bool viaClosest = false;
        const SurfacePoint mapped = chart->map(c, &viaClosest);
        m.ends[x].push_back(exact);
        m.ends[e].push_back(mapped);
        m.chart.push_back(c);
        m.viaClosest.push_back(viaClosest);
        return;
    }
    const glm::vec3 pu = m.ends[e][s.u].position, pv = m.ends[e][s.v].position;
    const SurfacePoint natural = target.project(exact.position);
    const SurfacePoint walked = target.project(0.5f * (pu + pv));
    // The natural choice keeps the correspondence closest-point. Where it lands far from the surface point under
    // the chord's middle, the projection jumps somewhere in this edge, and the walked point keeps the edge's image
    // a path along the surface.
    const bool jumps = distance(natural.position, walked.position) > 0.5f * distance(pu, pv);
    m.ends[x].push_back(exact);
    m.ends[e].push_back(jumps ? walked : natural);
}

// Replaces triangle (c0, c1, c2) by its pieces given the new vertices on its edges (mid[k] on edge c_k c_{k+1},
// noVertex where unsplit), keeping the winding. Returns how many triangles it appended.
int splitTriangle(const TwoEndedMesh& m, std::array<std::uint32_t, 3> c, std::array<std::uint32_t, 3> mid, int end,
                  std::vector<std::uint32_t>& out) {
    const int count = (mid[0] != noVertex) + (mid[1] != noVertex) + (mid[2] != noVertex);
    auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t d) { out.insert(out.end(), {a, b, d}); };
    // Rotate so that the pattern starts at edge 0: for one split, edge 0 is split; for two, edge 2 is not.
    auto rotate = [&] {
        c = {c[1], c[2], c[0]};
        mid = {mid[1], mid[2], mid[0]};
    };
    switch (count) {
    case 0:
        emit(c[0], c[1], c[2]);
        return 1;
    case 1:
        while (mid[0] == noVertex) rotate();
        emit(c[0], mid[0], c[2]);
        emit(mid[0], c[1], c[2]);
        return 2;
    case 2: {
        while (mid[2] != noVertex) rotate();
        emit(mid[0], c[1], mid[1]);
        // The remaining quad c0 mid0 mid1 c2: cut along its shorter diagonal at the projected end, where shape matters.
        const auto& p = m.ends[end];
        if (distance(p[c[0]].position, p[mid[1]].position) <= distance(p[mid[0]].position, p[c[2]].position)) {
            emit(c[0], mid[0], mid[1]);
            emit(c[0], mid[1], c[2]);
        } else {
            emit(c[0], mid[0], c[2]);
            emit(mid[0], mid[1], c[2]);
        }
        return 3;
    }
    default:
        emit(c[0], mid[0], mid[2]);
        emit(mid[0], c[1], mid[1]);
        emit(mid[2], mid[1], c[2]);
        emit(mid[0], mid[1], mid[2]);
        return 4;
    }
}

// Samples per side so that none is longer than `spacing`, capped so that one huge triangle cannot stall a pass
// (what the cap leaves unchecked in a pass, its pieces get in the next, if it is split for another reason).
int segments(float length, float spacing) {
    if (!(spacing > 0.0f) || !std::isfinite(length)) return 1; // a surface of no size: the corners are all of it
    return static_cast<int>(std::clamp(std::ceil(length / spacing), 1.0f, 256.0f));
}

// The edges of the `dirty` triangles that are off the surface at their projected end, in the order met (so that
// the vertex numbering is deterministic). Each triangle is sampled on a barycentric grid of spacing at most
// limits.spacing: an edge is flagged when one of its points is farther than the tolerance from the surface, and
// the longest edge when an interior point is. When no point is, the distance being 1-Lipschitz, no point of the
// triangle is farther than tolerance + spacing / sqrt(3). The corners lie on the surface and are not sampled.
std::vector<Split> offSurfaceEdges(const TwoEndedMesh& m, const ProjectionTarget (&targets)[2],
                                   const RefineLimits& limits, const std::vector<std::uint32_t>& dirty) {
    std::unordered_set<std::uint64_t> checked, flagged;
    std::vector<Split> out;
    auto flag = [&](std::uint32_t u, std::uint32_t v, std::uint8_t end) {
        if (flagged.insert(edgeKey(u, v)).second) out.push_back({u, v, end});
    };
    for (const std::uint32_t t : dirty) {
        const std::uint8_t e = m.projectedEnd[t];
        const auto& p = m.ends[e];
        const TriangleBvh& bvh = targets[e].bvh;
        const float tol = limits.tolerance[e], spacing = limits.spacing[e];
        const std::uint32_t c[3] = {m.triangles[3 * std::size_t(t)], m.triangles[3 * std::size_t(t) + 1],
                                    m.triangles[3 * std::size_t(t) + 2]};
        const glm::vec3 corner[3] = {p[c[0]].position, p[c[1]].position, p[c[2]].position};
        int longest = 0;
        float longestLength = -1.0f;
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 a = corner[k], b = corner[(k + 1) % 3];
            const float length = distance(a, b);
            if (length > longestLength) longestLength = length, longest = k;
            if (!checked.insert(edgeKey(c[k], c[(k + 1) % 3])).second) continue;
            const int n = segments(length, spacing);
            for (int i = 1; i < n; ++i)
                if (!bvh.anyWithin(a + (float(i) / float(n)) * (b - a), tol)) {
                    flag(c[k], c[(k + 1) % 3], e);
                    break;
                }
        }
        const int n = segments(longestLength, spacing);
        bool off = false;
        for (int i = 1; i < n && !off; ++i)
            for (int j = 1; i + j < n && !off; ++j) {
                const float u = float(i) / float(n), v = float(j) / float(n);
                off = !bvh.anyWithin(corner[0] + u * (corner[1] - corner[0]) + v * (corner[2] - corner[0]), tol);
            }
        if (off) flag(c[longest], c[(longest + 1) % 3], e);
    }
    return out;
}

double det3(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) { return glm::dot(a, glm::cross(b, c)); }

// The weights of chart point d in the chart triangle of t: the central projection of d onto the triangle's plane,
// clamped to the triangle (a sample on an edge may round to just outside).
glm::dvec3 chartWeights(const TwoEndedMesh& m, std::uint32_t t, const glm::dvec3& d) {
    const glm::dvec3 &a = m.chart[m.triangles[3 * std::size_t(t)]], &b = m.chart[m.triangles[3 * std::size_t(t) + 1]],
                     &c = m.chart[m.triangles[3 * std::size_t(t) + 2]];
    const glm::dvec3 w = glm::max(glm::dvec3(det3(d, b, c), det3(d, c, a), det3(d, a, b)), glm::dvec3(0.0));
    const double sum = w.x + w.y + w.z;
    return sum > 0.0 ? w / sum : glm::dvec3(1.0 / 3.0);
}

// Flags the longest edge (at the projected end) that is not torn of every dirty triangle that holds a sample
// farther than the tolerance from the triangle's point at the sample's place in the chart.
void flagSamples(const TwoEndedMesh& m, const RefineLimits& limits, const ChartSamples& samples,
                 const std::vector<std::uint8_t>& isDirty, const std::unordered_set<std::uint64_t>& torn,
                 std::unordered_set<std::uint64_t>& flagged, std::vector<Split>& out) {
    const int e = samples.end;
    const auto& p = m.ends[e];
    for (std::size_t i = 0; i < samples.triangle.size(); ++i) {
        const std::uint32_t t = samples.triangle[i];
        if (t == noVertex || !isDirty[t] || m.projectedEnd[t] != e) continue;
        const std::uint32_t* c = &m.triangles[3 * std::size_t(t)];
        const glm::dvec3 w = chartWeights(m, t, samples.chart[i]);
        const glm::vec3 at = float(w.x) * p[c[0]].position + float(w.y) * p[c[1]].position + float(w.z) * p[c[2]].position;
        if (!(distance(at, samples.position[i]) > limits.tolerance[e])) continue;
        int longest = -1;
        float longestLength = -1.0f;
        for (int k = 0; k < 3; ++k) {
            const float length = distance(p[c[k]].position, p[c[(k + 1) % 3]].position);
            if (length > longestLength && torn.count(edgeKey(c[k], c[(k + 1) % 3])) == 0)
                longestLength = length, longest = k;
        }
        if (longest < 0) continue;
        const std::uint32_t u = c[longest], v = c[(longest + 1) % 3];
        if (flagged.insert(edgeKey(u, v)).second) out.push_back({u, v, static_cast<std::uint8_t>(e)});
    }
}

// How much longer the edge is at its projected end than at its exact end; infinite for an edge of no length.
float stretch(const TwoEndedMesh& m, const Split& s) {
    const int e = s.projectedEnd;
    const float exact = distance(m.ends[1 - e][s.u].position, m.ends[1 - e][s.v].position);
    const float projected = distance(m.ends[e][s.u].position, m.ends[e][s.v].position);
    return exact > 0.0f ? projected / exact : std::numeric_limits<float>::infinity();
}

// Detaches, at the projected end, every triangle with a torn edge from the neighbour across it: the triangle keeps
// two corners joined by an edge that is not torn (the shorter, if two are not) and gets a private copy of the
// third, which at the exact end sits where the shared corner does (so nothing shows there) and at the projected
// end on the surface beside the kept edge's middle. With every side torn, it keeps one corner and collapses onto
// it. Either way the triangle lies on the surface at both ends. Returns how many triangles it detached.
std::size_t tear(TwoEndedMesh& m, const ProjectionTarget (&targets)[2], const std::unordered_set<std::uint64_t>& torn) {
    std::size_t detached = 0;
    const std::size_t triangleCount = m.triangles.size() / 3;
    for (std::size_t t = 0; t < triangleCount; ++t) {
        std::uint32_t* c = &m.triangles[3 * t];
        bool isTorn[3], any = false;
        for (int k = 0; k < 3; ++k) any |= isTorn[k] = torn.count(edgeKey(c[k], c[(k + 1) % 3])) > 0;
        if (!any) continue;
        ++detached;
        const int e = m.projectedEnd[t], x = 1 - e;
        int keep = -1; // the kept edge: corners keep, keep + 1
        for (int k = 0; k < 3; ++k) {
            if (isTorn[k]) continue;
            if (keep < 0 || distance(m.ends[e][c[k]].position, m.ends[e][c[(k + 1) % 3]].position) <
                                distance(m.ends[e][c[keep]].position, m.ends[e][c[(keep + 1) % 3]].position))
                keep = k;
        }
        auto detach = [&](int k, const SurfacePoint& at) {
            const auto copy = static_cast<std::uint32_t>(m.vertexCount());
            const SurfacePoint same = m.ends[x][c[k]]; // a copy: push_back may move the vector
            m.ends[x].push_back(same);
            m.ends[e].push_back(at);
            if (!m.chart.empty()) {
                const glm::dvec3 chart = m.chart[c[k]];
                m.chart.push_back(chart);
                m.viaClosest.push_back(1);
            }
            c[k] = copy;
        };
        if (keep >= 0) {
            const SurfacePoint beside = targets[e].project(
                0.5f * (m.ends[e][c[keep]].position + m.ends[e][c[(keep + 1) % 3]].position));
            detach((keep + 2) % 3, beside);
        } else {
            const SurfacePoint anchor = m.ends[e][c[0]];
            detach(1, anchor);
            detach(2, anchor);
        }
    }
    return detached;
}

// Through a chart, where the map jumps only at the centre of a filled hole: the triangles beside a torn edge (a
// small disc about that centre, the edges being short in the chart) are removed, and the rim of each disc is drawn
// together at the exact end onto one point, the mean of its corners there (the disc is small: so the surface
// there is closed and barely moved), so that the hole opens as one puncture from that point. Returns how many
// triangles it removed.
std::size_t puncture(TwoEndedMesh& m, const std::unordered_set<std::uint64_t>& torn,
                     const ChartTarget* const (&charts)[2]) {
    const std::size_t triangleCount = m.triangles.size() / 3;
    std::vector<std::uint8_t> drop(triangleCount, 0);
    std::size_t dropped = 0;
    for (std::size_t t = 0; t < triangleCount; ++t) {
        const std::uint32_t* c = &m.triangles[3 * t];
        for (int k = 0; k < 3 && !drop[t]; ++k) drop[t] = torn.count(edgeKey(c[k], c[(k + 1) % 3])) > 0;
        dropped += drop[t];
    }
    if (dropped == 0) return 0;
    // The discs: the removed triangles' corners, joined through the triangles.
    std::vector<std::uint32_t> parent(m.vertexCount());
    for (std::uint32_t v = 0; v < parent.size(); ++v) parent[v] = v;
    auto find = [&](std::uint32_t v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    };
    std::vector<std::uint8_t> kept(m.vertexCount(), 0), removed(m.vertexCount(), 0), exactEnd(m.vertexCount(), 0);
    for (std::size_t t = 0; t < triangleCount; ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = m.triangles[3 * t + k];
            (drop[t] ? removed : kept)[v] = 1;
            if (drop[t]) exactEnd[v] = static_cast<std::uint8_t>(1 - m.projectedEnd[t]);
            if (drop[t]) parent[find(v)] = find(m.triangles[3 * t + (k + 1) % 3]);
        }
    // Each rim (corners of both kept and removed triangles) onto the mean of its points at the exact end.
    std::unordered_map<std::uint32_t, std::pair<glm::dvec3, double>> centre;
    for (std::uint32_t v = 0; v < m.vertexCount(); ++v)
        if (kept[v] && removed[v]) {
            auto& [sum, n] = centre[find(v)];
            sum += glm::dvec3(m.ends[exactEnd[v]][v].position);
            n += 1.0;
        }
    for (std::uint32_t v = 0; v < m.vertexCount(); ++v)
        if (kept[v] && removed[v]) {
            const auto& [sum, n] = centre.at(find(v));
            m.ends[exactEnd[v]][v].position = glm::vec3(sum / n);
            // At the projected end, onto the hole rim's nearest vertex: rim points that would lie on one edge of
            // the hole's rim become one point at both ends, so the puncture's rim has no more edges than the
            // hole's (they weld: the exact end has them at one point already).
            if (const ChartTarget* chart = charts[1 - exactEnd[v]])
                if (const std::optional<SurfacePoint> rim = chart->rimVertex(m.chart[v]))
                    m.ends[1 - exactEnd[v]][v] = *rim;
        }
    std::vector<std::uint32_t> triangles;
    std::vector<std::uint8_t> projectedEnd;
    for (std::size_t t = 0; t < triangleCount; ++t) {
        if (drop[t]) continue;
        triangles.insert(triangles.end(), m.triangles.begin() + 3 * std::ptrdiff_t(t), m.triangles.begin() + 3 * std::ptrdiff_t(t + 1));
        projectedEnd.push_back(m.projectedEnd[t]);
    }
    m.triangles = std::move(triangles);
    m.projectedEnd = std::move(projectedEnd);
    return dropped;
}

} // namespace

RefineReport refine(TwoEndedMesh& m, const ProjectionTarget (&targets)[2], const RefineLimits& limits,
                    const ChartTarget* const (&charts)[2], ChartSamples* samples) {
    RefineReport report;
    if (m.chart.empty()) samples = nullptr;
    std::vector<std::uint32_t> dirty(m.triangles.size() / 3);
    for (std::uint32_t t = 0; t < dirty.size(); ++t) dirty[t] = t;
    std::unordered_set<std::uint64_t> torn;

    for (int pass = 0; !dirty.empty(); ++pass) {
        // 1. Which edges to split, and which to tear: those stretched like a jump, and all that are left when a
        // limit stops the refinement.
        std::vector<Split> splits, off = offSurfaceEdges(m, targets, limits, dirty);
        if (samples != nullptr) {
            std::unordered_set<std::uint64_t> flagged;
            for (const Split& s : off) flagged.insert(edgeKey(s.u, s.v));
            std::vector<std::uint8_t> isDirty(m.triangles.size() / 3, 0);
            for (const std::uint32_t t : dirty) isDirty[t] = 1;
            flagSamples(m, limits, *samples, isDirty, torn, flagged, off);
        }
        for (const Split& s : off) {
            if (torn.count(edgeKey(s.u, s.v)) > 0) continue;
            // Through a chart, the map jumps only inside a filled hole (at its centre), so only an edge with both
            // ends there may be torn; one that crosses the hole's rim is split, the map being continuous there.
            // And there only where it is already short in the chart: the jump is at one point, and wherever else
            // the edge crosses the fill, splitting it mends it.
            const bool mayJump = charts[s.projectedEnd] == nullptr ||
                                 (m.viaClosest[s.u] && m.viaClosest[s.v] &&
                                  glm::length(m.chart[s.u] - m.chart[s.v]) < limits.chartJump);
            if (mayJump && stretch(m, s) > limits.maxStretch) torn.insert(edgeKey(s.u, s.v));
            else splits.push_back(s);
        }
        if (splits.empty()) break;
        if (pass == limits.maxPasses || m.vertexCount() + splits.size() > limits.maxVertices) {
            // Through a chart, only an edge that may jump is torn; the others stay whole, a little off.
            for (const Split& s : splits) {
                if (charts[s.projectedEnd] == nullptr || (m.viaClosest[s.u] && m.viaClosest[s.v])) {
                    torn.insert(edgeKey(s.u, s.v));
                    ++report.limited;
                } else {
                    ++report.leftOff;
                }
            }
            break;
        }

        // 2. Place the new vertices.
        std::unordered_map<std::uint64_t, std::uint32_t> newVertex;
        for (const Split& s : splits) {
            newVertex[edgeKey(s.u, s.v)] = static_cast<std::uint32_t>(m.vertexCount());
            addMidpoint(m, s, targets[s.projectedEnd], charts[s.projectedEnd]);
        }
        report.splits += splits.size();
        ++report.passes;

        // 3. Re-split every triangle that has a new vertex on an edge; its pieces are what the next pass examines.
        std::vector<std::uint32_t> triangles;
        std::vector<std::uint8_t> projectedEnd;
        triangles.reserve(m.triangles.size() + 9 * splits.size());
        dirty.clear();
        std::vector<std::uint32_t> firstPiece(m.triangles.size() / 3 + 1);
        for (std::size_t t = 0; t < m.triangles.size() / 3; ++t) {
            const std::array<std::uint32_t, 3> c = {m.triangles[3 * t], m.triangles[3 * t + 1], m.triangles[3 * t + 2]};
            std::array<std::uint32_t, 3> mid;
            bool any = false;
            for (int k = 0; k < 3; ++k) {
                const auto it = newVertex.find(edgeKey(c[k], c[(k + 1) % 3]));
                mid[k] = it == newVertex.end() ? noVertex : it->second;
                any |= mid[k] != noVertex;
            }
            const auto first = static_cast<std::uint32_t>(triangles.size() / 3);
            firstPiece[t] = first;
            const int pieces = splitTriangle(m, c, mid, m.projectedEnd[t], triangles);
            projectedEnd.insert(projectedEnd.end(), pieces, m.projectedEnd[t]);
            if (any)
                for (int k = 0; k < pieces; ++k) dirty.push_back(first + k);
        }
        firstPiece.back() = static_cast<std::uint32_t>(triangles.size() / 3);
        m.triangles = std::move(triangles);
        m.projectedEnd = std::move(projectedEnd);
        // Each sample moves to the piece of its triangle that holds it (the one it is deepest inside).
        if (samples != nullptr)
            for (std::size_t i = 0; i < samples->triangle.size(); ++i) {
                const std::uint32_t t = samples->triangle[i];
                if (t == noVertex || firstPiece[t + 1] - firstPiece[t] == 1) {
                    if (t != noVertex) samples->triangle[i] = firstPiece[t];
                    continue;
                }
                double deepest = -1.0;
                for (std::uint32_t piece = firstPiece[t]; piece < firstPiece[t + 1]; ++piece) {
                    const std::uint32_t* c = &m.triangles[3 * std::size_t(piece)];
                    const glm::dvec3 &a = m.chart[c[0]], &b = m.chart[c[1]], &d = m.chart[c[2]], &x = samples->chart[i];
                    const glm::dvec3 w(det3(x, b, d), det3(x, d, a), det3(x, a, b));
                    const double sum = w.x + w.y + w.z, least = sum > 0.0 ? std::min({w.x, w.y, w.z}) / sum : -2.0;
                    if (least > deepest) deepest = least, samples->triangle[i] = piece;
                }
            }
    }
    report.tornEdges = torn.size();
    report.detachedTriangles = m.chart.empty() ? tear(m, targets, torn) : puncture(m, torn, charts);
    return report;
}

} // namespace vkmorph
