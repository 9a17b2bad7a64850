#include "correspond/refine.h"

#include <array>
#include <unordered_map>
#include <unordered_set>

#include <glm/geometric.hpp>

namespace vkmorph {

namespace {

constexpr std::uint32_t noVertex = 0xffffffffu;

std::uint64_t edgeKey(std::uint32_t u, std::uint32_t v) {
    if (u > v) std::swap(u, v);
    return (std::uint64_t(u) << 32) | v;
}

float distance(const glm::vec3& x, const glm::vec3& y) { return glm::length(x - y); }

struct Split {
    std::uint32_t u, v;
    std::uint8_t projectedEnd;
};

// The vertex placed on edge (u, v) of a triangle projected at end e.
void addMidpoint(TwoEndedMesh& m, const Split& s, const ProjectionTarget& target) {
    const int e = s.projectedEnd, x = 1 - e;
    const SurfacePoint exact = midpoint(m.ends[x][s.u], m.ends[x][s.v]);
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

} // namespace

RefineReport refine(TwoEndedMesh& m, const ProjectionTarget (&targets)[2], const RefineLimits& limits) {
    RefineReport report;
    std::vector<std::uint32_t> dirty(m.triangles.size() / 3);
    for (std::uint32_t t = 0; t < dirty.size(); ++t) dirty[t] = t;

    for (int pass = 0; pass < limits.maxPasses && !dirty.empty(); ++pass) {
        // 1. Flag edges, in the order met so that vertex numbering is deterministic.
        std::unordered_map<std::uint64_t, std::uint32_t> newVertex;
        std::unordered_set<std::uint64_t> checked;
        std::vector<Split> splits;
        auto flag = [&](std::uint32_t u, std::uint32_t v, std::uint8_t end) {
            if (newVertex.emplace(edgeKey(u, v), noVertex).second) splits.push_back({u, v, end});
        };
        for (const std::uint32_t t : dirty) {
            const std::uint8_t e = m.projectedEnd[t];
            const auto& p = m.ends[e];
            const TriangleBvh& bvh = targets[e].bvh;
            const float tol = limits.tolerance[e];
            const std::uint32_t c[3] = {m.triangles[3 * std::size_t(t)], m.triangles[3 * std::size_t(t) + 1],
                                        m.triangles[3 * std::size_t(t) + 2]};
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t u = c[k], v = c[(k + 1) % 3];
                if (!checked.insert(edgeKey(u, v)).second) continue;
                if (!bvh.anyWithin(0.5f * (p[u].position + p[v].position), tol)) flag(u, v, e);
            }
            const glm::vec3 centroid = (p[c[0]].position + p[c[1]].position + p[c[2]].position) / 3.0f;
            if (!bvh.anyWithin(centroid, tol)) {
                int longest = 0;
                float best = -1.0f;
                for (int k = 0; k < 3; ++k) {
                    const float len = distance(p[c[k]].position, p[c[(k + 1) % 3]].position);
                    if (len > best) best = len, longest = k;
                }
                flag(c[longest], c[(longest + 1) % 3], e);
            }
        }
        if (splits.empty()) {
            dirty.clear();
            break;
        }
        if (m.vertexCount() + splits.size() > limits.maxVertices) {
            report.unresolved = splits.size();
            return report;
        }

        // 2. Place the new vertices.
        for (const Split& s : splits) {
            newVertex[edgeKey(s.u, s.v)] = static_cast<std::uint32_t>(m.vertexCount());
            addMidpoint(m, s, targets[s.projectedEnd]);
        }
        report.splits += splits.size();
        ++report.passes;

        // 3. Re-split every triangle that has a new vertex on an edge; its pieces are what the next pass examines.
        std::vector<std::uint32_t> triangles;
        std::vector<std::uint8_t> projectedEnd;
        triangles.reserve(m.triangles.size() + 9 * splits.size());
        dirty.clear();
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
            const int pieces = splitTriangle(m, c, mid, m.projectedEnd[t], triangles);
            projectedEnd.insert(projectedEnd.end(), pieces, m.projectedEnd[t]);
            if (any)
                for (int k = 0; k < pieces; ++k) dirty.push_back(first + k);
        }
        m.triangles = std::move(triangles);
        m.projectedEnd = std::move(projectedEnd);
    }

    // Faces the last pass made that are still off the surface, when the pass limit stopped it with work left.
    if (!dirty.empty()) {
        for (const std::uint32_t t : dirty) {
            const std::uint8_t e = m.projectedEnd[t];
            const auto& p = m.ends[e];
            const glm::vec3 centroid = (p[m.triangles[3 * t]].position + p[m.triangles[3 * t + 1]].position +
                                        p[m.triangles[3 * t + 2]].position) / 3.0f;
            report.unresolved += !targets[e].bvh.anyWithin(centroid, limits.tolerance[e]);
        }
    }
    return report;
}

} // namespace vkmorph
