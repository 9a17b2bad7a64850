// A report aid, not a test: a mesh made finer without changing its surface, for measuring how the correspondence
// scales (docs/performance.md: a 100k-triangle pair).
//
//     vkmorph_subdivide IN.obj OUT.obj TRIANGLES
//
// Splits every triangle into four at its edges' midpoints while that stays within TRIANGLES, then the longest edges
// in turn at their midpoints (each split makes two triangles of each of the edge's two) until the mesh has
// TRIANGLES triangles (or one fewer: splits add two). Every new vertex lies on an edge of the input, so the surface
// and its topology (closed, genus) are the input's. Only positions and triangles are written.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <unordered_map>
#include <vector>

#include <glm/geometric.hpp>

#include "correspond/obj_writer.h"
#include "mesh/edge_key.h"
#include "mesh/obj_loader.h"

using namespace vkmorph;

namespace {

void splitIntoFour(MeshData& m) {
    std::unordered_map<std::uint64_t, std::uint32_t> middle;
    auto midpoint = [&](std::uint32_t u, std::uint32_t v) {
        const auto [it, added] = middle.emplace(edgeKey(u, v), static_cast<std::uint32_t>(m.positions.size()));
        if (added) m.positions.push_back(0.5f * (m.positions[u] + m.positions[v]));
        return it->second;
    };
    std::vector<std::uint32_t> out;
    out.reserve(4 * m.triangles.size());
    for (std::size_t t = 0; t + 2 < m.triangles.size(); t += 3) {
        const std::uint32_t a = m.triangles[t], b = m.triangles[t + 1], c = m.triangles[t + 2];
        const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
        out.insert(out.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
    }
    m.triangles = std::move(out);
}

// Splits the longest edges, each once, until `target` triangles (edges of two triangles only).
void splitLongest(MeshData& m, std::size_t target) {
    auto directed = [](std::uint32_t x, std::uint32_t y) { return (std::uint64_t(x) << 32) | y; };
    std::unordered_map<std::uint64_t, std::uint32_t> triangleOf; // directed edge x -> y: the triangle with it
    std::vector<std::pair<float, std::uint64_t>> edges;
    for (std::uint32_t t = 0; 3 * std::size_t(t) < m.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t x = m.triangles[3 * t + k], y = m.triangles[3 * t + (k + 1) % 3];
            triangleOf[directed(x, y)] = t;
            if (x < y) edges.push_back({glm::length(m.positions[x] - m.positions[y]), directed(x, y)});
        }
    std::sort(edges.begin(), edges.end(), [](const auto& p, const auto& q) { return p.first > q.first; });
    // Sets triangle t to (x, y, z) and records its directed edges.
    auto set = [&](std::uint32_t t, std::uint32_t x, std::uint32_t y, std::uint32_t z) {
        if (3 * std::size_t(t) == m.triangles.size()) m.triangles.insert(m.triangles.end(), {0, 0, 0});
        m.triangles[3 * std::size_t(t)] = x, m.triangles[3 * std::size_t(t) + 1] = y, m.triangles[3 * std::size_t(t) + 2] = z;
        triangleOf[directed(x, y)] = t, triangleOf[directed(y, z)] = t, triangleOf[directed(z, x)] = t;
    };
    auto third = [&](std::uint32_t t, std::uint32_t x, std::uint32_t y) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t c = m.triangles[3 * std::size_t(t) + k];
            if (c != x && c != y) return c;
        }
        return x;
    };
    for (const auto& [length, key] : edges) {
        if (m.triangles.size() / 3 + 2 > target) break;
        const auto u = static_cast<std::uint32_t>(key >> 32), v = static_cast<std::uint32_t>(key & 0xffffffffu);
        const auto uv = triangleOf.find(directed(u, v)), vu = triangleOf.find(directed(v, u));
        if (uv == triangleOf.end() || vu == triangleOf.end()) continue; // an open edge
        const std::uint32_t t1 = uv->second, t2 = vu->second, a = third(t1, u, v), b = third(t2, u, v);
        const auto mid = static_cast<std::uint32_t>(m.positions.size());
        m.positions.push_back(0.5f * (m.positions[u] + m.positions[v]));
        triangleOf.erase(directed(u, v));
        triangleOf.erase(directed(v, u));
        const auto n1 = static_cast<std::uint32_t>(m.triangles.size() / 3);
        set(t1, u, mid, a);
        set(n1, mid, v, a);
        set(t2, v, mid, b);
        set(n1 + 1, mid, u, b);
    }
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 4 || std::atol(argv[3]) <= 0) {
        std::fprintf(stderr, "usage: vkmorph_subdivide IN.obj OUT.obj TRIANGLES\n");
        return 2;
    }
    const auto target = static_cast<std::size_t>(std::atol(argv[3]));
    MeshData m = loadObj(argv[1]);
    MeshData out;
    out.positions = m.positions;
    out.triangles = m.triangles;
    while (4 * out.triangles.size() / 3 <= target) splitIntoFour(out);
    splitLongest(out, target);
    writeObj(argv[2], out);
    std::printf("%s: %zu triangles, %zu vertices\n", argv[2], out.triangles.size() / 3, out.positions.size());
    return 0;
}
