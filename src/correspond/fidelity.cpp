#include "correspond/fidelity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <glm/geometric.hpp>

#include "correspond/triangle_bvh.h"

namespace vkmorph {

namespace {

// The triangles to measure against, or for a mesh without any, one degenerate triangle per vertex (which the
// closest-point test treats as the point itself).
std::vector<std::uint32_t> surfaceOf(const Mesh& m) {
    if (!m.triangles.empty()) return m.triangles;
    std::vector<std::uint32_t> points;
    for (std::uint32_t v = 0; v < m.vertexCount(); ++v) points.insert(points.end(), {v, v, v});
    return points;
}

// The largest distance from the samples to the surface. A sample only matters if it beats the largest found so
// far, and anyWithin answers "no, it does not" after reaching a single close enough triangle, so almost every
// sample costs one descent of the tree rather than a full nearest search.
struct FarthestSample {
    const TriangleBvh& target;
    float worst = 0.0f;

    void add(const glm::vec3& p) {
        if (target.anyWithin(p, worst)) return;
        const SurfaceHit hit = target.closest(p);
        worst = std::max(worst, std::sqrt(hit.distanceSquared));
    }
};

} // namespace

double directedHausdorff(const Mesh& from, const Mesh& to, double spacing) {
    if (from.positions.empty()) return 0.0;
    if (to.positions.empty()) return std::numeric_limits<double>::infinity();
    const TriangleBvh bvh(to.positions, surfaceOf(to));
    FarthestSample farthest{bvh};
    if (from.triangles.empty()) {
        for (const glm::vec3& p : from.positions) farthest.add(p);
        return farthest.worst;
    }
    const double h = spacing > 0.0 ? spacing : std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t + 2 < from.triangles.size(); t += 3) {
        const glm::vec3 a = from.positions[from.triangles[t]], b = from.positions[from.triangles[t + 1]],
                        c = from.positions[from.triangles[t + 2]];
        const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
        // n cells per edge: the grid's cells are the triangle scaled by 1/n, so their longest edge is longest/n.
        const int n = static_cast<int>(std::clamp(std::ceil(longest / h), 1.0, 4096.0));
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) {
                const float u = float(i) / float(n), v = float(j) / float(n);
                farthest.add(a + u * (b - a) + v * (c - a));
            }
    }
    return farthest.worst;
}

double hausdorff(const Mesh& x, const Mesh& y, double spacing) {
    return std::max(directedHausdorff(x, y, spacing), directedHausdorff(y, x, spacing));
}

Fidelity measureFidelity(const MorphTopology& topology, const Mesh& a, const Mesh& b, double spacing) {
    const double da = computeBounds(a).diagonal(), db = computeBounds(b).diagonal();
    auto relative = [](double distance, double diagonal) { return diagonal > 0.0 ? distance / diagonal : distance; };
    return {relative(hausdorff(topology.start, a, spacing * da), da),
            relative(hausdorff(topology.end, b, spacing * db), db)};
}

} // namespace vkmorph
