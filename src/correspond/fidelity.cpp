#include "correspond/fidelity.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "correspond/closest_point.h"
#include "correspond/triangle_bvh.h"

namespace vkmorph {

namespace {

// The triangles to measure against, or for a mesh without any, one degenerate triangle per vertex (which the
// closest-point test treats as the point itself).
std::vector<std::uint32_t> surfaceOf(const MeshData& m) {
    if (!m.triangles.empty()) return m.triangles;
    std::vector<std::uint32_t> points;
    for (std::uint32_t v = 0; v < m.vertexCount(); ++v) points.insert(points.end(), {v, v, v});
    return points;
}

// The largest distance from the surface of `from` to that of `to`, by branch and bound over `from`'s triangles.
// A triangle of `from` is done once a bound proves that none of its points beats the largest distance found so
// far by more than `slack`; any other is split in four at its edge midpoints. Two bounds, with corners c_i:
// - Lipschitz: the distance to a surface is 1-Lipschitz, and no point of a triangle is farther than L / sqrt(3)
//   from its nearest corner (L its longest side), so every point is within max d(c_i) + L / sqrt(3). Once
//   L / sqrt(3) <= slack this always succeeds, which ends the splitting: the result is short by at most `slack`.
// - Convexity: the distance to one triangle D of `to` is a convex function, so over the triangle it is at most
//   its largest value at the corners, and d <= max_i dist(c_i, D). Tried with D the nearest triangle of each
//   corner, it settles at once the pieces that lie on one triangle of `to` (where the surfaces coincide, as the
//   exact end of a morph does with its mesh), where the Lipschitz bound would sample down to the spacing.
class FarthestPoint {
public:
    FarthestPoint(const MeshData& from, const MeshData& to, double slack)
        : from_(from), to_(to.positions), toTriangles_(surfaceOf(to)), bvh_(to_, toTriangles_),
          slack_(static_cast<float>(slack)) {}

    // First the vertices: cheap, and they raise the running maximum early, which prunes the triangles. Vertices
    // that no triangle uses (the bunny has 1,113) are no part of a surface and do not count, unless the mesh is
    // only vertices.
    void vertices() {
        std::vector<bool> onSurface(from_.vertexCount(), from_.triangles.empty());
        for (const std::uint32_t v : from_.triangles) onSurface[v] = true;
        corners_.resize(from_.vertexCount());
        for (std::size_t v = 0; v < corners_.size(); ++v) {
            if (!onSurface[v]) continue;
            corners_[v] = measure(from_.positions[v]);
            worst_ = std::max(worst_, corners_[v].distance);
        }
    }

    // Then the triangles, with a running maximum of at least `floor` (what another sweep already found, when only
    // the larger of two directions matters).
    void triangles(float floor) {
        worst_ = std::max(worst_, floor);
        const auto& t = from_.triangles;
        for (std::size_t i = 0; i + 2 < t.size(); i += 3) search({corners_[t[i]], corners_[t[i + 1]], corners_[t[i + 2]]}, 0);
    }

    float worst() const { return worst_; }

private:
    struct Sample {
        glm::vec3 point;
        float distance;        // to the surface of `to`
        std::uint32_t nearest; // the triangle of `to` at that distance
    };

    Sample measure(const glm::vec3& x) const {
        const SurfaceHit hit = bvh_.closest(x);
        if (!hit.found()) return {x, std::numeric_limits<float>::infinity(), 0};
        return {x, std::sqrt(hit.distanceSquared), hit.triangle};
    }

    float distanceTo(std::uint32_t triangle, const glm::vec3& x) const {
        const std::uint32_t* c = &toTriangles_[3 * std::size_t(triangle)];
        return glm::length(closestPointOnTriangle(x, to_[c[0]], to_[c[1]], to_[c[2]]).point - x);
    }

    bool settled(const Sample (&s)[3]) const {
        const float limit = worst_ + slack_;
        const float longest = std::max({glm::length(s[1].point - s[0].point), glm::length(s[2].point - s[1].point),
                                        glm::length(s[0].point - s[2].point)});
        if (!(std::max({s[0].distance, s[1].distance, s[2].distance}) + longest * 0.57735027f > limit)) return true;
        for (int j = 0; j < 3; ++j) {
            float bound = s[j].distance;
            for (int i = 0; i < 3 && bound <= limit; ++i)
                if (i != j) bound = std::max(bound, distanceTo(s[j].nearest, s[i].point));
            if (bound <= limit) return true;
        }
        return false;
    }

    void search(const Sample (&s)[3], int depth) {
        if (settled(s) || depth == 30) return; // 30 halvings: below float resolution anyway
        const Sample ab = measure(0.5f * (s[0].point + s[1].point)), bc = measure(0.5f * (s[1].point + s[2].point)),
                     ca = measure(0.5f * (s[2].point + s[0].point));
        worst_ = std::max({worst_, ab.distance, bc.distance, ca.distance});
        search({s[0], ab, ca}, depth + 1);
        search({ab, s[1], bc}, depth + 1);
        search({ca, bc, s[2]}, depth + 1);
        search({ab, bc, ca}, depth + 1);
    }

    const MeshData& from_;
    const std::vector<glm::vec3>& to_;
    std::vector<std::uint32_t> toTriangles_;
    TriangleBvh bvh_;
    float slack_;
    std::vector<Sample> corners_;
    float worst_ = 0.0f;
};

} // namespace

double directedHausdorff(const MeshData& from, const MeshData& to, double spacing) {
    if (from.positions.empty()) return 0.0;
    if (to.positions.empty()) return std::numeric_limits<double>::infinity();
    FarthestPoint sweep(from, to, spacing / std::sqrt(3.0));
    sweep.vertices();
    sweep.triangles(0.0f);
    return sweep.worst();
}

double hausdorff(const MeshData& x, const MeshData& y, double spacing) { return hausdorff(x, y, spacing, 0.0); }

double hausdorff(const MeshData& x, const MeshData& y, double spacing, double floor) {
    if (x.positions.empty() && y.positions.empty()) return std::max(0.0, floor);
    if (x.positions.empty() || y.positions.empty()) return std::numeric_limits<double>::infinity();
    // Both directions' vertices first: whichever direction has the larger distance then prunes the other. A floor
    // prunes both as a distance found would: below it, nothing needs to be known closer than the spacing.
    FarthestPoint xy(x, y, spacing / std::sqrt(3.0)), yx(y, x, spacing / std::sqrt(3.0));
    xy.vertices();
    yx.vertices();
    const float least = static_cast<float>(floor);
    xy.triangles(std::max(yx.worst(), least));
    yx.triangles(std::max(xy.worst(), least));
    return std::max({double(xy.worst()), double(yx.worst()), floor});
}

double relativeHausdorff(const MeshData& surface, const MeshData& input, double spacing) {
    const double diagonal = computeBounds(input).diagonal();
    const double distance = hausdorff(surface, input, spacing * diagonal);
    return diagonal > 0.0 ? distance / diagonal : distance;
}

std::optional<double> relativeHausdorffAbove(const MeshData& surface, const MeshData& input, double goal,
                                             double spacing) {
    const double diagonal = computeBounds(input).diagonal();
    if (!(diagonal > 0.0)) return relativeHausdorff(surface, input, spacing);
    // The floor as the sweep holds it (a float); a distance found above it is one above the goal.
    const double floor = double(static_cast<float>(goal * diagonal));
    const double distance = hausdorff(surface, input, spacing * diagonal, floor);
    if (!(distance > floor)) return std::nullopt;
    return distance / diagonal;
}

Fidelity measureFidelity(const MeshData& start, const MeshData& end, const MeshData& a, const MeshData& b,
                         double spacing) {
    return {relativeHausdorff(start, a, spacing), relativeHausdorff(end, b, spacing)};
}

Fidelity measureFidelity(const MorphTopology& topology, const MeshData& a, const MeshData& b, double spacing) {
    // A volume's ends draw the inputs themselves: what counts is how near the fields' surface, drawn from the
    // first frame past each end, comes to them.
    if (topology.volume)
        return measureFidelity(polygonise(*topology.volume, 0.0f), polygonise(*topology.volume, 1.0f), a, b, spacing);
    return measureFidelity(topology.start, topology.end, a, b, spacing);
}

} // namespace vkmorph
